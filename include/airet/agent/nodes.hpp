#pragma once
// The Airet behaviour-tree nodes (thesis §4-2-2, Figure 4-5), registered with typed ports so that
// `airet bt nodes` lists them for Groot2:
//   Reason          robot, task, object, target → priors (E per candidate action + explanation)
//   DesiredState    an encoded desire (predicate, object, target, value) reached by adaptive action
//                   selection with the priors; RUNNING while a skill runs, SUCCESS when the state
//                   is observed, FAILURE when it cannot be reached; halting cancels the skill
//   UpdateKnowledge fault reports from fault detection → knowledge updates (Airet mode)
//   IsHolding, IsReachable, IsAt, IsPlacedAt   conditions on the observed predicates
#include "airet/agent/context.hpp"
#include "airet/bt/factory.hpp"

namespace airet::agent {

// Registers the nodes above; they act through `context`, which must outlive every tree built.
// (To list their models only, e.g. for Groot2's palette, any context will do.)
void register_agent_nodes(bt::BehaviorTreeFactory& factory, AgentContext& context);

}  // namespace airet::agent
