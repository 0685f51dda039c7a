#include "json_error.hpp"

#include <new>

#include "airet/error.hpp"

#include <charconv>

namespace airet::app {
namespace {

// Parses the digits at the start of `text` up to the next ':'; -1 if there are none.
int number_before_colon(std::string_view text, std::size_t& used) {
  const auto colon = text.find(':');
  if (colon == std::string_view::npos || colon == 0) return -1;
  int value = 0;
  const auto* end = text.data() + colon;
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec != std::errc() || ptr != end || value < 0) return -1;
  used = colon + 1;
  return value;
}

}  // namespace

std::optional<SourceLocation> location_in_message(std::string_view message,
                                                  std::string_view* rest) {
  // FILE is everything up to the first ':' followed by digits and ':'.
  for (std::size_t colon = message.find(':'); colon != std::string_view::npos;
       colon = message.find(':', colon + 1)) {
    std::size_t used = 0;
    const int line = number_before_colon(message.substr(colon + 1), used);
    if (line < 0) continue;
    SourceLocation where{std::string(message.substr(0, colon)), line, 0};
    std::size_t next = colon + 1 + used;
    std::size_t used_column = 0;
    const int column = number_before_colon(message.substr(next), used_column);
    if (column >= 0) {
      where.column = column;
      next += used_column;
    }
    // A URL's HOST:PORT ("cannot connect to https://127.0.0.1:8787: …") is no FILE:LINE.
    if (where.file.empty() || where.file.find('\n') != std::string::npos ||
        (where.file.find("://") != std::string::npos && where.file.rfind("file://", 0) != 0))
      return std::nullopt;
    if (rest != nullptr) {
      auto tail = message.substr(next);
      while (!tail.empty() && tail.front() == ' ') tail.remove_prefix(1);
      *rest = tail;
    }
    return where;
  }
  return std::nullopt;
}

}  // namespace airet::app

namespace airet::app {

nlohmann::ordered_json error_document(std::string_view kind, std::string_view message,
                                      const std::optional<SourceLocation>& where) {
  // The message never repeats its place: its "FILE:LINE[:COLUMN]: " (or "FILE: ") prefix goes to
  // file, line and column, whether the error carried its location or only wrote it in its text.
  std::optional<SourceLocation> place = where;
  std::string_view text = message;
  std::string_view rest;
  const auto written = location_in_message(message, &rest);
  if (!place) {
    place = written;
    if (written) text = rest;
  } else if (written && written->file == place->file) {
    text = rest;
    if (place->line <= 0) {
      place->line = written->line;
      place->column = written->column;
    }
  } else if (!place->file.empty() && message.size() > place->file.size() + 2 &&
             message.substr(0, place->file.size()) == place->file &&
             message.substr(place->file.size(), 2) == ": ") {
    text = message.substr(place->file.size() + 2);
  }
  nlohmann::ordered_json e = {{"kind", kind}, {"message", text}};
  e["file"] = place && !place->file.empty() ? nlohmann::ordered_json(place->file) : nullptr;
  e["line"] = place && place->line > 0 ? nlohmann::ordered_json(place->line) : nullptr;
  e["column"] = place && place->column > 0 ? nlohmann::ordered_json(place->column) : nullptr;
  return {{"error", e}};
}

nlohmann::json error_member(std::string_view kind, std::string_view message,
                            const std::optional<SourceLocation>& where) {
  return nlohmann::json::parse(error_document(kind, message, where)["error"].dump());
}

namespace {

// Every room's errors derive from airet::Error; what is left is the standard library's.
std::string_view standard_kind(const std::exception& e) {
  if (dynamic_cast<const std::bad_alloc*>(&e) != nullptr) return "out_of_memory";
  return "error";
}

}  // namespace

nlohmann::ordered_json error_document(const std::exception& error) {
  if (const auto* e = dynamic_cast<const Error*>(&error))
    return error_document(e->kind(), e->what(), e->location());
  return error_document(standard_kind(error), error.what());
}

}  // namespace airet::app
