#pragma once
// Evaluating one candidate action: action type, components, hard constraints, network, prior.
#include <string>
#include <vector>

#include "airet/reasoner/reasoner.hpp"
#include "terms.hpp"

namespace airet::reasoner::detail {

// A hard constraint individual, read once per knowledge version.
struct Constraint {
  TermId id = knowledge::kNoTerm;
  std::string name;  // local name
  std::string kind;  // most specific constraint class
  std::vector<TermId> applies_to;
  TermId quantity_role = knowledge::kNoTerm, quantity_property = knowledge::kNoTerm;
  TermId limit_role = knowledge::kNoTerm, limit_property = knowledge::kNoTerm;
  TermId comparator = knowledge::kNoTerm;
};

// Reads every airet:HardConstraint individual, sorted by local name. Throws KnowledgeError (with
// the file and line of the constraint) when one is incomplete.
std::vector<Constraint> read_constraints(const knowledge::KnowledgeBase& kb, const Terms& terms);

struct Candidate {
  Task task = Task::Pick;
  TermId robot = knowledge::kNoTerm;
  TermId arm = knowledge::kNoTerm;
  TermId gripper = knowledge::kNoTerm;
  TermId base = knowledge::kNoTerm;
  TermId object = knowledge::kNoTerm;
  TermId target = knowledge::kNoTerm;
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

struct Context {
  const knowledge::KnowledgeBase& kb;
  const Terms& terms;
  const Options& options;
  const std::vector<Constraint>& constraints;
};

// The candidate actions of a task for a robot, in output order (arms and grippers by local name).
std::vector<Candidate> candidates(const Context& context, Task task, TermId robot, TermId object,
                                  TermId target);

Evaluation evaluate(const Context& context, const Candidate& candidate,
                    const std::vector<NodeEvidence>& evidence);

// The value a prior node takes now: its valuePriorPlan (1 when absent: a pure grouping node), the
// failed value when its component is failed, the Beta posterior mean when learning is on.
double node_value(const Context& context, TermId node);

}  // namespace airet::reasoner::detail
