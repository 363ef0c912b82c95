"""Run a policy over a fixed set of episodes in a batched world.

Episode ids 0..episodes-1 of a seed are the same target starts and drift for every policy
(see :mod:`matsmi.sim.rng`), so two policies evaluated at one seed are compared on the same
episodes. Environment b runs ids b, b + B, b + 2B, ...; episodes with ids at or past
``episodes`` are run to keep the batch stepping but not recorded.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from matsmi.policies.base import Policy
from matsmi.sim.world import World


@dataclass(frozen=True)
class EpisodeRecords:
    """One row per episode, in episode-id order."""

    episode_id: np.ndarray  # [E]
    found: np.ndarray  # [E] bool
    left_area: np.ndarray  # [E] bool
    search_time: np.ndarray  # [E] steps: detection step, or max_steps for every failure
    episode_return: np.ndarray  # [E] mean over agents of the summed reward
    target_start_m: np.ndarray  # [E, 2] where each episode's target started (pairing check)

    @property
    def assr(self) -> float:
        """Average search success rate (eq. 1)."""
        return float(self.found.mean())

    @property
    def ast(self) -> float:
        """Average search time (eq. 2), failures counted at max_steps."""
        return float(self.search_time.mean())


def run_episodes(
    world: World,
    policy: Policy,
    episodes: int,
    seed: int,
    on_episode: Callable[[int], None] | None = None,
) -> EpisodeRecords:
    """Run episodes 0..episodes-1 of ``seed``; ``on_episode(k)`` after k more finished."""
    if episodes < 1:
        raise ValueError(f"episodes={episodes!r} is not allowed: must be >= 1")
    obs = world.reset(seed)
    policy.reset(np.ones(world.num_envs, dtype=bool))
    found = np.zeros(episodes, dtype=bool)
    left = np.zeros(episodes, dtype=bool)
    search_time = np.zeros(episodes, dtype=np.int64)
    returns = np.zeros(episodes)
    starts = np.zeros((episodes, 2))
    running_return = np.zeros(world.num_envs)
    recorded = 0
    while recorded < episodes:
        obs, rewards, terminated, truncated, info = world.step(policy.act(obs))
        running_return += rewards.mean(axis=1)
        done = terminated | truncated
        if not done.any():
            continue
        ids = info["episode_id"]
        keep = done & (ids < episodes)
        k = ids[keep]
        found[k] = info["found"][keep]
        left[k] = info["left_area"][keep]
        search_time[k] = info["search_time"][keep]
        returns[k] = running_return[keep]
        starts[k] = info["target_start_m"][keep]
        running_return[done] = 0.0
        policy.reset(done)
        recorded += int(keep.sum())
        if on_episode is not None and keep.any():
            on_episode(int(keep.sum()))
    return EpisodeRecords(np.arange(episodes), found, left, search_time, returns, starts)


def record_episode(world: World, policy: Policy, seed: int, episode: int = 0):
    """Positions of one episode in a one-environment world: (auv [T+1, N, 2], target [T+1, 2], info).

    Starts episode id ``episode`` of ``seed`` directly (its target, drift and noise are
    functions of seed and id alone), so any id costs one episode; ``info`` is the final step's.
    """
    if world.num_envs != 1:
        raise ValueError("record_episode needs a world with num_envs=1")
    obs = world.reset(seed, episode_ids=np.array([episode], dtype=np.int64))
    policy.reset(np.ones(1, dtype=bool))
    auv, target = [world.pos_m[0].copy()], [world.target_m[0].copy()]
    while True:
        obs, _, terminated, truncated, info = world.step(policy.act(obs))
        auv.append(world.final_pos_m[0].copy())
        target.append(world.final_target_m[0].copy())
        if terminated[0] or truncated[0]:
            return np.stack(auv), np.stack(target), info
