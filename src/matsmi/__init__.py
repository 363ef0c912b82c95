"""matsmi: multi-AUV maritime search for moving, invisible objects.

``make_world`` gives the batched simulator, ``make_env`` a PettingZoo ``ParallelEnv``,
``make_torchrl_env`` a batched TorchRL environment (needs the ``torchrl`` extra); all take a
scenario preset (``paper`` by default) and keyword overrides of any config field.

``pip install matsmi`` installs what the first two need (numpy, scipy, gymnasium, pettingzoo,
pyyaml, tqdm); the rest comes in extras, listed in :mod:`matsmi.extras`.
"""

from __future__ import annotations

from importlib.metadata import PackageNotFoundError, version
from pathlib import Path
from typing import Any

try:
    __version__ = version("matsmi")
except PackageNotFoundError:  # running from a source tree that was never installed
    __version__ = "0.0.0+unknown"


def make_world(num_envs: int = 1, scenario: str | Path = "paper", seed: int = 0, **overrides: Any):
    """A :class:`~matsmi.sim.world.World` of ``num_envs`` environments.

    ``make_world(1024, target_speed=3.0, sonar="sector_scan")``.
    """
    from matsmi.config import load_scenario
    from matsmi.sim.world import World

    return World(load_scenario(scenario, **overrides), num_envs=num_envs, seed=seed)


def make_env(scenario: str | Path = "paper", render_mode: str | None = None, **overrides: Any):
    """A PettingZoo ``ParallelEnv`` (:class:`~matsmi.envs.parallel.SearchParallelEnv`)."""
    from matsmi.config import load_scenario
    from matsmi.envs.parallel import SearchParallelEnv

    return SearchParallelEnv(load_scenario(scenario, **overrides), render_mode=render_mode)


def make_torchrl_env(
    num_envs: int,
    scenario: str | Path = "paper",
    seed: int = 0,
    device: str = "cpu",
    **overrides: Any,
):
    """A TorchRL ``EnvBase`` over a world of ``num_envs`` environments, batch size
    ``[num_envs]`` (:class:`~matsmi.envs.torchrl_env.MatsmiTorchRLEnv`)."""
    from matsmi.extras import requires

    with requires("torchrl", "make_torchrl_env"):
        from matsmi.envs.torchrl_env import MatsmiTorchRLEnv

    return MatsmiTorchRLEnv(make_world(num_envs, scenario, seed, **overrides), device=device)


__all__ = ["__version__", "make_env", "make_torchrl_env", "make_world"]
