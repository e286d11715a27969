"""Stable-Baselines3 ``VecEnv`` over the batched simulation (``gaitgym train --vec-env batch``).

The SB3 twin of :class:`gaitgym.envs.core.batch.BatchVectorEnv`: the same
:class:`~gaitgym.envs.core.batch.BatchedSimulation` (``mujoco.batch`` physics, the env's task
logic in numpy over the batch axis) with SB3's same-step autoreset (``infos[i]["terminal_observation"]``,
``infos[i]["TimeLimit.truncated"]``).  It lives here, not in ``gaitgym.envs``, so that importing
the envs never imports Stable-Baselines3 or torch.
"""

from __future__ import annotations

import mujoco.batch
import numpy as np
from stable_baselines3.common.vec_env.base_vec_env import VecEnv

from gaitgym.envs.core.batch import BatchedSimulation

__all__ = ["BatchVecEnv"]


class BatchVecEnv(VecEnv):
    """Stable-Baselines3 VecEnv over :class:`BatchedSimulation`."""

    def __init__(self, env_class, num_envs: int, env_kwargs: dict | None = None, nthread: int = 0, seed: int | None = None):
        self.sim = BatchedSimulation(env_class, num_envs, env_kwargs, nthread)
        env = self.sim.env
        super().__init__(num_envs, env.observation_space, env.action_space)
        self.render_mode = env.render_mode
        self._seeds: list[int | None] = [None] * num_envs if seed is None else [seed + i for i in range(num_envs)]
        self._actions = None

    @property
    def batch(self) -> mujoco.batch.Batch:
        return self.sim.batch

    def reset(self):
        obs = self.sim.reset(seeds=self._seeds)
        self._seeds = [None] * self.num_envs
        self.reset_infos = [{"sim_unstable": False, **self._draws(i)} for i in range(self.num_envs)]
        return obs.copy()

    def _draws(self, i: int) -> dict:
        return {f"randomized/{k}": v for k, v in self.sim.draws[i].items()}

    def step_async(self, actions) -> None:
        self._actions = actions

    def step_wait(self):
        obs, reward, terminated, truncated, weighted, _, unstable = self.sim.step(self._actions)
        dones = terminated | truncated
        infos = self.sim.infos(weighted, unstable)
        done_ids = np.flatnonzero(dones)
        for i in done_ids:
            infos[i]["terminal_observation"] = obs[i].copy()
            infos[i]["TimeLimit.truncated"] = bool(truncated[i] and not terminated[i])
        if len(done_ids):
            obs[done_ids] = self.sim.reset(done_ids)
            for i in done_ids:
                self.reset_infos[i] = {"sim_unstable": False, **self._draws(i)}
        return obs, reward.astype(np.float32), dones, infos

    def seed(self, seed: int | None = None):
        self._seeds = [None if seed is None else seed + i for i in range(self.num_envs)]
        return self._seeds

    def close(self) -> None:
        self.sim.env.close()

    def get_attr(self, attr_name, indices=None):
        return [getattr(self.sim.env, attr_name)] * len(self._get_indices(indices))

    def set_attr(self, attr_name, value, indices=None) -> None:
        raise AttributeError(f"BatchVecEnv shares one config for all simulations; cannot set {attr_name!r} per env")

    def env_method(self, method_name, *method_args, indices=None, **method_kwargs):
        raise AttributeError(f"BatchVecEnv has no per-env python objects to call {method_name!r} on")

    def env_is_wrapped(self, wrapper_class, indices=None):
        return [False] * len(self._get_indices(indices))

    def get_images(self):
        return [self.sim.render(i) for i in range(self.num_envs)]
