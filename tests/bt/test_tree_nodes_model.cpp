// TreeNodesModel as BT.CPP writes it for Groot2: the SubTree model with _autoremap,
// WasEntryUpdated as an Action, readable type names for custom port types.
#include <gtest/gtest.h>
#include <tinyxml2.h>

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
}  // namespace

TEST(TreeNodesModel, BuiltinsAsBehaviorTreeCppWritesThem) {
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
                         {InputPort<testns::Pose>("goal")});
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.Parse(writeTreeNodesModelXML(f, false).c_str()), tinyxml2::XML_SUCCESS);
  const auto* go_to = model(doc, "GoTo");
  ASSERT_NE(go_to, nullptr);
  EXPECT_STREQ(go_to->FirstChildElement("input_port")->Attribute("type"), "testns::Pose");
}
