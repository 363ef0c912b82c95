"""Wall-clock time to evaluate 1 000 episodes of every planner (default: the paper scenario;
``--scenario pinger`` or ``measured-currents`` times the closed-loop ``replan`` too).

    python benchmarks/bench_planners.py [--scenario paper] [--episodes 1000] [--target-speed 1]
        [--markdown PATH]

Each planner runs the same episode set (seed 0; ``optimized`` is planned, or read from the plan
cache, before its clock starts) through ``matsmi.policies.rollout``, all
episodes stepped together as one batch. Planners end episodes at different times, so the
comparison is per batch step: the reference in the same run is the world alone stepping the
same episodes with zero actions, and the ratio is a planner's time per batch step (its
``act`` plus the world's step) over the world's alone; the machine is shared, so ratios travel
better than seconds.
"""

from __future__ import annotations

import argparse
import time

from _common import Counted, Still, add_markdown_option

from matsmi.bench import machine, write_markdown_section
from matsmi.config import load_scenario
from matsmi.policies.registry import make_policy, planner_names
from matsmi.policies.rollout import run_episodes
from matsmi.sim.world import World


def timed(config, policy_name: str | None, episodes: int) -> tuple[float, float, float]:
    """(seconds, seconds per batch step, ASSR) for ``episodes`` episodes of seed 0."""
    world = World(config, num_envs=episodes, seed=0)
    e = config.env
    policy = Counted(
        Still(episodes, e.num_agents)
        if policy_name is None
        else make_policy(policy_name, config, episodes, 0)
    )
    started = time.perf_counter()
    records = run_episodes(world, policy, episodes, 0)
    seconds = time.perf_counter() - started
    return seconds, seconds / policy.calls, records.assr


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--scenario", default="paper")
    parser.add_argument("--episodes", type=int, default=1000)
    parser.add_argument("--target-speed", type=float, default=1.0)
    add_markdown_option(parser)
    args = parser.parse_args()
    config = load_scenario(args.scenario, target_speed=args.target_speed)
    seconds, reference, _ = timed(config, None, args.episodes)
    rows = [("world alone (zero actions)", seconds, reference, None)]
    for name in planner_names(config):  # those `--policy all` flies in this scenario
        rows.append((name, *timed(config, name, args.episodes)))
    for name, seconds, per_step, assr in rows:
        extra = "" if assr is None else f"  ASSR {assr:.3f}"
        print(f"{name:28s} {seconds:8.2f} s  {per_step / reference:6.2f}x per step{extra}")
    if args.markdown:
        table = [
            "| policy | seconds for all episodes | ms per batch step | x world alone, per step | ASSR |",
            "| --- | ---: | ---: | ---: | ---: |",
        ]
        for name, seconds, per_step, assr in rows:
            shown = "-" if assr is None else f"{assr:.3f}"
            table.append(
                f"| {name} | {seconds:.2f} | {1000 * per_step:.2f} | {per_step / reference:.2f} | {shown} |"
            )
        world = (
            ""
            if config.name == "paper"
            else f", the {config.name} world at {args.target_speed:g} m/s"
        )
        write_markdown_section(
            args.markdown,
            f"Planner evaluation time{world}",
            f"python benchmarks/bench_planners.py --scenario {args.scenario} --episodes "
            f"{args.episodes} --target-speed {args.target_speed:g} --markdown {args.markdown}",
            f"Machine: {machine()}. {args.episodes} episodes of the {config.name} scenario "
            f"({config.env.max_steps} steps) "
            f"at {args.target_speed:g} m/s, seed 0, stepped as one batch. Goals: spiral under "
            "10 s; bayes at most 20x the world alone per step; optimized (flying a plan, planned "
            "before the clock starts) no slower per step than spiral"
            + (
                "; replan (closed loop) 1 000 episodes in a few minutes."
                if "replan" in planner_names(config)
                else "."
            ),
            table,
            [],
        )


if __name__ == "__main__":
    main()
