"""Benchmark output: printed, and kept under ``results/benchmarks/<name>.md`` with the machine it
ran on, where ``tools/update_readme_results.py`` copies it into ``docs/benchmarks.md`` (timings
there are a benchmark run's own output, never typed in)."""

from __future__ import annotations

import datetime
import os
import platform
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


class Report:
    def __init__(self, name: str):
        self.path, self.lines = ROOT / "results" / "benchmarks" / f"{name}.md", []

    def line(self, text: str = "") -> None:
        print(text, flush=True)
        self.lines.append(text)

    def save(self) -> Path:
        when = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d")
        provenance = f"Measured {when} on {os.cpu_count()} CPUs ({platform.platform()}, Python {platform.python_version()}), one run:"
        self.path.parent.mkdir(parents=True, exist_ok=True)
        tmp = self.path.with_suffix(".tmp")
        tmp.write_text(provenance + "\n\n" + "\n".join(self.lines).strip() + "\n")
        os.replace(tmp, self.path)  # a run cut short leaves the previous report whole
        print(f"\nwritten to {self.path.relative_to(ROOT)}")
        return self.path
