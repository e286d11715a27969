"""The README documents what the code has: every env id, every config argument, the quick start."""

import dataclasses
from pathlib import Path

import gymnasium as gym
import pytest
from gymnasium.envs.registration import load_env_creator

from envs import ALL_ENV_IDS

README = (Path(__file__).resolve().parents[1] / "README.md").read_text()


def test_quick_start_commands():
    assert "make demo" in README and "make test" in README


@pytest.mark.parametrize("env_id", ALL_ENV_IDS)
def test_every_argument_and_observation_is_documented(env_id):
    assert f"## {env_id}" in README
    section = README.split(f"## {env_id}", 1)[1].split("\n## ", 1)[0]
    cls = load_env_creator(gym.spec(env_id).entry_point)
    for f in dataclasses.fields(cls.config_class):
        assert f"`{f.name}`" in section, f"argument {f.name} of {env_id} is not documented"
    for name in cls().observation_structure:
        assert f"`{name}`" in section, f"observation {name} of {env_id} is not documented"
