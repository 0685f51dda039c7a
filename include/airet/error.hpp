#pragma once
// The one exception root of Airet. Every room's errors derive from airet::Error, so that a caller
// can catch them all in one place and tell them apart by a machine-readable kind ("knowledge",
// "tree", "model", "world", "query", "scenario", ...). what() is the human message as the room
// wrote it ("FILE:LINE: what is wrong" where an input is at fault); location() carries the same
// place as data when the room knows it.
#include <optional>
#include <stdexcept>
#include <string>

namespace airet {

struct SourceLocation {
  std::string file;
  int line = 0;    // 1-based; 0 when unknown
  int column = 0;  // 1-based; 0 when unknown
};

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message, std::string kind = "error",
                 std::optional<SourceLocation> where = std::nullopt)
      : std::runtime_error(message), kind_(std::move(kind)), where_(std::move(where)) {}

  const std::string& kind() const noexcept { return kind_; }
  const std::optional<SourceLocation>& location() const noexcept { return where_; }

 private:
  std::string kind_;
  std::optional<SourceLocation> where_;
};

}  // namespace airet
