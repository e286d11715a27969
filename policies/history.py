"""Observation history: the action taken before each observation, and a stack of the last frames.

One observation cannot tell how long a command takes to act: under action latency the state that
follows an action is the one an earlier action made.  A policy that sees its own last actions and
its last observations can tell (and a recurrent policy, sb3-contrib's ``RecurrentPPO`` --
``--algo ppo_lstm``, rl-zoo's name -- can learn what to remember).  Two options, in the run
config, the hyperparameter YAML and the CLI:

* ``past_action``: each observation carries the action the policy took before it (zeros at an
  episode's start), in the normalized action space -- :class:`PastActionVecEnv` in training,
  :class:`PastActionWrapper` in rl-baselines3-zoo's ``env_wrapper`` (after the residual wrapper);
* ``frame_stack: k``: the policy sees its last ``k`` observations, oldest first, the frames before
  an episode's first being zeros -- SB3's ``VecFrameStack`` as rl-zoo applies its own
  ``frame_stack``: above ``VecNormalize``, so the frames are normalized observations.

The order is the same in training, in rl-zoo and in evaluation: env -> residual (base action
appended) -> past action -> ``VecNormalize`` -> frame stack.  :class:`History` is the evaluation
side: the policy's own memory of one episode (its past action, its frames, a recurrent state),
cleared by ``reset``.
"""

from __future__ import annotations

import numpy as np

from gaitgym.policies.residual import augmented_space  # the observation with an action appended

__all__ = ["WRAPPER", "History", "PastActionVecEnv", "PastActionWrapper", "check_frame_stack", "stacked_space"]

WRAPPER = "gaitgym.policies.history.PastActionWrapper"  # its name in rl-zoo's env_wrapper


def check_frame_stack(k) -> int:
    if isinstance(k, bool) or not isinstance(k, int) or not 1 <= k <= 64:
        raise ValueError(f"frame_stack must be an integer from 1 (no stack) to 64, got {k!r}")
    return k


def _frames(n: int, k: int, size: int):
    """SB3's ``StackedObservations`` of ``n`` rows of ``size``-long observations, ``k`` frames."""
    from gymnasium import spaces
    from stable_baselines3.common.vec_env.stacked_observations import StackedObservations

    return StackedObservations(n, k, spaces.Box(-np.inf, np.inf, (size,), np.float32))


def stacked_space(space, k: int):
    """``space`` as a ``k``-frame stack sees it (SB3's ``StackedObservations``: the frames side by side)."""
    if k == 1:
        return space
    from stable_baselines3.common.vec_env.stacked_observations import StackedObservations

    return StackedObservations(1, k, space).stacked_observation_space


def _gym_wrapper():
    import gymnasium as gym

    return gym.Wrapper


class PastActionWrapper(_gym_wrapper()):
    """One env whose observation carries the action taken before it (module docstring)."""

    def __init__(self, env):
        super().__init__(env)
        self.observation_space = augmented_space(env.observation_space, env.action_space)
        self._zero = np.zeros(env.action_space.shape, dtype=self.observation_space.dtype)

    def reset(self, *, seed=None, options=None):
        obs, info = self.env.reset(seed=seed, options=options)
        return np.concatenate([obs, self._zero]).astype(self.observation_space.dtype), info

    def step(self, action):
        action = np.clip(action, self.action_space.low, self.action_space.high)
        obs, reward, terminated, truncated, info = self.env.step(action)
        return np.concatenate([obs, action]).astype(self.observation_space.dtype), reward, terminated, truncated, info


def _vec_env_wrapper():
    from stable_baselines3.common.vec_env import VecEnvWrapper

    return VecEnvWrapper


class PastActionVecEnv(_vec_env_wrapper()):
    """SB3 vector env whose observations carry the action taken before them (module docstring)."""

    def __init__(self, venv):
        super().__init__(venv, observation_space=augmented_space(venv.observation_space, venv.action_space))
        self._actions = np.zeros((venv.num_envs, *venv.action_space.shape), dtype=self.observation_space.dtype)

    def reset(self):
        self._actions[:] = 0.0
        return np.concatenate([self.venv.reset(), self._actions], -1).astype(self.observation_space.dtype)

    def step_async(self, actions) -> None:
        self._actions = np.clip(actions, self.action_space.low, self.action_space.high).astype(self.observation_space.dtype)
        self.venv.step_async(actions)

    def step_wait(self):
        obs, rewards, dones, infos = self.venv.step_wait()
        taken = self._actions.copy()
        for i, info in enumerate(infos):
            if "terminal_observation" in info:  # the episode's last state, reached by this action
                info["terminal_observation"] = np.concatenate([info["terminal_observation"], taken[i]]).astype(self.observation_space.dtype)
        self._actions[dones] = 0.0  # a new episode starts with no past action
        return np.concatenate([obs, self._actions], -1).astype(self.observation_space.dtype), rewards, dones, infos


class History:
    """A learned policy's memory within one episode, for evaluation: the past action, the frame
    stack and the recurrent state, kept exactly as training fed them (module docstring).

    ``inputs(obs, normalize)`` turns one observation (or a batch) into the network's input;
    ``advance(action, state)`` records what the policy did with it."""

    def __init__(self, action_size: int, frame_stack: int = 1, past_action: bool = False):
        self.action_size = int(action_size)
        self.frame_stack, self.past_action = check_frame_stack(frame_stack), bool(past_action)
        self.reset()

    def reset(self) -> None:
        self.action = self.stack = self.state = None
        self.episode_start = True

    def inputs(self, obs: np.ndarray, normalize) -> np.ndarray:
        obs = np.asarray(obs, dtype=np.float32)
        if self.past_action:  # no past action before an episode's first observation: zeros
            past = np.zeros((*obs.shape[:-1], self.action_size), np.float32) if self.action is None else self.action
            obs = np.concatenate([obs, past], -1)
        obs = normalize(obs)
        if self.frame_stack == 1:
            return obs
        batch = obs.reshape(-1, obs.shape[-1])
        if self.stack is None:  # SB3's own stacking (VecFrameStack's): the frames before the episode's first are zeros
            self.stack = _frames(len(batch), self.frame_stack, batch.shape[-1])
            stacked = self.stack.reset(batch)
        else:
            stacked, _ = self.stack.update(batch, np.zeros(len(batch), bool), [{} for _ in batch])
        return stacked.reshape(*obs.shape[:-1], -1)

    def advance(self, action: np.ndarray, state) -> None:
        self.action, self.state, self.episode_start = np.asarray(action, dtype=np.float32), state, False
