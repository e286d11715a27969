"""Episode-level physical metrics and plot descriptions that an env publishes for evaluation.

An env lists ``episode_metrics`` (how to reduce a per-step ``info`` value over an episode, and
the unit it is reported in), ``safety_events`` (the episodes a reviewer counts beside the primary
metric: a fall, a belt slip, a scuff) and ``tracked_signals`` / ``effort_signals`` for plots.  The
evaluation loop (``training/evaluate.py``) is generic over these, so every env is scored and
plotted the same way.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

__all__ = ["NONNEGATIVE", "EpisodeMetric", "SafetyEvent", "TrackedSignal"]

NONNEGATIVE = (0.0, math.inf)  # the bounds of a quantity that cannot be negative

_REDUCTIONS = {
    "rms": lambda x: float(np.sqrt(np.mean(np.square(x)))),
    "max_abs": lambda x: float(np.max(np.abs(x))),
    "mean": lambda x: float(np.mean(x)),
    "mean_abs": lambda x: float(np.mean(np.abs(x))),
    "max": lambda x: float(np.max(x)),
    "min": lambda x: float(np.min(x)),
    "final": lambda x: float(x[-1]),
    "sum": lambda x: float(np.sum(x)),
}
_MAGNITUDES = ("rms", "max_abs", "mean_abs")  # reductions that are never negative


@dataclass(frozen=True)
class EpisodeMetric:
    """``reduce`` of ``info[key]`` over an episode, times ``scale`` (SI -> ``unit``).

    ``reduce`` is a named reduction, or a function of the dict ``{key: array}`` of all ``keys``
    for metrics that combine several signals (e.g. cost of transport from power and distance).
    ``bounds`` is the range the quantity can take (an error, a force, a cost: ``(0, inf)``); None
    infers it from the reduction (an rms or a peak magnitude is never negative), else unbounded.
    Intervals of its mean are cut to it (``gaitgym.training.intervals``).
    """

    name: str
    key: str
    reduce: object
    unit: str
    scale: float = 1.0
    keys: tuple[str, ...] = ()
    bounds: tuple[float, float] | None = None

    def __post_init__(self):
        if not callable(self.reduce) and self.reduce not in _REDUCTIONS:
            raise ValueError(f"unknown reduction {self.reduce!r}; allowed: {sorted(_REDUCTIONS)} or a function")
        if self.bounds is not None and not (len(self.bounds) == 2 and self.bounds[0] < self.bounds[1]):
            raise ValueError(f"metric {self.name}: bounds must be (low, high) with low < high, got {self.bounds!r}")

    @property
    def limits(self) -> tuple[float, float]:
        """``bounds``, or the range its reduction implies: ``(0, inf)`` for a magnitude, else unbounded."""
        if self.bounds is not None:
            return float(self.bounds[0]), float(self.bounds[1])
        if self.reduce in _MAGNITUDES and self.scale > 0:
            return 0.0, math.inf
        return -math.inf, math.inf

    @property
    def inputs(self) -> tuple[str, ...]:
        return self.keys or (self.key,)

    def __call__(self, values) -> float:
        if callable(self.reduce):
            arrays = {k: np.asarray(values[k], dtype=float) for k in self.inputs}
            if any(a.size == 0 for a in arrays.values()):
                return float("nan")
            return float(self.reduce(arrays)) * self.scale
        values = np.asarray(values, dtype=float)
        if values.size == 0:
            return float("nan")
        return _REDUCTIONS[self.reduce](values) * self.scale


@dataclass(frozen=True)
class SafetyEvent:
    """An episode in which ``metric`` (an episode metric, or ``terminated``: the episode ended by
    a fall) exceeds ``threshold``, in the metric's unit; ``doc`` says what happened."""

    name: str
    metric: str
    threshold: float
    doc: str

    def happened(self, metrics: dict[str, float]) -> bool:
        value = metrics[self.metric]
        return bool(np.isfinite(value) and value > self.threshold)


@dataclass(frozen=True)
class TrackedSignal:
    """A signal and its reference, both read from the observation by name and index."""

    label: str
    actual: tuple[str, int]
    reference: tuple[str, int]
    unit: str
    scale: float = 1.0
