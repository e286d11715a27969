"""Pages the documentation generates from the code, so that they cannot disagree with it.

* ``_generated/help/<EnvName>.md`` -- each env's class docstring: the text ``help(env.unwrapped)``
  shows (Gymnasium's layout; its Arguments table is generated from the env's config class);
* ``_generated/core.md`` -- the design of ``gaitgym.envs.core`` and the training modules, from
  their module docstrings;
* ``_generated/cards/<EnvName>.md`` -- the shipped policies' model cards (``tools/ship_pretrained.py``
  writes them) with their learning curves;
* ``_generated/reproduce_stages.md`` -- what each stage of ``make reproduce`` re-derives, from
  ``tools/reproduce.py``'s docstring (read as text: the tool is not imported).

``conf.py`` runs :func:`generate` before every build; ``make docs`` builds with warnings as errors.
"""

from __future__ import annotations

import importlib
import inspect
import pkgutil
import re
import shutil
from pathlib import Path

HERE = Path(__file__).resolve().parent
OUT = HERE / "_generated"


def _demote(text: str, levels: int) -> str:
    """Markdown headings ``levels`` deeper (outside code fences)."""
    out, fence = [], False
    for line in text.splitlines():
        if line.startswith("```"):
            fence = not fence
        if not fence and re.match(r"^#{1,5} ", line):
            line = "#" * levels + line
        out.append(line)
    return "\n".join(out)


def env_help(env_id: str) -> str:
    import gymnasium as gym
    from gymnasium.envs.registration import load_env_creator

    cls = load_env_creator(gym.spec(env_id).entry_point)
    return f"## Reference: `help(env.unwrapped)`\n\n{_demote(inspect.getdoc(cls), 1)}\n"


def core_design() -> str:
    import gaitgym.envs.core
    import gaitgym.training

    lines = ["## Modules", ""]
    for package in (gaitgym.envs.core, gaitgym.training):
        for info in sorted(pkgutil.iter_modules(package.__path__), key=lambda m: m.name):
            name = f"{package.__name__}.{info.name}"
            try:
                module = importlib.import_module(name)
            except ImportError:  # a training module without the [train] extra: named, not described
                lines += [f"### `{name}`", "", "(needs the `[train]` extra to import)", ""]
                continue
            doc = inspect.getdoc(module) or "(no docstring)"
            lines += [f"### `{name}`", "", _demote(doc, 3), ""]
    return "\n".join(lines)


def cards() -> list[str]:
    """Copy each shipped policy's card (and its images) to ``_generated/cards/<EnvName>/card.md``."""
    from gaitgym.policies import PRETRAINED_DIR

    names = []
    for folder in sorted(p for p in PRETRAINED_DIR.iterdir() if (p / "README.md").is_file()):
        target = OUT / "cards" / folder.name
        target.mkdir(parents=True)
        (target / "card.md").write_text((folder / "README.md").read_text())
        for image in folder.glob("*.png"):
            shutil.copyfile(image, target / image.name)
        names.append(folder.name)
    return names


def reproduce_stages() -> str:
    """The stage list of ``tools/reproduce.py``'s module docstring, in Markdown."""
    import ast

    doc = ast.get_docstring(ast.parse((HERE.parent / "tools" / "reproduce.py").read_text()))
    stages = "* ``" + doc.split("* ``", 1)[1].split("\n\nEach check", 1)[0]
    return stages.replace("``", "`") + "\n"


def generate() -> None:
    from gaitgym.envs import ALL_ENV_IDS

    shutil.rmtree(OUT, ignore_errors=True)
    (OUT / "help").mkdir(parents=True)
    for env_id in ALL_ENV_IDS:
        (OUT / "help" / f"{env_id.split('/')[-1]}.md").write_text(env_help(env_id))
    (OUT / "core.md").write_text(core_design())
    (OUT / "reproduce_stages.md").write_text(reproduce_stages())
    cards()


if __name__ == "__main__":
    generate()
