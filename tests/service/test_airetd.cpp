// airetd over HTTP: the thesis numbers, faults and knowledge updates journalled, every bad
// request a 4xx naming what is wrong, tokens, events, metrics, configuration, drain.
#include <netinet/in.h>
#include <sys/socket.h>

#include <algorithm>
#include <atomic>
#include <map>
#include <mutex>
#include <thread>

#include <nlohmann/json.hpp>

#include "airet/harness/mission.hpp"
#include "airet/inference/io.hpp"
#include "daemon.hpp"

namespace airet::testing {
namespace {

using json = nlohmann::json;

json reason(service::Client& c, const std::string& robot, const std::string& object) {
  const auto r =
      c.post("/v1/reason", json{{"robot", robot}, {"task", "pick"}, {"object", object}}.dump());
  EXPECT_EQ(r.status, 200) << r.body;
  return json::parse(r.body);
}

const json& action(const json& answer, const std::string& id) {
  for (const auto& a : answer["actions"])
    if (a["id"] == id) return a;
  static const json none;
  ADD_FAILURE() << "no action " << id << " in " << answer.dump();
  return none;
}

std::vector<std::string> args(const Scratch& s, std::vector<std::string> more = {}) {
  auto a = airlab_kb();
  for (const char* x : {"--journal"}) a.emplace_back(x);
  a.push_back(s.journal().string());
  a.emplace_back("--token-file");
  a.push_back(s.tokens().string());
  a.insert(a.end(), more.begin(), more.end());
  return a;
}

TEST(Airetd, ThesisCasesOverHttp) {
  Scratch s;
  Daemon d(s, args(s));
  auto c = d.client();
  // Case 2: Tiago2 picks the cereal box with its vacuum gripper, E = 0.876826.
  const auto case2 = reason(*c, "Tiago2", "CerealBox1");
  EXPECT_TRUE(action(case2, "PickVacBoxTiago2Left")["feasible"].get<bool>());
  // Asked again, the answer (written once per knowledge version) is the same document but for
  // its own elapsed_us.
  auto again_doc = reason(*c, "Tiago2", "CerealBox1"), first_doc = case2;
  ASSERT_TRUE(again_doc.contains("elapsed_us"));
  again_doc.erase("elapsed_us");
  first_doc.erase("elapsed_us");
  EXPECT_EQ(again_doc, first_doc);
  EXPECT_NEAR(action(case2, "PickVacBoxTiago2Left")["prior"].get<double>(), 0.876826, 5e-7);
  // Case 4: the fault report changes the cached left pick of Tiago1, and the answer says so.
  const auto before = reason(*c, "Tiago1", "TomatoBox1");
  EXPECT_NEAR(action(before, "PickServoBoxTiago1Left")["prior"].get<double>(), 0.8589, 2e-4);
  const auto fault = c->post("/v1/faults", R"({"component": "ServomotorLeftTiago1"})");
  ASSERT_EQ(fault.status, 200) << fault.body;
  const auto report = json::parse(fault.body);
  EXPECT_TRUE(report["changed"].get<bool>());
  bool listed = false;
  for (const auto& a : report["changed_actions"])
    if (a["action"] == "PickServoBoxTiago1Left") {
      listed = true;
      EXPECT_NEAR(a["after"]["prior"].get<double>(), 0.0259, 2e-4);
    }
  EXPECT_TRUE(listed) << fault.body;
  const auto after = reason(*c, "Tiago1", "TomatoBox1");
  EXPECT_NEAR(action(after, "PickServoBoxTiago1Left")["prior"].get<double>(), 0.0259, 2e-4);
  EXPECT_GT(action(after, "PickServoBoxTiago1Right")["prior"].get<double>(), 0.8);
  // The same JSON document as `airet reason --json`, keys included.
  for (const char* key : {"query", "actions", "idle", "elapsed_us"})
    EXPECT_TRUE(after.contains(key));
  // Journalled: a restart (even after kill -9) still has the fault.
  d.stop(SIGKILL);
  Daemon again(s, args(s));
  const auto restarted = reason(*again.client(), "Tiago1", "TomatoBox1");
  EXPECT_NEAR(action(restarted, "PickServoBoxTiago1Left")["prior"].get<double>(), 0.0259, 2e-4);
  // A repair brings the thesis value back.
  ASSERT_EQ(again.client()->post("/v1/repairs", R"({"component": "ServomotorLeftTiago1"})").status,
            200);
  const auto repaired = reason(*again.client(), "Tiago1", "TomatoBox1");
  EXPECT_NEAR(action(repaired, "PickServoBoxTiago1Left")["prior"].get<double>(), 0.8589, 2e-4);
}

// Every malformed request is a 4xx with the one JSON error shape naming what is wrong.
TEST(Airetd, BadRequestsAreNamed4xx) {
  Scratch s;
  std::ofstream(s.dir / "limits.yaml") << "limits:\n  body_bytes: 2048\n";
  Daemon d(s, args(s, {"--config", (s.dir / "limits.yaml").string()}));
  auto c = d.client();
  const auto journal_size = [&] { return fs::file_size(s.journal()); };
  const auto journal_before = journal_size();
  struct Case {
    const char* method;
    std::string target, body;
    int status;
    std::string kind, says;
  };
  const std::vector<Case> cases{
      {"POST", "/v1/reason", "{\"robot\": ", 400, "request", "not valid JSON"},
      {"POST", "/v1/reason", "[1, 2]", 400, "request", "JSON object"},
      {"POST", "/v1/reason", R"({"robot": "Tiago1", "task": "pick"})", 400, "request", "'object'"},
      {"POST", "/v1/reason", R"({"robot": 7, "task": "pick", "object": "X"})", 400, "request",
       "'robot' must be a string"},
      {"POST", "/v1/reason", R"({"robot": "Tiago1", "task": "fly", "object": "X"})", 400, "request",
       "pick, place or move"},
      {"POST", "/v1/reason", R"({"robot": "Tiago1", "task": "pick", "object": "X", "colour": 1})",
       400, "request", "unknown field 'colour'"},
      {"POST", "/v1/reason", R"({"robot": "Tiago9", "task": "pick", "object": "CerealBox1"})", 422,
       "", "Tiago9"},
      {"POST", "/v1/faults", R"({"component": "NoSuchServo"})", 422, "unknown_name", "NoSuchServo"},
      {"POST", "/v1/repairs", R"({"component": "ServomotorLeftTiago1", "out_of_service": true})",
       400, "request", "unknown field 'out_of_service'"},
      {"GET", "/v1/knowledge/NoSuchThing", "", 404, "unknown_name", "NoSuchThing"},
      // Not UTF-8 once decoded: still a 404 naming it (it used to end the connection unanswered).
      {"GET", "/v1/knowledge/No%FFThing", "", 404, "unknown_name", "No"},
      {"PUT", "/v1/knowledge/CerealBox1/airet:w%C3%28", R"({"value": "1"})", 404, "unknown_name",
       "airet:w"},
      {"PUT", "/v1/knowledge/CerealBox1/airet:width", R"({"value": "nan"})", 422, "knowledge",
       "not a finite number"},
      {"PUT", "/v1/knowledge/CerealBox1/airet:width", R"({"value": "wide"})", 422, "knowledge",
       "is not a number"},
      {"PUT", "/v1/knowledge/CerealBox1/airet:width", R"({"value": [1]})", 400, "request",
       "'value' must be a string, number or boolean"},
      {"PUT", "/v1/knowledge/CerealBox1/airet:width", R"({"value": "0.1", "mode": "swap"})", 400,
       "request", "set, add or remove"},
      {"PUT", "/v1/knowledge/CerealBox1/airet:noSuchProperty", R"({"value": "1"})", 404,
       "unknown_name", "noSuchProperty"},
      {"POST", "/v1/reason", std::string(4096, ' '), 413, "request", "larger than 2048"},
      {"GET", "/v1/nothing", "", 404, "request", "no such resource"},
      {"DELETE", "/v1/reason", "", 405, "request", "takes POST"},
  };
  for (const auto& k : cases) {
    SCOPED_TRACE(std::string(k.method) + " " + k.target + " " + k.body.substr(0, 80));
    auto fresh = d.client();  // a 413 closes the connection
    const auto r = fresh->request(k.method, k.target, k.body);
    EXPECT_EQ(r.status, k.status) << r.body;
    const auto doc = json::parse(r.body, nullptr, false);
    ASSERT_TRUE(doc.is_object() && doc.contains("error")) << r.body;
    if (!k.kind.empty()) {
      EXPECT_EQ(doc["error"]["kind"], k.kind) << r.body;
    }
    EXPECT_NE(doc["error"]["message"].get<std::string>().find(k.says), std::string::npos) << r.body;
    for (const char* key : {"file", "line", "column"}) EXPECT_TRUE(doc["error"].contains(key));
  }
  // Nothing refused reached the journal.
  EXPECT_EQ(journal_size(), journal_before);
  // Still serving.
  EXPECT_EQ(c->get("/v1/health").status, 200);
}

TEST(Airetd, WritesNeedTheTokenAndReadsTooUnlessOpened) {
  Scratch s;
  Daemon d(s, args(s));
  auto anonymous = d.client(false);
  service::Client wrong(d.url(), "not-the-token");
  const std::string fault = R"({"component": "ServomotorLeftTiago1"})";
  EXPECT_EQ(anonymous->post("/v1/faults", fault).status, 401);
  EXPECT_EQ(wrong.post("/v1/faults", fault).status, 401);
  EXPECT_EQ(
      anonymous->post("/v1/reason", R"({"robot":"Tiago2","task":"pick","object":"CerealBox1"})")
          .status,
      401);
  EXPECT_EQ(anonymous->get("/v1/knowledge/CerealBox1").status, 401);
  EXPECT_EQ(anonymous->get("/v1/health").status, 200);
  d.stop();
  Daemon open(s, args(s, {"--open-reads", "true"}));
  auto reader = open.client(false);
  EXPECT_EQ(reader->get("/v1/knowledge/CerealBox1").status, 200);
  EXPECT_EQ(reader->post("/v1/faults", fault).status, 401);  // writes still need it
}

TEST(Airetd, RefusesATokenFileOthersCanRead) {
  Scratch s;
  fs::permissions(s.tokens(), fs::perms::group_read, fs::perm_options::add);
  Daemon d(s, args(s), false);
  EXPECT_EQ(d.wait_exit(), 1);
  EXPECT_NE(d.log().find("chmod 600"), std::string::npos) << d.log();
}

TEST(Airetd, ConfigurationErrorsNameFileAndLine) {
  Scratch s;
  const auto file = s.dir / "airetd.yaml";
  std::ofstream(file) << "listen: 127.0.0.1:0\nthreads: 2\nlimits:\n  body_byte: 10\n";
  Daemon d(s, args(s, {"--config", file.string()}), false);
  EXPECT_EQ(d.wait_exit(), 1);
  EXPECT_NE(d.log().find("airetd.yaml:4: unknown key 'body_byte'"), std::string::npos) << d.log();
  std::ofstream(file, std::ios::trunc) << "threads: many\n";
  Daemon d2(s, args(s, {"--config", file.string()}), false);
  EXPECT_EQ(d2.wait_exit(), 1);
  EXPECT_NE(d2.log().find("airetd.yaml:1: 'threads' must be an integer"), std::string::npos)
      << d2.log();
}

TEST(Airetd, KnowledgeUpdatesAreValidatedJournalledAndRead) {
  Scratch s;
  Daemon d(s, args(s));
  auto c = d.client();
  const auto put = c->request("PUT", "/v1/knowledge/CerealBox1/airet:width", R"({"value": 0.061})");
  ASSERT_EQ(put.status, 200) << put.body;
  const auto doc = json::parse(put.body);
  EXPECT_TRUE(doc["changed"].get<bool>());
  EXPECT_EQ(doc["journal"], s.journal().string());
  const auto shown = json::parse(c->get("/v1/knowledge/CerealBox1").body);
  bool found = false;
  for (const auto& f : shown["facts"])
    if (f["property"] == "airet:width") {
      EXPECT_EQ(f["value"], "0.061");
      found = true;
    }
  EXPECT_TRUE(found) << shown.dump();
  EXPECT_GT(c->get("/v1/knowledge/CerealBox1").knowledge_version, 0u);
  d.stop(SIGKILL);
  Daemon again(s, args(s));
  const auto replayed = json::parse(again.client()->get("/v1/knowledge/CerealBox1").body);
  std::string width;
  for (const auto& f : replayed["facts"])
    if (f["property"] == "airet:width") width = f["value"];
  EXPECT_EQ(width, "0.061");
}

// One knowledge state whatever the command: with no --journal, airetd replays the journal that
// `airet kb set` wrote beside the store (and appends its own updates to that same file).
TEST(Airetd, ReadsTheJournalThatKbSetWrote) {
#ifndef AIRET_CLI
  GTEST_SKIP() << "the airet command line is not built";
#else
  Scratch s;
  const fs::path store = s.dir / "airlab";
  fs::copy(fs::path(AIRET_SOURCE_DIR) / "worlds/airlab", store, fs::copy_options::recursive);
  const std::string ontology = std::string(AIRET_SOURCE_DIR) + "/ontology";
  const std::string set = std::string(AIRET_CLI) + " kb set --kb " + ontology + " --kb " +
                          store.string() + " CerealBox1 airet:width 0.061 > " +
                          (s.dir / "kb-set.log").string() + " 2>&1";
  ASSERT_EQ(std::system(set.c_str()), 0) << read_text(s.dir / "kb-set.log");
  const fs::path journal = store / "airet-updates.journal";
  ASSERT_TRUE(fs::exists(journal)) << read_text(s.dir / "kb-set.log");
  Daemon d(s, {"--kb", ontology, "--kb", store.string(), "--token-file", s.tokens().string()});
  const auto shown = json::parse(d.client()->get("/v1/knowledge/CerealBox1").body);
  std::string width;
  for (const auto& f : shown["facts"])
    if (f["property"] == "airet:width") width = f["value"];
  EXPECT_EQ(width, "0.061") << shown.dump();
  const auto put =
      d.client()->request("PUT", "/v1/knowledge/CerealBox1/airet:height", R"({"value": 0.31})");
  ASSERT_EQ(put.status, 200) << put.body;
  EXPECT_EQ(json::parse(put.body)["journal"], journal.string());
#endif
}

// Reads one SSE stream: the "id:"/"event:" pairs of the first `n` events.
std::vector<std::pair<std::uint64_t, std::string>> read_events(int port, std::size_t n,
                                                               const std::string& last_id = "") {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  timeval timeout{5, 0};
  ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof timeout);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<std::uint16_t>(port));
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  std::vector<std::pair<std::uint64_t, std::string>> out;
  if (::connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) return out;
  std::string req =
      "GET /v1/events HTTP/1.1\r\nHost: x\r\nAuthorization: Bearer " + kToken + "\r\n";
  if (!last_id.empty()) req += "Last-Event-ID: " + last_id + "\r\n";
  req += "\r\n";
  (void)::write(fd, req.data(), req.size());
  std::string text;
  char buf[4096];
  while (out.size() < n) {
    const auto got = ::read(fd, buf, sizeof buf);
    if (got <= 0) break;
    text.append(buf, static_cast<std::size_t>(got));
    std::size_t end;
    while (out.size() < n && (end = text.find("\n\n")) != std::string::npos) {
      const std::string frame = text.substr(0, end);
      text.erase(0, end + 2);
      const auto id = frame.find("id: ");
      const auto ev = frame.find("event: ");
      if (id == std::string::npos || ev == std::string::npos) continue;
      out.emplace_back(std::stoull(frame.substr(id + 4)),
                       frame.substr(ev + 7, frame.find('\n', ev) - ev - 7));
    }
  }
  ::close(fd);
  return out;
}

TEST(Airetd, EventStreamInOrderAndResumable) {
  Scratch s;
  Daemon d(s, args(s));
  auto c = d.client();
  // The first stream subscribes from "now": start it, then make three events.
  std::vector<std::pair<std::uint64_t, std::string>> live;
  std::thread reader([&] { live = read_events(d.port(), 3, "0"); });
  (void)reason(*c, "Tiago2", "CerealBox1");
  ASSERT_EQ(c->post("/v1/faults", R"({"component": "ServomotorLeftTiago1"})").status, 200);
  ASSERT_EQ(
      c->request("PUT", "/v1/knowledge/CerealBox1/airet:width", R"({"value": "0.062"})").status,
      200);
  reader.join();
  ASSERT_EQ(live.size(), 3u);
  EXPECT_EQ(live[0].second, "decision");
  EXPECT_EQ(live[1].second, "fault");
  EXPECT_EQ(live[2].second, "knowledge");
  EXPECT_LT(live[0].first, live[1].first);
  EXPECT_LT(live[1].first, live[2].first);
  // Resuming after the first event gives the other two again.
  const auto resumed = read_events(d.port(), 2, std::to_string(live[0].first));
  ASSERT_EQ(resumed.size(), 2u);
  EXPECT_EQ(resumed[0], live[1]);
  EXPECT_EQ(resumed[1], live[2]);
}

// One raw HTTP connection: what the server writes, head and body, for requests sent on it.
struct RawConnection {
  explicit RawConnection(int port) : fd(::socket(AF_INET, SOCK_STREAM, 0)) {
    timeval timeout{5, 0};
    ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof timeout);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_port = htons(static_cast<std::uint16_t>(port));
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    connected = ::connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) == 0;
  }
  ~RawConnection() { ::close(fd); }
  RawConnection(const RawConnection&) = delete;
  RawConnection& operator=(const RawConnection&) = delete;
  // Sends one request and reads its response: (head, body); head "" when the server closed.
  std::pair<std::string, std::string> send(const std::string& version, const std::string& token,
                                           const std::string& body,
                                           const std::string& more_headers = "") {
    const std::string req = "POST /v1/reason HTTP/" + version +
                            "\r\nHost: x\r\nAuthorization: " + token +
                            "\r\nContent-Type: application/json\r\n" + more_headers +
                            "Content-Length: " + std::to_string(body.size()) + "\r\n\r\n" + body;
    (void)::write(fd, req.data(), req.size());
    char buf[4096];
    for (;;) {
      const auto end = pending.find("\r\n\r\n");
      if (end != std::string::npos) {
        const auto at = pending.find("Content-Length: ");
        if (at != std::string::npos && at < end) {
          const auto length = std::stoul(pending.substr(at + 16));
          if (pending.size() >= end + 4 + length) {
            std::pair<std::string, std::string> out{pending.substr(0, end + 2),
                                                    pending.substr(end + 4, length)};
            pending.erase(0, end + 4 + length);
            return out;
          }
        }
      }
      const auto got = ::read(fd, buf, sizeof buf);
      if (got <= 0) return {};
      pending.append(buf, static_cast<std::size_t>(got));
    }
  }
  bool closed_by_server() {
    char c = 0;
    return ::read(fd, &c, 1) == 0;
  }
  int fd;
  bool connected = false;
  std::string pending;
};

TEST(Airetd, ResponseHeadsAndTokensOverOneConnection) {
  Scratch s;
  Daemon d(s, args(s));
  RawConnection raw(d.port());
  ASSERT_TRUE(raw.connected);
  const std::string query = R"({"robot":"Tiago2","task":"pick","object":"CerealBox1"})";
  const auto [head, body] = raw.send("1.1", "Bearer " + kToken, query);
  EXPECT_EQ(head.substr(0, 17), "HTTP/1.1 200 OK\r\n") << head;
  EXPECT_NE(head.find("\r\nServer: airetd\r\n"), std::string::npos) << head;
  EXPECT_NE(head.find("\r\nContent-Type: application/json\r\n"), std::string::npos) << head;
  EXPECT_EQ(head.find("X-Knowledge-Version"), std::string::npos) << head;  // version 0: none
  EXPECT_EQ(head.find("Connection:"), std::string::npos) << head;          // HTTP/1.1 keeps it open
  EXPECT_EQ(json::parse(body)["query"]["robot"], "Tiago2");
  // A wrong token of the same length on the connection that was just accepted is refused: the
  // connection remembers the accepted header, not that it was once authorised.
  std::string wrong = kToken;
  wrong.back() = wrong.back() == 'x' ? 'y' : 'x';
  const auto refused = raw.send("1.1", "Bearer " + wrong, query);
  EXPECT_EQ(refused.first.substr(0, 27), "HTTP/1.1 401 Unauthorized\r\n") << refused.first;
  EXPECT_NE(refused.first.find("\r\nWWW-Authenticate: Bearer\r\n"), std::string::npos);
  EXPECT_EQ(json::parse(refused.second)["error"]["kind"], "auth");
  // The same query again: the same document but for elapsed_us.
  auto first = json::parse(body),
       again = json::parse(raw.send("1.1", "Bearer " + kToken, query).second);
  first.erase("elapsed_us");
  again.erase("elapsed_us");
  EXPECT_EQ(first, again);
  // HTTP/1.0 asking to keep the connection is told so; then Connection: close ends it.
  const auto old = raw.send("1.0", "Bearer " + kToken, query, "Connection: keep-alive\r\n");
  EXPECT_EQ(old.first.substr(0, 17), "HTTP/1.0 200 OK\r\n") << old.first;
  EXPECT_NE(old.first.find("\r\nConnection: keep-alive\r\n"), std::string::npos) << old.first;
  const auto last = raw.send("1.1", "Bearer " + kToken, query, "Connection: close\r\n");
  EXPECT_NE(last.first.find("\r\nConnection: close\r\n"), std::string::npos) << last.first;
  EXPECT_TRUE(raw.closed_by_server());
}

TEST(Airetd, MetricsInPrometheusText) {
  Scratch s;
  Daemon d(s, args(s));
  auto c = d.client();
  (void)reason(*c, "Tiago2", "CerealBox1");
  (void)reason(*c, "Tiago2", "CerealBox1");
  const auto m = c->get("/metrics");
  ASSERT_EQ(m.status, 200);
  EXPECT_NE(m.content_type.find("text/plain"), std::string::npos);
  EXPECT_NE(m.body.find("airetd_requests_total{route=\"/v1/reason\",code=\"2xx\"} 2"),
            std::string::npos)
      << m.body;
  EXPECT_NE(m.body.find("airetd_request_seconds_count{route=\"/v1/reason\"} 2"), std::string::npos);
  EXPECT_NE(m.body.find("airetd_reason_cache_total{result=\"hit\"} 1"), std::string::npos)
      << m.body;
  EXPECT_NE(m.body.find("airetd_knowledge_version 0"), std::string::npos) << m.body;
}

TEST(Airetd, SigtermDrainsAndExitsZero) {
  Scratch s;
  Daemon d(s, args(s));
  auto c = d.client();
  (void)reason(*c, "Tiago2", "CerealBox1");  // an idle keep-alive connection stays open
  EXPECT_EQ(d.stop(SIGTERM), 0) << d.log();
}

// POST /v1/aif/step: the engine on a model gives the document of `airet aif --json` (the same
// reader and run, in process here); observations in the request replace the model's own; a bad
// model is a 4xx naming the JSON path at fault.
TEST(Airetd, AifStepIsTheEngineOnTheModel) {
  Scratch s;
  Daemon d(s, args(s));
  auto c = d.client();
  const std::string path = std::string(AIRET_SOURCE_DIR) + "/examples/models/pick_or_idle.json";
  const auto model = json::parse(read_text(path));
  const auto r = c->post("/v1/aif/step", json{{"model", model}}.dump());
  ASSERT_EQ(r.status, 200) << r.body;
  const auto expected = inference::to_json(inference::run(inference::load_model_file(path)));
  EXPECT_EQ(json::parse(r.body), json::parse(expected.dump()));
  EXPECT_EQ(json::parse(r.body)["steps"].size(), model["obs"].size());
  // Two steps of our own: the answer has two steps, the first as the model's first.
  auto file = inference::parse_model(model);
  file.obs = {{1}, {1}};
  const auto mine =
      c->post("/v1/aif/step", json{{"model", model}, {"observations", file.obs}}.dump());
  ASSERT_EQ(mine.status, 200) << mine.body;
  EXPECT_EQ(json::parse(mine.body), json::parse(inference::to_json(inference::run(file)).dump()));
  // Bad models and observations.
  auto bad = model;
  bad["A"][0][0][0] = 0.5;  // the column no longer sums to 1
  const auto r1 = c->post("/v1/aif/step", json{{"model", bad}}.dump());
  EXPECT_EQ(r1.status, 422) << r1.body;
  EXPECT_NE(r1.body.find("A["), std::string::npos) << r1.body;
  const auto r2 = c->post("/v1/aif/step", json{{"model", model}, {"observations", {{7}}}}.dump());
  EXPECT_EQ(r2.status, 422) << r2.body;
  EXPECT_NE(r2.body.find("obs[0][0]"), std::string::npos) << r2.body;
  const auto r3 = c->post("/v1/aif/step", R"({"model": "pick_or_idle.json"})");
  EXPECT_EQ(r3.status, 400) << r3.body;
  auto wrong_type = model;
  wrong_type["A"] = "not an array";
  const auto r4 = c->post("/v1/aif/step", json{{"model", wrong_type}}.dump());
  EXPECT_EQ(r4.status / 100, 4) << r4.body;
  EXPECT_EQ(d.client(false)->post("/v1/aif/step", json{{"model", model}}.dump()).status, 401);
}

// Missions: a tree on the simulator started over HTTP runs as the harness runs it in process
// (same seed, same outcome), can be read and stopped, is bounded in number, reports progress on
// the event stream, and bad requests are 4xx.
TEST(Airetd, MissionsStartReadStopAndStream) {
  Scratch s;
  Daemon d(s, args(s));
  auto c = d.client();
  const json pick = {{"tree", "pick.xml"},
                     {"world", "airlab/world.yaml"},
                     {"robot", "Tiago2"},
                     {"object", "CerealBox1"},
                     {"seed", 3}};
  const auto started = c->post("/v1/missions", pick.dump());
  ASSERT_EQ(started.status, 201) << started.body;
  const auto id = json::parse(started.body)["id"].get<std::string>();
  json status;
  for (int i = 0; i < 2000; ++i) {  // until it ends (bounded: at most 20 s of polling)
    status = json::parse(c->get("/v1/missions/" + id).body);
    if (!status["running"].get<bool>()) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_FALSE(status["running"].get<bool>()) << status.dump();
  // The same mission in process: the harness with the same tree, world, knowledge and seed.
  harness::MissionConfig config;
  config.tree = std::string(AIRET_SOURCE_DIR) + "/trees/pick.xml";
  config.world = std::string(AIRET_SOURCE_DIR) + "/worlds/airlab/world.yaml";
  config.knowledge = {std::string(AIRET_SOURCE_DIR) + "/ontology",
                      std::string(AIRET_SOURCE_DIR) + "/worlds/airlab"};
  config.robot = "Tiago2";
  config.blackboard["object"] = "CerealBox1";
  const auto local = harness::Mission(config).run(3, {}, false);
  EXPECT_EQ(status["state"], local.status) << status.dump();
  EXPECT_EQ(status["result"]["status"], local.status);
  EXPECT_EQ(status["result"]["ticks"].get<std::size_t>(), local.ticks) << status.dump();
  EXPECT_NEAR(status["result"]["sim_time"].get<double>(), local.sim_time, 1e-9);
  // Progress went to the event stream: from the start, "mission" events naming it, the last
  // one its final state.
  const auto events = read_events(d.port(), 3, "0");
  ASSERT_FALSE(events.empty());
  EXPECT_EQ(events.front().second, "mission");
  // Bounded: two slow missions run (a pause of 1 s between ticks), a third is refused.
  json slow = pick;
  slow["tick_ms"] = 1000;
  const auto a = c->post("/v1/missions", slow.dump());
  const auto b = c->post("/v1/missions", slow.dump());
  ASSERT_EQ(a.status, 201) << a.body;
  ASSERT_EQ(b.status, 201) << b.body;
  const auto third = c->post("/v1/missions", slow.dump());
  EXPECT_EQ(third.status, 429) << third.body;
  // Stopped on request: the answer says so, and it is no longer running.
  for (const auto* r : {&a, &b}) {
    const auto mid = json::parse(r->body)["id"].get<std::string>();
    const auto stopped = c->request("DELETE", "/v1/missions/" + mid);
    ASSERT_EQ(stopped.status, 200) << stopped.body;
    const auto doc = json::parse(stopped.body);
    EXPECT_EQ(doc["state"], "stopped") << stopped.body;
    EXPECT_FALSE(doc["running"].get<bool>());
  }
  EXPECT_EQ(json::parse(c->get("/v1/missions").body)["missions"].size(), 3u);
  // Bad requests.
  EXPECT_EQ(c->post("/v1/missions", R"({"tree": "../CMakeLists.txt"})").status, 422);
  EXPECT_EQ(c->post("/v1/missions", R"({"tree": "/etc/passwd"})").status, 422);
  EXPECT_EQ(c->post("/v1/missions", R"({"tree": "no-such.xml"})").status, 422);
  EXPECT_EQ(c->post("/v1/missions", R"({"tree": "pick.xml", "speed": 2})").status, 400);
  EXPECT_EQ(c->post("/v1/missions", R"({"tree": "pick.xml", "robot": "Tiago9"})").status / 100, 4);
  EXPECT_EQ(c->get("/v1/missions/m99").status, 404);
  EXPECT_EQ(d.client(false)->post("/v1/missions", pick.dump()).status, 401);
  EXPECT_EQ(c->get("/v1/health").status, 200);
}

// TLS: with a certificate configured (a throwaway self-signed one made here with the openssl
// command), airetd serves HTTPS on loopback; the client checks the certificate against it, a
// client trusting another CA is refused, and plain HTTP to the TLS port gets no answer.
TEST(Airetd, ServesHttpsWithAConfiguredCertificate) {
  Scratch s;
  const auto cert = s.dir / "cert.pem", key = s.dir / "key.pem";
  const std::string make =
      "openssl req -x509 -newkey ec -pkeyopt ec_paramgen_curve:prime256v1 -nodes -days 1 "
      "-subj /CN=127.0.0.1 -addext subjectAltName=IP:127.0.0.1 -keyout " +
      key.string() + " -out " + cert.string() + " > " + (s.dir / "openssl.log").string() + " 2>&1";
  ASSERT_EQ(std::system(make.c_str()), 0) << read_text(s.dir / "openssl.log");
  const auto config = s.dir / "tls.yaml";
  std::ofstream(config) << "tls:\n  certificate: cert.pem\n  key: key.pem\n";
  Daemon d(s, args(s, {"--config", config.string()}), true, cert.string());
  EXPECT_NE(d.log().find("ready on https://"), std::string::npos) << d.log();
  auto c = d.client();
  const auto case2 = reason(*c, "Tiago2", "CerealBox1");
  EXPECT_NEAR(action(case2, "PickVacBoxTiago2Left")["prior"].get<double>(), 0.876826, 5e-7);
  const auto fault = c->post("/v1/faults", R"({"component": "ServomotorLeftTiago1"})");
  EXPECT_EQ(fault.status, 200) << fault.body;
  EXPECT_EQ(d.client(false)->post("/v1/faults", R"({"component": "X"})").status, 401);
  // Another self-signed certificate as the only trusted one: the handshake is refused.
  const auto other = s.dir / "other.pem", other_key = s.dir / "other-key.pem";
  const std::string make_other =
      "openssl req -x509 -newkey ec -pkeyopt ec_paramgen_curve:prime256v1 -nodes -days 1 "
      "-subj /CN=127.0.0.1 -addext subjectAltName=IP:127.0.0.1 -keyout " +
      other_key.string() + " -out " + other.string() + " > /dev/null 2>&1";
  ASSERT_EQ(std::system(make_other.c_str()), 0);
  service::Client distrustful(d.url(), kToken, other.string());
  EXPECT_THROW((void)distrustful.get("/v1/health"), airet::Error);
  // Plain HTTP on the TLS port is not answered as HTTP.
  service::Client plain("http://127.0.0.1:" + std::to_string(d.port()));
  bool answered = false;
  try {
    answered = plain.get("/v1/health").status == 200;
  } catch (const std::exception&) {
  }
  EXPECT_FALSE(answered);
  // A key without a certificate is a configuration error naming both.
  std::ofstream(config, std::ios::trunc) << "tls:\n  key: key.pem\n";
  Daemon half(s, args(s, {"--config", config.string()}), false);
  EXPECT_EQ(half.wait_exit(), 1);
  EXPECT_NE(half.log().find("both a certificate and a key"), std::string::npos) << half.log();
}

// Several clients writing (knowledge updates on two subjects, fault/repair toggles) while others
// read, at a small fixed scale: no acknowledged update is lost or reordered, and every answer is
// the one its knowledge version implies (the fault state and the comments of the latest
// acknowledged writes at or before that version), before and after a restart.
TEST(Airetd, ConcurrentWritersAndReadersSeeOneVersionAndLoseNothing) {
  Scratch s;
  Daemon d(s, args(s));
  const std::vector<std::string> subjects{"Tiago1", "Tiago2"};
  struct Ack {
    std::uint64_t version;
    std::string subject, value;  // subject "" for a fault (value "fault") or repair
  };
  struct Read {
    std::uint64_t version;
    std::string what;  // "left=<prior>" for a reason answer, "<subject>=<comment>" for a GET
  };
  const auto comments = [&](Daemon& daemon) {
    std::map<std::string, std::string> out;
    for (const auto& subject : subjects) {
      const auto doc = json::parse(daemon.client()->get("/v1/knowledge/" + subject).body);
      for (const auto& f : doc["facts"])
        if (f["property"] == "rdfs:comment") out[subject] = f["value"];
    }
    return out;
  };
  const auto initial = comments(d);  // the store's own comments, before any update
  std::mutex m;
  std::vector<Ack> acks;
  std::vector<Read> reads;
  std::atomic<int> writers_left{5};
  std::atomic<std::size_t> reordered{0}, failed{0};
  std::vector<std::thread> threads;
  // Four knowledge writers, two per subject, 25 updates each, each on its own connection.
  for (int w = 0; w < 4; ++w)
    threads.emplace_back([&, w] {
      auto c = d.client();
      const auto& subject = subjects[static_cast<std::size_t>(w % 2)];
      std::uint64_t previous = 0;
      for (int n = 0; n < 25; ++n) {
        const std::string value = "w" + std::to_string(w) + "-" + std::to_string(n);
        const auto r = c->request("PUT", "/v1/knowledge/" + subject + "/rdfs:comment",
                                  json{{"value", value}}.dump());
        if (r.status != 200) {
          ++failed;
          continue;
        }
        if (r.knowledge_version <= previous) ++reordered;
        previous = r.knowledge_version;
        std::lock_guard lock(m);
        acks.push_back({r.knowledge_version, subject, value});
      }
      --writers_left;
    });
  // One fault reporter toggling the left servomotor of Tiago1: every report changes the state.
  threads.emplace_back([&] {
    auto c = d.client();
    std::uint64_t previous = 0;
    for (int n = 0; n < 20; ++n) {
      const bool fault = n % 2 == 0;
      const auto r =
          c->post(fault ? "/v1/faults" : "/v1/repairs", R"({"component": "ServomotorLeftTiago1"})");
      if (r.status != 200 || !json::parse(r.body)["changed"].get<bool>()) {
        ++failed;
        continue;
      }
      if (r.knowledge_version <= previous) ++reordered;
      previous = r.knowledge_version;
      std::lock_guard lock(m);
      acks.push_back({r.knowledge_version, "", fault ? "fault" : "repair"});
    }
    --writers_left;
  });
  // Four readers: the left pick of Tiago1 and the comments, until the writers are done.
  for (int rd = 0; rd < 4; ++rd)
    threads.emplace_back([&, rd] {
      auto c = d.client();
      for (int n = 0; writers_left.load() > 0 || n < 10; ++n) {
        if ((n + rd) % 3 != 0) {
          const auto r =
              c->post("/v1/reason", R"({"robot":"Tiago1","task":"pick","object":"TomatoBox1"})");
          if (r.status != 200) {
            ++failed;
            continue;
          }
          const auto doc = json::parse(r.body);
          double left = -1;
          for (const auto& a : doc["actions"])
            if (a["id"] == "PickServoBoxTiago1Left") left = a["prior"].get<double>();
          std::lock_guard lock(m);
          reads.push_back({r.knowledge_version, "left=" + std::to_string(left)});
        } else {
          const auto& subject = subjects[static_cast<std::size_t>(n % 2)];
          const auto r = c->get("/v1/knowledge/" + subject);
          if (r.status != 200) {
            ++failed;
            continue;
          }
          const auto doc = json::parse(r.body);
          std::string comment;
          for (const auto& f : doc["facts"])
            if (f["property"] == "rdfs:comment") comment = f["value"];
          std::lock_guard lock(m);
          reads.push_back({r.knowledge_version, subject + "=" + comment});
        }
      }
    });
  for (auto& t : threads) t.join();
  EXPECT_EQ(failed.load(), 0u);
  EXPECT_EQ(reordered.load(), 0u);  // each client's acknowledgements in increasing versions
  ASSERT_EQ(acks.size(), 4u * 25 + 20);
  std::sort(acks.begin(), acks.end(),
            [](const Ack& a, const Ack& b) { return a.version < b.version; });
  for (std::size_t i = 1; i < acks.size(); ++i)
    EXPECT_LT(acks[i - 1].version, acks[i].version) << "two updates acknowledged one version";
  // The state each version implies: the latest acknowledged write at or before it.
  const auto implied = [&](std::uint64_t version, const std::string& what) {
    const bool is_reason = what.rfind("left=", 0) == 0;
    const std::string subject = is_reason ? "" : what.substr(0, what.find('='));
    std::string fault_state = "repair", comment = is_reason ? "" : initial.at(subject);
    for (const auto& a : acks) {
      if (a.version > version) break;
      if (a.subject.empty())
        fault_state = a.value;
      else if (a.subject == subject)
        comment = a.value;
    }
    if (is_reason) return fault_state;
    return subject + "=" + comment;
  };
  std::size_t checked = 0;
  for (const auto& r : reads) {
    const auto expected = implied(r.version, r.what);
    if (r.what.rfind("left=", 0) == 0) {
      const double left = std::stod(r.what.substr(5));
      const double want = expected == "fault" ? 0.0259 : 0.8589;
      EXPECT_NEAR(left, want, 2e-4) << "a reason answer at version " << r.version;
    } else {
      EXPECT_EQ(r.what, expected) << "a knowledge read at version " << r.version;
    }
    ++checked;
  }
  EXPECT_GT(checked, 40u);
  // Nothing acknowledged is lost: now and after kill -9 and a restart (journal replay), each
  // subject holds the comment of its last acknowledged write.
  auto last = initial;
  for (const auto& a : acks)
    if (!a.subject.empty()) last[a.subject] = a.value;
  EXPECT_EQ(comments(d), last);
  d.stop(SIGKILL);
  Daemon again(s, args(s));
  EXPECT_EQ(comments(again), last);
  // The fault state survived too (20 toggles: repaired last).
  const auto doc = reason(*again.client(), "Tiago1", "TomatoBox1");
  EXPECT_NEAR(action(doc, "PickServoBoxTiago1Left")["prior"].get<double>(), 0.8589, 2e-4);
}

// kill -9 at any moment, with writers running: every update that was answered 200 is there
// after the restart (the one in flight may or may not be).
TEST(Airetd, KillNineLosesNoAcknowledgedUpdate) {
  Scratch s;
  const std::vector<std::string> subjects{"CerealBox1", "TomatoBox1", "YoghurtBottle1"};
  std::map<std::string, std::string> acknowledged;  // subject -> last value answered 200
  std::map<std::string, std::string> in_flight;     // subject -> value sent, not answered
  int counter = 0;
  for (int round = 0; round < 4; ++round) {
    Daemon d(s, args(s));
    // What the previous round acknowledged survived the kill.
    for (const auto& subject : subjects) {
      if (!acknowledged.count(subject)) continue;
      const auto doc = json::parse(d.client()->get("/v1/knowledge/" + subject).body);
      std::string comment;
      for (const auto& f : doc["facts"])
        if (f["property"] == "rdfs:comment") comment = f["value"];
      EXPECT_TRUE(comment == acknowledged[subject] || comment == in_flight[subject])
          << subject << ": " << comment << " (acknowledged " << acknowledged[subject] << ")";
      acknowledged[subject] = comment;  // the in-flight one, when it made it, is the latest
    }
    std::mutex m;
    std::atomic<bool> stop{false};
    std::vector<std::thread> writers;
    for (const auto& subject : subjects)
      writers.emplace_back([&, subject] {
        auto c = d.client();
        while (!stop.load()) {
          std::string value;
          {
            std::lock_guard lock(m);
            value = "round" + std::to_string(round) + "-" + std::to_string(++counter);
            in_flight[subject] = value;
          }
          try {
            const auto r = c->request("PUT", "/v1/knowledge/" + subject + "/rdfs:comment",
                                      json{{"value", value}}.dump());
            if (r.status != 200) break;
            std::lock_guard lock(m);
            acknowledged[subject] = value;
          } catch (const std::exception&) {
            break;  // killed
          }
        }
      });
    std::this_thread::sleep_for(std::chrono::milliseconds(150 + 50 * round));
    d.stop(SIGKILL);
    stop = true;
    for (auto& w : writers) w.join();
  }
  EXPECT_GE(acknowledged.size(), subjects.size());
}

}  // namespace
}  // namespace airet::testing
