"""Batched waypoint following: the machinery under the classical search plans (paper §2.2, §4.2).

A classical plan is a route per AUV, fixed before the search starts: a transit from the AUV's
start to its pattern, the pattern itself (spiral, parallel tracks, ...), then what it does once
the pattern is flown (the paper is silent; see ``AFTER``). :func:`make_plan` turns a pattern
into a :class:`Plan`; :class:`WaypointFollower` flies one plan per AUV in every environment at
once, with no Python loop over environments or agents in ``act``.

Why legs end on a step budget and not on an arrival test. Each leg gets the number of steps it
needs at full speed, ``ceil(length / max_move_m)``; the follower steers at the leg's waypoint
from the AUV's observed own position and moves on when the budget is spent. The final step of a
leg aims exactly at the waypoint (action length ``min(1, distance / max_move_m)``, so it never
overshoots): without position noise the AUV arrives exactly, with noise to within one fix error
(sigma 20 m, docs/design.md, "The world"). An arrival test on the noisy fix would need a tolerance of several
sigma, cut every corner by up to that, and end legs a step apart in different environments, so
symmetric plans (§4.2: "the four agents complete the spiral search at the same time") would drift
out of step. With budgets the timing is a property of the plan alone, and the actions depend on
nothing but the step count and the observed own positions, never on the target.

Paced plans (``duration_steps``) stretch the first pass over a given number of steps: the
budgets are spread over the legs in proportion to their lengths, and each step covers the rest
of the leg divided by the steps left on it, so the AUVs fly slower and still finish on time.
"""

from __future__ import annotations

import heapq
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from matsmi.config import MAX_EPISODE_STEPS, check_choice, check_int, check_positive
from matsmi.errors import ConfigError

AFTER = ("reverse", "repeat", "hold")
"""What a plan does once its pattern is flown: fly it back and forth (``reverse``), fly back to
its first point and fly it again (``repeat``), or stop where it ended (``hold``)."""


@dataclass(frozen=True)
class Plan:
    """One AUV's route.

    Leg j ends at ``waypoints_m[j]``; leg 0 starts at the AUV's start. After the last waypoint
    the route wraps to ``loop_start``, or holds there when ``loop_start`` is -1. :func:`make_plan`
    ends a cycle on the waypoint just before ``loop_start``, so the wrap-around leg is the leg
    whose budget is already stored at ``loop_start``.
    """

    waypoints_m: np.ndarray  # [W, 2]
    budgets: np.ndarray  # [W] int >= 1: steps of the leg ending at each waypoint
    loop_start: int
    pass_steps: int  # steps of the first pass: transit + pattern, before any AFTER behaviour

    def mapped(self, waypoints_m: np.ndarray) -> Plan:
        """The same timing on other waypoints (a mirror image of a symmetric plan)."""
        return Plan(
            np.asarray(waypoints_m, dtype=np.float64),
            self.budgets,
            self.loop_start,
            self.pass_steps,
        )


def check_spacing(spacing_m: Any) -> float:
    """A track spacing: a finite number of metres > 0 (the scenario's own field checks)."""
    check_positive("spacing_m", spacing_m)
    return float(spacing_m)


def check_duration(duration_steps: Any) -> int:
    """A paced first-pass duration: an integer number of steps from 1 to MAX_EPISODE_STEPS
    (pacing hands out the steps one by one, and no episode is longer)."""
    check_int("duration_steps", duration_steps, 1, MAX_EPISODE_STEPS)
    return int(duration_steps)


def dedupe(points_m: np.ndarray) -> np.ndarray:
    """Drop points equal to their predecessor (zero-length legs would waste a step each)."""
    points_m = np.asarray(points_m, dtype=np.float64)  # [K, 2]
    keep = np.ones(len(points_m), dtype=bool)
    keep[1:] = np.abs(np.diff(points_m, axis=0)).max(axis=1) > 1e-9
    return points_m[keep]


def leg_lengths_m(start_m: np.ndarray, waypoints_m: np.ndarray) -> np.ndarray:
    """Length of each leg of a route from ``start_m`` [2] through ``waypoints_m`` [W, 2] -> [W]."""
    pts = np.vstack([start_m, waypoints_m])  # [W + 1, 2]
    return np.linalg.norm(np.diff(pts, axis=0), axis=1)


def min_budgets(lengths_m: np.ndarray, max_move_m: float) -> np.ndarray:
    """Steps each leg needs at full speed (at least one; 1e-9 forgives rounding)."""
    return np.maximum(1, np.ceil(lengths_m / max_move_m - 1e-9)).astype(np.int64)


def paced_budgets(lengths_m: np.ndarray, max_move_m: float, duration_steps: int) -> np.ndarray:
    """Budgets summing to exactly ``duration_steps``, as even a pace as whole steps allow.

    Start from the full-speed budgets and give each extra step to the leg flown fastest so far
    (largest metres per step), which equalises the pace over the legs.
    """
    budgets = min_budgets(lengths_m, max_move_m)
    extra = duration_steps - int(budgets.sum())
    if extra < 0:
        raise ConfigError(
            f"duration_steps={duration_steps!r} is not allowed: the first pass needs at least "
            f"{int(budgets.sum())} steps at full speed ({max_move_m:g} m a step)"
        )
    heap = [(-length / n, j) for j, (length, n) in enumerate(zip(lengths_m, budgets, strict=True))]
    heapq.heapify(heap)
    for _ in range(extra):
        _, j = heapq.heappop(heap)
        budgets[j] += 1
        heapq.heappush(heap, (-lengths_m[j] / budgets[j], j))
    return budgets


def make_plan(
    start_m: Sequence[float],
    pattern_m: np.ndarray,
    *,
    after: str,
    max_move_m: float,
    duration_steps: int | None = None,
) -> Plan:
    """A route: transit from ``start_m`` to ``pattern_m[0]``, the pattern [K, 2], then ``after``.

    ``reverse`` appends the pattern backwards then forwards (a cycle ending where the first pass
    ends, so the wrap-around leg equals the first one after the pass); ``repeat`` appends a
    flight from the pattern's end back to its first point and the pattern again. A one-point
    pattern has nothing to repeat and holds. With ``duration_steps`` the first pass takes exactly
    that many steps and the cycle keeps the same pace.
    """
    check_choice("after", after, AFTER)
    start_m = np.asarray(start_m, dtype=np.float64)
    pattern_m = dedupe(pattern_m)
    first = dedupe(np.vstack([start_m, pattern_m]))[1:]  # the pattern may begin at the start
    if after == "reverse" and len(pattern_m) > 1:
        cycle = np.vstack([pattern_m[-2::-1], pattern_m[1:]])
    elif after == "repeat" and len(pattern_m) > 1:
        cycle = pattern_m
    else:
        cycle = np.zeros((0, 2))
    waypoints = np.vstack([first, cycle])  # [W, 2]
    lengths = leg_lengths_m(start_m, waypoints)
    n_first = len(first)
    if duration_steps is None:
        budgets = min_budgets(lengths, max_move_m)
    else:
        head = paced_budgets(lengths[:n_first], max_move_m, duration_steps)
        pace_m = float(lengths[:n_first].sum()) / duration_steps  # metres per step
        tail = np.maximum(
            min_budgets(lengths[n_first:], max_move_m),
            np.round(lengths[n_first:] / max(pace_m, 1e-12)).astype(np.int64),
        )
        budgets = np.concatenate([head, tail])
    loop_start = n_first if len(cycle) else -1
    return Plan(waypoints, budgets, loop_start, int(budgets[:n_first].sum()))


class WaypointFollower:
    """Flies one :class:`Plan` per AUV in ``num_envs`` environments.

    State per environment and AUV: the index of the waypoint flown to (``index`` [B, N]) and the
    steps spent on its leg (``used`` [B, N]); ``steps`` [B] counts ``act`` calls since the last
    reset (one call per world step). ``reset(mask)`` restarts the plan in those environments.
    """

    def __init__(
        self,
        plans: Sequence[Plan],
        num_envs: int,
        area_m: float,
        max_move_m: float,
        paced: bool = False,
    ) -> None:
        n = len(plans)
        width = max(len(p.waypoints_m) for p in plans)
        self.waypoints_m = np.zeros((n, width, 2))  # [N, W, 2]
        self.budgets = np.ones((n, width), dtype=np.int64)  # [N, W]
        for a, plan in enumerate(plans):  # constructor only: plans may differ in length
            k = len(plan.waypoints_m)
            self.waypoints_m[a, :k] = plan.waypoints_m
            self.waypoints_m[a, k:] = plan.waypoints_m[-1]
            self.budgets[a, :k] = plan.budgets
        self.end = np.array([len(p.waypoints_m) for p in plans])  # [N]
        self.loop_start = np.array([p.loop_start for p in plans])  # [N]
        self.pass_steps = np.array([p.pass_steps for p in plans])  # [N]
        self.area_m = float(area_m)
        self.max_move_m = float(max_move_m)
        self.paced = paced
        self._agent = np.arange(n)[None, :]  # [1, N]
        self.index = np.zeros((num_envs, n), dtype=np.int64)  # [B, N]
        self.used = np.zeros((num_envs, n), dtype=np.int64)  # [B, N]
        self.steps = np.zeros(num_envs, dtype=np.int64)  # [B]

    def reset(self, mask: np.ndarray) -> None:
        mask = np.asarray(mask, dtype=bool)
        self.index[mask] = 0
        self.used[mask] = 0
        self.steps[mask] = 0

    @property
    def holding(self) -> np.ndarray:
        """[B, N] bool: the AUV has flown its whole (non-cyclic) plan and stays put."""
        return self.index >= self.end

    def act(self, observations: np.ndarray) -> np.ndarray:
        """Observations [B, N, obs_dim] -> actions [B, N, 2]; only [..., 0:2] (own fix) is read."""
        own_m = observations[..., 0:2].astype(np.float64) * self.area_m  # [B, N, 2]
        holding = self.holding  # [B, N]
        j = np.minimum(self.index, self.end - 1)  # [B, N]
        goal_m = self.waypoints_m[self._agent, j]  # [B, N, 2]
        delta_m = goal_m - own_m  # [B, N, 2]
        dist_m = np.sqrt(np.einsum("bnk,bnk->bn", delta_m, delta_m))  # [B, N]
        if self.paced:
            steps_left = self.budgets[self._agent, j] - self.used  # [B, N], >= 1
            move_m = np.minimum(self.max_move_m, dist_m / steps_left)
        else:
            move_m = np.minimum(self.max_move_m, dist_m)
        scale = np.where(dist_m > 0, move_m / (self.max_move_m * np.maximum(dist_m, 1e-12)), 0.0)
        actions = delta_m * np.where(holding, 0.0, scale)[..., None]  # [B, N, 2]
        self._advance(~holding, j)
        return actions

    def _advance(self, active: np.ndarray, j: np.ndarray) -> None:
        """Count the step just commanded; end legs whose budget is spent; wrap cyclic plans."""
        self.used += active
        leg_done = active & (self.used >= self.budgets[self._agent, j])  # [B, N]
        self.used[leg_done] = 0
        self.index += leg_done
        wrap = leg_done & (self.index >= self.end) & (self.loop_start >= 0)
        self.index = np.where(wrap, self.loop_start, self.index)
        self.steps += 1
