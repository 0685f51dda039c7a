#pragma once
// The scripting language of Script, ScriptCondition, Precondition and the _pre/_post attributes
// (BehaviorTree.CPP 4.10 semantics): `;`-separated statements, `:=` create, `=` assign,
// `+= -= *= /=`, arithmetic, bitwise, logic, chained comparison, `..` concatenation, `c ? a : b`,
// single- or double-quoted strings, true/false, registered enums, `@key` for the root blackboard.
// Hand-written lexer and recursive-descent parser; parse errors are reported at load time.
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <unordered_map>

#include "airet/bt/blackboard.hpp"

namespace airet::bt {

using ScriptingEnums = std::unordered_map<std::string, int>;

struct ScriptEnvironment {
  Blackboard::Ptr vars;
  std::shared_ptr<const ScriptingEnums> enums;
};

// Parsed script: evaluating it returns the value of the last statement.
using ScriptFunction = std::function<Any(ScriptEnvironment&)>;

// Parses `script`; on error, the message names the column and what was expected.
Expected<ScriptFunction> parseScript(std::string_view script);
// Parse and run in one go (throws RuntimeError on a syntax or evaluation error).
Any runScript(std::string_view script, ScriptEnvironment& env);
// Truth value of a script result as BT.CPP's cast<bool>() sees it.
bool scriptResultIsTrue(const Any& value);

}  // namespace airet::bt
