"""Regenerate a study's data and check it, file by file, against docs/results/manifest.yaml.

    python -m studies.regenerate --list                  # the studies, their pages and commands
    python -m studies.regenerate STUDY [--check]         # rerun into a scratch folder, compare
    python -m studies.regenerate STUDY --update          # ... and record: manifest + docs/results

Every episode is a function of (scenario, policy, seed, episode id), so a study's files come out
bit for bit the same from the same code. The manifest holds, per study, each command and the
digest and size of every file it writes, one line per file (``path: DIGEST BYTES git`` for a
file git keeps, ``... remade`` for one it ignores; the digest the first 64 bits of the file's
sha256, 16 hex digits; the path under the step's ``under:``, the folder under ``docs/results/``
that holds all its files, written once a step); git keeps only the files a reader reads
(tables, plan files, the figures the pages embed), the rest is ignored and remade by this
command.

A command is written as it is run from the repository root, writing under ``docs/results/``;
here it runs, as written, from a scratch folder that holds its own ``docs/results/`` (and links
to the repository's ``src/``, ``tests/`` and ``studies/``), and a file a command reads from there that no
earlier command of the study made (a plan of another study, say) is copied in from the
repository first. The scratch folder is always ``/tmp/matsmi-regenerate/STUDY``: an evaluation
of a plan file or a tracks CSV records the file's absolute path, so a check must run where the
manifest's files were made. Plans for ``--policy optimized`` are
made afresh in the scratch folder's own plan cache (``MATSMI_CACHE_DIR``) unless ``--cache-dir``
names one, so a check does not read a plan an older version of the code left in a cache.

``--check`` prints one row per file (match, MISMATCH, missing, new) and exits 1 unless every
file of every command it ran matches. Steps that need a training run (``needs`` in the
manifest) are listed and skipped: their files keep the hash they were made with, marked
``regenerated: false`` with the reason; ``--train`` reruns them too (in the scratch folder's
``runs/``: hours, see ``--list``).
"""

from __future__ import annotations

import argparse
import hashlib
import os
import posixpath
import shlex
import shutil
import subprocess
import sys
from dataclasses import dataclass, field
from datetime import UTC, datetime
from pathlib import Path

import yaml

from matsmi.config import load_scenario
from matsmi.files import atomic_write_text, read_yaml

ROOT = Path(__file__).resolve().parents[1]
RESULTS = "docs/results/"
MANIFEST = ROOT / "docs" / "results" / "manifest.yaml"
FORMAT = "matsmi-results-manifest/5"
PAPER_GRID_FILES = ("table1.md", "results.csv", "grid.yaml", "timings.csv", "figures")
"""What docs/results/paper/ keeps of the paper grid's output folder (its trials stay in runs/)."""
WORK = Path("/tmp/matsmi-regenerate")  # fixed: matsmi writes the absolute paths of its inputs
SKIPPED = {"matsmi-output.json", ".drawn-from"}
"""Output folders' markers, not data: ``evaluate``'s carries the time it was made, the grid's
figure stamp (:data:`matsmi.reproduce.report.FIGURES_STAMP`) what they were drawn from."""


@dataclass(frozen=True)
class Step:
    """One command and the paths (files or folders, under docs/results/) it writes."""

    command: str
    outputs: tuple[str, ...]
    needs: str | None = None  # why this step is not rerun here (a training run, hours), or None


@dataclass(frozen=True)
class Study:
    page: str
    about: str
    steps: tuple[Step, ...] = field(default_factory=tuple)


def _speeds(template: str, outputs: tuple[str, ...], needs: str | None = None, **more) -> list:
    """The step for each target speed V (and each value of any other placeholder)."""
    steps = []
    for v in (1, 2, 3):
        fill = {"V": v, **{k: val for k, val in more.items()}}
        steps.append(Step(template.format(**fill), tuple(o.format(**fill) for o in outputs), needs))
    return steps


def _evaluate(policy: str, out: str, *extra: str, episodes: int = 1000, json: bool = False) -> Step:
    where = f"--json {out}" if json else f"--out {out}"
    tail = " ".join(extra)
    command = f"matsmi evaluate --policy {policy} {tail} --episodes {episodes} --seed 0 {where}"
    return Step(" ".join(command.split()), (out,))


TRAINING = "matsmi train runs (minutes to an hour each)"
LONG_CLONE = "--train-set warm_rounds=6 --train-set warm_epochs=20"
"""A warm start's clone run longer: 6 DAgger rounds of 20 epochs (4 of 5 by default)."""


def _on_seed_7(world: str, policy: str, out: str) -> Step:
    """``policy`` evaluated in the world the options ``world`` pose, on the 1 000 episodes of
    seed 7 (the learned runs' episodes)."""
    return Step(
        f"matsmi evaluate {world} --policy {policy} --episodes 1000 --seed 7 --out {out}", (out,)
    )


def _learned(world: str, seed: int, run: str, out: str, flags: str, episodes: int = 50000) -> Step:
    """A MAPPO run of training seed ``seed`` in the world the options ``world`` pose, with the
    training options ``flags``, then its evaluation on the 1 000 episodes of seed 7."""
    return Step(
        f"matsmi train --algo mappo {world} --num-envs 1024 --episodes {episodes} --seed {seed} "
        f"--run-dir {run} {flags} && matsmi evaluate --policy {run} {world} --episodes 1000 "
        f"--seed 7 --out {out}",
        (out,),
        TRAINING,
    )


PLANS = "docs/results/plans"
CASES = ("piw-new-jersey", "liferaft-norway")


def _studies() -> dict[str, Study]:
    planners = [
        _evaluate("all", f"{RESULTS}plans-{v}mps", f"--target-speed {v}") for v in (1, 2, 3)
    ]
    plans = [
        Step(
            f"matsmi plan --target-speed {v} --out {PLANS}/plan-{v}mps.json",
            (f"{PLANS}/plan-{v}mps.json",),
        )
        for v in (1, 2, 3)
    ]
    plans += [
        _evaluate(
            f"{PLANS}/plan-{v}mps.json",
            f"{PLANS}/plan-file-{v}mps.json",
            f"--target-speed {v}",
            json=True,
        )
        for v in (1, 2, 3)
    ]
    plans += [
        _evaluate(p, f"{RESULTS}plans20k-{v}mps-{p}", f"--target-speed {v}", episodes=20000)
        for v in (1, 2, 3)
        for p in ("spiral", "optimized")
    ]
    plans.append(
        Step(
            "python -m studies.plan_results figures "
            + " ".join(f"{PLANS}/plan-{v}mps.json" for v in (1, 2, 3))
            + " --evals "
            + " ".join(f"{RESULTS}plans-{v}mps" for v in (1, 2, 3))
            + f" --out {RESULTS}plans",
            (f"{PLANS}/plan_routes.png", f"{PLANS}/plan_pod_curves.png"),
        )
    )
    field_nc = "src/matsmi/data/maracoos_hfradar_currents_2022-02-21T1200.nc"
    tracks = f"{PLANS}/advected-maracoos.csv"
    transfer = [
        Step(
            f"matsmi plan --target-speed 1 --set drift=synthetic --out {PLANS}/plan-synthetic-1mps.json",
            (f"{PLANS}/plan-synthetic-1mps.json",),
        ),
        Step(
            f"matsmi plan --target-speed 1 --set drift=field --set field_path={field_nc} "
            f"--out {PLANS}/plan-field-1mps.json",
            (f"{PLANS}/plan-field-1mps.json",),
        ),
        Step(f"python -m studies.advected_tracks {field_nc} --out {tracks}", (tracks,)),
        Step(
            f"matsmi plan --target-speed 1 --tracks {tracks} --out {PLANS}/plan-advected-1mps.json",
            (f"{PLANS}/plan-advected-1mps.json",),
        ),
    ]
    drifts = {
        "synthetic": "--set drift=synthetic",
        "field": f"--set drift=field --set field_path={field_nc}",
        "advected": f"--tracks {tracks}",
    }
    for name, flags in drifts.items():
        for policy, label in (
            ("spiral", "spiral"),
            (f"{PLANS}/plan-1mps.json", "plan-1mps"),
            (f"{PLANS}/plan-{name}-1mps.json", f"plan-{name}-1mps"),
        ):
            transfer.append(
                _evaluate(
                    policy,
                    f"{PLANS}/transfer-{name}-{label}.json",
                    "--target-speed 1",
                    flags,
                    json=True,
                )
            )
    v = f"{RESULTS}varying"
    varying = [
        Step(
            f"matsmi plan --scenario varying --out {v}/plan-mixture.json",
            (f"{v}/plan-mixture.json",),
        ),
        _evaluate("all", f"{v}/all-1000", "--scenario varying"),
    ]
    for policy, label in (
        ("spiral", "spiral"),
        ("optimized", "optimized"),
        ("optimized-per-speed", "optimized-per-speed"),
        (f"{PLANS}/plan-2mps.json", "plan-2mps"),
    ):
        varying.append(_evaluate(policy, f"{v}/e10k-{label}", "--scenario varying", episodes=10000))
    for policy in ("spiral", "optimized", "optimized-per-speed"):
        varying.append(
            _evaluate(
                policy,
                f"{v}/e10k-no-spread-{policy}",
                "--scenario varying --set start_spread_m=0",
                episodes=10000,
            )
        )
    for at in (1, 2, 3):
        for made in (1, 2, 3):
            varying.append(
                _evaluate(
                    f"{PLANS}/plan-{made}mps.json",
                    f"{v}/cross/cross-{at}-{made}.json",
                    f"--target-speed {at}",
                    json=True,
                )
            )
    for made in (1, 3):
        varying.append(
            _evaluate(
                f"{PLANS}/plan-{made}mps.json",
                f"{v}/cross/e10k-at-3-plan-{made}.json",
                "--target-speed 3",
                episodes=10000,
                json=True,
            )
        )
    mappo_flags = (
        "--set reward=belief --set observe_step_fraction=true --train-set hidden=128 "
        "--train-set init_action_std=0.2 --train-set warm_start=optimized "
        "--train-set eval_every=10000 --train-set checkpoint_every=2000"
    )
    for s in (0, 1, 2):
        varying.append(
            Step(
                f"matsmi train --algo mappo --scenario varying --num-envs 1024 --episodes 50000 --seed {s} "
                f"--run-dir runs/mappo-varying-s{s} {mappo_flags} && matsmi evaluate --policy "
                f"runs/mappo-varying-s{s} --scenario varying --episodes 10000 --seed 0 --out {v}/e10k-mappo-varying-s{s}",
                (f"{v}/e10k-mappo-varying-s{s}",),
                TRAINING,
            )
        )
    for variant, change in (
        ("long-clone", LONG_CLONE),
        ("start", "--set observe_start=true --train-set warm_epochs=10"),
    ):
        varying.append(
            Step(
                f"matsmi train ... {change} --seed 0 --run-dir runs/mappo-varying-{variant}-s0 (the recipe above, one change) "
                f"&& matsmi evaluate --policy runs/mappo-varying-{variant}-s0 --scenario varying --episodes 10000 "
                f"--seed 0 --out {v}/e10k-mappo-varying-{variant}-s0",
                (f"{v}/e10k-mappo-varying-{variant}-s0",),
                TRAINING,
            )
        )
    mappo = []
    for speed in (1, 2, 3):
        for s in (0, 1, 2):
            mappo.append(
                Step(
                    f"matsmi train --algo mappo --target-speed {speed} --num-envs 1024 --episodes 50000 --seed {s} "
                    f"--run-dir runs/mappo-warm-{speed}-s{s} {mappo_flags} && matsmi evaluate --policy "
                    f"runs/mappo-warm-{speed}-s{s} --target-speed {speed} --episodes 1000 --seed 0 "
                    f"--out {RESULTS}mappo-warm-{speed}mps-s{s}",
                    (f"{RESULTS}mappo-warm-{speed}mps-s{s}",),
                    TRAINING,
                )
            )
    ablations = {
        "bc-only": "--episodes 2000",
        "no-warm": "--train-set warm_start=none",
        "no-step-fraction": "--train-set warm_start=none --set observe_step_fraction=false",
        "warm-spiral": "--train-set warm_start=spiral",
        "paper-reward": "--set reward=paper",
        "gamma-0.95": "--train-set ppo_gamma=0.95",
        "ippo": "--algo ippo",
        "ippo-s1": "--algo ippo --seed 1",
        "ippo-s2": "--algo ippo --seed 2",
        "envs-256": "--num-envs 256",
        "belief-obs": "--set observe_belief=true",
        "long-finetune-std0.3": "--episodes 300000 --train-set init_action_std=0.3",
    }
    for name, change in ablations.items():
        mappo.append(
            Step(
                f"matsmi train (the 1 m/s seed-0 recipe above with {change}) --run-dir runs/abl-{name} "
                f"&& matsmi evaluate --policy runs/abl-{name} --target-speed 1 --episodes 1000 --seed 0 "
                f"--out {RESULTS}mappo-ablations/{name}",
                (f"{RESULTS}mappo-ablations/{name}",),
                TRAINING,
            )
        )
    mappo.append(
        Step(
            "python -m studies.learning_curves runs/mappo-warm-1-s0 runs/abl-no-warm runs/matsmi-1 runs/maddpg-1 "
            '--labels "MAPPO, warm start from optimized" "MAPPO, no warm start" "MATSMI (paper recipe)" '
            f'"MADDPG (paper recipe)" --out {RESULTS}learning_curves_1mps.png',
            (f"{RESULTS}learning_curves_1mps.png",),
            "four training runs (runs/...), and wall-clock times of this machine",
        )
    )
    paper = [
        Step(
            "matsmi reproduce --preset paper --out runs/paper --workers 2 && cp -r "
            + " ".join(f"runs/paper/{f}" for f in PAPER_GRID_FILES)
            + f" {RESULTS}paper/",
            (f"{RESULTS}paper",),
            "18 training runs of 10 000 episodes (32 min with 2 workers here); timings.csv is wall-clock",
        )
    ]
    cases = []
    for case in CASES:
        cases.append(_evaluate("all", f"{RESULTS}cases/{case}", f"--case {case}"))
        cases.append(
            Step(
                f"python -m studies.case_results {case} {RESULTS}cases/{case}",
                tuple(
                    f"{RESULTS}cases/{case}{tail}"
                    for tail in ("-summary.md", "-summary.json", ".png")
                ),
            )
        )
    info = f"{RESULTS}information"
    information = {
        world: Study(
            "docs/results/information.md",
            f"the {world} world: the open-loop plan, the closed-loop searcher and the bounds, "
            "1 000 paired episodes of seed 7 at 1, 2, 3 m/s" + (", ablations" if extra else ""),
            (
                Step(
                    f"python -m studies.information --worlds {world} --episodes 1000 --seed 7"
                    f"{extra} --out {info}/{world}.json",
                    (f"{info}/{world}.json",),
                ),
            ),
        )
        for world, extra in (("pinger", " --ablations"), ("measured-currents", ""))
    }
    information_cases = Study(
        "docs/results/information.md",
        "the pinger's rows in the shipped search cases, 1 000 paired episodes of seed 7",
        (
            Step(
                "python -m studies.information --cases liferaft-norway piw-new-jersey "
                f"--episodes 1000 --seed 7 --out {info}/cases-pinger.json",
                (f"{info}/cases-pinger.json",),
            ),
        ),
    )
    information_cases_currents = Study(
        "docs/results/information.md",
        "the measured currents in the shipped search cases, the error from the loss and from "
        "the search start: the plan, replan, the shifted plan and their informed bounds, "
        "1 000 paired episodes of seed 7",
        (
            Step(
                "python -m studies.information --cases liferaft-norway piw-new-jersey "
                "--case-world measured-currents --episodes 1000 --seed 7 "
                f"--out {info}/cases-currents.json",
                (f"{info}/cases-currents.json",),
            ),
        ),
    )
    information_currents_ablations = Study(
        "docs/results/information.md",
        "what each part of the measured currents is worth at 2 m/s: the measurement noise, the "
        "error's correlation length and its decorrelation time, 1 000 paired episodes of seed 7",
        (
            Step(
                "python -m studies.information --worlds measured-currents --speeds 2 "
                f"--episodes 1000 --seed 7 --ablations --out {info}/measured-currents-ablations.json",
                (f"{info}/measured-currents-ablations.json",),
            ),
        ),
    )
    learned = []
    for speed in (1, 3):
        for policy in ("optimized", "replan"):
            world = f"--scenario pinger --target-speed {speed}"
            learned.append(_on_seed_7(world, policy, f"{info}/pinger-{speed}mps-{policy}"))
    pinger_recipe = (
        "--set reward=belief --set observe_step_fraction=true --set observe_belief=true "
        "--train-set hidden=128 --train-set init_action_std=0.2 "
    )
    pinger_flags = f"{pinger_recipe}--train-set eval_every=10000 --train-set checkpoint_every=2000"
    for tag, teacher, flags, speeds in (
        ("replan", "replan", pinger_flags, (1, 3)),
        ("opt", "optimized", pinger_flags, (1,)),
        ("sectors", "replan", f"{pinger_flags} --set observe_belief_sectors=true", (3,)),
    ):
        for speed in speeds:
            for s in (0, 1, 2):
                run, out = (
                    f"runs/mappo-pinger-{tag}-{speed}-s{s}",
                    f"{info}/mappo-pinger-{tag}-{speed}mps-s{s}",
                )
                world = f"--scenario pinger --target-speed {speed}"
                learned.append(
                    _learned(world, s, run, out, f"{flags} --train-set warm_start={teacher}")
                )
    shipped = [
        _on_seed_7("--scenario pinger --target-speed 2", policy, f"{info}/pinger-2mps-{policy}")
        for policy in ("optimized", "replan")
    ]
    sectors = "--set observe_belief_sectors=true --train-set warm_start=replan"
    recipes = {  # at 3 m/s the shipped file is information-learned's sectors run of seed 0
        1: f"{pinger_flags} --train-set warm_start=replan {LONG_CLONE}",
        2: f"{pinger_flags} {sectors}",
    }

    def shipped_run(speed: int, seed: int) -> Step:
        run, out = (
            f"mappo-pinger-shipped-{speed}-s{seed}",
            f"mappo-pinger-shipped-{speed}mps-s{seed}",
        )
        world = f"--scenario pinger --target-speed {speed}"
        return _learned(world, seed, f"runs/{run}", f"{info}/{out}", recipes[speed])

    shipped += [shipped_run(speed, 0) for speed in recipes]
    shipped_seeds = tuple(shipped_run(1, s) for s in (1, 2))
    long_run, long_out = (
        "runs/mappo-pinger-sectors-long-3-s0",
        f"{info}/mappo-pinger-sectors-long-3mps-s0",
    )
    long_flags = f"{pinger_recipe}--train-set eval_every=50000 --train-set checkpoint_every=10000"
    learned.append(  # the sectors run of seed 0 eight times as long: does more PPO help?
        _learned(
            "--scenario pinger --target-speed 3",
            0,
            long_run,
            long_out,
            f"{long_flags} {sectors}",
            episodes=400000,
        )
    )

    preset = load_scenario("pinger").env  # its beacon, in each case's world
    beacon = (
        f"--set pinger_range_m={preset.pinger_range_m:g} "
        f"--set pinger_bearing_noise_deg={preset.pinger_bearing_noise_deg:g}"
    )
    cases_learned = []  # the sectors recipe trained in each case's pinger world, seed 0
    for case in CASES:
        world = f"--case {case} {beacon}"
        for policy in ("optimized", "replan"):
            out = f"{info}/case-pinger-{case}-{policy}"
            cases_learned.append(_on_seed_7(world, policy, out))
        run, out = f"runs/mappo-case-pinger-{case}-s0", f"{info}/mappo-case-pinger-{case}-s0"
        cases_learned.append(_learned(world, 0, run, out, f"{pinger_flags} {sectors}"))

    def currents_planner(policy: str, speed: int = 2) -> Step:
        """``policy`` (a planner) in the measured-currents world, on seed 7."""
        world = f"--scenario measured-currents --target-speed {speed}"
        return _on_seed_7(world, policy, f"{info}/currents-{speed}mps-{policy}")

    currents = [currents_planner(policy) for policy in ("optimized", "replan")]

    def currents_run(s: int, tag: str, extra: str = "", speed: int = 2) -> Step:
        """MAPPO of training seed ``s`` in the measured-currents world at ``speed`` m/s, then
        its evaluation on seed 7."""
        run = f"runs/mappo-currents-{tag}-{speed}-s{s}"
        out = f"{info}/mappo-currents-{tag}-{speed}mps-s{s}"
        if tag == "moving":
            out = f"{info}/mappo-currents-{speed}mps-s{s}"
        world = f"--scenario measured-currents --target-speed {speed}"
        return _learned(world, s, run, out, f"{pinger_flags} {sectors}{extra}")

    currents += [currents_run(s, "moving") for s in (0, 1, 2)]
    heading_flag = " --train-set heading_actions=true"
    heading = [currents_run(s, "heading", heading_flag) for s in (0, 1, 2)]
    speeds = [
        step
        for speed in (1, 3)
        for step in (
            currents_planner("optimized", speed),
            currents_planner("replan", speed),
            currents_run(0, "heading", heading_flag, speed),
        )
    ]
    return {
        "information-currents-heading": Study(
            "docs/results/information.md",
            "the same MAPPO with heading_actions (a heading flown at full speed): 3 seeds, "
            "1 000 paired episodes of seed 7 at 2 m/s (the plan and replan rows are "
            "information-currents-learned's)",
            tuple(heading),
        ),
        "information-currents-speeds": Study(
            "docs/results/information.md",
            "the heading MAPPO at 1 and 3 m/s (training seed 0; the 3 m/s one shipped), with the "
            "plan and replan on the same 1 000 paired episodes of seed 7",
            tuple(speeds),
        ),
        "information-currents-learned": Study(
            "docs/results/information.md",
            "MAPPO in the measured-currents world warm-started from replan, observing the "
            "belief the measurements move (and its sectors): 3 seeds, 1 000 paired episodes "
            "of seed 7 at 2 m/s",
            tuple(currents),
        ),
        "information-learned": Study(
            "docs/results/information.md",
            "MAPPO in the pinger world warm-started from replan (and from the plan), observing "
            "the belief weighed by the pings (and its sectors): 3 seeds, 1 000 paired episodes "
            "of seed 7",
            tuple(learned),
        ),
        "information-pinger": information["pinger"],
        "information-pinger-shipped": Study(
            "docs/results/information.md",
            "the shipped pinger MAPPO at 1 and 2 m/s: training seed 0 cloned from today's replan "
            "(at 1 m/s a longer clone, at 2 m/s the sectors recipe), with the plan and replan at 2 m/s on the same 1 000 "
            "paired episodes of seed 7 (at 1 m/s: information-learned's)",
            tuple(shipped),
        ),
        "information-pinger-shipped-seeds": Study(
            "docs/results/information.md",
            "the shipped 1 m/s pinger recipe with training seeds 1 and 2, on the same 1 000 paired "
            "episodes of seed 7 (seed 0: information-pinger-shipped)",
            shipped_seeds,
        ),
        "information-cases-learned": Study(
            "docs/results/information.md",
            "MAPPO in the pinger world of each shipped search case, warm-started from replan "
            "(the sectors recipe, training seed 0), with the plan and replan on 1 000 held-out "
            "particles of seed 7",
            tuple(cases_learned),
        ),
        "information-currents": information["measured-currents"],
        "information-currents-ablations": information_currents_ablations,
        "information-cases": information_cases,
        "information-cases-currents": information_cases_currents,
        "cases": Study(
            "docs/results/cases.md",
            "the shipped search cases: IAMSAR patterns, optimized, the oracle and the coverage "
            "bound on 1 000 held-out particles",
            tuple(cases),
        ),
        "planners": Study(
            "docs/results/planners.md",
            "every planner, the shipped learned policies and the oracle, 1 000 paired episodes at 1, 2, 3 m/s",
            tuple(planners),
        ),
        "bayes-vs-spiral": Study(
            "docs/results/planners.md",
            "success by the target's start distance to D's edge: where bayes loses to the spiral",
            (
                Step(
                    f"python -m studies.bayes_vs_spiral --episodes 500 --out {RESULTS}bayes-vs-spiral/bayes_vs_spiral.json",
                    (f"{RESULTS}bayes-vs-spiral/bayes_vs_spiral.json",),
                ),
            ),
        ),
        "calibration": Study(
            "docs/results/calibration.md",
            "which unstated quantities move our spiral toward the paper's spiral column",
            (
                Step(
                    f"python -m studies.calibrate_spiral --episodes 1000 --out {RESULTS}calibration/calibration.json",
                    (f"{RESULTS}calibration/calibration.json",),
                ),
            ),
        ),
        "paper-table1": Study(
            "docs/results/paper-table1.md",
            "the paper's Table 1 in our world: MATSMI and MADDPG over 3 training seeds, and the planners",
            tuple(paper),
        ),
        "plans": Study(
            "docs/results/plans.md",
            "optimised open-loop search plans against the spiral, on 1 000 and 20 000 paired episodes",
            tuple(plans),
        ),
        "transfer": Study(
            "docs/results/plans.md",
            "a plan made for one drift model flown in another (synthetic tide, a real current field)",
            tuple(transfer),
        ),
        "mappo": Study(
            "docs/results/mappo.md",
            "MAPPO warm-started from the optimised plan: 3 seeds at 1, 2, 3 m/s, ablations, learning curves",
            tuple(mappo),
        ),
        "varying": Study(
            "docs/results/varying.md",
            "a world whose speed class and AUV starts vary per episode: one plan, a plan per class, MAPPO",
            tuple(varying),
        ),
    }


STUDIES = _studies()


DIGEST_HEX = 16
"""Hex digits of a file's sha256 the manifest keeps: 64 bits. The manifest tells a
regenerated file from its recorded version, not from a forgery: the chance that a changed file
of the few hundred keeps its 64 bits is below 1e-16, at a quarter of the digest's size."""


def digest(path: Path) -> str:
    """The first :data:`DIGEST_HEX` hex digits of the sha256 of the file at ``path``."""
    h = hashlib.sha256()
    with path.open("rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()[:DIGEST_HEX]


def output_files(root: Path, outputs: tuple[str, ...]) -> dict[str, Path]:
    """docs/results/... name -> file under ``root``, for every file the outputs hold."""
    files = {}
    for out in outputs:
        path = root / out[len(RESULTS) :]
        if path.is_dir():
            for f in sorted(path.rglob("*")):
                if f.is_file() and f.name not in SKIPPED:
                    files[RESULTS + str(f.relative_to(root))] = f
        elif path.is_file():
            files[out] = path
    return files


def _parts(command: str) -> list[list[str]]:
    """The command's parts, split at ``&&``."""
    parts: list[list[str]] = [[]]
    for arg in shlex.split(command):
        if arg == "&&":
            parts.append([])
        else:
            parts[-1].append(arg)
    return parts


def _inputs(command: str) -> list[str]:
    return [a for a in shlex.split(command) if a.startswith(RESULTS)]


def run_study(
    name: str, scratch: Path, cache_dir: Path | None, log=print, train: bool = False
) -> dict[int, dict[str, Path]]:
    """Run the study's steps (those that need no training, unless ``train``) in ``scratch`` as
    they are written,
    from ``scratch`` (which holds ``docs/results/`` and links to the repository's ``src/`` (the
    shipped current fields), ``tests/`` and ``studies/``); step index -> the files each wrote."""
    study = STUDIES[name]
    if scratch.exists():
        shutil.rmtree(scratch)
    results = scratch / RESULTS
    results.mkdir(parents=True)
    for linked in ("src", "tests", "studies"):
        (scratch / linked).symlink_to(ROOT / linked, target_is_directory=True)
    env = dict(os.environ)
    env["MATSMI_CACHE_DIR"] = str(cache_dir if cache_dir is not None else scratch / ".plan-cache")
    made: set[str] = set()
    produced: dict[int, dict[str, Path]] = {}
    for i, step in enumerate(study.steps):
        if step.needs and not train:
            continue
        for arg in _inputs(step.command):
            if arg in made or arg in step.outputs or any(arg.startswith(o + "/") for o in made):
                continue
            source = ROOT / arg
            target = scratch / arg
            if source.is_file():  # read by the command, made by another study: copy it in
                target.parent.mkdir(parents=True, exist_ok=True)
                shutil.copy2(source, target)
            elif source.is_dir() and not target.exists():
                shutil.copytree(source, target)
        for out in step.outputs:
            (scratch / out).parent.mkdir(parents=True, exist_ok=True)
        log(f"$ {step.command}")
        for part in _parts(step.command):
            if part[0] == "matsmi":
                part = [_matsmi(), *part[1:]]
            elif part[0] == "python":
                part = [sys.executable, *part[1:]]
            done = subprocess.run(
                part,
                cwd=scratch,
                env=env,
                stdout=subprocess.PIPE,
                stderr=subprocess.STDOUT,
                text=True,
            )
            if done.returncode != 0:
                tail = "\n".join(done.stdout.splitlines()[-15:])
                raise SystemExit(
                    f"regenerate: {' '.join(part)} failed ({done.returncode}):\n{tail}"
                )
        produced[i] = output_files(results, step.outputs)
        made.update(step.outputs)
    return produced


def _matsmi() -> str:
    """The ``matsmi`` script beside this Python (a venv's), else the one on PATH."""
    beside = Path(sys.executable).parent / "matsmi"
    return str(beside) if beside.exists() else "matsmi"


def read_manifest(path: Path = MANIFEST) -> dict:
    if not path.exists():
        return {"format": FORMAT, "studies": {}}
    doc = read_yaml(path)
    if not isinstance(doc, dict) or doc.get("format") != FORMAT:
        raise SystemExit(f"regenerate: {path} is not a {FORMAT} file")
    return doc


def file_entry(digest_hex: str, size: int, in_git: bool) -> str:
    """A file's line in the manifest: its :func:`digest`, its size in bytes, whether git
    keeps it."""
    return f"{digest_hex} {size} {'git' if in_git else 'remade'}"


def recorded_digest(entry: str) -> str:
    """The digest of a manifest file line (:func:`file_entry`)."""
    return str(entry).split()[0]


def recorded_files(step_entry: dict) -> dict[str, str]:
    """A manifest step's file lines by their full ``docs/results/...`` names (the manifest
    keeps them relative to the step's ``under``, a folder under ``docs/results/``)."""
    under = step_entry.get("under", "")
    return {
        posixpath.join(RESULTS, under, name): line
        for name, line in step_entry.get("files", {}).items()
    }


def check(name: str, produced: dict[int, dict[str, Path]], manifest: dict, log=print) -> bool:
    """Print one row per file, manifest against regenerated; True if all match."""
    entries = manifest["studies"].get(name, {}).get("steps", [])
    by_command = {e["command"]: e for e in entries}
    rows, ok = [], True
    for i, step in enumerate(STUDIES[name].steps):
        if i not in produced:
            continue
        recorded = recorded_files(by_command.get(step.command, {}))
        for path, f in produced[i].items():
            got = digest(f)
            want = recorded_digest(recorded[path]) if path in recorded else None
            state = "new" if want is None else ("match" if want == got else "MISMATCH")
            ok &= state == "match"
            rows.append((state, path, (want or "-")[:12], got[:12]))
        for path in recorded:
            if path not in produced[i]:
                ok = False
                rows.append(("missing", path, recorded_digest(recorded[path])[:12], "-"))
    log(f"| {name}: file | manifest | regenerated | state |")
    log("| --- | --- | --- | --- |")
    for state, path, want, got in rows:
        log(f"| {path} | {want} | {got} | {state} |")
    skipped = [s for i, s in enumerate(STUDIES[name].steps) if s.needs and i not in produced]
    matched = sum(r[0] == "match" for r in rows)
    log(
        f"{matched} of {len(rows)} files match; {len(skipped)} steps not rerun (they need {skipped[0].needs})"
        if skipped
        else f"{matched} of {len(rows)} files match"
    )
    return ok


def _git(*args: str) -> str:
    done = subprocess.run(
        ["git", *args], cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True
    )
    return done.stdout.strip()


def _ignored(paths: list[str]) -> set[str]:
    if not paths:
        return set()
    done = subprocess.run(
        ["git", "check-ignore", "--no-index", "--stdin"],
        cwd=ROOT,
        input="\n".join(paths),
        stdout=subprocess.PIPE,
        text=True,
    )
    return set(done.stdout.split())


def _file_entries(files: dict[str, Path]) -> dict:
    """A step's ``under`` (the folder under docs/results/ that holds all its files, when there
    is one) and its ``files`` lines relative to it (:func:`recorded_files` reads them)."""
    ignored = _ignored(list(files))
    names = [p.removeprefix(RESULTS) for p in files]
    under = posixpath.dirname(posixpath.commonprefix(names))
    lines = {
        posixpath.relpath(p.removeprefix(RESULTS), under or "."): file_entry(
            digest(f), f.stat().st_size, p not in ignored
        )
        for p, f in sorted(files.items())
    }
    return ({"under": under} if under else {}) | {"files": lines}


def update(
    name: str,
    produced: dict[int, dict[str, Path]],
    manifest: dict,
    path: Path = MANIFEST,
    results: Path = ROOT / RESULTS,
    not_rerun: str = "not rerun",
) -> None:
    """Record the regenerated files (and the files of steps not rerun, as they are on disk) in the
    manifest, and copy the regenerated files into ``results`` (docs/results/)."""
    study = STUDIES[name]
    old = {e["command"]: e for e in manifest["studies"].get(name, {}).get("steps", [])}
    steps = []
    for i, step in enumerate(study.steps):
        entry: dict = {"command": step.command}  # rerun, unless marked regenerated: false
        if i in produced:
            for p, f in produced[i].items():
                target = results / p[len(RESULTS) :]
                target.parent.mkdir(parents=True, exist_ok=True)
                shutil.copy2(f, target)
            entry |= _file_entries(produced[i])
        elif step.command in old and old[step.command].get("files"):
            entry = dict(old[step.command])
        else:
            why = f"needs {step.needs}" if step.needs else not_rerun
            entry["regenerated"] = False
            entry["why_not"] = why  # the hashes are those of the files as committed
            entry |= _file_entries(output_files(results, step.outputs))
        steps.append(entry)
    commit = _git("rev-parse", "--short", "HEAD")
    manifest = read_manifest(path)  # afresh: another study may have been recorded meanwhile
    manifest["studies"][name] = {  # its page and what it is: STUDIES (--list)
        # regenerated_at where commands were rerun; recorded_at where the files were only hashed
        ("regenerated_at" if produced else "recorded_at"): {
            "commit": commit,
            "date": datetime.now(UTC).strftime("%Y-%m-%d"),
            "command": f"python -m studies.regenerate {name} "
            + ("--update" if produced else "--record-as-is ... (nothing rerun)")
            + (" --train" if any(study.steps[i].needs for i in produced) else ""),
        },
        "steps": steps,
    }
    manifest["studies"] = dict(sorted(manifest["studies"].items()))
    atomic_write_text(path, yaml.safe_dump(manifest, sort_keys=False, width=200))


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("study", nargs="?", choices=sorted(STUDIES))
    parser.add_argument(
        "--check", action="store_true", help="compare with the manifest (the default)"
    )
    parser.add_argument(
        "--update",
        action="store_true",
        help="record the new hashes and copy the files into docs/results",
    )
    parser.add_argument("--list", action="store_true", help="list the studies and their commands")
    parser.add_argument(
        "--record-as-is",
        metavar="REASON",
        help="rerun nothing: record the files now in docs/results as not regenerated, for REASON",
    )
    parser.add_argument(
        "--train",
        action="store_true",
        help="rerun the steps that need training runs too (hours: see --list); their runs are "
        "made in the scratch folder's runs/",
    )
    parser.add_argument(
        "--scratch",
        type=Path,
        help="folder to regenerate in (default /tmp/matsmi-regenerate/STUDY: files that name their input files carry its path)",
    )
    parser.add_argument(
        "--cache-dir",
        type=Path,
        help="plan cache to use (default: a fresh one in the scratch folder)",
    )
    args = parser.parse_args(argv)
    if args.list or args.study is None:
        for name, study in STUDIES.items():
            print(f"{name} ({study.page}): {study.about}")
            for step in study.steps:
                print(f"    {'[needs training] ' if step.needs else ''}{step.command}")
        return 0
    manifest = read_manifest()
    if args.record_as_is:
        update(args.study, {}, manifest, not_rerun=args.record_as_is)
        print(f"recorded {args.study} as it is in {MANIFEST.relative_to(ROOT)}")
        return 0
    scratch = args.scratch or WORK / args.study
    produced = run_study(args.study, scratch, args.cache_dir, train=args.train)
    if args.update:
        update(args.study, produced, manifest)
        print(f"recorded {args.study} in {MANIFEST.relative_to(ROOT)}")
        return 0
    return 0 if check(args.study, produced, manifest) else 1


if __name__ == "__main__":
    sys.exit(main())
