"""Fit gaitgym's normative human walking model and write ``assets/gait/normative_gait.json``.

    python tools/fit_normative_gait.py --opensim OPENSIM_NORMAL_GAIT_CYCLE.csv \\
        --myoassist MYOASSIST_REFERENCE_CYCLE.csv --bmclab BMCLAB_SPEED_STEPLENGTH_CADENCE.csv \\
        --out assets/gait/normative_gait.json

Inputs are CSV exports of OpenSim ``normal.mot``, MyoAssist ``segmented.npz`` and BMClab H2A
(see ``assets/gait/README.md``).  Only the fitted coefficients are written, never the samples.
"""

from __future__ import annotations

import argparse
import json
import re
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from gaitgym.envs.core.references import FourierReference

STANCE_FRACTION = 0.62  # Fukuchi et al. 2018: swing from about 62 % of the cycle
GRF_PEAKS = ((0.14, 1.03), (0.46, 1.03))  # (phase, BW): Fukuchi et al. 2018, 1.0-1.05 BW
GRF_VALLEY = (0.30, 0.75)  # modelling choice: mid-way between the peaks, typical 0.7-0.8 BW
GRF_TERMS = 7  # sine terms: 7 landmark/impulse constraints, smoothest solution
COP_TOE_OFF, COP_SHAPE = 0.88, 0.5  # modelling choices, see README
PELVIS_VERTICAL_P2P = 0.046  # m, Perry 1992 as quoted by Whittle 1997 (Hum Mov Sci 16:347)

# name: (OpenSim column, sign, symmetry (0 none, +1 even, -1 odd under a half-cycle shift), K)
OPENSIM = {
    "hip_flexion": ("hip_flexion_r", 1, 0, 5),
    "hip_adduction": ("hip_adduction_r", 1, 0, 5),
    "hip_rotation": ("hip_rotation_r", 1, 0, 6),
    "knee_flexion": ("knee_angle_r", -1, 0, 6),
    "ankle_dorsiflexion": ("ankle_angle_r", 1, 0, 7),
    "pelvis_tilt": ("pelvis_tilt", -1, 1, 6),
    "pelvis_obliquity": ("pelvis_list", 1, -1, 5),
    "pelvis_rotation": ("pelvis_rotation", 1, -1, 5),
}
# name: (MyoAssist column, symmetry, K); q_pelvis_tz is + to the right (OpenSim z)
MYOASSIST = {"pelvis_vertical": ("q_pelvis_ty", 1, 6), "pelvis_lateral": ("q_pelvis_tz", -1, 5)}
CONVENTIONS = {
    "hip_flexion": "flexion +",
    "hip_adduction": "adduction +",
    "hip_rotation": "internal rotation +",
    "knee_flexion": "flexion + (OpenSim knee_angle_r negated)",
    "ankle_dorsiflexion": "dorsiflexion +",
    "pelvis_tilt": "anterior tilt + (OpenSim pelvis_tilt, about +z right, negated)",
    "pelvis_obliquity": "OpenSim pelvis_list: + = right side of the pelvis down",
    "pelvis_rotation": "OpenSim pelvis_rotation: + = right side of the pelvis forward",
    "thigh_angle": "thigh from vertical, forward +; = hip_flexion - pelvis_tilt (sagittal, small angles)",
    "pelvis_vertical": "up +, about the mean",
    "pelvis_lateral": "toward the right (reference) leg +, about the mean",
}


def read_csv(path):
    return np.genfromtxt(path, delimiter=",", names=True, dtype=None, encoding="utf-8")


def symmetrise(phase, x, kind):
    """Average a cycle with its half-cycle shift: even (+1: x(p+1/2) = x(p)) or odd (-1)."""
    return x if kind == 0 else 0.5 * (x + kind * np.interp(phase + 0.5, phase, x, period=1.0))


def coefficients(phase, x, k, name, unit, sym=0):
    """Least-squares Fourier fit; harmonics that the symmetry ``sym`` forbids are set to exactly 0."""
    f = FourierReference.fit(phase, x, k, [name], [unit])
    keep = np.ones(k) if sym == 0 else (np.arange(1, k + 1) % 2 == (0 if sym > 0 else 1))
    mean = float(f.mean[0]) if sym >= 0 else 0.0
    f = FourierReference([name], [unit], [mean], f.cos * keep[:, None], f.sin * keep[:, None])
    rms = float(np.sqrt(np.mean((f(phase)[:, 0] - x) ** 2)))
    return {
        "unit": unit,
        "harmonics": k,
        "mean": mean,
        "cos": f.cos[:, 0].tolist(),
        "sin": f.sin[:, 0].tolist(),
        "fit_rms": rms,
        "symmetry": ["none", "even", "odd"][sym],
    }


def fit_angles(osim):
    rows = osim["pct_gait_cycle"] < 100  # the 100 % row repeats the start of the cycle
    phase = osim["pct_gait_cycle"][rows] / 100.0
    out, raw = {}, {}
    for name, (col, sign, sym, k) in OPENSIM.items():
        raw[name] = np.radians(sign * osim[col][rows].astype(float))
        out[name] = coefficients(phase, symmetrise(phase, raw[name], sym), k, name, "rad", sym)
    hip, tilt = out["hip_flexion"], out["pelvis_tilt"]
    pad = lambda c, k: np.pad(c, (0, k - len(c)))
    k = max(hip["harmonics"], tilt["harmonics"])
    thigh = {key: (pad(hip[key], k) - pad(tilt[key], k)).tolist() for key in ("cos", "sin")}
    model = FourierReference(["t"], ["rad"], [hip["mean"] - tilt["mean"]], np.c_[thigh["cos"]], np.c_[thigh["sin"]])
    rms = float(np.sqrt(np.mean((model(phase)[:, 0] - (raw["hip_flexion"] - raw["pelvis_tilt"])) ** 2)))
    out["thigh_angle"] = {
        "unit": "rad",
        "harmonics": k,
        "mean": hip["mean"] - tilt["mean"],
        **thigh,
        "fit_rms": rms,
        "symmetry": "none",
    }
    return out, phase, raw


def myoassist_lag(myo, os_phase, os_raw):
    """Delay (cycles) that best aligns MyoAssist's right hip/knee/ankle angles with OpenSim's."""
    phase = myo["pct_cycle"] / 100.0
    pairs = (
        ("hip_flexion", "q_hip_flexion_r", 1),
        ("knee_flexion", "q_knee_angle_r", -1),
        ("ankle_dorsiflexion", "q_ankle_angle_r", 1),
    )
    lags = np.arange(-0.1, 0.1, 0.001)
    score = [sum(np.corrcoef(os_raw[n], np.interp(os_phase - d, phase, s * myo[c], period=1.0))[0, 1] for n, c, s in pairs) for d in lags]
    return float(lags[int(np.argmax(score))])


def fit_pelvis_translation(myo, lag):
    """Detrend, shift by ``lag`` so phase 0 = right initial contact, symmetrise, (re)scale."""
    phase = myo["pct_cycle"] / 100.0
    out = {}
    for name, (col, sym, k) in MYOASSIST.items():
        x = myo[col].astype(float)
        arg = 2 * np.pi * np.outer(phase, np.arange(1, 9))
        basis = np.column_stack([np.ones_like(phase), phase, np.cos(arg), np.sin(arg)])
        x = x - np.linalg.lstsq(basis, x, rcond=None)[0][1] * phase  # remove the within-stride drift
        x = symmetrise(phase, np.interp(phase - lag, phase, x, period=1.0), sym)
        scale = 1.0
        if name == "pelvis_vertical":
            fit = FourierReference.fit(phase, x, k, [name], ["m"])(np.linspace(0, 1, 1001))[:, 0]  # p2p of the fit
            scale = PELVIS_VERTICAL_P2P / float(np.ptp(fit))
        out[name] = {**coefficients(phase, scale * (x - x.mean()), k, name, "m", sym), "scale_applied": scale}
    return out


def fit_grf():
    """Smoothest ``sum_j b_j sin(j pi s)`` (least integral of F''^2) meeting the landmarks and impulse."""
    j = np.arange(1, GRF_TERMS + 1) * np.pi
    value = lambda s: np.sin(j * s / STANCE_FRACTION)
    slope = lambda s: j * np.cos(j * s / STANCE_FRACTION)
    rows, rhs = [], []
    for p, f in (*GRF_PEAKS, GRF_VALLEY):
        rows += [value(p), slope(p)]
        rhs += [f, 0.0]
    rows.append((1 - np.cos(j)) / j)  # integral over s in [0, 1]
    rhs.append(0.5 / STANCE_FRACTION)  # each leg carries half of body weight x stride time
    a, b = np.array(rows), np.array(rhs)
    w = np.diag(j**4)
    kkt = np.block([[w, a.T], [a, np.zeros((len(b), len(b)))]])
    return np.linalg.solve(kkt, np.r_[np.zeros(len(j)), b])[: len(j)]


def fit_speed_model(bmc):
    """Power law cadence = a v^b (log-log least squares); step length = 60 v / cadence."""
    v, cad, step = (bmc[c].astype(float) for c in ("Speed", "Cadence", "StepLength"))
    b, log_a = np.polyfit(np.log(v), np.log(cad), 1)
    pred = np.exp(log_a) * v**b
    r2 = lambda y, p: float(1 - np.sum((y - p) ** 2) / np.sum((y - y.mean()) ** 2))
    return {
        "form": "cadence [steps/min] = a * speed[m/s]**b; step_length = 60 speed / cadence; stride_frequency = cadence / 120",
        "a": float(np.exp(log_a)),
        "b": float(b),
        "cadence_r2": r2(cad, pred),
        "cadence_rms": float(np.sqrt(np.mean((cad - pred) ** 2))),
        "step_length_r2": r2(step, 60 * v / pred),
        "step_length_rms": float(np.sqrt(np.mean((step - 60 * v / pred) ** 2))),
        "speed_range": [float(v.min()), float(v.max())],
        "n_trials": len(v),
        "n_subjects": len(np.unique(bmc["Subject"])),
    }


def compact(obj, digits=7):
    """Round floats to ``digits`` significant digits; round-off below 1e-12 becomes 0."""
    if isinstance(obj, float):
        return 0.0 if abs(obj) < 1e-12 else float(f"{obj:.{digits}g}")
    if isinstance(obj, dict):
        return {k: compact(v, digits) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [compact(v, digits) for v in obj]
    return obj


def to_json(model):
    text = json.dumps(compact(model), indent=1)
    return re.sub(r"\[\s+([^\[\]{}]*?)\s+\]", lambda m: "[" + " ".join(m.group(1).split()) + "]", text) + "\n"


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    for name in ("opensim", "myoassist", "bmclab"):
        parser.add_argument(f"--{name}", required=True, type=Path)
    parser.add_argument("--out", type=Path, default=Path("assets/gait/normative_gait.json"))
    args = parser.parse_args(argv)

    angles, os_phase, os_raw = fit_angles(read_csv(args.opensim))
    myo = read_csv(args.myoassist)
    lag = myoassist_lag(myo, os_phase, os_raw)
    signals = {**angles, **fit_pelvis_translation(myo, lag)}
    for name, sig in signals.items():
        sig["convention"] = CONVENTIONS[name]
        sig["source"] = "myoassist" if name in MYOASSIST else "opensim"
    model = {
        "format": "gaitgym normative gait v1",
        "phase": "gait phase in [0, 1), 0 = initial contact of the right (reference) leg",
        "fourier": "x(phase) = mean + sum_k cos[k-1] cos(2 pi k phase) + sin[k-1] sin(2 pi k phase), k = 1..harmonics",
        "fit_rms": "RMS of the series minus the processed samples it was fitted to, in the signal's unit",
        "sources": {
            "opensim": "OpenSim models repository, Tutorials/Intro_to_Musculoskeletal_Modeling/normal.mot (license not stated)",
            "myoassist": "MyoAssist repository, rl_train/reference_data/segmented.npz (Apache-2.0)",
            "bmclab": "BMClab H2A dataset, H2A_stats_input_51subs.csv; Fukuchi, Fukuchi & Duarte 2018, PeerJ 6:e4640 (CC BY 4.0)",
            "fukuchi2018": "Fukuchi, Fukuchi & Duarte 2018, PeerJ 6:e4640: vertical GRF landmarks, stance fraction",
        },
        "signals": signals,
        "myoassist_phase_lag": lag,
        "stance_fraction": STANCE_FRACTION,
        "vertical_grf": {
            "unit": "body weight",
            "form": "sum_j b[j-1] sin(j pi s), s = phase / stance_fraction, zero in swing",
            "b": fit_grf().tolist(),
            "peaks": [list(p) for p in GRF_PEAKS],
            "valley": list(GRF_VALLEY),
            "impulse": "integral over the stride = 0.5 (each leg carries half of body weight on average)",
        },
        "center_of_pressure": {
            "unit": "fraction of foot length from the heel",
            "form": "toe_off * (s + shape sin(2 pi s) / (2 pi)) in stance; held at toe_off in swing",
            "toe_off": COP_TOE_OFF,
            "shape": COP_SHAPE,
        },
        "speed_model": fit_speed_model(read_csv(args.bmclab)),
    }
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(to_json(model))


if __name__ == "__main__":
    main()
