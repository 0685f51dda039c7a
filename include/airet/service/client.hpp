#pragma once
// A small blocking HTTP/1.1 client for airetd (Boost.Beast): `airet --server URL`, the tests and
// tools. One keep-alive connection, opened on first use and again after the server closed it.
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

namespace airet::service {

struct HttpResponse {
  int status = 0;
  std::string body;
  std::string content_type;
  std::uint64_t knowledge_version = 0;  // X-Knowledge-Version, 0 when absent
};

class Client {
 public:
  // url: http://HOST:PORT or https://HOST:PORT (a trailing '/' allowed); throws airet::Error
  // ("usage") otherwise. For https the server's certificate must be signed by `ca_file` (PEM;
  // a self-signed certificate is its own CA) or, without one, by a system-trusted authority.
  explicit Client(std::string_view url, std::string token = {}, const std::string& ca_file = {});
  ~Client();
  Client(const Client&) = delete;
  Client& operator=(const Client&) = delete;

  // Throws airet::Error ("connection") when the server cannot be reached.
  HttpResponse request(std::string_view method, std::string_view target,
                       std::string_view body = {});
  HttpResponse get(std::string_view target) { return request("GET", target); }
  HttpResponse post(std::string_view target, std::string_view body) {
    return request("POST", target, body);
  }

  [[nodiscard]] const std::string& host() const { return host_; }
  [[nodiscard]] std::uint16_t port() const { return port_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string host_, scheme_;
  std::uint16_t port_ = 0;
  std::string token_;
};

// The path segment `text` percent-encoded (for names in /v1/knowledge/{individual}).
std::string encode_path_segment(std::string_view text);

}  // namespace airet::service
