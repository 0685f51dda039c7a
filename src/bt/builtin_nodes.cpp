// Registration of the built-in nodes of BehaviorTree.CPP 4.10. Each node lives in its own file
// under controls/, decorators/ and actions/ (the layout of BehaviorTree.CPP).
#include "builtin_nodes.hpp"

#include "actions/always_node.hpp"
#include "actions/script_node.hpp"
#include "actions/set_blackboard_node.hpp"
#include "actions/sleep_node.hpp"
#include "actions/unset_blackboard_node.hpp"
#include "actions/was_entry_updated_node.hpp"
#include "controls/if_then_else_node.hpp"
#include "controls/parallel_all_node.hpp"
#include "controls/parallel_node.hpp"
#include "controls/reactive_node.hpp"
#include "controls/sequence_with_memory_node.hpp"
#include "controls/short_circuit_node.hpp"
#include "controls/switch_node.hpp"
#include "controls/try_catch_node.hpp"
#include "controls/while_do_else_node.hpp"
#include "decorators/delay_node.hpp"
#include "decorators/entry_updated_node.hpp"
#include "decorators/force_node.hpp"
#include "decorators/inverter_node.hpp"
#include "decorators/keep_running_until_failure_node.hpp"
#include "decorators/loop_node.hpp"
#include "decorators/precondition_node.hpp"
#include "decorators/repeat_node.hpp"
#include "decorators/retry_node.hpp"
#include "decorators/run_once_node.hpp"
#include "decorators/subtree_node.hpp"
#include "decorators/timeout_node.hpp"

namespace airet::bt {
namespace {

// Registers a built-in. Its ports (names, types, defaults and descriptions) are those of BT.CPP
// 4.10's providedPorts() in include/behaviortree_cpp/{controls,decorators,actions}/*.h, the
// interface Groot2 shows; `ports` iterates in BT.CPP's order (model_ports.hpp).
template <class T, class... Extra>
void add(BehaviorTreeFactory& f, const std::string& id, NodeType type, const ModelPorts& ports,
         Extra... extra) {
  TreeNodeManifest m;
  m.registration_ID = id;
  m.type = type;
  for (const auto& [name, info] : ports) {
    m.ports.emplace(name, info);
    m.port_order.push_back(name);
  }
  f.registerBuilder(std::move(m), [=](const std::string& name, const NodeConfig& config) {
    return std::unique_ptr<TreeNode>(std::make_unique<T>(name, config, extra...));
  });
}

}  // namespace

bool builtinChildCount(const std::string& id, size_t& min_children, size_t& max_children) {
  if (id == "IfThenElse" || id == "WhileDoElse") {
    min_children = 2;
    max_children = 3;
    return true;
  }
  if (id == "TryCatch") {
    min_children = 2;
    max_children = 0;
    return true;
  }
  if (id.size() == 7 && id.rfind("Switch", 0) == 0 && id[6] >= '2' && id[6] <= '6') {
    min_children = max_children = static_cast<size_t>(id[6] - '0') + 1;
    return true;
  }
  return false;
}

void registerBuiltinNodes(BehaviorTreeFactory& f) {
  const auto C = NodeType::CONTROL, D = NodeType::DECORATOR, A = NodeType::ACTION,
             K = NodeType::CONDITION;
  add<ShortCircuitNode>(f, "Sequence", C, {}, false, NodeStatus::FAILURE);
  add<ShortCircuitNode>(f, "AsyncSequence", C, {}, true, NodeStatus::FAILURE);
  add<SequenceWithMemoryNode>(f, "SequenceWithMemory", C, {});
  add<ReactiveNode>(f, "ReactiveSequence", C, {}, true);
  add<ShortCircuitNode>(f, "Fallback", C, {}, false, NodeStatus::SUCCESS);
  add<ShortCircuitNode>(f, "AsyncFallback", C, {}, true, NodeStatus::SUCCESS);
  add<ReactiveNode>(f, "ReactiveFallback", C, {}, false);
  add<ParallelNode>(f, "Parallel", C, ParallelNode::providedPorts());
  add<ParallelAllNode>(f, "ParallelAll", C, ParallelAllNode::providedPorts());
  add<IfThenElseNode>(f, "IfThenElse", C, {});
  add<WhileDoElseNode>(f, "WhileDoElse", C, {});
  add<SwitchNode<2>>(f, "Switch2", C, SwitchNode<2>::providedPorts());
  add<SwitchNode<3>>(f, "Switch3", C, SwitchNode<3>::providedPorts());
  add<SwitchNode<4>>(f, "Switch4", C, SwitchNode<4>::providedPorts());
  add<SwitchNode<5>>(f, "Switch5", C, SwitchNode<5>::providedPorts());
  add<SwitchNode<6>>(f, "Switch6", C, SwitchNode<6>::providedPorts());
  add<TryCatchNode>(f, "TryCatch", C, TryCatchNode::providedPorts());

  add<InverterNode>(f, "Inverter", D, {});
  add<ForceNode>(f, "ForceSuccess", D, {}, NodeStatus::SUCCESS);
  add<ForceNode>(f, "ForceFailure", D, {}, NodeStatus::FAILURE);
  add<RetryNode>(f, "RetryUntilSuccessful", D, RetryNode::providedPorts());
  add<RepeatNode>(f, "Repeat", D, RepeatNode::providedPorts());
  add<KeepRunningUntilFailureNode>(f, "KeepRunningUntilFailure", D, {});
  add<TimeoutNode>(f, "Timeout", D, TimeoutNode::providedPorts());
  add<DelayNode>(f, "Delay", D, DelayNode::providedPorts());
  add<RunOnceNode>(f, "RunOnce", D, RunOnceNode::providedPorts());
  add<PreconditionNode>(f, "Precondition", D, PreconditionNode::providedPorts());
  add<EntryUpdatedDecorator>(f, "SkipUnlessUpdated", D, EntryUpdatedDecorator::providedPorts(),
                             NodeStatus::SKIPPED);
  add<EntryUpdatedDecorator>(f, "WaitValueUpdate", D, EntryUpdatedDecorator::providedPorts(),
                             NodeStatus::RUNNING);
  add<LoopNode<int>>(f, "LoopInt", D, LoopNode<int>::providedPorts());
  add<LoopNode<bool>>(f, "LoopBool", D, LoopNode<bool>::providedPorts());
  add<LoopNode<double>>(f, "LoopDouble", D, LoopNode<double>::providedPorts());
  add<LoopNode<std::string>>(f, "LoopString", D, LoopNode<std::string>::providedPorts());
  {
    // BT.CPP's SubTreeNode::providedPorts() (src/decorators/subtree_node.cpp): its only declared
    // port; the other attributes of a <SubTree> are remappings.
    PortInfo autoremap(PortDirection::INPUT, typeid(bool), detail::makeConverter<bool>());
    autoremap.setDefault("false");
    autoremap.setDescription("If true, all the ports with the same name will be remapped");
    add<SubTreeNode>(f, "SubTree", NodeType::SUBTREE, ModelPorts{{"_autoremap", autoremap}});
  }

  add<AlwaysNode>(f, "AlwaysSuccess", A, {}, NodeStatus::SUCCESS);
  add<AlwaysNode>(f, "AlwaysFailure", A, {}, NodeStatus::FAILURE);
  add<ScriptNode>(f, "Script", A, ScriptNode::providedPorts(), false);
  add<ScriptNode>(f, "ScriptCondition", K, ScriptNode::conditionPorts(), true);
  add<SetBlackboardNode>(f, "SetBlackboard", A, SetBlackboardNode::providedPorts());
  add<UnsetBlackboardNode>(f, "UnsetBlackboard", A, UnsetBlackboardNode::providedPorts());
  add<SleepNode>(f, "Sleep", A, SleepNode::providedPorts());
  add<WasEntryUpdatedNode>(f, "WasEntryUpdated", A, WasEntryUpdatedNode::providedPorts());
}

}  // namespace airet::bt
