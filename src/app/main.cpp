#include <exception>
#include <iostream>
#include <memory>
#include <new>
#include <string_view>

#include "command.hpp"
#include "json_error.hpp"

namespace {

bool wants_json(int argc, char** argv) {
  for (int i = 1; i < argc; ++i)
    if (std::string_view(argv[i]) == "--json") return true;
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  // Only the subcommand the command line names is built (command.hpp); a second pass lists the
  // others by name when it names none of them.
  airet::app::Commands commands(argc, argv);
  std::unique_ptr<CLI::App> app;
  do {
    // Named, so that usage lines say `airet`, not the path the binary was started from.
    app = std::make_unique<CLI::App>(
        "Airet: knowledge-based action selection with active inference for mobile manipulation",
        "airet");
    app->require_subcommand(1);
    commands.begin(*app);
    CLI::App* bench = commands.add("bench", "Measure the cost of a room's hot paths");
    if (bench != nullptr) bench->require_subcommand(1);
    commands.set_bench(bench);
    airet::app::register_commands(commands);
  } while (!commands.complete());
  const bool json = wants_json(argc, argv);
  try {
    app->parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int status = app->exit(e);
    if (status != 0 && json)
      std::cout << airet::app::error_document("usage", e.what()).dump(2) << '\n';
    return status == 0 ? 0 : 2;
  } catch (const airet::app::ExitStatus& e) {
    return e.code;  // the command has printed its own report
  } catch (const std::bad_alloc&) {
    // Inputs are bounded before work starts; this is the last resort, said plainly.
    const char* message =
        "out of memory: the input needs more memory than this machine can give (std::bad_alloc)";
    std::cerr << "airet: " << message << '\n';
    if (json) std::cout << airet::app::error_document("out_of_memory", message).dump(2) << '\n';
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "airet: " << e.what() << '\n';
    if (json) std::cout << airet::app::error_document(e).dump(2) << '\n';
    return 1;
  }
  return 0;
}
