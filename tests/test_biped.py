"""Biped-v0: DH kinematics, Jacobian and Lagrangian mass matrix vs MuJoCo, ZMP pattern, walking."""

import gymnasium as gym
import mujoco
import numpy as np
import pytest

from gaitgym.assets import asset_path
from gaitgym.envs.biped.gait import WalkingParameters, WalkingPattern
from gaitgym.envs.biped.kinematics import JOINTS, LEG_JOINTS, BipedKinematics
from gaitgym.policies import make_policy
from gaitgym.training.evaluate import run_episode


@pytest.fixture(scope="module")
def fixed_base():
    """The biped with its torso bolted to the world (the source's fixed-base leg models)."""
    spec = mujoco.MjSpec.from_file(str(asset_path("biped", "biped.xml")))
    spec.delete(spec.joint("root"))
    spec.key("home").qpos = np.zeros(11)
    model = spec.compile()
    return model, mujoco.MjData(model), BipedKinematics.from_model(model)


def random_joints(rng):
    q = rng.uniform(-0.6, 0.6, 11)
    q[[3, 8]] = rng.uniform(0.0, 2.0, 2)  # knees flex one way
    return q


def pose(model, data, q):
    data.qpos[[model.joint(j).qposadr[0] for j in JOINTS]] = q
    mujoco.mj_forward(model, data)
    torso = model.body("torso").id
    return data.xmat[torso].reshape(3, 3), data.xpos[torso]


def test_link_lengths_come_from_the_mjcf(fixed_base):
    _, _, kin = fixed_base
    assert (kin.hip_offset, kin.thigh, kin.shank) == (0.045, 0.12, 0.12)


def test_dh_foot_pose_equals_mujoco_ankle_site(fixed_base):
    model, data, kin = fixed_base
    rng = np.random.default_rng(0)
    for _ in range(10):
        q = random_joints(rng)
        rot, origin = pose(model, data, q)
        for side in ("left", "right"):
            h = kin.foot_pose(side, kin.chain(side, q))
            site = model.site(f"{side}_ankle").id
            np.testing.assert_allclose(rot @ h[:3, 3] + origin, data.site_xpos[site], atol=1e-12)
            np.testing.assert_allclose(rot @ h[:3, :3], data.site_xmat[site].reshape(3, 3), atol=1e-12)


def test_the_dh_table_is_in_the_modified_convention_not_the_printed_eq_1(fixed_base):
    """The source prints eq. (1) as the standard product Rz(theta) Tz(d) Tx(a) Rx(alpha) but lays
    its table out in the modified (Craig) order (alpha_{i-1}, a_{i-1}, d_i, theta_i).  Applied with
    the printed eq. (1) the table is no leg: the hip roll, knee and ankle axes all come out vertical
    and the ankle 0.285 m to the side at hip height.  Applied with the modified transform it is the
    robot: every joint axis is the MJCF's."""
    from gaitgym.envs.biped.kinematics import BASE

    model, data, kin = fixed_base
    rot, _ = pose(model, data, np.zeros(11))

    def standard(alpha, a, d, theta):
        ca, sa, ct, st = np.cos(alpha), np.sin(alpha), np.cos(theta), np.sin(theta)
        return np.array([[ct, -st * ca, st * sa, a * ct], [st, ct * ca, -ct * sa, a * st], [0, sa, ca, d], [0, 0, 0, 1]])

    names = ["waist", *LEG_JOINTS["left"]]
    mujoco_axes = np.array([rot.T @ data.xaxis[model.joint(n).id] for n in names])
    modified_axes = np.array([f[:3, 2] for f in kin.frames("left", np.zeros(6))])
    np.testing.assert_allclose(modified_axes, mujoco_axes, atol=1e-12)
    t = np.eye(4)
    t[:3, :3] = BASE["left"]
    standard_axes = []
    for row in kin.table("left", np.zeros(6)):
        standard_axes.append(t[:3, 2].copy())  # standard DH: joint i turns about z_{i-1}
        t = t @ standard(*row)
    standard_axes = np.array(standard_axes)
    vertical = np.abs(standard_axes[:, 2]) > 1 - 1e-9
    assert vertical[[1, 3, 4, 5]].all() and not np.allclose(standard_axes, mujoco_axes, atol=1e-3)
    np.testing.assert_allclose(t[:3, 3], [kin.hip_offset + kin.thigh + kin.shank, 0, 0], atol=1e-12)


def test_geometric_jacobian_equals_mj_jac(fixed_base):
    model, data, kin = fixed_base
    rng = np.random.default_rng(1)
    dofs = [model.joint(j).dofadr[0] for j in JOINTS]
    for _ in range(5):
        q = random_joints(rng)
        rot, _ = pose(model, data, q)
        for side, cols in (("left", [0, 1, 2, 3, 4, 5]), ("right", [0, 6, 7, 8, 9, 10])):
            jp, jr = np.zeros((3, model.nv)), np.zeros((3, model.nv))
            mujoco.mj_jacSite(model, data, jp, jr, model.site(f"{side}_ankle").id)
            jac = kin.jacobian(side, kin.chain(side, q))
            np.testing.assert_allclose(rot @ jac[:3], jp[:, [dofs[c] for c in cols]], atol=1e-12)
            np.testing.assert_allclose(rot @ jac[3:], jr[:, [dofs[c] for c in cols]], atol=1e-12)


def test_lagrangian_mass_matrix_equals_mj_fullM(fixed_base):
    model, data, kin = fixed_base
    rng = np.random.default_rng(2)
    dofs = [model.joint(j).dofadr[0] for j in JOINTS]
    full = np.zeros((model.nv, model.nv))
    for _ in range(5):
        q = random_joints(rng)
        pose(model, data, q)
        mujoco.mj_fullM(model, data, full)
        np.testing.assert_allclose(kin.mass_matrix(q), full[np.ix_(dofs, dofs)], rtol=1e-10, atol=1e-14)
        rot, origin = pose(model, data, q)
        np.testing.assert_allclose(rot @ kin.com(q) + origin, data.subtree_com[model.body("torso").id], atol=1e-12)


@pytest.mark.parametrize("side", ["left", "right"])
def test_leg_ik_reaches_its_targets_in_mujoco(fixed_base, side):
    model, data, kin = fixed_base
    hip = model.body(f"{side}_hip").id
    rng = np.random.default_rng(3)
    for _ in range(10):
        target = np.array([rng.uniform(-0.06, 0.06), rng.uniform(-0.03, 0.03), rng.uniform(-0.22, -0.16)])
        data.qpos[:] = 0
        data.qpos[[model.joint(j).qposadr[0] for j in LEG_JOINTS[side]]] = kin.leg_ik(side, target)
        mujoco.mj_forward(model, data)
        np.testing.assert_allclose(data.site(f"{side}_ankle").xpos - data.xpos[hip], target, atol=1e-12)
        np.testing.assert_allclose(data.site(f"{side}_ankle").xmat.reshape(3, 3)[:, 0], [0, 0, -1], atol=1e-12)  # sole flat
    with pytest.raises(ValueError, match="out of reach"):
        kin.leg_ik(side, [0.0, 0.0, -0.3])


def test_planned_zmp_stays_inside_the_support_polygon(fixed_base):
    _, _, kin = fixed_base
    pattern = WalkingPattern(kin, WalkingParameters(), steps=12)
    margin = pattern.zmp_margin(0.055, 0.032, 0.015)  # sole half sizes and offset of the MJCF
    assert margin.min() > 0.01  # m: at least 1 cm inside the support polygon at all times
    # the preview controller tracks the reference: planned ZMP within 1 cm of it
    assert np.abs(pattern.zmp - pattern.zmp_ref).max() < 0.01
    com_speed = np.gradient(pattern.com[:, 0], pattern.dt)
    walking = (pattern.t > 3) & (pattern.t < pattern.t[-1] - 4)
    assert np.mean(com_speed[walking]) == pytest.approx(pattern.p.speed, rel=0.05)


def test_walking_parameters_are_validated():
    with pytest.raises(ValueError, match="step_length must be in"):
        WalkingParameters(step_length=0.5)
    with pytest.raises(ValueError, match="step_length = 0.5 is out of range"):
        gym.make("gaitgym/Biped-v0", step_length=0.5)


@pytest.mark.parametrize("policy", ["ik_playback", "pd"])
def test_baselines_walk_twenty_seconds_without_falling(policy):
    env = gym.make("gaitgym/Biped-v0")
    assert env.unwrapped.episode_duration >= 20.0
    for seed in (0, 1):
        metrics, _ = run_episode(env, make_policy(policy, env), seed)
        assert metrics["steps"] * env.unwrapped.dt >= 20.0  # no fall: the episode ran to its end
        assert metrics["min_torso_height"] > 0.24
        assert metrics["distance"] == pytest.approx(env.unwrapped.pattern.com[-1, 0], rel=0.1)
        assert metrics["step_length"] == pytest.approx(0.04, rel=0.1)
        assert metrics["step_period"] == pytest.approx(0.6, rel=0.05)


def test_torque_mode_uses_the_servo_torque_limits():
    env = gym.make("gaitgym/Biped-v0", action_mode="torque").unwrapped
    np.testing.assert_allclose(env.action_scale.high, 1.5)
    env.reset(seed=0)
    for _ in range(10):
        _, _, terminated, _, _ = env.step(np.zeros(11))
    with pytest.raises(ValueError, match="action_mode='position'"):
        make_policy("ik_playback", env)
