#include "airet/service/tokens.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <fstream>
#include <string>

#include <openssl/crypto.h>
#include <openssl/sha.h>

#include "airet/error.hpp"

namespace airet::service {

namespace {

std::array<unsigned char, 32> digest(std::string_view text) {
  std::array<unsigned char, 32> d{};
  SHA256(reinterpret_cast<const unsigned char*>(text.data()), text.size(), d.data());
  return d;
}

}  // namespace

Tokens Tokens::load(const std::filesystem::path& file) {
  struct stat st {};
  if (::stat(file.c_str(), &st) != 0)
    throw airet::Error(file.string() + ": cannot read the token file", "config");
  if ((st.st_mode & 077) != 0)
    throw airet::Error(file.string() +
                           ": the token file may be read or written by others; "
                           "chmod 600 it",
                       "config");
  if (st.st_uid != ::geteuid())
    throw airet::Error(file.string() + ": the token file belongs to another user", "config");
  std::ifstream in(file);
  if (!in) throw airet::Error(file.string() + ": cannot read the token file", "config");
  Tokens tokens;
  std::string line;
  while (std::getline(in, line)) {
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ' || line.back() == '\t'))
      line.pop_back();
    const auto first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#') continue;
    tokens.digests_.push_back(digest(std::string_view(line).substr(first)));
  }
  if (tokens.digests_.empty())
    throw airet::Error(file.string() + ": the token file holds no token", "config");
  return tokens;
}

bool Tokens::accepts(std::string_view header) const {
  constexpr std::string_view scheme = "Bearer ";
  if (header.size() <= scheme.size() || header.substr(0, scheme.size()) != scheme) return false;
  const auto presented = digest(header.substr(scheme.size()));
  bool ok = false;
  for (const auto& d : digests_)  // every token compared, whichever matches
    ok |= CRYPTO_memcmp(d.data(), presented.data(), d.size()) == 0;
  return ok;
}

}  // namespace airet::service
