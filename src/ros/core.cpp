// The bridge's core (C++20, no ROS): knowledge, journal and reasoner for the node.
#include "airet/ros/core.hpp"

#include <filesystem>
#include <future>
#include <mutex>
#include <optional>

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
      write_journal.empty() ? std::nullopt : std::optional<fs::path>(write_journal), false);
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

  std::mutex mutex;  // one caller at a time (core.hpp)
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

nlohmann::ordered_json Core::reason(const ReasonQuery& q) {
  std::lock_guard lock(impl_->mutex);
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
  const auto answer = impl_->reasoner.reason(query);
  auto doc = reasoner::to_json(answer);
  doc["elapsed_us"] = answer.elapsed_us;  // unrounded: the node reports it
  for (std::size_t i = 0; i < answer.actions.size(); ++i)
    doc["actions"][i]["reliability"] = answer.actions[i].reliability;
  return doc;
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

std::uint64_t Core::report_repair(const std::string& component) {
  std::lock_guard lock(impl_->mutex);
  impl_->cause = "report_repair";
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
  for (;;) {
    lock.lock();
    im.cause = "mission";
    status = agent.tick();
    lock.unlock();
    MissionProgress p;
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
