from typing import Any, Optional, Sequence, Union

import numpy as np

_Obj = Union[np.ndarray, Sequence[np.ndarray]]

def construct_policies(num_controls: Sequence[int], policy_len: int = ...) -> list[np.ndarray]: ...

class Agent:
    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: np.ndarray
    E: np.ndarray
    pA: Optional[np.ndarray]
    pB: Optional[np.ndarray]
    pD: Optional[np.ndarray]
    qs: np.ndarray
    q_pi: Optional[np.ndarray]
    G: Optional[np.ndarray]
    action: Optional[np.ndarray]
    prev_actions: Optional[list[np.ndarray]]
    curr_timestep: int
    policies: list[np.ndarray]
    policy_len: int
    num_obs: list[int]
    num_states: list[int]
    num_controls: list[int]
    num_factors: int
    num_modalities: int
    control_fac_idx: list[int]
    gamma: float
    alpha: float
    use_utility: bool
    use_states_info_gain: bool
    use_param_info_gain: bool
    info_gain: str
    action_selection: str
    sampling_mode: str
    inference_algo: str
    inference_params: dict[str, Any]
    inference_horizon: int
    edge_handling_params: dict[str, bool]
    F: Optional[np.ndarray]             # MMP: variational free energy per policy
    latest_belief: Any                  # MMP: prior of the window's first step
    prev_obs: list[tuple[int, ...]]
    q_pi_hist: list[np.ndarray]
    modalities_to_learn: Union[str, Sequence[int]]
    factors_to_learn: Union[str, Sequence[int]]
    lr_pA: float
    lr_pB: float
    lr_pD: float
    seed: int
    rng: str
    qs_hist: list[np.ndarray]
    def __init__(self, A: _Obj, B: _Obj, C: Optional[_Obj] = ..., D: Optional[_Obj] = ...,
                 E: Optional[np.ndarray] = ..., pA: Optional[_Obj] = ..., pB: Optional[_Obj] = ...,
                 pD: Optional[_Obj] = ..., num_controls: Optional[Sequence[int]] = ...,
                 policy_len: int = ..., inference_horizon: int = ...,
                 control_fac_idx: Optional[Sequence[int]] = ...,
                 policies: Optional[Sequence[np.ndarray]] = ..., gamma: float = ...,
                 alpha: float = ..., use_utility: bool = ..., use_states_info_gain: bool = ...,
                 use_param_info_gain: bool = ..., action_selection: str = ...,
                 sampling_mode: str = ..., inference_algo: str = ...,
                 inference_params: Optional[dict[str, Any]] = ...,
                 modalities_to_learn: Union[str, Sequence[int]] = ..., lr_pA: float = ...,
                 factors_to_learn: Union[str, Sequence[int]] = ..., lr_pB: float = ...,
                 lr_pD: float = ..., use_BMA: bool = ..., policy_sep_prior: bool = ...,
                 save_belief_hist: bool = ..., *, info_gain: str = ..., seed: int = ...,
                 rng: str = ...) -> None: ...
    def reset(self, init_qs: Optional[_Obj] = ...) -> np.ndarray: ...
    def step_time(self) -> int: ...
    def infer_states(self, observation: Sequence[int], distr_obs: bool = ...) -> np.ndarray: ...
    def infer_policies(self) -> tuple[np.ndarray, np.ndarray]: ...
    def sample_action(self) -> np.ndarray: ...
    def update_A(self, obs: Sequence[int]) -> np.ndarray: ...
    def update_B(self, qs_prev: _Obj) -> np.ndarray: ...
    def update_D(self, qs_t0: Optional[_Obj] = ...) -> np.ndarray: ...
    def get_future_qs(self) -> np.ndarray: ...
    def set_latest_beliefs(self, last_belief: Any = ...) -> Any: ...
