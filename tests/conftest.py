"""Shared fixtures: a tiny scenario and a drift that holds the target still for geometry tests."""

from __future__ import annotations

from pathlib import Path

import pytest
from hypothesis import settings
from world_helpers import StillDrift

from matsmi.config import load_scenario
from matsmi.sim.world import World

settings.register_profile("matsmi", deadline=None, max_examples=60)
settings.load_profile("matsmi")

DATA = Path(__file__).parent / "data"

LONGEST_FIRST = (
    "test_webreport.py",
    "test_studies.py",
    "test_cli.py",
    "test_reproduce.py",
    "test_reproduce_recovery.py",
    "test_case_currents.py",
    "test_ppo.py",
    "test_webreport_case.py",
    "test_run_dir.py",
    "test_warm_start.py",
    "test_bayes.py",
    "test_rl.py",
    "test_foreign_folders.py",
)
"""The modules that took longest in a measured default run (``--durations=0``, summed per
module; much of their work is in processes of their own), longest first, collected first: the
test workers are handed tests in collection order (``--dist loadgroup``; a module with module
fixtures goes to one worker whole), so a long module collected last would run alone while the
other workers idle. Matched by file name, so a module keeps its place in any folder."""


def _module_fixtures(path: Path) -> bool:
    """Whether the test module ``path`` (or its folder's conftest.py) makes module fixtures."""
    return any(
        p.is_file() and 'scope="module"' in p.read_text()
        for p in (path, path.parent / "conftest.py")
    )


def pytest_collection_modifyitems(items):
    rank = {name: k for k, name in enumerate(LONGEST_FIRST)}
    items.sort(key=lambda item: rank.get(item.path.name, len(rank)))  # stable: order kept
    grouped = {path: _module_fixtures(path) for path in {item.path for item in items}}
    for item in items:  # one worker runs such a module, so its fixtures are made once
        if grouped[item.path]:
            item.add_marker(pytest.mark.xdist_group(str(item.path)))


@pytest.fixture(scope="session", autouse=True)
def plan_cache(tmp_path_factory):
    """Plans made by ``--policy optimized`` go to a temporary cache, never the user's."""
    import os

    path = tmp_path_factory.mktemp("matsmi-cache")
    old = os.environ.get("MATSMI_CACHE_DIR")
    os.environ["MATSMI_CACHE_DIR"] = str(path)
    yield path
    if old is None:
        os.environ.pop("MATSMI_CACHE_DIR", None)
    else:
        os.environ["MATSMI_CACHE_DIR"] = old


@pytest.fixture
def data_dir() -> Path:
    return DATA


@pytest.fixture
def still_world():
    """A paper-sized world whose target stays where the test puts it."""

    def make(num_envs: int = 1, **overrides):
        config = load_scenario("paper", position_noise_m=0.0, **overrides)
        world = World(config, num_envs, seed=0, drift=StillDrift())
        world.reset(0)
        return world

    return make
