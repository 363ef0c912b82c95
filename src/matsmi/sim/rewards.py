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
"""

from __future__ import annotations

import numpy as np

from matsmi.config import ScenarioConfig

TERMS = ("target", "wall", "new_cells", "revisits", "step", "exit")


def reward_terms(
    config: ScenarioConfig,
    t: np.ndarray,
    detected_by: np.ndarray,
    wall_bump: np.ndarray,
    new_cells: np.ndarray | None,
    revisits: np.ndarray | None,
    left_area: np.ndarray,
) -> dict[str, np.ndarray]:
    """Reward terms as paid to each agent: name -> [B, N] float64.

    t [B] the step just taken; detected_by, wall_bump [B, N] bool; new_cells, revisits [B, N]
    cell credits (None when the scenario keeps no exploration map); left_area [B] bool, the
    target left D unfound this step. The terms are rows of one [K, B, N] array, so summing
    them is a single reduction.
    """
    r, e = config.reward, config.env
    b, n = detected_by.shape
    stacked = np.zeros((len(TERMS), b, n))  # [K, B, N], one row per term
    hits = detected_by.sum(axis=1, keepdims=True)  # [B, 1]
    if hits.any():
        payout = r.target_reward + r.target_early_bonus * (1.0 - t / e.max_steps)  # [B]
        stacked[0] = detected_by * (payout[:, None] / np.maximum(hits, 1))
    stacked[1] = -r.wall_penalty * wall_bump
    if new_cells is not None:
        stacked[2] = r.new_cell_reward * new_cells
        stacked[3] = -r.revisit_penalty * revisits
    stacked[4] = -r.step_penalty
    if r.exit_penalty:
        stacked[5] = -(r.exit_penalty / n) * left_area[:, None]
    if r.shared_reward:
        stacked = np.repeat(stacked.sum(axis=2, keepdims=True), n, axis=2)
    return dict(zip(TERMS, stacked, strict=True))
