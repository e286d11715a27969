"""The ankle's MJCF as an ``MjSpec``, with the sliding-rod design parameters editable.

``ankle_spec(platform_radius=r, rod_length=L)`` moves the plate-side rod joint to (r, 0, 0), the
slider line to x = r2 = r and resizes the two rod halves to L / 2, keeping the neutral pose
(theta = 0, rod vertical) as the model's reference configuration.  Masses follow from the steel
geoms.  ``None`` keeps the value of ``assets/ankle/ankle.xml``.  (The drives' inertias are set on
the compiled model: ``BionicAnkleEnv.apply_model_config``.)
"""

from __future__ import annotations

import mujoco
import numpy as np

from gaitgym.assets import asset_path

__all__ = ["ankle_spec"]


def ankle_spec(platform_radius: float | None = None, rod_length: float | None = None) -> mujoco.MjSpec:
    spec = mujoco.MjSpec.from_file(str(asset_path("ankle", "ankle.xml")))
    slider = spec.body("slider")
    r = float(spec.body("plate_cross").pos[0]) if platform_radius is None else float(platform_radius)
    length = float(slider.pos[2]) if rod_length is None else float(rod_length)
    if not (0.0 < r < 0.2 and 0.0 < length < 0.3):
        raise ValueError(f"platform_radius {r} m and rod_length {length} m must be positive and below 0.2 m / 0.3 m")
    half = 0.5 * length
    spec.body("plate_cross").pos = [r, 0, 0]
    spec.geom("heel_post").fromto = [r, 0, -0.06, r, 0, -0.008]
    old_length = float(slider.pos[2])
    slider.pos = [r, 0, length]
    joint = spec.joint("slider")
    joint.ref = length
    joint.range = np.asarray(joint.range) + (length - old_length)
    spec.geom("slider_guide").pos = [r, 0, float(spec.geom("slider_guide").pos[2]) + length - old_length]
    spec.geom("guide_bracket").fromto = [0, 0, 0.27, r, 0, 0.27]
    spec.body("rod_lower").pos = [0, 0, -half]
    spec.body("rod_lower_cross").pos = [0, 0, -half]
    spec.geom("rod_upper").fromto = [0, 0, -0.004, 0, 0, -half]
    spec.geom("rod_lower").fromto = [0, 0, 0, 0, 0, -(half - 0.004)]
    key = spec.key("home")
    qpos = np.array(key.qpos)
    qpos[3] = length  # slider joint (qpos = l)
    key.qpos = qpos
    return spec
