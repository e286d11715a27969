"""Headless videos of a policy: MuJoCo offscreen rendering (EGL or OSMesa) to MP4 or GIF."""

from __future__ import annotations

import ctypes.util
import os
from pathlib import Path

__all__ = ["check_video_support", "choose_gl_backend", "record_video"]


def choose_gl_backend() -> str:
    """``MUJOCO_GL`` if set; else GLFW with a display, EGL or OSMesa without one."""
    if os.environ.get("MUJOCO_GL"):
        return os.environ["MUJOCO_GL"]
    if os.environ.get("DISPLAY"):
        return "glfw"
    for backend, library in (("egl", "EGL"), ("osmesa", "OSMesa")):
        if ctypes.util.find_library(library):
            return backend
    raise RuntimeError("no headless OpenGL library found: install libegl1 or libosmesa6 (the Makefile does this with apt-get)")


def check_video_support(path: Path | str) -> None:
    """Refuse, before any work, a video file type we cannot write or a missing ``[video]`` extra."""
    import importlib.util

    path = Path(path)
    if path.suffix not in (".mp4", ".gif"):
        raise ValueError(f"video file must end in .mp4 or .gif, got {path.name}")
    needed = ["imageio"] + (["imageio_ffmpeg"] if path.suffix == ".mp4" else [])
    missing = [name for name in needed if importlib.util.find_spec(name) is None]
    if missing:
        raise ValueError(f"--video needs {' and '.join(missing)}, which are not installed: pip install 'gaitgym[video]'")


def record_video(
    env_id: str,
    policy_spec: str,
    path: Path | str,
    seed: int = 0,
    env_kwargs: dict | None = None,
    fps: int = 50,
    size: int = 480,
    trust: bool = False,
) -> Path:
    """Render one deterministic episode of ``policy_spec`` to ``path`` (.mp4 or .gif)."""
    path = Path(path)
    check_video_support(path)
    os.environ["MUJOCO_GL"] = choose_gl_backend()
    import gymnasium as gym
    import imageio.v2 as imageio

    import gaitgym  # noqa: F401
    from gaitgym.policies import make_policy
    from gaitgym.training.evaluate import policy_env_kwargs

    env_kwargs = policy_env_kwargs(policy_spec, env_id, env_kwargs)
    env = gym.make(env_id, render_mode="rgb_array", width=size, height=size, **env_kwargs)
    policy = make_policy(policy_spec, env, env_id, trust=trust)
    stride = max(1, round(env.metadata["render_fps"] / fps))
    policy.reset(seed)
    obs, _ = env.reset(seed=seed)
    frames, done, k = [env.render()], False, 0
    while not done:
        action, _ = policy.predict(obs, deterministic=True)
        obs, _, terminated, truncated, _ = env.step(action)
        done, k = terminated or truncated, k + 1
        if k % stride == 0:
            frames.append(env.render())
    env.close()
    path.parent.mkdir(parents=True, exist_ok=True)
    rate = env.metadata["render_fps"] / stride
    if path.suffix == ".gif":
        imageio.mimsave(path, frames, duration=1000.0 / rate, loop=0)
    else:
        imageio.mimsave(path, frames, fps=rate, macro_block_size=1)
    return path
