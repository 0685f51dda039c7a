// TreeNodesModel as BT.CPP 4.10 writes it for Groot2: every built-in's element kind, and its
// ports with BT.CPP's types, defaults, descriptions and order; the SubTree model with
// _autoremap; WasEntryUpdated as an Action; readable type names for custom port types.
#include <gtest/gtest.h>
#include <tinyxml2.h>

#include <algorithm>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "airet/bt/factory.hpp"

using namespace airet::bt;

namespace testns {
struct Pose {
  double x = 0;
};
}  // namespace testns

namespace {

const tinyxml2::XMLElement* model(const tinyxml2::XMLDocument& doc, const std::string& id) {
  for (auto* m = doc.RootElement()->FirstChildElement("TreeNodesModel")->FirstChildElement(); m;
       m = m->NextSiblingElement())
    if (id == m->Attribute("ID")) return m;
  return nullptr;
}

// One port as BT.CPP 4.10 declares it in providedPorts(); `type` is what its demangle() writes.
struct Port {
  const char* tag;  // input_port / output_port / inout_port
  std::string name;
  std::string type;
  const char* default_value;  // nullptr: none
  const char* description;    // nullptr: none
};
// How BT.CPP's providedPorts() fills its PortsList (a std::unordered_map<std::string, PortInfo>):
// from one braced list (`return {InputPort(...), ...}`), or insert() one port at a time (Switch).
enum class Fill { List, OneByOne };
struct Model {
  std::string id;
  std::string kind;  // element name in <TreeNodesModel>
  Fill fill;
  std::vector<Port> ports;  // in declaration order
};

const std::string kIntQueue = "std::shared_ptr<std::deque<int, std::allocator<int> > >";
const std::string kBoolQueue = "std::shared_ptr<std::deque<bool, std::allocator<bool> > >";
const std::string kDoubleQueue = "std::shared_ptr<std::deque<double, std::allocator<double> > >";
const std::string kStdString =
    "std::__cxx11::basic_string<char, std::char_traits<char>, std::allocator<char> >";
const std::string kStringQueue =
    "std::shared_ptr<std::deque<" + kStdString + ", std::allocator<" + kStdString + " > > >";

std::vector<Port> loopPorts(const std::string& queue, const std::string& value) {
  return {{"inout_port", "queue", queue, nullptr, nullptr},
          {"input_port", "if_empty", "BT::NodeStatus", "SUCCESS",
           "Status to return if queue is empty: SUCCESS, FAILURE, SKIPPED"},
          {"output_port", "value", value, nullptr, nullptr}};
}

std::vector<Port> switchPorts(int cases) {
  std::vector<Port> ports{{"input_port", "variable", "std::string", nullptr, nullptr}};
  for (int i = 1; i <= cases; ++i)
    ports.push_back({"input_port", "case_" + std::to_string(i), "std::string", nullptr, nullptr});
  return ports;
}

// The built-ins of BT.CPP 4.10's BehaviorTreeFactory and their providedPorts(), transcribed from
// its headers (include/behaviortree_cpp/{controls,decorators,actions}/*.h and
// src/decorators/subtree_node.cpp).
std::vector<Model> btcppBuiltins() {
  const Fill L = Fill::List;
  std::vector<Model> m = {
      {"Sequence", "Control", L, {}},
      {"AsyncSequence", "Control", L, {}},
      {"SequenceWithMemory", "Control", L, {}},
      {"ReactiveSequence", "Control", L, {}},
      {"Fallback", "Control", L, {}},
      {"AsyncFallback", "Control", L, {}},
      {"ReactiveFallback", "Control", L, {}},
      {"IfThenElse", "Control", L, {}},
      {"WhileDoElse", "Control", L, {}},
      {"Parallel",
       "Control",
       L,
       {{"input_port", "success_count", "int", "-1",
         "number of children that need to succeed to trigger a SUCCESS"},
        {"input_port", "failure_count", "int", "1",
         "number of children that need to fail to trigger a FAILURE"}}},
      {"ParallelAll",
       "Control",
       L,
       {{"input_port", "max_failures", "int", "1",
         "If the number of children returning FAILURE exceeds this value, ParallelAll returns "
         "FAILURE"}}},
      {"TryCatch",
       "Control",
       L,
       {{"input_port", "catch_on_halt", "bool", "false",
         "If true, execute the catch child when the node is halted during the try-block"}}},
      {"Inverter", "Decorator", L, {}},
      {"ForceSuccess", "Decorator", L, {}},
      {"ForceFailure", "Decorator", L, {}},
      {"KeepRunningUntilFailure", "Decorator", L, {}},
      {"RetryUntilSuccessful",
       "Decorator",
       L,
       {{"input_port", "num_attempts", "int", nullptr,
         "Execute again a failing child up to N times. Use -1 to create an infinite loop."}}},
      {"Repeat",
       "Decorator",
       L,
       {{"input_port", "num_cycles", "int", nullptr,
         "Repeat a successful child up to N times. Use -1 to create an infinite loop."}}},
      {"Timeout",
       "Decorator",
       L,
       {{"input_port", "msec", "unsigned int", nullptr,
         "After a certain amount of time, halt() the child if it is still running."}}},
      {"Delay",
       "Decorator",
       L,
       {{"input_port", "delay_msec", "unsigned int", nullptr,
         "Tick the child after a few milliseconds"}}},
      {"RunOnce",
       "Decorator",
       L,
       {{"input_port", "then_skip", "bool", "true",
         "If true, skip after the first execution, otherwise return the same NodeStatus "
         "returned once by the child."}}},
      {"Precondition",
       "Decorator",
       L,
       {{"input_port", "if", "std::string", nullptr, nullptr},
        {"input_port", "else", "BT::NodeStatus", "FAILURE",
         "Return status if condition is false"}}},
      {"SkipUnlessUpdated",
       "Decorator",
       L,
       {{"input_port", "entry", "BT::Any", nullptr, "Entry to check"}}},
      {"WaitValueUpdate",
       "Decorator",
       L,
       {{"input_port", "entry", "BT::Any", nullptr, "Entry to check"}}},
      {"LoopInt", "Decorator", L, loopPorts(kIntQueue, "int")},
      {"LoopBool", "Decorator", L, loopPorts(kBoolQueue, "bool")},
      {"LoopDouble", "Decorator", L, loopPorts(kDoubleQueue, "double")},
      {"LoopString", "Decorator", L, loopPorts(kStringQueue, "std::string")},
      {"SubTree",
       "SubTree",
       L,
       {{"input_port", "_autoremap", "bool", "false",
         "If true, all the ports with the same name will be remapped"}}},
      {"AlwaysSuccess", "Action", L, {}},
      {"AlwaysFailure", "Action", L, {}},
      {"Script",
       "Action",
       L,
       {{"input_port", "code", "std::string", nullptr, "Piece of code that can be parsed"}}},
      {"ScriptCondition",
       "Condition",
       L,
       {{"input_port", "code", "BT::AnyTypeAllowed", nullptr,
         "Piece of code that can be parsed. Must return false or true"}}},
      {"SetBlackboard",
       "Action",
       L,
       {{"input_port", "value", "BT::AnyTypeAllowed", nullptr,
         "Value to be written into the output_key"},
        {"inout_port", "output_key", "BT::AnyTypeAllowed", nullptr,
         "Name of the blackboard entry where the value should be written"}}},
      {"UnsetBlackboard",
       "Action",
       L,
       {{"input_port", "key", "std::string", nullptr, "Key of the entry to remove"}}},
      {"Sleep", "Action", L, {{"input_port", "msec", "unsigned int", nullptr, nullptr}}},
      {"WasEntryUpdated",
       "Action",
       L,
       {{"input_port", "entry", "BT::Any", nullptr, "Entry to check"}}},
  };
  for (int n = 2; n <= 6; ++n)
    m.push_back({"Switch" + std::to_string(n), "Control", Fill::OneByOne, switchPorts(n)});
  return m;
}

// The order BT.CPP writes a model's ports in: its PortsList's iteration order, which depends on
// the names and the way the map was filled, not on the mapped type. The range constructor is the
// braced-list constructor's implementation in libstdc++.
std::vector<std::string> btcppOrder(const Model& m) {
  std::vector<std::pair<const std::string, int>> declared;
  for (const auto& p : m.ports) declared.emplace_back(p.name, 0);
  std::unordered_map<std::string, int> ports;
  if (m.fill == Fill::List) {
    ports = std::unordered_map<std::string, int>(declared.begin(), declared.end());
  } else {
    for (const auto& d : declared) ports.insert(d);
  }
  std::vector<std::string> order;
  for (const auto& [name, unused] : ports) order.push_back(name);
  return order;
}

std::vector<std::string> writtenOrder(const tinyxml2::XMLElement* el) {
  std::vector<std::string> order;
  for (auto* p = el->FirstChildElement(); p; p = p->NextSiblingElement())
    if (p->Attribute("name")) order.push_back(p->Attribute("name"));
  return order;
}

}  // namespace

TEST(TreeNodesModel, BuiltinsHaveBehaviorTreeCppPortsInItsOrder) {
  BehaviorTreeFactory f;
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.Parse(writeTreeNodesModelXML(f, true).c_str()), tinyxml2::XML_SUCCESS);
  const auto builtins = btcppBuiltins();
  size_t models = 0;
  for (auto* m = doc.RootElement()->FirstChildElement("TreeNodesModel")->FirstChildElement(); m;
       m = m->NextSiblingElement())
    ++models;
  EXPECT_EQ(models, builtins.size()) << "the same set of built-ins as BT.CPP 4.10";
  bool some_order_not_alphabetical = false;
  for (const auto& b : builtins) {
    SCOPED_TRACE(b.id);
    const auto* el = model(doc, b.id);
    ASSERT_NE(el, nullptr);
    EXPECT_EQ(std::string(el->Name()), b.kind);
    const auto expected = btcppOrder(b);
    EXPECT_EQ(writtenOrder(el), expected);
    auto sorted = expected;
    std::sort(sorted.begin(), sorted.end());
    if (sorted != expected) some_order_not_alphabetical = true;
    for (const auto& port : b.ports) {
      SCOPED_TRACE(port.name);
      const tinyxml2::XMLElement* p = nullptr;
      for (auto* q = el->FirstChildElement(); q; q = q->NextSiblingElement())
        if (port.name == q->Attribute("name")) p = q;
      ASSERT_NE(p, nullptr);
      EXPECT_STREQ(p->Name(), port.tag);
      ASSERT_NE(p->Attribute("type"), nullptr);
      EXPECT_EQ(std::string(p->Attribute("type")), port.type);
      if (port.default_value) {
        ASSERT_NE(p->Attribute("default"), nullptr);
        EXPECT_STREQ(p->Attribute("default"), port.default_value);
      } else {
        EXPECT_EQ(p->Attribute("default"), nullptr);
      }
      if (port.description) {
        ASSERT_NE(p->GetText(), nullptr);
        EXPECT_STREQ(p->GetText(), port.description);
      } else {
        EXPECT_EQ(p->GetText(), nullptr);
      }
    }
  }
  // Otherwise an alphabetical writer would pass this test too.
  EXPECT_TRUE(some_order_not_alphabetical);
}

TEST(TreeNodesModel, TreeXmlSentToGroot2ListsTheSameModels) {
  BehaviorTreeFactory f;
  auto tree = f.createTreeFromText(R"(<root BTCPP_format="4"><BehaviorTree ID="Main">
    <Parallel><Switch3 variable="1" case_1="1" case_2="2" case_3="3">
      <AlwaysSuccess/><AlwaysSuccess/><AlwaysSuccess/><AlwaysSuccess/></Switch3>
    <SetBlackboard value="1" output_key="k"/></Parallel></BehaviorTree></root>)");
  tinyxml2::XMLDocument models, tree_xml;
  ASSERT_EQ(models.Parse(writeTreeNodesModelXML(f, true).c_str()), tinyxml2::XML_SUCCESS);
  ASSERT_EQ(tree_xml.Parse(writeTreeToXML(tree, true, true).c_str()), tinyxml2::XML_SUCCESS);
  for (const char* id : {"Parallel", "Switch3", "SetBlackboard"}) {
    SCOPED_TRACE(id);
    ASSERT_NE(model(tree_xml, id), nullptr);
    EXPECT_EQ(writtenOrder(model(tree_xml, id)), writtenOrder(model(models, id)));
  }
}

TEST(TreeNodesModel, SubTreeAutoremapAndWasEntryUpdatedAsAction) {
  BehaviorTreeFactory f;
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.Parse(writeTreeNodesModelXML(f, true).c_str()), tinyxml2::XML_SUCCESS);
  const auto* subtree = model(doc, "SubTree");
  ASSERT_NE(subtree, nullptr);
  EXPECT_STREQ(subtree->Name(), "SubTree");
  const auto* autoremap = subtree->FirstChildElement("input_port");
  ASSERT_NE(autoremap, nullptr);
  EXPECT_STREQ(autoremap->Attribute("name"), "_autoremap");
  EXPECT_STREQ(autoremap->Attribute("type"), "bool");
  EXPECT_STREQ(autoremap->Attribute("default"), "false");
  const auto* was_updated = model(doc, "WasEntryUpdated");
  ASSERT_NE(was_updated, nullptr);
  EXPECT_STREQ(was_updated->Name(), "Action");
}

TEST(TreeNodesModel, CustomPortTypesAreReadable) {
  BehaviorTreeFactory f;
  f.registerSimpleAction("GoTo", [](TreeNode&) { return NodeStatus::SUCCESS; },
                         {InputPort<testns::Pose>("goal"), InputPort<double>("speed"),
                          OutputPort<std::string>("result"), InputPort("hint")});
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.Parse(writeTreeNodesModelXML(f, false).c_str()), tinyxml2::XML_SUCCESS);
  const auto* go_to = model(doc, "GoTo");
  ASSERT_NE(go_to, nullptr);
  EXPECT_EQ(model(doc, "Sequence"), nullptr) << "built-ins left out";
  std::map<std::string, std::string> types;
  for (auto* p = go_to->FirstChildElement(); p; p = p->NextSiblingElement())
    types[p->Attribute("name")] = p->Attribute("type") ? p->Attribute("type") : "";
  EXPECT_EQ(types["goal"], "testns::Pose");
  EXPECT_EQ(types["speed"], "double");
  EXPECT_EQ(types["result"], "std::string");
  EXPECT_EQ(types["hint"], "BT::AnyTypeAllowed");
}
