"""Thesis golden numbers, computed through the Python module."""
import math

import numpy as np
import pytest

import airet
from conftest import AIRLAB


def by_id(answer):
    return {a.id: a for a in answer.actions}


def test_section_2_2_1_expected_free_energy_of_the_two_plans():
    A = np.array([[0.9, 0.1], [0.1, 0.9]])
    C = np.array([1.0, 0.0])
    s1, s2 = np.array([0.95, 0.05]), np.array([0.05, 0.95])
    G1 = airet.risk(A @ s1, C) + airet.ambiguity(A, s1)
    G2 = airet.risk(A @ s2, C) + airet.ambiguity(A, s2)
    assert (A @ s1)[0] == pytest.approx(0.86, abs=1e-12)
    assert G1 == pytest.approx(5.08, abs=0.005)
    assert G2 == pytest.approx(31.6037, abs=5e-5)
    F = np.array([1.83, 1.83])
    G = np.array([G1, G2])
    no_pref = airet.softmax(airet.spm_log(np.array([1.0, 1.0])) - F - G)
    assert no_pref[0] > 0.99
    pref = airet.softmax(airet.spm_log(np.array([0.0, 1.0])) - F - G)
    assert pref[1] > 0.99
    assert pref[0] == pytest.approx(3.3112e-5, abs=1e-8)


def test_case_2_vacuum_pick_of_the_cereal_box():
    answer = airet.Reasoner(airet.KnowledgeBase(AIRLAB)).reason(
        robot="Tiago2", task="pick", object="CerealBox1")
    vacuum = by_id(answer)["PickVacBoxTiago2Left"]
    expected = 0.996 * 0.996 * 0.99 * 0.998 * 0.98 * 0.96 * 0.99 * 0.99 * 0.99 * 0.98
    assert vacuum.feasible and vacuum.gripper_type == "VacuumGripper"
    assert vacuum.prior == pytest.approx(0.876826, abs=5e-7)
    assert vacuum.prior == pytest.approx(expected, rel=1e-12)
    servo = by_id(answer)["PickServoBoxTiago2Right"]
    assert not servo.feasible and servo.prior == 1e-16
    assert [v.constraint for v in servo.violations] == ["ServoGripperMaxWidth"]


def test_case_4_left_servomotor_fault_sends_the_pick_to_the_right_arm():
    reasoner = airet.Reasoner(airet.KnowledgeBase(AIRLAB))
    before = by_id(reasoner.reason(robot="Tiago1", task="pick", object="TomatoBox1"))
    reasoner.report_fault("ServomotorLeftTiago1")
    after = by_id(reasoner.reason(robot="Tiago1", task="pick", object="TomatoBox1"))
    left, right = after["PickServoBoxTiago1Left"], after["PickServoBoxTiago1Right"]
    assert before["PickServoBoxTiago1Left"].prior == pytest.approx(0.8589, abs=2e-4)
    assert left.prior == pytest.approx(0.0259, abs=2e-4)
    assert left.prior == pytest.approx(before["PickServoBoxTiago1Left"].prior * 0.03 / 0.996,
                                       rel=1e-9)
    idle_threshold = math.exp(-1)  # Figure 4-7: idle and picking cross at E = e^-1 = 0.37
    assert left.prior < idle_threshold < right.prior
    servo = [f for f in left.factors if f.node == "ServomotorLeftTiago1"]
    assert len(servo) == 1 and servo[0].value == pytest.approx(0.03)
