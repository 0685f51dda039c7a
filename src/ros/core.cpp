// The bridge's core (C++20, no ROS): knowledge, journal and reasoner for the node.
#include "airet/ros/core.hpp"

#include <filesystem>
#include <optional>

#include "airet/knowledge/knowledge.hpp"
#include "airet/knowledge/update_text.hpp"
#include "airet/reasoner/reasoner.hpp"

namespace airet::ros {

namespace {

namespace fs = std::filesystem;
namespace kn = knowledge;

// The --kb paths plus the journals beside them, as `airet reason` loads them (the knowledge
// room's load_with_journals), then the journal the node appends to.
kn::KnowledgeBase load(const CoreOptions& options) {
  if (options.kb.empty())
    throw airet::Error("no knowledge: give --kb PATH (or the parameter ~kb)", "parameter");
  const std::vector<fs::path> paths(options.kb.begin(), options.kb.end());
  const fs::path write_journal = update_journal(options);
  auto kb = kn::load_with_journals(
      paths, {}, {}, false,
      write_journal.empty() ? std::nullopt : std::optional<fs::path>(write_journal), false);
  if (!write_journal.empty()) kb.open_journal(write_journal);
  return kb;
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

struct Core::Impl {
  explicit Impl(const CoreOptions& options)
      : kb(load(options)), reasoner(kb, reasoner_options(options)) {}

  void notify(const kn::Change& change) {
    if (!callback) return;
    KnowledgeUpdate u;
    u.version = change.version;
    u.subject = std::string(kb.local_name(change.subject));
    for (const auto& [kind, t] : change.asserted)
      (kind == kn::ChangeKind::Added ? u.added : u.removed)
          .push_back(kb.display(t.predicate) + ' ' + kb.display(t.object));
    if (!u.added.empty() || !u.removed.empty()) callback(u);  // else only entailed facts changed
  }

  kn::KnowledgeBase kb;
  reasoner::Reasoner reasoner;
  std::function<void(const KnowledgeUpdate&)> callback;
  kn::Subscription subscription;  // after kb: released first
};

Core::Core(const CoreOptions& options) : impl_(std::make_unique<Impl>(options)) {
  impl_->subscription =
      impl_->kb.subscribe_all([impl = impl_.get()](const kn::Change& c) { impl->notify(c); });
}
Core::~Core() = default;

nlohmann::ordered_json Core::reason(const ReasonQuery& q) {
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

std::uint64_t Core::report_fault(const std::string& component, bool out_of_service) {
  if (out_of_service)
    impl_->reasoner.report_out_of_service(component);
  else
    impl_->reasoner.report_fault(component);
  return impl_->kb.version();
}

std::uint64_t Core::report_repair(const std::string& component) {
  impl_->reasoner.report_repair(component);
  return impl_->kb.version();
}

bool Core::set(const std::string& subject, const std::string& property, const std::string& value,
               bool add, bool remove) {
  auto& kb = impl_->kb;
  if (add && remove) throw airet::Error("add and remove are exclusive", "query");
  const auto s = kb.require(subject);
  const auto p = kb.require(property);
  const auto v = kn::parse_value(kb, p, value);
  const auto before = kb.version();
  if (remove) {
    if (!kb.remove(s, p, v))
      throw kn::KnowledgeError(kb.display(s) + ' ' + kb.display(p) + ' ' + value +
                               " is not an asserted fact");
  } else if (add) {
    kb.add(s, p, v);
  } else {
    kb.set(s, p, v);
  }
  return kb.version() != before;
}

std::vector<FactText> Core::facts(const std::string& subject, const std::string& property) const {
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
  return impl_->kb.version();
}

std::string Core::journal() const {
  const auto j = impl_->kb.journal_path();
  return j ? j->string() : "";
}

void Core::on_update(std::function<void(const KnowledgeUpdate&)> callback) {
  impl_->callback = std::move(callback);
}

}  // namespace airet::ros
