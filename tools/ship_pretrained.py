"""Ship a trained run as the env's pretrained policy, with a model card.

    python tools/ship_pretrained.py RUN_DIR [--model best|final|STEPS] [--seeds 0 ... 19] [--training-runs RUN ...]
    python tools/ship_pretrained.py --rescore ENV_NAME [--seeds 0 ... 19] [--training-runs RUN ...]
    python tools/ship_pretrained.py --retrain ENV_NAME [--training-seeds 0 1 2 3 4] [--runs runs/]

Copies the run's model (its zip carries its normalization statistics and training record as plain
data) to ``policies/pretrained/<EnvName>/model.zip`` and measures it against the env's baselines,
tuned ones included (``policies/tuned/``; on the walkers those at matched speed,
``training/contenders.py``):

* at nominal settings on fixed seeds (``gaitgym compare``; 20 by default);
* on the env's robustness suite (``gaitgym compare --suite``), with each policy's suite mean;
* along training: every checkpoint's primary metric at nominal settings, the learning curve
  (``learning_curve.png``) and the steps and wall clock until it first reached the best baseline;
* over training seeds: ``--training-runs`` (the same recipe, >= 2 seeds, the shipped run among them)
  aggregated by ``gaitgym aggregate`` (IQM, profile, every run), each run's model the one the card
  ships (best, final or the same checkpoint); a slim copy of each run goes to ``training_runs/``.

``card.yaml`` is machine-readable (the test suite re-evaluates the shipped model against it);
``README.md`` says the same for people.  The card's step count is the saved model's own.

``--rescore`` measures a shipped card again against today's baselines (a tuned baseline, a rule
for contenders that changed) without its training run, which is not shipped: what only the run
knew -- its checkpoints' curve, the other training seeds, the wall clock -- stays as it was
measured, with the seeds it was measured on.

``--retrain`` trains a shipped card again from its own ``command`` (one run per training seed, the
card's seed first), after checking that the command still resolves to the recipe the card records,
and ships the card's seed's run (the same model choice) with all runs aggregated.
"""

from __future__ import annotations

import argparse
import csv
import re
import shlex
import shutil
import tempfile
from pathlib import Path

import numpy as np
import yaml

from gaitgym.policies import PRETRAINED_DIR, baseline_names, competing_baselines
from gaitgym.policies.normalization import zip_statistics
from gaitgym.training.aggregate import interval_words, model_choice, model_file
from gaitgym.training.contenders import SPEED_WINDOW, contenders
from gaitgym.training.evaluate import evaluate, interval_note, markdown_table, metric_bounds, metric_units, summarize
from gaitgym.training.intervals import RANDOMIZED_EPISODES
from gaitgym.training.run_config import RunConfig, recipe

ROOT = Path(__file__).resolve().parents[1]
TRAINING_RUNS = ROOT / "training_runs"  # slim copies of the runs a card aggregates (not in the wheel)


def wall_clock(run: Path) -> float:
    """Seconds of training summed over the run's (re)start segments."""
    return sum(max((t for _, t in segment), default=0.0) for segment in _clock(run))


def _clock(run: Path) -> list[list[tuple[int, float]]]:
    """Per (re)start segment: (total timesteps, seconds since the segment started) of each log row."""
    segments = []
    for log in sorted((run / "logs").glob("from_*/progress.csv")):
        rows = list(csv.DictReader(log.open()))
        segments.append(
            [(int(float(r["time/total_timesteps"])), float(r["time/time_elapsed"])) for r in rows if r.get("time/time_elapsed")]
        )
    return segments


def seconds_at(run: Path, steps: int) -> float | None:
    """Wall clock of training until ``steps`` environment steps (summed over segments)."""
    done = 0.0
    for segment in _clock(run):
        for n, t in segment:
            if n >= steps:
                return done + t
        done += max((t for _, t in segment), default=0.0)
    return None


def eval_history(run: Path) -> dict:
    """Periodic evaluation returns of the run (EvalCallback): the best and the last, with their steps."""
    steps, returns = _eval_returns(run)
    if not steps:
        return {}
    best = int(np.argmax(returns))
    return {
        "best_return": round(returns[best], 2),
        "best_at_timesteps": int(steps[best]),
        "last_return": round(returns[-1], 2),
        "last_at_timesteps": int(steps[-1]),
    }


def _eval_returns(run: Path) -> tuple[list[int], list[float]]:
    steps, returns = [], []
    for log in sorted((run / "eval").glob("from_*/evaluations.npz")):
        data = np.load(log)
        steps += data["timesteps"].tolist()
        returns += data["results"].mean(axis=1).tolist()
    return steps, returns


def start_point(env_id: str, base: str | None, metric: str, seeds) -> list[tuple[int, float]]:
    """The learning curve's step 0: a residual policy starts as its base controller alone (a zero
    correction), scored like the checkpoints; ``[]`` for a policy trained from scratch."""
    if not base:
        return []
    results = evaluate(env_id, [base], seeds, 1, record=False)
    return [(0, float(np.mean([r.metrics[metric] for r in results])))]


def checkpoint_curve(run: Path, env_id: str, metric: str, seeds, base: str | None = None) -> list[tuple[int, float]]:
    """(steps, mean ``metric`` at nominal settings over ``seeds``) of every checkpoint of ``run``,
    from step 0 (:func:`start_point`)."""
    zips = sorted((run / "checkpoints").glob("model_*_steps.zip"), key=lambda p: int(re.findall(r"\d+", p.name)[0]))
    curve = start_point(env_id, base, metric, seeds)
    for path in zips:
        results = evaluate(env_id, [str(path)], seeds, 1, record=False)
        curve.append((int(re.findall(r"\d+", path.name)[0]), float(np.mean([r.metrics[metric] for r in results]))))
    return curve


def plot_learning_curve(run: Path, curve, metric: str, unit: str, baseline: tuple[str, float], path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    steps, returns = _eval_returns(run)
    fig, axes = plt.subplots(1, 2, figsize=(10, 3.6))
    if curve:
        axes[0].plot([s for s, _ in curve], [m for _, m in curve], "o-", label="checkpoint (nominal, deterministic)")
    axes[0].axhline(baseline[1], color="k", ls="--", label=f"best baseline ({baseline[0]})")
    axes[0].set(xlabel="environment steps", ylabel=f"{metric} ({unit})", title=f"{metric}: lower is better")
    axes[0].set_yscale("log")
    axes[0].legend(fontsize=8)
    axes[1].plot(steps, returns, ".-")
    axes[1].set(xlabel="environment steps", ylabel="mean return", title="evaluation return during training (as trained)")
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)


def suite(env_id: str, policies, seeds, nominal, metric: str, draws: int = RANDOMIZED_EPISODES) -> tuple[str, dict, dict]:
    """The env's robustness suite: (markdown, {policy: {condition: mean primary metric}}, every
    condition's episodes); ``nominal``: the nominal episodes already scored (not run again);
    ``draws``: the randomized condition's (:func:`~gaitgym.training.robustness.randomized_seeds`)."""
    from gaitgym.training.robustness import run_suite

    with tempfile.TemporaryDirectory() as tmp:
        text, conditions = run_suite(env_id, policies, seeds, out=Path(tmp), nominal=nominal, draws=draws)
    table: dict[str, dict[str, float]] = {}
    for condition, results in conditions.items():
        for policy in dict.fromkeys(r.policy for r in results):
            table.setdefault(policy, {})[condition] = float(np.mean([r.metrics[metric] for r in results if r.policy == policy]))
    return text, table, conditions


def episode_record(conditions: dict, metric: str) -> dict:
    """The card's per-episode results (``episodes.json``): at nominal every metric of every policy,
    under each suite condition the primary metric -- seed by seed, so that re-scoring any few seeds
    checks the card episode for episode (``tests/test_pretrained.py``, ``tools/reproduce.py``)."""
    out = {}
    for condition, results in conditions.items():
        keys = list(dict.fromkeys((r.seed, r.episode) for r in results))
        entry = {"seeds": [s for s, _ in keys], "episodes": [e for _, e in keys], "policies": {}}
        for policy in dict.fromkeys(r.policy for r in results):
            mine = {(r.seed, r.episode): r.metrics for r in results if r.policy == policy}
            names = list(next(iter(mine.values()))) if condition == "nominal" else [metric]
            entry["policies"][policy] = {m: [_plain(mine[k][m]) for k in keys] for m in names}
        out[condition] = entry
    return out


def _plain(x: float):
    """A number as JSON holds it (NaN, an episode's undefined metric, as null)."""
    return None if not np.isfinite(x) else float(x)


def measure(env_id: str, seeds, episodes: int, draws: int = RANDOMIZED_EPISODES) -> dict:
    """The shipped policy against the env's baselines (tuned ones included) at nominal settings and
    on the robustness suite: the card's evaluation, primary-metric and robustness parts."""
    import gymnasium as gym

    from gaitgym.training.safety import count_events, events_of, events_table

    env = gym.make(env_id)
    metric, units, events, bounds = env.unwrapped.primary_metric, metric_units(env), events_of(env), metric_bounds(env)
    speed_metric = getattr(env.unwrapped, "speed_metric", None)
    env.close()
    baselines = baseline_names(env_id)
    scored = evaluate(env_id, [*baselines, "pretrained"], seeds, episodes, record=False)
    rows = summarize(scored, units, bounds)
    mine = {r.metric: {"mean": r.mean, "ci_low": r.ci_low, "ci_high": r.ci_high, "unit": r.unit, "n": r.n} for r in rows
            if r.policy == "pretrained"}  # fmt: skip
    nominal = {r.policy: r.mean for r in rows if r.metric == metric}
    speed = {r.policy: r.mean for r in rows if r.metric == speed_metric}
    rivals = contenders(nominal, competing_baselines(env_id), speed or None)
    if not rivals:
        raise SystemExit(f"no competing baseline of {env_id} walks within {SPEED_WINDOW}x of the learned policy's speed: "
                         "tune one at its speed (gaitgym tune --match-speed) before shipping")  # fmt: skip
    best = min(rivals, key=nominal.get)
    suite_text, robustness, conditions = suite(env_id, [*baselines, "pretrained"], seeds, scored, metric, draws)
    suite_mean = {p: float(np.mean([v for c, v in conds.items() if c != "nominal"])) for p, conds in robustness.items()}
    best_robust = min((p for p in rivals if p in suite_mean), key=suite_mean.get)
    return {
        "table": markdown_table(rows) + "\n\n" + events_table(scored, events),
        "suite_text": suite_text,
        "episodes": episode_record(conditions, metric),
        "evaluation": {
            "seeds": list(seeds),
            "episodes_per_seed": episodes,
            "deterministic": True,
            "metrics": mine,
            # {policy: {event: [episodes in which it happened, episodes]}}, every contender at nominal
            "safety_events": {p: {e: list(kn) for e, kn in c.items()} for p, c in count_events(scored, events).items()},
        },
        "primary_metric": {
            "name": metric,
            "unit": units[metric],
            "best_baseline": best,
            "best_baseline_value": nominal[best],
            "pretrained": nominal["pretrained"],
            "ratio_to_best_baseline": nominal["pretrained"] / nominal[best] if nominal[best] > 0 else None,
            # the walkers: a cost of transport compares gaits only at matched speeds (training/contenders.py)
            "speed_ratio_to_best_baseline": speed["pretrained"] / speed[best] if speed else None,
        },
        "robustness": {
            "per_condition": robustness,
            "suite_mean": suite_mean,
            "best_baseline": best_robust,
            "ratio_to_best_baseline": suite_mean["pretrained"] / suite_mean[best_robust] if suite_mean[best_robust] > 0 else None,
        },
    }


def saved_timesteps(model: Path) -> int:
    """The environment steps a saved SB3 model had trained for (its zip's ``data``, read as JSON)."""
    import json
    import zipfile

    with zipfile.ZipFile(model) as z:
        return int(json.loads(z.read("data"))["num_timesteps"])


def reached_at(curve, value: float) -> int | None:
    """The first checkpoint's step count whose primary metric is at or below ``value``."""
    return next((int(s) for s, m in curve if m <= value), None)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("run", type=Path, nargs="?", help="the training run to ship")
    parser.add_argument("--rescore", metavar="ENV_NAME", help="re-score a shipped card (e.g. CompassGait-v0) against today's baselines")
    parser.add_argument("--retrain", metavar="ENV_NAME", help="train a shipped card again from its own command, then ship it")
    parser.add_argument("--training-seeds", nargs="+", type=int, default=None,
                        help="--retrain: the training seeds (default: the card's seed and 4 more, 5 in all)")  # fmt: skip
    parser.add_argument("--runs", type=Path, default=Path("runs"), help="--retrain: root folder of the new run directories")
    parser.add_argument(
        "--model", default="best", type=_model_choice, help="best, final, or a checkpoint's step count (chosen on other seeds than --seeds)"
    )
    parser.add_argument("--seeds", nargs="+", type=int, default=list(range(20)))
    parser.add_argument("--episodes", type=int, default=1)
    parser.add_argument("--draws", type=int, default=RANDOMIZED_EPISODES,
                        help="draws of the suite's randomized condition (its mean and interval hold from the default on)")  # fmt: skip
    parser.add_argument("--other-runs", nargs="*", type=Path, default=[], help="the same recipe trained with other seeds")
    parser.add_argument("--note", default=None, help="what a user should know about this policy (shown in the card)")
    parser.add_argument("--training-runs", nargs="+", type=Path, default=[], metavar="RUN",
                        help="runs of the same recipe with >= 2 training seeds (the shipped one among them): the model the card "
                        "ships of each is aggregated (IQM, profile) into the card, and a slim copy of each goes to "
                        "training_runs/<EnvName>/ for anyone to re-score")  # fmt: skip
    args = parser.parse_args(argv)
    if sum(x is not None for x in (args.run, args.rescore, args.retrain)) != 1:
        parser.error("give one of: a run to ship, --rescore ENV_NAME, --retrain ENV_NAME")
    if args.rescore:
        return rescore(args)
    if args.retrain:
        return retrain(args)

    cfg = RunConfig.load(args.run / "config.yaml")
    versions = yaml.safe_load((args.run / "versions.yaml").read_text())
    name = cfg.env_id.split("/")[-1]
    out = PRETRAINED_DIR / name
    out.mkdir(parents=True, exist_ok=True)
    model = _model_path(args.run, args.model)
    if cfg.normalize is not None and zip_statistics(model) is None:
        raise SystemExit(f"{model} carries no normalization statistics (written by an older gaitgym?): retrain or re-save it")
    for old in ("vecnormalize.json", "vecnormalize.pkl", "learning_curve.png"):  # nothing of a previous policy stays beside the new one
        (out / old).unlink(missing_ok=True)
    shutil.copy(model, out / "model.zip")

    # provisional card: the evaluation below reads the interface env arguments (action mode) from it
    (out / "card.yaml").write_text(yaml.safe_dump({"env_id": cfg.env_id, "hyperparameters": cfg.to_dict()}, sort_keys=False))
    m = measure(cfg.env_id, args.seeds, args.episodes, args.draws)
    p = m["primary_metric"]
    curve = checkpoint_curve(args.run, cfg.env_id, p["name"], args.seeds, cfg.residual)
    reached = reached_at([c for c in curve if c[0] > 0], p["best_baseline_value"])  # (step 0 is the base alone)
    plot_learning_curve(args.run, curve, p["name"], p["unit"], (p["best_baseline"], p["best_baseline_value"]), out / "learning_curve.png")
    seeded = None
    if args.training_runs:  # (its runs' means are the per-seed spread too: each run is evaluated once)
        seeded = over_training_seeds(cfg, args.training_runs, args.seeds, args.episodes, out, args.model)
    spread = {r["seed"]: float(r["mean"]) for r in (seeded or {}).get("runs", [])}
    for run in dict.fromkeys([args.run, *args.other_runs]):
        seed = RunConfig.load(run / "config.yaml").seed
        if seed not in spread:
            results = evaluate(cfg.env_id, [str(_model_path(run, args.model))], args.seeds, args.episodes, record=False)
            spread[seed] = float(np.mean([r.metrics[p["name"]] for r in results]))
    p.update({
        "checkpoints": [[s, v] for s, v in curve],
        "checkpoint_seeds": list(args.seeds),
        "first_reached_best_baseline_at_timesteps": reached,
        "first_reached_best_baseline_after_s": None if reached is None else seconds_at(args.run, reached),
        "per_training_seed": spread,
    })  # fmt: skip

    command = (f"gaitgym train --env {cfg.env_id} --algo {cfg.algo} --seed {cfg.seed} --timesteps {cfg.n_timesteps} "
               f"--eval-freq {cfg.eval_freq} --n-envs {cfg.n_envs} --vec-env {cfg.vec_env}")  # fmt: skip
    if cfg.residual:
        command += f" --residual {cfg.residual} --residual-scale {cfg.residual_scale:g}"
    if cfg.frame_stack > 1:
        command += f" --frame-stack {cfg.frame_stack}"
    if cfg.past_action:
        command += " --past-action"
    randomize = (cfg.env_kwargs or {}).get("randomize") or {}
    steps = saved_timesteps(model)
    card = {
        "env_id": cfg.env_id,
        "algo": cfg.algo,
        "residual_base": cfg.residual,
        "residual_scale": cfg.residual_scale if cfg.residual else None,
        "trained_with_randomize": randomize,
        "command": command,
        "model": f"{model.relative_to(args.run)} of {args.run.name}",
        "timesteps": steps,  # the saved model's own count (a best model is saved before the run ends)
        "wall_clock_s": round(seconds_at(args.run, steps) or wall_clock(args.run), 1),
        "eval_during_training": eval_history(args.run),
        "machine": {k: versions.get(k) for k in ("platform", "machine", "cpus", "python", "torch", "stable-baselines3", "mujoco")},
        "git_commit": versions.get("git_commit"),
        "git_dirty": versions.get("git_dirty"),
        "hyperparameters": cfg.to_dict(),
        "note": args.note or "",
        "evaluation": m["evaluation"],
        "primary_metric": p,
        "robustness": m["robustness"],
    }
    if seeded:
        card["over_training_seeds"] = seeded
    write_card(out, card, m["episodes"])
    (out / "README.md").write_text(_readme(card, cfg, card["machine"], m["table"], m["suite_text"]))
    print(m["table"])
    print(m["suite_text"])
    print(f"shipped to {out}")
    return 0


EPISODES = "episodes.json"  # beside card.yaml: the card's per-episode results (episode_record)


def write_card(out: Path, card: dict, episodes: dict) -> None:
    """``card.yaml`` and its per-episode results ``episodes.json`` (the training runs' episodes
    taken out of the card's aggregate into it); the card names the file."""
    import json

    record = dict(episodes)
    seeded = card.get("over_training_seeds")
    if seeded and "episodes" in seeded:
        record["training_runs"] = seeded.pop("episodes")
    card["evaluation"]["per_episode"] = EPISODES
    (out / EPISODES).write_text(json.dumps(record, separators=(",", ":")) + "\n")
    (out / "card.yaml").write_text(yaml.safe_dump(card, sort_keys=False))


def retrain(args) -> int:
    """The card's own command run again for ``args.training_seeds`` (:func:`card_recipe` checks it
    still trains the recorded recipe), then the card's seed's run shipped with the card's model
    choice, note and evaluation seeds, every run aggregated (``--training-runs``)."""
    from gaitgym.policies import checked_env_id
    from gaitgym.training.cli import _strip_option
    from gaitgym.training.cli import main as gaitgym

    out = PRETRAINED_DIR / args.retrain
    card = yaml.safe_load((out / "card.yaml").read_text())
    checked_env_id(card.get("env_id"), out / "card.yaml")
    cfg = card_recipe(card)
    seeds = args.training_seeds or list(range(cfg.seed, cfg.seed + 5))
    if cfg.seed not in seeds:
        raise SystemExit(f"--training-seeds must include the card's own seed {cfg.seed} (the run that is shipped), got {seeds}")
    base = _strip_option(shlex.split(card["command"])[1:], "--seed")
    before = set(args.runs.glob("*")) if args.runs.is_dir() else set()
    seed_args = ["--seeds", *map(str, seeds)] if len(seeds) > 1 else ["--seed", str(seeds[0])]
    if gaitgym([*base, *seed_args, "--runs", str(args.runs), "--quiet"]) != 0:
        raise SystemExit("the card's command did not complete for every training seed; nothing was shipped")
    runs = {RunConfig.load(r / "config.yaml").seed: r for r in sorted(set(args.runs.glob("*")) - before) if (r / "config.yaml").is_file()}
    if sorted(runs) != sorted(seeds):
        raise SystemExit(f"expected one new run per training seed {seeds} under {args.runs}, found seeds {sorted(runs)}")
    ship = [str(runs[cfg.seed]), "--model", str(card_model(card)), "--seeds", *map(str, card["evaluation"]["seeds"]),
            "--episodes", str(card["evaluation"]["episodes_per_seed"]), "--note", card.get("note") or ""]  # fmt: skip
    if len(seeds) > 1:
        ship += ["--training-runs", *(str(runs[s]) for s in seeds)]
    return main(ship)


def rescore(args) -> int:
    """A shipped card re-scored on ``args.seeds`` against today's baselines (tuned ones included):
    its evaluation, primary-metric and robustness parts and its README are rewritten; what only the
    training run knew (its checkpoints' curve, other training seeds, wall clock) is kept as it was
    measured, and said so."""
    from gaitgym.policies import checked_env_id

    out = PRETRAINED_DIR / args.rescore
    card = yaml.safe_load((out / "card.yaml").read_text())
    checked_env_id(card.get("env_id"), out / "card.yaml")
    cfg = RunConfig(**card["hyperparameters"])
    m = measure(cfg.env_id, args.seeds, args.episodes, args.draws)
    p, old = m["primary_metric"], card["primary_metric"]
    curve = [list(c) for c in old.get("checkpoints") or []]
    curve_seeds = old.get("checkpoint_seeds", card["evaluation"]["seeds"])
    if curve and curve[0][0] != 0:  # a card shipped before the curve started at step 0: the base alone, on the curve's seeds
        curve = [list(c) for c in start_point(cfg.env_id, cfg.residual, p["name"], curve_seeds)] + curve
    reached = reached_at([c for c in curve if c[0] > 0], p["best_baseline_value"])
    same = reached == old.get("first_reached_best_baseline_at_timesteps")
    p.update({
        "checkpoints": curve,
        "checkpoint_seeds": curve_seeds,
        "first_reached_best_baseline_at_timesteps": reached,
        # the run's clock is not shipped: a new crossing has no wall clock
        "first_reached_best_baseline_after_s": old.get("first_reached_best_baseline_after_s") if same else None,
        "per_training_seed": old.get("per_training_seed", {}),
        "per_training_seed_seeds": old.get("per_training_seed_seeds", card["evaluation"]["seeds"]),
    })  # fmt: skip
    command = f"python tools/ship_pretrained.py --rescore {args.rescore} --seeds {' '.join(map(str, args.seeds))}" + (
        "" if args.draws == RANDOMIZED_EPISODES else f" --draws {args.draws}")
    card.update({"timesteps": saved_timesteps(out / "model.zip"), "evaluation": m["evaluation"], "primary_metric": p,
                 "robustness": m["robustness"], "rescored": {"seeds": list(args.seeds), "episodes_per_seed": args.episodes,
                                                             "command": command}})  # fmt: skip
    if args.note is not None:
        card["note"] = args.note
    if args.training_runs:
        card["over_training_seeds"] = over_training_seeds(cfg, args.training_runs, args.seeds, args.episodes, out, card_model(card))
        command += " --training-runs " + " ".join(str(Path(c).relative_to(ROOT)) for c in _kept(cfg, args.training_runs))
        card["rescored"]["command"] = command
    write_card(out, card, m["episodes"])
    (out / "README.md").write_text(_readme(card, cfg, card["machine"], m["table"], m["suite_text"]))
    print(m["table"])
    print(f"re-scored {out}")
    return 0


def _kept(cfg, runs) -> list[Path]:
    """Where :func:`over_training_seeds` keeps each run (its slim copy under ``training_runs/``)."""
    return [TRAINING_RUNS / cfg.env_id.split("/")[-1] / Path(r).name for r in runs]


# what re-scoring a run needs, beside the model scored, and its logs' scalars (time to threshold: gaitgym.training.threshold)
SLIM = ("config.yaml", "versions.yaml", "status.yaml")


def over_training_seeds(cfg, runs, seeds, episodes: int, out: Path, model="final") -> dict:
    """The recipe over its training seeds (``gaitgym aggregate`` of each run's ``model``, the one the
    card ships): copies each run's :data:`SLIM` files and that model to
    ``training_runs/<EnvName>/<run>/``, writes ``training_seeds.md`` and ``performance_profile.png``
    beside the card and returns its summary."""
    from gaitgym.training.aggregate import aggregate

    runs = [Path(r) for r in runs]
    if len({r.resolve() for r in runs}) < 2:
        raise SystemExit(f"an aggregate over training seeds needs >= 2 runs, got {[str(r) for r in runs]}")
    wanted = recipe(cfg)
    for run in runs:
        other = recipe(RunConfig.load(run / "config.yaml"))
        if other != wanted:
            differ = sorted(k for k, v in other.items() if wanted.get(k) != v)
            raise SystemExit(f"{run} was not trained with the card's recipe: {differ} differ beyond the seed")
    kept = _kept(cfg, runs)
    for run, target in zip(runs, kept):
        if run.resolve() != target.resolve():
            for path in [*(run / name for name in SLIM), _model_path(run, model), *sorted(run.glob("logs/from_*/progress.csv"))]:
                (target / path.relative_to(run)).parent.mkdir(parents=True, exist_ok=True)
                shutil.copy(path, target / path.relative_to(run))
    with tempfile.TemporaryDirectory() as tmp:
        s = aggregate(cfg.env_id, kept, seeds, episodes, model, out=Path(tmp))
        folder = Path(tmp) / cfg.env_id.split("/")[-1]
        text = (folder / "aggregate.md").read_text().replace("`plots/performance_profile.png`", "`performance_profile.png`")
        (out / "training_seeds.md").write_text(text)  # (the profile lies beside the card)
        shutil.copy(folder / "plots" / "performance_profile.png", out / "performance_profile.png")
    runs_arg = " ".join(str(k.relative_to(ROOT)) for k in kept)
    kept_keys = ("seed", "run", "mean", "speed", "events")
    return {"model": model, "runs": [{k: r[k] for k in kept_keys} for r in s["runs"]], "reference": s["reference"],
            "episodes": {r["run"]: [_plain(v) for v in r["episodes"]] for r in s["runs"]},
            "iqm": s["iqm"], "iqm_normalized": s["iqm_normalized"], "mean": s["mean"], "median": s["median"],
            "better_than_reference": s["better_than_reference"],
            "command": f"gaitgym aggregate --env {cfg.env_id} --runs {runs_arg} --seeds {' '.join(map(str, seeds))}"
                       + ("" if episodes == 1 else f" --episodes {episodes}")
                       + ("" if model == "final" else f" --model {model}")}  # fmt: skip


def _model_choice(text: str):
    try:
        return model_choice(text)
    except ValueError as exc:
        raise argparse.ArgumentTypeError(f"--model: {exc}") from None


def _model_path(run: Path, choice) -> Path:
    try:
        return model_file(run, choice)
    except FileNotFoundError as exc:
        raise SystemExit(str(exc)) from None


def card_model(card: dict) -> str | int:
    """The model choice a card shipped (``"best_model.zip of RUN"``: best; a checkpoint: its steps)."""
    name = str(card.get("model", "")).split(" of ", 1)[0]
    found = re.fullmatch(r"(best|final)_model\.zip|checkpoints/model_(\d+)_steps\.zip", name)
    if not found:
        raise SystemExit(f"the card's model {card.get('model')!r} names no best, final or checkpoint model")
    return found[1] or int(found[2])


def card_recipe(card: dict) -> RunConfig:
    """The config the card's ``command`` trains today, refused where it is no longer the recipe the
    card records (``hyperparameters``; :func:`~gaitgym.training.run_config.recipe`)."""
    from gaitgym.training.cli import build_parser, train_config

    words = shlex.split(card["command"])
    if words[:2] != ["gaitgym", "train"]:
        raise SystemExit(f"the card's command is not a `gaitgym train` command: {card['command']!r}")
    args = build_parser().parse_args(words[1:])
    cfg = train_config(args, args.seed)
    recorded = RunConfig(**card["hyperparameters"])
    now, then = recipe(cfg), recipe(recorded)
    if now != then or cfg.seed != recorded.seed:
        differ = sorted(k for k in {*now, *then} if now.get(k) != then.get(k)) + (["seed"] if cfg.seed != recorded.seed else [])
        raise SystemExit(f"the card's command no longer trains the card's recipe: {differ} differ from its hyperparameters")
    return cfg


def _readme(card, cfg, versions, table: str, suite_text: str) -> str:
    p, r = card["primary_metric"], card["robustness"]
    hours = card["wall_clock_s"] / 3600
    base = f", residual on `{cfg.residual}` (correction spans {cfg.residual_scale:g} of the action range)" if cfg.residual else ""
    if cfg.frame_stack > 1 or cfg.past_action:
        seen = [f"its last {cfg.frame_stack} observations"] if cfg.frame_stack > 1 else []
        base += ", seeing " + " and ".join(seen + (["the action before each"] if cfg.past_action else []))
    randomized = ", ".join(f"`{k}` {v}" for k, v in card["trained_with_randomize"].items()) or "none"
    after = p["first_reached_best_baseline_after_s"]
    reached = (
        f"it first reached the best baseline ({p['best_baseline']}) at {p['first_reached_best_baseline_at_timesteps']} steps "
        + (f"({after:.0f} s)" if after is not None else "(its wall clock is the training run's, which is not shipped)")
        if p["first_reached_best_baseline_at_timesteps"] is not None
        else f"no checkpoint reached the best baseline ({p['best_baseline']})"
    )
    seeds = ", ".join(f"seed {s}: {v:.4g}" for s, v in p["per_training_seed"].items())
    ev = card["evaluation"]
    note = card.get("note") or ""
    at = p.get("per_training_seed_seeds")
    seeds_on = f" (scored on seeds {at} when it was shipped)" if at and at != ev["seeds"] else ""
    suite_body = suite_text.split("\n", 1)[1].replace("\n## ", "\n### ")
    return (
        f"# Pretrained {cfg.algo.upper()} policy for {cfg.env_id}\n\n"
        f"- Algorithm: {cfg.algo.upper()}{base}\n"
        f"- Trained with randomization: {randomized}\n"
        f"- Command: `{card['command']}` (hyperparameters: `training/hyperparams/{cfg.algo}.yml`, resolved in `card.yaml`)\n"
        f"- Model: {card['model']}, {card['timesteps']} environment steps, {card['wall_clock_s']:.0f} s ({hours:.2f} h) wall clock\n"
        + _history_line(card["eval_during_training"])
        + f"- Machine: {versions.get('cpus')} CPU cores, {versions.get('platform')}, torch {versions.get('torch')}, "
        f"MuJoCo {versions.get('mujoco')}\n"
        f"- Evaluation: seeds {ev['seeds']}, {ev['episodes_per_seed']} episode(s) each, deterministic actions; "
        f"{interval_note(len(ev['seeds']) * ev['episodes_per_seed'])}\n"
        + (f"- Re-scored against today's baselines: `{card['rescored']['command']}`\n" if card.get("rescored") else "")
        + "\n"
        f"## Primary metric\n\n`{p['name']}` ({p['unit']}): {p['pretrained']:.4g} against the best baseline's "
        f"{p['best_baseline_value']:.4g} "
        f"({p['best_baseline']}), ratio {p['ratio_to_best_baseline']:.3g}.  Along training (every checkpoint at nominal settings, "
        f"`learning_curve.png`): {reached}.  Per training seed: {seeds}{seeds_on}.{_speed_line(p)}\n\n"
        f"On the robustness suite its mean is {r['suite_mean']['pretrained']:.4g} against the best baseline's "
        f"{r['suite_mean'][r['best_baseline']]:.4g} ({r['best_baseline']}), ratio {r['ratio_to_best_baseline']:.3g}.\n\n"
        + _seeds_line(card.get("over_training_seeds"), p)
        + "![learning curve](learning_curve.png)\n\n"
        f"## At nominal settings\n\n{table}\n\n"
        f"## Robustness suite\n{suite_body}\n"
        + (f"{note}\n\n" if note else "")
        + f"Reproduce the tables with `gaitgym compare --env {cfg.env_id} --seeds {' '.join(map(str, ev['seeds']))}` "
        "(add `--suite` for the robustness suite).\n"
    )


def _seeds_line(agg: dict | None, p: dict) -> str:
    """The recipe over its training seeds (``over_training_seeds``), where the card aggregates them."""
    if not agg:
        return ""
    i, z, n, ref = agg["iqm"], agg["iqm_normalized"], len(agg["runs"]), agg["reference"]
    model = agg.get("model", "final")
    which = f"each run's checkpoint at {model} steps" if isinstance(model, int) else f"their {model} models"
    return (f"Over {n} training seeds of the same recipe ({which}, `training_seeds.md`, `performance_profile.png`; "
            f"`{agg['command']}`): IQM {i['value']:.4g} {p['unit']} [{i['low']:.4g}, {i['high']:.4g}], normalized by "
            f"{ref['policy']} ({ref['value']:.4g}) {z['value']:.3g} [{z['low']:.3g}, {z['high']:.3g}] ({interval_words(n, i, z)}); "
            f"{agg['better_than_reference']} of {n} runs beat it.  Per seed: "
            + ", ".join(f"{r['seed']}: {r['mean']:.4g}" for r in agg["runs"]) + ".\n\n")  # fmt: skip


def _speed_line(p: dict) -> str:
    ratio = p.get("speed_ratio_to_best_baseline")
    if ratio is None:
        return ""
    return f"  It walks at {ratio:.2f}x the best baseline's speed (every baseline compared walks within {SPEED_WINDOW}x of its speed)."


def _history_line(history: dict) -> str:
    if not history:
        return ""
    return (f"- Evaluation return during training: best {history['best_return']} at {history['best_at_timesteps']} "
            f"steps, last {history['last_return']} at {history['last_at_timesteps']} steps\n")  # fmt: skip


if __name__ == "__main__":
    main()
