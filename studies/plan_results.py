"""Tables and figures of docs/results.md, "Optimised search plans", from `matsmi` outputs.

    python -m studies.plan_results paired DIR[+DIR...]...   # policy - spiral, paired, per DIR
    python -m studies.plan_results figures PLAN.json... --evals DIR... --out docs/results/plans
    python -m studies.plan_results transfer DIR...          # ASSR of every policy per DIR

``DIR`` is a ``matsmi evaluate --out DIR`` directory, read with matsmi's own readers (its
``episodes.csv`` through :func:`matsmi.evaluation.outputs.read_episodes_csv`, its ``results.json``
through :func:`matsmi.evaluation.outputs.read_results_json`); ``PLAN.json`` a ``matsmi plan``
file. Paired differences are the mean of (found by the policy - found by spiral) over the same
episodes, with the 95 % bootstrap interval of :func:`matsmi.evaluation.stats.paired_difference`.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np

from matsmi.evaluation.figures import write_palette_png
from matsmi.evaluation.outputs import read_episodes_csv, read_results_json
from matsmi.evaluation.stats import paired_difference


def found_by_policy(directory: Path) -> dict[str, np.ndarray]:
    """policy -> found [E] in episode-id order, from ``directory/episodes.csv``."""
    episodes = read_episodes_csv(directory / "episodes.csv")
    return {p: np.array([o == "found" for o in e["outcome"]]) for p, e in episodes.items()}


def curves_by_policy(directory: Path) -> dict[str, np.ndarray]:
    """policy -> fraction found by step n [max_steps + 1], from ``directory/results.json``."""
    _, results = read_results_json(directory / "results.json")
    return {r["policy"]: np.asarray(r["detection_curve"]) for r in results}


def paired(groups: list[str]) -> None:
    """Each group is a directory, or directories joined by ``+`` (their policies merged: runs
    of one episode set made one policy at a time)."""
    directories = [Path(g.split("+")[0]) for g in groups]
    tables = []
    for group in groups:
        merged: dict[str, np.ndarray] = {}
        for part in group.split("+"):
            merged.update(found_by_policy(Path(part)))
        tables.append(merged)
    names = [p for p in tables[0] if p != "spiral"]
    print("| policy - spiral | " + " | ".join(d.name for d in directories) + " |")
    print("| --- |" + " --- |" * len(directories))
    for name in names:
        cells = []
        for table in tables:
            diff = paired_difference(table[name].astype(float), table["spiral"].astype(float))
            lo, hi = diff["ci95"]
            cells.append(f"{100 * diff['mean']:+.1f} [{100 * lo:+.1f}, {100 * hi:+.1f}]")
        print(f"| {name} | " + " | ".join(cells) + " |")


def transfer(directories: list[Path]) -> None:
    for d in directories:
        _, results = read_results_json(d / "results.json")
        shown = ", ".join(f"{r['policy']} {100 * r['assr']:.1f}" for r in results)
        print(f"{d.name}: {shown}")


def figures(plans: list[Path], evals: list[Path], out: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    docs = [json.loads(p.read_text()) for p in plans]
    fig, axes = plt.subplots(1, len(docs), figsize=(5 * len(docs), 5.2), squeeze=False)
    for ax, doc, path in zip(axes[0], docs, plans, strict=True):
        area = doc["scenario"]["env"]["area_m"] / 1000
        for i, (start, route) in enumerate(zip(doc["starts_m"], doc["routes"], strict=True)):
            steps = np.array([0] + [r[0] for r in route])
            xy = np.array([start] + [r[1:] for r in route]) / 1000
            early = steps <= 100
            cut = int(early.sum())
            colour = f"C{i}"
            ax.plot(xy[:cut, 0], xy[:cut, 1], "-", color=colour, lw=2, label=f"AUV {i}")
            ax.plot(xy[cut - 1 :, 0], xy[cut - 1 :, 1], "-", color=colour, lw=0.6, alpha=0.6)
            ax.plot(*xy[0], "o", color=colour)
        speed = doc["scenario"]["drift"]["target_speed"]
        ax.set_title(
            f"{path.stem}: {speed:g} m/s, start {doc['start']['name']}\n"
            f"predicted POD {100 * doc['predicted']['pod']:.1f} % on "
            f"{doc['sample']['tracks']} futures"
        )
        ax.set_xlim(0, area)
        ax.set_ylim(0, area)
        ax.set_aspect("equal")
        ax.set_xlabel("x (km); thick: steps 0-100, thin: 100-400")
        ax.set_ylabel("y (km)")
    axes[0][0].legend(loc="center", fontsize=8)
    fig.tight_layout()
    out.mkdir(parents=True, exist_ok=True)
    write_palette_png(fig, out / "plan_routes.png", dpi=90)
    fig, axes = plt.subplots(1, len(docs), figsize=(5 * len(docs), 4), squeeze=False)
    for ax, doc, directory in zip(axes[0], docs, evals, strict=True):
        curves = curves_by_policy(directory)
        step = np.arange(len(next(iter(curves.values()))))
        ax.plot(
            step, doc["predicted"]["pod_curve"], "k--", label="optimized, predicted (validation)"
        )
        for name, style in (("optimized", "C3-"), ("spiral", "C0-"), ("bayes", "C2-")):
            if name in curves:
                ax.plot(step, curves[name], style, label=f"{name}, 1 000 episodes")
        if "oracle" in curves:
            ax.plot(step, curves["oracle"], "C7:", label="oracle (privileged)")
        speed = doc["scenario"]["drift"]["target_speed"]
        ax.set_title(f"{speed:g} m/s: fraction found by step n")
        ax.set_xlabel("step n")
        ax.set_ylim(0, 1)
        ax.grid(alpha=0.3)
    axes[0][0].legend(fontsize=8)
    fig.tight_layout()
    write_palette_png(fig, out / "plan_pod_curves.png", dpi=90)
    print(f"wrote {out / 'plan_routes.png'} and {out / 'plan_pod_curves.png'}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="what", required=True)
    p = sub.add_parser("paired")
    p.add_argument("dirs", nargs="+", help="DIR, or DIR+DIR+... merged")
    t = sub.add_parser("transfer")
    t.add_argument("dirs", nargs="+", type=Path)
    f = sub.add_parser("figures")
    f.add_argument("plans", nargs="+", type=Path)
    f.add_argument("--evals", nargs="+", type=Path, required=True)
    f.add_argument("--out", type=Path, default=Path("docs/results/plans"))
    args = parser.parse_args()
    if args.what == "paired":
        paired(args.dirs)
    elif args.what == "transfer":
        transfer(args.dirs)
    else:
        figures(args.plans, args.evals, args.out)


if __name__ == "__main__":
    main()
