#include "data_dir.hpp"

#include <cstdlib>
#include <stdexcept>
#include <system_error>

namespace airet::app {
namespace {

bool has_data(const std::filesystem::path& dir) {
  std::error_code ec;
  return std::filesystem::is_directory(dir / "ontology", ec) &&
         std::filesystem::is_directory(dir / "worlds", ec);
}

}  // namespace

std::filesystem::path data_directory() {
  if (const char* env = std::getenv("AIRET_DATA_DIR"); env != nullptr && *env != '\0') {
    if (!has_data(env))
      throw std::runtime_error(std::string("AIRET_DATA_DIR=") + env +
                               ": no ontology/ and worlds/ folders there");
    return env;
  }
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const auto share = exe.parent_path().parent_path() / "share" / "airet";
    if (has_data(share)) return share;
  }
  if (has_data(std::filesystem::current_path(ec))) return std::filesystem::current_path(ec);
  throw std::runtime_error(
      "cannot find Airet's data (ontology/, worlds/, trees/, scenarios/): set AIRET_DATA_DIR");
}

}  // namespace airet::app
