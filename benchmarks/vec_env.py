"""Vector-env throughput: the batched env (mujoco.batch) against SB3 and Gymnasium vector envs.

Env steps per second (all envs together) for N = 1 ... 256 of one env id, in one run on one
machine: the batched env, its raw batch physics alone (the ceiling), SB3 DummyVecEnv and
SubprocVecEnv, Gymnasium SyncVectorEnv; then PPO end to end with ``--vec-env batch`` and
``dummy`` (same hyperparameters).  SubprocVecEnv is measured up to ``--max-subproc`` envs (one
process each).  The batched env and its raw physics run in short alternating chunks, paired, so
that a busy neighbour on a shared machine slows both alike; their ratio is the median pair's.  The
same ratio for a batch under ``--randomize`` (every simulation its own episode config).

    python benchmarks/vec_env.py [--env ID] [--sizes 1 4 16 64 256] [--seconds 3.0] [--chunk 0.05] [--randomize JSON] [--ppo-steps 16384]
"""

from __future__ import annotations

import argparse
import json
import os
import time

import gymnasium as gym
import numpy as np
from gymnasium.envs.registration import load_env_creator
from report import Report  # benchmarks/report.py (run as a script from the checkout)

import gaitgym  # noqa: F401


def rate(step, n_envs: int, seconds: float) -> float:
    """Env steps per second of ``step()`` (one call = one step of every env)."""
    step()
    calls, start = 0, time.perf_counter()
    while (elapsed := time.perf_counter() - start) < seconds:
        step()
        calls += 1
    return calls * n_envs / elapsed


def timed(step, calls: int) -> float:
    start = time.perf_counter()
    for _ in range(calls):
        step()
    return time.perf_counter() - start


def paired(batch, actions, seconds: float, chunk: float) -> tuple[float, float, float]:
    """(batch, raw batch physics) env steps per second and their ratio, for a BatchVecEnv.

    The batch and its raw physics run in short alternating chunks, paired: on a shared machine a
    busy neighbour slows both of a pair alike (passes of a second each were often slowed
    unequally).  The raw physics replays the states the batch chunk stepped from (the same
    controls and loads).  The ratio is the median of the pairs' ratios, the rates those of the
    median chunks.
    """
    b, fs, n = batch.sim.batch, batch.sim.frame_skip, batch.num_envs
    batch.step(actions)  # (loads the kernels)
    calls = max(1, round(chunk / (timed(lambda: batch.step(actions), 5) / 5)))
    states = np.empty((calls,) + b.state.shape)
    batch_times, physics_times = [], []
    deadline = time.perf_counter() + 2 * seconds
    while time.perf_counter() < deadline or len(batch_times) < 5:
        elapsed = 0.0
        for i in range(calls):
            states[i] = b.state
            start = time.perf_counter()
            batch.step(actions)
            elapsed += time.perf_counter() - start
        batch_times.append(elapsed)
        after, elapsed = b.state.copy(), 0.0
        for i in range(calls):
            b.state[:] = states[i]
            start = time.perf_counter()
            b.step(nstep=fs)
            elapsed += time.perf_counter() - start
        physics_times.append(elapsed)
        b.state[:] = after
    batch_times, physics_times = np.array(batch_times), np.array(physics_times)
    return n * calls / np.median(batch_times), n * calls / np.median(physics_times), float(np.median(physics_times / batch_times))


def vec_rates(
    env_id: str, n: int, seconds: float, max_subproc: int, chunk: float = 0.05, randomize: dict | None = None
) -> dict[str, float]:
    from stable_baselines3.common.env_util import make_vec_env
    from stable_baselines3.common.vec_env import SubprocVecEnv

    from gaitgym.training.vec_env import BatchVecEnv

    env_class = load_env_creator(gym.spec(env_id).entry_point)
    rng = np.random.default_rng(0)
    actions = rng.uniform(-1, 1, (n,) + env_class().action_space.shape).astype(np.float32)
    out = {}
    batch = BatchVecEnv(env_class, n, seed=0)
    batch.reset()
    out["batch"], out["raw batch physics"], out["ratio"] = paired(batch, actions, seconds, chunk)
    batch.close()
    if randomize:
        batch = BatchVecEnv(env_class, n, {"randomize": randomize}, seed=0)
        batch.reset()
        _, _, out["randomized ratio"] = paired(batch, actions, seconds, chunk)
        batch.close()
    seconds = min(seconds, 1.0)  # the other vector envs: one pass each
    dummy = make_vec_env(f"gaitgym:{env_id}", n_envs=n, seed=0)
    dummy.reset()
    out["DummyVecEnv"] = rate(lambda: dummy.step(actions), n, seconds)
    dummy.close()
    if n <= max_subproc:
        sub = make_vec_env(f"gaitgym:{env_id}", n_envs=n, seed=0, vec_env_cls=SubprocVecEnv)
        sub.reset()
        out["SubprocVecEnv"] = rate(lambda: sub.step(actions), n, seconds)
        sub.close()
    sync = gym.make_vec(env_id, num_envs=n, vectorization_mode="sync")
    sync.reset(seed=0)
    out["SyncVectorEnv"] = rate(lambda: sync.step(actions), n, seconds)
    sync.close()
    return out


def ppo_rate(env_id: str, vec_env: str, steps: int) -> float:
    import torch
    from stable_baselines3 import PPO
    from stable_baselines3.common.vec_env import VecNormalize

    from gaitgym.training.run_config import resolve
    from gaitgym.training.train import make_venv

    torch.set_num_threads(1)
    cfg = resolve(env_id, "ppo", vec_env=vec_env)
    venv = make_venv(cfg, cfg.n_envs, 0)
    venv = VecNormalize(venv, **cfg.normalize) if cfg.normalize is not None else venv
    model = PPO(cfg.policy, venv, seed=0, policy_kwargs=cfg.policy_kwargs, **cfg.algo_kwargs)
    start = time.perf_counter()
    model.learn(steps)
    return steps / (time.perf_counter() - start)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--env", default="gaitgym/BionicAnkle-v0")
    parser.add_argument("--sizes", nargs="+", type=int, default=[1, 4, 16, 64, 256])
    parser.add_argument("--seconds", type=float, default=3.0, help="per N: the batch's and its raw physics' time; 1 s for each other")
    parser.add_argument("--chunk", type=float, default=0.05, help="seconds per alternating chunk of the batch and its raw physics")
    parser.add_argument("--randomize", type=json.loads, default={"robot_mass": [40, 100], "walking_speed": [0.8, 1.6]},
                        help="a randomize spec (JSON) for the randomized batch's column; '{}' leaves it out")  # fmt: skip
    parser.add_argument("--max-subproc", type=int, default=16)
    parser.add_argument("--ppo-steps", type=int, default=16384)
    args = parser.parse_args(argv)
    report = Report("vec_env")
    report.line(f"{args.env} on {os.cpu_count()} CPUs; env steps per second (all envs together)\n")
    names = ["batch", "raw batch physics", "DummyVecEnv", "SubprocVecEnv", "SyncVectorEnv"]
    randomized = ["randomized batch / its raw physics"] if args.randomize else []
    columns = [*names, "batch / raw physics", *randomized, "batch / DummyVecEnv"]
    report.line("| N | " + " | ".join(columns) + " |")
    report.line("|---|" + "---|" * len(columns))
    for n in args.sizes:
        r = vec_rates(args.env, n, args.seconds, args.max_subproc, args.chunk, args.randomize)
        cells = [f"{r[k]:,.0f}" if k in r else "–" for k in names] + [f"{r['ratio']:.2f}"]
        cells += [f"{r['randomized ratio']:.2f}"] * bool(randomized) + [f"{r['batch'] / r['DummyVecEnv']:.2f}"]
        report.line(f"| {n} | " + " | ".join(cells) + " |")
    if args.ppo_steps:
        batch, dummy = ppo_rate(args.env, "batch", args.ppo_steps), ppo_rate(args.env, "dummy", args.ppo_steps)
        report.line(f"\nPPO ({args.ppo_steps} steps, YAML hyperparameters): batch {batch:,.0f} steps/s, dummy {dummy:,.0f} steps/s, "
                    f"ratio {batch / dummy:.2f}")  # fmt: skip
    report.save()


if __name__ == "__main__":
    main()
