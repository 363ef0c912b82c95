"""The planning objective, computed exactly on a sample of target futures (docs/design.md,
"Optimal search plans").

A plan is N AUV positions per step, ``positions_m`` [T+1, N, 2] (row 0 the starts). On a sample
of K target tracks drawn from the scenario's own generator
(:class:`matsmi.sim.futures.FutureSampler`) this module says, with the world's own rules
(:mod:`matsmi.sim.world`, steps 3-4) and the sonar's own tests and beam draw
(:mod:`matsmi.sim.sonar`), which tracks the plan detects and when:

- detection is tested at the end of every step t = 1..max_steps on true positions: ``disk``
  finds a target within ``sonar_range_m`` (inclusive) of an AUV; ``sector_scan`` also needs the
  target's bearing inside the arc the AUV's beam swept that step, from the beam's start bearing,
  which the world draws per episode and AUV from (seed, episode id): the sample's episode ids
  give the very bearings the world would use (at step t the beam starts ``(t - 1) * arc``
  past it, where the world turns it by ``arc`` modulo a full turn each step: the same bearing
  to rounding);
- a track outside D at step t and not detected at t ends its episode: a later pass over where
  it would have been does not count (detection wins when both happen in one step);
- the search time is the detection step for a success and ``max_steps`` for every failure
  (docs/design.md, "The world"), so the expected search time here is the AST the world reports.

The work is vectorised over tracks and steps, and only tracks still running are tested: this is
the optimiser's inner loop.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from matsmi.config import ScenarioConfig
from matsmi.sim import sonar
from matsmi.sim.futures import TargetFutures

NEVER = np.iinfo(np.int64).max // 4
"""Step of an event that does not happen (a track never detected, never leaving D)."""

_CHUNK_STEPS = 32  # steps tested together (memory: K x chunk x N distances)


@dataclass(frozen=True)
class PlanningSample:
    """Target futures prepared for scoring plans of one scenario.

    ``exit_step[k]`` is the first step t >= 1 at which track k is outside D (``NEVER`` if it
    stays inside for ``max_steps`` steps); a detection at a later step does not count.
    """

    track_m: np.ndarray  # [K, T+1, 2]
    exit_step: np.ndarray  # [K] int64
    episode_ids: np.ndarray  # [K] int64
    seed: int
    max_steps: int
    area_m: float
    range_m: float
    beam_start_rad: np.ndarray | None  # [K, N] sector_scan only: each beam's start bearing
    arc_rad: float

    @property
    def num_tracks(self) -> int:
        return len(self.exit_step)

    def deadline(self) -> np.ndarray:
        """[K] last step at which a detection of each track counts."""
        return np.minimum(self.exit_step, self.max_steps)

    def subset(self, index: np.ndarray) -> PlanningSample:
        """The sample restricted to tracks ``index`` [K']."""
        beams = None if self.beam_start_rad is None else self.beam_start_rad[index]
        return PlanningSample(
            self.track_m[index],
            self.exit_step[index],
            self.episode_ids[index],
            self.seed,
            self.max_steps,
            self.area_m,
            self.range_m,
            beams,
            self.arc_rad,
        )


def exit_steps(track_m: np.ndarray, area_m: float) -> np.ndarray:
    """[K] first step t >= 1 at which each track [K, T+1, 2] is outside [0, area_m]^2."""
    outside = ((track_m < 0.0) | (track_m > area_m)).any(axis=2)  # [K, T+1]
    outside[:, 0] = False  # the world tests endings after a step, never at the start
    return np.where(outside.any(axis=1), outside.argmax(axis=1), NEVER).astype(np.int64)


def prepare_sample(
    config: ScenarioConfig, futures: TargetFutures, seed: int, dtype: type = np.float64
) -> PlanningSample:
    """A :class:`PlanningSample` of ``futures`` (drawn with ``seed``) for ``config``; exact
    scoring needs float64, the optimiser's proposal sample may be float32 (half the memory)."""
    e = config.env
    track = np.asarray(futures.track_m, dtype=dtype)
    if track.shape[1] < e.max_steps + 1:
        raise ValueError(
            f"futures hold {track.shape[1] - 1} steps, the scenario needs max_steps={e.max_steps}"
        )
    track = track[:, : e.max_steps + 1]
    beams = None
    arc = 2 * math.pi
    if e.sonar == "sector_scan":
        arc = sonar.sweep_arc_rad(e)
        beams = sonar.beam_start_bearings(int(seed), futures.episode_ids, e.num_agents)
    return PlanningSample(
        track_m=track,
        exit_step=exit_steps(track, e.area_m),
        episode_ids=np.asarray(futures.episode_ids, dtype=np.int64),
        seed=int(seed),
        max_steps=e.max_steps,
        area_m=e.area_m,
        range_m=e.sonar_range_m,
        beam_start_rad=beams,
        arc_rad=arc,
    )


def first_detections(
    sample: PlanningSample, positions_m: np.ndarray, agents: np.ndarray | None = None
) -> np.ndarray:
    """[N', K] first step each AUV (of ``agents``, default all) detects each track within its
    deadline, ``NEVER`` if it does not. ``positions_m`` [T+1, N, 2]; steps past T+1 hold."""
    positions_m = _full_length(positions_m, sample.max_steps)
    agents = np.arange(positions_m.shape[1]) if agents is None else np.asarray(agents)
    out = np.full((len(agents), sample.num_tracks), NEVER, dtype=np.int64)
    deadline = sample.deadline()
    for row, agent in enumerate(agents):
        todo = np.flatnonzero(deadline >= 1)
        for t0 in range(1, sample.max_steps + 1, _CHUNK_STEPS):
            todo = todo[deadline[todo] >= t0]
            if todo.size == 0:
                break
            t1 = min(t0 + _CHUNK_STEPS, sample.max_steps + 1)
            gap = sample.track_m[todo, t0:t1] - positions_m[None, t0:t1, agent]  # [A, C, 2]
            dx, dy = gap[..., 0], gap[..., 1]
            hit = sonar.offsets_in_range(dx, dy, sample.range_m)  # [A, C]
            steps = np.arange(t0, t1)
            hit &= steps[None, :] <= deadline[todo, None]
            if sample.beam_start_rad is not None:
                start = sample.beam_start_rad[todo, agent, None] + (steps - 1) * sample.arc_rad
                hit &= sonar.offsets_in_sweep(dx, dy, start, sample.arc_rad)
            found = hit.any(axis=1)
            out[row, todo[found]] = t0 + hit[found].argmax(axis=1)
            todo = todo[~found]
    return out


@dataclass(frozen=True)
class Outcome:
    """What a plan does on a sample: per track, the detection step (``NEVER`` if missed)."""

    detection_step: np.ndarray  # [K] int64
    max_steps: int

    @property
    def found(self) -> np.ndarray:
        return self.detection_step <= self.max_steps

    @property
    def pod(self) -> float:
        """Probability of detection: the sample's ASSR."""
        return float(self.found.mean())

    @property
    def search_time(self) -> np.ndarray:
        """[K] steps: the detection step, or ``max_steps`` for every failure (docs/design.md, "The world")."""
        return np.where(self.found, self.detection_step, self.max_steps)

    @property
    def expected_search_time(self) -> float:
        """The AST the world would report on the sample's episodes."""
        return float(self.search_time.mean())

    def pod_curve(self) -> np.ndarray:
        """[max_steps + 1] fraction of tracks detected by step n."""
        counts = np.bincount(self.detection_step[self.found], minlength=self.max_steps + 1)
        return np.cumsum(counts[: self.max_steps + 1]) / len(self.detection_step)

    def score(self) -> tuple[int, int]:
        """Ordering of plans: more detections first, then the shorter total search time."""
        return int(self.found.sum()), -int(self.search_time.sum())


def evaluate_plan(sample: PlanningSample, positions_m: np.ndarray) -> Outcome:
    """The plan's outcome on the sample (module docstring: the world's rules exactly)."""
    first = first_detections(sample, positions_m)
    return Outcome(first.min(axis=0), sample.max_steps)


def _full_length(positions_m: np.ndarray, max_steps: int) -> np.ndarray:
    """Positions [max_steps + 1, N, 2]: a shorter plan holds its last positions."""
    positions_m = np.asarray(positions_m, dtype=np.float64)
    if positions_m.ndim != 3 or positions_m.shape[2] != 2:
        raise ValueError(f"positions_m must be [T+1, N, 2], got shape {positions_m.shape}")
    missing = max_steps + 1 - len(positions_m)
    if missing <= 0:
        return positions_m[: max_steps + 1]
    return np.concatenate([positions_m, np.repeat(positions_m[-1:], missing, axis=0)], axis=0)
