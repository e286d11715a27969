"""The source's effort-minimizing swing: trajectory optimization of the two stance-hip moments.

Problem (source Sec. "optimal control"): minimize ``1/2 int_0^tf sum_i w_i tau_i^2 dt`` subject
to the dynamics, the start state at toe-off, the end state at heel strike, the stance hip swivel
within +-30 deg and -- unless ``ground=False`` -- the foot above the belt.  Solved by direct
single shooting on the MuJoCo model itself (the env's batched simulation, so the passive leg
moments, the prescribed stance hip motion and the belt's contact are exactly those of the env;
without the ground constraint the belt still stops a foot that touches it):

* the moments are piecewise linear in time between ``knots`` values per moment (normalized);
* the end state enters as a stiff penalty ``terminal_weight * E`` -- E the env's terminal error
  (heel-strike angles and heel position) plus the end rates' error -- so that the optimizer
  returns the closest reachable state when the exact one is not reachable (the source reports
  a final position error);
* swivel bound and ground clearance are inequality constraints at every control step (the
  clearance: the step's lowest over its physics steps inside the mid-swing window of
  ``envs/pelvis/task.py``, the env's ``window_clearance``, so that no contact between two control
  samples escapes it);
* SciPy's SLSQP solves it; gradients by forward differences, all ``1 + 2 knots`` perturbed
  rollouts stepped together on ``mujoco.batch``.

The belt's contact makes the problem non-smooth (a foot grazing the belt is dragged), and SLSQP
finds local optima: it starts from the PD baseline's moment histories at three hip-hiking
amplitudes, 0, 0.2 and 0.4 rad (``starts``), and keeps the best feasible solution (constraints
met to 1e-3, then the lowest objective).  Those three reach the lowest objective that any of five
starts (0 ... 0.4 rad) reach in each of the twelve problems of ``tools/pelvis_findings.py
--starts`` (three variants, two swing durations, both passive models), where the former two
(0, 0.3 rad) missed it in seven: from a single start, SLSQP ends tens to hundreds of millimetres
off in a third of them.  :func:`optimize_swing` caches solutions per (configuration, options), in
the process and on disk (:func:`plan_cache`: a solve costs half a minute to a minute of CPU, the
same solve on the same code and physics gives the same plan): as plain arrays and JSON, never a
pickle, keyed by the configuration, the options and a fingerprint of what a plan depends on (this
module's and the pelvis env's sources, its MJCF, the versions of MuJoCo, NumPy and SciPy); a
file that does not load as such a plan is ignored and solved again.  ``gaitgym compile`` solves
the baselines' nominal plans ahead.

How local: ``start_perturbation`` multiplies the start guesses by ``1 + e``, ``e`` uniform in
+-start_perturbation from ``perturbation_seed`` -- at 1e-12 a change of the size another CPU's
last bits make.  ``python tools/pelvis_findings.py --sensitivity`` solves each variant unperturbed
and perturbed so and reports the spread (docs/envs/PelvisSwingAssist-v0.md, Baselines): the bounded
optimum does not move, ``optimal_no_ground`` jumps between optima tens of millimetres apart.
"""

from __future__ import annotations

import functools
import hashlib
import json
import os
import zipfile
from dataclasses import dataclass, field, replace
from pathlib import Path

import gymnasium as gym
import numpy as np
from scipy.optimize import minimize

from gaitgym.envs.core.batch import BatchedSimulation
from gaitgym.envs.pelvis.env import PelvisSwingAssistEnv
from gaitgym.envs.pelvis.task import CLEARANCE_WINDOW

__all__ = ["SwingPlan", "optimize_swing", "plan_cache", "rollout"]

_CACHE: dict = {}
TAU_SCALE = 100.0  # N m: effort normalization of the objective


@dataclass(frozen=True)
class SwingPlan:
    """An optimized swing: moments per control step (N m), the resulting angle/rate trajectory."""

    moments: np.ndarray  # (steps, 2)
    angles: np.ndarray  # (steps + 1, 7)
    rates: np.ndarray  # (steps + 1, 7)
    effort: float  # sum w tau^2 dt (N^2 m^2 s)
    tilt_effort: float  # the tilt (tau_4) part
    final_position_error: float  # m
    final_joint_error: float  # rad, rms over the 7 angles
    min_clearance: float  # m, mid-swing window
    peak_swivel: float  # rad
    objective: float  # the optimized objective (normalized effort + terminal_weight * end-state error)
    success: bool
    message: str
    iterations: int
    options: dict = field(default_factory=dict)

    @property
    def steps(self) -> int:
        return len(self.moments)


def _interpolate(z, knots, steps):
    """Normalized actions (B, steps, 2) from knot values z (B, 2 * knots)."""
    z = np.asarray(z, dtype=float).reshape(len(z), 2, knots)
    s = np.linspace(0.0, 1.0, knots)
    t = np.arange(steps) / max(steps - 1, 1)
    return np.stack([np.stack([np.interp(t, s, zi[j]) for j in range(2)], -1) for zi in z])


def rollout(sim, actions):
    """Roll out noise-free swings with ``actions`` (B, steps, 2) in ``sim`` (a BatchedSimulation).

    Returns the observations at every control step, (B, steps + 1, n_obs), and each step's lowest
    clearance inside the clearance window over its physics steps (m), (B, steps): +inf for the
    steps outside it.
    """
    b, steps, _ = actions.shape
    obs = np.empty((b, steps + 1, sim.obs.shape[1]))
    clearance = np.empty((b, steps))
    obs[:, 0] = sim.reset()
    for k in range(steps):
        out = sim.step(np.clip(actions[:, k], -1.0, 1.0))
        obs[:, k + 1], clearance[:, k] = out[0], out[5]["window_clearance"]
    return obs, clearance


def _pd_guess(config, steps, hike: float):
    from gaitgym.policies.pelvis import PelvisPD  # gaitgym.policies.pelvis imports this module

    env = gym.make("gaitgym/PelvisSwingAssist-v0", config=config)
    policy = PelvisPD(env, hike=hike)
    obs, _ = env.reset(seed=0)
    actions = []
    for _ in range(steps):
        a, _ = policy.predict(obs)
        actions.append(a)
        obs, *_ = env.step(a)
    env.close()
    return np.array(actions)


def optimize_swing(config, knots: int = 10, swivel_bounded: bool = True, ground: bool = True, terminal_weight: float = 2.0,
                   maxiter: int = 150, fd_step: float = 1e-4, starts: tuple[float, ...] = (0.0, 0.2, 0.4),
                   start_perturbation: float = 0.0, perturbation_seed: int = 0) -> SwingPlan:  # fmt: skip
    """Solve the effort-minimizing swing for an env ``config`` (a SwingConfig); cached.

    ``starts``: the hip-hiking amplitudes (rad) of the PD runs whose moments start SLSQP;
    ``start_perturbation``: relative size of a seeded perturbation of those start guesses (0: none;
    module docstring)."""
    if int(knots) < 2:
        raise ValueError(f"knots must be an integer >= 2, got {knots!r}")
    if not starts:
        raise ValueError("starts must name at least one PD hip-hiking amplitude (rad) to start from")
    if not 0.0 <= float(start_perturbation) <= 0.1:
        raise ValueError(f"start_perturbation must be a relative size in [0, 0.1], got {start_perturbation!r}")
    options = dict(knots=int(knots), swivel_bounded=bool(swivel_bounded), ground=bool(ground),
                   terminal_weight=float(terminal_weight), maxiter=int(maxiter), fd_step=float(fd_step),
                   starts=tuple(float(h) for h in starts), start_perturbation=float(start_perturbation),
                   perturbation_seed=int(perturbation_seed))  # fmt: skip
    # the nominal model, noise-free: no randomization, no start or sensor noise (a plan on true states)
    config = replace(config, reset_noise_scale=0.0, randomize=(), observation_noise=(), sensor_bias=())
    key = (config, tuple(sorted(options.items())))
    if key in _CACHE:
        return _CACHE[key]
    stored = _load(key)
    if stored is not None:
        _CACHE[key] = stored
        return stored
    n = 2 * knots
    sim = BatchedSimulation(PelvisSwingAssistEnv, n + 1, {"config": config})
    task = sim.task
    steps = sim.env._episode_steps
    s = task.observation_layout.slices
    w = task.effort_weights
    dt = task.dt

    # the control steps with a physics step inside the clearance window, from the clock (the env's
    # window_clearance is +inf elsewhere): step k's physics steps are at progress (k - 1 + i / n) / steps
    physics = sim.frame_skip
    at = (np.arange(steps)[:, None] + np.arange(physics)[None, :] / physics) / steps
    window = np.any((at >= CLEARANCE_WINDOW[0] - 1e-9) & (at <= CLEARANCE_WINDOW[1] + 1e-9), axis=1)

    def evaluate(z):
        """Objective and constraints for z and its n forward-difference perturbations."""
        z = np.asarray(z, dtype=float)
        batch = np.vstack([z, z + fd_step * np.eye(n)])
        actions = _interpolate(batch, knots, steps)
        obs, clearance = rollout(sim, actions)
        tau = task.action_scale.to_physical(actions)
        effort = np.sum(w * tau**2, axis=(1, 2)) * dt
        final = obs[:, -1]
        terminal = task.terminal_error(final) + np.mean(np.square(final[:, s["q_rate"]] - task.target_rate), -1)
        objective = 0.5 * effort / (TAU_SCALE**2 * task.swing_duration) + terminal_weight * terminal
        cons = []
        if swivel_bounded:
            swivel = obs[:, 1:, s["q"]][..., 1]
            cons.append(task.bounds[1] ** 2 - swivel**2)
        if ground:
            # (a step the env ended as unstable carries +inf over: no constraint, rather than an infinite one)
            cons.append(np.minimum(clearance[:, window], 1.0) / 0.01)
        cons = np.concatenate(cons, -1) if cons else np.zeros((len(batch), 0))
        return objective, cons, (obs, clearance)

    cache = {}

    def get(z):
        k = np.asarray(z).tobytes()
        if k not in cache:
            cache.clear()
            obj, cons, (obs, clearance) = evaluate(z)
            cache[k] = (obj[0], (obj[1:] - obj[0]) / fd_step, cons[0], (cons[1:] - cons[0]).T / fd_step, (obs[0], clearance[0]))
        return cache[k]

    idx = np.linspace(0, steps - 1, knots).round().astype(int)
    constraints = [{"type": "ineq", "fun": lambda z: get(z)[2], "jac": lambda z: get(z)[3]}] if (swivel_bounded or ground) else []
    results = []
    jitter = np.random.default_rng(options["perturbation_seed"])
    for hike in options["starts"]:
        z0 = np.clip(_pd_guess(config, steps, hike)[idx].T.reshape(-1), -1.0, 1.0)
        if start_perturbation > 0:
            z0 = np.clip(z0 * (1.0 + start_perturbation * jitter.uniform(-1.0, 1.0, z0.shape)), -1.0, 1.0)
        results.append(minimize(lambda z: get(z)[0], z0, jac=lambda z: get(z)[1], method="SLSQP", bounds=[(-1.0, 1.0)] * n,
                                constraints=constraints, options={"maxiter": maxiter, "ftol": 1e-6}))  # fmt: skip

    def rank(r):
        violation = max(0.0, -float(np.min(get(r.x)[2], initial=0.0)))
        return (violation > 1e-3, float(get(r.x)[0]))

    result = min(results, key=rank)
    z = result.x
    actions = _interpolate(z[None], knots, steps)[0]
    obs, clearance = get(z)[4]
    tau = task.action_scale.to_physical(actions)
    final = obs[-1]
    plan = SwingPlan(
        moments=tau,
        angles=obs[:, s["q"]],
        rates=obs[:, s["q_rate"]],
        effort=float(np.sum(w * tau**2) * dt),
        tilt_effort=float(np.sum(w[0] * tau[:, 0] ** 2) * dt),
        final_position_error=float(np.linalg.norm(final[s["heel_error"]])),
        final_joint_error=float(np.sqrt(np.mean(np.square(final[s["q"]] - task.target)))),
        min_clearance=float(clearance[window].min()),  # (+inf only where no physics step was in the window)
        peak_swivel=float(np.abs(obs[:, s["q"]][:, 1]).max()),
        objective=float(get(z)[0]),
        success=bool(result.success),
        message=str(result.message),
        iterations=int(result.nit),
        options=options,
    )
    _CACHE[key] = plan
    _store(key, plan)
    return plan


_ARRAYS = ("moments", "angles", "rates")


def plan_cache() -> Path | None:
    """Where solved plans are kept: ``$GAITGYM_CACHE_DIR/swing_plans``, else the user's cache
    directory's ``gaitgym/swing_plans`` (``$XDG_CACHE_HOME`` or ``~/.cache``); None where it
    cannot be written (plans are then solved in every process)."""
    root = os.environ.get("GAITGYM_CACHE_DIR") or Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "gaitgym"
    folder = Path(root) / "swing_plans"
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError:
        return None
    return folder if os.access(folder, os.W_OK) else None


@functools.cache
def _fingerprint() -> str:
    """What a plan depends on beyond its key: the code that solves it, the env and model it runs, the solvers' versions."""
    import mujoco
    import scipy

    from gaitgym.assets import asset_path

    here = Path(__file__).resolve()
    sources = [here, *sorted((here.parents[1] / "envs" / "pelvis").glob("*.py")), *sorted((here.parents[1] / "envs" / "core").glob("*.py"))]
    digest = hashlib.sha256()
    for path in sources:
        if path.is_file():
            digest.update(path.read_bytes())
    for xml in sorted(Path(asset_path("pelvis", "pelvis_swing.xml")).parent.glob("*.xml")):
        digest.update(xml.read_bytes())
    digest.update(f"{mujoco.__version__} {np.__version__} {scipy.__version__}".encode())
    return digest.hexdigest()


def _path(key) -> Path | None:
    folder = plan_cache()
    if folder is None:
        return None
    return folder / (hashlib.sha256((repr(key) + _fingerprint()).encode()).hexdigest()[:32] + ".npz")


def _load(key) -> SwingPlan | None:
    path = _path(key)
    if path is None or not path.is_file():
        return None
    try:
        with np.load(path, allow_pickle=False) as data:
            scalars = json.loads(str(data["scalars"]))
            if scalars.pop("key") != repr(key):  # (a hash collision, or another key's file)
                return None
            scalars["options"] = {k: tuple(v) if isinstance(v, list) else v for k, v in scalars["options"].items()}
            return SwingPlan(**{name: np.array(data[name]) for name in _ARRAYS}, **scalars)
    except (OSError, ValueError, KeyError, TypeError, zipfile.BadZipFile, EOFError):  # torn or foreign: solve again
        return None


def _store(key, plan: SwingPlan) -> None:
    path = _path(key)
    if path is None:
        return
    scalars = {name: getattr(plan, name) for name in SwingPlan.__dataclass_fields__ if name not in _ARRAYS}
    scalars["options"] = {k: list(v) if isinstance(v, tuple) else v for k, v in plan.options.items()}
    scalars["key"] = repr(key)
    tmp = path.with_suffix(f".{os.getpid()}.tmp")
    try:
        with tmp.open("wb") as f:
            np.savez(f, scalars=np.array(json.dumps(scalars)), **{name: getattr(plan, name) for name in _ARRAYS})
        os.replace(tmp, path)  # atomic: a reader sees the whole file or none
    except OSError:
        tmp.unlink(missing_ok=True)
