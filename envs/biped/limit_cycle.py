"""Limit-cycle analysis of the compass gait (source's method): stride function, fixed points,
stability from the stride-function Jacobian, step-to-step return map, basin samples.

The stride function maps the post-impact state z = (theta, theta1', theta2') of one step (the
legs at +-theta: theta1 = -theta, theta2 = +theta) to that of the next.  Fixed points solve
g(z) = f(z) - z = 0 (scipy's root finder); the Jacobian of f is taken by central differences
with perturbation 1e-5; the gait is stable if every eigenvalue lies inside the unit circle.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.optimize import root

from gaitgym.envs.biped.compass import FLAT_HIP, PASSIVE_SLOPE, CompassParameters, CompassWalker, HipSwing

__all__ = [
    "FLAT_HIPSWING",
    "LimitCycle",
    "basin_samples",
    "find_limit_cycle",
    "flat_hipswing_cycle",
    "passive_slope_cycle",
    "return_map",
    "stride",
    "stride_jacobian",
]

PERTURBATION = 1e-5  # source's central-difference step

# a stable period-1 gait of the flat-ground walker (found by forward simulation, refined by the root finder)
FLAT_HIPSWING = HipSwing(P=0.2, D=0.1, q3ref=0.4)


def _state(z) -> np.ndarray:
    theta, w1, w2 = z
    return np.array([-theta, theta, w1, w2])


def stride(walker: CompassWalker, z, controller=None) -> np.ndarray | None:
    """f(z): the next post-impact state, or None if the walker falls."""
    step = walker.step(_state(z), controller)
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


def find_limit_cycle(params: CompassParameters, guess, controller=None) -> LimitCycle:
    """Period-1 fixed point near ``guess`` with its eigenvalues, step length and period."""
    walker = CompassWalker(params)

    def g(z):
        nxt = stride(walker, z, controller)
        return np.full(3, 10.0) if nxt is None else nxt - z

    sol = root(g, np.asarray(guess, float), method="hybr", tol=1e-13)
    residual = float(np.abs(g(sol.x)).max())
    if not sol.success and residual > 1e-8:
        raise ValueError(f"no fixed point found near {guess}: {sol.message} (residual {residual:.2e})")
    step = walker.step(_state(sol.x), controller)
    eig = np.linalg.eigvals(stride_jacobian(walker, sol.x, controller))
    return LimitCycle(sol.x, eig, step.length, step.duration, residual)


def passive_slope_cycle(gamma: float = PASSIVE_SLOPE.gamma) -> LimitCycle:
    """The source's passive slope walker (M = 1000, m = 1, point feet) at slope ``gamma``."""
    from dataclasses import replace

    return find_limit_cycle(replace(PASSIVE_SLOPE, gamma=gamma), (0.2, 0.2, 0.18))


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
