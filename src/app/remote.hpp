#pragma once
// `--server URL`: `airet reason` and `airet kb show|set` sent to a running airetd instead of
// loading the knowledge themselves. service_commands.cpp (built with the service room) installs
// the transport; without that room --server is refused.
#include <functional>
#include <string>
#include <string_view>

#include <CLI/CLI.hpp>

namespace airet::app {

struct RemoteCall {
  std::string server;  // http://HOST:PORT
  std::string method, target, body;
  bool json = false;  // print the error document on stdout too
};

// Sends the call; prints the answer's JSON on stdout; returns the exit status (1 on a 4xx).
inline std::function<int(const RemoteCall&)>& remote_transport() {
  static std::function<int(const RemoteCall&)> transport;
  return transport;
}

inline int remote(const RemoteCall& call) {
  if (!remote_transport())
    throw CLI::ValidationError("--server", "this airet was built without the service room");
  return remote_transport()(call);
}

// A name as one URL path segment.
inline std::string path_segment(std::string_view text) {
  static constexpr char hex[] = "0123456789ABCDEF";
  std::string out;
  for (unsigned char c : text) {
    if ((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' ||
        c == '_' || c == '.' || c == '~' || c == ':') {
      out += static_cast<char>(c);
    } else {
      out += '%';
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  return out;
}

}  // namespace airet::app
