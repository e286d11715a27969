"""Loading what a user did not make runs none of its code; what cannot be scored faithfully is refused.

A run directory is forged file by file with pickles whose only effect is to create a marker file:
if the marker exists, code from the run was executed.
"""

import base64
import io
import json
import pickle
import zipfile
from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest
import yaml

from gaitgym.policies import PRETRAINED_DIR, make_policy
from gaitgym.policies.sb3 import TrustRequired
from gaitgym.training.evaluate import evaluate

ID = "gaitgym/BionicAnkle-v0"
SHORT = {"n_cycles": 1}


class Payload:
    """Unpickling this runs code: it writes ``marker``."""

    def __init__(self, marker: Path):
        self.marker = str(marker)

    def __reduce__(self):
        return exec, (f"open({self.marker!r}, 'w').write('code from the file ran')",)


@pytest.fixture(scope="module")
def genuine_run(tmp_path_factory):
    """A run directory as gaitgym writes it: config.yaml + best_model.zip carrying its statistics."""
    from stable_baselines3.common.env_util import make_vec_env
    from stable_baselines3.common.vec_env import VecNormalize

    from gaitgym.training.run_config import resolve
    from gaitgym.training.storage import save_model
    from gaitgym.training.train import make_model

    run = tmp_path_factory.mktemp("run")
    hp = run / "ppo.yml"
    hp.write_text(yaml.safe_dump({ID: {"n_envs": 1, "n_steps": 64, "batch_size": 32, "n_epochs": 1, "normalize": True,
                                       "policy_kwargs": {"net_arch": [8]}, "env_kwargs": SHORT}}))  # fmt: skip
    cfg = resolve(ID, "ppo", hyperparams=hp)
    cfg.save(run / "config.yaml")
    venv = VecNormalize(make_vec_env(ID, n_envs=1, seed=0, env_kwargs=SHORT))
    model = make_model(cfg, venv)
    model.learn(128)
    save_model(model, run / "best_model.zip", {"mean_reward": 1.0})
    return run


def _score(run, **kwargs):
    (result,) = evaluate(ID, [str(run)], seeds=[0], env_kwargs=SHORT, record=False, **kwargs)
    return result.metrics


def _copy(run: Path, to: Path) -> Path:
    to.mkdir()
    for f in run.iterdir():
        (to / f.name).write_bytes(f.read_bytes())
    return to


def _rewrite_zip(path: Path, replace: dict) -> None:
    with zipfile.ZipFile(path) as z:
        entries = {n: z.read(n) for n in z.namelist()}
    entries.update(replace)
    out = io.BytesIO()
    with zipfile.ZipFile(out, "w") as z:
        for name, data in entries.items():
            if data is not None:
                z.writestr(name, data)
    path.write_bytes(out.getvalue())


def _forged_data(path: Path, marker: Path) -> bytes:
    """The zip's ``data`` with every cloudpickled value replaced by a payload."""
    data = json.loads(zipfile.ZipFile(path).read("data"))
    payload = base64.b64encode(pickle.dumps(Payload(marker))).decode()
    for value in data.values():
        if isinstance(value, dict) and ":serialized:" in value:
            value[":serialized:"] = payload
    return json.dumps(data).encode()


def test_forged_zip_entries_and_pickles_run_no_code(genuine_run, tmp_path):
    import torch

    marker = tmp_path / "pwned"
    reference = _score(genuine_run)
    # every cloudpickled entry of the zip's data and every pickle a loader might look for
    run = _copy(genuine_run, tmp_path / "forged")
    _rewrite_zip(run / "best_model.zip", {"data": _forged_data(run / "best_model.zip", marker)})
    for name in ("best_model_vecnormalize.pkl", "vecnormalize.pkl", "replay_buffer.pkl"):
        (run / name).write_bytes(pickle.dumps(Payload(marker)))
    assert _score(run) == reference  # evaluated from its tensors and plain numbers only
    assert not marker.exists()
    # the weights themselves replaced by a payload: refused, and still nothing ran
    buffer = io.BytesIO()
    torch.save(Payload(marker), buffer)
    _rewrite_zip(run / "best_model.zip", {"policy.pth": buffer.getvalue()})
    with pytest.raises(ValueError, match="policy.pth is not plain tensors"):
        _score(run)
    assert not marker.exists()


def test_pickled_statistics_need_trust_and_trust_is_what_runs_them(genuine_run, tmp_path):
    from gaitgym.policies.normalization import STATISTICS_ENTRY

    marker = tmp_path / "pwned"
    run = _copy(genuine_run, tmp_path / "legacy")
    _rewrite_zip(run / "best_model.zip", {STATISTICS_ENTRY: None})  # statistics only as a pickle beside it
    (run / "best_model_vecnormalize.pkl").write_bytes(pickle.dumps(Payload(marker)))
    with pytest.raises(TrustRequired, match="are a pickle .* --trust"):
        _score(run)
    assert not marker.exists()
    with pytest.raises(Exception):  # noqa: B017  (the payload is not statistics; it ran first)
        _score(run, trust=True)
    assert marker.exists()


def test_a_foreign_zip_needs_trust(genuine_run, tmp_path):
    foreign = tmp_path / "foreign.zip"
    foreign.write_bytes((genuine_run / "best_model.zip").read_bytes())  # no config.yaml or card beside it
    env = gym.make(ID, **SHORT)
    with pytest.raises(TrustRequired, match="no gaitgym or rl-zoo training record"):
        make_policy(str(foreign), env, ID)
    policy = make_policy(str(foreign), env, ID, trust=True)
    assert policy.predict(env.reset(seed=0)[0])[0].shape == (2,)


def test_missing_or_mismatched_statistics_are_refused(genuine_run, tmp_path):
    from gaitgym.policies.normalization import STATISTICS_ENTRY, Statistics, zip_statistics

    run = _copy(genuine_run, tmp_path / "missing")
    _rewrite_zip(run / "best_model.zip", {STATISTICS_ENTRY: None})
    with pytest.raises(ValueError, match="trained with observation normalization .* statistics are missing"):
        _score(run)
    stats = zip_statistics(genuine_run / "best_model.zip")
    short = Statistics(stats.obs_mean[:20], stats.obs_var[:20], *[getattr(stats, k) for k in list(Statistics.__dataclass_fields__)[2:]])
    _rewrite_zip(run / "best_model.zip", {STATISTICS_ENTRY: short.to_json().encode()})
    with pytest.raises(ValueError, match="statistics .* are for observations of shape \\(20,\\), the env gives \\(22,\\)"):
        _score(run)


def test_a_model_in_the_wrong_env_is_a_clear_error(genuine_run):
    with pytest.raises(ValueError, match="trained on gaitgym/BionicAnkle-v0, not gaitgym/ProsthesisRig-v0"):
        make_policy(str(genuine_run), gym.make("gaitgym/ProsthesisRig-v0"), "gaitgym/ProsthesisRig-v0")
    # other preview horizons: a refused interface argument, naming both values
    with pytest.raises(ValueError, match=r"preview_times=\[0.1\] \(trained with \[0.05, 0.1\]\)"):
        evaluate(ID, [str(genuine_run)], env_kwargs={"preview_times": [0.1]}, record=False)
    # and if an old record does not say so, the observation shapes are compared before any step
    env = gym.make(ID, preview_times=[0.1])
    with pytest.raises(ValueError, match=r"observations of shape \(22,\), but this .* has \(20,\)"):
        from gaitgym.policies.sb3 import SB3Policy

        SB3Policy.load(genuine_run / "best_model.zip", env, ID)


def test_shipped_policies_load_without_any_pickle_and_act_as_sb3_loads_them(monkeypatch):
    """No ``pickle``/``cloudpickle`` load at all (torch reads the weights with its restricted
    ``weights_only`` reader), and the actions equal those of SB3's own (unpickling) loader."""
    import cloudpickle

    from gaitgym.policies.normalization import load_statistics, zip_statistics
    from gaitgym.policies.sb3 import _algorithms, algorithm_of, run_config

    def refuse(*args, **kwargs):
        raise AssertionError("a pickle was loaded")

    for folder in sorted(p for p in PRETRAINED_DIR.iterdir() if p.is_dir()):
        env_id = f"gaitgym/{folder.name}"
        interface = {k: v for k, v in (run_config(folder / "model.zip").get("env_kwargs") or {}).items() if k == "action_mode"}
        env = gym.make(env_id, **interface)
        make_policy("pretrained", env, env_id)  # loads the env's compiled kernels: Numba's own cache index is a pickle
        with monkeypatch.context() as m:
            for module, name in ((pickle, "load"), (pickle, "loads"), (cloudpickle, "load"), (cloudpickle, "loads")):
                m.setattr(module, name, refuse)
            policy = make_policy("pretrained", env, env_id)
        model = _algorithms()[algorithm_of(folder / "model.zip")].load(folder / "model.zip", device="cpu")
        stats = zip_statistics(folder / "model.zip") or load_statistics(folder / "vecnormalize.json")
        learned = getattr(policy, "learned", policy)  # a residual card: its learned part sees obs + base action
        obs = np.random.default_rng(0).normal(size=(64,) + model.observation_space.shape) * 2
        expected, _ = model.predict(stats.normalize(obs.astype(np.float32)).astype(np.float32), deterministic=True)
        np.testing.assert_array_equal(learned.predict(obs)[0], expected, err_msg=folder.name)


def test_statistics_round_trip_exactly_and_bad_files_are_named(tmp_path):
    from stable_baselines3.common.env_util import make_vec_env
    from stable_baselines3.common.vec_env import VecNormalize

    from gaitgym.policies.normalization import Statistics, load_statistics

    venv = VecNormalize(make_vec_env(ID, n_envs=2, seed=0, env_kwargs=SHORT), clip_obs=7.0, gamma=0.97)
    venv.reset()
    for _ in range(50):
        venv.step(np.random.default_rng(1).uniform(-1, 1, (2, 2)))
    path = tmp_path / "s.json"
    path.write_text(Statistics.of(venv).to_json())
    back = load_statistics(path)
    np.testing.assert_array_equal(back.obs_mean, venv.obs_rms.mean)
    np.testing.assert_array_equal(back.obs_var, venv.obs_rms.var)
    raw = np.random.default_rng(2).normal(size=(5, 22))
    np.testing.assert_array_equal(back.normalize(raw).astype(np.float32), venv.normalize_obs(raw))  # SB3 returns float32
    restored = back.to_vecnormalize(make_vec_env(ID, n_envs=2, seed=0, env_kwargs=SHORT))
    assert restored.clip_obs == 7.0 and restored.gamma == 0.97 and restored.ret_rms.count == venv.ret_rms.count
    path.write_text(json.dumps({"format": "gaitgym-normalization-1", "observation": {"mean": [0.0], "var": [-1.0], "count": 1}}))
    with pytest.raises(ValueError, match="s.json is not a gaitgym normalization file"):
        load_statistics(path)
    # finite but impossible: each scored silently before (clip 0 or < 0, epsilon 0, a variance that
    # normalizes every observation to ~0, a discount past 1, an empty count)
    good = json.loads(Statistics.of(venv).to_json())
    for change, why in (
        ({"clip_obs": 0.0}, "clip_obs must be positive"),
        ({"clip_obs": -5.0}, "clip_obs must be positive"),
        ({"epsilon": 0.0}, "epsilon must be positive"),
        ({"gamma": 2.0}, r"gamma must lie in \[0, 1\]"),
        ({"observation": {**good["observation"], "var": [1e300] * len(good["observation"]["var"])}}, "var below"),
        ({"observation": {**good["observation"], "count": 0}}, "count must be positive"),
    ):
        path.write_text(json.dumps({**good, **change}))
        with pytest.raises(ValueError, match=why):
            load_statistics(path)


def test_resume_restores_a_checkpoint_as_sb3_would_without_unpickling(tmp_path):
    """Weights, optimizer states, entropy coefficient and counters equal SB3's own ``load``."""
    import torch
    from stable_baselines3 import SAC
    from stable_baselines3.common.env_util import make_vec_env

    from gaitgym.training.run_config import resolve
    from gaitgym.training.storage import save_model
    from gaitgym.training.train import _restore, make_model

    hp = tmp_path / "sac.yml"
    hp.write_text(yaml.safe_dump({ID: {"learning_starts": 50, "buffer_size": 500, "batch_size": 16, "policy_kwargs": {"net_arch": [8]}}}))
    cfg = resolve(ID, "sac", hyperparams=hp, env_kwargs=SHORT)
    model = make_model(cfg, make_vec_env(ID, n_envs=1, seed=0, env_kwargs=SHORT))
    model.learn(150)
    save_model(model, tmp_path / "model_150_steps.zip")
    fresh = make_model(cfg, make_vec_env(ID, n_envs=1, seed=1, env_kwargs=SHORT))
    _restore(fresh, tmp_path / "model_150_steps.zip")
    sb3 = SAC.load(tmp_path / "model_150_steps.zip", device="cpu")
    for name in ("num_timesteps", "_n_updates", "_episode_num"):
        assert getattr(fresh, name) == getattr(sb3, name) == getattr(model, name), name
    for key, value in sb3.policy.state_dict().items():
        assert torch.equal(fresh.policy.state_dict()[key], value), key
    assert torch.equal(fresh.log_ent_coef, sb3.log_ent_coef)
    assert fresh.actor.optimizer.state_dict()["state"].keys() == sb3.actor.optimizer.state_dict()["state"].keys()


def test_replay_buffer_round_trips_as_arrays(tmp_path):
    from stable_baselines3.common.env_util import make_vec_env

    from gaitgym.training.run_config import resolve
    from gaitgym.training.storage import load_replay_buffer, save_replay_buffer
    from gaitgym.training.train import make_model

    hp = tmp_path / "sac.yml"
    hp.write_text(yaml.safe_dump({ID: {"learning_starts": 1000, "buffer_size": 300, "policy_kwargs": {"net_arch": [8]}}}))
    cfg = resolve(ID, "sac", hyperparams=hp, env_kwargs=SHORT)
    model = make_model(cfg, make_vec_env(ID, n_envs=1, seed=0, env_kwargs=SHORT))
    model.learn(120)
    save_replay_buffer(model, tmp_path / "replay_buffer.npz")
    fresh = make_model(cfg, make_vec_env(ID, n_envs=1, seed=0, env_kwargs=SHORT))
    load_replay_buffer(fresh, tmp_path / "replay_buffer.npz")
    assert fresh.replay_buffer.pos == model.replay_buffer.pos == 120
    for name in ("observations", "actions", "rewards", "dones", "timeouts"):
        np.testing.assert_array_equal(getattr(fresh.replay_buffer, name), getattr(model.replay_buffer, name))
    with np.load(tmp_path / "replay_buffer.npz", allow_pickle=False) as data:  # nothing in it needs a pickle
        assert {"observations", "pos", "full"} <= set(data.files)


def test_atomic_write_keeps_the_old_file_when_writing_fails(tmp_path, monkeypatch):
    import os

    from gaitgym.training.storage import atomic_write

    target = tmp_path / "best_model.zip"
    atomic_write(target, b"old")

    def crash(*args):
        raise OSError("disk full")

    monkeypatch.setattr(os, "replace", crash)
    with pytest.raises(OSError, match="disk full"):
        atomic_write(target, b"new, half written")
    assert target.read_bytes() == b"old"


def test_previous_best_comes_from_the_best_model_itself(genuine_run, tmp_path):
    """After ``kill -9`` (no status.yaml) a resumed run knows the score its best model was saved
    for, so only a better evaluation replaces it."""
    from gaitgym.training.train import _previous_best

    run = _copy(genuine_run, tmp_path / "killed")
    assert not (run / "status.yaml").exists()
    assert _previous_best(run) == 1.0
    assert _previous_best(tmp_path) == -float("inf")  # no best model yet


def test_an_env_id_from_a_file_imports_no_module(genuine_run, tmp_path, monkeypatch):
    """``gymnasium.make`` imports the module named before a ``:`` of an id.  A run whose
    ``config.yaml`` says ``pwnmod:gaitgym/...`` (``pwnmod.py`` in the working directory) is refused
    on resume, and a model's training record with such an id is refused at evaluation, before
    anything is made; gaitgym's own forms (a registered id, ``gaitgym:<gaitgym id>``) pass."""
    from gaitgym.policies import checked_env_id
    from gaitgym.policies.sb3 import training_record
    from gaitgym.training.train import resume

    marker = tmp_path / "marker"
    (tmp_path / "pwnmod.py").write_text(f"open({str(marker)!r}, 'w').write('code from the file ran')\n")
    monkeypatch.chdir(tmp_path)
    monkeypatch.syspath_prepend(str(tmp_path))
    run = _copy(genuine_run, tmp_path / "run")  # a resumable run: a complete checkpoint
    (run / "checkpoints").mkdir()
    (run / "checkpoints" / "model_128_steps.zip").write_bytes((run / "best_model.zip").read_bytes())
    config = yaml.safe_load((run / "config.yaml").read_text())
    (run / "config.yaml").write_text(yaml.safe_dump({**config, "env_id": f"pwnmod:{ID}"}, sort_keys=False))
    with pytest.raises(ValueError, match=r"env_id 'pwnmod:gaitgym/BionicAnkle-v0' names a module to import \('pwnmod'\)"):
        resume(run, quiet=True, progress=False)
    with pytest.raises(ValueError, match="names a module to import"):
        training_record(run / "best_model.zip")
    assert not marker.exists()
    assert checked_env_id(ID, "x") == ID and checked_env_id(f"gaitgym:{ID}", "x") == f"gaitgym:{ID}"
    with pytest.raises(ValueError, match="is not registered"):
        checked_env_id("gaitgym/Nope-v0", "x")


def test_python_yaml_tags_in_a_users_files_are_named_errors(tmp_path):
    """A ``!!python/...`` tag (or YAML that does not parse) in a run's config.yaml, a card, a
    search space or an ``--env-kwargs`` value is a clear error naming the file, never a traceback
    or an object built from the tag."""
    from gaitgym.policies.sb3 import training_record
    from gaitgym.training.cli import parse_env_kwargs
    from gaitgym.training.sweep import load_space

    tag = "!!python/object/apply:os.system ['true']"
    (tmp_path / "config.yaml").write_text(f"env_id: {ID}\nalgo: {tag}\n")
    (tmp_path / "model.zip").write_bytes(b"")
    with pytest.raises(ValueError, match=r"cannot read .*config.yaml as plain YAML data"):
        training_record(tmp_path / "model.zip")
    card = tmp_path / "shipped" / "Env" / "card.yaml"
    card.parent.mkdir(parents=True)
    card.write_text(f"hyperparameters: {tag}\n")
    with pytest.raises(ValueError, match=r"cannot read .*card.yaml as plain YAML data"):
        training_record(card.parent / "model.zip")
    (tmp_path / "space.yml").write_text(f"ppo: {tag}\n")
    with pytest.raises(ValueError, match="cannot read the search space .*space.yml as plain YAML data"):
        load_space("ppo", tmp_path / "space.yml")
    with pytest.raises(SystemExit, match="is not plain YAML data"):
        parse_env_kwargs([f"robot_mass={tag}"])


BIPED = "gaitgym/Biped-v0"


@pytest.fixture(scope="module")
def biped_run(tmp_path_factory):
    """An (untrained) biped run as gaitgym writes it, without normalization: its action mode changes
    what an action means but not the action's shape, so only the model's own record can tell."""
    from stable_baselines3.common.env_util import make_vec_env

    from gaitgym.training.run_config import resolve
    from gaitgym.training.storage import save_model
    from gaitgym.training.train import make_model

    run = tmp_path_factory.mktemp("biped")
    hp = run / "ppo.yml"
    hp.write_text(yaml.safe_dump({BIPED: {"n_envs": 1, "n_steps": 64, "batch_size": 32, "policy_kwargs": {"net_arch": [8]},
                                         "env_kwargs": {"n_steps": 2}}}))  # fmt: skip
    cfg = resolve(BIPED, "ppo", hyperparams=hp)
    cfg.save(run / "config.yaml")
    save_model(make_model(cfg, make_vec_env(BIPED, n_envs=1, seed=0, env_kwargs={"n_steps": 2})), run / "best_model.zip")
    return run


def _edit_config(run: Path, **changes) -> None:
    config = yaml.safe_load((run / "config.yaml").read_text())
    for key, value in changes.items():
        section, _, field = key.rpartition("__")
        (config[section] if section else config)[field] = value
    (run / "config.yaml").write_text(yaml.safe_dump(config))


def test_the_models_own_record_is_the_authority_over_an_edited_config(biped_run, tmp_path):
    """An edited ``action_mode`` in config.yaml was believed (the biped scored 1.8 instead of 19.4):
    the zip now carries its env id, interface fields and network, and a record that disagrees is
    refused, naming the field and both values."""
    from gaitgym.training.storage import read_record

    own = read_record(biped_run / "best_model.zip")
    assert own["env_id"] == BIPED and own["interface"]["action_mode"] == "position" and own["normalization"] is None
    assert own["policy_kwargs"] == {"net_arch": [8]} and own["algo"] == "ppo"
    make_policy(str(biped_run), gym.make(BIPED, n_steps=2), BIPED)  # as written: accepted
    edited = _copy(biped_run, tmp_path / "torque")
    _edit_config(edited, env_kwargs__action_mode="torque", env_config__action_mode="torque")
    with pytest.raises(ValueError, match=r"config.yaml disagrees with the model it describes \(best_model.zip's own record\): "
                                         r"action_mode='torque' where the model was trained with 'position'"):  # fmt: skip
        evaluate(BIPED, [str(edited)], seeds=[0], env_kwargs={"n_steps": 2, "action_mode": "torque"}, record=False)
    for change, shown in (({"policy_kwargs": {"net_arch": [8], "activation_fn": "relu"}}, "policy_kwargs="),
                          ({"residual": "pd"}, "residual='pd' where the model was trained with None"),
                          ({"env_id": "gaitgym/CompassGait-v0"}, "env_id='gaitgym/CompassGait-v0'")):  # fmt: skip
        other = _copy(biped_run, tmp_path / f"edit{len(list(tmp_path.iterdir()))}")
        _edit_config(other, **change)
        with pytest.raises(ValueError, match=f"disagrees with the model it describes.*{shown}"):
            make_policy(str(other), gym.make(BIPED, n_steps=2), BIPED)


def test_statistics_that_disagree_with_the_model_are_refused(genuine_run, biped_run, tmp_path):
    """A stray ``vecnormalize.json`` (another run's) was used; statistics altered inside the zip
    (``norm_obs`` flipped) were believed: the model's record now holds their fingerprint."""
    from gaitgym.policies.normalization import RECORD_ENTRY, STATISTICS_ENTRY, zip_statistics

    stats = zip_statistics(genuine_run / "best_model.zip")
    stray = _copy(biped_run, tmp_path / "stray")  # trained on raw observations
    (stray / "vecnormalize.json").write_text(stats.to_json())
    with pytest.raises(ValueError, match=r"trained on raw observations \(its own record\), but normalization statistics lie beside it"):
        make_policy(str(stray), gym.make(BIPED, n_steps=2), BIPED)
    other = _copy(genuine_run, tmp_path / "other")  # beside a model that carries its own: another's
    import dataclasses

    (other / "vecnormalize.json").write_text(dataclasses.replace(stats, obs_count=stats.obs_count + 1).to_json())
    with pytest.raises(ValueError, match="vecnormalize.json beside .* holds other normalization statistics than the model carries"):
        _score(other)
    (other / "vecnormalize.json").write_text(stats.to_json())  # the same statistics beside it: fine
    _score(other)
    flipped = _copy(genuine_run, tmp_path / "flipped")
    _rewrite_zip(flipped / "best_model.zip", {STATISTICS_ENTRY: dataclasses.replace(stats, norm_obs=False).to_json().encode()})
    with pytest.raises(ValueError, match="statistics inside .* are not the ones the model was trained with"):
        _score(flipped)
    record = json.loads(zipfile.ZipFile(flipped / "best_model.zip").read(RECORD_ENTRY))
    del record["normalization"]  # a zip from before fingerprints: the run's config still says norm_obs
    _rewrite_zip(flipped / "best_model.zip", {RECORD_ENTRY: json.dumps(record).encode()})
    with pytest.raises(ValueError, match="config.yaml says norm_obs=True, but the statistics of .* say norm_obs=False"):
        _score(flipped)


def test_a_model_beside_two_rl_zoo_run_folders_is_refused(tmp_path):
    """With a second ``args.yml`` folder beside it, a zoo model was scored on raw observations with
    only a warning: the folder named as the model is its own; otherwise it is refused."""
    from gaitgym.policies.sb3 import training_record

    for name, env in (("gaitgym-BionicAnkle-v0", ID), ("copied", "gaitgym/Biped-v0")):
        (tmp_path / name).mkdir()
        (tmp_path / name / "args.yml").write_text(yaml.safe_dump({"algo": "ppo", "env": env}))
        (tmp_path / name / "config.yml").write_text(yaml.safe_dump({"normalize": True}))
    assert training_record(tmp_path / "gaitgym-BionicAnkle-v0.zip").env_id == ID
    with pytest.raises(ValueError, match=r"best_model.zip lies beside 2 rl-baselines3-zoo run folders \(copied, gaitgym-BionicAnkle-v0\)"):
        training_record(tmp_path / "best_model.zip")
