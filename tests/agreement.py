"""How closely two implementations of one quantity must agree.

Exact equality holds only where the same code runs twice on the same inputs (seeded determinism,
pickling, save/load, resume).  Where two code paths compute one quantity -- a Numba kernel and its
NumPy reference, a scalar and an array path, one env's ``(k,)`` row and a batch's ``(N, k)`` rows,
MuJoCo's single step and ``mujoco.batch`` -- their last bits may differ on another CPU: NumPy picks
its SIMD kernels per CPU (AVX2 / AVX-512 ``exp``, ``power``, ``sin`` and pairwise sums differ from
the C library's scalar results by an ulp or so), and LLVM emits machine code per CPU.  So such tests
compare within a tolerance, and these are the tolerances:

* ``ONE_EVALUATION`` (relative 1e-12 of the array's largest magnitude): one evaluation of a formula
  of at most a few hundred floating-point operations, each rounding by at most half an ulp (1.1e-16
  relative), errors that add up to ~1e-14 of the operands' size; 100x that leaves room for
  cancellation (a small difference of large terms is judged against the large terms) and still
  fails any real difference (a wrong sign, term or constant moves a result by far more).
* ``TRAJECTORY`` (relative 1e-9): states and what is computed from them after a rollout of up to a few
  episodes, where a last-bit difference at one step is carried forward and grown by the dynamics.
  ``test_a_last_bit_difference_grows_less_than_the_trajectory_tolerance`` measures that growth on
  every env over the horizons these tests roll out and holds it below this bound.
"""

from __future__ import annotations

import numpy as np

ONE_EVALUATION = 1e-12
TRAJECTORY = 1e-9


def assert_agree(actual, desired, rel: float = ONE_EVALUATION, err_msg: str = "") -> None:
    """``actual`` equals ``desired`` to ``rel`` of the larger of 1 and ``desired``'s largest magnitude
    (elementwise, shapes equal; non-finite entries must match exactly; booleans and integers exactly)."""
    actual, desired = np.asarray(actual), np.asarray(desired)
    assert actual.shape == desired.shape, f"{err_msg}: shapes {actual.shape} and {desired.shape} differ"
    if desired.dtype.kind in "biu" and actual.dtype.kind in "biu":
        np.testing.assert_array_equal(actual, desired, err_msg=err_msg)
        return
    finite = np.isfinite(desired)
    scale = max(1.0, float(np.max(np.abs(desired[finite]), initial=0.0)))
    np.testing.assert_allclose(actual, desired, rtol=rel, atol=rel * scale, err_msg=err_msg)


def assert_infos_agree(actual: dict, desired: dict, rel: float = ONE_EVALUATION, keys=None) -> None:
    """The same keys (or only ``keys``); numbers within :func:`assert_agree`, flags and anything else equal."""
    if keys is None:
        assert actual.keys() == desired.keys(), f"keys differ: {set(actual) ^ set(desired)}"
        keys = desired.keys()
    for key in keys:
        a, d = actual[key], desired[key]
        if isinstance(d, (int, float, np.number, np.ndarray, list, tuple)) and not isinstance(d, (bool, np.bool_)):
            assert_agree(a, d, rel, err_msg=str(key))
        else:
            assert a == d, f"{key}: {a!r} != {d!r}"
