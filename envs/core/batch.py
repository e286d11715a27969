"""Batched vector envs: N simulations stepped in C by ``mujoco.batch``, task logic in numpy.

:class:`BatchedSimulation` keeps the physics of N copies of one gaitgym env in a
``mujoco.batch.Batch`` (a thread pool, bit-identical to a loop over MjData) and runs the env's
:class:`~gaitgym.envs.core.task.Task` -- the same signals, actuation, observation, reward and metric
functions the single env uses -- over the batch axis: no second copy of the task logic.  Seeding
(``seed + i`` per env, Gymnasium's generator), reset noise, truncation and divergence handling
follow the single env exactly, so N batched envs reproduce N single envs step for step.

Two interfaces on top, each with its library's autoreset semantics:

* :class:`BatchVectorEnv` -- Gymnasium ``VectorEnv`` (``gymnasium.make_vec(id, num_envs=N)``),
  next-step autoreset as Gymnasium's own sync/async vector envs: the step that ends an episode
  returns its last observation, the next step resets that env (its action is ignored, reward 0),
  so Gymnasium's vector wrappers (``NormalizeObservation``, ...) accept it;
* :class:`~gaitgym.training.vec_env.BatchVecEnv` -- the Stable-Baselines3 ``VecEnv`` twin
  (``gaitgym train --vec-env batch``), same-step autoreset with
  ``infos[i]["terminal_observation"]``; it lives in ``gaitgym.training`` so that importing the envs
  never imports Stable-Baselines3 or torch.

Per-simulation model parameters (domain randomization) go through the batch's own per-simulation
fields, e.g. ``vec.batch.body("foot_plate").mass = masses`` or ``vec.batch.expand("dof_damping")``.
"""

from __future__ import annotations

import math

import mujoco
import mujoco.batch
import numpy as np
from gymnasium import spaces
from gymnasium.utils import seeding
from gymnasium.vector import AutoresetMode, VectorEnv

__all__ = ["BatchVectorEnv", "BatchedSimulation"]

# rows of MjData.warning that mean MuJoCo reset a diverged simulation; the batch stores (lastinfo, number)
_BAD_STATE = [int(w) for w in (mujoco.mjtWarning.mjWARN_BADQPOS, mujoco.mjtWarning.mjWARN_BADQVEL, mujoco.mjtWarning.mjWARN_BADQACC)]


class BatchedSimulation:
    """N simulations of ``env_class(**env_kwargs)`` with the env's task over the batch axis."""

    def __init__(self, env_class, num_envs: int, env_kwargs: dict | None = None, nthread: int = 0):
        if int(num_envs) < 1:
            raise ValueError(f"num_envs must be a positive integer, got {num_envs!r}")
        self.env = env_class(**(env_kwargs or {}))  # prototype: model, config, task, spaces
        env = self.env
        self.num_envs = n = int(num_envs)
        self.model, self.task, self.frame_skip = env.model, env.task, env.frame_skip
        self.batch = mujoco.batch.Batch(env.model, n, nthread)
        self.state = {name: self.batch.bind(name) for name in self.task.state_fields}
        self.state.update({name: self.batch.expand(name) for name in self.task.model_fields})
        self._time = self.batch.bind("time")
        self.weights = env._weights
        self.reward_keys = env._reward_keys
        self.dt = env.dt
        self.end_time = env.episode_duration - 0.5 * self.dt
        self.noise = env.config.reset_noise_scale
        self.rngs = [seeding.np_random()[0] for _ in range(n)]
        self.phase0 = np.zeros(n)
        self.steps = np.zeros(n, dtype=np.int64)
        self.nu = env.action_space.shape[0]
        self.previous_action = np.zeros((n, self.nu))
        self.obs = np.zeros((n, env.observation_layout.size))
        self.metrics = {k: np.zeros(n) for k in self.task.metrics(self.env._last_obs, self.env._state)}

    def _signals(self, ids=None):
        if ids is None:
            return self.task.signals(self.task.phase(self.phase0, self.steps))
        return self.task.signals(self.task.phase(self.phase0[ids], self.steps[ids]))

    def reset(self, ids=None, seeds=None) -> np.ndarray:
        """Reset ``ids`` (default all); ``seeds`` (one per id, None keeps the stream). Returns obs[ids]."""
        ids = np.arange(self.num_envs) if ids is None else np.asarray(ids, dtype=np.int64)
        if len(ids) == 0:
            return self.obs[ids]
        qpos = np.empty((len(ids), self.model.nq))
        qvel = np.empty((len(ids), self.model.nv))
        for j, i in enumerate(ids):
            if seeds is not None and seeds[j] is not None:
                self.rngs[i] = seeding.np_random(int(seeds[j]))[0]
            self.phase0[i] = self.task.start_phase(self.rngs[i])
            qpos[j], qvel[j] = self.task.initial_state(self.rngs[i], self.noise, self.phase0[i])
        self.batch.reset(ids, stage=mujoco.mjtStage.mjSTAGE_NONE)
        self.batch.qpos[ids] = qpos
        self.batch.qvel[ids] = qvel
        self.batch.forward(ids)
        self.steps[ids] = 0
        self.previous_action[ids] = 0.0
        sub = {name: value[ids] for name, value in self.state.items()}
        self.obs[ids] = self.task.observe(sub, self._signals(ids), self.previous_action[ids])
        for name, value in self.task.metrics(self.obs[ids], sub).items():
            self.metrics[name][ids] = value
        return self.obs[ids]

    def step(self, actions):
        """Advance every simulation one control step.

        Returns obs, reward, terminated, truncated, weighted terms (N, n_terms), metrics, unstable.
        """
        a = np.asarray(actions, dtype=float)
        if a.shape != (self.num_envs, self.nu):
            raise ValueError(f"actions must have shape {(self.num_envs, self.nu)} (num_envs, actions), got {a.shape}")
        if not math.isfinite(a.sum()):
            bad = np.flatnonzero(~np.isfinite(a).all(axis=1))
            raise ValueError(f"actions must be finite; non-finite rows for envs {bad.tolist()}")
        a = a.clip(-1.0, 1.0)
        t_min = self._time + 0.5 * self.dt
        warnings = self.batch.warning[:, _BAD_STATE, 1].sum(axis=1)
        self.task.actuate(self.state, a, self._signals())
        if self.task.has_substep:
            for _ in range(self.frame_skip):
                self.task.substep(self.state, self._time)
                self.batch.step(nstep=1)
        else:
            self.batch.step(nstep=self.frame_skip)
        self.steps += 1
        signals = self._signals()
        obs = self.task.observe(self.state, signals, a)
        unstable = (self._time < t_min) | (self.batch.warning[:, _BAD_STATE, 1].sum(axis=1) != warnings) | ~np.isfinite(obs).all(axis=1)
        weighted = self.weights * self.task.reward(obs, a, self.previous_action, signals, self.state)
        metrics = self.task.metrics(obs, self.state)
        terminated = np.asarray(self.task.terminated(obs, self.state), dtype=bool)
        truncated = self._time >= self.end_time
        if unstable.any():  # as the single env: last finite observation, no reward, truncated
            obs[unstable] = self.obs[unstable]
            weighted[unstable] = 0.0
            terminated = terminated & ~unstable
            truncated = truncated | unstable
            metrics = {k: np.where(unstable, self.metrics[k], v) for k, v in metrics.items()}
        self.obs, self.metrics = obs, {k: np.array(v, dtype=float) for k, v in metrics.items()}
        self.previous_action = a
        return obs.copy(), weighted.sum(axis=1), terminated, truncated, weighted, self.metrics, unstable

    def infos(self, weighted, unstable) -> list[dict]:
        """Per-env info dicts as the single env returns them (built in one pass)."""
        keys = self.reward_keys + tuple(self.metrics)
        rows = np.column_stack([weighted, *self.metrics.values()]).tolist()
        out = [dict(zip(keys, row)) for row in rows]
        flags = unstable.tolist()
        for info, flag in zip(out, flags):
            info["sim_unstable"] = flag
        return out

    def render(self, i: int = 0):
        """Render simulation ``i`` through the prototype env's renderer."""
        env = self.env
        mujoco.mj_setState(self.model, env.data, self.batch.state[i], mujoco.mjtState.mjSTATE_INTEGRATION)
        mujoco.mj_forward(self.model, env.data)
        return env.render()


class BatchVectorEnv(VectorEnv):
    """Gymnasium VectorEnv over :class:`BatchedSimulation` (next-step autoreset)."""

    def __init__(self, env_class, num_envs: int, nthread: int = 0, **env_kwargs):
        self.sim = BatchedSimulation(env_class, num_envs, env_kwargs, nthread)
        env = self.sim.env
        self.num_envs = num_envs
        self.single_observation_space = env.observation_space
        self.single_action_space = env.action_space
        self.observation_space = spaces.Box(-np.inf, np.inf, (num_envs,) + env.observation_space.shape, dtype=np.float64)
        self.action_space = spaces.Box(-1.0, 1.0, (num_envs,) + env.action_space.shape, dtype=np.float32)
        self.metadata = {**env.metadata, "autoreset_mode": AutoresetMode.NEXT_STEP}
        self.render_mode = env.render_mode
        self._autoreset = np.zeros(num_envs, dtype=bool)

    @property
    def batch(self) -> mujoco.batch.Batch:
        return self.sim.batch

    def reset(self, *, seed=None, options=None):
        if seed is None:
            seeds = None
        elif isinstance(seed, (int, np.integer)):
            seeds = [int(seed) + i for i in range(self.num_envs)]
        else:
            seeds = list(seed)
            if len(seeds) != self.num_envs:
                raise ValueError(f"seed must be an int or one seed per env ({self.num_envs}), got {len(seeds)} seeds")
        obs = self.sim.reset(seeds=seeds)
        self._autoreset[:] = False
        info = {k: v.copy() for k, v in self.sim.metrics.items()}
        info["sim_unstable"] = np.zeros(self.num_envs, dtype=bool)
        return obs.copy(), info

    def step(self, actions):
        obs, reward, terminated, truncated, weighted, metrics, unstable = self.sim.step(actions)
        ids = np.flatnonzero(self._autoreset)
        if len(ids):  # envs whose episode ended on the previous step start a new one (action ignored)
            obs[ids] = self.sim.reset(ids)
            reward[ids], weighted[ids], unstable[ids] = 0.0, 0.0, False
            terminated[ids], truncated[ids] = False, False
            metrics = self.sim.metrics
        info = {key: weighted[:, j].copy() for j, key in enumerate(self.sim.reward_keys)}
        info.update({k: v.copy() for k, v in metrics.items()})
        info["sim_unstable"] = unstable.copy()
        self._autoreset = terminated | truncated
        return obs, reward, terminated, truncated, info

    def render(self):
        return self.sim.render(0)

    def close_extras(self, **kwargs):
        self.sim.env.close()
