"""The ``gaitgym`` command line: list, eval, compare, demo (and training commands).

Examples::

    gaitgym list
    gaitgym eval --env gaitgym/BionicAnkle-v0 --policy smc
    gaitgym compare --env gaitgym/BionicAnkle-v0 --seeds 0 1 2
    gaitgym demo
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import yaml

__all__ = ["main", "parse_env_kwargs"]


def parse_env_kwargs(items) -> dict:
    """``k=v`` pairs (values parsed as YAML; dotted keys nest: ``reward_weights.effort=-0.2``)."""
    out: dict = {}
    for item in items or ():
        if "=" not in item:
            raise SystemExit(f"error: env kwarg {item!r} must look like name=value")
        key, raw = item.split("=", 1)
        value = yaml.safe_load(raw)
        node = out
        *parents, leaf = key.strip().split(".")
        for p in parents:
            node = node.setdefault(p, {})
        node[leaf] = value
    return out


def _env_name(env_id: str) -> str:
    return env_id.split("/")[-1]


def _compare(env_id: str, policies, seeds, episodes, env_kwargs, out: Path, plots: bool, stem: str) -> str:
    import gymnasium as gym

    from training.evaluate import evaluate, summarize, write_csv, write_markdown

    results = evaluate(env_id, policies, seeds, episodes, env_kwargs, record=plots)
    env = gym.make(env_id, **env_kwargs)
    units = {m.name: m.unit for m in env.unwrapped.episode_metrics}
    units.update({"return": "1", "steps": "1", "unstable": "1"})
    rows = summarize(results, units)
    folder = out / _env_name(env_id)
    text = write_markdown(folder / f"{stem}.md", env_id, rows, seeds, episodes, env_kwargs)
    write_csv(folder / f"{stem}.csv", rows)
    if plots:
        from training.plots import plot_trace

        for r in results:
            if r.trace is not None:
                plot_trace(env, r.trace, f"{env_id}: {r.policy} (seed {r.seed})", folder / "plots" / f"{r.policy}.png")
    env.close()
    return text


def _cmd_list(args) -> int:
    from envs import ALL_ENV_IDS
    from policies import baseline_names, pretrained_path

    for env_id in ALL_ENV_IDS:
        extra = " + pretrained" if pretrained_path(env_id) else ""
        print(f"{env_id}: baselines {', '.join(baseline_names(env_id))}{extra}")
    return 0


def _cmd_eval(args) -> int:
    text = _compare(args.env, [args.policy], args.seeds, args.episodes, parse_env_kwargs(args.env_kwargs),
                    Path(args.out), not args.no_plots, f"eval_{Path(args.policy).stem}")  # fmt: skip
    print(text)
    return 0


def _cmd_compare(args) -> int:
    from policies import baseline_names, pretrained_path

    policies = args.policies or baseline_names(args.env) + (["pretrained"] if pretrained_path(args.env) else [])
    if not policies:
        raise SystemExit(f"error: no baselines are registered for {args.env}; pass --policies")
    text = _compare(args.env, policies, args.seeds, args.episodes, parse_env_kwargs(args.env_kwargs),
                    Path(args.out), not args.no_plots, "compare")  # fmt: skip
    print(text)
    print(f"written under {Path(args.out) / _env_name(args.env)}/")
    return 0


def _cmd_demo(args) -> int:
    """Compare every registered env's baselines (and shipped trained policies) on default settings."""
    from envs import ALL_ENV_IDS
    from policies import baseline_names, pretrained_path

    for env_id in ALL_ENV_IDS:
        policies = baseline_names(env_id) + (["pretrained"] if pretrained_path(env_id) else [])
        print(_compare(env_id, policies, args.seeds, args.episodes, {}, Path(args.out), True, "compare"))
    print(f"tables and plots written under {args.out}/")
    return 0


def _add_eval_args(p, multi: bool):
    p.add_argument("--env", required=True, help="registered env id, e.g. gaitgym/BionicAnkle-v0")
    if multi:
        p.add_argument("--policies", nargs="+", help="baseline names, run dirs or model .zip files (default: all baselines)")
    else:
        p.add_argument("--policy", required=True, help="baseline name, 'pretrained', run dir or model .zip")
    p.add_argument("--seeds", nargs="+", type=int, default=[0, 1, 2], help="evaluation seeds")
    p.add_argument("--episodes", type=int, default=1, help="episodes per seed")
    p.add_argument("--env-kwargs", nargs="*", metavar="K=V", help="env config overrides")
    p.add_argument("--out", default="results", help="output folder (default results/)")
    p.add_argument("--no-plots", action="store_true", help="skip PNG plots")


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="gaitgym", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="command", required=True)
    p = sub.add_parser("list", help="registered env ids and their policies")
    p.set_defaults(func=_cmd_list)
    p = sub.add_parser("eval", help="evaluate one policy")
    _add_eval_args(p, multi=False)
    p.set_defaults(func=_cmd_eval)
    p = sub.add_parser("compare", help="compare policies on the same seeds (Markdown + CSV + PNG)")
    _add_eval_args(p, multi=True)
    p.set_defaults(func=_cmd_compare)
    p = sub.add_parser("demo", help="compare baselines (and shipped policies) on every env")
    p.add_argument("--seeds", nargs="+", type=int, default=[0, 1, 2])
    p.add_argument("--episodes", type=int, default=1)
    p.add_argument("--out", default="results")
    p.set_defaults(func=_cmd_demo)
    return parser


def main(argv=None) -> int:
    args = build_parser().parse_args(argv)
    try:
        return args.func(args)
    except (ValueError, FileNotFoundError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
