"""Compass-gait walker: analytic hybrid model (single stance + heel-strike jump map).

Source: "Kinematic, dynamic modeling and simulation of biped robot" -- the simplest walking model
family with parameters (M, m, I, l, w, c, r, d, g, gamma): hip point mass M, two legs of mass m
(centre of mass at distance c from the hip along the leg, inertia I about it), leg length l,
round feet of radius r, gravity g, slope gamma.  The lateral/fore-aft offsets w and d are zero in
both of the source's parameter sets; only w = d = 0 is implemented (other values are refused).

Coordinates (slope frame: x down the slope, y normal to it): ``theta1`` stance-leg angle and
``theta2`` swing-leg angle, both from the slope normal, positive when the hip is ahead of that
leg's foot; ``u_i = (sin theta_i, cos theta_i)`` points from foot to hip.  The stance foot rolls
without slipping: its arc centre is at (r theta1, r), the hip at C + (l - r) u1.  Gravity is
(g sin gamma, -g cos gamma).  A hip torque T acts between the legs: +T swings the swing leg
forward (generalized force -T on theta2) and pushes back on the stance leg (+T on theta1).

Equations of motion: for each point mass ``M_ij = sum m J^T J + I``, and
``M q'' = Q - sum m J^T (J' q' - a_g)`` with the analytic position Jacobians J and their
velocity-product accelerations J' q' (no numerical differentiation).

Heel strike: the leading swing foot reaches the slope when theta1 + theta2 rises through 0 with
theta1 > 0.  The swing foot also touches the slope near mid-stance, where the legs pass each other
(theta1 + theta2 falls through 0); that scuffing is ignored, as in the source.  The
collision is perfectly inelastic at the new contact point and the trailing foot leaves the
ground: solved as an impulse on the floating-base model ``[M_f -J_c^T; J_c 0]``, then the legs
swap roles.  ``heel_strike`` returns the post-impact state.

``CompassWalker.integrate`` runs SciPy's ``solve_ivp`` with a Python torque law (the limit-cycle
analyses' controllers); CompassGait-v0's ticks, at a constant torque, run its compiled twin
(``stance.py``), tested against it.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.integrate import solve_ivp

__all__ = ["CompassParameters", "CompassWalker", "FLAT_HIP", "HipSwing", "PASSIVE_SLOPE", "Step"]


@dataclass(frozen=True)
class CompassParameters:
    """Walker parameters in the source's units (g = 1, l = 1 nondimensional)."""

    M: float = 1000.0  # hip mass
    m: float = 1.0  # leg mass
    I: float = 0.0  # noqa: E741  leg inertia about its centre of mass
    l: float = 1.0  # noqa: E741  leg length
    w: float = 0.0  # leg COM offset perpendicular to the leg (must be 0)
    c: float = 1.0  # leg COM distance from the hip
    r: float = 0.0  # foot radius
    d: float = 0.0  # hip offset (must be 0)
    g: float = 1.0
    gamma: float = 0.009  # slope (rad)

    def __post_init__(self):
        for name in ("M", "m", "l", "g"):
            if not getattr(self, name) > 0:
                raise ValueError(f"{name} must be positive, got {getattr(self, name)!r}")
        if self.I < 0 or self.c < 0 or self.r < 0:
            raise ValueError("I, c and r must be non-negative")
        if self.r >= self.l:
            raise ValueError(f"foot radius r = {self.r} must be smaller than the leg length l = {self.l}")
        if self.w != 0 or self.d != 0:
            raise ValueError(f"only w = d = 0 is implemented (got w = {self.w}, d = {self.d})")


PASSIVE_SLOPE = CompassParameters()  # the source's slope walker
FLAT_HIP = CompassParameters(M=1.0, m=0.5, I=0.02, l=1.0, c=0.5, r=0.2, g=1.0, gamma=0.0)  # hip-actuated, flat


@dataclass(frozen=True)
class Step:
    """One step from just after a heel strike to just after the next."""

    t: np.ndarray  # times (s, nondimensional)
    x: np.ndarray  # states (n, 4): theta1, theta2, theta1', theta2'
    torque: np.ndarray  # hip torque along the step (n,)
    end: np.ndarray | None  # post-impact state of the next step, None if the walker fell or timed out
    duration: float
    length: float  # distance the hip advanced along the slope (m)
    fell: bool


class CompassWalker:
    """Dynamics, events and stride map of the compass gait with an optional hip-torque law.

    ``torque(t, x)`` (callable or None) gives the hip torque; the state x = (theta1, theta2,
    theta1', theta2').
    """

    def __init__(self, params: CompassParameters = PASSIVE_SLOPE):
        self.p = params

    # -- single stance -----------------------------------------------------------------------------
    def _points(self, q):
        """Masses, position Jacobians (2x2 each) and velocity-product accelerations (as functions)."""
        p = self.p
        t1, t2 = q
        s1, c1, s2, c2 = np.sin(t1), np.cos(t1), np.sin(t2), np.cos(t2)
        lr = p.l - p.r
        j_hip = np.array([[p.r + lr * c1, 0.0], [-lr * s1, 0.0]])
        j_leg1 = np.array([[p.r + (lr - p.c) * c1, 0.0], [-(lr - p.c) * s1, 0.0]])
        j_leg2 = j_hip + np.array([[0.0, -p.c * c2], [0.0, p.c * s2]])
        return (p.M, j_hip, lr, 0.0), (p.m, j_leg1, lr - p.c, 0.0), (p.m, j_leg2, lr, p.c)

    def mass_matrix(self, q) -> np.ndarray:
        m = np.diag([self.p.I, self.p.I]).astype(float)
        for mass, jac, _, _ in self._points(q):
            m += mass * jac.T @ jac
        return m

    def accelerations(self, x, torque: float = 0.0) -> np.ndarray:
        """theta'' for state x and hip torque."""
        p = self.p
        t1, t2, w1, w2 = x
        s1, c1, s2, c2 = np.sin(t1), np.cos(t1), np.sin(t2), np.cos(t2)
        gravity = np.array([p.g * np.sin(p.gamma), -p.g * np.cos(p.gamma)])
        rhs = np.array([torque, -torque])
        mass = np.diag([p.I, p.I]).astype(float)
        for m_i, jac, a1, a2 in self._points((t1, t2)):
            # velocity-product acceleration of the point: -a1 (s1, c1) w1^2 + a2 (s2, c2) w2^2
            vp = -a1 * np.array([s1, c1]) * w1**2 + a2 * np.array([s2, c2]) * w2**2
            mass += m_i * jac.T @ jac
            rhs -= m_i * jac.T @ (vp - gravity)
        return np.linalg.solve(mass, rhs)

    def hip(self, x) -> np.ndarray:
        """Hip position in the slope frame for the current step (stance foot arc centre at x = r theta1)."""
        p = self.p
        t1 = x[0]
        return np.array([p.r * t1 + (p.l - p.r) * np.sin(t1), p.r + (p.l - p.r) * np.cos(t1)])

    def energy(self, x) -> float:
        """Total mechanical energy (kinetic + potential in the slope frame, up to a constant)."""
        p = self.p
        q, qd = np.asarray(x[:2]), np.asarray(x[2:])
        kinetic = 0.5 * qd @ self.mass_matrix(q) @ qd
        t1, t2 = q
        hip = self.hip(x)
        points = [(p.M, hip), (p.m, hip - p.c * np.array([np.sin(t1), np.cos(t1)])), (p.m, hip - p.c * np.array([np.sin(t2), np.cos(t2)]))]
        gravity = np.array([p.g * np.sin(p.gamma), -p.g * np.cos(p.gamma)])
        return float(kinetic - sum(m * gravity @ pos for m, pos in points))

    # -- heel strike ---------------------------------------------------------------------------------
    def heel_strike(self, x) -> np.ndarray:
        """Post-impact state (legs swapped) of a pre-impact state with theta1 + theta2 = 0."""
        p = self.p
        t1, t2, w1, w2 = x
        u2 = np.array([np.sin(t2), np.cos(t2)])
        du1, du2 = np.array([np.cos(t1), -np.sin(t1)]), np.array([np.cos(t2), -np.sin(t2)])
        # floating base (hip x, y, theta1, theta2): masses at the hip and at the leg COMs
        jac = [(p.M, np.hstack([np.eye(2), np.zeros((2, 2))])),
               (p.m, np.hstack([np.eye(2), -p.c * du1[:, None], np.zeros((2, 1))])),
               (p.m, np.hstack([np.eye(2), np.zeros((2, 1)), -p.c * du2[:, None]]))]  # fmt: skip
        mf = np.diag([0.0, 0.0, p.I, p.I])
        for mass, j in jac:
            mf += mass * j.T @ j
        hip_v = np.array([p.r + (p.l - p.r) * np.cos(t1), -(p.l - p.r) * np.sin(t1)]) * w1
        qd = np.array([hip_v[0], hip_v[1], w1, w2])
        # the new stance foot's material contact point: hip - (l - r) u2 - r n, attached to leg 2
        arm = -(p.l - p.r) * u2 - p.r * np.array([0.0, 1.0])
        # velocity of that point: hip velocity + theta2' (arm_y, -arm_x) (the arm turns with leg 2)
        jc = np.hstack([np.eye(2), np.zeros((2, 1)), np.array([[arm[1]], [-arm[0]]])])
        kkt = np.block([[mf, -jc.T], [jc, np.zeros((2, 2))]])
        post = np.linalg.solve(kkt, np.concatenate([mf @ qd, np.zeros(2)]))[:4]
        return np.array([t2, t1, post[3], post[2]])

    # -- integration -----------------------------------------------------------------------------------
    def _rhs(self, law):
        return lambda t, x: np.concatenate([x[2:], self.accelerations(x, law(t, x))])

    def _events(self):
        def strike(t, x):
            return x[0] + x[1]

        strike.terminal, strike.direction = True, 1  # the leading foot reaches the slope

        def fall(t, x):
            return self.hip(x)[1] - 0.3 * self.p.l  # the hip dropped far below standing height

        fall.terminal, fall.direction = True, -1
        return strike, fall

    def integrate(self, x0, law, t0: float, t1: float, until=None, max_step: float = 0.01, rtol: float = 1e-10):
        """Single stance from t0 to t1 or the first event: heel strike, fall, or ``until`` (rising).

        Returns (sol, reason) with reason in {"time", "strike", "fall", "until"}; crossings of the
        legs with the stance leg behind vertical (mid-stance scuffing) are swung through.
        """
        strike, fall = self._events()
        events = [strike, fall] + ([until] if until is not None else [])
        rhs = self._rhs(law)
        ts, xs, t, state = [np.array([t0])], [np.asarray(x0, float)[None]], t0, np.asarray(x0, float)
        while True:
            sol = solve_ivp(rhs, (t, t1), state, events=events, max_step=max_step, rtol=rtol, atol=rtol * 1e-2)
            ts.append(sol.t[1:])
            xs.append(sol.y.T[1:])
            t, state = sol.t[-1], sol.y[:, -1]
            if sol.status != 1:
                return np.concatenate(ts), np.concatenate(xs), "time"
            if sol.t_events[1].size:
                return np.concatenate(ts), np.concatenate(xs), "fall"
            if until is not None and sol.t_events[2].size:
                return np.concatenate(ts), np.concatenate(xs), "until"
            if state[0] > 0.0:
                return np.concatenate(ts), np.concatenate(xs), "strike"
            # legs crossed while the stance leg is still behind vertical: swing through the scuff
            sol = solve_ivp(rhs, (t, min(t + 0.05, t1)), state, events=[fall], max_step=max_step, rtol=rtol, atol=rtol * 1e-2)
            ts.append(sol.t[1:])
            xs.append(sol.y.T[1:])
            t, state = sol.t[-1], sol.y[:, -1]
            if sol.t_events[0].size:
                return np.concatenate(ts), np.concatenate(xs), "fall"
            if t >= t1:
                return np.concatenate(ts), np.concatenate(xs), "time"

    def step(self, x0, controller=None, max_time: float = 20.0, max_step: float = 0.01) -> Step:
        """One step from a post-impact state to the next post-impact state (or a fall).

        ``controller``: a sequence of (torque law, end event or None) segments run in order within
        the step (e.g. :class:`HipSwing`); None is the passive walker.
        """
        segments = list(controller.segments()) if controller is not None else [(lambda t, x: 0.0, None)]
        ts, xs, torques, t, state = [], [], [], 0.0, np.asarray(x0, float)
        for i, (law, until) in enumerate(segments):
            seg_t, seg_x, reason = self.integrate(state, law, t, max_time, until if i < len(segments) - 1 else None, max_step)
            ts.append(seg_t)
            xs.append(seg_x)
            torques.append(np.array([law(a, b) for a, b in zip(seg_t, seg_x)]))
            t, state = seg_t[-1], seg_x[-1]
            if reason != "until":
                break
        t_all, x_all, tau = np.concatenate(ts), np.concatenate(xs), np.concatenate(torques)
        if reason != "strike":
            return Step(t_all, x_all, tau, None, float(t), 0.0, True)
        length = 2.0 * (self.p.l - self.p.r) * float(np.sin(state[0]))  # between the feet at heel strike
        return Step(t_all, x_all, tau, self.heel_strike(state), float(t), length, False)

    def stride(self, x0, controller=None, max_time: float = 20.0, max_step: float = 0.01) -> Step:
        """:meth:`step` without its trajectory: the post-impact state of the next step (``end``, None
        after a fall), its duration and length, in compiled code (``stance.py``) where the torque law
        is the passive walker's or a :class:`HipSwing` (affine in the state), else by :meth:`step`.
        The limit-cycle analyses call it thousands of times."""
        from gaitgym.envs.biped.stance import UNTIL, integrate_stance, parameter_row

        if controller is None:
            segments = [((0.0, 0.0, 0.0), np.nan)]
        elif isinstance(controller, HipSwing):
            c = controller
            segments = [((c.P * c.q3ref, -c.P, -c.D), c.q3ref), ((0.0, 0.0, 0.0), np.nan)]
        else:
            return self.step(x0, controller, max_time, max_step)
        row, out, work = parameter_row(self.p), np.empty(4), np.empty(2)
        t, state = 0.0, np.asarray(x0, float)
        for i, (law, until) in enumerate(segments):
            last = i == len(segments) - 1
            t, reason = integrate_stance(row, state, np.array(law), t, max_time, 1e-10, max_step, np.nan if last else until, out, work)
            state = out.copy()
            if reason != UNTIL:
                break
        empty = np.empty((0, 4))
        if reason != 1:  # (stance.STRIKE) a fall, the step's time limit, or a failed integration
            return Step(np.empty(0), empty, np.empty(0), None, float(t), 0.0, True)
        length = 2.0 * (self.p.l - self.p.r) * float(np.sin(state[0]))
        return Step(np.empty(0), empty, np.empty(0), self.heel_strike(state), float(t), length, False)


@dataclass(frozen=True)
class HipSwing:
    """The source's hip state machine: Hipswing ``T = -P (q3 - q3ref) - D q3'`` (q3 = theta1 -
    theta2, the angle of the swing leg ahead of the stance leg) until q3 reaches q3ref, then Hipfree
    (T = 0) until heel strike."""

    P: float
    D: float
    q3ref: float

    def torque(self, t, x) -> float:
        return -self.P * ((x[0] - x[1]) - self.q3ref) - self.D * (x[2] - x[3])

    def segments(self):
        def reached(t, x):
            return (x[0] - x[1]) - self.q3ref

        reached.terminal, reached.direction = True, 1
        return [(self.torque, reached), (lambda t, x: 0.0, None)]
