"""Slow: the shipped pretrained policies are what ``matsmi train`` makes with their seed.

Run with ``./scripts/test-slow``: retrains MADDPG and MATSMI at 3 m/s (the quickest speed,
10 000 episodes each, about 3.5 minutes here) and the warm-started MAPPO at 3 m/s (planning,
cloning and 50 000 episodes, about 5 minutes), and compares every actor weight with the
shipped file bit for bit.

Bit for bit holds on the platform a file was trained on: elsewhere numpy's transcendental
functions round differently (``tests/sim/test_world_regression.py``), the episodes differ in their
last bits, and so do the weights. Each file's platform is recorded below by the probe digest of
that test (the SIMD path numpy takes, not the CPU's vendor); on another path its test is
skipped, not failed, and the skip names this machine's path.
"""

from __future__ import annotations

import platform
from pathlib import Path

import pytest
import torch
from cli_helpers import run
from sim.test_world_regression import AVX512_PROBE, NO_AVX512_PROBE, _probe, simd_path

from matsmi.config import load_scenario
from matsmi.rl.policy import pretrained_path

TRAINED_ON = {
    "maddpg": (AVX512_PROBE, "GenuineIntel"),
    "matsmi": (AVX512_PROBE, "GenuineIntel"),
    "mappo": (NO_AVX512_PROBE, "GenuineIntel"),
}
"""The platform each shipped 3 m/s file was trained on: numpy's path (the probe digest of
``tests/sim/test_world_regression.py``: its AVX-512 loops for the paper's learners, none for
MAPPO) and the CPU's vendor (an Intel Xeon, 2026-12-15 and 16). The numpy path alone does not
pin the bits: on an AMD EPYC whose numpy takes the same AVX-512 path, the code that made the
3 m/s MADDPG file (commit 4b15c26) and today's train identical weights, which differ from the
file's (2026-12-21), so torch's CPU kernels round by vendor too."""


def _cpu_vendor() -> str:
    try:
        text = Path("/proc/cpuinfo").read_text()
    except OSError:
        return platform.processor() or "unknown"
    return next(
        (ln.split(":")[1].strip() for ln in text.splitlines() if "vendor_id" in ln), "unknown"
    )


def _same_platform(algo: str) -> None:
    probe, vendor = TRAINED_ON[algo]
    if _probe() != probe or _cpu_vendor() != vendor:
        pytest.skip(
            f"the shipped {algo} file was trained on another platform ({vendor}, numpy path "
            f"{'with' if probe == AVX512_PROBE else 'without'} AVX-512) that rounds differently "
            f"from this machine's ({_cpu_vendor()}, {simd_path()})"
        )


@pytest.mark.slow
@pytest.mark.parametrize("algo", ["maddpg", "matsmi"])
def test_shipped_3mps_policies_are_reproduced_by_training(tmp_path, algo):
    _same_platform(algo)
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
    trained = torch.load(run_dir / "policy.pt", weights_only=True)["actors"]
    shipped = torch.load(
        pretrained_path(f"{algo}-pretrained", load_scenario(target_speed=3.0)), weights_only=True
    )["actors"]
    assert trained.keys() == shipped.keys()
    for key in trained:
        assert torch.equal(trained[key], shipped[key]), key


@pytest.mark.slow
def test_shipped_3mps_mappo_is_reproduced_by_training(tmp_path, monkeypatch):
    """The recipe of docs/results/mappo.md (plans the
    3 m/s scenario into a fresh cache first)."""
    _same_platform("mappo")
    monkeypatch.setenv("MATSMI_CACHE_DIR", str(tmp_path / "cache"))
    run_dir = tmp_path / "mappo-3"
    train_sets = {
        "hidden": 128,
        "init_action_std": 0.2,
        "warm_start": "optimized",
        "eval_every": 10000,
        "checkpoint_every": 2000,
    }
    run(
        "train",
        *("--algo", "mappo", "--target-speed", "3", "--num-envs", "1024"),
        *("--episodes", "50000", "--seed", "0", "--run-dir", str(run_dir)),
        *("--set", "reward=belief", "--set", "observe_step_fraction=true"),
        *(arg for k, v in train_sets.items() for arg in ("--train-set", f"{k}={v}")),
        fresh=True,
    )
    trained = torch.load(run_dir / "policy.pt", weights_only=True)["actors"]
    shipped = torch.load(
        pretrained_path("mappo-pretrained", load_scenario(target_speed=3.0)), weights_only=True
    )["actors"]
    assert trained.keys() == shipped.keys()
    for key in trained:
        assert torch.equal(trained[key], shipped[key]), key
