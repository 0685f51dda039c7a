#include <string>

#include "command.hpp"

namespace airet::app {

Commands::Commands(int argc, const char* const* argv) {
  // The top level and the groups take no option but -h/--help, so the subcommands are the first
  // two arguments that are not options (`airet -h kb` is kb's help).
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    if (arg.empty() || arg.front() == '-') continue;
    if (first_.empty()) {
      first_ = arg;
    } else {
      second_ = arg;
      break;
    }
  }
}

void Commands::begin(CLI::App& app) {
  app_ = &app;
  group_ = nullptr;
  bench_ = nullptr;
  found_first_ = found_second_ = children_ = false;
}

CLI::App* Commands::create(CLI::App& parent, std::string_view name, std::string_view description,
                           std::string_view wanted, bool all, bool& found) {
  const bool named = name == wanted;
  if (!named && !all) return nullptr;
  CLI::App* sub = parent.add_subcommand(std::string(name), std::string(description));
  if (!named) return nullptr;  // listed for help and errors only
  found = true;
  return sub;
}

CLI::App* Commands::add(std::string_view name, std::string_view description) {
  CLI::App* sub = create(*app_, name, description, first_, all_first_, found_first_);
  if (sub != nullptr) group_ = sub;
  return sub;
}

CLI::App* Commands::add(CLI::App* group, std::string_view name, std::string_view description) {
  if (group == nullptr || group != group_) return nullptr;
  children_ = true;
  return create(*group, name, description, second_, all_second_, found_second_);
}

bool Commands::complete() {
  if (!found_first_) {
    if (all_first_) return true;  // the second pass: nothing more to list
    all_first_ = true;
    return false;
  }
  // The named subcommand is a group (it declared children) and none of them is named.
  if (children_ && !found_second_ && !all_second_) {
    all_second_ = true;
    return false;
  }
  return true;
}

}  // namespace airet::app
