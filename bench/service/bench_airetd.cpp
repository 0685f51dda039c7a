// bench_airetd: starts airetd on a free loopback port and measures, bounded in time:
//  1. POST /v1/reason latency (p50/p99) and throughput with 1, 10, 100, 1000 keep-alive clients;
//  2. 100 clients writing (knowledge updates, fault reports) while 900 query: no acknowledged
//     update lost or reordered, every answer the same for one knowledge version;
//  3. 1000 open event streams: every subscriber sees every event, in order.
// The clients are coroutines on one thread (Boost.Asio), as the server's connections are.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <boost/asio.hpp>
#include <boost/asio/co_spawn.hpp>
#include <boost/asio/detached.hpp>
#include <boost/asio/redirect_error.hpp>
#include <boost/asio/use_awaitable.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <nlohmann/json.hpp>

extern char** environ;

namespace {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace fs = std::filesystem;
using tcp = asio::ip::tcp;
using asio::awaitable;
using asio::use_awaitable;
using Clock = std::chrono::steady_clock;
using json = nlohmann::json;

const std::string kToken = "bench-token";

struct Daemon {
  pid_t pid = -1;
  int port = 0;
  fs::path dir;
};

std::string airetd_path = AIRETD;  // --airetd PATH: another build of airetd, to compare

Daemon start_daemon(unsigned threads) {
  Daemon d;
  d.dir = fs::temp_directory_path() / fmt::format("airetd-bench-{}", ::getpid());
  fs::create_directories(d.dir);
  std::ofstream(d.dir / "tokens") << kToken << "\n";
  fs::permissions(d.dir / "tokens", fs::perms::owner_read | fs::perms::owner_write,
                  fs::perm_options::replace);
  fs::remove(d.dir / "port");
  std::vector<std::string> args{airetd_path,
                                "--kb",
                                std::string(AIRET_SOURCE_DIR) + "/ontology",
                                "--kb",
                                std::string(AIRET_SOURCE_DIR) + "/worlds/airlab",
                                "--journal",
                                (d.dir / "journal").string(),
                                "--token-file",
                                (d.dir / "tokens").string(),
                                "--listen",
                                "127.0.0.1:0",
                                "--port-file",
                                (d.dir / "port").string(),
                                "--threads",
                                std::to_string(threads)};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  if (posix_spawn(&d.pid, airetd_path.c_str(), nullptr, nullptr, argv.data(), environ) != 0)
    throw std::runtime_error("cannot start " + airetd_path);
  for (int i = 0; i < 2000 && d.port == 0; ++i) {
    std::ifstream in(d.dir / "port");
    if (!(in >> d.port)) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  if (d.port == 0) throw std::runtime_error("airetd did not start");
  return d;
}

void stop_daemon(Daemon& d) {
  ::kill(d.pid, SIGTERM);
  int status = 0;
  ::waitpid(d.pid, &status, 0);
  std::error_code ec;
  fs::remove_all(d.dir, ec);
}

struct Reply {
  int status = 0;
  std::string body;
  std::uint64_t version = 0;
};

http::request<http::string_body> make_request(http::verb verb, const std::string& target,
                                              const std::string& body) {
  http::request<http::string_body> req{verb, target, 11};
  req.set(http::field::host, "127.0.0.1");
  req.set(http::field::authorization, "Bearer " + kToken);
  if (!body.empty()) {
    req.set(http::field::content_type, "application/json");
    req.body() = body;
  }
  req.keep_alive(true);
  req.prepare_payload();
  return req;
}

awaitable<Reply> round_trip(beast::tcp_stream& stream, beast::flat_buffer& buffer,
                            http::request<http::string_body>& req) {
  co_await http::async_write(stream, req, use_awaitable);
  http::response<http::string_body> res;
  co_await http::async_read(stream, buffer, res, use_awaitable);
  Reply r;
  r.status = static_cast<int>(res.result_int());
  r.body = std::move(res.body());
  if (auto it = res.find("X-Knowledge-Version"); it != res.end())
    r.version = std::stoull(std::string(it->value().data(), it->value().size()));
  co_return r;
}

struct LoadResult {
  std::vector<double> us;
  std::size_t errors = 0;
};

// The bytes of a request, as Beast writes them.
std::string wire(const http::request<http::string_body>& req) {
  std::ostringstream out;
  out << req;
  return out.str();
}

// One keep-alive client sending `query` until `until`. Lean, as it shares the cores with the
// server: the request is written once to bytes and sent as they are (Beast's serializer per
// request cost the client ~15k instructions of its ~49k, callgrind), over a plain socket with
// TCP_NODELAY; every response is still read and parsed in full by Beast, its status checked,
// and the first one's body parsed as the answer document.
awaitable<void> reason_client(tcp::endpoint at, Clock::time_point until, LoadResult& out,
                              const std::string& query) {
  tcp::socket socket(co_await asio::this_coro::executor);
  beast::error_code ec;
  co_await socket.async_connect(at, asio::redirect_error(use_awaitable, ec));
  if (ec) {
    ++out.errors;
    co_return;
  }
  socket.set_option(tcp::no_delay(true), ec);
  beast::flat_buffer buffer;
  const std::string request = wire(make_request(http::verb::post, "/v1/reason", query));
  bool first = true;
  while (Clock::now() < until) {
    const auto t0 = Clock::now();
    co_await asio::async_write(socket, asio::buffer(request),
                               asio::redirect_error(use_awaitable, ec));
    http::response<http::string_body> res;
    if (!ec)
      co_await http::async_read(socket, buffer, res, asio::redirect_error(use_awaitable, ec));
    if (ec) {
      ++out.errors;
      co_return;
    }
    if (res.result_int() != 200 || res.body().empty()) ++out.errors;
    if (first) {
      first = false;
      const auto doc = json::parse(res.body(), nullptr, false);
      if (doc.is_discarded() || !doc.contains("actions")) ++out.errors;
    }
    out.us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
  }
}

double percentile(std::vector<double>& v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(p * static_cast<double>(v.size())))];
}

json reason_load(tcp::endpoint at, std::size_t clients, double seconds) {
  asio::io_context ioc(1);
  LoadResult result;
  const std::string query = R"({"robot":"Tiago2","task":"pick","object":"CerealBox1"})";
  const auto start = Clock::now();
  const auto until =
      start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
  for (std::size_t i = 0; i < clients; ++i)
    asio::co_spawn(ioc, reason_client(at, until, result, query), asio::detached);
  ioc.run();
  const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
  json row = {{"clients", clients},
              {"requests", result.us.size()},
              {"errors", result.errors},
              {"per_second", static_cast<double>(result.us.size()) / elapsed},
              {"p50_us", percentile(result.us, 0.50)},
              {"p99_us", percentile(result.us, 0.99)}};
  return row;
}

// ---- 100 writers and 900 readers ------------------------------------------------------------

struct Consistency {
  std::size_t acknowledged = 0, refused = 0, reads = 0, read_errors = 0;
  std::size_t reordered = 0;  // a client's acknowledgement at a lower version than its previous
  // Every acknowledged update that changed the knowledge, by the version it produced:
  // (subject, comment) for a knowledge update, ("", "fault"|"repair") for a fault or repair.
  std::multimap<std::uint64_t, std::pair<std::string, std::string>> acks;
  // Every reader's answer: (version, the left pick's prior).
  std::vector<std::pair<std::uint64_t, double>> answers;
  std::map<std::string, std::string> initial;  // each subject's comment before the load
};

awaitable<void> writer_body(tcp::endpoint at, Clock::time_point until, Consistency& c, int id);
awaitable<void> writer(tcp::endpoint at, Clock::time_point until, Consistency& c, int id) {
  try {
    co_await writer_body(at, until, c, id);
  } catch (const std::exception&) {
    ++c.refused;
  }
}
awaitable<void> writer_body(tcp::endpoint at, Clock::time_point until, Consistency& c, int id) {
  beast::tcp_stream stream(co_await asio::this_coro::executor);
  co_await stream.async_connect(at, use_awaitable);
  beast::flat_buffer buffer;
  std::uint64_t previous = 0;
  const bool faults = id % 10 == 0;  // ten of them toggle the left servomotor of Tiago1
  const std::string subject = fmt::format("Tiago{}", 1 + id % 2);
  for (int n = 0; Clock::now() < until; ++n) {
    http::request<http::string_body> req;
    std::string value;
    if (faults) {
      req = make_request(http::verb::post, n % 2 ? "/v1/repairs" : "/v1/faults",
                         R"({"component":"ServomotorLeftTiago1"})");
    } else {
      value = fmt::format("writer{}-{}", id, n);
      req = make_request(http::verb::put, "/v1/knowledge/" + subject + "/rdfs:comment",
                         json{{"value", value}}.dump());
    }
    const auto r = co_await round_trip(stream, buffer, req);
    if (r.status != 200) {
      ++c.refused;
      continue;
    }
    ++c.acknowledged;
    const auto doc = json::parse(r.body);
    const std::uint64_t v = r.version;
    if (v < previous) ++c.reordered;
    previous = v;
    if (doc.value("changed", false))
      c.acks.emplace(v, faults ? std::pair<std::string, std::string>{"", n % 2 ? "repair" : "fault"}
                               : std::pair<std::string, std::string>{subject, value});
  }
}

awaitable<void> reader_body(tcp::endpoint at, Clock::time_point until, Consistency& c);
awaitable<void> reader(tcp::endpoint at, Clock::time_point until, Consistency& c) {
  try {
    co_await reader_body(at, until, c);
  } catch (const std::exception&) {
    ++c.read_errors;
  }
}
awaitable<void> reader_body(tcp::endpoint at, Clock::time_point until, Consistency& c) {
  beast::tcp_stream stream(co_await asio::this_coro::executor);
  co_await stream.async_connect(at, use_awaitable);
  beast::flat_buffer buffer;
  auto req = make_request(http::verb::post, "/v1/reason",
                          R"({"robot":"Tiago1","task":"pick","object":"TomatoBox1"})");
  while (Clock::now() < until) {
    const auto r = co_await round_trip(stream, buffer, req);
    if (r.status != 200) {
      ++c.read_errors;
      continue;
    }
    ++c.reads;
    // A named document: a range-for over `json::parse(...)["actions"]` iterates a destroyed
    // temporary (this is what made the earlier bench report updates it had not lost).
    const auto doc = json::parse(r.body);
    double left = -1;
    for (const auto& a : doc["actions"])
      if (a["id"] == "PickServoBoxTiago1Left") left = a["prior"].get<double>();
    c.answers.emplace_back(r.version, left);
  }
}

// The comment `subject` holds now (`out`). The strings are the caller's (a named coroutine:
// GCC 12 mishandles a lambda coroutine's captures).
awaitable<void> comment_of(tcp::endpoint at, const std::string& subject, std::string& out) {
  beast::tcp_stream stream(co_await asio::this_coro::executor);
  co_await stream.async_connect(at, use_awaitable);
  beast::flat_buffer buffer;
  auto req = make_request(http::verb::get, "/v1/knowledge/" + subject, "");
  const auto r = co_await round_trip(stream, buffer, req);
  out = "(status " + std::to_string(r.status) + ")";
  if (r.status != 200) co_return;
  const auto doc = json::parse(r.body);
  for (const auto& f : doc["facts"])
    if (f["property"] == "rdfs:comment") out = f["value"].get<std::string>();
}

std::map<std::string, std::string> comments(tcp::endpoint at,
                                            const std::vector<std::string>& subjects) {
  std::map<std::string, std::string> out;
  for (const auto& s : subjects) out[s];
  asio::io_context check(1);
  for (auto& [subject, value] : out)
    asio::co_spawn(check, comment_of(at, subject, value), asio::detached);
  check.run();
  return out;
}

json consistency_load(tcp::endpoint at, double seconds) {
  const std::vector<std::string> subjects{"Tiago1", "Tiago2"};
  Consistency c;
  c.initial = comments(at, subjects);
  asio::io_context ioc(1);
  const auto until = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                        std::chrono::duration<double>(seconds));
  for (int i = 0; i < 100; ++i) asio::co_spawn(ioc, writer(at, until, c, i), asio::detached);
  for (int i = 0; i < 900; ++i) asio::co_spawn(ioc, reader(at, until, c), asio::detached);
  ioc.run();
  // Two changes acknowledged with one version: updates were not serialised.
  std::size_t shared_versions = 0;
  for (auto it = c.acks.begin(); it != c.acks.end(); ++it)
    if (std::next(it) != c.acks.end() && std::next(it)->first == it->first) ++shared_versions;
  // Every answer is the one its version implies: the fault state of the latest fault or repair
  // acknowledged at or before that version (case 4: 0.0259 failed, 0.8589 healthy).
  std::size_t inconsistent = 0;
  std::map<std::uint64_t, bool> failed_at{{0, false}};
  for (const auto& [v, update] : c.acks)
    if (update.first.empty()) failed_at[v] = update.second == "fault";
  for (const auto& [v, left] : c.answers) {
    const bool failed = std::prev(failed_at.upper_bound(v))->second;
    if (std::abs(left - (failed ? 0.0259 : 0.8589)) > 2e-4) ++inconsistent;
  }
  // Nothing acknowledged is lost: each subject holds the comment of the update acknowledged with
  // the highest version (the order the server applied them in).
  auto expected = c.initial;
  for (const auto& [v, update] : c.acks)
    if (!update.first.empty()) expected[update.first] = update.second;
  const auto now = comments(at, subjects);
  std::size_t lost = 0;
  for (const auto& [subject, value] : expected)
    if (now.at(subject) != value) ++lost;
  std::set<std::uint64_t> versions;
  for (const auto& a : c.answers) versions.insert(a.first);
  return {{"writers", 100},
          {"readers", 900},
          {"updates_acknowledged", c.acknowledged},
          {"updates_refused", c.refused},
          {"updates_lost", lost},
          {"acknowledgements_reordered", c.reordered},
          {"versions_acknowledged_twice", shared_versions},
          {"reads", c.reads},
          {"read_errors", c.read_errors},
          {"versions_seen_by_readers", versions.size()},
          {"answers_not_implied_by_their_version", inconsistent}};
}

// ---- 1000 event streams ---------------------------------------------------------------------

struct Streams {
  std::size_t connected = 0, complete = 0, out_of_order = 0;
};

awaitable<void> subscriber(tcp::endpoint at, std::uint64_t after, std::uint64_t last, Streams& s) {
  tcp::socket socket(co_await asio::this_coro::executor);
  co_await socket.async_connect(at, use_awaitable);
  const std::string req = fmt::format(
      "GET /v1/events HTTP/1.1\r\nHost: x\r\nAuthorization: Bearer {}\r\nLast-Event-ID: {}\r\n\r\n",
      kToken, after);
  co_await asio::async_write(socket, asio::buffer(req), use_awaitable);
  ++s.connected;
  std::string text;
  std::uint64_t expected = after + 1;
  char buf[8192];
  bool ordered = true;
  while (expected <= last) {
    const auto n = co_await socket.async_read_some(asio::buffer(buf), use_awaitable);
    text.append(buf, n);
    std::size_t at_id;
    while ((at_id = text.find("\nid: ")) != std::string::npos) {
      const auto eol = text.find('\n', at_id + 5);
      if (eol == std::string::npos) break;
      const auto id = std::stoull(text.substr(at_id + 5, eol - at_id - 5));
      if (id != expected) ordered = false;
      expected = id + 1;
      text.erase(0, eol);
    }
  }
  if (!ordered) ++s.out_of_order;
  ++s.complete;
}

json stream_load(tcp::endpoint at, std::size_t streams, std::size_t events) {
  asio::io_context ioc(1);
  Streams s;
  // The events are made first (decisions from queries), then every stream replays them from
  // the log: the ring holds 8192, so `events` must stay below that.
  std::uint64_t first = 0, last = 0;
  asio::co_spawn(
      ioc,
      [&]() -> awaitable<void> {
        beast::tcp_stream stream(co_await asio::this_coro::executor);
        co_await stream.async_connect(at, use_awaitable);
        beast::flat_buffer buffer;
        auto health = make_request(http::verb::get, "/v1/health", "");
        (void)co_await round_trip(stream, buffer, health);
        auto req = make_request(http::verb::post, "/v1/reason",
                                R"({"robot":"Tiago2","task":"pick","object":"CerealBox1"})");
        for (std::size_t i = 0; i < events; ++i) (void)co_await round_trip(stream, buffer, req);
      },
      asio::detached);
  ioc.run();
  ioc.restart();
  // Event ids: the metrics do not say them, so a subscriber from 0 learns the range.
  last = events;  // a fresh daemon: ids 1..events are the decisions just made
  first = 1;
  const auto start = Clock::now();
  for (std::size_t i = 0; i < streams; ++i)
    asio::co_spawn(ioc, subscriber(at, first - 1, last, s), asio::detached);
  ioc.run();
  const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
  return {{"streams", streams},
          {"events", events},
          {"connected", s.connected},
          {"saw_every_event", s.complete},
          {"out_of_order", s.out_of_order},
          {"seconds", elapsed}};
}

}  // namespace

int main(int argc, char** argv) {
  double seconds = 2.0;
  bool only_reason = false;  // --only reason: the throughput table alone (for profiling)
  unsigned threads = 2;      // --threads N: airetd's io threads
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::string(argv[i]) == "--seconds") seconds = std::stod(argv[i + 1]);
    if (std::string(argv[i]) == "--only") only_reason = std::string(argv[i + 1]) == "reason";
    if (std::string(argv[i]) == "--airetd") airetd_path = argv[i + 1];
    if (std::string(argv[i]) == "--threads")
      threads = static_cast<unsigned>(std::stoul(argv[i + 1]));
  }
  rlimit limit{};
  if (::getrlimit(RLIMIT_NOFILE, &limit) == 0) {
    limit.rlim_cur = limit.rlim_max;
    (void)::setrlimit(RLIMIT_NOFILE, &limit);
  }
  json doc;
  doc["machine"] =
      fmt::format("{} cores (shared; other builds running)", std::thread::hardware_concurrency());
  doc["airetd_threads"] = threads;
  if (!only_reason) {
    auto d = start_daemon(threads);
    const tcp::endpoint at(asio::ip::make_address("127.0.0.1"),
                           static_cast<unsigned short>(d.port));
    // Events first, on a fresh daemon: ids 1..N are the decisions of this phase.
    doc["event_streams"] = stream_load(at, 1000, 200);
    stop_daemon(d);
  }
  {
    auto d = start_daemon(threads);
    const tcp::endpoint at(asio::ip::make_address("127.0.0.1"),
                           static_cast<unsigned short>(d.port));
    for (std::size_t clients : {1, 10, 100, 1000})
      doc["reason"].push_back(reason_load(at, clients, seconds));
    if (!only_reason) doc["writers_and_readers"] = consistency_load(at, seconds * 1.5);
    stop_daemon(d);
  }
  std::cout << doc.dump(2) << '\n';
  return 0;
}
