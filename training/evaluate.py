"""Evaluation and comparison: one loop scores baselines and learned policies alike.

Each policy runs ``episodes`` episodes for every seed in ``seeds`` (the first reset of a seed is
seeded, later ones continue its random stream), with deterministic actions.  Where the env has a
batched form every seed's episodes run as one simulation of a batch (:mod:`gaitgym.training.batched`:
the same episodes, stepped together); CompassGait-v0 runs them one by one.  Per episode the env's
published ``episode_metrics`` are computed from ``info``; the summary gives the mean and a 95 %
bootstrap-t interval of the mean over the n episodes, within the range the metric can take
(:mod:`gaitgym.training.intervals`: its coverage is measured on the envs' own episodes).  Fewer
than ``MIN_EPISODES`` (10) episodes allow no interval that holds its level: the tables print the
mean and say so.  ``eval`` and ``compare`` score 20 episodes by default.
"""

from __future__ import annotations

import csv
import glob
import math
from dataclasses import dataclass, field
from pathlib import Path

import gymnasium as gym
import numpy as np

import gaitgym  # noqa: F401  (registers the ids)
from gaitgym.policies import canonical_id, interface_kwargs, interface_mismatch, make_policy, model_path, plain_value
from gaitgym.policies.sb3 import training_record
from gaitgym.training.intervals import LEVEL, MIN_EPISODES, mean_interval

__all__ = [
    "EpisodeResult",
    "Summary",
    "check_policies",
    "count_episodes",
    "describe_settings",
    "evaluate",
    "format_cell",
    "interval_note",
    "mean_interval",
    "metric_bounds",
    "metric_units",
    "policy_label",
    "summarize",
    "write_csv",
    "write_markdown",
]


@dataclass
class EpisodeResult:
    policy: str
    seed: int
    episode: int
    metrics: dict[str, float]
    trace: dict[str, np.ndarray] | None = field(default=None, repr=False)
    env_kwargs: dict = field(default_factory=dict, repr=False)  # the env settings the episode was scored with


@dataclass(frozen=True)
class Summary:
    policy: str
    metric: str
    unit: str
    mean: float
    ci_low: float
    ci_high: float
    n: int


def metric_units(env) -> dict[str, str]:
    """Unit of every reported metric of an env (its episode metrics plus return/steps/unstable)."""
    units = {m.name: m.unit for m in env.unwrapped.episode_metrics}
    units.update({"return": "1", "steps": "1", "unstable": "1", "terminated": "1"})
    return units


def metric_bounds(env) -> dict[str, tuple[float, float]]:
    """The range every reported metric can take (:attr:`~gaitgym.envs.core.metrics.EpisodeMetric.limits`):
    the intervals of its mean are cut to it."""
    bounds = {m.name: m.limits for m in env.unwrapped.episode_metrics}
    bounds.update({"return": (-math.inf, math.inf), "steps": (0.0, math.inf), "unstable": (0.0, 1.0), "terminated": (0.0, 1.0)})
    return bounds


def run_episode(env, policy, seed: int | None, record: bool = False) -> tuple[dict[str, float], dict | None]:
    """One episode; returns the episode metrics and (optionally) the per-step trace."""
    u = env.unwrapped
    policy.reset(seed)
    obs, info = env.reset(seed=seed)
    keys = {k for m in u.episode_metrics for k in m.inputs} | {k for k, _ in u.effort_signals}
    values = {k: [] for k in keys}
    observations, rewards, unstable, terminated = [obs], [], False, False
    done = False
    while not done:
        action, _ = policy.predict(obs, deterministic=True)
        obs, reward, terminated, truncated, info = env.step(action)
        done = terminated or truncated
        rewards.append(reward)
        unstable |= bool(info.get("sim_unstable", False))
        for k in keys:
            values[k].append(info[k])
        if record:
            observations.append(obs)
    metrics = {m.name: m(values if callable(m.reduce) else values[m.key]) for m in u.episode_metrics}
    metrics.update({"return": float(np.sum(rewards)), "steps": float(len(rewards)), "unstable": float(unstable),
                    "terminated": float(terminated)})  # fmt: skip
    trace = None
    if record:
        trace = {"time": np.arange(len(observations)) * u.dt, "obs": np.array(observations)}
        trace.update({k: np.array(v) for k, v in values.items()})
    return metrics, trace


def policy_label(spec) -> str:
    """Short name of a policy spec: the baseline name, or the run / model name of a path.

    A glob (``runs/X__sac__*``) names a group of runs, e.g. several seeds, pooled as one policy.
    """
    if _is_glob(spec):
        part = next(p for p in Path(str(spec)).parts if _is_glob(p))
        return part.replace("*", "").replace("?", "").strip("_-") or str(spec)
    path = Path(str(spec))
    if path.suffix in (".yaml", ".yml"):  # a tuned baseline's record
        return f"{path.stem}_tuned"
    if path.suffix == ".zip":
        if path.stem == "final_model":
            return f"{path.parent.name}/final"
        return path.parent.name if path.stem in ("best_model", "model") else path.stem
    return path.name if path.is_dir() else str(spec)


def policy_env_kwargs(spec, env_id: str, env_kwargs: dict | None = None, trained: bool = False) -> dict:
    """``env_kwargs`` plus the arguments a trained policy needs (its action mode, ...); an explicit
    argument that contradicts the policy's training is an error.  ``trained=True`` starts an
    rl-baselines3-zoo run from the env arguments it was trained with (its ``args.yml`` and
    ``config.yml`` ``env_kwargs``, as rl-zoo's ``enjoy`` does), which ``env_kwargs`` then override;
    gaitgym's own runs are scored in the env's defaults either way (their training settings, such as
    randomized episodes or reward shaping, are not the conditions a comparison scores)."""
    env_kwargs = dict(env_kwargs or {})
    needed = interface_kwargs(str(spec), env_id)
    clash = interface_mismatch(needed, env_kwargs)
    if clash:
        detail = ", ".join(f"{k}={given!r} (trained with {v!r})" for k, (given, v) in clash.items())
        raise ValueError(f"policy {spec} cannot run with {detail}")
    path = model_path(str(spec), env_id) if trained else None
    record = training_record(path) if path is not None else None
    base = dict(record.env_kwargs) if record is not None and record.source == "rl-zoo" else {}
    return base | env_kwargs | needed


def _non_default(settings: dict, env) -> dict:
    """The env arguments among ``settings`` whose values differ from the env's defaults."""
    from gaitgym.envs.core.config import as_dict

    config = getattr(env.unwrapped, "config", None)
    if config is None:
        return dict(settings)
    defaults = as_dict(type(config)())
    return {k: v for k, v in settings.items() if k not in defaults or plain_value(v) != plain_value(defaults[k])}


def describe_settings(results: list[EpisodeResult]) -> str:
    """Which env settings each policy was scored with (every table says it)."""
    by_policy: dict[str, dict] = {}
    for r in results:
        by_policy.setdefault(r.policy, r.env_kwargs)
    shown = {p: ", ".join(f"{k}={v!r}" for k, v in sorted(kw.items())) or "defaults" for p, kw in by_policy.items()}
    if len(set(shown.values())) == 1:
        return f"Env settings scored: {next(iter(shown.values()))}."
    return "Env settings scored: " + "; ".join(f"{p}: {text}" for p, text in shown.items()) + "."


def evaluate(
    env_id: str,
    policies,
    seeds=(0,),
    episodes: int = 1,
    env_kwargs: dict | None = None,
    record: bool = True,
    progress=None,
    trust: bool = False,
    trained_settings: bool = False,
    batched: bool | None = None,
) -> list[EpisodeResult]:
    """Score each policy spec (baseline name, run dir, ``.zip``) on the same seeds.

    ``batched``: every seed one simulation of a batch (:mod:`gaitgym.training.batched`); None
    (the default) where the env has a batched form, False one episode after another.

    ``trust=True`` allows loading models or statistics that can only be unpickled (which runs
    their code): only for files from a trusted source (:mod:`gaitgym.policies.sb3`).
    ``trained_settings=True`` scores an rl-zoo run in the env settings it was trained with
    (:func:`policy_env_kwargs`); by default every policy meets the same env."""
    seeds = list(seeds)
    if not seeds or any(isinstance(s, bool) or not isinstance(s, (int, np.integer)) or s < 0 for s in seeds):
        raise ValueError(f"seeds must be one or more non-negative integers, got {seeds!r}")
    repeated = sorted({int(s) for s in seeds if seeds.count(s) > 1})
    if repeated:  # the same episodes pooled again would narrow every interval for nothing
        raise ValueError(f"seeds must be distinct: {repeated} repeat (more episodes per seed: --episodes)")
    if isinstance(episodes, bool) or not isinstance(episodes, (int, np.integer)) or episodes < 1:
        raise ValueError(f"episodes must be a positive integer (episodes per seed), got {episodes!r}")
    labels: dict[str, str] = {}
    for spec in policies:  # one label per policy: two specs under one name would be pooled silently
        other = labels.setdefault(policy_label(spec), str(spec))
        if other == str(spec) and list(map(str, policies)).count(str(spec)) > 1:
            raise ValueError(f"policy {str(spec)!r} is named twice: its episodes would be pooled twice under one name")
        if other != str(spec):
            raise ValueError(f"policies {other!r} and {str(spec)!r} would both be reported as {policy_label(spec)!r}: pass one of them")
    from gaitgym.training.batched import has_batch, run_batch

    use_batch = has_batch(env_id) if batched is None else bool(batched)
    results = []
    for spec in policies:
        name = policy_label(spec)
        for m, member in enumerate(_expand(spec)):
            made_with = policy_env_kwargs(member, env_id, env_kwargs, trained_settings)
            env = gym.make(env_id, **made_with)
            policy = make_policy(member, env, env_id, trust=trust)
            settings = _non_default(made_with, env)
            if use_batch:
                scored, trace = run_batch(env_id, made_with, policy, seeds, episodes, record and m == 0)
                for j, (seed, episode, metrics) in enumerate(scored):
                    results.append(EpisodeResult(name, seed, episode, metrics, trace if j == 0 else None, settings))
                    if progress is not None:
                        progress(name, seed, episode)
                env.close()
                continue
            for i, seed in enumerate(seeds):
                for episode in range(episodes):
                    first = m == 0 and i == 0 and episode == 0  # the trace of the first episode is kept for plots
                    metrics, trace = run_episode(env, policy, seed if episode == 0 else None, record and first)
                    results.append(EpisodeResult(name, int(seed), episode, metrics, trace, settings))
                    if progress is not None:
                        progress(name, seed, episode)
            env.close()
    return results


def count_episodes(policies, seeds, episodes: int) -> int:
    """How many episodes :func:`evaluate` runs (a glob counts its matches)."""
    return sum(len(_expand(spec)) for spec in policies) * len(seeds) * episodes


def _is_glob(spec) -> bool:
    return any(c in str(spec) for c in "*?[")


def check_policies(policies, env_id: str) -> None:
    """Refuse an unknown policy name or a missing file now, before any episode (globs expanded)."""
    for spec in policies:
        for member in _expand(spec):
            model_path(member, env_id)


def _expand(spec) -> list[str]:
    """A glob becomes its sorted matches (it must match something); anything else stays itself."""
    if not _is_glob(spec):
        return [str(spec)]
    matches = sorted(glob.glob(str(spec)))
    if not matches:
        raise FileNotFoundError(f"no run directory or model matches {spec!r}")
    return matches


def format_cell(r: Summary) -> str:
    """``mean [low, high]``, or the mean alone where its episodes allow no interval (too few)."""
    if math.isnan(r.ci_low) or math.isnan(r.ci_high):
        return _fmt(r.mean)
    return f"{_fmt(r.mean)} [{_fmt(r.ci_low)}, {_fmt(r.ci_high)}]"


def interval_note(n: int, min_n: int = MIN_EPISODES) -> str:
    """What a table's ``mean [low, high]`` cells are, at ``n`` episodes per cell (``min_n``: the
    fewest that get an interval; a randomized condition's, :data:`~gaitgym.training.intervals.RANDOMIZED_EPISODES`)."""
    if n < min_n:
        return (f"the mean over the n = {n} episodes (no interval: fewer than {min_n} episodes allow none that holds "
                f"{LEVEL * 100:.0f} % on the envs' skewed episodes)")  # fmt: skip
    return f"mean [{LEVEL * 100:.0f} % bootstrap-t interval of the mean over the n = {n} episodes, within the metric's range]"


def summarize(results: list[EpisodeResult], units: dict[str, str], bounds: dict[str, tuple[float, float]] | None = None,
              min_n: int = MIN_EPISODES) -> list[Summary]:  # fmt: skip
    """Per policy and metric: the mean over its episodes and its interval (:func:`mean_interval`,
    cut to ``bounds[metric]`` where given: :func:`metric_bounds`; none over fewer than ``min_n``)."""
    rows = []
    bounds = bounds or {}
    for policy in dict.fromkeys(r.policy for r in results):
        mine = [r for r in results if r.policy == policy]
        for metric in mine[0].metrics:
            values = [r.metrics[metric] for r in mine]
            low, high = mean_interval(values, bounds=bounds.get(metric, (-math.inf, math.inf)), min_n=min_n)
            rows.append(Summary(policy, metric, units.get(metric, ""), float(np.nanmean(values)), low, high, len(values)))
    return rows


def _fmt(x: float) -> str:
    if not math.isfinite(x):
        return "nan"
    a = abs(x)
    return f"{x:.3g}" if a < 1e3 else f"{x:.0f}"


def markdown_table(rows: list[Summary], metrics: list[str] | None = None) -> str:
    """Policies as rows, metrics as columns: ``mean [95 % interval]`` (:func:`format_cell`)."""
    metrics = metrics or list(dict.fromkeys(r.metric for r in rows if r.metric not in ("steps", "unstable", "terminated")))
    units = {r.metric: r.unit for r in rows}
    header = "| policy | " + " | ".join(f"{m} ({units[m]})" for m in metrics) + " |"
    lines = [header, "|" + "---|" * (len(metrics) + 1)]
    by = {(r.policy, r.metric): r for r in rows}
    for policy in dict.fromkeys(r.policy for r in rows):
        cells = []
        for m in metrics:
            r = by.get((policy, m))
            cells.append("" if r is None else format_cell(r))
        lines.append(f"| {policy} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def write_markdown(
    path: Path, env_id: str, rows: list[Summary], seeds, episodes: int, settings: str = "Env settings scored: defaults.", events: str = ""
) -> str:
    """``rows`` as a Markdown page with its n, seeds and the env settings scored (``describe_settings``),
    then ``events`` (the safety events' table, :func:`gaitgym.training.safety.events_table`)."""
    n = len(seeds) * episodes
    text = (
        f"# {canonical_id(env_id)}: policy comparison\n\n"
        f"{n} episodes per policy (seeds {list(seeds)}, {episodes} per seed), deterministic actions; "
        f"{interval_note(n)}.\n{settings}\n\n{markdown_table(rows)}\n"
    ) + (f"\n{events}\n" if events else "")
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text)
    return text


def write_csv(path: Path, rows: list[Summary]) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    with path.open("w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["policy", "metric", "unit", "mean", "ci_low", "ci_high", "n"])
        for r in rows:
            w.writerow([r.policy, r.metric, r.unit, r.mean, r.ci_low, r.ci_high, r.n])
