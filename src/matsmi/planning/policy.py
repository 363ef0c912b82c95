"""A policy that flies a search plan: the open-loop routes of :mod:`matsmi.planning.routes`.

The plan's commanded actions are computed once, from the routes alone; ``act`` hands out step
t's actions for every environment at step t of its episode (holding still past the plan's
end) and never reads the observations: before a detection they carry no information about the
target (docs/design.md, "Optimal search plans"), and the AUVs move exactly as commanded, so
flying the plan open-loop puts them exactly where the plan says, whatever the position noise.
"""

from __future__ import annotations

import warnings
from pathlib import Path

import numpy as np

from matsmi.config import ScenarioConfig
from matsmi.planning.routes import SearchPlan


class PlanPolicy:
    """Flies one :class:`SearchPlan` in ``num_envs`` environments of ``max_steps`` steps."""

    privileged = False

    def __init__(
        self, plan: SearchPlan, num_envs: int, max_steps: int, name: str = "optimized"
    ) -> None:
        self.name = name
        self.plan = plan
        steps = max(max_steps, plan.last_step)
        # [T + 1, N, 2]: the plan's actions, then one row of zeros for every step past its end.
        self.actions = np.concatenate([plan.actions(steps), np.zeros((1, plan.num_agents, 2))])
        self.steps = np.zeros(num_envs, dtype=np.int64)  # [B] steps taken in each episode

    def reset(self, mask: np.ndarray) -> None:
        self.steps[np.asarray(mask, dtype=bool)] = 0

    def act(self, observations: np.ndarray) -> np.ndarray:
        """Observations [B, N, obs_dim] (unread) -> the plan's actions [B, N, 2]."""
        if len(observations) != len(self.steps):
            raise ValueError(
                f"the plan policy was built for {len(self.steps)} environments, "
                f"got observations of {len(observations)}"
            )
        actions = self.actions[np.minimum(self.steps, len(self.actions) - 1)]
        self.steps += 1
        return actions


def plan_file_policy(path: Path, config: ScenarioConfig, num_envs: int) -> PlanPolicy:
    """The policy flying the plan file ``path`` in ``config`` (``--policy plan.json``).

    A plan made for another drift than ``config``'s is flown (that is how a plan's robustness
    to the drift model is measured) with a warning naming what differs."""
    from matsmi.planning.plan_file import load_plan

    plan_file, differences = load_plan(path, config)
    if differences:
        warnings.warn(
            f"plan file {str(path)!r} was planned for another drift: {'; '.join(differences)}",
            stacklevel=2,
        )
    return PlanPolicy(plan_file.plan, num_envs, config.env.max_steps, name=f"plan {path.name}")


def optimized_policy(config: ScenarioConfig, num_envs: int, seed: int) -> PlanPolicy:
    """``--policy optimized``: the scenario's plan from the cache, planned (with a progress bar
    on stderr) when it is not there yet (:func:`matsmi.planning.cache.cached_plan`)."""
    from tqdm import tqdm

    from matsmi.planning.cache import cached_plan
    from matsmi.planning.optimize import OptimizerSettings

    settings = OptimizerSettings()
    total = settings.ascents * settings.rounds * config.env.num_agents
    with tqdm(total=total, desc="planning optimized", unit="route", leave=False) as bar:
        plan_file, _, _ = cached_plan(config, seed=seed, settings=settings, on_step=_tick(bar))
    return PlanPolicy(plan_file.plan, num_envs, config.env.max_steps)


def _tick(bar):
    """An optimiser callback advancing ``bar`` by one route."""

    def on_step(record: dict) -> None:
        bar.update(1)

    return on_step
