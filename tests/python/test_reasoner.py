"""airet.Reasoner: the same fields as `airet reason --json`, errors, faults, learning, threads."""
import json
import threading

import pytest

import airet
from conftest import AIRLAB, run_cli

ACTION_FIELDS = ["id", "action_type", "arm", "side", "gripper", "gripper_type", "feasible",
                 "decidable", "prior"]


def kb_args():
    return [arg for path in AIRLAB for arg in ("--kb", path)]


@pytest.mark.parametrize("robot,task,obj", [("Tiago1", "pick", "CerealBox1"),
                                            ("Tiago2", "pick", "CerealBox1"),
                                            ("Tiago2", "pick", "YoghurtBottle1"),
                                            ("Tiago1", "pick", "TomatoBox1")])
def test_answer_has_the_fields_of_reason_json(kb, robot, task, obj):
    answer = airet.Reasoner(kb).reason(robot=robot, task=task, object=obj)
    doc = run_cli("reason", *kb_args(), "--robot", robot, "--task", task, "--object", obj,
                  "--json", "--no-timing")
    assert answer.query == doc["query"]
    assert answer.idle == doc["idle"] and answer.idle_prior == doc["idle"]["prior"]
    assert len(answer.actions) == len(doc["actions"]) > 0
    for action, expected in zip(answer.actions, doc["actions"]):
        for field in ACTION_FIELDS:
            assert getattr(action, field) == expected[field], field
        assert len(action.violations) == len(expected["violations"])
        for v, e in zip(action.violations, expected["violations"]):
            for field in ("constraint", "kind", "subject", "value", "limit", "message"):
                assert getattr(v, field) == e[field], field
            assert v.missing == e.get("missing")
        assert [(f.node, f.value, f.parent) for f in action.factors] == \
            [(f["node"], f["value"], f["parent"]) for f in expected["factors"]]
    assert json.loads(answer.to_json(with_timing=False)) == doc


def test_unknown_robot_names_the_closest_ones(kb):
    with pytest.raises(airet.QueryError) as raised:
        airet.Reasoner(kb).reason(robot="Tiago3", task="pick", object="CerealBox1")
    assert "Tiago3" in str(raised.value)
    assert "Tiago1" in raised.value.suggestions
    assert isinstance(raised.value, airet.Error) and isinstance(raised.value, LookupError)


def test_unknown_task_is_a_value_error(kb):
    with pytest.raises(ValueError, match="task must be"):
        airet.Reasoner(kb).reason(robot="Tiago1", task="juggle", object="CerealBox1")


def test_fault_then_repair_restores_the_prior(kb):
    reasoner = airet.Reasoner(kb)
    query = dict(robot="Tiago1", task="pick", object="TomatoBox1")
    healthy = reasoner.reason(**query).actions[0].prior
    reasoner.report_fault("ServomotorLeftTiago1")
    assert reasoner.reason(**query).actions[0].prior < 0.05
    assert kb.value("ServomotorLeftTiago1", "airet:hasHealth") == "Failed"
    reasoner.report_repair("ServomotorLeftTiago1")
    assert reasoner.reason(**query).actions[0].prior == pytest.approx(healthy, rel=1e-12)


def test_record_outcome_learns_only_when_asked(kb):
    query = dict(robot="Tiago1", task="pick", object="TomatoBox1")
    assert airet.Reasoner(kb).record_outcome("PickServoBoxTiago1Left", False) is False
    learner = airet.Reasoner(kb, learning=True)
    before = learner.reason(**query).actions[0]
    assert learner.record_outcome(before.id, False) is True
    after = learner.reason(**query).actions[0]
    assert after.prior < before.prior


def test_evidence_is_hard_evidence(kb):
    reasoner = airet.Reasoner(kb)
    plain = reasoner.reason(robot="Tiago1", task="pick", object="TomatoBox1").actions[0]
    seen = reasoner.reason(robot="Tiago1", task="pick", object="TomatoBox1",
                           evidence={"ServomotorLeftTiago1": True}).actions[0]
    assert seen.prior > plain.prior


def test_threads_share_a_reasoner_safely(kb):
    reasoner = airet.Reasoner(kb)
    expected = reasoner.reason(robot="Tiago2", task="pick", object="CerealBox1").actions[0].prior
    results, errors = [], []

    def work():
        try:
            for _ in range(200):
                results.append(reasoner.reason(robot="Tiago2", task="pick",
                                               object="CerealBox1").actions[0].prior)
        except Exception as e:  # noqa: BLE001 - reported below
            errors.append(e)

    threads = [threading.Thread(target=work) for _ in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not errors
    assert len(results) == 800 and set(results) == {expected}
