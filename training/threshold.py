"""Time to threshold: the environment steps and wall clock a recipe's training runs take to reach a baseline.

Each run's evaluations during training (``logs/from_*/progress.csv``: ``eval/<metric>`` at
``time/total_timesteps``, with ``time/time_elapsed``) score the deterministic policy on the same
episodes every time (:class:`~gaitgym.training.callbacks.MetricEvalCallback`: the eval env of the
run's config reseeded with :func:`~gaitgym.training.train.eval_seed`, drawn as the recipe trains: its ``randomize``
ranges included).  The threshold is the baseline's score on *those*
episodes -- scored here, per run, with the same env arguments -- so a run reaches it when its
policy is as good as the baseline on the episodes it was evaluated on.  Lower is better (every
env's primary metric is an error or a cost).  A run is ``None`` where it never reaches it; a
resumed run's wall clock adds its segments' ends.

    python tools/update_readme_results.py --cards     # the README's table, from training_runs/
"""

from __future__ import annotations

import csv
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

__all__ = ["Reached", "baseline_on_eval_episodes", "eval_curve", "reached", "time_to_threshold"]


@dataclass(frozen=True)
class Reached:
    run: str
    seed: int
    threshold: float  # the baseline's score on this run's evaluation episodes
    steps: int | None  # first evaluation at or below it (None: never)
    seconds: float | None
    total_steps: int
    total_seconds: float
    at_first_evaluation: bool = False  # reached at the run's first evaluation: "at most" these steps


def eval_curve(run_dir: Path, column: str) -> list[tuple[int, float, float]]:
    """``(steps, seconds, value)`` of every evaluation logged in ``column`` (``eval/<metric>_<unit>``), in step order."""
    rows, offset = [], 0.0
    segments = sorted(Path(run_dir, "logs").glob("from_*/progress.csv"), key=lambda p: _start(p.parent.name))
    if not segments:
        raise FileNotFoundError(f"{run_dir} holds no logs/from_*/progress.csv (a slim run keeps no training logs)")
    for path in segments:
        last = 0.0
        with path.open(newline="") as f:
            for row in csv.DictReader(f):
                seconds = _number(row.get("time/time_elapsed"))
                last = seconds if seconds is not None else last
                value, steps = _number(row.get(column)), _number(row.get("time/total_timesteps"))
                if value is not None and steps is not None:
                    rows.append((int(steps), offset + (seconds or last), value))
        offset += last
    if not rows:
        raise ValueError(f"{run_dir} logged no {column} (its env's metrics: the eval/ columns of its progress.csv)")
    return sorted(rows)


def _start(name: str) -> tuple[int, int]:
    head, _, again = name.removeprefix("from_").partition("_")
    return int(head), int(again or 1)


def _number(text) -> float | None:
    try:
        value = float(text)
    except (TypeError, ValueError):
        return None
    return value if math.isfinite(value) else None


def reached(curve, threshold: float) -> tuple[int, float] | tuple[None, None]:
    """The first ``(steps, seconds)`` at or below ``threshold``."""
    return next(((s, t) for s, t, v in curve if v <= threshold), (None, None))


def baseline_on_eval_episodes(cfg, baseline: str, metric: str) -> float:
    """``baseline``'s mean ``metric`` on the episodes the run of ``cfg`` evaluated on (module docstring)."""
    import gymnasium as gym

    from gaitgym.policies import make_policy
    from gaitgym.training.evaluate import run_episode
    from gaitgym.training.train import eval_seed

    env = gym.make(cfg.env_id.split(":", 1)[-1], **(cfg.env_kwargs or {}))
    policy = make_policy(baseline, env, cfg.env_id)
    seeds = [eval_seed(cfg)] + [None] * (cfg.n_eval_episodes - 1)  # DummyVecEnv: seeded once, then reset on
    return float(np.mean([run_episode(env, policy, seed)[0][metric] for seed in seeds]))


def time_to_threshold(run_dirs, baseline: str, metric: str, unit: str) -> list[Reached]:
    """Per run: when its evaluations first reached ``baseline`` on the same episodes (module docstring)."""
    from gaitgym.training.run_config import RunConfig

    column = f"eval/{metric}_{unit.replace(' ', '')}"
    out = []
    for run in run_dirs:
        cfg = RunConfig.load(Path(run) / "config.yaml")
        curve = eval_curve(Path(run), column)
        threshold = baseline_on_eval_episodes(cfg, baseline, metric)
        steps, seconds = reached(curve, threshold)
        out.append(Reached(Path(run).name, cfg.seed, threshold, steps, seconds, curve[-1][0], curve[-1][1], steps == curve[0][0]))
    return out
