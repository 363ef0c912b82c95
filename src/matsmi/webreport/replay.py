"""Re-simulate the report's replay episodes from (scenario, policy, seed, episode id).

A report stores only a few episodes per target speed: the first ``FIRST_EPISODES`` ids of the
evaluation set, and for every ordered pair of methods (A, B) the first id among the first W
where A found the target and B did not. Each method flies episode ids 0..W-1 of the
evaluation seed in one batched world of W environments (environment b runs id b first, as in
``matsmi evaluate``, in the one loop :func:`matsmi.policies.rollout.run_episodes`), and the
chosen ones are kept.

An episode's target, drift and noise are fixed by (seed, episode id), so every method meets
the same target. Deterministic policies (spiral, sweep, the oracle, trained actors) fly the
evaluated episode again exactly in any batch. ``random`` and ``bayes`` draw from one RNG for
the whole batch, so their flight depends on the batch size: with up to ``EXACT_EPISODES``
evaluation episodes W is the evaluation's own batch (all its episodes, as ``matsmi evaluate``
and the reproduce trials run them), so they replay exactly too; beyond, W is
``WINDOW_EPISODES`` (a whole 1 000-episode batch of ``bayes`` takes minutes per speed) and
their replay is a fresh flight on the same target. The report stores the replayed and the
evaluated outcome and flags each episode where they differ: shown, not assumed away.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from matsmi.config import ScenarioConfig
from matsmi.evaluation.outputs import outcome_names

FIRST_EPISODES = 4
"""Episode ids 0..FIRST_EPISODES-1 are always replayed."""
EXACT_EPISODES = 200
"""Evaluations of up to this many episodes are replayed in their own batch (all episodes)."""
WINDOW_EPISODES = 50
"""Larger ones fly, and look for "A found, B did not" among, ids 0..WINDOW_EPISODES-1."""


def replay_batch(episodes: int) -> int:
    """W: how many first episode ids of an evaluation of ``episodes`` episodes are flown."""
    return episodes if episodes <= EXACT_EPISODES else WINDOW_EPISODES


@dataclass(frozen=True)
class Flights:
    """Episode ids 0..B-1 of one seed flown by one policy."""

    auv_m: list[np.ndarray]  # B x [T_b + 1, N, 2] true positions, step 0 = the start
    target_m: list[np.ndarray]  # B x [T_b + 1, 2]
    outcome: np.ndarray  # [B] found / left_area / time_limit
    detector: np.ndarray  # [B] index of the detecting AUV, -1 if not found


def fly_first_episodes(spec: str, config: ScenarioConfig, seed: int, count: int) -> Flights:
    """Fly episode ids 0..count-1 of ``seed`` with policy ``spec`` and record every step."""
    from matsmi.evaluation.evaluate import build_policy, scenario_for
    from matsmi.policies.rollout import run_episodes
    from matsmi.sim.world import World

    config = scenario_for(spec, config)
    world = World(config, num_envs=count, seed=seed)
    policy = build_policy(spec, config, world, seed)
    records = run_episodes(world, policy, count, seed, track=range(count))
    return Flights(
        [records.tracks[b].auv_m for b in range(count)],
        [records.tracks[b].target_m for b in range(count)],
        outcome_names(records.found, records.left_area),
        records.detector,
    )


def choose_episodes(found: dict[str, np.ndarray], first: int = FIRST_EPISODES):
    """(sorted episode ids, pairs): ids 0..first-1 and, per ordered pair (A, B), the first id
    where A found the target and B did not; ``found`` maps method -> [W] bool."""
    width = min(len(f) for f in found.values())
    ids = set(range(min(first, width)))
    pairs = []
    for a, fa in found.items():
        for b, fb in found.items():
            if a == b:
                continue
            hit = np.flatnonzero(fa[:width] & ~fb[:width])
            if hit.size:
                ids.add(int(hit[0]))
                pairs.append({"found": a, "missed": b, "episode_id": int(hit[0])})
    return sorted(ids), pairs
