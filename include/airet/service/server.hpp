#pragma once
// The HTTP/1.1 front of airetd (Boost.Beast on Boost.Asio): a fixed pool of io threads serves
// every connection with coroutines, so a thousand clients, event streams included, need no
// thousand threads. Writes go to one writer thread (they fsync), reads stay on the io threads.
// Limits: header and body size, time to receive a request, idle keep-alive time. SIGTERM and
// SIGINT stop accepting, finish the requests in flight, close event streams, then run() returns.
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

#include "airet/service/service.hpp"
#include "airet/service/tokens.hpp"

namespace airet::service {

struct ServerOptions {
  std::string host = "127.0.0.1";  // loopback unless configured otherwise
  std::uint16_t port = 8787;       // 0: any free port (see Server::port())
  Tokens tokens;                   // every write needs one of them
  bool open_reads = false;         // reads (reason, knowledge, events, metrics) without a token
  std::size_t body_limit = 64 * 1024;
  std::size_t header_limit = 8 * 1024;
  std::chrono::milliseconds request_timeout{10'000};  // to receive a whole request
  std::chrono::milliseconds idle_timeout{60'000};     // keep-alive connection without a request
  std::chrono::milliseconds drain_timeout{10'000};  // SIGTERM: longest wait for requests in flight
  unsigned threads = 2;                             // io threads (the caller's included)
  std::size_t max_connections = 10'000;
  // TLS (HTTPS) when both are set: a PEM certificate chain and its PEM private key.
  std::filesystem::path tls_certificate, tls_key;
};

class Server {
 public:
  // Binds and listens; throws airet::Error ("config") when the address cannot be bound.
  Server(Service& service, ServerOptions options);
  ~Server();
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;

  [[nodiscard]] std::uint16_t port() const;
  [[nodiscard]] bool tls() const;  // serving HTTPS
  // Serves until SIGTERM/SIGINT (or stop()) and the drain; blocks the calling thread.
  void run();
  // Starts the same drain as SIGTERM; thread-safe.
  void stop();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace airet::service
