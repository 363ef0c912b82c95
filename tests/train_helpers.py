"""A run stopped between checkpoints in this process, then resumed (a real SIGKILL:
``cli_helpers.kill_and_resume``)."""

from __future__ import annotations

import pytest

from matsmi.rl.train import Trainer, train


class Stopped(Exception):
    """Stands for a SIGKILL: the run stops between two steps, its files as they are."""


def stop_and_resume(cfg, scenario, run_dir, monkeypatch, *, checkpoint: int, past: int):
    """Train until ``past`` episodes after a checkpoint at episode ``checkpoint`` or later, stop,
    resume to the end: (episodes written at the stop, the resumed trainer)."""
    original = Trainer.step

    def step_then_stop(self, on_episode):
        original(self, on_episode)
        if self.saved_episode >= checkpoint and self.episode >= self.saved_episode + past:
            raise Stopped

    monkeypatch.setattr(Trainer, "step", step_then_stop)
    with pytest.raises(Stopped):
        train(cfg, scenario, run_dir, progress=False)
    with (run_dir / "metrics.csv").open() as fh:
        written = sum(1 for _ in fh) - 1  # less the header
    monkeypatch.setattr(Trainer, "step", original)
    return written, train(cfg, scenario, run_dir, resume=True, progress=False)
