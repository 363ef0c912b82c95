"""A policy that flies a search plan: the open-loop routes of :mod:`matsmi.planning.routes`.

The plan's commanded actions are computed once, from the routes alone; ``act`` hands out step
t's actions for every environment at step t of its episode (holding still past the plan's
end) and never reads the observations: before a detection they carry no information about the
target (docs/design.md, "Optimal search plans"), and the AUVs move exactly as commanded, so
flying the plan open-loop puts them exactly where the plan says, whatever the position noise.
With ``start_spread_m`` an episode's AUVs start away from the plan's starts and the same
commands fly the plan's routes shifted by the start offset (clipped at the walls of D).

In a scenario whose speed class varies per episode (``target_speed_choices``), ``optimized``
is the one plan for the scenario's whole prior (every class mixed), and
``optimized-per-speed`` flies, in each episode, the plan made for that episode's class, read
from the observation (``observe_target_speed``): what a search planner with a library of
plans, one per drift estimate, would do.
"""

from __future__ import annotations

import warnings
from pathlib import Path

import numpy as np

from matsmi.config import ScenarioConfig
from matsmi.planning.routes import SearchPlan


def plan_actions(plan: SearchPlan, max_steps: int) -> np.ndarray:
    """[T + 1, N, 2] the plan's commanded actions, then one row of zeros for every step past
    its end (T = the longer of ``max_steps`` and the plan)."""
    steps = max(max_steps, plan.last_step)
    return np.concatenate([plan.actions(steps), np.zeros((1, plan.num_agents, 2))])


class _EpisodeSteps:
    """Counts the steps of each environment's episode for a policy that reads (almost) no
    observation."""

    privileged = False

    def __init__(self, num_envs: int) -> None:
        self.steps = np.zeros(num_envs, dtype=np.int64)  # [B] steps taken in each episode

    def reset(self, mask: np.ndarray) -> None:
        self.steps[np.asarray(mask, dtype=bool)] = 0

    def _check(self, observations: np.ndarray) -> None:
        if len(observations) != len(self.steps):
            raise ValueError(
                f"the plan policy was built for {len(self.steps)} environments, "
                f"got observations of {len(observations)}"
            )


class PlanPolicy(_EpisodeSteps):
    """Flies one :class:`SearchPlan` in ``num_envs`` environments of ``max_steps`` steps."""

    def __init__(
        self, plan: SearchPlan, num_envs: int, max_steps: int, name: str = "optimized"
    ) -> None:
        super().__init__(num_envs)
        self.name = name
        self.plan = plan
        self.actions = plan_actions(plan, max_steps)  # [T + 1, N, 2]

    def act(self, observations: np.ndarray) -> np.ndarray:
        """Observations [B, N, obs_dim] (unread) -> the plan's actions [B, N, 2]."""
        self._check(observations)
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

    from matsmi.planning.cache import cached_plan, planning_samples
    from matsmi.planning.optimize import OptimizerSettings

    settings = OptimizerSettings()
    total = settings.ascents * settings.rounds * config.env.num_agents
    with tqdm(total=total, desc="planning optimized", unit="route", leave=False) as bar:
        plan_file, _, _ = cached_plan(
            config,
            samples=planning_samples(config),
            seed=seed,
            settings=settings,
            on_step=_tick(bar),
        )
    return PlanPolicy(plan_file.plan, num_envs, config.env.max_steps)


class PlanLibraryPolicy(_EpisodeSteps):
    """Flies, in every environment, the plan of the running episode's speed class.

    ``plans[c]`` is the plan of class c of ``speed_classes_mps``; the class is decoded from the
    last observation entry (``observe_target_speed``: speed / max_speed_mps) at each episode's
    first step, and held for the episode.
    """

    def __init__(
        self,
        plans: list[SearchPlan],
        speed_classes_mps: tuple[float, ...],
        max_speed_mps: float,
        num_envs: int,
        max_steps: int,
        name: str = "optimized-per-speed",
    ) -> None:
        super().__init__(num_envs)
        self.name = name
        each = [plan_actions(p, max_steps) for p in plans]
        width = max(len(a) for a in each)
        # [C, T + 1, N, 2]: every plan padded with hold rows to one length
        self.actions = np.stack(
            [np.concatenate([a, np.zeros((width - len(a), *a.shape[1:]))]) for a in each]
        )
        self.classes_mps = np.asarray(speed_classes_mps)  # [C]
        self.max_speed_mps = float(max_speed_mps)
        self.speed_class = np.zeros(num_envs, dtype=np.int64)  # [B]

    def act(self, observations: np.ndarray) -> np.ndarray:
        """Observations [B, N, obs_dim] (only the speed entry read) -> actions [B, N, 2]."""
        self._check(observations)
        first = self.steps == 0
        if np.count_nonzero(first):
            speed = observations[first, 0, -1].astype(np.float64) * self.max_speed_mps  # [K]
            gap = np.abs(speed[:, None] - self.classes_mps[None])  # [K, C]
            self.speed_class[first] = gap.argmin(axis=1)
        step = np.minimum(self.steps, self.actions.shape[1] - 1)
        self.steps += 1
        return self.actions[self.speed_class, step]


def optimized_per_speed_policy(
    config: ScenarioConfig, num_envs: int, seed: int
) -> PlanLibraryPolicy:
    """``--policy optimized-per-speed``: one cached plan per speed class of the scenario (each
    planned for that class alone), flown by the episode's observed class."""
    from matsmi.errors import ConfigError
    from matsmi.sim.world import speed_class_scenarios

    classes = config.drift.speed_classes()
    if not config.env.observe_target_speed or classes is None:
        raise ConfigError(
            "optimized-per-speed picks a plan by the episode's speed class: it needs "
            "--set observe_target_speed=true and a target speed (or target_speed_choices)"
        )
    plans = [optimized_policy(c, 1, seed).plan for c in speed_class_scenarios(config)]
    e = config.env
    return PlanLibraryPolicy(plans, classes, e.max_speed_mps, num_envs, e.max_steps)


def listening_config(config: ScenarioConfig) -> ScenarioConfig:
    """The scenario whose ``optimized`` plan is the open-loop start of a searcher that listens
    for a beacon: the sonar's range raised to the hearing range R (``pinger_range_m``, where a
    step hears the beacon half the time), the plan of ``heard-is-found``
    (docs/results/information.md).

    Before any evidence a step gains by hearing the beacon as well as by seeing the target, and
    once it is heard the chase finds most targets, so the plan should be the one that hears
    soonest: the optimiser's plan for a disk of R spreads the AUVs over what they can hear
    instead of over what the 1 km sonar sees (measured on 1 000 episodes of seed 7: `replan`
    +2.7 and +0.7 points at 1 and 3 m/s in the pinger world, +11.8 in both shipped cases)."""
    e = config.env
    assert e.pinger_range_m is not None
    return config.replace(sonar_range_m=max(e.sonar_range_m, e.pinger_range_m))


def replan_policy(config: ScenarioConfig, num_envs: int, seed: int):
    """``--policy replan`` (:mod:`matsmi.policies.planners.replan`): the ``optimized`` plan of
    :func:`listening_config` (from the plan cache: the beacon is not part of its key,
    :data:`matsmi.config.OBSERVATION_FIELDS`) as the open-loop start, particle shapes from the
    planning sample of the same seed."""
    from matsmi.policies.planners.replan import PingEvidence, Replan
    from matsmi.sim.futures import FutureSampler

    PingEvidence(config)  # refuse a scenario without a beacon before planning
    actions, plan_m = _plan_arrays(listening_config(config), seed, Replan.HORIZON_STEPS)
    track_m = FutureSampler(config).planning_sample(seed, Replan.PARTICLES).track_m
    return Replan(config, actions, plan_m, track_m, num_envs)


def current_replan_policy(config: ScenarioConfig, num_envs: int, seed: int, *, num_particles=512):
    """``--policy replan`` in the measured-currents world
    (:mod:`matsmi.policies.planners.current_replan`): the scenario's ``optimized`` plan as the
    open-loop start, particles at the planning sample's starts, the filter's posterior."""
    from matsmi.policies.planners.current_replan import CurrentReplan, FilterCurrents, prior_starts

    # refuses a world without measurements first
    currents = FilterCurrents(config, num_envs, seed=seed)
    return CurrentReplan(
        config,
        *_plan_arrays(config, seed, CurrentReplan.HORIZON_STEPS),
        prior_starts(config, seed, num_particles),
        currents,
        num_envs,
    )


def informed_policy(world, seed: int, *, num_particles: int = 512):
    """``--policy informed`` (PRIVILEGED: it reads the world's true current): the measured-
    currents searcher moving its particles with the truth, with ``replan``'s plan and starts."""
    from matsmi.policies.planners.current_replan import Informed, TrueCurrents, prior_starts

    config = world.config
    currents = TrueCurrents(world, seed)  # refuses a world without measurements first
    return Informed(
        config,
        *_plan_arrays(config, seed, Informed.HORIZON_STEPS),
        prior_starts(config, seed, num_particles),
        currents,
        world.num_envs,
    )


def shifted_plan_policy(
    config: ScenarioConfig, num_envs: int, seed: int, world=None, *, informed=False
):
    """``--policy shifted-plan`` (:mod:`matsmi.policies.planners.shifted_plan`): the
    ``optimized`` plan moved with the drift ``replan``'s belief learns. With ``world``
    (PRIVILEGED) the targets' true lead displacement, and with ``informed`` the belief moved
    by the true current too."""
    from matsmi.policies.planners.shifted_plan import ShiftedPlan, check_shifted_plan

    check_shifted_plan(config)  # before the plan is made
    if informed and world is None:
        raise ValueError("the informed shifted plan reads the true current: give the world")
    if informed:
        belief = informed_policy(world, seed)
    else:
        belief = current_replan_policy(config, num_envs, seed)
    return ShiftedPlan(belief, world)


def _plan_arrays(config: ScenarioConfig, seed: int, horizon: int) -> tuple[np.ndarray, np.ndarray]:
    """The scenario's ``optimized`` plan as the closed-loop searchers take it: its commands
    [T + 1, N, 2] and the positions they fly to [T + horizon + 2, N, 2]."""
    plan = optimized_policy(config, 1, seed).plan
    steps = config.env.max_steps
    return plan_actions(plan, steps), plan.positions_m(steps + horizon + 1)


def _tick(bar):
    """An optimiser callback advancing ``bar`` by one route."""

    def on_step(record: dict) -> None:
        bar.update(1)

    return on_step
