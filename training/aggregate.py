"""Aggregates over training runs: one recipe trained with several seeds, scored as a reviewer would.

A single training seed says little about a recipe: two seeds of one shipped policy differed by
10-50x the width of the intervals printed for either.  :func:`aggregate` scores every run (its
``final`` or ``best`` model, or its checkpoint at a step count) on the same evaluation seeds and reports, after Agarwal et al. 2021
(``rliable``, not re-implemented here):

* every run's own result (mean [interval over its episodes] of the primary metric, its safety
  events) -- nothing is hidden behind an aggregate;
* the interquartile mean (IQM: the 25 % trimmed mean over runs, rliable's) of the primary metric
  and of the *baseline-normalized score* ``reference / metric`` (lower-is-better metrics: > 1 is
  better than the reference baseline), beside the mean and the median, each with a percentile
  interval of a two-level bootstrap (:func:`iqm_interval`): the runs resampled, as rliable's
  stratified bootstrap does, and within each resampled run its evaluation episodes, so that the
  interval holds what other evaluation seeds would move;
* a performance profile: the share of runs whose normalized score exceeds tau (plotted, with
  bootstrap bands), where tau = 1 is the reference baseline's level.

The reference is the best competing baseline on the same evaluation seeds (tuned ones included,
at matched speed on the walkers: ``training/contenders.py``), unless one is named.

No interval over 5 runs holds 95 %: the middle of 5 values lies between the smallest and the
largest only 1 - 2 / 2**5 = 94 % of the time, and a nominal 95 % bootstrap over 5 runs covers about
0.90.  So every interval states the coverage it was measured to have (:func:`iqm_coverage`): the
same interval computed for many sets of runs drawn like these -- run means normal with these runs'
mean and spread, each run's episodes its own deviations resampled -- and the share that held the
true IQM.  Every run is listed beside it.
"""

from __future__ import annotations

import math
import warnings
from contextlib import contextmanager
from pathlib import Path

import numpy as np

__all__ = ["aggregate", "interval_words", "iqm_coverage", "iqm_interval", "model_choice", "model_file", "performance_profile"]

REPS = 2_000  # bootstrap replications: a 2.5 % quantile to +-0.35 % in probability (sqrt(0.025 * 0.975 / 2000))
LEVEL = 0.95  # the bootstrap's nominal level; the coverage it has over few runs is measured (iqm_coverage)
COVERAGE_REPS = 400  # simulated sets of runs per measured coverage: binomial standard error near 0.9, 0.015


def _rliable():
    try:
        from rliable import library, metrics
    except ImportError as exc:
        raise ValueError("aggregating training runs needs rliable: pip install 'gaitgym[train]'") from exc
    return library, metrics


@contextmanager
def _seeded(seed: int):
    """rliable's bootstrap seeded: its stratified resampling draws its indices from NumPy's global
    generator (``np.random.choice``; the ``random_state`` it hands to arch seeds nothing it uses), so
    that generator is seeded here and given back as it was. Also silences arch's warning that it
    will want a Generator for the ``random_state`` it is handed."""
    saved = np.random.get_state()  # noqa: NPY002 (the legacy global generator is the one rliable draws from)
    np.random.seed(seed)  # noqa: NPY002
    try:
        with warnings.catch_warnings():
            warnings.filterwarnings("ignore", "random_state is deprecated", FutureWarning)
            yield np.random.RandomState(seed)
    finally:
        np.random.set_state(saved)  # noqa: NPY002


def _iqm(x: np.ndarray) -> np.ndarray:
    """rliable's IQM (the 25 % trimmed mean) of each row."""
    _, metrics = _rliable()
    return np.array([metrics.aggregate_iqm(row) for row in np.atleast_2d(x)])


def _episodes(runs) -> np.ndarray:
    """(runs, episodes) from one score per run (``(R,)``: no episodes to resample) or each run's episodes."""
    x = np.asarray(runs, dtype=float)
    x = x[:, None] if x.ndim == 1 else x
    if x.ndim != 2 or len(x) < 2 or not np.isfinite(x).all():
        raise ValueError(f"an IQM over runs needs >= 2 runs of finite scores, got shape {np.shape(runs)}")
    return x


def iqm_interval(runs, transform=None, seed: int = 0, level: float = LEVEL) -> tuple[float, float, float]:
    """(IQM, low, high) over runs: the IQM of the runs' means (of ``transform`` of each run's mean,
    e.g. a normalized score) and the percentile interval of a two-level bootstrap.

    ``runs``: one score per run, or ``(runs, episodes)``, each run's evaluation episodes.  Each of
    ``REPS`` replications resamples the runs (with replacement, as rliable's stratified bootstrap
    over one task) and then each resampled run's episodes, so that the interval carries the
    evaluation episodes' variance; with one score per run it resamples the runs only."""
    x = _episodes(runs)
    f = (lambda m: m) if transform is None else transform
    rng = np.random.default_rng(seed)
    r, n = x.shape
    pick = rng.integers(0, r, (REPS, r))
    means = x[pick[..., None], rng.integers(0, n, (REPS, r, n))].mean(axis=-1)  # (REPS, runs)
    alpha = (1.0 - level) / 2.0
    low, high = np.quantile(_iqm_rows(f(means)), [alpha, 1.0 - alpha])
    return float(_iqm(f(x.mean(axis=1)))[0]), float(low), float(high)


def _iqm_rows(x: np.ndarray) -> np.ndarray:
    """The 25 % trimmed mean of each row (scipy's, which rliable's IQM is), vectorized over rows."""
    from scipy import stats

    return stats.trim_mean(x, 0.25, axis=1)


def iqm_coverage(runs, transform=None, reps: int = COVERAGE_REPS, seed: int = 1) -> float:
    """The share of ``reps`` sets of runs drawn like ``runs`` whose :func:`iqm_interval` holds the
    true IQM: as many runs, their means normal with ``runs``' mean and spread, each with as many
    episodes as ``runs`` have, its deviations from its mean drawn from ``runs``' own (pooled); the
    true IQM is that of ``transform`` of the normal run means (a large sample's)."""
    x = _episodes(runs)
    f = (lambda m: m) if transform is None else transform
    r, n = x.shape
    rng = np.random.default_rng(seed)
    centre, spread = float(x.mean(axis=1).mean()), float(x.mean(axis=1).std(ddof=1))
    deviations = (x - x.mean(axis=1, keepdims=True)).ravel()
    truth = float(_iqm_rows(f(rng.normal(centre, spread, (1, 200_000))))[0])
    hits = 0
    for k in range(reps):
        means = rng.normal(centre, spread, r)
        drawn = means[:, None] + (rng.choice(deviations, (r, n)) if n > 1 else 0.0)
        _, low, high = iqm_interval(drawn, transform, seed=seed + k)
        hits += low <= truth <= high
    return hits / reps


def performance_profile(normalized: np.ndarray, taus: np.ndarray, seed: int = 0):
    """(share of runs with normalized score > tau, its 95 % bootstrap band) over ``taus`` (rliable)."""
    library, _ = _rliable()
    taus = np.asarray(taus, dtype=float)
    # rliable's create_performance_profile, with its bootstrap seeded (``_seeded``)
    share = lambda x: np.mean(x.reshape(-1)[:, None] > taus[None, :], axis=0)  # noqa: E731
    with _seeded(seed) as state:
        profile, band = library.get_interval_estimates({"runs": np.asarray(normalized, float).reshape(-1, 1)}, share, reps=REPS,
                                                       random_state=state)  # fmt: skip
    return profile["runs"], band["runs"]


def model_choice(text) -> str | int:
    """Which model of a run: ``"best"`` (EvalCallback's), ``"final"``, or a checkpoint's step count."""
    if text in ("best", "final"):
        return text
    if isinstance(text, int) or (isinstance(text, str) and text.isdigit()):
        return int(text)
    raise ValueError(f"a run's model is best, final or a checkpoint's step count, got {text!r}")


def model_file(run: Path, choice) -> Path:
    """The file of ``run``'s model ``choice`` (:func:`model_choice`); a missing one is an error
    naming what the run has."""
    choice = model_choice(choice)
    run = Path(run)
    if isinstance(choice, int):
        path = run / "checkpoints" / f"model_{choice}_steps.zip"
        if not path.is_file():
            steps = sorted(int(p.stem.split("_")[1]) for p in (run / "checkpoints").glob("model_*_steps.zip"))
            raise FileNotFoundError(f"run {run} has no checkpoint at {choice} steps; it has {steps}")
        return path
    path = run / f"{choice}_model.zip"
    if not path.is_file():
        raise FileNotFoundError(f"run {run} has no {path.name}")
    return path


def _run_seed(run: Path):
    from gaitgym.training.run_config import RunConfig

    try:
        return RunConfig.load(run / "config.yaml").seed
    except (OSError, ValueError):
        return None


def aggregate(env_id: str, runs, seeds, episodes: int = 1, model: str | int = "final", reference: str | None = None,
              out: Path = Path("results"), trust: bool = False, progress=None) -> dict:  # fmt: skip
    """Score each run directory of ``runs`` and aggregate them (module docstring); writes
    ``<out>/<EnvName>/aggregate.md`` and ``plots/performance_profile.png`` and returns the numbers."""
    import gymnasium as gym

    from gaitgym.policies import canonical_id, competing_baselines
    from gaitgym.training.contenders import best_baseline
    from gaitgym.training.evaluate import evaluate, format_cell, metric_bounds, metric_units, summarize
    from gaitgym.training.safety import count_events, events_of

    model = model_choice(model)
    runs = [Path(r) for r in runs]
    if len(runs) < 2:
        raise ValueError(f"an aggregate over training runs needs at least two runs, got {len(runs)}")
    models = [model_file(run, model) for run in runs]
    env_id = canonical_id(env_id)
    env = gym.make(env_id)
    u = env.unwrapped
    metric, units, events, speed_metric = u.primary_metric, metric_units(env), events_of(env), getattr(u, "speed_metric", None)
    bounds = metric_bounds(env)
    per_run = []
    for run, path in zip(runs, models):
        results = evaluate(env_id, [str(path)], seeds, episodes, record=False, trust=trust, progress=progress)
        row = next(r for r in summarize(results, units, bounds) if r.metric == metric)
        speed = float(np.mean([r.metrics[speed_metric] for r in results])) if speed_metric else None
        per_run.append({"run": run.name, "seed": _run_seed(run), "mean": row.mean, "cell": format_cell(row), "n": row.n, "speed": speed,
                        "events": {k: list(v) for k, v in count_events(results, events)[results[0].policy].items()},
                        "episodes": [r.metrics[metric] for r in results]})  # fmt: skip
    values = np.array([r["mean"] for r in per_run])
    scores = np.array([r["episodes"] for r in per_run], dtype=float)  # (runs, episodes)
    if reference is None:  # the best competing baseline, at the runs' median speed on the walkers
        baselines = competing_baselines(env_id)
        scored = summarize(evaluate(env_id, baselines, seeds, episodes, record=False, progress=progress), units, bounds)
        means = {r.policy: r.mean for r in scored if r.metric == metric}
        speeds = {r.policy: r.mean for r in scored if r.metric == speed_metric} if speed_metric else None
        if speeds is not None:
            speeds["runs"] = float(np.median([r["speed"] for r in per_run]))
        reference = best_baseline(means, baselines, speeds, learned="runs")
        if reference is None:
            raise ValueError(f"no competing baseline of {env_id} walks at the runs' speed: name one (--reference) or tune one")
        reference_value = means[reference]
    else:
        results = evaluate(env_id, [reference], seeds, episodes, record=False, trust=trust, progress=progress)
        reference_value = float(np.mean([r.metrics[metric] for r in results]))
    if not (math.isfinite(reference_value) and reference_value > 0):
        raise ValueError(f"the reference {reference}'s {metric} is {reference_value}: a normalized score needs a positive one")
    normalized = reference_value / values
    score = lambda m: reference_value / m  # noqa: E731 (the normalized score of a run's mean)
    summary = {
        "env_id": env_id,
        "metric": metric,
        "unit": units.get(metric, ""),
        "model": model,
        "evaluation": {"seeds": list(seeds), "episodes_per_seed": episodes},
        "reference": {"policy": reference, "value": reference_value},
        "runs": per_run,
        "iqm": {**dict(zip(("value", "low", "high"), iqm_interval(scores))), "coverage": iqm_coverage(scores)},
        "iqm_normalized": {**dict(zip(("value", "low", "high"), iqm_interval(scores, score))), "coverage": iqm_coverage(scores, score)},
        "mean": float(values.mean()),
        "median": float(np.median(values)),
        "better_than_reference": int(np.sum(values < reference_value)),
    }
    folder = Path(out) / env_id.split("/")[-1]
    _plot_profile(normalized, reference, folder / "plots" / "performance_profile.png", env_id)
    (folder / "aggregate.md").write_text(markdown(summary))
    env.close()
    return summary


def markdown(s: dict) -> str:
    """The aggregate as a Markdown page: every run, then the IQM, mean and median."""
    n, unit, e = len(s["runs"]), s["unit"], s["evaluation"]
    speed = any(r["speed"] is not None for r in s["runs"])
    head = "| training seed | run | " + f"{s['metric']} ({unit}), mean [95 % interval] | normalized score | " + (
        "mean_speed | " if speed else "") + "safety events |"  # fmt: skip
    lines = [head, "|" + "---|" * (head.count("|") - 1)]
    for r in s["runs"]:
        happened = ", ".join(f"{k} {a}/{b}" for k, (a, b) in r["events"].items() if a) or "none"
        lines.append(f"| {r['seed']} | {r['run']} | {r['cell']} | {s['reference']['value'] / r['mean']:.3g} | "
                     + (f"{r['speed']:.3g} | " if speed else "") + f"{happened} |")  # fmt: skip
    i, z = s["iqm"], s["iqm_normalized"]
    return (
        f"# {s['env_id']}: {n} training runs\n\n"
        f"Each run's {_model_words(s['model'])} scored on seeds {e['seeds']} ({e['episodes_per_seed']} episode(s) each, deterministic "
        f"actions); normalized score = {s['reference']['policy']}'s {s['metric']} ({s['reference']['value']:.4g} {unit}, the "
        f"reference) / the run's (> 1: better than the reference).\n\n" + "\n".join(lines) + "\n\n"
        f"Over the n = {n} runs: IQM {i['value']:.4g} {unit} [{i['low']:.4g}, {i['high']:.4g}], normalized {z['value']:.3g} "
        f"[{z['low']:.3g}, {z['high']:.3g}]: {interval_words(n, i, z)}; mean {s['mean']:.4g}, median {s['median']:.4g}; "
        f"{s['better_than_reference']} of {n} runs beat the reference.  Performance profile: `plots/performance_profile.png`.\n"
    )


def interval_words(n: int, *intervals: dict) -> str:
    """What an IQM interval is and the coverage it was measured to have (:func:`iqm_coverage`)."""
    covered = " and ".join(f"{c['coverage']:.2f}" for c in intervals if c.get("coverage") is not None)
    measured = (f"covering the true IQM {covered} of the time when {n} runs are drawn like these (measured by simulation)"
                if covered else "its coverage over so few runs not measured: conditional on these evaluation episodes")  # fmt: skip
    return (f"percentile intervals of a bootstrap over the runs and their evaluation episodes, nominal {LEVEL * 100:.0f} %, "
            f"{measured}")


def _model_words(model) -> str:
    return f"checkpoint at {model} steps" if isinstance(model, int) else f"{model} model"


def _plot_profile(normalized: np.ndarray, reference: str, path: Path, env_id: str) -> None:
    import matplotlib.pyplot as plt

    from gaitgym.training.plots import save_figure

    taus = np.linspace(0.0, max(2.0, 1.1 * float(np.max(normalized))), 101)
    profile, band = performance_profile(normalized, taus)
    fig, ax = plt.subplots(figsize=(6, 3.8))
    ax.plot(taus, profile, label=f"{len(normalized)} training runs")
    ax.fill_between(taus, band[0], band[1], alpha=0.2)
    ax.axvline(1.0, color="0.4", linestyle="--", linewidth=1, label=f"reference: {reference}")
    ax.set(xlabel="normalized score tau (reference / run's primary metric)", ylabel="share of runs with score > tau", ylim=(-0.02, 1.02))
    ax.set_title(f"{env_id}: performance profile", fontsize=10)
    save_figure(fig, path, legend_size=8)
