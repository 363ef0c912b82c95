"""Learned searchers against the planners over training seeds (docs/results.md, "A learned
searcher from the optimised plan").

    python -m studies.learned_results BASELINE_DIR RUN_EVAL_DIR... [--against spiral optimized]

``BASELINE_DIR`` is a ``matsmi evaluate --policy all --out DIR`` directory of one target speed
(its ``episodes.csv`` has every planner; ``--against`` also takes an evaluation directory of
one policy, e.g. the run an ablation is compared with); each ``RUN_EVAL_DIR`` the ``matsmi evaluate --out``
directory of one training seed's run, on the same episode set. Printed per seed: the ASSR and
the paired difference to each baseline (mean of found - found over the same episodes, 95 %
bootstrap interval); then over seeds: the mean and a 95 % t-interval of the per-seed ASSRs and
differences (the spread between training seeds, which the per-seed intervals do not show: the
t-interval of :func:`matsmi.reproduce.report.mean_interval`, as the reproduce tables use).
"""

from __future__ import annotations

import argparse
from pathlib import Path

from matsmi.evaluation.stats import mean_interval, paired_difference
from studies.plan_results import found_by_policy


def over_seeds(values: list[float]) -> str:
    """Mean [95 % t-interval] of per-seed values, in points."""
    mean, lo, hi = (100 * v for v in mean_interval(values))
    return f"{mean:.1f}" if len(values) < 2 else f"{mean:.1f} [{lo:.1f}, {hi:.1f}]"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("baseline", type=Path)
    parser.add_argument("runs", type=Path, nargs="+")
    parser.add_argument(
        "--against",
        nargs="+",
        default=["spiral", "optimized"],
        help="policies of BASELINE_DIR, or evaluation directories of one policy each",
    )
    args = parser.parse_args()
    base = found_by_policy(args.baseline)
    for name in args.against:  # an evaluation directory of its own: its one policy
        if name not in base and Path(name).is_dir():
            (base[name],) = found_by_policy(Path(name)).values()
    header = "| seed run | ASSR % | " + " | ".join(
        f"minus {Path(b).name} (points)" for b in args.against
    )
    print(header + " |")
    print("| --- | ---: |" + " --- |" * len(args.against))
    assr: list[float] = []
    diffs: dict[str, list[float]] = {b: [] for b in args.against}
    for run in args.runs:
        (found,) = found_by_policy(run).values()
        assr.append(float(found.mean()))
        cells = []
        for b in args.against:
            d = paired_difference(found.astype(float), base[b].astype(float))
            diffs[b].append(d["mean"])
            lo, hi = d["ci95"]
            cells.append(f"{100 * d['mean']:+.1f} [{100 * lo:+.1f}, {100 * hi:+.1f}]")
        print(f"| {run.name} | {100 * assr[-1]:.1f} | " + " | ".join(cells) + " |")
    spread = " | ".join(over_seeds(diffs[b]) for b in args.against)
    print(f"| mean over {len(args.runs)} seeds [95% t] | {over_seeds(assr)} | {spread} |")


if __name__ == "__main__":
    main()
