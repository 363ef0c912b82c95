"""Run a grid's trials on local worker processes or a Ray cluster, skipping finished ones.

Local (the default) uses a ``ProcessPoolExecutor`` with ``spawn``ed workers (no Ray import);
``ray_address`` (``local``, ``auto`` or a cluster address, as ``ray.init`` takes it) runs each
trial as a Ray task with one CPU. On a cluster of several machines, ``out`` must be on a
filesystem every node sees: trials write their run directories and results there.

A trial is finished when its ``result.json`` exists; a rerun submits only the others, and a
learned trial that was killed resumes from its checkpoint. A failing trial is reported with
its error and the others go on.
"""

from __future__ import annotations

import json
import os
import time
from collections.abc import Callable, Iterator
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from dataclasses import dataclass, field
from multiprocessing import get_context
from pathlib import Path
from typing import Any

import yaml

from matsmi import __version__
from matsmi.errors import ConfigError
from matsmi.reproduce.grid import GridConfig
from matsmi.reproduce.trials import RESULT, run_trial, trial_dir, trial_specs

GRID_FILE = "grid.yaml"


@dataclass
class GridReport:
    """What one ``reproduce`` call did."""

    total: int
    skipped: int = 0
    finished: list[str] = field(default_factory=list)
    failed: dict[str, str] = field(default_factory=dict)  # trial id -> error
    seconds: float = 0.0

    @property
    def done(self) -> int:
        """Trials with a result: finished earlier or now."""
        return self.skipped + len(self.finished)

    @property
    def ok(self) -> bool:
        return not self.failed


def _check_grid_file(grid: GridConfig, out: Path) -> None:
    """Write ``grid.yaml``, or refuse a directory that holds a different grid."""
    path = out / GRID_FILE
    resolved = grid.to_dict()
    if path.is_file():
        saved = yaml.safe_load(path.read_text()).get("grid", {})
        diffs = [k for k in sorted(set(saved) | set(resolved)) if saved.get(k) != resolved.get(k)]
        if diffs:
            raise ConfigError(
                f"{str(out)!r} holds another grid (differs in {', '.join(diffs)}): "
                "choose another --out or remove it"
            )
        return
    out.mkdir(parents=True, exist_ok=True)
    path.write_text(
        yaml.safe_dump({"grid": resolved, "matsmi_version": __version__}, sort_keys=False)
    )


def _local(specs: list[dict], out: Path, workers: int) -> Iterator[tuple[dict, Any, int]]:
    """(spec, result or exception, still outstanding) as trials finish, on local processes."""
    with ProcessPoolExecutor(max_workers=workers, mp_context=get_context("spawn")) as pool:
        pending = {pool.submit(run_trial, s, str(trial_dir(out, s["id"]))): s for s in specs}
        while pending:
            done, _ = wait(pending, return_when=FIRST_COMPLETED)
            for future in done:
                spec = pending.pop(future)
                error = future.exception()
                yield spec, error if error is not None else future.result(), len(pending)


def require_ray():
    """The ``ray`` module, or a clear refusal that says how to install it."""
    try:
        import ray
    except ImportError:
        raise ConfigError(
            "--ray-address needs Ray, which is not installed: pip install 'matsmi[ray]'"
        ) from None
    return ray


def _ray(
    specs: list[dict], out: Path, address: str, workers: int | None
) -> Iterator[tuple[dict, Any, int]]:
    """The same on Ray: one task with one CPU per trial."""
    ray = require_ray()
    if not ray.is_initialized():
        if address == "local":
            ray.init(num_cpus=workers, include_dashboard=False, log_to_driver=False)
        else:
            ray.init(address=address, log_to_driver=False)
    task = ray.remote(num_cpus=1)(run_trial)
    pending = {task.remote(s, str(trial_dir(out, s["id"]))): s for s in specs}
    while pending:
        ready, _ = ray.wait(list(pending), num_returns=1)
        spec = pending.pop(ready[0])
        try:
            outcome = ray.get(ready[0])
        except ray.exceptions.RayTaskError as exc:
            outcome = exc.cause if exc.cause is not None else exc
        except ray.exceptions.RayError as exc:  # a worker died, the node was lost, ...
            outcome = exc
        yield spec, outcome, len(pending)


def run_grid(
    grid: GridConfig,
    out: Path,
    *,
    workers: int | None = None,
    ray_address: str | None = None,
    on_update: Callable[[GridReport, int], None] | None = None,
) -> GridReport:
    """Run every unfinished trial of ``grid`` into ``out/trials``; ``on_update(report,
    outstanding)`` once at the start and after each trial ends."""
    out = Path(out)
    if ray_address is not None:
        require_ray()
    _check_grid_file(grid, out)
    specs = trial_specs(grid)
    todo = [s for s in specs if not (trial_dir(out, s["id"]) / RESULT).is_file()]
    report = GridReport(total=len(specs), skipped=len(specs) - len(todo))
    started = time.perf_counter()
    if on_update is not None:
        on_update(report, len(todo))
    if todo:
        if ray_address is not None:
            stream = _ray(todo, out, ray_address, workers)
        else:
            stream = _local(todo, out, workers or os.cpu_count() or 1)
        for spec, outcome, outstanding in stream:
            if isinstance(outcome, BaseException):
                report.failed[spec["id"]] = f"{type(outcome).__name__}: {outcome}"
            else:
                report.finished.append(spec["id"])
            if on_update is not None:
                on_update(report, outstanding)
    report.seconds = time.perf_counter() - started
    return report


def load_results(grid: GridConfig, out: Path) -> list[dict[str, Any]]:
    """The results of the grid's finished trials, in the grid's trial order."""
    results = []
    for spec in trial_specs(grid):
        path = trial_dir(out, spec["id"]) / RESULT
        if path.is_file():
            results.append(json.loads(path.read_text()))
    return results
