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


def _module(learned, residual_scale: float | None, action_scale):
    """The torch module of the graph (module docstring) around a loaded :class:`SB3Policy`."""
    import torch

    policy, stats, h = learned.policy, learned.statistics, learned.history
    recurrent = hasattr(policy, "lstm_actor")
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

        def forward(self, observation, *state):
            state = list(state)
            base = state.pop(0) if residual_scale is not None else None
            x = observation if base is None else torch.cat([observation, base], -1)
            if h.past_action:
                x = torch.cat([x, state.pop(0)], -1)
            x = torch.clamp((x - self.mean) / self.std, -self.clip, self.clip)
            outputs = []
            if h.frame_stack > 1:
                x = torch.cat([state.pop(0)[:, x.shape[-1] :], x], -1)
                outputs.append(x)
            if recurrent:
                lstm_h, lstm_c = state.pop(0), state.pop(0)
                actions, (lstm_h, lstm_c) = _recurrent_action(self.policy, x, (lstm_h, lstm_c))
                outputs += [lstm_h, lstm_c]
            elif hasattr(self.policy, "action_net"):  # PPO/A2C: the Gaussian's mean
                features = self.policy.extract_features(x, self.policy.pi_features_extractor)
                actions = self.policy.action_net(self.policy.mlp_extractor.forward_actor(features))
            elif hasattr(self.policy.actor, "get_action_dist_params"):  # SAC/TQC: the squashed Gaussian's mean
                actions = torch.tanh(self.policy.actor.get_action_dist_params(x)[0])
            else:  # TD3: the deterministic actor
                actions = self.policy.actor(x)
            if self.policy.squash_output:  # SAC/TD3/TQC: tanh-squashed in [-1, 1], unscaled to the action range
                actions = low + 0.5 * (actions + 1.0) * (high - low)
            else:
                actions = torch.maximum(torch.minimum(actions, high), low)
            action = actions if base is None else torch.clamp(base + residual_scale * actions, -1.0, 1.0)
            return (action, self.centre + self.half_range * action, actions, *outputs)

    return Graph().eval(), recurrent


def _recurrent_action(policy, x, lstm_states):
    """RecurrentPPO's deterministic action (the Gaussian's mean) and the actor LSTM's next state,
    one step of one sequence (the loop zeroes the state at an episode's start; the critic's LSTM
    does not act)."""
    features = policy.extract_features(x, policy.pi_features_extractor)
    latent, states = policy.lstm_actor(features.unsqueeze(0), lstm_states)
    return policy.action_net(policy.mlp_extractor.forward_actor(latent.squeeze(0))), states


def _names(learned, residual: bool, recurrent: bool) -> tuple[list[str], list[str]]:
    h = learned.history
    inputs = ["observation", *(["base_action"] if residual else []), *(["past_action"] if h.past_action else []),
              *(["frames"] if h.frame_stack > 1 else []), *(["lstm_h", "lstm_c"] if recurrent else [])]  # fmt: skip
    outputs = ["action", "command", "policy_action", *(["frames_out"] if h.frame_stack > 1 else []),
               *(["lstm_h_out", "lstm_c_out"] if recurrent else [])]  # fmt: skip
    return inputs, outputs


def _example_inputs(learned, env, residual: bool, recurrent: bool):
    import torch

    h, nu = learned.history, env.action_space.shape[0]
    obs = torch.zeros(1, env.observation_space.shape[0])
    out = [obs]
    if residual:
        out.append(torch.zeros(1, nu))
    if h.past_action:
        out.append(torch.zeros(1, nu))
    if h.frame_stack > 1:
        out.append(torch.zeros(1, learned.policy.observation_space.shape[0]))
    if recurrent:
        shape = learned.policy.lstm_hidden_state_shape  # (layers, 1, hidden)
        out += [torch.zeros(shape), torch.zeros(shape)]
    return tuple(out)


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
    module, recurrent = _module(learned, policy.scale if residual else None, env.unwrapped.action_scale)
    inputs, outputs = _names(learned, residual, recurrent)
    example = _example_inputs(learned, env, residual, recurrent)
    batch = {name: {1 if name.startswith("lstm") else 0: "batch"} for name in inputs + outputs}
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    # the TorchScript exporter is deprecated upstream (pinned torch 2.13 has it); its tracer warns of
    # shape checks it freezes, which the fixed per-tick shapes here make true (tests/test_export.py)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", DeprecationWarning)
        warnings.simplefilter("ignore", torch.jit.TracerWarning)
        torch.onnx.export(module, example, str(path), dynamo=False, input_names=inputs, output_names=outputs,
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
        if "past_action" in self.inputs:
            self.state["past_action"] = result["policy_action"]
        for name in ("frames", "lstm_h", "lstm_c"):
            if name in self.inputs:
                self.state[name] = result[f"{name}_out"]
        return result["action"][0], None
