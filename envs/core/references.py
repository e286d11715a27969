"""Periodic gait references indexed by gait phase.

A reference maps gait phase ``phase`` in [0, 1) (0 = heel strike of the reference leg) to named
signals.  Two implementations share one interface:

* :class:`FourierReference` -- an analytic Fourier series per signal (the normative human
  walking model and the ankle dissertation's motion-capture fit are both of this form);
* :class:`GaitReference` -- a sampled table with periodic cubic-spline interpolation, for
  measured cycles a user brings.

Both return values and derivatives *with respect to phase*; :meth:`at_time` converts to time
derivatives for a given stride frequency ``f`` (Hz): ``d/dt = f d/dphase``.  All methods accept
arrays with any leading batch shape and return ``(..., n_signals)``.

Speed/cadence scaling is a function of the stride frequency, never a copy of the data: the same
reference evaluated at ``phase = f * t`` plays the cycle at any cadence.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

__all__ = ["FourierReference", "GaitReference", "PeriodicReference"]


class PeriodicReference:
    """Common interface: named periodic signals of gait phase."""

    columns: tuple[str, ...]
    units: tuple[str, ...]
    source: str

    def evaluate(self, phase, order: int = 0) -> np.ndarray:
        """Signal values (``order=0``) or phase derivatives (1, 2) at ``phase``, shape (..., n)."""
        raise NotImplementedError

    def __call__(self, phase) -> np.ndarray:
        return self.evaluate(phase, 0)

    def at_time(self, t, stride_frequency: float, phase_offset: float = 0.0):
        """Value, velocity and acceleration in time at ``t`` seconds for a stride frequency (Hz)."""
        f = float(stride_frequency)
        phase = np.mod(np.asarray(t, dtype=float) * f + phase_offset, 1.0)
        return self.evaluate(phase, 0), self.evaluate(phase, 1) * f, self.evaluate(phase, 2) * f * f

    def index(self, name: str) -> int:
        try:
            return self.columns.index(name)
        except ValueError:
            raise KeyError(f"unknown reference signal {name!r}; available: {list(self.columns)}") from None

    def select(self, names) -> PeriodicReference:
        """A reference restricted to ``names`` (in that order)."""
        raise NotImplementedError


def _check_columns(columns, units, n):
    columns, units = tuple(columns), tuple(units)
    if len(columns) != n or len(units) != n:
        raise ValueError(f"need {n} column names and units, got {len(columns)} names and {len(units)} units")
    if len(set(columns)) != n:
        raise ValueError(f"duplicate column names in {columns}")
    return columns, units


@dataclass(frozen=True, eq=False)
class FourierReference(PeriodicReference):
    """``x(phase) = mean + sum_k cos[k-1] cos(2 pi k phase) + sin[k-1] sin(2 pi k phase)``.

    ``mean``: (n,), ``cos``/``sin``: (K, n) for harmonics k = 1..K.  ``phase_shift`` is added to
    the phase before evaluation (aligns a series whose time origin is not heel strike).
    """

    columns: tuple[str, ...]
    units: tuple[str, ...]
    mean: np.ndarray
    cos: np.ndarray
    sin: np.ndarray
    source: str = ""
    phase_shift: float = 0.0
    _k: np.ndarray = field(init=False, repr=False)

    def __post_init__(self):
        mean = np.atleast_1d(np.asarray(self.mean, dtype=float))
        cos = np.atleast_2d(np.asarray(self.cos, dtype=float))
        sin = np.atleast_2d(np.asarray(self.sin, dtype=float))
        if cos.shape != sin.shape or cos.shape[1] != mean.shape[0]:
            raise ValueError(f"Fourier coefficient shapes disagree: mean {mean.shape}, cos {cos.shape}, sin {sin.shape}")
        if not (np.all(np.isfinite(mean)) and np.all(np.isfinite(cos)) and np.all(np.isfinite(sin))):
            raise ValueError("Fourier coefficients must be finite")
        columns, units = _check_columns(self.columns, self.units, mean.shape[0])
        for name, value in (("columns", columns), ("units", units), ("mean", mean), ("cos", cos), ("sin", sin)):
            object.__setattr__(self, name, value)
        object.__setattr__(self, "_k", 2.0 * np.pi * np.arange(1, cos.shape[0] + 1))

    @property
    def harmonics(self) -> int:
        return self.cos.shape[0]

    def evaluate(self, phase, order: int = 0) -> np.ndarray:
        if order not in (0, 1, 2):
            raise ValueError(f"derivative order must be 0, 1 or 2, got {order}")
        arg = (np.asarray(phase, dtype=float)[..., None] + self.phase_shift) * self._k  # (..., K)
        c, s = np.cos(arg), np.sin(arg)
        if order == 0:
            return self.mean + c @ self.cos + s @ self.sin
        if order == 1:
            return (c * self._k) @ self.sin - (s * self._k) @ self.cos
        return -(c * self._k**2) @ self.cos - (s * self._k**2) @ self.sin

    def select(self, names) -> FourierReference:
        idx = [self.index(n) for n in names]
        return FourierReference(
            columns=tuple(self.columns[i] for i in idx),
            units=tuple(self.units[i] for i in idx),
            mean=self.mean[idx],
            cos=self.cos[:, idx],
            sin=self.sin[:, idx],
            source=self.source,
            phase_shift=self.phase_shift,
        )

    @classmethod
    def fit(cls, phase, values, harmonics: int, columns, units, source: str = "") -> FourierReference:
        """Least-squares fit of ``harmonics`` harmonics to samples ``values`` (m, n) at ``phase`` (m,)."""
        phase = np.asarray(phase, dtype=float)
        values = np.asarray(values, dtype=float).reshape(len(phase), -1)
        if len(phase) < 2 * harmonics + 1:
            raise ValueError(f"{len(phase)} samples cannot determine {harmonics} harmonics")
        arg = 2.0 * np.pi * np.outer(phase, np.arange(1, harmonics + 1))
        basis = np.hstack([np.ones((len(phase), 1)), np.cos(arg), np.sin(arg)])
        coef, *_ = np.linalg.lstsq(basis, values, rcond=None)
        return cls(columns, units, coef[0], coef[1 : harmonics + 1], coef[harmonics + 1 :], source)


@dataclass(frozen=True, eq=False)
class GaitReference(PeriodicReference):
    """A sampled periodic table (``phase`` strictly increasing in [0, 1)) with periodic cubic splines."""

    columns: tuple[str, ...]
    units: tuple[str, ...]
    phase: np.ndarray
    values: np.ndarray
    source: str = ""
    _splines: tuple = field(init=False, repr=False)

    def __post_init__(self):
        from scipy.interpolate import CubicSpline

        phase = np.asarray(self.phase, dtype=float)
        values = np.asarray(self.values, dtype=float)
        if values.ndim == 1:
            values = values[:, None]
        if phase.ndim != 1 or len(phase) < 4 or values.shape[0] != len(phase):
            raise ValueError(f"need >= 4 phase samples matching the value rows, got phase {phase.shape}, values {values.shape}")
        if phase[0] < 0 or phase[-1] >= 1 or np.any(np.diff(phase) <= 0):
            raise ValueError("phase samples must be strictly increasing within [0, 1)")
        if not np.all(np.isfinite(values)):
            raise ValueError("reference values must be finite")
        columns, units = _check_columns(self.columns, self.units, values.shape[1])
        knots = np.append(phase, phase[0] + 1.0)
        closed = np.vstack([values, values[:1]])
        spline = CubicSpline(knots, closed, axis=0, bc_type="periodic")
        for name, value in (("columns", columns), ("units", units), ("phase", phase), ("values", values)):
            object.__setattr__(self, name, value)
        object.__setattr__(self, "_splines", (spline, spline.derivative(1), spline.derivative(2)))

    def evaluate(self, phase, order: int = 0) -> np.ndarray:
        if order not in (0, 1, 2):
            raise ValueError(f"derivative order must be 0, 1 or 2, got {order}")
        p = self.phase[0] + np.mod(np.asarray(phase, dtype=float) - self.phase[0], 1.0)
        return self._splines[order](p)

    def select(self, names) -> GaitReference:
        idx = [self.index(n) for n in names]
        return GaitReference(
            tuple(self.columns[i] for i in idx), tuple(self.units[i] for i in idx), self.phase, self.values[:, idx], self.source
        )
