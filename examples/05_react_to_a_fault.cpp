// Example 05 — react to a fault report. Fault detection says a component failed; the knowledge
// is updated and the reasoner's next answer moves the robot's trust to the other arm (thesis
// case 4: the left servomotor fails, E of the left picks falls below idle's 0.37).
#include <cstdio>
#include <filesystem>

#include "airet/knowledge/knowledge_base.hpp"
#include "airet/reasoner/reasoner.hpp"

namespace {

void show(const char* when, const airet::reasoner::Answer& answer) {
  std::printf("%s\n", when);
  for (const auto& a : answer.actions)
    if (a.feasible) std::printf("  %-28s %-5s E = %.4f\n", a.id.c_str(), a.side.c_str(), a.prior);
}

}  // namespace

int main(int argc, char** argv) {
  const std::filesystem::path data = argc > 1 ? argv[1] : ".";
  auto kb = airet::knowledge::KnowledgeBase::load({data / "ontology/airet.ttl",
                                                   data / "ontology/airet-constraints.ttl",
                                                   data / "worlds/airlab"});
  airet::reasoner::Reasoner reasoner(kb);

  airet::reasoner::Query pick{"Tiago1", airet::reasoner::Task::pick, "TomatoBox1", {}, {}};
  show("before the fault:", reasoner.reason(pick));

  // What a skills::FaultSignal {"ServomotorLeftTiago1", FaultKind::failed} becomes in the agent's
  // UpdateKnowledge node: one knowledge update. Only the answers that depend on it are redone.
  reasoner.report_fault("ServomotorLeftTiago1");
  show("after ServomotorLeftTiago1 failed:", reasoner.reason(pick));

  // The repair is reported the same way.
  reasoner.report_repair("ServomotorLeftTiago1");
  show("after the repair:", reasoner.reason(pick));
  return 0;
}
