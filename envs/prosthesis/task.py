"""Task logic of gaitgym/ProsthesisRig-v0 as batch-ready functions (see ``envs/core/task.py``).

References (normative walking model at ``walking_speed``): hip height ``q1 = hip_bias +
pelvis_vertical(phase)``, thigh ``q2 = thigh_angle(phase) - pi/2``; for comparison metrics the
able-bodied knee flexion and, when landed, the vertical GRF profile scaled to
``target_peak_force``.

No-slip stance (Sec. 3: in stance the foot moves with the belt, -V_H): with the stage on the hip
and thigh references and the foot held by the belt, the passive knee takes the one angle the
constraint leaves (:meth:`stance_path`, from :meth:`RigModel.no_slip_knee`).  The able-bodied
thigh turns faster in early stance than in late stance, so on a constant-speed belt a locked
straight leg cannot follow it: the belt (friction up to ~500 N at a 0.93 m lever) overpowers the
150 N m stage and the thigh voltage saturates.  The default belt speed is therefore the slowest
one for which that stance never asks the knee to hyperextend (1.40 m/s at 1.2 m/s walking): the
knee then yields to ~12 deg in loading and re-extends by terminal stance (~40 % of the cycle) --
the stance flexion wave of the able-bodied knee -- and the thigh tracks with unsaturated
voltages.  Slower belts lock the knee and fight the thigh (tested).

Landing (``contact=True``): the paper biased the vertical stage until the peak belt force reached
450 N.  Here the bias is solved in closed form before the episode: the deepest foot position of
the no-slip stance (the foot held from heel strike, knee straight) goes ``target_peak_force /
belt_stiffness`` into the belt (resting on its deck).  Episodes start where that stance meets
the belt (:attr:`landing_phase`, with the knee and the deck on it); in steady cycles the knee
ends its swing a few degrees flexed and the foot touches down just before heel strike.  The
force then rises and falls twice -- landing/loading and push-off peaks around a midstance dip,
from the hip rising over the leg -- and peaks at 455-475 N for 450 N (SMC).  Softer belts or
larger targets land deeper and the foot hits the belt in swing (the passive knee flexes only ~42
deg: ~2 mm of mid-swing clearance); deflections that do not fit the stage travel are refused.
In the air (``contact=False``) the straight leg clears the belt by 5 cm all cycle.

The knee damper's valve is a check valve: the task sets the damper actuator's gain to the flexion
coefficient while the knee flexes and to the extension coefficient otherwise (switched at the
control rate).
"""

from __future__ import annotations

import numpy as np
from scipy.optimize import brentq

from gaitgym.envs.core.kernels import kernel, named, not_terminated, put, rows
from gaitgym.envs.core.layout import Layout
from gaitgym.envs.core.normative import normative_gait
from gaitgym.envs.core.task import Task
from gaitgym.envs.core.treadmill import Treadmill
from gaitgym.envs.prosthesis.model import JOINTS, RigModel

__all__ = ["ProsthesisTask"]

CLEARANCE = 0.05  # m, foot above the belt when swinging in the air
TRAVEL = 0.1524  # m, half the 12 in ballscrew stroke (q1 = 0 at mid travel)


class ProsthesisTask(Task):
    state_fields = ("qpos", "qvel", "ctrl", "sensordata")
    reward_terms = ("hip_tracking", "thigh_tracking", "effort", "action_rate", "foot_slip", "knee_fidelity", "grf_profile")

    def __init__(self, config, model, dt, action_scale):
        super().__init__(config, model, dt, action_scale)
        self.rig = RigModel.from_model(model, b_flexion=config.knee_flexion_damping, b_extension=config.knee_extension_damping)
        p = self.rig.p
        self.qpos_index = np.array([model.joint(j).qposadr[0] for j in JOINTS])
        self.dof_index = np.array([model.joint(j).dofadr[0] for j in JOINTS])
        if list(self.qpos_index) != [0, 1, 2] or list(self.dof_index) != [0, 1, 2]:
            raise ValueError("prosthesis MJCF: hip_slide, thigh and knee must be the first three joints")
        self.treadmill = Treadmill.from_model(model)
        if self.treadmill.deck_q is None:
            raise ValueError("prosthesis MJCF: the treadmill needs its compliant deck (slide belt_deck)")
        self.damper_ctrl = model.actuator("knee_damper").id
        kv = -model.actuator_gainprm[self.damper_ctrl][2]  # the damper actuator's full-scale coefficient
        self.flexion_gain, self.extension_gain = p.b_flexion / kv, p.b_extension / kv
        adr = {s: model.sensor(s).adr[0] for s in ("load_cell_force", "foot_velocity")}
        self._load_cell = slice(adr["load_cell_force"], adr["load_cell_force"] + 3)
        self._foot_vx = adr["foot_velocity"]
        self.hip_height = float(model.body("carriage").pos[2])  # hip axis height at q1 = 0
        self.qpos0 = model.qpos0.copy()
        self.nv = model.nv
        self.deck_rest = self.treadmill.deck_rest  # deck sag under its own weight

        gait = normative_gait()
        self.stride_frequency = float(gait.stride_frequency(config.walking_speed))
        self.episode_duration = config.n_cycles / self.stride_frequency
        self.stance_fraction = gait.stance_fraction
        angles = gait.reference(["pelvis_vertical", "thigh_angle", "knee_flexion"])
        self._angles = angles
        self.foot_offset = float(model.geom_pos[model.geom("foot_blade").id][2])
        blade = model.geom("foot_blade")  # the contact sphere, its centre behind the foot tip along the shank
        self._sphere = (float(model.site("foot_tip").pos[0] - blade.pos[0]), float(blade.size[0]))
        self._grf_shape = gait.vertical_grf
        grid = np.linspace(0, 1, 2000, endpoint=False)
        self._grf_peak = float(np.max(gait.vertical_grf(grid)))
        self._place_rig(config, grid, angles(grid))
        n = len(config.preview_times)
        self.preview = np.asarray(config.preview_times) * self.stride_frequency
        self.observation_layout = Layout((
            ("q", 3, "m, rad, rad"), ("q_rate", 3, "m/s, rad/s, rad/s"), ("load_cell", 2, "N"),
            ("phase", 2, "sin, cos"), ("reference", 2, "m, rad"), ("reference_rate", 2, "m/s, rad/s"),
            ("reference_preview", 2 * n, "m, rad"), ("previous_action", 2, "1"),
        ))  # fmt: skip
        s = self.observation_layout.slices
        self._q, self._ref = s["q"], s["reference"]
        self._n_obs_signals = 6 + 2 * n  # phase .. preview
        self._gain, self._centre = action_scale.half_range, action_scale.centre
        self._rail = self._gain * (1.0 - 1e-6)  # an amplifier command this close to its limit is at the rail
        self.scales = (config.hip_tracking_scale, config.thigh_tracking_scale, config.knee_scale, config.grf_scale)
        self.grf_target = config.target_peak_force if config.contact else 0.0
        tm = self.treadmill
        ctrl = np.arange(model.nu)[self.ctrl_index]
        self._k = np.array([*ctrl, self.damper_ctrl, tm.drive, adr["load_cell_force"], self._n_obs_signals, self._ref.start,
                            tm.deck_q, tm.deck_v, tm.force, self._foot_vx, tm.belt_v], dtype=np.int64)  # fmt: skip
        self._p = np.array([*self._centre, *self._gain, *self._rail, self.flexion_gain, self.extension_gain, self.belt_speed,
                             *self.scales, tm.deck_stiffness, tm.deck_rest, tm.deck_damping])[None]  # fmt: skip

    # -- no-slip stance (belt speed and landing) --------------------------------------------------
    def _place_rig(self, config, grid, values):
        """Belt speed, hip bias and landing from the no-slip stance (see the module docstring)."""
        q1, q2 = values[:, 0], values[:, 1] - np.pi / 2  # references without the hip bias
        stance = grid < self.stance_fraction
        if config.belt_speed is not None:
            self.belt_speed = float(config.belt_speed)
        else:
            self.belt_speed = self._compatible_belt_speed(grid[stance], q2[stance])
        flexion, foot_z = self.stance_path(grid[stance], q2[stance], self.belt_speed)
        if config.standoff is not None:
            self.hip_bias = config.standoff - self.hip_height
        elif config.contact:  # the deepest point of the no-slip stance target_peak_force / k_b into the belt
            depth = config.target_peak_force / config.belt_stiffness
            touching = self.deck_rest - self.hip_height - np.nanmin(q1[stance] + foot_z)  # bias at zero depth
            fits = touching + TRAVEL - np.ptp(q1)
            if depth > fits:
                raise ValueError(
                    f"target_peak_force / belt_stiffness = {depth * 1e3:.1f} mm of belt deflection puts the hip reference "
                    f"below the 12 in stage travel; at most {fits * 1e3:.1f} mm fits (raise belt_stiffness or lower target_peak_force)"
                )
            self.hip_bias = touching - depth
        else:  # the straight leg clears the belt by CLEARANCE all cycle
            straight = np.stack([np.zeros_like(q2), q2, np.zeros_like(q2)], -1)
            self.hip_bias = -self.hip_height - np.min(q1 + self.sole_height(straight)) + CLEARANCE
        if abs(self.hip_bias) + np.ptp(q1) > TRAVEL:
            room = TRAVEL - np.ptp(q1)  # how far the reference's centre may sit from mid travel
            if config.standoff is not None:
                raise ValueError(
                    f"ProsthesisConfig.standoff = {config.standoff} m puts the hip reference outside the 12 in stage travel: "
                    f"with these references it must be in [{self.hip_height - room:.3f}, {self.hip_height + room:.3f}] m, or None"
                )
            raise ValueError(
                f"the hip bias {self.hip_bias:.3f} m solved from contact={config.contact}, target_peak_force = "
                f"{config.target_peak_force} N and belt_stiffness = {config.belt_stiffness} N/m puts the hip reference "
                f"outside the 12 in stage travel (at most {room:.3f} m either way)"
            )
        # where the no-slip stance has the foot on the belt: the landing and the starting knee
        penetration = self.deck_rest - (self.hip_height + self.hip_bias + q1[stance] + foot_z)
        on_belt = np.flatnonzero(penetration >= 0.0) if config.contact else np.array([], int)
        self._path = (grid[stance], flexion, np.gradient(flexion, grid[stance]), penetration)
        self.landing_phase = float(grid[on_belt[0]]) if on_belt.size else 0.0
        self._path_window = (self.landing_phase, float(grid[on_belt[-1]]) if on_belt.size else -1.0)

    def stance_path(self, phase, q2, belt_speed):
        """Knee flexion (rad) and sole height (m, :meth:`sole_height`) of a no-slip stance.

        The foot lands at heel strike (phase 0) with the knee straight and then moves with the
        belt while the stage follows the thigh reference ``q2``; the knee takes the angle the
        constraint leaves (:meth:`RigModel.no_slip_knee`).
        """
        straight = np.array([0.0, q2[0], 0.0])
        landing_x = self.rig.knee_foot(straight, self.foot_offset)[1][0]
        q3 = self.rig.no_slip_knee(q2, landing_x - belt_speed * phase / self.stride_frequency, self.foot_offset)
        return -q3, self.sole_height(np.stack([np.zeros_like(q2), q2, q3], -1))

    def sole_height(self, q):
        """Height of the foot sphere's lowest point above the hip axis at q1 = 0 (m), (...,)."""
        _, tip = self.rig.knee_foot(q, self.foot_offset)
        behind, radius = self._sphere
        return tip[..., 1] - behind * np.sin(q[..., 1] + q[..., 2]) - radius

    def _compatible_belt_speed(self, phase, q2):
        """The slowest belt on which the no-slip stance never asks the knee to hyperextend (m/s)."""

        def least_flexion(speed):
            return np.nanmin(self.stance_path(phase, q2, speed)[0][1:])

        try:
            return float(brentq(least_flexion, 0.2, 3.0, xtol=1e-6))
        except ValueError as err:
            raise ValueError("no belt speed in 0.2-3 m/s makes the thigh reference compatible with a no-slip stance") from err

    # -- references ------------------------------------------------------------------------------
    def start_phase(self, rng):
        """Uniform if ``random_start_phase``, else the landing (heel strike in the air)."""
        return float(rng.uniform()) if self.config.random_start_phase else self.landing_phase

    def joint_reference(self, phase, order: int = 0):
        """(q1, q2) reference (m, rad) or its phase derivative, (..., 2)."""
        v = self._angles.evaluate(phase, order)
        q1 = v[..., 0] + (self.hip_bias if order == 0 else 0.0)
        q2 = v[..., 1] - (np.pi / 2 if order == 0 else 0.0)
        return np.stack([q1, q2], -1)

    def knee_reference(self, phase):
        """Able-bodied knee flexion (rad, flexion > 0)."""
        return self._angles.evaluate(phase, 0)[..., 2]

    def grf_reference(self, phase):
        """Target vertical belt force profile (N): the normative double hump scaled to the target peak."""
        return self.grf_target * np.asarray(self._grf_shape(phase)) / self._grf_peak

    def signals(self, phase):
        phase = np.asarray(phase, dtype=float)
        angle = 2.0 * np.pi * phase
        preview = self.joint_reference(phase[..., None] + self.preview).reshape(phase.shape + (-1,))
        return np.concatenate(
            [
                np.sin(angle)[..., None],
                np.cos(angle)[..., None],
                self.joint_reference(phase),
                self.joint_reference(phase, 1) * self.stride_frequency,
                preview,
                self.knee_reference(phase)[..., None],
                self.grf_reference(phase)[..., None],
            ],
            -1,
        )

    # -- the per-step logic: compiled kernels over rows (module end; envs/core/kernels.py) ----------
    def actuate(self, state, action, signals):
        _actuate(rows(state["ctrl"]), rows(state["qvel"]), rows(action), self._k, self._p)

    def observe(self, state, signals, previous_action):
        q = state["qpos"]
        obs = np.empty(q.shape[:-1] + (self.observation_layout.size,))
        _observe(rows(q), rows(state["qvel"]), rows(state["sensordata"]), rows(signals), rows(previous_action), self._k, rows(obs))
        return obs

    def reward(self, obs, action, previous_action, signals, state):
        terms = np.empty(obs.shape[:-1] + (len(self.reward_terms),))
        _reward(rows(obs), rows(action), rows(previous_action), rows(signals), rows(state["qpos"]), rows(state["qvel"]),
                rows(state["sensordata"]), self._k, self._p, rows(terms))  # fmt: skip
        return terms

    def metrics(self, obs, state):
        values = np.empty(obs.shape[:-1] + (len(METRICS),))
        _metrics(rows(obs), rows(state["qpos"]), rows(state["qvel"]), rows(state["sensordata"]), rows(state["ctrl"]),
                 self._k, self._p, rows(values))  # fmt: skip
        return named(METRICS, values)

    def outcome(self, state, signals, action, previous_action):
        q = state["qpos"]
        lead = q.shape[:-1]
        obs, terms, values = self.step_outputs(lead, len(METRICS))
        _step(rows(q), rows(state["qvel"]), rows(state["sensordata"]), rows(state["ctrl"]), rows(signals), rows(action),
              rows(previous_action), self._k, self._p, rows(obs), rows(terms), rows(values))  # fmt: skip
        return obs, terms, named(METRICS, values), not_terminated(lead)

    # -- reset -------------------------------------------------------------------------------------
    def initial_state(self, rng, noise_scale, phase0):
        """On the reference at ``phase0``, belt running.  Where the no-slip stance has the foot on
        the belt, the knee starts on it and the deck carries its load; elsewhere the knee is
        straight and the deck at rest."""
        qpos, qvel = self.qpos0.copy(), np.zeros(self.nv)
        qpos[0:2] = self.joint_reference(phase0)
        qvel[0:2] = self.joint_reference(phase0, 1) * self.stride_frequency
        phase = phase0 % 1.0
        on_path = self._path_window[0] <= phase <= self._path_window[1]
        if on_path:
            path_phase, flexion, flexion_rate, _ = self._path
            qpos[2] = -np.interp(phase, path_phase, flexion)
            qvel[2] = -np.interp(phase, path_phase, flexion_rate) * self.stride_frequency
        if noise_scale > 0:
            qpos[0:2] += rng.uniform(-noise_scale, noise_scale, 2)
            qvel[0:2] += rng.uniform(-noise_scale, noise_scale, 2)
            qpos[2] -= rng.uniform(0.0, noise_scale)
        qpos[2] = min(qpos[2], 0.0)  # the knee cannot hyperextend
        foot_z = self.hip_height + qpos[0] + self.sole_height(qpos[0:3])
        # the deck under the foot, its spring carrying the load: no start-up impact through the contact
        qpos[self.treadmill.deck_q] = min(foot_z, self.deck_rest) if on_path else self.deck_rest
        self.treadmill.start(qvel, self.belt_speed)
        return qpos, qvel


# -- compiled per-step kernels (envs/core/kernels.py): one env's row, looped over a batch's --------
METRICS = ("hip_error", "thigh_error", "knee_flexion", "vertical_grf", "hip_voltage", "thigh_voltage", "foot_slip", "saturated",
           "contact_force", "gait_phase")  # fmt: skip
# ProsthesisTask._k: actuator ids, sensordata/observation addresses, joint addresses
_HIP_CTRL, _THIGH_CTRL, _DAMPER, _DRIVE, _LOAD_CELL, _N_SIGNALS, _REF, _DECK_Q, _DECK_V, _TOUCH, _FOOT_VX, _BELT_V = range(12)
# ProsthesisTask._p, one row: amplifier centre (2), gain (2), rail (2); damper gains; belt speed; kernel scales; deck
_CENTRE, _GAIN, _RAIL, _FLEX_GAIN, _EXT_GAIN, _BELT_SPEED = 0, 2, 4, 6, 7, 8
_HIP_SCALE, _THIGH_SCALE, _KNEE_SCALE, _GRF_SCALE, _DECK_K, _DECK_REST, _DECK_C = range(9, 16)


@kernel(inner=True)
def _actuate_row(ctrl, v, action, k, p):
    """Amplifier commands, the damper's check valve (flexion coefficient while the knee flexes), the belt."""
    ctrl[k[_HIP_CTRL]] = p[_CENTRE] + p[_GAIN] * action[0]
    ctrl[k[_THIGH_CTRL]] = p[_CENTRE + 1] + p[_GAIN + 1] * action[1]
    ctrl[k[_DAMPER]] = p[_FLEX_GAIN] if v[2] < 0.0 else p[_EXT_GAIN]
    ctrl[k[_DRIVE]] = -p[_BELT_SPEED]


@kernel(inner=True)
def _observe_row(q, v, s, signals, previous_action, k, obs):
    """q (3), q_rate (3), load cell x and z, phase .. reference preview, previous action."""
    put(obs, 0, q, 0, 3)
    put(obs, 3, v, 0, 3)
    obs[6], obs[7] = s[k[_LOAD_CELL]], s[k[_LOAD_CELL] + 2]
    n = k[_N_SIGNALS]
    put(obs, 8, signals, 0, n)
    put(obs, 8 + n, previous_action, 0, previous_action.size)


@kernel(inner=True)
def _shared_row(obs, q, v, s, k, p):
    """(hip error, thigh error, belt force on the deck's support, foot slip while touching)."""
    grf = -p[_DECK_K] * (q[k[_DECK_Q]] - p[_DECK_REST]) - p[_DECK_C] * v[k[_DECK_V]]
    slip = s[k[_FOOT_VX]] - v[k[_BELT_V]] if s[k[_TOUCH]] > 1.0 else 0.0
    return obs[0] - obs[k[_REF]], obs[1] - obs[k[_REF] + 1], grf, slip


@kernel(inner=True)
def _reward_row(obs, action, previous_action, signals, q, v, s, k, p, terms):
    """Tracking kernels exp(-(error / scale)^2) of hip, thigh, knee and belt force; effort; action rate; slip^2."""
    hip, thigh, grf, slip = _shared_row(obs, q, v, s, k, p)
    n = k[_N_SIGNALS]  # the knee and force references follow the observed signals
    knee, force = (-obs[2] - signals[n]) / p[_KNEE_SCALE], (grf - signals[n + 1]) / p[_GRF_SCALE]
    hip, thigh = hip / p[_HIP_SCALE], thigh / p[_THIGH_SCALE]
    effort = rate = 0.0
    for j in range(action.size):
        d = action[j] - previous_action[j]
        effort += action[j] * action[j]
        rate += d * d
    terms[0], terms[1] = np.exp(-(hip * hip)), np.exp(-(thigh * thigh))
    terms[2], terms[3], terms[4] = effort / action.size, rate / action.size, slip * slip
    terms[5], terms[6] = np.exp(-(knee * knee)), np.exp(-(force * force))


@kernel(inner=True)
def _metrics_row(obs, q, v, s, ctrl, k, p, m):
    hip, thigh, grf, slip = _shared_row(obs, q, v, s, k, p)
    hip_v, thigh_v = ctrl[k[_HIP_CTRL]], ctrl[k[_THIGH_CTRL]]
    saturated = abs(hip_v - p[_CENTRE]) >= p[_RAIL] or abs(thigh_v - p[_CENTRE + 1]) >= p[_RAIL + 1]
    m[0], m[1], m[2], m[3] = hip, thigh, -obs[2], grf
    m[4], m[5], m[6], m[7] = hip_v, thigh_v, slip, 1.0 if saturated else 0.0
    m[8] = s[k[_TOUCH]]  # the foot-belt contact's normal force (N): the belt's touch sensor
    m[9] = (np.arctan2(obs[8], obs[9]) / (2.0 * np.pi)) % 1.0  # the gait phase, from its observed sine and cosine


@kernel
def _actuate(ctrl, v, action, k, p):
    for r in range(ctrl.shape[0]):
        pr = p[r % p.shape[0]]
        _actuate_row(ctrl[r], v[r], action[r], k, pr)


@kernel
def _observe(q, v, s, signals, previous_action, k, obs):
    for r in range(obs.shape[0]):
        _observe_row(q[r], v[r], s[r], signals[r], previous_action[r], k, obs[r])


@kernel
def _reward(obs, action, previous_action, signals, q, v, s, k, p, terms):
    for r in range(obs.shape[0]):
        pr = p[r % p.shape[0]]
        _reward_row(obs[r], action[r], previous_action[r], signals[r], q[r], v[r], s[r], k, pr, terms[r])


@kernel
def _metrics(obs, q, v, s, ctrl, k, p, m):
    for r in range(obs.shape[0]):
        pr = p[r % p.shape[0]]
        _metrics_row(obs[r], q[r], v[r], s[r], ctrl[r], k, pr, m[r])


@kernel
def _step(q, v, s, ctrl, signals, action, previous_action, k, p, obs, terms, m):
    for r in range(obs.shape[0]):
        pr = p[r % p.shape[0]]
        _observe_row(q[r], v[r], s[r], signals[r], action[r], k, obs[r])
        _reward_row(obs[r], action[r], previous_action[r], signals[r], q[r], v[r], s[r], k, pr, terms[r])
        _metrics_row(obs[r], q[r], v[r], s[r], ctrl[r], k, pr, m[r])
