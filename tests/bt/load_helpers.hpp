#pragma once
// Loading trees from text in the tests: the message a load fails with, and a one-tree document
// laid out on known lines (for FILE:LINE checks).
#include <string>

#include "airet/bt/factory.hpp"

namespace airet::bt::testing {

// What loading `xml` with `factory` throws ("" when it loads).
inline std::string loadError(BehaviorTreeFactory& factory, const std::string& xml) {
  try {
    factory.createTreeFromText(xml);
  } catch (const RuntimeError& e) {
    return e.what();
  }
  return "";
}
inline std::string loadError(const std::string& xml) {
  BehaviorTreeFactory factory;
  return loadError(factory, xml);
}

// A document whose single tree "Main" holds `body`, which starts on line 3.
inline std::string treeOnLine3(const std::string& body) {
  return "<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"Main\">\n" + body +
         "\n</BehaviorTree>\n</root>";
}

}  // namespace airet::bt::testing
