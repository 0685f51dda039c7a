#pragma once
// The AIR-lab store as the reasoner tests load it: the TBox, the constraints and the store ABox.
#include <filesystem>
#include <string>
#include <vector>

#include "airet/knowledge/knowledge.hpp"
#include "airet/reasoner/reasoner.hpp"
#include "support/run_cli.hpp"

namespace airet::testing {

inline std::vector<std::filesystem::path> airlab_paths() {
  return {source_path("ontology"), source_path("worlds/airlab")};
}

inline knowledge::KnowledgeBase load_airlab() {
  return knowledge::KnowledgeBase::load(airlab_paths());
}

inline reasoner::Query pick(const std::string& robot, const std::string& object) {
  reasoner::Query q;
  q.robot = robot;
  q.task = reasoner::Task::pick;
  q.object = object;
  return q;
}

// By value: callers often pass a temporary answer.
inline reasoner::Action action_on(const reasoner::Answer& answer, const std::string& side) {
  for (const auto& a : answer.actions)
    if (a.side == side) return a;
  throw std::runtime_error("no action on side " + side);
}

inline std::string airet_iri(const std::string& local) {
  return std::string(knowledge::vocab::airet) + local;
}
inline std::string lab_iri(const std::string& local) {
  return std::string(knowledge::vocab::lab) + local;
}

}  // namespace airet::testing
