"""Read a ``matsmi reproduce`` directory or ``matsmi evaluate --out`` directories into one shape.

A reproduce directory is known by its ``grid.yaml``; its trials' ``result.json`` files hold the
summaries, detection curves and per-episode outcomes, and learned trials keep their training
run (``run/metrics.csv``, ``run/policy.pt``). Where the trial directories are gone (a grid's
``results.csv`` kept without them, as in ``docs/results/paper/``) the table comes from
``results.csv`` and the report says what is left out. An evaluate directory is known by its
``results.json``; its ``episodes.csv`` holds the per-episode outcomes. Several evaluate
directories make one report when they share a scenario and episode set (one target speed
each, or several policies at one speed).

Every refusal names the file or the trial that is missing; nothing is ever written here.
"""

from __future__ import annotations

import csv
import json
from dataclasses import dataclass, field, fields
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from matsmi import __version__
from matsmi.config import ALGO_LABELS, ScenarioConfig, load_scenario, speed_text
from matsmi.errors import ConfigError, DataError
from matsmi.webreport.episodes import EPISODES_CSV, read_episodes_csv

GRID_FILE = "grid.yaml"
RESULTS_JSON = "results.json"


@dataclass
class MethodData:
    """One method (a learned algorithm, a planner, the oracle) at one target speed."""

    key: str
    label: str
    privileged: bool
    summaries: list[dict[str, Any]]  # one per evaluated run (one per training seed)
    curve: np.ndarray | None  # [max_steps + 1] detection curve, mean over runs; None if unknown
    spec: str | None  # what rebuilds the policy for the replay; None: cannot be replayed
    replay_note: str | None = None  # where the replayed policy comes from, or why it is absent
    found: np.ndarray | None = None  # [E] bool: evaluated outcome of the replayed run
    outcome: list[str] | None = None  # [E] found / left_area / time_limit, where recorded
    search_time: np.ndarray | None = None  # [E] steps, where recorded
    run_dirs: list[Path] = field(default_factory=list)  # training runs (learning curves)


@dataclass
class SpeedData:
    """Every method evaluated at one target speed, on one episode set."""

    key: str  # "1", "2.5", "native", or "1/2/3" (a class drawn per episode)
    speed_mps: float | None
    config: ScenarioConfig
    seed: int
    episodes: int
    methods: dict[str, MethodData]


@dataclass
class Source:
    """What one report shows, read from its directories."""

    kind: str  # "reproduce" or "evaluate"
    name: str
    dirs: list[Path]
    scenario: str
    speeds: list[SpeedData]
    interval_rule: str
    notes: list[str]


def _read_json(path: Path) -> Any:
    try:
        return json.loads(path.read_text())
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise DataError(f"{str(path)!r} cannot be read as JSON ({exc})") from None


def _check_version(version: Any, path: Path, rerun: str) -> None:
    if version != __version__:
        raise DataError(
            f"{str(path)!r} was written by matsmi {version or '(unknown version)'}, this is "
            f"matsmi {__version__}: its numbers may not match this version's world; {rerun} "
            "with this version"
        )


def scenario_from_dict(saved: dict[str, Any], where: str) -> ScenarioConfig:
    """A scenario rebuilt from ``ScenarioConfig.to_dict()`` (as results files store it)."""
    try:
        flat = {
            f"{s}.{k}": v for s in ("env", "drift", "map", "reward") for k, v in saved[s].items()
        }
        return load_scenario("paper", name=saved["name"], **flat)
    except (KeyError, TypeError, AttributeError, ConfigError) as exc:
        raise DataError(f"{where}: the stored scenario cannot be rebuilt ({exc})") from None


def read_source(dirs: list[Path]) -> Source:
    """One reproduce directory, or one or more evaluate directories."""
    if not dirs:
        raise ConfigError("give a matsmi reproduce or matsmi evaluate --out directory")
    for d in dirs:
        if not d.is_dir():
            raise ConfigError(f"{str(d)!r} is not a directory")
    grids = [d for d in dirs if (d / GRID_FILE).is_file()]
    if grids:
        if len(dirs) > 1:
            raise ConfigError(
                f"{str(grids[0])!r} is a matsmi reproduce directory: report it alone "
                "(several directories must all be matsmi evaluate --out outputs)"
            )
        return read_reproduce(dirs[0])
    for d in dirs:
        if not (d / RESULTS_JSON).is_file():
            old = " (it has table.md: written by an older matsmi evaluate; run it again)"
            raise ConfigError(
                f"{str(d)!r} is neither a matsmi reproduce output (no {GRID_FILE}) nor a "
                f"matsmi evaluate --out output (no {RESULTS_JSON})"
                + (old if (d / "table.md").is_file() else "")
            )
    return read_evaluate(dirs)


# ------------------------------------------------------------------ reproduce
def _grid(doc: Any, path: Path):
    from matsmi.reproduce.grid import GridConfig

    if not isinstance(doc, dict) or not isinstance(doc.get("grid"), dict):
        raise DataError(f"{str(path)!r} holds no grid mapping")
    known = {f.name for f in fields(GridConfig)}
    values = doc["grid"]
    missing = sorted(known - set(values))
    if missing or set(values) - known:
        raise DataError(
            f"{str(path)!r} does not hold a grid of this matsmi version "
            f"(missing keys: {', '.join(missing) or 'none'}; unknown: "
            f"{', '.join(sorted(set(values) - known)) or 'none'})"
        )
    return GridConfig(**{k: tuple(v) if isinstance(v, list) else v for k, v in values.items()})


def _csv_summaries(path: Path) -> dict[str, dict[str, Any]]:
    """trial id -> the summary fields ``results.csv`` keeps."""
    if not path.is_file():
        return {}
    rows: dict[str, dict[str, float | None]] = {}
    try:
        with path.open(newline="") as fh:
            for row in csv.DictReader(fh):
                value = row["value"]
                rows.setdefault(row["trial"], {})[row["metric"]] = (
                    float(value) if value != "" else None
                )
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


def _pretrained_twin(spec: dict[str, Any]) -> str | None:
    """The shipped pretrained policy name when its saved training run is this trial's: the
    same training config and the same training scenario (missing keys read as defaults)."""
    from matsmi import tensorfile
    from matsmi.config import make_train_config
    from matsmi.reproduce.trials import scenario_at
    from matsmi.rl.policy import PRETRAINED, policy_file, shipped_for
    from matsmi.rl.train import run_configs_from_dict, training_scenario

    name = f"{spec['policy']}-pretrained"
    if name not in PRETRAINED or name not in shipped_for(spec["target_speed"]):
        return None
    path = policy_file(name, spec["target_speed"])
    saved_train, saved_scenario = run_configs_from_dict(
        tensorfile.load(path, "policy file")["config"], str(path)
    )
    train = make_train_config(**spec["train"])
    config = scenario_at(spec["scenario"], spec["train_scenario_set"], spec["target_speed"])
    same = saved_train == train and (
        saved_scenario.to_dict() == training_scenario(train, config).to_dict()
    )
    return name if same else None


def read_reproduce(out: Path) -> Source:
    """A ``matsmi reproduce`` directory: its grid, finished trials, or results.csv."""
    from matsmi.reproduce.trials import RESULT, scenario_at, trial_dir, trial_specs

    grid_path = out / GRID_FILE
    try:
        doc = yaml.safe_load(grid_path.read_text())
    except (OSError, UnicodeDecodeError, yaml.YAMLError) as exc:
        raise DataError(f"{str(grid_path)!r} cannot be read ({exc})") from None
    grid = _grid(doc, grid_path)
    _check_version(doc.get("matsmi_version"), grid_path, "run `matsmi reproduce` again")
    from_csv = _csv_summaries(out / "results.csv")
    notes: list[str] = []
    results: dict[str, dict[str, Any]] = {}
    missing: list[str] = []
    for spec in trial_specs(grid):
        path = trial_dir(out, spec["id"]) / RESULT
        if path.is_file():
            result = _read_json(path)
            try:
                _check_version(
                    result["summary"]["matsmi_version"], path, "run `matsmi reproduce` again"
                )
            except (KeyError, TypeError):
                raise DataError(f"{str(path)!r} is not a matsmi trial result") from None
            results[spec["id"]] = result
        elif spec["id"] in from_csv:
            results[spec["id"]] = {"summary": from_csv[spec["id"]], "from_csv": True}
        else:
            missing.append(spec["id"])
    if not results:
        raise DataError(
            f"{str(out)!r} holds grid {grid.name!r} but no finished trial: no "
            "trials/*/result.json and no results.csv; run `matsmi reproduce` there first"
        )
    if missing:
        notes.append(
            f"partial grid: {len(missing)} of {len(missing) + len(results)} trials have no "
            f"result ({', '.join(missing)}); their cells read 'not run'"
        )
    if any(r.get("from_csv") for r in results.values()):
        notes.append(
            "some trial directories are not in this folder (results from results.csv): their "
            "detection curves, learning curves and evaluated per-episode outcomes are left out"
        )
    speeds = []
    for v in grid.target_speeds:
        if not any(s["target_speed"] == v and s["id"] in results for s in trial_specs(grid)):
            continue  # nothing finished here (a speed every trial refused builds no scenario)
        config = scenario_at(grid.scenario, grid.scenario_set, v)
        methods: dict[str, MethodData] = {}
        for method in (*grid.algos, *grid.planners):
            here = [
                s
                for s in trial_specs(grid)
                if s["policy"] == method and s["target_speed"] == v and s["id"] in results
            ]
            if not here:
                continue
            runs = [results[s["id"]] for s in here]
            curves = [r["detection_curve"] for r in runs if "detection_curve" in r]
            first, first_spec = runs[0], here[0]
            data = MethodData(
                key=method,
                label=ALGO_LABELS.get(method, method),
                privileged=False,
                summaries=[r["summary"] for r in runs],
                curve=np.mean(curves, axis=0) if len(curves) == len(runs) else None,
                spec=method,
            )
            if "found" in first:
                data.found = np.asarray(first["found"], dtype=bool)
            if first_spec["kind"] == "learned":
                runs_here = [trial_dir(out, s["id"]) / "run" for s in here]
                data.run_dirs = [r for r in runs_here if (r / "metrics.csv").is_file()]
                run = runs_here[0]
                seed_text = f"seed {first_spec['seed']}"
                if (run / "policy.pt").is_file():
                    data.spec, data.replay_note = str(run), f"trained run, {seed_text}"
                else:
                    twin = _pretrained_twin(first_spec)
                    data.spec = twin
                    data.replay_note = (
                        f"shipped {twin} (its saved training config equals trial "
                        f"{first_spec['id']}'s, whose run is not in this folder)"
                        if twin
                        else f"not replayed: {run / 'policy.pt'} is missing"
                    )
            methods[method] = data
        speeds.append(
            SpeedData(speed_text(v), v, config, grid.eval_seed, grid.eval_episodes, methods)
        )
    return Source(
        kind="reproduce",
        name=grid.name,
        dirs=[out],
        scenario=grid.scenario,
        speeds=speeds,
        interval_rule=(
            "learned methods: mean over training seeds [95 % t-interval over seeds] (one seed: "
            "its episode-bootstrap interval); planners: [95 % bootstrap interval over episodes]"
        ),
        notes=notes,
    )


# ------------------------------------------------------------------- evaluate
def _comparable(config: ScenarioConfig) -> dict[str, Any]:
    d = config.to_dict()
    d["drift"] = {k: v for k, v in d["drift"].items() if k != "target_speed"}
    return d


def read_evaluate(dirs: list[Path]) -> Source:
    """``matsmi evaluate --out`` directories: one speed each, or several policies at one speed."""
    speeds: dict[str, SpeedData] = {}
    notes: list[str] = []
    reference: tuple[Path, dict[str, Any]] | None = None
    for d in dirs:
        path = d / RESULTS_JSON
        doc = _read_json(path)
        if not isinstance(doc, dict) or not isinstance(doc.get("results"), list):
            raise DataError(f"{str(path)!r} has no 'results' list: not a matsmi evaluate output")
        _check_version(doc.get("matsmi_version"), path, "run `matsmi evaluate --out` again")
        config = scenario_from_dict(doc.get("config") or {}, str(path))
        if reference is None:
            reference = (d, _comparable(config))
        elif _comparable(config) != reference[1]:
            a, b = reference[1], _comparable(config)
            diff = sorted(
                f"{s}.{k}"
                for s in a
                if isinstance(a[s], dict)
                for k in a[s]
                if a[s][k] != b.get(s, {}).get(k)
            )
            raise ConfigError(
                f"{str(reference[0])!r} and {str(d)!r} hold different scenarios "
                f"(differ in {', '.join(diff) or 'name'}): report them separately"
            )
        per_episode = read_episodes_csv(d / EPISODES_CSV) if (d / EPISODES_CSV).is_file() else {}
        if not per_episode:
            notes.append(f"{d / EPISODES_CSV} is missing: evaluated per-episode outcomes unknown")
        key = speed_text(config.drift.target_speed, config.drift.target_speed_choices)
        for result in doc["results"]:
            try:
                name, seed, episodes = result["policy"], result["seed"], result["episodes"]
                _check_version(result["matsmi_version"], path, "run `matsmi evaluate` again")
                curve = np.asarray(result["detection_curve"], dtype=np.float64)
            except (KeyError, TypeError, ValueError):
                raise DataError(f"{str(path)!r} holds a result that is not matsmi's") from None
            speed = speeds.setdefault(
                key, SpeedData(key, config.drift.target_speed, config, seed, episodes, {})
            )
            if (seed, episodes) != (speed.seed, speed.episodes):
                raise ConfigError(
                    f"{str(d)!r} evaluated seed {seed} x {episodes} episodes at {key} m/s, another "
                    f"directory seed {speed.seed} x {speed.episodes}: the episodes are not paired"
                )
            if name in speed.methods:
                raise ConfigError(
                    f"policy {name!r} at {key} m/s appears twice in {[str(x) for x in dirs]}"
                )
            data = MethodData(
                key=name,
                label=name,
                privileged=bool(result.get("privileged")),
                summaries=[{k: v for k, v in result.items() if k != "detection_curve"}],
                curve=curve,
                spec=result.get("run_dir", name),
                replay_note="trained run" if "run_dir" in result else None,
            )
            if "run_dir" in result:
                run = Path(result["run_dir"])
                if (run / "metrics.csv").is_file():
                    data.run_dirs = [run]
                if not (run / "policy.pt").is_file():
                    data.spec, data.replay_note = (
                        None,
                        f"not replayed: {run / 'policy.pt'} is missing",
                    )
            if name in per_episode:
                rows = per_episode[name]
                data.outcome = rows["outcome"]
                data.found = np.array([o == "found" for o in rows["outcome"]])
                data.search_time = rows["search_time"]
            speed.methods[name] = data
    ordered = sorted(speeds.values(), key=lambda s: (s.speed_mps is None, s.speed_mps or 0.0))
    return Source(
        kind="evaluate",
        name=", ".join(d.name for d in dirs),
        dirs=list(dirs),
        scenario=ordered[0].config.name,
        speeds=ordered,
        interval_rule="[95 % bootstrap interval over episodes]",
        notes=notes,
    )
