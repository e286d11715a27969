"""Copy the comparison tables of ``results/<EnvName>/compare.md`` and ``robustness.md`` into the
documentation's results page (``docs/results.md``), the shipped policies' model cards into the
learned-vs-classical table (there and in the README), the output of ``gaitgym limit-cycle
--continuation`` into the CompassGait page, the last runs of ``tools/pelvis_findings.py`` (where
present in ``results/PelvisSwingAssist-v0/``) into the pelvis page, and the last runs of ``benchmarks/env_step.py``,
``benchmarks/vec_env.py``, ``benchmarks/cold_start.py``, ``benchmarks/training_time.py`` and ``benchmarks/policy_inference.py``
(``results/benchmarks/``, where present) into the benchmarks and deployment pages, and the last
``make reproduce``'s clock (``results/reproduce/timing.md``) into the reproducing page: each
between its markers, in whichever file holds them.

make demo && python tools/update_readme_results.py            # rewrite the generated sections
make demo && python tools/update_readme_results.py --check    # only say which rows no longer reproduce
python tools/update_readme_results.py --cards                 # only the tables from the cards (and training_runs/)
python tools/update_readme_results.py --check --sections pelvis-starts   # only some sections

``--check`` regenerates the sections without writing and compares them with the files row by row
(a row: its table's title and header, and its first cell; for the limit cycles its first three).
Every number of a row must reproduce within :data:`TOLERANCE` of its section -- a relative share
of the README's value, or one unit of its last printed digit, whichever is larger -- and a
``mean [low, high]`` cell's numbers also pass within the width of the interval printed with it
(the spread over the seeds the table scored: rows on a fragile optimum, such as the pelvis
optimum's variants, reproduce only that well).  The benchmark sections are timings of one
machine and are not checked.  Exits 1 naming each row that differs, or a row missing on either side.
"""

from __future__ import annotations

import argparse
import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
START, END = "<!-- results:start -->", "<!-- results:end -->"
CYCLES = "<!-- limit-cycle:start -->", "<!-- limit-cycle:end -->"
ROBUSTNESS = "<!-- robustness:start -->", "<!-- robustness:end -->"
LEARNED = "<!-- learned:start -->", "<!-- learned:end -->"
THRESHOLD = "<!-- threshold:start -->", "<!-- threshold:end -->"
_BENCHMARK_NAMES = ("env_step", "vec_env", "cold_start", "policy_inference", "training_time")
BENCHMARKS = {n: (f"<!-- {n}:start -->", f"<!-- {n}:end -->") for n in _BENCHMARK_NAMES}
# how long the last `make reproduce` took, stage by stage (tools/reproduce.py writes it): a timing, not checked
REPRODUCE_TIMING = ("<!-- reproduce-timing:start -->", "<!-- reproduce-timing:end -->")
# per checked section: the relative tolerance of a reproduced number (above one unit of its last printed
# digit).  The comparison tables are means over seeded episodes of deterministic controllers and
# policies: another CPU moves them by last bits that the contact dynamics grow, far below 1 %.
# The pelvis tables (tools/pelvis_findings.py) are solved optima replayed on seeded episodes: SLSQP's
# path moves a variant's optimum by last bits of its start (its sensitivity table), so 1 % as well.
PELVIS = {name: (f"<!-- {name}:start -->", f"<!-- {name}:end -->") for name in ("pelvis-findings", "pelvis-sensitivity", "pelvis-starts")}
_PELVIS_RESULTS = {"pelvis-findings": "findings.md", "pelvis-sensitivity": "sensitivity.md", "pelvis-starts": "starts.md"}
TOLERANCE = {"results": 0.01, "robustness": 0.01, "learned": 0.01, "threshold": 0.01, "limit-cycle": 1e-3,
             **dict.fromkeys(PELVIS, 0.01)}  # fmt: skip
SECTIONS = {"results": (START, END), "robustness": ROBUSTNESS, "learned": LEARNED, "threshold": THRESHOLD, "limit-cycle": CYCLES,
            **PELVIS}  # fmt: skip
_NUMBER = re.compile(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?")
_INTERVAL = re.compile(r"^\s*(\S+) \[(\S+), (\S+)\]\s*$")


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
    from gaitgym.training.contenders import matched_speed

    head = ("| env | shipped policy | primary metric | best baseline | learned | ratio | per training seed "
            "| suite: best baseline | learned | ratio |")  # fmt: skip
    lines, said = [head, "|---|---|---|---|---|---|---|---|---|---|"], []
    for card_path in sorted(PRETRAINED_DIR.glob("*/card.yaml")):
        card = yaml.safe_load(card_path.read_text())
        said.append(card_summary(card))
        p, r = card.get("primary_metric"), card.get("robustness")
        if p is None or r is None:
            lines.append(f"| {card['env_id']} | {card['algo'].upper()} | (card written before primary metrics were measured) |||||||| ")
            continue
        policy = card["algo"].upper() + (f" + residual on {card['residual_base']}" if card.get("residual_base") else "")
        best_suite = r["suite_mean"][r["best_baseline"]]
        seeds = ", ".join(f"{seed}: {value:.3g}" for seed, value in (p.get("per_training_seed") or {}).items())
        agg = card.get("over_training_seeds")
        if agg:  # the recipe over its training seeds, on the card's evaluation seeds (tools/ship_pretrained.py --training-runs)
            i = agg["iqm"]
            per_seed = ", ".join(f"{r['seed']}: {r['mean']:.3g}" for r in agg["runs"])
            seeds = f"IQM {i['value']:.3g} [{i['low']:.3g}, {i['high']:.3g}]{_covers(i)} over {per_seed}"
        speed = p.get("speed_ratio_to_best_baseline")
        apart = speed is not None and not matched_speed(speed, 1.0)  # (a card shipped before the rule of training/contenders.py)
        ratio = f"{p['ratio_to_best_baseline']:.2f}" + (f" (at {speed:.2f}x its speed: not matched)" if apart else "")
        lines.append(
            f"| {card['env_id']} | {policy}, {card['timesteps'] / 1e3:.0f} k steps | {p['name']} ({p['unit']}) | "
            f"{p['best_baseline']} {p['best_baseline_value']:.3g} | {p['pretrained']:.3g} | {ratio} | {seeds} | "
            f"{r['best_baseline']} {best_suite:.3g} | {r['suite_mean']['pretrained']:.3g} | {r['ratio_to_best_baseline']:.2f} |"
        )
    intro = "What each card says (better or worse by the means, lower is better):"
    return "\n".join(lines) + f"\n\n{intro}\n\n" + "\n".join(line for line in said if line)


def time_to_threshold(envs=None) -> str:
    """Per shipped env (or those of ``envs``, names such as ``Biped-v0``): when each of its training
    runs (``training_runs/<Env>/``, their logs) first reached the card's best baseline on its own
    evaluation episodes (:mod:`gaitgym.training.threshold`)."""
    import numpy as np
    import yaml

    from gaitgym.policies import PRETRAINED_DIR
    from gaitgym.training.threshold import time_to_threshold as reached

    lines = ["| env | threshold: the card's best baseline, on each run's evaluation episodes | runs that reach it "
             "| steps (median [min, max] of those) | wall clock (s) | each run: steps / s (total steps / s) |",
             "|---|---|---|---|---|---|"]  # fmt: skip

    def spread(values, fmt):
        return f"{fmt(np.median(values))} [{fmt(min(values))}, {fmt(max(values))}]" if values else "—"

    def when(r):
        return "never" if r.steps is None else f"{'≤ ' * r.at_first_evaluation}{r.steps / 1e3:.0f} k / {r.seconds:.0f}"

    for card_path in sorted(PRETRAINED_DIR.glob("*/card.yaml")):
        card = yaml.safe_load(card_path.read_text())
        p, env = card.get("primary_metric") or {}, card["env_id"].split("/")[-1]
        if envs is not None and env not in envs:
            continue
        runs = sorted(d for d in (ROOT / "training_runs" / env).glob("*") if (d / "logs").is_dir())
        if not p or not runs:
            lines.append(f"| {card['env_id']} | {p.get('best_baseline', '?')} | (no training logs in training_runs/{env}) ||||")
            continue
        rows = reached(runs, p["best_baseline"], p["name"], p["unit"])
        hit = [r for r in rows if r.steps is not None]
        each = ", ".join(f"{r.seed}: {when(r)} ({r.total_steps / 1e3:.0f} k / {r.total_seconds:.0f})" for r in rows)
        steps = spread([r.steps for r in hit], lambda v: f"{v / 1e3:.0f} k")
        seconds = spread([r.seconds for r in hit], lambda v: f"{v:.0f}")
        reach = f"{len(hit)} of {len(rows)}"
        lines.append(f"| {card['env_id']} | {p['best_baseline']} ({p['name']}) | {reach} | {steps} | {seconds} | {each} |")
    return "\n".join(lines)


def _covers(interval: dict) -> str:
    """`` (covers 0.92)``: an IQM interval's measured coverage (gaitgym.training.aggregate.iqm_coverage), where the card has it."""
    return f" (covers {interval['coverage']:.2f})" if interval.get("coverage") is not None else ""


def _events(counts: dict | None) -> str:
    """:func:`~gaitgym.training.safety.events_cell` of a card's counts (a card shipped before they
    were recorded says where they are)."""
    from gaitgym.training.safety import events_cell

    return events_cell(counts) if counts else "not in its card.yaml (the card's README lists them)"


def card_summary(card: dict) -> str:
    """One line of what a model card says, in words and its own numbers: win or loss against the
    best baseline at nominal and on the suite, how many training seeds beat the reference, and the
    safety events of the shipped policy and its residual base at nominal."""
    p, r = card.get("primary_metric"), card.get("robustness")
    if p is None or r is None or p.get("ratio_to_best_baseline") is None:
        return ""

    def verdict(ratio: float) -> str:  # (by the means; their intervals are on the card)
        return "better" if ratio < 1 else "worse"

    name = card["env_id"].split("/")[-1]
    nominal, suite = p["ratio_to_best_baseline"], r["ratio_to_best_baseline"]
    line = (f"- {name}: at nominal {nominal:.2f}x `{p['best_baseline']}` ({verdict(nominal)}), on the suite "
            f"{suite:.2f}x `{r['best_baseline']}` ({verdict(suite)});")  # fmt: skip
    agg = card.get("over_training_seeds")
    if agg:
        n, ref, norm = len(agg["runs"]), agg["reference"]["policy"], agg["iqm_normalized"]
        line += (f" over {n} training seeds {agg['better_than_reference']} of {n} runs beat `{ref}` (normalized IQM "
                 f"{norm['value']:.2f} [{norm['low']:.2f}, {norm['high']:.2f}]{_covers(norm)});")  # fmt: skip
        if all("events" in run for run in agg["runs"]):
            hit = [f"{run['seed']} ({_events(run['events'])})" for run in agg["runs"] if any(k for k, _ in run["events"].values())]
            line += f" safety events in the runs of seed {', '.join(hit)};" if hit else " no run has a safety event;"
        else:
            line += " the runs' safety events are in `training_seeds.md`;"
    else:
        seeds = ", ".join(str(s) for s in (p.get("per_training_seed") or {}))
        line += f" trained for seed(s) {seeds} only, no aggregate over training seeds;"
    events = card["evaluation"].get("safety_events")
    base = card.get("residual_base")
    line += f" safety events at nominal: the shipped policy {_events((events or {}).get('pretrained'))}"
    if base and events and base in events:
        line += f", its base `{base}` {_events(events[base])}"
    return line + "."


def _section(text: str, markers) -> str:
    """What lies between ``markers`` in ``text`` ("" where the file does not hold that section)."""
    return text.split(markers[0], 1)[1].split(markers[1], 1)[0] if markers[0] in text else ""


def _rows(section: str) -> dict[tuple, list[str]]:
    """The table rows of a section by (env, title, header, first cell -- the first two where the
    first repeats in a table): their cells; a text line with numbers is a one-cell row."""
    rows, env, title, header = {}, "", "", ""
    for line in section.splitlines():
        if not line.startswith("|"):
            header = ""  # a table ends at the first line that is not one of its rows
            if line.startswith("**"):
                env, title = line.strip(), ""
            elif line.strip():
                title = line.strip()
                if _NUMBER.search(title):  # a sentence with numbers (a stability boundary): a row of its own
                    rows[(env, "", "text", _NUMBER.sub("#", title))] = [title]
            continue
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if set("".join(cells)) <= set("-: "):
            continue  # the separator row
        if not header:
            header, firsts = line.strip(), set()
            continue
        key = (env, title, header, cells[0])
        if key in rows or cells[0] in firsts:  # the first cell repeats: as many leading cells as make the row's key unique
            width = 2
            while (env, title, header, *cells[:width]) in rows and width < len(cells):
                width += 1
            key = (env, title, header, *cells[:width])
        firsts.add(cells[0])
        rows[key] = cells
    return rows


def _unit(number: str) -> float:
    """One unit of the last printed digit of ``number`` (``0.0895`` -> 1e-4, ``2.31e+04`` -> 100)."""
    mantissa, _, exponent = number.lower().partition("e")
    decimals = len(mantissa.split(".")[1]) if "." in mantissa else 0
    return 10.0 ** (int(exponent or 0) - decimals)


def _cell_agrees(old: str, new: str, rel: float) -> bool:
    if old == new:
        return True
    old_numbers, new_numbers = _NUMBER.findall(old), _NUMBER.findall(new)
    if len(old_numbers) != len(new_numbers) or _NUMBER.sub("#", old) != _NUMBER.sub("#", new):
        return False  # other words, or another count of numbers
    interval = _INTERVAL.match(old)
    spread = abs(float(interval.group(3)) - float(interval.group(2))) if interval else 0.0
    return all(abs(float(b) - float(a)) <= max(rel * abs(float(a)), _unit(a), spread) + 1e-12
               for a, b in zip(old_numbers, new_numbers))  # fmt: skip


def differences(readme: str, regenerated: str, names=None) -> list[str]:
    """What of the checked sections of ``readme`` (the README or a page) the ``regenerated`` text
    does not reproduce (``names``: only those sections)."""
    out = []
    for name, markers in SECTIONS.items():
        if names is not None and name not in names:
            continue
        old, new = _rows(_section(readme, markers)), _rows(_section(regenerated, markers))
        for key in old.keys() | new.keys():
            where = " ".join(k for k in key[:2] if k) + ("" if key[2] == "text" else " | " + " | ".join(key[3:]))
            label = f"{name}: {where.strip()}".replace("**", "")
            if key not in new or key not in old:
                out.append(f"{label}: {'only in the file' if key not in new else 'not in the file'}")
                continue
            heads = key[2].strip("|").split("|") if key[2] != "text" else [""]
            bad = [(h, a, b) for h, a, b in zip(heads, old[key], new[key]) if not _cell_agrees(a, b, TOLERANCE[name])]
            if len(old[key]) != len(new[key]):
                bad.append(("cells", len(old[key]), len(new[key])))
            for header, a, b in bad:
                out.append(f"{label}: {header.strip()} {a} -> {b}")
    return sorted(out)


def _tables(text: str) -> list[str]:
    """The Markdown tables of a comparison page, each after its title line where it has one (the
    first, the metrics, has none: the section's preamble says what it is)."""
    import itertools

    out, title = [], ""
    for is_table, block in itertools.groupby(text.splitlines(), key=lambda line: line.startswith("|")):
        lines = list(block)
        if is_table:
            out.append((f"{title}\n\n" if title and out else "") + "\n".join(lines))
        else:
            title = next((line for line in reversed(lines) if line.strip()), "")
    return out


def generated() -> dict[tuple[str, str], str] | None:
    """Every generated section's content by its markers, from ``results/`` and the model cards
    (None, with a message, where ``make demo`` has not written them); a benchmark table whose
    report is missing is left out (its page keeps its last one)."""
    from gaitgym.envs import ALL_ENV_IDS

    parts, robust = [], []
    for env_id in ALL_ENV_IDS:
        folder = ROOT / "results" / env_id.split("/")[-1]
        if not (folder / "compare.md").is_file() or not (folder / "robustness.md").is_file():
            print(f"missing {folder}/compare.md or robustness.md: run `make demo` first", file=sys.stderr)
            return None
        parts.append(f"**{env_id}**\n\n" + "\n\n".join(_tables((folder / "compare.md").read_text())))
        sections = (folder / "robustness.md").read_text().split("\n## ")[1:]  # drop the file's title and preamble
        titled = [f"*{head}*\n{body}" for head, _, body in (section.strip().partition("\n") for section in sections)]
        robust.append(f"**{env_id}**\n\n" + "\n\n".join(titled))
    out = {(START, END): "\n\n".join(parts), ROBUSTNESS: "\n\n".join(robust), LEARNED: learned_vs_classical(),
           THRESHOLD: time_to_threshold()}  # fmt: skip
    for name, markers in BENCHMARKS.items():
        report = ROOT / "results" / "benchmarks" / f"{name}.md"
        if report.is_file():
            out[markers] = report.read_text().strip()
        else:
            print(f"no {report.relative_to(ROOT)}: the docs keep the last {name} table (python benchmarks/{name}.py)", file=sys.stderr)
    out[CYCLES] = limit_cycles()
    out.update(pelvis_tables())
    timing = ROOT / "results" / "reproduce" / "timing.md"
    if timing.is_file():
        out[REPRODUCE_TIMING] = timing.read_text().strip()
    return out


def pelvis_tables() -> dict:
    """The pelvis page's tables from ``tools/pelvis_findings.py``'s last runs (``results/PelvisSwingAssist-v0/``),
    where present (the page keeps the last ones otherwise: they are not ``make demo``'s)."""
    folder = ROOT / "results" / "PelvisSwingAssist-v0"
    return {PELVIS[name]: (folder / file).read_text().strip() for name, file in _PELVIS_RESULTS.items() if (folder / file).is_file()}


def apply(text: str, sections: dict) -> str:
    """``text`` with each generated section it holds replaced (the others are not its)."""
    for markers, content in sections.items():
        if markers[0] in text:
            text = _replace(text, markers, content)
    return text


def regenerate(text: str) -> str | None:
    """``text`` (the README or a documentation page) with its generated sections regenerated."""
    sections = generated()
    return None if sections is None else apply(text, sections)


def documents() -> list[Path]:
    """The files that hold generated sections: the README and the documentation's pages."""
    pages = [p for p in sorted((ROOT / "docs").rglob("*.md")) if not {"_build", "_generated"} & set(p.relative_to(ROOT / "docs").parts)]
    return [ROOT / "README.md", *pages]


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description="Copy make demo's tables into the README and the docs, or check that they reproduce.")
    parser.add_argument("--check", action="store_true", help="write nothing; list the rows that differ by more than their tolerance")
    parser.add_argument("--sections", nargs="+", choices=sorted(SECTIONS), default=None,
                        help="only these generated sections (written or checked)")  # fmt: skip
    parser.add_argument("--cards", action="store_true",
                        help="only the learned-vs-classical and time-to-threshold tables (from the model cards and training_runs/, "
                        "not from make demo's results/)")  # fmt: skip
    args = parser.parse_args(argv)
    if args.cards:
        sections = {LEARNED: learned_vs_classical(), THRESHOLD: time_to_threshold()}
    elif args.sections and set(args.sections) <= set(PELVIS):
        sections = pelvis_tables()  # (not make demo's: no results/ comparisons needed)
    else:
        sections = generated()
    if sections is None:
        return 1
    if args.sections:
        wanted = {SECTIONS[name] for name in args.sections}
        sections = {markers: content for markers, content in sections.items() if markers in wanted}
    bad = []
    for path in documents():
        text = path.read_text()
        regenerated = apply(text, sections)
        if args.check:
            bad += [f"{path.relative_to(ROOT)}: {line}" for line in differences(text, regenerated, args.sections)]
        elif regenerated != text:
            path.write_text(regenerated)
            print(f"updated {path.relative_to(ROOT)}")
    if args.check:
        for line in bad:
            print(line)
        print(f"{len(bad)} row(s) differ by more than their tolerance" if bad else "every checked table reproduces within its tolerance")
        return 1 if bad else 0
    return 0


if __name__ == "__main__":
    sys.exit(main())
