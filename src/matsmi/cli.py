"""The ``matsmi`` command line (``python -m matsmi`` is the same).

Every command that builds a world takes ``--scenario`` (a preset name or a YAML file),
``--set key=value`` overrides of any config field (repeatable), and the common shortcuts
``--target-speed`` and ``--tracks``. Bad input ends with a one-line ``error:`` message and exit
status 2.
"""

from __future__ import annotations

import json
import os
import signal
import sys
from pathlib import Path
from typing import Annotated, Any

import typer

from matsmi import __version__
from matsmi.cases.cli import case_app
from matsmi.config import (
    MAX_EPISODE_ID,
    MAX_SEED,
    check_episodes,
    check_num_envs,
    load_scenario,
    parse_override,
    preset_names,
)
from matsmi.errors import ConfigError, DataError
from matsmi.evaluation.outputs import written_by_matsmi
from matsmi.files import (
    OutputDir,
    atomic_write_text,
    check_output_dir,
    check_output_file,
    check_outputs_apart,
    read_json_head,
)

app = typer.Typer(
    help="matsmi: multi-AUV maritime search for moving, invisible objects.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
)
data_app = typer.Typer(help="Ocean data: drifter track libraries.", no_args_is_help=True)
app.add_typer(data_app, name="data")
app.add_typer(
    case_app,
    name="case",
    help="Search cases: list them, drift them (OpenDrift Leeway), plan them (routes for crews).",
)

ScenarioOpt = Annotated[
    str,
    typer.Option(
        "--scenario", help="Scenario preset name or a YAML file (presets: see `matsmi config`)."
    ),
]
SetOpt = Annotated[
    list[str] | None,
    typer.Option(
        "--set",
        help="Override a config field, key=value (value read as YAML); repeatable. "
        "Example: --set sonar=sector_scan --set max_steps=300",
    ),
]
SpeedOpt = Annotated[
    str | None,
    typer.Option(
        "--target-speed",
        help="Target speed class in m/s (1, 2, 3 in the paper, or any value), or 'native'.",
    ),
]
TracksOpt = Annotated[
    Path | None,
    typer.Option(
        "--tracks",
        help="CSV of your own drift tracks (track_id,time_s,x_m,y_m or track_id,time_s,lon,lat).",
    ),
]


CaseOpt = Annotated[
    str | None,
    typer.Option(
        "--case",
        help="Play a search case instead of a scenario: a shipped case's name (`matsmi case "
        "list`) or a case file (matsmi-case/1); its drift ensemble is computed once and cached.",
    ),
]


def _speed(text: str) -> float | None:
    if text == "native":
        return None
    try:
        return float(text)
    except ValueError:
        raise ConfigError(
            f"--target-speed {text!r} is not allowed: a number in m/s or 'native'"
        ) from None


def resolve(
    scenario: str,
    sets: list[str] | None,
    target_speed: str | None,
    tracks: Path | None,
    case: str | None = None,
) -> Any:
    """The scenario with command-line overrides applied (later ones win); with ``case``, the
    case's world (:func:`matsmi.cases.scenario.case_world`) with the ``--set`` overrides."""
    overrides: dict[str, Any] = dict(parse_override(s) for s in sets or [])
    if case is not None:
        return _case_config(case, scenario, overrides, target_speed, tracks)
    if target_speed is not None:
        overrides["target_speed"] = _speed(target_speed)
    if tracks is not None:
        overrides["tracks"] = str(tracks)
    config = load_scenario(scenario, **overrides)
    if target_speed is not None and config.drift.target_speed_choices is not None:
        raise ConfigError(
            f"--target-speed {target_speed} and target_speed_choices="
            f"{list(config.drift.target_speed_choices)} disagree: the choices draw a speed class "
            "per episode; give one or the other"
        )
    return config


def _case_config(
    case: str, scenario: str, overrides: dict, target_speed: str | None, tracks: Path | None
) -> Any:
    """The scenario of ``--case``, refusing the options a case replaces."""
    from matsmi.cases.case_file import load_case
    from matsmi.cases.scenario import case_world

    for given, name in (
        (scenario != "paper", f"--scenario {scenario}"),
        (target_speed is not None, "--target-speed"),
        (tracks is not None, "--tracks"),
    ):
        if given:
            raise ConfigError(
                f"--case and {name} disagree: a case sets its own world (its drift ensemble, "
                "vehicles and window); give one or the other"
            )
    return case_world(load_case(case), **overrides).config


@app.command("config")
def config_cmd(
    scenario: ScenarioOpt = "paper",
    sets: SetOpt = None,
    target_speed: SpeedOpt = None,
    tracks: TracksOpt = None,
) -> None:
    """Print the fully resolved scenario as YAML (and the available presets)."""
    import yaml

    config = resolve(scenario, sets, target_speed, tracks)
    typer.echo(f"# presets: {', '.join(preset_names())}")
    typer.echo(yaml.safe_dump(config.to_dict(), sort_keys=False), nl=False)


@app.command("simulate")
def simulate_cmd(
    scenario: ScenarioOpt = "paper",
    sets: SetOpt = None,
    target_speed: SpeedOpt = None,
    tracks: TracksOpt = None,
    episodes: Annotated[int, typer.Option(help="Episodes to simulate.", min=1)] = 16,
    seed: Annotated[int, typer.Option(help="Seed of the episode set.", min=0, max=MAX_SEED)] = 0,
    num_envs: Annotated[int, typer.Option(help="Environments stepped together.", min=1)] = 16,
    out: Annotated[Path, typer.Option(help="Directory for the picture and summary.")] = Path(
        "out/simulate"
    ),
) -> None:
    """Simulate episodes with the random-heading search and draw episode 0."""
    from tqdm import tqdm

    from matsmi.evaluation.stats import assr, ast
    from matsmi.policies.planners.random_heading import RandomHeading
    from matsmi.policies.rollout import record_episode, run_episodes
    from matsmi.render import draw_episode, save_png
    from matsmi.sim.world import World

    config = resolve(scenario, sets, target_speed, tracks)
    check_episodes("--episodes", episodes)
    check_num_envs("--num-envs", num_envs)
    folder = simulate_dir(out).check(whole=True)
    e = config.env
    world = World(config, num_envs=min(num_envs, episodes), seed=seed)
    policy = RandomHeading(world.num_envs, e.num_agents, e.area_m, e.max_speed_mps * e.step_s, seed)
    with tqdm(total=episodes, desc="episodes", unit="ep") as bar:
        records = run_episodes(world, policy, episodes, seed, on_episode=bar.update)
    one = World(config, num_envs=1, seed=seed)
    solo = RandomHeading(1, e.num_agents, e.area_m, e.max_speed_mps * e.step_s, seed)
    auv, target, first = record_episode(one, solo, seed)
    found = bool(first.found[0])
    frame = draw_episode(
        e.area_m,
        auv,
        target,
        e.sonar_range_m,
        found_at_m=target[-1] if found else None,
        shade_coverage=True,
        title=f"{config.name}, random heading, seed {seed}, episode 0: "
        + (f"found at step {len(auv) - 1}" if found else "not found"),
    )
    summary = {
        "policy": policy.name,
        "scenario": config.name,
        "seed": seed,
        "episodes": episodes,
        "assr": assr(records),
        "ast": ast(records),
        "left_area": float(records.left_area.mean()),
        "matsmi_version": __version__,
        "config": config.to_dict(),
    }
    with folder.replace() as staging:
        save_png(frame, staging / "episode0.png")
        atomic_write_text(staging / "summary.json", json.dumps(summary, indent=2))
    typer.echo(
        f"{episodes} episodes, random heading: ASSR {assr(records):.1%}, AST {ast(records):.1f} "
        f"steps, target left D unfound in {records.left_area.mean():.1%}"
    )
    typer.echo(f"wrote {out / 'episode0.png'} and {out / 'summary.json'}")


SIMULATE_FILES = ("episode0.png", "summary.json")
PLOT_FILES = ("fig3_learning_curves.png", "fig4_matsmi_vs_maddpg.png")


def simulate_dir(out: Path) -> OutputDir:
    return OutputDir(
        out, "simulate", legacy=written_by_matsmi("summary.json"), files=SIMULATE_FILES
    )


def plot_dir(out: Path) -> OutputDir:
    def legacy(folder: Path) -> bool:  # only the figures `matsmi plot` draws
        return {p.name for p in folder.iterdir()} <= set(PLOT_FILES)

    return OutputDir(out, "plot", legacy=legacy, files=PLOT_FILES)


def _policy_specs(policy: str, config: Any) -> list[str]:
    """``all``: the shipped pretrained policies for this speed, every planner that differs in
    this scenario, the oracle."""
    from matsmi.policies.spec import expand_policies

    return [spec.name for spec in expand_policies(policy, config)]


@app.command("evaluate")
def evaluate_cmd(
    policy: Annotated[
        str,
        typer.Option(
            help="A planner (random, spiral, sweep, the IAMSAR patterns expanding-square, sector "
            "and parallel-track, bayes, optimized: the scenario's optimised "
            "search plan, planned once and cached; optimized-per-speed: one such plan per speed "
            "class, flown by the episode's observed class; replan: the optimised plan until a "
            "beacon is heard, then a particle belief replanned on, --scenario pinger; in "
            "--scenario measured-currents a belief moved by the filtered current; "
            "shifted-plan: in a search case with the measured currents, the optimised plan "
            "moved with the drift the AUVs measure), a plan file written by `matsmi plan` "
            "(.json), 'oracle' (privileged intercept bound), 'informed' (privileged: the "
            "measured-currents replan moved by the true current), a trained run directory, "
            "'matsmi-pretrained', 'maddpg-pretrained' or 'mappo-pretrained' (shipped policies "
            "for 1, 2, 3 m/s; in --scenario pinger, mappo-pretrained at 1 and 3 m/s is the one "
            "trained there), or "
            "'all' (the pretrained policies for this speed, every planner and the oracle)."
        ),
    ],
    scenario: ScenarioOpt = "paper",
    sets: SetOpt = None,
    target_speed: SpeedOpt = None,
    tracks: TracksOpt = None,
    case: CaseOpt = None,
    episodes: Annotated[int, typer.Option(help="Episodes of the fixed episode set.", min=1)] = 1000,
    seed: Annotated[
        int,
        typer.Option(help="Seed of the episode set (paired across policies).", min=0, max=MAX_SEED),
    ] = 0,
    num_envs: Annotated[
        int | None,
        typer.Option(help="Environments stepped together (default: min(episodes, 1000)).", min=1),
    ] = None,
    json_path: Annotated[
        Path | None, typer.Option("--json", help="Write the results as JSON.")
    ] = None,
    out: Annotated[
        Path | None,
        typer.Option(
            help="Directory for the Markdown table, detection curves (PNG and JSON), "
            "results.json and episodes.csv (one row per policy and episode; `matsmi report` reads "
            "the directory)."
        ),
    ] = None,
) -> None:
    """Evaluate policies on a fixed, paired episode set: ASSR, AST, 95 % bootstrap intervals."""
    from tqdm import tqdm

    from matsmi.evaluation.evaluate import evaluate, policy_kind, scenario_for
    from matsmi.evaluation.outputs import (
        EVALUATE_FILES,
        evaluate_dir,
        evaluation_table,
        json_document,
        write_evaluate_dir,
    )

    check_episodes("--episodes", episodes)
    if num_envs is not None:
        check_num_envs("--num-envs", num_envs)
    if json_path is not None:
        check_output_file(json_path, "--json")
    folder = evaluate_dir(out).check(whole=True) if out is not None else None
    if out is not None and json_path is not None:
        check_outputs_apart(json_path, "--json", out, "--out")
    if case is not None:
        from matsmi.cases.case_file import load_case
        from matsmi.cases.plan import check_episodes_held_out

        check_episodes_held_out(episodes, load_case(case).ensemble.particles)
    config = resolve(scenario, sets, target_speed, tracks, case)
    specs = _policy_specs(policy, config)
    for spec in specs:  # refuse a missing run or pretrained file before any work starts
        scenario_for(spec, config)
        if policy_kind(spec) == "run":
            typer.echo(f"policy {spec!r}: the trained run in {Path(spec).resolve()}", err=True)
    results = []
    with tqdm(total=episodes * len(specs), desc="episodes", unit="ep") as bar:
        for spec in specs:
            bar.set_postfix_str(spec)
            results.append(
                evaluate(
                    spec,
                    config,
                    episodes=episodes,
                    seed=seed,
                    num_envs=num_envs,
                    on_episode=bar.update,
                )
            )
    table = evaluation_table(results, config)
    typer.echo(table, nl=False)
    if json_path is not None:
        atomic_write_text(json_path, json.dumps(json_document(results, config), indent=2))
        typer.echo(f"wrote {json_path}")
    if folder is not None:
        write_evaluate_dir(folder, results, config, seed=seed, episodes=episodes, table=table)
        typer.echo(f"wrote {out}: " + ", ".join(EVALUATE_FILES))


@app.command("plan")
def plan_cmd(
    out: Annotated[Path, typer.Option(help="Plan file to write (.json).")],
    scenario: ScenarioOpt = "paper",
    sets: SetOpt = None,
    target_speed: SpeedOpt = None,
    tracks: TracksOpt = None,
    case: CaseOpt = None,
    samples: Annotated[
        int,
        typer.Option(
            help="Sampled target futures the plan is optimised on; as many others predict its "
            "POD (the sample size; --tracks is the drift-track CSV, as in every command).",
            min=1,
        ),
    ] = 20_000,
    rounds: Annotated[
        int, typer.Option(help="Coordinate-ascent rounds over the AUVs (the budget).", min=1)
    ] = 2,
    seed: Annotated[
        int,
        typer.Option(
            help="Seed of the samples (their episode ids never meet an evaluation's).",
            min=0,
            max=MAX_SEED,
        ),
    ] = 0,
) -> None:
    """Optimise an open-loop search plan (N routes) against sampled target futures.

    The routes of timed waypoints maximise the probability of detection over target futures
    drawn from the scenario's own generator. Writes JSON (routes in metres, lon/lat GeoJSON for a geographic current field,
    the predicted POD curve); fly it with `matsmi evaluate --policy FILE.json`. The plan is
    kept in the plan cache too ($MATSMI_CACHE_DIR, else ~/.cache/matsmi), so planning the same
    scenario and settings again, or `--policy optimized` with the defaults, reads it."""
    from tqdm import tqdm

    from matsmi.planning.cache import cached_plan
    from matsmi.planning.optimize import OptimizerSettings
    from matsmi.planning.plan_file import FORMAT, save_plan

    if out.suffix != ".json":
        raise ConfigError(f"--out {str(out)!r} is not allowed: the plan file must end in .json")
    check_output_file(out, "--out")
    _check_not_a_users_file(out, "--out", FORMAT, "a matsmi search plan")
    config = resolve(scenario, sets, target_speed, tracks, case)
    settings = OptimizerSettings(rounds=rounds)
    total = settings.ascents * settings.rounds * config.env.num_agents
    with tqdm(total=total, desc="planning", unit="route") as bar:
        plan_file, cached, hit = cached_plan(
            config, samples=samples, seed=seed, settings=settings, on_step=lambda _: bar.update()
        )
    save_plan(plan_file, out)
    p = plan_file.predicted
    typer.echo(
        f"predicted on {samples} validation futures: POD {p['pod']:.1%} "
        f"({p.get('reference', 'spiral')} {p.get('reference_pod', p.get('spiral_pod')):.1%}), "
        f"expected search time {p['expected_search_time']:.1f} steps; "
        f"{p['optimisation_pod']:.1%} on the {samples} it was optimised on; wrote {out}"
        + (f" (planned before: {cached})" if hit else "")
    )


def _check_not_a_users_file(path: Path, what: str, fmt: str, kind: str) -> None:
    """Refuse an existing ``path`` that is not a file of matsmi's format ``fmt``: matsmi
    replaces only files it wrote."""
    if not path.exists():
        return
    head = read_json_head(path)
    if not (isinstance(head, dict) and head.get("format") == fmt):
        raise ConfigError(
            f"{what} {str(path)!r} exists and is not {kind}: matsmi replaces only files it "
            f"wrote; choose another {what} or remove it"
        )


@app.command("render")
def render_cmd(
    policy: Annotated[str, typer.Option(help="A planner, 'oracle', or a trained run directory.")],
    out: Annotated[Path, typer.Option(help="Picture to write: .png (the whole episode) or .gif.")],
    scenario: ScenarioOpt = "paper",
    sets: SetOpt = None,
    target_speed: SpeedOpt = None,
    tracks: TracksOpt = None,
    case: CaseOpt = None,
    seed: Annotated[int, typer.Option(help="Seed of the episode set.", min=0, max=MAX_SEED)] = 0,
    episode: Annotated[
        int, typer.Option(help="Which episode of the set to draw.", min=0, max=MAX_EPISODE_ID)
    ] = 0,
) -> None:
    """Draw one episode like the paper's Figures 5-7: paths, swept areas, target track."""
    from matsmi.evaluation.episode_figure import render_policy_episode
    from matsmi.evaluation.evaluate import scenario_for

    if out.suffix not in (".png", ".gif"):
        raise ConfigError(f"--out {str(out)!r} is not allowed: the file must end in .png or .gif")
    check_output_file(out)
    config = scenario_for(policy, resolve(scenario, sets, target_speed, tracks, case))
    name, outcome = render_policy_episode(policy, config, seed, episode, out)
    typer.echo(f"wrote {out}: {name}, {outcome}")


@app.command("train")
def train_cmd(
    algo: Annotated[
        str,
        typer.Option(
            help="matsmi (coords + map features) or maddpg (coords), MADDPG learners; mappo or "
            "ippo: PPO with a centralised or independent critics (map features)."
        ),
    ],
    run_dir: Annotated[
        Path, typer.Option(help="Run directory: config, metrics.csv, tb/, checkpoints.")
    ],
    target_speed: SpeedOpt = None,
    episodes: Annotated[
        int | None, typer.Option(help="Training episodes (default 10 000, the paper's).", min=1)
    ] = None,
    seed: Annotated[
        int | None,
        typer.Option(help="Seed of everything in the run (default 0).", min=0, max=MAX_SEED),
    ] = None,
    num_envs: Annotated[
        int | None, typer.Option(help="Environments stepped together (default 32).", min=1)
    ] = None,
    resume: Annotated[
        bool, typer.Option(help="Continue the run in --run-dir from its last checkpoint.")
    ] = False,
    device: Annotated[
        str | None, typer.Option(help="Torch device of mappo / ippo: cpu (default) or cuda.")
    ] = None,
    scenario: ScenarioOpt = "paper",
    sets: SetOpt = None,
    tracks: TracksOpt = None,
    case: CaseOpt = None,
    train_sets: Annotated[
        list[str] | None,
        typer.Option(
            "--train-set",
            help="Override a training hyperparameter, key=value (see docs/training.md); repeatable.",
        ),
    ] = None,
) -> None:
    """Train MADDPG or MATSMI (paper Algorithm 1), or MAPPO / IPPO, in a resumable run dir."""
    from matsmi.config import make_train_config
    from matsmi.rl.maddpg import NonFiniteLoss
    from matsmi.rl.train import train

    values: dict[str, Any] = dict(parse_override(s) for s in train_sets or [])
    values["algo"] = algo
    for key, value in (
        ("episodes", episodes),
        ("seed", seed),
        ("num_envs", num_envs),
        ("device", device),
    ):
        if value is not None:
            values[key] = value
    train_cfg = make_train_config(**values)
    config = resolve(scenario, sets, target_speed, tracks, case)
    check_output_dir(run_dir, "--run-dir")
    try:
        trainer = train(train_cfg, config, run_dir, resume=resume)
    except NonFiniteLoss as exc:
        from matsmi.rl.run_dir import has_checkpoint

        kept = (
            f"the last good checkpoint in {str(run_dir)!r} is intact"
            if has_checkpoint(run_dir)
            else f"no checkpoint had been saved yet; {str(run_dir)!r} restarts from episode 0"
        )
        raise ConfigError(f"{exc}; {kept}") from exc
    assr, ast = trainer.rolling()
    # The updates, not the episodes, say how much was learnt: where episodes are short (a
    # warm-started searcher that finds fast), many episodes fill few rollouts.
    typer.echo(
        f"trained {train_cfg.algo} for {trainer.episode} episodes ({trainer.updates} learner "
        f"updates): last-100 ASSR {assr:.1%}, AST {ast:.1f}; run in {run_dir}"
    )


@app.command("plot")
def plot_cmd(
    run_dirs: Annotated[
        list[Path],
        typer.Argument(
            help="Training run directories (several seeds of one setting are shaded together)."
        ),
    ],
    out: Annotated[Path, typer.Option(help="Directory for the figures.")] = Path("out/plots"),
    window: Annotated[int, typer.Option(help="Rolling window in episodes.", min=1)] = 100,
) -> None:
    """Draw the paper's Figure 3 (ASSR, AST, reward vs episodes) and Figure 4 (MATSMI vs MADDPG)."""
    from matsmi.plots import plot_learning_curves

    with plot_dir(out).replace() as staging:
        paths = plot_learning_curves(run_dirs, staging, window)
    for path in paths:
        typer.echo(f"wrote {out / path.name}")


@data_app.command("build-library")
def build_library_cmd(
    source: Annotated[Path, typer.Argument(help="CF trajectory NetCDF or CSV of drift tracks.")],
    output: Annotated[
        Path,
        typer.Option(
            "-o",
            "--output",
            help="Library file to write (.npz); an existing file is replaced only if it is a "
            "matsmi library.",
        ),
    ],
    min_speed_mps: Annotated[
        float, typer.Option(help="Stretches slower than this over 6 h are dropped (strandings).")
    ] = 0.02,
) -> None:
    """Turn drifter tracks into a compact track library for ``--set library=FILE``."""
    from matsmi.ocean.library import build_library

    tracks = build_library(source, output, min_speed_mps=min_speed_mps)
    hours = sum(float(t[-1] - t[0]) for t in tracks.time_s) / 3600.0
    typer.echo(f"wrote {output}: {len(tracks.track_ids)} tracks, {hours:.1f} h of drift")


@app.command("reproduce")
def reproduce_cmd(
    out: Annotated[
        Path, typer.Option(help="Directory for the grid's trials, results and figures.")
    ],
    preset: Annotated[
        str,
        typer.Option(
            help="Grid preset (smoke: a tiny grid in under a minute; paper: the paper's budget; "
            "mappo: MAPPO warm-started from the optimised plan) or a YAML file with the keys of "
            "the shipped presets (matsmi/configs/grids/)."
        ),
    ] = "paper",
    ray_address: Annotated[
        str | None,
        typer.Option(
            help="Run each trial as a Ray task: 'local' (start Ray here), 'auto' (join the running "
            "cluster) or a cluster address. Needs pip install 'matsmi\\[ray]'."
        ),
    ] = None,
    workers: Annotated[
        int | None,
        typer.Option(
            help="Local worker processes (default: all CPUs); with 'local' Ray, its CPUs.", min=1
        ),
    ] = None,
) -> None:
    """Reproduce the paper: train and evaluate a grid of trials; results, Table 1, figures.

    Writes results.csv, table1.md, the figures and a web report. Rerunning the same command skips finished trials and resumes
    interrupted training."""
    from tqdm import tqdm

    from matsmi.extras import check_installed
    from matsmi.reproduce.grid import load_grid
    from matsmi.reproduce.report import write_outputs
    from matsmi.reproduce.runner import run_grid

    check_installed("torch", "matplotlib", "plotly")  # trials, figures, the page: one line first
    grid = load_grid(preset)
    check_output_dir(out)
    slots = workers or os.cpu_count() or 1
    bars: list = []  # the grid's one progress bar, made when the number of trials is known

    def on_update(report, outstanding: int) -> None:
        ended = report.done + len(report.failed)
        if not bars:  # finished trials are the bar's start, so its time estimate is honest
            bars.append(
                tqdm(total=report.total, initial=ended, desc=f"grid {grid.name}", unit="trial")
            )
        bar = bars[0]
        bar.update(ended - bar.n)
        bar.set_postfix_str(
            f"done {report.done}, running {min(slots, outstanding)}, failed {len(report.failed)}"
        )

    try:
        report = run_grid(grid, out, workers=workers, ray_address=ray_address, on_update=on_update)
    finally:
        for bar in bars:
            bar.close()
    for trial, error in report.failed.items():
        typer.echo(f"trial {trial} failed: {error}", err=True)
    written = write_outputs(grid, out)
    if report.done:  # the web report of what finished (partial grids say so on the page)
        from matsmi.webreport import write_report

        written.append(write_report([out], out / "report")[0])
    typer.echo(
        f"grid {grid.name}: {report.done} of {report.total} trials "
        f"finished ({report.skipped} already done, {len(report.finished)} now, "
        f"{len(report.failed)} failed) in {report.seconds:.0f} s; wrote "
        + ", ".join(str(p) for p in written if p.parent == out or p.parent == out / "report")
    )
    if not report.ok:
        raise typer.Exit(1)


@app.command("report")
def report_cmd(
    dirs: Annotated[
        list[Path],
        typer.Argument(
            help="A `matsmi reproduce` output directory, or one or more `matsmi evaluate --out` "
            "directories of one scenario and episode set (one speed each, or several policies)."
        ),
    ],
    out: Annotated[
        Path, typer.Option(help="Folder for the site: index.html, plotly.min.js, report.json.")
    ],
) -> None:
    """Write one self-contained web page of results, with episode replays.

    Table 1 (sortable), detection and learning curves, and episode replays of two methods side
    by side; it opens from the file system, with no server and no network. A search case's
    evaluation (`evaluate --case`) also gets a case page: the target's probability by hour in
    lon/lat, land, each method's routes, POS over time and the replay in lon/lat."""
    from matsmi.webreport import write_report

    paths = write_report(dirs, out, echo=typer.echo)
    sizes = ", ".join(f"{p.name} {p.stat().st_size / 1e6:.2f} MB" for p in paths)
    typer.echo(f"wrote {paths[0]} ({sizes}): open it in a browser")


@app.command("bench")
def bench_cmd(
    quick: Annotated[bool, typer.Option(help="Fewer steps: a fast, rougher measurement.")] = False,
    json_path: Annotated[Path | None, typer.Option("--json", help="Write figures as JSON.")] = None,
    markdown: Annotated[
        Path | None,
        typer.Option(
            help="Write a dated Markdown section to this file, replacing the one of the same title."
        ),
    ] = None,
) -> None:
    """Measure env-steps per second of the batched world and the PettingZoo env."""
    from matsmi.bench import run_benchmarks

    if json_path is not None:
        check_output_file(json_path, "--json")
    if markdown is not None:
        check_output_file(markdown, "--markdown")
    run_benchmarks(quick=quick, json_path=json_path, markdown_path=markdown, echo=typer.echo)


def _print_version(value: bool) -> None:
    if value:
        typer.echo(f"matsmi {__version__}")
        raise typer.Exit()


@app.callback()
def _root(
    version: Annotated[
        bool,
        typer.Option(
            "--version", callback=_print_version, is_eager=True, help="Print the version and exit."
        ),
    ] = False,
) -> None:
    """matsmi: multi-AUV maritime search for moving, invisible objects."""


# Click's exceptions as Typer raises them (Typer >= 0.26 carries its own copy of Click, so
# they are found from the exception Typer exports rather than imported from `click`).
_CLICK_ERROR = next(c for c in typer.BadParameter.__mro__ if c.__name__ == "ClickException")
_USAGE_ERROR = next(c for c in typer.BadParameter.__mro__ if c.__name__ == "UsageError")


def error_line(exc: BaseException) -> str:
    """The one line a user sees for bad input: the message's lines joined, so a library's
    several-line message (a YAML problem mark, a usage box) never spreads over the screen."""
    if isinstance(exc, _USAGE_ERROR):
        command = exc.ctx.command_path if exc.ctx is not None else "matsmi"
        text = f"{exc.format_message()} (see '{command} --help')"
    elif isinstance(exc, _CLICK_ERROR):
        text = exc.format_message()
    else:
        text = str(exc)
    return "error: " + " ".join(line.strip() for line in text.splitlines() if line.strip())


class Terminated(SystemExit):
    """SIGTERM, raised where the process is so that ``finally`` blocks run (a half-built
    output folder is removed, a temporary file deleted) before it exits with 128 + 15."""


def _on_sigterm(signum: int, _frame: Any) -> None:
    raise Terminated(128 + signum)


def main() -> None:
    """Console entry point: run the app, turning bad input into one clear line (exit 2) and
    an interruption into one line too (exit 130 for Ctrl-C, 143 for SIGTERM)."""
    signal.signal(signal.SIGTERM, _on_sigterm)
    try:
        code = app(prog_name="matsmi", standalone_mode=False)
    except (ConfigError, DataError) as exc:
        typer.echo(error_line(exc), err=True)
        sys.exit(2)
    except _CLICK_ERROR as exc:
        if type(exc).__name__ == "NoArgsIsHelpError":
            exc.show()  # `matsmi` alone, or a group without a command: its help
        else:
            typer.echo(error_line(exc), err=True)
        sys.exit(exc.exit_code)
    except (KeyboardInterrupt, typer.Abort):
        code = 130
    except Terminated as exc:
        typer.echo("error: terminated; every file matsmi writes is whole (old or new)", err=True)
        sys.exit(exc.code)
    except typer.Exit as exc:
        sys.exit(exc.exit_code)
    if code == 130:  # Typer turns a Ctrl-C inside a command into exit status 130
        typer.echo("error: interrupted; every file matsmi writes is whole (old or new)", err=True)
    sys.exit(code if isinstance(code, int) else 0)
