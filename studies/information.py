"""Headroom per world with information before detection: the open-loop plan, the closed-loop
searcher, the bounds, on the same paired episodes (docs/results/information.md).

    python -m studies.information [--worlds pinger measured-currents] [--speeds 1 2 3]
        [--episodes 1000] [--seed 7] [--ablations] [--out docs/results/information/information.json]
    python -m studies.information --cases liferaft-norway piw-new-jersey [--episodes 1000]
        [--seed 7] [--case-world pinger|measured-currents]
        [--out docs/results/information/cases-pinger.json]

For every world preset and target speed, each row flies one policy on episodes 0..E-1 of the
seed (an unseen one: the plans are made on seed 0's planning sample) and records its success
rate with a bootstrap interval and its paired difference from ``optimized``:

- ``optimized``: the best open-loop plan against the prior (what the AUVs know before they
  start);
- ``replan``: the closed-loop searcher (pinger: :mod:`matsmi.policies.planners.replan`;
  measured-currents: :mod:`matsmi.policies.planners.current_replan`);
- ``informed`` (measured-currents): the same searcher moving its particles with the true
  current: this searcher's value-of-information bound (privileged);
- ``heard-then-oracle`` (pinger, privileged): replan's open-loop start until the first ping, then the oracle's
  intercept: what a searcher that learnt everything from the first ping could reach;
- ``heard-is-found`` (pinger): the ``optimized`` plan of the same world whose sonar reaches the
  beacon's hearing range: the bound where hearing the beacon counts as finding it;
- ``oracle``: the full-information intercept (privileged).

``--cases`` plays the pinger's rows in shipped search cases instead (``matsmi case list``):
each case's own world (its drift ensemble, vehicles and window) with the pinger preset's
beacon (3 km hearing range, 10 degree bearings), one column per case. With ``--case-world
measured-currents`` it plays the measured currents there (:func:`case_with_currents`), with
three more rows: ``shifted-plan``, the plan moved with the drift the belief learns
(:mod:`matsmi.policies.planners.shifted_plan`), and its privileged variants
``shifted-plan-true-lead`` (the true displacement before the search start, the filter's after)
and ``shifted-plan-informed`` (the truth for both); and two columns per case: the error from
the end of the loss window (the case's lead) and from the search start only.

``--ablations`` adds, at the first speed, the pinger's hearing range (2 and 4 km against the
preset's 3) and its bearings (none against the preset's 10 degrees); in the measured-currents
world, the measurement noise (0.1 m/s against the preset's 0.01), the error's correlation length
(5 km against 15) and its decorrelation time (1 h against 6). The file holds no wall-clock, so a rerun reproduces it bit for bit; the
seconds each row took are printed.

    python -m studies.information tables docs/results/information/information.json

prints the page's tables from the file.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np

from matsmi.config import ScenarioConfig, load_scenario
from matsmi.evaluation.evaluate import evaluate
from matsmi.evaluation.stats import bootstrap_ci, paired_difference
from matsmi.files import atomic_write_text, check_output_file

Row = tuple[str, str, Callable[[ScenarioConfig], ScenarioConfig]]
"""(label, policy, the scenario it flies in, made from the world's)."""


def _same(config: ScenarioConfig) -> ScenarioConfig:
    return config


def _heard_is_found(config: ScenarioConfig) -> ScenarioConfig:
    """The world whose sonar detects wherever the beacon is heard half the time, no beacon:
    the listening world of ``replan``'s start (its ``optimized`` plan is that start)."""
    from matsmi.policies.plans import listening_config

    return listening_config(config).replace(pinger_range_m=None, pinger_bearing_noise_deg=None)


HEARD_THEN_ORACLE = "heard-then-oracle"


class HeardThenOracle:
    """PRIVILEGED diagnostic: ``replan``'s open-loop start (the ``optimized`` plan of
    :func:`matsmi.policies.plans.listening_config`) until an AUV first hears the beacon, then
    the oracle's intercept of the true track. What a searcher that learnt everything from the
    first ping could reach: the chase the ping starts, not the hearing, then limits it."""

    name = HEARD_THEN_ORACLE
    privileged = True

    def __init__(self, world, config: ScenarioConfig, seed: int) -> None:
        from matsmi.policies.oracle import Oracle
        from matsmi.policies.plans import listening_config, optimized_policy

        self.world = world
        self.plan = optimized_policy(listening_config(config), world.num_envs, seed)
        self.oracle = Oracle(world)
        self.heard = np.zeros(world.num_envs, dtype=bool)  # [B] heard this episode

    def reset(self, mask: np.ndarray) -> None:
        self.plan.reset(mask)
        self.oracle.reset(mask)
        self.heard[np.asarray(mask, dtype=bool)] = False

    def act(self, observations: np.ndarray) -> np.ndarray:
        actions = self.plan.act(observations)
        chase = self.oracle.act(observations)
        self.heard |= self.world.heard.any(axis=1)
        actions[self.heard] = chase[self.heard]
        return actions


def heard_then_oracle(config: ScenarioConfig, episodes: int, seed: int):
    """The records of :class:`HeardThenOracle` on episodes 0..episodes-1 of ``seed``."""
    from matsmi.policies.rollout import run_episodes
    from matsmi.sim.world import World

    world = World(config, num_envs=min(episodes, 1000), seed=seed)
    return run_episodes(world, HeardThenOracle(world, config, seed), episodes, seed)


ROWS: dict[str, list[Row]] = {
    "pinger": [
        ("optimized", "optimized", _same),
        ("replan", "replan", _same),
        (HEARD_THEN_ORACLE, HEARD_THEN_ORACLE, _same),
        ("heard-is-found", "optimized", _heard_is_found),
        ("oracle", "oracle", _same),
    ],
    "measured-currents": [
        ("optimized", "optimized", _same),
        ("replan", "replan", _same),
        ("informed", "informed", _same),
        ("oracle", "oracle", _same),
    ],
}


CASES_WORLD = "pinger in the search cases"
"""The report's world name of ``--cases``: its columns are the cases."""
CASES_CURRENTS_WORLD = "measured currents in the search cases"
"""The report's world name of ``--cases --case-world measured-currents``."""

CASE_CURRENTS: dict[str, dict] = {
    "piw-new-jersey": {},
    "liferaft-norway": {"current_error_std_mps": 0.1, "current_error_length_m": 10_000.0},
}
"""Per shipped case, the error settings beside the measured-currents preset's (noise 1 cm/s,
decorrelation 6 h). New Jersey's forecast is the MARACOOS map, whose own error maps and 15 km
decorrelation scale are the defaults. Norway's is the ROMS Nordic-4km daily mean, which states
no error: 0.1 m/s per component is the rms of an M2 tidal current of 0.15 m/s amplitude (the
order Gurgel et al. 2003, Global Atmos. Ocean Syst. 9, 38-64, measured off Norway), which a
daily mean leaves out; 10 km is the background-error correlation scale that worked best for
ROMS off Vesteralen, just north of the case (Sperrevik et al. 2015, Ocean Sci. 11, 237)."""


def case_with_currents(name: str) -> ScenarioConfig:
    """The world of search case ``name`` with the measured currents: its currents file is the
    forecast, each episode's truth adds an error field, the AUVs measure it (:data:`CASE_CURRENTS`)."""
    from matsmi.cases.case_file import load_case
    from matsmi.cases.scenario import case_world

    preset = load_scenario("measured-currents")
    return case_world(
        load_case(name),
        current_error=True,
        measure_currents=True,
        current_noise_mps=preset.env.current_noise_mps,
        current_error_tau_s=preset.drift.current_error_tau_s,
        **CASE_CURRENTS.get(name, {}),
    ).config


NO_LEAD = "error from the search start"
"""The column of a case whose error acts in the search window only (no lead)."""
SHIFTED = "shifted-plan"
SHIFTED_TRUE_LEAD = "shifted-plan-true-lead"
SHIFTED_INFORMED = "shifted-plan-informed"
SHIFTED_ROWS = (SHIFTED, SHIFTED_TRUE_LEAD, SHIFTED_INFORMED)


def shifted_plan(config: ScenarioConfig, episodes: int, seed: int, row: str):
    """The records of ``row`` (one of :data:`SHIFTED_ROWS`: ``shifted-plan``,
    :mod:`matsmi.policies.planners.shifted_plan`, or a privileged variant) on episodes
    0..episodes-1 of ``seed``."""
    from matsmi.policies.plans import shifted_plan_policy
    from matsmi.policies.rollout import run_episodes
    from matsmi.sim.world import World

    world = World(config, num_envs=min(episodes, 500), seed=seed)
    privileged = world if row != SHIFTED else None
    informed = row == SHIFTED_INFORMED
    policy = shifted_plan_policy(config, world.num_envs, seed, privileged, informed=informed)
    return run_episodes(world, policy, episodes, seed)


CASE_ROWS: dict[str, list[Row]] = {
    "pinger": ROWS["pinger"],
    "measured-currents": [
        ("optimized", "optimized", _same),
        ("replan", "replan", _same),
        (SHIFTED, SHIFTED, _same),
        (SHIFTED_TRUE_LEAD, SHIFTED_TRUE_LEAD, _same),
        ("informed", "informed", _same),
        (SHIFTED_INFORMED, SHIFTED_INFORMED, _same),
        ("oracle", "oracle", _same),
    ],
}


def case_with_beacon(name: str) -> ScenarioConfig:
    """The world of search case ``name`` with the pinger preset's beacon."""
    from matsmi.cases.case_file import load_case
    from matsmi.cases.scenario import case_world

    beacon = load_scenario("pinger").env
    return case_world(
        load_case(name),
        pinger_range_m=beacon.pinger_range_m,
        pinger_bearing_noise_deg=beacon.pinger_bearing_noise_deg,
    ).config


def ablations(world: str) -> list[tuple[str, dict]]:
    """(label, overrides) of the ablation variants of ``world`` (the preset itself first)."""
    if world == "pinger":
        return [
            ("preset", {}),
            ("hearing 2 km", {"pinger_range_m": 2000.0}),
            ("hearing 4 km", {"pinger_range_m": 4000.0}),
            ("no bearings", {"pinger_bearing_noise_deg": None}),
        ]
    if world == "measured-currents":
        return [
            ("preset", {}),
            ("noise 0.1 m/s", {"current_noise_mps": 0.1}),
            ("error length 5 km", {"current_error_length_m": 5000.0}),
            ("error time 1 h", {"current_error_tau_s": 3600.0}),
        ]
    return [("preset", {})]


def run_world(
    world: str, config: ScenarioConfig, episodes: int, seed: int, rows: list[Row]
) -> dict:
    """Every row of ``world`` on the same episodes: success rate, interval, paired difference."""
    found = {}
    out: dict = {}
    for label, policy, scenario in rows:
        started = time.perf_counter()
        if policy == HEARD_THEN_ORACLE:
            records, privileged = heard_then_oracle(config, episodes, seed), True
        elif policy in SHIFTED_ROWS:
            records, privileged = shifted_plan(config, episodes, seed, policy), policy != SHIFTED
        else:
            result = evaluate(policy, scenario(config), episodes=episodes, seed=seed)
            records, privileged = result.records, bool(result.summary["privileged"])
        found[label] = records.found
        low, high = bootstrap_ci(found[label])
        out[label] = {
            "policy": policy,
            "privileged": privileged,
            "assr": float(found[label].mean()),
            "ci95": [low, high],
        }
        seconds = time.perf_counter() - started
        print(f"{world} {label}: ASSR {found[label].mean():.3f} ({seconds:.1f} s)", flush=True)
    for label in out:
        out[label]["minus_optimized"] = paired_difference(found[label], found["optimized"])
    return out


def markdown(report: dict) -> str:
    """The page's tables from a report: per world, a row per policy with its success rate and
    its paired difference from ``optimized`` at every speed (or variant), in points."""
    lines = []
    for world, per_world in report["worlds"].items():
        keys = list(per_world)
        labels = list(per_world[keys[0]])
        lines += [f"**{world}** (ASSR %, and minus `optimized` in points, paired):", ""]
        lines += ["| policy | " + " | ".join(keys) + " |", "| --- |" + " --- |" * len(keys)]
        for label in labels:
            cells = []
            for key in keys:
                row = per_world[key].get(label)
                if row is None:
                    cells.append("-")
                    continue
                low, high = (100 * v for v in row["ci95"])
                diff = row["minus_optimized"]
                d_low, d_high = (100 * v for v in diff["ci95"])
                cell = f"{100 * row['assr']:.1f} [{low:.1f}, {high:.1f}]"
                if label != "optimized":
                    cell += f"; {100 * diff['mean']:+.1f} [{d_low:+.1f}, {d_high:+.1f}]"
                cells.append(cell)
            name = f"{label} (privileged)" if per_world[keys[0]][label]["privileged"] else label
            lines.append(f"| {name} | " + " | ".join(cells) + " |")
        lines.append("")
    return "\n".join(lines)


def main() -> None:
    if sys.argv[1:2] == ["tables"]:
        report = json.loads(Path(sys.argv[2]).read_text())
        print(markdown(report))
        return
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--worlds", nargs="+", default=list(ROWS), choices=list(ROWS))
    parser.add_argument("--speeds", type=float, nargs="+", default=[1.0, 2.0, 3.0])
    parser.add_argument("--episodes", type=int, default=1000)
    parser.add_argument("--seed", type=int, default=7)
    parser.add_argument("--ablations", action="store_true")
    parser.add_argument(
        "--out", type=Path, default=Path("docs/results/information/information.json")
    )
    parser.add_argument(
        "--cases", nargs="+", metavar="CASE", help="a world's rows in these search cases"
    )
    parser.add_argument(
        "--case-world",
        choices=list(CASE_ROWS),
        default="pinger",
        help="the world --cases plays (default: pinger)",
    )
    args = parser.parse_args()
    check_output_file(args.out)
    report: dict = {"episodes": args.episodes, "seed": args.seed, "worlds": {}}
    if args.cases:
        pinger = args.case_world == "pinger"
        columns = {}
        for name in args.cases:
            if pinger:
                columns[name] = case_with_beacon(name)
                continue
            columns[name] = case_with_currents(name)
            columns[f"{name}, {NO_LEAD}"] = columns[name].replace(current_error_lead_s=0.0)
        report["worlds"][CASES_WORLD if pinger else CASES_CURRENTS_WORLD] = {
            key: run_world(
                args.case_world, config, args.episodes, args.seed, CASE_ROWS[args.case_world]
            )
            for key, config in columns.items()
        }
    for world in [] if args.cases else args.worlds:
        per_world: dict = {}
        variants = ablations(world) if args.ablations else [("preset", {})]
        for speed in args.speeds:
            for label, overrides in variants:
                if label != "preset" and speed != args.speeds[0]:
                    continue
                config = load_scenario(world, target_speed=speed).replace(**overrides)
                key = f"{speed:g} m/s" if label == "preset" else f"{speed:g} m/s, {label}"
                per_world[key] = run_world(world, config, args.episodes, args.seed, ROWS[world])
        report["worlds"][world] = per_world
    args.out.parent.mkdir(parents=True, exist_ok=True)
    atomic_write_text(args.out, json.dumps(report, indent=1))
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
