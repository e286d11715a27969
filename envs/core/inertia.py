"""Physical plausibility of rigid-body inertias, checked before MuJoCo compiles a spec.

Principal moments of inertia of any rigid body satisfy the triangle inequalities
``I1 <= I2 + I3`` (and permutations): ``I1 + I2 - I3 = 2 * sum(m z^2) >= 0``.  MuJoCo refuses
violations with a terse compile error; :func:`check_spec_inertias` names the body, the values
and the violated inequality instead.
"""

from __future__ import annotations

import mujoco
import numpy as np

__all__ = ["check_principal_inertia", "check_spec_inertias"]


def check_principal_inertia(body: str, inertia, mass: float | None = None) -> None:
    """Raise ValueError unless ``inertia`` (3 principal moments, kg m^2) can belong to a rigid body."""
    i = np.asarray(inertia, dtype=float)
    if i.shape != (3,) or not np.all(np.isfinite(i)):
        raise ValueError(f"body {body!r}: principal inertia must be 3 finite numbers (kg m^2), got {inertia!r}")
    if mass is not None and not mass > 0:
        raise ValueError(f"body {body!r}: mass must be positive (kg), got {mass!r}")
    if np.any(i <= 0):
        raise ValueError(f"body {body!r}: principal inertia {tuple(i.tolist())} kg m^2 must be positive")
    for k in range(3):
        others = np.delete(i, k)
        if i[k] > others.sum() * (1 + 1e-9):
            raise ValueError(
                f"body {body!r}: principal inertia {tuple(i.tolist())} kg m^2 is physically impossible: "
                f"I{k + 1} = {i[k]:g} exceeds the sum of the other two ({others.sum():g}); every rigid body "
                f"has each principal moment at most the sum of the other two"
            )


def check_spec_inertias(spec: mujoco.MjSpec) -> None:
    """Check every body of ``spec`` with an explicit diagonal inertia."""
    for body in spec.bodies:
        if body.name and body.explicitinertial and np.any(np.asarray(body.inertia) != 0):
            check_principal_inertia(body.name, body.inertia, body.mass)
