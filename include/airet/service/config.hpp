#pragma once
// airetd's configuration: a YAML file (packaging/airetd.yaml shows every key) and the command
// line, which overrides it. Every error names the file and line ("airetd.yaml:4: ...").
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "airet/service/server.hpp"
#include "airet/service/service.hpp"

namespace airet::service {

struct DaemonConfig {
  ServiceOptions service;
  ServerOptions server;              // tokens are read from token_file by the daemon
  std::filesystem::path token_file;  // owner-only, one token a line
  std::filesystem::path port_file;   // written (atomically) with the bound port once listening
};

// Reads `file` into `config` (keys absent from the file keep their value). Relative paths are
// taken from the file's folder. Throws airet::Error (kind "config", with the file and line).
void read_config_file(const std::filesystem::path& file, DaemonConfig& config);

// "HOST:PORT" or "[IPv6]:PORT" into config.server.host and .port; throws airet::Error
// ("config") naming `where` when it is not one.
void parse_listen(std::string_view text, ServerOptions& server, std::string_view where);

}  // namespace airet::service
