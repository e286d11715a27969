"""Named layouts of flat observation and action vectors.

``Layout`` maps names to contiguous slices of a flat vector (what SB3 sees) and keeps a unit per
name, so classical controllers read exactly the observation a learned policy gets, by name.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np

__all__ = ["ActionScale", "Layout"]


@dataclass(frozen=True)
class Layout:
    """Ordered ``(name, size, unit)`` entries of a flat vector."""

    entries: tuple[tuple[str, int, str], ...]

    def __post_init__(self):
        names = [e[0] for e in self.entries]
        if len(set(names)) != len(names):
            raise ValueError(f"duplicate layout names: {names}")
        if any(int(e[1]) <= 0 for e in self.entries):
            raise ValueError("layout sizes must be positive")

    @cached_property  # read at every step
    def size(self) -> int:
        return sum(e[1] for e in self.entries)

    @property
    def slices(self) -> dict[str, slice]:
        out, start = {}, 0
        for name, size, _ in self.entries:
            out[name] = slice(start, start + size)
            start += size
        return out

    @property
    def units(self) -> dict[str, str]:
        return {name: unit for name, _, unit in self.entries}

    def split(self, vector) -> dict[str, np.ndarray]:
        """Views of ``vector`` (..., size) by name."""
        vector = np.asarray(vector)
        if vector.shape[-1] != self.size:
            raise ValueError(f"vector has {vector.shape[-1]} entries, layout expects {self.size}")
        return {name: vector[..., s] for name, s in self.slices.items()}

    def join(self, parts) -> np.ndarray:
        """Concatenate ``parts`` (in layout order) along the last axis."""
        return np.concatenate(parts, axis=-1)


@dataclass(frozen=True)
class ActionScale:
    """Affine map between normalized actions in [-1, 1] and physical actuator commands."""

    names: tuple[str, ...]
    units: tuple[str, ...]
    low: np.ndarray
    high: np.ndarray

    def __post_init__(self):
        low, high = np.asarray(self.low, dtype=float), np.asarray(self.high, dtype=float)
        if low.shape != high.shape or low.shape != (len(self.names),) or np.any(high <= low):
            raise ValueError("action bounds must be one (low < high) pair per actuator")
        object.__setattr__(self, "low", low)
        object.__setattr__(self, "high", high)

    @property
    def centre(self) -> np.ndarray:
        return 0.5 * (self.high + self.low)

    @property
    def half_range(self) -> np.ndarray:
        return 0.5 * (self.high - self.low)

    def to_physical(self, action) -> np.ndarray:
        return self.centre + self.half_range * np.asarray(action, dtype=float)

    def to_normalized(self, command, clip: bool = True) -> np.ndarray:
        a = (np.asarray(command, dtype=float) - self.centre) / self.half_range
        return np.clip(a, -1.0, 1.0) if clip else a
