"""How the AUVs move: the one implementation of a step's move, shared by the world and the
planners that predict it (docs/design.md, "The world", step 2).

An AUV's commanded velocity is ``action * max_speed_mps``; an action longer than 1 is scaled
back to length 1, and the move lasts one step (``max_move_m = max_speed_mps * step_s``). A
current carrying the AUVs (``auv_in_current``) adds its displacement. A move leaving
D = [0, area_m]^2 is clipped to the boundary and flagged as a wall bump. Everything is batched
over leading ``[B, N]`` axes. :class:`matsmi.sim.world.World` steps with :func:`move`, and
:func:`matsmi.planning.routes.fly_step` flies a plan with it, so a plan's predicted positions
are the world's to the last bit. Moves that would bring two AUVs too close are cancelled
(:class:`Separation`, the world's only); plans that would need it are refused
(:meth:`matsmi.planning.routes.SearchPlan.check`).
"""

from __future__ import annotations

import numpy as np

LARGE_ACTION = 1e150
"""Action components beyond this would overflow when squared (1e150**2 = 1e300 is near the
float64 limit): :func:`tame_actions` shortens such rows first."""


def tame_actions(actions: np.ndarray) -> np.ndarray:
    """``actions`` [B, N, 2] with every row holding a component beyond LARGE_ACTION divided by
    its largest component: the same direction, length still past 1 (so still scaled back to
    length 1), and a square that no longer overflows. Ordinary actions are returned as they
    are, bit for bit."""
    peak = np.abs(actions).max(axis=-1, keepdims=True)  # [B, N, 1]
    if not np.count_nonzero(peak > LARGE_ACTION):
        return actions
    return np.where(peak > LARGE_ACTION, actions / np.maximum(peak, 1.0), actions)


def scaled_moves(actions: np.ndarray, max_move_m: float) -> np.ndarray:
    """Moves [B, N, 2] of ``actions`` [B, N, 2]: ``action * max_move_m``, an action longer than
    1 scaled back to length 1 (tamed first, so a huge one cannot overflow its square)."""
    actions = tame_actions(actions)
    square = actions * actions
    norm = np.sqrt(square[..., 0] + square[..., 1])  # [B, N]
    return actions * (max_move_m / np.maximum(norm, 1.0))[..., None]


def move(
    pos_m: np.ndarray,
    actions: np.ndarray,
    max_move_m: float,
    area_m: float,
    carried_m: np.ndarray | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """One step from ``pos_m`` [B, N, 2] under finite ``actions`` [B, N, 2], plus ``carried_m`` [B, N, 2], the displacement by a current (None: none). Returns the
    positions clipped to D [B, N, 2] and the wall bumps [B, N] bool (a move clipped)."""
    step_m = scaled_moves(actions, max_move_m)
    if carried_m is not None:
        step_m = step_m + carried_m
    proposed = pos_m + step_m
    clipped = np.minimum(np.maximum(proposed, 0.0), area_m)
    bumped = clipped != proposed  # [B, N, 2]
    return clipped, bumped[..., 0] | bumped[..., 1]


class Separation:
    """The world's separation rule: moves that would bring two AUVs closer than
    ``min_separation_m`` are cancelled for both, repeated until no conflict is left (positions
    before the step are always valid, so this ends within N rounds). The agent pairs are
    worked out once per world."""

    def __init__(self, num_agents: int, min_separation_m: float) -> None:
        self.num_agents = num_agents
        self.separation2 = min_separation_m**2
        self.pairs = np.triu_indices(num_agents, k=1)  # [P] agent indices of unordered pairs
        rows = np.arange(len(self.pairs[0]))
        self.pair_incidence = np.zeros((len(rows), num_agents), dtype=bool)  # [P, N]
        self.pair_incidence[rows, self.pairs[0]] = True
        self.pair_incidence[rows, self.pairs[1]] = True

    def cancel(self, before_m: np.ndarray, proposed_m: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The positions [B, N, 2] after the step from ``before_m`` to ``proposed_m`` (both
        [B, N, 2]; ``proposed_m`` itself when nothing is cancelled) and the cancelled moves
        [B, N] bool."""
        cancelled = np.zeros(proposed_m.shape[:2], dtype=bool)
        if self.separation2 == 0.0 or self.num_agents == 1:
            return proposed_m, cancelled
        first, second = self.pairs
        cand = proposed_m  # [B, N, 2] positions if the moves not yet cancelled are made
        for _ in range(self.num_agents):
            # .take, not cand[:, first]: several times faster at any batch size.
            delta = cand.take(first, axis=1) - cand.take(second, axis=1)  # [B, P, 2]
            square = delta * delta
            close = square[..., 0] + square[..., 1] < self.separation2  # [B, P]
            if not np.count_nonzero(close):
                break
            conflict = (close @ self.pair_incidence) & ~cancelled  # [B, N]: in a close pair
            if not np.count_nonzero(conflict):
                break
            cancelled |= conflict
            cand = np.where(cancelled[..., None], before_m, proposed_m)
        return cand, cancelled
