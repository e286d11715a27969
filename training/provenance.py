"""What a run records about the software that made it (``versions.yaml``).

gaitgym's own version always; for an editable install from a git checkout also that checkout's
commit and whether it had uncommitted changes.  The checkout is found from the package's install
record (``direct_url.json``, PEP 610) and must be the folder the imported ``gaitgym`` comes from,
so a virtual environment that lives inside some other repository never records that
repository's commit.  A wheel install records no commit: its files are not a working tree.
"""

from __future__ import annotations

import json
import os
import platform
import subprocess
import sys
from importlib import metadata
from pathlib import Path
from urllib.parse import unquote, urlparse

__all__ = ["source_checkout", "versions"]

_DISTRIBUTIONS = ("gaitgym", "numpy", "mujoco", "gymnasium", "stable-baselines3", "sb3-contrib", "torch")


def source_checkout() -> Path | None:
    """The source tree of an editable gaitgym install (``None`` for a wheel or an unknown origin)."""
    import gaitgym

    # the install record is in the installed dist-info; a source tree's own gaitgym.egg-info (found
    # first when Python runs in the checkout) has none
    records = [d.read_text("direct_url.json") for d in metadata.distributions(name="gaitgym")]
    record = next((r for r in records if r), None)
    if record is None:
        return None
    info = json.loads(record)
    url = urlparse(info.get("url", ""))
    if url.scheme != "file" or not info.get("dir_info", {}).get("editable"):
        return None
    tree = Path(unquote(url.path)).resolve()
    if Path(gaitgym.__file__).resolve().parent.parent != tree:  # the record is of another copy
        return None
    return tree


def _git(tree: Path, *args: str) -> str | None:
    try:
        out = subprocess.run(["git", *args], cwd=tree, capture_output=True, text=True, timeout=10)
    except (OSError, subprocess.SubprocessError):
        return None
    return out.stdout.strip() if out.returncode == 0 else None


def versions() -> dict:
    """Python, platform, library versions and gaitgym's provenance (install kind, commit)."""
    out = {"python": sys.version.split()[0], "platform": platform.platform(), "machine": platform.machine(), "cpus": os.cpu_count()}
    for dist in _DISTRIBUTIONS:
        try:
            out[dist] = metadata.version(dist)
        except metadata.PackageNotFoundError:
            out[dist] = None
    tree = source_checkout()
    out["gaitgym_install"] = "editable" if tree else "wheel"
    out["git_commit"] = out["git_dirty"] = None
    # the checkout must be a repository of its own (its top level), not a folder inside another one
    if tree is not None and _git(tree, "rev-parse", "--show-toplevel") == str(tree):
        out["git_commit"] = _git(tree, "rev-parse", "HEAD")
        status = _git(tree, "status", "--porcelain")
        out["git_dirty"] = None if status is None else bool(status)
    return out
