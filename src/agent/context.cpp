#include "airet/agent/context.hpp"

namespace airet::agent {

nlohmann::ordered_json to_json(const ExecutedAction& a) {
  nlohmann::ordered_json j = {{"task", to_string(a.task)},
                              {"action", a.id},
                              {"side", a.side},
                              {"arm", a.arm},
                              {"gripper", a.gripper},
                              {"gripper_type", a.gripper_type},
                              {"object", a.object},
                              {"target", a.target},
                              {"outcome", to_string(a.outcome)},
                              {"cause", a.cause},
                              {"started_at", a.started_at},
                              {"ended_at", a.ended_at}};
  return j;
}

nlohmann::ordered_json to_json(const Event& e) {
  return {{"time", e.time}, {"kind", to_string(e.kind)}, {"message", e.message}, {"data", e.data}};
}

void MissionLog::add(Event event) {
  if (on_event) on_event(event);
  if (keep_events_) events_.push_back(std::move(event));
}

void MissionLog::add_action(ExecutedAction action) {
  actions_.push_back(std::move(action));
}

}  // namespace airet::agent
