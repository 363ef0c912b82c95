"""A reproduction grid: which algorithms, speeds, seeds and planners, on which scenario.

Presets live in ``matsmi/configs/grids/*.yaml``; ``--preset`` also takes a YAML file of the
same shape, so a user can define any grid between ``smoke`` and ``paper``. The grid's
structure (keys, types, algorithm and planner names) is checked when it is read, and so are
each learned trial's training settings (``num_envs: 0`` is refused before any trial runs) and
the distinctness of its values (a value given twice, or two speeds printed alike, would share
one trial directory and one table column). The scenario itself is built inside each trial, so
a value that only some trials reject (a negative target speed, say) fails those trials and
lets the others run.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field, fields
from pathlib import Path
from typing import Any

from matsmi.config import (
    ALGOS,
    TRAIN_ALGOS,
    check_episodes,
    check_int,
    coerce,
    is_number,
    preset_dir,
    require,
)
from matsmi.errors import ConfigError
from matsmi.files import read_yaml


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
    """Training hyperparameter overrides (as ``--train-set``) for every training trial: each
    algorithm takes the keys it reads; a key no algorithm of the grid reads is refused."""
    algos: tuple[str, ...] = ALGOS
    """Learned algorithms to train: the paper's ``matsmi`` and ``maddpg`` by default; ``mappo``
    and ``ippo`` when listed."""
    algo_set: dict[str, dict[str, dict[str, Any]]] = field(default_factory=dict)
    """Per-algorithm overrides, ``{algo: {train_set: {...}, scenario_set: {...}}}``, applied
    over ``train_set`` / ``scenario_set`` in that algorithm's trials only (a recipe such as
    MAPPO's warm start, which the other algorithms and the planners must not get)."""
    target_speeds: tuple[float, ...] = (1.0, 2.0, 3.0)
    """Target speed classes in m/s (paper Table 1: 1, 2, 3)."""
    seeds: tuple[int, ...] = (0, 1, 2)
    """Training seeds per learned setting."""
    train_episodes: int = 10_000
    """Training episodes per run (paper §4.2: 10 000)."""
    planners: tuple[str, ...] = ("spiral", "sweep", "random", "bayes", "optimized")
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
        item = coerce(kind, item)
        ok = is_number(item) if kind is float else isinstance(item, kind)
        ok = ok and not isinstance(item, bool)
        if not ok:
            raise ConfigError(
                f"{where}: {key} holds {item!r}: each entry must be a {kind.__name__}"
            )
        out.append(item)
    return tuple(out)


def _algo_set(value: Any, where: str) -> dict[str, dict[str, dict[str, Any]]]:
    """``algo_set`` checked for shape: algorithm -> {train_set, scenario_set} -> overrides."""
    shape = "algo_set must map algorithm names to {train_set: {...}, scenario_set: {...}}"
    if not isinstance(value, dict):
        raise ConfigError(f"{where}: {shape}")
    out = {}
    for algo, parts in value.items():
        if not isinstance(parts, dict) or set(parts) - {"train_set", "scenario_set"}:
            raise ConfigError(f"{where}: {shape}; {algo!r} has {parts!r}")
        for key, overrides in parts.items():
            if not isinstance(overrides, dict) or not all(isinstance(k, str) for k in overrides):
                raise ConfigError(f"{where}: algo_set.{algo}.{key} must be a mapping of overrides")
        out[str(algo)] = {k: dict(v) for k, v in parts.items()}
    return out


def load_grid(preset: str | Path) -> GridConfig:
    """A grid from a preset name or a YAML file, its structure checked."""
    path = Path(preset)
    if not path.suffix:
        if str(preset) not in grid_names():
            raise ConfigError(
                f"unknown grid preset {str(preset)!r}; presets: {', '.join(grid_names())} "
                "(or give a YAML file)"
            )
        path = preset_dir() / "grids" / f"{preset}.yaml"
    elif not path.is_file():
        raise ConfigError(f"grid file {str(path)!r} does not exist")
    where = f"grid {str(preset)!r}"
    return grid_from_mapping(read_yaml(path, where), where, path.stem)


def grid_from_mapping(doc: Any, where: str, default_name: str) -> GridConfig:
    """A grid from a mapping of grid keys (a preset file's, or the ``grid`` of the
    ``grid.yaml`` a reproduce run writes), its structure checked; errors start with ``where``."""
    from matsmi.policies.registry import planner_names

    if doc is None:
        doc = {}
    if not isinstance(doc, dict):
        raise ConfigError(f"{where}: the file must hold a mapping of grid keys")
    known = {f.name for f in fields(GridConfig)}
    unknown = sorted(str(k) for k in set(doc) - known)
    if unknown:
        raise ConfigError(
            f"{where}: unknown key {unknown[0]!r}; known keys: {', '.join(sorted(known))}"
        )
    values: dict[str, Any] = {"name": doc.get("name", default_name)}
    for key, kind in (("algos", str), ("target_speeds", float), ("seeds", int), ("planners", str)):
        if key in doc:
            values[key] = _as_tuple(key, doc[key], kind, where)
    try:
        for key in ("train_episodes", "eval_episodes"):
            if key in doc:
                values[key] = coerce(int, doc[key])
                check_episodes(key, values[key])
        for key in ("eval_seed", "render_episode"):
            if key in doc:
                values[key] = coerce(int, doc[key])
                check_int(key, values[key], 0)
        for key in ("name", "scenario"):
            if key in doc:
                value = doc[key]
                require(
                    isinstance(value, str) and value != "", key, value, "must be a non-empty text"
                )
                values[key] = value
    except ConfigError as exc:
        raise ConfigError(f"{where}: {exc}") from None
    for key in ("scenario_set", "train_set"):
        if key in doc:
            if not isinstance(doc[key], dict) or not all(isinstance(k, str) for k in doc[key]):
                raise ConfigError(f"{where}: {key} must be a mapping of key: value overrides")
            values[key] = dict(doc[key])
    if "algo_set" in doc:
        values["algo_set"] = _algo_set(doc["algo_set"], where)
    grid = GridConfig(**values)
    for algo in grid.algos:
        if algo not in TRAIN_ALGOS:
            raise ConfigError(f"{where}: algos holds {algo!r}: allowed: {', '.join(TRAIN_ALGOS)}")
    for algo in grid.algo_set:
        if algo not in grid.algos:
            raise ConfigError(
                f"{where}: algo_set names {algo!r}, which is not in algos ({', '.join(grid.algos)})"
            )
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
    _check_distinct(grid, where)
    _check_training(grid, where)
    return grid


def _check_distinct(grid: GridConfig, where: str) -> None:
    """Refuse two grid values that would name one trial or one table column: a value given
    twice, two speeds printed alike (``1.0`` and ``1.0000001`` are both "1": one trial
    directory, two "1 m/s" columns), or a planner named like an algorithm."""
    from matsmi.config import speed_text

    for key in ("algos", "seeds", "planners", "target_speeds"):
        first_of: dict[str, Any] = {}
        for value in getattr(grid, key):
            label = speed_text(value) if key == "target_speeds" else str(value)
            if label not in first_of:
                first_of[label] = value
                continue
            first = first_of[label]
            if first == value:
                raise ConfigError(f"{where}: {key} holds {value!r} twice: give each value once")
            raise ConfigError(
                f"{where}: {key} holds {first!r} and {value!r}, which are printed alike "
                f"({label!r}): they would share one trial directory and one table column; "
                "give speeds that differ in their first 6 digits"
            )
    shared = sorted(set(grid.algos) & set(grid.planners))
    if shared:
        raise ConfigError(
            f"{where}: {shared[0]!r} is both in algos and in planners: name each method once"
        )


def _check_training(grid: GridConfig, where: str) -> None:
    """Build each learned trial's training config now, so a bad ``train_set`` value
    (``num_envs: 0``, say) is refused before any trial runs rather than failing them all;
    and refuse two trials of one id (a last guard behind :func:`_check_distinct`)."""
    from matsmi.config import algo_keys, make_train_config, refuse_other_algorithms_keys
    from matsmi.reproduce.trials import trial_specs

    read = set().union(*(algo_keys(a) for a in grid.algos))
    unread = {k: v for k, v in grid.train_set.items() if k not in read}
    if grid.algos and unread:
        try:
            refuse_other_algorithms_keys(grid.algos[0], unread)
        except ConfigError as exc:
            raise ConfigError(f"{where}: train_set: {exc}") from None
    seen: set[str] = set()
    for spec in trial_specs(grid):
        if spec["id"] in seen:
            raise ConfigError(f"{where}: two trials are named {spec['id']!r}: give each value once")
        seen.add(spec["id"])
        if spec["kind"] != "learned":
            continue
        try:
            make_train_config(**spec["train"])
        except ConfigError as exc:
            raise ConfigError(f"{where}: training of {spec['policy']!r}: {exc}") from None
