// Ready-made domains. They are plain data; an agent builds its own Domain the same way.
#include "airet/inference/action_selection.hpp"

namespace airet::inference {

Domain baseline_tiago_domain(bool side_effects, bool single_arm) {
  Domain d;
  d.predicates = {"isHolding", "isReachable", "isAt", "isSpotEmpty", "isPlacedAt"};
  ActionTemplate idle{"idle", {}, {}, {}, 1.01};
  ActionTemplate pick{"pick", {}, {{"isReachable", true, {}}}, {{"isHolding", true, {}}}, 1.0};
  ActionTemplate place_on_plate{"placeOnPlate", {}, {}, {{"isHolding", false, {}}}, 1.0};
  ActionTemplate move_mpc{"moveMPC", {}, {}, {{"isReachable", true, {}}}, 1.0};
  ActionTemplate move_base{"moveBase", {}, {}, {{"isAt", true, {}}}, 1.0};
  ActionTemplate push{"push", {}, {}, {{"isSpotEmpty", true, {}}}, 1.0};
  ActionTemplate place{"place",
                       {},
                       {{"isSpotEmpty", true, {}}, {"isHolding", true, {}}},
                       {{"isPlacedAt", true, {}}},
                       1.0};
  if (single_arm) push.preconditions.push_back({"isHolding", false, {}});
  if (side_effects) {
    place.effects.push_back({"isHolding", false, {}});
    move_base.effects.push_back({"isReachable", false, {}});
  }
  d.actions = {idle, pick, place_on_plate, move_mpc, move_base, push, place};
  return d;
}

Domain baseline_matlab_domain() {
  Domain d;
  d.predicates = {"isHolding", "isReachable", "isAt"};
  d.actions = {
      {"idle", {}, {}, {}, 1.01},
      {"pick",
       {},
       {{"isReachable", true, {}}, {"isHolding", false, {}}},
       {{"isHolding", true, {}}},
       1.0},
      {"place", {}, {}, {{"isHolding", false, {}}}, 1.0},
      {"moveMPC", {}, {}, {{"isReachable", true, {}}}, 1.0},
      {"moveBase", {}, {}, {{"isAt", true, {}}}, 1.0},
  };
  return d;
}

Domain thesis_pick_domain() {
  Domain d;
  d.predicates = {"isHolding", "isReachable"};
  d.actions = {
      {"idle", {}, {}, {}, 1.0},
      {"pickLeft", {{"arm", "left"}}, {{"isReachable", true, {}}}, {{"isHolding", true, {}}}, 1.0},
      {"pickRight",
       {{"arm", "right"}},
       {{"isReachable", true, {}}},
       {{"isHolding", true, {}}},
       1.0},
      {"place", {}, {{"isHolding", true, {}}}, {{"isHolding", false, {}}}, 1.0},
  };
  return d;
}

}  // namespace airet::inference
