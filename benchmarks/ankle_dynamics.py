"""Full vs simplified ankle dynamics: error along the walking trajectory and speed-up.

The source reports its simplified model's actuator-force error along the walking trajectory as
<= 2e-3 (slider force, relative to its peak) and <= 4e-4 (arc torque), in its ADAMS model (the
links alone, no load), at about 30x lower cost.  This prints the same quantities for gaitgym's
MJCF in four conditions -- unloaded and under the 60 kg stance load, with the links alone (the
drives' reflected inertias and friction set to zero, the source's condition) and with the
drives -- for the source's simplification (``l = L - r cos(theta_x) sin(theta_y)``), for the
same simplification with the exact slider IK (the exact Jacobian; the rods translate with the
slider), and for the source's own reading (the exact Jacobian, the rods tilting by their small
branch angles: ``rod_rotation=True``), and the cost per call for one state (what a controller
pays per step) and for a batch of states.

    python benchmarks/ankle_dynamics.py
"""

from __future__ import annotations

import time
from dataclasses import replace

import gymnasium as gym
import numpy as np

import gaitgym  # noqa: F401

BOUNDS = {"arc torque": 4e-4, "slider force": 2e-3}  # the source's, relative to the peak


def per_call(fn, repeat: int) -> float:
    fn()
    start = time.perf_counter()
    for _ in range(repeat):
        fn()
    return (time.perf_counter() - start) / repeat


def main():
    env = gym.make("gaitgym/BionicAnkle-v0").unwrapped
    dyn, ref, f = env.dynamics, env.reference, env.stride_frequency
    phase = np.linspace(0, 1, 400, endpoint=False)
    theta, rate, accel = ref.evaluate(phase, 0), ref.evaluate(phase, 1) * f, ref.evaluate(phase, 2) * f * f
    force, cop = env.foot_load(phase)
    load = (cop, np.column_stack([0 * force, 0 * force, force]))
    links = replace(dyn, armature=np.zeros_like(dyn.armature), damping=np.zeros_like(dyn.damping))
    variants = ({}, {"exact_slider": True}, {"exact_slider": True, "rod_rotation": True})
    print("| condition | quantity | peak (full model) | source's simplification | with the exact slider IK "
          "| exact Jacobian, rods tilting (the source's reading) | source's bound |")  # fmt: skip
    print("|---|---|---|---|---|---|---|")
    for mechanism, d in (("links only", links), ("with drives", dyn)):
        for label, ld in (("no load", None), ("60 kg stance load", load)):
            full = d.inverse_dynamics(theta, rate, accel, load=ld)
            peak = np.abs(full).max(0)
            errors = [np.abs(full - d.simplified_inverse_dynamics(theta, rate, accel, load=ld, **v)).max(0) / peak
                      for v in variants]  # fmt: skip
            for i, (quantity, unit) in enumerate((("arc torque", "N m"), ("slider force", "N"))):
                bound = BOUNDS[quantity]
                cells = [f"{err[i]:.2e} {'(meets)' if err[i] <= bound else '(exceeds)'}" for err in errors]
                print(f"| {mechanism}, {label} | {quantity} | {peak[i]:.3g} {unit} | {' | '.join(cells)} | {bound:.0e} |")
    k = 37
    one = (theta[k], rate[k], accel[k])
    t_full = per_call(lambda: dyn.inverse_dynamics(*one), 300)
    b_full = per_call(lambda: dyn.inverse_dynamics(theta, rate, accel), 20)
    times = [(per_call(lambda v=v: dyn.simplified_inverse_dynamics(*one, **v), 3000),
              per_call(lambda v=v: dyn.simplified_inverse_dynamics(theta, rate, accel, **v), 200)) for v in variants]  # fmt: skip
    print()
    print("| evaluation | full (us) | simplified (us) | speed-up | with the exact slider IK (us) | speed-up "
          "| the source's reading (us) | speed-up | source |")  # fmt: skip
    print("|---|---|---|---|---|---|---|---|---|")
    for label, full, column, note in (("one state", t_full, 0, "~30x"), ("batch of 400 states", b_full, 1, "")):
        cells = " | ".join(f"{t[column] * 1e6:.0f} | {full / t[column]:.0f}x" for t in times)
        print(f"| {label} | {full * 1e6:.0f} | {cells} | {note} |")


if __name__ == "__main__":
    main()
