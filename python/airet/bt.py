"""Behaviour trees (BehaviorTree.CPP v4 XML) from Python: airet.bt.Factory, Tree, Blackboard,
TreeNode, NodeStatus. See docs/python.md and docs/bt.md."""
from ._core import bt as _bt

Factory = _bt.Factory
Tree = _bt.Tree
Blackboard = _bt.Blackboard
TreeNode = _bt.TreeNode
NodeStatus = _bt.NodeStatus
IDLE, RUNNING, SUCCESS, FAILURE, SKIPPED = (NodeStatus.IDLE, NodeStatus.RUNNING,
                                            NodeStatus.SUCCESS, NodeStatus.FAILURE,
                                            NodeStatus.SKIPPED)

__all__ = ["Factory", "Tree", "Blackboard", "TreeNode", "NodeStatus", "IDLE", "RUNNING",
           "SUCCESS", "FAILURE", "SKIPPED"]
