"""Evaluate a policy on a fixed, documented episode set.

The episode set of seed S with N episodes is episode ids 0..N-1 of seed S: each id fixes the
target's start, its drift window and rotation (or drift noise), the sonar's start bearings and
the position noise (:mod:`matsmi.sim.rng`), whatever the policy and the batch size. Every
policy evaluated at one seed therefore meets the same targets, and differences between
policies are paired. The tables in ``docs/results.md`` use seed 0 unless they say otherwise.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from matsmi import __version__
from matsmi.config import ScenarioConfig
from matsmi.errors import ConfigError
from matsmi.evaluation.stats import (
    detection_curve,
    exhaustive_bound,
    koopman_random_search,
    summarise,
    sweep_rate_per_step,
)
from matsmi.files import sha256_file
from matsmi.policies.base import Policy
from matsmi.policies.rollout import EpisodeRecords, run_episodes
from matsmi.sim.world import World

ORACLE = "oracle"


@dataclass(frozen=True)
class Evaluation:
    """One policy on one episode set: its records, summary and detection curve."""

    policy: str
    records: EpisodeRecords
    summary: dict[str, Any]
    curve: np.ndarray  # [max_steps + 1]

    def to_json(self) -> dict[str, Any]:
        return {**self.summary, "detection_curve": self.curve.round(6).tolist()}


def policy_kind(spec: str) -> str:
    """What ``spec`` names: ``oracle``, ``planner``, ``pretrained``, ``run`` (a directory) or
    ``plan`` (a plan file: an existing ``.json`` file, :mod:`matsmi.planning.plan_file`).

    Reserved names always win over files: with a directory ``./spiral`` present, ``spiral`` is
    still the planner; write ``./spiral`` to mean the directory. A spec that names none of
    these is refused with every accepted name, or with "does not exist" when it is a path.
    """
    from matsmi.policies.registry import planner_names
    from matsmi.rl.policy import PRETRAINED

    if spec == ORACLE:
        return "oracle"
    if spec in planner_names():
        return "planner"
    if spec in PRETRAINED:
        return "pretrained"
    path = Path(spec)
    if path.is_dir():
        return "run"
    if path.suffix == ".json" and path.is_file():
        return "plan"
    accepted = (
        f"planners {', '.join(planner_names())}; {ORACLE} (privileged); "
        f"{', '.join(PRETRAINED)}; all; the path of a trained run directory; or a plan file "
        "(.json, written by `matsmi plan`)"
    )
    if path.exists():
        raise ConfigError(f"policy {spec!r} is a file, not a run directory; accepted: {accepted}")
    if len(path.parts) > 1 or spec.startswith(".") or path.suffix:
        raise ConfigError(f"policy path {spec!r} does not exist; accepted: {accepted}")
    raise ConfigError(f"unknown policy {spec!r}; accepted: {accepted}")


def build_policy(spec: str, config: ScenarioConfig, world: World, seed: int) -> Policy:
    """A planner by name, ``oracle`` (privileged: reads the world), or a trained run directory."""
    kind = policy_kind(spec)
    if kind == "oracle":
        from matsmi.policies.oracle import Oracle

        return Oracle(world)
    if kind in ("pretrained", "run"):
        from matsmi.rl.policy import load_policy

        return load_policy(spec, config)
    if kind == "plan":
        from matsmi.planning.policy import plan_file_policy

        return plan_file_policy(Path(spec), config, world.num_envs)
    from matsmi.policies.registry import make_policy

    return make_policy(spec, config, world.num_envs, seed)


def is_learned(spec: str) -> bool:
    """A trained run directory or a shipped pretrained policy name."""
    return policy_kind(spec) in ("pretrained", "run")


def scenario_for(spec: str, config: ScenarioConfig) -> ScenarioConfig:
    """The scenario a policy must be evaluated in: a learned one needs its own observation."""
    if is_learned(spec):
        from matsmi.rl.policy import policy_scenario

        return policy_scenario(spec, config)
    return config


def evaluate(
    spec: str,
    config: ScenarioConfig,
    *,
    episodes: int,
    seed: int,
    num_envs: int | None = None,
    on_episode: Callable[[int], None] | None = None,
) -> Evaluation:
    """Run ``spec`` on episodes 0..episodes-1 of ``seed`` and summarise them."""
    config = scenario_for(spec, config)
    world = World(config, num_envs=num_envs or min(episodes, 1000), seed=seed)
    policy = build_policy(spec, config, world, seed)
    records = run_episodes(world, policy, episodes, seed, on_episode=on_episode)
    summary = summarise(records, config.env.max_steps)
    summary.update(
        {
            "policy": getattr(policy, "name", spec) if spec != ORACLE else ORACLE,
            "privileged": bool(getattr(policy, "privileged", False)),
            "seed": seed,
            "target_speed": config.drift.target_speed,
            "target_speed_choices": config.drift.target_speed_choices,
            "scenario": config.name,
            "matsmi_version": __version__,
        }
    )
    summary.update(policy_source(spec))
    return Evaluation(
        summary["policy"], records, summary, detection_curve(records, config.env.max_steps)
    )


def policy_source(spec: str) -> dict[str, str]:
    """Where a policy read from a file came from, for a results file to name it again.

    A trained run gives ``run_dir`` (its absolute path) and ``run_sha256`` (the digest of the
    ``policy.pt`` evaluated); a plan file gives ``plan_file`` and ``plan_sha256``. With them
    ``matsmi report`` rebuilds the very policy evaluated, from any directory, and refuses a
    file of that name whose contents changed. A named policy (planner, oracle, pretrained)
    needs neither: ``{}``.
    """
    kind = policy_kind(spec)
    if kind == "run":
        path_key, digest_key, contents = "run_dir", "run_sha256", Path(spec) / "policy.pt"
    elif kind == "plan":
        path_key, digest_key, contents = "plan_file", "plan_sha256", Path(spec)
    else:
        return {}
    return {path_key: str(Path(spec).resolve()), digest_key: sha256_file(contents)}


def reference_curves(config: ScenarioConfig) -> dict[str, np.ndarray]:
    """Exhaustive-search bound and Koopman random search for the scenario (docs/design.md, "Metrics")."""
    e = config.env
    rate = sweep_rate_per_step(e.num_agents, e.sonar_range_m, e.max_speed_mps * e.step_s, e.area_m)
    initial = e.num_agents * np.pi * e.sonar_range_m**2 / e.area_m**2
    n = np.arange(e.max_steps + 1)
    return {
        "exhaustive bound (static target)": exhaustive_bound(n, rate, initial),
        "Koopman random search": koopman_random_search(n, rate),
    }
