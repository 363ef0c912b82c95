"""Policies by name: ``make_policy("spiral", config, num_envs, seed)``."""

from __future__ import annotations

from collections.abc import Callable

from matsmi.config import ScenarioConfig
from matsmi.errors import ConfigError
from matsmi.policies.base import Policy
from matsmi.sim.current_error import measures_currents


def _random(config: ScenarioConfig, num_envs: int, seed: int) -> Policy:
    from matsmi.policies.planners.random_heading import RandomHeading

    e = config.env
    return RandomHeading(num_envs, e.num_agents, e.area_m, e.max_speed_mps * e.step_s, seed)


def _spiral(config: ScenarioConfig, num_envs: int, seed: int) -> Policy:
    from matsmi.policies.planners.spiral import Spiral

    return Spiral(config, num_envs, seed)


def _sweep(config: ScenarioConfig, num_envs: int, seed: int) -> Policy:
    from matsmi.policies.planners.sweep import Sweep

    return Sweep(config, num_envs, seed)


def _pattern(name: str) -> Callable[[ScenarioConfig, int, int], Policy]:
    """An IAMSAR pattern, its coverage factor and frame tuned on the planning sample."""

    def build(config: ScenarioConfig, num_envs: int, seed: int) -> Policy:
        from matsmi.planning.pattern_tuning import tuned_pattern

        return tuned_pattern(name, config, num_envs, seed)

    return build


def _bayes(config: ScenarioConfig, num_envs: int, seed: int) -> Policy:
    from matsmi.policies.planners.bayes import Bayes

    return Bayes(config, num_envs, seed)


def _replan(config: ScenarioConfig, num_envs: int, seed: int) -> Policy:
    """The closed-loop searcher of the scenario's information before detection: the pinger's
    (a beacon) or the measured-currents world's (the AUVs measure the current)."""
    if config.env.pinger_range_m is not None:
        from matsmi.policies.plans import replan_policy

        return replan_policy(config, num_envs, seed)
    if not measures_currents(config):
        raise ConfigError(
            "replan needs information before detection: set pinger_range_m (--scenario "
            "pinger) so the AUVs can hear the target, or measure_currents=true with "
            "current_error=true (--scenario measured-currents) so they measure the current "
            "that carries it"
        )
    from matsmi.policies.plans import current_replan_policy

    return current_replan_policy(config, num_envs, seed)


def _shifted_plan(config: ScenarioConfig, num_envs: int, seed: int) -> Policy:
    from matsmi.policies.plans import shifted_plan_policy

    return shifted_plan_policy(config, num_envs, seed)


def _optimized(config: ScenarioConfig, num_envs: int, seed: int) -> Policy:
    from matsmi.policies.plans import optimized_policy

    return optimized_policy(config, num_envs, seed)


def _optimized_per_speed(config: ScenarioConfig, num_envs: int, seed: int) -> Policy:
    from matsmi.policies.plans import optimized_per_speed_policy

    return optimized_per_speed_policy(config, num_envs, seed)


PLANNERS: dict[str, Callable[[ScenarioConfig, int, int], Policy]] = {
    "random": _random,
    "spiral": _spiral,
    "sweep": _sweep,
    "expanding-square": _pattern("expanding-square"),
    "sector": _pattern("sector"),
    "parallel-track": _pattern("parallel-track"),
    "bayes": _bayes,
    "optimized": _optimized,
    "optimized-per-speed": _optimized_per_speed,
    "replan": _replan,
    "shifted-plan": _shifted_plan,
}
VARYING_ONLY = ("optimized-per-speed",)
"""Planners that differ from the others only in a scenario whose speed class varies."""
INFORMED_ONLY = ("replan",)
"""Planners that use information before detection: only where the AUVs can hear the target
or measure the current that carries it."""
CASE_CURRENTS_ONLY = ("shifted-plan",)
"""Planners that shift each particle's forecast track: only where the AUVs measure the current
and the targets follow particle tracks (a search case)."""


def planner_names(config: ScenarioConfig | None = None) -> list[str]:
    """Every planner; given a scenario, those ``--policy all`` flies in it (the per-speed plans
    only where the speed class varies per episode and is observed, ``replan`` only where the
    target carries a beacon or the AUVs measure the current, ``shifted-plan`` only where they
    measure it in a search case, the spiral only where the AUVs start at the corners of D)."""
    if config is None:
        return list(PLANNERS)
    from matsmi.policies.planners.spiral import spiral_applies

    varying = config.drift.target_speed_choices is not None and config.env.observe_target_speed
    names = [name for name in PLANNERS if varying or name not in VARYING_ONLY]
    if config.env.pinger_range_m is None and not measures_currents(config):
        names = [name for name in names if name not in INFORMED_ONLY]
    if not (measures_currents(config) and config.drift.drift == "particles"):
        names = [name for name in names if name not in CASE_CURRENTS_ONLY]
    return names if spiral_applies(config) else [name for name in names if name != "spiral"]


def make_policy(name: str, config: ScenarioConfig, num_envs: int, seed: int = 0) -> Policy:
    """A planner for ``num_envs`` environments of ``config``."""
    if name not in PLANNERS:
        raise ConfigError(f"unknown policy {name!r}; planners: {', '.join(PLANNERS)}")
    return PLANNERS[name](config, num_envs, seed)
