"""Task logic of gaitgym/BionicAnkle-v0 as batch-ready functions (see ``envs/core/task.py``).

Signals (time only): phase sin/cos, reference theta now, its rate, the preview, the foot load
(vertical force, COP x) and the load's lever arm about the plate's centre of mass.  The load is
applied as a wrench on the plate, computed from the state at the start of each control step and
held over it.
"""

from __future__ import annotations

import numpy as np

from gaitgym.envs.ankle.load import FootLoad
from gaitgym.envs.ankle.model import JOINTS, AnkleDynamics
from gaitgym.envs.ankle.reference import SOURCE_STRIDE_FREQUENCY, ankle_reference
from gaitgym.envs.core.kernels import kernel, named, not_terminated, put, rows
from gaitgym.envs.core.layout import Layout
from gaitgym.envs.core.normative import normative_gait
from gaitgym.envs.core.task import Task

__all__ = ["AnkleTask"]


class AnkleTask(Task):
    state_fields = ("qpos", "qvel", "ctrl", "xfrc_applied", "actuator_force", "site_xpos")
    reward_terms = ("tracking", "effort", "action_rate")

    def __init__(self, config, model, dt, action_scale):
        super().__init__(config, model, dt, action_scale)
        self.qpos_index = np.array([model.joint(j).qposadr[0] for j in JOINTS])
        self.dof_index = np.array([model.joint(j).dofadr[0] for j in JOINTS])
        if list(self.qpos_index[:2]) != [0, 1] or list(self.dof_index[:2]) != [0, 1]:
            raise ValueError("ankle MJCF: arc_rotation and plate_pitch must be the first two joints")
        self.slider_q, self.slider_v = int(self.qpos_index[3]), int(self.dof_index[3])
        self.qpos0 = model.qpos0.copy()
        self.nv = model.nv
        self.plate = model.body("foot_plate").id
        self.plate_com = model.body_ipos[self.plate].copy()
        self.anchor_sites = (model.site("rod_anchor_rod").id, model.site("rod_anchor_plate").id)
        self.dynamics = AnkleDynamics.from_model(model)
        self.geometry = self.dynamics.geometry
        self.reference = ankle_reference()
        speed = config.walking_speed
        self.stride_frequency = SOURCE_STRIDE_FREQUENCY if speed is None else float(normative_gait().stride_frequency(speed))
        self.episode_duration = config.n_cycles / self.stride_frequency
        self.foot_load = FootLoad.from_model(model, config.robot_mass, config.cop_lateral)
        self.preview = np.asarray(config.preview_times) * self.stride_frequency
        n = len(config.preview_times)
        self.observation_layout = Layout((
            ("theta", 2, "rad"), ("theta_rate", 2, "rad/s"),
            ("actuator_position", 2, "rad, m"), ("actuator_velocity", 2, "rad/s, m/s"),
            ("phase", 2, "sin, cos"), ("reference", 2, "rad"), ("reference_rate", 2, "rad/s"),
            ("reference_preview", 2 * n, "rad"), ("foot_load", 2, "N, m"), ("previous_action", 2, "1"),
        ))  # fmt: skip
        s = self.observation_layout.slices
        self._theta, self._ref, self._load = s["theta"], s["reference"], s["foot_load"]
        self._n_obs_signals = 8 + 2 * n  # phase .. foot_load
        self._force = self._n_obs_signals - 2  # signal column of the vertical force
        self._arm = slice(self._n_obs_signals, self._n_obs_signals + 3)  # the lever-arm columns follow the observed signals
        self._gain = action_scale.half_range
        self._centre = action_scale.centre
        self.tracking_scale = config.tracking_scale
        ctrl = np.arange(model.nu)[self.ctrl_index]
        self._k = np.array([*ctrl, self.plate, self._force, self._arm.start, self.slider_q, self.slider_v, self._n_obs_signals,
                            self._ref.start, *self.anchor_sites, self._load.start], dtype=np.int64)  # fmt: skip
        self._p = np.array([*self._centre, *self._gain, self.tracking_scale])[None]

    # -- time-only signals -----------------------------------------------------------------------
    def start_phase(self, rng):
        return float(rng.uniform()) if self.config.random_start_phase else 0.0

    def signals(self, phase):
        phase = np.asarray(phase, dtype=float)
        angle = 2.0 * np.pi * phase
        force, cop = self.foot_load(phase)
        preview = self.reference.evaluate(phase[..., None] + self.preview, 0).reshape(phase.shape + (-1,))
        return np.concatenate(
            [
                np.sin(angle)[..., None],
                np.cos(angle)[..., None],
                self.reference.evaluate(phase, 0),
                self.reference.evaluate(phase, 1) * self.stride_frequency,
                preview,
                np.asarray(force, dtype=float)[..., None],
                cop[..., :1],
                cop - self.plate_com,
            ],
            -1,
        )

    # -- the per-step logic: compiled kernels over rows (module end; envs/core/kernels.py) ----------
    def actuate(self, state, action, signals):
        """Motor commands, and the foot load as a wrench on the plate: the vertical force at the
        lever arm turned by the plate's rotation Rot(x) Rot(y), held over the control step."""
        _actuate(rows(state["ctrl"]), rows(state["xfrc_applied"], 2), rows(state["qpos"]), rows(signals), rows(action), self._k, self._p)

    def observe(self, state, signals, previous_action):
        q = state["qpos"]
        obs = np.empty(q.shape[:-1] + (self.observation_layout.size,))
        _observe(rows(q), rows(state["qvel"]), rows(signals), rows(previous_action), self._k, rows(obs))
        return obs

    def reward(self, obs, action, previous_action, signals, state):
        terms = np.empty(obs.shape[:-1] + (len(self.reward_terms),))
        _reward(rows(obs), rows(action), rows(previous_action), self._k, self._p, rows(terms))
        return terms

    def metrics(self, obs, state):
        values = np.empty(obs.shape[:-1] + (len(METRICS),))
        _metrics(rows(obs), rows(state["actuator_force"]), rows(state["site_xpos"], 2), self._k, rows(values))
        return named(METRICS, values)

    def outcome(self, state, signals, action, previous_action):
        q = state["qpos"]
        lead = q.shape[:-1]
        obs, terms, values = self.step_outputs(lead, len(METRICS))
        _step(rows(q), rows(state["qvel"]), rows(state["actuator_force"]), rows(state["site_xpos"], 2), rows(signals), rows(action),
              rows(previous_action), self._k, self._p, rows(obs), rows(terms), rows(values))  # fmt: skip
        return obs, terms, named(METRICS, values), not_terminated(lead)

    # -- reset -------------------------------------------------------------------------------------
    def closed_state(self, theta, rate):
        """Loop-closed (qpos, qvel) for ankle angles and rates (..., 2) (inverse kinematics)."""
        theta, rate = np.asarray(theta, dtype=float), np.asarray(rate, dtype=float)
        lead = theta.shape[:-1]
        qpos, qvel = np.broadcast_to(self.qpos0, lead + self.qpos0.shape).copy(), np.zeros(lead + (self.nv,))
        jq, frames = self.geometry.joint_jacobian(theta)
        qpos[..., self.qpos_index] = self.geometry.frame_coordinates(frames)
        qvel[..., self.dof_index] = jq[..., 0] * rate[..., None, 0] + jq[..., 1] * rate[..., None, 1]  # (the same arithmetic per row)
        return qpos, qvel

    def _start(self, rng, noise_scale, phase0):
        """(theta, rate) on the reference at ``phase0``, with the noise of the independent coordinates."""
        theta = self.reference.evaluate(phase0, 0)
        rate = self.reference.evaluate(phase0, 1) * self.stride_frequency
        if noise_scale > 0:
            theta = theta + rng.uniform(-noise_scale, noise_scale, 2)
            rate = rate + rng.uniform(-noise_scale, noise_scale, 2)
        return theta, rate

    def initial_state(self, rng, noise_scale, phase0):
        """On the reference at ``phase0``; noise in the independent coordinates keeps the loop closed."""
        return self.closed_state(*self._start(rng, noise_scale, phase0))

    def initial_states(self, rngs, noise_scale, phase0):
        """:meth:`initial_state` of each (generator, start phase), the loop closed for all of them at once."""
        theta, rate = zip(*(self._start(rng, noise_scale, p) for rng, p in zip(rngs, phase0)))
        return self.closed_state(np.array(theta), np.array(rate))


# -- compiled per-step kernels (envs/core/kernels.py): one env's row, looped over a batch's --------
METRICS = ("tracking_error_x", "tracking_error_y", "arc_torque", "slider_force", "loop_residual", "foot_load")
# AnkleTask._k: actuator ids, the plate's body id, signal/state/observation addresses, the loop's sites
_ARC_CTRL, _SLIDER_CTRL, _PLATE, _FORCE, _ARM, _SLIDER_Q, _SLIDER_V, _N_SIGNALS, _REF, _ANCHOR_ROD, _ANCHOR_PLATE, _LOAD = range(12)
# AnkleTask._p, one row: motor command centre (2), gain (2), tracking kernel scale
_CENTRE, _GAIN, _TRACKING_SCALE = 0, 2, 4


@kernel(inner=True)
def _actuate_row(ctrl, xfrc, q, signals, action, k, p):
    force = signals[k[_FORCE]]
    ax, ay, az = signals[k[_ARM]], signals[k[_ARM] + 1], signals[k[_ARM] + 2]
    cx, sx, cy, sy = np.cos(q[0]), np.sin(q[0]), np.cos(q[1]), np.sin(q[1])
    x, z = cy * ax + sy * az, -sy * ax + cy * az  # lever arm in the world: Rot(x) Rot(y) arm
    wrench = xfrc[k[_PLATE]]
    wrench[2] = force
    wrench[3] = (cx * ay - sx * z) * force  # arm x (0, 0, F)
    wrench[4] = -x * force
    ctrl[k[_ARC_CTRL]] = p[_CENTRE] + p[_GAIN] * action[0]
    ctrl[k[_SLIDER_CTRL]] = p[_CENTRE + 1] + p[_GAIN + 1] * action[1]


@kernel(inner=True)
def _observe_row(q, v, signals, previous_action, k, obs):
    """theta, theta rate, actuator position and velocity (arc angle, slider), the signals, previous action."""
    put(obs, 0, q, 0, 2)
    put(obs, 2, v, 0, 2)
    obs[4], obs[5], obs[6], obs[7] = q[0], q[k[_SLIDER_Q]], v[0], v[k[_SLIDER_V]]
    n = k[_N_SIGNALS]
    put(obs, 8, signals, 0, n)
    put(obs, 8 + n, previous_action, 0, previous_action.size)


@kernel(inner=True)
def _reward_row(obs, action, previous_action, k, p, terms):
    """Tracking kernel exp(-|theta error / scale|^2), effort, action rate."""
    x, y = (obs[0] - obs[k[_REF]]) / p[_TRACKING_SCALE], (obs[1] - obs[k[_REF] + 1]) / p[_TRACKING_SCALE]
    effort = rate = 0.0
    for j in range(action.size):
        d = action[j] - previous_action[j]
        effort += action[j] * action[j]
        rate += d * d
    terms[0], terms[1], terms[2] = np.exp(-(x * x + y * y)), effort / action.size, rate / action.size


@kernel(inner=True)
def _metrics_row(obs, force, sites, k, m):
    rod, plate = sites[k[_ANCHOR_ROD]], sites[k[_ANCHOR_PLATE]]  # the loop residual: the welded cross's two halves apart
    dx, dy, dz = rod[0] - plate[0], rod[1] - plate[1], rod[2] - plate[2]
    m[0], m[1] = obs[0] - obs[k[_REF]], obs[1] - obs[k[_REF] + 1]
    m[2], m[3] = force[0], force[1]
    m[4] = np.sqrt(dx * dx + dy * dy + dz * dz)
    m[5] = obs[k[_LOAD]]


@kernel
def _actuate(ctrl, xfrc, q, signals, action, k, p):
    for r in range(ctrl.shape[0]):
        pr = p[r % p.shape[0]]
        _actuate_row(ctrl[r], xfrc[r], q[r], signals[r], action[r], k, pr)


@kernel
def _observe(q, v, signals, previous_action, k, obs):
    for r in range(obs.shape[0]):
        _observe_row(q[r], v[r], signals[r], previous_action[r], k, obs[r])


@kernel
def _reward(obs, action, previous_action, k, p, terms):
    for r in range(obs.shape[0]):
        pr = p[r % p.shape[0]]
        _reward_row(obs[r], action[r], previous_action[r], k, pr, terms[r])


@kernel
def _metrics(obs, force, sites, k, m):
    for r in range(obs.shape[0]):
        _metrics_row(obs[r], force[r], sites[r], k, m[r])


@kernel
def _step(q, v, force, sites, signals, action, previous_action, k, p, obs, terms, m):
    for r in range(obs.shape[0]):
        pr = p[r % p.shape[0]]
        _observe_row(q[r], v[r], signals[r], action[r], k, obs[r])
        _reward_row(obs[r], action[r], previous_action[r], k, pr, terms[r])
        _metrics_row(obs[r], force[r], sites[r], k, m[r])
