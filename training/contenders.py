"""Which baselines a learned policy is measured against: one rule for every contender.

A baseline sets the bar where it solves the env's task as posed (no ablation, which drops a
constraint; tuned baselines included, ``gaitgym tune``) and has a finite primary metric.  On the
walkers (envs with a ``speed_metric``) a cost of transport is only comparable at a similar speed --
the unpowered walker's is 0 -- so two policies are compared only where their mean speeds lie within
:data:`SPEED_WINDOW` of each other, in either direction: the same window for the learned policy
as for every baseline.  Where no baseline walks at the learned policy's speed there is no ratio.
"""

from __future__ import annotations

import math

__all__ = ["SPEED_WINDOW", "best_baseline", "contenders", "matched_speed"]

SPEED_WINDOW = 0.9  # the slower of two compared gaits walks at >= 0.9x the faster one's speed


def matched_speed(a: float, b: float, window: float = SPEED_WINDOW) -> bool:
    """Whether mean speeds ``a`` and ``b`` are within ``window`` of each other (either is the faster)."""
    if not (math.isfinite(a) and math.isfinite(b)) or max(a, b) <= 0:
        return False
    return min(a, b) >= window * max(a, b)


def contenders(values: dict[str, float], baselines, speeds: dict[str, float] | None = None, learned: str = "pretrained") -> list[str]:
    """The ``baselines`` with a finite primary metric (``values``: policy -> mean) and, where
    ``speeds`` are given (a walker), a mean speed matched to the ``learned`` policy's."""
    out = [p for p in baselines if p in values and math.isfinite(values[p])]
    if speeds:
        out = [p for p in out if p in speeds and matched_speed(speeds[p], speeds[learned])]
    return out


def best_baseline(values: dict[str, float], baselines, speeds: dict[str, float] | None = None, learned: str = "pretrained") -> str | None:
    """The contender with the lowest primary metric (lower is better), or None where none is."""
    candidates = contenders(values, baselines, speeds, learned)
    return min(candidates, key=values.get) if candidates else None
