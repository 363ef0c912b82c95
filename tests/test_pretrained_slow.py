"""Slow: the shipped pretrained policies are what ``matsmi train`` makes with their seed.

Run with ``./scripts/test-slow`` (about 3.5 minutes here): retrains MADDPG and MATSMI at
3 m/s (the quickest of the six settings, 10 000 episodes each) and compares every actor weight
with the shipped file bit for bit.
"""

from __future__ import annotations

import pytest
import torch
from cli_helpers import run

from matsmi.rl.policy import pretrained_path


@pytest.mark.slow
@pytest.mark.parametrize("algo", ["maddpg", "matsmi"])
def test_shipped_3mps_policies_are_reproduced_by_training(tmp_path, algo):
    run_dir = tmp_path / f"{algo}-3"
    run(
        "train",
        "--algo",
        algo,
        "--target-speed",
        "3",
        "--episodes",
        "10000",
        "--seed",
        "0",
        "--run-dir",
        str(run_dir),
    )
    trained = torch.load(run_dir / "policy.pt", weights_only=False)["actors"]
    shipped = torch.load(pretrained_path(f"{algo}-pretrained", 3.0), weights_only=False)["actors"]
    assert trained.keys() == shipped.keys()
    for key in trained:
        assert torch.equal(trained[key], shipped[key]), key
