// Entries that a port declared but nothing wrote appear in `bt run --json` dumps as null, as in
// BT.CPP's blackboard dumps.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "support/run_cli.hpp"

using airet::testing::run_cli;

TEST(BlackboardDump, NeverWrittenEntriesAreNull) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("airet-bt-dump-" + std::to_string(::getpid()) + ".xml");
  std::ofstream(path) << "<root BTCPP_format=\"4\"><BehaviorTree ID=\"A\"><Fallback>"
                         "<Script code=\"written := 2\"/>"
                         "<SetBlackboard output_key=\"out\" value=\"{never}\"/>"
                         "</Fallback></BehaviorTree></root>";
  auto r = run_cli({"bt", "run", path.string(), "--json"});
  std::filesystem::remove(path);
  ASSERT_EQ(r.status, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["blackboard"]["written"], "2");
  ASSERT_TRUE(j["blackboard"].contains("never")) << r.out;
  EXPECT_TRUE(j["blackboard"]["never"].is_null());
  EXPECT_FALSE(j["blackboard"].contains("out"));  // never declared, never written
}
