"""Train one BenchMARL experiment on matsmi and write a policy ``matsmi evaluate`` scores.

    pip install -e .[benchmarl]
    python examples/benchmarl_train.py --algorithm mappo --target-speed 1 --frames 300000 \\
        --seed 0 --out runs/benchmarl-mappo-1
    matsmi evaluate --policy runs/benchmarl-mappo-1 --target-speed 1 --episodes 1000 --seed 0

The world is stepped as one batched TorchRL env (:func:`matsmi.make_torchrl_env`) through the
BenchMARL task of :mod:`matsmi.envs.benchmarl_task`, which also lists the hyperparameters
(BenchMARL's defaults, with matsmi's network width, discount and reward scale, and matsmi's
MADDPG settings for the off-policy algorithms). ``--out`` receives ``policy.pt`` (the
deterministic actor as plain tensors, :mod:`matsmi.policies.mlp`) and ``benchmarl/`` (BenchMARL's
own experiment folder with its CSV logs).
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

from matsmi.config import parse_override
from matsmi.envs.benchmarl_task import ALGORITHMS, train
from matsmi.errors import ConfigError


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--algorithm", required=True, choices=ALGORITHMS)
    parser.add_argument("--target-speed", type=float, required=True, help="m/s")
    parser.add_argument("--frames", type=int, required=True, help="env-steps to train on")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--out", type=Path, default=None, help="default runs/benchmarl-ALGO-Vmps")
    parser.add_argument("--num-envs", type=int, default=32, help="environments stepped together")
    parser.add_argument("--scenario", default="paper", help="preset name or YAML file")
    parser.add_argument(
        "--algorithm-set",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="override a field of BenchMARL's algorithm config (value read as YAML), e.g. "
        "share_param_critic=false; repeatable",
    )
    parser.add_argument(
        "--target-actor",
        action="store_true",
        help="maddpg only: a target actor in the TD target, as the original MADDPG and matsmi "
        "have (BenchMARL's loss has none by default)",
    )
    args = parser.parse_args(argv)
    out = args.out or Path(f"runs/benchmarl-{args.algorithm}-{args.target_speed:g}mps")
    started = time.perf_counter()
    try:
        overrides = dict(parse_override(text) for text in args.algorithm_set)
        path = train(
            args.algorithm,
            args.target_speed,
            args.frames,
            out,
            seed=args.seed,
            num_envs=args.num_envs,
            scenario=args.scenario,
            algorithm_set=overrides,
            target_actor=args.target_actor,
        )
    except ConfigError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    print(f"wrote {path} ({time.perf_counter() - started:.0f} s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
