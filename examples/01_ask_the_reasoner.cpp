// Example 01 — ask the Airet reasoner which actions a robot can take for a task, and how much it
// trusts each (the prior over plans E the active-inference engine receives).
//
//   ./01_ask_the_reasoner [DATA_DIR]     (DATA_DIR: the repository or <prefix>/share/airet)
#include <cstdio>
#include <filesystem>

#include "airet/knowledge/knowledge_base.hpp"
#include "airet/reasoner/reasoner.hpp"

int main(int argc, char** argv) {
  const std::filesystem::path data = argc > 1 ? argv[1] : ".";

  // 1. Load the knowledge: the Airet ontology (TBox) and a store with its robots (ABox).
  //    Folders load every Turtle/RDF file in them; entailment is materialised once.
  auto kb = airet::knowledge::KnowledgeBase::load({data / "ontology/airet.ttl",
                                                   data / "ontology/airet-constraints.ttl",
                                                   data / "worlds/airlab"});

  // 2. A reasoner over it. It caches answers and recomputes only what an update changes.
  airet::reasoner::Reasoner reasoner(kb);

  // 3. The query of thesis case 2: Tiago2 picks the 0.20 m wide cereal box.
  airet::reasoner::Query query;
  query.robot = "Tiago2";
  query.task = airet::reasoner::Task::pick;
  query.object = "CerealBox1";
  const auto answer = reasoner.reason(query);

  // 4. One candidate per usable arm × gripper; infeasible ones say which constraint they break.
  for (const auto& action : answer.actions) {
    std::printf("%-28s %-5s %-20s E = %.4f%s%s\n", action.id.c_str(), action.side.c_str(),
                action.gripper_type.c_str(), action.prior, action.feasible ? "" : "  infeasible: ",
                action.violations.empty() ? "" : action.violations.front().message.c_str());
  }
  std::printf("idle E = %.2f\n", answer.idle_prior);
  return 0;
}
