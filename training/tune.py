"""Tuning a classical baseline: the tuning budget a learned policy gets, spent on the baseline's gains.

A learned policy is trained for a few hundred thousand environment steps and its hyperparameters
are swept; a baseline that runs with its default gains is not a fair bar.  ``gaitgym tune`` gives
it the same kind of budget: Optuna's TPE sampler (seeded, the defaults as the first trial) over
the ranges the baseline class declares (``tunable``, :class:`gaitgym.policies.base.Tunable`),
each trial scored at the env's nominal settings on *tuning* seeds (default 1000-1004, never the
evaluation seeds 0-19) by the env's primary metric (lower is better).  The rules every contender
meets:

* **safety**: a trial may not have more safety events (``envs/core/metrics.py``) over its tuning
  episodes than the defaults have: a gain that wins by slipping, falling or scuffing is refused;
* **matched speed** (the walkers, ``speed_metric``): ``min_speed`` -- or ``match_speed``, a policy
  whose mean speed on the same tuning seeds sets it -- is a floor on the trial's mean speed, so
  that a cost of transport is bought at the speed it is compared at.

Both are Optuna constraints (a value <= 0 is met; constrained TPE samples around the feasible trials).  The record
(``<out>/<EnvName>/tuned/<baseline>.yaml``, written after every trial: an interrupt loses at most
the trial in progress) holds the best feasible parameters, the budget spent (trials, episodes,
environment steps, wall clock), every trial, the command and the software's provenance; a tuned
record is a policy spec of its own (``gaitgym compare --policies <record>.yaml``), and the records
shipped in ``policies/tuned/`` are the baselines ``<baseline>_tuned``.  For the walkers each trial's
(speed, cost of transport) is plotted (``plots/tune_<baseline>.png``) beside the matched policy:
the baseline's cost-of-transport front over speed.
"""

from __future__ import annotations

import math
import time
from pathlib import Path

import numpy as np
import yaml

__all__ = ["TUNING_SEEDS", "load_record", "tune"]

TUNING_SEEDS = (1000, 1001, 1002, 1003, 1004)  # disjoint from the evaluation seeds (0-19 by default)
RECORD_KEYS = ("env_id", "baseline", "params")


def _optuna():
    try:
        import optuna
    except ImportError as exc:
        raise ValueError("gaitgym tune needs Optuna: pip install 'gaitgym[sweep]'") from exc
    return optuna


def _score(env, cls, params: dict, seeds, episodes: int) -> list[dict]:
    """The episode metrics of baseline ``cls`` with ``params`` on ``seeds`` (nominal settings)."""
    from gaitgym.policies.base import constructor_kwargs
    from gaitgym.training.evaluate import run_episode

    policy = cls(env, **constructor_kwargs(params))
    out = []
    for seed in seeds:
        for episode in range(episodes):
            out.append(run_episode(env, policy, seed if episode == 0 else None)[0])
    return out


def _mean(episodes: list[dict], metric: str) -> float:
    values = np.array([m[metric] for m in episodes], dtype=float)
    return float(np.mean(values)) if np.all(np.isfinite(values)) else math.inf


class _Plain(yaml.SafeDumper):
    def ignore_aliases(self, data):  # the best trial's parameters written out again, not as an anchor
        return True


def _atomic_write(path: Path, record: dict) -> None:
    from gaitgym.training.storage import atomic_write  # (fsync and rename: never torn, even by kill -9)

    atomic_write(path, yaml.dump(record, Dumper=_Plain, sort_keys=False).encode())


def tune(env_id: str, baseline: str, trials: int = 60, seeds=TUNING_SEEDS, episodes: int = 1, min_speed: float | None = None,
         match_speed: str | None = None, seed: int = 0, out: Path = Path("results"), trust: bool = False, command: str = "",
         progress=None) -> dict:  # fmt: skip
    """Tune ``baseline`` of ``env_id`` (module docstring); returns the record it wrote."""
    import gymnasium as gym

    from gaitgym.policies import BASELINES, canonical_id
    from gaitgym.training.provenance import versions
    from gaitgym.training.safety import events_of

    optuna = _optuna()
    env_id = canonical_id(env_id)
    classes = BASELINES.get(env_id, {})
    if baseline not in classes:
        raise ValueError(f"unknown baseline {baseline!r} for {env_id}; allowed: {sorted(classes)}")
    cls = classes[baseline]
    space = dict(cls.tunable)
    if not space:
        raise ValueError(f"baseline {baseline!r} of {env_id} has no tunable parameters; tunable: "
                         f"{sorted(n for n, c in classes.items() if c.tunable)}")  # fmt: skip
    if isinstance(trials, bool) or not isinstance(trials, int) or trials < 1:
        raise ValueError(f"trials must be a positive integer, got {trials!r}")
    seeds = [int(s) for s in seeds]
    env = gym.make(env_id)
    u = env.unwrapped
    metric, events, speed_metric = u.primary_metric, events_of(env), getattr(u, "speed_metric", None)
    if (min_speed is not None or match_speed is not None) and speed_metric is None:
        raise ValueError(f"{env_id} is not a walker (no speed_metric): --min-speed / --match-speed do not apply")
    matched = None
    if match_speed is not None:
        from gaitgym.training.evaluate import evaluate

        scored = evaluate(env_id, [match_speed], seeds, episodes, record=False, trust=trust)
        matched = {"policy": match_speed, "speed": _mean([r.metrics for r in scored], speed_metric),
                   metric: _mean([r.metrics for r in scored], metric)}  # fmt: skip
        min_speed = max(min_speed or 0.0, matched["speed"])
    defaults = _defaults(cls, space)
    default_episodes = _score(env, cls, defaults, seeds, episodes)
    allowed_events = sum(e.happened(m) for e in events for m in default_episodes)
    path = Path(out) / env_id.split("/")[-1] / "tuned" / f"{baseline}.yaml"
    started, history = time.monotonic(), []

    def objective(trial):
        params = {name: trial.suggest_float(name, r.low, r.high, log=r.log) for name, r in space.items()}
        scored = default_episodes if params == defaults else _score(env, cls, params, seeds, episodes)
        happened = sum(e.happened(m) for e in events for m in scored)
        row = {"number": trial.number, "params": params, metric: _mean(scored, metric), "safety_events": happened,
               "env_steps": int(sum(m["steps"] for m in scored))}  # fmt: skip
        constraints = {"safety_events": float(happened - allowed_events)}
        if speed_metric is not None:
            row["speed"] = _mean(scored, speed_metric)
            if min_speed is not None:
                constraints["speed_floor"] = float(min_speed - row["speed"]) if math.isfinite(row["speed"]) else math.inf
        row["feasible"] = all(c <= 0 for c in constraints.values())
        if own_constraints:
            for key, value in constraints.items():
                trial.set_constraint(key, value)
        trial.set_user_attr("constraints", list(constraints.values()))
        history.append(row)
        _atomic_write(path, _record())
        if progress is not None:
            progress(row)
        return row[metric]

    def _record() -> dict:
        feasible = [r for r in history if r["feasible"] and math.isfinite(r[metric])]
        best = min(feasible, key=lambda r: r[metric]) if feasible else None
        return {
            "env_id": env_id,
            "baseline": baseline,
            "params": None if best is None else best["params"],
            "defaults": defaults,
            "objective": {
                "metric": metric,
                "unit": _unit(env, metric),
                "best": None if best is None else best[metric],
                "defaults": history[0][metric] if history else None,
                "tuning_seeds": seeds,
                "episodes_per_seed": episodes,
                "settings": "nominal",
            },
            "rules": {
                "safety_events_at_most": int(allowed_events),
                "events": [e.name for e in events],
                "speed_metric": speed_metric,
                "min_speed": min_speed,
                "matched_to": matched,
            },
            "space": {n: {"low": r.low, "high": r.high, "log": r.log} for n, r in space.items()},
            "budget": {
                "trials": len(history),
                "episodes": len(history) * len(seeds) * episodes,
                "env_steps": int(sum(r["env_steps"] for r in history)),
                "wall_clock_s": round(time.monotonic() - started, 1),
                "sampler": f"optuna TPESampler(seed={seed}), constrained, the defaults as trial 0",
            },
            "command": command,
            "versions": {k: v for k, v in versions().items() if k in ("gaitgym", "mujoco", "numpy", "git_commit", "git_dirty", "cpus")},
            "trials": history,
        }

    optuna.logging.set_verbosity(optuna.logging.WARNING)
    own_constraints = hasattr(optuna.trial.Trial, "set_constraint")  # Optuna 5; 4.x reads them through constraints_func
    constrained = {} if own_constraints else {"constraints_func": lambda t: t.user_attrs["constraints"]}
    sampler = optuna.samplers.TPESampler(seed=seed, **constrained)
    study = optuna.create_study(direction="minimize", sampler=sampler)
    study.enqueue_trial(defaults)
    study.optimize(objective, n_trials=trials, gc_after_trial=False)
    env.close()
    record = _record()
    _atomic_write(path, record)
    if record["params"] is None:
        raise ValueError(f"no trial of {baseline} met the rules ({record['rules']}); the trials are in {path}")
    if speed_metric is not None:
        plot_front(record, path.parent.parent / "plots" / f"tune_{baseline}.png")
    return record | {"path": str(path)}


def _defaults(cls, space: dict) -> dict:
    """The constructor defaults of the tunable parameters (``name.i``: axis i of a tuple default)."""
    import inspect

    signature = {}
    for klass in cls.__mro__:  # a subclass may pass its gains on to its base's constructor
        if "__init__" in vars(klass):
            for p in inspect.signature(klass.__init__).parameters.values():
                if p.default is not inspect.Parameter.empty:
                    signature.setdefault(p.name, p.default)
    out = {}
    for name in space:
        base, dot, index = name.partition(".")
        if base not in signature:
            raise ValueError(f"{cls.__name__}.tunable names {name!r}, which is not an argument of its constructor")
        value = signature[base]
        value = np.asarray(value, float)
        out[name] = float(value[int(index)] if dot and value.ndim else value)  # (a scalar default holds for every axis)
    return out


def _unit(env, metric: str) -> str:
    from gaitgym.training.evaluate import metric_units

    return metric_units(env).get(metric, "")


def plot_front(record: dict, path: Path) -> Path:
    """Every trial's (speed, primary metric), the feasible ones' front, the defaults, the best and
    the policy the speed was matched to."""
    import matplotlib.pyplot as plt

    from gaitgym.training.plots import save_figure

    metric = record["objective"]["metric"]
    rows = [r for r in record["trials"] if math.isfinite(r.get("speed", math.nan)) and math.isfinite(r[metric])]
    fig, ax = plt.subplots(figsize=(6, 4))
    for feasible, style in ((False, dict(color="0.7", s=12, label="trial (breaks a rule)")), (True, dict(color="C0", s=16, label="trial"))):
        pts = [(r["speed"], r[metric]) for r in rows if r["feasible"] == feasible]
        if pts:
            ax.scatter(*zip(*pts), **style)
    front, best_cost = [], math.inf  # the cheapest gait at each speed or faster
    for r in sorted(rows, key=lambda r: -r["speed"]):
        if r[metric] < best_cost and r["safety_events"] <= record["rules"]["safety_events_at_most"]:
            best_cost = r[metric]
            front.append((r["speed"], r[metric]))
    if front:
        ax.step(*zip(*sorted(front)), where="post", color="C0", linewidth=1, label="front (cheapest at this speed or faster)")
    first = rows[0] if rows else None
    if first is not None:
        ax.scatter([first["speed"]], [first[metric]], marker="s", color="k", label="defaults", zorder=3)
    best = next((r for r in rows if r["params"] == record["params"]), None)
    if best is not None:
        ax.scatter([best["speed"]], [best[metric]], marker="*", s=120, color="C3", label="tuned", zorder=3)
    matched = record["rules"].get("matched_to")
    if matched:
        ax.scatter([matched["speed"]], [matched[metric]], marker="D", color="C2", label=matched["policy"], zorder=3)
    if record["rules"].get("min_speed") is not None:
        ax.axvline(record["rules"]["min_speed"], color="0.5", linestyle="--", linewidth=1, label="speed floor")
    if rows and all(r[metric] > 0 for r in rows):
        ax.set_yscale("log")  # (a falling trial can cost 100x the front)
    ax.set_xlabel(f"{record['rules']['speed_metric']}")
    ax.set_ylabel(f"{metric} ({record['objective']['unit']})")
    ax.set_title(f"{record['env_id']}: {record['baseline']} tuned ({record['budget']['trials']} trials)", fontsize=10)
    return save_figure(fig, path)


def load_record(path, env_id: str | None = None) -> dict:
    """A tuned record read as plain data (``yaml.safe_load``: a tag that would build an object is
    refused) and checked: its env (``env_id``, where given), its baseline and parameters within the
    ranges the baseline declares -- a record edited to other values is refused, not clipped."""
    from gaitgym.policies import BASELINES, canonical_id, checked_env_id

    path = Path(path)
    try:
        record = yaml.safe_load(path.read_text())
    except (OSError, yaml.YAMLError) as exc:
        raise ValueError(f"cannot read the tuned record {path} as plain YAML data: {str(exc).splitlines()[0]}") from None
    if not isinstance(record, dict) or any(k not in record for k in RECORD_KEYS):
        raise ValueError(f"{path} is not a tuned record (gaitgym tune writes one): it needs {list(RECORD_KEYS)}")
    own = canonical_id(checked_env_id(record["env_id"], path))
    if env_id is not None and own != canonical_id(env_id):
        raise ValueError(f"{path} tunes a baseline of {own}, not of {canonical_id(env_id)}")
    classes = BASELINES.get(own, {})
    if record["baseline"] not in classes:
        raise ValueError(f"{path}: baseline {record['baseline']!r} is not one of {own}'s: {sorted(classes)}")
    space, params = classes[record["baseline"]].tunable, record["params"]
    if not isinstance(params, dict) or set(params) != set(space):
        raise ValueError(f"{path}: params must give exactly the tunable parameters {sorted(space)}, got {params!r}")
    for name, value in params.items():
        r = space[name]
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not (r.low <= value <= r.high):
            raise ValueError(f"{path}: {name} = {value!r} is outside its tunable range [{r.low}, {r.high}]")
    return record
