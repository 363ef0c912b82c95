"""Read a ``matsmi reproduce`` directory or ``matsmi evaluate --out`` directories into one shape.

A reproduce directory is known by its ``grid.yaml``; its trials' ``result.json`` files hold the
summaries, detection curves and per-episode outcomes, and learned trials keep their training
run (``run/metrics.csv``, ``run/policy.pt``). Where the trial directories are gone (a grid's
``results.csv`` kept without them, as in ``docs/results/paper/``) the table comes from
``results.csv`` and the report says what is left out. An evaluate directory is known by its
``results.json``; its ``episodes.csv`` holds the per-episode outcomes. Several evaluate
directories make one report when they share a scenario and episode set (one target speed
each, or several policies at one speed). An evaluation of a search case (``drift=particles``)
also reads its drift's provenance, beside the ensemble the scenario names
(:func:`matsmi.webreport.case_page.read_case_source`).

Every refusal names the file or the trial that is missing; nothing is ever written here.

Every number read here is finite: JSON has no NaN or Infinity (Python's reader takes them
anyway), so a file holding one, or a ``nan`` cell in ``results.csv``, is refused with the file
and key, and the page's JSON can never be invalid. The only missing values are the documented
nulls (``ast_success_only`` when nothing was found, a paper value the paper has none of).

An evaluate result of a trained run names it by absolute path (``run_dir``) and by the
sha256 of the ``policy.pt`` evaluated (``run_sha256``); a plan file's, by ``plan_file`` and
``plan_sha256``. A relative path (older files) is taken relative to the evaluate directory; a
run or plan whose file is not the one evaluated is refused, and one that is gone is reported
without its replay (and, for a run, its learning curves).
"""

from __future__ import annotations

from dataclasses import dataclass, field, fields
from pathlib import Path
from typing import Any

import numpy as np

from matsmi.config import ALGO_LABELS, ScenarioConfig, speed_text
from matsmi.errors import ConfigError, DataError
from matsmi.evaluation.checks import (
    check_summary,
    check_version,
    curve_of,
    refuse_non_finite,
    take,
)
from matsmi.evaluation.outputs import (
    EPISODES_CSV,
    RERUN_EVALUATE,
    RESULTS_JSON,
    read_episodes_csv,
    read_results_json,
)
from matsmi.files import sha256_file
from matsmi.rl.run_dir import METRICS_CSV
from matsmi.webreport.case_page import is_case, read_case_source

GRID_FILE = "grid.yaml"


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
    case: Any = None  # matsmi.webreport.case_page.CaseSource of a search case's evaluation


RERUN_REPRODUCE = "remove that trial's result.json and run `matsmi reproduce` again"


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
OVERRIDE_KEYS = {"scenario_set", "train_set", "algo_set"}


def read_grid_file(path: Path):
    """A reproduce run's ``grid.yaml``: the YAML read as every matsmi file is (duplicate keys
    refused), the grid checked by the grid module's own rules, the version this one's."""
    from matsmi.files import read_yaml
    from matsmi.reproduce.grid import GridConfig, grid_from_mapping

    doc = read_yaml(path)
    if not isinstance(doc, dict) or not isinstance(doc.get("grid"), dict):
        raise DataError(f"{str(path)!r} holds no grid mapping")
    check_version(doc.get("matsmi_version"), path, "run `matsmi reproduce` again")
    values = doc["grid"]
    # every key is written; one missing would silently read a default, except the override
    # mappings, whose absence (a grid written before the key existed) means "no overrides"
    missing = sorted({f.name for f in fields(GridConfig)} - set(values) - OVERRIDE_KEYS)
    if missing:
        raise DataError(
            f"{str(path)!r} does not hold a whole grid (missing keys: {', '.join(missing)}); "
            "run `matsmi reproduce` again"
        )
    try:
        return grid_from_mapping(values, str(path), path.parent.name)
    except ConfigError as exc:
        raise DataError(str(exc)) from None


def _pretrained_twin(spec: dict[str, Any]) -> str | None:
    """The shipped pretrained policy name when its saved training run is this trial's: the
    same training config and the same training scenario (missing keys read as defaults)."""
    from matsmi import tensorfile
    from matsmi.config import make_train_config
    from matsmi.policies.spec import PRETRAINED, shipped_for
    from matsmi.reproduce.trials import scenario_at
    from matsmi.rl.policy import policy_file
    from matsmi.rl.train import run_configs_from_dict, training_scenario

    name = f"{spec['policy']}-pretrained"
    if name not in PRETRAINED:
        return None
    try:
        train = make_train_config(**spec["train"])
        config = scenario_at(spec["scenario"], spec["train_scenario_set"], spec["target_speed"])
    except ConfigError as exc:
        raise DataError(
            f"{GRID_FILE}: trial {spec['id']}'s training settings are refused ({exc}): fix "
            "train_set, algo_set or scenario_set and run `matsmi reproduce` again"
        ) from None
    if name not in shipped_for(config):
        return None
    path = policy_file(name, config)
    saved_train, saved_scenario = run_configs_from_dict(
        tensorfile.load(path, "policy file")["config"], str(path)
    )
    same = saved_train == train and (
        saved_scenario.to_dict() == training_scenario(train, config).to_dict()
    )
    return name if same else None


def _trial_result(path: Path) -> dict[str, Any]:
    """A trial's ``result.json`` through the grid's own reader, of this version, finite."""
    from matsmi.reproduce.runner import read_result

    result = read_result(path)
    refuse_non_finite(result, str(path), RERUN_REPRODUCE)
    check_version(result["summary"].get("matsmi_version"), path, "run `matsmi reproduce` again")
    return result


def _check_trial(result: dict[str, Any], where: str, max_steps: int, grid) -> None:
    """What the report reads of a trial's result, against its grid: the summary, one found
    flag per evaluation episode, a detection curve of max_steps + 1 fractions."""
    rerun = "run `matsmi reproduce` again" if result.get("from_csv") else RERUN_REPRODUCE
    check_summary(result["summary"], where, rerun, max_steps)
    if result.get("from_csv"):
        return
    episodes = grid.eval_episodes
    take(
        result,
        "found",
        where,
        rerun,
        lambda v: isinstance(v, list) and len(v) == episodes and all(x in (0, 1) for x in v),
        f"a list of {episodes} found flags (eval_episodes of the grid)",
    )
    if "detection_curve" in result:
        take(
            result,
            "detection_curve",
            where,
            rerun,
            curve_of(max_steps + 1),
            f"a list of {max_steps + 1} fractions (steps 0..max_steps)",
        )


def read_reproduce(out: Path) -> Source:
    """A ``matsmi reproduce`` directory: its grid, finished trials, or results.csv."""
    from matsmi.reproduce.report import read_results_csv
    from matsmi.reproduce.trials import RESULT, scenario_at, trial_dir, trial_specs

    grid = read_grid_file(out / GRID_FILE)
    from_csv = read_results_csv(out / "results.csv")
    notes: list[str] = []
    results: dict[str, dict[str, Any]] = {}
    where: dict[str, str] = {}  # trial id -> the file its result came from, for error lines
    missing: list[str] = []
    for spec in trial_specs(grid):
        path = trial_dir(out, spec["id"]) / RESULT
        if path.is_file():
            results[spec["id"]] = _trial_result(path)
            where[spec["id"]] = repr(str(path))
        elif spec["id"] in from_csv:
            results[spec["id"]] = {"summary": from_csv[spec["id"]], "from_csv": True}
            where[spec["id"]] = f"{str(out / 'results.csv')!r} trial {spec['id']}"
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
        for s in trial_specs(grid):
            if s["target_speed"] == v and s["id"] in results:
                _check_trial(results[s["id"]], where[s["id"]], config.env.max_steps, grid)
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
                data.run_dirs = [r for r in runs_here if (r / METRICS_CSV).is_file()]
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


def _named_policy(name: str) -> bool:
    """A policy built from its name alone: a planner, the oracle, ``informed`` or a shipped
    policy."""
    from matsmi.policies.registry import planner_names
    from matsmi.policies.spec import INFORMED, ORACLE, PRETRAINED

    return name in (ORACLE, INFORMED) or name in planner_names() or name in PRETRAINED


def _policy_from_file(
    result: dict[str, Any], d: Path, path_key: str, digest_key: str, contents: str | None
) -> tuple[Path | None, str]:
    """(the run directory or plan file a result names, or None where it is gone; the note).

    A relative path is taken relative to the evaluate directory ``d``; a file that is there
    but is not the one evaluated (another sha256) is refused."""
    saved = Path(result[path_key])
    located = saved if saved.is_absolute() else d / saved
    name, what = result["policy"], "trained run" if path_key == "run_dir" else "plan file"
    checked = located / contents if contents else located
    try:
        actual = sha256_file(checked) if checked.is_file() else None
    except OSError as exc:  # a name too long, a file that cannot be read
        return None, f"not replayed: {checked} cannot be read ({exc.strerror or exc})"
    if actual is None:
        return None, f"not replayed: {checked} is missing"
    digest = result.get(digest_key)
    if digest is None:
        unchecked = f"not checked to be the one evaluated: {RESULTS_JSON} has no {digest_key}"
        return located, f"{what} {located} ({unchecked})"
    if actual != digest:
        raise DataError(
            f"{str(d / RESULTS_JSON)!r} evaluated policy {name!r} from {str(located)!r}, but "
            f"{str(checked)!r} is not the file evaluated (its sha256 differs): it was trained "
            f"or planned again, or another {what} has that name; {RERUN_EVALUATE}"
        )
    return located, f"{what} {located}"


def _method_of_result(result: dict[str, Any], d: Path) -> MethodData:
    """One evaluated policy: its summary and curve, what replays it, its training run."""
    name = result["policy"]
    data = MethodData(
        key=name,
        label=name,
        privileged=bool(result.get("privileged")),
        summaries=[{k: v for k, v in result.items() if k != "detection_curve"}],
        curve=np.asarray(result["detection_curve"], dtype=np.float64),
        spec=None,
    )
    if "run_dir" in result:
        run, data.replay_note = _policy_from_file(result, d, "run_dir", "run_sha256", "policy.pt")
        if run is not None:
            data.spec = str(run)
            if (run / METRICS_CSV).is_file():
                data.run_dirs = [run]
    elif "plan_file" in result:
        plan, data.replay_note = _policy_from_file(result, d, "plan_file", "plan_sha256", None)
        data.spec = None if plan is None else str(plan)
    elif _named_policy(name):
        data.spec = name
    else:
        data.replay_note = (
            f"not replayed: {RESULTS_JSON} does not say which file policy {name!r} was read "
            "from (written before matsmi recorded it)"
        )
    return data


def read_evaluate(dirs: list[Path]) -> Source:
    """``matsmi evaluate --out`` directories: one speed each, or several policies at one speed."""
    speeds: dict[str, SpeedData] = {}
    notes: list[str] = []
    reference: tuple[Path, dict[str, Any]] | None = None
    for d in dirs:
        config, results = read_results_json(d / RESULTS_JSON)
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
        for result in results:
            name, seed, episodes = result["policy"], result["seed"], result["episodes"]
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
            data = _method_of_result(result, d)
            if name in per_episode:
                rows = per_episode[name]
                if len(rows["outcome"]) != episodes:
                    raise DataError(
                        f"{str(d / EPISODES_CSV)!r} holds {len(rows['outcome'])} episodes of "
                        f"policy {name!r}, {RESULTS_JSON} {episodes}; {RERUN_EVALUATE}"
                    )
                data.outcome = rows["outcome"]
                data.found = np.array([o == "found" for o in rows["outcome"]])
                data.search_time = rows["search_time"]
            speed.methods[name] = data
    ordered = sorted(speeds.values(), key=lambda s: (s.speed_mps is None, s.speed_mps or 0.0))
    case = None
    if is_case(ordered[0].config):
        case = read_case_source(ordered[0].config)
    return Source(
        kind="evaluate",
        name=", ".join(d.name for d in dirs),
        dirs=list(dirs),
        scenario=ordered[0].config.name,
        speeds=ordered,
        interval_rule="[95 % bootstrap interval over episodes]",
        notes=notes,
        case=case,
    )
