"""The full-information intercept bound (DESIGN §1, §5). PRIVILEGED: not a baseline to beat.

The oracle reads the episode's true future target track from the world, something no real
search can know, and sends every AUV at full speed toward the point where it can first meet
that track (the earliest future step s at which the target is within sonar range of a point
the AUV can reach by then). It re-plans every step. What it finds bounds every honest search:
targets it misses leave D before any AUV can reach them. Only the ``library`` drift has a
known future; other drift models are refused.
"""

from __future__ import annotations

import numpy as np

from matsmi.errors import ConfigError
from matsmi.sim.drift import LibraryDrift


class Oracle:
    """Intercepts the true track; needs the world itself, hence privileged."""

    name = "oracle"
    privileged = True

    def __init__(self, world) -> None:
        if not isinstance(world.drift, LibraryDrift):
            raise ConfigError(
                f"policy 'oracle' needs drift=library (a known future track), "
                f"not drift={world.config.drift.drift!r}"
            )
        self.world = world
        e = world.config.env
        self.move_m = e.max_speed_mps * e.step_s
        self.range_m = e.sonar_range_m

    def reset(self, mask: np.ndarray) -> None:
        """Nothing to forget: the plan is recomputed from the world every step."""

    def _future_track(self) -> np.ndarray:
        """[B, T+1, 2] true target positions at every step of the current episodes."""
        d = self.world.drift
        disp = d.windows.disp_m[d.window].astype(np.float64)  # [B, T+1, 2]
        x, y = disp[..., 0], disp[..., 1]
        cos, sin = d.cos[:, None], d.sin[:, None]
        return d.origin_m[:, None, :] + np.stack([cos * x - sin * y, sin * x + cos * y], -1)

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
