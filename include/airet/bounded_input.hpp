#pragma once
// Inputs are bounded before work starts: a file is read only up to a limit (so /dev/zero or a
// 100 MB world is refused by its size, not by memory exhaustion), and a value quoted in an error
// message is shortened (a 1 MB offending value is not echoed whole).
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <system_error>

namespace airet {

struct BoundedRead {
  bool opened = false;
  bool too_big = false;  // the file has more than `limit` bytes; `text` is then incomplete
  std::string text;
};

// Reads at most `limit` bytes of `path`. A regular file's size is checked before reading; an
// endless one (a device, a pipe) is cut after limit + 1 bytes.
inline BoundedRead read_bounded(const std::filesystem::path& path, std::size_t limit) {
  BoundedRead out;
  std::ifstream in(path, std::ios::binary);
  if (!in) return out;
  out.opened = true;
  std::error_code ec;
  if (std::filesystem::is_regular_file(path, ec)) {
    const auto size = std::filesystem::file_size(path, ec);
    if (!ec && size > limit) {
      out.too_big = true;
      return out;
    }
  }
  char chunk[1 << 16];
  while (in && out.text.size() <= limit) {
    in.read(chunk, sizeof chunk);
    out.text.append(chunk, static_cast<std::size_t>(in.gcount()));
  }
  if (out.text.size() > limit) {
    out.too_big = true;
    out.text.clear();
  }
  return out;
}

// "the limit of 4 MiB" style text for messages.
inline std::string byte_count(std::size_t bytes) {
  if (bytes >= (std::size_t{1} << 20) && bytes % (std::size_t{1} << 20) == 0)
    return std::to_string(bytes >> 20) + " MiB";
  return std::to_string(bytes) + " bytes";
}

// `value` as it should appear quoted in a message: whole when short, else its start (cut at a
// UTF-8 character boundary) and how long it was.
inline std::string shortened(std::string_view value, std::size_t max = 80) {
  if (value.size() <= max) return std::string(value);
  std::size_t cut = max;
  while (cut > 0 && (static_cast<unsigned char>(value[cut]) & 0xC0) == 0x80) --cut;
  return std::string(value.substr(0, cut)) + "… (" + std::to_string(value.size()) + " bytes)";
}

}  // namespace airet
