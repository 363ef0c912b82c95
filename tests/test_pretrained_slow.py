"""Slow: the shipped pretrained policies are what ``matsmi train`` makes with their seed.

Run with ``./scripts/test-slow`` (about 1.5 minutes here): retrains MADDPG at 3 m/s
(the quickest of the six, 10 000 episodes) and compares every actor weight with the shipped
file bit for bit.
"""

from __future__ import annotations

import pytest
import torch
from cli_helpers import run

from matsmi.policies.learned import pretrained_path


@pytest.mark.slow
def test_shipped_maddpg_3mps_is_reproduced_by_training(tmp_path):
    run_dir = tmp_path / "maddpg-3"
    run(
        "train",
        "--algo",
        "maddpg",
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
    shipped = torch.load(pretrained_path("maddpg-pretrained", 3.0), weights_only=False)["actors"]
    assert trained.keys() == shipped.keys()
    for key in trained:
        assert torch.equal(trained[key], shipped[key]), key
