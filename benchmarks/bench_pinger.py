"""Step cost of the pinger world: the paper's world with and without the beacon (docs/worlds.md),
and of the belief features (``observe_belief``, and their sectors: ``observe_belief_sectors``)
that the beacon's evidence weighs.

Prints env-steps per second of ``World.step`` under random actions, best of interleaved rounds
(every variant timed once per round, so a shared machine's slow spells hit all of them), and
each variant's ratio to the world without a beacon, on two clocks: wall time and this thread's
CPU time. Never asserted in the tests; run ``.venv/bin/python benchmarks/bench_pinger.py``.
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from matsmi import make_world

VARIANTS = {
    "no beacon (paper)": {},
    "beacon, no bearings": {"pinger_range_m": 3000.0},
    "beacon + bearings (pinger preset)": {
        "pinger_range_m": 3000.0,
        "pinger_bearing_noise_deg": 10.0,
    },
    "belief features, no beacon": {"observe_belief": True},
    "belief features weighed by the beacon": {
        "observe_belief": True,
        "pinger_range_m": 3000.0,
        "pinger_bearing_noise_deg": 10.0,
    },
    "belief features and sectors weighed by the beacon": {
        "observe_belief": True,
        "observe_belief_sectors": True,
        "pinger_range_m": 3000.0,
        "pinger_bearing_noise_deg": 10.0,
    },
}


def bench(num_envs: int, steps: int, rounds: int) -> dict[str, tuple[float, float]]:
    """Variant -> best (wall, CPU) env-steps/s over ``rounds`` rounds of ``steps`` steps."""
    worlds = {name: make_world(num_envs, seed=0, **o) for name, o in VARIANTS.items()}
    actions = np.random.default_rng(0).uniform(-1, 1, (8, num_envs, 4, 2))
    for world in worlds.values():
        world.reset(0)
        for k in range(50):  # warm-up, and a search under way
            world.step(actions[k % 8])
    best = {name: (0.0, 0.0) for name in worlds}
    for _ in range(rounds):
        for name, world in worlds.items():
            wall, cpu = time.perf_counter(), time.thread_time()
            for k in range(steps):
                world.step(actions[k % 8])
            done = steps * num_envs
            rate = (done / (time.perf_counter() - wall), done / (time.thread_time() - cpu))
            best[name] = (max(best[name][0], rate[0]), max(best[name][1], rate[1]))
    return best


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--num-envs", type=int, nargs="+", default=[1, 16, 1024])
    parser.add_argument("--env-steps", type=int, default=20_000, help="per round and variant")
    parser.add_argument("--rounds", type=int, default=10)
    args = parser.parse_args()
    print("env-steps/s, wall / thread CPU (ratio to no beacon), best of interleaved rounds")
    for b in args.num_envs:
        best = bench(b, max(1, args.env_steps // b), args.rounds)
        base = best["no beacon (paper)"]
        for name, (wall, cpu) in best.items():
            print(
                f"num_envs={b:>5} {name:<50} {wall:>10,.0f} / {cpu:>10,.0f}"
                f"   ({wall / base[0]:.3f} / {cpu / base[1]:.3f})"
            )


if __name__ == "__main__":
    main()
