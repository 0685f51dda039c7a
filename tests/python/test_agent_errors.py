"""Bad arrays and unsupported options: ValueError naming the array and index, NotImplementedError
naming the option."""
import numpy as np
import pytest

import airet
from airet import utils


def model():
    A = utils.obj_array_from_list([np.array([[0.9, 0.1, 0.5], [0.1, 0.9, 0.5]])])
    B = utils.obj_array(1)
    B[0] = np.zeros((3, 3, 2))
    B[0][:, :, 0] = np.eye(3)
    B[0][:, :, 1] = np.roll(np.eye(3), 1, axis=0)
    return A, B


def test_a_column_not_summing_to_one_is_named():
    A, B = model()
    A[0][0, 2] = 0.43
    with pytest.raises(ValueError, match=r"A\[0\]\[:\]\[2\]: column sums to 0\.93, not 1") as e:
        airet.Agent(A=A, B=B)
    assert isinstance(e.value, airet.ModelError)


def test_a_negative_transition_entry_is_named():
    A, B = model()
    B[0][:, 1, 1] = [-0.1, 1.1, 0.0]
    with pytest.raises(ValueError, match=r"B\[0\]\[0\]\[1\]\[1\]: negative entry -0\.1"):
        airet.Agent(A=A, B=B)


def test_wrong_shapes_are_named():
    A, B = model()
    with pytest.raises(ValueError, match=r"A\[0\]: state dimensions do not match"):
        airet.Agent(A=utils.obj_array_from_list([np.ones((2, 4)) / 2]), B=B)
    with pytest.raises(ValueError, match=r"B\[0\]: has 2 dimensions"):
        airet.Agent(A=A, B=utils.obj_array_from_list([np.eye(3)]))
    with pytest.raises(ValueError, match=r"E: has 3 entries, expected 2"):
        airet.Agent(A=A, B=B, E=np.ones(3) / 3)
    with pytest.raises(ValueError, match=r"D\[0\]"):
        airet.Agent(A=A, B=B, D=utils.obj_array_from_list([np.array([0.5, 0.5])]))
    with pytest.raises(ValueError, match=r"C\[0\]"):
        airet.Agent(A=A, B=B, C=utils.obj_array_from_list([np.zeros(5)]))
    with pytest.raises(ValueError, match="num_controls"):
        airet.Agent(A=A, B=B, num_controls=[3])


def test_nan_is_rejected():
    A, B = model()
    A[0][0, 0] = np.nan
    with pytest.raises(ValueError, match=r"A\[0\]\[0\]\[0\]: entry is not finite"):
        airet.Agent(A=A, B=B)


def test_an_observation_out_of_range_is_named():
    A, B = model()
    agent = airet.Agent(A=A, B=B)
    with pytest.raises(ValueError, match=r"obs\[0\]"):
        agent.infer_states([5])


def test_an_array_broken_after_construction_is_caught_on_the_next_call():
    A, B = model()
    agent = airet.Agent(A=A, B=B)
    agent.infer_states([0])
    agent.A[0][0, 1] = 0.5  # in place, as a pymdp user would
    with pytest.raises(ValueError, match=r"A\[0\]\[:\]\[1\]: column sums to 1\.4"):
        agent.infer_states([0])


@pytest.mark.parametrize("option,value", [("inference_algo", "VMP"), ("inference_algo", "BP")])
def test_unsupported_constructor_options_name_themselves(option, value):
    A, B = model()
    with pytest.raises(NotImplementedError, match=option):
        airet.Agent(A=A, B=B, **{option: value})


def test_unsupported_calls_name_themselves():
    A, B = model()
    agent = airet.Agent(A=A, B=B)
    with pytest.raises(NotImplementedError, match="distr_obs"):
        agent.infer_states([np.array([1.0, 0.0])], distr_obs=True)
    with pytest.raises(TypeError, match="one-hot"):
        agent.infer_states([np.array([1.0, 0.0])])


def test_unknown_modes_are_value_errors_not_silent():
    A, B = model()
    with pytest.raises(ValueError, match="sampling_mode"):
        airet.Agent(A=A, B=B, sampling_mode="greedy")
    with pytest.raises(ValueError, match="action_selection"):
        airet.Agent(A=A, B=B, action_selection="softmax")
    agent = airet.Agent(A=A, B=B)
    agent.infer_states([0])
    agent.infer_policies()
    agent.action_selection = "softmax"
    with pytest.raises(ValueError, match="action_selection"):
        agent.sample_action()


def test_learning_without_a_dirichlet_prior_is_refused():
    A, B = model()
    agent = airet.Agent(A=A, B=B)
    agent.infer_states([0])
    with pytest.raises(ValueError, match="pA"):
        agent.update_A([0])
