"""A training run's directory: its file names, its CSV columns, its ``config.yaml`` (written,
read and checked), the checkpoint read back, and the CSVs cut back to it on resume.

The one owner of the run-directory format (:mod:`matsmi.rl.train` writes the runs; the learning
curves, the web report and the loaders of ``policy.pt`` read them). Importing it needs no torch:
the checkpoint reader imports it when called.

| file | content |
| --- | --- |
| ``config.yaml`` | resolved scenario and training config, matsmi version |
| ``metrics.csv`` | one row per episode: success, search time, return, reward terms, noise |
| ``evals.csv`` | periodic evaluations of the noise-free policy on a fixed episode set (with a warm start, a first row at episode 0: the cloned actor) |
| ``warm_start.csv`` | with ``warm_start``: one row per behaviour-cloning round (:mod:`matsmi.rl.warm_start`) |
| ``tb/`` | TensorBoard events (``charts/``, ``losses/``, ``eval/``) |
| ``checkpoint.pt`` | everything needed to continue: networks, optimisers, replay buffer or rollout, world state (plain arrays, ``World.state_dict``), RNG states, episode counter; written to a temporary file, then renamed |
| ``policy.pt`` | the actors alone, for evaluation |
| ``matsmi-output.json`` | the marker that makes the folder a matsmi training run's (:class:`matsmi.files.OutputDir`) |

A run's ``config.yaml`` holds ``train``, the keys of its algorithm's config
(:class:`matsmi.config.MaddpgConfig` or :class:`matsmi.config.PpoConfig`). One written before
the configs were split per algorithm holds every algorithm's keys: the other algorithm's, which
it never read, are left out when it is read back (:func:`matsmi.config.own_train_values`).
"""

from __future__ import annotations

import contextlib
import csv
import dataclasses
import io
import itertools
import math
from pathlib import Path
from typing import Any

import yaml

from matsmi import __version__
from matsmi.config import (
    SECTIONS,
    ScenarioConfig,
    TrainConfig,
    load_scenario,
    make_train_config,
    own_train_values,
    train_config_class,
)
from matsmi.errors import ConfigError, DataError
from matsmi.files import OutputDir, atomic_write_bytes, atomic_write_text, read_yaml
from matsmi.sim.rewards import TERMS

RUN_CONFIG = "config.yaml"
"""A training run's resolved config (matsmi version, training and scenario values)."""
CHECKPOINT = "checkpoint.pt"
POLICY = "policy.pt"
METRICS_CSV = "metrics.csv"
"""One row per finished episode (:data:`METRICS_COLUMNS`)."""
EVALS_CSV = "evals.csv"
WARM_CSV = "warm_start.csv"
METRICS_COLUMNS = (
    "episode",
    "success",
    "left_area",
    "search_time",
    "return",
    *(f"reward_{t}" for t in TERMS),
    "noise_std",
    "env_steps",
)
EVAL_COLUMNS = ("episode", "assr", "ast", "ast_success_only", "left_area")
WARM_COLUMNS = ("round", "agent_steps", "mse", "off_route_m")
RUN_CSVS = (METRICS_CSV, EVALS_CSV, WARM_CSV)
TB = "tb"
TB_EVENTS = "events.out.tfevents."
"""How the names of TensorBoard's event files begin (the only files a run writes in ``tb/``)."""
RUN_FILES = (RUN_CONFIG, *RUN_CSVS, CHECKPOINT, POLICY, f"{TB}/{TB_EVENTS}")
"""What a run writes in its directory, checked before any work (``tb/`` must be a folder)."""
CHECKPOINT_KEYS = frozenset(
    {"world", "obs", "running_return", "running_terms", "recent", "torch_rng"}
    | {"episode", "env_steps"}  # the counters, checked before anything is cut
)
"""Keys of every checkpoint; each algorithm adds its own (``Algorithm.STATE_KEYS``)."""


class ResumeError(ConfigError):
    """A run directory that cannot be resumed (missing, corrupt, or a different config)."""


# ------------------------------------------------------------------ config.yaml
def run_config(train: TrainConfig, scenario: ScenarioConfig) -> dict[str, Any]:
    """The full resolved config written to (and checked against) ``config.yaml``."""
    return {
        "matsmi_version": __version__,
        "train": dataclasses.asdict(train),
        "scenario": scenario.to_dict(),
    }


def write_run_config(run_dir: Path, config: dict[str, Any]) -> None:
    """Write ``config`` (:func:`run_config`) as the run's ``config.yaml``, atomically."""
    atomic_write_text(Path(run_dir) / RUN_CONFIG, yaml.safe_dump(config, sort_keys=False))


def check_run_config(doc: Any, where: str) -> dict[str, Any]:
    """``doc`` if it has the shape of a run's config (``matsmi_version``, a ``train`` mapping,
    a ``scenario`` mapping of the four sections), else a ConfigError saying what is missing.

    Shape only: the values are checked when the configs are built from it.
    """
    problem = None
    if not isinstance(doc, dict):
        problem = "it is not a mapping"
    elif not {"matsmi_version", "train", "scenario"} <= set(doc):
        problem = "it lacks matsmi_version, train or scenario"
    elif not isinstance(doc["train"], dict) or not isinstance(doc["scenario"], dict):
        problem = "train and scenario must be mappings"
    else:
        scen = doc["scenario"]
        bad = [s for s in SECTIONS if not isinstance(scen.get(s), dict)]
        if bad:
            problem = f"scenario has no {bad[0]} mapping"
    if problem is not None:
        raise ConfigError(f"{where} is not a matsmi run's config: {problem}")
    return doc


def read_run_config(run_dir: Path) -> dict[str, Any]:
    """The checked ``config.yaml`` of a run directory (see :func:`check_run_config`)."""
    path = Path(run_dir) / RUN_CONFIG
    if not path.is_file():
        raise ConfigError(f"{str(run_dir)!r} is not a matsmi run: it has no {RUN_CONFIG}")
    return check_run_config(read_yaml(path), str(path))


def load_run_config(run_dir: Path) -> tuple[TrainConfig, ScenarioConfig]:
    """The training and scenario config a run was made with."""
    path = Path(run_dir) / RUN_CONFIG
    return run_configs_from_dict(read_run_config(run_dir), str(path))


def run_configs_from_dict(
    saved: Any, where: str = "the run's config"
) -> tuple[TrainConfig, ScenarioConfig]:
    """The configs of a run's saved dict (``config.yaml``, or the one inside ``policy.pt``);
    a dict that is not one, or holds a refused value, is a ConfigError naming ``where``."""
    check_run_config(saved, where)
    scen = saved["scenario"]
    try:
        values = own_train_values({str(k): v for k, v in saved["train"].items()})
        train_cfg = make_train_config(**values)
        flat = {f"{s}.{k}": v for s in SECTIONS for k, v in scen[s].items()}
        return train_cfg, load_scenario("paper", name=scen.get("name", "run"), **flat)
    except ConfigError as exc:
        raise ConfigError(f"{where}: {exc}") from None


def _differences(saved: dict, current: dict, prefix: str = "") -> list[str]:
    out = []
    for key in sorted(set(saved) | set(current)):
        a, b = saved.get(key), current.get(key)
        if isinstance(a, dict) and isinstance(b, dict):
            out += _differences(a, b, f"{prefix}{key}.")
        elif a != b:
            out.append(f"{prefix}{key}: run has {a!r}, now {b!r}")
    return out


def _saved_train_values(saved: dict[str, Any]) -> dict[str, Any]:
    """A saved run's training values as its algorithm's config holds them: a key a run made
    before the key existed lacks reads as its default, and another algorithm's keys (every
    run before the split wrote them all) are left out."""
    values = own_train_values(saved)
    try:
        defaults = dataclasses.asdict(train_config_class(values.get("algo", "matsmi"))())
    except ConfigError:
        return values  # an algorithm no matsmi knows: the difference names it
    return {**defaults, **values}


def check_same_config(run_dir: Path, config: dict) -> None:
    """The run's ``config.yaml`` must be the one this resume would write."""
    if not (run_dir / RUN_CONFIG).is_file():
        raise ResumeError(
            f"cannot resume {str(run_dir)!r}: it has no {RUN_CONFIG} (not a matsmi run)"
        )
    try:
        saved = read_run_config(run_dir)
    except ConfigError as exc:
        raise ResumeError(f"cannot resume {str(run_dir)!r}: {exc}") from None
    diffs = _differences(
        {**saved, "train": _saved_train_values(saved["train"]), "matsmi_version": None},
        {**config, "matsmi_version": None},
    )
    if diffs:
        raise ResumeError(
            f"cannot resume {str(run_dir)!r}: its config differs: " + "; ".join(diffs)
        )


# ------------------------------------------------------------------ the folder
def _is_run_folder(path: Path) -> bool:
    """A run folder an earlier matsmi wrote before folders were marked: its ``config.yaml`` is
    one matsmi's own reader accepts."""
    try:
        read_run_config(path)
    except ConfigError:
        return False
    return True


def run_output(run_dir: Path) -> OutputDir:
    """The run directory as an output folder of its own kind (:class:`matsmi.files.OutputDir`):
    matsmi trains only into a new or empty folder, or one that is a run's already."""
    return OutputDir(Path(run_dir), "train", "--run-dir", legacy=_is_run_folder)


def has_checkpoint(run_dir: Path) -> bool:
    """Whether a run directory holds a checkpoint to resume from."""
    return (Path(run_dir) / CHECKPOINT).is_file()


def unsaved_files(run_dir: Path) -> list[Path]:
    """What a run killed (or stopped) before its first checkpoint left behind, and nothing
    else: its files, TensorBoard's event files in ``tb/``, and the temporary files of its
    atomic writes (:func:`matsmi.files.atomic_write_bytes` names them ``.<name>.*.matsmi-tmp``)."""
    names = (RUN_CONFIG, *RUN_CSVS, POLICY, CHECKPOINT)
    found = [run_dir / name for name in names if (run_dir / name).is_file()]
    for name in names:
        found += [p for p in run_dir.glob(f".{name}.*.matsmi-tmp") if p.is_file()]
    if (run_dir / TB).is_dir():
        found += [p for p in (run_dir / TB).glob(f"{TB_EVENTS}*") if p.is_file()]
    return found


def clear_unsaved_run(run_dir: Path, files: list[Path]) -> None:
    """Remove ``files`` (:func:`unsaved_files`) so the run starts again from episode 0; a
    ``tb/`` left empty goes too, one that holds anything else stays."""
    for path in files:
        path.unlink(missing_ok=True)
    with contextlib.suppress(OSError):
        (run_dir / TB).rmdir()


def load_checkpoint(run_dir: Path, keys: frozenset[str] = frozenset()) -> dict:
    """The checkpoint of ``run_dir``, which must hold the loop's keys and ``keys``."""
    from matsmi import tensorfile

    path = run_dir / CHECKPOINT
    if not path.is_file():
        raise ResumeError(f"cannot resume {str(run_dir)!r}: no checkpoint ({CHECKPOINT}) in it")
    try:
        state = tensorfile.load(path, "checkpoint")
    except DataError as exc:
        raise ResumeError(f"cannot resume {str(run_dir)!r}: {exc}") from None
    needed = CHECKPOINT_KEYS | keys
    have = set(state) if isinstance(state, dict) else set()
    if not have >= needed:
        raise ResumeError(
            f"cannot resume {str(run_dir)!r}: {CHECKPOINT} is not a matsmi checkpoint "
            f"(it lacks {', '.join(sorted(needed - have))})"
        )
    return state


# ------------------------------------------------------------------ the CSVs
def append_row(path: Path, columns: tuple[str, ...], row: dict) -> None:
    """Append ``row`` to the CSV ``path`` (its header first, when the file is new)."""
    new = not path.exists()
    with path.open("a", newline="") as fh:
        writer = csv.DictWriter(fh, fieldnames=columns)
        if new:
            writer.writeheader()
        writer.writerow(row)


def _row_problem(row: list[str], columns: tuple[str, ...], finite: bool) -> str | None:
    """Why a CSV row is not a whole row of ``columns`` numbers with a whole episode (round)
    number first (``finite``: no NaN or infinity either), or None for a whole one."""
    from matsmi.tensorfile import shown

    if len(row) != len(columns):
        return f"{len(row)} cells, a row has {len(columns)}"
    for column, cell in zip(columns, row, strict=True):
        try:
            value = float(cell)
        except ValueError:
            return f"{column} is {shown(cell)}, not a number"
        if finite and not math.isfinite(value):
            return f"{column} is {shown(cell)}, not a finite number"
    if not float(row[0]).is_integer():
        return f"{columns[0]} is {shown(row[0])}, not a whole number"
    return None


def _csv_rows(path: Path, columns: tuple[str, ...]) -> list[list[str]]:
    """The rows under the header of a run's CSV (a torn last line left out), the header
    checked against ``columns``."""
    from matsmi.tensorfile import shown

    where = f"{path.name} {str(path)!r}"
    text = path.read_bytes().decode("utf-8", errors="replace")
    lines = text.splitlines()
    if lines and not text.endswith("\n"):
        lines.pop()  # written up to the kill: its last number may be cut short
    try:
        header, *rows = list(csv.reader(lines)) or [list(columns)]
    except csv.Error as exc:
        raise DataError(f"{where} is not a CSV file ({exc})") from None
    if tuple(header) != columns:
        raise DataError(
            f"{where}: its columns are {shown(header, 60)}, a run's are {list(columns)}"
        )
    return rows


def rows_up_to(path: Path, episode: int, columns: tuple[str, ...], every: bool) -> list[list[str]]:
    """The rows of a run's CSV up to the checkpoint's ``episode``, each checked, in order; with
    ``every`` (metrics.csv) they must be episodes 1..episode, one each, and finite. The lines
    after the last of them were written after the checkpoint (the last one maybe torn or
    garbled by a kill), so they are left out and the resumed run writes them again; a line
    that is not a whole row before it is a DataError naming the file, the line and the cell."""
    where = f"{path.name} {str(path)!r}"
    if not path.exists():
        if every and episode > 0:
            raise DataError(f"{where} is missing: the checkpoint is at episode {episode}")
        return []
    rows = _csv_rows(path, columns)
    problems = [_row_problem(row, columns, finite=every) for row in rows]
    kept = [i for i, bad in enumerate(problems) if bad is None and float(rows[i][0]) <= episode]
    last = max(kept, default=-1)
    for i in range(last):
        if problems[i] is not None:
            raise DataError(f"{where} line {i + 2}: {problems[i]}")
    numbers = [int(float(row[0])) for row in rows[: last + 1]]
    if every and numbers != list(range(1, episode + 1)):
        raise DataError(
            f"{where} does not hold episodes 1..{episode} once each, in order, as the "
            f"checkpoint's episode={episode} needs (it holds {len(numbers)} rows up to it)"
        )
    if any(b <= a for a, b in itertools.pairwise(numbers)) or (numbers and numbers[0] < 0):
        raise DataError(f"{where}: its episodes are not in increasing order")
    return rows[: last + 1]


def write_rows(path: Path, columns: tuple[str, ...], rows: list[list[str]]) -> None:
    """Rewrite ``path`` (atomically) as the header and ``rows``: the file cut back to the
    checkpoint."""
    if not path.exists():
        return
    out = io.StringIO()
    csv.writer(out).writerows([list(columns), *rows])  # the \r\n rows that append_row writes
    atomic_write_bytes(path, out.getvalue().encode())
