"""Behaviour trees from Python: load and tick BT.CPP v4 XML, blackboards, nodes written in Python."""
import pytest

import airet
from airet.bt import NodeStatus
from conftest import SOURCE_DIR, run_cli

COUNTER_TREE = """
<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <Sequence>
      <Script code="total := 0"/>
      <Repeat num_cycles="3">
        <Add step="{step}" total="{total}"/>
      </Repeat>
      <IsAtLeast value="{total}" limit="6"/>
    </Sequence>
  </BehaviorTree>
</root>"""


def test_a_shipped_tree_gives_the_cli_s_result():
    path = SOURCE_DIR / "examples" / "trees" / "01_sequence_script.xml"
    tree = airet.bt.Factory().create_tree_from_file(path)
    status = tree.tick_while_running(0)
    cli = run_cli("bt", "run", str(path), "--json")
    assert status == NodeStatus.SUCCESS and cli["status"] == "SUCCESS"
    for key, value in cli["blackboard"].items():
        ours = tree.blackboard[key]
        assert (str(ours).lower() if isinstance(ours, bool) else
                f"{ours:.6f}" if isinstance(ours, float) else str(ours)) == value, key


def test_python_action_and_condition_nodes():
    factory = airet.bt.Factory()
    calls = []

    def add(node):
        calls.append(node.name)
        node.set_output("total", node.get_input("total", int) + node.get_input("step", int))
        return NodeStatus.SUCCESS

    factory.register_action("Add", add, inputs={"step": "1", "total": None}, outputs=["total"])
    factory.register_condition(
        "IsAtLeast", lambda node: node.get_input("value", float) >= node.get_input("limit", float),
        inputs=["value", "limit"])
    tree = factory.create_tree_from_text(COUNTER_TREE)
    tree.blackboard["step"] = 2
    assert tree.tick_while_running(0) == NodeStatus.SUCCESS
    assert calls == ["Add"] * 3 and tree.blackboard["total"] == 6
    tree.blackboard["step"] = 1
    assert tree.tick_while_running(0) == NodeStatus.FAILURE  # 3 < 6


def test_python_stateful_action_runs_over_several_ticks():
    factory = airet.bt.Factory()
    events = []

    class Move:
        def __init__(self):
            self.polls = 0

        def on_start(self, node):
            events.append("start " + node.get_input("goal"))
            return NodeStatus.RUNNING

        def on_running(self, node):
            self.polls += 1
            return NodeStatus.SUCCESS if self.polls == 2 else NodeStatus.RUNNING

        def on_halted(self, node):
            events.append("halted")

    factory.register_stateful_action("Move", Move, inputs=["goal"])
    tree = factory.create_tree_from_text(
        '<root BTCPP_format="4"><BehaviorTree ID="M"><Move goal="shelf"/></BehaviorTree></root>')
    statuses = [tree.tick_exactly_once() for _ in range(3)]
    assert statuses == [NodeStatus.RUNNING, NodeStatus.RUNNING, NodeStatus.SUCCESS]
    assert events == ["start shelf"]
    tree2 = factory.create_tree_from_text(
        '<root BTCPP_format="4"><BehaviorTree ID="M"><Move goal="door"/></BehaviorTree></root>')
    assert tree2.tick_exactly_once() == NodeStatus.RUNNING
    tree2.halt()
    assert events == ["start shelf", "start door", "halted"]


def test_an_exception_in_a_python_node_reaches_the_caller():
    factory = airet.bt.Factory()

    def broken(node):
        raise ZeroDivisionError("from the node")

    factory.register_action("Broken", broken)
    tree = factory.create_tree_from_text(
        '<root BTCPP_format="4"><BehaviorTree ID="M"><Broken/></BehaviorTree></root>')
    with pytest.raises(ZeroDivisionError, match="from the node"):
        tree.tick_once()


def test_load_errors_name_the_line():
    factory = airet.bt.Factory()
    with pytest.raises(airet.TreeError, match=r":3: .*NoSuchNode"):
        factory.create_tree_from_text(
            '<root BTCPP_format="4">\n<BehaviorTree ID="M">\n<NoSuchNode/>\n</BehaviorTree>\n</root>')
