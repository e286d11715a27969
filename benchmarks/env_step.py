"""Env-step cost as a ratio to the raw MuJoCo physics it runs, same process, same run.

For each env id: time ``env.step`` (through ``gymnasium.make``'s wrappers and unwrapped) over
whole episodes with random actions, then replay the same states through bare
``mujoco.mj_step(model, data, nstep=frame_skip)`` with the same controls and applied forces.
The ratio is what the Python env layer costs on top of the physics.  Gymnasium's own Walker2d-v5
is measured the same way in the same run (the reference row), and each env's ratio is also given
relative to its ratio.  Each kind of pass runs ``--repeats`` times, interleaved, and the fastest
counts (on a shared machine a busy neighbour slows a pass, not the code).

    python benchmarks/env_step.py [--env ID ...] [--steps N] [--repeats K] [--reference ID]
"""

from __future__ import annotations

import argparse
import time

import gymnasium as gym
import mujoco
import numpy as np
from report import Report  # benchmarks/report.py (run as a script from the checkout)

from gaitgym.envs import ALL_ENV_IDS

INPUTS = mujoco.mjtState.mjSTATE_CTRL | mujoco.mjtState.mjSTATE_XFRC_APPLIED | mujoco.mjtState.mjSTATE_QFRC_APPLIED


def measure(env_id: str, steps: int, seed: int = 0, repeats: int = 3) -> dict[str, float]:
    wrapped = gym.make(env_id)
    env = wrapped.unwrapped
    rng = np.random.default_rng(seed)
    actions = rng.uniform(-1, 1, (steps,) + env.action_space.shape).astype(np.float32)
    full = mujoco.mjtState.mjSTATE_INTEGRATION
    before = np.empty((steps, mujoco.mj_stateSize(env.model, full)))
    inputs = np.empty((steps, mujoco.mj_stateSize(env.model, INPUTS)))

    def run(target):
        wrapped.reset(seed=seed)
        t = 0.0
        for k in range(steps):
            mujoco.mj_getState(env.model, env.data, before[k], full)
            start = time.perf_counter()
            _, _, terminated, truncated, _ = target.step(actions[k])
            t += time.perf_counter() - start
            mujoco.mj_getState(env.model, env.data, inputs[k], INPUTS)  # the controls and loads the step applied
            if terminated or truncated:
                wrapped.reset()
        return t / steps

    def raw():
        data = mujoco.MjData(env.model)
        t = 0.0
        for k in range(steps):  # the states, controls and loads the last env pass had: the physics alone
            mujoco.mj_setState(env.model, data, before[k], full)
            mujoco.mj_setState(env.model, data, inputs[k], INPUTS)
            start = time.perf_counter()
            mujoco.mj_step(env.model, data, nstep=env.frame_skip)
            t += time.perf_counter() - start
        return t / steps

    # interleaved passes, the fastest of each kind: a busy neighbour slows one pass, not the ratio
    passes = [(run(wrapped), run(env), raw()) for _ in range(repeats)]
    t_wrapped, t_env, t_raw = (min(p[i] for p in passes) for i in range(3))
    return {"raw_us": t_raw * 1e6, "env_us": t_env * 1e6, "wrapped_us": t_wrapped * 1e6}


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    mujoco_ids = [i for i in ALL_ENV_IDS if hasattr(gym.make(i).unwrapped, "model")]
    parser.add_argument("--env", nargs="+", default=mujoco_ids, help="MuJoCo env ids (default: all)")
    parser.add_argument("--steps", type=int, default=3000)
    parser.add_argument("--repeats", type=int, default=3, help="interleaved passes of each kind; the fastest counts")
    parser.add_argument("--reference", default="Walker2d-v5", help="a Gymnasium MuJoCo env measured alongside ('' for none)")
    args = parser.parse_args(argv)
    report = Report("env_step")
    report.line("| env | frame_skip | physics (us/step) | env.step (us) | ratio | vs reference | gym.make env (us) | ratio |")
    report.line("|---|---|---|---|---|---|---|---|")
    reference = None
    for env_id in ([args.reference] if args.reference else []) + list(args.env):
        r = measure(env_id, args.steps, repeats=args.repeats)
        ratio = r["env_us"] / r["raw_us"]
        reference = ratio if reference is None and env_id == args.reference else reference
        fs = gym.make(env_id).unwrapped.frame_skip
        vs = f"{ratio / reference:.2f}" if reference else "–"
        report.line(f"| {env_id} | {fs} | {r['raw_us']:.1f} | {r['env_us']:.1f} | {ratio:.2f} | {vs} "
                    f"| {r['wrapped_us']:.1f} | {r['wrapped_us'] / r['raw_us']:.2f} |")  # fmt: skip
    report.save()


if __name__ == "__main__":
    main()
