#include "airet/service/client.hpp"

#include <boost/asio/connect.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/ssl.hpp>
#include <boost/asio/ssl/host_name_verification.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>

#include "airet/error.hpp"
#include "airet/service/config.hpp"

namespace airet::service {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
using tcp = asio::ip::tcp;

struct Client::Impl {
  asio::io_context ioc;
  beast::tcp_stream stream{ioc};
  std::unique_ptr<asio::ssl::context> tls;  // https://
  std::unique_ptr<asio::ssl::stream<beast::tcp_stream&>> secure;
  beast::flat_buffer buffer;
  bool open = false;
};

Client::Client(std::string_view url, std::string token, const std::string& ca_file)
    : impl_(std::make_unique<Impl>()), token_(std::move(token)) {
  constexpr std::string_view plain = "http://", secure = "https://";
  const bool https = url.substr(0, secure.size()) == secure;
  if (url.substr(0, plain.size()) != plain && !https)
    throw airet::Error(
        "server URL '" + std::string(url) + "' must be http://HOST:PORT or https://HOST:PORT",
        "usage");
  auto rest = url.substr(https ? secure.size() : plain.size());
  while (!rest.empty() && rest.back() == '/') rest.remove_suffix(1);
  ServerOptions parsed;
  parse_listen(rest, parsed, "--server");
  host_ = parsed.host;
  port_ = parsed.port;
  scheme_ = https ? "https" : "http";
  if (https) {
    // The server's certificate is checked against `ca_file` (a self-signed one is its own CA),
    // else the system's trusted authorities, and must name the host.
    impl_->tls = std::make_unique<asio::ssl::context>(asio::ssl::context::tls_client);
    beast::error_code ec;
    if (!ca_file.empty())
      impl_->tls->load_verify_file(ca_file, ec);
    else
      impl_->tls->set_default_verify_paths(ec);
    if (ec)
      throw airet::Error(
          (ca_file.empty() ? std::string("the system's CA certificates") : ca_file) +
              ": cannot load them to check the server's certificate: " + ec.message(),
          "usage");
    impl_->tls->set_verify_mode(asio::ssl::verify_peer);
  }
}

Client::~Client() = default;

HttpResponse Client::request(std::string_view method, std::string_view target,
                             std::string_view body) {
  http::request<http::string_body> req{
      http::string_to_verb(beast::string_view(method.data(), method.size())), std::string(target),
      11};
  req.set(http::field::host, host_ + ":" + std::to_string(port_));
  req.set(http::field::user_agent, "airet");
  if (!token_.empty()) req.set(http::field::authorization, "Bearer " + token_);
  if (!body.empty()) {
    req.set(http::field::content_type, "application/json");
    req.body() = std::string(body);
  }
  req.keep_alive(true);
  req.prepare_payload();
  // A kept-alive connection the server has closed fails on first use: one fresh attempt.
  for (int attempt = 0;; ++attempt) {
    beast::error_code ec;
    auto& s = *impl_;
    if (!s.open) {
      const auto address = asio::ip::make_address(host_, ec);
      if (!ec) s.stream.connect(tcp::endpoint(address, port_), ec);
      if (!ec && s.tls) {
        s.secure = std::make_unique<asio::ssl::stream<beast::tcp_stream&>>(s.stream, *s.tls);
        s.secure->set_verify_callback(asio::ssl::host_name_verification(host_));
        s.secure->handshake(asio::ssl::stream_base::client, ec);
      }
      if (ec)
        throw airet::Error("cannot connect to " + scheme_ + "://" + host_ + ":" +
                               std::to_string(port_) + ": " + ec.message(),
                           "connection");
      s.open = true;
      s.buffer.clear();
    }
    http::response_parser<http::string_body> parser;
    parser.body_limit(std::uint64_t{1} << 30);
    if (s.secure) {
      http::write(*s.secure, req, ec);
      if (!ec) http::read(*s.secure, s.buffer, parser, ec);
    } else {
      http::write(s.stream, req, ec);
      if (!ec) http::read(s.stream, s.buffer, parser, ec);
    }
    if (ec) {
      beast::error_code ignored;
      s.stream.socket().close(ignored);
      s.secure.reset();
      s.open = false;
      if (attempt == 0) continue;
      throw airet::Error(scheme_ + "://" + host_ + ":" + std::to_string(port_) +
                             std::string(target) + ": " + ec.message(),
                         "connection");
    }
    auto res = parser.release();
    HttpResponse out;
    out.status = static_cast<int>(res.result_int());
    out.body = std::move(res.body());
    if (auto it = res.find(http::field::content_type); it != res.end())
      out.content_type = std::string(it->value().data(), it->value().size());
    if (auto it = res.find("X-Knowledge-Version"); it != res.end())
      out.knowledge_version = std::stoull(std::string(it->value().data(), it->value().size()));
    if (!res.keep_alive()) {
      beast::error_code ignored;
      s.stream.socket().close(ignored);
      s.secure.reset();
      s.open = false;
    }
    return out;
  }
}

std::string encode_path_segment(std::string_view text) {
  static constexpr char hex[] = "0123456789ABCDEF";
  std::string out;
  for (unsigned char c : text) {
    if (std::isalnum(c) || c == '-' || c == '_' || c == '.' || c == '~' || c == ':') {
      out += static_cast<char>(c);
    } else {
      out += '%';
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  return out;
}

}  // namespace airet::service
