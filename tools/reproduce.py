"""Re-derive every published number and report what moved beyond its tolerance (``make reproduce``).

    python tools/reproduce.py                                  # every stage (hours: the card retrains)
    python tools/reproduce.py --stages cards tables            # some of them
    python tools/reproduce.py --list                           # the stages and what each re-derives

CI verifies the code: it re-scores a few seeds of each card episode for episode
(``tests/test_pretrained.py``).  This command re-derives what is published, stage by stage:

* ``populations`` -- the envs' episode populations the intervals are tested on
  (``tests/data/episode_populations.json``), episode for episode (``tools/episode_populations.py``);
* ``cards`` -- every shipped card on all its evaluation seeds: every episode of its record
  (``episodes.json``: every metric of every policy at nominal, the primary metric under each suite
  condition), the numbers the card derives from them (best baseline, ratios, suite means), and each
  of its training runs (``training_runs/``) re-scored with their IQM;
* ``tables`` -- ``gaitgym demo`` into ``results/``, then every generated table of the README and
  the documentation regenerated and compared row by row (``tools/update_readme_results.py --check``:
  the comparisons, the suites, learned against classical, time to threshold, the limit cycles);
* ``pelvis`` -- the pelvis env's findings, their sensitivity and their distribution over start
  guesses solved again (``tools/pelvis_findings.py``) and compared with its documentation page;
* ``retrain`` -- every card's recipe trained again from its own command for its training seeds
  (``training_runs/``' seeds), each run's model scored on the card's seeds: the retrained IQM must
  lie in the card's interval, every seed's mean is listed beside the card's.

Each check states its tolerance.  Writes ``results/reproduce/report.md`` and ``report.json`` (every
check: what is published, what was re-derived, the tolerance, reproduced or moved) and exits 1 if
anything moved or failed.  Progress and each stage's wall clock go to stderr.
"""

from __future__ import annotations

import argparse
import contextlib
import importlib.util
import io
import json
import math
import shlex
import subprocess
import sys
import time
import traceback
from dataclasses import asdict, dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "results" / "reproduce"
STAGES = ("populations", "cards", "tables", "pelvis", "retrain")
EPISODE_REL = 1e-3  # per episode: seeded, deterministic; another CPU's last bits grown by contact stay below this
NUMBER_REL = 1e-3  # a card's derived numbers (means, ratios, IQMs): the same episodes give them to rounding
COVERAGE_ABS = 0.03  # a measured coverage: a seeded simulation of COVERAGE_REPS sets (binomial standard error 0.015)


@dataclass
class Check:
    stage: str
    item: str
    published: str
    reproduced: str
    tolerance: str
    ok: bool


class Report:
    """The checks of every stage, with progress on stderr."""

    def __init__(self, out: Path):
        self.out, self.checks, self.clock, self.started = out, [], {}, time.time()

    def add(self, stage, item, published, reproduced, tolerance, ok) -> None:
        self.checks.append(Check(stage, item, str(published), str(reproduced), tolerance, bool(ok)))
        if not ok:
            say(f"  moved: {item}: {published} -> {reproduced} ({tolerance})")

    def write(self, stages) -> Path:
        self.out.mkdir(parents=True, exist_ok=True)
        moved = [c for c in self.checks if not c.ok]
        lines = ["# gaitgym: reproduction report\n",
                 f"Stages {', '.join(stages)}; {len(self.checks)} checks, {len(moved)} moved; "
                 f"{time.time() - self.started:.0f} s in all (" + ", ".join(f"{s} {t:.0f} s" for s, t in self.clock.items()) + ").\n",
                 "| stage | check | published | re-derived | tolerance | |", "|---|---|---|---|---|---|"]  # fmt: skip
        for c in sorted(self.checks, key=lambda c: (c.ok, STAGES.index(c.stage))):
            lines.append(f"| {c.stage} | {c.item} | {_cut(c.published)} | {_cut(c.reproduced)} | {c.tolerance} | "
                         f"{'reproduced' if c.ok else '**moved**'} |")  # fmt: skip
        (self.out / "report.md").write_text("\n".join(lines) + "\n")
        (self.out / "timing.md").write_text(self.timing(stages, moved))
        payload = {"stages": list(stages), "seconds": self.clock, "checks": [asdict(c) for c in self.checks]}
        (self.out / "report.json").write_text(json.dumps(payload, indent=1) + "\n")
        return self.out / "report.md"


    def timing(self, stages, moved) -> str:
        """How long the stages took, where, with how many checks: the reproducing page's table."""
        import os
        import platform

        lines = ["| stage | wall clock | checks | moved |", "|---|---|---|---|"]
        for stage in stages:
            mine = [c for c in self.checks if c.stage == stage]
            lines.append(f"| {stage} | {_duration(self.clock.get(stage, 0.0))} | {len(mine)} | {sum(not c.ok for c in mine)} |")
        return ("\n".join(lines) + f"\n\nThe last `make reproduce` ({', '.join(stages)}): {_duration(time.time() - self.started)} in all, "
                f"{len(moved)} of {len(self.checks)} checks moved, on {os.cpu_count()} CPU cores ({platform.machine()}, "
                f"Python {platform.python_version()}), from `python tools/reproduce.py`.\n")  # fmt: skip


def _duration(seconds: float) -> str:
    return f"{seconds / 3600:.1f} h" if seconds >= 3600 else f"{seconds / 60:.0f} min" if seconds >= 60 else f"{seconds:.0f} s"


def _cut(text: str, width: int = 80) -> str:
    text = text.replace("|", "/").replace("\n", " ")
    return text if len(text) <= width else text[: width - 1] + "…"


def say(text: str) -> None:
    print(text, file=sys.stderr, flush=True)


def _tool(name: str):
    spec = importlib.util.spec_from_file_location(name, ROOT / "tools" / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def close(a, b, rel: float = NUMBER_REL) -> bool:
    """``a`` and ``b`` agree within ``rel`` (both undefined, NaN or None, agree)."""
    undefined = [x is None or (isinstance(x, float) and math.isnan(x)) for x in (a, b)]
    if any(undefined):
        return all(undefined)
    if isinstance(a, str) or isinstance(b, str):
        return a == b
    return math.isclose(float(a), float(b), rel_tol=rel, abs_tol=1e-12)


# -- populations ------------------------------------------------------------------------------------


def populations(report: Report) -> None:
    tool = _tool("episode_populations")
    old = json.loads(tool.OUT.read_text())
    say("[populations] re-measuring tests/data/episode_populations.json")
    nominal = next(iter(old.values()))["conditions"]["nominal"]
    new = tool.measure(len(next(iter(nominal.values()))))
    moved = tool.differences(old, new)
    for env_id, entry in old.items():
        for condition, per_policy in entry["conditions"].items():
            for policy, values in per_policy.items():
                wrong = [m for m in moved if m.startswith(f"{env_id} {condition} {policy}:")]
                again = wrong[0].split(": ", 1)[1] if wrong else "every episode"
                item = f"{env_id} {condition} {policy}"
                report.add("populations", item, f"{len(values)} episodes", again, f"per episode rel {tool.REL:g}", not wrong)


# -- cards ------------------------------------------------------------------------------------------


def cards(report: Report) -> None:
    import yaml

    from gaitgym.policies import PRETRAINED_DIR

    ship = _tool("ship_pretrained")
    paths = sorted(PRETRAINED_DIR.glob("*/card.yaml"))
    for k, path in enumerate(paths, 1):
        name = path.parent.name
        card = yaml.safe_load(path.read_text())
        ev = card["evaluation"]
        start = time.time()
        say(f"[cards {k}/{len(paths)}] {name}: every baseline and the shipped policy on {len(ev['seeds'])} seeds, nominal and its suite")
        record_file = path.parent / ev.get("per_episode", ship.EPISODES)
        record = json.loads(record_file.read_text()) if record_file.is_file() else None
        report.add("cards", f"{name}: per-episode record", ship.EPISODES, "present" if record else "missing",
                   "the card records its episodes", record is not None)  # fmt: skip
        with contextlib.redirect_stdout(io.StringIO()):
            m = ship.measure(card["env_id"], ev["seeds"], ev["episodes_per_seed"])
        if record is not None:
            _episodes(report, name, record, m["episodes"])
        p, q = card["primary_metric"], m["primary_metric"]
        for key in ("best_baseline", "best_baseline_value", "pretrained", "ratio_to_best_baseline"):
            a, b = p.get(key), q.get(key)
            report.add("cards", f"{name}: primary_metric.{key}", a, b, f"rel {NUMBER_REL:g}", close(a, b))
        r, s = card["robustness"], m["robustness"]
        for policy, conditions in r["per_condition"].items():
            for condition, value in conditions.items():
                again = s["per_condition"].get(policy, {}).get(condition)
                report.add("cards", f"{name}: robustness {policy} @ {condition}", value, again, f"rel {NUMBER_REL:g}", close(value, again))
        a, b = r["best_baseline"], s["best_baseline"]
        report.add("cards", f"{name}: robustness.best_baseline", a, b, "the same", a == b)
        if card.get("over_training_seeds"):
            _training_runs(report, name, card, record)
        say(f"  {name}: {time.time() - start:.0f} s")


def _episodes(report: Report, name: str, record: dict, again: dict) -> None:
    for condition, entry in record.items():
        if condition == "training_runs":
            continue
        now = again.get(condition)
        for policy, metrics in entry["policies"].items():
            got = (now or {}).get("policies", {}).get(policy)
            moved, total = [], 0
            for metric, values in metrics.items():
                new = (got or {}).get(metric) or []
                total += len(values)
                moved += [(metric, i, a, b) for i, (a, b) in enumerate(zip(values, new)) if not close(a, b, EPISODE_REL)]
                if len(new) != len(values):
                    moved.append((metric, "count", len(values), len(new)))
            first = moved[0] if moved else None
            verdict = f"{len(moved)} moved (first: {first})" if moved else "all reproduced"
            item = f"{name}: {condition} {policy}, every episode"
            report.add("cards", item, f"{total} values", verdict, f"per episode rel {EPISODE_REL:g}", not moved)


def _training_runs(report: Report, name: str, card: dict, record: dict | None) -> None:
    import tempfile

    from gaitgym.training.aggregate import aggregate

    agg, ev = card["over_training_seeds"], card["evaluation"]
    runs = [ROOT / "training_runs" / name / r["run"] for r in agg["runs"]]
    with tempfile.TemporaryDirectory() as tmp, contextlib.redirect_stdout(io.StringIO()):
        s = aggregate(card["env_id"], runs, ev["seeds"], ev["episodes_per_seed"], agg.get("model", "final"),
                      reference=agg["reference"]["policy"], out=Path(tmp))  # fmt: skip
    for old, new in zip(agg["runs"], s["runs"]):
        a, b = old["mean"], new["mean"]
        report.add("cards", f"{name}: training run {old['run']} mean", a, b, f"rel {NUMBER_REL:g}", close(a, b))
        recorded = (record or {}).get("training_runs", {}).get(old["run"])
        if recorded is not None:
            moved = sum(not close(a, b, EPISODE_REL) for a, b in zip(recorded, new["episodes"]))
            report.add("cards", f"{name}: training run {old['run']}, every episode", f"{len(recorded)} episodes",
                       f"{moved} moved" if moved else "all reproduced", f"per episode rel {EPISODE_REL:g}", moved == 0)  # fmt: skip
    for key in ("iqm", "iqm_normalized"):
        for part in ("value", "low", "high"):
            a, b = agg[key][part], s[key][part]
            report.add("cards", f"{name}: {key}.{part}", a, b, f"rel {NUMBER_REL:g}", close(a, b))
        if "coverage" in agg[key]:
            a, b = agg[key]["coverage"], s[key]["coverage"]
            report.add("cards", f"{name}: {key}.coverage", a, b, f"abs {COVERAGE_ABS:g}", abs(a - b) <= COVERAGE_ABS)


# -- tables -----------------------------------------------------------------------------------------


def _gaitgym(*args: str) -> int:
    """``gaitgym ARGS`` in a child process that ends with this one (interrupted or terminated)."""
    child = subprocess.Popen([sys.executable, "-m", "gaitgym", *args], cwd=ROOT)
    try:
        return child.wait()
    finally:
        if child.poll() is None:
            child.terminate()
            child.wait()


def tables(report: Report) -> None:
    say("[tables] gaitgym demo -> results/, then every generated table of the README and the docs")
    if _gaitgym("demo", "--out", str(ROOT / "results")) != 0:
        report.add("tables", "gaitgym demo", "exit 0", "failed", "runs", False)
        return
    _compare_documents(report, "tables", _tool("update_readme_results").main, [])


def _compare_documents(report: Report, stage: str, main, sections: list[str]) -> None:
    """``update_readme_results --check``'s rows (``sections``: only those) as checks."""
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        code = main(["--check", *(["--sections", *sections] if sections else [])])
    lines = [line for line in out.getvalue().splitlines() if line.strip()]
    summary = lines[-1] if lines else "no output"
    for line in lines[:-1]:
        report.add(stage, line.split(": ", 1)[0], "the page's row", line.split(": ", 1)[-1], "update_readme_results.TOLERANCE", False)
    report.add(stage, "generated sections" + (f" ({', '.join(sections)})" if sections else ""), "the pages", summary,
               "update_readme_results.TOLERANCE", code == 0)  # fmt: skip


# -- pelvis -----------------------------------------------------------------------------------------


def pelvis(report: Report) -> None:
    tool = _tool("pelvis_findings")
    for argv in ([], ["--sensitivity"], ["--starts"]):
        say(f"[pelvis] python tools/pelvis_findings.py {' '.join(argv)}")
        with contextlib.redirect_stdout(io.StringIO()):
            tool.main(argv)
    _compare_documents(report, "pelvis", _tool("update_readme_results").main, ["pelvis-findings", "pelvis-sensitivity", "pelvis-starts"])


# -- retrain ----------------------------------------------------------------------------------------


def retrain(report: Report) -> None:
    import tempfile

    import yaml

    from gaitgym.policies import PRETRAINED_DIR
    from gaitgym.training.aggregate import aggregate
    from gaitgym.training.cli import _strip_option

    ship = _tool("ship_pretrained")
    paths = [p for p in sorted(PRETRAINED_DIR.glob("*/card.yaml")) if yaml.safe_load(p.read_text()).get("over_training_seeds")]
    root = OUT / "runs"
    for k, path in enumerate(paths, 1):
        card = yaml.safe_load(path.read_text())
        name, agg, ev = path.parent.name, card["over_training_seeds"], card["evaluation"]
        seeds = [r["seed"] for r in agg["runs"]]
        ship.card_recipe(card)  # the command still trains the recorded recipe
        hours = len(seeds) * card.get("wall_clock_s", 0) / 3600
        say(f"[retrain {k}/{len(paths)}] {name}: `{card['command']}` for training seeds {seeds} (about {hours:.1f} h of training)")
        runs_dir = root / name
        before = set(runs_dir.glob("*")) if runs_dir.is_dir() else set()
        base = _strip_option(shlex.split(card["command"])[1:], "--seed")
        if _gaitgym(*base, "--seeds", *map(str, seeds), "--runs", str(runs_dir), "--quiet") != 0:
            report.add("retrain", f"{name}: training", "exit 0", "failed", "trains", False)
            continue
        runs = sorted(set(runs_dir.glob("*")) - before)
        with tempfile.TemporaryDirectory() as tmp, contextlib.redirect_stdout(io.StringIO()):
            s = aggregate(card["env_id"], runs, ev["seeds"], ev["episodes_per_seed"], agg.get("model", "final"),
                          reference=agg["reference"]["policy"], out=Path(tmp))  # fmt: skip
        by_seed = {r["seed"]: r["mean"] for r in s["runs"]}
        for old in agg["runs"]:
            new = by_seed.get(old["seed"])
            report.add("retrain", f"{name}: seed {old['seed']} mean (listed)", old["mean"], new, "listed beside the card's",
                       new is not None)  # fmt: skip
        i, j = agg["iqm"], s["iqm"]
        report.add("retrain", f"{name}: retrained IQM", f"{i['value']:.4g} [{i['low']:.4g}, {i['high']:.4g}]", f"{j['value']:.4g}",
                   "within the card's interval", i["low"] <= j["value"] <= i["high"])  # fmt: skip


RUNNERS = {"populations": populations, "cards": cards, "tables": tables, "pelvis": pelvis, "retrain": retrain}


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--stages", nargs="+", choices=STAGES, default=list(STAGES), help="the stages to run (default: all, in order)")
    parser.add_argument("--out", type=Path, default=OUT, help="where report.md and report.json go")
    parser.add_argument("--list", action="store_true", help="list the stages and exit")
    args = parser.parse_args(argv)
    if args.list:
        print("* ``" + __doc__.split("* ``", 1)[1].split("\n\nEach check", 1)[0])
        return 0
    report = Report(args.out)
    stages = [s for s in STAGES if s in args.stages]
    for stage in stages:
        start = time.time()
        try:
            RUNNERS[stage](report)
        except (Exception, SystemExit) as exc:  # a stage that cannot run is a failed check, and the others still run
            report.add(stage, f"{stage} stage", "runs", f"{type(exc).__name__}: {exc}", "completes", False)
            traceback.print_exc()
        report.clock[stage] = round(time.time() - start, 1)
        say(f"[{stage}] done in {report.clock[stage]:.0f} s ({sum(not c.ok for c in report.checks if c.stage == stage)} moved)")
    path = report.write(stages)
    moved = [c for c in report.checks if not c.ok]
    print(f"{len(report.checks)} checks, {len(moved)} moved or failed: {path.relative_to(ROOT) if path.is_relative_to(ROOT) else path}")
    return 1 if moved else 0


def _interrupted(signum, frame):
    raise KeyboardInterrupt(f"signal {signum}")  # (not a stage's failure: it ends the run, and its child with it)


if __name__ == "__main__":
    import signal

    signal.signal(signal.SIGTERM, _interrupted)
    sys.exit(main())
