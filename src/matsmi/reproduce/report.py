"""The grid's results as files: ``results.csv``, ``timings.csv``, ``table1.md`` and figures.

``results.csv`` holds results only (no timings, paths or host names), one row per trial and
metric, in the grid's fixed trial order, so one grid gives the same file wherever it ran.

Intervals in ``table1.md``: a learned setting's ASSR and AST are the mean over its training
seeds with a 95 % Student-t interval over the seeds (the spread a reader cares about: how much
a new training run varies); with one seed, the episode-bootstrap interval of that run. A
planner has no training seed: its interval is the episode bootstrap (2 000 resamples, fixed
seed) of its one evaluation.
"""

from __future__ import annotations

import csv
import hashlib
import io
import json
import math
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from matsmi.config import ALGO_LABELS, is_number
from matsmi.errors import DataError
from matsmi.evaluation.paper import paper_rows
from matsmi.evaluation.stats import mean_interval, paired_difference
from matsmi.files import atomic_write_text
from matsmi.reproduce.grid import GridConfig
from matsmi.reproduce.trials import speed_tag, trial_dir

METRICS = (
    "assr",
    "assr_ci95_lo",
    "assr_ci95_hi",
    "ast",
    "ast_ci95_lo",
    "ast_ci95_hi",
    "ast_success_only",
    "failures_left_area",
)


def _number(result: dict[str, Any], key: str, index: int | None = None) -> float:
    """A summary number of a trial. Only a damaged ``result.json`` holds a non-finite one (or
    no number at all); it is refused by trial and key, never printed as "nan"."""
    value = result["summary"][key] if index is None else result["summary"][key][index]
    if not is_number(value):
        name = key if index is None else f"{key}[{index}]"
        raise DataError(
            f"trial {result['id']}: its summary's {name} is {value!r}, not a finite number: "
            "remove its result.json and run `matsmi reproduce` again"
        )
    return float(value)


def _metrics(result: dict[str, Any]) -> dict[str, float | None]:
    values = {
        "assr": _number(result, "assr"),
        "assr_ci95_lo": _number(result, "assr_ci95", 0),
        "assr_ci95_hi": _number(result, "assr_ci95", 1),
        "ast": _number(result, "ast"),
        "ast_ci95_lo": _number(result, "ast_ci95", 0),
        "ast_ci95_hi": _number(result, "ast_ci95", 1),
        "ast_success_only": None
        if result["summary"]["ast_success_only"] is None
        else _number(result, "ast_success_only"),
        "failures_left_area": _number(result, "failures_left_area"),
    }
    if result["kind"] == "learned":
        values["episodes_to_95pct_assr"] = _episodes_to_95(result)
    return values


def _episodes_to_95(result: dict[str, Any]) -> int | None:
    """A learned trial's convergence episode, None for never; refused when not a count."""
    value = result["episodes_to_95pct_assr"]
    if value is not None and not (is_number(value) and value == int(value) and value >= 1):
        raise DataError(
            f"trial {result['id']}: episodes_to_95pct_assr is {value!r}, not an episode count "
            "or null: remove its result.json and run `matsmi reproduce` again"
        )
    return None if value is None else int(value)


def results_csv(results: Sequence[dict[str, Any]]) -> str:
    """One row per trial and metric; an empty value where a metric is undefined."""
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(["trial", "kind", "policy", "target_speed", "seed", "metric", "value"])
    for r in results:
        for metric, value in _metrics(r).items():
            writer.writerow(
                [
                    r["id"],
                    r["kind"],
                    r["policy"],
                    f"{r['target_speed']:g}",
                    "" if r["seed"] is None else r["seed"],
                    metric,
                    "" if value is None else repr(round(float(value), 6)),
                ]
            )
    return out.getvalue()


def read_results_csv(path: Path) -> dict[str, dict[str, Any]]:
    """trial id -> the summary fields :func:`results_csv` keeps (every value finite or empty):
    the one reader of the file this module writes; {} where there is none."""
    if not path.is_file():
        return {}
    rows: dict[str, dict[str, float | None]] = {}
    try:
        with path.open(newline="") as fh:
            for line, row in enumerate(csv.DictReader(fh), start=2):
                value = row["value"]
                number = float(value) if value != "" else None
                if number is not None and not math.isfinite(number):
                    raise DataError(
                        f"{str(path)!r} line {line}: {row['metric']} of trial {row['trial']} "
                        f"is {value!r}, not a finite number; run `matsmi reproduce` again"
                    )
                rows.setdefault(row["trial"], {})[row["metric"]] = number
    except DataError:
        raise
    except OSError as exc:
        raise DataError(f"{str(path)!r} cannot be read ({exc.strerror or exc})") from None
    except (KeyError, ValueError, csv.Error, UnicodeDecodeError) as exc:
        raise DataError(f"{str(path)!r} is not a matsmi results.csv ({exc})") from None
    out = {}
    for trial, m in rows.items():
        try:
            out[trial] = {
                "assr": m["assr"],
                "assr_ci95": [m["assr_ci95_lo"], m["assr_ci95_hi"]],
                "ast": m["ast"],
                "ast_ci95": [m["ast_ci95_lo"], m["ast_ci95_hi"]],
                "ast_success_only": m.get("ast_success_only"),
                "failures_left_area": m["failures_left_area"],
            }
        except KeyError as exc:
            raise DataError(f"{str(path)!r}: trial {trial} has no {exc} row") from None
    return out


def timings_csv(results: Sequence[dict[str, Any]]) -> str:
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(["trial", "seconds", "host"])
    for r in results:
        writer.writerow([r["id"], r["seconds"], r["host"]])
    return out.getvalue()


def _cell(results: list[dict[str, Any]], key: str, scale: float, digits: int) -> str:
    if len(results) == 1:
        r = results[0]
        mean, lo, hi = (_number(r, key), _number(r, f"{key}_ci95", 0), _number(r, f"{key}_ci95", 1))
    else:
        top = 1.0 if key == "assr" else results[0]["summary"]["max_steps"]
        mean, lo, hi = mean_interval([_number(r, key) for r in results], 0.0, top)
    return f"{scale * mean:.{digits}f} [{scale * lo:.{digits}f}, {scale * hi:.{digits}f}]"


def _methods(grid: GridConfig) -> list[str]:
    return [*grid.algos, *grid.planners]


def table1_markdown(grid: GridConfig, results: Sequence[dict[str, Any]]) -> str:
    """The paper's Table 1 layout (methods x speeds) with our numbers beside the paper's, the
    convergence comparison (§4.3) and the paired differences MATSMI - planner."""
    by = {(r["policy"], r["target_speed"]): [] for r in results}
    for r in results:
        by[(r["policy"], r["target_speed"])].append(r)
    seeds = ", ".join(str(s) for s in grid.seeds)
    paper_world = grid.scenario == "paper"
    lines = [
        f"# Table 1 in matsmi's world: grid `{grid.name}`",
        "",
        f"Scenario `{grid.scenario}`, {grid.eval_episodes} paired evaluation episodes "
        f"(episode set of seed {grid.eval_seed}); learned policies trained for "
        f"{grid.train_episodes} episodes with seeds {seeds}: mean over seeds [95 % t-interval "
        "over seeds]; planners: [95 % bootstrap interval over episodes]. Paper values are "
        "Table 1 of the paper (mean ± its reported spread), shown for the `paper` scenario "
        "only; `-` where the paper has none. t-intervals are clipped to the possible range.",
        "",
    ]
    header = "| method |"
    rule = "| --- |"
    for v in grid.target_speeds:
        header += f" ASSR % at {v:g} m/s | paper | AST at {v:g} m/s | paper |"
        rule += " --- | --- | --- | --- |"
    lines += [header, rule]
    for method in _methods(grid):
        row = f"| {ALGO_LABELS.get(method, method)} |"
        for v in grid.target_speeds:
            paper = paper_rows(v).get(method, ("-", "-")) if paper_world else ("-", "-")
            runs = by.get((method, v), [])
            if runs:
                row += f" {_cell(runs, 'assr', 100, 1)} | {paper[0]} | {_cell(runs, 'ast', 1, 1)} | {paper[1]} |"
            else:
                row += f" not run | {paper[0]} | not run | {paper[1]} |"
        lines.append(row)
    lines += _convergence(grid, by) + _paired(grid, by)
    return "\n".join(lines) + "\n"


def _convergence(grid: GridConfig, by: dict) -> list[str]:
    lines = [
        "",
        "## Convergence (paper §4.3)",
        "",
        "Episodes until the rolling (100-episode) training ASSR first reaches 95 % of its final "
        "level (mean of the last 500 episodes), per seed.",
        "",
        "| algorithm | target speed (m/s) | per seed | mean |",
        "| --- | ---: | --- | ---: |",
    ]
    for algo in grid.algos:
        for v in grid.target_speeds:
            runs = sorted(by.get((algo, v), []), key=lambda r: r["seed"])
            if not runs:
                continue
            hits = [_episodes_to_95(r) for r in runs]
            per = ", ".join(
                f"seed {r['seed']}: {h if h is not None else 'never'}"
                for r, h in zip(runs, hits, strict=True)
            )
            known = [h for h in hits if h is not None]
            mean = f"{np.mean(known):.0f}" if known else "-"
            lines.append(f"| {ALGO_LABELS[algo]} | {v:g} | {per} | {mean} |")
    return lines


def _difference(a: dict[str, Any], b: dict[str, Any]) -> str:
    """ASSR of result a minus result b on the same episodes, points, with its interval."""
    d = paired_difference(np.array(a["found"]), np.array(b["found"]))
    lo, hi = d["ci95"]
    return f"{100 * d['mean']:+.1f} [{100 * lo:+.1f}, {100 * hi:+.1f}]"


def _paired(grid: GridConfig, by: dict) -> list[str]:
    """Each learned algorithm minus each planner, and each planner minus spiral, on the same
    episodes."""
    lines = []
    for algo in grid.algos if grid.planners else ():
        label = ALGO_LABELS[algo]
        lines += [
            "",
            f"## Does {label} beat the planners? (paired, same episodes)",
            "",
            f"ASSR of {label} minus the planner's, percentage points, with the 95 % bootstrap "
            "interval of the paired difference over episodes, per training seed.",
            "",
            f"| planner | target speed (m/s) | {label} - planner, per seed |",
            "| --- | ---: | --- |",
        ]
        for name in grid.planners:
            for v in grid.target_speeds:
                base = by.get((name, v))
                runs = sorted(by.get((algo, v), []), key=lambda r: r["seed"])
                if base and runs:
                    parts = [f"seed {r['seed']}: {_difference(r, base[0])}" for r in runs]
                    lines.append(f"| {name} | {v:g} | {'; '.join(parts)} |")
    others = [p for p in grid.planners if p != "spiral"]
    if "spiral" in grid.planners and others:
        lines += [
            "",
            "## Planners against the paper's spiral (paired, same episodes)",
            "",
            "ASSR of each planner minus spiral's, percentage points [95 % bootstrap interval].",
            "",
            "| planner - spiral |" + "".join(f" {v:g} m/s |" for v in grid.target_speeds),
            "| --- |" + " --- |" * len(grid.target_speeds),
        ]
        for name in others:
            cells = []
            for v in grid.target_speeds:
                a, b = by.get((name, v)), by.get(("spiral", v))
                cells.append(_difference(a[0], b[0]) if a and b else "not run")
            lines.append(f"| {name} | " + " | ".join(cells) + " |")
    return lines


def write_figures(grid: GridConfig, results: Sequence[dict[str, Any]], out: Path) -> list[Path]:
    """Learning curves (Figures 3-4), detection curves and one episode's search paths per
    method (Figures 5-7), per target speed."""
    from matsmi.evaluation.episode_figure import render_policy_episode
    from matsmi.evaluation.evaluate import reference_curves, scenario_for
    from matsmi.evaluation.figures import plot_detection_curves
    from matsmi.plots import plot_learning_curves
    from matsmi.reproduce.trials import scenario_at

    figures = out / "figures"
    paths: list[Path] = []
    for v in grid.target_speeds:
        tag = speed_tag(v)
        here = [r for r in results if r["target_speed"] == v]
        if not here:
            continue
        learned = [r for r in here if r["kind"] == "learned"]
        run_dirs = [trial_dir(out, r["id"]) / "run" for r in learned]
        if run_dirs:
            paths += plot_learning_curves(run_dirs, figures / f"learning-{tag}")
        config = scenario_at(grid.scenario, grid.scenario_set, v)
        curves: dict[str, np.ndarray] = {}
        for method in _methods(grid):
            runs = [r for r in here if r["policy"] == method]
            if runs:
                label = ALGO_LABELS.get(method, method)
                if len(runs) > 1:
                    label += f" (mean of {len(runs)} seeds)"
                curves[label] = np.mean([r["detection_curve"] for r in runs], axis=0)
        paths.append(
            plot_detection_curves(
                curves,
                reference_curves(config),
                figures / f"detection-{tag}.png",
                f"{config.name}, target speed {v:g} m/s, {grid.eval_episodes} episodes "
                f"(seed {grid.eval_seed})",
            )
        )
        for method in _methods(grid):
            runs = sorted((r for r in here if r["policy"] == method), key=lambda r: r["seed"] or 0)
            if not runs:
                continue
            r = runs[0]
            spec = str(trial_dir(out, r["id"]) / "run") if r["kind"] == "learned" else method
            path = figures / f"paths-{tag}-{method}.png"
            render_policy_episode(
                spec, scenario_for(spec, config), grid.eval_seed, grid.render_episode, path
            )
            paths.append(path)
    return paths


FIGURES_STAMP = ".drawn-from"
"""Beside the figures: the digest of what they were drawn from (:func:`_figures_stamp`)."""


def write_outputs(grid: GridConfig, out: Path, *, figures: bool = True) -> list[Path]:
    """Write results.csv, timings.csv, table1.md (and the figures) from the finished trials."""
    from matsmi.reproduce.runner import load_results

    results = load_results(grid, out)
    written = []
    for name, text in (
        ("results.csv", results_csv(results)),
        ("timings.csv", timings_csv(results)),
        ("table1.md", table1_markdown(grid, results)),
    ):
        written.append(atomic_write_text(out / name, text))
    if figures and results:
        stamp_path, stamp = out / "figures" / FIGURES_STAMP, _figures_stamp(grid, results)
        if not stamp_path.is_file() or stamp_path.read_text() != stamp:
            written += write_figures(grid, results, out)
            atomic_write_text(stamp_path, stamp)  # last: an interrupted drawing leaves none
    return written


def _figures_stamp(grid: GridConfig, results: Sequence[dict[str, Any]]) -> str:
    """What the figures are drawn from (the grid, every finished trial's result, the package
    version): a rerun that finds the same stamp beside the figures does not redraw them."""
    from matsmi import __version__

    drawn_from = {"grid": grid.to_dict(), "results": list(results), "matsmi": __version__}
    return hashlib.sha256(json.dumps(drawn_from, sort_keys=True).encode()).hexdigest() + "\n"
