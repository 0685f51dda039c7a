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

// How a name becomes one URL path segment: service::encode_path_segment, installed with the
// transport (one encoder, the service room's). Without the room there is no transport either, so
// remote() refuses the call before the target is used.
inline std::function<std::string(std::string_view)>& remote_path_encoder() {
  static std::function<std::string(std::string_view)> encoder;
  return encoder;
}

inline std::string path_segment(std::string_view text) {
  return remote_path_encoder() ? remote_path_encoder()(text) : std::string(text);
}

}  // namespace airet::app
