"""Full vs simplified ankle dynamics: error along the walking trajectory and speed-up.

The source reports the simplified model's actuator-force error along the walking trajectory as
<= 2e-3 (slider force, relative) and <= 4e-4 (arc torque), at about 30x lower cost.  This prints
the same quantities for gaitgym's MJCF, with and without the 60 kg stance load, and the cost per
call for one state (what a controller pays per step) and for a batch of states.

    python benchmarks/ankle_dynamics.py
"""

from __future__ import annotations

import time

import gymnasium as gym
import numpy as np

import gaitgym  # noqa: F401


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
    print("| load | quantity | peak (full) | max error / peak (simplified) |")
    print("|---|---|---|---|")
    for label, ld in (("60 kg stance load", load), ("no load", None)):
        full = dyn.inverse_dynamics(theta, rate, accel, load=ld)
        simple = dyn.simplified_inverse_dynamics(theta, rate, accel, load=ld)
        peak = np.abs(full).max(0)
        rel = np.abs(full - simple).max(0) / peak
        print(f"| {label} | arc torque | {peak[0]:.3g} N m | {rel[0]:.2e} |")
        print(f"| {label} | slider force | {peak[1]:.3g} N | {rel[1]:.2e} |")
    k = 37
    one = (theta[k], rate[k], accel[k])
    t_full = per_call(lambda: dyn.inverse_dynamics(*one), 300)
    t_simple = per_call(lambda: dyn.simplified_inverse_dynamics(*one), 3000)
    b_full = per_call(lambda: dyn.inverse_dynamics(theta, rate, accel), 20)
    b_simple = per_call(lambda: dyn.simplified_inverse_dynamics(theta, rate, accel), 200)
    print()
    print("| evaluation | full (us) | simplified (us) | speed-up |")
    print("|---|---|---|---|")
    print(f"| one state | {t_full * 1e6:.0f} | {t_simple * 1e6:.0f} | {t_full / t_simple:.0f}x |")
    print(f"| batch of 400 states | {b_full * 1e6:.0f} | {b_simple * 1e6:.0f} | {b_full / b_simple:.0f}x |")


if __name__ == "__main__":
    main()
