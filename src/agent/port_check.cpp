// Load-time checks of the Airet nodes' port values (include/airet/agent/port_check.hpp).
#include "airet/agent/port_check.hpp"

#include <algorithm>
#include <cctype>
#include <set>

#include <fmt/format.h>
#include <tinyxml2.h>

namespace airet::agent {

namespace {

namespace fs = std::filesystem;

// The fixed values a port takes (none: any value) and whether its value names a term.
struct PortRule {
  const char* port;
  std::vector<std::string> allowed;
  bool is_name = false;
};

const std::map<std::string, std::vector<PortRule>>& rules() {
  static const std::map<std::string, std::vector<PortRule>> r = {
      {"Reason",
       {{"task", {"pick", "place", "move"}},
        {"robot", {}, true},
        {"object", {}, true},
        {"target", {}, true}}},
      {"DesiredState",
       {{"predicate", {"isHolding", "isPlacedAt", "isAt", "isReachable"}},
        {"side", {"left", "right"}},
        {"value", {"true", "false", "1", "0"}},
        {"object", {}, true},
        {"target", {}, true}}},
      {"IsHolding", {{"object", {}, true}, {"arm", {}, true}}},
      {"IsReachable", {{"object", {}, true}, {"arm", {}, true}}},
      {"IsAt", {{"location", {}, true}}},
      {"IsPlacedAt", {{"object", {}, true}, {"target", {}, true}}},
  };
  return r;
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

std::string joined(const std::vector<std::string>& values, const char* sep) {
  std::string s;
  for (const auto& v : values) s += (s.empty() ? "" : sep) + v;
  return s;
}

// Locations (where a base moves to) are the world's, which the knowledge need not describe.
bool names_a_location(const tinyxml2::XMLElement& e, std::string_view node, std::string_view port) {
  const char* predicate = e.Attribute("predicate");
  const char* task = e.Attribute("task");
  return (node == "IsAt" && port == "location") ||
         (node == "DesiredState" && port == "target" && predicate &&
          std::string_view(predicate) == "isAt") ||
         (node == "Reason" && port == "object" && task && std::string_view(task) == "move");
}

struct Checker {
  const knowledge::KnowledgeBase* kb;
  const std::map<std::string, std::string>& blackboard;
  std::vector<PortProblem> out;
  std::set<fs::path> visited;

  void problem(const fs::path& file, int line, std::string message) {
    out.push_back({file.string(), line, std::move(message)});
  }

  // The value a port takes at load: the literal, the blackboard's value of "{key}", or nothing.
  std::optional<std::string> value_of(const std::string& text) const {
    if (text.size() >= 2 && text.front() == '{' && text.back() == '}') {
      const auto it = blackboard.find(text.substr(1, text.size() - 2));
      if (it == blackboard.end()) return std::nullopt;
      return it->second;
    }
    return text;
  }

  void check_node(const fs::path& file, const tinyxml2::XMLElement& e, const std::string& node,
                  const std::vector<PortRule>& node_rules) {
    const char* name_attr = e.Attribute("name");
    const std::string who =
        name_attr ? fmt::format("{} \"{}\"", node, name_attr) : fmt::format("{}", node);
    for (const PortRule& rule : node_rules) {
      const char* raw = e.Attribute(rule.port);
      if (raw == nullptr) continue;
      const auto value = value_of(raw);
      if (!value || value->empty()) continue;
      const bool from_blackboard = *value != raw;
      const std::string shown =
          from_blackboard ? fmt::format("\"{}\" (from {})", *value, raw) : "\"" + *value + "\"";
      if (!rule.allowed.empty()) {
        if (std::find(rule.allowed.begin(), rule.allowed.end(), *value) != rule.allowed.end())
          continue;
        std::string hint;
        for (const auto& a : rule.allowed)
          if (lower(a) == lower(*value)) hint = fmt::format(" (did you mean \"{}\"?)", a);
        problem(file, e.GetLineNum(),
                fmt::format("{}: {}={} is not one of {}{}", who, rule.port, shown,
                            joined(rule.allowed, " | "), hint));
        continue;
      }
      if (!rule.is_name || kb == nullptr || names_a_location(e, node, rule.port)) continue;
      // An arm may be given by its side.
      if (std::string_view(rule.port) == "arm" && (*value == "left" || *value == "right")) continue;
      if (kb->resolve(*value) != knowledge::kNoTerm) continue;
      const auto closest = kb->closest_names(*value);
      problem(file, e.GetLineNum(),
              fmt::format(
                  "{}: {}={} names nothing in the knowledge{}", who, rule.port, shown,
                  closest.empty() ? std::string() : " (closest: " + joined(closest, ", ") + ")"));
    }
  }

  void walk(const fs::path& file, const tinyxml2::XMLElement& e, int depth) {
    if (depth > 512) return;  // the bt room refuses deeper trees with its own message
    const std::string name = e.Name();
    if (name == "include") {
      if (const char* path = e.Attribute("path"); path && *path) {
        fs::path included = path;
        if (included.is_relative()) included = file.parent_path() / included;
        check_file(included);
      }
      return;
    }
    // A node written <Action ID="Reason" .../> as well as <Reason .../>.
    std::string id = name;
    if ((name == "Action" || name == "Condition") && e.Attribute("ID")) id = e.Attribute("ID");
    if (const auto it = rules().find(id); it != rules().end()) check_node(file, e, id, it->second);
    for (auto* child = e.FirstChildElement(); child; child = child->NextSiblingElement())
      walk(file, *child, depth + 1);
  }

  void check_file(const fs::path& file) {
    std::error_code ec;
    const fs::path key = fs::weakly_canonical(file, ec);
    if (!visited.insert(ec ? file : key).second) return;
    tinyxml2::XMLDocument doc;
    // Unreadable or malformed files are the bt room's to report, with its own messages.
    if (doc.LoadFile(file.c_str()) != tinyxml2::XML_SUCCESS || doc.RootElement() == nullptr) return;
    walk(file, *doc.RootElement(), 0);
  }
};

}  // namespace

std::string PortProblem::to_string() const {
  return fmt::format("{}:{}: error: {}", file, line, message);
}

std::vector<PortProblem> check_ports(const fs::path& tree_file, const knowledge::KnowledgeBase* kb,
                                     const std::map<std::string, std::string>& blackboard) {
  Checker c{kb, blackboard, {}, {}};
  c.check_file(tree_file);
  return c.out;
}

void require_valid_ports(const fs::path& tree_file, const knowledge::KnowledgeBase* kb,
                         const std::map<std::string, std::string>& blackboard) {
  const auto problems = check_ports(tree_file, kb, blackboard);
  if (problems.empty()) return;
  std::string message;
  for (const auto& p : problems) message += (message.empty() ? "" : "\n") + p.to_string();
  throw airet::Error(message, "tree",
                     airet::SourceLocation{problems.front().file, problems.front().line, 0});
}

}  // namespace airet::agent
