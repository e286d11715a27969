"""Shared core: configs, layouts, action scaling, reward primitives, base-env contracts."""

import dataclasses

import numpy as np
import pytest

from gaitgym.envs.ankle.env import AnkleConfig, AnkleRewardWeights, BionicAnkleEnv
from gaitgym.envs.core import rewards
from gaitgym.envs.core.config import as_dict, configure, describe
from gaitgym.envs.core.layout import ActionScale, Layout
from gaitgym.envs.core.metrics import EpisodeMetric


def test_configure_applies_nested_overrides_and_validates():
    cfg = configure(AnkleConfig, None, {"robot_mass": 70, "reward_weights": {"effort": -0.5}})
    assert cfg.robot_mass == 70.0 and isinstance(cfg.robot_mass, float)
    assert cfg.reward_weights == AnkleRewardWeights(effort=-0.5)
    assert as_dict(cfg)["reward_weights"]["effort"] == -0.5
    with pytest.raises(ValueError, match=r"robot_mass = -1.0 is out of range: allowed a number in \[0.0, 300.0\] kg"):
        configure(AnkleConfig, None, {"robot_mass": -1.0})
    with pytest.raises(ValueError, match="n_cycles must be an integer"):
        configure(AnkleConfig, None, {"n_cycles": 2.5})
    with pytest.raises(ValueError, match="random_start_phase must be True or False"):
        configure(AnkleConfig, None, {"random_start_phase": 1})
    with pytest.raises(ValueError, match="effort = 1.0 is out of range"):
        configure(AnkleConfig, None, {"reward_weights": {"effort": 1.0}})
    with pytest.raises(ValueError, match="must be finite"):
        configure(AnkleConfig, None, {"control_dt": float("nan")})


def test_config_replace_revalidates():
    with pytest.raises(ValueError, match="tracking_scale"):
        dataclasses.replace(AnkleConfig(), tracking_scale=0.0)
    assert dataclasses.replace(AnkleConfig(), walking_speed=None).walking_speed is None


def test_describe_lists_units_and_docs():
    rows = {name: (default, unit, doc) for name, default, unit, doc in describe(AnkleConfig)}
    assert rows["robot_mass"][1] == "kg" and rows["robot_mass"][2]
    assert rows["control_dt"][0] == "0.005"


def test_layout_and_action_scale():
    layout = Layout((("a", 2, "rad"), ("b", 1, "m")))
    assert layout.size == 3 and layout.slices == {"a": slice(0, 2), "b": slice(2, 3)}
    parts = layout.split(np.arange(6.0).reshape(2, 3))
    np.testing.assert_array_equal(parts["b"], [[2.0], [5.0]])
    with pytest.raises(ValueError, match="duplicate"):
        Layout((("a", 1, ""), ("a", 1, "")))
    scale = ActionScale(("u", "v"), ("N", "N m"), [-2.0, 0.0], [2.0, 10.0])
    np.testing.assert_allclose(scale.to_physical([1.0, -1.0]), [2.0, 0.0])
    np.testing.assert_allclose(scale.to_normalized(scale.to_physical([0.3, -0.7])), [0.3, -0.7])
    np.testing.assert_allclose(scale.to_normalized([10.0, 20.0]), [1.0, 1.0])


def test_reward_primitives_values_and_batch_shapes():
    assert rewards.exp_tracking(np.zeros(2), 0.1) == 1.0
    assert rewards.exp_tracking(np.array([0.1, 0.0]), 0.1) == pytest.approx(np.exp(-1))
    assert rewards.normalized_effort(np.array([1.0, -1.0]), 1.0) == 1.0
    assert rewards.normalized_effort(np.array([2.0, 0.0]), np.array([4.0, 1.0])) == pytest.approx(0.125)
    assert rewards.mechanical_power(np.array([2.0, -3.0]), np.array([1.0, 1.0])) == 5.0
    assert rewards.action_rate(np.ones(4), np.zeros(4)) == 1.0
    assert rewards.bound_violation(np.array([1.5, -0.5, 0.2]), -0.2, 1.0) == pytest.approx(0.25 + 0.09)
    batch = np.random.default_rng(0).normal(size=(5, 3, 2))
    for f in (lambda x: rewards.exp_tracking(x, 0.3), lambda x: rewards.normalized_effort(x, 1.0), lambda x: rewards.action_rate(x, 0 * x)):
        out = f(batch)
        assert out.shape == (5, 3)
        np.testing.assert_allclose(out[2, 1], f(batch[2, 1]))
    stacked = rewards.stack_terms(np.ones((5, 3)), np.zeros((5, 3)))
    assert stacked.shape == (5, 3, 2)


def test_episode_metric_reductions():
    assert EpisodeMetric("x", "k", "rms", "deg", 2.0)([3.0, -4.0]) == pytest.approx(2 * np.sqrt(12.5))
    assert EpisodeMetric("x", "k", "max_abs", "N")([1.0, -5.0]) == 5.0
    with pytest.raises(ValueError, match="unknown reduction"):
        EpisodeMetric("x", "k", "median", "N")


def test_env_refuses_weights_that_do_not_match_its_terms():
    from gaitgym.envs.ankle.task import AnkleTask

    class BrokenTask(AnkleTask):
        reward_terms = ("tracking", "effort")

    class Broken(BionicAnkleEnv):
        task_class = BrokenTask

    with pytest.raises(ValueError, match="has weights .* but BrokenTask computes terms"):
        Broken()


def test_every_env_refuses_impossible_inertias_before_compiling():
    """The base env checks the spec's explicit inertias (triangle inequality) for every robot."""
    import mujoco

    from gaitgym.envs.core.inertia import check_principal_inertia, check_spec_inertias

    check_principal_inertia("rod", (1.0, 1.0, 1e-6))  # a thin rod is fine
    with pytest.raises(ValueError, match="'plate'.*physically impossible.*I3 = 2.1"):
        check_principal_inertia("plate", (1.0, 1.0, 2.1))
    spec = mujoco.MjSpec()
    body = spec.worldbody.add_body(name="slab", mass=1.0, inertia=[0.1, 0.1, 0.5], explicitinertial=True)
    body.add_joint(name="hinge")
    with pytest.raises(ValueError, match="'slab'"):
        check_spec_inertias(spec)


def test_numpy_scalars_are_config_values_and_booleans_are_not_numbers():
    import gymnasium as gym

    env = gym.make("gaitgym/BionicAnkle-v0", robot_mass=np.float32(70.0), n_cycles=np.int64(2),
                   preview_times=np.array([0.1, 0.2]), random_start_phase=np.bool_(True))  # fmt: skip
    cfg = env.unwrapped.config
    assert (cfg.robot_mass, cfg.n_cycles, cfg.preview_times, cfg.random_start_phase) == (70.0, 2, (0.1, 0.2), True)
    assert type(cfg.robot_mass) is float and type(cfg.n_cycles) is int and type(cfg.random_start_phase) is bool
    with pytest.raises(ValueError, match="AnkleConfig.n_cycles must be an integer"):
        gym.make("gaitgym/BionicAnkle-v0", n_cycles=np.float64(2.5))
    with pytest.raises(ValueError, match="AnkleConfig.robot_mass must be"):
        gym.make("gaitgym/BionicAnkle-v0", robot_mass=np.bool_(True))


@pytest.mark.parametrize(
    "env_id, kwargs, message",
    [
        ("gaitgym/BionicAnkle-v0", {"width": 0}, "width must be an integer number of pixels"),
        ("gaitgym/BionicAnkle-v0", {"height": 2.5}, "height must be an integer number of pixels"),
        ("gaitgym/BionicAnkle-v0", {"camera_name": "top"}, "camera_name 'top' is not a camera of BionicAnkleEnv; allowed: \\['side'\\]"),
        ("gaitgym/ProsthesisRig-v0", {"standoff": 0.75}, "ProsthesisConfig.standoff = 0.75 m .* must be in \\[0.89\\d, 1.10\\d\\] m"),
        ("gaitgym/Biped-v0", {"step_length": 0.1}, "BipedConfig: the walking pattern for step_length = 0.1"),
    ],
)
def test_bad_render_and_geometry_arguments_name_the_field(env_id, kwargs, message):
    import gymnasium as gym

    with pytest.raises(ValueError, match=message):
        gym.make(env_id, **kwargs)


def test_column_is_a_scalar_for_one_env_and_a_view_for_a_batch():
    from gaitgym.envs.core.task import as_slice, column

    one, batch = np.array([0.5, -1.25, 3.0]), np.arange(12.0).reshape(4, 3)
    assert type(column(one, 1)) is np.float64 and column(one, 1) == -1.25
    np.testing.assert_array_equal(column(batch, 2), batch[:, 2])
    assert np.shares_memory(column(batch, 2), batch)
    np.testing.assert_array_equal(column(np.zeros((2, 4, 3)) + np.arange(3), 1), np.ones((2, 4)))  # higher ranks: x[..., i]
    assert as_slice([3, 4, 5]) == slice(3, 6)
    np.testing.assert_array_equal(as_slice([0, 2]), [0, 2])


def test_weighing_sums_the_weighted_terms_in_order_for_one_env_and_a_batch():
    """The compiled weighing: each weighted term is weight * term, the reward their sum in term
    order (what ``info["reward/<term>"]`` adds up to), and a batch's rows are one env's.  Exact on
    any CPU: one kernel, whose products and in-order sums are each a single correctly rounded
    IEEE operation (no fastmath, so no fused multiply-add), as Python's own ``*`` and ``+`` are."""
    from gaitgym.envs.core.contract import RewardComposer

    composer = RewardComposer(AnkleRewardWeights(), BionicAnkleEnv.task_class.reward_terms, "AnkleTask")
    terms = np.random.default_rng(0).normal(size=(5, len(composer.terms)))
    batch_reward, batch_weighted = composer.weigh_batch(terms)
    for row, reward, weighted in zip(terms, batch_reward, batch_weighted):
        got_reward, info, got_weighted = composer.weigh(row)
        assert got_reward == reward and np.array_equal(got_weighted, weighted)
        assert list(info.values()) == [w * t for w, t in zip(composer.weights.tolist(), row.tolist())]
        total = 0.0
        for value in info.values():
            total += value
        assert got_reward == total


def test_actions_are_clipped_to_the_normalized_range_without_touching_the_callers_array():
    from gaitgym.envs.core.contract import check_action

    action = np.array([1.5, -0.25, -7.0], dtype=np.float32)
    clipped = check_action(action, (3,), ("a", "b", "c"))
    assert clipped.dtype == np.float64 and clipped.tolist() == [1.0, -0.25, -1.0]
    assert action.tolist() == [1.5, -0.25, -7.0]
    with pytest.raises(ValueError, match=r"must be finite, got \[1.5, nan, -7.0\]"):
        check_action([1.5, np.nan, -7.0], (3,), ("a", "b", "c"))


def test_kernels_compile_uncached_with_a_warning_where_no_cache_is_writable(monkeypatch):
    """A read-only install with no writable cache directory: Numba refuses ``cache=True`` at
    decoration, and the kernel compiles in the process instead (one warning naming
    NUMBA_CACHE_DIR); another error is not swallowed."""
    import numba

    from gaitgym.envs.core import kernels

    njit = numba.njit

    def refusing(error):
        def jit(cache=False, **options):
            if cache:
                raise RuntimeError(error)
            return njit(**options)

        return jit

    monkeypatch.setattr(numba, "njit", refusing("cannot cache function 'twice': no locator available for file 'site-packages/x.py'"))
    monkeypatch.setattr(kernels, "_warned", False)

    def twice(x):
        return 2.0 * x

    with pytest.warns(RuntimeWarning, match="NUMBA_CACHE_DIR"):
        compiled = kernels.kernel(twice)
    assert compiled(1.5) == 3.0 and compiled.signatures  # compiled by Numba, not the Python function
    monkeypatch.setattr(numba, "njit", refusing("something else"))
    with pytest.raises(RuntimeError, match="something else"):
        kernels.kernel(twice)
