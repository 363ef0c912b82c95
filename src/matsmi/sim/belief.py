"""The belief sample: which of K fixed target futures the AUVs have not yet detected, per
environment, and the features the policies observe of it (docs/design.md, "Belief features").

The sample is drawn once per world from the scenario's own prior
(:meth:`matsmi.sim.futures.FutureSampler.planning_sample`); the belief reward
(``reward=belief``, :mod:`matsmi.sim.rewards`) pays the fraction first detected each step, and
``observe_belief`` adds :data:`NUM_BELIEF_FEATURES` features per agent
(:mod:`matsmi.sim.observations`). Detection is the world's own sonar test
(:mod:`matsmi.sim.sonar`), on float32 offsets.

Information before detection weighs the futures (:meth:`BeliefMass.weigh`): in the pinger
world each step multiplies every future's weight by the likelihood of what the AUVs heard were
the target on it (:func:`matsmi.sim.pinger.likelihood`), so the features and the reward are of
the posterior, not the prior (Bayes on a fixed sample: importance weights, Stone 1975, §2.2).
Without evidence every weight stays 1 and every value is the unweighted count's, bit for bit.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from matsmi.errors import DataError
from matsmi.sim import sonar
from matsmi.sim.exploration import NUM_DIRECTIONS, sector_of

LEAVE_STEPS = 20
"""Look-ahead of the belief features' "about to leave D" fraction, steps (40 min at 2 min)."""
NUM_BELIEF_FEATURES = 6
"""Features per agent of :meth:`BeliefMass.features`."""
NUM_SECTOR_FEATURES = 2 * NUM_DIRECTIONS
"""Features per agent of :meth:`BeliefMass.sectors`: 8 shares, then 8 distance-discounted shares."""


class BeliefMass:
    """Which of K fixed target futures are still undetected and inside D, per environment.

    ``track_m`` [K, T+1, 2] (row t = the futures' positions after step t) is shared by every
    environment and episode (or [C, K, T+1, 2], one set per speed class); the mask ``alive``
    [B, K] bool is B * K bytes (256 kB at B = 1 024, K = 256), the step's scratch arrays
    9 * N * B * K bytes (9.4 MB at N = 4), allocated once. Detection uses the world's sonar
    model on the true AUV positions.
    """

    def __init__(
        self, track_m: np.ndarray, num_envs: int, area_m: float, sonar_range_m: float
    ) -> None:
        # track_m [K, T+1, 2], or [C, K, T+1, 2]: K futures per speed class (an episode of
        # class c is paid on the c-th set). float32 coordinate planes [C, T+1, K]: metres to 1 mm
        # in a 20 km square, and half the memory traffic of the [N, B, K] distance test, the
        # whole cost of this reward.
        track_m = np.asarray(track_m)
        if track_m.ndim == 3:
            track_m = track_m[None]
        self.x_m = np.ascontiguousarray(np.swapaxes(track_m[..., 0], 1, 2), dtype=np.float32)
        self.y_m = np.ascontiguousarray(np.swapaxes(track_m[..., 1], 1, 2), dtype=np.float32)
        self.num_tracks = track_m.shape[1]
        self.area_m = float(area_m)
        self.range_m = float(sonar_range_m)
        self.alive = np.ones((num_envs, self.num_tracks), dtype=bool)  # [B, K]
        # [B, K] each future's likelihood of the evidence so far, rescaled to a largest weight
        # of 1 (ratios are what count); 1 everywhere without evidence
        self.weight = np.ones((num_envs, self.num_tracks))
        self._scratch: tuple[np.ndarray, np.ndarray, np.ndarray] | None = None

    def reset(self, env: np.ndarray, speed_class: np.ndarray | None = None) -> None:
        """A new episode in environments ``env`` [E] (of speed classes ``speed_class`` [E],
        which fixed futures need not know): every future is undetected again."""
        self.alive[env] = True
        self.weight[env] = 1.0

    def positions(self, t: np.ndarray, speed_class: np.ndarray | None = None) -> np.ndarray:
        """[B, K, 2] float32 the futures' positions at steps ``t`` [B], metres."""
        fx, fy = self._at(slice(None), t, speed_class)
        return np.stack([fx, fy], axis=2)

    def positions_ahead(self, t: np.ndarray, speed_class: np.ndarray | None = None) -> np.ndarray:
        """[B, K, 2] float32 where the futures are :data:`LEAVE_STEPS` steps after ``t`` [B]
        (the "about to leave D" feature's look-ahead), metres."""
        fx, fy = self._ahead(slice(None), t, speed_class)
        return np.stack([fx, fy], axis=2)

    def weigh(self, likelihood: np.ndarray) -> None:
        """Multiply the weights [B, K] by ``likelihood`` [B, K] (>= 0: the probability of the
        step's evidence were the target on each future), then rescale each environment's so
        the largest is 1 (the ratios are the posterior; no weight overflows, and the total
        stays >= 1). An environment whose every alive future the evidence rules out, or
        weighs below 1e-308 of a detected one, reads an empty belief (alive fraction 0) until
        the episode ends: the sample cannot hold the truth."""
        self.weight *= likelihood
        top = self.weight.max(axis=1, keepdims=True)  # [B, 1]
        np.divide(self.weight, top, out=self.weight, where=top > 0)

    def _at(
        self, env: np.ndarray | slice, t: np.ndarray, speed_class: np.ndarray | None
    ) -> tuple[np.ndarray, np.ndarray]:
        """The futures' x and y [E, K] in environments ``env`` at their steps ``t`` [E], each
        from its episode's set (``speed_class`` [E]; the one set when there is one). The
        futures are the same in every environment, so ``env`` only matters to a belief whose
        futures move per environment (:class:`matsmi.sim.current_belief.CurrentBelief`)."""
        if speed_class is None or len(self.x_m) == 1:
            return self.x_m[0][t], self.y_m[0][t]
        return self.x_m[speed_class, t], self.y_m[speed_class, t]

    def _ahead(
        self, env: np.ndarray | slice, t: np.ndarray, speed_class: np.ndarray | None
    ) -> tuple[np.ndarray, np.ndarray]:
        """The futures' x and y [E, K] :data:`LEAVE_STEPS` steps after ``t`` [E] (the last row
        of the sample past its end)."""
        return self._at(env, np.minimum(t + LEAVE_STEPS, self.x_m.shape[1] - 1), speed_class)

    def _buffers(self, n: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Agent-major [N, B, K] scratch (dx, dy, seen): contiguous slabs per agent make the
        arithmetic and the any-agent reduction 5x faster than a trailing agent axis."""
        shape = (n, *self.alive.shape)
        if self._scratch is None or self._scratch[0].shape != shape:
            f32 = np.float32
            self._scratch = (np.empty(shape, f32), np.empty(shape, f32), np.empty(shape, bool))
        return self._scratch

    def step(
        self,
        t: np.ndarray,
        auv_m: np.ndarray,
        beam_start_rad: np.ndarray | None = None,
        arc_rad: float = sonar.TWO_PI,
        speed_class: np.ndarray | None = None,
    ) -> np.ndarray:
        """The fraction [B] of the K futures detected for the first time at step ``t`` [B] by
        AUVs at ``auv_m`` [B, N, 2]; those detected or outside D leave the mask. With a sector
        scan, ``beam_start_rad`` [B, N] is each beam's bearing at the step's start;
        ``speed_class`` [B] picks each episode's set of futures (default the first)."""
        fx, fy = self._at(slice(None), t, speed_class)  # [B, K]
        auv = np.moveaxis(auv_m.astype(np.float32), 1, 0)  # [N, B, 2]
        dx, dy, seen = self._buffers(auv.shape[0])  # [N, B, K] each
        np.subtract(fx, auv[..., 0, None], out=dx)
        np.subtract(fy, auv[..., 1, None], out=dy)
        in_arc = None
        if beam_start_rad is not None and arc_rad < sonar.TWO_PI:  # before dx, dy are squared
            in_arc = sonar.offsets_in_sweep(dx, dy, beam_start_rad.T[..., None], arc_rad)
        sonar.offsets_in_range(dx, dy, self.range_m, out=seen, overwrite=True)  # [N, B, K]
        if in_arc is not None:
            seen &= in_arc
        detected = np.logical_or.reduce(seen, axis=0) & self.alive  # [B, K]
        outside = (fx < 0.0) | (fx > self.area_m) | (fy < 0.0) | (fy > self.area_m)  # [B, K]
        self.alive &= ~(detected | outside)
        # the weighted fraction; with weights 1 the count over K exactly
        found = np.sum(self.weight, axis=1, where=detected)  # [B]
        total = self.weight.sum(axis=1)  # [B], >= 1 once rescaled unless every weight is 0
        return found / np.where(total > 0.0, total, 1.0)

    def features(
        self,
        env: np.ndarray | slice,
        t: np.ndarray,
        auv_m: np.ndarray,
        speed_class: np.ndarray | None = None,
    ) -> np.ndarray:
        """[E, N, 6] a summary of the undetected mass for the environments ``env`` at step
        ``t`` [E], AUVs at ``auv_m`` [E, N, 2] (``observe_belief``; docs/design.md, "Belief
        features"): per agent the offset from it to the centroid of the futures still alive
        (x, y, / area_m); for the team the alive fraction, the fraction alive now but outside D
        :data:`LEAVE_STEPS` steps later, and the alive futures' spread (std of x and y /
        area_m). Every value is a sum over the K futures: O(E K), no [N, E, K] array."""
        t = np.asarray(t)
        fx, fy = self._at(env, t, speed_class)  # [E, K]
        hx, hy = self._ahead(env, t, speed_class)
        mask = self.alive[env]  # [E, K] bool
        weight = self.weight[env]  # [E, K]
        alive = (mask * weight).astype(np.float32)  # [E, K] each alive future's weight
        count = alive.sum(axis=1, dtype=np.float64)  # [E] (the alive count with weights 1)
        total = weight.sum(axis=1)  # [E] (K with weights 1)
        safe = np.where(count > 0.0, count, 1.0)

        # sums over K as float32 row dot products (einsum: one pass, no [E, K] temporaries);
        # the spread from E[x^2] - E[x]^2 is good to a few metres in a 20 km square
        def mean(*planes: np.ndarray) -> np.ndarray:
            subscripts = ",".join(["ek"] * (len(planes) + 1)) + "->e"
            return np.einsum(subscripts, alive, *planes).astype(np.float64) / safe

        cx, cy = mean(fx), mean(fy)
        sx = np.sqrt(np.maximum(mean(fx, fx) - cx * cx, 0.0))
        sy = np.sqrt(np.maximum(mean(fy, fy) - cy * cy, 0.0))
        leaving = (hx < 0.0) | (hx > self.area_m) | (hy < 0.0) | (hy > self.area_m)
        leave = np.einsum("ek,ek->e", leaving.astype(np.float32), alive, dtype=np.float64)
        unit = 1.0 / self.area_m
        centroid = np.stack([cx, cy], axis=1)[:, None, :]  # [E, 1, 2]
        offset = (centroid - auv_m) * unit  # [E, N, 2]
        # 1 / K times the counts with weights 1, as ever; the rescaled weights keep total >= 1
        k = 1.0 / np.where(total > 0.0, total, 1.0)  # [E]
        team = np.stack([count * k, leave * k, sx * unit, sy * unit], axis=1)  # [E, 4]
        team = np.broadcast_to(team[:, None, :], (*offset.shape[:2], 4))
        return np.concatenate([offset, team], axis=2)

    def sectors(
        self,
        env: np.ndarray | slice,
        t: np.ndarray,
        auv_m: np.ndarray,
        speed_class: np.ndarray | None = None,
    ) -> np.ndarray:
        """[E, N, 16] where the undetected mass lies around each agent, for the environments
        ``env`` at step ``t`` [E], AUVs at ``auv_m`` [E, N, 2] (``observe_belief_sectors``;
        docs/design.md, "Belief features"). For the 8 sectors of the map features
        (:func:`matsmi.sim.exploration.sector_of`, sector d centred on 45° d from east): the
        share of the alive futures' weight in it, then the same share with each future
        discounted by its distance r from the agent, ``1 - r / (sqrt(2) area_m)`` (1 on the
        agent, 0 a diagonal of D away). The first 8 sum to 1 while any future is alive (all 0
        after), and each discounted share is at most its share.

        Why: :meth:`features` gives the mass's centroid, one point. After the AUVs heard a
        beacon (or heard nothing where they listened) the posterior is a ring or an arc about
        where they were, whose centroid can lie where no mass is; eight directions tell the
        agent which way the mass is, as the map features tell it which way the unexplored
        cells are (paper §3.2.1). The work is O(E N K): one [E, N, K] pass, no Python loop."""
        fx, fy = self._at(env, np.asarray(t), speed_class)  # [E, K]
        alive = (self.alive[env] * self.weight[env]).astype(np.float32)  # [E, K]
        e, k = alive.shape
        n = auv_m.shape[1]
        auv = auv_m.astype(np.float32)
        dx = fx[:, None, :] - auv[..., 0, None]  # [E, N, K]
        dy = fy[:, None, :] - auv[..., 1, None]
        slot = sector_of(dx, dy)  # [E, N, K]
        slot += np.arange(e * n).reshape(e, n, 1) * NUM_DIRECTIONS
        near = np.square(dx, out=dx)
        near += np.square(dy, out=dy)
        np.sqrt(near, out=near)  # the distance r
        near *= np.float32(-1.0 / (np.sqrt(2.0) * self.area_m))
        near += np.float32(1.0)
        np.maximum(near, 0.0, out=near)  # a future outside D may lie farther than the diagonal
        weight = np.broadcast_to(alive[:, None, :], (e, n, k))  # [E, N, K]
        bins = e * n * NUM_DIRECTIONS
        slot = slot.ravel()
        share = np.bincount(slot, weight.ravel(), minlength=bins)
        close = np.bincount(slot, (weight * near).ravel(), minlength=bins)
        total = alive.sum(axis=1, dtype=np.float64)  # [E]
        scale = (1.0 / np.where(total > 0.0, total, 1.0))[:, None, None]
        return (
            np.concatenate(
                [share.reshape(e, n, NUM_DIRECTIONS), close.reshape(e, n, NUM_DIRECTIONS)], axis=2
            )
            * scale
        )

    def state_dict(self) -> dict[str, Any]:
        return {"alive": self.alive.copy(), "weight": self.weight.copy()}

    def load_state_dict(self, state: dict[str, Any]) -> None:
        alive = np.asarray(state["alive"], dtype=bool)
        if alive.shape != self.alive.shape:
            raise DataError(f"belief mask of shape {alive.shape}, this world {self.alive.shape}")
        self.alive = alive.copy()
        if "weight" not in state:
            raise DataError("belief state has no 'weight' (saved by an older matsmi)")
        weight = np.asarray(state["weight"], dtype=np.float64)
        if weight.shape != self.alive.shape:
            raise DataError(f"belief weights of shape {weight.shape}, this world {alive.shape}")
        self.weight = weight.copy()
