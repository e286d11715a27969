"""Sphinx configuration: Markdown pages (MyST), Furo (the theme Gymnasium's documentation uses),
the CLI reference from the argument parser (sphinx-argparse); pages generated from the code first."""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from generate import generate  # noqa: E402

generate()

project = "gaitgym"
author = "the gaitgym developers"
copyright = "2026, the gaitgym developers"
extensions = ["myst_parser", "sphinxarg.ext"]
source_suffix = {".md": "markdown"}
myst_heading_anchors = 3
html_theme = "furo"
html_title = "gaitgym"
exclude_patterns = ["_build", "_generated/help", "_generated/core.md"]  # included into pages, not pages themselves
