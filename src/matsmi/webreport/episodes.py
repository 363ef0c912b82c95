"""``episodes.csv``: one row per (policy, episode id) of a ``matsmi evaluate --out`` run.

Columns: ``policy``, ``seed``, ``episode_id``, ``outcome`` (``found``, ``left_area``: the
target left D unfound, ``time_limit``: not found in ``max_steps``), ``search_time_steps`` (the
detection step, or ``max_steps`` for every failure, as in AST, eq. 2), ``target_start_x_m``,
``target_start_y_m``. Rows of one seed and episode id hold the same target for every policy
(the episode set is paired, :mod:`matsmi.evaluation.evaluate`), so a user can do paired
statistics on the file alone, and the web report picks its replay episodes from it.
"""

from __future__ import annotations

import csv
import io
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from matsmi.errors import DataError

EPISODES_CSV = "episodes.csv"
COLUMNS = (
    "policy",
    "seed",
    "episode_id",
    "outcome",
    "search_time_steps",
    "target_start_x_m",
    "target_start_y_m",
)
OUTCOMES = ("found", "left_area", "time_limit")


def outcome_names(found: np.ndarray, left_area: np.ndarray) -> np.ndarray:
    """[E] outcome words of episodes from their found [E] and left_area [E] flags."""
    return np.where(found, "found", np.where(left_area, "left_area", "time_limit"))


def episodes_csv(evaluations: Sequence) -> str:
    """The CSV text of evaluations (``matsmi.evaluation.evaluate.Evaluation``)."""
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(COLUMNS)
    for ev in evaluations:
        r = ev.records
        outcomes = outcome_names(r.found, r.left_area)
        for k in range(len(r.episode_id)):
            writer.writerow(
                [
                    ev.policy,
                    ev.summary["seed"],
                    int(r.episode_id[k]),
                    outcomes[k],
                    int(r.search_time[k]),
                    f"{r.target_start_m[k, 0]:.1f}",
                    f"{r.target_start_m[k, 1]:.1f}",
                ]
            )
    return out.getvalue()


def read_episodes_csv(path: Path) -> dict[str, dict]:
    """policy -> {"outcome": [E] words, "search_time": [E] steps}, episode ids 0..E-1 in order."""
    rows: dict[str, list[tuple[int, str, int]]] = {}
    try:
        with path.open(newline="") as fh:
            reader = csv.DictReader(fh)
            if tuple(reader.fieldnames or ()) != COLUMNS:
                raise DataError(
                    f"{str(path)!r} has columns {reader.fieldnames}, expected {', '.join(COLUMNS)}"
                )
            for row in reader:
                if row["outcome"] not in OUTCOMES:
                    raise DataError(
                        f"{str(path)!r}: outcome {row['outcome']!r} is not one of "
                        f"{', '.join(OUTCOMES)}"
                    )
                rows.setdefault(row["policy"], []).append(
                    (int(row["episode_id"]), row["outcome"], int(row["search_time_steps"]))
                )
    except DataError:
        raise
    except OSError as exc:
        raise DataError(f"{str(path)!r} cannot be read ({exc.strerror or exc})") from None
    except (ValueError, csv.Error, UnicodeDecodeError) as exc:
        raise DataError(f"{str(path)!r} is not a matsmi episodes.csv ({exc})") from None
    out = {}
    for policy, items in rows.items():
        items.sort()
        if [i for i, _, _ in items] != list(range(len(items))):
            raise DataError(f"{str(path)!r}: policy {policy!r} lacks some episode ids 0..N-1")
        out[policy] = {
            "outcome": [o for _, o, _ in items],
            "search_time": np.array([t for _, _, t in items], dtype=np.int64),
        }
    return out
