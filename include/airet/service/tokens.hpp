#pragma once
// Bearer tokens for airetd: read from a file that only its owner may read or write (one token a
// line, '#' comments), compared in constant time (OpenSSL's CRYPTO_memcmp over SHA-256 digests,
// so neither the content nor the length of a token leaks through timing).
#include <array>
#include <filesystem>
#include <string_view>
#include <vector>

namespace airet::service {

class Tokens {
 public:
  Tokens() = default;
  // Throws airet::Error ("config") naming the file when it is missing, readable or writable by
  // group or others, not owned by the caller, or holds no token.
  static Tokens load(const std::filesystem::path& file);
  [[nodiscard]] bool empty() const { return digests_.empty(); }
  // `header` is the Authorization header's value ("Bearer TOKEN").
  [[nodiscard]] bool accepts(std::string_view header) const;

 private:
  std::vector<std::array<unsigned char, 32>> digests_;
};

}  // namespace airet::service
