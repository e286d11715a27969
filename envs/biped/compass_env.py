"""gaitgym/CompassGait-v0: the compass-gait walker (analytic hybrid model, no MuJoCo).

The walker of ``envs/biped/compass.py`` with a hip motor; one action per control tick: the hip
torque, normalized to [-1, 1] of ``max_torque`` and held over the tick (the source's Hipswing
gains are the baseline controller, not the action).  Between ticks the single-stance equations are
integrated with heel-strike events -- compiled (``envs/biped/stance.py``: the walker's own
equations and ``solve_ivp``'s RK45 and events, step for step, in a few microseconds per tick); a
heel strike inside a tick applies the jump map and the integration continues.  Units are the source's nondimensional ones (g = l = 1).

Presets (``model``): ``flat_hip`` -- the source's flat-ground walker with round feet (M = 1,
m = 0.5, I = 0.02, c = 0.5, r = 0.2, gamma = 0), which needs the hip motor; ``passive_slope`` --
the simplest walking model on a 0.009 rad slope (M = 1000, m = 1, point feet), which walks with
zero torque.  Episodes start on the preset's period-1 limit cycle just after a heel strike, plus
``reset_noise_scale`` relative noise, and end after ``n_steps`` heel strikes (truncation) or a fall
(termination).

Reward terms: ``speed`` (hip velocity along the slope), ``periodicity`` (at each heel strike,
exp(-|z_k - z_{k-1}|^2 / 0.01^2) of successive post-impact states), ``effort`` (squared normalized
torque), ``alive``, ``work`` (absolute hip power over the weight).  This env has no batched form
(its episodes' events fall at different times): ``--vec-env batch`` falls back to DummyVecEnv.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass, replace
from functools import lru_cache

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from gaitgym.envs.biped.compass import FLAT_HIP, PASSIVE_SLOPE, CompassParameters, CompassWalker
from gaitgym.envs.biped.stance import FAILED, FALL, STRIKE, integrate_at_torque, parameter_row
from gaitgym.envs.core.config import GaitConfig, RewardWeights, configure, param
from gaitgym.envs.core.contract import RewardComposer, check_action, check_not_ended, check_reset
from gaitgym.envs.core.docs import document_arguments
from gaitgym.envs.core.imperfections import ActionDelay, Sensing
from gaitgym.envs.core.kernels import compiling_for
from gaitgym.envs.core.layout import ActionScale, Layout
from gaitgym.envs.core.metrics import NONNEGATIVE, EpisodeMetric, SafetyEvent
from gaitgym.envs.core.randomization import episode_config, sample
from gaitgym.envs.core.rewards import exp_tracking, normalized_effort

__all__ = ["CompassConfig", "CompassGaitEnv", "CompassRewardWeights"]

PRESETS = {"flat_hip": FLAT_HIP, "passive_slope": PASSIVE_SLOPE}
# post-impact fixed points (theta, theta1', theta2') of the presets' period-1 gaits (limit_cycle.py;
# flat_hip under the source's Hipswing/Hipfree with P = 0.2, D = 0.1, q3ref = 0.4); tested there
START = {"flat_hip": (0.20310595, 0.27538992, 0.20767207), "passive_slope": (0.20016107, 0.19990606, 0.18410059)}
# where a walker has no period-1 gait near its preset's (a slope too steep, a passive walker uphill)
NO_GAIT_START = (0.2, 0.25, 0.2)


@lru_cache(maxsize=64)
def gait_start(params: CompassParameters, model: str) -> tuple[float, float, float] | None:
    """The post-impact fixed point of this walker's period-1 gait (passive, or under the flat
    preset's Hipswing/Hipfree controller), found from its preset's; None where there is none
    near it.  Cached: a root solve costs a few seconds."""
    from gaitgym.envs.biped.limit_cycle import FLAT_HIPSWING, fixed_point

    try:
        z, _ = fixed_point(params, START[model], FLAT_HIPSWING if model == "flat_hip" else None)
    except ValueError:
        return None
    return tuple(float(v) for v in z)


@dataclass(frozen=True)
class CompassRewardWeights(RewardWeights):
    speed: float = param(1.0, doc="hip velocity along the slope (nondimensional)")
    periodicity: float = param(1.0, low=0.0, doc="similarity of successive post-impact states (at heel strikes)")
    effort: float = param(-0.1, high=0.0, doc="squared normalized hip torque")
    alive: float = param(0.1, low=0.0, doc="per control tick")
    work: float = param(0.0, high=0.0, doc="hip work (absolute) in the tick over the weight and the tick: a power")


@dataclass(frozen=True)
class CompassConfig(GaitConfig):
    model: str = param("flat_hip", choices=tuple(PRESETS), doc="parameter preset")
    gamma: float | None = param(None, unit="rad", low=-0.2, high=0.2, optional=True, randomizable=True, doc="slope (None: the preset's)")
    hip_mass: float | None = param(None, low=1e-3, high=1e4, optional=True, randomizable=True, doc="M (None: the preset's)")
    leg_mass: float | None = param(None, low=1e-3, high=1e4, optional=True, randomizable=True, doc="m (None: the preset's)")
    foot_radius: float | None = param(None, low=0.0, high=0.9, optional=True, doc="r (None: the preset's)")
    control_dt: float = param(0.05, unit="sqrt(l/g)", low=1e-3, high=1.0, doc="control tick (nondimensional time)")
    max_torque: float = param(0.5, unit="M g l", low=1e-3, high=100.0, doc="hip torque at action +-1")
    n_steps: int = param(20, low=1, high=1000, doc="heel strikes per episode")
    max_step_period: float = param(
        20.0, unit="sqrt(l/g)", low=1.0, high=1e4, doc="truncate a step that lasts longer (a walker balanced in place never strikes)"
    )
    reset_noise_scale: float = param(0.01, low=0.0, high=0.5, doc="relative noise on the start state")
    reward_weights: CompassRewardWeights = param(CompassRewardWeights(), doc="weights of the reward terms")


@document_arguments
class CompassGaitEnv(gym.Env):
    """The compass-gait walker, hip-actuated on flat ground or passive on a slope (analytic model).

    ## Description

    Hip mass M, legs of mass m (centre of mass c from the hip, inertia I), leg length l, round
    feet of radius r, slope gamma; nondimensional units g = l = 1.  Single-stance equations of
    motion are integrated with heel-strike events and the inelastic heel-strike jump map
    (:mod:`gaitgym.envs.biped.compass`).  Presets (``model``): ``flat_hip`` (M = 1, m = 0.5,
    I = 0.02, c = 0.5, r = 0.2, flat ground, needs the hip motor) and ``passive_slope`` (the
    simplest walking model, M = 1000, m = 1, point feet, a 0.009 rad slope, walks with zero torque).

    ## Action Space

    ``Box(-1, 1, (1,), float32)``: the hip torque between the legs, held over a control tick:

    | index | actuator | unit | range |
    |---|---|---|---|
    | 0 | `hip_motor` | M g l | -max_torque ... max_torque (0.5) |

    ## Observation Space

    ``Box(-inf, inf, (6,), float64)`` (``env.unwrapped.observation_structure``):

    | name | size | unit | content |
    |---|---|---|---|
    | `theta` | 2 | rad | stance and swing leg angles from the slope normal |
    | `theta_rate` | 2 | rad / sqrt(l/g) | their rates |
    | `time_in_step` | 1 | sqrt(l/g) | time since the last heel strike |
    | `hip_height` | 1 | l | hip height above the slope |

    ## Rewards

    ``speed`` (hip velocity along the slope, weight 1), ``periodicity`` (at each heel strike,
    exp(-|z_k - z_{k-1}|^2 / 0.01^2) of successive post-impact states, 1), ``effort`` (squared
    normalized torque, -0.1), ``alive`` (0.1), ``work`` (absolute hip work in the tick over the
    weight (M + 2m) g l and the tick: a power in the units of ``speed``, so ``speed + w work`` trades
    distance against the cost of transport; 0 by default).  Metrics in ``info``: ``speed``, ``step_length``,
    ``step_period``, ``distance``, ``heel_strikes``, ``cost_of_transport``, ``hip_torque``.

    ## Starting State

    On this walker's period-1 limit cycle just after a heel strike -- the preset's, or for a walker
    whose ``gamma``, ``hip_mass``, ``leg_mass`` or ``foot_radius`` is given, its own fixed point,
    solved at construction from the preset's (passive, or under the flat preset's Hipswing/Hipfree
    controller; cached per walker) -- times (1 + uniform noise of relative size
    ``reset_noise_scale``).  Where no gait is found the env warns, ``starts_on_gait`` is False and
    episodes start from (0.2, 0.25, 0.2).  A randomized episode starts from the nominal walker's
    fixed point: its draw is a perturbation of that gait.

    ## Episode End

    Termination on a fall; truncation after ``n_steps`` heel strikes, or with ``info["stalled"]``
    when a step lasts longer than ``max_step_period`` (a walker held in place would otherwise never
    end its episode).  A failed integration truncates with ``info["sim_unstable"]``.

    ## Version History

    - v0: initial version (gaitgym 0.1).
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 20}
    config_class = CompassConfig
    reward_terms = ("speed", "periodicity", "effort", "alive", "work")
    episode_metrics = (
        EpisodeMetric("mean_speed", "speed", "mean", "l sqrt(g/l)"),
        EpisodeMetric("step_length", "step_length", "final", "l"),
        EpisodeMetric("step_period", "step_period", "final", "sqrt(l/g)", bounds=NONNEGATIVE),
        EpisodeMetric("distance", "distance", "final", "l"),
        EpisodeMetric("heel_strikes", "heel_strikes", "final", "1", bounds=NONNEGATIVE),
        EpisodeMetric("cost_of_transport", "cost_of_transport", "final", "1", bounds=NONNEGATIVE),
        EpisodeMetric("rms_torque", "hip_torque", "rms", "M g l"),
        EpisodeMetric("stalled", "stalled", "max", "1", bounds=(0.0, 1.0)),
    )
    tracked_signals = ()
    effort_signals = (("hip_torque", "M g l"), ("speed", "l sqrt(g/l)"))
    primary_metric = "cost_of_transport"
    speed_metric = "mean_speed"  # a cost of transport is compared at matched speeds (training/tune.py)
    safety_events = (
        SafetyEvent("fall", "terminated", 0.5, "the walker fell (hip below the legs' reach, or the stance leg past horizontal)"),
        SafetyEvent("stall", "stalled", 0.5, "a step lasted longer than max_step_period: the walker stood still"),
    )
    # legs heavier or lighter than the model's, ground that is not flat
    robustness_suite = {"vary": {"leg_mass": [0.4, 0.6]}, "randomize": {"leg_mass": [0.4, 0.6], "gamma": [-0.01, 0.01]}}

    def __init__(self, render_mode: str | None = None, config=None, **overrides):
        self.config = cfg = configure(CompassConfig, config, overrides)
        self._init_args = dict(render_mode=render_mode, config=cfg)
        self.params = self.parameters(cfg)
        self.walker = CompassWalker(self.params)
        self._stance = parameter_row(self.params)  # the walker as the compiled stance's row (stance.py)
        self._end, self._work = np.empty(4), np.empty(2)
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode must be one of {self.metadata['render_modes']} or None, got {render_mode!r}")
        self.render_mode = render_mode
        self.dt = cfg.control_dt
        self.action_scale = ActionScale(("hip_motor",), ("M g l",), [-cfg.max_torque], [cfg.max_torque])
        self.action_space = spaces.Box(-1.0, 1.0, (1,), dtype=np.float32)
        self.action_structure = {"hip_motor": slice(0, 1)}
        self.observation_layout = Layout((
            ("theta", 2, "rad"), ("theta_rate", 2, "rad / sqrt(l/g)"), ("time_in_step", 1, "sqrt(l/g)"), ("hip_height", 1, "l"),
        ))  # fmt: skip
        self.observation_structure = self.observation_layout.slices
        self.observation_space = spaces.Box(-np.inf, np.inf, (self.observation_layout.size,), dtype=np.float64)
        self._rewards = RewardComposer(cfg.reward_weights, self.reward_terms, type(self).__name__)
        overridden = self.params != PRESETS[cfg.model]
        start = START[cfg.model] if not overridden else gait_start(self.params, cfg.model)
        self.starts_on_gait = start is not None  # False: no period-1 gait was found for this walker
        if start is None:
            warnings.warn(
                f"CompassGait-v0: no period-1 gait of this {cfg.model} walker ({self.params}) near its preset's: episodes start "
                f"from {NO_GAIT_START}, and a passive walker falls within a few steps", stacklevel=2,
            )  # fmt: skip
            start = NO_GAIT_START
        self.start = np.asarray(start, dtype=float)
        self._episode_config, self._draws = cfg, {}
        self._sensing, self._delay = Sensing(cfg, self.observation_layout), ActionDelay(cfg.action_latency, 1)
        self._reset_episode(self.start)

    # the config fields that override a preset's walker parameter, by parameter name
    OVERRIDES = (("gamma", "gamma"), ("M", "hip_mass"), ("m", "leg_mass"), ("r", "foot_radius"))

    @staticmethod
    def parameters(cfg):
        """The walker's parameters: the preset with the config's overrides."""
        changes = {k: getattr(cfg, name) for k, name in CompassGaitEnv.OVERRIDES if getattr(cfg, name) is not None}
        return replace(PRESETS[cfg.model], **changes)

    def nominal_value(self, field: str) -> float | None:
        """The nominal value of a config field that overrides a walker parameter (the preset's where
        the config leaves it None), in the walker's units; None for other fields."""
        name = dict((f, k) for k, f in self.OVERRIDES).get(field)
        return None if name is None else float(getattr(self.parameters(self.config), name))

    def _use_config(self, cfg) -> None:
        """An episode of ``cfg`` (a draw of ``randomize``): its walker, sensing and latency; the
        published ``params`` stay the nominal ones (what a controller reads)."""
        if cfg is self._episode_config:
            return
        self.walker = CompassWalker(self.parameters(cfg))
        self._stance = parameter_row(self.walker.p)
        self._sensing, self._delay = Sensing(cfg, self.observation_layout), ActionDelay(cfg.action_latency, 1)
        self._episode_config = cfg

    # -- state --------------------------------------------------------------------------------------
    def nominal_state(self) -> np.ndarray:
        theta, w1, w2 = self.start
        return np.array([-theta, theta, w1, w2])

    def _reset_episode(self, z):
        theta, w1, w2 = z
        self.state = np.array([-theta, theta, w1, w2])
        self.time = self.time_in_step = self.work = 0.0
        self._ended = False  # set once an episode returns terminated or truncated: the next call must be reset
        self.x_offset = -float(self.walker.hip(self.state)[0])  # hip position along the slope = 0 at reset
        self.strikes, self.step_length, self.step_period = 0, 0.0, 0.0
        self.previous_impact = np.asarray(z, float)
        self._obs()  # the first finite observation

    def _obs(self):
        hip = self.walker.hip(self.state)
        obs = np.concatenate([self.state, [self.time_in_step, hip[1]]])
        if np.isfinite(obs).all():  # the last finite state and observation, for a diverging step
            self._last_state, self._last_obs = self.state.copy(), obs
        return obs

    def _distance(self):
        return float(self.walker.hip(self.state)[0] + self.x_offset)

    def reset(self, *, seed=None, options=None):
        check_reset(seed, options)
        super().reset(seed=seed)
        compiling_for(self.spec.id if self.spec is not None else type(self).__name__)  # what a first run's notice names
        if self.config.randomize:
            self._draws = sample(self.config, self.np_random)
            self._use_config(episode_config(self.config, self._draws))
        noise = self.config.reset_noise_scale
        z = self.start * (1.0 + (self.np_random.uniform(-noise, noise, 3) if noise > 0 else 0.0))
        self._reset_episode(z)
        self._delay.reset()
        draws = {f"randomized/{k}": v for k, v in self._draws.items()}
        info = {"sim_unstable": False, "stalled": False, **self._metrics(0.0, 0.0), **draws}
        return self._sensing.observe(self._obs(), self.np_random), info

    @property
    def _weight(self) -> float:
        """(M + 2m) g l of the episode's walker: work over it is a distance."""
        p = self.walker.p
        return (p.M + 2 * p.m) * p.g * p.l

    def _metrics(self, torque, speed):
        distance, weight = self._distance(), self._weight
        return {
            "speed": speed,
            "hip_torque": torque,
            "step_length": self.step_length,
            "step_period": self.step_period,
            "distance": distance,
            "heel_strikes": float(self.strikes),
            "cost_of_transport": self.work / (weight * max(distance, 1e-6)),
        }

    # -- dynamics ---------------------------------------------------------------------------------------
    def step(self, action):
        check_not_ended(self._ended)
        a = check_action(action, self.action_space.shape, self.action_scale.names)
        torque = float(self.action_scale.to_physical(self._delay.push(a))[0]) * self._episode_config.actuator_strength
        x_before, t_end, work_before = self._distance(), self.time + self.dt, self.work
        fell, periodic = False, 0.0
        try:
            while self.time < t_end - 1e-12:  # the torque held over the tick; compiled (stance.py), as walker.integrate
                t, reason = integrate_at_torque(self._stance, self.state, torque, self.time, t_end, 1e-8, 0.05, self._end, self._work)
                if reason == FAILED:
                    raise FloatingPointError("the stance integration's step size fell below its floor")
                self.work += float(self._work[0])  # |torque x inter-leg rate| on the integrator's nodes
                self.time_in_step += t - self.time
                self.time, self.state = float(t), self._end.copy()
                if reason == FALL:
                    fell = True
                    break
                if reason == STRIKE:
                    x_hip = self._distance()
                    self.step_length = 2.0 * (self.walker.p.l - self.walker.p.r) * float(np.sin(self.state[0]))
                    self.state = self.walker.heel_strike(self.state)
                    self.x_offset = x_hip - float(self.walker.hip(self.state)[0])  # hip continuity across the swap
                    z = np.array([self.state[1], self.state[2], self.state[3]])
                    periodic += float(exp_tracking(z - self.previous_impact, 0.01))
                    self.previous_impact = z
                    self.step_period, self.time_in_step = self.time_in_step, 0.0
                    self.strikes += 1
        except (ValueError, np.linalg.LinAlgError, FloatingPointError):
            return self._unstable(a)
        if not np.all(np.isfinite(self.state)):
            return self._unstable(a)
        speed = (self._distance() - x_before) / self.dt
        power = (self.work - work_before) / (self._weight * self.dt)  # per weight: a speed, as `speed` is
        terms = np.array([speed, periodic, float(normalized_effort(a, 1.0)), 1.0, power])
        reward, info, _ = self._rewards.weigh(terms)
        info.update(self._metrics(torque, speed))
        info["sim_unstable"] = False
        terminated = fell or abs(self.state[0]) > math.pi / 2
        stalled = self.time_in_step > self.config.max_step_period
        truncated = (not terminated) and (self.strikes >= self.config.n_steps or stalled)
        info["stalled"] = bool(stalled)
        self._ended = bool(terminated or truncated)
        return self._sensing.observe(self._obs(), self.np_random), reward, bool(terminated), bool(truncated), info

    def _unstable(self, action):
        """As the MuJoCo envs: truncate, flag, and return the last finite observation (the state
        goes back to it); the episode is over."""
        info = self._rewards.zeros()
        self._ended = True
        self.state = self._last_state.copy()
        info.update(self._metrics(0.0, 0.0))
        info["sim_unstable"], info["stalled"] = True, False
        return self._last_obs.copy(), 0.0, False, True, info

    # -- rendering ----------------------------------------------------------------------------------------
    def render(self):
        if self.render_mode != "rgb_array":
            return None
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        p, (t1, t2) = self.params, self.state[:2]
        hip = self.walker.hip(self.state)
        x0 = self.x_offset
        foot1 = hip - p.l * np.array([np.sin(t1), np.cos(t1)])
        foot2 = hip - p.l * np.array([np.sin(t2), np.cos(t2)])
        fig, ax = plt.subplots(figsize=(4, 3), dpi=80)
        for foot, colour in ((foot1, "tab:blue"), (foot2, "tab:red")):
            ax.plot([hip[0] + x0, foot[0] + x0], [hip[1], foot[1]], colour, lw=3)
        ax.plot(hip[0] + x0, hip[1], "ko", ms=10)
        ax.axhline(0, color="k", lw=1)
        ax.set_xlim(hip[0] + x0 - 1.5, hip[0] + x0 + 1.5)
        ax.set_ylim(-0.1, 1.4)
        ax.set_aspect("equal")
        ax.axis("off")
        fig.canvas.draw()
        image = np.asarray(fig.canvas.buffer_rgba())[..., :3].copy()
        plt.close(fig)
        return image

    def close(self):
        pass
