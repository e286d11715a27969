"""Gait reference of the bionic ankle: the dissertation's Fourier fit of human ankle motion.

Inertial motion capture of normal walking, fitted with two harmonics of w = 5.3 rad/s (t in s):

    theta_x(t) = -0.044 - 0.1 cos(wt) + 0.004 sin(wt) - 0.02 cos(2wt) + 0.066 sin(2wt)
    theta_y(t) =  0.035 - 0.058 cos(wt) - 0.073 sin(wt) - 0.1 cos(2wt) - 0.009 sin(2wt)

The source gives no time origin.  gaitgym indexes every reference by gait phase (0 = heel
strike), so the series is shifted by ``PHASE_SHIFT`` strides: the shift that maximises the
correlation of theta_y with the normative ankle dorsiflexion curve (``gaitgym.envs.core.normative``),
which also confirms the sign: theta_y > 0 is dorsiflexion, as in the MJCF.  Other cadences scale
the fundamental frequency (the curve is indexed by phase; ``stride_frequency`` sets the speed).
"""

from __future__ import annotations

import numpy as np

from gaitgym.envs.core.references import FourierReference

__all__ = ["PHASE_SHIFT", "SOURCE_OMEGA", "SOURCE_STRIDE_FREQUENCY", "ankle_reference"]

SOURCE_OMEGA = 5.3  # rad/s, fundamental of the source's fit
SOURCE_STRIDE_FREQUENCY = SOURCE_OMEGA / (2.0 * np.pi)  # Hz (stride period 1.186 s)
PHASE_SHIFT = 0.36  # strides from heel strike to the series' t = 0 (see module docstring)


def ankle_reference() -> FourierReference:
    """theta_x, theta_y (rad) of the foot plate as a function of gait phase."""
    return FourierReference(
        columns=("theta_x", "theta_y"),
        units=("rad", "rad"),
        mean=[-0.044, 0.035],
        cos=[[-0.1, -0.058], [-0.02, -0.1]],
        sin=[[0.004, -0.073], [0.066, -0.009]],
        source="bionic-ankle dissertation, Fourier fit of inertial motion capture (w = 5.3 rad/s)",
        phase_shift=PHASE_SHIFT,
    )
