"""Headless rendering of a policy to a video file."""

import imageio.v2 as imageio
import pytest

from gaitgym.training.cli import main
from gaitgym.training.video import choose_gl_backend, record_video


@pytest.mark.parametrize("suffix", [".gif", ".mp4"])
def test_policy_video_renders_headless(tmp_path, suffix):
    assert choose_gl_backend() in ("egl", "osmesa", "glfw")
    path = record_video("gaitgym/BionicAnkle-v0", "pd", tmp_path / f"pd{suffix}", env_kwargs={"n_cycles": 1}, fps=10, size=64)
    reader = imageio.get_reader(path)
    count = reader.count_frames() if suffix == ".mp4" else reader.get_length()
    first = reader.get_data(0)
    assert count >= 10 and first.shape[:2] == (64, 64)
    assert first.std() > 1  # not a blank image


def test_eval_cli_writes_a_video(tmp_path):
    video = tmp_path / "smc.gif"
    assert (
        main(
            [
                "eval",
                "--env",
                "gaitgym/BionicAnkle-v0",
                "--policy",
                "smc",
                "--seeds",
                "0",
                "--env-kwargs",
                "n_cycles=1",
                "--no-plots",
                "--out",
                str(tmp_path),
                "--video",
                str(video),
            ]
        )
        == 0
    )
    assert video.stat().st_size > 1000


def test_bad_video_suffix_is_refused(tmp_path):
    with pytest.raises(ValueError, match=r"\.mp4 or \.gif"):
        record_video("gaitgym/BionicAnkle-v0", "pd", tmp_path / "x.avi")
