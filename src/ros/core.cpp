// The bridge's core (C++20, no ROS): knowledge, journal and reasoner for the node.
#include "airet/ros/core.hpp"

#include <filesystem>
#include <future>
#include <mutex>
#include <optional>
#include <utility>

#include "airet/agent/agent.hpp"
#include "airet/agent/port_check.hpp"
#include "airet/agent/strategy.hpp"
#include "airet/knowledge/knowledge.hpp"
#include "airet/knowledge/update_text.hpp"
#include "airet/reasoner/model_check.hpp"
#include "airet/reasoner/reasoner.hpp"
#include "airet/skills/backend.hpp"

namespace airet::ros {

namespace {

namespace fs = std::filesystem;
namespace kn = knowledge;

// The --kb paths plus the journals beside them, as `airet reason` loads them (the knowledge
// room's load_with_journals), except the journal the node appends to (opened after).
kn::KnowledgeBase load_files(const CoreOptions& options) {
  if (options.kb.empty())
    throw airet::Error("no knowledge: give --kb PATH (or the parameter ~kb)", "parameter");
  const std::vector<fs::path> paths(options.kb.begin(), options.kb.end());
  const fs::path write_journal = update_journal(options);
  return kn::load_with_journals(
      paths, {}, {}, false,
      write_journal.empty() ? std::nullopt : std::optional<fs::path>(write_journal), false, {},
      kn::default_image_cache());
}

reasoner::Options reasoner_options(const CoreOptions& o) {
  reasoner::Options r;
  r.infeasible_prior = o.infeasible_prior;
  r.idle_prior = o.idle_prior;
  r.default_failed_prior = o.default_failed_prior;
  r.learning = o.learning;
  r.learning_strength = o.learning_strength;
  return r;
}

}  // namespace

std::string update_journal(const CoreOptions& options) {
  if (options.journal == "none") return "";
  if (!options.journal.empty()) return options.journal;
  return options.kb.empty() ? "" : kn::journal_beside(options.kb.back()).string();
}

// Loading is split so that the thread reads only: the journal the node appends to is opened
// (and replayed) by the Core that takes the knowledge, once the parameters have confirmed it.
class Preloaded {
 public:
  explicit Preloaded(const CoreOptions& options)
      : kb_paths(options.kb),
        journal(update_journal(options)),
        loading(std::async(std::launch::async, [options] { return load_files(options); })) {}

  // The knowledge when it was loaded for these options (rethrows a load error), else nullopt.
  std::optional<kn::KnowledgeBase> take(const CoreOptions& options) {
    if (options.kb != kb_paths || update_journal(options) != journal || !loading.valid())
      return std::nullopt;
    return loading.get();
  }

 private:
  std::vector<std::string> kb_paths;
  std::string journal;
  std::future<kn::KnowledgeBase> loading;
};

std::shared_ptr<Preloaded> preload(const CoreOptions& options) {
  if (options.kb.empty()) return nullptr;
  return std::make_shared<Preloaded>(options);
}

namespace {

kn::KnowledgeBase load_or_take(const CoreOptions& options, Preloaded* preloaded) {
  std::optional<kn::KnowledgeBase> kb;
  if (preloaded) kb = preloaded->take(options);
  if (!kb) kb = load_files(options);
  if (const auto j = update_journal(options); !j.empty()) kb->open_journal(j);
  return std::move(*kb);
}

}  // namespace

struct Core::Impl {
  Impl(const CoreOptions& options, Preloaded* preloaded)
      : kb(load_or_take(options, preloaded)), reasoner(kb, reasoner_options(options)) {}

  void notify(const kn::Change& change) {
    if (!callback) return;
    KnowledgeUpdate u;
    u.version = change.version;
    u.subject = std::string(kb.local_name(change.subject));
    for (const auto& [kind, t] : change.asserted)
      (kind == kn::ChangeKind::Added ? u.added : u.removed)
          .push_back(kb.display(t.predicate) + ' ' + kb.display(t.object));
    u.cause = cause;
    if (!u.added.empty() || !u.removed.empty()) callback(u);  // else only entailed facts changed
  }

  // What `kb check` reports now, computed again only after the knowledge changed.
  const std::vector<kn::Diagnostic>& checks_now() {
    if (!checks || checks_version != kb.version()) {
      checks = reasoner::check_store(kb);
      checks_version = kb.version();
    }
    return *checks;
  }

  std::recursive_mutex mutex;  // one caller at a time (core.hpp); run_if_free's `run` re-enters
  kn::KnowledgeBase kb;
  reasoner::Reasoner reasoner;
  std::function<void(const KnowledgeUpdate&)> callback;
  std::string cause;  // of the update in progress
  std::optional<std::vector<kn::Diagnostic>> checks;
  std::uint64_t checks_version = 0;
  kn::Subscription subscription;  // after kb: released first
};

Core::Core(const CoreOptions& options, std::shared_ptr<Preloaded> preloaded)
    : impl_(std::make_unique<Impl>(options, preloaded.get())) {
  impl_->subscription =
      impl_->kb.subscribe_all([impl = impl_.get()](const kn::Change& c) { impl->notify(c); });
}
Core::~Core() = default;

namespace {

reasoner::Query to_query(const ReasonQuery& q) {
  const auto task = reasoner::parse_task(q.task);
  if (!task)
    throw reasoner::QueryError("task '" + q.task + "' is not pick, place or move", q.task,
                               {"pick", "place", "move"});
  reasoner::Query query;
  query.robot = q.robot;
  query.task = *task;
  query.object = q.object;
  if (!q.target.empty()) query.target = q.target;
  for (const auto& c : q.working) query.evidence.push_back({c, true});
  for (const auto& c : q.failed) query.evidence.push_back({c, false});
  return query;
}

}  // namespace

nlohmann::ordered_json Core::reason(const ReasonQuery& q) {
  std::lock_guard lock(impl_->mutex);
  const auto answer = impl_->reasoner.reason(to_query(q));
  auto doc = reasoner::to_json(answer);
  doc["elapsed_us"] = answer.elapsed_us;  // unrounded: the node reports it
  for (std::size_t i = 0; i < answer.actions.size(); ++i)
    doc["actions"][i]["reliability"] = answer.actions[i].reliability;
  return doc;
}

ReasonAnswer Core::reason_answer(const ReasonQuery& q) {
  std::lock_guard lock(impl_->mutex);
  auto answer = impl_->reasoner.reason(to_query(q));
  ReasonAnswer out;
  out.robot = std::move(answer.query.robot);
  out.task = std::string(reasoner::to_string(answer.query.task));
  out.object = std::move(answer.query.object);
  out.target = answer.query.target.value_or("");
  out.idle_prior = answer.idle_prior;
  out.elapsed_us = answer.elapsed_us;
  out.actions.reserve(answer.actions.size());
  for (auto& a : answer.actions) {
    ReasonAction m;
    m.id = std::move(a.id);
    m.action_type = std::move(a.action_type);
    m.arm = std::move(a.arm);
    m.side = std::move(a.side);
    m.gripper = std::move(a.gripper);
    m.gripper_type = std::move(a.gripper_type);
    m.feasible = a.feasible;
    m.decidable = a.decidable;
    m.prior = a.prior;
    m.reliability = a.reliability;
    m.violations.reserve(a.violations.size());
    for (auto& v : a.violations)
      m.violations.push_back({std::move(v.constraint), std::move(v.kind), std::move(v.subject),
                              v.value.has_value(), v.limit.has_value(), v.value.value_or(0.0),
                              v.limit.value_or(0.0), std::move(v.message), std::move(v.missing)});
    m.factors.reserve(a.factors.size());
    for (auto& f : a.factors)
      m.factors.push_back({std::move(f.node), f.value, std::move(f.parent)});
    out.actions.push_back(std::move(m));
  }
  return out;
}

bool Core::run_if_free(const std::function<void()>& run) {
  std::unique_lock lock(impl_->mutex, std::try_to_lock);
  if (!lock.owns_lock()) return false;
  run();
  return true;
}

std::uint64_t Core::report_fault(const std::string& component, bool out_of_service,
                                 const std::string& cause) {
  std::lock_guard lock(impl_->mutex);
  impl_->cause = cause;
  if (out_of_service)
    impl_->reasoner.report_out_of_service(component);
  else
    impl_->reasoner.report_fault(component);
  return impl_->kb.version();
}

std::uint64_t Core::report_repair(const std::string& component, const std::string& cause) {
  std::lock_guard lock(impl_->mutex);
  impl_->cause = cause;
  impl_->reasoner.report_repair(component);
  return impl_->kb.version();
}

bool Core::set(const std::string& subject, const std::string& property, const std::string& value,
               bool add, bool remove) {
  std::lock_guard lock(impl_->mutex);
  auto& master = impl_->kb;
  if (add && remove) throw airet::Error("add and remove are exclusive", "query");
  const auto apply = [&](kn::KnowledgeBase& kb) {
    const auto s = kb.require(subject);
    const auto p = kb.require(property);
    const auto v = kn::parse_value(kb, p, value);
    if (remove) {
      if (!kb.remove(s, p, v))
        throw kn::KnowledgeError(kb.display(s) + ' ' + kb.display(p) + ' ' + value +
                                 " is not an asserted fact");
    } else if (add) {
      kb.add(s, p, v);
    } else {
      kb.set(s, p, v);
    }
  };
  // `kb set`'s validation (as airetd's PUT /v1/knowledge): tried on a copy first, refused when
  // `kb check` would then report an error it does not report now; nothing is journalled then.
  const auto& before = impl_->checks_now();
  auto trial = master.copy();
  apply(trial);
  const auto refused = kn::new_errors(before, reasoner::check_store(trial));
  if (!refused.empty()) {
    std::string text = refused.front().to_string();
    if (refused.size() > 1) text += " (and " + std::to_string(refused.size() - 1) + " more)";
    throw kn::KnowledgeError(text +
                             " (the update would make `airet kb check` fail; nothing was "
                             "written)");
  }
  const auto from = master.version();
  impl_->cause = "set_knowledge";
  apply(master);
  return master.version() != from;
}

std::vector<FactText> Core::facts(const std::string& subject, const std::string& property) const {
  std::lock_guard lock(impl_->mutex);
  const auto& kb = impl_->kb;
  const auto s = kb.require(subject);
  const auto p = property.empty() ? kn::kNoTerm : kb.require(property);
  std::vector<FactText> out;
  for (const auto& f : kb.facts_about(s)) {
    if (p != kn::kNoTerm && f.triple.predicate != p) continue;
    out.push_back({kb.display(f.triple.subject), kb.display(f.triple.predicate),
                   kb.display(f.triple.object), f.origin == kn::Origin::Inferred});
  }
  return out;
}

std::uint64_t Core::version() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->kb.version();
}

std::string Core::journal() const {
  std::lock_guard lock(impl_->mutex);
  const auto j = impl_->kb.journal_path();
  return j ? j->string() : "";
}

void Core::on_update(std::function<void(const KnowledgeUpdate&)> callback) {
  std::lock_guard lock(impl_->mutex);
  impl_->callback = std::move(callback);
}

namespace {

std::string action_line(const agent::ExecutedAction& a) {
  std::string line = std::string(to_string(a.task)) + ' ' + (a.side.empty() ? "-" : a.side) + ' ' +
                     std::string(to_string(a.outcome)) + ' ' + (a.id.empty() ? "-" : a.id);
  return line;
}

std::string text_of(const nlohmann::ordered_json& j, const char* key) {
  const auto it = j.find(key);
  return it == j.end() || !it->is_string() ? std::string() : it->get<std::string>();
}

// The decisions among the log's events [from, end), as MissionProgress::decisions describes
// them; `reasoned` is the latest "reason" event's data (kept across calls).
std::vector<nlohmann::ordered_json> decisions_in(const std::vector<agent::Event>& events,
                                                 std::size_t from,
                                                 nlohmann::ordered_json& reasoned) {
  using J = nlohmann::ordered_json;
  std::vector<J> out;
  for (std::size_t i = from; i < events.size(); ++i) {
    const auto& e = events[i];
    if (e.kind == airet::EventKind::reason) {
      reasoned = e.data;
      continue;
    }
    if (e.kind != airet::EventKind::decision) continue;
    J d = {{"time", e.time},
           {"task", text_of(reasoned, "task")},
           {"object", text_of(reasoned, "object")},
           {"target", text_of(reasoned, "target")}};
    if (e.data.contains("chosen")) {  // the selector's choice
      const std::string chosen = text_of(e.data, "chosen");
      double prior = 0;
      if (const auto a = e.data.find("actions"); a != e.data.end())
        for (const auto& x : *a)
          if (text_of(x, "action") == chosen && x.contains("E")) prior = x["E"].get<double>();
      d["status"] = text_of(e.data, "status");
      d["chosen"] = chosen;
      d["chosen_prior"] = prior;
      d["reason"] = text_of(e.data, "reason");
    } else if (text_of(e.data, "outcome") == "declined") {  // the robot stays idle
      d["status"] = "FAILURE";
      d["chosen"] = "";
      d["chosen_prior"] = 0.0;
      d["reason"] = e.message;
    } else {
      continue;  // a retry verdict: no choice of action (it is in the report's events)
    }
    const auto answer = reasoned.find("answer");
    d["answer"] = answer == reasoned.end() ? J(nullptr) : *answer;
    out.push_back(std::move(d));
  }
  return out;
}

}  // namespace

MissionReport Core::run_mission(const MissionRequest& request, skills::RobotBackend& backend,
                                const std::function<bool(const MissionProgress&)>& progress) {
  auto& im = *impl_;
  std::unique_lock lock(im.mutex);
  if (request.robot.empty()) throw airet::Error("a mission needs a robot", "mission");
  (void)im.kb.require(request.robot);  // names the closest robots
  auto values = request.blackboard;
  values.emplace("robot", request.robot);
  agent::require_valid_ports(request.tree, &im.kb, values);  // names the file and line
  agent::AiretStrategy strategy(im.reasoner);
  agent::AgentOptions options;
  options.tree = request.tree;
  options.robot = request.robot;
  options.blackboard = request.blackboard;
  options.time_budget_s = request.time_budget_s;
  options.tick_period_s = request.tick_period_s;
  const double started = backend.now();
  agent::Agent agent(backend, strategy, options);
  im.cause = "mission";
  lock.unlock();

  MissionReport report;
  bt::NodeStatus status = bt::NodeStatus::RUNNING;
  bool cancelled = false;
  std::size_t events_seen = 0;
  nlohmann::ordered_json reasoned = nlohmann::ordered_json::object();
  for (;;) {
    lock.lock();
    im.cause = "mission";
    status = agent.tick();
    lock.unlock();
    MissionProgress p;
    p.decisions = decisions_in(agent.log().events(), events_seen, reasoned);
    events_seen = agent.log().events().size();
    p.status = bt::toStr(status);
    p.ticks = static_cast<std::uint32_t>(agent.ticks());
    p.elapsed_s = backend.now() - started;
    if (!agent.log().actions().empty()) p.last_action = action_line(agent.log().actions().back());
    if (progress && !progress(p)) {
      cancelled = true;
      break;
    }
    if (status != bt::NodeStatus::RUNNING || !agent.wait()) break;
  }
  lock.lock();
  im.cause = "mission";
  if (status == bt::NodeStatus::RUNNING) agent.halt();  // cancels its skills
  report.status = cancelled                           ? "CANCELLED"
                  : status == bt::NodeStatus::SUCCESS ? "SUCCESS"
                  : status == bt::NodeStatus::RUNNING ? "TIMEOUT"
                                                      : "FAILURE";
  report.ticks = static_cast<std::uint32_t>(agent.ticks());
  report.elapsed_s = backend.now() - started;
  nlohmann::ordered_json actions = nlohmann::ordered_json::array();
  for (const auto& a : agent.log().actions()) {
    report.actions.push_back(action_line(a));
    actions.push_back(agent::to_json(a));
  }
  nlohmann::ordered_json events = nlohmann::ordered_json::array();
  for (const auto& e : agent.log().events()) events.push_back(agent::to_json(e));
  report.report = {{"status", report.status},
                   {"ticks", report.ticks},
                   {"elapsed_s", report.elapsed_s},
                   {"actions", std::move(actions)},
                   {"events", std::move(events)}};
  return report;
}

}  // namespace airet::ros
