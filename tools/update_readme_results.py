"""Copy the comparison tables of ``results/<EnvName>/compare.md`` and ``robustness.md`` into the
README's Results section, the shipped policies' model cards into its learned-vs-classical table,
the output of ``gaitgym limit-cycle --continuation`` into the CompassGait section, and the last
runs of ``benchmarks/env_step.py`` and ``benchmarks/vec_env.py`` (``results/benchmarks/``, where
present) into its Benchmarks section.

make demo && python tools/update_readme_results.py
"""

from __future__ import annotations

import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
START, END = "<!-- results:start -->", "<!-- results:end -->"
CYCLES = "<!-- limit-cycle:start -->", "<!-- limit-cycle:end -->"
ROBUSTNESS = "<!-- robustness:start -->", "<!-- robustness:end -->"
LEARNED = "<!-- learned:start -->", "<!-- learned:end -->"
BENCHMARKS = {name: (f"<!-- {name}:start -->", f"<!-- {name}:end -->") for name in ("env_step", "vec_env")}


def _replace(text: str, markers, content: str) -> str:
    head, rest = text.split(markers[0], 1)
    _, tail = rest.split(markers[1], 1)
    return head + markers[0] + "\n" + content + "\n" + markers[1] + tail


def limit_cycles() -> str:
    import contextlib
    import io

    from gaitgym.training.cli import main as cli

    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        cli(["limit-cycle", "--continuation"])
    return out.getvalue().strip()


def learned_vs_classical() -> str:
    """One row per shipped policy, from its model card: the primary metric against the best
    baseline at nominal settings and on the robustness suite (ratios below 1: the learned policy
    is better)."""
    import yaml

    from gaitgym.policies import PRETRAINED_DIR

    head = ("| env | shipped policy | primary metric | best baseline | learned | ratio | per training seed "
            "| suite: best baseline | learned | ratio |")  # fmt: skip
    lines = [head, "|---|---|---|---|---|---|---|---|---|---|"]
    for card_path in sorted(PRETRAINED_DIR.glob("*/card.yaml")):
        card = yaml.safe_load(card_path.read_text())
        p, r = card.get("primary_metric"), card.get("robustness")
        if p is None or r is None:
            lines.append(f"| {card['env_id']} | {card['algo'].upper()} | (card written before primary metrics were measured) |||||||| ")
            continue
        policy = card["algo"].upper() + (f" + residual on {card['residual_base']}" if card.get("residual_base") else "")
        best_suite = r["suite_mean"][r["best_baseline"]]
        seeds = ", ".join(f"{seed}: {value:.3g}" for seed, value in (p.get("per_training_seed") or {}).items())
        slow = (p.get("speed_ratio_to_best_baseline") or 1.0) < 0.9
        ratio = f"{p['ratio_to_best_baseline']:.2f}" + (f" (at {p['speed_ratio_to_best_baseline']:.2f}x its speed)" if slow else "")
        lines.append(
            f"| {card['env_id']} | {policy}, {card['timesteps'] / 1e3:.0f} k steps | {p['name']} ({p['unit']}) | "
            f"{p['best_baseline']} {p['best_baseline_value']:.3g} | {p['pretrained']:.3g} | {ratio} | {seeds} | "
            f"{r['best_baseline']} {best_suite:.3g} | {r['suite_mean']['pretrained']:.3g} | {r['ratio_to_best_baseline']:.2f} |"
        )
    return "\n".join(lines)


def main() -> int:
    from gaitgym.envs import ALL_ENV_IDS

    parts, robust = [], []
    for env_id in ALL_ENV_IDS:
        folder = ROOT / "results" / env_id.split("/")[-1]
        if not (folder / "compare.md").is_file() or not (folder / "robustness.md").is_file():
            print(f"missing {folder}/compare.md or robustness.md: run `make demo` first", file=sys.stderr)
            return 1
        rows = [line for line in (folder / "compare.md").read_text().splitlines() if line.startswith("|")]
        parts.append(f"**{env_id}**\n\n" + "\n".join(rows))
        sections = (folder / "robustness.md").read_text().split("\n## ")[1:]  # drop the file's title and preamble
        titled = [f"*{head}*\n{body}" for head, _, body in (section.strip().partition("\n") for section in sections)]
        robust.append(f"**{env_id}**\n\n" + "\n\n".join(titled))
    readme = ROOT / "README.md"
    text = _replace(readme.read_text(), (START, END), "\n\n".join(parts))
    text = _replace(text, ROBUSTNESS, "\n\n".join(robust))
    text = _replace(text, LEARNED, learned_vs_classical())
    for name, markers in BENCHMARKS.items():
        report = ROOT / "results" / "benchmarks" / f"{name}.md"
        if report.is_file():
            text = _replace(text, markers, report.read_text().strip())
        else:
            print(f"no {report.relative_to(ROOT)}: the README keeps its last {name} table (python benchmarks/{name}.py)", file=sys.stderr)
    readme.write_text(_replace(text, CYCLES, limit_cycles()))
    print(f"updated {readme}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
