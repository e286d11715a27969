"""Limit-cycle analysis of the compass gait (source's method): stride function, fixed points,
stability from the stride-function Jacobian, step-to-step return map, basin samples.

The stride function maps the post-impact state z = (theta, theta1', theta2') of one step (the
legs at +-theta: theta1 = -theta, theta2 = +theta) to that of the next.  Fixed points solve
g(z) = f(z) - z = 0 (scipy's root finder); the Jacobian of f is taken by central differences
with perturbation 1e-5; the gait is stable if every eigenvalue lies inside the unit circle.

The passive walker has two period-1 gaits at each slope, as Garcia et al. (1998) found for the
simplest walking model: a stable long-period gait and an unstable short-period one
(:func:`passive_slope_cycles`).  :func:`continuation` follows a gait over the slope from its
fixed point; on the long-period branch the largest eigenvalue crosses the unit circle near
gamma = 0.015 (Garcia: 0.0151, where the gait period-doubles), while the short-period branch stays
unstable and the two do not meet below gamma = 0.02 in this (M = 1000, m = 1) model.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np
from scipy.optimize import root

from gaitgym.envs.biped.compass import FLAT_HIP, PASSIVE_SLOPE, CompassParameters, CompassWalker, HipSwing

__all__ = [
    "FLAT_HIPSWING",
    "LimitCycle",
    "SHORT_PERIOD_GUESS",
    "basin_samples",
    "continuation",
    "find_limit_cycle",
    "fixed_point",
    "flat_hipswing_cycle",
    "passive_slope_cycle",
    "passive_slope_cycles",
    "stability_boundary",
    "return_map",
    "stride",
    "stride_jacobian",
]

PERTURBATION = 1e-5  # source's central-difference step

# a stable period-1 gait of the flat-ground walker (found by forward simulation, refined by the root finder)
FLAT_HIPSWING = HipSwing(P=0.2, D=0.1, q3ref=0.4)
# near the passive walker's two period-1 gaits at gamma = 0.009 (found from a grid of guesses)
LONG_PERIOD_GUESS = (0.2, 0.2, 0.18)
SHORT_PERIOD_GUESS = (0.193, 0.203, 0.188)


def _state(z) -> np.ndarray:
    theta, w1, w2 = z
    return np.array([-theta, theta, w1, w2])


def stride(walker: CompassWalker, z, controller=None) -> np.ndarray | None:
    """f(z): the next post-impact state, or None if the walker falls."""
    step = walker.stride(_state(z), controller)
    if step.end is None:
        return None
    return np.array([step.end[1], step.end[2], step.end[3]])


def stride_jacobian(walker, z, controller=None, h: float = PERTURBATION) -> np.ndarray:
    """df/dz by central differences."""
    z = np.asarray(z, float)
    cols = []
    for k in range(3):
        e = np.zeros(3)
        e[k] = h
        plus, minus = stride(walker, z + e, controller), stride(walker, z - e, controller)
        if plus is None or minus is None:
            raise ValueError(f"the walker falls within {h} of {z}: not a limit cycle")
        cols.append((plus - minus) / (2 * h))
    return np.stack(cols, -1)


@dataclass(frozen=True)
class LimitCycle:
    z: np.ndarray  # fixed point (theta, theta1', theta2') after heel strike
    eigenvalues: np.ndarray
    step_length: float
    step_period: float
    residual: float

    @property
    def stable(self) -> bool:
        return bool(np.all(np.abs(self.eigenvalues) < 1.0))

    @property
    def speed(self) -> float:
        return self.step_length / self.step_period


def fixed_point(params: CompassParameters, guess, controller=None) -> tuple[np.ndarray, float]:
    """The period-1 fixed point of the stride function near ``guess`` and its residual (a
    ValueError where the root finder finds none)."""
    walker = CompassWalker(params)

    def g(z):
        nxt = stride(walker, z, controller)
        return np.full(3, 10.0) if nxt is None else nxt - z

    sol = root(g, np.asarray(guess, float), method="hybr", tol=1e-13)
    residual = float(np.abs(g(sol.x)).max())
    if not sol.success and residual > 1e-8:
        raise ValueError(f"no fixed point found near {guess}: {sol.message} (residual {residual:.2e})")
    return sol.x, residual


def find_limit_cycle(params: CompassParameters, guess, controller=None) -> LimitCycle:
    """Period-1 fixed point near ``guess`` with its eigenvalues, step length and period."""
    z, residual = fixed_point(params, guess, controller)
    walker = CompassWalker(params)
    step = walker.stride(_state(z), controller)
    eig = np.linalg.eigvals(stride_jacobian(walker, z, controller))
    return LimitCycle(z, eig, step.length, step.duration, residual)


def passive_slope_cycle(gamma: float = PASSIVE_SLOPE.gamma) -> LimitCycle:
    """The source's passive slope walker (M = 1000, m = 1, point feet) at slope ``gamma``: its
    stable long-period gait."""
    from dataclasses import replace

    return find_limit_cycle(replace(PASSIVE_SLOPE, gamma=gamma), LONG_PERIOD_GUESS)


def passive_slope_cycles(gamma: float = PASSIVE_SLOPE.gamma) -> tuple[LimitCycle, LimitCycle]:
    """Both period-1 gaits of the passive walker at ``gamma``: (long period, short period); cached."""
    return _passive_slope_cycles(float(gamma))


@lru_cache(maxsize=32)
def _passive_slope_cycles(gamma: float) -> tuple[LimitCycle, LimitCycle]:
    from dataclasses import replace

    params = replace(PASSIVE_SLOPE, gamma=gamma)
    long, short = find_limit_cycle(params, LONG_PERIOD_GUESS), find_limit_cycle(params, SHORT_PERIOD_GUESS)
    if np.allclose(long.z, short.z, atol=1e-6):
        raise ValueError(f"only one period-1 gait found at gamma = {gamma}")
    return long, short


def continuation(params: CompassParameters, z0, gammas, controller=None) -> list[tuple[float, LimitCycle]]:
    """Follow the gait through ``z0`` over the slopes ``gammas`` (in order), each fixed point
    seeding the next; stops at the first slope without one (the branch ends or turns back)."""
    from dataclasses import replace

    out, z = [], np.asarray(z0, float)
    for gamma in gammas:
        try:
            cycle = find_limit_cycle(replace(params, gamma=float(gamma)), z, controller)
        except ValueError:
            break
        out.append((float(gamma), cycle))
        z = cycle.z
    return out


def stability_boundary(branch: list[tuple[float, LimitCycle]]) -> float | None:
    """The slope where the branch's largest eigenvalue modulus crosses 1 (linear interpolation
    between the continuation points), or None if it does not within the branch."""
    radius = [float(np.abs(c.eigenvalues).max()) for _, c in branch]
    for (g0, _), (g1, _), r0, r1 in zip(branch, branch[1:], radius, radius[1:]):
        if (r0 - 1.0) * (r1 - 1.0) <= 0 and r0 != r1:
            return g0 + (1.0 - r0) * (g1 - g0) / (r1 - r0)
    return None


def flat_hipswing_cycle(controller: HipSwing = FLAT_HIPSWING) -> LimitCycle:
    """The source's flat-ground hip-actuated walker under Hipswing/Hipfree."""
    return find_limit_cycle(FLAT_HIP, (0.203, 0.275, 0.208), controller)


def return_map(params: CompassParameters, z0, steps: int, controller=None) -> np.ndarray:
    """Post-impact states of successive steps from z0 (rows; stops early if the walker falls)."""
    walker = CompassWalker(params)
    out, z = [np.asarray(z0, float)], np.asarray(z0, float)
    for _ in range(steps):
        z = stride(walker, z, controller)
        if z is None:
            break
        out.append(z)
    return np.array(out)


def basin_samples(params: CompassParameters, cycle: LimitCycle, n: int, radius: float, steps: int = 15,
                  controller=None, seed: int = 0) -> tuple[np.ndarray, np.ndarray]:  # fmt: skip
    """Random initial states within ``radius`` (relative) of the fixed point and whether each returns to it."""
    rng = np.random.default_rng(seed)
    starts = cycle.z * (1 + rng.uniform(-radius, radius, (n, 3)))
    converged = np.array([
        len(m := return_map(params, z, steps, controller)) == steps + 1 and np.abs(m[-1] - cycle.z).max() < 1e-3 for z in starts
    ])  # fmt: skip
    return starts, converged
