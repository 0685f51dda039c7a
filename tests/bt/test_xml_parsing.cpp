// Documents: compact/explicit forms, main_tree_to_execute, includes, and load-time errors that
// name file, line and what is wrong.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "airet/bt/factory.hpp"
#include "load_helpers.hpp"

using namespace airet::bt;
using namespace airet::bt::testing;

namespace {
void write(const std::filesystem::path& p, const std::string& text) {
  std::ofstream(p) << text;
}
}  // namespace

TEST(XmlParsing, CompactAndExplicitFormsAreEquivalent) {
  BehaviorTreeFactory f;
  auto t = f.createTreeFromText(
      treeOnLine3("<Control ID=\"Sequence\"><Action ID=\"Script\" code=\"a := 1\"/>"
                  "<Decorator ID=\"Inverter\"><Condition ID=\"ScriptCondition\" "
                  "code=\"a == 2\"/></Decorator></Control>"));
  EXPECT_EQ(t.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(t.nodes().size(), 4u);
  EXPECT_EQ(t.rootNode()->registrationID(), "Sequence");
  EXPECT_EQ(t.nodes()[1]->UID(), 2);
}

TEST(XmlParsing, MainTreeSelection) {
  const std::string two =
      "<root BTCPP_format=\"4\"><BehaviorTree ID=\"A\"><AlwaysSuccess/></BehaviorTree>"
      "<BehaviorTree ID=\"B\"><AlwaysFailure/></BehaviorTree></root>";
  EXPECT_NE(loadError(two).find("main_tree_to_execute"), std::string::npos);
  BehaviorTreeFactory f;
  f.registerBehaviorTreeFromText(two);
  EXPECT_EQ(f.createTree("B").tickOnce(), NodeStatus::FAILURE);
  std::string with_main = two;
  with_main.replace(0, 23, "<root BTCPP_format=\"4\" main_tree_to_execute=\"B\">");
  BehaviorTreeFactory g;
  EXPECT_EQ(g.createTreeFromText(with_main).tickOnce(), NodeStatus::FAILURE);
}

TEST(XmlParsing, ErrorsNameTheLineAndTheProblem) {
  struct Case {
    std::string body, expect;
    int line;
  };
  const std::vector<Case> cases = {
      {"<Sequence>\n<Foo/>\n</Sequence>", "unknown node ID \"Foo\"", 4},
      {"<Inverter>\n<AlwaysSuccess/><AlwaysSuccess/></Inverter>", "exactly 1 child", 3},
      {"<Sequence/>", "at least 1 child", 3},
      {"<AlwaysSuccess>\n<AlwaysSuccess/></AlwaysSuccess>", "must not have children", 3},
      {"<Sequence>\n<Script code=\"a := \"/></Sequence>", "column", 4},
      {"<Sequence>\n<Script cod=\"a := 1\"/></Sequence>", "no port \"cod\"", 4},
      {"<Sequence>\n<SubTree ID=\"Nope\"/></Sequence>", "does not exist", 4},
      {"<Repeat num_cycles=\"many\"><AlwaysSuccess/></Repeat>", "num_cycles", 3},
      {"<IfThenElse><AlwaysSuccess/></IfThenElse>", "IfThenElse must have", 3},
      {"<Switch2 variable=\"x\"><AlwaysSuccess/></Switch2>", "Switch2 must have 3", 3},
      {"<AlwaysSuccess _skipIf=\"1 +\"/>", "_skipIf", 3},
      {"<AlwaysSuccess ID=\"X\"/>", "compact form", 3},
      {"<Action code=\"x\"/>", "requires the attribute [ID]", 3},
      {"<LoopInt queue=\"1;x\" value=\"{v}\"><AlwaysSuccess/></LoopInt>", "queue", 3},
  };
  for (const auto& c : cases) {
    const std::string err = loadError(treeOnLine3(c.body));
    EXPECT_NE(err.find(c.expect), std::string::npos) << c.body << " -> " << err;
    EXPECT_EQ(err.rfind("<text>:" + std::to_string(c.line) + ":", 0), 0u) << err;
  }
  EXPECT_NE(loadError("<root><BehaviorTree ID=\"A\"><Sequence>").find("malformed XML"),
            std::string::npos);
  EXPECT_NE(loadError("<tree/>").find("must be <root>"), std::string::npos);
  EXPECT_NE(loadError("<root BTCPP_format=\"3\"/>").find("not supported"), std::string::npos);
}

TEST(XmlParsing, MissingFormatIsAccepted) {
  BehaviorTreeFactory f;
  EXPECT_EQ(
      f.createTreeFromText("<root><BehaviorTree ID=\"A\"><AlwaysSuccess/></BehaviorTree></root>")
          .tickOnce(),
      NodeStatus::SUCCESS);
}

TEST(XmlParsing, IncludesAreRelativeAndCyclesRejected) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("airet-bt-inc-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir / "sub");
  write(dir / "main.xml",
        "<root BTCPP_format=\"4\" main_tree_to_execute=\"Main\"><include path=\"sub/lib.xml\"/>"
        "<BehaviorTree ID=\"Main\"><SubTree ID=\"Lib\"/></BehaviorTree></root>");
  write(dir / "sub" / "lib.xml",
        "<root BTCPP_format=\"4\"><BehaviorTree ID=\"Lib\"><Script code=\"@x := "
        "7\"/></BehaviorTree></root>");
  BehaviorTreeFactory f;
  auto t = f.createTreeFromFile(dir / "main.xml");
  EXPECT_EQ(t.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(t.rootBlackboard()->get<int>("x").value(), 7);

  write(dir / "a.xml", "<root BTCPP_format=\"4\"><include path=\"b.xml\"/></root>");
  write(dir / "b.xml", "<root BTCPP_format=\"4\">\n<include path=\"a.xml\"/></root>");
  BehaviorTreeFactory g;
  try {
    g.registerBehaviorTreeFromFile(dir / "a.xml");
    FAIL() << "cycle not detected";
  } catch (const RuntimeError& e) {
    EXPECT_NE(std::string(e.what()).find("cyclic"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("b.xml:2:"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

TEST(XmlParsing, RecursiveSubtreeIsRejected) {
  const std::string err = loadError(
      "<root BTCPP_format=\"4\" main_tree_to_execute=\"A\"><BehaviorTree ID=\"A\"><SubTree "
      "ID=\"A\"/></BehaviorTree></root>");
  EXPECT_NE(err.find("recursive"), std::string::npos) << err;
}
