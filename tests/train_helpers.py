"""A training run stopped between two checkpoints in this process, then resumed: what a SIGKILL
leaves (the real SIGKILL, a process of its own, is ``cli_helpers.kill_and_resume``)."""

from __future__ import annotations

import pytest

from matsmi.rl.train import Trainer, train


class Stopped(Exception):
    """Stands for a SIGKILL: the run stops between two steps, its files as they are."""


def stop_and_resume(cfg, scenario, run_dir, monkeypatch, *, checkpoint: int, past: int):
    """Train ``cfg`` into ``run_dir`` until ``past`` episodes after a checkpoint at or beyond
    episode ``checkpoint``, stop there, then resume to the end; (the episodes written when it
    stopped, the resumed trainer)."""
    original = Trainer.step

    def step_then_stop(self, on_episode):
        original(self, on_episode)
        if self.saved_episode >= checkpoint and self.episode >= self.saved_episode + past:
            raise Stopped  # some episodes past a checkpoint, before the next one

    monkeypatch.setattr(Trainer, "step", step_then_stop)
    with pytest.raises(Stopped):
        train(cfg, scenario, run_dir, progress=False)
    with (run_dir / "metrics.csv").open() as fh:
        written = sum(1 for _ in fh) - 1  # less the header
    monkeypatch.setattr(Trainer, "step", original)
    return written, train(cfg, scenario, run_dir, resume=True, progress=False)
