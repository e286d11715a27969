"""One import name: the wheel installs only ``gaitgym``, which works inside a user's own project.

The user's project below has its own ``envs/`` and ``training/`` packages (common in RL code) and
is a git repository of its own; gaitgym installed next to it with ``pip install --target`` must
register its ids, find its assets and shipped models, import no torch, leave the user's packages
alone and record no commit of the user's repository.
"""

import json
import os
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest
import tomllib

ROOT = Path(__file__).resolve().parents[1]
# what a clean checkout holds; a developer's build/ or .venv must not leak into the wheel
_NOT_SOURCE = shutil.ignore_patterns(".git", ".venv", "build", "dist", "*.egg-info", "runs", "results", "__pycache__", ".*_cache")

USER_CODE = """
import json, sys
import gymnasium as gym
import envs, training  # the user's own packages
import gaitgym
from gaitgym.assets import asset_path
from gaitgym.policies import pretrained_path
from gaitgym.training.provenance import versions

env = gym.make("gaitgym/BionicAnkle-v0")
env.reset(seed=0)
env.step(env.action_space.sample())
gym.make("gaitgym:gaitgym/ProsthesisRig-v0").reset(seed=0)
vec = gym.make_vec("gaitgym/Biped-v0", num_envs=2)
vec.reset(seed=0)
v = versions()
print(json.dumps({
    "user_envs": envs.MARK, "user_training": training.MARK,
    "gaitgym": gaitgym.__file__, "gaitgym_envs": gaitgym.envs.__file__,
    "asset": str(asset_path("ankle", "ankle.xml")), "pretrained": str(pretrained_path("gaitgym/BionicAnkle-v0")),
    "heavy": [m for m in ("torch", "stable_baselines3") if m in sys.modules],
    "install": v["gaitgym_install"], "commit": v["git_commit"],
}))
"""


@pytest.fixture(scope="module")
def wheel(tmp_path_factory):
    """A wheel built from a clean copy of the source tree, and the build's output."""
    tmp = tmp_path_factory.mktemp("wheel")
    source = tmp / "src"
    shutil.copytree(ROOT, source, ignore=_NOT_SOURCE)
    build = subprocess.run(
        [sys.executable, "-m", "pip", "wheel", str(source), "--no-deps", "--no-build-isolation", "-w", str(tmp / "dist")],
        capture_output=True,
        text=True,
    )
    assert build.returncode == 0, build.stderr[-3000:]
    return next((tmp / "dist").glob("gaitgym-*.whl")), build.stdout + build.stderr


def test_the_wheel_holds_one_top_level_package_and_its_data(wheel):
    path, log = wheel
    names = zipfile.ZipFile(path).namelist()
    assert {n.split("/")[0] for n in names} == {"gaitgym", path.name.split("-py")[0] + ".dist-info"}
    for data in ("gaitgym/assets/ankle/ankle.xml", "gaitgym/assets/gait/normative_gait.json", "gaitgym/training/hyperparams/ppo.yml",
                 "gaitgym/policies/pretrained/BionicAnkle-v0/model.zip"):  # fmt: skip
        assert data in names, data
    assert "would be ignored" not in log  # every data folder is declared


def test_installed_gaitgym_works_inside_a_project_with_its_own_envs_package(wheel, tmp_path):
    target = tmp_path / "site"
    install = [sys.executable, "-m", "pip", "install", "-q", "--no-deps", "--no-index", "--target", str(target), str(wheel[0])]
    clean = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    subprocess.run(install, check=True, capture_output=True, env=clean)
    assert sorted(p.name.split("-")[0] for p in target.iterdir() if p.name != "bin") == ["gaitgym", "gaitgym"]  # + dist-info
    project = tmp_path / "project"
    for name in ("envs", "training"):
        (project / name).mkdir(parents=True)
        (project / name / "__init__.py").write_text(f"MARK = 'user {name}'\n")
    subprocess.run(["git", "init", "-q", str(project)], check=True)  # a repository that is not gaitgym's
    # the user's folder first on sys.path (as `python script.py` in it), then gaitgym, then the venv
    env = {**clean, "PYTHONPATH": str(target)}
    out = subprocess.run([sys.executable, "-c", USER_CODE], cwd=project, env=env, capture_output=True, text=True)
    assert out.returncode == 0, out.stderr[-3000:]
    seen = json.loads(out.stdout.splitlines()[-1])
    assert seen["user_envs"] == "user envs" and seen["user_training"] == "user training"
    for key in ("gaitgym", "gaitgym_envs", "asset", "pretrained"):
        assert target in Path(seen[key]).parents, (key, seen[key])
    assert seen["heavy"] == []  # the envs import neither torch nor Stable-Baselines3
    assert seen["install"] == "wheel" and seen["commit"] is None  # not the user's repository's commit


def test_importing_the_envs_stays_light():
    """``import gaitgym``, ``gym.make`` and ``gym.make_vec`` of every id import no torch or SB3."""
    code = (
        "import sys, gymnasium as gym, gaitgym\n"
        "for i in gaitgym.ALL_ENV_IDS:\n"
        "    gym.make(i).reset(seed=0); gym.make_vec(i, num_envs=2).reset(seed=0)\n"
        "print([m for m in sys.modules if m.split('.')[0] in ('torch', 'stable_baselines3', 'sb3_contrib')])"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]"


def test_install_requirements_pin_no_exact_torch():
    deps = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["dependencies"]
    (torch,) = [d for d in deps if d.replace(" ", "").startswith("torch")]
    assert "==" not in torch and ">=" in torch and "<" in torch, torch


def test_a_checkout_install_records_its_own_commit():
    from gaitgym.training.provenance import source_checkout, versions

    if source_checkout() != ROOT or not (ROOT / ".git").exists():
        pytest.skip("gaitgym is not installed editable from this git checkout")
    head = subprocess.run(["git", "rev-parse", "HEAD"], cwd=ROOT, capture_output=True, text=True, check=True).stdout.strip()
    v = versions()
    assert v["gaitgym_install"] == "editable" and v["git_commit"] == head and isinstance(v["git_dirty"], bool)
