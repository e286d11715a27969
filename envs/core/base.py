"""Base class of every gaitgym MuJoCo environment (Gymnasium ``MujocoEnv``).

The base owns what all robots share (DESIGN.md, "The shared core"):

* the MJCF, compiled from an ``MjSpec`` so configs may edit the design before compilation
  (bodies with physically impossible inertias are refused first, ``envs/core/inertia.py``);
* ``frame_skip = control_dt / timestep`` (non-integer ratios are refused);
* actions normalized to [-1, 1] and mapped affinely to the actuators' ``ctrlrange``
  (:attr:`action_scale`, :attr:`action_structure`);
* the flat observation with its named layout (:attr:`observation_structure`);
* the gait phase clock ``phase = phase0 + stride_frequency * k * dt (mod 1)`` after k steps;
* reward composition: the task returns unweighted terms, the base weights, sums and reports
  them as ``info["reward/<term>"]`` (the reward equals the sum of the reported terms);
* divergence: a step whose physics reset itself or turned non-finite ends the episode with
  ``truncated=True`` and ``info["sim_unstable"]=True`` and returns the last finite observation;
* episode length (``episode_duration``) and pickling (rebuild from the config + physics state);
* per-episode randomization (``randomize``): each reset draws the episode's config from the env's
  generator, writes its model-level fields into the model (:meth:`apply_model_config`, then
  ``mj_setConst``) and, if task-level fields changed, simulates the episode with a task built for
  it -- while :attr:`task`, the model a controller reads (``nominal_model``), stays the nominal
  one: a controller learns the episode's parameters only through the observation;
* the sensing and actuation imperfections of :mod:`gaitgym.envs.core.imperfections` (the policy
  sees noisy, biased observations; rewards and metrics use the true state).

The robot-specific logic is a :class:`~gaitgym.envs.core.task.Task` (batch-ready, shared with the batched
vector env).  Subclasses set ``config_class``, ``task_class`` and ``model_asset``.
"""

from __future__ import annotations

import copy
import dataclasses
from typing import Any, ClassVar

import mujoco
import numpy as np
from gymnasium import spaces
from gymnasium.envs.mujoco.mujoco_env import MujocoEnv

from gaitgym.assets import asset_path
from gaitgym.envs.core.config import configure
from gaitgym.envs.core.contract import RewardComposer, check_action, check_not_ended, check_reset
from gaitgym.envs.core.imperfections import ActionDelay, Sensing
from gaitgym.envs.core.inertia import check_spec_inertias
from gaitgym.envs.core.kernels import all_finite, compiling_for
from gaitgym.envs.core.layout import ActionScale
from gaitgym.envs.core.randomization import episode_config, sample
from gaitgym.envs.core.task import Task, recordable

__all__ = ["GaitEnv", "action_scale_of"]

_BAD_STATE = [int(w) for w in (mujoco.mjtWarning.mjWARN_BADQPOS, mujoco.mjtWarning.mjWARN_BADQVEL, mujoco.mjtWarning.mjWARN_BADQACC)]


def action_scale_of(model: mujoco.MjModel, names=None, units=()) -> ActionScale:
    """Normalized-action map of the named actuators (default all) from their ``ctrlrange``."""
    names = tuple(names or (model.actuator(i).name for i in range(model.nu)))
    ids = [model.actuator(n).id for n in names]
    low, high = model.actuator_ctrlrange[ids].T
    return ActionScale(names, tuple(units) or ("",) * len(names), low.copy(), high.copy())


class GaitEnv(MujocoEnv):
    metadata: ClassVar[dict] = {"render_modes": ["human", "rgb_array", "depth_array"]}
    config_class: ClassVar[type]
    task_class: ClassVar[type[Task]]
    model_asset: ClassVar[tuple[str, ...]]
    default_camera: ClassVar[str | None] = None
    # the actuators the action drives (None: all); the task sets any others (passive devices)
    controlled_actuators: ClassVar[tuple[str, ...] | None] = None
    actuator_units: ClassVar[tuple[str, ...]] = ()
    # evaluation: per-episode physical metrics and plot signals (envs/core/metrics.py)
    episode_metrics: ClassVar[tuple] = ()
    tracked_signals: ClassVar[tuple] = ()
    effort_signals: ClassVar[tuple[tuple[str, str], ...]] = ()
    # robustness: the episode metric that sums up how well a policy does its job (lower is
    # better), and the variations that matter for the device (``training/robustness.py``)
    primary_metric: ClassVar[str] = "return"
    robustness_suite: ClassVar[dict] = {}
    # the episodes counted beside the primary metric (envs/core/metrics.py, SafetyEvent)
    safety_events: ClassVar[tuple] = ()
    # config fields that apply_model_config writes into the compiled model (the task need not be
    # rebuilt when only they change), and the MjModel arrays it writes (per simulation in a batch)
    model_config_fields: ClassVar[tuple[str, ...]] = ("actuator_strength",)
    model_config_arrays: ClassVar[tuple[str, ...]] = ("actuator_gainprm", "actuator_biasprm", "actuator_forcerange")
    # config fields the base env handles itself (no model change, no task rebuild)
    _SENSING_FIELDS: ClassVar[tuple[str, ...]] = ("action_latency", "observation_noise", "sensor_bias")
    # the episode state besides MuJoCo's physics (for pickling)
    episode_attributes: ClassVar[tuple[str, ...]] = (
        "_prev_action", "_phase0", "_step_index", "_schedule", "_last_obs", "_last_metrics", "_draws", "_delay", "_ended",
    )  # fmt: skip

    def __init__(self, render_mode: str | None = None, width: int = 480, height: int = 480,
                 camera_name: str | None = None, config=None, **overrides):  # fmt: skip
        self._init_args = dict(render_mode=render_mode, width=width, height=height, camera_name=camera_name)
        for name, value in (("width", width), ("height", height)):
            if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or not 1 <= value <= 8192:
                raise ValueError(f"{name} must be an integer number of pixels in [1, 8192], got {value!r}")
        self.config = configure(self.config_class, config, overrides)
        self._init_args["config"] = self.config
        self._spec = self.build_spec(self.config)
        timestep = self._spec.option.timestep
        ratio = self.config.control_dt / timestep
        if abs(ratio - round(ratio)) > 1e-9 * ratio or round(ratio) < 1:
            raise ValueError(
                f"control_dt = {self.config.control_dt} s must be a positive integer multiple of the "
                f"model timestep {timestep} s (got ratio {ratio:.6g})"
            )
        self.metadata = {**type(self).metadata, "render_fps": int(round(1.0 / self.config.control_dt))}
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode must be one of {self.metadata['render_modes']} or None, got {render_mode!r}")
        super().__init__(
            str(asset_path(*self.model_asset)), int(round(ratio)), None, render_mode=render_mode, width=width,
            height=height, camera_name=camera_name or self.default_camera,
        )  # fmt: skip
        cameras = [self.model.camera(i).name for i in range(self.model.ncam)]
        if camera_name is not None and camera_name not in cameras:
            raise ValueError(f"camera_name {camera_name!r} is not a camera of {type(self).__name__}; allowed: {cameras} or None")
        self.action_scale = self.make_action_scale()
        self.action_space = spaces.Box(-1.0, 1.0, (len(self.action_scale.names),), dtype=np.float32)
        self.action_structure = {name: slice(i, i + 1) for i, name in enumerate(self.action_scale.names)}
        # the config's model-level fields (drive inertias, actuator strength, ...) before the task reads the model
        self._actuator_ids = np.array([self.model.actuator(name).id for name in self.action_scale.names])
        self._mjcf_arrays = {name: a.copy() for name, a in self.model_arrays(self.model).items()}
        # the model fields a task changes during an episode (joint damping, ...), as compiled: a task
        # built later (a randomized episode's) must read these, not the last physics step's
        self._mjcf_task_fields = {name: getattr(self.model, name).copy() for name in self.task_class.model_fields}
        self._write_model_config(self.config)
        self.task = self.task_class(self.config, self.model, self.dt, self.action_scale)  # nominal: what controllers read
        self._task = self.task  # the episode's (the nominal one unless a randomized field changes it)
        self._rewards = RewardComposer(self.config.reward_weights, self.task.reward_terms, type(self.task).__name__)
        self._weights, self._reward_keys = self._rewards.weights, self._rewards.keys
        self._state = {name: getattr(self.data, name) for name in self.task.state_fields}
        self._state.update({name: getattr(self.model, name) for name in self.task.model_fields})
        # fields recorded after every physics step (Task.recorded_fields): (source view, (frame_skip, size) buffer) pairs
        self._records = [(recordable(self.data, name), np.zeros((self.frame_skip, getattr(self.data, name).size)))
                         for name in self.task.recorded_fields]  # fmt: skip
        self._state.update({f"physics_{name}": buffer for name, (_, buffer) in zip(self.task.recorded_fields, self._records)})
        self.observation_layout = self.task.observation_layout
        self.observation_structure = self.observation_layout.slices
        self.observation_space = spaces.Box(-np.inf, np.inf, (self.observation_layout.size,), dtype=np.float64)
        self.stride_frequency = self.task.stride_frequency
        self.episode_duration = self.task.episode_duration
        self._dt = self.dt
        self._episode_steps = self.task.episode_steps
        self._prev_action = np.zeros(self.action_space.shape[0])
        self._phase0 = 0.0
        self._step_index = 0
        self._ended = False  # the episode returned terminated or truncated: the next call must be reset
        self._schedule = self.task.signals(self.task.phase(0.0, np.arange(self._episode_steps + 1)))
        self._last_obs = np.zeros(self.observation_layout.size)
        self._last_metrics: dict[str, float] = {}
        self._nominal_model: mujoco.MjModel | None = None
        self._draws: dict[str, float] = {}
        self._episode_config = None
        self._use_config(self.config)

    @property
    def reward_terms(self) -> tuple[str, ...]:
        return self.task.reward_terms

    # -- the episode's config: randomization, model-level fields, imperfections -----------------
    @property
    def nominal_model(self) -> mujoco.MjModel:
        """A copy of the model with the nominal config's values (what controllers may read)."""
        if self._nominal_model is None:
            self._nominal_model = copy.copy(self.model)
        return self._nominal_model

    def apply_model_config(self, arrays: dict, config) -> None:
        """Write ``config``'s model-level fields into ``arrays`` (MjModel field name -> array: the
        model's own, or one simulation's rows of a batch), from the compiled MJCF's values
        (``self._mjcf_arrays``).  Subclasses extend it for their ``model_config_fields``."""
        ids, s = self._actuator_ids, config.actuator_strength
        for name in GaitEnv.model_config_arrays:
            arrays[name][ids] = self._mjcf_arrays[name][ids] * s

    def model_arrays(self, model) -> dict:
        """The MjModel arrays :meth:`apply_model_config` writes, by name."""
        return {name: getattr(model, name) for name in dict.fromkeys(GaitEnv.model_config_arrays + self.model_config_arrays)}

    def task_for(self, config, model: mujoco.MjModel | None = None) -> Task:
        """The task that simulates an episode of ``config`` on ``model`` (default the env's, with the
        episode's model-level fields written): the nominal task if no task-level field differs."""
        skip = set(self.model_config_fields) | set(self._SENSING_FIELDS) | {"randomize"}
        differs = [
            f.name for f in dataclasses.fields(config) if f.name not in skip and getattr(config, f.name) != getattr(self.config, f.name)
        ]
        if not differs:
            return self.task
        model = self.model if model is None else model
        for name, value in self._mjcf_task_fields.items():
            getattr(model, name)[...] = value
        return self.task_class(config, model, self.dt, self.action_scale)

    def draw_config(self, rng: np.random.Generator):
        """The next episode's config: the nominal one, or a draw of its ``randomize`` fields."""
        if not self.config.randomize:
            self._draws = {}
            return self.config
        self._draws = sample(self.config, rng)
        return episode_config(self.config, self._draws)

    def _write_model_config(self, config) -> bool:
        """Apply ``config``'s model-level fields to the simulation's model; True if it changed."""
        arrays = self.model_arrays(self.model)
        before = {name: a.copy() for name, a in arrays.items()}
        self.apply_model_config(arrays, config)
        if all(np.array_equal(before[name], a) for name, a in arrays.items()):
            return False
        mujoco.mj_setConst(self.model, self.data)  # the constants derived from masses, armature, ...
        mujoco.mj_resetData(self.model, self.data)
        return True

    def _use_config(self, config) -> None:
        if config is self._episode_config:
            return
        if config is not self.config:
            self.nominal_model  # noqa: B018  (the nominal copy, taken before the model changes)
        self._write_model_config(config)
        self._task = self.task_for(config)
        self._sensing = Sensing(config, self.observation_layout)
        self._delay = ActionDelay(config.action_latency, self.action_space.shape[0])
        self.stride_frequency = self._task.stride_frequency
        self.episode_duration = self._task.episode_duration
        self._episode_steps = self._task.episode_steps
        self._episode_config = config

    def make_action_scale(self) -> ActionScale:
        """The normalized-action map; default: the controlled actuators' ``ctrlrange``."""
        return action_scale_of(self.model, self.controlled_actuators, self.actuator_units)

    # -- model ------------------------------------------------------------------------------
    def build_spec(self, config) -> mujoco.MjSpec:
        """The MJCF as an editable spec; override to apply design parameters of the config."""
        return mujoco.MjSpec.from_file(str(asset_path(*self.model_asset)))

    def _initialize_simulation(self):
        check_spec_inertias(self._spec)  # a clear error for impossible inertias, before MuJoCo's terse one
        model = self._spec.compile()
        model.vis.global_.offwidth = max(model.vis.global_.offwidth, self.width)
        model.vis.global_.offheight = max(model.vis.global_.offheight, self.height)
        return model, mujoco.MjData(model)

    # -- gait clock and time-only signals ---------------------------------------------------
    @property
    def phase(self) -> float:
        """Gait phase in [0, 1) (0 = heel strike of the reference leg)."""
        return float(self._task.phase(self._phase0, self._step_index))

    def _signals(self, k: int) -> np.ndarray:
        if k >= len(self._schedule):  # stepping past the episode end: extend the schedule
            self._schedule = self._task.signals(self._task.phase(self._phase0, np.arange(k + self._episode_steps + 1)))
        return self._schedule[k]

    # -- Gymnasium API ----------------------------------------------------------------------
    def nominal_state(self) -> tuple[np.ndarray, np.ndarray]:
        """(qpos, qvel) of a noise-free reset at the current start phase."""
        return self.task.initial_state(self.np_random, 0.0, self._phase0)

    def reset(self, *, seed=None, options=None):
        check_reset(seed, options)
        return super().reset(seed=seed, options=options)

    def reset_model(self):
        compiling_for(self.spec.id if self.spec is not None else type(self).__name__)  # what a first run's notice names
        self._use_config(self.draw_config(self.np_random))
        task = self._task
        self._phase0 = task.start_phase(self.np_random)
        self._step_index, self._ended = 0, False
        self._schedule = task.signals(task.phase(self._phase0, np.arange(self._episode_steps + 1)))
        qpos, qvel = task.initial_state(self.np_random, self._episode_config.reset_noise_scale, self._phase0)
        self.set_state(qpos, qvel)
        self._fill_records()
        self._prev_action = np.zeros(self.action_space.shape[0])
        self._delay.reset()
        # the start's observation and metrics through the step's own kernel (its reward terms unused):
        # a first run compiles one kernel fewer per method than separate observe / metrics calls
        obs, _, self._last_metrics, _ = task.outcome(self._state, self._schedule[0], self._prev_action, self._prev_action)
        self._last_obs = self._sensing.observe(obs, self.np_random)
        return self._last_obs

    def _get_reset_info(self) -> dict[str, Any]:
        return {"sim_unstable": False, **self._last_metrics, **{f"randomized/{k}": v for k, v in self._draws.items()}}

    def step(self, action):
        check_not_ended(self._ended)
        a = check_action(action, self.action_space.shape, self.action_scale.names)
        data, k = self.data, self._step_index
        t_min = data.time + 0.5 * self._dt
        # MuJoCo resets the data (time -> 0) on a bad qpos/qvel/qacc and warns; a reset shows as
        # time running backwards, except in a first step, where the warning counters are read
        warnings = self._bad_state_warnings() if t_min < self._dt else None
        task = self._task
        task.actuate(self._state, self._delay.push(a), self._signals(k))
        substeps = task.has_substep and task.needs_substeps(self._state)
        if substeps or self._records:
            self._physics_steps(substeps)
        else:
            mujoco.mj_step(self.model, data, nstep=self.frame_skip)
        if data.time < t_min or (warnings is not None and self._bad_state_warnings() != warnings):
            return self._unstable_step()
        self._step_index = k = k + 1
        signals = self._signals(k)
        obs, terms, metrics, terminated = task.outcome(self._state, signals, a, self._prev_action)  # of the true state
        if not all_finite(obs):  # the last substep's integration is not checked by MuJoCo
            return self._unstable_step()
        reward, info, _ = self._rewards.weigh(terms)
        self._last_metrics = metrics
        info.update(metrics)
        info["sim_unstable"] = False
        self._prev_action = a
        self._last_obs = obs = self._sensing.observe(obs, self.np_random)  # what the policy sees
        if self.render_mode == "human":
            self.render()
        truncated = data.time >= self.episode_duration - 0.5 * self._dt
        self._ended = bool(terminated) or truncated
        return obs, reward, bool(terminated), truncated, info

    def _physics_steps(self, substeps: bool) -> None:
        """A control step one physics step at a time: inputs that follow the state or the time at every
        physics step (``Task.substep``, where ``substeps``), the fields recorded after each
        (``Task.recorded_fields``)."""
        task, model, data, records = self._task, self.model, self.data, self._records
        for i in range(self.frame_skip):
            if substeps:
                task.substep(self._state, data.time)
            mujoco.mj_step(model, data)
            for source, buffer in records:
                buffer[i] = source

    def _fill_records(self) -> None:
        """Every physics-step record set to the current values (a reset: no physics step yet)."""
        for source, buffer in self._records:
            buffer[:] = source

    def _bad_state_warnings(self) -> int:
        return int(self.data.warning.number[_BAD_STATE].sum())

    def _unstable_step(self):
        info = self._rewards.zeros()
        info.update(self._last_metrics)
        info["sim_unstable"] = True
        self._ended = True
        return self._last_obs.copy(), 0.0, False, True, info

    # -- pickling: rebuild from the config, then restore the physics and episode state ------
    def __getstate__(self):
        physics = np.empty(mujoco.mj_stateSize(self.model, mujoco.mjtState.mjSTATE_INTEGRATION))
        mujoco.mj_getState(self.model, self.data, physics, mujoco.mjtState.mjSTATE_INTEGRATION)
        episode = {k: getattr(self, k) for k in self.episode_attributes}
        return {"init": self._init_args, "physics": physics, "episode": episode, "np_random": self._np_random,
                "config": self._episode_config}  # fmt: skip

    def __setstate__(self, state):
        type(self).__init__(self, **state["init"])
        self._use_config(state["config"])
        mujoco.mj_setState(self.model, self.data, state["physics"], mujoco.mjtState.mjSTATE_INTEGRATION)
        mujoco.mj_forward(self.model, self.data)
        self._fill_records()
        for k, v in state["episode"].items():
            setattr(self, k, v)
        self._np_random = state["np_random"]
