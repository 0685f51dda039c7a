#pragma once
// Diagnostics and errors of the knowledge room. Every message names the file and the line it is
// about ("FILE:LINE: what is wrong") so that a user can open the file at the right place.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "airet/error.hpp"

namespace airet::knowledge {

enum class Severity : std::uint8_t { Error, Warning, Note };

// Where a triple or a statement came from. line is 0 when unknown (e.g. a run-time update).
struct SourceLocation {
  std::string file;
  unsigned line = 0;
};

struct Diagnostic {
  Severity severity = Severity::Error;
  std::string file;  // empty when the diagnostic is not about one file
  unsigned line = 0;
  std::string check;    // short machine-readable name: "syntax", "undeclared", "datatype",
                        // "prior-range", "dimension", "prior-cycle", "class-property", "dl", ...
  std::string message;  // what is wrong, naming the terms involved

  // "FILE:LINE: error: message" (parts that are unknown are left out).
  [[nodiscard]] std::string to_string() const;
};

[[nodiscard]] const char* to_string(Severity severity);
[[nodiscard]] bool has_errors(const std::vector<Diagnostic>& diagnostics);

// Thrown for malformed input and for invalid requests; what() is "FILE:LINE: what is wrong".
class KnowledgeError : public airet::Error {
 public:
  explicit KnowledgeError(const std::string& message) : airet::Error(message, "knowledge") {}
  KnowledgeError(const SourceLocation& where, const std::string& message);

 protected:
  KnowledgeError(const std::string& message, std::string kind)
      : airet::Error(message, std::move(kind)) {}
};

// A name (local, prefixed or full IRI) that matches no term, or more than one.
class UnknownNameError : public KnowledgeError {
 public:
  UnknownNameError(const std::string& name, std::vector<std::string> suggestions,
                   const std::string& message);
  [[nodiscard]] const std::string& name() const { return name_; }
  // Closest known names by edit distance, best first (may be empty).
  [[nodiscard]] const std::vector<std::string>& suggestions() const { return suggestions_; }

 private:
  std::string name_;
  std::vector<std::string> suggestions_;
};

}  // namespace airet::knowledge
