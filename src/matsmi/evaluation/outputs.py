"""The ``matsmi evaluate --out`` directory: its writer and its readers, one owner of its format.

============================ ===============================================================
``table.md``                 Table 1 of the evaluated policies beside the paper's numbers
``detection_curves.png``     the fraction found by each step, with the reference bounds
``detection_curves.json``    those curves as numbers: ``step`` [max_steps + 1] and one list
                             per policy or bound (6 decimals)
``episodes.csv``             one row per (policy, episode id), read by :func:`read_episodes_csv`
``results.json``             ``results`` (one ``Evaluation.to_json()`` per policy), ``config``
                             (the scenario), ``matsmi_version``; read by
                             :func:`read_results_json`
============================ ===============================================================

The folder is written by :func:`write_evaluate_dir` into the staging folder of a
:class:`matsmi.files.OutputDir` (:func:`evaluate_dir`) and swapped in whole, so a reader sees
the old output or the new one, never a mix.

``episodes.csv`` columns: ``policy``, ``seed``, ``episode_id``, ``outcome`` (``found``,
``left_area``: the target left D unfound, ``time_limit``: not found in ``max_steps``),
``search_time_steps`` (the detection step, or ``max_steps`` for every failure, as in AST,
eq. 2), ``target_start_x_m``, ``target_start_y_m``. Rows of one seed and episode id hold the
same target for every policy (the episode set is paired, :mod:`matsmi.evaluation.evaluate`), so
a user can do paired statistics on the file alone, and the web report picks its replay episodes
from it.
"""

from __future__ import annotations

import csv
import io
import json
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from matsmi import __version__
from matsmi.config import ScenarioConfig, is_int, speed_text
from matsmi.errors import DataError
from matsmi.evaluation.checks import (
    check_summary,
    check_version,
    curve_of,
    is_digest,
    is_text,
    read_json_data,
    scenario_from_dict,
    shown,
    take,
)
from matsmi.files import OutputDir, atomic_write_text, read_json_head

if TYPE_CHECKING:
    from matsmi.evaluation.evaluate import Evaluation

EVALUATE_FILES = (
    "table.md",
    "detection_curves.png",
    "detection_curves.json",
    "episodes.csv",
    "results.json",
)
RESULTS_JSON = "results.json"
RERUN_EVALUATE = "run `matsmi evaluate --out` again"


def written_by_matsmi(name: str) -> Callable[[Path], bool]:
    """``legacy`` test of an output folder written before folders were marked: its ``name``
    is a JSON object that records the matsmi version."""

    def legacy(folder: Path) -> bool:
        head = read_json_head(folder / name)
        return isinstance(head, dict) and "matsmi_version" in head

    return legacy


def evaluate_dir(out: Path) -> OutputDir:
    """The ``--out`` folder of ``matsmi evaluate``: one of its own (marked, or an older one
    whose ``results.json`` records the matsmi version) is replaced whole."""
    return OutputDir(out, "evaluate", legacy=written_by_matsmi(RESULTS_JSON), files=EVALUATE_FILES)


# ------------------------------------------------------------------- writing
def evaluation_table(results: Sequence[Evaluation], config: ScenarioConfig) -> str:
    """The Markdown Table 1 of ``results``, the paper's rows for this target speed beside."""
    from matsmi.evaluation.paper import paper_rows

    return results_table([r.summary for r in results], paper_rows(config.drift.target_speed))


def _pct(x: float) -> str:
    return f"{100 * x:.1f}"


def results_table(
    summaries: Sequence[dict], paper: dict[str, tuple[str, str]] | None = None
) -> str:
    """Markdown table: one row per evaluation (ASSR and AST with 95 % bootstrap intervals)."""
    lines = [
        "| policy | target speed (m/s) | episodes | ASSR % [95% CI] | AST steps [95% CI] | AST successes | left D unfound % | paper ASSR / AST |",
        "| --- | ---: | ---: | --- | --- | ---: | ---: | --- |",
    ]
    for s in summaries:
        name = s["policy"] + (" (privileged)" if s.get("privileged") else "")
        lo, hi = s["assr_ci95"]
        alo, ahi = s["ast_ci95"]
        success = "-" if s["ast_success_only"] is None else f"{s['ast_success_only']:.1f}"
        ref = "-"
        if paper and s["policy"] in paper:
            ref = " / ".join(paper[s["policy"]])
        speed = speed_text(s["target_speed"], s.get("target_speed_choices"))
        lines.append(
            f"| {name} | {speed} | {s['episodes']} | {_pct(s['assr'])} [{_pct(lo)}, {_pct(hi)}] | "
            f"{s['ast']:.1f} [{alo:.1f}, {ahi:.1f}] | {success} | {_pct(s['failures_left_area'])} | {ref} |"
        )
    return "\n".join(lines) + "\n"


def results_document(results: Sequence[Evaluation], config: ScenarioConfig) -> dict[str, Any]:
    """The ``results.json`` of an evaluate folder (the shape ``--out`` always writes)."""
    return {
        "results": [r.to_json() for r in results],
        "config": config.to_dict(),
        "matsmi_version": __version__,
    }


def json_document(results: Sequence[Evaluation], config: ScenarioConfig) -> dict[str, Any]:
    """What ``matsmi evaluate --json`` writes: a single result flattened, several listed."""
    if len(results) == 1:
        return {**results[0].to_json(), "config": config.to_dict()}
    return results_document(results, config)


def write_evaluate_dir(
    folder: OutputDir,
    results: Sequence[Evaluation],
    config: ScenarioConfig,
    *,
    seed: int,
    episodes: int,
    table: str,
) -> None:
    """Every file of :data:`EVALUATE_FILES`, built beside the folder and swapped in whole."""
    from matsmi.evaluation.evaluate import reference_curves
    from matsmi.evaluation.figures import plot_detection_curves

    refs = reference_curves(config)
    curves = {r.policy: r.curve for r in results}
    speed = config.drift.target_speed
    title = (
        f"{config.name}, target speed {speed if speed is not None else 'native'} m/s, "
        f"seed {seed}, {episodes} episodes"
    )
    numbers = {
        "step": list(range(config.env.max_steps + 1)),
        **{k: np.round(v, 6).tolist() for k, v in {**curves, **refs}.items()},
    }
    with folder.replace() as staging:
        atomic_write_text(staging / "table.md", table)
        plot_detection_curves(curves, refs, staging / "detection_curves.png", title)
        atomic_write_text(staging / "detection_curves.json", json.dumps(numbers))
        atomic_write_text(staging / EPISODES_CSV, episodes_csv(results))
        atomic_write_text(
            staging / RESULTS_JSON, json.dumps(results_document(results, config), indent=2)
        )


# ------------------------------------------------------------------- episodes.csv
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


def episodes_csv(evaluations: Sequence[Evaluation]) -> str:
    """The CSV text of evaluations, one row per policy and episode."""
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


# ------------------------------------------------------------------- results.json
def read_results_json(path: Path) -> tuple[ScenarioConfig, list[dict[str, Any]]]:
    """The scenario and the results of an evaluate directory's ``results.json``, each value
    the report reads checked: a refusal names the file, the result and the key."""
    doc = read_json_data(path, RERUN_EVALUATE)
    where = repr(str(path))
    if not isinstance(doc, dict) or not isinstance(doc.get("results"), list):
        raise DataError(f"{where} has no 'results' list: not a matsmi evaluate output")
    if not doc["results"]:
        raise DataError(f"{where} holds no result; {RERUN_EVALUATE}")
    check_version(doc.get("matsmi_version"), path, RERUN_EVALUATE)
    saved = doc.get("config")
    if not isinstance(saved, dict):
        raise DataError(f"{where} has no 'config' mapping; {RERUN_EVALUATE}")
    config = scenario_from_dict(saved, where)
    max_steps = config.env.max_steps
    results = []
    for i, result in enumerate(doc["results"]):
        here = f"{where} results[{i}]"
        if not isinstance(result, dict):
            raise DataError(f"{here} is {shown(result)}, not a mapping; {RERUN_EVALUATE}")
        take(result, "policy", here, RERUN_EVALUATE, is_text, "a policy name")
        take(result, "seed", here, RERUN_EVALUATE, lambda v: is_int(v) and v >= 0, "a seed >= 0")
        take(
            result, "episodes", here, RERUN_EVALUATE, lambda v: is_int(v) and v >= 1, "a count >= 1"
        )
        check_version(result.get("matsmi_version"), path, RERUN_EVALUATE)
        check_summary(result, here, RERUN_EVALUATE, max_steps)
        curve_wanted = f"a list of {max_steps + 1} fractions (steps 0..max_steps)"
        take(result, "detection_curve", here, RERUN_EVALUATE, curve_of(max_steps + 1), curve_wanted)
        if "privileged" in result:
            take(
                result,
                "privileged",
                here,
                RERUN_EVALUATE,
                lambda v: isinstance(v, bool),
                "true or false",
            )
        for path_key, digest_key in (("run_dir", "run_sha256"), ("plan_file", "plan_sha256")):
            if path_key in result:
                take(result, path_key, here, RERUN_EVALUATE, is_text, "a path")
            if digest_key in result:
                take(result, digest_key, here, RERUN_EVALUATE, is_digest, "a sha256 digest")
        results.append(result)
    return config, results
