// Unnamed SubTrees get BT.CPP's _fullpath ID::uid, unique per instance, on the <SubTree> element
// and on its <BehaviorTree> in the tree XML that Groot2 receives and that .btlog files start with.
#include <gtest/gtest.h>
#include <tinyxml2.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>

#include "airet/bt/factory.hpp"
#include "airet/bt/loggers.hpp"

using namespace airet::bt;

namespace {
const char* kTree =
    "<root BTCPP_format=\"4\" main_tree_to_execute=\"Main\">"
    "<BehaviorTree ID=\"Inner\"><AlwaysSuccess/></BehaviorTree>"
    "<BehaviorTree ID=\"Main\"><Sequence><SubTree ID=\"Inner\"/><SubTree ID=\"Inner\"/>"
    "<SubTree ID=\"Inner\" name=\"named\"/></Sequence></BehaviorTree></root>";
}

TEST(SubtreeFullpath, UnnamedSubTreesGetIdAndUid) {
  BehaviorTreeFactory f;
  auto tree = f.createTreeFromText(kTree);
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.Parse(writeTreeToXML(tree, true, true).c_str()), tinyxml2::XML_SUCCESS);
  std::vector<std::string> element_paths, tree_paths;
  for (auto* bt = doc.RootElement()->FirstChildElement("BehaviorTree"); bt;
       bt = bt->NextSiblingElement("BehaviorTree")) {
    tree_paths.push_back(bt->Attribute("_fullpath"));
    if (std::string(bt->Attribute("ID")) != "Main") continue;
    for (auto* s = bt->FirstChildElement("Sequence")->FirstChildElement("SubTree"); s;
         s = s->NextSiblingElement("SubTree"))
      element_paths.push_back(s->Attribute("_fullpath"));
  }
  // Sequence 1, SubTree 2 (its child 3), SubTree 4 (5), SubTree "named" 6 (7).
  EXPECT_EQ(element_paths, (std::vector<std::string>{"Inner::2", "Inner::4", "named"}));
  EXPECT_EQ(tree_paths, (std::vector<std::string>{"", "Inner::2", "Inner::4", "named"}));
  // Nodes inside the subtrees are under those paths.
  EXPECT_EQ(tree.nodeByUID(3)->fullPath(), "Inner::2/AlwaysSuccess");
}

TEST(SubtreeFullpath, BtlogHeaderCarriesThem) {
  BehaviorTreeFactory f;
  auto tree = f.createTreeFromText(kTree);
  const auto path = std::filesystem::temp_directory_path() /
                    ("airet-bt-fullpath-" + std::to_string(::getpid()) + ".btlog");
  {
    FileLogger2 logger(tree, path);
    tree.tickOnce();
  }
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::filesystem::remove(path);
  EXPECT_NE(bytes.find("<SubTree ID=\"Inner\" _uid=\"4\" _fullpath=\"Inner::4\""),
            std::string::npos);
}
