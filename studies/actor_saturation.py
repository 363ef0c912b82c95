"""How saturated a trained policy's actions are, and how often its AUVs bump the walls
(docs/results.md, "BenchMARL check").

    python -m studies.actor_saturation POLICY... [--target-speed 1] [--envs 1000] [--steps 60]

``POLICY`` is anything ``matsmi evaluate --policy`` takes that has actors (a run directory, an
exported BenchMARL policy directory, a ``*-pretrained`` name). Over the first ``--steps`` batch
steps of ``--envs`` environments of the evaluation episode set (seed 0; episodes that end
restart, as in evaluation): the share of action components with |a| > 0.99, the share of
agent-steps that bump a wall, and the AUVs' mean distance to the centre of D after the last
step.
"""

from __future__ import annotations

import argparse

import numpy as np

from matsmi.config import load_scenario
from matsmi.rl.policy import load_policy, policy_scenario
from matsmi.sim.world import World


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("policies", nargs="+")
    parser.add_argument("--target-speed", type=float, default=1.0)
    parser.add_argument("--envs", type=int, default=1000)
    parser.add_argument("--steps", type=int, default=60)
    args = parser.parse_args()
    for spec in args.policies:
        config = policy_scenario(spec, load_scenario("paper", target_speed=args.target_speed))
        policy = load_policy(spec, config)
        world = World(config, num_envs=args.envs, seed=0)
        obs = world.reset(0)
        policy.reset(np.ones(args.envs, dtype=bool))
        saturated = bumps = 0.0
        for _ in range(args.steps):
            actions = policy.act(obs)
            saturated += float((np.abs(actions) > 0.99).mean())
            obs, _, terminated, truncated, info = world.step(actions)
            bumps += float(info["wall_bump"].mean())
            policy.reset(terminated | truncated)
        centre_m = config.env.area_m / 2
        distance_km = float(np.hypot(*(world.pos_m - centre_m).transpose(2, 0, 1)).mean()) / 1000
        print(
            f"{spec}: actions at +-1 {100 * saturated / args.steps:.1f} %, wall bumps "
            f"{100 * bumps / args.steps:.1f} % of agent-steps, distance to centre at step "
            f"{args.steps} {distance_km:.1f} km"
        )


if __name__ == "__main__":
    main()
