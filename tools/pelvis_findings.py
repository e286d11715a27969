"""Re-measure the source's findings on PelvisSwingAssist-v0 at both of its swing durations.

    python tools/pelvis_findings.py [--seeds 0 1 2] [--readme]
    python tools/pelvis_findings.py --sensitivity [--perturbations 4] [--readme]
    python tools/pelvis_findings.py --starts [--hikes 0 0.1 0.2 0.3 0.4] [--seeds 0 1 2] [--tables-only] [--readme]

Scores the optimization baselines (``optimal``, ``optimal_unbounded``, ``optimal_no_ground``)
and the hip-hiking PD with ``gaitgym``'s evaluation loop at ``swing_duration`` 0.45 and 0.60 s
(the source's two) and writes ``results/PelvisSwingAssist-v0/findings.md``: the tilt's share of
the effort, the peak swivel against its +-30 deg bound, the foot's clearance and scuffing, the
final heel error.  ``--readme`` also copies the table into the pelvis env's documentation page
(``docs/envs/PelvisSwingAssist-v0.md``, between the ``pelvis-findings`` markers; once the README's).

``--sensitivity`` asks how far the optimization baselines are a property of the problem rather
than of SLSQP's path: each variant's plan at the nominal 0.45 s swing is solved unperturbed and
from ``--perturbations`` start guesses perturbed by a relative 1e-12 (seeds 1, 2, ...: the size of
the last-bit differences another CPU makes), and the spread of the plan's heel error, effort and
objective is written to ``results/PelvisSwingAssist-v0/sensitivity.md`` (``--readme``: between the
``pelvis-sensitivity`` markers).  A variant whose spread is wide has no reproducible value.

``--starts`` makes each finding a distribution: every variant is solved from each of ``--hikes``
PD start guesses alone (hip-hiking amplitudes, rad) at both swing durations and on both passive
models (the springs linearized per control step, and ``passive_substeps``: exact at every physics
step), and each solution is replayed on ``--seeds`` (start noise) and scored.  It writes
``results/PelvisSwingAssist-v0/starts.md`` (``--readme``: between the ``pelvis-starts`` markers):
per variant the heel error over starts and seeds (min, median, max), the best optimum's (the start
with the lowest objective), the share of episodes that scuff, and -- per finding -- in how many of
the paired (start, seed) episodes it holds and the best optima's paired difference over the seeds
(the finding holds where every seed's difference has its sign and their mean is at least 1 mm).
The raw results go to ``starts.json`` beside it; ``--tables-only`` rebuilds the tables from them.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

from gaitgym.training.evaluate import evaluate, summarize

ROOT = Path(__file__).resolve().parents[1]
ID = "gaitgym/PelvisSwingAssist-v0"
POLICIES = ("optimal", "optimal_unbounded", "optimal_no_ground", "pd")
COLUMNS = (
    ("final_position_error", "final heel error (mm)"),
    ("robot_effort", "effort (N² m² s)"),
    ("tilt_effort_share", "tilt share"),
    ("peak_swivel", "peak swivel (deg)"),
    ("min_foot_clearance", "min clearance (mm)"),
    ("scuff_duration", "scuffing (s)"),
)
START, END = "<!-- pelvis-findings:start -->", "<!-- pelvis-findings:end -->"
SENSITIVITY = "<!-- pelvis-sensitivity:start -->", "<!-- pelvis-sensitivity:end -->"
VARIANTS = (("optimal", {}), ("optimal_unbounded", {"swivel_bounded": False}), ("optimal_no_ground", {"ground": False}))
LAST_BITS = 1e-12  # relative start perturbation: another CPU's last bits
STARTS = "<!-- pelvis-starts:start -->", "<!-- pelvis-starts:end -->"
MODELS = (("linearized", False), ("exact", True))


def table(seeds) -> str:
    lines = ["| swing | policy | " + " | ".join(label for _, label in COLUMNS) + " |", "|---|---|" + "---|" * len(COLUMNS)]
    for duration in (0.45, 0.60):
        results = evaluate(ID, POLICIES, seeds, 1, {"swing_duration": duration}, record=False)
        rows = {(r.policy, r.metric): r for r in summarize(results, {})}
        for policy in POLICIES:
            cells = [f"{rows[(policy, m)].mean:.3g}" for m, _ in COLUMNS]
            lines.append(f"| {duration:.2f} s | {policy} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def sensitivity(perturbations: int) -> str:
    """Each optimization variant's plan, unperturbed and from ``perturbations`` perturbed starts."""
    import gymnasium as gym

    from gaitgym.policies.swing_optimization import optimize_swing

    config = gym.make(ID).unwrapped.config
    lines = ["| variant | heel error (mm): unperturbed | perturbed starts: min | median | max | effort (N² m² s): min | max "
             "| objective: unperturbed | min perturbed |", "|---|---|---|---|---|---|---|---|---|"]  # fmt: skip
    for name, options in VARIANTS:
        plans = [optimize_swing(config, **options, start_perturbation=LAST_BITS * (k > 0), perturbation_seed=k)
                 for k in range(perturbations + 1)]  # fmt: skip
        error = [1e3 * p.final_position_error for p in plans]
        effort = [p.effort for p in plans]
        perturbed = sorted(error[1:])
        best = min(p.objective for p in plans[1:])
        lines.append(f"| {name} | {error[0]:.1f} | {perturbed[0]:.1f} | {perturbed[len(perturbed) // 2]:.1f} | {perturbed[-1]:.1f} "
                     f"| {min(effort):.3g} | {max(effort):.3g} | {plans[0].objective:.4g} | {best:.4g} |")  # fmt: skip
        print(lines[-1], file=sys.stderr, flush=True)
    return "\n".join(lines)


def _solutions(duration: float, exact: bool, hikes, seeds) -> dict:
    """{variant: [(objective, [episode metrics per seed]) per start]} at one swing duration and passive model."""
    import gymnasium as gym

    from gaitgym.policies.pelvis import OptimalSwing
    from gaitgym.training.evaluate import run_episode

    out = {}
    for name, options in VARIANTS:
        out[name] = []
        for hike in hikes:
            env = gym.make(ID, swing_duration=duration, passive_substeps=exact)
            policy = OptimalSwing(env, starts=(hike,), **options)
            episodes = [run_episode(env, policy, seed)[0] for seed in seeds]
            out[name].append((policy.plan.objective, episodes))
            env.close()
            print(f"{duration:.2f} s {'exact' if exact else 'linearized'} {name} hike {hike}: objective {policy.plan.objective:.4g}, "
                  f"heel {np.mean([e['final_position_error'] for e in episodes]):.1f} mm", file=sys.stderr, flush=True)  # fmt: skip
    return out


# the source's findings as comparisons of paired episodes (same start guess, same seed): (label, variant, baseline, sign of
# variant - baseline heel error that the finding predicts)
FINDINGS = (
    ("ground: without the constraint the heel lands farther", "optimal_no_ground", "optimal", +1),
    ("swivel bound: without it the heel lands closer", "optimal_unbounded", "optimal", -1),
)
SAME = 1.0  # mm: paired differences of the best optima smaller than this (in mean) are no difference


def solve_starts(hikes, seeds) -> dict:
    """Every (swing, passive model, variant, start) solved and replayed: a JSON-ready record."""
    runs = []
    for duration in (0.45, 0.60):
        for model, exact in MODELS:
            for name, solutions in _solutions(duration, exact, hikes, seeds).items():
                for hike, (objective, episodes) in zip(hikes, solutions):
                    runs.append({"swing": duration, "model": model, "variant": name, "hike": hike, "objective": objective,
                                 "heel_error_mm": [e["final_position_error"] for e in episodes],
                                 "scuff_s": [e["scuff_duration"] for e in episodes]})  # fmt: skip
    return {"hikes": list(hikes), "seeds": list(seeds), "runs": runs}


def starts_table(record: dict) -> str:
    """Each variant's heel error as a distribution over start guesses and seeds, both passive models,
    and each finding on paired episodes: over all starts, and for the best optima (lowest objective)."""
    lines = ["| swing | passive model | variant | heel error (mm): min | median | max | best optimum | episodes scuffing |",
             "|---|---|---|---|---|---|---|---|"]  # fmt: skip
    verdicts = ["| swing | passive model | finding | paired episodes where it holds | best optima: paired difference (mm), "
                "mean [min, max] over seeds | verdict |", "|---|---|---|---|---|---|"]  # fmt: skip
    for duration in (0.45, 0.60):
        for model, _ in MODELS:
            errors, best = {}, {}
            for name, _ in VARIANTS:
                runs = [r for r in record["runs"] if (r["swing"], r["model"], r["variant"]) == (duration, model, name)]
                errors[name] = np.array([r["heel_error_mm"] for r in runs])  # (starts, seeds)
                best[name] = errors[name][int(np.argmin([r["objective"] for r in runs]))]
                scuffing = np.mean([t > 0 for r in runs for t in r["scuff_s"]])
                q = np.percentile(errors[name], [0, 50, 100])
                lines.append(f"| {duration:.2f} s | {model} | {name} | {q[0]:.1f} | {q[1]:.1f} | {q[2]:.1f} | {best[name].mean():.1f} "
                             f"| {scuffing:.0%} |")  # fmt: skip
            for label, variant, base, sign in FINDINGS:
                paired = np.sign(errors[variant] - errors[base]) == sign
                diff = best[variant] - best[base]
                if abs(diff.mean()) < SAME or len(set(np.sign(diff))) > 1:
                    verdict = "no consistent difference"
                else:
                    verdict = "holds" if np.sign(diff.mean()) == sign else "reversed"
                verdicts.append(f"| {duration:.2f} s | {model} | {label} | {paired.sum()} of {paired.size} "
                                f"| {diff.mean():+.1f} [{diff.min():+.1f}, {diff.max():+.1f}] | {verdict} |")  # fmt: skip
    return "\n".join(lines) + "\n\n" + "\n".join(verdicts)


def _into_readme(markers, body: str) -> None:
    """Write ``body`` between ``markers`` in the page that holds them (the pelvis env's)."""
    page = ROOT / "docs" / "envs" / "PelvisSwingAssist-v0.md"
    head, rest = page.read_text().split(markers[0], 1)
    _, tail = rest.split(markers[1], 1)
    page.write_text(f"{head}{markers[0]}\n{body}\n{markers[1]}{tail}")
    print(f"updated {page.relative_to(ROOT)}")


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--seeds", nargs="+", type=int, default=[0, 1, 2])
    parser.add_argument("--readme", action="store_true", help="also write the table into docs/envs/PelvisSwingAssist-v0.md")
    parser.add_argument("--sensitivity", action="store_true", help="the optimization variants under last-bit start perturbations")
    parser.add_argument("--perturbations", type=int, default=4, help="--sensitivity: perturbed starts per variant (default 4)")
    parser.add_argument("--starts", action="store_true", help="each finding over start guesses, seeds and both passive models")
    parser.add_argument("--hikes", nargs="+", type=float, default=[0.0, 0.1, 0.2, 0.3, 0.4],
                        help="--starts: the PD hip-hiking amplitudes (rad) whose moments start SLSQP, one solve each")  # fmt: skip
    parser.add_argument("--tables-only", action="store_true",
                        help="--starts: the tables from the last run's results/.../starts.json, without solving")  # fmt: skip
    args = parser.parse_args(argv)
    if args.starts:
        raw = ROOT / "results" / "PelvisSwingAssist-v0" / "starts.json"
        if args.tables_only:
            if not raw.exists():
                parser.error(f"--tables-only needs {raw.relative_to(ROOT)} from an earlier --starts run")
            record = json.loads(raw.read_text())
            args.hikes, args.seeds = record["hikes"], record["seeds"]
        else:
            record = solve_starts(args.hikes, args.seeds)
            raw.parent.mkdir(parents=True, exist_ok=True)
            raw.write_text(json.dumps(record, indent=1))
        text = starts_table(record)
        note = (f"Each variant solved from each PD start guess alone (hip hiking {', '.join(f'{h:g}' for h in args.hikes)} rad) "
                f"and replayed on seeds {args.seeds} (±0.02 rad start noise): {len(args.hikes) * len(args.seeds)} episodes per row; "
                "best optimum: the start with the lowest objective, mean over the seeds; a finding is compared on paired episodes "
                "(same start guess, same seed). From `python tools/pelvis_findings.py --starts`.")  # fmt: skip
        return _publish("starts.md", STARTS, text, note, args.readme)
    if args.sensitivity:
        if args.perturbations < 1:
            parser.error(f"--perturbations must be at least 1, got {args.perturbations}")
        text = sensitivity(args.perturbations)
        note = (f"The plan at the nominal 0.45 s swing, noise-free: unperturbed and from {args.perturbations} start guesses "
                f"perturbed by a relative {LAST_BITS:g} (`python tools/pelvis_findings.py --sensitivity`).")  # fmt: skip
        return _publish("sensitivity.md", SENSITIVITY, text, note, args.readme)
    text = table(args.seeds)
    note = f"Mean over seeds {args.seeds} (one episode each, ±0.02 rad start noise), from `python tools/pelvis_findings.py`."
    return _publish("findings.md", (START, END), text, note, args.readme)


def _publish(name: str, markers, text: str, note: str, readme: bool) -> int:
    """Write a table and its note to ``results/PelvisSwingAssist-v0/<name>`` (and, with ``readme``,
    between ``markers`` on the pelvis page); print the table."""
    out = ROOT / "results" / "PelvisSwingAssist-v0" / name
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(f"{text}\n\n{note}\n")
    print(text)
    if readme:
        _into_readme(markers, f"{text}\n\n{note}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
