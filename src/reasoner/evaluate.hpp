#pragma once
// Evaluating one candidate action: action type, components, hard constraints, network, prior.
#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <unordered_map>
#include <vector>

#include "airet/reasoner/reasoner.hpp"
#include "terms.hpp"

namespace airet::reasoner::detail {

// How a hard constraint individual is evaluated; chosen by the description properties it states
// (docs/reasoner.md §3).
enum class ConstraintForm : std::uint8_t {
  Compare,     // quantity COMPARATOR limit (airet:quantityProperty, airet:limitProperty)
  Membership,  // every airet:memberProperty value is in a set (airet:setProperty, allowedValue)
  FreeSlot,    // some free slot of the target fits on every airet:fitDimension
};

// A hard constraint individual, read once per knowledge version.
struct Constraint {
  TermId id = knowledge::kNoTerm;
  std::string name;  // local name
  std::string kind;  // most specific constraint class
  ConstraintForm form = ConstraintForm::Compare;
  std::vector<TermId> applies_to;
  // Compare (and FreeSlot: quantity_role = whose dimensions, limit_role = the target)
  TermId quantity_role = knowledge::kNoTerm;
  std::vector<TermId> quantity_properties;  // several: combined by `combination`
  TermId combination = knowledge::kNoTerm;  // airet:SmallestValue | LargestValue
  TermId limit_role = knowledge::kNoTerm, limit_property = knowledge::kNoTerm;
  TermId comparator = knowledge::kNoTerm;
  // Membership
  TermId member_role = knowledge::kNoTerm, member_property = knowledge::kNoTerm;
  TermId set_role = knowledge::kNoTerm, set_property = knowledge::kNoTerm;
  std::vector<TermId> allowed;    // individuals (or classes) always in the set
  bool absent_satisfied = false;  // airet:whenAbsent airet:Satisfied: no member value is fine
  // FreeSlot
  TermId slot_property = knowledge::kNoTerm, occupancy_property = knowledge::kNoTerm;
  std::vector<TermId> fit_dimensions;
};

// Reads every airet:HardConstraint individual, sorted by local name. Throws KnowledgeError (with
// the file and line of the constraint) when one is incomplete.
std::vector<Constraint> read_constraints(const knowledge::KnowledgeBase& kb, const Terms& terms);

// A component an action type needs, and within which participant it must be found.
struct Requirement {
  TermId id = knowledge::kNoTerm;
  std::string name;
  std::vector<TermId> applies_to;
  TermId component_class = knowledge::kNoTerm;
  TermId within_role = knowledge::kNoTerm;  // airet:ArmRole, GripperRole, RobotRole, BaseRole
};

// Every airet:ComponentRequirement individual, sorted by local name.
std::vector<Requirement> read_requirements(const knowledge::KnowledgeBase& kb, const Terms& terms);

struct Candidate {
  Task task = Task::pick;
  TermId robot = knowledge::kNoTerm;
  TermId arm = knowledge::kNoTerm;
  TermId gripper = knowledge::kNoTerm;
  TermId base = knowledge::kNoTerm;
  TermId object = knowledge::kNoTerm;
  TermId target = knowledge::kNoTerm;
  // Read from types and the type rules only (a change to either is structural: the candidates are
  // made again), so candidates() reads them once instead of every evaluation.
  TermId gripper_type = knowledge::kNoTerm;  // the gripper's most specific class under Gripper
  TermId chosen_type = knowledge::kNoTerm;   // the action type that fits gripper and product
  bool type_annotated = false;               // some type rule is for this task
};

// Hard evidence on prior nodes: the node's variable observed works / fails.
struct NodeEvidence {
  TermId node = knowledge::kNoTerm;
  bool works = false;
};

struct Evaluation {
  Action action;
  TermId individual = knowledge::kNoTerm;  // the action individual, if the ontology has one
  std::vector<TermId> nodes;               // prior nodes of the network, in factor order
  std::vector<double> values;              // their values as used
  std::vector<TermId> depends_on;          // subjects whose change invalidates this evaluation
};

// An annotated action type: the gripper types and product shapes it is for.
struct TypeRule {
  TermId type = knowledge::kNoTerm;
  TermId root = knowledge::kNoTerm;  // airet:PickAction, PlaceAction or MoveAction
  std::vector<TermId> grippers, shapes;
};

// Every annotated subclass of the three task classes, by task and local name.
std::vector<TypeRule> read_type_rules(const knowledge::KnowledgeBase& kb, const Terms& terms);

// The constraints and requirements that apply to one action type, found once per knowledge
// version (is_subclass_of per constraint and type on every evaluation was a third of its cost).
struct Applicable {
  std::vector<const Constraint*> constraints;
  std::vector<const Requirement*> requirements;
  // Robot-wide requirements: airet:dependsOn annotations on the type and its superclasses, by name.
  std::vector<TermId> robot_wide;
};
using ApplicableCache = std::unordered_map<TermId, Applicable>;

// The shape of an action's network (no evidence): its nodes depth first with sub-factors by name,
// each node's component (airet:priorOf) and factor name. It reads only facts about its nodes, so
// the reasoner keeps it until a change notification names one of them (or the structure phase is
// read again); the values are read on every evaluation.
struct NetworkShape {
  std::vector<TermId> nodes;
  std::vector<int> first_parent;           // index of the first node that reached it, -1: a root
  std::vector<std::vector<int>> children;  // sub-factors, as node indices
  std::vector<int> root_index;
  std::vector<TermId> of;          // airet:priorOf of each node, kNoTerm: none
  std::vector<std::string> names;  // factor names
  std::size_t action_nodes = 0;    // nodes of the action's own network (the rest: evidence)
  bool ok = true;
  std::string error;  // !ok: why it cannot be evaluated (a cycle), naming FILE:LINE
};
using NetworkCache = std::map<std::vector<TermId>, NetworkShape>;

// The component phase of one candidate (Algorithm 3's "present, in its scope"): the violations it
// finds and the parts the action uses. It reads the participants' parts, the parts' types and the
// action individual's airet:dependsOn values, never health (checked on every evaluation), so the
// reasoner keeps it until a change to one of `reads` touches a type, a part or a dependency.
struct ComponentCheck {
  std::vector<Violation> violations;
  std::vector<TermId> used;
  std::vector<TermId> reads;  // sorted
};
// Key: robot, arm, gripper, base, action individual, action type.
using ComponentCache = std::map<std::array<TermId, 6>, ComponentCheck>;

struct Context {
  const knowledge::KnowledgeBase& kb;
  const Terms& terms;
  const Options& options;
  const std::vector<Constraint>& constraints;
  const std::vector<Requirement>& requirements;
  const std::vector<TypeRule>& type_rules;
  ApplicableCache& applicable;           // cleared whenever the constraints are read again
  NetworkCache* networks = nullptr;      // shapes by roots; nullptr: not kept
  ComponentCache* components = nullptr;  // component phases; nullptr: not kept
};

// The participants of a candidate action by role (kNoTerm: none in this action).
struct Participants {
  TermId object = knowledge::kNoTerm, gripper = knowledge::kNoTerm, arm = knowledge::kNoTerm,
         target = knowledge::kNoTerm, robot = knowledge::kNoTerm, base = knowledge::kNoTerm;
  [[nodiscard]] TermId of(const Terms& terms, TermId role) const;
};

// Evaluates one constraint (skipped when a role it names has no participant); appends
// violations to `action` and clears action.decidable when a fact it needs is absent.
void check_constraint(const Context& context, const Constraint& constraint,
                      const Participants& participants, Action& action);

// The candidate actions of a task for a robot, in output order (arms and grippers by local name).
std::vector<Candidate> candidates(const Context& context, Task task, TermId robot, TermId object,
                                  TermId target);

Evaluation evaluate(const Context& context, const Candidate& candidate,
                    const std::vector<NodeEvidence>& evidence);

// The value a prior node takes now: its valuePriorPlan (1 when absent: a pure grouping node), the
// failed value when its component is failed, the Beta posterior mean when learning is on.
double node_value(const Context& context, TermId node);

}  // namespace airet::reasoner::detail
