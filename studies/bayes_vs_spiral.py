"""Where the Bayesian planner loses to the spiral: success by how close the target starts to
the edge of D, on the same paired episodes.

    python -m studies.bayes_vs_spiral [--episodes 500] [--out docs/results/bayes-vs-spiral/bayes_vs_spiral.json]

Every failure in this world is a target that drifts out of D unfound (docs/results.md), so the
mass that matters most is near the edge. The spiral's first lap runs along the outside of each
AUV's quadrant, i.e. along D's whole boundary, within about 45 steps; a planner that looks
10 steps ahead has no reason to lay out such a lap. This study splits the episodes by the
target's start distance to D's edge and compares the planners' success rates in each band.
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

import numpy as np

from matsmi.config import load_scenario
from matsmi.files import atomic_write_text, check_output_file
from matsmi.policies.registry import make_policy
from matsmi.policies.rollout import run_episodes
from matsmi.sim.world import World

BANDS_KM = (0.0, 1.0, 2.0, 4.0, 10.0)
POLICIES = ("spiral", "bayes", "random")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--episodes", type=int, default=500)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--speeds", type=float, nargs="+", default=[1.0, 2.0])
    parser.add_argument("--scenario", default="paper", help="scenario preset (tests: tiny)")
    parser.add_argument(
        "--out", type=Path, default=Path("docs/results/bayes-vs-spiral/bayes_vs_spiral.json")
    )
    args = parser.parse_args()
    check_output_file(args.out)
    report: dict = {"episodes": args.episodes, "seed": args.seed, "bands_km": BANDS_KM}
    for speed in args.speeds:
        config = load_scenario(args.scenario, target_speed=speed)
        area_m = config.env.area_m
        rows = {}
        for name in POLICIES:
            started = time.perf_counter()
            world = World(config, num_envs=min(args.episodes, 500), seed=args.seed)
            policy = make_policy(name, config, world.num_envs, args.seed)
            records = run_episodes(world, policy, args.episodes, args.seed)
            start = records.target_start_m  # [E, 2]
            edge_km = np.minimum(start, area_m - start).min(axis=1) / 1000.0  # [E]
            band = np.digitize(edge_km, BANDS_KM[1:-1])  # [E] band index
            rows[name] = {
                "assr": float(records.found.mean()),
                "episodes_per_band": np.bincount(band, minlength=len(BANDS_KM) - 1).tolist(),
                "assr_per_band": [
                    float(records.found[band == k].mean()) if (band == k).any() else None
                    for k in range(len(BANDS_KM) - 1)
                ],
                "found_by_step_50": float((records.found & (records.search_time <= 50)).mean()),
            }  # no wall-clock in the file: it comes out bit for bit the same on every run
            print(speed, name, rows[name], f"{time.perf_counter() - started:.1f} s", flush=True)
        report[f"{speed:g}"] = rows
    args.out.parent.mkdir(parents=True, exist_ok=True)
    atomic_write_text(args.out, json.dumps(report, indent=1))
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
