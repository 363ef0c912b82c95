"""Learning-curve metrics of training runs: rolling success and the paper's convergence measure.

Numbers only (no plotting library), so a reproduction trial computes its convergence episode
without loading matplotlib; :mod:`matsmi.plots` draws Figures 3-4 from the same functions.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from matsmi.errors import ConfigError


def rolling(values: np.ndarray, window: int) -> np.ndarray:
    """Trailing mean over ``window`` episodes (shorter at the start)."""
    csum = np.cumsum(np.insert(values.astype(np.float64), 0, 0.0))
    idx = np.arange(1, len(values) + 1)
    lo = np.maximum(idx - window, 0)
    return (csum[idx] - csum[lo]) / (idx - lo)


def read_run(run_dir: Path) -> tuple[str, dict[str, np.ndarray]]:
    """(label, columns) of a run's metrics.csv; the label is algo and target speed.

    A directory that is not a run, a run with no finished episode yet, or a damaged
    ``metrics.csv`` (a cell that is not a number, or NaN or infinite: named by its line) is a
    ConfigError naming it (a torn last row of a killed run is skipped: a resume cuts it too).
    """
    import csv

    from matsmi.rl.run_dir import METRICS_CSV, read_run_config

    run_dir = Path(run_dir)
    if not run_dir.is_dir():
        raise ConfigError(f"run directory {str(run_dir)!r} does not exist")
    config = read_run_config(run_dir)
    speed = config["scenario"]["drift"].get("target_speed")
    algo = str(config["train"].get("algo")).upper()
    label = f"{algo} {speed if speed is not None else 'native'} m/s"
    path = run_dir / METRICS_CSV
    if not path.is_file():
        raise ConfigError(f"run {str(run_dir)!r} has no finished episode yet (no metrics.csv)")
    text = path.read_bytes().decode("utf-8", errors="replace")
    lines = text.splitlines()
    if lines and not text.endswith("\n"):
        lines.pop()  # a row written up to a kill
    keys = ("episode", "success", "search_time", "return")
    try:
        rows = list(csv.DictReader(lines))
        if rows and rows[0].get("env_steps") is not None:  # runs made before it had no column
            keys += ("env_steps",)
        columns = {k: np.array([float(r[k]) for r in rows], dtype=np.float64) for k in keys}
    except (csv.Error, KeyError, TypeError, ValueError) as exc:
        raise ConfigError(
            f"{str(path)!r} is damaged ({type(exc).__name__}: {exc}): it needs the columns "
            f"{', '.join(keys)} with one number per row"
        ) from None
    _refuse_non_finite(columns, rows, path)
    if not rows:
        raise ConfigError(
            f"run {str(run_dir)!r} has no finished episode yet (metrics.csv is empty)"
        )
    return label, columns


def _refuse_non_finite(columns: dict[str, np.ndarray], rows: list[dict], path: Path) -> None:
    """A ``nan`` or ``inf`` cell would turn every rolling mean after it into NaN: a curve
    silently cut from that episode on. Refused with its line (the header is line 1)."""
    bad = {k: np.flatnonzero(~np.isfinite(v)) for k, v in columns.items()}
    first = min(((int(b[0]), k) for k, b in bad.items() if b.size), default=None)
    if first is not None:
        row, key = first
        raise ConfigError(
            f"{str(path)!r} line {row + 2}: {key} is {rows[row][key]!r}, not a finite number: "
            "the file is damaged (matsmi writes finite numbers only); fix or remove that row"
        )


def episodes_to_fraction(
    success: np.ndarray, fraction: float = 0.95, window: int = 100, tail: int = 500
) -> int | None:
    """The paper's convergence measure (§4.3): the first episode at which the rolling ASSR
    over ``window`` episodes reaches ``fraction`` of its final level, ``None`` if never.

    ``success`` [E] holds each training episode's outcome (0/1). The final level is the mean
    success of the last ``tail`` episodes. Only full windows count: a rolling mean over the
    first few episodes is one lucky detection away from any level.
    """
    success = np.asarray(success, dtype=np.float64)
    window = min(window, success.size)
    final = float(success[-min(tail, success.size) :].mean())
    if final <= 0:
        return None
    curve = rolling(success, window)
    hit = np.flatnonzero(curve[window - 1 :] >= fraction * final)
    return int(hit[0]) + window if hit.size else None
