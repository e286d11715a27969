"""Re-measure the source's findings on PelvisSwingAssist-v0 at both of its swing durations.

    python tools/pelvis_findings.py [--seeds 0 1 2] [--readme]
    python tools/pelvis_findings.py --sensitivity [--perturbations 4] [--readme]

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
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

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
    args = parser.parse_args(argv)
    if args.sensitivity:
        if args.perturbations < 1:
            parser.error(f"--perturbations must be at least 1, got {args.perturbations}")
        text = sensitivity(args.perturbations)
        note = (f"The plan at the nominal 0.45 s swing, noise-free: unperturbed and from {args.perturbations} start guesses "
                f"perturbed by a relative {LAST_BITS:g} (`python tools/pelvis_findings.py --sensitivity`).")  # fmt: skip
        out = ROOT / "results" / "PelvisSwingAssist-v0" / "sensitivity.md"
        out.parent.mkdir(parents=True, exist_ok=True)
        out.write_text(f"{text}\n\n{note}\n")
        print(text)
        if args.readme:
            _into_readme(SENSITIVITY, f"{text}\n\n{note}")
        return 0
    text = table(args.seeds)
    note = f"Mean over seeds {args.seeds} (one episode each, ±0.02 rad start noise), from `python tools/pelvis_findings.py`."
    out = ROOT / "results" / "PelvisSwingAssist-v0" / "findings.md"
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(f"{text}\n\n{note}\n")
    print(text)
    if args.readme:
        _into_readme((START, END), f"{text}\n\n{note}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
