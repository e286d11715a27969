"""Copy the comparison tables of ``results/<EnvName>/compare.md`` into the README's Results section.

make demo && python tools/update_readme_results.py
"""

from __future__ import annotations

import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
START, END = "<!-- results:start -->", "<!-- results:end -->"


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
    text = readme.read_text()
    head, rest = text.split(START, 1)
    _, tail = rest.split(END, 1)
    readme.write_text(head + START + "\n" + "\n\n".join(parts) + "\n" + END + tail)
    print(f"updated {readme}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
