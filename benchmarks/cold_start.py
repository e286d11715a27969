"""First-run cost: CPU seconds of a fresh process that makes one env, resets it and steps it once,
with an empty kernel cache (the first run after an install) and again with the cache it left (every
later run).

Each measurement is its own ``python -c`` child with ``NUMBA_CACHE_DIR`` pointing at a fresh
temporary directory, so nothing a previous run or the checkout's ``__pycache__`` compiled is
reused; the CPU time is the child's user + system time (``os.wait4``), which a busy neighbour on a
shared machine changes far less than wall time.  The batched env (``gymnasium.make_vec``) is
measured the same way, from its own empty cache.  Each figure is the median of ``--repeats``
runs, each from a cache of its own.  The target is <= 5 s of CPU for a single env's
cold start.

    python benchmarks/cold_start.py [--env ID ...] [--no-vec] [--repeats K]
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import tempfile

from report import Report  # benchmarks/report.py (run as a script from the checkout)

from gaitgym.envs import ALL_ENV_IDS

SINGLE = """
import gymnasium as gym, gaitgym
env = gym.make({env_id!r})
env.reset(seed=0)
env.step(env.action_space.sample())
"""
BATCHED = """
import gymnasium as gym, gaitgym
env = gym.make_vec({env_id!r}, num_envs=2)
env.reset(seed=0)
env.step(env.action_space.sample())
"""
IMPORT_ONLY = "import gymnasium, gaitgym"


def cpu_seconds(code: str, cache: str) -> tuple[float, str]:
    """(CPU seconds, stderr) of ``python -c code`` with the kernel cache in ``cache``."""
    env = {**os.environ, "NUMBA_CACHE_DIR": cache}
    child = subprocess.Popen([sys.executable, "-c", code], env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    stderr = child.stderr.read()
    _, status, usage = os.wait4(child.pid, 0)
    child.returncode = os.waitstatus_to_exitcode(status)
    if child.returncode != 0:
        raise RuntimeError(f"the child failed ({child.returncode}):\n{stderr}")
    return usage.ru_utime + usage.ru_stime, stderr


def cold_and_warm(code: str, repeats: int) -> tuple[float, float, str]:
    """Median CPU seconds of ``code`` from an empty cache and then from the cache it left."""
    cold, warm, said = [], [], ""
    for _ in range(repeats):
        with tempfile.TemporaryDirectory() as cache:
            seconds, said = cpu_seconds(code, cache)
            cold.append(seconds)
            warm.append(cpu_seconds(code, cache)[0])
    return statistics.median(cold), statistics.median(warm), said


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--env", nargs="+", default=ALL_ENV_IDS, help="env ids (default: all)")
    parser.add_argument("--no-vec", action="store_true", help="skip the batched env")
    parser.add_argument("--repeats", type=int, default=3, help="runs per figure, the median reported (default 3)")
    args = parser.parse_args()
    report = Report("cold_start")
    with tempfile.TemporaryDirectory() as empty:
        floor, _ = cpu_seconds(IMPORT_ONLY, empty)
    report.line(f"`import gymnasium, gaitgym` alone: {floor:.1f} s CPU. Per env, a fresh process's `gym.make` + reset + step "
                f"(CPU s, median of {args.repeats} runs, of which the import above is part):")  # fmt: skip
    report.line()
    head = "| env | cold: empty kernel cache | warm: the cache it left | says it compiles | batched (`make_vec`, N = 2) cold | warm |"
    report.line(head)
    report.line("|---|---|---|---|---|---|")
    for env_id in args.env:
        cold, warm, said = cold_and_warm(SINGLE.format(env_id=env_id), args.repeats)
        vec = "| (skipped) | |"
        if not args.no_vec:
            vec_cold, vec_warm, _ = cold_and_warm(BATCHED.format(env_id=env_id), args.repeats)
            vec = f"| {vec_cold:.1f} | {vec_warm:.1f} |"
        told = "yes" if "compiling gaitgym kernels" in said else "no"
        report.line(f"| {env_id} | {cold:.1f} | {warm:.1f} | {told} {vec}")
    report.save()


if __name__ == "__main__":
    main()
