// The service room's part of the command line: the transport of `--server URL` (remote.hpp).
// The token comes from $AIRET_TOKEN, else the first token in $AIRET_TOKEN_FILE; for https:// the
// server's certificate is checked against $AIRET_CA_FILE, else the system's authorities.
#include <cstdlib>
#include <fstream>
#include <iostream>

#include <nlohmann/json.hpp>

#include "airet/service/client.hpp"
#include "command.hpp"
#include "remote.hpp"

namespace airet::app {

namespace {

std::string token_from_environment() {
  if (const char* token = std::getenv("AIRET_TOKEN")) return token;
  if (const char* file = std::getenv("AIRET_TOKEN_FILE")) {
    std::ifstream in(file);
    for (std::string line; std::getline(in, line);)
      if (!line.empty() && line[0] != '#') return line;
  }
  return {};
}

int send(const RemoteCall& call) {
  // https://: the server's certificate is checked against $AIRET_CA_FILE when set.
  const char* ca = std::getenv("AIRET_CA_FILE");
  service::Client client(call.server, token_from_environment(), ca != nullptr ? ca : "");
  const auto reply = client.request(call.method, call.target, call.body);
  const auto doc = nlohmann::ordered_json::parse(reply.body, nullptr, false);
  if (reply.status == 200) {
    std::cout << (doc.is_discarded() ? reply.body : doc.dump(2)) << '\n';
    return 0;
  }
  std::string message = reply.body;
  if (doc.is_object() && doc.contains("error") && doc["error"].contains("message"))
    message = doc["error"]["message"].get<std::string>();
  std::cerr << "airet: " << call.server << " answered " << reply.status << ": " << message << '\n';
  if (call.json && !doc.is_discarded()) std::cout << doc.dump(2) << '\n';
  return 1;
}

}  // namespace

void add_service_commands(Commands& commands) {
  (void)commands;
  remote_transport() = send;
  remote_path_encoder() = service::encode_path_segment;
}

}  // namespace airet::app
