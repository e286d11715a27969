"""A learned policy as one ONNX graph, for a robot's control loop (``gaitgym export``).

The graph is the whole observation-to-action map that scoring runs (:class:`~gaitgym.policies.sb3.SB3Policy`):
the past action appended, the frozen normalization (mean, variance, clip), the frame stack, the
network's deterministic action (clipped to the action range, or unsquashed for SAC/TD3/TQC), and
for a residual policy the composition ``clip(base + scale * correction, -1, 1)``; its ``command``
output is the action in the actuators' SI units (the env's ``action_scale``).  Its inputs and
outputs, all float32 with a leading batch axis:

====================  ======  =====================================================================
name                  kind    what
====================  ======  =====================================================================
``observation``       in      the env's observation, exactly as ``env.step`` returns it
``base_action``       in      residual policies: the base controller's normalized action for it
``past_action``       in/out  ``past_action`` policies: the policy's previous ``policy_action`` (zeros at an episode's start)
``frames``            in/out  ``frame_stack > 1``: the previous ``frames`` output (zeros at an episode's start)
``lstm_h``/``lstm_c`` in/out  recurrent policies: the LSTM state (zeros at an episode's start)
``action``            out     the normalized action for ``env.step``
``command``           out     the same in SI units (N m, N, rad ...: ``action_scale.to_physical``)
``policy_action``     out     the network's own action (a residual policy's correction)
====================  ======  =====================================================================

The state outputs are fed back as the next tick's inputs (``frames_out`` -> ``frames`` ...).  The
residual base is not inside the graph: gaitgym's bases are controllers with their own model of the
robot (computed torque's inverse dynamics, a playback's phase tracking, SMC's sliding surface), not
a fixed function of one observation, so the loop computes ``base_action`` with the same controller
(``gaitgym.policies.make_policy(base, env).predict(obs)``, or the robot's own implementation of it)
and the graph adds the learned correction.  The graph holds no env and no Python: one
``onnxruntime`` call per control period (see docs/deployment.md for the loop and its timing).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

__all__ = ["OnnxPolicy", "export_onnx", "graph_io"]


# the state a graph takes and returns: each input fed back from its output of the last tick
_FED_BACK = {"past_action": "policy_action", "frames": "frames_out", "lstm_h": "lstm_h_out", "lstm_c": "lstm_c_out"}


def _inputs(learned, env, residual: bool, recurrent: bool) -> dict:
    """The graph's inputs in order, each as a zero tensor of its shape (the tracing example)."""
    import torch

    h, nu = learned.history, env.action_space.shape[0]
    out = {"observation": torch.zeros(1, env.observation_space.shape[0])}
    if residual:
        out["base_action"] = torch.zeros(1, nu)
    if h.past_action:
        out["past_action"] = torch.zeros(1, nu)
    if h.frame_stack > 1:
        out["frames"] = torch.zeros(1, learned.policy.observation_space.shape[0])
    if recurrent:
        out["lstm_h"] = out["lstm_c"] = torch.zeros(learned.policy.lstm_hidden_state_shape)  # (layers, 1, hidden)
    return out


def _module(learned, names: list[str], residual_scale: float | None, action_scale, recurrent: bool):
    """The torch module of the graph (module docstring) around a loaded :class:`SB3Policy`; its
    inputs are ``names`` (:func:`_inputs`), its outputs action, command, policy_action, then the
    fed-back state (frames_out, lstm_h_out, lstm_c_out) where it has them."""
    import torch

    policy, stats = learned.policy, learned.statistics
    low = torch.as_tensor(policy.action_space.low, dtype=torch.float32)
    high = torch.as_tensor(policy.action_space.high, dtype=torch.float32)

    class Graph(torch.nn.Module):
        def __init__(self):
            super().__init__()
            self.policy = policy
            norm = stats is not None and stats.norm_obs
            self.register_buffer("mean", torch.as_tensor(stats.obs_mean if norm else [0.0], dtype=torch.float32))
            self.register_buffer("std", torch.as_tensor(np.sqrt(stats.obs_var + stats.epsilon) if norm else [1.0], dtype=torch.float32))
            self.clip = float(stats.clip_obs) if norm else float("inf")
            self.register_buffer("centre", torch.as_tensor(action_scale.centre, dtype=torch.float32))
            self.register_buffer("half_range", torch.as_tensor(action_scale.half_range, dtype=torch.float32))

        def forward(self, *tensors):
            given = dict(zip(names, tensors))
            # the order training fed them: observation, base action, past action; normalized; stacked
            x = torch.cat([given[n] for n in ("observation", "base_action", "past_action") if n in given], -1)
            x = torch.clamp((x - self.mean) / self.std, -self.clip, self.clip)
            state = []
            if "frames" in given:
                x = torch.cat([given["frames"][:, x.shape[-1] :], x], -1)
                state.append(x)
            if recurrent:  # SB3's own deterministic step; the loop zeroes the state at an episode's start
                actions, lstm = self.policy._predict(x, (given["lstm_h"], given["lstm_c"]), torch.zeros(x.shape[0]), True)
                state += list(lstm)
            else:
                actions = self.policy._predict(x, deterministic=True)
            if self.policy.squash_output:  # SAC/TD3/TQC: tanh-squashed in [-1, 1], unscaled to the action range (SB3's predict)
                actions = low + 0.5 * (actions + 1.0) * (high - low)
            else:
                actions = torch.maximum(torch.minimum(actions, high), low)
            base = given.get("base_action")
            action = actions if base is None else torch.clamp(base + residual_scale * actions, -1.0, 1.0)
            return (action, self.centre + self.half_range * action, actions, *state)

    return Graph().eval()


def export_onnx(policy, env, path: Path | str) -> Path:
    """Write ``policy`` (a loaded learned policy: :class:`SB3Policy` or a residual one around it)
    for ``env`` to ``path`` as ONNX (module docstring); returns the path."""
    import warnings

    import torch

    from gaitgym.policies.residual import ResidualPolicy
    from gaitgym.policies.sb3 import SB3Policy

    residual = isinstance(policy, ResidualPolicy)
    learned = policy.learned if residual else policy
    if not isinstance(learned, SB3Policy):
        raise ValueError(f"only learned policies export to ONNX (a classical controller runs as it is), got {type(learned).__name__}")
    recurrent = hasattr(learned.policy, "lstm_actor")
    example = _inputs(learned, env, residual, recurrent)
    inputs = list(example)
    outputs = ["action", "command", "policy_action", *(_FED_BACK[n] for n in inputs if n in ("frames", "lstm_h", "lstm_c"))]
    module = _module(learned, inputs, policy.scale if residual else None, env.unwrapped.action_scale, recurrent)
    batch = {name: {1 if name.startswith("lstm") else 0: "batch"} for name in inputs + outputs}
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    # the TorchScript exporter is deprecated upstream (pinned torch 2.13 has it); its tracer warns of
    # shape checks it freezes, which the fixed per-tick shapes here make true (tests/test_export.py)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", DeprecationWarning)
        warnings.simplefilter("ignore", torch.jit.TracerWarning)
        torch.onnx.export(module, tuple(example.values()), str(path), dynamo=False, input_names=inputs, output_names=outputs,
                          dynamic_axes=batch, opset_version=17)  # fmt: skip
    return path


def graph_io(path: Path | str) -> tuple[list[str], list[str]]:
    """The input and output names of an exported graph, with their shapes (``name[batch, 22]``)."""
    import onnx

    graph = onnx.load(str(path)).graph

    def shown(v):
        dims = [d.dim_param or str(d.dim_value) for d in v.type.tensor_type.shape.dim]
        return f"{v.name}[{', '.join(dims)}]"

    return [shown(v) for v in graph.input], [shown(v) for v in graph.output]


class OnnxPolicy:
    """An exported graph behind the policy interface (``reset``/``predict``), its state fed back
    as a control loop does: what the export test scores against the torch policy."""

    def __init__(self, path: Path | str, base=None):
        import onnxruntime

        self.session = onnxruntime.InferenceSession(str(path), providers=["CPUExecutionProvider"])
        self.inputs = {i.name: i.shape for i in self.session.get_inputs()}
        self.outputs = [o.name for o in self.session.get_outputs()]
        if ("base_action" in self.inputs) != (base is not None):
            raise ValueError("a residual policy's graph needs its base controller (base=...), and only such a graph takes one")
        self.base = base
        self.reset()

    def reset(self, seed: int | None = None) -> None:
        self.state = {}
        if self.base is not None:
            self.base.reset(seed)

    def predict(self, obs, state=None, episode_start=None, deterministic: bool = True):
        obs = np.asarray(obs, dtype=np.float32)
        feed = {"observation": obs[None]}
        if self.base is not None:
            feed["base_action"] = np.asarray(self.base.predict(obs)[0], dtype=np.float32)[None]
        for name, shape in self.inputs.items():
            if name not in feed:  # a state input: zeros at an episode's start, then the graph's own output
                zeros = np.zeros([1 if not isinstance(n, int) else n for n in shape], np.float32)
                feed[name] = self.state.get(name, zeros)
        result = dict(zip(self.outputs, self.session.run(self.outputs, feed)))
        self.state = {name: result[out] for name, out in _FED_BACK.items() if name in self.inputs}
        return result["action"][0], None
