"""pymdp 0.0.7.1's T-maze environment (pymdp/envs/tmaze.py), reproduced so that the tutorial runs
without pymdp: location factor (centre, left arm, right arm, cue arm) x reward condition; outcome
modalities location, reward (none, reward, loss) and cue."""
import numpy as np

from airet import utils

LOCATION_FACTOR_ID, TRIAL_FACTOR_ID = 0, 1
LOCATION_MODALITY_ID, REWARD_MODALITY_ID, CUE_MODALITY_ID = 0, 1, 2
REWARD_IDX, LOSS_IDX = 1, 2


class TMazeEnv:
    def __init__(self, reward_probs=None, rng=None):
        self.reward_probs = [0.98, 0.02] if reward_probs is None else reward_probs
        self.rng = rng if rng is not None else np.random.default_rng(0)
        self.num_states = [4, 2]
        self.num_locations = 4
        self.num_controls = [4, 1]
        self.num_reward_conditions = 2
        self.num_cues = 2
        self.num_obs = [4, 3, 2]
        self.num_factors = 2
        self.num_modalities = 3
        self._transition_dist = self._construct_transition_dist()
        self._likelihood_dist = self._construct_likelihood_dist()
        self._state = None

    def get_likelihood_dist(self):
        return self._likelihood_dist.copy()

    def get_transition_dist(self):
        return self._transition_dist.copy()

    def _sample(self, p):
        return int(self.rng.choice(len(p), p=p / p.sum()))

    def reset(self, reward_condition=None):
        if reward_condition is None:
            reward_condition = self._sample(np.ones(2) / 2)
        self.reward_condition = reward_condition
        self._state = utils.obj_array_from_list([utils.onehot(0, 4), utils.onehot(reward_condition, 2)])
        return self._get_observation()

    def step(self, actions):
        prob_states = [self._transition_dist[f][:, :, int(actions[f])].dot(s)
                       for f, s in enumerate(self._state)]
        state = [self._sample(ps) for ps in prob_states]
        self._state = utils.obj_array_from_list(
            [utils.onehot(state[0], 4), utils.onehot(state[1], 2)])
        return self._get_observation()

    def _get_observation(self):
        obs = []
        for A_m in self._likelihood_dist:
            p = np.einsum("oij,i,j->o", A_m, self._state[0], self._state[1])
            obs.append(self._sample(p))
        return obs

    def _construct_transition_dist(self):
        B_locs = np.eye(self.num_locations).reshape(self.num_locations, self.num_locations, 1)
        B_locs = np.tile(B_locs, (1, 1, self.num_locations)).transpose(1, 2, 0)
        B = utils.obj_array(self.num_factors)
        B[LOCATION_FACTOR_ID] = B_locs
        B[TRIAL_FACTOR_ID] = np.eye(2).reshape(2, 2, 1)
        return B

    def _construct_likelihood_dist(self):
        A = utils.obj_array_zeros([[o] + self.num_states for o in self.num_obs])
        for loc in range(4):
            for rc in range(2):
                if loc == 0:
                    A[REWARD_MODALITY_ID][0, loc, rc] = 1.0
                    A[CUE_MODALITY_ID][:, loc, rc] = 1.0 / self.num_obs[2]
                elif loc == 3:
                    A[REWARD_MODALITY_ID][0, loc, rc] = 1.0
                    A[CUE_MODALITY_ID][rc, loc, rc] = 1.0
                else:
                    if loc == rc + 1:
                        high, low = REWARD_IDX, LOSS_IDX
                    else:
                        high, low = LOSS_IDX, REWARD_IDX
                    A[REWARD_MODALITY_ID][high, loc, rc] = self.reward_probs[0]
                    A[REWARD_MODALITY_ID][low, loc, rc] = self.reward_probs[1]
                    A[CUE_MODALITY_ID][:, loc, rc] = 1.0 / self.num_obs[2]
                A[LOCATION_MODALITY_ID][loc, loc, rc] = 1.0
        return A
