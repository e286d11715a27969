"""``gaitgym export``: the ONNX graph acts as the torch policy it was written from.

Both run on the same states (the torch policy's own trajectory, the graph keeping its state as a
control loop does); their actions agree within 1e-5 -- float32 rounding of the same operations in
two runtimes (onnxruntime fuses and reorders them), on actions in [-1, 1].  The SI ``command``
output is checked against the env's own ``action_scale``."""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest

pytest.importorskip("onnxruntime", reason="the [export] extra is not installed")
import gymnasium as gym  # noqa: E402

import gaitgym  # noqa: E402,F401
from gaitgym.policies import make_policy, pretrained_path  # noqa: E402
from gaitgym.policies.export import OnnxPolicy, export_onnx  # noqa: E402
from gaitgym.policies.residual import ResidualPolicy, make_base  # noqa: E402

TOLERANCE = 1e-5


def agree(policy, env, path, steps=60, seed=7):
    base = make_base(policy.base.name, env, env.spec.id) if isinstance(policy, ResidualPolicy) else None
    graph = OnnxPolicy(path, base=base)
    gaps = []
    for episode in range(2):  # the second episode starts from cleared state on both sides
        policy.reset(seed + episode)
        graph.reset(seed + episode)
        obs, _ = env.reset(seed=seed + episode)
        for _ in range(steps):
            action, _ = policy.predict(obs)
            gaps.append(np.abs(graph.predict(obs)[0] - action).max())
            obs, _, terminated, truncated, _ = env.step(action)
            if terminated or truncated:
                break
    return max(gaps)


@pytest.mark.parametrize("env_id", ["gaitgym/BionicAnkle-v0", "gaitgym/ProsthesisRig-v0", "gaitgym/CompassGait-v0"])
def test_a_shipped_policy_exports_with_its_normalization_and_residual_composition(tmp_path, env_id):
    if pretrained_path(env_id) is None:
        pytest.skip(f"{env_id} ships no policy")
    env = gym.make(env_id)
    policy = make_policy("pretrained", env)
    path = export_onnx(policy, env, tmp_path / "policy.onnx")
    assert agree(policy, env, path) < TOLERANCE
    import onnxruntime

    session = onnxruntime.InferenceSession(str(path))
    obs, _ = env.reset(seed=0)
    feed = {"observation": obs[None].astype(np.float32)}
    if isinstance(policy, ResidualPolicy):
        feed["base_action"] = policy.base.predict(obs)[0][None].astype(np.float32)
    action, command = session.run(["action", "command"], feed)
    np.testing.assert_allclose(command[0], env.unwrapped.action_scale.to_physical(action[0]), rtol=1e-6, atol=1e-6)


@pytest.mark.parametrize(
    "algo, options",
    [("ppo", {"frame_stack": 3, "past_action": True}), ("ppo", {"frame_stack": 2, "residual": "computed_torque", "residual_scale": 0.1}),
     ("ppo_lstm", {"past_action": True}), ("sac", {})],
    ids=["frame-stack-and-past-action", "residual-with-frames", "recurrent", "sac"],
)  # fmt: skip
def test_history_and_recurrent_state_travel_through_the_graph(tmp_path, algo, options):
    from test_history import ENV, ID, saved_run

    _, _, _, run = saved_run(tmp_path, algo, **options)
    env = gym.make(ID, **ENV)
    policy = make_policy(str(run), env)
    path = export_onnx(policy, env, tmp_path / "policy.onnx")
    assert agree(policy, env, path, steps=40) < TOLERANCE


def test_the_cli_writes_a_graph_and_names_its_inputs(tmp_path):
    out = subprocess.run([sys.executable, "-m", "gaitgym", "export", "--env", "gaitgym/BionicAnkle-v0", "--policy", "pretrained",
                          "--out", str(tmp_path / "ankle.onnx")], capture_output=True, text=True)  # fmt: skip
    assert out.returncode == 0, out.stderr
    assert "observation[batch, 22]" in out.stdout and "base_action[batch, 2]" in out.stdout and (tmp_path / "ankle.onnx").is_file()
    bad = subprocess.run([sys.executable, "-m", "gaitgym", "export", "--env", "gaitgym/BionicAnkle-v0", "--policy", "smc",
                          "--out", str(tmp_path / "smc.onnx")], capture_output=True, text=True)  # fmt: skip
    assert bad.returncode == 2 and "only learned policies export" in bad.stderr
