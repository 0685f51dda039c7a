#include <exception>
#include <iostream>

#include "command.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "Airet: knowledge-based action selection with active inference for mobile manipulation"};
  app.require_subcommand(1);
  CLI::App* bench = app.add_subcommand("bench", "Measure the cost of a room's hot paths");
  bench->require_subcommand(1);
  airet::app::register_commands(app, *bench);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int status = app.exit(e);
    return status == 0 ? 0 : 2;
  } catch (const airet::app::ExitStatus& e) {
    return e.code;
  } catch (const std::exception& e) {
    std::cerr << "airet: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
