#pragma once
// Node types that rooms other than bt add to behaviour trees (the agent's Reason, DesiredState,
// …), so that `airet bt check` and `airet bt nodes` know them. A room's add_*_commands() adds its
// registration function before the command line is parsed.
#include <functional>
#include <vector>

#include "airet/bt/factory.hpp"

namespace airet::app {

using NodeRegistration = std::function<void(bt::BehaviorTreeFactory&)>;

inline std::vector<NodeRegistration>& node_palette() {
  static std::vector<NodeRegistration> registrations;
  return registrations;
}

inline void register_palette(bt::BehaviorTreeFactory& factory) {
  for (const auto& add : node_palette()) add(factory);
}

}  // namespace airet::app
