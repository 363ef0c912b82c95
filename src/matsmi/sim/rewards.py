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
the first time; a future that leaves D undetected is dropped unpaid
(:class:`matsmi.sim.belief.BeliefMass`). Over an episode the term sums to ``target_reward``
times the sample's detected fraction, a Monte-Carlo estimate of the probability that the
team's path finds the target, without the noise of where the one hidden target happened to be
(the detection reward under the prior; potential-based in the sense of Ng, Harada & Russell
1999). The episode still ends when the
real target is detected or leaves D, so the success rate measured is the real one.
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping

import numpy as np

from matsmi.config import ScenarioConfig

TERMS = ("target", "wall", "new_cells", "revisits", "step", "exit")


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
    belief sample detected this step (:meth:`matsmi.sim.belief.BeliefMass.step`). The terms
    are rows of one array, so summing them is a single reduction.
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
