"""Drawing one evaluated episode as the paper's search-path figures (Figures 5-7).

The drawing itself is :mod:`matsmi.render` (shared with the PettingZoo env's ``rgb_array``); this
module flies the episode with a policy resolved like every evaluation, which is why it lives in
the evaluation layer.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from matsmi.config import ScenarioConfig, check_int
from matsmi.evaluation.evaluate import build_policy
from matsmi.policies.rollout import record_episode
from matsmi.render import draw_episode, save_gif, save_png
from matsmi.sim.world import World


def render_policy_episode(
    spec: str, config: ScenarioConfig, seed: int, episode: int, out: Path
) -> tuple[str, str]:
    """Draw episode ``episode`` of seed ``seed`` flown by ``spec`` (a planner, ``oracle`` or a
    trained run) like the paper's Figures 5-7: a PNG of the whole episode, or a GIF of it.

    ``config`` must already be the policy's own scenario (``scenario_for``). Returns the
    policy's name and the episode's outcome in words.
    """
    check_int("episode", episode, 0, 2**63 - 1)
    out = Path(out)
    world = World(config, num_envs=1, seed=seed)
    actor = build_policy(spec, config, world, seed)
    auv, target, records = record_episode(world, actor, seed, episode)
    found = bool(records.found[0])
    steps = len(auv) - 1
    name = getattr(actor, "name", spec)
    outcome = (
        f"found at step {steps}"
        if found
        else ("target left D" if records.left_area[0] else "not found")
    )
    e = config.env

    def frame(upto: int) -> np.ndarray:
        return draw_episode(
            e.area_m,
            auv[: upto + 1],
            target[: upto + 1],
            e.sonar_range_m,
            found_at_m=target[upto] if found and upto == steps else None,
            shade_coverage=True,
            title=f"{name}, {config.name}, seed {seed}, episode {episode}: "
            + (outcome if upto == steps else f"step {upto}"),
        )

    if out.suffix == ".gif":
        stride = max(1, steps // 60)
        save_gif([frame(k) for k in [*range(0, steps, stride), steps]], out)
    else:
        save_png(frame(steps), out)
    return name, outcome
