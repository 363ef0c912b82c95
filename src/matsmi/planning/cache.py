"""Planning a scenario end to end, and the on-disk cache behind ``--policy optimized``.

:func:`plan_scenario` draws the optimisation sample and an independent validation sample of
the same size (the scenario's own generator, :class:`~matsmi.sim.futures.FutureSampler`, from
planning episode ids no evaluation reaches), runs the optimiser on the first, predicts the
plan's POD on the second (a plan's POD on the sample it was optimised on is optimistic,
:mod:`matsmi.planning.optimize`) and returns a :class:`~matsmi.planning.plan_file.PlanFile`. :func:`cached_plan` does the same through a cache
keyed by a SHA-256 of everything the plan depends on: the resolved scenario, the sample size and
seed, the optimiser's settings and the matsmi version, so a second call is a file read. The
cache directory is ``$MATSMI_CACHE_DIR``, else ``$XDG_CACHE_HOME/matsmi``, else
``~/.cache/matsmi``.

The cache never ends a plan in a traceback:

* an entry that cannot be used (unreadable, not a plan, edited: NaN or a text where a number
  belongs, a plan for another sample) is planned again, with a warning on stderr, and replaced;
* a cache that cannot be written (read-only, under a file, ``/dev/null``, a directory where the
  entry goes) is reported before the work, with a warning on stderr, and the plan is made and
  used without being kept;
* two processes planning one key at once both succeed: each writes its own temporary file
  and renames it over the entry (:func:`matsmi.files.atomic_write_bytes`); the last one wins,
  and both entries are the same plan.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import os
import sys
import tempfile
from collections.abc import Callable
from pathlib import Path

import numpy as np

from matsmi import __version__
from matsmi.config import ScenarioConfig, check_int
from matsmi.errors import ConfigError, DataError
from matsmi.files import check_output_file
from matsmi.planning.objective import PlanningSample, evaluate_plan, prepare_sample
from matsmi.planning.optimize import (
    OptimizerSettings,
    default_starts,
    optimize_plan,
    reference_positions,
)
from matsmi.planning.plan_file import (
    FLIGHT_FREE_FIELDS,
    PlanFile,
    check_plan,
    read_plan,
    routes_geojson,
    save_plan,
)
from matsmi.planning.routes import check_plannable

DEFAULT_SAMPLES = 20_000
"""Target futures a plan is optimised on, and as many again that predict its POD
(docs/results/plans.md: plan quality against sample size)."""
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
    classical = reference_positions(config, seed)  # laid out once: started from, compared with
    starts = default_starts(config, sample, settings, classical)
    result = optimize_plan(config, sample, settings, starts=starts, on_step=on_step)
    validation = draw_sample(config, seed, samples, samples)
    steps = config.env.max_steps
    predicted = evaluate_plan(validation, result.plan.positions_m(steps))
    references = {
        name: evaluate_plan(validation, positions).pod for name, positions in classical.items()
    }
    reference = max(references, key=references.__getitem__)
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
            **(
                {"spiral_pod": references["spiral"]}
                if reference == "spiral"
                else {"reference": reference, "reference_pod": references[reference]}
            ),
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


def _warn(message: str) -> None:
    """A warning line on stderr that leaves a running progress bar whole."""
    from tqdm import tqdm

    tqdm.write(f"warning: {message}", file=sys.stderr)


def _check_sample(plan_file: PlanFile, samples: int, seed: int) -> None:
    """Refuse (DataError) an entry planned on another sample than its key says (the plan file's
    reader checks its numbers, :func:`matsmi.planning.plan_file.read_plan`)."""
    if (plan_file.samples, plan_file.seed) != (samples, seed):
        raise DataError(f"it was planned on {plan_file.samples} futures of seed {plan_file.seed}")


def _read_entry(path: Path, config: ScenarioConfig, samples: int, seed: int) -> PlanFile | None:
    """The cache entry at ``path`` if there is a usable one; a damaged one is None (planned
    again), with a warning naming what is wrong."""
    if not path.is_file():
        return None
    try:
        plan_file = read_plan(path)
        check_plan(plan_file, config)
        _check_sample(plan_file, samples, seed)
    except (ValueError, TypeError, KeyError, AttributeError, OverflowError, RecursionError) as exc:
        _warn(f"plan cache entry {str(path)!r} is damaged ({exc}): planning it again")
        return None
    return plan_file


def _unwritable(path: Path) -> str | None:
    """Why the cache entry ``path`` cannot be written, or None where it can (nothing is
    created)."""
    try:
        check_output_file(path, "plan cache entry")
    except ConfigError as exc:
        return str(exc)
    return None


def _as_read_back(plan_file: PlanFile) -> PlanFile:
    """The plan as a cache read would give it (written and read back, so a plan used
    uncached flies exactly as the cached one would), from a private temporary folder; the plan
    itself where not even that can be written."""
    try:
        with tempfile.TemporaryDirectory(prefix="matsmi-plan-") as folder:
            return read_plan(save_plan(plan_file, Path(folder) / "plan.json"))
    except OSError:
        return plan_file


def _recorded_for(plan_file: PlanFile, config: ScenarioConfig) -> PlanFile:
    """``plan_file`` recording ``config`` as its scenario (as a plan made for ``config`` and
    read back would), so that what a cache hit gives does not depend on which scenario of the
    key was planned first."""
    scenario = json.loads(json.dumps(config.to_dict()))
    return dataclasses.replace(plan_file, scenario=scenario)


def planning_samples(config: ScenarioConfig) -> int:
    """The sample size ``optimized`` plans on: :data:`DEFAULT_SAMPLES`, or in a search case at
    most half its planning pool, so that the validation sample (the next ids) holds other
    particles than the one optimised on (:mod:`matsmi.sim.particles`)."""
    if config.drift.drift != "particles":
        return DEFAULT_SAMPLES
    from matsmi.sim.particles import planning_pool_size

    return max(1, min(DEFAULT_SAMPLES, planning_pool_size(config) // 2))


def cached_plan(
    config: ScenarioConfig,
    *,
    samples: int = DEFAULT_SAMPLES,
    seed: int = 0,
    settings: OptimizerSettings | None = None,
    on_step: Callable[[dict], None] | None = None,
) -> tuple[PlanFile, Path, bool]:
    """(plan, its cache file, whether it was read from the cache). A damaged entry is planned
    again; an unwritable cache is warned of before the work and the plan used uncached
    (module docstring); the path is then where the entry would have been."""
    settings = settings or OptimizerSettings()
    path = cache_dir() / "plans" / f"{plan_key(config, samples, seed, settings)}.json"
    cached = _read_entry(path, config, samples, seed)
    if cached is not None:
        # the entry may have been stored by another scenario of the same key (another name,
        # reward or observation): the plan is the same, the scenario it records is the caller's
        return _recorded_for(cached, config), path, True
    problem = _unwritable(path)
    if problem is not None:
        _warn(
            f"{problem}; the plan is made and used without being cached (set MATSMI_CACHE_DIR to a writable folder to keep it)"
        )
    plan_file = plan_scenario(
        config, samples=samples, seed=seed, settings=settings, on_step=on_step
    )
    if problem is None:
        try:
            save_plan(plan_file, path)
            return read_plan(path), path, False
        except (OSError, DataError) as exc:  # the cache changed during the work
            _warn(
                f"plan cache entry {str(path)!r} cannot be written ({exc}): the plan is used without being cached"
            )
    return _as_read_back(plan_file), path, False
