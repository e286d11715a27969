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


def test_the_core_requires_no_torch_and_the_train_extra_pins_no_exact_torch():
    """``pip install gaitgym`` must never pull torch (a CUDA build is several GB); ``[train]`` admits
    a range, so that pip keeps a CPU build installed beforehand."""
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    heavy = ("torch", "stable-baselines3", "sb3-contrib", "tensorboard", "tqdm", "rich")
    assert not [d for d in project["dependencies"] if d.split(">")[0].split("[")[0].strip() in heavy]
    (torch,) = [d for d in project["optional-dependencies"]["train"] if d.replace(" ", "").startswith("torch")]
    assert "==" not in torch and ">=" in torch and "<" in torch, torch
    for extra in ("sweep", "zoo"):  # they train: they bring [train]
        assert "gaitgym[train]" in project["optional-dependencies"][extra], extra


def test_a_checkout_install_records_its_own_commit():
    from gaitgym.training.provenance import source_checkout, versions

    if source_checkout() != ROOT or not (ROOT / ".git").exists():
        pytest.skip("gaitgym is not installed editable from this git checkout")
    head = subprocess.run(["git", "rev-parse", "HEAD"], cwd=ROOT, capture_output=True, text=True, check=True).stdout.strip()
    v = versions()
    assert v["gaitgym_install"] == "editable" and v["git_commit"] == head and isinstance(v["git_dirty"], bool)


CORE_USER_CODE = """
import importlib.util, json
import gymnasium as gym
import gaitgym
from gaitgym.policies import make_policy

seen = {}
for env_id in gaitgym.ALL_ENV_IDS:
    env = gym.make(env_id)
    obs, _ = env.reset(seed=0)
    env.step(env.action_space.sample())
    gym.make_vec(env_id, num_envs=2).reset(seed=0)
env = gym.make("gaitgym/ProsthesisRig-v0")
obs, _ = env.reset(seed=0)
action, _ = make_policy("smc", env).predict(obs)
seen["baseline_action"] = list(map(float, action))
try:
    make_policy("pretrained", env)
except ImportError as exc:
    seen["learned"] = str(exc)
seen["installed"] = [m for m in ("torch", "stable_baselines3", "tensorboard", "tqdm") if importlib.util.find_spec(m)]
print(json.dumps(seen))
"""


@pytest.mark.slow
@pytest.mark.timeout(400)  # about 3x its time on 2 busy cores: a test that grows past it fails
def test_the_wheel_runs_the_envs_and_baselines_with_only_the_core_requirements(wheel, tmp_path):
    """``pip install gaitgym`` (the wheel, its own requirements resolved by pip) pulls no torch, and
    the envs, vector envs, baselines and a baseline comparison run; what needs ``[train]`` says so."""
    venv = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", str(venv)], check=True)
    python, gaitgym = venv / "bin" / "python", venv / "bin" / "gaitgym"
    install = subprocess.run([str(python), "-m", "pip", "install", "-q", str(wheel[0])], capture_output=True, text=True)
    assert install.returncode == 0, install.stderr[-3000:]
    out = subprocess.run([str(python), "-c", CORE_USER_CODE], capture_output=True, text=True, cwd=tmp_path)
    assert out.returncode == 0, out.stderr[-3000:]
    seen = json.loads(out.stdout.strip().splitlines()[-1])
    assert seen["installed"] == [], "the core install pulled training libraries"
    assert len(seen["baseline_action"]) == 2 and all(-1 <= a <= 1 for a in seen["baseline_action"])
    assert "needs gaitgym's [train] extra: pip install 'gaitgym[train]'" in seen["learned"]
    compare = subprocess.run([str(gaitgym), "compare", "--env", "gaitgym/CompassGait-v0", "--policies", "zero", "hipswing",
                              "--seeds", "0", "--no-plots", "--out", str(tmp_path / "results")],
                             capture_output=True, text=True, cwd=tmp_path)  # fmt: skip
    assert compare.returncode == 0, compare.stderr[-3000:]
    assert "| hipswing |" in compare.stdout and "| zero |" in compare.stdout
    train = subprocess.run([str(gaitgym), "train", "--env", "gaitgym/CompassGait-v0", "--algo", "ppo"], capture_output=True, text=True,
                           cwd=tmp_path)  # fmt: skip
    assert train.returncode == 2 and "[train] extra" in train.stderr and "Traceback" not in train.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == ["results", "venv"], "a run left files in the working directory"
