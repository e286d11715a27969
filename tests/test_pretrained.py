"""Shipped trained policies reproduce their model cards."""

from pathlib import Path

import pytest
import yaml

from policies import PRETRAINED_DIR
from training.evaluate import evaluate

CARDS = sorted(PRETRAINED_DIR.glob("*/card.yaml"))


def test_every_shipped_policy_has_a_card_and_is_small():
    for folder in (p for p in PRETRAINED_DIR.iterdir() if p.is_dir()):
        assert (folder / "card.yaml").is_file() and (folder / "README.md").is_file() and (folder / "model.zip").is_file()
        assert sum(f.stat().st_size for f in folder.iterdir()) < 5e6  # a few MB at most
    assert CARDS, "no pretrained policy is shipped"


@pytest.mark.parametrize("card_path", CARDS, ids=lambda p: Path(p).parent.name)
def test_pretrained_policy_reproduces_its_model_card(card_path):
    card = yaml.safe_load(card_path.read_text())
    ev = card["evaluation"]
    results = evaluate(card["env_id"], ["pretrained"], ev["seeds"], ev["episodes_per_seed"], record=False)
    for metric, stated in card["evaluation"]["metrics"].items():
        values = [r.metrics[metric] for r in results]
        mean = sum(values) / len(values)
        slack = 1e-6 * max(1.0, abs(stated["mean"]))
        assert stated["ci_low"] - slack <= mean <= stated["ci_high"] + slack, (metric, mean, stated)
