"""Measure the envs' own episode distributions, on which the tables' intervals are tested.

    python tools/episode_populations.py [--episodes 240] [--out tests/data/episode_populations.json]
    python tools/episode_populations.py --check     # re-measure and compare with the committed file

For every env and each of its classical baselines, the primary metric of ``--episodes`` episodes
at nominal settings (seeds 0, 1, ...: reset noise only) and of as many draws of the env's
randomized robustness condition (its ``robustness_suite["randomize"]``: model mismatch), scored by
``gaitgym``'s own evaluation loop.  ``tests/test_intervals.py`` resamples n episodes from each
population and counts how often the printed interval holds the population's mean: the coverage of
an interval at its n on the episodes the tables are made of, skew and heavy tails included (the
ankle's randomized episodes: a median well below the mean).
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "tests" / "data" / "episode_populations.json"
REL = 1e-6  # --check: per episode, deterministic policies on seeded episodes (another CPU moves last bits)


def measure(episodes: int) -> dict:
    import gymnasium as gym

    from gaitgym.envs import ALL_ENV_IDS
    from gaitgym.policies import baseline_names
    from gaitgym.training.evaluate import evaluate
    from gaitgym.training.robustness import randomized

    out = {}
    for env_id in ALL_ENV_IDS:
        start = time.time()
        u = gym.make(env_id).unwrapped
        metric, spec = u.primary_metric, (u.robustness_suite or {}).get("randomize")
        policies = [p for p in baseline_names(env_id) if p != "zero"]
        n = episodes
        seeds = list(range(n))
        conditions = {"nominal": evaluate(env_id, policies, seeds, 1, record=False)}
        if spec:
            conditions["randomized"] = randomized(env_id, policies, spec, seeds)
        bounds = next(m.limits for m in u.episode_metrics if m.name == metric)
        out[env_id] = {"metric": metric, "bounds": [b if np.isfinite(b) else None for b in bounds], "randomize": spec,
                       "conditions": {c: {p: [r.metrics[metric] for r in res if r.policy == p] for p in policies}
                                      for c, res in conditions.items()}}  # fmt: skip
        print(f"{env_id}: {len(policies)} policies x {n} episodes x {len(conditions)} conditions ({time.time() - start:.0f} s)",
              file=sys.stderr, flush=True)  # fmt: skip
    return out


def differences(old: dict, new: dict) -> list[str]:
    """What of ``old`` the re-measured ``new`` does not reproduce (per episode, within ``REL``)."""
    out = []
    for env_id, entry in old.items():
        for condition, per_policy in entry["conditions"].items():
            for policy, values in per_policy.items():
                again = new.get(env_id, {}).get("conditions", {}).get(condition, {}).get(policy)
                if again is None or len(again) != len(values):
                    out.append(f"{env_id} {condition} {policy}: not re-measured")
                    continue
                a, b = np.asarray(values, float), np.asarray(again, float)
                bad = ~np.isclose(a, b, rtol=REL, atol=0.0, equal_nan=True)
                if bad.any():
                    i = int(np.argmax(bad))
                    out.append(f"{env_id} {condition} {policy}: {int(bad.sum())} of {len(a)} episodes moved "
                               f"(episode {i}: {a[i]:.6g} -> {b[i]:.6g})")
    return out


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--episodes", type=int, default=240, help="episodes per population")
    parser.add_argument("--out", type=Path, default=OUT)
    parser.add_argument("--check", action="store_true", help="re-measure the committed file's populations and compare")
    args = parser.parse_args(argv)
    if args.check:
        old = json.loads(args.out.read_text())
        first = next(iter(old.values()))["conditions"]["nominal"]
        new = measure(len(next(iter(first.values()))))
        moved = differences(old, new)
        print("\n".join(moved) if moved else f"{args.out.name}: every population reproduces (per episode, rel {REL:g})")
        return 1 if moved else 0
    data = measure(args.episodes)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    tmp = args.out.with_suffix(".tmp")
    tmp.write_text(json.dumps(data, indent=None, separators=(",", ":")) + "\n")
    tmp.replace(args.out)
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
