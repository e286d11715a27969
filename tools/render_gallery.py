"""The README's picture of the robots: every registered env rendered by MuJoCo mid-gait, side by side.

    MUJOCO_GL=egl python tools/render_gallery.py [--out docs/images/robots.png]

Each env runs its first baseline for ``--seconds`` of simulated time from seed 0, then renders one
frame with the env's own camera (``render_mode="rgb_array"``); the frames are tiled in one figure,
each titled with its env id.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import gymnasium as gym
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

import gaitgym  # noqa: F401 (registers the envs)
from gaitgym.envs import ALL_ENV_IDS
from gaitgym.policies import baseline_names, make_policy

ROOT = Path(__file__).resolve().parents[1]


def frame(env_id: str, seconds: float):
    env = gym.make(env_id, render_mode="rgb_array")
    policy = make_policy(baseline_names(env_id)[-1], env, env_id)
    policy.reset(0)
    obs, _ = env.reset(seed=0)
    for _ in range(int(seconds / env.unwrapped.config.control_dt)):
        obs, _, terminated, truncated, _ = env.step(policy.predict(obs, deterministic=True)[0])
        if terminated or truncated:
            break
    image = env.render()
    env.close()
    return image


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--out", type=Path, default=ROOT / "docs" / "images" / "robots.png")
    parser.add_argument("--seconds", type=float, default=0.6, help="simulated time before the frame")
    args = parser.parse_args(argv)
    fig, axes = plt.subplots(1, len(ALL_ENV_IDS), figsize=(3 * len(ALL_ENV_IDS), 3.3))
    for ax, env_id in zip(axes, ALL_ENV_IDS):
        ax.imshow(frame(env_id, args.seconds))
        ax.set_title(env_id.split("/")[-1], fontsize=10)
        ax.axis("off")
    fig.tight_layout()
    args.out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(args.out, dpi=80)
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
