"""Run a grid's trials on local worker processes or a Ray cluster, skipping finished ones.

Local (the default) uses a ``ProcessPoolExecutor`` with ``spawn``ed workers (no Ray import);
``ray_address`` (``local``, ``auto`` or a cluster address, as ``ray.init`` takes it) runs each
trial as a Ray task with one CPU; a cluster address nothing answers on is refused within
seconds (:func:`check_ray_address`), before anything is written. On a cluster of several
machines, ``out`` must be on a filesystem every node sees: trials write their run directories
and results there.

A trial is finished when its ``result.json`` exists (a damaged one is refused by name before
any trial runs); a rerun submits only the others, and a learned trial that was killed resumes
from its checkpoint. A failing trial is reported with its error and the others go on.
"""

from __future__ import annotations

import json
import os
import socket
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
from matsmi.files import atomic_write_text, check_output_dir, read_yaml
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
    """Write ``grid.yaml``, or refuse a directory that holds a different grid (or a
    ``grid.yaml`` that is not one matsmi wrote: it is never overwritten)."""
    path = out / GRID_FILE
    resolved = grid.to_dict()
    if path.exists():
        doc = read_yaml(path)
        if not isinstance(doc, dict) or not isinstance(doc.get("grid"), dict):
            raise ConfigError(
                f"{str(path)!r} is not a matsmi grid file (no grid mapping in it): "
                "choose another --out or remove it"
            )
        saved = doc["grid"]
        diffs = [k for k in sorted(set(saved) | set(resolved)) if saved.get(k) != resolved.get(k)]
        if diffs:
            raise ConfigError(
                f"{str(out)!r} holds another grid (differs in {', '.join(map(str, diffs))}): "
                "choose another --out or remove it"
            )
        return
    atomic_write_text(
        path, yaml.safe_dump({"grid": resolved, "matsmi_version": __version__}, sort_keys=False)
    )


RESULT_KEYS = ("id", "kind", "policy", "target_speed", "seed", "summary", "found")


def read_result(path: Path) -> dict[str, Any]:
    """A trial's ``result.json``, its shape checked: a damaged one is refused by name (remove
    it and rerun to run that trial again), never half-read into the tables."""
    try:
        result = json.loads(Path(path).read_bytes())
    except (OSError, ValueError, RecursionError) as exc:
        raise ConfigError(
            f"trial result {str(path)!r} cannot be read ({exc}): remove it and rerun "
            "to run that trial again"
        ) from None
    missing = (
        [k for k in RESULT_KEYS if k not in result] if isinstance(result, dict) else ["all keys"]
    )
    if not missing and not isinstance(result["summary"], dict):
        missing = ["summary (a mapping)"]
    if missing:
        raise ConfigError(
            f"trial result {str(path)!r} is not a matsmi result (it lacks {', '.join(missing)}): "
            "remove it and rerun to run that trial again"
        )
    return result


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


RAY_PROBE_TIMEOUT_S = 5.0
"""How long a cluster address may take to accept a TCP connection before it is called
unreachable (Ray itself retries an unreachable address for a minute or more)."""


def check_ray_address(address: str) -> None:
    """Refuse, within seconds, a cluster address nothing listens on: a TCP connection to the
    head's GCS port (``host:port``, or the ``ray://host:port`` client address) must open
    within :data:`RAY_PROBE_TIMEOUT_S`. ``local`` and ``auto`` are left to Ray."""
    if address in ("local", "auto"):
        return
    hostport = address.removeprefix("ray://")
    host, _, port = hostport.rpartition(":")
    host = host.strip("[]")  # [::1]:6379
    if not host or not port.isdigit() or not 0 < int(port) < 65536:
        raise ConfigError(
            f"--ray-address {address!r} is not allowed: 'local', 'auto' or a cluster "
            "address host:port (or ray://host:port)"
        )
    try:
        socket.create_connection((host, int(port)), timeout=RAY_PROBE_TIMEOUT_S).close()
    except OSError as exc:
        reason = (
            f"no answer within {RAY_PROBE_TIMEOUT_S:g} s"
            if isinstance(exc, TimeoutError)
            else (exc.strerror or str(exc)).lower()
        )
        raise ConfigError(
            f"cannot reach the Ray cluster at {address!r} ({reason}): is its head node "
            "running (ray start --head) and the port open?"
        ) from None


def connect_ray(address: str, workers: int | None):
    """Start or join Ray (a no-op when it is already initialised); a cluster that cannot be
    reached or joined is a ConfigError naming the address."""
    ray = require_ray()
    if ray.is_initialized():
        return ray
    check_ray_address(address)
    try:
        if address == "local":
            ray.init(num_cpus=workers, include_dashboard=False, log_to_driver=False)
        else:
            ray.init(address=address, log_to_driver=False)
    except Exception as exc:  # ConnectionError, an authentication error, a version mismatch
        raise ConfigError(
            f"cannot join the Ray cluster at {address!r}: {type(exc).__name__}: {exc}"
        ) from None
    return ray


def _ray(specs: list[dict], out: Path, ray) -> Iterator[tuple[dict, Any, int]]:
    """The same on Ray (``ray`` connected by :func:`connect_ray`): one task with one CPU per
    trial."""
    task = ray.remote(num_cpus=1)(run_trial)
    pending = {task.remote(s, str(trial_dir(out, s["id"]))): s for s in specs}
    while pending:
        # A bounded wait returns to Python every second, so SIGTERM and Ctrl-C act at once.
        ready, _ = ray.wait(list(pending), num_returns=1, timeout=1.0)
        if not ready:
            continue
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
    check_output_dir(out)
    ray = connect_ray(ray_address, workers) if ray_address is not None else None
    _check_grid_file(grid, out)
    specs = trial_specs(grid)
    done = [s for s in specs if (trial_dir(out, s["id"]) / RESULT).exists()]
    for spec in done:  # a damaged result is refused now, not after the others have run
        read_result(trial_dir(out, spec["id"]) / RESULT)
    todo = [s for s in specs if s not in done]
    report = GridReport(total=len(specs), skipped=len(done))
    started = time.perf_counter()
    if on_update is not None:
        on_update(report, len(todo))
    if todo:
        if ray is not None:
            stream = _ray(todo, out, ray)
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
        if path.exists():
            results.append(read_result(path))
    return results
