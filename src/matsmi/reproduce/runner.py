"""Run a grid's trials on local worker processes or a Ray cluster, skipping finished ones.

Local (the default) uses a ``ProcessPoolExecutor`` with ``spawn``ed workers (no Ray import);
``ray_address`` (``local``, ``auto`` or a cluster address, as ``ray.init`` takes it) runs each
trial as a Ray task with one CPU; a cluster address nothing answers on is refused within
seconds (:func:`check_ray_address`), before anything is written. On a cluster of several
machines, ``out`` must be on a filesystem every node sees: trials write their run directories
and results there.

``out`` is a grid's own (:class:`matsmi.files.OutputDir`, kind ``reproduce``): new, empty,
marked as a matsmi grid, or a grid folder an earlier matsmi wrote (then marked); a folder of
the user's is refused before anything in it changes.

A trial is finished when its ``result.json`` exists (a damaged one is refused by name before
any trial runs, :func:`read_result`); a rerun submits only the others, and a learned trial that was killed resumes
from its checkpoint. A failing trial is reported with its error and the others go on.

Interruptions and two runs at once:

* SIGINT (Ctrl-C) or SIGTERM stops the grid within seconds: queued trials are cancelled, the
  running ones' worker processes terminated (Ray: their tasks force-cancelled, and a Ray
  instance this call started shut down), then the signal acts as it would have without the
  grid: ``matsmi`` prints one line and exits 130 (SIGINT) or 143 (SIGTERM); called from
  Python, SIGINT raises KeyboardInterrupt, and a signal without a Python handler raises
  :class:`GridInterrupted` (exit status 128 + its number). A killed trial resumes from its
  last checkpoint on the next run.
* Local workers also die with their parent (Linux ``PR_SET_PDEATHSIG``), so a SIGKILLed
  ``reproduce`` leaves no orphan training into the grid.
* One run owns an output folder at a time: an exclusive ``flock`` on :data:`GRID_LOCK` in
  ``out``, held for the whole :func:`run_grid`; a second run on the same folder is refused
  before any work, with the pid, host and start time of the running one. Each trial also holds
  its own lock (:mod:`matsmi.reproduce.trials`). The kernel drops a lock when its holder dies,
  so a killed run never leaves the folder locked.
"""

from __future__ import annotations

import contextlib
import json
import math
import os
import signal
import socket
import sys
import threading
import time
from collections.abc import Callable, Iterator
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from contextlib import closing, contextmanager, suppress
from dataclasses import dataclass, field
from multiprocessing import get_context
from pathlib import Path
from typing import Any

import yaml

from matsmi import __version__
from matsmi.errors import ConfigError
from matsmi.files import atomic_write_text, read_yaml
from matsmi.reproduce.grid import GridConfig
from matsmi.reproduce.trials import (
    RESULT,
    TRIAL_LOCK,
    exclusive_lock,
    run_trial,
    trial_dir,
    trial_specs,
)

GRID_FILE = "grid.yaml"
GRID_LOCK = ".grid.lock"
"""The lock file in ``out`` that the running grid holds (module docstring)."""
STOP_SIGNALS = (signal.SIGINT, signal.SIGTERM)
POLL_S = 0.25
"""How often the loop that waits for trials looks for a stop signal."""
STOP_GRACE_S = 5.0
"""How long a terminated worker may take to exit before it is killed."""


class GridInterrupted(SystemExit):
    """SIGINT or SIGTERM stopped the grid (module docstring); its exit status is 128 + the
    signal's number. A ``SystemExit``, so no ``except Exception`` mistakes it for a trial's
    failure and the command line exits with that status."""

    def __init__(self, signum: int) -> None:
        super().__init__(128 + signum)
        self.signum = signum

    def __str__(self) -> str:
        return (
            f"interrupted by {signal.Signals(self.signum).name}: the grid's workers are stopped; "
            "rerun the same command to finish it (finished trials are kept, a killed training "
            "resumes from its checkpoint)"
        )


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


def _saved_grid_matches(grid: GridConfig, out: Path) -> bool:
    """Whether ``out`` holds this grid's ``grid.yaml`` already (False: none yet); a
    directory that holds a different grid, or a ``grid.yaml`` that is not one matsmi wrote, is
    refused (it is never overwritten). Writes nothing."""
    path = out / GRID_FILE
    if not path.exists():
        return False
    doc = read_yaml(path)
    if not isinstance(doc, dict) or not isinstance(doc.get("grid"), dict):
        raise ConfigError(
            f"{str(path)!r} is not a matsmi grid file (no grid mapping in it): "
            "choose another --out or remove it"
        )
    saved, resolved = doc["grid"], grid.to_dict()
    diffs = [
        k for k in sorted(set(saved) | set(resolved), key=str) if saved.get(k) != resolved.get(k)
    ]
    if diffs:
        raise ConfigError(
            f"{str(out)!r} holds another grid (differs in {', '.join(map(str, diffs))}): "
            "choose another --out or remove it"
        )
    return True


def _write_grid_file(grid: GridConfig, out: Path) -> None:
    atomic_write_text(
        out / GRID_FILE,
        yaml.safe_dump({"grid": grid.to_dict(), "matsmi_version": __version__}, sort_keys=False),
    )


RESULT_KEYS = (
    "id",
    "kind",
    "policy",
    "target_speed",
    "seed",
    "summary",
    "found",
    "detection_curve",
    "seconds",
    "host",
)
SUMMARY_KEYS = (
    "episodes",
    "max_steps",
    "assr",
    "assr_ci95",
    "ast",
    "ast_ci95",
    "ast_success_only",
    "failures_left_area",
    "matsmi_version",
)
"""The fields of a result and of its summary that results.csv, Table 1, the figures and the
web report read (:func:`read_result` checks each)."""


class _BadResult(ValueError):
    """What is wrong with a result, for :func:`read_result`'s one message."""


def _refuse_constant(name: str) -> float:
    raise _BadResult(f"it holds {name}, which is not a number JSON allows")


def _number(value: Any, where: str, low: float = -math.inf, high: float = math.inf) -> float:
    ok = isinstance(value, (int, float)) and not isinstance(value, bool)
    if not ok or not low <= value <= high:
        if high < math.inf:
            bounds = f" from {low:g} to {high:g}"
        else:
            bounds = f" >= {low:g}" if low > -math.inf else ""
        raise _BadResult(f"{where} is {value!r}, not a number{bounds}")
    return float(value)


def _integer(value: Any, where: str, low: int) -> int:
    if not isinstance(value, int) or isinstance(value, bool) or value < low:
        raise _BadResult(f"{where} is {value!r}, not an integer >= {low}")
    return value


def _text(value: Any, where: str) -> str:
    if not isinstance(value, str) or not value:
        raise _BadResult(f"{where} is {value!r}, not a text")
    return value


def _numbers(value: Any, where: str, length: int, low: float, high: float) -> list:
    if not isinstance(value, list) or len(value) != length:
        size = len(value) if isinstance(value, list) else None
        shape = f"a list of {size}" if size is not None else repr(value)
        raise _BadResult(f"{where} is {shape}, not a list of {length} numbers")
    for k, item in enumerate(value):
        _number(item, f"{where}[{k}]", low, high)
    return value


def _check_summary(summary: Any) -> None:
    """The summary fields that results.csv, Table 1 and the web report use."""
    if not isinstance(summary, dict) or not summary:
        raise _BadResult("summary is not a mapping of the evaluation's metrics")
    missing = [k for k in SUMMARY_KEYS if k not in summary]
    if missing:
        raise _BadResult(f"its summary lacks {', '.join(missing)}")
    _integer(summary["episodes"], "summary.episodes", 1)
    max_steps = _integer(summary["max_steps"], "summary.max_steps", 1)
    _number(summary["assr"], "summary.assr", 0.0, 1.0)
    _numbers(summary["assr_ci95"], "summary.assr_ci95", 2, 0.0, 1.0)
    _number(summary["ast"], "summary.ast", 0.0, max_steps)
    _numbers(summary["ast_ci95"], "summary.ast_ci95", 2, 0.0, max_steps)
    if summary["ast_success_only"] is not None:
        _number(summary["ast_success_only"], "summary.ast_success_only", 0.0, max_steps)
    for key in ("failures_left_area", "failures_time_limit"):
        if key in summary:
            _number(summary[key], f"summary.{key}", 0.0, 1.0)
    _text(summary["matsmi_version"], "summary.matsmi_version")


def _check_result(result: Any) -> None:
    if not isinstance(result, dict):
        raise _BadResult("it is not a mapping of result fields")
    missing = [k for k in RESULT_KEYS if k not in result]
    if missing:
        raise _BadResult(f"it lacks {', '.join(missing)}")
    _text(result["id"], "id")
    _text(result["policy"], "policy")
    if result["kind"] not in ("learned", "planner"):
        raise _BadResult(f"kind is {result['kind']!r}, not 'learned' or 'planner'")
    _number(result["target_speed"], "target_speed")
    if result["kind"] == "learned":
        _integer(result["seed"], "seed", 0)
        if "episodes_to_95pct_assr" not in result:
            raise _BadResult("it lacks episodes_to_95pct_assr")
        if result["episodes_to_95pct_assr"] is not None:
            _integer(result["episodes_to_95pct_assr"], "episodes_to_95pct_assr", 1)
    elif result["seed"] is not None:
        raise _BadResult(f"seed is {result['seed']!r}, but a planner trial has none (null)")
    summary = result["summary"]
    _check_summary(summary)
    found = result["found"]
    _numbers(found, "found", summary["episodes"], 0, 1)
    if not all(v in (0, 1) for v in found):
        raise _BadResult("found holds values other than 0 and 1")
    _numbers(result["detection_curve"], "detection_curve", summary["max_steps"] + 1, 0.0, 1.0)
    _number(result["seconds"], "seconds", 0.0)
    _text(result["host"], "host")


def read_result(path: Path) -> dict[str, Any]:
    """A trial's ``result.json``, every field that the tables and the web report use checked
    (types, ranges, a ``found`` entry per episode, a detection curve per step, no NaN or
    infinity): a damaged one is refused by name (ConfigError: remove it and rerun to run that
    trial again), never half-read into the tables. The one reader of trial results."""
    where = f"trial result {str(path)!r}"
    advice = "remove it and rerun to run that trial again"
    try:
        result = json.loads(Path(path).read_bytes(), parse_constant=_refuse_constant)
    except _BadResult as exc:
        raise ConfigError(f"{where} is not a matsmi result ({exc}): {advice}") from None
    except (OSError, ValueError, RecursionError) as exc:
        reason = "nested too deeply" if isinstance(exc, RecursionError) else exc
        raise ConfigError(f"{where} cannot be read ({reason}): {advice}") from None
    try:
        _check_result(result)
    except _BadResult as exc:
        raise ConfigError(f"{where} is not a matsmi result ({exc}): {advice}") from None
    return result


def check_result_of(result: dict[str, Any], spec: dict[str, Any], path: Path) -> dict[str, Any]:
    """``result`` (read from ``path`` by :func:`read_result`) if it is the result of the trial
    ``spec`` (its id, kind, policy, speed and seed); another trial's result is refused."""
    for key in ("id", "kind", "policy", "target_speed", "seed"):
        if result[key] != spec[key]:
            raise ConfigError(
                f"trial result {str(path)!r} belongs to another trial ({key} is "
                f"{result[key]!r}, not {spec[key]!r}): remove it and rerun to run that trial again"
            )
    return result


@dataclass
class _StopRequest:
    """The first stop signal that reached the grid while it ran (None until one does)."""

    signum: int | None = None

    def check(self) -> None:
        """Leave the loop that waits for trials (GridInterrupted) once a stop signal has come;
        :func:`_stop_signals` then hands the signal on."""
        if self.signum is not None:
            raise GridInterrupted(self.signum)


@contextmanager
def _stop_signals() -> Iterator[_StopRequest]:
    """While the block runs, SIGINT and SIGTERM only record themselves; the loops that wait for
    trials look every :data:`POLL_S`, stop the workers and leave by :meth:`_StopRequest.check`.
    On the way out the signal is given back to the handler it had before (so ``matsmi``'s own
    turns it into one line and exit 130 or 143, and Python's default into KeyboardInterrupt),
    :class:`GridInterrupted` being raised where there is none or it returns. A
    signal ignored before stays ignored; off the main thread (where Python delivers no signals)
    nothing is installed."""
    stop = _StopRequest()
    previous: dict[int, Any] = {}
    if threading.current_thread() is threading.main_thread():

        def record(signum: int, _frame: Any) -> None:
            if stop.signum is None:
                stop.signum = signum

        for signum in STOP_SIGNALS:
            handler = signal.getsignal(signum)
            if handler not in (signal.SIG_IGN, None):
                previous[signum] = signal.signal(signum, record)
    try:
        yield stop
    finally:
        for signum, handler in previous.items():
            signal.signal(signum, handler)
        if stop.signum is not None:  # also one that came after the last trial ended
            _pass_on(stop.signum, previous)


def _pass_on(signum: int, previous: dict[int, Any]) -> None:
    """Hand a stop signal to the Python handler it had before :func:`_stop_signals` (so it
    acts as it would have), then make sure the grid stops even where that handler returns or
    is the default action (:class:`GridInterrupted`: every ``finally`` above still runs, so a
    Ray instance of this call is shut down and the locks are let go)."""
    if callable(previous.get(signum)):
        signal.raise_signal(signum)
    raise GridInterrupted(signum)


PR_SET_PDEATHSIG = 1  # <linux/prctl.h>


def _worker_exit(signum: int, _frame: Any) -> None:
    """A worker's SIGTERM: free the semaphores it made (so the resource tracker does not warn
    of leaked ones) and exit at once; the trial's last checkpoint is what a rerun resumes."""
    from multiprocessing import util

    util._run_finalizers(0)  # what multiprocessing runs at a normal exit
    os._exit(128 + signum)


def _worker_init(parent_pid: int) -> None:
    """In each local worker, before any trial: ignore SIGINT (a Ctrl-C reaches the whole
    foreground process group; the parent stops its workers itself, all at once), exit
    cleanly on SIGTERM, and ask the kernel for SIGTERM when the parent dies, so a SIGKILLed
    ``reproduce`` leaves no orphan (Linux only; elsewhere the parent's own stopping is all
    there is)."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, _worker_exit)
    if not sys.platform.startswith("linux"):
        return
    import ctypes

    try:
        ctypes.CDLL(None, use_errno=True).prctl(PR_SET_PDEATHSIG, int(signal.SIGTERM))
    except (OSError, AttributeError):
        return
    if os.getppid() != parent_pid:  # the parent died before the request took effect
        os.kill(os.getpid(), signal.SIGTERM)


def _stop_pool(pool: ProcessPoolExecutor) -> None:
    """Cancel the queued trials and end the running ones' processes now: SIGTERM, then
    SIGKILL for a worker still alive after :data:`STOP_GRACE_S`."""
    processes = list((getattr(pool, "_processes", None) or {}).values())
    thread = getattr(pool, "_executor_manager_thread", None)  # shutdown() drops it from the pool
    with contextlib.suppress(OSError):  # the pool's pipes may already be gone: it is torn down
        pool.shutdown(wait=False, cancel_futures=True)
    for process in processes:
        process.terminate()
    deadline = time.monotonic() + STOP_GRACE_S
    for process in processes:
        process.join(max(0.0, deadline - time.monotonic()))
        if process.is_alive():
            process.kill()
            process.join()
    with contextlib.suppress(OSError):  # a wake-up of the pool's thread on a closed pipe
        pool.shutdown(wait=True)  # its thread sees the workers gone, and frees its queues
    _forget_pool_thread(thread)


def _forget_pool_thread(thread: threading.Thread | None) -> None:
    """Keep CPython's exit hook from waking a stopped pool's manager ``thread``: the hook writes
    to every pool's wake-up pipe, which stopping the workers can leave closed, and then prints
    an "Exception ignored ... Bad file descriptor" traceback after matsmi's last line. The
    thread needs no wake-up (its workers are gone). The caller takes ``thread`` from the pool
    before the first ``shutdown()``, which sets the pool's reference to None (CPython 3.11):
    read after it, there was nothing to forget and the race stayed open."""
    import concurrent.futures.process as futures_process

    wakeups = getattr(futures_process, "_threads_wakeups", None)
    if thread is None or wakeups is None:
        return
    thread.join(STOP_GRACE_S)
    wakeups.pop(thread, None)


def _local(
    specs: list[dict], out: Path, workers: int, stop: _StopRequest
) -> Iterator[tuple[dict, Any, int]]:
    """(spec, result or exception, still outstanding) as trials finish, on local processes;
    leaving early (a stop signal, or the caller closing the stream) stops every worker."""
    pool = ProcessPoolExecutor(
        max_workers=workers,
        mp_context=get_context("spawn"),
        initializer=_worker_init,
        initargs=(os.getpid(),),
    )
    finished = False
    try:
        pending = {pool.submit(run_trial, s, str(trial_dir(out, s["id"]))): s for s in specs}
        while pending:
            stop.check()
            done, _ = wait(pending, timeout=POLL_S, return_when=FIRST_COMPLETED)
            for future in done:
                spec = pending.pop(future)
                error = future.exception()
                yield spec, error if error is not None else future.result(), len(pending)
        finished = True
    finally:
        if finished:
            pool.shutdown(wait=True)
        else:
            _stop_pool(pool)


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


def _ray(specs: list[dict], out: Path, ray, stop: _StopRequest) -> Iterator[tuple[dict, Any, int]]:
    """The same on Ray (``ray`` connected by :func:`connect_ray`): one task with one CPU per
    trial; leaving early force-cancels every task not yet ended (which kills the worker
    running it)."""
    task = ray.remote(num_cpus=1)(run_trial)
    pending = {task.remote(s, str(trial_dir(out, s["id"]))): s for s in specs}
    try:
        while pending:
            stop.check()
            ready, _ = ray.wait(list(pending), num_returns=1, timeout=POLL_S)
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
    finally:
        for ref in pending:
            with suppress(Exception):  # it ended meanwhile, or the cluster is gone
                ray.cancel(ref, force=True)


def _is_legacy_grid(grid: GridConfig) -> Callable[[Path], bool]:
    """A folder an earlier matsmi wrote before output folders were marked: it holds a
    ``grid.yaml`` (checked in full by :func:`_saved_grid_matches`), or a ``trials`` folder of
    this grid's trial directories only."""
    ids = {s["id"] for s in trial_specs(grid)}

    def legacy(path: Path) -> bool:
        if (path / GRID_FILE).is_file():
            return True
        trials = path / "trials"
        return trials.is_dir() and all(e.is_dir() and e.name in ids for e in trials.iterdir())

    return legacy


def _output_dir(grid: GridConfig, out: Path):
    """The grid's output folder as :class:`matsmi.files.OutputDir` sees it, with the files
    the grid writes (so a directory in the place of one is refused before any work)."""
    from matsmi.files import OutputDir

    files = [GRID_FILE, GRID_LOCK, "results.csv", "timings.csv", "table1.md"]
    for spec in trial_specs(grid):
        files += [f"trials/{spec['id']}/{RESULT}", f"trials/{spec['id']}/{TRIAL_LOCK}"]
    return OutputDir(
        out, kind="reproduce", what="--out", legacy=_is_legacy_grid(grid), files=tuple(files)
    )


@contextmanager
def _signal_handlers_kept() -> Iterator[None]:
    """Put back the stop signals' handlers when the block ends: ``ray.init`` installs a SIGTERM
    handler of its own (exit status 15), where the grid stops Ray itself (:func:`run_grid`)
    and the signal then acts as it did before."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    kept = {signum: signal.getsignal(signum) for signum in STOP_SIGNALS}
    try:
        yield
    finally:
        for signum, handler in kept.items():
            if handler is not None:
                signal.signal(signum, handler)


@contextmanager
def _grid_lock(out: Path) -> Iterator[None]:
    """Own ``out`` for the block (module docstring), or refuse at once naming its owner."""

    def busy(owner: str) -> ConfigError:
        return ConfigError(
            f"--out {str(out)!r} is in use by another matsmi reproduce ({owner}): wait for it "
            "to finish or stop it, or choose another --out"
        )

    with exclusive_lock(out / GRID_LOCK, busy):
        yield


def run_grid(
    grid: GridConfig,
    out: Path,
    *,
    workers: int | None = None,
    ray_address: str | None = None,
    on_update: Callable[[GridReport, int], None] | None = None,
) -> GridReport:
    """Run every unfinished trial of ``grid`` into ``out/trials``; ``on_update(report,
    outstanding)`` once at the start and after each trial ends.

    Before anything is written: ``out`` must be new, empty, a grid folder of matsmi's (marked,
    or written by an earlier matsmi) of this same grid, with no damaged result, and not in use
    by another run; a cluster address must answer. SIGINT and SIGTERM stop the grid and its
    workers (module docstring)."""
    out = Path(out)
    output = _output_dir(grid, out)
    output.check()
    if ray_address is not None:
        require_ray()
        check_ray_address(ray_address)
    write_grid_file = not _saved_grid_matches(grid, out)
    specs = trial_specs(grid)
    done = [s for s in specs if (trial_dir(out, s["id"]) / RESULT).exists()]
    for spec in done:  # a damaged result is refused now, not after the others have run
        path = trial_dir(out, spec["id"]) / RESULT
        check_result_of(read_result(path), spec, path)
    output.claim()
    with _grid_lock(out):
        ray = None
        if ray_address is not None:
            owned = not require_ray().is_initialized()
            with _signal_handlers_kept():
                ray = connect_ray(ray_address, workers)
        try:
            if write_grid_file:
                _write_grid_file(grid, out)
            todo = [s for s in specs if s not in done]
            return _run_trials(todo, len(specs), out, workers, ray, on_update)
        finally:
            if ray is not None and owned:
                ray.shutdown()


def _run_trials(
    todo: list[dict],
    total: int,
    out: Path,
    workers: int | None,
    ray,
    on_update: Callable[[GridReport, int], None] | None,
) -> GridReport:
    """Run the unfinished trials ``todo`` of a grid of ``total``, stopping on a signal."""
    report = GridReport(total=total, skipped=total - len(todo))
    started = time.perf_counter()
    if on_update is not None:
        on_update(report, len(todo))
    if todo:
        with _stop_signals() as stop:
            if ray is not None:
                stream = _ray(todo, out, ray, stop)
            else:
                stream = _local(todo, out, workers or os.cpu_count() or 1, stop)
            with closing(stream):  # closed (its workers stopped) before the signal acts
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
            results.append(check_result_of(read_result(path), spec, path))
    return results
