"""Re-measure the source's findings on PelvisSwingAssist-v0 at both of its swing durations.

    python tools/pelvis_findings.py [--seeds 0 1 2] [--readme]

Scores the optimization baselines (``optimal``, ``optimal_unbounded``, ``optimal_no_ground``)
and the hip-hiking PD with ``gaitgym``'s evaluation loop at ``swing_duration`` 0.45 and 0.60 s
(the source's two) and writes ``results/PelvisSwingAssist-v0/findings.md``: the tilt's share of
the effort, the peak swivel against its +-30 deg bound, the foot's clearance and scuffing, the
final heel error.  ``--readme`` also copies the table into the README (between the
``pelvis-findings`` markers).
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


def table(seeds) -> str:
    lines = ["| swing | policy | " + " | ".join(label for _, label in COLUMNS) + " |", "|---|---|" + "---|" * len(COLUMNS)]
    for duration in (0.45, 0.60):
        results = evaluate(ID, POLICIES, seeds, 1, {"swing_duration": duration}, record=False)
        rows = {(r.policy, r.metric): r for r in summarize(results, {})}
        for policy in POLICIES:
            cells = [f"{rows[(policy, m)].mean:.3g}" for m, _ in COLUMNS]
            lines.append(f"| {duration:.2f} s | {policy} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--seeds", nargs="+", type=int, default=[0, 1, 2])
    parser.add_argument("--readme", action="store_true", help="also write the table into README.md")
    args = parser.parse_args(argv)
    text = table(args.seeds)
    note = f"Mean over seeds {args.seeds} (one episode each, ±0.02 rad start noise), from `python tools/pelvis_findings.py`."
    out = ROOT / "results" / "PelvisSwingAssist-v0" / "findings.md"
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(f"{text}\n\n{note}\n")
    print(text)
    if args.readme:
        readme = ROOT / "README.md"
        head, rest = readme.read_text().split(START, 1)
        _, tail = rest.split(END, 1)
        readme.write_text(f"{head}{START}\n{text}\n\n{note}\n{END}{tail}")
        print(f"updated {readme}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
