"""A reproduction grid: which algorithms, speeds, seeds and planners, on which scenario.

Presets live in ``matsmi/configs/grids/*.yaml``; ``--preset`` also takes a YAML file of the
same shape, so a user can define any grid between ``smoke`` and ``paper``. The grid's
structure (keys, types, algorithm and planner names) is checked when it is read; the
scenario itself is built inside each trial, so a value that only some trials reject (a
negative target speed, say) fails those trials and lets the others run.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field, fields
from pathlib import Path
from typing import Any

import yaml

from matsmi.config import ALGOS, preset_dir
from matsmi.errors import ConfigError


@dataclass(frozen=True)
class GridConfig:
    """One grid of trials; every field has the meaning it has in ``matsmi train`` and
    ``matsmi evaluate``."""

    name: str
    """Name of the grid (the preset's or the YAML file's)."""
    scenario: str = "paper"
    """Scenario preset or YAML file every trial uses."""
    scenario_set: dict[str, Any] = field(default_factory=dict)
    """Scenario overrides (as ``--set``) applied in every trial."""
    train_set: dict[str, Any] = field(default_factory=dict)
    """Training hyperparameter overrides (as ``--train-set``) for every training trial."""
    algos: tuple[str, ...] = ALGOS
    """Learned algorithms to train: ``matsmi`` and/or ``maddpg``."""
    target_speeds: tuple[float, ...] = (1.0, 2.0, 3.0)
    """Target speed classes in m/s (paper Table 1: 1, 2, 3)."""
    seeds: tuple[int, ...] = (0, 1, 2)
    """Training seeds per learned setting."""
    train_episodes: int = 10_000
    """Training episodes per run (paper §4.2: 10 000)."""
    planners: tuple[str, ...] = ("spiral", "sweep", "random", "bayes")
    """Planners evaluated on the same episode sets as the learned policies."""
    eval_episodes: int = 1_000
    """Episodes of the paired evaluation set."""
    eval_seed: int = 0
    """Seed of the paired evaluation set (the same for every policy)."""
    render_episode: int = 0
    """Episode of the evaluation set drawn for the search-path figures (Figures 5-7)."""

    def to_dict(self) -> dict[str, Any]:
        d = asdict(self)
        return {k: list(v) if isinstance(v, tuple) else v for k, v in d.items()}


def grid_names() -> list[str]:
    return sorted(p.stem for p in (preset_dir() / "grids").glob("*.yaml"))


def _as_tuple(key: str, value: Any, kind: type, where: str) -> tuple:
    items = value if isinstance(value, list) else [value]
    if not items:
        raise ConfigError(f"{where}: {key} is empty: list at least one")
    out = []
    for item in items:
        if kind is float and isinstance(item, int) and not isinstance(item, bool):
            item = float(item)
        if not isinstance(item, kind) or isinstance(item, bool):
            raise ConfigError(
                f"{where}: {key} holds {item!r}: each entry must be a {kind.__name__}"
            )
        out.append(item)
    return tuple(out)


def load_grid(preset: str | Path) -> GridConfig:
    """A grid from a preset name or a YAML file, its structure checked."""
    from matsmi.policies.registry import planner_names

    path = Path(preset)
    if not path.suffix:
        path = preset_dir() / "grids" / f"{preset}.yaml"
        if not path.is_file():
            raise ConfigError(
                f"unknown grid preset {str(preset)!r}; presets: {', '.join(grid_names())} "
                "(or give a YAML file)"
            )
    elif not path.is_file():
        raise ConfigError(f"grid file {str(path)!r} does not exist")
    where = f"grid {str(preset)!r}"
    doc = yaml.safe_load(path.read_text()) or {}
    if not isinstance(doc, dict):
        raise ConfigError(f"{where}: the file must hold a mapping of grid keys")
    known = {f.name for f in fields(GridConfig)}
    unknown = sorted(set(doc) - known)
    if unknown:
        raise ConfigError(
            f"{where}: unknown key {unknown[0]!r}; known keys: {', '.join(sorted(known))}"
        )
    values: dict[str, Any] = {"name": doc.get("name", path.stem)}
    for key, kind in (("algos", str), ("target_speeds", float), ("seeds", int), ("planners", str)):
        if key in doc:
            values[key] = _as_tuple(key, doc[key], kind, where)
    for key in ("train_episodes", "eval_episodes", "eval_seed", "render_episode"):
        if key in doc:
            value = doc[key]
            least = 1 if key.endswith("episodes") else 0
            if not isinstance(value, int) or isinstance(value, bool) or value < least:
                raise ConfigError(
                    f"{where}: {key}={value!r} is not allowed: must be an integer >= {least}"
                )
            values[key] = value
    for key in ("scenario_set", "train_set"):
        if key in doc:
            if not isinstance(doc[key], dict):
                raise ConfigError(f"{where}: {key} must be a mapping of key: value overrides")
            values[key] = dict(doc[key])
    if "scenario" in doc:
        values["scenario"] = str(doc["scenario"])
    grid = GridConfig(**values)
    for algo in grid.algos:
        if algo not in ALGOS:
            raise ConfigError(f"{where}: algos holds {algo!r}: allowed: {', '.join(ALGOS)}")
    for name in grid.planners:
        if name not in planner_names():
            raise ConfigError(
                f"{where}: planners holds {name!r}: allowed: {', '.join(planner_names())}"
            )
    if grid.render_episode >= grid.eval_episodes:
        raise ConfigError(
            f"{where}: render_episode={grid.render_episode} is not allowed: must be below "
            f"eval_episodes={grid.eval_episodes}"
        )
    return grid
