"""One trial of a grid: a pure function of its spec (config in, metrics and files out).

A trial is either *learned* (train one algorithm at one target speed and seed, then evaluate
its noise-free policy on the grid's paired episode set) or *planner* (evaluate one planner on
that same set). :func:`run_trial` needs nothing but its spec and a directory, so it runs the
same in a local worker process or as a Ray task; it writes ``result.json`` atomically as its
last act, so a trial either has its whole result or none. A learned trial that was killed
resumes from its run's last checkpoint.

One process owns a trial at a time: :func:`run_trial` holds an exclusive ``flock`` on the
trial's lock file (:data:`TRIAL_LOCK`) from start to end, and refuses a trial whose lock another
process holds (:class:`TrialBusy`). The kernel releases a lock when its holder dies, so a
crashed or killed owner never leaves a trial stuck; the file itself stays (removing a lock file
races with the next holder), its text naming the last owner for the message.
"""

from __future__ import annotations

import json
import os
import shutil
import socket
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

try:
    import fcntl
except ImportError:  # not POSIX: no advisory locks, one run at a time is the user's to keep
    fcntl = None

from matsmi.config import own_train_values
from matsmi.files import atomic_write_bytes
from matsmi.reproduce.grid import GridConfig

RESULT = "result.json"
TRIAL_LOCK = ".trial.lock"
"""The lock file in a trial's directory (module docstring)."""


class TrialBusy(RuntimeError):
    """Another live process holds the trial's lock: it is running that trial now."""


def _owner_text() -> str:
    started = time.strftime("%Y-%m-%d %H:%M:%S UTC", time.gmtime())
    return json.dumps({"pid": os.getpid(), "host": socket.gethostname(), "started": started})


def lock_owner(path: Path) -> str:
    """Who holds (or last held) the lock file ``path``, as its text names them: "pid 12 on
    host h, started 2026-01-02 03:04:05 UTC", or "an unknown process" for a file without a
    readable owner."""
    try:
        doc = json.loads(Path(path).read_bytes())
        return f"pid {int(doc['pid'])} on host {doc['host']}, started {doc['started']}"
    except (OSError, ValueError, TypeError, KeyError, RecursionError):
        return "an unknown process"


@contextmanager
def exclusive_lock(path: Path, busy: Callable[[str], BaseException]) -> Iterator[None]:
    """Hold an exclusive ``flock`` on ``path`` (created if need be) for the block, its text
    naming this process; raise ``busy(owner)`` at once when another process holds it. No-op
    where ``fcntl`` is missing."""
    if fcntl is None:
        yield
        return
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd = os.open(path, os.O_RDWR | os.O_CREAT, 0o644)
    try:
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            raise busy(lock_owner(path)) from None
        os.ftruncate(fd, 0)
        os.pwrite(fd, _owner_text().encode(), 0)
        yield
    finally:
        os.close(fd)  # releases the lock


def speed_tag(speed_mps: float) -> str:
    return f"{speed_mps:g}mps"


def trial_dir(out: Path, trial_id: str) -> Path:
    """Where a grid written to ``out`` keeps the trial ``trial_id``."""
    return Path(out) / "trials" / trial_id


def trial_specs(grid: GridConfig) -> list[dict[str, Any]]:
    """Every trial of the grid, in a fixed order: learned ones (algo x speed x seed), then
    planners (planner x speed)."""

    def spec(trial_id: str, kind: str, policy: str, speed: float, seed: int | None, **extra):
        return {
            "id": trial_id,
            "kind": kind,
            "policy": policy,
            "target_speed": speed,
            "seed": seed,
            "scenario": grid.scenario,
            "scenario_set": dict(grid.scenario_set),
            "eval_episodes": grid.eval_episodes,
            "eval_seed": grid.eval_seed,
            **extra,
        }

    specs = []
    for algo in grid.algos:
        recipe = grid.algo_set.get(algo, {})
        for speed in grid.target_speeds:
            for seed in grid.seeds:
                shared = own_train_values(grid.train_set, algo)  # the keys algo reads
                train = {**shared, **recipe.get("train_set", {}), "algo": algo}
                train.update(seed=seed, episodes=grid.train_episodes)
                trial_id = f"{algo}-{speed_tag(speed)}-seed{seed}"
                # trained in its own scenario variant, evaluated on the grid's (paired) one
                own = {**grid.scenario_set, **recipe.get("scenario_set", {})}
                specs.append(
                    spec(
                        trial_id, "learned", algo, speed, seed, train=train, train_scenario_set=own
                    )
                )
    for name in grid.planners:
        for speed in grid.target_speeds:
            specs.append(spec(f"{name}-{speed_tag(speed)}", "planner", name, speed, None))
    return specs


def scenario_at(scenario: str, overrides: dict[str, Any], speed_mps: float):
    """A grid's scenario (preset or YAML, with its overrides) at one target speed."""
    from matsmi.config import load_scenario

    return load_scenario(scenario, **{**overrides, "target_speed": speed_mps})


def _scenario(spec: dict[str, Any]):
    return scenario_at(spec["scenario"], spec["scenario_set"], spec["target_speed"])


def _train(spec: dict[str, Any], run_dir: Path) -> int | None:
    """Train (or resume) the trial's run; the episode at which its rolling ASSR first reaches
    95 % of its final level (paper §4.3), ``None`` if it never does."""
    from matsmi.config import make_train_config
    from matsmi.evaluation.learning import episodes_to_fraction, read_run
    from matsmi.rl.train import CHECKPOINT, train

    resume = (run_dir / CHECKPOINT).is_file()
    if not resume and run_dir.exists():
        shutil.rmtree(run_dir)  # killed before its first checkpoint: nothing to keep
    scenario = scenario_at(spec["scenario"], spec["train_scenario_set"], spec["target_speed"])
    train(make_train_config(**spec["train"]), scenario, run_dir, resume=resume, progress=False)
    _, columns = read_run(run_dir)
    return episodes_to_fraction(columns["success"])


def run_trial(spec: dict[str, Any], trial_dir: str) -> dict[str, Any]:
    """Run one trial into ``trial_dir`` and return its result (also written to result.json),
    owning the trial's lock throughout; a trial another process is running is refused
    (:class:`TrialBusy`), and one that another process finished meanwhile is not run again:
    its result is returned."""

    def busy(owner: str) -> TrialBusy:
        return TrialBusy(
            f"trial {spec['id']} is being run by another process ({owner}): it is not run "
            "twice; wait for that process to end (or stop it) and rerun"
        )

    folder = Path(trial_dir)
    with exclusive_lock(folder / TRIAL_LOCK, busy):
        if (folder / RESULT).is_file():
            from matsmi.reproduce.runner import read_result

            return read_result(folder / RESULT)
        return _run_owned_trial(spec, folder)


def _run_owned_trial(spec: dict[str, Any], folder: Path) -> dict[str, Any]:
    from matsmi.evaluation.evaluate import evaluate

    started = time.perf_counter()
    result: dict[str, Any] = {
        key: spec[key] for key in ("id", "kind", "policy", "target_speed", "seed")
    }
    if spec["kind"] == "learned":
        run_dir = folder / "run"
        result["episodes_to_95pct_assr"] = _train(spec, run_dir)
        policy = str(run_dir)
    else:
        policy = spec["policy"]
    evaluation = evaluate(
        policy, _scenario(spec), episodes=spec["eval_episodes"], seed=spec["eval_seed"]
    )
    summary = {k: v for k, v in evaluation.summary.items() if k not in ("run_dir", "policy")}
    result.update(
        {
            "summary": summary,
            "found": evaluation.records.found.astype(int).tolist(),
            "detection_curve": evaluation.curve.round(6).tolist(),
            "seconds": round(time.perf_counter() - started, 2),
            "host": socket.gethostname(),
        }
    )
    # allow_nan=False: a NaN fails the trial now rather than leaving a result no reader takes
    atomic_write_bytes(folder / RESULT, json.dumps(result, allow_nan=False).encode())
    return result
