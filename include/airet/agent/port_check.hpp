#pragma once
// Load-time checks of the Airet nodes' port values in a behaviour-tree file (and the files it
// includes), so that `predicate="isholding"` or `task="grab"` is reported at its file and line
// when the tree is loaded instead of failing at tick time with no location. With a knowledge base
// the robot, object, place and arm names are looked up too. Values that read the blackboard
// ("{object}") are checked only when `blackboard` gives them a value.
//
//   Reason        task ∈ pick | place | move; robot, object, target: known names
//   DesiredState  predicate ∈ isHolding | isPlacedAt | isAt | isReachable; side ∈ left | right;
//                 value a boolean; object, target: known names
//   IsHolding, IsReachable (object, arm), IsAt (location), IsPlacedAt (object, target): names
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "airet/error.hpp"
#include "airet/knowledge/knowledge_base.hpp"

namespace airet::agent {

struct PortProblem {
  std::string file;
  int line = 0;
  std::string message;                          // names the node, the port and what is wrong
  [[nodiscard]] std::string to_string() const;  // "FILE:LINE: error: message"
};

// Every problem in `tree_file` and the files it includes (<include path=…/>), in file order.
// kb may be null: then only the fixed vocabularies (task, predicate, side, value) are checked.
[[nodiscard]] std::vector<PortProblem> check_ports(
    const std::filesystem::path& tree_file, const knowledge::KnowledgeBase* kb = nullptr,
    const std::map<std::string, std::string>& blackboard = {});

// Throws airet::Error (kind "tree", located at the first problem, listing all) when there is any.
void require_valid_ports(const std::filesystem::path& tree_file,
                         const knowledge::KnowledgeBase* kb = nullptr,
                         const std::map<std::string, std::string>& blackboard = {});

}  // namespace airet::agent
