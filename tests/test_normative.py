"""The normative gait model against published facts of normal adult walking.

Ranges are the typical normative values quoted in assets/gait/README.md (Fukuchi et al. 2018,
PeerJ 6:e4640, and textbook gait curves); tolerances beyond them are stated where used.
"""

import numpy as np
import pytest

from gaitgym.envs.core.normative import SIGNALS, NormativeGait, normative_gait

PHASE = np.linspace(0.0, 1.0, 2000, endpoint=False)


@pytest.fixture(scope="module")
def gait() -> NormativeGait:
    return normative_gait()


def deg(gait, name, phase=PHASE):
    return np.degrees(gait.angles.select([name])(phase)[..., 0])


def extremum(gait, name, lo, hi, fn):
    """(value in degrees, phase) of the max/min of ``name`` within phase window [lo, hi)."""
    window = (PHASE >= lo) & (PHASE < hi)
    x = deg(gait, name)[window]
    i = fn(x)
    return x[i], PHASE[window][i]


def test_loader_is_cached_and_complete(gait):
    assert normative_gait() is gait
    assert gait.angles.columns == SIGNALS
    units = dict(zip(gait.angles.columns, gait.angles.units))
    assert units.pop("pelvis_vertical") == units.pop("pelvis_lateral") == "m"
    assert set(units.values()) == {"rad"}


def test_knee_loading_response_and_swing(gait):
    # Loading-response flexion 15-20 deg around 10-15 % of the cycle.
    value, where = extremum(gait, "knee_flexion", 0.0, 0.3, np.argmax)
    assert 15.0 <= value <= 20.0 and 0.08 <= where <= 0.18
    # Peak swing flexion 55-60 deg around 70 % (early/mid swing).
    value, where = extremum(gait, "knee_flexion", 0.6, 0.9, np.argmax)
    assert 55.0 <= value <= 60.0 and 0.66 <= where <= 0.76
    # Nearly extended (< 10 deg) at heel strike.
    assert deg(gait, "knee_flexion", 0.0) < 10.0


def test_ankle_late_stance_and_push_off(gait):
    # Late-stance dorsiflexion about +10 deg; +-3 deg covers the between-lab spread of that peak.
    value, where = extremum(gait, "ankle_dorsiflexion", 0.3, 0.6, np.argmax)
    assert 7.0 <= value <= 13.0 and 0.4 <= where <= 0.55
    # Plantarflexion near toe-off, published -15...-20 deg.  normal.mot peaks at -14.1 deg, so the
    # bound is widened by 3 deg on the shallow side (the between-subject SD is several degrees).
    value, where = extremum(gait, "ankle_dorsiflexion", 0.5, 0.8, np.argmin)
    assert -20.0 <= value <= -12.0 and 0.58 <= where <= 0.7


def test_hip_swing_flexion_and_stance_extension(gait):
    # +25...+30 deg late swing and -10...-17 deg near 50 %; 1 deg for reading published curves.
    value, where = extremum(gait, "hip_flexion", 0.7, 1.0, np.argmax)
    assert 24.0 <= value <= 31.0 and 0.8 <= where <= 1.0
    value, where = extremum(gait, "hip_flexion", 0.35, 0.65, np.argmin)
    assert -18.0 <= value <= -10.0 and 0.45 <= where <= 0.58


def test_thigh_angle_range_and_convention(gait):
    thigh = deg(gait, "thigh_angle")
    assert 35.0 <= np.ptp(thigh) <= 45.0  # about 40 deg
    # Sagittal convention: thigh from vertical = hip flexion minus anterior pelvic tilt.
    # (to 1e-4 deg: the stored coefficients are rounded to 7 significant digits)
    np.testing.assert_allclose(thigh, deg(gait, "hip_flexion") - deg(gait, "pelvis_tilt"), atol=1e-4)


def test_pelvis_vertical_twice_per_stride(gait):
    z = gait.angles.select(["pelvis_vertical"])(PHASE)[:, 0]
    assert 0.02 <= np.ptp(z) <= 0.06  # a few centimetres
    spectrum = np.abs(np.fft.rfft(z))
    assert np.argmax(spectrum[1:]) + 1 == 2  # dominant at twice the stride frequency
    # Lowest in double support (after each heel strike), highest in single support.
    lowest = PHASE[np.argmin(z[PHASE < 0.5])]
    assert lowest <= 0.12
    assert 0.15 <= PHASE[np.argmax(z[PHASE < 0.5])] <= 0.35


def test_pelvis_shifts_toward_the_stance_leg(gait):
    y = gait.angles.select(["pelvis_lateral"])(PHASE)[:, 0]
    assert 0.15 <= PHASE[np.argmax(y)] <= 0.5  # toward the right leg during its single support
    assert 0.01 <= np.ptp(y) <= 0.08


def test_vertical_grf_double_hump(gait):
    assert 0.58 <= gait.stance_fraction <= 0.65  # swing from about 62 %
    f = gait.vertical_grf(PHASE)
    assert np.all(f >= 0.0)
    assert np.all(f[PHASE >= gait.stance_fraction] == 0.0)
    first, second = (PHASE < 0.3), (PHASE >= 0.3) & (PHASE < gait.stance_fraction)
    for window, at in ((first, 0.14), (second, 0.46)):
        i = np.argmax(f[window])
        assert 1.0 <= f[window][i] <= 1.05
        assert abs(PHASE[window][i] - at) <= 0.02
    valley = f[(PHASE > 0.2) & (PHASE < 0.4)].min()
    assert 0.6 <= valley <= 0.9  # a real double hump, mid-stance unloading
    # Vertical impulse balance: over a stride each leg carries half of body weight on average.
    assert abs(f.mean() - 0.5) < 0.005


def test_center_of_pressure_heel_to_toe(gait):
    stance = PHASE < gait.stance_fraction
    cop = gait.center_of_pressure(PHASE)
    assert cop[0] == pytest.approx(0.0, abs=1e-12)
    assert np.all(np.diff(cop[stance]) > 0)
    assert 0.85 <= cop[stance][-1] <= 0.9
    assert np.all((cop >= 0) & (cop <= 1))
    assert np.all(cop[~stance] == cop[~stance][0])  # held at the toe-off value in swing


def test_kinematic_derivatives_match_finite_differences(gait):
    p, h = np.linspace(0, 1, 37), 1e-5
    for order in (1, 2):
        fd = (gait.angles.evaluate(p + h, order - 1) - gait.angles.evaluate(p - h, order - 1)) / (2 * h)
        exact = gait.angles.evaluate(p, order)
        assert np.max(np.abs(fd - exact)) <= 1e-6 * max(1.0, np.abs(exact).max())


def test_grf_derivative_matches_finite_differences(gait):
    p, h = np.linspace(0.005, gait.stance_fraction - 0.005, 41), 1e-6
    fd = (gait.vertical_grf(p + h) - gait.vertical_grf(p - h)) / (2 * h)
    np.testing.assert_allclose(gait.vertical_grf(p, order=1), fd, atol=1e-5)
    assert np.all(gait.vertical_grf(np.array([0.7, 0.9]), order=1) == 0.0)
    with pytest.raises(ValueError, match="order"):
        gait.vertical_grf(0.1, order=2)


def test_batch_shapes_and_periodicity(gait):
    p = np.random.default_rng(0).uniform(0, 1, (3, 4))
    n = len(SIGNALS)
    assert gait.angles.evaluate(p).shape == (3, 4, n)
    assert gait.angles.evaluate(p, 2).shape == (3, 4, n)
    assert gait.reference(["knee_flexion", "hip_flexion"]).evaluate(p).shape == (3, 4, 2)
    assert gait.vertical_grf(p).shape == (3, 4) and gait.vertical_grf(p, 1).shape == (3, 4)
    assert gait.center_of_pressure(p).shape == (3, 4)
    assert isinstance(gait.vertical_grf(0.1), float) and isinstance(gait.cadence(1.2), float)
    np.testing.assert_allclose(gait.angles(p + 1.0), gait.angles(p), atol=1e-12)
    np.testing.assert_allclose(gait.vertical_grf(p + 2.0), gait.vertical_grf(p), atol=1e-12)


def test_reference_subset_is_speed_independent(gait):
    ref = gait.reference(["ankle_dorsiflexion", "knee_flexion"], speed=1.4)
    assert ref.columns == ("ankle_dorsiflexion", "knee_flexion")
    np.testing.assert_array_equal(ref(PHASE), gait.reference(["ankle_dorsiflexion", "knee_flexion"], speed=0.8)(PHASE))
    assert gait.reference().columns == SIGNALS
    with pytest.raises(KeyError, match="unknown reference signal"):
        gait.reference(["elbow_flexion"])


def test_speed_model(gait):
    speeds = np.linspace(0.4, 1.8, 50)
    # Typical adult cadence at 1.2-1.3 m/s is about 100-120 steps/min overground; treadmill cadence
    # (the BMClab data: 119.8 steps/min at 1.23 m/s) runs a few percent higher, hence 125.
    assert np.all((100 <= gait.cadence(np.array([1.2, 1.25, 1.3]))) & (gait.cadence(np.array([1.2, 1.25, 1.3])) <= 125))
    assert 0.55 <= gait.step_length(1.25) <= 0.8
    np.testing.assert_allclose(gait.step_length(speeds) * gait.cadence(speeds) / 60.0, speeds, rtol=1e-12)
    np.testing.assert_allclose(gait.stride_frequency(speeds), gait.cadence(speeds) / 120.0, rtol=1e-12)
    assert np.all(np.diff(gait.stride_frequency(speeds)) > 0)
    assert np.all(np.diff(gait.step_length(speeds)) > 0)  # people lengthen steps as they speed up
    with pytest.raises(ValueError, match="positive"):
        gait.cadence(0.0)
