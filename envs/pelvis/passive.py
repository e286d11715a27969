"""Passive moments of the paralyzed swing leg (source Sec. 2, "passive joint properties").

Every joint of the impaired leg carries only passive moments (tau_6..tau_10 = 0):

* an elastic moment, a polynomial of the joint angle fitted to dynamometer data -- 3rd order for
  the hip (three axes) and the knee, 7th order for the ankle (:data:`POLYNOMIALS`, N m, q in rad);
* a C^2-continuous spring-damper hard limit beyond each bound q1 < q2 of the range
  (:func:`limit_moment`): ``tau_sd = -beta(d) (1e4 (q - q_b) + 5e2 q')`` with ``d`` the excursion
  past the bound ``q_b`` and the blend ``beta(d) = 6e5 d^5 - 1.5e5 d^4 + 1e4 d^3`` for
  ``0 <= d <= 0.1`` rad, 1 beyond (``beta``, ``beta'`` and ``beta''`` vanish at ``d = 0`` and
  reach 1, 0, 0 at ``d = 0.1``).

Signs (deviation from the source).  Joint conventions are those of the MJCF: hip flexion, hip
adduction, hip internal rotation, knee flexion and ankle dorsiflexion positive.  A passive joint
moment must be restoring -- positive at the lower bound, negative at the upper bound, with one
equilibrium inside the range -- and strictly decreasing over the range (positive stiffness: a
tissue that pushed harder the further it is moved would be a source of energy).  A printed
polynomial ``P`` is read in one of four conventions: as the joint's own moment ``P(q)``; as the
dynamometer's holding moment, the joint's negated, ``-P(q)``; with the angle measured the other
way, ``P(-q)``; or both, ``-P(-q)`` (:data:`PRINTED`, :func:`readings`; tested):

* the ankle's, printed with all signs "+": ``P(q)`` and ``-P(-q)`` push away from neutral
  (negative stiffness everywhere); ``-P(q)`` and ``P(-q)`` are passive springs, mirror images
  of each other; ``-P(q)``, the holding moment, is stiffer in dorsiflexion (2.0 against 1.3 N m
  at +-20 deg: the Achilles tendon, as measured ankles are) and rests 1.9 deg plantarflexed,
  ``P(-q)`` the reverse.  The ankle's moment is therefore the printed polynomial negated;
* the hip flexion's, printed ``1.0863 + 1.5721 q + 6.3488 q^2 - 23.0405 q^3``: in none of the
  four conventions is it a passive spring -- as printed (rest angle 31.7 deg) it restores at the
  bounds but has negative stiffness between -4.9 and 15.4 deg, around neutral standing; ``-P(-q)``
  restores at the bounds too but has negative stiffness at neutral (-1.57 N m/rad), and the other
  two do not restore at a bound.  The source's signs are thus not one convention, and one
  hip coefficient is misprinted; of the four single-coefficient sign changes only the linear
  term's makes a passive spring, which is what is used (rest angle 22.9 deg).

The other polynomials' printed signs are not recorded in this repository; their signs follow the
same rule (tested):

* odd powers carry a minus sign (a stiffening restoring spring);
* the constant term pushes from q = 0 towards the middle of the range (positive for hip flexion,
  range (-35, 70) deg, and the knee, (0, 140) deg; negative for hip adduction, (-50, 30) deg, and
  the ankle, (-52, 46) deg); hip rotation has a symmetric range (+-60 deg) and gets the negative
  sign, which puts its rest angle at about 25 deg of external rotation, where a relaxed hip lies;
* even powers: the knee's alternate (+q^2), which keeps its flexion moment physiological (about
  -25 N m at 140 deg instead of -470 N m with -q^2); the hip flexion and adduction ones stiffen
  the side of the nearer bound (extension: +; adduction: -); the ankle's are negative (the ankle
  is stiffer in dorsiflexion, Achilles tendon); hip rotation mirrors its constant term (+q^2).

The simulation applies the polynomials through their linearization about each control step's
angles (:func:`elastic_linearization`: value and stiffness, a MuJoCo joint spring), and the
polynomials and hard limits exactly, at every physics step, where a joint nears a bound or moves
fast enough for the linearization to miss by more than 0.03 N m (:func:`elastic_curvature`;
``envs/pelvis/task.py``).

Stance hip (tau_msd4, tau_msd5).  The source gives the stance hip passive moments too; the stance
leg is not modelled, its femur taken as standing still, so the stance hip's adduction is the
pelvis tilt (+ = swing side down: the stance hip adducts) and its internal rotation the swivel
(+ = the pelvis turning towards the stance side over the femur), and the tilt and swivel joints
carry the hip adduction and rotation moments of :data:`STANCE_HIP` at those angles, hard limits
included (6.3 N m at the 30 deg tilt bound, against robot moments of up to 300 N m).

The two polynomials printed under "hip external/internal rotation" are assigned as the source's
misplaced heading suggests: the first (0.6837, ...) to rotation, the second (0.0542, ...) to
abduction/adduction.
"""

from __future__ import annotations

import numpy as np

from gaitgym.envs.core.kernels import kernel

__all__ = [
    "JOINTS", "LIMIT_DAMPING", "LIMIT_STIFFNESS", "POLYNOMIALS", "PRINTED", "RANGES", "STANCE_HIP", "blend", "elastic_curvature",
    "elastic_linearization", "elastic_moment", "is_passive_spring", "joint_curvature", "joint_linearization", "joint_passive",
    "limit_moment", "linearization_scalar", "passive_moment", "passive_scalar", "readings",
]  # fmt: skip

JOINTS = ("hip_flexion", "hip_adduction", "hip_rotation", "knee_flexion", "ankle_dorsiflexion")
# the stance hip's passive moments tau_msd4, tau_msd5 (module docstring): its adduction is the pelvis tilt,
# its internal rotation the swivel, with the hip's adduction and rotation properties
STANCE_HIP = {"pelvis_tilt": JOINTS.index("hip_adduction"), "pelvis_swivel": JOINTS.index("hip_rotation")}

_DEG = np.pi / 180.0
# joint ranges (q1, q2) in rad, from the printed (deg) ranges in the MJCF sign conventions
RANGES = np.array([(-35.0, 70.0), (-50.0, 30.0), (-60.0, 60.0), (0.0, 140.0), (-52.0, 46.0)]) * _DEG

# elastic moment coefficients of q^0 .. q^n (N m / rad^k), signs reconstructed (module docstring)
POLYNOMIALS = (
    (1.0863, -1.5721, 6.3488, -23.0405),
    (-0.0542, -0.8266, -6.0205, -29.0271),
    (-0.6837, -0.7621, 0.9772, -2.2620),
    (24.9343, -53.1584, 37.5211, -9.8685),
    (-0.1305, -3.99564, -1.5596, -4.7881, -2.4229, -6.2372, -5.6802, -19.5304),
)

# the two polynomials whose printed signs this repository records (q^0 .. q^n), and the reading used (module docstring)
PRINTED = {
    "hip_flexion": (1.0863, 1.5721, 6.3488, -23.0405),
    "ankle_dorsiflexion": (0.1305, 3.99564, 1.5596, 4.7881, 2.4229, 6.2372, 5.6802, 19.5304),
}


def readings(coefficients) -> dict:
    """The four sign conventions a printed polynomial ``P`` (q^0 .. q^n) can be read in, as
    coefficient tuples of the joint's own moment: ``P(q)``, ``-P(q)`` (a holding moment), ``P(-q)``
    (the angle the other way), ``-P(-q)``."""
    c = np.asarray(coefficients, dtype=float)
    mirrored = c * (-1.0) ** np.arange(len(c))
    return {"P(q)": tuple(c), "-P(q)": tuple(-c), "P(-q)": tuple(mirrored), "-P(-q)": tuple(-mirrored)}


def is_passive_spring(coefficients, bounds, samples: int = 2001) -> bool:
    """Whether the polynomial (q^0 .. q^n) restores into ``bounds`` (rad: positive at the lower,
    negative at the upper) and strictly decreases over them (positive stiffness)."""
    q = np.linspace(*bounds, samples)
    m = np.polynomial.Polynomial(coefficients)
    return bool(m(q[0]) > 0 > m(q[-1]) and np.all(m.deriv()(q) < 0))


LIMIT_STIFFNESS = 1e4  # N m / rad
LIMIT_DAMPING = 5e2  # N m s / rad
BLEND_WIDTH = 0.1  # rad

_COEFFS = np.zeros((len(JOINTS), 8))
for _j, _c in enumerate(POLYNOMIALS):
    _COEFFS[_j, : len(_c)] = _c


def elastic_moment(q):
    """Elastic moments (N m) of the five leg joints at angles ``q`` (..., 5) in rad."""
    q = np.asarray(q, dtype=float)
    out = np.zeros_like(q)
    for c in _COEFFS.T[::-1]:  # Horner
        out = out * q + c
    return out


def elastic_linearization(q):
    """The elastic moments at ``q`` (..., 5) and their stiffness ``-d moment / d q`` (N m, N m/rad):
    the spring MuJoCo integrates over a control step (``envs/pelvis/task.py``)."""
    q = np.asarray(q, dtype=float)
    moment, slope = np.zeros_like(q), np.zeros_like(q)
    for c in _COEFFS.T[::-1]:  # Horner, with the derivative alongside
        slope = slope * q + moment
        moment = moment * q + c
    return moment, -slope


def elastic_curvature(q):
    """Second derivative ``d^2 moment / d q^2`` (N m/rad^2) of the elastic moments at ``q`` (..., 5):
    the linearization's error over an angle change dq is about ``curvature dq^2 / 2``."""
    q = np.asarray(q, dtype=float)
    moment, slope, curvature = np.zeros_like(q), np.zeros_like(q), np.zeros_like(q)
    for c in _COEFFS.T[::-1]:  # Horner, with the first and second derivatives alongside
        curvature = curvature * q + slope
        slope = slope * q + moment
        moment = moment * q + c
    return 2.0 * curvature


def blend(d):
    """The source's C^2 blend beta(d) of the excursion ``d`` >= 0 past a bound (0 for d <= 0)."""
    d = np.minimum(np.maximum(np.asarray(d, dtype=float), 0.0), BLEND_WIDTH)  # (np.clip is slower on small arrays)
    return np.where(d >= BLEND_WIDTH, 1.0, d**3 * (1e4 + d * (-1.5e5 + d * 6e5)))


def limit_moment(q):
    """Hard-limit moments as (elastic part (N m), damping coefficient (N m s/rad)), (..., 5) each.

    The total is ``elastic - damping * q_rate``; the simulation integrates the damping part
    implicitly (joint damping), which its stiffness (5e2 N m s/rad on a 0.01 kg m^2 foot) needs.
    """
    q = np.asarray(q, dtype=float)
    low, high = RANGES[:, 0], RANGES[:, 1]
    over = q - high
    beta = blend(np.maximum(over, low - q))  # the excursion past the nearer bound (low < high)
    bound = np.where(over > 0, high, low)
    return -beta * LIMIT_STIFFNESS * (q - bound), beta * LIMIT_DAMPING


_HORNER = _COEFFS[:, ::-1].copy()  # highest power first, for the kernels
_LOW, _HIGH = RANGES[:, 0].copy(), RANGES[:, 1].copy()


@kernel
def joint_linearization(j, x):
    """:func:`elastic_linearization` of leg joint ``j`` at angle ``x`` (compiled, the same
    operations in the same order; within 1e-12 of it on any CPU, tested).  Returns (moment, stiffness)."""
    m = slope = 0.0
    for c in _HORNER[j]:
        slope = slope * x + m
        m = m * x + c
    return m, -slope


@kernel
def joint_curvature(j, x):
    """:func:`elastic_curvature` of leg joint ``j`` at angle ``x`` (compiled, the same operations in
    the same order)."""
    m = slope = curvature = 0.0
    for c in _HORNER[j]:
        curvature = curvature * x + slope
        slope = slope * x + m
        m = m * x + c
    return 2.0 * curvature


@kernel
def joint_passive(j, x):
    """:func:`elastic_moment` + :func:`limit_moment` of leg joint ``j`` at angle ``x`` (compiled,
    within 1e-12 on any CPU, tested).  Returns (moment, damping)."""
    m = 0.0
    for c in _HORNER[j]:
        m = m * x + c
    low, high = _LOW[j], _HIGH[j]
    over = x - high
    d = min(max(over, low - x, 0.0), BLEND_WIDTH)
    beta = 1.0 if d >= BLEND_WIDTH else d**3.0 * (1e4 + d * (-1.5e5 + d * 6e5))  # (pow, as NumPy writes it)
    return m + -beta * LIMIT_STIFFNESS * (x - (high if over > 0 else low)), beta * LIMIT_DAMPING


def passive_scalar(q, joints=None) -> tuple[list[float], list[float]]:
    """:func:`joint_passive` of one leg's five angles (or of the joint indices ``joints``): (moment, damping) lists."""
    pairs = [joint_passive(j, x) for x, j in zip(q, range(len(JOINTS)) if joints is None else joints)]
    return [m for m, _ in pairs], [d for _, d in pairs]


def linearization_scalar(q) -> tuple[list[float], list[float]]:
    """:func:`joint_linearization` of one leg's five angles: (moment, stiffness) lists."""
    pairs = [joint_linearization(j, x) for j, x in enumerate(q)]
    return [m for m, _ in pairs], [k for _, k in pairs]


def passive_moment(q, q_rate):
    """Total passive moment (N m) of the five joints: elastic polynomial + hard limit."""
    elastic, damping = limit_moment(q)
    return elastic_moment(q) + elastic - damping * np.asarray(q_rate, dtype=float)
