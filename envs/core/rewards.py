"""Reward terms: small pure functions of arrays, batch-ready (leading axes are kept).

Each env returns a dict of *unweighted* terms computed with these functions; the base env
multiplies them by the config's weights (cost terms carry negative weights), sums them, and
reports every weighted term as ``info["reward/<term>"]``.  Reductions call the ufuncs' own
``reduce`` (``np.add.reduce`` for ``np.sum``: the same arithmetic without the wrapper's cost, which
dominates on the few elements of one env).
"""

from __future__ import annotations

import numpy as np


def _sum_squares(z):
    return np.vecdot(z, z)


__all__ = [
    "action_rate",
    "alive",
    "bound_violation",
    "exp_tracking",
    "mechanical_power",
    "normalized_effort",
    "stack_terms",
]


def exp_tracking(error, scale):
    """Tracking kernel ``exp(-sum((error / scale)^2))`` over the last axis, in (0, 1]."""
    z = np.asarray(error, dtype=float) / scale
    return np.exp(-_sum_squares(z))


def normalized_effort(effort, limit):
    """Mean squared effort relative to its limit over the last axis (1 = every actuator saturated)."""
    z = np.asarray(effort, dtype=float) / limit
    return _sum_squares(z) / z.shape[-1]


def mechanical_power(force, velocity):
    """Total absolute mechanical power ``sum |f v|`` over the last axis (W)."""
    return np.add.reduce(np.abs(np.asarray(force, dtype=float) * np.asarray(velocity, dtype=float)), -1)


def action_rate(action, previous_action):
    """Mean squared change of the normalized action between control steps."""
    d = np.asarray(action, dtype=float) - previous_action
    return _sum_squares(d) / d.shape[-1]


def bound_violation(value, low, high):
    """Sum of squared excursions outside [low, high] over the last axis (0 inside)."""
    value = np.asarray(value, dtype=float)
    excess = np.maximum(value - high, 0.0) + np.maximum(low - value, 0.0)
    return np.add.reduce(excess * excess, -1)


def alive(shape=()):
    """Constant 1 per step (survival bonus)."""
    return np.ones(shape)


def stack_terms(*terms):
    """Stack per-term arrays of equal batch shape into (..., n_terms) (cheap for scalars)."""
    out = np.array(terms, dtype=float)
    return out if out.ndim == 1 else out.T if out.ndim == 2 else np.moveaxis(out, 0, -1)
