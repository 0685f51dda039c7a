// Load-time errors stay at load time and name the file and line: empty required ports, a
// main_tree_to_execute that names no tree, an <include> without a path.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "airet/bt/factory.hpp"
#include "load_helpers.hpp"

using namespace airet::bt;
using namespace airet::bt::testing;

TEST(LoadErrors, EmptyRequiredPortIsALoadError) {
  const std::string err =
      loadError(treeOnLine3("<Repeat num_cycles=\"\"><AlwaysSuccess/></Repeat>"));
  EXPECT_EQ(err.rfind("<text>:3:", 0), 0u) << err;
  EXPECT_NE(err.find("num_cycles"), std::string::npos) << err;
  EXPECT_NE(err.find("empty"), std::string::npos) << err;
}

TEST(LoadErrors, EmptyPortWithADefaultUsesTheDefault) {
  // failure_count defaults to 1: the first failing child fails the Parallel.
  BehaviorTreeFactory f;
  auto t = f.createTreeFromText(
      treeOnLine3("<Parallel failure_count=\"\"><AlwaysSuccess/><AlwaysFailure/></Parallel>"));
  EXPECT_EQ(t.tickOnce(), NodeStatus::FAILURE);
  // An empty literal of a string port stays an empty string.
  f.registerSimpleAction("Say",
                         [](TreeNode& n) {
                           return n.getInput<std::string>("text").value().empty()
                                      ? NodeStatus::SUCCESS
                                      : NodeStatus::FAILURE;
                         },
                         {InputPort<std::string>("text")});
  EXPECT_EQ(f.createTreeFromText(treeOnLine3("<Say text=\"\"/>")).tickOnce(), NodeStatus::SUCCESS);
}

TEST(LoadErrors, MissingMainTreeNamesFileAndLine) {
  const std::string err = loadError(
      "<?xml version=\"1.0\"?>\n<root BTCPP_format=\"4\" main_tree_to_execute=\"Nope\">\n"
      "<BehaviorTree ID=\"A\"><AlwaysSuccess/></BehaviorTree></root>");
  EXPECT_EQ(err.rfind("<text>:2:", 0), 0u) << err;
  EXPECT_NE(err.find("\"Nope\""), std::string::npos) << err;
}

TEST(LoadErrors, IncludeWithEmptyPathNamesFileAndLine) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("airet-bt-inc-empty-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto main = dir / "main.xml";
  std::ofstream(main) << "<root BTCPP_format=\"4\">\n<include path=\"\"/>\n"
                         "<BehaviorTree ID=\"A\"><AlwaysSuccess/></BehaviorTree></root>";
  std::ofstream(dir / "dir.xml") << "<root BTCPP_format=\"4\">\n\n<include path=\".\"/></root>";
  BehaviorTreeFactory f;
  try {
    f.registerBehaviorTreeFromFile(main);
    FAIL() << "empty include path accepted";
  } catch (const RuntimeError& e) {
    EXPECT_NE(std::string(e.what()).find("main.xml:2:"), std::string::npos) << e.what();
  }
  try {
    f.registerBehaviorTreeFromFile(dir / "dir.xml");
    FAIL() << "a folder was included";
  } catch (const RuntimeError& e) {
    EXPECT_NE(std::string(e.what()).find("dir.xml:3:"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}
