// airetd's YAML configuration (see config.hpp), checked key by key with the line of each error.
#include "airet/service/config.hpp"

#include <charconv>
#include <limits>
#include <set>

#include <yaml-cpp/yaml.h>

#include "airet/error.hpp"

namespace airet::service {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void fail(const fs::path& file, const YAML::Mark& mark, const std::string& message) {
  const int line = mark.line >= 0 ? mark.line + 1 : 0;
  const int column = mark.column >= 0 ? mark.column + 1 : 0;
  throw airet::Error(file.string() + ":" + std::to_string(line) + ": " + message, "config",
                     SourceLocation{file.string(), line, column});
}

std::string scalar(const fs::path& file, const YAML::Node& node, const std::string& key) {
  if (!node.IsScalar()) fail(file, node.Mark(), "'" + key + "' must be a single value");
  return node.Scalar();
}

fs::path path_value(const fs::path& file, const YAML::Node& node, const std::string& key) {
  const fs::path p = scalar(file, node, key);
  if (p.empty()) fail(file, node.Mark(), "'" + key + "' is empty");
  return p.is_absolute() ? p : file.parent_path() / p;
}

long long integer(const fs::path& file, const YAML::Node& node, const std::string& key,
                  long long low, long long high) {
  const std::string text = scalar(file, node, key);
  long long v = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || ptr != text.data() + text.size() || v < low || v > high)
    fail(file, node.Mark(),
         "'" + key + "' must be an integer in " + std::to_string(low) + ".." +
             std::to_string(high) + ", not '" + text + "'");
  return v;
}

bool boolean(const fs::path& file, const YAML::Node& node, const std::string& key) {
  const std::string text = scalar(file, node, key);
  if (text == "true") return true;
  if (text == "false") return false;
  fail(file, node.Mark(), "'" + key + "' must be true or false, not '" + text + "'");
}

void check_keys(const fs::path& file, const YAML::Node& map, const std::set<std::string>& known,
                const std::string& where) {
  if (!map.IsMap()) fail(file, map.Mark(), where + " must be a mapping of keys to values");
  for (const auto& item : map) {
    const std::string key = item.first.Scalar();
    if (!known.count(key)) {
      std::string names;
      for (const auto& k : known) names += (names.empty() ? "" : ", ") + k;
      fail(file, item.first.Mark(),
           "unknown key '" + key + "' in " + where + " (known: " + names + ")");
    }
  }
}

}  // namespace

void parse_listen(std::string_view text, ServerOptions& server, std::string_view where) {
  const auto colon = text.rfind(':');
  auto bad = [&]() {
    throw airet::Error(std::string(where) + ": listen address '" + std::string(text) +
                           "' is not HOST:PORT (e.g. 127.0.0.1:8787, [::1]:8787)",
                       "config");
  };
  if (colon == std::string_view::npos || colon == 0) bad();
  std::string host(text.substr(0, colon));
  if (host.front() == '[') {
    if (host.back() != ']') bad();
    host = host.substr(1, host.size() - 2);
  }
  const auto port_text = text.substr(colon + 1);
  unsigned port = 0;
  const auto [ptr, ec] =
      std::from_chars(port_text.data(), port_text.data() + port_text.size(), port);
  if (port_text.empty() || ec != std::errc() || ptr != port_text.data() + port_text.size() ||
      port > 65535)
    bad();
  server.host = host;
  server.port = static_cast<std::uint16_t>(port);
}

void read_config_file(const fs::path& file, DaemonConfig& config) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(file.string());
  } catch (const YAML::BadFile&) {
    throw airet::Error(file.string() + ": cannot read the configuration file", "config");
  } catch (const YAML::Exception& e) {
    fail(file, e.mark, e.msg);
  }
  if (root.IsNull()) return;  // an empty file changes nothing
  check_keys(file, root,
             {"listen", "kb", "catalog", "journal", "token_file", "port_file", "open_reads",
              "threads", "limits", "tls"},
             "the configuration");
  for (const auto& item : root) {
    const std::string key = item.first.Scalar();
    const YAML::Node& v = item.second;
    if (key == "listen") {
      parse_listen(scalar(file, v, key), config.server,
                   file.string() + ":" + std::to_string(v.Mark().line + 1));
    } else if (key == "kb" || key == "catalog") {
      auto& list = key == "kb" ? config.service.kb : config.service.catalogs;
      list.clear();
      if (v.IsScalar()) {
        list.push_back(path_value(file, v, key));
      } else if (v.IsSequence()) {
        for (const auto& p : v) list.push_back(path_value(file, p, key));
      } else {
        fail(file, v.Mark(), "'" + key + "' must be a path or a list of paths");
      }
      for (const auto& p : list) {
        std::error_code ec;
        if (!fs::exists(p, ec)) fail(file, v.Mark(), "'" + key + "': no such path " + p.string());
      }
    } else if (key == "journal") {
      config.service.journal = path_value(file, v, key);
    } else if (key == "token_file") {
      config.token_file = path_value(file, v, key);
    } else if (key == "port_file") {
      config.port_file = path_value(file, v, key);
    } else if (key == "open_reads") {
      config.server.open_reads = boolean(file, v, key);
    } else if (key == "threads") {
      config.server.threads = static_cast<unsigned>(integer(file, v, key, 1, 64));
    } else if (key == "tls") {
      check_keys(file, v, {"certificate", "key"}, "'tls'");
      for (const auto& entry : v) {
        const auto name = entry.first.as<std::string>();
        const auto p = path_value(file, entry.second, name);
        std::error_code ec;
        if (!fs::is_regular_file(p, ec))
          fail(file, entry.second.Mark(), "'tls." + name + "': no such file " + p.string());
        (name == "certificate" ? config.server.tls_certificate : config.server.tls_key) = p;
      }
    } else if (key == "limits") {
      check_keys(file, v,
                 {"body_bytes", "header_bytes", "request_timeout_ms", "idle_timeout_ms",
                  "drain_timeout_ms", "max_connections"},
                 "'limits'");
      for (const auto& limit : v) {
        const std::string name = limit.first.Scalar();
        const YAML::Node& n = limit.second;
        constexpr long long big = std::numeric_limits<int>::max();
        if (name == "body_bytes")
          config.server.body_limit =
              static_cast<std::size_t>(integer(file, n, name, 16, 1LL << 30));
        else if (name == "header_bytes")
          config.server.header_limit =
              static_cast<std::size_t>(integer(file, n, name, 512, 1 << 20));
        else if (name == "request_timeout_ms")
          config.server.request_timeout = std::chrono::milliseconds(integer(file, n, name, 1, big));
        else if (name == "idle_timeout_ms")
          config.server.idle_timeout = std::chrono::milliseconds(integer(file, n, name, 1, big));
        else if (name == "drain_timeout_ms")
          config.server.drain_timeout = std::chrono::milliseconds(integer(file, n, name, 0, big));
        else if (name == "max_connections")
          config.server.max_connections =
              static_cast<std::size_t>(integer(file, n, name, 1, 1'000'000));
      }
    }
  }
}

}  // namespace airet::service
