#pragma once
// Runs the `airet` command line from a test and captures what it printed and its exit status.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

namespace airet::testing {

struct CliResult {
  int status = -1;  // exit status of the process
  std::string out;  // stdout
  std::string err;  // stderr
};

inline std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) {
    if (c == '\'')
      q += "'\\''";
    else
      q += c;
  }
  return q + "'";
}

inline std::string read_file_text(const std::filesystem::path& path) {
  std::string text;
  if (FILE* f = std::fopen(path.c_str(), "rb")) {
    std::array<char, 4096> buf{};
    for (std::size_t n; (n = std::fread(buf.data(), 1, buf.size(), f)) > 0;)
      text.append(buf.data(), n);
    std::fclose(f);
  }
  return text;
}

// run_cli({"kb", "check", "--kb", path}) runs AIRET_CLI with those arguments.
inline CliResult run_cli(const std::vector<std::string>& args) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("airet-cli-" + std::to_string(::getpid()) + "-" + std::to_string(std::rand()));
  std::filesystem::create_directories(dir);
  std::string command = shell_quote(AIRET_CLI);
  for (const auto& a : args) command += " " + shell_quote(a);
  command += " >" + shell_quote((dir / "out").string()) + " 2>" +
             shell_quote((dir / "err").string()) + " </dev/null";
  const int raw = std::system(command.c_str());
  CliResult result;
  result.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  result.out = read_file_text(dir / "out");
  result.err = read_file_text(dir / "err");
  std::filesystem::remove_all(dir);
  return result;
}

inline std::filesystem::path source_path(const std::string& relative) {
  return std::filesystem::path(AIRET_SOURCE_DIR) / relative;
}

}  // namespace airet::testing
