#include "airet/knowledge/diagnostic.hpp"

#include <algorithm>

namespace airet::knowledge {

const char* to_string(Severity severity) {
  switch (severity) {
    case Severity::Error:
      return "error";
    case Severity::Warning:
      return "warning";
    case Severity::Note:
      return "note";
  }
  return "error";
}

std::string Diagnostic::to_string() const {
  std::string out;
  if (!file.empty()) {
    out += file;
    if (line > 0) out += ":" + std::to_string(line);
    out += ": ";
  }
  out += knowledge::to_string(severity);
  out += ": ";
  out += message;
  return out;
}

bool has_errors(const std::vector<Diagnostic>& diagnostics) {
  return std::any_of(diagnostics.begin(), diagnostics.end(),
                     [](const Diagnostic& d) { return d.severity == Severity::Error; });
}

static std::string located(const SourceLocation& where, const std::string& message) {
  if (where.file.empty()) return message;
  std::string out = where.file;
  if (where.line > 0) out += ":" + std::to_string(where.line);
  return out + ": " + message;
}

KnowledgeError::KnowledgeError(const SourceLocation& where, const std::string& message)
    : airet::Error(located(where, message), "knowledge",
                   airet::SourceLocation{where.file, static_cast<int>(where.line), 0}) {}

UnknownNameError::UnknownNameError(const std::string& name, std::vector<std::string> suggestions,
                                   const std::string& message)
    : KnowledgeError(message, "unknown_name"), name_(name), suggestions_(std::move(suggestions)) {}

}  // namespace airet::knowledge
