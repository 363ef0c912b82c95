"""The one episode loop of evaluation-style rollouts: a policy over a fixed set of episodes.

Episode ids 0..episodes-1 of a seed are the same target starts and drift for every policy
(see :mod:`matsmi.sim.rng`), so two policies evaluated at one seed are compared on the same
episodes. Environment b runs ids first + b, first + b + B, ...; episodes with ids at or past
first + episodes are run to keep the batch stepping but not recorded. ``matsmi evaluate``,
``simulate``, ``render``, the web report's replays and the trainer's evaluation all run it;
the paper's metrics over its records are :mod:`matsmi.evaluation.stats`.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable
from dataclasses import dataclass, field

import numpy as np

from matsmi.policies.base import Policy
from matsmi.sim.world import World


@dataclass(frozen=True)
class Track:
    """The true positions of one episode, step 0 = its start."""

    auv_m: np.ndarray  # [T + 1, N, 2]
    target_m: np.ndarray  # [T + 1, 2]


@dataclass(frozen=True)
class EpisodeRecords:
    """One row per episode, in episode-id order (raw outcomes; metrics are evaluation's)."""

    episode_id: np.ndarray  # [E]
    found: np.ndarray  # [E] bool
    left_area: np.ndarray  # [E] bool
    search_time: np.ndarray  # [E] steps: detection step, or max_steps for every failure
    episode_return: np.ndarray  # [E] mean over agents of the summed reward
    target_start_m: np.ndarray  # [E, 2] where each episode's target started (pairing check)
    detector: np.ndarray  # [E] index of the detecting AUV, -1 if not found
    tracks: dict[int, Track] = field(default_factory=dict)  # episode id -> its positions

    @property
    def assr(self) -> float:
        """ASSR as :func:`matsmi.evaluation.stats.assr` defines it (eq. 1), for readers below
        the evaluation layer (the trainer's evaluation, layer 4, may not import it)."""
        return float(self.found.mean())

    @property
    def ast(self) -> float:
        """AST as :func:`matsmi.evaluation.stats.ast` defines it (eq. 2), for the same readers."""
        return float(self.search_time.mean())


def run_episodes(
    world: World,
    policy: Policy,
    episodes: int,
    seed: int,
    on_episode: Callable[[int], None] | None = None,
    *,
    first_episode: int = 0,
    track: Iterable[int] = (),
) -> EpisodeRecords:
    """Run episode ids first_episode..first_episode+episodes-1 of ``seed``; ``on_episode(k)``
    after k more finished. The positions of the ids in ``track`` are kept in ``tracks``.

    Any first id costs no more than id 0: an episode's target, drift and noise are functions
    of (seed, id) alone, so the world starts it directly.
    """
    if episodes < 1:
        raise ValueError(f"episodes={episodes!r} is not allowed: must be >= 1")
    last = first_episode + episodes
    chosen = {int(k) for k in track}
    if any(not first_episode <= k < last for k in chosen):
        raise ValueError(f"track={sorted(chosen)} must lie in {first_episode}..{last - 1}")
    b = world.num_envs
    obs = world.reset(seed, episode_ids=first_episode + np.arange(b, dtype=np.int64))
    policy.reset(np.ones(b, dtype=bool))
    found = np.zeros(episodes, dtype=bool)
    left = np.zeros(episodes, dtype=bool)
    search_time = np.zeros(episodes, dtype=np.int64)
    returns = np.zeros(episodes)
    starts = np.zeros((episodes, 2))
    detector = np.full(episodes, -1, dtype=np.int64)
    running_return = np.zeros(b)
    tracks: dict[int, Track] = {}
    live = _start_tracks(world, range(b), chosen)
    recorded = 0
    while recorded < episodes:
        obs, rewards, terminated, truncated, info = world.step(policy.act(obs))
        running_return += rewards.mean(axis=1)
        for env, (auv, target) in live.items():
            auv.append(world.final_pos_m[env].copy())
            target.append(world.final_target_m[env].copy())
        done = terminated | truncated
        if not done.any():
            continue
        ids = info["episode_id"]
        keep = done & (ids < last)
        k = ids[keep] - first_episode
        found[k] = info["found"][keep]
        left[k] = info["left_area"][keep]
        search_time[k] = info["search_time"][keep]
        returns[k] = running_return[keep]
        starts[k] = info["target_start_m"][keep]
        detector[k] = info["detector"][keep]
        if chosen:  # untracked runs (every evaluation) skip the per-environment bookkeeping
            ended = np.flatnonzero(done)
            for env in ended:
                if env in live:
                    auv, target = live.pop(env)
                    tracks[int(ids[env])] = Track(np.stack(auv), np.stack(target))
            live.update(_start_tracks(world, ended, chosen))
        running_return[done] = 0.0
        policy.reset(done)
        recorded += int(keep.sum())
        if on_episode is not None and keep.any():
            on_episode(int(keep.sum()))
    return EpisodeRecords(
        first_episode + np.arange(episodes),
        found,
        left,
        search_time,
        returns,
        starts,
        detector,
        tracks,
    )


def _start_tracks(world: World, envs: Iterable[int], chosen: set[int]) -> dict[int, tuple]:
    """Position lists, begun at the start, for the environments now running a chosen id."""
    return {
        int(env): ([world.pos_m[env].copy()], [world.target_m[env].copy()])
        for env in envs
        if int(world.episode_id[env]) in chosen
    }


def record_episode(
    world: World, policy: Policy, seed: int, episode: int = 0
) -> tuple[np.ndarray, np.ndarray, EpisodeRecords]:
    """Positions of one episode in a one-environment world: (auv [T+1, N, 2], target [T+1, 2],
    its records), flown by :func:`run_episodes`."""
    if world.num_envs != 1:
        raise ValueError("record_episode needs a world with num_envs=1")
    records = run_episodes(world, policy, 1, seed, first_episode=episode, track=[episode])
    flight = records.tracks[episode]
    return flight.auv_m, flight.target_m, records
