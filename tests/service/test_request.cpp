// The request decoder alone: strict, and every refusal names the field.
#include <gtest/gtest.h>

#include "airet/service/request.hpp"

namespace airet::service {
namespace {

int status_of(const std::function<void()>& fn, std::string* field = nullptr) {
  try {
    fn();
  } catch (const RequestError& e) {
    if (field != nullptr) *field = e.field();
    return e.status();
  }
  return 0;
}

TEST(RequestDecoder, ReasonFields) {
  const auto r = decode_reason(R"({"robot": "Tiago1", "task": "place", "object": "Milk1",
                                  "target": "ShelfA2"})");
  EXPECT_EQ(r.robot, "Tiago1");
  EXPECT_EQ(r.task, airet::Task::place);
  EXPECT_EQ(r.target.value_or(""), "ShelfA2");
  EXPECT_FALSE(decode_reason(R"({"robot":"a","task":"move","object":"b","target":null})").target);
  std::string field;
  EXPECT_EQ(status_of([] { (void)decode_reason(R"({"robot":"a","task":"pick"})"); }, &field), 400);
  EXPECT_EQ(field, "object");
  EXPECT_EQ(
      status_of([] { (void)decode_reason(R"({"robot":"","task":"pick","object":"b"})"); }, &field),
      400);
  EXPECT_EQ(field, "robot");
  EXPECT_EQ(
      status_of([] { (void)decode_reason(R"({"robot":"a","task":"pick","object":"b","x":1})"); },
                &field),
      400);
  EXPECT_EQ(field, "x");
  // idle is a word of the vocabulary, but no task to reason about.
  for (const char* task : {"idle", "Pick", "fly"}) {
    field.clear();
    EXPECT_EQ(status_of(
                  [&] {
                    (void)decode_reason(std::string(R"({"robot":"a","task":")") + task +
                                        R"(","object":"b"})");
                  },
                  &field),
              400)
        << task;
    EXPECT_EQ(field, "task") << task;
  }
  EXPECT_EQ(status_of([&] {
              (void)decode_reason(std::string(R"({"robot":")") +
                                  std::string(kMaxNameBytes + 1, 'a') +
                                  R"(","task":"pick","object":"b"})");
            }),
            400);
}

TEST(RequestDecoder, ValuesAndComponents) {
  EXPECT_EQ(decode_value(R"({"value": 0.25})").value, "0.25");
  EXPECT_EQ(decode_value(R"({"value": true})").value, "true");
  EXPECT_EQ(decode_value(R"({"value": "Failed", "mode": "add"})").mode, "add");
  EXPECT_EQ(status_of([] { (void)decode_value(R"({"value": null})"); }), 400);
  EXPECT_TRUE(decode_component(R"({"component":"S","out_of_service":true})", true).out_of_service);
  EXPECT_EQ(
      status_of([] { (void)decode_component(R"({"component":"S","out_of_service":1})", true); }),
      400);
}

// Found by fuzz_service_request in CI: a number out of double's range escaped as out_of_range.
TEST(RequestDecoder, NumberOutOfRangeIsARefusal) {
  std::string field = "unset";
  EXPECT_EQ(status_of([] { (void)decode_value(R"({"value": 1e999})"); }, &field), 400);
  EXPECT_EQ(field, "");
  EXPECT_EQ(status_of([] { (void)decode_reason(R"({"robot": -1e999})"); }), 400);
  static constexpr char kCrash[] = "{\"vaue\":0.06199e999\0+eeeee{\"valueeeeeeeeee\273";
  const std::string_view crash(kCrash, sizeof kCrash - 1);
  EXPECT_EQ(status_of([&] { (void)decode_component(crash, true); }), 400);
}

TEST(RequestDecoder, PathSegments) {
  EXPECT_EQ(decode_path_segment("lab%3ATiago1", "individual"), "lab:Tiago1");
  EXPECT_EQ(status_of([] { (void)decode_path_segment("a%2Fb", "individual"); }), 400);
  EXPECT_EQ(status_of([] { (void)decode_path_segment("a%4", "individual"); }), 400);
  EXPECT_EQ(status_of([] { (void)decode_path_segment("", "individual"); }), 400);
}

}  // namespace
}  // namespace airet::service
