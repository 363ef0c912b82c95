"""Docs that repeat the code are checked against it: the env card (``matsmi.envs.parallel``'s
docstring, matsmi's one description of the environment) against the env, the observation
layout and the reward terms; the TorchRL and BenchMARL layouts against the TorchRL env's specs;
docs/design.md's world against the ``paper`` scenario; every place that lists the grid presets
against the shipped grids; and each package docstring against the modules it holds."""

from __future__ import annotations

import ast
import importlib
import pkgutil
import re
from pathlib import Path

import pytest

import matsmi
from matsmi.config import load_scenario
from matsmi.envs import parallel
from matsmi.reproduce.grid import grid_names
from matsmi.sim.observations import ObservationBuilder
from matsmi.sim.rewards import TERMS

ROOT = Path(__file__).resolve().parents[2]
PAPER = load_scenario("paper")


def _table(text: str) -> dict[str, str]:
    """The rows of the Markdown tables in ``text``: first cell -> the rest, cells stripped."""
    rows = {}
    for line in text.splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if line.lstrip().startswith("|") and len(cells) >= 2 and not set(cells[0]) <= {"-", " "}:
            rows[cells[0]] = " | ".join(cells[1:])
    return rows


def _literals(text: str) -> list[str]:
    return re.findall(r"``(.+?)``", text)


CARD = _table(parallel.__doc__)


def test_the_env_card_names_every_reward_term_and_every_info_key():
    named = [w for w in _literals(CARD["rewards"].split(";")[0]) if re.fullmatch(r"\w+", w)]
    assert set(named) - {"step_penalty", "exit_penalty"} == set(TERMS)
    env = matsmi.make_env("tiny")
    _, infos = env.reset(seed=0)
    keys = set(infos[env.possible_agents[0]])
    listed = {w for w in _literals(CARD["info"]) if re.fullmatch(r"[a-z_]+", w)}
    assert "``reward_<term>``" in CARD["info"]  # one entry per reward term
    assert listed | {f"reward_{t}" for t in TERMS} == keys


def test_the_env_card_defaults_are_the_paper_scenario():
    e = PAPER.env
    assert re.search(rf"\(default {e.num_agents}\)", CARD["agents"])
    assert f"``max_speed_mps`` ({e.max_speed_mps:g} m/s)" in CARD["action"]
    assert f"``step_s`` ({e.step_s:g} s)" in CARD["action"]
    assert f"``max_steps`` ({e.max_steps})" in CARD["endings"]
    env = matsmi.make_env()
    assert env.possible_agents == [f"auv_{k}" for k in range(e.num_agents)]
    assert env.action_space("auv_0").shape == (2,)
    assert env.observation_space("auv_0").shape == (2 * e.num_agents,)  # coords: own + others


@pytest.mark.parametrize("source", ["parallel", "observations"])
def test_the_observation_layout_is_the_builders(source):
    """sim/observations.py's index table has one row per block of ObservationBuilder.names(),
    in order and of its width; the env card names the same optional blocks."""
    config = load_scenario(
        "paper",
        observation="matsmi",
        observe_belief=True,
        observe_belief_sectors=True,
        observe_start=True,
        observe_step_fraction=True,
        observe_target_speed=True,
        measure_currents=True,
        drift="field",
        field_path="src/matsmi/data/maracoos_hfradar_currents_2022-02-21T1200.nc",
        pinger_range_m=3000.0,
    )
    names = ObservationBuilder(config).names()
    blocks: list[list[str]] = []
    for name in names:
        kind = re.sub(r"\d+", "", name.split("_")[0])
        if blocks and re.sub(r"\d+", "", blocks[-1][0].split("_")[0]) == kind:
            blocks[-1].append(name)
        else:
            blocks.append([name])
    if source == "parallel":
        row = CARD["observation"]
        for option in ('observation="matsmi"', "observe_step_fraction"):
            assert option in row
        for word in ("belief", "start", "measured currents", "pinger", "speed class"):
            assert word in row
        return
    from matsmi.sim import observations

    n = config.env.num_agents
    widths = {
        "0, 1": 2,
        "2 .. 2N-1": 2 * n - 2,
        "2N .. 2N+7": 8,
        "next 2N": 2 * n,
        "next 3N": 3 * n,
        "next": 1,
        "last": 1,
    }
    table = [k for k in _table(observations.__doc__) if k != "index"]
    got = [widths.get(k) or int(k.split()[-1]) for k in table]
    assert got == [len(b) for b in blocks], (table, blocks)


def test_the_torchrl_and_benchmarl_layouts_are_the_envs_specs():
    pytest.importorskip("torchrl")
    from matsmi.envs import torchrl_env

    env = matsmi.make_torchrl_env(2, "tiny")
    keys = {
        *env.full_observation_spec.keys(True, True),
        *env.full_action_spec.keys(True, True),
        *env.full_reward_spec.keys(True, True),
        *env.full_done_spec.keys(True, True),
    }
    listed = {
        ast.literal_eval(text) for cell in _table(torchrl_env.__doc__) for text in _literals(cell)
    }
    assert listed == keys
    n = load_scenario("tiny").env.num_agents
    assert env.group_map == {"agents": [f"auv_{k}" for k in range(n)]}
    pytest.importorskip("benchmarl")
    from matsmi.envs import benchmarl_task

    for row in ("observation", "state", "action"):
        key = ast.literal_eval(_literals(_table(benchmarl_task.__doc__)[row])[0])
        assert key in keys, (row, key)


def test_design_md_world_is_the_paper_scenario():
    text = (ROOT / "docs" / "design.md").read_text()
    world = _table(text.split("## The world", 1)[1].split("\n## ", 1)[0])
    e, r = PAPER.env, PAPER.reward
    assert f"{e.area_m / 1000:g} km square" in world["area D"]
    assert world["AUVs"].startswith(f"{e.num_agents} at")
    assert world["step"].startswith(f"{e.step_s:g} s")
    assert f"times {e.max_speed_mps:g} m/s" in world["action"]
    assert f"closer than {e.min_separation_m:g} m" in world["collisions"]
    assert f"within {e.sonar_range_m:,.0f} m".replace(",", " ") in world["sonar"]
    assert f"{e.beam_width_deg:g}° beam" in world["sonar"]
    assert f"sigma {e.position_noise_m:g} m" in world["noise"]
    assert f"{e.max_steps} steps" in world["endings"]
    rewards = " ".join(text.split("## Rewards", 1)[1].split("\n#", 1)[0].split())
    phrases = {  # how design.md names each reward term, with the paper scenario's values
        "target": f"detection `{r.target_reward:g} + {r.target_early_bonus:g} * (1 - t / max_steps)`",
        "wall": f"wall bump -{r.wall_penalty:g}",
        "new_cells": f"+{r.new_cell_reward:g} per newly explored cell",
        "revisits": f"-{r.revisit_penalty:g} per cell explored again",
        "step": "an optional step cost",
        "exit": "an optional `exit_penalty`",
    }
    assert set(phrases) == set(TERMS)
    for term, phrase in phrases.items():
        assert phrase in rewards, (term, phrase)
    assert r.step_penalty == 0.0 and r.exit_penalty == 0.0  # "optional": off by default


def test_the_cli_help_names_every_grid_preset():
    from typer.main import get_command

    from matsmi.cli import app

    reproduce = get_command(app).commands["reproduce"]
    help_text = next(p.help for p in reproduce.params if p.name == "preset")
    for name in grid_names():
        assert f"{name}:" in help_text, (name, help_text)


@pytest.mark.parametrize("page", ["README.md", "docs"])
def test_every_list_of_grid_presets_in_the_docs_names_the_shipped_ones(page):
    paths = sorted((ROOT / "docs").glob("*.md")) if page == "docs" else [ROOT / page]
    for path in paths:
        for line_no, line in enumerate(path.read_text().splitlines(), 1):
            found = re.search(r"`--preset` takes (.*?) or a YAML", line)
            if found:
                listed = re.findall(r"`(\w+)`", found.group(1))
                assert sorted(listed) == grid_names(), f"{path.name}:{line_no} lists {listed}"


@pytest.mark.parametrize("package", ["envs", "rl", "policies", "evaluation"])
def test_a_package_docstring_names_each_of_its_modules(package):
    module = importlib.import_module(f"matsmi.{package}")
    words = set(re.findall(r"\w+", module.__doc__))
    held = [m.name for m in pkgutil.iter_modules(module.__path__) if not m.name.startswith("_")]
    assert held and [m for m in held if m not in words] == []
