// Missions on the simulator served by airetd (see missions.hpp).
#include "airet/service/missions.hpp"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <optional>
#include <thread>
#include <vector>

#include "airet/harness/mission.hpp"
#include "airet/service/request.hpp"
#include "airet/sim/world.hpp"

namespace airet::service {

namespace fs = std::filesystem;
using json = nlohmann::json;
using ojson = nlohmann::ordered_json;

struct Missions::Run {
  std::uint64_t id = 0;
  ojson request;  // what was asked, as the status shows it
  std::uint64_t knowledge_version = 0;
  std::unique_ptr<harness::Mission> mission;
  std::uint64_t seed = 1;
  std::chrono::milliseconds tick_pause{0};

  std::mutex m;
  std::condition_variable wake;  // a stop request ends a pause between ticks
  bool stop_requested = false;
  bool running = true;
  std::string state = "running";  // running | SUCCESS | FAILURE | TIMEOUT | stopped | error
  std::size_t ticks = 0;
  double sim_time = 0;
  std::optional<ojson> result;
  std::string error;
  std::thread thread;

  ojson document() {
    std::lock_guard lock(m);
    ojson doc = {{"id", "m" + std::to_string(id)},
                 {"state", state},
                 {"running", running},
                 {"knowledge_version", knowledge_version},
                 {"ticks", ticks},
                 {"sim_time", sim_time},
                 {"request", request}};
    if (result) doc["result"] = *result;
    if (!error.empty()) doc["error"] = error;
    return doc;
  }
};

namespace {

std::string text_field(const json& doc, const char* name, std::string fallback) {
  const auto it = doc.find(name);
  if (it == doc.end()) return fallback;
  if (!it->is_string() || it->get_ref<const std::string&>().empty() ||
      it->get_ref<const std::string&>().size() > kMaxNameBytes)
    throw RequestError(400, name, std::string("field '") + name + "' must be a non-empty string");
  return it->get<std::string>();
}

double number_field(const json& doc, const char* name, double fallback, double low, double high) {
  const auto it = doc.find(name);
  if (it == doc.end()) return fallback;
  if (!it->is_number() || it->get<double>() < low || it->get<double>() > high)
    throw RequestError(400, name,
                       std::string("field '") + name + "' must be a number in " +
                           std::to_string(low) + ".." + std::to_string(high));
  return it->get<double>();
}

}  // namespace

Missions::Missions(MissionsOptions options, KnowledgeNow knowledge, Publish publish)
    : options_(std::move(options)),
      knowledge_(std::move(knowledge)),
      publish_(std::move(publish)) {}

Missions::~Missions() {
  std::vector<std::shared_ptr<Run>> runs;
  {
    std::lock_guard lock(mutex_);
    for (auto& [_, r] : runs_) runs.push_back(r);
  }
  for (auto& r : runs) {
    {
      std::lock_guard lock(r->m);
      r->stop_requested = true;
    }
    r->wake.notify_all();
    if (r->thread.joinable()) r->thread.join();
  }
}

fs::path Missions::resolve(const fs::path& folder, const std::string& name,
                           const char* field) const {
  const fs::path relative(name);
  bool up = false;
  for (const auto& part : relative) up = up || part == "..";
  if (relative.is_absolute() || up || folder.empty())
    throw RequestError(422, field,
                       std::string("field '") + field + "' must name a file under the served " +
                           field + " folder, without '..': '" + name.substr(0, 200) + "'");
  const fs::path path = folder / relative;
  std::error_code ec;
  if (!fs::is_regular_file(path, ec))
    throw RequestError(
        422, field,
        std::string("no ") + field + " '" + name.substr(0, 200) + "' in " + folder.string());
  return path;
}

ojson Missions::start(std::string_view body) {
  json doc;
  try {
    doc = json::parse(body.begin(), body.end());
  } catch (const json::exception& e) {
    throw RequestError(
        400, "",
        std::string("the body is not valid JSON: ") + std::string(e.what()).substr(0, 200));
  }
  if (!doc.is_object()) throw RequestError(400, "", "the body must be a JSON object");
  static const std::vector<std::string> known{"tree",          "world",  "robot",  "seed",
                                              "mode",          "object", "target", "location",
                                              "time_budget_s", "tick_ms"};
  for (const auto& [key, _] : doc.items())
    if (std::find(known.begin(), known.end(), key) == known.end())
      throw RequestError(400, key.substr(0, 100),
                         "unknown field '" + key.substr(0, 100) +
                             "' (known: tree, world, robot, seed, mode, object, target, "
                             "location, time_budget_s, tick_ms)");
  if (!doc.contains("tree")) throw RequestError(400, "tree", "missing field 'tree'");
  auto run = std::make_shared<Run>();
  harness::MissionConfig config;
  const std::string tree = text_field(doc, "tree", "");
  const std::string world = text_field(doc, "world", "airlab/world.yaml");
  config.tree = resolve(options_.trees, tree, "tree");
  config.world = resolve(options_.worlds, world, "world");
  config.robot = text_field(doc, "robot", "Tiago1");
  const std::string mode = text_field(doc, "mode", "airet");
  const auto parsed_mode = harness::parse_mode(mode);
  if (!parsed_mode) throw RequestError(400, "mode", "field 'mode' must be airet or baseline");
  config.mode = *parsed_mode;
  for (const char* key : {"object", "target", "location"})
    if (doc.contains(key)) config.blackboard[key] = text_field(doc, key, "");
  config.time_budget_s = number_field(doc, "time_budget_s", 300, 1, 86'400);
  run->seed = static_cast<std::uint64_t>(number_field(doc, "seed", 1, 0, 9.0e15));
  run->tick_pause =
      std::chrono::milliseconds(static_cast<long>(number_field(doc, "tick_ms", 0, 0, 1000)));
  run->request = {{"tree", tree},
                  {"world", world},
                  {"robot", config.robot},
                  {"mode", mode},
                  {"seed", run->seed},
                  {"time_budget_s", config.time_budget_s},
                  {"tick_ms", run->tick_pause.count()}};
  for (const auto& [k, v] : config.blackboard) run->request[k] = v;
  {
    std::lock_guard lock(mutex_);
    std::size_t running = 0;
    for (const auto& [_, r] : runs_) {
      std::lock_guard rl(r->m);
      running += r->running ? 1 : 0;
    }
    if (running >= options_.max_running)
      throw RequestError(429, "",
                         std::to_string(running) +
                             " missions are running, the most this service runs at "
                             "once; stop one or wait");
  }
  // Loads and checks the tree and the world (FILE:LINE errors) before anything runs.
  auto knowledge = knowledge_(run->knowledge_version);
  run->mission = std::make_unique<harness::Mission>(config, sim::load_world(config.world),
                                                    std::move(knowledge));
  {
    std::lock_guard lock(mutex_);
    run->id = next_id_++;
    runs_[run->id] = run;
    // Forget the oldest finished missions beyond max_kept.
    for (auto it = runs_.begin(); runs_.size() > options_.max_kept && it != runs_.end();) {
      bool finished = false;
      {
        std::lock_guard rl(it->second->m);
        finished = !it->second->running;
      }
      if (finished) {
        if (it->second->thread.joinable()) it->second->thread.join();
        it = runs_.erase(it);
      } else {
        ++it;
      }
    }
  }
  const std::string name = "m" + std::to_string(run->id);
  publish_("mission", {{"mission", name}, {"state", "running"}, {"request", run->request}});
  Run* r = run.get();
  run->thread = std::thread([this, r, name] {
    const auto on_event = [&](const agent::Event& e) {
      {
        std::lock_guard lock(r->m);
        r->sim_time = e.time;
      }
      if (e.kind == EventKind::decision || e.kind == EventKind::skill ||
          e.kind == EventKind::fault || e.kind == EventKind::mission)
        publish_("mission", {{"mission", name},
                             {"state", "running"},
                             {"time", e.time},
                             {"kind", to_string(e.kind)},
                             {"message", e.message}});
    };
    try {
      auto trial = r->mission->start(r->seed, on_event, false);
      bt::NodeStatus status = bt::NodeStatus::RUNNING;
      bool stopped = false;
      for (;;) {
        status = trial->tick();
        {
          std::unique_lock lock(r->m);
          ++r->ticks;
          if (r->tick_pause.count() > 0)
            r->wake.wait_for(lock, r->tick_pause, [&] { return r->stop_requested; });
          stopped = r->stop_requested;
        }
        if (status != bt::NodeStatus::RUNNING || stopped || !trial->advance()) break;
      }
      const auto result = trial->finish(status);
      std::lock_guard lock(r->m);
      r->result = harness::to_json(result);
      r->sim_time = result.sim_time;
      r->state = stopped ? "stopped" : result.status;
    } catch (const std::exception& e) {
      std::lock_guard lock(r->m);
      r->state = "error";
      r->error = e.what();
    }
    std::string state;
    {
      std::lock_guard lock(r->m);
      r->running = false;
      state = r->state;
    }
    publish_("mission", {{"mission", name}, {"state", state}});
  });
  return run->document();
}

std::shared_ptr<Missions::Run> Missions::find(std::string_view id) const {
  std::uint64_t n = 0;
  bool ok = id.size() > 1 && id.size() < 20 && id[0] == 'm';
  for (std::size_t i = 1; ok && i < id.size(); ++i) {
    ok = id[i] >= '0' && id[i] <= '9';
    n = n * 10 + static_cast<std::uint64_t>(id[i] - '0');
  }
  std::lock_guard lock(mutex_);
  const auto it = ok ? runs_.find(n) : runs_.end();
  if (it == runs_.end())
    throw RequestError(404, "id", "no mission '" + std::string(id.substr(0, 100)) + "'");
  return it->second;
}

ojson Missions::status(std::string_view id) const {
  return find(id)->document();
}

ojson Missions::stop(std::string_view id) {
  auto r = find(id);
  {
    std::lock_guard lock(r->m);
    r->stop_requested = true;
  }
  r->wake.notify_all();
  // The trial stops at its next tick: wait for it (a tick is short), then report.
  for (;;) {
    {
      std::lock_guard lock(r->m);
      if (!r->running) break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return r->document();
}

ojson Missions::list() const {
  std::vector<std::shared_ptr<Run>> runs;
  {
    std::lock_guard lock(mutex_);
    for (const auto& [_, r] : runs_) runs.push_back(r);
  }
  ojson out = {{"missions", ojson::array()}};
  for (auto& r : runs) out["missions"].push_back(r->document());
  return out;
}

}  // namespace airet::service
