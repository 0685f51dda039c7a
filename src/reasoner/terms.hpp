#pragma once
// The ontology terms the reasoner reads, interned once per knowledge base.
#include <string>
#include <string_view>

#include "airet/knowledge/knowledge_base.hpp"
#include "airet/knowledge/vocabulary.hpp"

namespace airet::reasoner::detail {

using knowledge::TermId;

struct Terms {
  explicit Terms(knowledge::KnowledgeBase& kb);

  TermId rdf_type, owl_class;
  // structure and health
  TermId robot_class, tiago_class, product_class, place_class, shelf_class, table_class,
      basket_class, gripper_class;
  TermId has_part, has_arm, has_gripper, has_mobile_base, side, has_health, failed, out_of_service;
  // actions and priors
  TermId pick_action, place_action, move_action, action_of, uses_arm, uses_gripper, depends_on,
      for_gripper_type, for_product_shape;
  TermId prior_over_plans, has_prior_over_plans, prior_of, value_prior_plan, failed_prior_plan,
      learned_successes, learned_failures;
  // constraints
  TermId hard_constraint, applies_to_action_type, quantity_role, quantity_property, limit_role,
      limit_property, comparator;
  TermId object_role, gripper_role, arm_role, target_role, robot_role, base_role;
  TermId at_most, at_least, less_than, greater_than;
  // constraint forms beyond one comparison (docs/reasoner.md §3)
  TermId quantity_combination, smallest_value, largest_value;
  TermId member_role, member_property, set_role, set_property, allowed_value, when_absent,
      satisfied;
  TermId slot_property, occupancy_property, fit_dimension, slot_class, has_slot;
  // scoped component requirements
  TermId component_requirement, requires_component, within_role;
};

}  // namespace airet::reasoner::detail
