"""The ``gaitgym`` command line: train, sweep, eval, compare, demo, list.

Examples::

    gaitgym train --env gaitgym/BionicAnkle-v0 --algo sac
    gaitgym train --env gaitgym/BionicAnkle-v0 --algo ppo --seeds 0 1 2
    gaitgym train --resume runs/BionicAnkle-v0__sac__0__20261214T120000Z
    gaitgym sweep --env gaitgym/BionicAnkle-v0 --algo sac --trials 20
    gaitgym eval --env gaitgym/BionicAnkle-v0 --policy smc --video results/smc.mp4
    gaitgym compare --env gaitgym/BionicAnkle-v0 --policies smc pd "runs/BionicAnkle-v0__sac__*"
    gaitgym hyperparams ppo --path       # the installed YAML (e.g. for rl-zoo3's --conf-file)
    gaitgym demo
    gaitgym compile                      # compile and cache every env's kernels now (make install does)
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import yaml

from gaitgym.training.evaluate import policy_label
from gaitgym.training.intervals import RANDOMIZED_EPISODES
from gaitgym.training.run_config import ALGORITHMS

__all__ = ["main", "parse_env_kwargs"]


def parse_env_kwargs(items) -> dict:
    """``k=v`` pairs (values parsed as YAML; dotted keys nest: ``reward_weights.effort=-0.2``)."""
    out: dict = {}
    for item in items or ():
        if "=" not in item:
            raise SystemExit(f"error: env kwarg {item!r} must look like name=value")
        key, raw = item.split("=", 1)
        try:
            value = yaml.safe_load(raw)  # plain data only: a tag such as !!python/object is refused
        except yaml.YAMLError as exc:
            raise SystemExit(f"error: env kwarg {item!r}: its value is not plain YAML data ({str(exc).splitlines()[0]})") from None
        node = out
        *parents, leaf = key.strip().split(".")
        for p in parents:
            node = node.setdefault(p, {})
            if not isinstance(node, dict):
                raise SystemExit(f"error: env kwarg {item!r}: {p!r} is given a value and nested keys both")
        node[leaf] = value
    return out


def positive_int(text: str) -> int:
    """argparse type: an integer >= 1."""
    value = _integer(text)
    if value < 1:
        raise argparse.ArgumentTypeError(f"must be a positive integer, got {text}")
    return value


def seed_int(text: str) -> int:
    """argparse type: a seed, an integer >= 0."""
    value = _integer(text)
    if value < 0:
        raise argparse.ArgumentTypeError(f"seeds must be non-negative integers, got {text}")
    return value


def env_id_arg(text: str) -> str:
    """argparse type: a registered env id (a typo is named, with the nearest of gaitgym's ids)."""
    from gaitgym.policies import known_env_id

    try:
        return known_env_id(text)
    except ValueError as exc:
        raise argparse.ArgumentTypeError(str(exc)) from None


class _Help(argparse.RawDescriptionHelpFormatter):
    """Help that shows each option's default where it has one its text does not already state."""

    def _get_help_string(self, action):
        text = action.help or ""
        if action.default not in (None, False, argparse.SUPPRESS) and "default" not in text and action.option_strings:
            default = " ".join(map(str, action.default)) if isinstance(action.default, list) else action.default
            text += f" (default: {default})"
        return text


def _version() -> str:
    from importlib.metadata import PackageNotFoundError, version

    try:
        return version("gaitgym")
    except PackageNotFoundError:  # run from a source tree that was never installed
        return "unknown (not installed)"


def finite_float(text: str) -> float:
    """argparse type: a finite number (a nan or inf slope or gain sends the root finder on for ever)."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"must be a number, got {text!r}") from None
    if value != value or value in (float("inf"), float("-inf")):
        raise argparse.ArgumentTypeError(f"must be a finite number, got {text}")
    return value


def positive_float(text: str) -> float:
    """argparse type: a finite number > 0."""
    value = finite_float(text)
    if value <= 0:
        raise argparse.ArgumentTypeError(f"must be a positive number, got {text}")
    return value


def _integer(text: str) -> int:
    try:
        return int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"must be an integer, got {text!r}") from None


def _env_name(env_id: str) -> str:
    return env_id.split("/")[-1]


class _NoProgress:
    """What a tqdm bar does, doing nothing (a core install has no tqdm: the [train] extra brings it)."""

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        return None

    def update(self, n: int = 1) -> None:
        pass

    def set_postfix_str(self, text: str, refresh: bool = True) -> None:
        pass


def _progress(total: int, desc: str, unit: str):
    """A progress bar on stderr (tqdm's, where installed)."""
    try:
        from tqdm.auto import tqdm
    except ImportError:
        return _NoProgress()
    return tqdm(total=total, desc=desc, unit=unit, file=sys.stderr, leave=False)


def _compare(env_id: str, policies, seeds, episodes, env_kwargs, out: Path, plots: bool, stem: str, trust: bool = False,
             trained_settings: bool = False) -> str:  # fmt: skip
    import gymnasium as gym

    from gaitgym.training.evaluate import (
        check_policies,
        count_episodes,
        describe_settings,
        evaluate,
        metric_bounds,
        metric_units,
        summarize,
        write_csv,
        write_markdown,
    )

    check_policies(policies, env_id)  # an unknown name or a missing file is refused before any progress bar starts
    total = count_episodes(policies, seeds, episodes)
    with _progress(total, _env_name(env_id), "episode") as bar:

        def advance(policy, seed, episode):
            bar.set_postfix_str(f"{policy} seed {seed}", refresh=False)
            bar.update()
            if getattr(bar, "n", 0) >= total:  # a batch's episodes arrive at once: show the last one
                bar.refresh()

        results = evaluate(env_id, policies, seeds, episodes, env_kwargs, record=plots, progress=advance, trust=trust,
                           trained_settings=trained_settings)  # fmt: skip
    from gaitgym.training.safety import events_of, events_table

    env = gym.make(env_id, **env_kwargs)
    rows = summarize(results, metric_units(env), metric_bounds(env))
    folder = out / _env_name(env_id)
    events = events_table(results, events_of(env))
    text = write_markdown(folder / f"{stem}.md", env_id, rows, seeds, episodes, describe_settings(results), events)
    write_csv(folder / f"{stem}.csv", rows)
    if plots:
        from gaitgym.training.plots import plot_trace

        for r in results:
            if r.trace is not None:
                plot_trace(env, r.trace, f"{env_id}: {r.policy} (seed {r.seed})", folder / "plots" / f"{r.policy}.png")
    env.close()
    return text


def fit_tables(text: str, width: int) -> str:
    """``text`` with every Markdown table wider than ``width`` made to fit a terminal: its cells'
    ``[low, high]`` intervals dropped (the written ``.md`` file keeps them), and where it is still
    too wide, transposed (one row per metric, one column per policy)."""
    import itertools
    import re

    out, changed = [], False
    for is_table, block in itertools.groupby(text.splitlines(), key=lambda line: line.startswith("|")):
        lines = list(block)
        if not is_table or max(map(len, lines)) <= width:
            out += lines
            continue
        changed = True
        rows = [[re.sub(r" \[[^\]]*\]$", "", c.strip()) for c in line.strip().strip("|").split("|")] for line in lines]
        rows = [r for r in rows if not all(set(c) <= {"-"} for c in r)]  # without the |---| rule
        if max(map(len, _markdown(rows))) > width and len(rows) > 1:
            rows = [list(column) for column in zip(*rows)]
            rows[0][0] = "metric (unit)"
        out += _markdown(rows)
    if changed:
        out.append("(means only, to fit the terminal: the intervals are in the written .md file)")
    return "\n".join(out)


def _markdown(rows: list[list[str]]) -> list[str]:
    """Rows of cells as Markdown lines, the first a header."""
    lines = ["| " + " | ".join(r) + " |" for r in rows]
    return lines[:1] + ["|" + "---|" * len(rows[0])] + lines[1:]


def _show(text: str) -> None:
    """Print a result: in a terminal, with its tables fitted to the terminal's width (``fit_tables``)."""
    import shutil

    print(fit_tables(text, shutil.get_terminal_size().columns) if sys.stdout.isatty() else text)


def _cmd_list(args) -> int:
    from gaitgym.envs import ALL_ENV_IDS
    from gaitgym.policies import baseline_names, pretrained_path

    for env_id in ALL_ENV_IDS:
        extra = " + pretrained" if pretrained_path(env_id) else ""
        print(f"{env_id}: baselines {', '.join(baseline_names(env_id))}{extra}")
    return 0


def _cmd_eval(args) -> int:
    kwargs = parse_env_kwargs(args.env_kwargs)
    if args.video:
        from gaitgym.training.video import check_video_support

        check_video_support(args.video)  # before the evaluation, not after it
    stem = f"eval_{policy_label(args.policy)}"
    # an rl-zoo run alone meets the env settings it was trained in, as rl-zoo's enjoy does; --env-kwargs override
    text = _compare(args.env, [args.policy], args.seeds, args.episodes, kwargs, Path(args.out), not args.no_plots, stem, args.trust,
                    trained_settings=not args.default_settings)  # fmt: skip
    _show(text)
    if args.video:
        from gaitgym.training.evaluate import policy_env_kwargs
        from gaitgym.training.video import record_video

        scored = policy_env_kwargs(args.policy, args.env, kwargs, not args.default_settings)
        video = record_video(args.env, args.policy, args.video, seed=args.seeds[0], env_kwargs=scored, trust=args.trust)
        print(f"video: {video}")
    return 0


def _cmd_export(args) -> int:
    import gymnasium as gym

    from gaitgym.extras import require
    from gaitgym.policies import make_policy
    from gaitgym.training.evaluate import policy_env_kwargs

    require("export", "gaitgym export")
    if args.out.suffix != ".onnx":
        raise ValueError(f"--out must name a .onnx file, got {args.out}")
    env = gym.make(args.env, **policy_env_kwargs(args.policy, args.env, parse_env_kwargs(args.env_kwargs)))
    policy = make_policy(args.policy, env, trust=args.trust)
    from gaitgym.policies.export import export_onnx, graph_io

    path = export_onnx(policy, env, args.out)
    inputs, outputs = graph_io(path)
    print(f"{path}: inputs {', '.join(inputs)}; outputs {', '.join(outputs)} (see gaitgym.policies.export)")
    return 0


def _cmd_compare(args) -> int:
    from gaitgym.policies import baseline_names, pretrained_path

    policies = args.policies or baseline_names(args.env) + (["pretrained"] if pretrained_path(args.env) else [])
    if not policies:
        raise SystemExit(f"error: no baselines are registered for {args.env}; pass --policies")
    kwargs = parse_env_kwargs(args.env_kwargs)
    if args.vary or args.randomize or args.suite:
        return _robustness(args, policies, kwargs)
    text = _compare(args.env, policies, args.seeds, args.episodes, kwargs, Path(args.out), not args.no_plots, "compare", args.trust)
    _show(text)
    print(f"written under {Path(args.out) / _env_name(args.env)}/")
    return 0


def _robustness(args, policies, kwargs, env_id=None) -> int:
    """``--vary`` / ``--randomize`` / ``--suite``: scores under model mismatch (training/robustness.py).

    ``--suite`` starts from the env's own suite; an explicit ``--vary`` or ``--randomize`` replaces
    that part of it."""
    import gymnasium as gym

    from gaitgym.training.evaluate import count_episodes
    from gaitgym.training.robustness import parse_randomize_args, parse_vary_args, randomized_seeds, run_suite

    env_id = env_id or args.env
    suite = gym.make(env_id).unwrapped.robustness_suite if getattr(args, "suite", False) else {}
    vary = parse_vary_args(args.vary) if getattr(args, "vary", None) else dict(suite.get("vary", {}))
    spec = parse_randomize_args(args.randomize) if getattr(args, "randomize", None) else suite.get("randomize")
    draws = getattr(args, "draws", RANDOMIZED_EPISODES)
    conditions = 1 + sum(len(v) for v in vary.values())
    total = conditions * count_episodes(policies, args.seeds, args.episodes)
    if spec:
        total += count_episodes(policies, randomized_seeds(args.seeds, args.episodes, draws), args.episodes)
    with _progress(total, f"{_env_name(env_id)} robustness", "episode") as bar:
        text, _ = run_suite(env_id, policies, args.seeds, args.episodes, kwargs, Path(args.out), getattr(args, "trust", False),
                            lambda *a: bar.update(), vary_spec=vary, randomize_spec=spec or {}, draws=draws)  # fmt: skip
    _show(text)
    return 0


def _cmd_demo(args) -> int:
    """Compare every registered env's baselines (and shipped trained policies) at nominal settings
    and on its robustness suite, then say what ran and how long it took (``<out>/demo.md``)."""
    import time

    from gaitgym.envs import ALL_ENV_IDS
    from gaitgym.extras import has
    from gaitgym.policies import baseline_names, pretrained_path

    learned = has("train")
    if not learned:
        print("the shipped trained policies need gaitgym's [train] extra (torch, Stable-Baselines3): scoring the baselines only; "
              "pip install 'gaitgym[train]' to score them too", file=sys.stderr)  # fmt: skip
    start, cpu = time.time(), time.process_time()
    rows, total = [], 0
    envs = [e.split(":", 1)[-1] for e in args.env] if args.env else list(ALL_ENV_IDS)
    for n, env_id in enumerate(envs, 1):
        policies = baseline_names(env_id) + (["pretrained"] if learned and pretrained_path(env_id) else [])
        ran = _demo_episodes(env_id, len(policies), args)
        print(f"[{n}/{len(envs)}] {env_id}: {len(policies)} policies, {ran['words']}", file=sys.stderr, flush=True)
        at, at_cpu = time.time(), time.process_time()
        print(_compare(env_id, policies, args.seeds, args.episodes, {}, Path(args.out), True, "compare"))
        if not args.no_robustness:
            args.suite = True
            _robustness(args, policies, {}, env_id)
        total += ran["episodes"]
        rows.append(f"| {env_id} | {len(policies)} | {ran['nominal']} | {ran['suite']} | {ran['episodes']} | "
                    f"{time.time() - at:.0f} | {time.process_time() - at_cpu:.0f} |")  # fmt: skip
    summary = (
        f"# gaitgym demo\n\n`gaitgym {' '.join(args.argv)}`: every env's baselines{' and shipped policy' if learned else ''} "
        f"scored by one loop on the same seeds, at nominal settings{'' if args.no_robustness else ' and on its robustness suite'}.\n\n"
        "| env | policies | episodes per policy at nominal | per suite condition | episodes | wall clock (s) | CPU (s) |\n"
        "|---|---|---|---|---|---|---|\n" + "\n".join(rows) + "\n\n"
        f"{total} episodes in {time.time() - start:.0f} s wall clock, {time.process_time() - cpu:.0f} s of CPU (this process and "
        "its physics threads).  Intervals are printed where their episodes allow one that holds 95 % (10 episodes; a randomized "
        f"condition {RANDOMIZED_EPISODES} draws: `gaitgym compare --suite` scores that many).\n"
    )  # fmt: skip
    Path(args.out).mkdir(parents=True, exist_ok=True)
    (Path(args.out) / "demo.md").write_text(summary)
    print(summary)
    print(f"tables and plots written under {args.out}/")
    return 0


def _demo_episodes(env_id: str, policies: int, args) -> dict:
    """How many episodes the demo scores for an env: at nominal, per varied value of its suite and
    in its randomized condition (in words for the progress line, as numbers for the summary)."""
    import gymnasium as gym

    from gaitgym.training.robustness import randomized_seeds, suite_values

    per = len(args.seeds) * args.episodes
    env = gym.make(env_id)
    suite = {} if args.no_robustness else env.unwrapped.robustness_suite
    varied = sum(len(suite_values(env, field, values)[2]) for field, values in suite.get("vary", {}).items())
    env.close()
    draws = len(randomized_seeds(args.seeds, args.episodes, args.draws)) * args.episodes if suite.get("randomize") else 0
    words = f"{per} episodes at nominal" + (f", {varied} varied values x {per}, {draws} randomized draws" if suite else "")
    return {"nominal": per, "suite": f"{per} x {varied} varied values, {draws} randomized draws" if suite else "none",
            "episodes": policies * (per * (1 + varied) + draws), "words": words}


def _cmd_compile(args) -> int:
    """Compile and cache the kernels a first run of each env would (its single env and, unless
    ``--single``, its batched env of one and of two envs), and, unless ``--no-plans``, solve the
    pelvis optimization baselines' plans into their cache: what ``make install`` runs, so that no
    later process waits."""
    import time

    import gymnasium as gym

    from gaitgym.envs import ALL_ENV_IDS

    unknown = [e for e in args.env or () if e.split(":", 1)[-1] not in ALL_ENV_IDS]  # (the parser checked they are registered)
    if unknown:
        raise ValueError(f"gaitgym compiles its own envs' kernels only; not {unknown}: gaitgym's ids: {list(ALL_ENV_IDS)}")
    for env_id in args.env or ALL_ENV_IDS:
        start = time.process_time()
        env = gym.make(env_id)
        env.reset(seed=0)
        env.step(env.action_space.sample())
        env.close()
        for n in () if args.single else (1, 2):  # a one-env batch (training's evaluation env) has other array layouts
            vec = gym.make_vec(env_id, num_envs=n)
            vec.reset(seed=0)
            vec.step(vec.action_space.sample())
            vec.close()
        print(f"{env_id}: kernels cached ({time.process_time() - start:.1f} s CPU)")
    if args.plans and "gaitgym/PelvisSwingAssist-v0" in (args.env or ALL_ENV_IDS):
        start = time.time()
        _solve_swing_plans()
        print(f"gaitgym/PelvisSwingAssist-v0: the optimization baselines' swing plans solved and cached ({time.time() - start:.0f} s)")
    return 0


def _solve_swing_plans() -> None:
    """The pelvis optimization baselines' plans at the nominal swing duration and at those its suite
    draws, solved once into the on-disk cache (``gaitgym.policies.swing_optimization``) so that no
    evaluation waits for SLSQP: a duration per process (its baselines one after another: those that
    share a plan find it cached), each plan written atomically under its own key."""
    import os
    from concurrent.futures import ProcessPoolExecutor

    import gymnasium as gym

    u = gym.make("gaitgym/PelvisSwingAssist-v0").unwrapped
    drawn = u.robustness_suite.get("randomize", {}).get("swing_duration", {}).get("choice", [])
    durations = list(dict.fromkeys([u.config.swing_duration, *drawn]))
    with ProcessPoolExecutor(max_workers=min(len(durations), os.cpu_count() or 1)) as pool:
        list(pool.map(_solve_swing_plans_at, durations))


def _solve_swing_plans_at(duration: float) -> None:
    import gymnasium as gym

    import gaitgym  # noqa: F401 (the envs registered in a worker process)
    from gaitgym.policies import baseline_names, make_policy

    env = gym.make("gaitgym/PelvisSwingAssist-v0", swing_duration=duration)
    for name in baseline_names("gaitgym/PelvisSwingAssist-v0"):
        if name.startswith("optimal"):
            make_policy(name, env, "gaitgym/PelvisSwingAssist-v0")
    env.close()


def _cmd_train(args) -> int:
    from gaitgym.training.train import resume, train

    if args.resume:
        _torch_threads(args.torch_threads)
        result = resume(args.resume, quiet=args.quiet, progress=not args.quiet, timesteps=args.timesteps, trust=args.trust)
        return _report(result)
    if not args.env or not args.algo:
        raise SystemExit("error: train needs --env and --algo (or --resume RUN_DIR)")
    seeds = args.seeds or [args.seed]
    if len(seeds) > 1:
        return _train_seeds(args, seeds)
    _torch_threads(args.torch_threads)
    cfg = train_config(args, seeds[0])
    return _report(train(cfg, root=args.runs, quiet=args.quiet, progress=not args.quiet))


def train_config(args, seed: int):
    """The :class:`~gaitgym.training.run_config.RunConfig` a parsed ``gaitgym train`` command
    trains with ``seed`` (what a model card's command stands for)."""
    from gaitgym.training.run_config import resolve

    return resolve(
        args.env,
        args.algo,
        seed=seed,
        timesteps=args.timesteps,
        n_envs=args.n_envs,
        vec_env=args.vec_env,
        env_kwargs=parse_env_kwargs(args.env_kwargs),
        device=args.device,
        hyperparams=args.hyperparams,
        residual=args.residual,
        residual_scale=args.residual_scale,
        frame_stack=args.frame_stack,
        past_action=args.past_action,
        **_settings(args),
    )


def _settings(args) -> dict:
    keys = ("eval_freq", "n_eval_episodes", "checkpoint_freq")
    return {k: getattr(args, k) for k in keys if getattr(args, k, None) is not None}


def _torch_threads(n):
    if n:
        import torch

        torch.set_num_threads(n)


def _report(result) -> int:
    print(f"{result.status}: {result.timesteps} steps in {result.run_dir}")
    if result.status == "completed":
        return 0
    if result.reason is not None:
        print(f"error: {result.reason}", file=sys.stderr)
        return 1
    return 128 + int(result.signal or 2)  # the shell's convention: 130 after SIGINT, 143 after SIGTERM


def _train_seeds(args, seeds) -> int:
    """One process per seed, at most one per core at a time; each writes its own run directory.

    SIGINT or SIGTERM to this process is passed on to the running children (each saves a
    checkpoint and exits); seeds not yet started are not started.  The children run in their own
    process group, and on Linux get SIGTERM if this process dies (even by ``kill -9``)."""
    import os
    import signal
    import subprocess
    import time

    base = _strip_option(args.argv, "--seeds")
    running, failures, pending, stop = [], 0, list(seeds), []
    parallel = max(1, min(len(seeds), os.cpu_count() or 1))

    def forward(signum, frame):
        stop.append(signum)
        for proc in running:
            if proc.poll() is None:
                proc.send_signal(signal.SIGINT if signum == signal.SIGINT else signal.SIGTERM)

    previous = {s: signal.signal(s, forward) for s in (signal.SIGINT, signal.SIGTERM)}
    try:
        while (pending and not stop) or running:
            while pending and not stop and len(running) < parallel:
                seed = pending.pop(0)
                cmd = [sys.executable, "-m", "gaitgym.training.cli", *base, "--seed", str(seed), "--quiet", "--torch-threads", "1"]
                running.append(subprocess.Popen(cmd, start_new_session=True, preexec_fn=_die_with_parent))
            time.sleep(0.2)
            for proc in [p for p in running if p.poll() is not None]:
                running.remove(proc)
                failures += proc.returncode != 0
    finally:
        for s, handler in previous.items():
            signal.signal(s, handler)
    if stop:
        return 128 + int(stop[0])
    return 1 if failures else 0


def _die_with_parent() -> None:
    """In a child: ask Linux to send SIGTERM when the parent dies (prctl PR_SET_PDEATHSIG)."""
    import ctypes
    import signal

    try:
        ctypes.CDLL(None, use_errno=True).prctl(1, signal.SIGTERM)  # 1 = PR_SET_PDEATHSIG
    except (OSError, AttributeError):
        pass


def _strip_option(argv, option):
    """argv without ``option`` and its values (up to the next ``--flag``)."""
    out, skipping = [], False
    for a in argv:
        if a == option:
            skipping = True
            continue
        if skipping and a.startswith("--"):
            skipping = False
        if not skipping:
            out.append(a)
    return out


def _storage_url(given: str | None) -> str | None:
    """``--storage`` or ``$GAITGYM_SWEEP_STORAGE``; a password on the command line is refused (it
    would show in ``ps`` and the shell history): libpq reads ``PGPASSWORD`` or ``~/.pgpass``."""
    import os

    if given is None:
        return os.environ.get("GAITGYM_SWEEP_STORAGE") or None
    from sqlalchemy.engine import make_url
    from sqlalchemy.exc import ArgumentError

    try:
        url = make_url(given)
    except ArgumentError as exc:
        raise ValueError(f"--storage {given!r} is not a database URL: {exc}") from None
    if url.password is not None:
        raise ValueError(
            "--storage must not contain a password (it would be visible to other users and kept in shell history): "
            "put it in PGPASSWORD or ~/.pgpass, or pass the whole URL in GAITGYM_SWEEP_STORAGE"
        )
    return given


def _cmd_sweep(args) -> int:
    from gaitgym.training.sweep import sweep

    study = sweep(
        args.env,
        args.algo,
        args.trials,
        storage=_storage_url(args.storage),
        heartbeat=args.heartbeat,
        study_name=args.study_name,
        timesteps=args.timesteps,
        root=args.runs,
        seed=args.seed,
        space=args.space,
        hyperparams=args.hyperparams,
        env_kwargs=parse_env_kwargs(args.env_kwargs),
        **_settings(args),
    )
    done = [t for t in study.trials if t.value is not None]
    print(f"study {study.study_name}: {len(study.trials)} trials ({len(done)} completed)")
    if done:
        print(f"best value {study.best_value:.4g} with {study.best_params}")
    return 0


def _cmd_tune(args) -> int:
    """Tune a baseline's gains on tuning seeds under the safety and matched-speed rules (training/tune.py)."""
    import shlex

    from gaitgym.training.tune import tune

    with _progress(args.trials, f"{_env_name(args.env)} {args.policy}", "trial") as bar:

        def advance(row):
            bar.set_postfix_str(f"trial {row['number']}", refresh=False)
            bar.update()

        record = tune(args.env, args.policy, args.trials, args.seeds, args.episodes, args.min_speed, args.match_speed, args.seed,
                      Path(args.out), args.trust, "gaitgym " + shlex.join(args.argv), advance)  # fmt: skip
    o, b = record["objective"], record["budget"]
    print(f"{record['baseline']} on {record['env_id']}: {o['metric']} {o['defaults']:.4g} (defaults) -> {o['best']:.4g} {o['unit']} "
          f"(tuning seeds {o['tuning_seeds']}); {b['trials']} trials, {b['episodes']} episodes, {b['env_steps']} env steps, "
          f"{b['wall_clock_s']:.0f} s")  # fmt: skip
    print("params: " + ", ".join(f"{k}={v:.4g}" for k, v in record["params"].items()))
    print(f"record: {record['path']} (a policy spec: gaitgym compare --policies {record['path']})")
    return 0


def _run_model(text: str):
    from gaitgym.training.aggregate import model_choice

    try:
        return model_choice(text)
    except ValueError as exc:
        raise argparse.ArgumentTypeError(str(exc)) from None


def _cmd_aggregate(args) -> int:
    """Score several training runs of one recipe and aggregate them (training/aggregate.py)."""
    from gaitgym.training.aggregate import aggregate, markdown

    summary = aggregate(args.env, args.runs, args.seeds, args.episodes, args.model, args.reference, Path(args.out), args.trust)
    _show(markdown(summary))
    print(f"written under {Path(args.out) / _env_name(args.env)}/ (aggregate.md, plots/performance_profile.png)")
    return 0


def _cmd_hyperparams(args) -> int:
    """Where the installed hyperparameter YAMLs are (or one of them, printed)."""
    from gaitgym.training.run_config import HYPERPARAMS_DIR, hyperparams_path

    if args.algo is None:
        print(HYPERPARAMS_DIR if args.path else "\n".join(str(p) for p in sorted(HYPERPARAMS_DIR.glob("*.yml"))))
        return 0
    path = hyperparams_path(args.algo)
    print(path if args.path else path.read_text(), end="\n" if args.path else "")
    return 0


def _add_train_settings(p):
    p.add_argument("--timesteps", type=positive_int, help="total environment steps (default: from the hyperparameter YAML)")
    p.add_argument("--eval-freq", type=positive_int, help="environment steps between evaluations")
    p.add_argument("--n-eval-episodes", type=positive_int, help="episodes per evaluation")
    p.add_argument("--env-kwargs", nargs="*", metavar="K=V", help="env config overrides")
    p.add_argument("--runs", default="runs", help="root folder of run directories (default runs/)")


def _cmd_limit_cycle(args) -> int:
    """Period-1 limit cycles of the compass-gait presets: fixed point, eigenvalues, stability;
    with ``--continuation`` both passive gaits followed over the slope."""
    import numpy as np

    from gaitgym.envs.biped.compass import FLAT_HIP, PASSIVE_SLOPE, HipSwing
    from gaitgym.envs.biped.limit_cycle import FLAT_HIPSWING, continuation, find_limit_cycle, passive_slope_cycles, stability_boundary

    rows = []
    if args.model in ("passive_slope", "both"):
        long, short = passive_slope_cycles(args.gamma)
        rows += [("passive slope, long period", long, "zero torque"), ("passive slope, short period", short, "zero torque")]
    if args.model in ("flat_hip", "both"):
        law = HipSwing(args.P, args.D, args.q3ref) if args.P is not None else FLAT_HIPSWING
        rows.append(
            ("flat, hip motor", find_limit_cycle(FLAT_HIP, (0.203, 0.275, 0.208), law), f"Hipswing P={law.P} D={law.D} q3ref={law.q3ref}")
        )
    columns = ["walker", "control", "theta* (rad)", "theta1'*", "theta2'*", "eigenvalues", "max abs", "stable", "step length (l)"]
    print("| " + " | ".join(columns + ["step period (sqrt(l/g))"]) + " |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for name, c, law in rows:
        eig = ", ".join(f"{e.real:.4f}{e.imag:+.4f}i" if abs(e.imag) > 1e-12 else f"{e.real:.4f}" for e in c.eigenvalues)
        print(f"| {name} | {law} | {c.z[0]:.5f} | {c.z[1]:.5f} | {c.z[2]:.5f} | {eig} | {max(abs(c.eigenvalues)):.4f} | "
              f"{'yes' if c.stable else 'no'} | {c.step_length:.4f} | {c.step_period:.4f} |")  # fmt: skip
    if args.continuation and args.model in ("passive_slope", "both"):
        gammas = np.round(np.arange(args.gamma, args.gamma_max + 1e-12, args.gamma_step), 6)
        branches = {name: continuation(PASSIVE_SLOPE, c.z, gammas) for name, c in (("long", long), ("short", short))}
        print("\n| slope (rad) | long period: theta* | max abs eigenvalue | stable | short period: theta* | max abs eigenvalue | stable |")
        print("|---|---|---|---|---|---|---|")
        for k, gamma in enumerate(gammas):
            cells = []
            for name in ("long", "short"):
                branch = branches[name]
                if k < len(branch):
                    c = branch[k][1]
                    cells += [f"{c.z[0]:.5f}", f"{max(abs(c.eigenvalues)):.4f}", "yes" if c.stable else "no"]
                else:
                    cells += ["(none)", "", ""]
            print(f"| {gamma:.4f} | " + " | ".join(cells) + " |")
        boundary = stability_boundary(branches["long"])
        print(f"\nlong-period gait: loses stability at gamma = {boundary:.4f}" if boundary else "\nlong-period gait: stable over the range")
        ends = {name: gammas[len(b) - 1] if b else None for name, b in branches.items()}
        meet = [g for (g, a), (_, b) in zip(branches["long"], branches["short"]) if np.allclose(a.z, b.z, atol=1e-4)]
        print(
            f"branches meet at gamma = {meet[0]:.4f}"
            if meet
            else f"branches do not meet up to gamma = {min(e for e in ends.values() if e is not None):.4f}"
        )
    return 0


def _add_eval_args(p, multi: bool):
    p.add_argument("--env", required=True, type=env_id_arg, help="registered env id, e.g. gaitgym/BionicAnkle-v0")
    if multi:
        p.add_argument("--policies", nargs="+", help="baseline names, run dirs or model .zip files (default: all baselines)")
    else:
        p.add_argument("--policy", required=True, help="baseline name, 'pretrained', run dir or model .zip")
    p.add_argument("--seeds", nargs="+", type=seed_int, default=list(range(20)), help="evaluation seeds (non-negative; the default "
                   "0 ... 19 gives the 20 episodes an interval needs to hold its coverage)")  # fmt: skip
    p.add_argument("--episodes", type=positive_int, default=1, help="episodes per seed")
    p.add_argument("--env-kwargs", nargs="*", metavar="K=V", help="env config overrides")
    p.add_argument("--out", default="results", help="output folder")
    p.add_argument("--no-plots", action="store_true", help="skip PNG plots")
    _add_trust(p)


def _add_trust(p):
    p.add_argument(
        "--trust",
        action="store_true",
        help="also load files that can only be unpickled (a foreign SB3 zip, vecnormalize.pkl, an old replay buffer): "
        "unpickling runs any code a file holds, so only for files you trust",
    )


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="gaitgym", description=__doc__, formatter_class=_Help)
    parser.add_argument("--version", action="version", version=f"gaitgym {_version()}")
    sub = parser.add_subparsers(dest="command", required=True)
    p = sub.add_parser("list", help="registered env ids and their policies")
    p.set_defaults(func=_cmd_list)
    p = sub.add_parser("eval", help="evaluate one policy")
    _add_eval_args(p, multi=False)
    p.add_argument("--video", type=Path, metavar="FILE", help="also render the first episode to FILE (.mp4 or .gif), headless")
    p.add_argument("--default-settings", action="store_true", help="score an rl-baselines3-zoo run in the env's defaults (and "
                   "--env-kwargs), not in the env settings of its args.yml / config.yml (which rl-zoo's enjoy applies)")  # fmt: skip
    p.set_defaults(func=_cmd_eval)
    p = sub.add_parser("compare", help="compare policies on the same seeds (Markdown + CSV + PNG)")
    _add_eval_args(p, multi=True)
    p.add_argument("--vary", nargs="+", metavar="FIELD=V1,V2", help="score under mismatch: FIELD drawn at each value (controllers "
                   "read the nominal model); one table per value and the primary metric against it")  # fmt: skip
    p.add_argument("--randomize", nargs="+", metavar="FIELD=LOW:HIGH", help="score over episodes with FIELD drawn uniformly")
    p.add_argument("--suite", action="store_true", help="the env's own robustness suite (its variations and ranges)")
    p.add_argument("--draws", type=positive_int, default=RANDOMIZED_EPISODES,
                   help="episodes of a randomized condition (--randomize, --suite): the seeds and the next ones up to this many; "
                   "fewer give no interval")  # fmt: skip
    p.set_defaults(func=_cmd_compare)
    p = sub.add_parser("train", help="train an SB3 agent (run directory under runs/)")
    p.add_argument("--env", type=env_id_arg, help="registered env id")
    p.add_argument("--algo", choices=list(ALGORITHMS), help="ppo_lstm: sb3-contrib's RecurrentPPO (MlpLstmPolicy)")
    p.add_argument("--seed", type=seed_int, default=0, help="training seed")
    p.add_argument("--seeds", nargs="+", type=seed_int, help="several seeds, in parallel processes up to the core count")
    p.add_argument("--n-envs", type=positive_int, help="parallel envs (default: from the YAML)")
    p.add_argument("--vec-env", choices=["dummy", "subproc", "batch"], help="vector env: dummy (default), subproc, batch (mujoco.batch)")
    p.add_argument("--device", default=None, help="torch device (default cpu)")
    p.add_argument("--hyperparams", type=Path, help="YAML file to read instead of training/hyperparams/<algo>.yml")
    p.add_argument("--checkpoint-freq", type=positive_int, help="environment steps between checkpoints")
    p.add_argument("--residual", metavar="BASELINE", help="learn a correction to this baseline's actions (a residual policy)")
    p.add_argument("--residual-scale", type=float, help="share of the action range a residual correction spans (default 0.2)")
    p.add_argument("--frame-stack", type=positive_int, help="the policy sees its last K observations (default: from the YAML, else 1)")
    p.add_argument(
        "--past-action",
        action=argparse.BooleanOptionalAction,
        default=None,
        help="each observation carries the action taken before it (default: from the YAML)",
    )
    p.add_argument("--resume", type=Path, metavar="RUN_DIR", help="continue a run from its latest checkpoint")
    _add_trust(p)
    p.add_argument("--quiet", action="store_true", help="no progress bar or console logging")
    p.add_argument("--torch-threads", type=positive_int, help="torch intra-op threads")
    _add_train_settings(p)
    p.set_defaults(func=_cmd_train)
    p = sub.add_parser("sweep", help="Optuna hyperparameter sweep (SQLite under runs/ or --storage)")
    p.add_argument("--env", required=True, type=env_id_arg, help="registered env id")
    p.add_argument("--algo", required=True, choices=list(ALGORITHMS))
    p.add_argument("--trials", type=positive_int, default=10, help="trials this process runs")
    p.add_argument(
        "--storage",
        help="Optuna storage URL, e.g. postgresql://user@host/db, password in PGPASSWORD or ~/.pgpass "
        "(default: $GAITGYM_SWEEP_STORAGE, else SQLite in runs/sweeps/)",
    )
    p.add_argument(
        "--heartbeat",
        type=positive_int,
        default=60,
        help="whole seconds between a worker's heartbeats; a trial whose worker missed two is failed and retried (default 60)",
    )
    p.add_argument("--study-name", help="study to create or join (default <EnvName>__<algo>)")
    p.add_argument("--space", type=Path, help="search-space YAML (default training/hyperparams/sweep.yml)")
    p.add_argument("--hyperparams", type=Path, help="YAML file to read instead of training/hyperparams/<algo>.yml")
    p.add_argument("--seed", type=seed_int, default=0, help="training seed")
    _add_train_settings(p)
    p.set_defaults(func=_cmd_sweep)
    p = sub.add_parser("tune", help="tune a baseline's gains (Optuna) on tuning seeds, under the safety and matched-speed rules")
    p.add_argument("--env", required=True, type=env_id_arg, help="registered env id")
    p.add_argument("--policy", required=True, help="the baseline to tune (one with tunable parameters)")
    p.add_argument("--trials", type=positive_int, default=60, help="trials (the defaults are the first)")
    p.add_argument("--seeds", nargs="+", type=seed_int, default=[1000, 1001, 1002, 1003, 1004],
                   help="tuning seeds (keep them apart from the evaluation seeds 0-19)")  # fmt: skip
    p.add_argument("--episodes", type=positive_int, default=1, help="episodes per seed and trial")
    p.add_argument("--min-speed", type=positive_float, help="walkers: the slowest mean speed a trial may walk at")
    p.add_argument("--match-speed", metavar="POLICY", help="walkers: the speed floor is this policy's mean speed on the tuning seeds")
    p.add_argument("--seed", type=seed_int, default=0, help="the sampler's seed")
    p.add_argument("--out", default="results", help="output folder (the record: <out>/<EnvName>/tuned/<policy>.yaml)")
    _add_trust(p)
    p.set_defaults(func=_cmd_tune)
    p = sub.add_parser("aggregate", help="several training runs of one recipe: every run, IQM with bootstrap intervals, a profile")
    p.add_argument("--env", required=True, type=env_id_arg, help="registered env id")
    p.add_argument("--runs", required=True, nargs="+", type=Path, help="run directories (one recipe, several training seeds)")
    p.add_argument("--model", type=_run_model, default="final", help="which model of each run: final, best, or a checkpoint's step count")
    p.add_argument("--reference", help="the baseline scores are normalized by (default: the best competing one on the same seeds)")
    p.add_argument("--seeds", nargs="+", type=seed_int, default=list(range(20)), help="evaluation seeds")
    p.add_argument("--episodes", type=positive_int, default=1, help="episodes per seed")
    p.add_argument("--out", default="results", help="output folder")
    _add_trust(p)
    p.set_defaults(func=_cmd_aggregate)
    p = sub.add_parser("limit-cycle", help="compass-gait limit cycles: fixed points and stability (table)")
    p.add_argument("--model", choices=["passive_slope", "flat_hip", "both"], default="both")
    p.add_argument("--gamma", type=finite_float, default=0.009, help="slope of the passive walker (rad)")
    p.add_argument("--P", type=finite_float, help="Hipswing stiffness (default: gaitgym's stable choice)")
    p.add_argument("--D", type=finite_float, default=0.1, help="Hipswing damping")
    p.add_argument("--q3ref", type=finite_float, default=0.4, help="Hipswing reference inter-leg angle (rad)")
    p.add_argument("--continuation", action="store_true", help="follow both passive gaits over the slope (about a minute)")
    p.add_argument("--gamma-max", type=finite_float, default=0.02, help="continuation: the largest slope (rad)")
    p.add_argument("--gamma-step", type=positive_float, default=0.001, help="continuation: the slope step (rad)")
    p.set_defaults(func=_cmd_limit_cycle)
    p = sub.add_parser("export", help="write a learned policy (normalization, history, residual composition) to ONNX")
    p.add_argument("--env", required=True, type=env_id_arg, help="registered env id")
    p.add_argument("--policy", required=True, help="'pretrained', a run dir or a model .zip")
    p.add_argument("--out", required=True, type=Path, help="the .onnx file to write")
    p.add_argument("--env-kwargs", nargs="*", metavar="K=V", help="env settings the policy's interface needs (as for eval)")
    p.add_argument("--trust", action="store_true", help="allow loading files that can only be unpickled (runs their code)")
    p.set_defaults(func=_cmd_export)
    p = sub.add_parser("hyperparams", help="the installed hyperparameter YAMLs (paths or contents)")
    p.add_argument("algo", nargs="?", choices=[*ALGORITHMS, "sweep"], help="one file (default: list them)")
    p.add_argument("--path", action="store_true", help="print the path only (the folder if no algo is given)")
    p.set_defaults(func=_cmd_hyperparams)
    p = sub.add_parser("compile", help="compile and cache the envs' kernels now (else a first run compiles them, a few s per env)")
    p.add_argument("--env", nargs="+", type=env_id_arg, help="env ids (default: all)")
    p.add_argument("--single", action="store_true", help="only the single envs' kernels, not the batched envs'")
    p.add_argument("--no-plans", dest="plans", action="store_false",
                   help="do not solve the pelvis optimization baselines' swing plans into their cache (a few minutes of CPU)")  # fmt: skip
    p.set_defaults(func=_cmd_compile)
    p = sub.add_parser("demo", help="compare baselines (and shipped policies) on every env, nominal and on its robustness suite")
    p.add_argument("--seeds", nargs="+", type=seed_int, default=list(range(10)),
                   help="evaluation seeds (non-negative; 10, the fewest episodes that get an interval)")  # fmt: skip
    p.add_argument("--episodes", type=positive_int, default=1, help="episodes per seed")
    p.add_argument("--draws", type=positive_int, default=10, help="episodes of each randomized condition (fewer than "
                   f"{RANDOMIZED_EPISODES} give its mean but no interval: gaitgym compare --suite scores {RANDOMIZED_EPISODES})")
    p.add_argument("--no-robustness", action="store_true", help="skip the robustness suites")
    p.add_argument("--env", nargs="+", type=env_id_arg, help="these envs only (default: every registered gaitgym env)")
    p.add_argument("--out", default="results", help="output folder")
    p.set_defaults(func=_cmd_demo)
    for command in sub.choices.values():  # every subcommand's help shows its defaults
        command.formatter_class = _Help
    return parser


def _no_log_file() -> None:
    """MuJoCo prints its warnings and also appends them to ``MUJOCO_LOG.TXT`` in the working
    directory: a command shows them (and flags a diverged episode in ``info``) but leaves no stray
    file where it was run.  (A library user's process keeps MuJoCo's own setting.)"""
    import mujoco

    if hasattr(mujoco, "MjLogConfig"):
        config = mujoco.MjLogConfig.get()
        config.logto_file = False
        config.set()


def main(argv=None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    args = build_parser().parse_args(argv)
    args.argv = argv
    _no_log_file()
    try:
        return args.func(args)
    except (ValueError, FileNotFoundError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    except ImportError as exc:  # an optional extra that is not installed: which one to install
        from gaitgym.extras import MissingExtra, missing_extra

        message = str(exc) if isinstance(exc, MissingExtra) else missing_extra(exc)
        if message is None:
            raise
        print(f"error: {message}", file=sys.stderr)
        return 2
    except OSError as exc:  # a full disk, a folder it may not write: the file and what went wrong, no traceback
        print(f"error: {exc.strerror or exc}: {exc.filename or ''}".rstrip(": "), file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
