"""End-to-end training throughput: MAPPO / IPPO against the MADDPG (MATSMI) loop, env-steps/s.

    python benchmarks/bench_ppo.py [--rollouts 3] [--threads 1] [--device cpu] [--markdown PATH]

Each row runs matsmi's own training loop (:class:`matsmi.rl.train.Trainer`: world steps, the
algorithm's actions, transitions and updates; no files) on the paper scenario at 1 m/s with the
algorithm's training defaults, and counts env-steps (environments x world steps) per second of
wall clock, collection and updates together. MAPPO / IPPO use 1 024 environments; the MADDPG
row is the MATSMI learner at its defaults (32 environments, 0.5 updates per world step), timed
after its replay buffer passed ``learning_starts``. The belief row adds the belief reward
(K = 256 futures); the recipe row is docs/results.md's MAPPO recipe after its warm start
(belief reward, step fraction, 128 hidden units). The world alone (zero actions, 1 024
environments, map features, with and without the belief reward, and with the belief features
of ``observe_belief``) is the reference. All rows are measured in the same run, round-robin ``--repeats`` times (so a busy
spell on a shared machine hits every row); each row is its best round.
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

import numpy as np
import torch

from matsmi.bench import append_markdown_section, machine
from matsmi.config import load_scenario, make_train_config
from matsmi.rl.train import Trainer
from matsmi.sim.world import World


def _ignore(row: dict) -> None:
    """Episodes finish; the benchmark writes no metrics."""


def world_alone(scenario, num_envs: int, steps: int) -> float:
    world = World(scenario.replace(observation="matsmi"), num_envs=num_envs, seed=0)
    world.reset()
    actions = np.zeros((num_envs, world.num_agents, 2))
    start = time.perf_counter()
    for _ in range(steps):
        world.step(actions)
    return num_envs * steps / (time.perf_counter() - start)


def trainer_rate(train_values: dict, scenario, steps: int, warmup: int) -> tuple[float, float]:
    """(env-steps/s, fraction of the time spent in updates) over ``steps`` loop steps."""
    cfg = make_train_config(**train_values)
    with tempfile.TemporaryDirectory() as tmp:
        trainer = Trainer(cfg, scenario, Path(tmp))
        for _ in range(warmup):
            trainer.step(_ignore)
        in_update = 0.0
        update = trainer.algo.update

        def timed_update():
            nonlocal in_update
            t0 = time.perf_counter()
            out = update()
            in_update += time.perf_counter() - t0
            return out

        trainer.algo.update = timed_update
        start = time.perf_counter()
        for _ in range(steps):
            trainer.step(_ignore)
        wall = time.perf_counter() - start
    return cfg.num_envs * steps / wall, in_update / wall


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rollouts", type=int, default=3, help="timed PPO rollouts per row")
    parser.add_argument("--repeats", type=int, default=1)
    parser.add_argument("--threads", type=int, default=1, help="torch threads (training: 1)")
    parser.add_argument("--device", default="cpu", help="PPO device: cpu or cuda")
    parser.add_argument("--markdown", type=Path, default=None, help="append a dated section")
    args = parser.parse_args()
    torch.set_num_threads(args.threads)
    scenario = load_scenario("paper", target_speed=1.0)
    ppo = {"episodes": 10**7, "num_envs": 1024, "device": args.device}
    rollout = make_train_config(algo="mappo").rollout_steps
    steps, warmup = args.rollouts * rollout, rollout
    belief = scenario.replace(reward="belief")
    recipe = belief.replace(observe_step_fraction=True)
    maddpg = make_train_config(algo="matsmi")
    fill = -(-maddpg.learning_starts // maddpg.num_envs)  # steps until updates start
    measures = {  # label -> (envs, () -> (env-steps/s, share in updates or None))
        "world alone, matsmi obs, zero actions (reference)": (
            1024,
            lambda: (world_alone(scenario, 1024, steps), None),
        ),
        "world alone, belief reward K=256": (
            1024,
            lambda: (world_alone(belief, 1024, steps), None),
        ),
        "world alone, belief reward and belief features": (
            1024,
            lambda: (world_alone(belief.replace(observe_belief=True), 1024, steps), None),
        ),
        "MAPPO": (1024, lambda: trainer_rate({"algo": "mappo", **ppo}, scenario, steps, warmup)),
        "IPPO": (1024, lambda: trainer_rate({"algo": "ippo", **ppo}, scenario, steps, warmup)),
        "MAPPO, belief reward K=256": (
            1024,
            lambda: trainer_rate({"algo": "mappo", **ppo}, belief, steps, warmup),
        ),
        "MAPPO, the recipe (belief reward, step fraction, hidden 128)": (
            1024,
            lambda: trainer_rate({"algo": "mappo", "hidden": 128, **ppo}, recipe, steps, warmup),
        ),
        "MADDPG loop (MATSMI, defaults)": (
            maddpg.num_envs,
            lambda: trainer_rate({"algo": "matsmi", "episodes": 10**7}, scenario, 2 * fill, fill),
        ),
    }
    best: dict[str, tuple[float, float | None]] = {}
    for _ in range(args.repeats):  # round-robin: a busy spell on the machine hits every row
        for label, (_, measure) in measures.items():
            result = measure()
            if label not in best or result[0] > best[label][0]:
                best[label] = result
    mrate = best["MADDPG loop (MATSMI, defaults)"][0]
    rows = [(label, envs, *best[label]) for label, (envs, _) in measures.items()]

    table = [
        "| loop | envs | env-steps/s | share in updates | x MADDPG loop |",
        "| --- | ---: | ---: | ---: | ---: |",
    ]
    for label, envs, rate, share in rows:
        share_text = "-" if share is None else f"{share:.0%}"
        table.append(f"| {label} | {envs} | {rate:,.0f} | {share_text} | {rate / mrate:.1f} |")
    print("\n".join(table))
    if args.markdown:
        device = f" --device {args.device}" if args.device != "cpu" else ""
        append_markdown_section(
            args.markdown,
            "Training throughput, MAPPO / IPPO against MADDPG",
            f"python benchmarks/bench_ppo.py --rollouts {args.rollouts} --repeats {args.repeats} "
            f"--threads {args.threads}{device} --markdown {args.markdown}",
            f"Machine: {machine()}; torch {torch.__version__}, {args.threads} threads, PPO on "
            f"{args.device}. Paper scenario at 1 m/s; PPO rows: {steps} timed world steps "
            f"({args.rollouts} rollouts of {rollout}) after one warm-up rollout.",
            table,
            [
                "Goal: >= 30 000 env-steps/s end to end on 2 cores. Best of "
                f"{args.repeats} rounds over all rows; the machine is shared with other work, "
                "which slows some rounds by up to 2x."
            ],
        )


if __name__ == "__main__":
    main()
