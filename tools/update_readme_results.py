"""Copy the comparison tables of ``results/<EnvName>/compare.md`` into the README's Results
section, and the output of ``gaitgym limit-cycle --continuation`` into the CompassGait section.

make demo && python tools/update_readme_results.py
"""

from __future__ import annotations

import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
START, END = "<!-- results:start -->", "<!-- results:end -->"
CYCLES = "<!-- limit-cycle:start -->", "<!-- limit-cycle:end -->"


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


def main() -> int:
    from gaitgym.envs import ALL_ENV_IDS

    parts = []
    for env_id in ALL_ENV_IDS:
        table = ROOT / "results" / env_id.split("/")[-1] / "compare.md"
        if not table.is_file():
            print(f"missing {table}: run `make demo` first", file=sys.stderr)
            return 1
        rows = [line for line in table.read_text().splitlines() if line.startswith("|")]
        parts.append(f"**{env_id}**\n\n" + "\n".join(rows))
    readme = ROOT / "README.md"
    text = _replace(readme.read_text(), (START, END), "\n\n".join(parts))
    readme.write_text(_replace(text, CYCLES, limit_cycles()))
    print(f"updated {readme}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
