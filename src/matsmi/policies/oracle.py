"""The full-information intercept bound (docs/design.md, "Metrics"). PRIVILEGED: not a baseline to beat.

The oracle knows each episode's true future target track, something no real search can know:
it draws it from the scenario's generator with the world's seed and the running episode's id
(:class:`matsmi.sim.futures.FutureSampler`, the very track the world drives the target along),
and sends every AUV at full speed toward the point where it can first meet that track (the
earliest future step s at which the target is within sonar range of a point the AUV can reach
by then). It re-plans every step. What it finds bounds every honest search: targets it misses
leave D before any AUV can reach them. The target's drift never depends on the AUVs, so every
drift model has a known future.
"""

from __future__ import annotations

import numpy as np

from matsmi.sim.futures import FutureSampler


class Oracle:
    """Intercepts the true track; needs the world's seed and episode ids, hence privileged."""

    name = "oracle"
    privileged = True

    def __init__(self, world) -> None:
        self.world = world
        e = world.config.env
        self.move_m = e.max_speed_mps * e.step_s
        self.range_m = e.sonar_range_m
        self.sampler = FutureSampler(world.config, chunk=min(world.num_envs, 4096))
        self.track_m = np.zeros((world.num_envs, e.max_steps + 1, 2))  # [B, T+1, 2]
        self.track_id = np.full(world.num_envs, -1, dtype=np.int64)  # episode of track_m[b]

    def reset(self, mask: np.ndarray) -> None:
        """Forget the tracks of the environments that began a new episode."""
        self.track_id[np.asarray(mask, dtype=bool)] = -1

    def _future_track(self) -> np.ndarray:
        """[B, T+1, 2] true target positions at every step of the current episodes."""
        w = self.world
        stale = np.flatnonzero(self.track_id != w.episode_id)
        if stale.size:
            ids = w.episode_id[stale]
            self.track_m[stale] = self.sampler.sample(w.seed, ids).track_m
            self.track_id[stale] = ids
        return self.track_m

    def act(self, observations: np.ndarray) -> np.ndarray:
        w = self.world
        track = self._future_track()  # [B, T+1, 2]
        steps = np.arange(track.shape[1])  # [T+1]
        ahead = steps[None, :] - w.t[:, None]  # [B, T+1] steps from now
        gap = track[:, None, :, :] - w.pos_m[:, :, None, :]  # [B, N, T+1, 2]
        dist = np.sqrt(np.einsum("bnsk,bnsk->bns", gap, gap))  # [B, N, T+1]
        reachable = (dist - self.range_m <= self.move_m * ahead[:, None, :]) & (
            ahead[:, None, :] >= 1
        )
        first = np.where(reachable.any(axis=2), reachable.argmax(axis=2), track.shape[1] - 1)
        goal = track[np.arange(len(track))[:, None], first]  # [B, N, 2]
        heading = goal - w.pos_m  # [B, N, 2]
        norm = np.sqrt(np.einsum("bnk,bnk->bn", heading, heading))[..., None]
        return np.where(norm > 0, heading / np.maximum(norm, 1e-9), 0.0) * np.minimum(
            1.0, norm / self.move_m
        )
