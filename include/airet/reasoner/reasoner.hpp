#pragma once
// The Airet reasoner (thesis §4-5, Algorithms 2-3): for [robot individual; task; object; target]
// it lists the candidate actions (one per usable arm × end-effector, or per mobile base for a
// move, plus staying idle), checks the hard constraints the ontology declares, and computes the
// prior over plans E of each action exactly from the Bayesian network of airet:PriorOverPlans
// nodes. docs/reasoner.md describes the model, the JSON and the command line.
//
// Thread safety: none; one Reasoner per KnowledgeBase, used from one thread.
#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "airet/error.hpp"
#include "airet/knowledge/knowledge_base.hpp"
#include "airet/vocabulary.hpp"

namespace airet::reasoner {

// A query's task: pick, place or move (the shared vocabulary; idle is no query).
using Task = airet::Task;
using airet::to_string;
[[nodiscard]] std::optional<Task> parse_task(std::string_view text);  // "pick" | "place" | "move"

// A component observed working or failed, conditioning the network as hard evidence (beyond the
// health facts already in the knowledge base).
struct Observation {
  std::string component;  // a part or a prior node, by name
  bool works = false;
};

struct Query {
  std::string robot;  // robot individual: local name, prefixed name or full IRI
  Task task = Task::pick;
  std::string object;                 // pick/place: the product; move: the destination
  std::optional<std::string> target;  // place: where the product goes
  std::vector<Observation> evidence;
};

// A hard constraint that an action breaks, or cannot be decided (missing non-empty).
struct Violation {
  std::string constraint;  // the constraint individual's local name
  std::string kind;        // its most specific constraint class, e.g. "MaxGripWidth"
  std::string subject;     // the participant whose quantity is compared
  std::optional<double> value;
  std::optional<double> limit;
  std::string message;
  std::string missing;  // prefixed name of the property that is absent, e.g. "airet:height"
};

// One node of the action's network, each shared node listed once.
struct Factor {
  std::string node;    // the component it is the prior of, else the prior node's name
  double value = 0;    // P(works | its sub-factors work) as used (after faults and learning)
  std::string parent;  // the first node (or the action) that depends on it
};

// An arm and its gripper, as the knowledge states them (all empty for what no arm does: a move,
// idle). The agent's picture of the robot is a list of them (agent::RobotConfiguration).
struct ArmDescription {
  std::string arm;           // the arm individual's local name
  std::string side;          // "left" | "right" | ""
  std::string gripper;       // the gripper individual's local name
  std::string gripper_type;  // the gripper's most specific Gripper class, e.g. "VacuumGripper"
};

// What an action is, stated once: the reasoner's answer (Action), a candidate the agent decides
// over (agent::CandidateAction) and a line of the mission log (agent::ExecutedAction) extend it,
// and whatever passes an action on copies the description as a whole.
struct ActionDescription : ArmDescription {
  std::string id;           // the action individual's local name; empty when no action type fits
  std::string action_type;  // e.g. "PickVacBox"; empty when no action type fits
};

struct Action : ActionDescription {
  bool feasible = false;   // every constraint decided and satisfied
  bool decidable = true;   // false: a constraint lacked a property (see violations[].missing)
  double prior = 0;        // exactly what the engine receives: E, or infeasible_prior
  double reliability = 0;  // E from the network alone, whatever the constraints say
  std::vector<Violation> violations;
  std::vector<Factor> factors;
};

struct Answer {
  Query query;  // names as local names
  std::vector<Action> actions;
  double idle_prior = 1.0;
  double elapsed_us = 0;
};

struct Options {
  // Prior of an infeasible (or undecidable) action. The engine takes ln E, so not 0: 1e-16 is the
  // engine's own log guard, so an infeasible action is exactly as unlikely as the engine can say.
  double infeasible_prior = 1e-16;
  double idle_prior = 1.0;
  // Value of a prior node whose component is failed and which states no airet:failedPriorPlan.
  double default_failed_prior = 0.03;
  // Learning from outcomes (record_outcome); off by default so that case studies reproduce.
  bool learning = false;
  // Beta prior strength in pseudo-outcomes: the ontology value weighs as much as this many trials.
  double learning_strength = 20.0;
};

// Bad query: an unknown or wrongly typed name. what() names it and lists the closest names.
class QueryError : public airet::Error {
 public:
  QueryError(const std::string& message, std::string name, std::vector<std::string> suggestions);
  [[nodiscard]] const std::string& name() const { return name_; }
  [[nodiscard]] const std::vector<std::string>& suggestions() const { return suggestions_; }

 private:
  std::string name_;
  std::vector<std::string> suggestions_;
};

class Reasoner {
 public:
  explicit Reasoner(knowledge::KnowledgeBase& kb, Options options = {});
  ~Reasoner();
  Reasoner(const Reasoner&) = delete;
  Reasoner& operator=(const Reasoner&) = delete;

  // Throws QueryError for unknown names, knowledge::KnowledgeError for malformed knowledge (a prior
  // outside [0, 1], a cycle among prior nodes, naming it). Answers are cached and only the actions
  // whose knowledge changed since (knowledge change notifications) are recomputed.
  [[nodiscard]] Answer reason(const Query& query);

  // A fault report (as fault detection sends): asserts `component airet:hasHealth airet:Failed`
  // through the knowledge room (journalled when the knowledge base has a journal). The prior
  // nodes of the component then take their airet:failedPriorPlan (default 0.03); a failed part an
  // action needs that has no prior node makes the action infeasible.
  void report_fault(std::string_view component);
  // The component is known out of service (taken out for maintenance, switched off, confirmed
  // broken): `airet:hasHealth airet:OutOfService`. Unlike a fault report, every action that needs
  // it is infeasible, whatever its prior node says.
  void report_out_of_service(std::string_view component);
  // The component works again: `airet:hasHealth airet:Healthy`.
  void report_repair(std::string_view component);

  // The outcome of executing an action (id as in Answer). With learning on, every factor of the
  // action's network updates its Beta posterior (success: each worked; failure: expected blame,
  // see bayes::failure_responsibilities), stored as airet:learnedSuccesses/learnedFailures on the
  // prior nodes through the knowledge room. Returns false (and changes nothing) with learning off.
  bool record_outcome(std::string_view action_id, bool success);

  // Forgets every cached answer (each candidate is evaluated again). Updates through the knowledge
  // room's update API are noticed by themselves (change notifications); loading more files into a
  // live knowledge base is not notified, so call this after KnowledgeBase::load_paths / load_text.
  // The phases read from the knowledge (constraints, requirements, action types, network shapes,
  // component phases; docs/reasoner.md §5) are read again only when the knowledge may differ from
  // what they read: another version than notified, or another file parsed since.
  void invalidate();

  // How many candidate actions have been evaluated so far (cache misses): lets callers and tests
  // see that a change recomputes only the actions that depend on it.
  [[nodiscard]] std::uint64_t evaluations() const;

  // The knowledge base it reasons over (for callers that keep it up to date, e.g. the agent).
  [[nodiscard]] knowledge::KnowledgeBase& knowledge() const;

  [[nodiscard]] const Options& options() const;
  void set_options(const Options& options);  // clears the cache and every phase

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The `airet reason --json` document of ARCHITECTURE.md, keys in its order (deterministic: the
// same answer gives the same bytes with dump()). with_timing=false writes elapsed_us as 0, for
// byte-for-byte comparisons.
[[nodiscard]] nlohmann::ordered_json to_json(const Answer& answer, bool with_timing = true);
// A readable table: action, feasible, prior, why.
[[nodiscard]] std::string to_table(const Answer& answer);

}  // namespace airet::reasoner
