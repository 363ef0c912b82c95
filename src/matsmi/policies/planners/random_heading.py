"""Random-heading search: the floor every policy must clear.

Each AUV flies at full speed on a heading drawn uniformly at random and draws a new one when
its next move would leave D (it knows its own position from the observation). It uses
nothing but its own observed position.
"""

from __future__ import annotations

import numpy as np


class RandomHeading:
    """Batched random-heading search; ``area_m`` and ``max_move_m`` come from the scenario."""

    name = "random"

    def __init__(
        self, num_envs: int, num_agents: int, area_m: float, max_move_m: float, seed: int = 0
    ) -> None:
        self.rng = np.random.default_rng(seed)
        self.area_m = area_m
        self.max_move_m = max_move_m
        self.heading = self.rng.uniform(0, 2 * np.pi, (num_envs, num_agents))  # [B, N]

    def reset(self, mask: np.ndarray) -> None:
        k = int(mask.sum())
        if k:
            self.heading[mask] = self.rng.uniform(0, 2 * np.pi, (k, self.heading.shape[1]))

    def act(self, observations: np.ndarray) -> np.ndarray:
        own_m = observations[..., 0:2].astype(np.float64) * self.area_m  # [B, N, 2]
        for _ in range(8):  # redraw headings that would leave D; a few rounds suffice
            step = self.max_move_m * np.stack([np.cos(self.heading), np.sin(self.heading)], -1)
            nxt = own_m + step
            leaving = ((nxt < 0) | (nxt > self.area_m)).any(axis=2)
            if not leaving.any():
                break
            self.heading[leaving] = self.rng.uniform(0, 2 * np.pi, int(leaving.sum()))
        return np.stack([np.cos(self.heading), np.sin(self.heading)], axis=-1)
