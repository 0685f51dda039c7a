// `airet bt run --max-ticks N` bounds every root tick, the re-ticks after a wake-up included, so
// a Repeat that never ends stops.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "support/run_cli.hpp"

using airet::testing::run_cli;

TEST(MaxTicks, EndlessRepeatStops) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("airet-bt-endless-" + std::to_string(::getpid()) + ".xml");
  std::ofstream(path) << "<root BTCPP_format=\"4\"><BehaviorTree ID=\"A\">"
                         "<Repeat num_cycles=\"-1\"><Script code=\"n := 1\"/></Repeat>"
                         "</BehaviorTree></root>";
  auto r = run_cli({"bt", "run", path.string(), "--max-ticks", "50", "--json"});
  std::filesystem::remove(path);
  ASSERT_EQ(r.status, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "RUNNING");
  EXPECT_LE(j["ticks"].get<int>(), 50);
}
