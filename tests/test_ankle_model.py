"""The ankle's analytic kinematics and dynamics against MuJoCo and the source's claims."""

from dataclasses import replace

import gymnasium as gym
import mujoco
import numpy as np
import pytest

from gaitgym.assets import asset_path
from gaitgym.envs.ankle.model import JOINTS, WORKSPACE, AnkleDynamics, AnkleGeometry, performance_index
from gaitgym.envs.ankle.reference import SOURCE_STRIDE_FREQUENCY, ankle_reference

DEG = np.pi / 180


def workspace_grid(n=21):
    g = np.linspace(-WORKSPACE, WORKSPACE, n)
    return np.stack(np.meshgrid(g, g, indexing="ij"), -1).reshape(-1, 2)


@pytest.fixture(scope="module")
def geometry(ankle_model):
    return AnkleGeometry.from_model(ankle_model)


@pytest.fixture(scope="module")
def dynamics(ankle_model):
    return AnkleDynamics.from_model(ankle_model)


def test_geometry_read_from_mjcf(geometry):
    assert geometry == AnkleGeometry(0.06, 0.06, 0.11, 0.055)
    assert 0.04 <= geometry.platform_radius <= 0.08 and 0.10 <= geometry.rod_length <= 0.12  # source's tables


def test_forward_inverts_inverse_kinematics(geometry):
    theta = workspace_grid(41)
    np.testing.assert_allclose(geometry.forward(geometry.inverse(theta)), theta, atol=1e-9, rtol=0)


def test_forward_kinematics_refuses_unreachable_slider(geometry):
    with pytest.raises(ValueError, match="outside the reachable range"):
        geometry.forward([0.0, 0.5])


def settle_with_pinned_angles(theta):
    """MuJoCo closes the loop itself: ankle angles pinned by joint equalities, no gravity."""
    spec = mujoco.MjSpec.from_file(str(asset_path("ankle", "ankle.xml")))
    spec.option.gravity = [0, 0, 0]
    for joint, value in zip(("arc_rotation", "plate_pitch"), theta):
        eq = spec.add_equality()
        eq.type, eq.name1 = mujoco.mjtEq.mjEQ_JOINT, joint
        eq.data[:5] = [value, 0, 0, 0, 0]
        eq.solref = [0.002, 1]
    model = spec.compile()
    model.dof_damping[:] = np.maximum(model.dof_damping, 0.01)
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, 0)  # start from the neutral pose
    mujoco.mj_step(model, data, nstep=12000)
    assert np.abs(data.qvel).max() < 1e-5, "did not settle"
    return model, data


@pytest.mark.parametrize("theta_deg", [(20, -15), (-25, 25), (10, 22), (-5, -25)])
def test_inverse_kinematics_equals_mujoco_closed_loop(geometry, theta_deg):
    theta = np.deg2rad(theta_deg)
    model, data = settle_with_pinned_angles(theta)
    q = {j: data.qpos[model.joint(j).qposadr[0]] for j in JOINTS}
    assert q["slider"] == pytest.approx(geometry.slider_position(theta), abs=1e-6)
    u1, u2, u3 = geometry.branch_angles(theta)
    assert (q["rod_upper_u1"], q["rod_upper_u2"], q["rod_spin"]) == pytest.approx((u1, u2, u3), abs=1e-6)
    np.testing.assert_allclose([q[j] for j in JOINTS], geometry.joint_coordinates(theta), atol=1e-6)


def test_jacobian_equals_finite_differences(geometry):
    theta = workspace_grid(9)
    q = geometry.inverse(theta)
    h = 1e-7
    fd = np.stack([(geometry.forward(q + e) - geometry.forward(q - e)) / (2 * h) for e in np.eye(2) * h], -1)
    np.testing.assert_allclose(geometry.jacobian(theta), fd, rtol=1e-6, atol=1e-6)
    a, b = geometry.velocity_matrices(theta)
    np.testing.assert_allclose(np.einsum("...ij,...jk->...ik", a, geometry.jacobian(theta)), b, atol=1e-12)


def pose(model, data, geometry, theta, rate=(0.0, 0.0)):
    qpos = [model.joint(j).qposadr[0] for j in JOINTS]
    dofs = [model.joint(j).dofadr[0] for j in JOINTS]
    jq, _ = geometry.joint_jacobian(theta)
    data.qpos[qpos] = geometry.joint_coordinates(theta)
    data.qvel[dofs] = jq @ np.asarray(rate)
    mujoco.mj_forward(model, data)
    full = np.zeros((model.nv, 2))
    full[dofs] = jq
    return full, dofs


def test_jacobian_equals_mujoco_constrained_velocity_map(ankle_model, geometry):
    data = mujoco.MjData(ankle_model)
    for theta in np.deg2rad([[0, 0], [20, -15], [-25, 25], [12, 24]]):
        _, dofs = pose(ankle_model, data, geometry, theta)
        constraint = data.efc_J.reshape(data.nefc, ankle_model.nv)[:6]
        null = np.linalg.svd(constraint)[2][-2:].T  # velocities allowed by MuJoCo's loop closure
        null = null[dofs]
        j_mujoco = null[[0, 1]] @ np.linalg.inv(null[[0, 3]])  # d(theta_x, theta_y) / d(alpha, l)
        np.testing.assert_allclose(geometry.jacobian(theta), j_mujoco, rtol=1e-8, atol=1e-9)


def test_mass_matrix_and_gravity_equal_mujoco(ankle_model, geometry, dynamics):
    data = mujoco.MjData(ankle_model)
    full_m = np.zeros((ankle_model.nv, ankle_model.nv))
    for theta in workspace_grid(5):
        jq, _ = pose(ankle_model, data, geometry, theta)
        mujoco.mj_fullM(ankle_model, data, full_m)
        np.testing.assert_allclose(dynamics.mass_matrix(theta), jq.T @ full_m @ jq, rtol=1e-10, atol=1e-12)
        np.testing.assert_allclose(dynamics.gravity_forces(theta), jq.T @ data.qfrc_bias, rtol=1e-10, atol=1e-12)


def trajectory(t):
    """A smooth test trajectory over most of the workspace (rad)."""
    w = 2 * np.pi * 1.3
    return np.stack([0.3 * np.sin(w * t) + 0.1 * np.cos(2 * w * t), 0.35 * np.cos(w * t + 0.3) - 0.05], -1)


@pytest.mark.parametrize("loaded", [False, True])
def test_inverse_dynamics_equals_mj_inverse(ankle_model, geometry, dynamics, loaded):
    """Analytic tau_q vs MuJoCo's tree inverse dynamics projected on the loop's velocity space.

    Projection with the loop's velocity basis removes the (unknown) constraint forces exactly:
    J_q^T qfrc_inverse = J^-T tau_q.  Accelerations of all joints come from central
    differences of the analytic closed-loop velocities (error ~1e-8), hence rtol 1e-5.
    """
    model = mujoco.MjModel.from_xml_path(str(asset_path("ankle", "ankle.xml")))
    model.opt.disableflags |= mujoco.mjtDisableBit.mjDSBL_CONSTRAINT
    data = mujoco.MjData(model)
    plate = model.body("foot_plate").id
    point, force = np.array([-0.12, 0.01, -0.068]), np.array([0.0, 0.0, 600.0])
    h = 1e-5

    def qvel(t):
        jq, _ = geometry.joint_jacobian(trajectory(t))
        return jq @ ((trajectory(t + h) - trajectory(t - h)) / (2 * h))

    for t in np.linspace(0, 0.75, 6):
        theta = trajectory(t)
        rate = (trajectory(t + h) - trajectory(t - h)) / (2 * h)
        accel = (trajectory(t + 1e-4) - 2 * theta + trajectory(t - 1e-4)) / 1e-8
        jq, dofs = pose(model, data, geometry, theta, rate)
        data.qacc[dofs] = (qvel(t + h) - qvel(t - h)) / (2 * h)
        mujoco.mj_inverse(model, data)
        external = np.zeros(model.nv)  # generalized force of the load, by MuJoCo's own Jacobian
        if loaded:
            world = data.xmat[plate].reshape(3, 3) @ point + data.xpos[plate]
            mujoco.mj_applyFT(model, data, force, np.zeros(3), world, plate, external)
        tau_q = dynamics.inverse_dynamics(theta, rate, accel, load=(point, force) if loaded else None)
        projected = jq.T @ (data.qfrc_inverse - external)
        np.testing.assert_allclose(np.linalg.solve(geometry.jacobian(theta).T, tau_q), projected, rtol=1e-5, atol=1e-6)


def run_feedforward(env, use_load: bool, seconds: float = 0.2):
    """Drive MuJoCo's constrained simulation with the model's feedforward forces only."""
    m, d = env.model, env.data
    plate, f, ref = m.body("foot_plate").id, env.stride_frequency, env.reference
    worst = np.zeros(2)
    for _ in range(int(seconds / m.opt.timestep)):
        phase = (d.time * f) % 1
        force, cop = env.foot_load(phase)
        load = np.array([0.0, 0.0, force])
        d.ctrl[:] = env.dynamics.inverse_dynamics(
            ref.evaluate(phase, 0), ref.evaluate(phase, 1) * f, ref.evaluate(phase, 2) * f * f, load=(cop, load) if use_load else None
        )
        mujoco.mj_kinematics(m, d)
        world = d.xmat[plate].reshape(3, 3) @ cop + d.xpos[plate]
        d.xfrc_applied[plate, :3] = load
        d.xfrc_applied[plate, 3:] = np.cross(world - d.xipos[plate], load)
        mujoco.mj_step(m, d)
        worst = np.maximum(worst, np.abs(d.qpos[:2] - ref.evaluate((d.time * f) % 1, 0)))
    return worst


def test_feedforward_reproduces_reference_in_constrained_simulation():
    """Open loop, the loaded ankle is unstable (the load's lever arm grows with tilt), so errors of
    the 0.5 ms zero-order hold grow; 0.2 deg over 0.2 s is ~2x the observed drift, while dropping
    the load term from the model gives errors of tens of degrees."""
    env = gym.make("gaitgym/BionicAnkle-v0", reset_noise_scale=0.0).unwrapped
    env.reset(seed=0)
    assert np.all(run_feedforward(env, True) < 0.2 * DEG)
    env.reset(seed=0)
    assert np.any(run_feedforward(env, False) > 5 * DEG)


def test_simplified_model_close_to_full_along_gait(dynamics, geometry):
    """Source: slider-force error <= 2e-3 relative along the walking trajectory.  Here, under the
    default 60 kg stance load, measured 1.8e-3 (slider) and 9.9e-3 (arc torque, whose small peak
    of 7.5 N m makes the load-mapping error relatively larger than the source's 4e-4)."""
    f = SOURCE_STRIDE_FREQUENCY
    ref = ankle_reference()
    phase = np.linspace(0, 1, 400, endpoint=False)
    theta, rate, accel = ref.evaluate(phase, 0), ref.evaluate(phase, 1) * f, ref.evaluate(phase, 2) * f * f
    env = gym.make("gaitgym/BionicAnkle-v0").unwrapped
    force, cop = env.foot_load(phase)
    load = (cop, np.column_stack([0 * force, 0 * force, force]))
    full = dynamics.inverse_dynamics(theta, rate, accel, load=load)
    simple = dynamics.simplified_inverse_dynamics(theta, rate, accel, load=load)
    rel = np.abs(full - simple).max(0) / np.abs(full).max(0)
    assert rel[1] < 2.5e-3
    assert rel[0] < 1.5e-2
    # the simplification's premise: u1, u2 <= 0.15 rad along the gait and over the workspace; the
    # rod's spin u3 ("u3 = 0") only along the gait: at the workspace's corners it reaches 0.24 rad
    assert np.abs(geometry.branch_angles(theta)[:, :2]).max() < 0.15
    assert np.abs(geometry.branch_angles(workspace_grid())[:, :2]).max() < 0.15
    assert np.abs(geometry.branch_angles(theta)[:, 2]).max() < 0.025
    assert np.abs(geometry.branch_angles(workspace_grid())[:, 2]).max() == pytest.approx(0.238, abs=0.002)


@pytest.mark.parametrize("loaded", [False, True])
@pytest.mark.parametrize("drives", [False, True])
def test_simplified_model_with_the_exact_slider_ik_meets_the_sources_bounds(dynamics, loaded, drives):
    """The source's bounds (<= 4e-4 arc torque, <= 2e-3 slider force, relative to the peak) hold for
    the simplification (rods translating with the slider) once the slider is mapped with the exact
    IK; with the source's l = L - r cos(theta_x) sin(theta_y) its Jacobian error exceeds them."""
    from dataclasses import replace

    f = SOURCE_STRIDE_FREQUENCY
    ref = ankle_reference()
    phase = np.linspace(0, 1, 400, endpoint=False)
    theta, rate, accel = ref.evaluate(phase, 0), ref.evaluate(phase, 1) * f, ref.evaluate(phase, 2) * f * f
    d = dynamics if drives else replace(dynamics, armature=0 * dynamics.armature, damping=0 * dynamics.damping)
    load = None
    if loaded:
        force, cop = gym.make("gaitgym/BionicAnkle-v0").unwrapped.foot_load(phase)
        load = (cop, np.column_stack([0 * force, 0 * force, force]))
    full = d.inverse_dynamics(theta, rate, accel, load=load)
    peak = np.abs(full).max(0)
    exact = np.abs(full - d.simplified_inverse_dynamics(theta, rate, accel, load=load, exact_slider=True)).max(0) / peak
    source = np.abs(full - d.simplified_inverse_dynamics(theta, rate, accel, load=load)).max(0) / peak
    assert exact[0] <= 4e-4 and exact[1] <= 2e-3
    assert source[0] > 4e-4  # the arc torque's bound is what the source's approximation misses
    # the source's own reading -- the exact Jacobian, the rods tilting by their small branch angles --
    # meets the slider bound everywhere and the arc torque's except unloaded with the links alone
    # (4.2e-4 against 4e-4: its small-angle rods, cos u = 1, cost more there than they gain)
    simplified = d.simplified_inverse_dynamics(theta, rate, accel, load=load, exact_slider=True, rod_rotation=True)
    reading = np.abs(full - simplified).max(0) / peak
    assert reading[1] <= 2e-3
    if loaded or drives:
        assert reading[0] <= 4e-4
    else:
        assert reading[0] == pytest.approx(4.21e-4, rel=0.02)


def test_the_rods_small_rotation_is_exact_to_first_order(dynamics):
    """The source's reading tilts the rods by their small branch angles (phi = rod direction's
    horizontal part / L; sin u = u, cos u = 1): on a small gravity-free motion about neutral it
    misses the full model by second-order terms only, where rods that merely translate with the
    slider miss their first-order tilt -- 10x larger at +-0.2 rad, measured."""
    from dataclasses import replace

    d = replace(dynamics, armature=0 * dynamics.armature, damping=0 * dynamics.damping, gravity=0.0)
    t, w = np.linspace(0.0, 1.0, 200), 4 * np.pi
    theta = 0.2 * np.stack([np.sin(w * t), np.cos(1.3 * w * t)], -1)
    rate = 0.2 * np.stack([w * np.cos(w * t), -1.3 * w * np.sin(1.3 * w * t)], -1)
    accel = 0.2 * np.stack([-(w**2) * np.sin(w * t), -((1.3 * w) ** 2) * np.cos(1.3 * w * t)], -1)
    full = d.inverse_dynamics(theta, rate, accel)
    peak = np.abs(full).max(0)
    translating = np.abs(full - d.simplified_inverse_dynamics(theta, rate, accel, exact_slider=True)).max(0) / peak
    tilting = np.abs(full - d.simplified_inverse_dynamics(theta, rate, accel, exact_slider=True, rod_rotation=True)).max(0) / peak
    assert np.all(tilting < 0.2 * translating), (tilting, translating)
    with pytest.raises(ValueError, match="exact_slider=True"):
        d.simplified_inverse_dynamics(theta, rate, accel, rod_rotation=True)


SOURCE_TABLE_3 = (0.258, 0.201, 0.158, 0.126, 0.101)  # the source's velocity index for r = 4 ... 8 cm


def test_the_velocity_index_does_not_reproduce_the_sources_table_3(geometry):
    """eta_v = mean of 1/cond(J) over +-25 deg, lengths in cm: 0.267, 0.214, 0.178, 0.153, 0.134 for
    r = 4 ... 8 cm, 3.5-32 % above the source's Table 3, the gap growing with r: the source's index
    falls as r^-1.35, while cond(J) is r (in cm) at the neutral pose whatever the slider offset and
    rod length -- so no index built from this Jacobian's condition number falls faster than about
    1/r, and the source's definition (its Jacobian or normalization) is not recoverable from its
    printed values.  The trend (falling with r) is the source's."""
    radii = [0.04, 0.05, 0.06, 0.07, 0.08]
    eta = np.array([performance_index(replace(geometry, platform_radius=r, slider_offset=r)) for r in radii])
    np.testing.assert_allclose(eta, [0.267, 0.214, 0.178, 0.153, 0.134], atol=6e-4)
    np.testing.assert_allclose(eta / SOURCE_TABLE_3 - 1, [0.035, 0.064, 0.127, 0.211, 0.323], atol=5e-3)
    slope = np.polyfit(np.log(radii), np.log(SOURCE_TABLE_3), 1)[0]
    assert slope == pytest.approx(-1.35, abs=0.02)
    for r2, rod in ((0.04, 0.11), (0.08, 0.11), (0.06, 0.09), (0.06, 0.14)):
        for r in radii:
            jinv = replace(geometry, platform_radius=r, slider_offset=r2, rod_length=rod).inverse_jacobian(np.zeros(2))
            jinv[1] /= 0.01
            assert np.linalg.cond(jinv) == pytest.approx(100 * r, rel=1e-9)


def test_drive_inertias_are_config_values(ankle_model):
    """0 and 0 is the source's ADAMS mechanism (links only); None keeps the MJCF's drives."""
    env = gym.make("gaitgym/BionicAnkle-v0", arc_drive_inertia=0.0, slider_drive_mass=0.0).unwrapped
    dofs = [env.model.joint(j).dofadr[0] for j in ("arc_rotation", "slider")]
    np.testing.assert_array_equal(env.model.dof_armature[dofs], [0.0, 0.0])
    np.testing.assert_array_equal(env.dynamics.armature[[0, 3]], [0.0, 0.0])  # the controllers' model follows
    default = [ankle_model.dof_armature[ankle_model.joint(j).dofadr[0]] for j in ("arc_rotation", "slider")]
    assert default == [0.1, 100.0]


def test_performance_index_falls_as_platform_radius_grows(geometry):
    radii = [0.04, 0.05, 0.06, 0.07, 0.08]
    eta = [performance_index(replace(geometry, platform_radius=r, slider_offset=r)) for r in radii]
    assert all(a > b for a, b in zip(eta, eta[1:])), eta  # source's trend, lengths in cm
    assert all(0 < e <= 1 for e in eta)
    # the index is not unit-invariant: in metres the trend reverses
    eta_m = [performance_index(replace(geometry, platform_radius=r, slider_offset=r), length_unit=1.0) for r in radii]
    assert all(a < b for a, b in zip(eta_m, eta_m[1:]))


def test_geometry_refuses_a_mismatched_mjcf():
    spec = mujoco.MjSpec.from_file(str(asset_path("ankle", "ankle.xml")))
    spec.joint("rod_spin").axis = [1, 0, 0]
    with pytest.raises(ValueError, match="rod_spin axis"):
        AnkleGeometry.from_model(spec.compile())
    with pytest.raises(ValueError, match="platform_radius must be a positive length"):
        AnkleGeometry(platform_radius=-0.01)


@pytest.mark.parametrize("radius,length", [(0.045, 0.10), (0.075, 0.12)])
def test_design_parameters_rebuild_the_mjcf(radius, length):
    env = gym.make("gaitgym/BionicAnkle-v0", platform_radius=radius, rod_length=length).unwrapped
    assert env.geometry.platform_radius == pytest.approx(radius)
    assert env.geometry.rod_length == pytest.approx(length)
    env.reset(seed=0)
    assert env.loop_residual() < 1e-12
    for _ in range(20):
        _, _, _, _, info = env.step(np.zeros(2))
    assert info["loop_residual"] < 1e-4
