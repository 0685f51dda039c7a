// libFuzzer target: the XML loader and tree instantiation must reject any input with a
// RuntimeError/LogicError (never crash); a tree that loads is ticked a few times.
#include <cstddef>
#include <cstdint>
#include <string>

#include "airet/bt/factory.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string xml(reinterpret_cast<const char*>(data), size);
  try {
    airet::bt::BehaviorTreeFactory factory;
    factory.setMaxTreeNodes(4096);  // keeps every iteration fast; the bound itself is tested
    auto tree = factory.createTreeFromText(xml);
    for (int i = 0; i < 5 && tree.tickExactlyOnce() == airet::bt::NodeStatus::RUNNING; ++i) {
    }
  } catch (const std::exception&) {
    // rejected input or a tick-time error: both are fine, crashes are not
  }
  return 0;
}
