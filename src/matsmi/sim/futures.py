"""Target futures: the tracks the scenario's own generator draws for given episodes.

Before a detection the AUVs learn nothing about the target (docs/design.md, "What the
searchers can know"), so every planner that reasons about where the target may be needs the
same thing: samples of the target's prior, i.e. (start, drift, rotation) drawn exactly as the
world draws them. This module is that one sampler. It steps the world's own drift model
(:mod:`matsmi.sim.drift`) from the world's own start draw, so for a given (seed, episode id)
it returns the very track the world will drive the target along, whatever the drift model.

Planners must not sample the episodes they are evaluated on. They draw their samples from
episode ids at or above :data:`PLANNING_EPISODE_OFFSET`, a range no evaluation reaches (the
evaluation episode count is bounded far below it), with the evaluation seed: the same
generator, disjoint episodes.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from matsmi.config import ScenarioConfig, check_int, check_steps
from matsmi.memory import check_sample_bytes
from matsmi.sim import rng

PLANNING_EPISODE_OFFSET = 1 << 40
"""First episode id of planning samples; evaluation episode ids stay below it."""
MAX_PLANNING_TRACKS = 1 << 30
"""Most futures one planning sample holds (its size in bytes is checked too)."""


def planning_episode_ids(count: int) -> np.ndarray:
    """[count] the first ``count`` planning episodes' ids (a planning sample's targets, and
    the particles of the beliefs that start from it)."""
    return PLANNING_EPISODE_OFFSET + np.arange(count, dtype=np.int64)


def training_episode_ids(config: ScenarioConfig, count: int) -> np.ndarray:
    """[count] the ids a training run's first ``count`` episodes start with (later ones follow
    at strides of ``count``, :meth:`matsmi.sim.world.World.reset`).

    In the generated worlds an episode is a function of (seed, id), so a run trained on its own
    seed meets no episode of an evaluation seed, and its ids start at 0. A search case's
    held-out particles (the evaluation pool, :mod:`matsmi.sim.particles`) are the same for every
    seed, so there training starts at :data:`PLANNING_EPISODE_OFFSET`: its targets are
    planning-pool particles, which the planners' samples draw from too (as do the warm start's
    rollouts, :data:`matsmi.rl.warm_start.WARM_EPISODE_OFFSET`), and no evaluation episode's
    particle is trained on."""
    first = PLANNING_EPISODE_OFFSET if config.drift.drift == "particles" else 0
    return first + np.arange(count, dtype=np.int64)


_CHUNK = 4096  # drift models hold per-environment arrays: sample in chunks of this many


@dataclass(frozen=True)
class TargetFutures:
    """Target tracks of K episodes; ``track_m[:, 0]`` is the start, ``track_m[:, t]`` the
    position after step t (the world's ``target_m`` at step t)."""

    episode_ids: np.ndarray  # [K] int64
    track_m: np.ndarray  # [K, T+1, 2] float64

    @property
    def start_m(self) -> np.ndarray:
        """[K, 2] start positions."""
        return self.track_m[:, 0]

    @property
    def num_tracks(self) -> int:
        return len(self.episode_ids)


class FutureSampler:
    """Draws target futures of one scenario; the drift model (for ``library`` drift, the
    cut and scaled windows) is built once and reused by every call."""

    def __init__(self, config: ScenarioConfig, chunk: int = _CHUNK) -> None:
        from matsmi.sim.drift import make_drift

        self.config = config
        self.chunk = int(chunk)
        self._drift = make_drift(config, self.chunk, 0)

    def sample(
        self, seed: int, episode_ids: np.ndarray, num_steps: int | None = None
    ) -> TargetFutures:
        """The tracks of episodes ``episode_ids`` [K] of ``seed``, ``num_steps`` steps long
        (default the scenario's ``max_steps``)."""
        seed = rng.check_seed("seed", seed)
        ids = rng.check_episode_ids(np.asarray(episode_ids).reshape(-1))
        steps = self.config.env.max_steps if num_steps is None else num_steps
        check_steps("num_steps", steps)
        check_sample_bytes(len(ids), steps)
        track = np.empty((len(ids), steps + 1, 2))
        for lo in range(0, len(ids), self.chunk):
            part = ids[lo : lo + self.chunk]
            track[lo : lo + len(part)] = self._sample_chunk(seed, part, steps)
        return TargetFutures(episode_ids=ids, track_m=track)

    def planning_sample(self, seed: int, num_tracks: int, num_steps: int | None = None):
        """``num_tracks`` futures from the planning range of episode ids (disjoint from every
        evaluation episode of ``seed``); ``num_tracks`` is a whole number >= 1."""
        check_int("num_tracks", num_tracks, 1, MAX_PLANNING_TRACKS)
        return self.sample(seed, planning_episode_ids(num_tracks), num_steps)

    def _sample_chunk(self, seed: int, ids: np.ndarray, steps: int) -> np.ndarray:
        """[K, steps+1, 2] for K <= chunk ids, stepping the drift model as the world does."""
        k = len(ids)
        padded = np.concatenate([ids, np.full(self.chunk - k, ids[-1])])  # [chunk]
        drift = self._drift
        drift.seed = seed
        everyone = np.arange(self.chunk)
        position = drift.target_starts(padded, self.config.env.area_m)  # [chunk, 2]
        drift.reset(everyone, padded, position)
        out = np.empty((self.chunk, steps + 1, 2))
        out[:, 0] = position
        for t in range(1, steps + 1):
            position = drift.step(np.full(self.chunk, t), position, padded)
            out[:, t] = position
        return out[:k]


def sample_target_futures(
    config: ScenarioConfig, seed: int, episode_ids: np.ndarray, num_steps: int | None = None
) -> TargetFutures:
    """One-off :meth:`FutureSampler.sample` (builds the drift model each call)."""
    ids = rng.check_episode_ids(np.asarray(episode_ids).reshape(-1))
    return FutureSampler(config, chunk=max(1, min(len(ids), _CHUNK))).sample(seed, ids, num_steps)
