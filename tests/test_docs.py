"""The README and the documentation pages document what the code has: every env id, every config
argument and observation, the quick start; the README stays a landing page."""

import dataclasses
from pathlib import Path

import gymnasium as gym
import pytest
from gymnasium.envs.registration import load_env_creator

from gaitgym.envs import ALL_ENV_IDS
from gaitgym.envs.core.config import shared_fields

ROOT = Path(__file__).resolve().parents[1]
README = (ROOT / "README.md").read_text()
DOCS = ROOT / "docs"


def test_quick_start_commands():
    assert "make demo" in README and "make test" in README


def test_the_readme_is_a_landing_page_that_links_every_documentation_page():
    """The README is what it is, the two commands, the tour and links (<= 20 kB); every page it
    links exists, and every page of the site is linked from it."""
    import re

    assert len(README.encode()) <= 20_000, f"the README is {len(README.encode())} bytes; move reference material into docs/"
    links = set(re.findall(r"\]\((docs/[^)#]+\.md)\)", README))
    for link in links:
        assert (ROOT / link).is_file(), link
    pages = {str(p.relative_to(ROOT)) for p in DOCS.rglob("*.md") if not {"_build", "_generated"} & set(p.parts)}
    assert pages - {"docs/index.md", "docs/cards.md"} <= links, sorted(pages - links)


def test_the_shared_arguments_are_documented_with_the_conventions():
    conventions = (DOCS / "envs" / "conventions.md").read_text()
    for name in shared_fields():
        assert f"`{name}`" in conventions, f"shared argument {name} is not documented"


@pytest.mark.parametrize("env_id", ALL_ENV_IDS)
def test_every_argument_and_observation_is_documented(env_id):
    """In the env's hand-written page (its generated reference, the docstring, is tested below)."""
    page = DOCS / "envs" / f"{env_id.split('/')[-1]}.md"
    section = page.read_text()
    assert section.startswith(f"# {env_id}\n") and "{include} ../_generated/help/" in section
    cls = load_env_creator(gym.spec(env_id).entry_point)
    shared = shared_fields()  # documented once, with the shared conventions
    for f in dataclasses.fields(cls.config_class):
        if f.name not in shared:
            assert f"`{f.name}`" in section, f"argument {f.name} of {env_id} is not documented"
    for name in cls().observation_structure:
        assert f"`{name}`" in section, f"observation {name} of {env_id} is not documented"


SECTIONS = ("## Description", "## Action Space", "## Observation Space", "## Rewards", "## Starting State", "## Episode End",
            "## Arguments", "## Version History")  # fmt: skip


@pytest.mark.parametrize("env_id", ALL_ENV_IDS)
def test_help_shows_a_gymnasium_style_env_docstring(env_id):
    """``help(env_class)``: every section, every argument with its default, every observation name."""
    import pydoc

    cls = load_env_creator(gym.spec(env_id).entry_point)
    text = pydoc.render_doc(cls, renderer=pydoc.plaintext)
    positions = [text.find(s) for s in SECTIONS]
    assert -1 not in positions and positions == sorted(positions), dict(zip(SECTIONS, positions))
    arguments = text.split("## Arguments", 1)[1].split("## Version History", 1)[0]
    for f in dataclasses.fields(cls.config_class):
        assert f"`{f.name}`" in arguments, f"argument {f.name} of {env_id} is not in help()"
    observations = text.split("## Observation Space", 1)[1].split("## Rewards", 1)[0]
    env = cls()
    for name in env.observation_structure:
        assert f"`{name}`" in observations, f"observation {name} of {env_id} is not in help()"
    assert f"({env.observation_space.shape[0]},)" in observations  # the stated size is the default's
    actions = text.split("## Action Space", 1)[1].split("## Observation Space", 1)[0]
    assert f"({env.action_space.shape[0]},)" in actions
    for name in env.action_structure:
        assert f"`{name}" in actions or env_id.endswith("Biped-v0"), f"actuator {name} of {env_id} is not in help()"


def _readme_tool():
    import importlib.util

    path = Path(__file__).resolve().parents[1] / "tools" / "update_readme_results.py"
    spec = importlib.util.spec_from_file_location("update_readme_results", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_the_readme_check_reports_rows_past_their_tolerance_and_passes_the_rest():
    """``tools/update_readme_results.py --check``: a number that moved by less than one unit of its
    last printed digit, its section's relative tolerance or (in a ``mean [low, high]`` cell) its
    interval's width reproduces; more, a changed word, or a lost row is reported by name."""
    tool = _readme_tool()
    readme = (DOCS / "results.md").read_text()
    assert tool.differences(readme, readme) == []
    assert tool._cell_agrees("0.0895", "0.0896", 0.01) and tool._cell_agrees("1694", "1700", 0.01)
    assert not tool._cell_agrees("0.0895", "0.0915", 0.01) and not tool._cell_agrees("yes", "no", 0.01)
    assert tool._cell_agrees("16 [9.45, 26.5]", "14.7 [8.1, 25]", 0.01)  # within the printed spread over seeds
    assert not tool._cell_agrees("0.162 [0.162, 0.163]", "0.17 [0.17, 0.171]", 0.01)
    assert tool._unit("2.31e+04") == 100 and tool._unit("0.0895") == pytest.approx(1e-4) and tool._unit("20") == 1
    row = next(line for line in tool._section(readme, (tool.START, tool.END)).splitlines() if line.startswith("| pd |"))
    cells = row.split("|")
    moved = "|".join(cells[:2] + [" 999 "] + cells[3:])
    bad = tool.differences(readme, readme.replace(row, moved, 1))
    assert len(bad) == 1 and "| pd:" in bad[0] and "-> 999" in bad[0]
    assert any("only in the file" in line for line in tool.differences(readme, readme.replace(row + "\n", "", 1)))


def test_the_learned_vs_classical_tables_are_the_cards_own():
    """The README's and the results page's learned-vs-classical table is what the shipped model
    cards say today (``tools/update_readme_results.py --cards`` regenerates it): a card re-scored
    without the table regenerated fails here, naming the row."""
    tool = _readme_tool()
    section = {tool.LEARNED: tool.learned_vs_classical()}
    holding = [path for path in tool.documents() if tool.LEARNED[0] in path.read_text()]
    assert holding, "no document holds the learned-vs-classical table"
    for path in holding:
        text = path.read_text()
        assert tool.differences(text, tool.apply(text, section)) == [], path.name


def test_a_cards_summary_line_says_better_or_worse_and_its_safety_events():
    """The line under the learned-vs-classical table is the card's own: a ratio below 1 is
    "better", above "worse"; the events that happened are counted, an event-free policy says
    "none of n"; a card without an aggregate says which seeds it was trained for."""
    card = {
        "env_id": "gaitgym/ProsthesisRig-v0",
        "residual_base": "ik_playback",
        "primary_metric": {"ratio_to_best_baseline": 1.37, "best_baseline": "ik_playback_tuned", "per_training_seed": {0: 0.25, 1: 0.22}},
        "robustness": {"ratio_to_best_baseline": 0.9, "best_baseline": "pd"},
        "evaluation": {"safety_events": {"pretrained": {"belt_slip": [9, 20], "diverged": [0, 20]},
                                         "ik_playback": {"belt_slip": [0, 20], "diverged": [0, 20]}}},
    }  # fmt: skip
    line = _readme_tool().card_summary(card)
    assert "at nominal 1.37x `ik_playback_tuned` (worse)" in line and "on the suite 0.90x `pd` (better)" in line
    assert "the shipped policy belt_slip 9/20, its base `ik_playback` none of 20" in line
    assert "seed(s) 0, 1 only" in line
    card["over_training_seeds"] = {
        "runs": [{"seed": s, "events": {"belt_slip": [k, 20]}} for s, k in ((0, 3), (1, 0))],
        "reference": {"policy": "ik_playback_tuned"}, "better_than_reference": 1,
        "iqm_normalized": {"value": 0.8, "low": 0.7, "high": 0.9},
    }  # fmt: skip
    line = _readme_tool().card_summary(card)
    assert "over 2 training seeds 1 of 2 runs beat `ik_playback_tuned`" in line and "runs of seed 0 (belt_slip 3/20)" in line
