// airetd's HTTP front (see server.hpp): routing, authentication, limits, event streams, drain.
#include "airet/service/server.hpp"

#include <array>
#include <csignal>
#include <functional>
#include <iostream>
#include <mutex>
#include <set>
#include <thread>
#include <vector>

#include <boost/asio.hpp>
#include <boost/asio/co_spawn.hpp>
#include <boost/asio/detached.hpp>
#include <boost/asio/redirect_error.hpp>
#include <boost/asio/ssl.hpp>
#include <boost/asio/use_awaitable.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>

#include <openssl/crypto.h>

#include "airet/knowledge/diagnostic.hpp"
#include "airet/service/request.hpp"

namespace airet::service {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
using tcp = asio::ip::tcp;
using asio::awaitable;
using asio::use_awaitable;

namespace {

// One client connection; the coroutine serving it owns it, the server keeps a weak reference to
// close it when draining. Everything but `wake` is touched only on the connection's strand.
struct Connection {
  explicit Connection(tcp::socket socket)
      : stream(std::move(socket)), timer(stream.get_executor()) {}
  beast::tcp_stream stream;
  asio::steady_timer timer;  // an event stream waits on it for the next event
  bool busy = false;         // a request is being read or answered
  std::atomic<bool> wake{false};
};

std::string_view sv(beast::string_view s) {
  return {s.data(), s.size()};
}

std::string_view path_of(std::string_view target) {
  return target.substr(0, target.find('?'));
}

// The value of `name` in the query string of `target`, "" when absent.
std::string query_value(std::string_view target, std::string_view name) {
  const auto q = target.find('?');
  if (q == std::string_view::npos) return {};
  auto rest = target.substr(q + 1);
  while (!rest.empty()) {
    const auto amp = rest.find('&');
    const auto pair = rest.substr(0, amp);
    if (pair.substr(0, name.size()) == name && pair.size() > name.size() &&
        pair[name.size()] == '=')
      return std::string(pair.substr(name.size() + 1));
    if (amp == std::string_view::npos) break;
    rest.remove_prefix(amp + 1);
  }
  return {};
}

std::optional<std::uint64_t> event_id(std::string_view text) {
  if (text.empty() || text.size() > 19) return std::nullopt;
  std::uint64_t v = 0;
  for (char c : text) {
    if (c < '0' || c > '9') return std::nullopt;
    v = v * 10 + static_cast<std::uint64_t>(c - '0');
  }
  return v;
}

// The head of a response as Beast's serializer writes it for these fields (status line, Server,
// Content-Type, X-Knowledge-Version, WWW-Authenticate, Connection as keep_alive() sets it,
// Content-Length), into `out`, whose capacity a connection reuses: building a
// http::response per request and serialising it was ~15 % of a cached query's instructions.
void write_head(std::string& out, const Reply& r, unsigned version, bool keep_alive) {
  const auto reason = http::obsolete_reason(static_cast<http::status>(r.status));
  out.clear();
  out += "HTTP/";
  out += static_cast<char>('0' + version / 10 % 10);
  out += '.';
  out += static_cast<char>('0' + version % 10);
  out += ' ';
  out += std::to_string(r.status);
  out += ' ';
  out.append(reason.data(), reason.size());
  out += "\r\nServer: airetd\r\nContent-Type: ";
  out += r.content_type;
  if (r.version != 0) {
    out += "\r\nX-Knowledge-Version: ";
    out += std::to_string(r.version);
  }
  if (r.status == 401) out += "\r\nWWW-Authenticate: Bearer";
  if (version >= 11 && !keep_alive) out += "\r\nConnection: close";
  if (version < 11 && keep_alive) out += "\r\nConnection: keep-alive";
  out += "\r\nContent-Length: ";
  out += std::to_string(r.body.size());
  out += "\r\n\r\n";
}

}  // namespace

struct Server::Impl {
  Impl(Service& s, ServerOptions o)
      : service(s),
        options(std::move(o)),
        ioc(static_cast<int>(std::max(1u, options.threads))),
        acceptor(ioc),
        signals(ioc, SIGTERM, SIGINT),
        drain_deadline(ioc) {}

  Service& service;
  ServerOptions options;
  asio::io_context ioc;
  tcp::acceptor acceptor;
  asio::signal_set signals;
  asio::steady_timer drain_deadline;
  asio::thread_pool writer{1};  // updates are serialised anyway; they fsync off the io threads
  // Long computations (the engine's runs) stay off the io threads too, one at a time, so a
  // big model slows only the other engine runs, never the queries.
  asio::thread_pool compute{1};
  std::atomic<bool> draining{false};
  std::atomic<std::size_t> connections{0}, streams{0};
  std::unique_ptr<asio::ssl::context> tls;  // set when a certificate is configured
  std::mutex registry_mutex;
  std::set<std::shared_ptr<Connection>> registry;

  Reply failure(int status, const std::string& kind, const std::string& message) const {
    return service.error(status, airet::Error(message, kind));
  }

  // `accepted` is the Authorization header this connection last presented and was accepted
  // with ("" before that): the same bytes again are accepted without hashing them again (the
  // SHA-256 of Tokens::accepts was ~10 % of a cached query's instructions). It is compared in
  // constant time too, and its length is that of a token this connection itself presented.
  bool authorised(const http::request<http::string_body>& req, bool write,
                  std::string& accepted) const {
    if (!write && options.open_reads) return true;
    const auto it = req.find(http::field::authorization);
    if (it == req.end()) return false;
    const auto header = sv(it->value());
    if (!accepted.empty() && header.size() == accepted.size() &&
        CRYPTO_memcmp(header.data(), accepted.data(), header.size()) == 0)
      return true;
    if (!options.tokens.accepts(header)) return false;
    accepted.assign(header);
    return true;
  }

  // Runs `work` on the writer thread and resumes the calling coroutine on its strand with the
  // reply. Not a coroutine itself, and called with a named function: GCC 12 destroys twice a
  // temporary holding a string that lives across a co_await.
  auto on_pool(asio::thread_pool& pool, const std::function<Reply()>& work) {
    return asio::async_initiate<const asio::use_awaitable_t<>&, void(Reply)>(
        [&pool, work](auto handler) {
          asio::post(pool, [work, h = std::move(handler)]() mutable {
            Reply reply = work();
            auto resume_on = asio::get_associated_executor(h);
            asio::post(resume_on, [h = std::move(h), reply = std::move(reply)]() mutable {
              std::move(h)(std::move(reply));
            });
          });
        },
        use_awaitable);
  }

  // A reply for every request but the event stream. Domain errors become 4xx here.
  awaitable<Reply> answer(const http::request<http::string_body>& req, Route& route,
                          std::string& accepted) {
    const std::string_view target(req.target().data(), req.target().size());
    const std::string_view path = path_of(target);
    const auto method = req.method();
    // The body, read in place; the routes that answer on another thread copy it into their work.
    const std::string_view body = req.body();
    auto need = [&](http::verb verb, Route r) {
      route = r;
      return method == verb;
    };
    auto wrong_method = [&](const char* allowed) {
      return failure(405, "request",
                     std::string(path) + " takes " + allowed + ", not " +
                         std::string(sv(req.method_string())));
    };
    auto unauthorised = [&] {
      return failure(401, "auth", "a valid 'Authorization: Bearer TOKEN' header is required");
    };
    auto json_body = [&]() -> std::optional<Reply> {
      const auto ct = req.find(http::field::content_type);
      if (ct != req.end() && sv(ct->value()).substr(0, 16) != "application/json")
        return failure(415, "request", "the body must be application/json");
      return std::nullopt;
    };
    try {
      if (path == "/v1/health") {
        if (!need(http::verb::get, Route::Health)) co_return wrong_method("GET");
        co_return service.health();
      }
      if (path == "/metrics") {
        if (!need(http::verb::get, Route::Metrics)) co_return wrong_method("GET");
        if (!authorised(req, false, accepted)) co_return unauthorised();
        co_return service.metrics_text(streams.load(), connections.load());
      }
      if (path == "/v1/reason") {
        if (!need(http::verb::post, Route::Reason)) co_return wrong_method("POST");
        if (!authorised(req, false, accepted)) co_return unauthorised();
        if (auto bad = json_body()) co_return *bad;
        co_return service.reason(body);
      }
      if (path == "/v1/faults" || path == "/v1/repairs") {
        const bool repair = path == "/v1/repairs";
        if (!need(http::verb::post, repair ? Route::Repairs : Route::Faults))
          co_return wrong_method("POST");
        if (!authorised(req, true, accepted)) co_return unauthorised();
        if (auto bad = json_body()) co_return *bad;
        const std::function<Reply()> work = [this, body = std::string(body), repair] {
          return guarded(body, repair);
        };
        Reply reply = co_await on_pool(writer, work);
        co_return reply;
      }
      if (path == "/v1/aif/step") {
        if (!need(http::verb::post, Route::AifStep)) co_return wrong_method("POST");
        if (!authorised(req, false, accepted)) co_return unauthorised();
        if (auto bad = json_body()) co_return *bad;
        const std::function<Reply()> work = [this, body = std::string(body)] {
          return guarded_aif(body);
        };
        Reply reply = co_await on_pool(compute, work);
        co_return reply;
      }
      if (path == "/v1/missions") {
        route = Route::Missions;
        if (method == http::verb::get) {
          if (!authorised(req, false, accepted)) co_return unauthorised();
          co_return service.mission_list();
        }
        if (method != http::verb::post) co_return wrong_method("GET or POST");
        if (!authorised(req, true, accepted)) co_return unauthorised();
        if (auto bad = json_body()) co_return *bad;
        const std::function<Reply()> work = [this, body = std::string(body)] {
          return guarded_call([&] { return service.mission_start(body); }, false);
        };
        Reply reply = co_await on_pool(compute, work);
        co_return reply;
      }
      constexpr std::string_view missions = "/v1/missions/";
      if (path.substr(0, missions.size()) == missions) {
        route = Route::Missions;
        const std::string id(path.substr(missions.size()));
        if (method == http::verb::get) {
          if (!authorised(req, false, accepted)) co_return unauthorised();
          co_return service.mission_status(id);
        }
        if (method != http::verb::delete_) co_return wrong_method("GET or DELETE");
        if (!authorised(req, true, accepted)) co_return unauthorised();
        const std::function<Reply()> work = [this, id] {
          return guarded_call([&] { return service.mission_stop(id); }, false);
        };
        Reply reply = co_await on_pool(compute, work);
        co_return reply;
      }
      constexpr std::string_view knowledge = "/v1/knowledge/";
      if (path.substr(0, knowledge.size()) == knowledge) {
        const auto rest = path.substr(knowledge.size());
        const auto slash = rest.find('/');
        if (slash == std::string_view::npos) {
          if (!need(http::verb::get, Route::KnowledgeGet)) co_return wrong_method("GET");
          if (!authorised(req, false, accepted)) co_return unauthorised();
          co_return service.knowledge_get(rest);
        }
        if (!need(http::verb::put, Route::KnowledgePut)) co_return wrong_method("PUT");
        if (!authorised(req, true, accepted)) co_return unauthorised();
        if (auto bad = json_body()) co_return *bad;
        const std::string individual(rest.substr(0, slash)), property(rest.substr(slash + 1));
        const std::function<Reply()> work = [this, individual, property, body = std::string(body)] {
          return guarded_put(individual, property, body);
        };
        Reply reply = co_await on_pool(writer, work);
        co_return reply;
      }
      route = Route::Other;
      co_return failure(404, "request", "no such resource: " + std::string(path).substr(0, 200));
    } catch (const std::exception& e) {
      co_return classify(e, route == Route::KnowledgeGet || route == Route::KnowledgePut);
    }
  }

  // The answer to a failed request, and never an exception itself: a request must not end its
  // connection's coroutine (the client would wait until the idle timeout for nothing).
  Reply classify(const std::exception& e, bool names_in_path) const noexcept {
    try {
      return classify_or_throw(e, names_in_path);
    } catch (...) {
      Reply r;
      r.status = 500;
      r.body =
          R"({"error":{"kind":"internal","message":"the error could not be described","file":null,"line":null,"column":null}})";
      return r;
    }
  }

  Reply classify_or_throw(const std::exception& e, bool names_in_path) const {
    if (const auto* r = dynamic_cast<const RequestError*>(&e)) return service.error(r->status(), e);
    if (names_in_path && dynamic_cast<const knowledge::UnknownNameError*>(&e) != nullptr)
      return service.error(404, e);
    if (dynamic_cast<const airet::Error*>(&e) != nullptr) return service.error(422, e);
    return service.error(500, e);
  }
  Reply guarded(const std::string& body, bool repair) {
    try {
      return service.report(body, repair);
    } catch (const std::exception& e) {
      return classify(e, false);
    }
  }
  Reply guarded_call(const std::function<Reply()>& work, bool names_in_path) {
    try {
      return work();
    } catch (const std::exception& e) {
      return classify(e, names_in_path);
    }
  }
  Reply guarded_aif(const std::string& body) {
    try {
      return service.aif_step(body);
    } catch (const std::exception& e) {
      return classify(e, false);
    }
  }
  Reply guarded_put(const std::string& individual, const std::string& property,
                    const std::string& body) {
    try {
      return service.knowledge_put(individual, property, body);
    } catch (const std::exception& e) {
      return classify(e, true);
    }
  }

  // GET /v1/events: Server-Sent Events until the client goes or the server drains. Resumes after
  // Last-Event-ID (or ?after=N); without either, starts with the next event.
  template <typename Stream>
  awaitable<void> stream_events(std::shared_ptr<Connection> c, Stream& io,
                                const http::request<http::string_body>& req) {
    std::uint64_t last = service.events().last_id();
    if (const auto it = req.find("Last-Event-ID"); it != req.end()) {
      if (auto id = event_id(sv(it->value()))) last = *id;
    } else if (auto id = event_id(query_value(sv(req.target()), "after"))) {
      last = *id;
    }
    beast::error_code ec;
    std::string head =
        "HTTP/1.1 200 OK\r\nServer: airetd\r\nContent-Type: text/event-stream\r\n"
        "Cache-Control: no-cache\r\nConnection: close\r\n\r\nretry: 1000\n\n";
    c->stream.expires_after(options.request_timeout);
    co_await asio::async_write(io, asio::buffer(head), asio::redirect_error(use_awaitable, ec));
    if (ec) co_return;
    streams.fetch_add(1);
    std::weak_ptr<Connection> weak = c;
    const auto subscription = service.events().subscribe([weak] {
      if (auto conn = weak.lock())
        if (!conn->wake.exchange(true))
          asio::post(conn->stream.get_executor(), [conn] { conn->timer.cancel(); });
    });
    while (!draining.load()) {
      c->wake.store(false);
      bool gap = false;
      const auto batch = service.events().since(last, 256, &gap);
      std::string text;
      if (gap) text += "event: gap\ndata: {\"message\":\"events were dropped from the log\"}\n\n";
      for (const auto& e : batch) {
        text += "id: " + std::to_string(e.id) + "\nevent: " + e.type + "\ndata: " + e.data + "\n\n";
        last = e.id;
      }
      if (!text.empty()) {
        c->stream.expires_after(options.request_timeout);
        co_await asio::async_write(io, asio::buffer(text), asio::redirect_error(use_awaitable, ec));
        if (ec) break;
        continue;  // more may have come meanwhile
      }
      if (c->wake.load()) continue;
      c->timer.expires_after(std::chrono::seconds(15));
      co_await c->timer.async_wait(asio::redirect_error(use_awaitable, ec));
      if (!ec) {  // quiet for 15 s: a comment keeps proxies from closing the stream
        c->stream.expires_after(options.request_timeout);
        co_await asio::async_write(io, asio::buffer(std::string_view(": keep-alive\n\n")),
                                   asio::redirect_error(use_awaitable, ec));
        if (ec) break;
      }
    }
    service.events().unsubscribe(subscription);
    streams.fetch_sub(1);
  }

  awaitable<void> session(tcp::socket socket) {
    auto c = std::make_shared<Connection>(std::move(socket));
    {
      std::lock_guard lock(registry_mutex);
      registry.insert(c);
    }
    connections.fetch_add(1);
    // Leaves the registry however the coroutine ends (an exception included).
    struct Unregister {
      Impl& impl;
      std::shared_ptr<Connection> c;
      ~Unregister() {
        beast::error_code ignored;
        c->stream.socket().shutdown(tcp::socket::shutdown_send, ignored);
        {
          std::lock_guard lock(impl.registry_mutex);
          impl.registry.erase(c);
        }
        if (impl.connections.fetch_sub(1) == 1 && impl.draining.load())
          asio::post(impl.ioc, [&i = impl] { i.drain_deadline.cancel(); });
      }
    } unregister{*this, c};
    if (tls) {
      // TLS: the handshake within the request time limit, then the same HTTP on top of it.
      asio::ssl::stream<beast::tcp_stream&> secure(c->stream, *tls);
      beast::error_code ec;
      c->stream.expires_after(options.request_timeout);
      co_await secure.async_handshake(asio::ssl::stream_base::server,
                                      asio::redirect_error(use_awaitable, ec));
      if (ec) co_return;
      co_await serve(c, secure);
      c->stream.expires_after(std::chrono::seconds(1));
      co_await secure.async_shutdown(asio::redirect_error(use_awaitable, ec));
    } else {
      co_await serve(c, c->stream);
    }
  }

  // The requests of one connection, over `io` (the TCP stream itself, or TLS on top of it).
  template <typename Stream>
  awaitable<void> serve(std::shared_ptr<Connection> c, Stream& io) {
    beast::flat_buffer buffer;
    std::string head;  // the response head, its capacity reused across the connection's requests
    std::string accepted;  // the Authorization header last accepted on this connection
    for (;;) {
      c->busy = false;
      if (draining.load()) break;
      http::request_parser<http::string_body> parser;
      parser.header_limit(static_cast<std::uint32_t>(options.header_limit));
      parser.body_limit(options.body_limit);
      beast::error_code ec;
      c->stream.expires_after(options.idle_timeout);
      co_await http::async_read_header(io, buffer, parser, asio::redirect_error(use_awaitable, ec));
      c->busy = true;
      const auto started = std::chrono::steady_clock::now();
      if (!ec && !parser.is_done()) {
        c->stream.expires_after(options.request_timeout);
        co_await http::async_read(io, buffer, parser, asio::redirect_error(use_awaitable, ec));
      }
      if (ec == http::error::end_of_stream || ec == asio::error::operation_aborted ||
          ec == beast::error::timeout || ec == asio::error::connection_reset ||
          ec == asio::error::eof)
        break;
      if (ec) {  // a request we cannot read: say why, then close
        Reply r;
        if (ec == http::error::body_limit)
          r = failure(413, "request",
                      "the body is larger than " + std::to_string(options.body_limit) + " bytes");
        else if (ec == http::error::header_limit)
          r = failure(
              431, "request",
              "the headers are larger than " + std::to_string(options.header_limit) + " bytes");
        else
          r = failure(400, "request", "malformed HTTP request: " + ec.message());
        http::response<http::string_body> res{static_cast<http::status>(r.status), 11};
        res.set(http::field::server, "airetd");
        res.set(http::field::content_type, r.content_type);
        res.keep_alive(false);
        res.body() = std::move(r.body);
        res.prepare_payload();
        c->stream.expires_after(options.request_timeout);
        co_await http::async_write(io, res, asio::redirect_error(use_awaitable, ec));
        break;
      }
      auto req = parser.release();
      if (path_of(sv(req.target())) == "/v1/events" && req.method() == http::verb::get) {
        if (authorised(req, false, accepted)) {
          co_await stream_events(c, io, req);
          service.metrics().observe(Route::Events, 200, 0);
          break;
        }
      }
      Route route = Route::Other;
      Reply r;
      if (path_of(sv(req.target())) == "/v1/events") {
        route = Route::Events;
        r = req.method() == http::verb::get
                ? failure(401, "auth", "a valid 'Authorization: Bearer TOKEN' header is required")
                : failure(405, "request", "/v1/events takes GET");
      } else {
        r = co_await answer(req, route, accepted);
      }
      const bool keep_alive = req.keep_alive() && !draining.load();
      write_head(head, r, req.version(), keep_alive);
      const std::array<asio::const_buffer, 2> message{asio::buffer(head), asio::buffer(r.body)};
      c->stream.expires_after(options.request_timeout);
      co_await asio::async_write(io, message, asio::redirect_error(use_awaitable, ec));
      service.metrics().observe(
          route, r.status,
          std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
      if (ec || !keep_alive) break;
    }
  }

  awaitable<void> accept_loop() {
    for (;;) {
      beast::error_code ec;
      tcp::socket socket = co_await acceptor.async_accept(asio::make_strand(ioc),
                                                          asio::redirect_error(use_awaitable, ec));
      if (draining.load()) co_return;
      if (ec) {
        if (ec == asio::error::operation_aborted) co_return;
        // Out of descriptors or similar: wait a little instead of spinning.
        asio::steady_timer pause(ioc, std::chrono::milliseconds(10));
        co_await pause.async_wait(use_awaitable);
        continue;
      }
      if (connections.load() >= options.max_connections) continue;  // the socket closes here
      // An answer is one write, but its client waits for it: no Nagle delay before it leaves.
      socket.set_option(tcp::no_delay(true), ec);
      auto executor = socket.get_executor();
      asio::co_spawn(executor, session(std::move(socket)), [](const std::exception_ptr& e) {
        if (!e) return;
        try {
          std::rethrow_exception(e);
        } catch (const std::exception& x) {
          std::cerr << "airetd: a connection ended on an exception: " << x.what() << '\n';
        } catch (...) {
          std::cerr << "airetd: a connection ended on an unknown exception\n";
        }
      });
    }
  }

  void begin_drain() {
    if (draining.exchange(true)) return;
    asio::post(ioc, [this] {
      beast::error_code ignored;
      acceptor.close(ignored);
      signals.cancel(ignored);
      std::vector<std::shared_ptr<Connection>> open;
      {
        std::lock_guard lock(registry_mutex);
        open.assign(registry.begin(), registry.end());
      }
      // Idle connections and event streams end now; a request in flight is answered first.
      for (auto& c : open)
        asio::post(c->stream.get_executor(), [c] {
          c->timer.cancel();
          if (!c->busy) c->stream.cancel();
        });
      if (!open.empty()) {
        drain_deadline.expires_after(options.drain_timeout);
        drain_deadline.async_wait([this](beast::error_code ec) {
          if (!ec) ioc.stop();  // requests still in flight after the drain timeout
        });
      }
    });
  }
};

Server::Server(Service& service, ServerOptions options)
    : impl_(std::make_unique<Impl>(service, std::move(options))) {
  auto& o = impl_->options;
  if (!o.tls_certificate.empty() || !o.tls_key.empty()) {
    if (o.tls_certificate.empty() || o.tls_key.empty())
      throw airet::Error("TLS needs both a certificate and a key (tls: {certificate, key})",
                         "config");
    auto ctx = std::make_unique<asio::ssl::context>(asio::ssl::context::tls_server);
    ctx->set_options(asio::ssl::context::default_workarounds | asio::ssl::context::no_sslv2 |
                     asio::ssl::context::no_sslv3 | asio::ssl::context::no_tlsv1 |
                     asio::ssl::context::no_tlsv1_1);
    beast::error_code tls_ec;
    ctx->use_certificate_chain_file(o.tls_certificate.string(), tls_ec);
    if (tls_ec)
      throw airet::Error(o.tls_certificate.string() +
                             ": cannot use it as the TLS certificate: " + tls_ec.message(),
                         "config");
    ctx->use_private_key_file(o.tls_key.string(), asio::ssl::context::pem, tls_ec);
    if (tls_ec)
      throw airet::Error(
          o.tls_key.string() + ": cannot use it as the TLS private key: " + tls_ec.message(),
          "config");
    impl_->tls = std::move(ctx);
  }
  auto& a = impl_->acceptor;
  beast::error_code ec;
  const auto address = asio::ip::make_address(impl_->options.host, ec);
  if (ec)
    throw airet::Error("listen address '" + impl_->options.host + "' is not an IP address",
                       "config");
  const tcp::endpoint endpoint(address, impl_->options.port);
  a.open(endpoint.protocol(), ec);
  if (!ec) a.set_option(asio::socket_base::reuse_address(true), ec);
  if (!ec) a.bind(endpoint, ec);
  if (!ec) a.listen(asio::socket_base::max_listen_connections, ec);
  if (ec)
    throw airet::Error("cannot listen on " + impl_->options.host + ":" +
                           std::to_string(impl_->options.port) + ": " + ec.message(),
                       "config");
}

Server::~Server() = default;

bool Server::tls() const {
  return impl_->tls != nullptr;
}

std::uint16_t Server::port() const {
  return impl_->acceptor.local_endpoint().port();
}

void Server::run() {
  auto& i = *impl_;
  i.signals.async_wait([&i](beast::error_code ec, int) {
    if (!ec) i.begin_drain();
  });
  asio::co_spawn(i.ioc, i.accept_loop(), asio::detached);
  std::vector<std::thread> threads;
  for (unsigned t = 1; t < std::max(1u, i.options.threads); ++t)
    threads.emplace_back([&i] { i.ioc.run(); });
  i.ioc.run();
  for (auto& t : threads) t.join();
  i.writer.join();
  i.compute.join();
}

void Server::stop() {
  impl_->begin_drain();
}

}  // namespace airet::service
