#pragma once
// The one shape of a failed command's JSON document (with --json, on stdout, besides the human
// message on stderr):
//   {"error": {"kind": "knowledge", "message": "...", "file": "a.ttl", "line": 3, "column": null}}
#include <exception>
#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "airet/error.hpp"

namespace airet::app {

// The "FILE:LINE[:COLUMN]: " prefix of a message, when it has one (for errors whose room wrote
// the place into the text only). The message without the prefix goes to `rest`.
std::optional<SourceLocation> location_in_message(std::string_view message,
                                                  std::string_view* rest = nullptr);

// kind: the airet::Error's kind, "usage" for a command-line error, "error" for anything else.
nlohmann::ordered_json error_document(std::string_view kind, std::string_view message,
                                      const std::optional<SourceLocation>& where = std::nullopt);
nlohmann::ordered_json error_document(const std::exception& error);
// The inner {"kind", "message", "file", "line", "column"} object, for a command whose --json
// report is a document of its own (`kb check`): it adds it as the report's "error" member.
nlohmann::json error_member(std::string_view kind, std::string_view message,
                            const std::optional<SourceLocation>& where = std::nullopt);

}  // namespace airet::app
