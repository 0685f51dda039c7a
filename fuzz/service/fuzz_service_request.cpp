// libFuzzer: airetd's request decoder on arbitrary bytes. Every input is either decoded or
// refused with a RequestError carrying a 4xx status; anything else (a crash, another exception,
// a 5xx) is a finding.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "airet/service/request.hpp"

namespace {

template <typename Fn>
void expect_decoded_or_refused(Fn fn) {
  try {
    fn();
  } catch (const airet::service::RequestError& e) {
    if (e.status() < 400 || e.status() > 499 || e.what()[0] == '\0') std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view body(reinterpret_cast<const char*>(data), size);
  using namespace airet::service;
  expect_decoded_or_refused([&] {
    const auto r = decode_reason(body);
    if (r.robot.empty() || r.object.empty() || r.robot.size() > kMaxNameBytes) std::abort();
  });
  expect_decoded_or_refused([&] { (void)decode_component(body, true); });
  expect_decoded_or_refused([&] { (void)decode_component(body, false); });
  expect_decoded_or_refused([&] {
    const auto v = decode_value(body);
    if (v.value.empty()) std::abort();
  });
  expect_decoded_or_refused([&] { (void)decode_aif_step(body); });
  expect_decoded_or_refused([&] {
    if (decode_path_segment(body, "individual").empty()) std::abort();
  });
  return 0;
}
