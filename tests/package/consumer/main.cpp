// Thesis case 2 from an installed Airet: which actions pick CerealBox1 with Tiago2, and their E.
#include <cstdio>
#include <filesystem>

#include <airet/knowledge/knowledge_base.hpp>
#include <airet/reasoner/reasoner.hpp>

int main() {
  const std::filesystem::path data = AIRET_DATA;
  auto kb = airet::knowledge::KnowledgeBase::load({data / "ontology/airet.ttl",
                                                   data / "ontology/airet-constraints.ttl",
                                                   data / "worlds/airlab"});
  airet::reasoner::Reasoner reasoner(kb);
  const auto answer =
      reasoner.reason({"Tiago2", airet::reasoner::Task::pick, "CerealBox1", {}, {}});
  for (const auto& a : answer.actions)
    std::printf("%s %s E=%.4f\n", a.id.c_str(), a.action_type.c_str(), a.prior);
  return answer.actions.empty() ? 1 : 0;
}
