"""Calibration study: which unstated quantities move our spiral toward the paper's spiral column.

    python -m studies.calibrate_spiral [--episodes 1000] [--out docs/results/calibration/calibration.json]

The paper's Table 1 spiral column is ASSR 64.5 / 61.0 / 44.5 % and AST 255.8 / 277.1 / 292.1 at
1 / 2 / 3 m/s, with spreads of about +-6 % and +-25 steps. This sweeps the quantities the paper
does not state: what the speed class measures (m/s along the path, or knots), the spiral's
track spacing and what it does when finished, its pace (full speed, or slowed to fill
max_steps: the other reading of "search completion time = maximum search time"), the time
limit, and the drift's character (real drifter windows, or the synthetic tide). Each setting
is evaluated on the same paired episode set (seed 0) and scored by its largest distance from
the paper in units of the paper's spread.
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

from matsmi.config import load_scenario
from matsmi.evaluation.paper import PAPER_TABLE1
from matsmi.files import atomic_write_text, check_output_file
from matsmi.policies.planners.spiral import Spiral
from matsmi.policies.rollout import run_episodes
from matsmi.sim.world import World

KNOT_MPS = 0.514444
PAPER = {
    v: (float(r["spiral"][0].split()[0]) / 100, float(r["spiral"][1].split()[0]))
    for v, r in PAPER_TABLE1.items()
}
SPREAD = {1.0: (0.065, 25.5), 2.0: (0.06, 28.9), 3.0: (0.055, 21.5)}

SETTINGS = {
    "paper scenario, spiral as shipped": {},
    "speed class in knots": {"speed_factor": KNOT_MPS},
    "speed class in knots, max_steps 500": {"speed_factor": KNOT_MPS, "max_steps": 500},
    "spacing 1.5 km": {"spacing_m": 1500.0},
    "spacing 3 km": {"spacing_m": 3000.0},
    "after: repeat": {"after": "repeat"},
    "spiral slowed to fill max_steps": {"duration_steps": 400},
    "speed class in knots, spiral slowed to fill max_steps": {
        "speed_factor": KNOT_MPS,
        "duration_steps": 400,
    },
    "synthetic tidal drift": {"drift": "synthetic"},
    "synthetic drift, speed in knots": {"drift": "synthetic", "speed_factor": KNOT_MPS},
    "native drifter speed (0.46 m/s median)": {"native": True},
    "speed class / 4": {"speed_factor": 0.25},
}


def run(setting: dict, speed: float, episodes: int, scenario: str = "paper") -> dict:
    overrides = {
        "target_speed": None if setting.get("native") else speed * setting.get("speed_factor", 1.0)
    }
    for key in ("max_steps", "drift"):
        if key in setting:
            overrides[key] = setting[key]
    config = load_scenario(scenario, **overrides)
    world = World(config, num_envs=min(episodes, 1000), seed=0)
    kwargs = {k: setting[k] for k in ("spacing_m", "after", "duration_steps") if k in setting}
    records = run_episodes(world, Spiral(config, world.num_envs, **kwargs), episodes, 0)
    paper_assr, paper_ast = PAPER[speed]
    s_assr, s_ast = SPREAD[speed]
    return {
        "assr": records.assr,
        "ast": records.ast,
        "left_area": float(records.left_area.mean()),
        "distance": max(
            abs(records.assr - paper_assr) / s_assr, abs(records.ast - paper_ast) / s_ast
        ),
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--episodes", type=int, default=1000)
    parser.add_argument("--scenario", default="paper", help="scenario preset (tests: tiny)")
    parser.add_argument(
        "--out", type=Path, default=Path("docs/results/calibration/calibration.json")
    )
    args = parser.parse_args()
    check_output_file(args.out)
    start = time.perf_counter()
    results = {}
    print("| setting | 1 m/s ASSR / AST | 2 m/s | 3 m/s | worst distance (paper spreads) |")
    print("| --- | --- | --- | --- | ---: |")
    for name, setting in SETTINGS.items():
        rows = {v: run(setting, v, args.episodes, args.scenario) for v in (1.0, 2.0, 3.0)}
        results[name] = {"setting": setting, "by_speed": rows}
        cells = " | ".join(f"{100 * r['assr']:.1f} % / {r['ast']:.0f}" for r in rows.values())
        worst = max(r["distance"] for r in rows.values())
        print(f"| {name} | {cells} | {worst:.1f} |")
    paper = " | ".join(f"{100 * a:.1f} % / {t:.0f}" for a, t in PAPER.values())
    print(f"| paper (Table 1) | {paper} | 0 |")
    args.out.parent.mkdir(parents=True, exist_ok=True)
    atomic_write_text(
        args.out, json.dumps({"episodes": args.episodes, "seed": 0, "results": results}, indent=1)
    )
    print(
        f"\n{args.episodes} episodes per cell, seed 0; {time.perf_counter() - start:.0f} s; wrote {args.out}"
    )


if __name__ == "__main__":
    main()
