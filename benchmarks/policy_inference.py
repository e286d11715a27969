"""A shipped policy's cost per control period, exported (ONNX Runtime) and as gaitgym scores it (torch).

For each env that ships a policy: the time of one action from one observation -- the exported graph
(``gaitgym export``: normalization, history and the residual composition inside; a residual base
computed beside it, timed with it) and ``SB3Policy.predict`` -- against the raw MuJoCo physics of
one control period (``mujoco.mj_step(model, data, nstep=frame_skip)``) measured in the same run,
and against the control period itself: the share of a real-time control loop a policy takes.
Each is the fastest of ``--repeats`` interleaved passes over ``--ticks`` states of an episode.

    python benchmarks/policy_inference.py [--env ID ...] [--ticks N] [--repeats K]
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

import gymnasium as gym
import mujoco
import numpy as np
from report import Report  # benchmarks/report.py (run as a script from the checkout)

from gaitgym.envs import ALL_ENV_IDS
from gaitgym.policies import make_policy, pretrained_path
from gaitgym.policies.export import OnnxPolicy, export_onnx
from gaitgym.policies.residual import ResidualPolicy, make_base


def _seconds(fn) -> float:
    start = time.perf_counter()
    fn()
    return time.perf_counter() - start


def measure(env_id: str, ticks: int, repeats: int, folder: Path) -> dict[str, float]:
    env = gym.make(env_id)
    u = env.unwrapped
    policy = make_policy("pretrained", env)
    graph_path = export_onnx(policy, env, folder / f"{env_id.split('/')[-1]}.onnx")
    base = make_base(policy.base.name, env, env_id) if isinstance(policy, ResidualPolicy) else None
    graph = OnnxPolicy(graph_path, base=base)
    model = getattr(u, "model", None)  # CompassGait integrates its own equations: no MuJoCo physics to compare with
    full = mujoco.mjtState.mjSTATE_INTEGRATION
    observations, states, obs = [], [], env.reset(seed=0)[0]
    for _ in range(ticks):
        observations.append(obs)
        if model is not None:
            states.append(_state(model, u.data, full))
        obs, _, terminated, truncated, _ = env.step(policy.predict(obs)[0])
        if terminated or truncated:
            obs = env.reset()[0]
    data = mujoco.MjData(model) if model is not None else None

    def run(p):
        p.reset(0)
        for o in observations:
            p.predict(o)

    def physics():  # each control period from the state the policy acted in
        for state in states:
            mujoco.mj_setState(model, data, state, full)
            mujoco.mj_step(model, data, nstep=u.frame_skip)

    kinds = {"onnx": lambda: run(graph), "torch": lambda: run(policy)}
    if base is not None:
        kinds["base"] = lambda: run(base)
    if model is not None:
        kinds["physics"] = physics
    times = {"physics": float("nan"), "base": 0.0} | {k: float("inf") for k in kinds}
    for _ in range(repeats):  # interleaved: a busy neighbour slows one pass, not one kind
        for kind, fn in kinds.items():
            times[kind] = min(times[kind], _seconds(fn))
    return {k: v / ticks for k, v in times.items()} | {"dt": u.dt, "residual": base is not None}


def _state(model, data, spec) -> np.ndarray:
    state = np.empty(mujoco.mj_stateSize(model, spec))
    mujoco.mj_getState(model, data, state, spec)
    return state


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--env", nargs="+", default=[i for i in ALL_ENV_IDS if pretrained_path(i)])
    parser.add_argument("--ticks", type=int, default=400)
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args()
    report = Report("policy_inference")
    report.line(f"One action per control period, batch of one, the fastest of {args.repeats} passes over {args.ticks} states "
                "(µs per action; the physics column is one control period of raw `mj_step`; CompassGait has no MuJoCo model):")  # fmt: skip
    report.line()
    report.line("| env | control period (ms) | ONNX Runtime (µs) | of it, the residual base (µs) | torch `SB3Policy` (µs) | physics (µs) "
                "| ONNX / physics | ONNX share of the period |")  # fmt: skip
    report.line("|---|---|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        for env_id in args.env:
            m = measure(env_id, args.ticks, args.repeats, Path(tmp))
            base = f"{m['base'] * 1e6:.0f}" if m["residual"] else "—"
            physics = ("—", "—") if np.isnan(m["physics"]) else (f"{m['physics'] * 1e6:.0f}", f"{m['onnx'] / m['physics']:.2f}")
            report.line(f"| {env_id} | {m['dt'] * 1e3:g} | {m['onnx'] * 1e6:.0f} | {base} | {m['torch'] * 1e6:.0f} | {physics[0]} | "
                        f"{physics[1]} | {m['onnx'] / m['dt']:.2%} |")  # fmt: skip
    report.save()


if __name__ == "__main__":
    main()
