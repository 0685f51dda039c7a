#pragma once
// Does the robot's knowledge of a store agree with the simulator's truth for it? A product wider
// in the world than in the knowledge passes the reasoner's width check and is then tipped; this
// comparison lists such disagreements before a run (`airet sim check WORLD --kb …`):
// products (shape, width, height, depth, mass, material), robots and their arms (side, gripper,
// gripper type, grip limits and payloads, the materials a vacuum cup seals on), places and their
// slots (size, what stands in them), components, and names known on one side only.
#include <string>
#include <vector>

#include "airet/knowledge/knowledge_base.hpp"
#include "airet/sim/world.hpp"

namespace airet::harness {

struct Disagreement {
  std::string subject;    // the individual, by local name
  std::string property;   // e.g. "airet:width", or "name" when one side does not know it
  std::string world;      // the simulator's value ("" when absent)
  std::string knowledge;  // the robot's value ("" when absent)
  std::string file;       // where the knowledge states it (empty when it does not)
  int line = 0;
  [[nodiscard]] std::string to_string()
      const;  // "FILE:LINE: SUBJECT PROPERTY: knowledge …, world …"
};

// Every disagreement, in the order of the world file's sections.
[[nodiscard]] std::vector<Disagreement> compare_with_knowledge(const sim::World& world,
                                                               const knowledge::KnowledgeBase& kb);

}  // namespace airet::harness
