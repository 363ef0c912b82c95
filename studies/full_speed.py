"""A trained policy flown as trained and with every action stretched to full speed along its own
heading (docs/results/information.md, "A learned searcher in the measured-currents world").

    python -m studies.full_speed POLICY... [--scenario measured-currents] [--target-speed 2]
        [--episodes 1000] [--seed 7]

``POLICY`` is anything ``matsmi evaluate --policy`` takes that has actors. Both flights use the
same episodes 0..E-1 of the seed, flown by ``matsmi evaluate``'s rollout
(:func:`matsmi.policies.rollout.run_episodes`). A clone that averages headings it cannot tell apart flies
slowly; stretched, its actions keep their headings and lose only that averaging. This is a
diagnostic of a trained actor, not a policy matsmi trains: the stretch is applied after the
fact.
"""

from __future__ import annotations

import argparse

import numpy as np

from matsmi.config import load_scenario
from matsmi.evaluation.stats import paired_difference
from matsmi.policies.rollout import run_episodes
from matsmi.rl.policy import load_policy, policy_scenario
from matsmi.sim.world import World


class Stretched:
    """``policy`` with every action scaled to length 1, its heading kept."""

    def __init__(self, policy) -> None:
        self.policy = policy

    def reset(self, mask: np.ndarray) -> None:
        self.policy.reset(mask)

    def act(self, obs: np.ndarray) -> np.ndarray:
        actions = self.policy.act(obs)  # [E, N, 2]
        length = np.linalg.norm(actions, axis=-1, keepdims=True)
        return actions / np.maximum(length, 1e-12)


def fly(spec: str, scenario: str, speed: float, episodes: int, seed: int, stretch: bool):
    """[E] bool: was each episode's target found, flying ``spec`` (``stretch``: every action
    scaled to length 1, its heading kept) with the evaluation's own rollout."""
    config = policy_scenario(spec, load_scenario(scenario, target_speed=speed))
    policy = load_policy(spec, config)
    world = World(config, num_envs=episodes, seed=seed)
    return run_episodes(world, Stretched(policy) if stretch else policy, episodes, seed).found


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("policies", nargs="+")
    parser.add_argument("--scenario", default="measured-currents")
    parser.add_argument("--target-speed", type=float, default=2.0)
    parser.add_argument("--episodes", type=int, default=1000)
    parser.add_argument("--seed", type=int, default=7)
    args = parser.parse_args()
    for spec in args.policies:
        run = (args.scenario, args.target_speed, args.episodes, args.seed)
        trained, stretched = fly(spec, *run, stretch=False), fly(spec, *run, stretch=True)
        gain = paired_difference(stretched, trained)
        low, high = gain["ci95"]
        print(
            f"{spec}: as trained {100 * trained.mean():.1f} %, at full speed "
            f"{100 * stretched.mean():.1f} % ({100 * gain['mean']:+.1f} [{100 * low:+.1f}, "
            f"{100 * high:+.1f}] points, paired)"
        )


if __name__ == "__main__":
    main()
