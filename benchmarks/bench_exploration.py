"""Timing of the exploration map's hot path: ``update`` + ``features`` per step (paper §3.2.1).

Prints milliseconds per call (best of several repeats) at B = 1024 environments, N = 4 AUVs, for
the 20 x 20 and 40 x 40 grids, rays and sectors, with and without a modem range. Two clocks: wall
time, and this thread's CPU time, which other processes on a shared machine disturb far less.
Never asserted in the tests; run ``.venv/bin/python benchmarks/bench_exploration.py``.
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from matsmi.config import MapConfig
from matsmi.sim.exploration import ExplorationMap


def time_calls(fn, calls: int, repeats: int) -> tuple[float, float]:
    """Best mean (wall, thread CPU) time of ``calls`` calls over ``repeats`` repeats, in ms."""
    best_wall = best_cpu = np.inf
    for _ in range(repeats):
        wall, cpu = time.perf_counter(), time.thread_time()
        for _ in range(calls):
            fn()
        best_wall = min(best_wall, (time.perf_counter() - wall) / calls)
        best_cpu = min(best_cpu, (time.thread_time() - cpu) / calls)
    return 1e3 * best_wall, 1e3 * best_cpu


def bench(side: int, mode: str, comm_range_m: float | None, num_envs: int, calls: int) -> dict:
    """ms per update, per features and per both, on a world at step ~100 with a busy map."""
    cell_m = 1_000.0
    area_m = side * cell_m
    cfg = MapConfig(cell_m=cell_m, features=mode, comm_range_m=comm_range_m)
    m = ExplorationMap(cfg, area_m=area_m, sonar_range_m=1_000.0, num_envs=num_envs, num_agents=4)
    rng = np.random.default_rng(0)
    pos_m = rng.uniform(0, area_m, size=(num_envs, 4, 2))  # [B, N, 2]
    t = np.zeros(num_envs, dtype=np.int64)
    for _ in range(100):  # fill the map as a running search would
        t += 1
        pos_m = np.clip(pos_m + rng.normal(0, 480, size=pos_m.shape), 0, area_m)
        m.update(pos_m, t)

    def step() -> None:
        m.update(pos_m, t)
        m.features(pos_m, t)

    repeats = 11
    return {
        "update": time_calls(lambda: m.update(pos_m, t), calls, repeats),
        "features": time_calls(lambda: m.features(pos_m, t), calls, repeats),
        "both": time_calls(step, calls, repeats),
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--num-envs", type=int, default=1024)
    parser.add_argument("--calls", type=int, default=20)
    args = parser.parse_args()
    print(f"B={args.num_envs}, N=4, ms per call, wall / CPU (best of 11 x {args.calls} calls)")
    print(f"{'grid':>7} {'features':>8} {'comm':>5} {'update':>13} {'features':>13} {'both':>13}")
    for side in (20, 40):
        for mode in ("rays", "sectors"):
            for comm in (None, 5_000.0):
                r = bench(side, mode, comm, args.num_envs, args.calls)
                label = "-" if comm is None else f"{comm / 1000:g}km"
                cells = " ".join(
                    f"{r[k][0]:6.2f}/{r[k][1]:<6.2f}" for k in ("update", "features", "both")
                )
                print(f"{side:>3}x{side:<3} {mode:>8} {label:>5} {cells}")


if __name__ == "__main__":
    main()
