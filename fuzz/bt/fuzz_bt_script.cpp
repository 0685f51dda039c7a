// libFuzzer target: the script lexer/parser, and evaluation of what parses.
#include <cstddef>
#include <cstdint>
#include <string>

#include "airet/bt/script.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string code(reinterpret_cast<const char*>(data), size);
  auto parsed = airet::bt::parseScript(code);
  if (!parsed) return 0;
  airet::bt::ScriptEnvironment env{
      airet::bt::Blackboard::create(),
      std::make_shared<airet::bt::ScriptingEnums>(airet::bt::ScriptingEnums{{"RED", 1}})};
  env.vars->set("x", 3);
  env.vars->set("s", std::string("abc"));
  try {
    parsed.value()(env);
  } catch (const std::exception&) {
  }
  return 0;
}
