"""Normative human walking model shared by all robots.

A compact parametric model of normal adult walking as functions of gait phase ``phase`` in [0, 1),
0 = initial contact (heel strike) of the right (reference) leg.  Coefficients are fitted by
``tools/fit_normative_gait.py`` and loaded from ``assets/gait/normative_gait.json``; provenance,
licenses and modelling choices are in ``assets/gait/README.md``.

Kinematics (:attr:`NormativeGait.angles`, SI units, right leg):

==================== ==== ===============================================================
signal               unit sign convention
==================== ==== ===============================================================
hip_flexion          rad  flexion +
hip_adduction        rad  adduction +
hip_rotation         rad  internal rotation +
knee_flexion         rad  flexion + (OpenSim ``knee_angle_r`` is negative in flexion: negated)
ankle_dorsiflexion   rad  dorsiflexion +
pelvis_tilt          rad  anterior tilt + (OpenSim ``pelvis_tilt`` is about the rightward +z
                          axis, so + there is posterior tilt: negated)
pelvis_obliquity     rad  OpenSim ``pelvis_list``: + = right side of the pelvis down
pelvis_rotation      rad  OpenSim ``pelvis_rotation``: + = right side of the pelvis forward
pelvis_vertical      m    up +, about its mean; twice-per-stride, 4.6 cm peak to peak
pelvis_lateral       m    toward the right (reference) leg +, about its mean
thigh_angle          rad  thigh long axis from vertical, forward +: ``hip_flexion - pelvis_tilt``
                          (sagittal plane, out-of-plane rotations neglected)
==================== ==== ===============================================================

Angles come from OpenSim ``normal.mot`` (symmetrised), pelvis translations from MyoAssist
``segmented.npz`` (phase-aligned, symmetrised, vertical rescaled).  Pelvis signals are
left/right symmetric, so the left leg follows the right-leg curves half a cycle later.  The shape
of the curves does not depend on speed in this model; speed only sets the stride frequency
(BMClab H2A power law), so ``phase = stride_frequency(speed) * t``.

Kinetics: vertical ground reaction force in body weights (double hump, Fukuchi et al. 2018
landmarks, zero in swing) and the centre of pressure along the foot (modelling choice).
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from functools import cache

import numpy as np

from gaitgym.assets import asset_path

from .references import FourierReference

__all__ = ["SIGNALS", "NormativeGait", "normative_gait"]

SIGNALS = (
    "hip_flexion",
    "hip_adduction",
    "hip_rotation",
    "knee_flexion",
    "ankle_dorsiflexion",
    "pelvis_tilt",
    "pelvis_obliquity",
    "pelvis_rotation",
    "pelvis_vertical",
    "pelvis_lateral",
    "thigh_angle",
)


def _scalar_or_array(x: np.ndarray):
    return float(x) if np.ndim(x) == 0 else x


@dataclass(frozen=True, eq=False)
class NormativeGait:
    """Normal walking: joint/pelvis kinematics, vertical GRF, centre of pressure and speed model.

    ``grf_coefficients`` b_j: vertical GRF ``sum_j b_j sin(j pi s)`` (body weights) with stance
    fraction ``s = phase / stance_fraction``.  ``cop_toe_off``, ``cop_shape``: centre of pressure
    ``toe_off * (s + shape sin(2 pi s) / (2 pi))``.  ``cadence_a``, ``cadence_b``: cadence
    (steps/min) ``= a * speed**b`` with speed in m/s.
    """

    angles: FourierReference
    stance_fraction: float
    grf_coefficients: np.ndarray
    cop_toe_off: float
    cop_shape: float
    cadence_a: float
    cadence_b: float
    metadata: dict = field(default_factory=dict, repr=False)

    # --- speed model (BMClab H2A, 51 adults, treadmill 0.34-1.77 m/s; extrapolated outside) ---
    def cadence(self, speed):
        """Cadence in steps per minute at walking speed ``speed`` (m/s, > 0)."""
        v = np.asarray(speed, dtype=float)
        if np.any(~(v > 0)):
            raise ValueError(f"walking speed must be positive (m/s), got {speed!r}")
        return _scalar_or_array(self.cadence_a * v**self.cadence_b)

    def stride_frequency(self, speed):
        """Strides per second (Hz) at ``speed`` (m/s): cadence / 120 (two steps per stride)."""
        return _scalar_or_array(np.asarray(self.cadence(speed)) / 120.0)

    def step_length(self, speed):
        """Step length (m) at ``speed`` (m/s), so that ``speed = step_length * cadence / 60``."""
        return _scalar_or_array(60.0 * np.asarray(speed, dtype=float) / np.asarray(self.cadence(speed)))

    # --- kinetics ---
    def _stance(self, phase):
        p = np.mod(np.asarray(phase, dtype=float), 1.0)
        return p < self.stance_fraction, p / self.stance_fraction

    def vertical_grf(self, phase, order: int = 0):
        """Vertical GRF of the reference leg in body weights (``order=1``: d/dphase), 0 in swing.

        Double hump with 1.03 BW peaks at 14 % and 46 % of the cycle and a 0.75 BW valley at 30 %;
        the stride-average is 0.5 BW per leg (vertical impulse balance).  Shaped like ``phase``.
        """
        if order not in (0, 1):
            raise ValueError(f"derivative order must be 0 or 1, got {order}")
        stance, s = self._stance(phase)
        j = np.pi * np.arange(1, len(self.grf_coefficients) + 1)
        arg = np.where(stance, s, 0.0)[..., None] * j
        if order == 0:
            f = np.sin(arg) @ self.grf_coefficients
        else:
            f = (np.cos(arg) * j) @ self.grf_coefficients / self.stance_fraction
        return _scalar_or_array(np.where(stance, f, 0.0))

    def center_of_pressure(self, phase):
        """Centre of pressure along the reference foot, fraction of foot length from the heel.

        Rises monotonically from 0 (heel strike) to ``cop_toe_off`` at toe-off, fastest at the
        heel and forefoot rockers; in swing (no contact) it is held at ``cop_toe_off``.
        """
        stance, s = self._stance(phase)
        s = np.where(stance, s, 1.0)
        return _scalar_or_array(self.cop_toe_off * (s + self.cop_shape * np.sin(2 * np.pi * s) / (2 * np.pi)))

    # --- kinematics ---
    def reference(self, names=None, speed=None) -> FourierReference:
        """The kinematic signals ``names`` (all when None) as a :class:`FourierReference`.

        ``speed`` is accepted for API symmetry with speed-dependent references: in this model the
        curves are the same at every speed; play them at ``phase = stride_frequency(speed) * t``.
        """
        if speed is not None:
            self.cadence(speed)  # validates the speed
        return self.angles if names is None else self.angles.select(names)


def _series(signals: dict) -> FourierReference:
    k = max(signals[n]["harmonics"] for n in SIGNALS)
    pad = lambda c: np.pad(np.asarray(c, dtype=float), (0, k - len(c)))
    ref = FourierReference(
        columns=SIGNALS,
        units=tuple(signals[n]["unit"] for n in SIGNALS),
        mean=[signals[n]["mean"] for n in SIGNALS],
        cos=np.column_stack([pad(signals[n]["cos"]) for n in SIGNALS]),
        sin=np.column_stack([pad(signals[n]["sin"]) for n in SIGNALS]),
        source="gaitgym normative gait (OpenSim normal.mot, MyoAssist); see assets/gait/README.md",
    )
    for a in (ref.mean, ref.cos, ref.sin):
        a.flags.writeable = False  # shared by the cached loader
    return ref


@cache
def normative_gait() -> NormativeGait:
    """The normative gait model loaded from ``assets/gait/normative_gait.json`` (cached)."""
    data = json.loads(asset_path("gait", "normative_gait.json").read_text())
    grf = np.asarray(data["vertical_grf"]["b"], dtype=float)
    grf.flags.writeable = False
    speed = data["speed_model"]
    return NormativeGait(
        angles=_series(data["signals"]),
        stance_fraction=float(data["stance_fraction"]),
        grf_coefficients=grf,
        cop_toe_off=float(data["center_of_pressure"]["toe_off"]),
        cop_shape=float(data["center_of_pressure"]["shape"]),
        cadence_a=float(speed["a"]),
        cadence_b=float(speed["b"]),
        metadata={k: v for k, v in data.items() if k != "signals"},
    )
