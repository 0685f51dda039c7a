// The API operations of airetd over the knowledge base and the reasoner (see service.hpp).
#include "airet/service/service.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <unordered_map>

#include "airet/inference/io.hpp"
#include "airet/knowledge/knowledge.hpp"
#include "airet/knowledge/update_text.hpp"
#include "airet/reasoner/model_check.hpp"
#include "airet/reasoner/reasoner.hpp"
#include "airet/service/request.hpp"

namespace airet::service {

namespace fs = std::filesystem;
namespace kn = airet::knowledge;
using json = nlohmann::json;
using ojson = nlohmann::ordered_json;

namespace {

// One published knowledge version: readers build their knowledge base from its snapshot.
struct Published {
  kn::Snapshot snapshot;
  std::uint64_t version = 0;
};

// A reader's own knowledge base (from a snapshot) and the reasoner over it, reused across
// requests until a newer version is published.
struct Reader {
  std::shared_ptr<const Published> at;
  kn::KnowledgeBase kb;
  std::unique_ptr<reasoner::Reasoner> reasoner;
  // What a request body asked at this version, written once: its decoded query, the answer
  // document (elapsed_us 0) and the decision event. Decoding the body, building and writing the
  // JSON documents were ~70 % of a repeated query's instructions (callgrind), the reasoner's
  // cached answer itself is cheap. Keyed by the body's bytes (a body that failed to decode is
  // never here); cleared with the knowledge base.
  struct Asked {
    reasoner::Query query;
    std::string answer;
    std::string decision;
  };
  std::unordered_map<std::string, Asked> asked;
};

// A cached answer document with this request's elapsed_us, which to_json writes last.
std::string with_elapsed(const std::string& cached, double elapsed_us) {
  constexpr std::string_view key = "\"elapsed_us\":";
  const auto at = cached.rfind(key);
  if (at == std::string::npos) return cached;
  std::string out = cached.substr(0, at + key.size());
  out += json(std::round(elapsed_us * 10.0) / 10.0).dump();
  out += '}';
  return out;
}

std::string value_text(const kn::KnowledgeBase& kb, kn::TermId id) {
  const auto& t = kb.term(id);
  if (t.kind == kn::TermKind::Literal) return t.text;
  if (t.kind == kn::TermKind::Iri) return std::string(kb.local_name(id));
  return kb.display(id);
}

std::string query_key(const reasoner::Query& q) {
  return q.robot + '\n' + std::string(reasoner::to_string(q.task)) + '\n' + q.object + '\n' +
         q.target.value_or("");
}

// An action's outcome as seen by a caller: whether it can be done and how likely it succeeds.
struct Outcome {
  bool feasible = false;
  double prior = 0;
};
using Outcomes = std::map<std::pair<std::string, std::string>, Outcome>;  // (query, action id)

}  // namespace

struct Service::State {
  ServiceOptions options;
  fs::path journal;

  std::mutex write_mutex;  // one writer at a time; guards everything below it
  kn::KnowledgeBase master;
  std::unique_ptr<reasoner::Reasoner> writer_reasoner;
  // check_store(master) now: what an update may not add to. Computed when the first update needs
  // it (not at start-up, which it would slow down) and again after a fault or repair.
  std::optional<std::vector<kn::Diagnostic>> baseline;

  std::atomic<std::shared_ptr<const Published>> published;

  std::mutex pool_mutex;
  std::vector<std::unique_ptr<Reader>> pool;

  std::mutex queries_mutex;  // the queries asked so far (bounded), for "which actions changed"
  std::vector<reasoner::Query> queries;
  std::set<std::string> query_keys;

  void publish() {
    auto p = std::make_shared<Published>();
    p->snapshot = master.snapshot();
    p->version = master.version();
    published.store(std::move(p));
  }

  std::unique_ptr<Reader> lease() {
    std::unique_ptr<Reader> r;
    {
      std::lock_guard lock(pool_mutex);
      if (!pool.empty()) {
        r = std::move(pool.back());
        pool.pop_back();
      }
    }
    if (!r) r = std::make_unique<Reader>();
    auto now = published.load();
    if (r->at != now) {
      r->reasoner.reset();  // it refers to the knowledge base replaced next
      r->asked.clear();
      r->kb = kn::KnowledgeBase::from_snapshot(now->snapshot);
      r->reasoner = std::make_unique<reasoner::Reasoner>(r->kb);
      r->at = std::move(now);
    }
    return r;
  }
  void give_back(std::unique_ptr<Reader> r) {
    std::lock_guard lock(pool_mutex);
    pool.push_back(std::move(r));
  }

  void remember(const reasoner::Query& q) {
    std::lock_guard lock(queries_mutex);
    if (queries.size() >= options.max_remembered_queries) return;
    if (query_keys.insert(query_key(q)).second) queries.push_back(q);
  }

  // The writer's reasoner on every remembered query (cached answers, so cheap when unchanged).
  Outcomes outcomes() {
    std::vector<reasoner::Query> asked;
    {
      std::lock_guard lock(queries_mutex);
      asked = queries;
    }
    Outcomes out;
    for (const auto& q : asked) {
      try {
        const auto answer = writer_reasoner->reason(q);
        for (const auto& a : answer.actions)
          if (!a.id.empty()) out[{query_key(q), a.id}] = Outcome{a.feasible, a.prior};
      } catch (const airet::Error&) {
        // A query that no longer resolves has no actions to compare.
      }
    }
    return out;
  }

  static ojson changed_actions(const Outcomes& before, const Outcomes& after) {
    ojson list = ojson::array();
    for (const auto& [key, now] : after) {
      const auto it = before.find(key);
      if (it != before.end() && it->second.feasible == now.feasible &&
          it->second.prior == now.prior)
        continue;
      const auto& q = key.first;
      const auto a = q.find('\n'), b = q.find('\n', a + 1), c = q.find('\n', b + 1);
      ojson entry = {{"robot", q.substr(0, a)},
                     {"task", q.substr(a + 1, b - a - 1)},
                     {"object", q.substr(b + 1, c - b - 1)},
                     {"action", key.second}};
      if (it != before.end())
        entry["before"] = {{"feasible", it->second.feasible}, {"prior", it->second.prior}};
      else
        entry["before"] = nullptr;
      entry["after"] = {{"feasible", now.feasible}, {"prior", now.prior}};
      list.push_back(std::move(entry));
    }
    return list;
  }
};

Service::Service(ServiceOptions options) : state_(std::make_unique<State>()) {
  const auto start = std::chrono::steady_clock::now();
  if (options.kb.empty()) throw RequestError(400, "kb", "no --kb path given");
  state_->options = std::move(options);
  auto& s = *state_;
  s.journal = s.options.journal;
  for (auto p = s.options.kb.rbegin(); s.journal.empty() && p != s.options.kb.rend(); ++p)
    if (!kn::is_in_vocabulary(*p, s.options.vocabulary)) s.journal = kn::journal_beside(*p);
  if (s.journal.empty())
    throw RequestError(400, "journal",
                       "every --kb path is the shipped vocabulary, which never holds a journal: "
                       "give --journal FILE");
  // As `kb set` loads: the files, every other journal that belongs to them, then the one that
  // takes the updates (replayed and opened for appending).
  s.master =
      kn::load_with_journals(s.options.kb, s.options.catalogs, s.options.journal, false, s.journal,
                             true, s.options.vocabulary, kn::default_image_cache());
  s.master.open_journal(s.journal);
  s.writer_reasoner = std::make_unique<reasoner::Reasoner>(s.master);
  s.publish();
  missions_ = std::make_unique<Missions>(
      state_->options.missions,
      [this](std::uint64_t& version) {
        auto now = state_->published.load();
        version = now->version;
        return std::shared_ptr<const kn::Snapshot>(now, &now->snapshot);
      },
      [this](std::string type, const nlohmann::json& data) {
        events_.publish(std::move(type), data);
      });
  startup_ms_ =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

Service::~Service() = default;

std::uint64_t Service::version() const {
  return state_->published.load()->version;
}
const fs::path& Service::journal() const {
  return state_->journal;
}

Reply Service::error(int status, const std::exception& e) const {
  Reply r;
  r.status = status;
  r.body = state_->options.error_document ? json_text(state_->options.error_document(e))
                                          : json_text(ojson{{"error", {{"message", e.what()}}}});
  return r;
}

Reply Service::health() const {
  Reply r;
  r.version = version();
  r.body = json_text(ojson{{"live", true}, {"ready", true}, {"knowledge_version", r.version}});
  return r;
}

Reply Service::reason(std::string_view body) {
  auto reader = state_->lease();
  struct GiveBack {
    State& s;
    std::unique_ptr<Reader>& r;
    ~GiveBack() { s.give_back(std::move(r)); }
  } give_back{*state_, reader};
  Reply r;
  r.version = reader->at->version;
  const std::string key(body);
  if (const auto it = reader->asked.find(key); it != reader->asked.end()) {
    // Asked before at this version: the same query (remembered then), answer and decision.
    const auto& asked = it->second;
    const auto evaluated = reader->reasoner->evaluations();
    const auto answer = reader->reasoner->reason(asked.query);
    metrics_.count_cache(reader->reasoner->evaluations() == evaluated);
    r.body = with_elapsed(asked.answer, answer.elapsed_us);
    events_.publish_text("decision", asked.decision);
    return r;
  }
  const auto request = decode_reason(body);
  reasoner::Query query;
  query.robot = request.robot;
  query.task = request.task;  // the decoder admits only pick, place and move
  query.object = request.object;
  query.target = request.target;
  const auto evaluated = reader->reasoner->evaluations();
  const auto answer = reader->reasoner->reason(query);
  metrics_.count_cache(reader->reasoner->evaluations() == evaluated);
  state_->remember(query);
  // The decision the caller is told: the most likely feasible action, else staying idle.
  const reasoner::Action* best = nullptr;
  for (const auto& a : answer.actions)
    if (a.feasible && (best == nullptr || a.prior > best->prior)) best = &a;
  json decision = {
      {"robot", request.robot},
      {"task", to_string(request.task)},
      {"object", request.object},
      {"target", request.target ? json(*request.target) : json(nullptr)},
      {"knowledge_version", r.version},
      {"action", best != nullptr && !best->id.empty() ? json(best->id) : json(nullptr)},
      {"prior", best != nullptr ? best->prior : answer.idle_prior}};
  if (reader->asked.size() >= 4096) reader->asked.clear();  // many distinct bodies: start again
  auto& asked = reader->asked[key];
  asked.query = std::move(query);
  asked.answer = json_text(reasoner::to_json(answer, false));
  asked.decision = json_text(decision);
  r.body = with_elapsed(asked.answer, answer.elapsed_us);
  events_.publish_text("decision", asked.decision);
  return r;
}

Reply Service::report(std::string_view body, bool repair) {
  const auto request = decode_component(body, !repair);
  auto& s = *state_;
  std::lock_guard lock(s.write_mutex);
  (void)s.master.require(request.component);  // an unknown name: 422 naming the closest ones
  const auto before = s.outcomes();
  const auto from = s.master.version();
  const char* health = repair ? "Healthy" : (request.out_of_service ? "OutOfService" : "Failed");
  if (repair)
    s.writer_reasoner->report_repair(request.component);
  else if (request.out_of_service)
    s.writer_reasoner->report_out_of_service(request.component);
  else
    s.writer_reasoner->report_fault(request.component);
  const bool changed = s.master.version() != from;
  if (changed) {
    s.baseline.reset();
    s.publish();
  }
  ojson doc = {{"component", request.component},
               {"health", health},
               {"changed", changed},
               {"knowledge_version", s.master.version()},
               {"journal", s.journal.string()},
               {"changed_actions", State::changed_actions(before, s.outcomes())}};
  if (changed)
    events_.publish(repair ? "repair" : "fault", {{"component", request.component},
                                                  {"health", health},
                                                  {"knowledge_version", s.master.version()},
                                                  {"changed_actions", doc["changed_actions"]}});
  Reply r;
  r.version = s.master.version();
  r.body = json_text(doc);
  return r;
}

Reply Service::knowledge_get(std::string_view individual) {
  const std::string name = decode_path_segment(individual, "individual");
  auto reader = state_->lease();
  struct GiveBack {
    State& s;
    std::unique_ptr<Reader>& r;
    ~GiveBack() { s.give_back(std::move(r)); }
  } give_back{*state_, reader};
  const auto& kb = reader->kb;
  const kn::TermId subject = kb.resolve(name);
  if (subject == kn::kNoTerm) (void)kb.require(name);  // throws UnknownNameError (404)
  auto facts = kb.facts_about(subject);
  std::sort(facts.begin(), facts.end(), [&](const kn::Fact& a, const kn::Fact& b) {
    return std::tuple(a.origin, kb.display(a.triple.predicate), kb.display(a.triple.object)) <
           std::tuple(b.origin, kb.display(b.triple.predicate), kb.display(b.triple.object));
  });
  // The document of `airet kb show --json`.
  json doc{{"name", std::string(kb.local_name(subject))},
           {"iri", kb.term(subject).text},
           {"most_specific_types", json::array()},
           {"facts", json::array()}};
  for (auto t : kb.most_specific_types(subject))
    doc["most_specific_types"].push_back(std::string(kb.local_name(t)));
  for (const auto& f : facts) {
    json fact{{"property", kb.display(f.triple.predicate)},
              {"value", value_text(kb, f.triple.object)},
              {"term", kb.display(f.triple.object)},
              {"inferred", f.origin == kn::Origin::Inferred}};
    if (auto loc = kb.location(f.triple))
      fact["source"] = loc->file + ":" + std::to_string(loc->line);
    doc["facts"].push_back(fact);
  }
  Reply r;
  r.version = reader->at->version;
  r.body = json_text(doc);
  return r;
}

Reply Service::knowledge_put(std::string_view individual, std::string_view property,
                             std::string_view body) {
  const std::string name = decode_path_segment(individual, "individual");
  const std::string prop_name = decode_path_segment(property, "property");
  const auto request = decode_value(body);
  auto& s = *state_;
  std::lock_guard lock(s.write_mutex);
  auto apply = [&](kn::KnowledgeBase& kb) {
    const kn::TermId subject = kb.require(name);
    const kn::TermId prop = kb.require(prop_name);
    const kn::Value v = kn::parse_value(kb, prop, request.value);
    if (request.mode == "remove") return kb.remove(subject, prop, v);
    if (request.mode == "add")
      kb.add(subject, prop, v);
    else
      kb.set(subject, prop, v);
    return true;
  };
  // kb set's validation: the update is tried on a copy and refused if `kb check` would then
  // report an error it does not report now; nothing is journalled then.
  if (!s.baseline) s.baseline = reasoner::check_store(s.master);
  auto trial = s.master.copy();
  (void)apply(trial);
  auto after = reasoner::check_store(trial);
  const auto refused = kn::new_errors(*s.baseline, after);
  if (!refused.empty()) {
    Reply r = error(422, kn::KnowledgeError(refused.front().to_string() +
                                            " (the update would make `airet kb check` fail; "
                                            "nothing was written)"));
    auto doc = ojson::parse(r.body);
    doc["error"]["diagnostics"] = ojson::array();
    for (const auto& d : refused) doc["error"]["diagnostics"].push_back(d.to_string());
    r.body = json_text(doc);
    return r;
  }
  const auto before = s.outcomes();
  const auto from = s.master.version();
  const bool removed = apply(s.master);
  if (!removed)
    return error(422, kn::KnowledgeError(name + " " + prop_name + " " + request.value +
                                         " is not an asserted fact"));
  const bool changed = s.master.version() != from;
  if (changed) {
    s.baseline = std::move(after);
    s.publish();
  }
  const kn::TermId subject = s.master.require(name);
  const kn::TermId prop = s.master.require(prop_name);
  ojson doc = {{"subject", s.master.display(subject)},
               {"property", s.master.display(prop)},
               {"value", request.value},
               {"mode", request.mode},
               {"changed", changed},
               {"version", s.master.version()},
               {"journal", s.journal.string()},
               {"changed_actions", State::changed_actions(before, s.outcomes())}};
  if (changed)
    events_.publish("knowledge", {{"subject", doc["subject"]},
                                  {"property", doc["property"]},
                                  {"value", request.value},
                                  {"mode", request.mode},
                                  {"knowledge_version", s.master.version()}});
  Reply r;
  r.version = s.master.version();
  r.body = json_text(doc);
  return r;
}

Reply Service::aif_step(std::string_view body) {
  const auto request = decode_aif_step(body);
  auto doc = json::parse(request.model_json);
  if (!request.observations.empty()) doc["obs"] = request.observations;
  inference::ModelFile file;
  try {
    file = inference::parse_model(doc);
  } catch (const json::exception& e) {
    // A member of the wrong JSON type deep in the model: the reader's own words, as a 422.
    throw RequestError(422, "model", std::string("the model is not valid: ") + e.what());
  }
  if (file.obs.size() > kMaxAifSteps)
    throw RequestError(422, "model",
                       "the model's obs has " + std::to_string(file.obs.size()) +
                           " steps; at most " + std::to_string(kMaxAifSteps) + " per request");
  const auto result = inference::run(file);
  Reply r;
  r.body = json_text(inference::to_json(result));
  return r;
}

Reply Service::mission_start(std::string_view body) {
  Reply r;
  r.status = 201;
  const auto doc = missions_->start(body);
  r.version = doc["knowledge_version"].get<std::uint64_t>();
  r.body = json_text(doc);
  return r;
}
Reply Service::mission_list() const {
  Reply r;
  r.body = json_text(missions_->list());
  return r;
}
Reply Service::mission_status(std::string_view id) const {
  Reply r;
  r.body = json_text(missions_->status(decode_path_segment(id, "mission")));
  return r;
}
Reply Service::mission_stop(std::string_view id) {
  Reply r;
  r.body = json_text(missions_->stop(decode_path_segment(id, "mission")));
  return r;
}

Reply Service::metrics_text(std::size_t streams, std::size_t connections) const {
  Reply r;
  r.content_type = "text/plain; version=0.0.4";
  r.body = metrics_.prometheus(version(), streams, connections);
  return r;
}

}  // namespace airet::service
