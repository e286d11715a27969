"""Unit tests of the periodic references (envs/core/references.py)."""

import numpy as np
import pytest

from gaitgym.envs.core.references import FourierReference, GaitReference

MEAN = np.array([0.3, -1.0])
COS = np.array([[0.5, 0.1], [-0.2, 0.0], [0.05, 0.3]])
SIN = np.array([[-0.4, 0.2], [0.1, -0.6], [0.0, 0.02]])


def known(**kw) -> FourierReference:
    return FourierReference(("a", "b"), ("rad", "m"), MEAN, COS, SIN, **kw)


def by_hand(phase):
    """The same series written out term by term."""
    phase = np.asarray(phase)[..., None]
    out = MEAN + 0.0 * phase
    for k in range(1, 4):
        out = out + COS[k - 1] * np.cos(2 * np.pi * k * phase) + SIN[k - 1] * np.sin(2 * np.pi * k * phase)
    return out


def finite_difference(f, p, order, h=1e-5):
    return (f(p + h, order - 1) - f(p - h, order - 1)) / (2 * h)


def test_fourier_matches_definition_and_batch_shape():
    p = np.random.default_rng(1).uniform(0, 1, (3, 4))
    ref = known()
    assert ref.evaluate(p).shape == (3, 4, 2) and ref.harmonics == 3
    np.testing.assert_allclose(ref(p), by_hand(p), atol=1e-14)
    np.testing.assert_allclose(known(phase_shift=0.1)(p), by_hand(p + 0.1), atol=1e-14)


def test_fit_recovers_known_coefficients():
    p = np.arange(16) / 16
    fit = FourierReference.fit(p, by_hand(p), 3, ("a", "b"), ("rad", "m"), source="synthetic")
    for got, want in ((fit.mean, MEAN), (fit.cos, COS), (fit.sin, SIN)):
        np.testing.assert_allclose(got, want, atol=1e-12)
    assert fit.source == "synthetic"
    # Extra harmonics are fitted as zeros, irregular sampling works too.
    q = np.sort(np.random.default_rng(2).uniform(0, 1, 40))
    fit = FourierReference.fit(q, by_hand(q), 5, ("a", "b"), ("rad", "m"))
    np.testing.assert_allclose(fit.cos[:3], COS, atol=1e-10)
    np.testing.assert_allclose(fit.cos[3:], 0.0, atol=1e-10)


@pytest.mark.parametrize("order", [1, 2])
def test_fourier_derivatives_match_finite_differences(order):
    ref, p = known(phase_shift=0.3), np.linspace(0, 1, 23)
    np.testing.assert_allclose(ref.evaluate(p, order), finite_difference(ref.evaluate, p, order), rtol=1e-6, atol=1e-5)


def test_fourier_is_periodic():
    ref, p = known(), np.linspace(0, 1, 11)
    for order in (0, 1, 2):
        np.testing.assert_allclose(ref.evaluate(p + 1.0, order), ref.evaluate(p, order), atol=1e-9)
        np.testing.assert_allclose(ref.evaluate(p - 3.0, order), ref.evaluate(p, order), atol=1e-9)


def test_at_time_scales_derivatives_by_stride_frequency():
    ref, f, t = known(), 0.9, np.linspace(0, 3, 31)
    x, v, a = ref.at_time(t, f, phase_offset=0.25)
    phase = np.mod(f * t + 0.25, 1)
    np.testing.assert_allclose(x, ref(phase), atol=1e-12)
    np.testing.assert_allclose(v, f * ref.evaluate(phase, 1), atol=1e-12)
    np.testing.assert_allclose(a, f**2 * ref.evaluate(phase, 2), atol=1e-12)
    h = 1e-6  # and they are the time derivatives of the value
    xp, xm = ref.at_time(t + h, f, 0.25)[0], ref.at_time(t - h, f, 0.25)[0]
    np.testing.assert_allclose(v, (xp - xm) / (2 * h), atol=1e-6)


def test_select_reorders_and_keeps_phase_shift():
    ref = known(phase_shift=0.2)
    sub = ref.select(["b", "a"])
    assert sub.columns == ("b", "a") and sub.units == ("m", "rad")
    np.testing.assert_allclose(sub(0.37), ref(0.37)[::-1])
    with pytest.raises(KeyError, match="unknown reference signal 'c'"):
        ref.select(["c"])


@pytest.mark.parametrize(
    "kwargs, message",
    [
        ({"cos": COS[:2]}, "shapes disagree"),
        ({"mean": [np.nan, 0.0]}, "finite"),
        ({"columns": ("a",)}, "column names"),
        ({"columns": ("a", "a")}, "duplicate"),
        ({"units": ("rad",)}, "units"),
    ],
)
def test_fourier_bad_input_raises(kwargs, message):
    args = {"columns": ("a", "b"), "units": ("rad", "m"), "mean": MEAN, "cos": COS, "sin": SIN} | kwargs
    with pytest.raises(ValueError, match=message):
        FourierReference(**args)


def test_fourier_bad_order_and_too_few_samples():
    with pytest.raises(ValueError, match="order"):
        known().evaluate(0.1, 3)
    with pytest.raises(ValueError, match="cannot determine"):
        FourierReference.fit(np.arange(6) / 6, np.zeros(6), 3, ("a",), ("rad",))


def test_gait_reference_interpolates_periodically():
    p = np.arange(40) / 40
    x = np.column_stack([np.sin(2 * np.pi * p), np.cos(4 * np.pi * p) + 1])
    ref = GaitReference(("s", "c"), ("rad", "rad"), p, x, "synthetic")
    np.testing.assert_allclose(ref(p), x, atol=1e-12)  # passes through the samples
    q = np.random.default_rng(3).uniform(0, 1, (3, 4))
    assert ref.evaluate(q).shape == (3, 4, 2)
    exact = np.stack([np.sin(2 * np.pi * q), np.cos(4 * np.pi * q) + 1], -1)
    np.testing.assert_allclose(ref(q), exact, atol=1e-4)  # cubic spline of a smooth signal
    np.testing.assert_allclose(ref.evaluate(q + 1.0, 1), ref.evaluate(q, 1), atol=1e-9)
    # Smooth across the wrap: value and slope agree either side of phase 0.
    np.testing.assert_allclose(ref(1 - 1e-9), ref(0.0), atol=1e-6)
    np.testing.assert_allclose(ref.evaluate(1 - 1e-9, 1), ref.evaluate(1e-9, 1), atol=1e-5)


@pytest.mark.parametrize("order", [1, 2])
def test_gait_reference_derivatives_match_finite_differences(order):
    p = np.arange(30) / 30 + 0.01
    ref = GaitReference(("x",), ("rad",), p, np.sin(2 * np.pi * p) ** 3)
    q = np.linspace(0.02, 0.98, 17)
    np.testing.assert_allclose(ref.evaluate(q, order), finite_difference(ref.evaluate, q, order), rtol=1e-5, atol=1e-4)


def test_gait_reference_select():
    p = np.arange(8) / 8
    ref = GaitReference(("a", "b"), ("rad", "m"), p, np.column_stack([p, p**2]))
    sub = ref.select(["b"])
    assert sub.columns == ("b",)
    np.testing.assert_allclose(sub(p)[:, 0], p**2, atol=1e-12)


@pytest.mark.parametrize(
    "phase, values, message",
    [
        (np.array([0.0, 0.5, 0.4, 0.8]), np.zeros(4), "strictly increasing"),
        (np.array([0.0, 0.25, 0.5, 1.0]), np.zeros(4), "within"),
        (np.array([0.0, 0.5, 0.7]), np.zeros(3), ">= 4"),
        (np.arange(4) / 4, np.zeros(5), "matching"),
        (np.arange(4) / 4, np.array([0.0, np.inf, 0.0, 0.0]), "finite"),
    ],
)
def test_gait_reference_bad_input_raises(phase, values, message):
    with pytest.raises(ValueError, match=message):
        GaitReference(("x",), ("rad",), phase, values)
