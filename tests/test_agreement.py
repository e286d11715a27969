"""The tolerances of tests/agreement.py: they pass last-bit differences, fail real ones, and the
trajectory tolerance bounds how far the dynamics carry a last-bit difference in a rollout."""

import gymnasium as gym
import mujoco
import numpy as np
import pytest
from agreement import ONE_EVALUATION, TRAJECTORY, assert_agree, assert_infos_agree
from gymnasium.envs.registration import load_env_creator

from gaitgym.envs import ALL_ENV_IDS

MUJOCO = [i for i in ALL_ENV_IDS if getattr(load_env_creator(gym.spec(i).entry_point), "task_class", None)]
SHORT = {"n_cycles": 1, "random_start_phase": True, "reset_noise_scale": 0.05}  # the batch tests' episodes


def test_last_bits_pass_and_real_differences_fail():
    rng = np.random.default_rng(0)
    x = rng.normal(scale=300.0, size=1000)
    assert_agree(x * (1 + 8 * np.finfo(float).eps * rng.uniform(-1, 1, x.size)), x)  # ulps apart
    assert_agree(np.array([1e-20, 330.0]), np.array([0.0, 330.0]))  # judged on the array's scale
    with pytest.raises(AssertionError):
        assert_agree(x * (1 + 1e-9), x)
    with pytest.raises(AssertionError):
        assert_agree(np.array([np.nan, 1.0]), np.array([0.0, 1.0]))
    with pytest.raises(AssertionError, match="shapes"):
        assert_agree(x[:-1], x)
    with pytest.raises(AssertionError):
        assert_agree(np.array([1, 2]), np.array([1, 3]))  # integers exactly
    assert_infos_agree({"f": 1.0 + 1e-15, "sim_unstable": False}, {"f": 1.0, "sim_unstable": False})
    with pytest.raises(AssertionError):
        assert_infos_agree({"f": 1.0, "sim_unstable": True}, {"f": 1.0, "sim_unstable": False})
    assert ONE_EVALUATION < TRAJECTORY


@pytest.mark.parametrize("env_id", MUJOCO)
def test_a_last_bit_difference_grows_less_than_the_trajectory_tolerance(env_id):
    """Two rollouts, one started an ulp away in every position and velocity (what another CPU's last
    bits could do at a step), with the same actions over 1.5 short episodes (what the batch tests
    roll out), stay within TRAJECTORY of each other.  Measured on 2026-12-19: ankle 9e-12, rig
    4e-11, biped 3e-14, pelvis 2e-14 of the observation's scale."""
    fields = load_env_creator(gym.spec(env_id).entry_point).config_class.__dataclass_fields__
    kw = {k: v for k, v in SHORT.items() if k in fields}
    a, b = gym.make(env_id, **kw), gym.make(env_id, **kw)

    def restart(seed=None):
        first, _ = a.reset(seed=seed)
        b.reset(seed=seed)
        u = b.unwrapped
        u.data.qpos[:] = np.nextafter(u.data.qpos, np.inf)
        u.data.qvel[:] = np.nextafter(u.data.qvel, np.inf)
        mujoco.mj_forward(u.model, u.data)
        return first

    restart(seed=3)
    rng = np.random.default_rng(0)
    worst = 0.0
    for _ in range(3 * a.unwrapped._episode_steps // 2):
        action = rng.uniform(-1, 1, a.action_space.shape)
        oa, _, ta, tra, _ = a.step(action)
        ob, *_ = b.step(action)
        worst = max(worst, float(np.max(np.abs(oa - ob))) / max(1.0, float(np.max(np.abs(oa)))))
        if ta or tra:
            restart()
    assert worst < TRAJECTORY, f"an ulp grew to {worst:.2g} of the observation's scale"
