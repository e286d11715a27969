"""Robustness comparisons: every policy scored where the simulated device is not its model.

A variation is a per-episode draw (``randomize``), so the env's nominal config -- what classical
controllers read -- stays the default while the episodes run elsewhere:

* :func:`vary` scores each policy with ``field`` fixed at each of ``values`` (a one-value draw);
* :func:`randomized` scores each policy over episodes drawn from a ``randomize`` spec.

Each env declares its ``primary_metric`` (lower is better) and its default ``robustness_suite``
(the variations that matter for that device); :func:`run_suite` runs it and writes
``robustness.md`` -- per policy at nominal, at each varied value (the nominal one is not a
mismatch: it is dropped) and under the randomized draws (at least 200, compared pair by pair): the primary metric's mean [interval],
its median and worst episode and the env's safety events (a fall, a belt slip, a scuff), then each
policy's mean, median and worst condition -- the full tables and a plot of the primary metric
against the varied value.
"""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np

from gaitgym.training.evaluate import (
    EpisodeResult,
    Summary,
    _fmt,
    evaluate,
    format_cell,
    interval_note,
    markdown_table,
    metric_bounds,
    metric_units,
    summarize,
)
from gaitgym.training.intervals import MIN_EPISODES, RANDOMIZED_EPISODES, mean_interval
from gaitgym.training.safety import count_events, events_cell, events_of, events_table

__all__ = [
    "events_by_condition",
    "mismatched_values",
    "parse_randomize_args",
    "parse_vary_args",
    "primary_table",
    "randomized",
    "randomized_seeds",
    "run_suite",
    "spread_table",
    "suite_means",
    "vary",
]


def _merge(env_kwargs: dict | None, randomize: dict) -> dict:
    kw = dict(env_kwargs or {})
    kw["randomize"] = {**(kw.get("randomize") or {}), **randomize}
    return kw


def vary(env_id, policies, field: str, values, seeds, episodes=1, env_kwargs=None, trust=False, progress=None):
    """[(value, results)] with ``field`` drawn as exactly ``value`` in every episode."""
    return [
        (value, evaluate(env_id, policies, seeds, episodes, _merge(env_kwargs, {field: {"choice": [value]}}), record=False,
                         progress=progress, trust=trust))
        for value in values
    ]  # fmt: skip


def randomized_seeds(seeds, episodes: int = 1, draws: int = RANDOMIZED_EPISODES) -> list[int]:
    """The seeds of a randomized condition: ``seeds`` and the next ones after the largest, until
    their episodes make at least ``draws`` draws (the mean of a heavy-tailed condition is unstable
    over fewer).  More seeds rather than more episodes per seed: each seed's episodes run in turn,
    the seeds side by side in one batch."""
    seeds = [int(s) for s in seeds]
    more = max(0, -(-int(draws) // int(episodes)) - len(seeds))
    return seeds + list(range(max(seeds) + 1, max(seeds) + 1 + more))


def randomized(env_id, policies, spec: dict, seeds, episodes=1, env_kwargs=None, trust=False, progress=None):
    """Results over episodes drawn from the ``randomize`` ``spec`` (each seed's episodes continue
    its generator: distinct draws, the same for every policy)."""
    return evaluate(env_id, policies, seeds, episodes, _merge(env_kwargs, spec), record=False, progress=progress, trust=trust)


def paired_table(results: list[EpisodeResult], metric: str, unit: str = "", min_n: int = RANDOMIZED_EPISODES, events=()) -> str:
    """Each policy against the condition's best on the same episodes: the mean of the per-episode
    differences [interval], and in how many episodes it did worse -- the comparison that one hard
    draw shared by every policy cannot move.  The best is the lowest mean among the policies none
    of whose episodes had a safety event (of ``events``): a walker that falls, or a zero torque,
    scores a cost it did not earn (the lowest mean of all where every policy had one)."""
    by: dict[str, dict[tuple, float]] = {}
    for r in results:
        by.setdefault(r.policy, {})[(r.seed, r.episode)] = r.metrics[metric]
    means = {p: float(np.nanmean(list(v.values()))) for p, v in by.items()}
    counts = count_events(results, events)
    clean = [p for p in by if not any(k for k, _ in counts.get(p, {}).values())]
    best = min(clean or by, key=lambda p: (np.isnan(means[p]), means[p]))
    keys = list(by[best])
    lines = [f"| policy | minus {best} ({unit}) | worse in |".replace(" ()", ""), "|---|---|---|"]
    n = 0
    for policy, values in by.items():
        if policy == best:
            continue
        d = np.array([values[k] - by[best][k] for k in keys if k in values], dtype=float)
        n = len(d)
        low, high = mean_interval(d, min_n=min_n)
        cell = _fmt(float(np.nanmean(d))) + ("" if np.isnan(low) else f" [{_fmt(low)}, {_fmt(high)}]")
        lines.append(f"| {policy} | {cell} | {int(np.sum(d > 0))}/{len(d)} |")
    which = "the best" if not events else "the best without a safety event" if clean else "the best (each had a safety event)"
    return (f"{metric}, paired on the same episodes: each policy minus {which} ({best}), {interval_note(n, min_n)}; "
            f"the episodes in which it was worse:\n\n" + "\n".join(lines))


def _cell(r: Summary | None) -> str:
    return "" if r is None else format_cell(r)


def _policies(columns) -> list[str]:
    return list(dict.fromkeys(r.policy for _, rows in columns for r in rows))


def primary_table(columns: list[tuple[str, list[Summary]]], metric: str) -> str:
    """Policies as rows, one column per condition: the primary metric's mean [95 % interval]."""
    unit = next((r.unit for _, rows in columns for r in rows if r.metric == metric), "")
    lines = ["| policy | " + " | ".join(label for label, _ in columns) + " |", "|" + "---|" * (len(columns) + 1)]
    for policy in _policies(columns):
        cells = [_cell(next((r for r in rows if r.policy == policy and r.metric == metric), None)) for _, rows in columns]
        lines.append(f"| {policy} | " + " | ".join(cells) + " |")
    alone = any(np.isnan(r.ci_low) for _, rows in columns for r in rows if r.metric == metric)
    note = "; a mean alone where its condition had too few episodes for one" if alone else ""
    return f"{metric} ({unit}), mean [95 % interval]{note}:\n\n" + "\n".join(lines)


def _episodes(results: list[EpisodeResult], policy: str, metric: str) -> np.ndarray:
    return np.array([r.metrics[metric] for r in results if r.policy == policy], dtype=float)


def spread_table(columns: list[tuple[str, list[EpisodeResult]]], metric: str) -> str:
    """Policies as rows, one column per condition: the median and the worst (largest) episode of
    the primary metric -- a mean can hide a few failed episodes, these cannot."""
    lines = ["| policy | " + " | ".join(label for label, _ in columns) + " |", "|" + "---|" * (len(columns) + 1)]
    for policy in list(dict.fromkeys(r.policy for _, res in columns for r in res)):
        cells = []
        for _, res in columns:
            v = _episodes(res, policy, metric)
            cells.append(f"{_fmt(float(np.nanmedian(v)))} / {_fmt(float(np.nanmax(v)))}" if v.size else "")
        lines.append(f"| {policy} | " + " | ".join(cells) + " |")
    return f"{metric}, median / worst episode:\n\n" + "\n".join(lines)


def events_by_condition(columns: list[tuple[str, list[EpisodeResult]]], events) -> str:
    """Policies as rows, one column per condition: the safety events that happened (k/n episodes)."""
    lines = ["| policy | " + " | ".join(label for label, _ in columns) + " |", "|" + "---|" * (len(columns) + 1)]
    counts = [count_events(res, events) for _, res in columns]
    for policy in list(dict.fromkeys(r.policy for _, res in columns for r in res)):
        lines.append(f"| {policy} | " + " | ".join(events_cell(c[policy]) if policy in c else "" for c in counts) + " |")
    return "Safety events (episodes in which each happened, k/n):\n\n" + "\n".join(lines)


def field_unit_and_nominal(config, field: str) -> tuple[str, float | None]:
    """The unit of a config field (``""`` where it has none) and its nominal value (None where it is
    not a number: a group field's ``<field>.<group>`` reads its group's value)."""
    import dataclasses

    base, _, group = field.partition(".")
    f = next((f for f in dataclasses.fields(config) if f.name == base), None)
    value = getattr(config, base, None)
    if group and isinstance(value, dict):
        value = value.get(group, 0.0)
    unit = f.metadata.get("unit", "") if f is not None else ""
    number = isinstance(value, (int, float)) and not isinstance(value, bool)
    return unit, float(value) if number else None


def plot_vary(field: str, per_value: list[tuple[float, list[Summary]]], metric: str, title: str, path: Path,
              unit: str = "", nominal: float | None = None) -> Path:  # fmt: skip
    """The primary metric of each policy against the varied ``field`` (in ``unit``), the nominal value marked."""
    import matplotlib.pyplot as plt

    from gaitgym.training.plots import save_figure

    fig, ax = plt.subplots(figsize=(6, 3.8))
    values = [v for v, _ in per_value]
    for policy in dict.fromkeys(r.policy for _, rows in per_value for r in rows):
        rows = [next(r for r in rs if r.policy == policy and r.metric == metric) for _, rs in per_value]
        mean = np.array([r.mean for r in rows])
        ax.errorbar(values, mean, yerr=[mean - [r.ci_low for r in rows], [r.ci_high for r in rows] - mean], marker="o", capsize=3,
                    label=policy)  # fmt: skip
    metric_unit = next((r.unit for _, rs in per_value for r in rs if r.metric == metric), "")
    if nominal is not None:  # where the controllers' model is: the mismatch is the distance from this line
        ax.axvline(nominal, color="0.5", linestyle="--", linewidth=1, label=f"nominal {nominal:g} {unit}".rstrip())
    ax.set_xlabel(f"{field} ({unit})" if unit else field)
    ax.set_ylabel(f"{metric} ({metric_unit})")
    if all(r.mean > 0 for _, rs in per_value for r in rs if r.metric == metric):
        ax.set_yscale("log")  # policies differ by orders of magnitude
    ax.set_title(title, fontsize=10)
    return save_figure(fig, path)


def _write(folder: Path, stem: str, results: list[EpisodeResult], units: dict, events, header: str, bounds=None,
           min_n: int = MIN_EPISODES) -> list[Summary]:  # fmt: skip
    rows = summarize(results, units, bounds, min_n)
    folder.mkdir(parents=True, exist_ok=True)
    (folder / f"{stem}.md").write_text(f"{header}\n\n{markdown_table(rows)}\n\n{events_table(results, events)}\n")
    with (folder / f"{stem}.csv").open("w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["policy", "metric", "unit", "mean", "ci_low", "ci_high", "n"])
        for r in rows:
            w.writerow([r.policy, r.metric, r.unit, r.mean, r.ci_low, r.ci_high, r.n])
    return rows


def mismatched_values(values, nominal: float | None) -> tuple[list[float], list[float]]:
    """(the values that differ from the nominal one, those equal to it): the nominal condition is
    the reference column of every table, not one more mismatch condition."""
    values = [float(v) for v in values]
    if nominal is None:
        return values, []
    same = [v for v in values if np.isclose(v, nominal, rtol=1e-9, atol=0.0)]
    return [v for v in values if v not in same], same


def suite_values(env, field: str, values) -> tuple[str, float | None, list[float], list[float]]:
    """A varied field of ``env``'s suite: (its unit, its nominal value -- the config's, else the
    env's ``nominal_value`` -- the values that mismatch it, those equal to it)."""
    u = env.unwrapped
    unit, at = field_unit_and_nominal(u.config, field)
    at = at if at is not None else getattr(u, "nominal_value", lambda f: None)(field)
    return (unit, at, *mismatched_values(values, at))


def run_suite(env_id, policies, seeds, episodes=1, env_kwargs=None, out: Path = Path("results"), trust=False, progress=None,
              vary_spec: dict | None = None, randomize_spec: dict | None = None,
              nominal: list[EpisodeResult] | None = None, draws: int = RANDOMIZED_EPISODES,
              ) -> tuple[str, dict[str, list[EpisodeResult]]]:  # fmt: skip
    """The env's robustness suite (or the given ``vary_spec`` {field: values} / ``randomize_spec``);
    writes the tables and plots under ``out/<EnvName>/`` and returns ``robustness.md``'s text and
    every condition's episodes ({"nominal": ..., "<field> = <value>": ..., "randomized": ...}).
    ``nominal``: the episodes at nominal settings, where already scored.

    A varied value equal to the nominal one is dropped (the nominal column shows it).  Each
    condition reports the primary metric's mean [interval], its median and worst episode and the
    env's safety events; the randomized condition is scored on at least ``draws`` draws
    (:func:`randomized_seeds`) and compared on them pair by pair (:func:`paired_table`); the
    suite summary gives each policy's mean, median and worst condition."""
    import gymnasium as gym

    env = gym.make(env_id)
    u = env.unwrapped
    for field, values in (vary_spec or {}).items():  # a bad field or value fails here, before any episode
        gym.make(env_id, **_merge(env_kwargs, {field: {"choice": list(values)}})).close()
    if randomize_spec:
        gym.make(env_id, **_merge(env_kwargs, randomize_spec)).close()
    suite = getattr(u, "robustness_suite", {}) or {}
    vary_spec = suite.get("vary", {}) if vary_spec is None else vary_spec
    randomize_spec = suite.get("randomize") if randomize_spec is None else randomize_spec
    metric, units, events, bounds = u.primary_metric, metric_units(env), events_of(env), metric_bounds(env)
    varied = {field: suite_values(env, field, given) for field, given in vary_spec.items()}
    env.close()
    folder = Path(out) / env_id.split("/")[-1]
    if nominal is None:
        nominal = evaluate(env_id, policies, seeds, episodes, env_kwargs, record=False, progress=progress, trust=trust)
    nominal_rows = summarize(nominal, units, bounds)
    n = len(seeds) * episodes
    drawn_seeds = randomized_seeds(seeds, episodes, draws) if randomize_spec else seeds
    n_drawn = len(drawn_seeds) * episodes
    drawn = (f"; the randomized condition seeds {drawn_seeds[0]}-{drawn_seeds[-1]} x {episodes} episode(s) (n = {n_drawn} draws: "
             f"{interval_note(n_drawn, RANDOMIZED_EPISODES)})") if randomize_spec else ""  # fmt: skip
    sections = [f"# {env_id}: robustness", f"Policies scored where the simulated device is not the nominal model the controllers "
                f"read; {len(seeds)} seeds x {episodes} episode(s) per condition: {interval_note(n)}, the median and worst "
                f"episode, and the safety events{drawn}."]  # fmt: skip
    conditions: list[tuple[str, list[Summary], list[EpisodeResult]]] = []  # every mismatched condition
    for field, (unit, at, values, dropped) in varied.items():
        per_value = []
        for value, res in vary(env_id, policies, field, values, seeds, episodes, env_kwargs, trust, progress):
            header = f"# {env_id}: {field} = {value:g} (controllers read the nominal model)"
            per_value.append((value, _write(folder / "robustness", f"{field}={value:g}", res, units, events, header, bounds), res))
        labelled = [(f"{field} = {v:g}", rows, res) for v, rows, res in per_value]
        conditions += labelled
        note = f"\n\n(`{field}` = {', '.join(f'{v:g}' for v in dropped)} is the nominal value: its column is `nominal`.)" if dropped else ""
        sections.append(f"## Varying `{field}`\n\n" + _condition_tables([("nominal", nominal_rows, nominal), *labelled], metric, events)
                        + note)  # fmt: skip
        if per_value:
            curve = [(v, rows) for v, rows, _ in per_value]
            plot_vary(field, curve, metric, f"{env_id}: {metric} vs {field}", folder / "plots" / f"vary_{field}.png", unit, at)
    if randomize_spec:
        res = randomized(env_id, policies, randomize_spec, drawn_seeds, episodes, env_kwargs, trust, progress)
        header = f"# {env_id}: randomized episodes, randomize = {randomize_spec}"
        rows = _write(folder / "robustness", "randomized", res, units, events, header, bounds, RANDOMIZED_EPISODES)
        spec = ", ".join(f"`{k}` {v}" for k, v in randomize_spec.items())
        sections.append(f"## Randomized episodes ({spec})\n\n"
                        + _condition_tables([("nominal", nominal_rows, nominal), ("randomized", rows, res)], metric, events)
                        + "\n\n" + paired_table(res, metric, units.get(metric, ""), events=events))  # fmt: skip
        conditions.append(("randomized", rows, res))
    folder.mkdir(parents=True, exist_ok=True)
    if conditions:
        sections.append(_summary(conditions, nominal_rows, metric, units.get(metric, ""), events))
    with (folder / "robustness.csv").open("w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["policy", "condition", "metric", "mean", "ci_low", "ci_high", "n"])
        for label, rows in [("nominal", nominal_rows), *((c, r) for c, r, _ in conditions)]:
            w.writerows([r.policy, label, r.metric, r.mean, r.ci_low, r.ci_high, r.n] for r in rows if r.metric == metric)
    text = "\n\n".join(sections) + "\n"
    (folder / "robustness.md").write_text(text)
    return text, {"nominal": nominal, **{label: res for label, _, res in conditions}}


def _condition_tables(columns, metric: str, events) -> str:
    """The mean [CI], median / worst and safety-event tables of ``columns`` [(label, summaries, episodes)]."""
    return "\n\n".join([
        primary_table([(label, rows) for label, rows, _ in columns], metric),
        spread_table([(label, res) for label, _, res in columns], metric),
        events_by_condition([(label, res) for label, _, res in columns], events),
    ])  # fmt: skip


def _summary(conditions, nominal_rows: list[Summary], metric: str, unit: str, events) -> str:
    """Each policy over the mismatched conditions: the mean, median and worst of their means, and
    its safety events summed over them."""
    means = suite_means([(label, rows) for label, rows, _ in conditions], metric)
    at_nominal = {r.policy: r.mean for r in nominal_rows if r.metric == metric}
    totals = count_events([r for _, _, res in conditions for r in res], events)
    lines = ["| policy | nominal | suite mean | median condition | worst condition | safety events |", "|---|---|---|---|---|---|"]
    for policy, mean in means.items():
        per = [(label, r.mean) for label, rows, _ in conditions for r in rows if r.policy == policy and r.metric == metric]
        worst, median = max(per, key=lambda c: c[1]), float(np.median([v for _, v in per]))
        lines.append(f"| {policy} | {_fmt(at_nominal.get(policy, float('nan')))} | {_fmt(mean)} | {_fmt(median)} "
                     f"| {_fmt(worst[1])} ({worst[0]}) | {events_cell(totals[policy])} |")  # fmt: skip
    return (f"## Suite summary\n\n{metric} ({unit}) over the {len(conditions)} mismatched conditions above (each varied value and "
            "the randomized episodes; nominal excluded): the mean, median and worst of the conditions' means, and the safety "
            "events over all their episodes:\n\n" + "\n".join(lines))  # fmt: skip


def suite_means(conditions: list[tuple[str, list[Summary]]], metric: str) -> dict[str, float]:
    """{policy: mean of ``metric``'s per-condition means} over the mismatched conditions."""
    per_policy: dict[str, list[float]] = {}
    for _, rows in conditions:
        for r in rows:
            if r.metric == metric:
                per_policy.setdefault(r.policy, []).append(r.mean)
    return {p: float(np.mean(v)) for p, v in per_policy.items()}


def parse_vary_args(items) -> dict:
    """``FIELD=v1,v2,...`` items -> {field: [values]}."""
    out = {}
    for item in items or ():
        field, sep, values = item.partition("=")
        try:
            out[field.strip()] = [float(v) for v in values.split(",") if v.strip()]
        except ValueError:
            raise ValueError(f"--vary {item!r} must look like FIELD=v1,v2,... with numbers") from None
        if not sep or not out[field.strip()]:
            raise ValueError(f"--vary {item!r} must look like FIELD=v1,v2,...")
    return out


def parse_randomize_args(items) -> dict:
    """``FIELD=low:high`` items -> a ``randomize`` spec (uniform)."""
    out = {}
    for item in items or ():
        field, sep, bounds = item.partition("=")
        low, colon, high = bounds.partition(":")
        try:
            out[field.strip()] = [float(low), float(high)]
        except ValueError:
            raise ValueError(f"--randomize {item!r} must look like FIELD=low:high with numbers") from None
        if not sep or not colon:
            raise ValueError(f"--randomize {item!r} must look like FIELD=low:high")
    return out
