"""Ship a trained run as the env's pretrained policy, with a model card.

    python tools/ship_pretrained.py RUN_DIR [--model best|final] [--seeds 0 1 2 3 4]

Copies the run's model (its zip carries its normalization statistics as plain numbers) to
``policies/pretrained/<EnvName>/model.zip``, evaluates it with ``gaitgym compare`` against the env's
baselines on fixed seeds and writes ``card.yaml`` (machine-readable: command, timesteps,
wall-clock time, machine, evaluation metrics with 95 % CIs -- the test suite re-evaluates the
shipped model against it) and ``README.md`` (the same, for people).
"""

from __future__ import annotations

import argparse
import csv
import shutil
from pathlib import Path

import yaml

from gaitgym.policies import PRETRAINED_DIR, baseline_names
from gaitgym.policies.normalization import zip_statistics
from gaitgym.training.evaluate import evaluate, markdown_table, metric_units, summarize
from gaitgym.training.run_config import RunConfig


def wall_clock(run: Path) -> float:
    """Seconds of training summed over the run's (re)start segments."""
    total = 0.0
    for log in sorted((run / "logs").glob("from_*/progress.csv")):
        rows = list(csv.DictReader(log.open()))
        times = [float(r["time/time_elapsed"]) for r in rows if r.get("time/time_elapsed")]
        total += max(times, default=0.0)
    return total


def eval_history(run: Path) -> dict:
    """Periodic evaluation returns of the run (EvalCallback): the best and the last, with their steps."""
    import numpy as np

    steps, returns = [], []
    for log in sorted((run / "eval").glob("from_*/evaluations.npz")):
        data = np.load(log)
        steps += data["timesteps"].tolist()
        returns += data["results"].mean(axis=1).tolist()
    if not steps:
        return {}
    best = int(np.argmax(returns))
    return {
        "best_return": round(returns[best], 2),
        "best_at_timesteps": int(steps[best]),
        "last_return": round(returns[-1], 2),
        "last_at_timesteps": int(steps[-1]),
    }


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("run", type=Path)
    parser.add_argument("--model", choices=["best", "final"], default="best")
    parser.add_argument("--seeds", nargs="+", type=int, default=[0, 1, 2, 3, 4])
    parser.add_argument("--episodes", type=int, default=1)
    parser.add_argument("--note", default="", help="what a user should know about this policy (shown in the card)")
    args = parser.parse_args(argv)

    cfg = RunConfig.load(args.run / "config.yaml")
    versions = yaml.safe_load((args.run / "versions.yaml").read_text())
    status = yaml.safe_load((args.run / "status.yaml").read_text())
    name = cfg.env_id.split("/")[-1]
    out = PRETRAINED_DIR / name
    out.mkdir(parents=True, exist_ok=True)
    model = args.run / f"{args.model}_model.zip"
    if cfg.normalize is not None and zip_statistics(model) is None:
        raise SystemExit(f"{model} carries no normalization statistics (written by an older gaitgym?): retrain or re-save it")
    for old in ("vecnormalize.json", "vecnormalize.pkl"):  # a previous policy's statistics must not stay beside the new model
        (out / old).unlink(missing_ok=True)
    shutil.copy(model, out / "model.zip")

    # provisional card: the evaluation below reads the interface env arguments (action mode) from it
    (out / "card.yaml").write_text(yaml.safe_dump({"env_id": cfg.env_id, "hyperparameters": cfg.to_dict()}, sort_keys=False))
    policies = [*baseline_names(cfg.env_id), "pretrained"]
    results = evaluate(cfg.env_id, policies, args.seeds, args.episodes, record=False)
    import gymnasium as gym

    rows = summarize(results, metric_units(gym.make(cfg.env_id)))
    mine = {r.metric: {"mean": r.mean, "ci_low": r.ci_low, "ci_high": r.ci_high, "unit": r.unit} for r in rows if r.policy == "pretrained"}
    command = (f"gaitgym train --env {cfg.env_id} --algo {cfg.algo} --seed {cfg.seed} --timesteps {cfg.n_timesteps} "
               f"--eval-freq {cfg.eval_freq} --n-envs {cfg.n_envs} --vec-env {cfg.vec_env}")  # fmt: skip
    card = {
        "env_id": cfg.env_id,
        "algo": cfg.algo,
        "command": command,
        "model": f"{args.model}_model.zip of {args.run.name}",
        "timesteps": int(status["timesteps"]),
        "wall_clock_s": round(wall_clock(args.run), 1),
        "eval_during_training": eval_history(args.run),
        "machine": {k: versions.get(k) for k in ("platform", "machine", "cpus", "python", "torch", "stable-baselines3", "mujoco")},
        "git_commit": versions.get("git_commit"),
        "git_dirty": versions.get("git_dirty"),
        "hyperparameters": cfg.to_dict(),
        "note": args.note,
        "evaluation": {"seeds": args.seeds, "episodes_per_seed": args.episodes, "deterministic": True, "metrics": mine},
    }
    (out / "card.yaml").write_text(yaml.safe_dump(card, sort_keys=False))
    table = markdown_table(rows)
    hours = card["wall_clock_s"] / 3600
    (out / "README.md").write_text(
        f"# Pretrained {cfg.algo.upper()} policy for {cfg.env_id}\n\n"
        f"- Command: `{command}` (hyperparameters: `training/hyperparams/{cfg.algo}.yml`, resolved in `card.yaml`)\n"
        f"- Model: {card['model']}, {card['timesteps']} environment steps, {card['wall_clock_s']:.0f} s ({hours:.2f} h) wall clock\n"
        + _history_line(card["eval_during_training"])
        + f"- Machine: {versions.get('cpus')} CPU cores, {versions.get('platform')}, torch {versions.get('torch')}, "
        f"MuJoCo {versions.get('mujoco')}\n"
        f"- Evaluation: seeds {args.seeds}, {args.episodes} episode(s) each, deterministic actions; "
        f"mean [95 % bootstrap CI]\n\n{table}\n\n"
        + (f"{args.note}\n\n" if args.note else "")
        + "Reproduce the table with `gaitgym compare --env "
        f"{cfg.env_id} --seeds {' '.join(map(str, args.seeds))}`.\n"
    )
    print(table)
    print(f"shipped to {out}")


def _history_line(history: dict) -> str:
    if not history:
        return ""
    return (f"- Evaluation return during training: best {history['best_return']} at {history['best_at_timesteps']} "
            f"steps, last {history['last_return']} at {history['last_at_timesteps']} steps\n")  # fmt: skip


if __name__ == "__main__":
    main()
