"""Reward terms (paper §3.3), each a config weight, each reported separately.

Per agent and step, before sharing:

- ``target``: on detection, ``target_reward + target_early_bonus * (1 - t / max_steps)`` (a large
  reward that grows the earlier it happens), split equally among the AUVs that detected;
- ``wall``: ``-wall_penalty`` for a wall bump (R_punish);
- ``new_cells``: ``new_cell_reward`` per newly explored map cell (credit split among the AUVs
  that explored it);
- ``revisits``: ``-revisit_penalty`` per cell explored again while still remembered;
- ``step``: ``-step_penalty`` every step;
- ``exit``: ``-exit_penalty`` split equally among the AUVs when the target leaves D unfound
  (ours, 0 by default; not in the paper).

With ``shared_reward`` (the default) every agent is paid the team's total of each term: the
search is cooperative, any AUV's detection is the team's success, and the paper's rewards are
"based on the shared exploration maps of all agents". Terms are reported as paid, so the sum of
the reported terms is exactly the reward each agent receives.

The belief reward (``reward=belief``, ours) replaces the ``target`` term: each step,
every agent is paid ``target_reward`` times the fraction of a fixed sample of K target futures
(:meth:`matsmi.sim.futures.FutureSampler.planning_sample`) that the AUVs detect this step for
the first time; a future that leaves D undetected is dropped unpaid (:class:`BeliefMass`). Over
an episode the term sums to ``target_reward`` times the sample's detected fraction, a
Monte-Carlo estimate of the probability that the team's path finds the target, without the
noise of where the one hidden target happened to be (the detection reward under the prior;
potential-based in the sense of Ng, Harada & Russell 1999). The episode still ends when the
real target is detected or leaves D, so the success rate measured is the real one.
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping
from typing import Any

import numpy as np

from matsmi.config import ScenarioConfig
from matsmi.errors import DataError
from matsmi.sim import sonar

TERMS = ("target", "wall", "new_cells", "revisits", "step", "exit")
LEAVE_STEPS = 20
"""Look-ahead of the belief features' "about to leave D" fraction, steps (40 min at 2 min)."""
NUM_BELIEF_FEATURES = 6


def reward_table(
    config: ScenarioConfig,
    t: np.ndarray,
    detected_by: np.ndarray,
    wall_bump: np.ndarray,
    new_cells: np.ndarray | None,
    revisits: np.ndarray | None,
    left_area: np.ndarray,
    belief_mass: np.ndarray | None = None,
) -> np.ndarray:
    """Reward terms as paid to each agent: [K, B, N] float64, row k the term ``TERMS[k]``.

    t [B] the step just taken; detected_by, wall_bump [B, N] bool; new_cells, revisits [B, N]
    cell credits (None when the scenario keeps no exploration map); left_area [B] bool, the
    target left D unfound this step; belief_mass [B] (``reward=belief``) the fraction of the
    belief sample detected this step (:meth:`BeliefMass.step`). The terms are rows of one
    array, so summing them is a single reduction.
    """
    r, e = config.reward, config.env
    b, n = detected_by.shape
    stacked = np.zeros((len(TERMS), b, n))  # [K, B, N], one row per term
    if np.count_nonzero(detected_by):
        hits = detected_by @ np.ones(n)  # [B] AUVs detecting (a matmul: see World._any_agent)
        payout = r.target_reward + r.target_early_bonus * (1.0 - t / e.max_steps)  # [B]
        stacked[0] = detected_by * (payout / np.maximum(hits, 1))[:, None]
    np.multiply(wall_bump, -r.wall_penalty, out=stacked[1])
    if new_cells is not None:
        np.multiply(new_cells, r.new_cell_reward, out=stacked[2])
        np.multiply(revisits, -r.revisit_penalty, out=stacked[3])
    stacked[4] = -r.step_penalty
    if r.exit_penalty:
        stacked[5] = -(r.exit_penalty / n) * left_area[:, None]
    if r.shared_reward:
        stacked = np.add.reduce(stacked, axis=2, keepdims=True).repeat(n, axis=2)
    if belief_mass is not None:  # the team's find, paid to every agent in place of ``target``
        stacked[0] = (r.target_reward * belief_mass)[:, None]
    return stacked


class RewardTerms(Mapping):
    """One step's reward terms by name: ``terms["wall"]`` is the [B, N] row of ``TERMS``' order
    in ``table`` [K, B, N] (:func:`reward_table`), a view, not a copy. Built once per world step
    and read for a few terms at most, so it holds the table instead of K views of it."""

    __slots__ = ("table",)

    def __init__(self, table: np.ndarray) -> None:
        self.table = table  # [K, B, N]

    def __getitem__(self, name: str) -> np.ndarray:
        try:
            return self.table[_TERM_ROW[name]]
        except KeyError:
            raise KeyError(f"no reward term {name!r}: the terms are {', '.join(TERMS)}") from None

    def __iter__(self) -> Iterator[str]:
        return iter(TERMS)

    def __len__(self) -> int:
        return len(TERMS)


_TERM_ROW = {name: k for k, name in enumerate(TERMS)}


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
        self._scratch: tuple[np.ndarray, np.ndarray, np.ndarray] | None = None

    def reset(self, env: np.ndarray) -> None:
        """A new episode in environments ``env`` [E]: every future is undetected again."""
        self.alive[env] = True

    def _at(self, t: np.ndarray, speed_class: np.ndarray | None) -> tuple[np.ndarray, np.ndarray]:
        """The futures' x and y [E, K] at steps ``t`` [E], each from its episode's set
        (``speed_class`` [E]; the one set when there is one)."""
        if speed_class is None or len(self.x_m) == 1:
            return self.x_m[0][t], self.y_m[0][t]
        return self.x_m[speed_class, t], self.y_m[speed_class, t]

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
        fx, fy = self._at(t, speed_class)  # [B, K]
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
        return np.count_nonzero(detected, axis=1) / self.num_tracks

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
        fx, fy = self._at(t, speed_class)  # [E, K]
        hx, hy = self._at(np.minimum(t + LEAVE_STEPS, self.x_m.shape[1] - 1), speed_class)
        mask = self.alive[env]  # [E, K] bool
        alive = mask.astype(np.float32)
        count = np.count_nonzero(mask, axis=1).astype(np.float64)  # [E]
        safe = np.maximum(count, 1.0)

        # sums over K as float32 row dot products (einsum: one pass, no [E, K] temporaries);
        # the spread from E[x^2] - E[x]^2 is good to a few metres in a 20 km square
        def mean(*planes: np.ndarray) -> np.ndarray:
            subscripts = ",".join(["ek"] * (len(planes) + 1)) + "->e"
            return np.einsum(subscripts, alive, *planes).astype(np.float64) / safe

        cx, cy = mean(fx), mean(fy)
        sx = np.sqrt(np.maximum(mean(fx, fx) - cx * cx, 0.0))
        sy = np.sqrt(np.maximum(mean(fy, fy) - cy * cy, 0.0))
        leaving = (hx < 0.0) | (hx > self.area_m) | (hy < 0.0) | (hy > self.area_m)
        leave = np.count_nonzero(leaving & mask, axis=1)
        unit = 1.0 / self.area_m
        centroid = np.stack([cx, cy], axis=1)[:, None, :]  # [E, 1, 2]
        offset = (centroid - auv_m) * unit  # [E, N, 2]
        k = 1.0 / self.num_tracks
        team = np.stack([count * k, leave * k, sx * unit, sy * unit], axis=1)  # [E, 4]
        team = np.broadcast_to(team[:, None, :], (*offset.shape[:2], 4))
        return np.concatenate([offset, team], axis=2)

    def state_dict(self) -> dict[str, Any]:
        return {"alive": self.alive.copy()}

    def load_state_dict(self, state: dict[str, Any]) -> None:
        alive = np.asarray(state["alive"], dtype=bool)
        if alive.shape != self.alive.shape:
            raise DataError(f"belief mask of shape {alive.shape}, this world {self.alive.shape}")
        self.alive = alive.copy()
