#include "airet/service/client.hpp"

#include <boost/asio/connect.hpp>
#include <boost/asio/ip/tcp.hpp>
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
  beast::flat_buffer buffer;
  bool open = false;
};

Client::Client(std::string_view url, std::string token)
    : impl_(std::make_unique<Impl>()), token_(std::move(token)) {
  constexpr std::string_view scheme = "http://";
  if (url.substr(0, scheme.size()) != scheme)
    throw airet::Error("server URL '" + std::string(url) + "' must be http://HOST:PORT", "usage");
  auto rest = url.substr(scheme.size());
  while (!rest.empty() && rest.back() == '/') rest.remove_suffix(1);
  ServerOptions parsed;
  parse_listen(rest, parsed, "--server");
  host_ = parsed.host;
  port_ = parsed.port;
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
      if (ec)
        throw airet::Error(
            "cannot connect to http://" + host_ + ":" + std::to_string(port_) + ": " + ec.message(),
            "connection");
      s.open = true;
      s.buffer.clear();
    }
    http::write(s.stream, req, ec);
    http::response_parser<http::string_body> parser;
    parser.body_limit(std::uint64_t{1} << 30);
    if (!ec) http::read(s.stream, s.buffer, parser, ec);
    if (ec) {
      beast::error_code ignored;
      s.stream.socket().close(ignored);
      s.open = false;
      if (attempt == 0) continue;
      throw airet::Error("http://" + host_ + ":" + std::to_string(port_) + std::string(target) +
                             ": " + ec.message(),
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
