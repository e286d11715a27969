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

from gaitgym.envs.core.layout import Layout
from gaitgym.envs.core.normative import normative_gait
from gaitgym.envs.core.rewards import action_rate, exp_tracking, normalized_effort, stack_terms
from gaitgym.envs.core.task import Task, column, where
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
        self._kernel_scales = np.array(self.scales)[:, None]  # (hip, thigh, knee, grf) for exp_tracking over (..., 4, 1)
        self.grf_target = config.target_peak_force if config.contact else 0.0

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

    # -- actuation ---------------------------------------------------------------------------------
    def actuate(self, state, action, signals):
        ctrl = state["ctrl"]
        ctrl[..., self.ctrl_index] = self._centre + self._gain * action
        flexing = column(state["qvel"], 2) < 0.0
        ctrl[..., self.damper_ctrl] = where(flexing, self.flexion_gain, self.extension_gain)
        self.treadmill.run(ctrl, self.belt_speed)

    # -- observation, reward, metrics ------------------------------------------------------------
    def observe(self, state, signals, previous_action):
        q, v, s = state["qpos"], state["qvel"], state["sensordata"]
        load = s[..., self._load_cell]
        return np.concatenate(
            [q[..., 0:3], v[..., 0:3], load[..., 0:1], load[..., 2:3], signals[..., : self._n_obs_signals], previous_action], -1
        )

    def _targets(self, signals):
        return column(signals, self._n_obs_signals), column(signals, self._n_obs_signals + 1)

    def belt_force(self, state):
        """Vertical force the foot puts on the belt, as the deck's support (a force-plate treadmill) reads it (N)."""
        return self.treadmill.deck_support_force(state["qpos"], state["qvel"])

    def foot_slip(self, state):
        """Foot minus belt speed while the foot touches the belt (m/s), else 0."""
        s, belt = state["sensordata"], self.treadmill
        touching = belt.normal_force(s) > 1.0
        return where(touching, column(s, self._foot_vx) - belt.velocity(state["qvel"]), 0.0)

    def shared(self, obs, state):
        """(hip, thigh) tracking errors, belt force, foot slip."""
        return obs[..., self._q][..., 0:2] - obs[..., self._ref], self.belt_force(state), self.foot_slip(state)

    def reward(self, obs, action, previous_action, signals, state, shared=None):
        err, grf, slip = self.shared(obs, state) if shared is None else shared
        knee_ref, grf_ref = self._targets(signals)
        # the four tracking kernels exp(-(error / scale)^2) at once (exp_tracking of each, elementwise)
        errors = np.concatenate([err, (-column(obs, 2) - knee_ref)[..., None], (grf - grf_ref)[..., None]], -1)
        tracking = exp_tracking(errors[..., None], self._kernel_scales)
        return stack_terms(
            tracking[..., 0], tracking[..., 1], normalized_effort(action, 1.0), action_rate(action, previous_action), slip**2,
            tracking[..., 2], tracking[..., 3],
        )  # fmt: skip

    def metrics(self, obs, state, shared=None):
        err, grf, slip = self.shared(obs, state) if shared is None else shared
        volts = state["ctrl"][..., self.ctrl_index]
        at_rail = np.abs(volts - self._centre) >= self._rail
        return {
            "hip_error": column(err, 0),
            "thigh_error": column(err, 1),
            "knee_flexion": -column(obs, 2),
            "vertical_grf": grf,
            "hip_voltage": column(volts, 0),
            "thigh_voltage": column(volts, 1),
            "foot_slip": slip,
            "saturated": np.logical_or.reduce(at_rail, axis=-1).astype(float),  # np.any, without its call overhead
        }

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
