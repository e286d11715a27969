"""Batch-ready task logic: what an env computes around the physics, as functions of arrays.

A :class:`Task` is built from an env's config and compiled model.  Every method takes arrays
with any leading batch shape -- ``()`` for the single Gymnasium env, ``(N,)`` for the batched
vector env (``envs/core/batch.py``) -- so both run the same code and cannot drift apart:

* ``signals(phase)``: everything that depends on time only (references, previews, external
  loads), ``(..., n_signals)``; the single env evaluates it once per episode for all steps;
* ``actuate(state, action, signals)``: writes ``ctrl`` (and e.g. ``xfrc_applied``) into the
  MjData-shaped arrays of ``state`` in place;
* ``observe(state, signals, previous_action)`` -> ``(..., n_obs)``;
* ``reward(obs, action, previous_action, signals, state)`` -> unweighted terms ``(..., n_terms)``;
* ``metrics(obs, state)`` -> dict of physical metrics ``(...)`` in SI units;
* ``evaluate(obs, action, previous_action, signals, state)`` -> ``(reward terms, metrics)`` of a step;
* ``terminated(obs, state)`` -> ``(...)`` bool;
* ``outcome(state, signals, action, previous_action)`` -> ``(obs, reward terms, metrics,
  terminated)`` of a step: what the envs call after the physics (default: :meth:`observe`, then
  :meth:`evaluate` and :meth:`terminated`; a task with compiled kernels does it in one call,
  ``envs/core/kernels.py``);
* ``initial_state(rng, noise_scale, phase0)`` -> one env's ``(qpos, qvel)``; ``initial_states``
  the same for a batch's resets (default: one call each);
* ``stacked(tasks)`` -> one task that runs a batch's per-simulation tasks (each built for its own
  episode config: ``randomize``) in one call per method, or None (the default, and for a task in
  NumPy: the batch then calls each simulation's task on its row);
* ``substep(state, time, rows=None)`` (only where ``has_substep``, and only in the control steps
  for which ``needs_substeps(state)`` is true): inputs that must follow the state or the time at
  every physics step (e.g. stiff passive joint moments), written before each ``mj_step``; ``time``
  is the simulation time (s), a scalar or ``(N,)``; ``rows`` masks the simulations of a batch
  that need it (the others' inputs stay as they are).

``state`` maps the MjData field names in ``state_fields`` to arrays (views of ``MjData`` or of a
``mujoco.batch.Batch``'s bound fields).  Derived fields (``site_xpos``, ``actuator_force``) are
one physics substep behind the state, as after ``mj_step``.  ``model_fields`` names MjModel
fields a task changes during an episode (e.g. ``dof_damping``); ``state`` holds them too, as the
single env's model arrays or the batch's per-simulation copies (``Batch.expand``).

Events between control samples (a toe brushing the belt for 3 ms of a 10 ms step) are seen
through ``recorded_fields``: MjData fields recorded after every physics step of the control
step, ``state["physics_<field>"]`` of shape ``(..., frame_skip, size)``.  Record ``i`` is the
field as it reads after the step's ``(i + 1)``-th ``mj_step`` -- for sensors, the state ``i``
physics steps after the control step's start; ``mujoco.batch.Batch.rollout`` records them in a
batch -- and at a reset every record holds the reset state's values.  Recordable fields are
MjData's one-dimensional float fields (``sensordata``, ``qpos``, ``qvel``, ...; :func:`recordable`).
"""

from __future__ import annotations

import copy
import math

import numpy as np

from gaitgym.envs.core.layout import ActionScale, Layout

__all__ = ["Task", "as_slice", "column", "recordable"]


def as_slice(index) -> slice | np.ndarray:
    """A contiguous index array as a slice (reads and writes through it cost a fraction of fancy
    indexing's, and the values are the same); any other index array as itself."""
    index = np.asarray(index)
    if len(index) and np.array_equal(index, np.arange(index[0], index[0] + len(index))):
        return slice(int(index[0]), int(index[0]) + len(index))
    return index


def column(x: np.ndarray, i: int):
    """``x[..., i]``, as a NumPy scalar for one env's ``(k,)`` array (a view for a batch's ``(N, k)``).

    ``x[..., i]`` of a 1-D array is a 0-d array, and arithmetic on 0-d arrays costs ~10x that on
    scalars (each operation is a ufunc call); the values are the same bit for bit.
    """
    return x.T[i] if x.ndim <= 2 else x[..., i]


def recordable(data, name: str) -> np.ndarray:
    """MjData field ``name`` if it can be recorded at every physics step (``Task.recorded_fields``:
    a one-dimensional float array), else a ValueError naming it and what is allowed."""
    value = getattr(data, name, None)
    if not isinstance(value, np.ndarray) or value.ndim != 1 or value.dtype != np.float64:
        raise ValueError(f"Task.recorded_fields: {name!r} is not a one-dimensional float field of MjData "
                         "(allowed: sensordata, qpos, qvel, act, ctrl, qfrc_applied, actuator_force, ...)")  # fmt: skip
    return value


class Task:
    state_fields: tuple[str, ...] = ("qpos", "qvel", "ctrl")
    model_fields: tuple[str, ...] = ()
    has_substep: bool = False
    recorded_fields: tuple[str, ...] = ()  # MjData fields recorded at every physics step: state["physics_<field>"]
    reward_terms: tuple[str, ...] = ()
    observation_layout: Layout
    stride_frequency: float = 1.0  # Hz
    episode_duration: float = np.inf  # s
    # a compiled task's kernel constants (envs/core/kernels.py): addresses, and values as rows (one
    # row for every env; a stacked task's, one per simulation)
    _k: np.ndarray | None = None
    _p: np.ndarray | None = None

    def __init__(self, config, model, dt: float, action_scale: ActionScale):
        self.config = config
        self.dt = float(dt)
        self.action_scale = action_scale
        self.ctrl_index = as_slice([model.actuator(name).id for name in action_scale.names])

    @property
    def episode_steps(self) -> int:
        """Control steps in an episode (the nearest whole number; 1000 for an endless one)."""
        return int(math.ceil(self.episode_duration / self.dt - 0.5)) if math.isfinite(self.episode_duration) else 1000

    def phase(self, phase0, step):
        """Gait phase after ``step`` control steps from ``phase0`` (arrays broadcast)."""
        return np.mod(np.asarray(phase0) + np.asarray(step) * (self.dt * self.stride_frequency), 1.0)

    def start_phase(self, rng: np.random.Generator) -> float:
        return 0.0

    def signals(self, phase) -> np.ndarray:
        return np.zeros(np.shape(phase) + (0,))

    def actuate(self, state: dict, action: np.ndarray, signals: np.ndarray) -> None:
        state["ctrl"][..., self.ctrl_index] = self.action_scale.to_physical(action)

    def needs_substeps(self, state: dict):
        """Whether this control step (after :meth:`actuate`) calls :meth:`substep` before each physics step, (...) bool."""
        return np.full(np.shape(state["qpos"])[:-1], self.has_substep)

    def substep(self, state: dict, time, rows=None) -> None:
        """Per-physics-step forces (``has_substep = True``); called before every ``mj_step``."""

    def observe(self, state: dict, signals: np.ndarray, previous_action: np.ndarray) -> np.ndarray:
        raise NotImplementedError

    def reward(self, obs, action, previous_action, signals, state) -> np.ndarray:
        raise NotImplementedError

    def metrics(self, obs: np.ndarray, state: dict) -> dict[str, np.ndarray]:
        return {}

    def evaluate(self, obs, action, previous_action, signals, state) -> tuple[np.ndarray, dict[str, np.ndarray]]:
        """(:meth:`reward`, :meth:`metrics`) of a step (a task may compute what they share once)."""
        return self.reward(obs, action, previous_action, signals, state), self.metrics(obs, state)

    def terminated(self, obs: np.ndarray, state: dict) -> np.ndarray:
        return np.zeros(obs.shape[:-1], dtype=bool)

    def step_outputs(self, lead: tuple[int, ...], n_metrics: int):
        """Fresh (observation, reward terms, metrics) arrays of leading shape ``lead``, for a
        kernel's :meth:`outcome` to fill."""
        n_obs, n_terms = self.observation_layout.size, len(self.reward_terms)
        return np.empty(lead + (n_obs,)), np.empty(lead + (n_terms,)), np.empty(lead + (n_metrics,))

    def outcome(self, state, signals, action, previous_action):
        """(observation, reward terms, metrics, terminated) after a step that applied ``action``; one
        env's metrics are floats."""
        obs = self.observe(state, signals, action)
        terms, metrics = self.evaluate(obs, action, previous_action, signals, state)
        if obs.ndim == 1:
            metrics = {name: float(v) for name, v in metrics.items()}
        return obs, terms, metrics, self.terminated(obs, state)

    def initial_state(self, rng: np.random.Generator, noise_scale: float, phase0: float) -> tuple[np.ndarray, np.ndarray]:
        raise NotImplementedError

    def stacked(self, tasks) -> Task | None:
        """This task running ``tasks`` -- one per simulation of a batch, each of this class and built
        for its own episode config -- in one call per method: its kernels read simulation ``r``'s
        constants from row ``r`` of ``_p`` (the tasks' own values), which needs their addresses
        (``_k``) to agree.  Everything else the per-step methods use must not depend on the episode
        config (tested: a randomized batch equals single envs).  None where that cannot be (a task in
        NumPy, tasks of another class or other addresses)."""
        if not all(self.stacks_with(t) for t in tasks):
            return None
        out = copy.copy(self)
        out._p = np.concatenate([t._p for t in tasks])
        return out

    def stacks_with(self, task) -> bool:
        """Whether :meth:`stacked` can run ``task`` beside this one: compiled, of this class, the
        same kernel addresses and as many constants."""
        return (self._p is not None and type(task) is type(self) and np.array_equal(task._k, self._k)
                and task._p.shape == self._p.shape)  # fmt: skip

    def initial_states(self, rngs, noise_scale: float, phase0) -> tuple[np.ndarray, np.ndarray]:
        """(qpos (n, nq), qvel (n, nv)): :meth:`initial_state` of each generator and start phase, as
        n single envs draw them (a task may compute them together, within rounding)."""
        states = [self.initial_state(rng, noise_scale, p) for rng, p in zip(rngs, phase0)]
        return np.array([q for q, _ in states]), np.array([v for _, v in states])
