// JSON-lines transition log, FileLogger2 .btlog layout, TreeNodesModel export, tree XML.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "airet/bt/loggers.hpp"

using namespace airet::bt;

namespace {
const char* kTree =
    "<root BTCPP_format=\"4\" main_tree_to_execute=\"Main\"><BehaviorTree ID=\"Main\"><Sequence>"
    "<AlwaysSuccess/><SubTree ID=\"S\"/></Sequence></BehaviorTree>"
    "<BehaviorTree ID=\"S\"><AlwaysSuccess name=\"inner\"/></BehaviorTree></root>";
}

TEST(Loggers, JsonLinesRecordsEveryTransition) {
  BehaviorTreeFactory f;
  auto t = f.createTreeFromText(kTree);
  std::ostringstream out;
  {
    JsonLinesLogger logger(t, out);
    EXPECT_EQ(t.tickOnce(), NodeStatus::SUCCESS);
  }
  std::istringstream in(out.str());
  std::vector<nlohmann::json> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(nlohmann::json::parse(line));
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines.front()["uid"], 1);
  EXPECT_EQ(lines.front()["from"], "IDLE");
  EXPECT_EQ(lines.front()["to"], "RUNNING");
  bool saw_inner = false;
  for (const auto& l : lines)
    if (l["name"] == "inner" && l["to"] == "SUCCESS") saw_inner = l["path"] == "S::3/inner";
  EXPECT_TRUE(saw_inner);
  EXPECT_EQ(lines.back()["uid"], 1);  // root reset to IDLE last
  EXPECT_EQ(lines.back()["to"], "IDLE");
}

TEST(Loggers, FileLogger2Layout) {
  BehaviorTreeFactory f;
  auto t = f.createTreeFromText(kTree);
  const auto path = std::filesystem::temp_directory_path() /
                    ("airet-bt-" + std::to_string(::getpid()) + ".btlog");
  EXPECT_THROW(FileLogger2(t, "x.log"), RuntimeError);
  size_t transitions = 0;
  {
    FileLogger2 logger(t, path);
    std::ostringstream sink;
    JsonLinesLogger counter(t, sink);
    t.tickOnce();
    const std::string lines = sink.str();
    transitions = static_cast<size_t>(std::count(lines.begin(), lines.end(), '\n'));
  }
  std::ifstream in(path, std::ios::binary);
  std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_GT(data.size(), 19u);
  EXPECT_EQ(data.substr(0, 18), "BTCPP4-FileLogger2");
  EXPECT_EQ(data[18], 1);
  uint32_t len = 0;
  std::memcpy(&len, data.data() + 19, 4);
  const std::string xml = data.substr(23, len);
  EXPECT_NE(xml.find("_uid=\"3\""), std::string::npos);
  EXPECT_NE(xml.find("_fullpath=\"S::3\""), std::string::npos);
  EXPECT_NE(xml.find("<TreeNodesModel>"), std::string::npos);
  const size_t body = 23 + len + 8;
  EXPECT_EQ(data.size() - body, transitions * 9);
  const uint16_t first_uid = static_cast<uint16_t>(static_cast<uint8_t>(data[body + 6]) |
                                                   (static_cast<uint8_t>(data[body + 7]) << 8));
  EXPECT_EQ(first_uid, 1);
  EXPECT_EQ(data[body + 8], static_cast<char>(NodeStatus::RUNNING));
  std::filesystem::remove(path);
}

TEST(Loggers, TreeNodesModelExport) {
  BehaviorTreeFactory f;
  f.registerSimpleAction("OpenGripper", [](TreeNode&) { return NodeStatus::SUCCESS; },
                         {InputPort<double>("width", 0.08, "opening in m")});
  const std::string xml = writeTreeNodesModelXML(f, true);
  EXPECT_NE(xml.find("<Action ID=\"OpenGripper\">"), std::string::npos);
  EXPECT_NE(xml.find("type=\"double\""), std::string::npos);
  EXPECT_NE(xml.find("opening in m"), std::string::npos);
  EXPECT_NE(xml.find("<Decorator ID=\"RetryUntilSuccessful\">"), std::string::npos);
  const std::string custom_only = writeTreeNodesModelXML(f, false);
  EXPECT_EQ(custom_only.find("RetryUntilSuccessful"), std::string::npos);
  // The export itself is a loadable document.
  BehaviorTreeFactory g;
  EXPECT_NO_THROW(g.registerBehaviorTreeFromText(xml));
}
