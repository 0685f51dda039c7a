#include "airet/skills/scripted_backend.hpp"

#include <algorithm>
#include <charconv>
#include <stdexcept>
#include <thread>

namespace airet::skills {

ScriptedBackend::ScriptedBackend(Clock clock)
    : clock_(clock), started_at_(std::chrono::steady_clock::now()) {}

ScriptedBackend& ScriptedBackend::script(const std::string& skill,
                                         std::vector<ScriptedOutcome> outcomes) {
  auto& queue = script_[skill];
  for (auto& o : outcomes) queue.push_back(std::move(o));
  return *this;
}

void ScriptedBackend::set_fact(const Fact& fact, bool value) {
  facts_[fact] = value;
}

bool ScriptedBackend::fact(const Fact& f) const {
  settle();
  if (auto it = facts_.find(f); it != facts_.end()) return it->second;
  if (!f.argument.empty()) {  // a fact stated for any argument holds for each
    if (auto it = facts_.find({f.predicate, f.subject, ""}); it != facts_.end()) return it->second;
  } else {  // "any argument": true if it holds for one
    for (const auto& [known, value] : facts_)
      if (value && known.predicate == f.predicate && known.subject == f.subject) return true;
  }
  return false;
}

void ScriptedBackend::report_fault(FaultSignal signal) {
  pending_faults_.push_back(std::move(signal));
}

std::size_t ScriptedBackend::started_count(const std::string& skill) const {
  return static_cast<std::size_t>(std::count_if(
      started_.begin(), started_.end(), [&](const SkillRequest& r) { return r.skill == skill; }));
}

double ScriptedBackend::now() const {
  if (clock_ == Clock::fake) return fake_now_;
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - started_at_).count();
}

void ScriptedBackend::wait(double seconds) {
  if (!(seconds > 0)) return;
  if (clock_ == Clock::fake)
    fake_now_ += seconds;
  else
    std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
  settle();
}

void ScriptedBackend::wait_until(double time) {
  if (clock_ == Clock::fake) {
    fake_now_ = std::max(fake_now_, time);
    settle();
  } else {
    wait(time - now());
  }
}

std::optional<double> ScriptedBackend::next_skill_end() const {
  settle();
  std::optional<double> next;
  for (const auto& [id, e] : executions_)
    if (e.status.state == SkillState::running && (!next || e.status.finishes_at < *next))
      next = e.status.finishes_at;
  return next;
}

SkillId ScriptedBackend::start(const SkillRequest& request) {
  started_.push_back(request);
  Execution e;
  e.status.started_at = now();
  if (request.skill == "idle") {
    double duration = 0;
    if (auto d = request.parameter("duration")) {
      const auto* end = d->data() + d->size();
      if (std::from_chars(d->data(), end, duration).ptr != end || duration < 0) duration = -1;
    }
    if (duration < 0) {
      e.status.state = SkillState::failed;
      e.status.cause = cause::invalid_request;
      e.status.finishes_at = e.status.started_at;
    } else {
      e.outcome.duration = duration;
    }
  } else if (auto it = script_.find(request.skill); it != script_.end() && !it->second.empty()) {
    e.outcome = std::move(it->second.front());
    it->second.pop_front();
  }
  if (e.status.state == SkillState::running)
    e.status.finishes_at = e.status.started_at + std::max(0.0, e.outcome.duration);
  const SkillId id = next_id_++;
  executions_.emplace(id, std::move(e));
  settle();  // a zero-length skill ends at once
  return id;
}

SkillStatus ScriptedBackend::status(SkillId id) const {
  settle();
  const auto it = executions_.find(id);
  if (it == executions_.end())
    throw std::out_of_range("ScriptedBackend: no skill with id " + std::to_string(id));
  return it->second.status;
}

bool ScriptedBackend::cancel(SkillId id) {
  settle();
  const auto it = executions_.find(id);
  if (it == executions_.end() || it->second.status.state != SkillState::running) return false;
  it->second.status.state = SkillState::cancelled;
  it->second.status.cause = cause::cancelled;
  it->second.status.finishes_at = now();
  return true;
}

Observation ScriptedBackend::observe(const PerceptionQuery& query) {
  return {fact({query.predicate, std::string(query.subject), std::string(query.argument)}), 1.0};
}

std::vector<FaultSignal> ScriptedBackend::poll_fault_signals() {
  const double t = now();
  std::vector<FaultSignal> due;
  std::erase_if(pending_faults_, [&](FaultSignal& s) {
    if (s.time > t) return false;
    due.push_back(std::move(s));
    return true;
  });
  std::stable_sort(due.begin(), due.end(),
                   [](const FaultSignal& a, const FaultSignal& b) { return a.time < b.time; });
  return due;
}

namespace {
// The failure causes are static strings (SkillStatus::cause is a view): map a scripted cause to
// the matching skills::cause constant, or to a stable fallback.
std::string_view static_cause(const std::string& text) {
  for (std::string_view known :
       {cause::arm_does_not_move, cause::base_does_not_move, cause::gripper_failed,
        cause::gripper_overheated, cause::not_reachable, cause::hand_not_free, cause::not_holding,
        cause::object_not_graspable, cause::object_tipped, cause::grip_failed,
        cause::object_dropped, cause::object_broken, cause::target_occupied, cause::does_not_fit,
        cause::nothing_to_push, cause::no_room_to_push, cause::busy, cause::invalid_request})
    if (known == text) return known;
  return "scripted_failure";
}
}  // namespace

void ScriptedBackend::settle() const {
  const double t = now();
  for (auto& [id, e] : executions_) {
    if (e.status.state != SkillState::running || e.status.finishes_at > t) continue;
    if (e.outcome.succeeds) {
      e.status.state = SkillState::succeeded;
      for (const auto& [fact, value] : e.outcome.effects) facts_[fact] = value;
    } else {
      e.status.state = SkillState::failed;
      e.status.cause = static_cause(e.outcome.cause);
    }
  }
}

}  // namespace airet::skills
