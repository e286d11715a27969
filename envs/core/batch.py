"""Batched vector envs: N simulations stepped in C by ``mujoco.batch``, the task logic over the batch axis.

:class:`BatchedSimulation` keeps the physics of N copies of one gaitgym env in a
``mujoco.batch.Batch`` (a thread pool; on one CPU bit-identical to a loop over MjData) and runs the env's
:class:`~gaitgym.envs.core.task.Task` -- the same signals, actuation, observation, reward and metric
functions the single env uses -- over the batch axis: no second copy of the task logic.  Seeding
(``seed + i`` per env, Gymnasium's generator), reset noise, truncation and divergence handling
follow the single env exactly, so N batched envs reproduce N single envs step for step (tested
within tests/agreement.py's tolerance: NumPy on (N, k) and on (k,) arrays may differ by CPU in
the last bit).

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

import copy
import functools

import mujoco
import mujoco.batch
import numpy as np
from gymnasium import spaces
from gymnasium.utils import seeding
from gymnasium.vector import AutoresetMode, VectorEnv

from gaitgym.envs.core.contract import check_reset
from gaitgym.envs.core.imperfections import ActionDelay, Sensing
from gaitgym.envs.core.kernels import before_physics, compiling_for, gather_steps, settle

__all__ = ["BatchVectorEnv", "BatchedSimulation"]

# rows of MjData.warning that mean MuJoCo reset a diverged simulation; the batch stores (lastinfo, number)
_BAD_STATE = [int(w) for w in (mujoco.mjtWarning.mjWARN_BADQPOS, mujoco.mjtWarning.mjWARN_BADQVEL, mujoco.mjtWarning.mjWARN_BADQACC)]
if _BAD_STATE != list(range(_BAD_STATE[0], _BAD_STATE[0] + 3)):  # the kernel sums consecutive rows
    raise ImportError(f"gaitgym expects MuJoCo's bad-state warnings in consecutive rows, got {_BAD_STATE}")


@functools.cache
def _info_builder(keys: tuple[str, ...]):
    """``(v0, v1, ..., flag) -> {keys[0]: v0, keys[1]: v1, ..., "sim_unstable": flag}``, compiled
    once per key tuple (as ``collections.namedtuple`` compiles its class): a dict display with
    constant keys, mapped over the columns' lists, builds a step's N info dicts in about half the
    time of ``dict(zip(keys, row))``.  The keys are the env's own reward-term and metric names,
    written into the source as string literals (``repr``)."""
    if not all(type(k) is str for k in keys):
        raise TypeError(f"info keys must be strings, got {keys!r}")
    args = ", ".join(f"v{i}" for i in range(len(keys)))
    items = ", ".join(f"{key!r}: v{i}" for i, key in enumerate(keys))
    return eval(f"lambda {args}, flag: {{{items}, 'sim_unstable': flag}}", {"__builtins__": {}})  # noqa: S307


class BatchedSimulation:
    """N simulations of ``env_class(**env_kwargs)`` with the env's task over the batch axis.

    With ``randomize`` every simulation draws its own episode config at its reset, from its own
    generator, as N single envs would: model-level fields go into the batch's per-simulation
    model arrays (``Batch.expand``, then ``set_const``), and each simulation runs the task built
    for its draw.  A compiled task runs them all in one call per method (``Task.stacked``: its
    kernels take one row of constants per simulation); a task in NumPy runs per simulation (a
    Python loop; the physics stays batched).  Either way the batch reproduces single envs.

    Every simulation's time-only signals come from its per-episode table, computed as the single
    env computes its own and held step-major in one ``(steps, N, n_signals)`` array.
    """

    def __init__(self, env_class, num_envs: int, env_kwargs: dict | None = None, nthread: int = 0):
        if int(num_envs) < 1:
            raise ValueError(f"num_envs must be a positive integer, got {num_envs!r}")
        self.env = env_class(**(env_kwargs or {}))  # prototype: model, config, task, spaces
        env = self.env
        compiling_for(f"{type(env).__name__}, batched")
        self.num_envs = n = int(num_envs)
        self.model, self.task, self.frame_skip = env.model, env.task, env.frame_skip
        self.batch = mujoco.batch.Batch(env.model, n, nthread)
        self.state = {name: self.batch.bind(name) for name in self.task.state_fields}
        self.state.update({name: self.batch.expand(name) for name in self.task.model_fields})
        # fields recorded after every physics step (Task.recorded_fields), (N, frame_skip, size), as Batch.rollout records them
        self._records = {name: np.zeros((n, self.frame_skip, self.batch.bind(name).shape[1])) for name in self.task.recorded_fields}
        self.state.update({f"physics_{name}": buffer for name, buffer in self._records.items()})
        self._time = self.batch.bind("time")
        self._time_before, self._warnings_before = np.empty(n), np.empty(n, dtype=np.int64)  # before_physics' notes for settle
        self.rewards = env._rewards
        self.reward_keys = env._reward_keys
        self.dt = env.dt
        self.rngs = [seeding.np_random()[0] for _ in range(n)]
        self.phase0 = np.zeros(n)
        self.steps = np.zeros(n, dtype=np.int64)
        self._current: np.ndarray | None = None  # every simulation's signals at its current step (None: look them up)
        self.nu = env.action_space.shape[0]
        self.previous_action = np.zeros((n, self.nu))
        self.obs = np.zeros((n, env.observation_layout.size))
        self.metrics: dict[str, np.ndarray] = {}  # every simulation's last metrics, by name (from the first reset on)
        # the episodes' configs: one shared (the nominal one) or one per simulation (randomize)
        self.randomized = bool(env.config.randomize)
        self.configs = [env.config] * n
        self.tasks = [self.task] * n
        self.draws: list[dict] = [{} for _ in range(n)]
        self.sensing = [env._sensing] * n
        self._all = np.arange(n)
        self._episode_steps = np.full(n, env._episode_steps)  # each simulation's episode length in control steps
        n_signals = np.shape(self.task.signals(0.0))[-1]
        # the per-episode tables, step-major (steps, N, signals): a step's lookups read one contiguous block
        self._table = np.zeros((env._episode_steps + 2, n, n_signals))
        self._lengths = np.zeros(n, dtype=np.int64)  # the steps each simulation's table holds
        self._table_start = np.full(n, -1, dtype=np.int64)  # the start phase each simulation's table is for (float64 bits; -1: none)
        self._batched = None if self.randomized else self.task  # the task that runs every simulation in one call (None: one each)
        self.delays = [ActionDelay(env.config.action_latency, self.nu) for _ in range(n)]
        self.end_time = np.full(n, env.episode_duration - 0.5 * self.dt)
        self._flags()
        if self.randomized:
            self.model_arrays = {name: self.batch.expand(name) for name in env.model_arrays(env.model)}

    def _flags(self) -> None:
        self._sensed = any(s.noisy or s.biased for s in self.sensing)
        self._delayed = any(d.latency for d in self.delays)

    @property
    def shared(self) -> bool:
        """Whether every simulation runs the nominal episode config (no randomization): one task, and
        one ``signals`` call for the tables of a reset's simulations."""
        return not self.randomized

    def _row(self, state: dict, i: int) -> dict:
        return {name: value[i] for name, value in state.items()}

    def _signals(self, ids=None):
        """The time-only signals of ``ids`` (default all) at their current steps, looked up in the
        per-episode tables (as the single env does), not evaluated step by step."""
        if ids is None:
            return self._gather(0)
        self._extend_tables(ids[self.steps[ids] >= self._lengths[ids]])
        return self._table[self.steps[ids], ids]

    def _gather(self, advance: int) -> np.ndarray:
        """Every simulation's signals after moving it ``advance`` steps on (one kernel call)."""
        out = np.empty((self.num_envs, self._table.shape[2]))
        if not gather_steps(self._table, self.steps, self._lengths, advance, out):  # a simulation stepped past its table
            self._extend_tables(np.flatnonzero(self.steps >= self._lengths))
            gather_steps(self._table, self.steps, self._lengths, 0, out)
        return out

    def _extend_tables(self, ids) -> None:
        """Simulations ``ids`` stepped past their episode's end: their tables grow, as the single
        env's does (to the current step plus an episode)."""
        if len(ids) == 0:
            return
        length = int(np.max(self.steps[ids] + self._episode_steps[ids])) + 1
        self._grow(length)
        if self.shared:  # one signals call for all of them
            self._table[:length, ids] = self._shared_tables(self.phase0[ids], length).swapaxes(0, 1)
        else:
            for i in ids:
                self._table[:length, i] = self._episode_table(i, length)
        self._lengths[ids] = length
        self._current = None

    def _grow(self, length: int) -> None:
        """Room for ``length`` steps in every simulation's table (the tables held are kept)."""
        if length > len(self._table):
            table = np.zeros((length,) + self._table.shape[1:])
            table[: len(self._table)] = self._table
            self._table = table

    def _episode_table(self, i: int, length: int) -> np.ndarray:
        """Simulation ``i``'s time-only signals for steps ``0 .. length - 1`` of its episode."""
        task = self.tasks[i]
        return task.signals(task.phase(self.phase0[i], np.arange(length)))

    def _shared_tables(self, phase0: np.ndarray, length: int) -> np.ndarray:
        """The shared task's tables for the start phases ``phase0`` (len(phase0), length, n_signals):
        one ``signals`` call for all of them, each row what :meth:`_episode_table` gives for a
        simulation that starts at that phase (the task's signals are batch-ready; tested against
        single envs)."""
        task = self.task
        return task.signals(task.phase(phase0[:, None], np.arange(length)))

    def _reset_tables(self, ids) -> None:
        """Fill the tables of the reset simulations ``ids``, at least one step longer than their
        episodes (a next-step autoreset steps once past the end).  With the shared task,
        simulations that start at the same phase share a table (a task's start phase is often
        fixed): each distinct start phase is computed once, and not at all where another
        simulation's table already holds it; per-simulation tasks compute their own."""
        if not self.shared:
            for i in ids:
                length = int(self._episode_steps[i]) + 1
                self._grow(length)
                self._table[:length, i] = self._episode_table(i, length)
                self._lengths[i], self._table_start[i] = length, -1
            return
        length = len(self._table)
        start = self.phase0[ids].view(np.int64)
        distinct, inverse = np.unique(start, return_inverse=True)
        held = (distinct[:, None] == self._table_start[None, :]) & (self._lengths == length)  # (distinct, N): tables that are each one's
        found = held.any(axis=1)
        tables = np.empty((length, len(distinct), self._table.shape[2]))
        tables[:, found] = self._table[:, held[found].argmax(axis=1)]
        if not found.all():
            tables[:, ~found] = self._shared_tables(distinct[~found].view(np.float64), length).swapaxes(0, 1)
        self._table[:, ids] = tables[:, inverse.reshape(-1)]
        self._table_start[ids], self._lengths[ids] = start, length

    def _use_configs(self, ids) -> None:
        """Draw each reset simulation's episode config and set up its model, task and sensing."""
        env = self.env
        changed = False
        for i in ids:
            cfg = env.draw_config(self.rngs[i])  # the prototype's draw_config: the same draws as a single env
            self.draws[i] = dict(env._draws)
            # the episode's model: the nominal one with the draw's model-level fields, as a single env's
            model = copy.copy(env.model)
            arrays = env.model_arrays(model)
            env.apply_model_config(arrays, cfg)
            for name, value in arrays.items():
                changed |= not np.array_equal(self.model_arrays[name][i], value)
                self.model_arrays[name][i] = value
            self.configs[i], self.tasks[i] = cfg, env.task_for(cfg, model)
            self.sensing[i] = Sensing(cfg, env.observation_layout)
            self.delays[i] = ActionDelay(cfg.action_latency, self.nu)
            self.end_time[i] = self.tasks[i].episode_duration - 0.5 * self.dt
            self._episode_steps[i] = self.tasks[i].episode_steps
        self._flags()
        if self._batched is not None and all(self.task.stacks_with(self.tasks[i]) for i in ids):
            self._batched._p[ids] = np.concatenate([self.tasks[i]._p for i in ids])  # the new episodes' constants
        else:  # the first draws, or a task that does not stack (then None)
            self._batched = self.task.stacked(self.tasks)
        if changed:
            self.batch.set_const(ids)

    def reset(self, ids=None, seeds=None) -> np.ndarray:
        """Reset ``ids`` (default all); ``seeds`` (one per id, None keeps the stream). Returns obs[ids]."""
        ids = np.arange(self.num_envs) if ids is None else np.asarray(ids, dtype=np.int64)
        if len(ids) == 0:
            return self.obs[ids]
        for j, i in enumerate(ids):
            if seeds is not None and seeds[j] is not None:
                self.rngs[i] = seeding.np_random(int(seeds[j]))[0]
        if self.randomized:
            self._use_configs(ids)
        qpos = np.empty((len(ids), self.model.nq))
        qvel = np.empty((len(ids), self.model.nv))
        for i in ids:  # each generator draws in the single env's order: the start phase, then the initial state
            self.phase0[i] = self.tasks[i].start_phase(self.rngs[i])
        self._reset_tables(ids)
        if self.shared:
            qpos, qvel = self.task.initial_states([self.rngs[i] for i in ids], self.env.config.reset_noise_scale, self.phase0[ids])
        for j, i in enumerate(ids):
            if not self.shared:
                qpos[j], qvel[j] = self.tasks[i].initial_state(self.rngs[i], self.configs[i].reset_noise_scale, self.phase0[i])
            self.delays[i].reset()
        self.batch.reset(ids, stage=mujoco.mjtStage.mjSTAGE_NONE)
        self.batch.qpos[ids] = qpos
        self.batch.qvel[ids] = qvel
        self.batch.forward(ids)
        for name, buffer in self._records.items():  # no physics step yet: every record holds the reset state's values
            buffer[ids] = self.batch.bind(name)[ids][:, None]
        self.steps[ids] = 0
        self._current = None
        self.previous_action[ids] = 0.0
        task = self.task if self.shared else self.task.stacked([self.tasks[i] for i in ids])
        if task is not None:
            sub = {name: value[ids] for name, value in self.state.items()}
            zero = self.previous_action[ids]
            true, _, metrics, _ = task.outcome(sub, self._signals(ids), zero, zero)  # as the single env's reset
        else:
            rows = [(self.tasks[i], self._row(self.state, i), sig) for i, sig in zip(ids, self._signals(ids))]
            per = [task.outcome(st, sig, self.previous_action[i], self.previous_action[i]) for (task, st, sig), i in zip(rows, ids)]
            true = np.stack([o[0] for o in per])
            metrics = {k: np.array([o[2][k] for o in per]) for k in per[0][2]}
        for name, value in metrics.items():
            self.metrics.setdefault(name, np.zeros(self.num_envs))[ids] = value
        self.obs[ids] = self._sense(true, ids)
        return self.obs[ids]

    def _sense(self, true: np.ndarray, ids) -> np.ndarray:
        """What the policies see: each simulation's noise and bias, from its own generator."""
        if not self._sensed:
            return true
        out = true.copy()
        for j, i in enumerate(ids):
            if self.sensing[i].noisy or self.sensing[i].biased:
                out[j] = self.sensing[i].observe(true[j], self.rngs[i])
        return out

    def step(self, actions):
        """Advance every simulation one control step.

        Returns obs, reward, terminated, truncated, weighted terms (N, n_terms), metrics, unstable.
        """
        kind = actions.dtype.kind if isinstance(actions, np.ndarray) else np.asarray(actions).dtype.kind
        if kind not in "fiu":  # as the single env's check_action: no booleans, strings, complex numbers, objects
            raise ValueError(f"actions must be an array of {(self.num_envs, self.nu)} real numbers, got dtype {np.asarray(actions).dtype}")
        a = np.array(actions, dtype=float)  # a copy: clipped in place
        if a.shape != (self.num_envs, self.nu):
            raise ValueError(f"actions must have shape {(self.num_envs, self.nu)} (num_envs, actions), got {a.shape}")
        time_before, warnings = self._time_before, self._warnings_before
        if not before_physics(a, self._time, self.batch.warning, _BAD_STATE[0], len(_BAD_STATE), time_before, warnings):  # clips a
            bad = np.flatnonzero(~np.isfinite(np.asarray(actions, dtype=float)).all(axis=1))
            raise ValueError(f"actions must be finite; non-finite rows for envs {bad.tolist()}")
        applied = np.stack([delay.push(a[i]) for i, delay in enumerate(self.delays)]) if self._delayed else a
        ids, task = self._all, self._batched
        signals = self._signals() if self._current is None else self._current  # the signals the last step ended on
        if task is not None:
            task.actuate(self.state, applied, signals)
        else:
            for i, sig in zip(ids, signals):
                self.tasks[i].actuate(self._row(self.state, i), applied[i], sig)
        if self.task.has_substep:  # simulations that need per-physics-step inputs get them; the others step as they are
            if task is not None:
                need = np.asarray(task.needs_substeps(self.state), dtype=bool)
            else:
                need = np.array([bool(self.tasks[i].needs_substeps(self._row(self.state, i))) for i in ids])
        if self.task.has_substep and need.any():
            for k in range(self.frame_skip):
                if task is not None:
                    task.substep(self.state, self._time, need)
                else:
                    for i in np.flatnonzero(need):
                        self.tasks[i].substep(self._row(self.state, i), self._time[i])
                self.batch.step(nstep=1)
                for name, buffer in self._records.items():
                    buffer[:, k] = self.batch.bind(name)
        elif self._records:
            self.batch.rollout(self.frame_skip, record=tuple(self._records), out=self._records)
        else:
            self.batch.step(nstep=self.frame_skip)
        self._current = signals = self._gather(1)  # steps += 1, and the new step's signals
        if task is not None:
            obs, terms, metrics, terminated = task.outcome(self.state, signals, a, self.previous_action)
            terminated = np.asarray(terminated, dtype=bool)
        else:
            per = [self.tasks[i].outcome(self._row(self.state, i), signals[i], a[i], self.previous_action[i]) for i in ids]
            obs = np.stack([o for o, _, _, _ in per])
            terms = np.stack([t for _, t, _, _ in per])
            metrics = {k: np.array([m[k] for _, _, m, _ in per]) for k in per[0][2]}
            terminated = np.array([bool(d) for _, _, _, d in per])
        n = self.num_envs
        reward, weighted, truncated, unstable = np.empty(n), np.empty((n, len(self.reward_keys))), np.empty(n, bool), np.empty(n, bool)
        terms = np.asarray(terms, dtype=float)
        n_unstable = settle(self._time, time_before, 0.5 * self.dt, warnings, self.batch.warning, _BAD_STATE[0], len(_BAD_STATE), obs,
                            self.rewards.weights, terms, self.end_time, weighted, reward, truncated, unstable)  # fmt: skip
        obs = self._sense(obs, ids)
        if n_unstable:  # as the single env: last finite observation, no reward, truncated
            obs[unstable] = self.obs[unstable]
            weighted[unstable], reward[unstable] = 0.0, 0.0
            terminated = terminated & ~unstable
            truncated = truncated | unstable
            metrics = {k: np.where(unstable, self.metrics[k], v) for k, v in metrics.items()}
        self.obs, self.metrics = obs, {k: np.asarray(v, dtype=float) for k, v in metrics.items()}  # (fresh arrays or views of one)
        self.previous_action = a
        return obs.copy(), reward, terminated, truncated, weighted, self.metrics, unstable

    def reset_infos(self, ids) -> dict:
        """Per-simulation draws of ``randomize`` for ``ids``: {"randomized/<field>": array}."""
        keys = sorted({k for i in ids for k in self.draws[i]})
        return {f"randomized/{k}": np.array([self.draws[i].get(k, np.nan) for i in ids]) for k in keys}

    def infos(self, weighted, unstable) -> list[dict]:
        """Per-env info dicts as the single env returns them (built in one pass)."""
        build = _info_builder((*self.reward_keys, *self.metrics))
        return list(map(build, *weighted.T.tolist(), *(m.tolist() for m in self.metrics.values()), unstable.tolist()))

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
        check_reset(seed, options)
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
        info.update(self.sim.reset_infos(np.arange(self.num_envs)))  # randomized/<field>: the draws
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
        if len(ids) and self.sim.randomized:  # the new episodes' draws, masked as Gymnasium's vector infos are
            for key, values in self.sim.reset_infos(ids).items():
                info[key] = np.full(self.num_envs, np.nan)
                info[key][ids] = values
                info[f"_{key}"] = self._autoreset.copy()
        self._autoreset = terminated | truncated
        return obs, reward, terminated, truncated, info

    def render(self):
        return self.sim.render(0)

    def close_extras(self, **kwargs):
        self.sim.env.close()
