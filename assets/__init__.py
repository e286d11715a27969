"""Package data: MJCF models (one folder per robot) and gait tables.

Every file the library loads is resolved here, so an installed wheel and a source checkout find
the same files.
"""

from __future__ import annotations

from importlib import resources
from pathlib import Path

__all__ = ["asset_path"]


def asset_path(*parts: str) -> Path:
    """Absolute path of a bundled asset, e.g. ``asset_path("ankle", "ankle.xml")``."""
    path = Path(str(resources.files(__name__).joinpath(*parts)))
    if not path.is_file():
        available = sorted(p.name for p in path.parent.iterdir()) if path.parent.is_dir() else []
        raise FileNotFoundError(f"no bundled asset {'/'.join(parts)!r} (in that folder: {available})")
    return path
