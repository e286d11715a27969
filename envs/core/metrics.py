"""Episode-level physical metrics and plot descriptions that an env publishes for evaluation.

An env lists ``episode_metrics`` (how to reduce a per-step ``info`` value over an episode, and
the unit it is reported in), ``safety_events`` (the episodes a reviewer counts beside the primary
metric: a fall, a belt slip, a scuff) and ``tracked_signals`` / ``effort_signals`` for plots.  The
evaluation loop (``training/evaluate.py``) is generic over these, so every env is scored and
plotted the same way.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["EpisodeMetric", "SafetyEvent", "TrackedSignal"]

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


@dataclass(frozen=True)
class EpisodeMetric:
    """``reduce`` of ``info[key]`` over an episode, times ``scale`` (SI -> ``unit``).

    ``reduce`` is a named reduction, or a function of the dict ``{key: array}`` of all ``keys``
    for metrics that combine several signals (e.g. cost of transport from power and distance).
    """

    name: str
    key: str
    reduce: object
    unit: str
    scale: float = 1.0
    keys: tuple[str, ...] = ()

    def __post_init__(self):
        if not callable(self.reduce) and self.reduce not in _REDUCTIONS:
            raise ValueError(f"unknown reduction {self.reduce!r}; allowed: {sorted(_REDUCTIONS)} or a function")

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
