#pragma once
// Airet's own rules about a store, checked before any query so that a mistake is reported where
// it was written (FILE:LINE) instead of turning into a wrong E later. The knowledge room checks
// RDF and OWL only; every rule that knows what a gripper, a product or a prior node is lives
// here, stated once, and `airet kb check` / `kb set` run it (docs/reasoner.md, "Model checks").
//
// The checks (Diagnostic::check):
//   "dimension"    a quantity (width, height, depth, mass, grip and payload limits) that is
//                  negative or not finite; a product without width, height and depth; a gripper
//                  without the grip width its type needs
//   "datatype"     a quantity whose value is not a number
//   "prior-range"  airet:valuePriorPlan / airet:failedPriorPlan outside [0, 1]
//   "prior-cycle"  a cycle in airet:hasPriorOverPlans
//   "prior-node"   a prior node that nothing describes (no value, no sub-factors)
//   "action-type"  an action individual whose type is for another gripper type
//                  (airet:forGripperType), whose type names a product shape that is not a
//                  product class, that has two action types for different grippers or shapes,
//                  whose gripper is not on its arm, or whose arm is not the robot's
//   "prior-side"   an action whose prior nodes describe an arm or gripper it does not use
#include <vector>

#include "airet/knowledge/diagnostic.hpp"
#include "airet/knowledge/knowledge_base.hpp"

namespace airet::reasoner {

// Every violation of the rules above in the asserted facts of `kb`, sorted by file and line.
[[nodiscard]] std::vector<knowledge::Diagnostic> check_model(const knowledge::KnowledgeBase& kb);

// What `airet kb check` reports without a DL reasoner, and what an update may not add to (kb set,
// airetd): the knowledge room's RDF/OWL checks plus check_model(), sorted by file and line.
[[nodiscard]] std::vector<knowledge::Diagnostic> check_store(const knowledge::KnowledgeBase& kb);

}  // namespace airet::reasoner
