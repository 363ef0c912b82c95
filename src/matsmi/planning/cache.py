"""Planning a scenario end to end, and the on-disk cache behind ``--policy optimized``.

:func:`plan_scenario` draws the optimisation sample and an independent validation sample of
the same size (the scenario's own generator, :class:`~matsmi.sim.futures.FutureSampler`, from
planning episode ids no evaluation reaches), runs the optimiser on the first, predicts the
plan's POD on the second (a plan's POD on the sample it was optimised on is optimistic,
:mod:`matsmi.planning.optimize`) and returns a :class:`~matsmi.planning.plan_file.PlanFile`. :func:`cached_plan` does the same through a cache
keyed by a SHA-256 of everything the plan depends on: the resolved scenario, the sample size and
seed, the optimiser's settings and the matsmi version, so a second call is a file read. The
cache directory is ``$MATSMI_CACHE_DIR``, else ``$XDG_CACHE_HOME/matsmi``, else
``~/.cache/matsmi``; a cached file that fails to load (damaged) is planned again.
"""

from __future__ import annotations

import hashlib
import json
import os
from collections.abc import Callable
from pathlib import Path

import numpy as np

from matsmi import __version__
from matsmi.config import ScenarioConfig, check_int
from matsmi.errors import DataError
from matsmi.planning.objective import PlanningSample, evaluate_plan, prepare_sample
from matsmi.planning.optimize import OptimizerSettings, optimize_plan, spiral_positions
from matsmi.planning.plan_file import (
    FLIGHT_FREE_FIELDS,
    PlanFile,
    read_plan,
    routes_geojson,
    save_plan,
)
from matsmi.planning.routes import check_plannable

DEFAULT_SAMPLES = 20_000
"""Target futures a plan is optimised on, and as many again that predict its POD
(docs/results.md: plan quality against sample size)."""
_CHUNK = 16_384  # futures drawn at a time


def cache_dir() -> Path:
    """Where planned scenarios are kept (module docstring)."""
    if os.environ.get("MATSMI_CACHE_DIR"):
        return Path(os.environ["MATSMI_CACHE_DIR"])
    if os.environ.get("XDG_CACHE_HOME"):
        return Path(os.environ["XDG_CACHE_HOME"]) / "matsmi"
    return Path.home() / ".cache" / "matsmi"


def plan_key(config: ScenarioConfig, samples: int, seed: int, settings: OptimizerSettings) -> str:
    """SHA-256 of what a plan depends on: the scenario without its name, its reward (a plan
    maximises detection, whatever the learners are paid) and the world fields a plan is made
    without (what the AUVs observe; the start spread, since a plan is made from the nominal
    starts), so every variant of a scenario shares one plan."""
    scenario = {k: v for k, v in config.to_dict().items() if k not in ("name", "reward")}
    scenario["env"] = {k: v for k, v in scenario["env"].items() if k not in FLIGHT_FREE_FIELDS}
    body = {
        "scenario": scenario,
        "samples": int(samples),
        "seed": int(seed),
        "optimizer": settings.to_dict(),
        "matsmi_version": __version__,
    }
    text = json.dumps(body, sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(text.encode("utf-8")).hexdigest()


def draw_sample(
    config: ScenarioConfig, seed: int, first: int, count: int, dtype: type = np.float64
) -> PlanningSample:
    """``count`` futures of ``seed`` with planning episode ids ``first, first + 1, ...`` past
    :data:`~matsmi.sim.futures.PLANNING_EPISODE_OFFSET` (so samples with different ``first``
    ranges are disjoint, and none meets an evaluation episode), drawn in chunks into one
    array of ``dtype`` to bound the memory a large sample takes."""
    from matsmi.memory import check_sample_bytes
    from matsmi.sim.futures import PLANNING_EPISODE_OFFSET, FutureSampler, TargetFutures

    check_sample_bytes(count, config.env.max_steps, np.dtype(dtype).itemsize)
    sampler = FutureSampler(config)
    ids = PLANNING_EPISODE_OFFSET + first + np.arange(count, dtype=np.int64)
    track = np.empty((count, config.env.max_steps + 1, 2), dtype=dtype)
    for lo in range(0, count, _CHUNK):
        part = ids[lo : lo + _CHUNK]
        track[lo : lo + len(part)] = sampler.sample(seed, part).track_m
    return prepare_sample(config, TargetFutures(episode_ids=ids, track_m=track), seed, dtype)


def plan_scenario(
    config: ScenarioConfig,
    *,
    samples: int = DEFAULT_SAMPLES,
    seed: int = 0,
    settings: OptimizerSettings | None = None,
    on_step: Callable[[dict], None] | None = None,
) -> PlanFile:
    """Optimise a plan for ``config`` on ``samples`` futures of ``seed``, and predict its POD
    on ``samples`` other futures (the validation sample, disjoint; no cache)."""
    check_plannable(config)
    check_int("samples", samples)
    settings = settings or OptimizerSettings()
    sample = draw_sample(config, seed, 0, samples)
    result = optimize_plan(config, sample, settings, on_step=on_step)
    validation = draw_sample(config, seed, samples, samples)
    steps = config.env.max_steps
    predicted = evaluate_plan(validation, result.plan.positions_m(steps))
    spiral = evaluate_plan(validation, spiral_positions(config))
    return PlanFile(
        plan=result.plan,
        scenario=config.to_dict(),
        samples=samples,
        seed=seed,
        settings=settings.to_dict(),
        predicted={
            "pod": predicted.pod,
            "expected_search_time": predicted.expected_search_time,
            "pod_curve": [round(float(v), 6) for v in predicted.pod_curve()],
            "on": "validation sample",
            "first_episode_id": int(validation.episode_ids[0]),
            "spiral_pod": spiral.pod,
            "optimisation_pod": result.outcome.pod,
            "optimisation_first_episode_id": int(sample.episode_ids[0]),
        },
        start={
            "name": result.start_name,
            "pod": result.start_outcome.pod,
            "expected_search_time": result.start_outcome.expected_search_time,
        },
        history=result.history,
        geojson=routes_geojson(result.plan, config),
    )


def cached_plan(
    config: ScenarioConfig,
    *,
    samples: int = DEFAULT_SAMPLES,
    seed: int = 0,
    settings: OptimizerSettings | None = None,
    on_step: Callable[[dict], None] | None = None,
) -> tuple[PlanFile, Path, bool]:
    """(plan, its cache file, whether it was read from the cache)."""
    settings = settings or OptimizerSettings()
    path = cache_dir() / "plans" / f"{plan_key(config, samples, seed, settings)}.json"
    if path.is_file():
        try:
            return read_plan(path), path, True
        except DataError:
            pass  # a damaged cache entry: plan again and overwrite it
    plan_file = plan_scenario(
        config, samples=samples, seed=seed, settings=settings, on_step=on_step
    )
    save_plan(plan_file, path)
    return read_plan(path), path, False
