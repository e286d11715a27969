"""Robustness comparisons: every policy scored where the simulated device is not its model.

A variation is a per-episode draw (``randomize``), so the env's nominal config -- what classical
controllers read -- stays the default while the episodes run elsewhere:

* :func:`vary` scores each policy with ``field`` fixed at each of ``values`` (a one-value draw);
* :func:`randomized` scores each policy over episodes drawn from a ``randomize`` spec.

Each env declares its ``primary_metric`` (lower is better) and its default ``robustness_suite``
(the variations that matter for that device); :func:`run_suite` runs it and writes
``robustness.md`` (the primary metric per policy at nominal, at each varied value and under the
randomized draws), the full tables and a plot of the primary metric against the varied value.
"""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np

from gaitgym.training.evaluate import Summary, _fmt, evaluate, format_cell, markdown_table, metric_units, summarize

__all__ = ["parse_randomize_args", "parse_vary_args", "primary_table", "randomized", "run_suite", "suite_means", "vary"]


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


def randomized(env_id, policies, spec: dict, seeds, episodes=1, env_kwargs=None, trust=False, progress=None):
    """Results over episodes drawn from the ``randomize`` ``spec``."""
    return evaluate(env_id, policies, seeds, episodes, _merge(env_kwargs, spec), record=False, progress=progress, trust=trust)


def _cell(r: Summary | None) -> str:
    return "" if r is None else format_cell(r)


def primary_table(columns: list[tuple[str, list[Summary]]], metric: str) -> str:
    """Policies as rows, one column per condition: the primary metric's mean [95 % t-interval]."""
    unit = next((r.unit for _, rows in columns for r in rows if r.metric == metric), "")
    lines = ["| policy | " + " | ".join(label for label, _ in columns) + " |", "|" + "---|" * (len(columns) + 1)]
    policies = list(dict.fromkeys(r.policy for _, rows in columns for r in rows))
    for policy in policies:
        cells = [_cell(next((r for r in rows if r.policy == policy and r.metric == metric), None)) for _, rows in columns]
        lines.append(f"| {policy} | " + " | ".join(cells) + " |")
    return f"{metric} ({unit}), mean [95 % CI]:\n\n" + "\n".join(lines)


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
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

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
    ax.legend(fontsize=7)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def _write(folder: Path, stem: str, rows: list[Summary], header: str) -> None:
    folder.mkdir(parents=True, exist_ok=True)
    (folder / f"{stem}.md").write_text(f"{header}\n\n{markdown_table(rows)}\n")
    with (folder / f"{stem}.csv").open("w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["policy", "metric", "unit", "mean", "ci_low", "ci_high", "n"])
        for r in rows:
            w.writerow([r.policy, r.metric, r.unit, r.mean, r.ci_low, r.ci_high, r.n])


def run_suite(env_id, policies, seeds, episodes=1, env_kwargs=None, out: Path = Path("results"), trust=False, progress=None,
              vary_spec: dict | None = None, randomize_spec: dict | None = None, nominal: list[Summary] | None = None) -> str:  # fmt: skip
    """The env's robustness suite (or the given ``vary_spec`` {field: values} / ``randomize_spec``);
    writes the tables and plots under ``out/<EnvName>/`` and returns ``robustness.md``'s text."""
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
    metric, units = u.primary_metric, metric_units(env)
    nominal_config, nominal_of = u.config, getattr(u, "nominal_value", lambda field: None)
    env.close()
    folder = Path(out) / env_id.split("/")[-1]
    if nominal is None:
        nominal = summarize(evaluate(env_id, policies, seeds, episodes, env_kwargs, record=False, progress=progress, trust=trust), units)
    sections = [f"# {env_id}: robustness", f"Policies scored where the simulated device is not the nominal model the controllers "
                f"read; {len(seeds)} seeds x {episodes} episode(s) per condition: mean [95 % Student-t interval of the mean over "
                f"the n = {len(seeds) * episodes} episodes]."]  # fmt: skip
    conditions: list[tuple[str, list[Summary]]] = []  # (label, summaries) of every mismatched condition
    for field, values in vary_spec.items():
        per_value = [
            (v, summarize(res, units)) for v, res in vary(env_id, policies, field, values, seeds, episodes, env_kwargs, trust, progress)
        ]
        for value, rows in per_value:
            _write(
                folder / "robustness", f"{field}={value:g}", rows, f"# {env_id}: {field} = {value:g} (controllers read the nominal model)"
            )
        columns = [("nominal", nominal)] + [(f"{field} = {v:g}", rows) for v, rows in per_value]
        conditions += columns[1:]
        sections.append(f"## Varying `{field}`\n\n" + primary_table(columns, metric))
        unit, at = field_unit_and_nominal(nominal_config, field)
        at = at if at is not None else nominal_of(field)
        plot_vary(field, per_value, metric, f"{env_id}: {metric} vs {field}", folder / "plots" / f"vary_{field}.png", unit, at)
    if randomize_spec:
        rows = summarize(randomized(env_id, policies, randomize_spec, seeds, episodes, env_kwargs, trust, progress), units)
        _write(folder / "robustness", "randomized", rows, f"# {env_id}: randomized episodes, randomize = {randomize_spec}")
        spec = ", ".join(f"`{k}` {v}" for k, v in randomize_spec.items())
        sections.append(f"## Randomized episodes ({spec})\n\n" + primary_table([("nominal", nominal), ("randomized", rows)], metric))
        conditions.append(("randomized", rows))
    folder.mkdir(parents=True, exist_ok=True)
    means = suite_means(conditions, metric)
    if means:
        lines = ["| policy | suite mean | nominal |", "|---|---|---|"]
        at_nominal = {r.policy: r.mean for r in nominal if r.metric == metric}
        lines += [f"| {p} | {_fmt(m)} | {_fmt(at_nominal.get(p, float('nan')))} |" for p, m in means.items()]
        sections.append(f"## Suite mean\n\n{metric} ({units.get(metric, '')}) averaged over the {len(conditions)} conditions above "
                        "(each varied value and the randomized episodes; nominal excluded):\n\n" + "\n".join(lines))  # fmt: skip
    with (folder / "robustness.csv").open("w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["policy", "condition", "metric", "mean", "ci_low", "ci_high", "n"])
        for label, rows in [("nominal", nominal), *conditions]:
            w.writerows([r.policy, label, r.metric, r.mean, r.ci_low, r.ci_high, r.n] for r in rows if r.metric == metric)
    text = "\n\n".join(sections) + "\n"
    (folder / "robustness.md").write_text(text)
    return text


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
