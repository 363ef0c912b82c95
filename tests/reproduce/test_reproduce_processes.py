"""``matsmi reproduce`` and its processes: SIGTERM, SIGINT and SIGKILL leave no live worker and a
grid that a rerun finishes; one process owns a trial, one run owns an output folder."""

from __future__ import annotations

import csv
import os
import re
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest
from cli_helpers import run
from grid_helpers import grid_file

from matsmi.errors import ConfigError
from matsmi.files import OutputDir
from matsmi.reproduce.grid import load_grid
from matsmi.reproduce.runner import GRID_LOCK, GridInterrupted, run_grid
from matsmi.reproduce.trials import (
    RESULT,
    TRIAL_LOCK,
    TrialBusy,
    exclusive_lock,
    run_trial,
    trial_dir,
    trial_specs,
)

pytestmark = pytest.mark.skipif(not Path("/proc/self/stat").exists(), reason="needs /proc")


def _stat(pid: int) -> tuple[str, int, int] | None:
    """(state, parent pid, session id) of a process, None when it is gone."""
    try:
        text = Path(f"/proc/{pid}/stat").read_text()
    except OSError:
        return None
    fields = text[text.rindex(")") + 2 :].split()  # after "pid (comm) "
    return fields[0], int(fields[1]), int(fields[3])


def _cmdline(pid: int) -> str:
    try:
        return Path(f"/proc/{pid}/cmdline").read_bytes().replace(b"\0", b" ").decode()
    except OSError:
        return ""


def _live(pids) -> list[int]:
    """The processes of ``pids`` still alive (a zombie waits only to be reaped: not alive)."""
    return [p for p in pids if (s := _stat(p)) is not None and s[0] not in ("Z", "X")]


def _processes() -> dict[int, tuple[str, int, int]]:
    return {
        int(d.name): s
        for d in Path("/proc").iterdir()
        if d.name.isdigit() and (s := _stat(int(d.name)))
    }


def _descendants(pid: int) -> set[int]:
    children: dict[int, list[int]] = {}
    for child, (_, parent, _) in _processes().items():
        children.setdefault(parent, []).append(child)
    found, todo = set(), [pid]
    while todo:
        for child in children.get(todo.pop(), []):
            found.add(child)
            todo.append(child)
    return found


def _session(sid: int) -> set[int]:
    return {p for p, (_, _, s) in _processes().items() if s == sid}


def _wait_gone(pids, seconds: float = 15.0) -> list[int]:
    deadline = time.monotonic() + seconds
    while _live(pids) and time.monotonic() < deadline:
        time.sleep(0.05)
    return _live(pids)


EPISODES = 160
"""Training episodes of each learned trial: enough that the signal comes mid-training."""


def _slow_grid(tmp_path: Path) -> Path:
    """A learned trial and a planner on one worker: the planner waits in the queue while the
    learner trains."""
    return grid_file(
        tmp_path,
        algos=["maddpg"],
        target_speeds=[1.0],
        seeds=[0],
        planners=["spiral"],
        train_episodes=EPISODES,
        eval_episodes=20,
    )


def _start(grid_path: Path, out: Path, tmp_path: Path) -> subprocess.Popen:
    cmd = [sys.executable, "-m", "matsmi", "reproduce", "--preset", str(grid_path)]
    cmd += ["--out", str(out), "--workers", "1"]
    return subprocess.Popen(
        cmd,
        stdout=subprocess.DEVNULL,
        stderr=(tmp_path / "stderr.txt").open("wb"),
        start_new_session=True,
    )


def _wait_training(proc: subprocess.Popen, run_dir: Path) -> None:
    """Until the trial's run has a checkpoint and an episode past it in metrics.csv."""
    deadline = time.monotonic() + 300
    while True:
        assert proc.poll() is None, "the grid ended before the signal"
        assert time.monotonic() < deadline, "the trial did not start training"
        if (run_dir / "checkpoint.pt").is_file() and (run_dir / "metrics.csv").is_file():
            with (run_dir / "metrics.csv").open() as fh:
                if sum(1 for _ in fh) > 21:  # header + 20 checkpointed episodes + one more
                    return
        time.sleep(0.05)


def _episodes(run_dir: Path) -> list[int]:
    with (run_dir / "metrics.csv").open() as fh:
        return [int(r["episode"]) for r in csv.DictReader(fh)]


@pytest.mark.slow  # a grid's process, its worker and a rerun's
def test_sigterm_stops_every_worker_and_a_rerun_finishes_the_grid(tmp_path):
    grid_path, out = _slow_grid(tmp_path), tmp_path / "out"
    proc = _start(grid_path, out, tmp_path)
    first = trial_dir(out, "maddpg-1mps-seed0")
    while not first.is_dir():  # the grid holds its folder
        assert proc.poll() is None, "the grid ended early"
        time.sleep(0.05)
    # a second grid on the same folder is refused at once, naming the running one
    second = run("reproduce", "--preset", str(grid_path), "--out", str(out), check=False)
    assert second.returncode == 2
    assert re.fullmatch(
        rf"error: --out {re.escape(repr(str(out)))} is in use by another matsmi reproduce "
        rf"\(pid {proc.pid} on host .+, started \d{{4}}-\d\d-\d\d \d\d:\d\d:\d\d UTC\): wait "
        r"for it to finish or stop it, or choose another --out",
        second.stderr.strip(),
    ), second.stderr
    _wait_training(proc, first / "run")
    workers = _descendants(proc.pid)
    assert workers, "the grid runs its trials in worker processes"
    proc.send_signal(signal.SIGTERM)
    assert proc.wait(timeout=30) == 128 + signal.SIGTERM
    assert _wait_gone(workers | _session(proc.pid)) == []
    stderr = (tmp_path / "stderr.txt").read_text().strip().splitlines()
    assert stderr[-1].startswith("error: terminated")
    assert not list((out / "trials").glob(f"*/{RESULT}")), "queued trials were cancelled"
    killed_at = _episodes(first / "run")[-1]
    assert 20 < killed_at < EPISODES, killed_at
    rerun = run_grid(load_grid(grid_path), out, workers=1)
    assert (rerun.done, rerun.failed) == (2, {})
    assert _episodes(first / "run") == list(range(1, EPISODES + 1))  # resumed: nothing run twice


@pytest.mark.slow
def test_sigint_stops_the_workers_at_once(tmp_path):
    grid_path, out = _slow_grid(tmp_path), tmp_path / "out"
    proc = _start(grid_path, out, tmp_path)
    _wait_training(proc, trial_dir(out, "maddpg-1mps-seed0") / "run")
    workers = _descendants(proc.pid)
    proc.send_signal(signal.SIGINT)
    assert proc.wait(timeout=30) == 128 + signal.SIGINT
    assert _wait_gone(workers | _session(proc.pid)) == []
    assert not list((out / "trials").glob(f"*/{RESULT}"))


@pytest.mark.slow
def test_a_sigkilled_grid_leaves_no_orphan_worker(tmp_path):
    """Only the parent is killed (not its process group): its workers die with it."""
    grid_path, out = _slow_grid(tmp_path), tmp_path / "out"
    proc = _start(grid_path, out, tmp_path)
    run_dir = trial_dir(out, "maddpg-1mps-seed0") / "run"
    _wait_training(proc, run_dir)
    workers = _descendants(proc.pid)
    proc.send_signal(signal.SIGKILL)
    proc.wait(timeout=30)
    assert _wait_gone(workers | _session(proc.pid)) == []
    rows = len(_episodes(run_dir))
    time.sleep(0.5)
    assert len(_episodes(run_dir)) == rows  # nobody trains into the trial any more


def test_a_trial_owned_by_another_process_is_not_run_twice(tmp_path):
    grid = load_grid(grid_file(tmp_path, algos=["maddpg"], seeds=[0], target_speeds=[1.0]))
    spec = next(s for s in trial_specs(grid) if s["policy"] == "spiral")
    folder = trial_dir(tmp_path / "out", spec["id"])
    with exclusive_lock(folder / TRIAL_LOCK, RuntimeError), pytest.raises(TrialBusy) as err:
        run_trial(spec, str(folder))
    assert re.fullmatch(
        rf"trial spiral-1mps is being run by another process \(pid {os.getpid()} on host .+, "
        r"started .+ UTC\): it is not run twice; wait for that process to end \(or stop it\) "
        "and rerun",
        str(err.value),
    )
    assert not (folder / RESULT).exists()


def test_a_trial_finished_meanwhile_is_returned_not_run_again(tmp_path):
    grid = load_grid(grid_file(tmp_path, algos=["maddpg"], seeds=[0], target_speeds=[1.0]))
    spec = next(s for s in trial_specs(grid) if s["policy"] == "spiral")
    folder = trial_dir(tmp_path / "out", spec["id"])
    result = run_trial({**spec, "eval_episodes": 4}, str(folder))
    written = (folder / RESULT).stat().st_mtime_ns
    assert run_trial(spec, str(folder)) == result
    assert (folder / RESULT).stat().st_mtime_ns == written


def test_a_second_grid_on_one_folder_is_refused_before_any_work(tmp_path):
    grid = load_grid(grid_file(tmp_path, algos=["maddpg"], seeds=[0], target_speeds=[1.0]))
    out = tmp_path / "out"
    OutputDir(out, kind="reproduce").claim()  # as the running grid did before taking its lock
    with exclusive_lock(out / GRID_LOCK, RuntimeError):
        before = sorted(p.name for p in out.iterdir())
        with pytest.raises(
            ConfigError, match=rf"is in use by another matsmi reproduce \(pid {os.getpid()} "
        ):
            run_grid(grid, out, workers=1)
    assert not (out / "grid.yaml").exists() and not (out / "trials").exists()
    assert set(p.name for p in out.iterdir()) - set(before) <= {"matsmi-output.json"}


def test_a_stopped_pool_is_not_woken_at_exit():
    """CPython's exit hook writes to the wake-up pipe of every pool thread it knows; a pool the
    grid stopped has had its pipes torn down, so its thread must be forgotten, or a SIGTERMed
    grid ends on an "Exception ignored ... Bad file descriptor" traceback (seen in CI)."""
    import concurrent.futures.process as futures_process
    from concurrent.futures import ProcessPoolExecutor
    from multiprocessing import get_context

    from matsmi.reproduce.runner import _stop_pool

    pool = ProcessPoolExecutor(max_workers=1, mp_context=get_context("spawn"))
    pool.submit(time.sleep, 60)
    thread = pool._executor_manager_thread
    assert thread in futures_process._threads_wakeups
    _stop_pool(pool)
    assert thread not in futures_process._threads_wakeups
    assert not thread.is_alive()


def test_grid_interrupted_exits_as_the_shell_reports_the_signal():
    assert GridInterrupted(signal.SIGTERM).code == 143
    assert GridInterrupted(signal.SIGINT).code == 130
    assert str(GridInterrupted(signal.SIGTERM)).startswith("interrupted by SIGTERM: ")


@pytest.mark.slow
def test_sigterm_on_ray_stops_every_task_and_the_ray_instance(tmp_path, monkeypatch):
    pytest.importorskip("ray")
    monkeypatch.setenv("RAY_worker_niceness", "0")  # Ray's 15 starves its workers under load
    grid_path, out = _slow_grid(tmp_path), tmp_path / "out"
    cmd = [sys.executable, "-m", "matsmi", "reproduce", "--preset", str(grid_path)]
    cmd += ["--out", str(out), "--workers", "1", "--ray-address", "local"]
    proc = subprocess.Popen(
        cmd,
        stdout=subprocess.DEVNULL,
        stderr=(tmp_path / "stderr.txt").open("wb"),
        start_new_session=True,
    )
    _wait_training(proc, trial_dir(out, "maddpg-1mps-seed0") / "run")
    started = _descendants(proc.pid) | _session(proc.pid)
    proc.send_signal(signal.SIGTERM)
    assert proc.wait(timeout=60) == 128 + signal.SIGTERM
    assert _wait_gone(started | _session(proc.pid), seconds=30) == []
    assert not list((out / "trials").glob(f"*/{RESULT}"))


@pytest.mark.slow
@pytest.mark.parametrize(
    ("signum", "raised"), [(signal.SIGTERM, GridInterrupted), (signal.SIGINT, KeyboardInterrupt)]
)
def test_run_grid_in_python_stops_its_workers_on_a_signal(tmp_path, signum, raised):
    """Called from Python, where SIGTERM has no handler and SIGINT raises KeyboardInterrupt:
    the workers are stopped first, then the signal acts."""
    grid, out = load_grid(_slow_grid(tmp_path)), tmp_path / "out"
    run_dir = trial_dir(out, "maddpg-1mps-seed0") / "run"
    workers: set[int] = set()

    def signal_when_training() -> None:
        deadline = time.monotonic() + 300
        while not (run_dir / "checkpoint.pt").is_file() and time.monotonic() < deadline:
            time.sleep(0.05)
        # the pool's workers; not multiprocessing's resource tracker, which serves this
        # process for as long as it lives
        workers.update(p for p in _descendants(os.getpid()) if "spawn_main" in _cmdline(p))
        os.kill(os.getpid(), signum)

    threading.Thread(target=signal_when_training, daemon=True).start()
    with pytest.raises(raised) as err:
        run_grid(grid, out, workers=1)
    if raised is GridInterrupted:
        assert err.value.code == 143
    assert workers and _wait_gone(workers) == []
    assert signal.getsignal(signal.SIGTERM) == signal.SIG_DFL  # the handlers are put back
    assert signal.getsignal(signal.SIGINT) == signal.default_int_handler
