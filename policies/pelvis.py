"""Baselines for gaitgym/PelvisSwingAssist-v0: the robot's two stance-hip moments (tau_4, tau_5).

All controllers read the env's observation and its published model (the MJCF, evaluated in a
private ``MjData``); the leg is paralyzed, so the pelvis is the only handle on it.

* :class:`PelvisPD` -- PD of tilt and swivel about the normative pelvis references with hip
  hiking, with the gravity moment of the observed pose as feedforward;
* :class:`SlidingMode` -- sliding surface ``s = e' + lambda e`` on the same references with
  computed-torque equivalent control on the pelvis rows of the model (the leg's coupling is the
  disturbance the switching term ``eta sat(s / boundary)`` rejects);

Hip hiking: on the treadmill, tracking the normal pelvis motion leaves the paralyzed foot on the
belt in mid-swing (it scuffs and is dragged back; the passive knee flexes too little).  PD and SMC
therefore raise the swing side -- the compensation of a person with a stiff leg -- by adding
``-hike sin(pi p)`` to the tilt reference over the swing progress p: ``hike = 0.3 rad`` is the
smallest 0.1-rad step with which PD clears the belt on seeds 0-2 at the default settings.
* :class:`FootIKPlayback` -- at every step the pelvis angles that put the heel on its reference
  path given the leg's observed joint angles (damped least squares on the model's kinematics,
  swivel and tilt clipped to their bounds), replayed through the PD servo; not re-tuned for the
  belt: the passive leg's heel path needs more than the +-30 deg the angles are clipped to, so
  the foot scuffs (raising the path does not help: the angles stay at their clip);
* :class:`OptimalSwing` -- the source's method: the effort-minimizing trajectory optimization of
  ``policies/swing_optimization.py`` (solved once per configuration and cached), its open-loop moments
  replayed with light PD feedback on the optimized pelvis trajectory; ``optimal_unbounded`` and
  ``optimal_no_ground`` drop the swivel bound or the ground constraint (the source's comparisons).

What the observation shows, a baseline may use, as a learned policy does: the swing duration of
the episode is ``time_remaining / (1 - progress)`` (:meth:`observed_swing_duration`).  PD and SMC
time their hip hiking and their reference accelerations by it; ``optimal_informed``
(:class:`OptimalSwingInformed`) re-plans the optimum for it (one solve per duration, cached), where
``optimal`` -- the source's method, and the shipped residual policy's base -- replays the plan
for the nominal swing by progress.  The nominal model's other parameters (leg mass, belt speed)
are not observed and stay nominal.
"""

from __future__ import annotations

from dataclasses import replace

import mujoco
import numpy as np

from gaitgym.policies.base import Controller, Tunable
from gaitgym.policies.swing_optimization import optimize_swing

__all__ = ["FootIKPlayback", "OptimalSwing", "OptimalSwingInformed", "OptimalSwingNoGround", "OptimalSwingUnbounded", "PelvisPD",
           "SlidingMode"]  # fmt: skip


class _SwingController(Controller):
    def __init__(self, env, wn: float = 15.0, zeta: float = 1.0):
        """``wn`` (rad/s) and ``zeta`` set the PD loop on tilt and swivel through the model's inertia."""
        super().__init__(env)
        u = env.unwrapped
        self.task = u.task  # the nominal task and model, never an episode's draw
        self.model = u.nominal_model
        self.data = mujoco.MjData(self.model)
        self.wn, self.zeta = float(wn), float(zeta)
        self.pelvis_v = self.task.angle_v[:2]
        self.limit = self.task.bounds

    def _load(self, o, i, with_velocity=True):
        t, d = self.task, self.data
        d.qpos[:] = t.qpos0
        d.qpos[t.angle_q] = o["q"][i]
        d.qpos[t.slide_q] = o["stance_hip"][i]
        d.qvel[:] = 0.0
        if with_velocity:
            d.qvel[t.angle_v] = o["q_rate"][i]

    def dynamics(self, o):
        """Pelvis rows of the model at the observed state: inertia (n, 2, 2) and bias moment (n, 2)."""
        n = o["q"].shape[0]
        inertia, bias = np.empty((n, 2, 2)), np.empty((n, 2))
        full = np.empty((self.model.nv, self.model.nv))
        for i in range(n):
            self._load(o, i)
            mujoco.mj_forward(self.model, self.data)
            mujoco.mj_fullM(self.model, self.data, full)
            inertia[i] = full[np.ix_(self.pelvis_v, self.pelvis_v)]
            bias[i] = self.data.qfrc_bias[self.pelvis_v] - self.data.qfrc_passive[self.pelvis_v]
        return inertia, bias

    def pd(self, o, angle_target, rate_target):
        inertia, bias = self.dynamics(o)
        v = self.wn**2 * (angle_target - o["q"][:, :2]) + 2 * self.zeta * self.wn * (rate_target - o["q_rate"][:, :2])
        return np.einsum("nij,nj->ni", inertia, v) + bias

    def progress(self, o):
        return o["progress"][:, 0]

    def observed_swing_duration(self, o) -> np.ndarray:
        """The episode's swing duration (s) from the observed clock, ``time_remaining / (1 - progress)``,
        on the control tick's grid (the duration is a whole number of ticks); the nominal one at heel
        strike, where the clock no longer tells it."""
        p, remaining = o["progress"][:, 0], o["time_remaining"][:, 0]
        left = 1.0 - p
        duration = np.where(left > 1e-6, remaining / np.maximum(left, 1e-6), self.task.swing_duration)
        return np.maximum(np.rint(duration / self.task.dt), 1.0) * self.task.dt

    def pelvis_reference(self, o, hike: float):
        """Tilt and swivel references (rad) with hip hiking, their rates and accelerations, (n, 2) each."""
        p, duration = self.progress(o), self.observed_swing_duration(o)
        w = np.pi / duration  # d(pi p)/dt
        angle, rate = o["reference"][:, :2].copy(), o["reference_rate"][:, :2].copy()
        acc = self.task.reference(p, 2)[:, :2] * ((self.task.swing_duration / duration) ** 2)[:, None]  # the nominal task's, re-timed
        angle[:, 0] -= hike * np.sin(np.pi * p)
        rate[:, 0] -= hike * w * np.cos(np.pi * p)
        acc[:, 0] += hike * w * w * np.sin(np.pi * p)
        return angle, rate, acc


class PelvisPD(_SwingController):
    """PD of tilt and swivel about the normative pelvis references with hip hiking, model bias feedforward."""

    name = "pd"
    tunable = {"hike": Tunable(0.0, 0.5), "wn": Tunable(5.0, 40.0, log=True), "zeta": Tunable(0.5, 2.0)}

    def __init__(self, env, hike: float = 0.3, **gains):
        """``hike`` (rad): the swing side's extra lift through the tilt reference (module docstring)."""
        super().__init__(env, **gains)
        self.hike = float(hike)

    def command(self, o):
        angle, rate, _ = self.pelvis_reference(o, self.hike)
        return self.pd(o, angle, rate)


class SlidingMode(_SwingController):
    """Sliding-mode tracking of the pelvis references with a boundary layer."""

    name = "smc"
    tunable = {"lam": Tunable(5.0, 50.0, log=True), "eta": Tunable(3.0, 300.0, log=True), "boundary": Tunable(0.03, 3.0, log=True),
               "hike": Tunable(0.0, 0.5)}  # fmt: skip

    def __init__(self, env, lam: float = 15.0, eta: float = 30.0, boundary: float = 0.3, hike: float = 0.3):
        """``lam`` (1/s), ``eta`` (rad/s^2) switching gain, ``boundary`` (rad/s) layer width,
        ``hike`` (rad) hip hiking as in :class:`PelvisPD`."""
        super().__init__(env)
        self.lam, self.eta, self.boundary, self.hike = float(lam), float(eta), float(boundary), float(hike)

    def command(self, o):
        angle, rate, acc = self.pelvis_reference(o, self.hike)
        e = angle - o["q"][:, :2]
        de = rate - o["q_rate"][:, :2]
        s = de + self.lam * e
        inertia, bias = self.dynamics(o)
        v = acc + self.lam * de + self.eta * np.clip(s / self.boundary, -1.0, 1.0)
        return np.einsum("nij,nj->ni", inertia, v) + bias


class FootIKPlayback(_SwingController):
    """Pelvis angles placing the heel on its reference path (observed leg), through the PD servo."""

    name = "ik_playback"
    tunable = {"damping": Tunable(0.005, 0.5, log=True), "wn": Tunable(5.0, 40.0, log=True)}

    def __init__(self, env, iterations: int = 3, damping: float = 0.05, wn: float = 15.0):
        super().__init__(env, wn=wn)
        self.iterations, self.damping = int(iterations), float(damping)
        self.heel = self.model.site("heel").id
        self._jac = np.empty((3, self.model.nv))

    def solve(self, o, i):
        """Pelvis (tilt, swivel) for observation row ``i`` (damped least squares, bounded)."""
        target = self.task.site_reference(self.progress(o)[i], "heel")
        angles = o["reference"][i, :2].copy()
        t, d = self.task, self.data
        for _ in range(self.iterations):
            self._load(o, i, with_velocity=False)
            d.qpos[t.angle_q[:2]] = angles
            mujoco.mj_kinematics(self.model, d)
            mujoco.mj_comPos(self.model, d)
            mujoco.mj_jacSite(self.model, d, self._jac, None, self.heel)
            jac = self._jac[:, self.pelvis_v]
            err = target - d.site_xpos[self.heel]
            step = np.linalg.solve(jac.T @ jac + self.damping**2 * np.eye(2), jac.T @ err)
            angles = np.clip(angles + step, -self.limit, self.limit)
        return angles

    def command(self, o):
        target = np.array([self.solve(o, i) for i in range(o["q"].shape[0])])
        return self.pd(o, target, np.zeros_like(target))


class OptimalSwing(_SwingController):
    """The source's effort-minimizing trajectory optimization, replayed with light PD feedback."""

    name = "optimal"
    tunable = {"wn": Tunable(1.0, 30.0, log=True), "zeta": Tunable(0.5, 2.0)}  # the replay's feedback (the plan is the optimum)

    def __init__(self, env, wn: float = 6.0, zeta: float = 1.0, **options):
        """``wn`` (rad/s): feedback on the optimized pelvis trajectory; ``options`` go to
        :func:`gaitgym.policies.swing_optimization.optimize_swing` (e.g. ``swivel_bounded=False``)."""
        super().__init__(env, wn=wn, zeta=zeta)
        self.config, self.options = env.unwrapped.config, options
        self.plan = optimize_swing(self.config, **options)  # the nominal swing's

    replan = False  # the plan for the nominal swing, whatever the observed duration (the source's method)

    def plan_for(self, duration: float):
        """The optimum for a swing of ``duration`` (s) on the nominal model (solved once, cached):
        with ``replan`` False, the nominal swing's for every duration."""
        if not self.replan or np.isclose(duration, self.task.swing_duration, rtol=0.0, atol=1e-9):
            return self.plan
        return optimize_swing(replace(self.config, swing_duration=round(float(duration), 9)), **self.options)

    def command(self, o):
        progress, durations = self.progress(o), self.observed_swing_duration(o)
        moments, angles, rates = (np.empty((len(progress), 2)) for _ in range(3))
        for d in np.unique(durations):
            rows, plan = durations == d, self.plan_for(d)
            k = np.clip(np.rint(progress[rows] * plan.steps).astype(int), 0, plan.steps - 1)
            moments[rows], angles[rows], rates[rows] = plan.moments[k], plan.angles[k, :2], plan.rates[k, :2]
        e = angles - o["q"][:, :2]
        de = rates - o["q_rate"][:, :2]
        inertia, _ = self.dynamics(o)
        feedback = np.einsum("nij,nj->ni", inertia, self.wn**2 * e + 2 * self.zeta * self.wn * de)
        return moments + feedback


class OptimalSwingInformed(OptimalSwing):
    """:class:`OptimalSwing` re-planned for the swing duration the observation shows."""

    name = "optimal_informed"
    replan = True


class OptimalSwingUnbounded(OptimalSwing):
    """:class:`OptimalSwing` without the swivel bound (the source's comparison case)."""

    name = "optimal_unbounded"
    ablation = True  # drops a constraint of the task: not a competitor for its primary metric

    def __init__(self, env, wn: float = 6.0, **options):
        super().__init__(env, wn=wn, **{"swivel_bounded": False, **options})


class OptimalSwingNoGround(OptimalSwing):
    """:class:`OptimalSwing` with the ground neglected (no clearance constraint)."""

    name = "optimal_no_ground"
    ablation = True

    def __init__(self, env, wn: float = 6.0, **options):
        super().__init__(env, wn=wn, **{"ground": False, **options})
