"""Compass-gait walker: dynamics invariants, the heel-strike map, the source's limit cycles, the env."""

from dataclasses import replace

import gymnasium as gym
import numpy as np
import pytest

from gaitgym.envs.biped.compass import FLAT_HIP, PASSIVE_SLOPE, CompassParameters, CompassWalker, HipSwing
from gaitgym.envs.biped.compass_env import START
from gaitgym.envs.biped.limit_cycle import (
    FLAT_HIPSWING,
    basin_samples,
    find_limit_cycle,
    flat_hipswing_cycle,
    passive_slope_cycle,
    return_map,
)
from gaitgym.policies import make_policy
from gaitgym.training.evaluate import run_episode


@pytest.fixture(scope="module")
def passive():
    return passive_slope_cycle()


@pytest.fixture(scope="module")
def flat():
    return flat_hipswing_cycle()


@pytest.mark.parametrize("params", [PASSIVE_SLOPE, FLAT_HIP], ids=["slope", "flat"])
def test_single_stance_conserves_energy(params):
    walker = CompassWalker(params)
    step = walker.step(np.array([-0.2, 0.2, 0.25, 0.18]))
    energy = np.array([walker.energy(x) for x in step.x])
    assert np.ptp(energy) < 1e-8 * max(1.0, abs(energy[0]))


def kinematics(p: CompassParameters, x, contact_x: float):
    """Independent positions and velocities of hip and leg COMs (stance arc centre at contact_x)."""
    t1, t2, w1, w2 = x
    u1, u2 = np.array([np.sin(t1), np.cos(t1)]), np.array([np.sin(t2), np.cos(t2)])
    d1, d2 = np.array([np.cos(t1), -np.sin(t1)]), np.array([np.cos(t2), -np.sin(t2)])
    hip = np.array([contact_x, p.r]) + (p.l - p.r) * u1
    v_hip = (np.array([p.r, 0.0]) + (p.l - p.r) * d1) * w1
    return [(p.M, hip, v_hip, 0.0), (p.m, hip - p.c * u1, v_hip - p.c * d1 * w1, -w1), (p.m, hip - p.c * u2, v_hip - p.c * d2 * w2, -w2)]


def angular_momentum(p, bodies, point):
    total = 0.0
    for m, pos, vel, omega in bodies:
        r = pos - point
        total += m * (r[0] * vel[1] - r[1] * vel[0]) + (p.I * omega if m == p.m else 0.0)
    return total


@pytest.mark.parametrize("params", [PASSIVE_SLOPE, FLAT_HIP], ids=["slope", "flat"])
def test_heel_strike_conserves_angular_momentum(params):
    """About the new contact point for the whole walker, and about the hip for the trailing leg."""
    p, walker = params, CompassWalker(params)
    theta = 0.22
    pre = np.array([theta, -theta, 0.3, 0.25])
    post = walker.heel_strike(pre)
    before = kinematics(p, pre, contact_x=0.0)
    hip = before[0][1]
    lead_centre_x = hip[0] - (p.l - p.r) * np.sin(pre[1])
    contact = np.array([lead_centre_x, 0.0])
    after = kinematics(p, post, contact_x=lead_centre_x)
    np.testing.assert_allclose(after[0][1], hip, atol=1e-12)  # same configuration
    assert angular_momentum(p, after, contact) == pytest.approx(angular_momentum(p, before, contact), rel=1e-10)
    trailing_before = angular_momentum(p, [before[1]], hip)  # old stance leg = new swing leg
    trailing_after = angular_momentum(p, [after[2]], hip)
    assert trailing_after == pytest.approx(trailing_before, rel=1e-9, abs=1e-12)
    assert post[0] == pytest.approx(-theta) and post[1] == pytest.approx(theta)


def test_passive_walker_limit_cycle_matches_the_simplest_walking_model(passive):
    """Garcia et al. (1998): stable period-1 gait at gamma = 0.009 with stance angle 0.2003 rad."""
    assert passive.z[0] == pytest.approx(0.2003, abs=5e-4)
    assert passive.stable
    assert np.abs(passive.eigenvalues).max() == pytest.approx(0.58, abs=0.03)
    assert passive.residual < 1e-10
    assert passive.step_length == pytest.approx(2 * np.sin(passive.z[0]))
    np.testing.assert_allclose(passive.z, START["passive_slope"], atol=1e-6)  # the env's start state


def test_the_passive_walker_has_garcias_two_gaits():
    """Garcia et al. (1998), gamma = 0.009: a stable long-period gait (stance angle 0.2003 rad) and
    an unstable short-period one (0.1939 rad); our walker has M = 1000, m = 1 instead of the
    limit m/M -> 0, which moves both by well under 1e-3 rad."""
    from gaitgym.envs.biped.limit_cycle import passive_slope_cycles

    long, short = passive_slope_cycles()
    assert long.z[0] == pytest.approx(0.2003, abs=5e-4) and long.stable
    assert short.z[0] == pytest.approx(0.1939, abs=1e-3) and not short.stable
    assert short.step_period < long.step_period and max(abs(short.eigenvalues)) > 1.5


def test_limit_cycle_command_reports_both_passive_gaits(capsys):
    from gaitgym.training.cli import main

    assert main(["limit-cycle", "--model", "passive_slope"]) == 0
    out = capsys.readouterr().out
    long = next(line for line in out.splitlines() if "long period" in line)
    short = next(line for line in out.splitlines() if "short period" in line)
    assert "| 0.20016 |" in long and "| yes |" in long
    assert "| 0.19338 |" in short and "| no |" in short


def test_continuation_follows_both_gaits_until_the_long_one_loses_stability():
    """Over the slope: the long-period gait loses stability near gamma = 0.015 (Garcia: 0.0151),
    the short-period gait is unstable all along."""
    from gaitgym.envs.biped.limit_cycle import continuation, passive_slope_cycles, stability_boundary

    long, short = passive_slope_cycles()
    gammas = np.arange(0.009, 0.0171, 0.001)
    long_branch, short_branch = continuation(PASSIVE_SLOPE, long.z, gammas), continuation(PASSIVE_SLOPE, short.z, gammas)
    assert len(long_branch) == len(short_branch) == len(gammas)
    assert stability_boundary(long_branch) == pytest.approx(0.0151, abs=5e-4)
    assert not any(c.stable for _, c in short_branch)


def test_passive_gait_loses_stability_by_period_doubling():
    """Continuation in slope: an eigenvalue leaves through -1 near gamma = 0.015 (Garcia et al.: 0.0151)."""
    z = passive_slope_cycle().z
    results = {}
    for gamma in (0.012, 0.0145, 0.0155):
        cycle = find_limit_cycle(replace(PASSIVE_SLOPE, gamma=gamma), z)
        z, results[gamma] = cycle.z, cycle
    assert results[0.012].stable and results[0.0145].stable and not results[0.0155].stable
    assert min(results[0.0155].eigenvalues.real) < -1


def test_flat_hipswing_walker_has_a_stable_limit_cycle(flat):
    assert flat.stable and np.abs(flat.eigenvalues).max() < 0.8
    assert 0.25 < flat.step_length < 0.4 and flat.speed > 0
    np.testing.assert_allclose(flat.z, START["flat_hip"], atol=1e-6)


def test_flat_hipswing_gait_attracts_perturbed_steps(flat):
    _, converged = basin_samples(FLAT_HIP, flat, n=4, radius=0.03, steps=12, controller=FLAT_HIPSWING)
    assert converged.all()
    walk = return_map(FLAT_HIP, flat.z * 1.05, 12, FLAT_HIPSWING)
    assert np.abs(walk[-1] - flat.z).max() < np.abs(walk[0] - flat.z).max() / 10


def test_passive_flat_walker_runs_down_without_the_motor():
    walk = return_map(FLAT_HIP, START["flat_hip"], 6)  # zero torque on level ground loses energy at each impact
    assert len(walk) < 7 or walk[-1][0] < 0.8 * walk[0][0]


def test_unsupported_parameters_are_refused():
    with pytest.raises(ValueError, match="only w = d = 0"):
        CompassParameters(w=0.1)
    with pytest.raises(ValueError, match="foot radius"):
        CompassParameters(r=1.5)
    with pytest.raises(ValueError, match="model.*not allowed"):
        gym.make("gaitgym/CompassGait-v0", model="rimless")


@pytest.mark.parametrize("model,policy", [("passive_slope", "zero"), ("flat_hip", "hipswing")])
def test_env_walks_on_its_limit_cycle(model, policy):
    env = gym.make("gaitgym/CompassGait-v0", model=model, n_steps=6, reset_noise_scale=0.0)
    metrics, _ = run_episode(env, make_policy(policy, env), seed=0)
    assert metrics["heel_strikes"] == 6 and not metrics["unstable"]
    cycle = {"passive_slope": (0.3977, 3.8819), "flat_hip": (0.3227, 2.3177)}[model]
    assert metrics["step_length"] == pytest.approx(cycle[0], rel=0.02)  # zero-order-hold torque: close, not equal
    assert metrics["step_period"] == pytest.approx(cycle[1], rel=0.03)
    assert metrics["distance"] > 1.5


STANCE_REASONS = {"time": 0, "strike": 1, "fall": 2}


@pytest.mark.parametrize("params", [PASSIVE_SLOPE, FLAT_HIP], ids=["slope", "flat"])
def test_the_compiled_stance_is_solve_ivps_integration_step_for_step(params):
    """The env's compiled tick (stance.py) against CompassWalker.integrate (SciPy's RK45 and
    events) from perturbed starts, torques and tick lengths that end by time, by heel strike
    (through mid-stance scuffs) and by a fall: the same reason, end time, end state and hip work
    within 1e-9 -- far inside the integrator's tolerance (rtol 1e-8): the same steps, rounded
    differently (a sum's order, Cramer's rule for LAPACK's solve)."""
    from gaitgym.envs.biped.stance import integrate_at_torque, parameter_row

    walker, row = CompassWalker(params), parameter_row(params)
    theta, w1, w2 = START["passive_slope" if params is PASSIVE_SLOPE else "flat_hip"]
    rng = np.random.default_rng(0)
    out, work, seen = np.empty(4), np.empty(2), set()
    for _ in range(30):
        x = np.array([-theta, theta, w1, w2]) * (1 + rng.uniform(-0.3, 0.3, 4))
        torque, t0 = rng.uniform(-0.1, 0.1), rng.uniform(0.0, 2.0)
        t1 = t0 + rng.choice([0.05, 1.0, 4.0])
        ts, xs, reason = walker.integrate(x, lambda t, y, torque=torque: torque, t0, t1, rtol=1e-8, max_step=0.05)
        expected_work = float(np.sum(np.abs(torque * (xs[:, 2] - xs[:, 3])[1:]) * np.diff(ts)))
        t, code = integrate_at_torque(row, x, torque, t0, t1, 1e-8, 0.05, out, work)
        assert code == STANCE_REASONS[reason]
        assert t == pytest.approx(ts[-1], abs=1e-9) and work[0] == pytest.approx(expected_work, abs=1e-9)
        np.testing.assert_allclose(out, xs[-1], atol=1e-9)
        seen.add(reason)
    assert seen == {"time", "strike", "fall"}


@pytest.mark.parametrize("params, controller", [(PASSIVE_SLOPE, None), (FLAT_HIP, FLAT_HIPSWING)], ids=["slope", "flat"])
def test_the_compiled_stride_is_the_step_the_python_path_takes(params, controller):
    """``CompassWalker.stride`` (compiled: the analyses' thousands of strides) against ``step``
    (solve_ivp, Hipswing's two segments as Python laws) from perturbed post-impact states, falls
    included: the same outcome, the next post-impact state, duration and length within 1e-12 --
    the fixed points are solved to 1e-13 and their Jacobians by differences of 1e-5."""
    walker = CompassWalker(params)
    theta, w1, w2 = START["passive_slope" if controller is None else "flat_hip"]
    rng, outcomes = np.random.default_rng(0), set()
    for _ in range(8):
        z = np.array([theta, w1, w2]) * (1 + rng.uniform(-0.15, 0.15, 3))
        x = np.array([-z[0], z[0], z[1], z[2]])
        python, compiled = walker.step(x, controller), walker.stride(x, controller)
        assert python.fell == compiled.fell
        outcomes.add(python.fell)
        if not python.fell:
            np.testing.assert_allclose(compiled.end, python.end, atol=1e-12)
            assert compiled.duration == pytest.approx(python.duration, abs=1e-12)
            assert compiled.length == pytest.approx(python.length, abs=1e-12)
    assert False in outcomes


def test_env_flags_a_diverged_state_and_returns_the_last_finite_observation():
    """As the MuJoCo envs do (not zeros from nan_to_num)."""
    env = gym.make("gaitgym/CompassGait-v0")
    env.reset(seed=0)
    for _ in range(3):
        last, *_ = env.step(np.zeros(1))
    env.unwrapped.state[2] = np.nan
    obs, reward, terminated, truncated, info = env.step(np.zeros(1))
    assert info["sim_unstable"] and truncated and not terminated and reward == 0
    np.testing.assert_array_equal(obs, last)
    assert np.isfinite(info["distance"])


def test_hipswing_segments_switch_at_the_reference():
    law = HipSwing(P=0.2, D=0.1, q3ref=0.4)
    walker = CompassWalker(FLAT_HIP)
    step = walker.step(np.array([-0.2, 0.2, 0.27, 0.2]), law)
    q3 = step.x[:, 0] - step.x[:, 1]
    assert np.all(step.torque[q3 > 0.4 + 1e-9] == 0)  # Hipfree once the swing leg is ahead by q3ref
    assert np.any(step.torque != 0)


def test_the_work_term_sums_to_the_cost_of_transport():
    """``work`` is the hip power over the weight: summed over an episode times the tick and divided
    by the distance it is the episode's cost of transport (the primary metric)."""
    import gymnasium as gym

    from gaitgym.policies import make_policy

    env = gym.make("gaitgym/CompassGait-v0", n_steps=6, reward_weights={"work": -1.0})
    policy = make_policy("hipswing", env)
    obs, _ = env.reset(seed=0)
    total, done = 0.0, False
    while not done:
        obs, _, terminated, truncated, info = env.step(policy.predict(obs)[0])
        total += info["reward/work"]
        done = terminated or truncated
    assert info["heel_strikes"] == 6 and info["cost_of_transport"] > 0.01
    assert -total * env.unwrapped.dt / info["distance"] == pytest.approx(info["cost_of_transport"], rel=1e-9)


def test_a_step_longer_than_max_step_period_truncates_the_episode_as_stalled():
    """A walker balanced in place never strikes: the episode is truncated (flagged ``stalled``) once
    a step outlasts ``max_step_period``.  The passive walker's first step takes ~2.6 sqrt(l/g), so
    a bound of 1 ends the episode at the first tick past it, before any heel strike."""
    import gymnasium as gym

    env = gym.make("gaitgym/CompassGait-v0", max_step_period=1.0)
    env.reset(seed=0)
    ticks, done = 0, False
    while not done:
        _, _, terminated, truncated, info = env.step(np.zeros(1, dtype=np.float32))
        ticks += 1
        done = terminated or truncated
    assert truncated and not terminated and info["stalled"] and info["heel_strikes"] == 0
    step_time = env.unwrapped.time_in_step  # the first tick past 1.0 (up to the clock's rounding)
    assert step_time > 1.0 and step_time - env.unwrapped.dt <= 1.0 + 1e-9 and ticks * env.unwrapped.dt == pytest.approx(step_time)
    with pytest.raises(ValueError, match="max_step_period"):
        gym.make("gaitgym/CompassGait-v0", max_step_period=0.5)


def test_limit_cycle_cli_refuses_non_finite_parameters(capsys):
    """A nan or inf slope or gain sent the root finder on for ever; it is refused as an argument."""
    from gaitgym.training.cli import main

    for argv in (["--gamma", "nan"], ["--P", "inf"], ["--gamma-step", "0"], ["--D", "x"]):
        with pytest.raises(SystemExit) as exit_info:
            main(["limit-cycle", *argv])
        assert exit_info.value.code == 2
        assert f"argument {argv[0]}" in capsys.readouterr().err


@pytest.mark.parametrize("kwargs", [{"model": "passive_slope", "gamma": 0.012}, {"model": "passive_slope", "leg_mass": 2.0},
                                    {"leg_mass": 0.6}])  # fmt: skip
def test_a_walker_given_its_own_parameters_starts_on_its_own_gait(kwargs):
    """With a slope or a mass given, the start fell back to a fixed (0.2, 0.25, 0.2) and the passive
    walker fell at its first step: it now starts on that walker's fixed point -- one stride from
    it (the source's stride function, under the flat preset's Hipswing for the flat walker)
    returns to it -- and walks its episode without falling."""
    from gaitgym.envs.biped.limit_cycle import FLAT_HIPSWING, stride

    env = gym.make("gaitgym/CompassGait-v0", reset_noise_scale=0.0, **kwargs)
    u = env.unwrapped
    assert u.starts_on_gait and not np.allclose(u.start, START[kwargs.get("model", "flat_hip")], atol=1e-4)
    controller = FLAT_HIPSWING if kwargs.get("model", "flat_hip") == "flat_hip" else None
    np.testing.assert_allclose(stride(CompassWalker(u.params), u.start, controller), u.start, atol=1e-8)
    policy = make_policy("hipswing" if controller else "zero", env)
    metrics, _ = run_episode(env, policy, 0)
    assert metrics["heel_strikes"] == u.config.n_steps  # truncated after its steps, never terminated by a fall


def test_a_walker_without_a_gait_warns_and_says_so():
    with pytest.warns(UserWarning, match="no period-1 gait of this passive_slope walker"):
        env = gym.make("gaitgym/CompassGait-v0", model="passive_slope", gamma=-0.05)
    assert not env.unwrapped.starts_on_gait and tuple(env.unwrapped.start) == (0.2, 0.25, 0.2)
