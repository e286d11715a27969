"""Compiled single stance of the compass walker at a constant hip torque: what one control tick of
CompassGait-v0 integrates.

:meth:`gaitgym.envs.biped.compass.CompassWalker.integrate` runs SciPy's ``solve_ivp`` (RK45) with
a Python right-hand side: about 8 ms per control tick, eighteen times an ankle step.  This is the
same integration compiled (Numba, :func:`gaitgym.envs.core.kernels.kernel`), step for step:

* the equations of motion of ``CompassWalker.accelerations`` (the 2x2 mass matrix and generalized
  forces of the hip and the two leg masses, solved by Cramer's rule);
* SciPy's RK45 as ``solve_ivp`` runs it -- the Dormand-Prince 5(4) pair and its quartic dense
  output, the initial-step rule of Hairer, Norsett & Wanner (Sec. II.4), the error norm, safety
  factor and step bounds -- with a scalar ``atol``;
* ``solve_ivp``'s terminal events (found where an event function changes sign over a step in its
  direction, located on the dense output by Brent's method to 4 machine epsilons): the heel strike
  (theta1 + theta2 rising through 0) and the fall (the hip below 0.3 l), and
  ``CompassWalker.integrate``'s rule for mid-stance scuffing (legs crossing with the stance leg
  behind vertical: swung through for up to 0.05 time units, watching only for a fall);
* the hip's work on the solver's nodes, as the env sums it (|torque x inter-leg rate| at each node
  times the time since the last one).

It reproduces the Python path to the integrator's tolerance, not bit for bit (a sum in another
order, a 2x2 solve by Cramer's rule instead of LAPACK's LU: last bits, which an adaptive step size
control can turn into a different step sequence within the tolerance; ``tests/test_compass.py``).
The limit-cycle analyses (``limit_cycle.py``) keep ``solve_ivp``: their torque laws are Python
controllers.
"""

from __future__ import annotations

import numpy as np

from gaitgym.envs.core.kernels import kernel

__all__ = ["FAILED", "FALL", "PARAMS", "STRIKE", "TIME", "UNTIL", "integrate_at_torque", "integrate_stance", "parameter_row"]

# a walker's parameters as one float64 row, in this order
PARAMS = ("M", "m", "I", "l", "c", "r", "g", "gamma")
_M, _m, _I, _L, _C, _R, _G, _GAMMA = range(len(PARAMS))
# why an integration stopped (CompassWalker.integrate's reasons)
TIME, STRIKE, FALL, UNTIL, FAILED = 0, 1, 2, 3, 4
_REASON = np.array([STRIKE, FALL, UNTIL])  # by event: 0 the heel strike, 1 the fall, 2 the Hipswing segment's end
FALL_HEIGHT = 0.3  # of the leg length: the hip below it is a fall (CompassWalker._events)
SCUFF_WINDOW = 0.05  # time swung through a mid-stance scuff, watching only for a fall

# SciPy's RK45 (scipy/integrate/_ivp/rk.py): Dormand-Prince 5(4), its error weights and dense output
_C_ = np.array([0.0, 1 / 5, 3 / 10, 4 / 5, 8 / 9, 1.0])
_A_ = np.array([
    [0.0, 0.0, 0.0, 0.0, 0.0],
    [1 / 5, 0.0, 0.0, 0.0, 0.0],
    [3 / 40, 9 / 40, 0.0, 0.0, 0.0],
    [44 / 45, -56 / 15, 32 / 9, 0.0, 0.0],
    [19372 / 6561, -25360 / 2187, 64448 / 6561, -212 / 729, 0.0],
    [9017 / 3168, -355 / 33, 46732 / 5247, 49 / 176, -5103 / 18656],
])  # fmt: skip
_B_ = np.array([35 / 384, 0.0, 500 / 1113, 125 / 192, -2187 / 6784, 11 / 84])
_E_ = np.array([-71 / 57600, 0.0, 71 / 16695, -71 / 1920, 17253 / 339200, -22 / 525, 1 / 40])
_P_ = np.array([
    [1.0, -8048581381 / 2820520608, 8663915743 / 2820520608, -12715105075 / 11282082432],
    [0.0, 0.0, 0.0, 0.0],
    [0.0, 131558114200 / 32700410799, -68118460800 / 10900136933, 87487479700 / 32700410799],
    [0.0, -1754552775 / 470086768, 14199869525 / 1410260304, -10690763975 / 1880347072],
    [0.0, 127303824393 / 49829197408, -318862633887 / 49829197408, 701980252875 / 199316789632],
    [0.0, -282668133 / 205662961, 2019193451 / 616988883, -1453857185 / 822651844],
    [0.0, 40617522 / 29380423, -110615467 / 29380423, 69997945 / 29380423],
])  # fmt: skip
_SAFETY, _MIN_FACTOR, _MAX_FACTOR = 0.9, 0.2, 10.0
_EPS = float(np.finfo(float).eps)


def parameter_row(params) -> np.ndarray:
    """A :class:`~gaitgym.envs.biped.compass.CompassParameters` as the kernels' float64 row."""
    return np.array([float(getattr(params, name)) for name in PARAMS])


@kernel(inner=True)
def _torque(law, x):
    """The hip torque of an affine law ``law = (a, b, c)``: a + b (theta1 - theta2) + c (theta1' - theta2')
    (a constant torque: (T, 0, 0); the source's Hipswing: (P q3ref, -P, -D))."""
    return law[0] + law[1] * (x[0] - x[1]) + law[2] * (x[2] - x[3])


@kernel(inner=True)
def _derivative(p, x, law, f):
    """f = (theta1', theta2', theta1'', theta2''): CompassWalker.accelerations, scalar by scalar."""
    torque = _torque(law, x)
    s1, c1, s2, c2 = np.sin(x[0]), np.cos(x[0]), np.sin(x[1]), np.cos(x[1])
    lr, c = p[_L] - p[_R], p[_C]
    gx, gy = p[_G] * np.sin(p[_GAMMA]), -p[_G] * np.cos(p[_GAMMA])
    w1s, w2s = x[2] * x[2], x[3] * x[3]
    m00, m01, m11 = p[_I], 0.0, p[_I]
    r0, r1 = torque, -torque
    for point in range(3):
        if point == 0:  # the hip
            mass, j00, j01, j10, j11, a1, a2 = p[_M], p[_R] + lr * c1, 0.0, -lr * s1, 0.0, lr, 0.0
        elif point == 1:  # the stance leg's centre of mass
            mass, j00, j01, j10, j11, a1, a2 = p[_m], p[_R] + (lr - c) * c1, 0.0, -(lr - c) * s1, 0.0, lr - c, 0.0
        else:  # the swing leg's
            mass, j00, j01, j10, j11, a1, a2 = p[_m], p[_R] + lr * c1, -c * c2, -lr * s1, c * s2, lr, c
        vx = -a1 * s1 * w1s + a2 * s2 * w2s - gx  # velocity-product acceleration minus gravity
        vy = -a1 * c1 * w1s + a2 * c2 * w2s - gy
        m00 += mass * (j00 * j00 + j10 * j10)
        m01 += mass * (j00 * j01 + j10 * j11)
        m11 += mass * (j01 * j01 + j11 * j11)
        r0 -= mass * (j00 * vx + j10 * vy)
        r1 -= mass * (j01 * vx + j11 * vy)
    det = m00 * m11 - m01 * m01
    f[0], f[1] = x[2], x[3]
    f[2] = (m11 * r0 - m01 * r1) / det
    f[3] = (m00 * r1 - m01 * r0) / det


@kernel(inner=True)
def _event(p, x, which, q3ref):
    """The heel strike's (which 0: theta1 + theta2, rising), the fall's (1: hip height - 0.3 l,
    falling) or the Hipswing segment's end (2: theta1 - theta2 - q3ref, rising) function."""
    if which == 0:
        return x[0] + x[1]
    if which == 1:
        return p[_R] + (p[_L] - p[_R]) * np.cos(x[0]) - FALL_HEIGHT * p[_L]
    return x[0] - x[1] - q3ref


@kernel(inner=True)
def _rms(v, scale):
    total = 0.0
    for i in range(4):
        q = v[i] / scale[i]
        total += q * q
    return np.sqrt(total / 4.0)


@kernel(inner=True)
def _dense(t_old, h, y_old, q, t, out):
    """The step's quartic interpolant at ``t`` (SciPy's RkDenseOutput)."""
    x = (t - t_old) / h
    p1, p2, p3, p4 = x, x * x, x * x * x, x * x * x * x
    for i in range(4):
        out[i] = y_old[i] + h * (q[i, 0] * p1 + q[i, 1] * p2 + q[i, 2] * p3 + q[i, 3] * p4)


@kernel(inner=True)
def _event_at(p, t_old, h, y_old, q, t, which, q3ref, tmp):
    _dense(t_old, h, y_old, q, t, tmp)
    return _event(p, tmp, which, q3ref)


@kernel(inner=True)
def _root(p, t_old, h, y_old, q, xa, xb, which, q3ref, tmp):
    """Brent's method on the dense output (SciPy's brentq, xtol = rtol = 4 eps, 100 iterations)."""
    xtol = rtol = 4.0 * _EPS
    xpre, xcur = xa, xb
    xblk, fblk, spre, scur = 0.0, 0.0, 0.0, 0.0
    fpre = _event_at(p, t_old, h, y_old, q, xpre, which, q3ref, tmp)
    fcur = _event_at(p, t_old, h, y_old, q, xcur, which, q3ref, tmp)
    if fpre == 0.0:
        return xpre
    if fcur == 0.0:
        return xcur
    for _ in range(100):
        if fpre != 0.0 and fcur != 0.0 and (np.signbit(fpre) != np.signbit(fcur)):
            xblk, fblk = xpre, fpre
            spre = scur = xcur - xpre
        if abs(fblk) < abs(fcur):
            xpre, xcur, xblk = xcur, xblk, xcur
            fpre, fcur, fblk = fcur, fblk, fcur
        delta = (xtol + rtol * abs(xcur)) / 2.0
        sbis = (xblk - xcur) / 2.0
        if fcur == 0.0 or abs(sbis) < delta:
            return xcur
        if abs(spre) > delta and abs(fcur) < abs(fpre):
            if xpre == xblk:
                stry = -fcur * (xcur - xpre) / (fcur - fpre)
            else:
                dpre = (fpre - fcur) / (xpre - xcur)
                dblk = (fblk - fcur) / (xblk - xcur)
                stry = -fcur * (fblk * dblk - fpre * dpre) / (dblk * dpre * (fblk - fpre))
            if 2.0 * abs(stry) < min(abs(spre), 3.0 * abs(sbis) - delta):
                spre, scur = scur, stry
            else:
                spre, scur = sbis, sbis
        else:
            spre, scur = sbis, sbis
        xpre, fpre = xcur, fcur
        if abs(scur) > delta:
            xcur += scur
        else:
            xcur += delta if sbis > 0 else -delta
        fcur = _event_at(p, t_old, h, y_old, q, xcur, which, q3ref, tmp)
    return xcur


@kernel(inner=True)
def _solve(p, y, law, t0, t1, rtol, max_step, watch, q3ref, out, state):
    """One ``solve_ivp(RK45)`` call from (t0, y) to t1 with the terminal events of ``watch`` (a
    bit mask: 1 the heel strike, 2 the fall, 4 the Hipswing segment's end at ``q3ref``);
    ``state[0]`` accumulates the hip's work on the nodes.  Writes the end state into ``out``;
    returns (t_end, TIME | STRIKE | FALL | UNTIL | FAILED)."""
    atol = rtol * 1e-2
    k = np.empty((7, 4))
    q = np.empty((4, 4))
    scratch = np.empty((7, 4))  # rows: f, f_new, y_old, y_new, tmp, scale, err
    f, f_new, y_old, y_new, tmp, scale, err = scratch[0], scratch[1], scratch[2], scratch[3], scratch[4], scratch[5], scratch[6]
    g, g_new, roots = np.empty(3), np.empty(3), np.empty(3)
    for i in range(4):
        out[i] = y[i]
    t = t0
    if t1 == t0:
        return t, TIME
    _derivative(p, out, law, f)
    # the initial step (select_initial_step)
    for i in range(4):
        scale[i] = atol + abs(out[i]) * rtol
    d0, d1 = _rms(out, scale), _rms(f, scale)
    h0 = 1e-6 if (d0 < 1e-5 or d1 < 1e-5) else 0.01 * d0 / d1
    h0 = min(h0, abs(t1 - t0))
    for i in range(4):
        tmp[i] = out[i] + h0 * f[i]
    _derivative(p, tmp, law, f_new)
    for i in range(4):
        err[i] = f_new[i] - f[i]
    d2 = _rms(err, scale) / h0
    h1 = max(1e-6, h0 * 1e-3) if (d1 <= 1e-15 and d2 <= 1e-15) else (0.01 / max(d1, d2)) ** (1.0 / 5.0)
    h_abs = min(100.0 * h0, h1, abs(t1 - t0), max_step)
    for e in range(3):
        g[e] = _event(p, out, e, q3ref)
    while True:
        # one accepted step (RungeKutta._step_impl)
        min_step = 10.0 * abs(np.nextafter(t, np.inf) - t)
        if h_abs > max_step:
            h_abs = max_step
        elif h_abs < min_step:
            h_abs = min_step
        rejected = False
        while True:
            if not h_abs >= min_step:  # (a non-finite state or step size fails here too: it never recovers)
                return t, FAILED
            t_new = t + h_abs
            if t_new - t1 > 0:
                t_new = t1
            h = t_new - t
            h_abs = abs(h)
            for i in range(4):
                k[0, i] = f[i]
            for s in range(1, 6):
                for i in range(4):
                    acc = 0.0
                    for j in range(s):
                        acc += k[j, i] * _A_[s, j]
                    tmp[i] = out[i] + acc * h
                _derivative(p, tmp, law, f_new)
                for i in range(4):
                    k[s, i] = f_new[i]
            for i in range(4):
                acc = 0.0
                for j in range(6):
                    acc += k[j, i] * _B_[j]
                y_new[i] = out[i] + h * acc
            _derivative(p, y_new, law, f_new)
            for i in range(4):
                k[6, i] = f_new[i]
                scale[i] = atol + max(abs(out[i]), abs(y_new[i])) * rtol
                acc = 0.0
                for j in range(7):
                    acc += k[j, i] * _E_[j]
                err[i] = acc * h
            error_norm = _rms(err, scale)
            if error_norm < 1.0:
                factor = _MAX_FACTOR if error_norm == 0.0 else min(_MAX_FACTOR, _SAFETY * error_norm ** (-1.0 / 5.0))
                if rejected:
                    factor = min(1.0, factor)
                h_abs *= factor
                break
            shrink = _SAFETY * error_norm ** (-1.0 / 5.0)
            h_abs *= shrink if shrink > _MIN_FACTOR else _MIN_FACTOR  # (a NaN error norm shrinks by the most, as SciPy's max does)
            rejected = True
        t_old = t
        for i in range(4):
            y_old[i] = out[i]
            out[i] = y_new[i]
            f[i] = f_new[i]
        t = t_new
        finished = t - t1 >= 0
        # the terminal events of the step (find_active_events, handle_events): the earliest root
        active = False
        for e in range(3):
            g_new[e] = _event(p, out, e, q3ref)
            watched = (watch >> e) & 1
            if e == 1:  # falling
                crossed = g[e] >= 0.0 and g_new[e] <= 0.0
            else:  # rising
                crossed = g[e] <= 0.0 and g_new[e] >= 0.0
            roots[e] = np.inf
            if watched and crossed:
                if not active:
                    for i in range(4):
                        for c in range(4):
                            acc = 0.0
                            for j in range(7):
                                acc += k[j, i] * _P_[j, c]
                            q[i, c] = acc
                    active = True
                roots[e] = _root(p, t_old, t - t_old, y_old, q, t_old, t, e, q3ref, tmp)
        reason = TIME
        t_node = t
        if active:
            first = 0
            for e in range(1, 3):
                if roots[e] < roots[first]:
                    first = e
            t_node, reason = roots[first], _REASON[first]
            _dense(t_old, t - t_old, y_old, q, t_node, out)
        state[0] += abs(_torque(law, out) * (out[2] - out[3])) * (t_node - state[1])
        state[1] = t_node
        if reason != TIME:
            return t_node, reason
        if finished:
            return t, TIME
        for e in range(3):
            g[e] = g_new[e]


@kernel
def integrate_stance(p, x0, law, t0, t1, rtol, max_step, q3ref, out, state):
    """Single stance under the affine hip-torque ``law`` (:func:`_torque`) from (t0, x0) to t1 or
    the first event -- ``CompassWalker.integrate`` with that law, and with the Hipswing segment's
    end (theta1 - theta2 rising through ``q3ref``) watched unless ``q3ref`` is NaN.  Writes the end
    state into ``out`` and ``state`` = (the hip's work on the nodes, the last node's time);
    returns (t_end, reason)."""
    state[0], state[1] = 0.0, t0
    y = np.empty(4)
    for i in range(4):
        y[i] = x0[i]
        out[i] = x0[i]
        if not np.isfinite(x0[i]):
            return t0, FAILED
    watch = 3 if np.isnan(q3ref) else 7
    t = t0
    while True:
        t, reason = _solve(p, y, law, t, t1, rtol, max_step, watch, q3ref, out, state)
        if reason != STRIKE or out[0] > 0.0:
            return t, reason
        # legs crossed while the stance leg is still behind vertical: swing through the scuff
        for i in range(4):
            y[i] = out[i]
        t, reason = _solve(p, y, law, t, min(t + SCUFF_WINDOW, t1), rtol, max_step, 2, q3ref, out, state)
        if reason == FALL or reason == FAILED:
            return t, reason
        if t >= t1:
            return t, TIME
        for i in range(4):
            y[i] = out[i]


def integrate_at_torque(p, x0, torque, t0, t1, rtol, max_step, out, state):
    """:func:`integrate_stance` at a constant hip torque (an env's tick): the same arguments, the torque for the law."""
    return integrate_stance(p, x0, np.array([float(torque), 0.0, 0.0]), t0, t1, rtol, max_step, np.nan, out, state)
