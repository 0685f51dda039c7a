"""The few pymdp.utils helpers a model script needs (same names and behaviour as pymdp 0.0.7.1),
so that `from pymdp import utils` can become `from airet import utils`."""
import numpy as np


def obj_array(num_arr):
    return np.empty(num_arr, dtype=object)


def obj_array_zeros(shape_list):
    arr = obj_array(len(shape_list))
    for i, shape in enumerate(shape_list):
        arr[i] = np.zeros(shape)
    return arr


def obj_array_uniform(shape_list):
    arr = obj_array(len(shape_list))
    for i, shape in enumerate(shape_list):
        arr[i] = norm_dist(np.ones(shape))
    return arr


def obj_array_from_list(arr_list):
    arr = obj_array(len(arr_list))
    for i, a in enumerate(arr_list):
        arr[i] = a
    return arr


def is_obj_array(arr):
    return isinstance(arr, np.ndarray) and arr.dtype == object


def to_obj_array(arr):
    if is_obj_array(arr):
        return arr
    out = obj_array(1)
    out[0] = arr.squeeze()
    return out


def onehot(value, num_values):
    arr = np.zeros(num_values)
    arr[value] = 1.0
    return arr


def norm_dist(dist):
    return np.divide(dist, dist.sum(axis=0))


def norm_dist_obj_arr(obj_arr):
    out = obj_array(len(obj_arr))
    for i, a in enumerate(obj_arr):
        out[i] = norm_dist(a)
    return out


def random_A_matrix(num_obs, num_states):
    num_obs = [num_obs] if isinstance(num_obs, int) else num_obs
    num_states = [num_states] if isinstance(num_states, int) else num_states
    A = obj_array(len(num_obs))
    for m, n in enumerate(num_obs):
        A[m] = norm_dist(np.random.rand(n, *num_states))
    return A


def random_B_matrix(num_states, num_controls):
    num_states = [num_states] if isinstance(num_states, int) else num_states
    num_controls = [num_controls] if isinstance(num_controls, int) else num_controls
    B = obj_array(len(num_states))
    for f, n in enumerate(num_states):
        B[f] = norm_dist(np.random.rand(n, n, num_controls[f]))
    return B


def sample(probabilities):
    sample_onehot = np.random.multinomial(1, probabilities.squeeze())
    return np.where(sample_onehot == 1)[0][0]
