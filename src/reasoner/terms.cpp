#include "terms.hpp"

namespace airet::reasoner::detail {

namespace {

TermId term(knowledge::KnowledgeBase& kb, std::string_view ns, std::string_view local) {
  std::string iri(ns);
  iri += local;
  return kb.iri(iri);
}

}  // namespace

Terms::Terms(knowledge::KnowledgeBase& kb) {
  namespace v = knowledge::vocab;
  auto airet = [&](std::string_view local) { return term(kb, v::airet, local); };
  rdf_type = term(kb, v::rdf, "type");
  owl_class = term(kb, v::owl, "Class");
  robot_class = term(kb, v::cora, "Robot");
  tiago_class = airet("TIAGoPlusPlus");
  product_class = airet("Product");
  place_class = airet("Place");
  shelf_class = airet("Shelf");
  table_class = airet("Table");
  basket_class = airet("Basket");
  gripper_class = airet("Gripper");
  has_part = airet("hasPart");
  has_arm = airet("hasArm");
  has_gripper = airet("hasGripper");
  has_mobile_base = airet("hasMobileBase");
  side = airet("side");
  has_health = airet("hasHealth");
  failed = airet("Failed");
  out_of_service = airet("OutOfService");
  pick_action = airet("PickAction");
  place_action = airet("PlaceAction");
  move_action = airet("MoveAction");
  action_of = airet("actionOf");
  uses_arm = airet("usesArm");
  uses_gripper = airet("usesGripper");
  depends_on = airet("dependsOn");
  for_gripper_type = airet("forGripperType");
  for_product_shape = airet("forProductShape");
  prior_over_plans = airet("PriorOverPlans");
  has_prior_over_plans = airet("hasPriorOverPlans");
  prior_of = airet("priorOf");
  value_prior_plan = airet("valuePriorPlan");
  failed_prior_plan = airet("failedPriorPlan");
  learned_successes = airet("learnedSuccesses");
  learned_failures = airet("learnedFailures");
  hard_constraint = airet("HardConstraint");
  applies_to_action_type = airet("appliesToActionType");
  quantity_role = airet("quantityRole");
  quantity_property = airet("quantityProperty");
  limit_role = airet("limitRole");
  limit_property = airet("limitProperty");
  comparator = airet("comparator");
  object_role = airet("ObjectRole");
  gripper_role = airet("GripperRole");
  arm_role = airet("ArmRole");
  target_role = airet("TargetRole");
  robot_role = airet("RobotRole");
  base_role = airet("BaseRole");
  at_most = airet("AtMost");
  at_least = airet("AtLeast");
  less_than = airet("LessThan");
  greater_than = airet("GreaterThan");
  quantity_combination = airet("quantityCombination");
  smallest_value = airet("SmallestValue");
  largest_value = airet("LargestValue");
  member_role = airet("memberRole");
  member_property = airet("memberProperty");
  set_role = airet("setRole");
  set_property = airet("setProperty");
  allowed_value = airet("allowedValue");
  when_absent = airet("whenAbsent");
  satisfied = airet("Satisfied");
  slot_property = airet("slotProperty");
  occupancy_property = airet("occupancyProperty");
  fit_dimension = airet("fitDimension");
  slot_class = airet("Slot");
  has_slot = airet("hasSlot");
  component_requirement = airet("ComponentRequirement");
  requires_component = airet("requiresComponent");
  within_role = airet("withinRole");
}

}  // namespace airet::reasoner::detail
