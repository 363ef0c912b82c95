"""Search plans as routes: N lists of timed waypoints, and the positions the world flies them to.

A route is what a search planner hands a vehicle: waypoints ``(step, x_m, y_m)`` with strictly
increasing steps. The AUV leaves its start at step 0, flies straight at constant speed to each
waypoint, arriving exactly at its step, and holds at the last one. A leg faster than
``max_speed_mps`` is not a route the world can fly and is refused.

The plan is open-loop: it is flown as a fixed sequence of commanded velocities, one per step,
whatever the observations say. In this world the AUVs move exactly as commanded (position noise
is on the observed coordinates only, docs/design.md, "The world"), so the true positions are
the planned ones to the last bit: :func:`fly_step` steps them with the world's own function
(:func:`matsmi.sim.kinematics.move`: the action scaled back to length 1, the move, the clip
to D), and the plan's predicted POD on a sample is then exactly what the world reports on
those episodes. A closed-loop follower of the
same routes reads the noisy fixes and strays from them by the noise (docs/design.md, "Optimal
search plans"). Moves are cancelled when two AUVs would end closer than ``min_separation_m``:
:meth:`SearchPlan.check` refuses plans that would need that.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from matsmi.config import ScenarioConfig
from matsmi.errors import ConfigError, DataError
from matsmi.sim import kinematics

SPEED_TOLERANCE = 1e-9
"""Relative slack on a leg's speed (rounding of waypoints written as decimals)."""


def check_plannable(config: ScenarioConfig) -> None:
    """Refuse scenarios an open-loop plan cannot be flown in exactly."""
    if config.env.auv_in_current:
        raise ConfigError(
            "auv_in_current=true is not allowed for search plans: a plan is flown as commanded "
            "velocities over ground, and a current carrying the AUVs would move them off it"
        )


@dataclass(frozen=True)
class SearchPlan:
    """Routes of N AUVs: ``waypoints[i]`` is an array [W_i, 3] of (step, x_m, y_m) rows."""

    starts_m: np.ndarray  # [N, 2] where every AUV is at step 0
    waypoints: tuple[np.ndarray, ...]  # N arrays [W_i, 3]
    max_move_m: float  # metres per step at full speed
    area_m: float

    @property
    def num_agents(self) -> int:
        return len(self.waypoints)

    @property
    def last_step(self) -> int:
        """Step of the last waypoint of any route (after it, every AUV holds)."""
        return max((int(w[-1, 0]) for w in self.waypoints if len(w)), default=0)

    def targets_m(self, num_steps: int) -> np.ndarray:
        """[num_steps + 1, N, 2] planned positions: the routes interpolated at whole steps."""
        out = np.empty((num_steps + 1, self.num_agents, 2))
        steps = np.arange(num_steps + 1, dtype=np.float64)
        for i, (start, w) in enumerate(zip(self.starts_m, self.waypoints, strict=True)):
            knots_t = np.concatenate([[0.0], w[:, 0]])
            for k in range(2):
                knots = np.concatenate([[start[k]], w[:, 1 + k]])
                out[:, i, k] = np.interp(steps, knots_t, knots)
        return out

    def actions(self, num_steps: int) -> np.ndarray:
        """[num_steps, N, 2] the commanded actions (in [-1, 1]^2 units of full speed)."""
        return self._flown(num_steps)[1]

    def positions_m(self, num_steps: int) -> np.ndarray:
        """[num_steps + 1, N, 2] the true positions the world flies the plan to."""
        return self._flown(num_steps)[0]

    def _flown(self, num_steps: int) -> tuple[np.ndarray, np.ndarray]:
        targets = self.targets_m(num_steps)
        pos = np.empty_like(targets)
        act = np.zeros((num_steps, self.num_agents, 2))
        pos[0] = self.starts_m
        for t in range(num_steps):
            act[t] = (targets[t + 1] - pos[t]) / self.max_move_m
            pos[t + 1] = fly_step(pos[t][None], act[t][None], self.max_move_m, self.area_m)[0]
        return pos, act

    def check(self, config: ScenarioConfig) -> None:
        """Refuse a plan the scenario's world would not fly as written (DataError): waypoints
        not finite, not at whole increasing steps within ``max_steps``, outside D, too fast, or
        bringing two AUVs too close."""
        e = config.env
        if self.num_agents != e.num_agents:
            raise DataError(
                f"the plan has routes for {self.num_agents} AUVs, the scenario has "
                f"num_agents={e.num_agents}"
            )
        if not np.allclose(self.starts_m, np.asarray(e.starts(), dtype=np.float64)):
            raise DataError("the plan's routes start elsewhere than the scenario's AUV starts")
        for i, (start, w) in enumerate(zip(self.starts_m, self.waypoints, strict=True)):
            if w.ndim != 2 or w.shape[1] != 3 or not np.isfinite(w).all():
                raise DataError(f"route {i}: waypoints must be finite (step, x_m, y_m) rows")
            steps = w[:, 0]
            if len(w) and (steps[0] < 1 or (np.diff(steps) <= 0).any() or (steps % 1).any()):
                raise DataError(f"route {i}: waypoint steps must be whole and increasing from 1")
            late = np.flatnonzero(steps > e.max_steps)
            if late.size:
                j = int(late[0])
                raise DataError(
                    f"route {i}: waypoint {j} is at step {steps[j]:.0f}, past max_steps="
                    f"{e.max_steps}: every waypoint lies within the episode"
                )
            if ((w[:, 1:] < 0) | (w[:, 1:] > e.area_m)).any():
                raise DataError(f"route {i}: a waypoint lies outside D = [0, {e.area_m:g}]^2 m")
            pts = np.vstack([start, w[:, 1:]])
            dt = np.diff(np.concatenate([[0.0], steps]))
            speed = np.linalg.norm(np.diff(pts, axis=0), axis=1) / np.maximum(dt, 1.0)
            fast = np.flatnonzero(speed > self.max_move_m * (1 + SPEED_TOLERANCE))
            if fast.size:
                j = int(fast[0])
                raise DataError(
                    f"route {i}: the leg to waypoint {j} needs {speed[j]:.1f} m a step, more than "
                    f"the {self.max_move_m:g} m a step of max_speed_mps"
                )
        pos = self.positions_m(max(self.last_step, 1))
        if self.num_agents > 1 and e.min_separation_m > 0:
            gap = np.linalg.norm(pos[:, :, None] - pos[:, None, :], axis=3)  # [T+1, N, N]
            gap[:, np.arange(self.num_agents), np.arange(self.num_agents)] = np.inf
            close = np.argwhere(gap < e.min_separation_m)
            if close.size:
                t, a, b = (int(v) for v in close[0])
                raise DataError(
                    f"routes {a} and {b} come {gap[t, a, b]:.1f} m apart at step {t}, closer than "
                    f"min_separation_m={e.min_separation_m:g} (the world would cancel the moves)"
                )


def fly_step(pos_m: np.ndarray, actions: np.ndarray, max_move_m: float, area_m: float):
    """One step of commanded moves [B, N, 2] from ``pos_m`` [B, N, 2]: the world's own move
    (:func:`matsmi.sim.kinematics.move`; a plan never needs a move cancelled)."""
    return kinematics.move(pos_m, actions, max_move_m, area_m)[0]


def plan_from_positions(
    positions_m: np.ndarray, max_move_m: float, area_m: float, tolerance_m: float = 1e-6
) -> SearchPlan:
    """Routes through per-step positions [T+1, N, 2]: a waypoint wherever the velocity changes
    (so a straight stretch at constant speed is one leg); trailing holds are dropped."""
    positions_m = np.asarray(positions_m, dtype=np.float64)
    routes = []
    for i in range(positions_m.shape[1]):
        p = positions_m[:, i]
        vel = np.diff(p, axis=0)  # [T, 2] move of step t + 1
        moving = np.flatnonzero(np.abs(vel).max(axis=1) > tolerance_m)
        last = int(moving[-1]) + 1 if moving.size else 0  # step of the final arrival
        keep = [
            t
            for t in range(1, last + 1)
            if t == last or np.abs(vel[t] - vel[t - 1]).max() > tolerance_m
        ]
        routes.append(np.array([[t, *p[t]] for t in keep], dtype=np.float64).reshape(-1, 3))
    return SearchPlan(positions_m[0].copy(), tuple(routes), float(max_move_m), float(area_m))


def fly_policy_routes(policy, config: ScenarioConfig, num_steps: int) -> np.ndarray:
    """[num_steps + 1, N, 2] positions a route-following policy (one that reads only its own
    observed position, like ``spiral`` and ``sweep``) flies without position noise."""
    from matsmi.sim.observations import ObservationBuilder

    e = config.env
    builder = ObservationBuilder(config, coords_only=True)
    max_move_m = e.max_speed_mps * e.step_s
    pos = np.asarray(e.starts(), dtype=np.float64)[None]  # [1, N, 2]
    out = [pos[0].copy()]
    policy.reset(np.ones(1, dtype=bool))
    for t in range(num_steps):
        obs = builder.build(pos, np.array([t]), None)
        pos = fly_step(pos, np.asarray(policy.act(obs), dtype=np.float64), max_move_m, e.area_m)
        out.append(pos[0].copy())
    return np.stack(out)


def routes_json(plan: SearchPlan) -> list[list[list[float]]]:
    """Routes as plain lists of [step, x_m, y_m]."""
    return [[[int(r[0]), float(r[1]), float(r[2])] for r in w] for w in plan.waypoints]


def plan_from_json(
    routes: Sequence, starts_m: np.ndarray, max_move_m: float, area_m: float
) -> SearchPlan:
    """The inverse of :func:`routes_json`; shapes are checked here, values by ``check``."""
    arrays = []
    for i, route in enumerate(routes):
        w = np.asarray(route, dtype=np.float64)
        if w.size == 0:
            w = w.reshape(0, 3)
        if w.ndim != 2 or w.shape[1] != 3:
            raise DataError(f"route {i}: waypoints must be [step, x_m, y_m] rows")
        arrays.append(w)
    starts = np.asarray(starts_m, dtype=np.float64)
    if starts.shape != (len(arrays), 2):
        raise DataError(
            f"starts_m must hold one (x_m, y_m) pair per route ({len(arrays)} routes), not an "
            f"array of shape {starts.shape}"
        )
    return SearchPlan(starts, tuple(arrays), max_move_m, area_m)
