"""A search case's results page: POS over time per planner, the paired gain of ``optimized``
over the best IAMSAR pattern, the coverage bound, and a figure of the density and the routes.

    matsmi evaluate --case piw-new-jersey --policy all --episodes 1000 --out docs/results/cases/piw-new-jersey
    python -m studies.case_results piw-new-jersey docs/results/cases/piw-new-jersey

reads the evaluation (``results.json``, ``episodes.csv``) with matsmi's own readers and writes
beside its folder (which ``evaluate`` owns and writes whole) ``piw-new-jersey-summary.md`` (the
tables docs/results/cases.md shows), ``piw-new-jersey-summary.json`` and ``piw-new-jersey.png``.

The **coverage bound** is the particle mass of the densest area the vehicles can sweep in the
window (N vehicles x speed x window x sweep width 2 r, on cells of :data:`BOUND_CELL_M`),
taken at the step where it is largest: what a team could find if it could be spread over the
densest water at once. It ignores the transit from the launch and the drift during the search,
so it is a loose bound, not a plan. **How the cloud changes during the search** says why it is
loose: the principal standard deviations of the particles at the search start and end, and how
far apart particles that start as near neighbours end (:func:`cloud_change`).
"""

from __future__ import annotations

import argparse
import json
import math
from pathlib import Path

import numpy as np
from scipy.spatial import cKDTree

from matsmi.cases.case_file import load_case
from matsmi.cases.plan import hour_steps
from matsmi.cases.scenario import case_world, cell_counts
from matsmi.evaluation.figures import write_palette_png
from matsmi.evaluation.outputs import read_episodes_csv, read_results_json
from matsmi.evaluation.stats import bootstrap_ci, paired_difference
from matsmi.files import atomic_write_text
from matsmi.sim.particles import particle_tracks

PATTERNS = ("expanding-square", "sector", "parallel-track")
BOUND_CELL_M = 500.0


def coverage_bound(tracks_m: np.ndarray, sweep_area_m2: float, area_m: float) -> tuple[float, int]:
    """(the largest mass of particles [K, T+1, 2] in ``sweep_area_m2`` of the densest cells at
    one step, that step)."""
    edges_m = np.linspace(0.0, area_m, math.ceil(area_m / BOUND_CELL_M) + 1)
    keep = max(1, int(sweep_area_m2 / BOUND_CELL_M**2))
    best, at = 0.0, 0
    for t in range(tracks_m.shape[1]):
        counts = cell_counts(tracks_m[:, t], edges_m)
        mass = float(np.sort(counts.ravel())[::-1][:keep].sum()) / len(tracks_m)
        if mass > best:
            best, at = mass, t
    return best, at


NEIGHBOURS = 20
"""Near neighbours per particle in :func:`cloud_change`."""
PROBES = 2000
"""Particles whose neighbourhoods :func:`cloud_change` follows (the first of the tracks)."""


def _principal_std_m(points_m: np.ndarray) -> list[float]:
    """The standard deviations [major, minor] of points [K, 2] along their principal axes."""
    return [float(s) for s in np.sqrt(np.linalg.eigvalsh(np.cov(points_m.T)))[::-1]]


def cloud_change(tracks_m: np.ndarray) -> dict:
    """How particles [K, T+1, 2] move against one another from the first step to the last: the
    principal standard deviations at both, and the separation of near neighbours, the RMS
    distance at the last step of each of :data:`PROBES` particles' :data:`NEIGHBOURS` nearest
    (at the first step) from their mean: what a sweep of water loses, since a swath swept at
    one time is not the same water later. Zero for a cloud that moves as one."""
    start, end = tracks_m[:, 0], tracks_m[:, -1]
    _, near = cKDTree(start).query(start[:PROBES], k=min(NEIGHBOURS, len(start)))  # [P, n]
    near = np.asarray(near).reshape(min(PROBES, len(start)), -1)
    moved = end[near] - start[near]  # [P, n, 2]
    spread = moved - moved.mean(axis=1, keepdims=True)
    return {
        "std_start_km": [s / 1e3 for s in _principal_std_m(start)],
        "std_end_km": [s / 1e3 for s in _principal_std_m(end)],
        "neighbour_separation_km": float(np.sqrt((spread**2).sum(axis=2).mean())) / 1e3,
        "neighbours": NEIGHBOURS,
    }


def _found_by(outcome: list[str], search_time: np.ndarray, step: int) -> np.ndarray:
    return (np.asarray(outcome) == "found") & (search_time <= step)


def summarise_case(case_name: str, folder: Path) -> dict:
    """The numbers of the page (module docstring)."""
    world = case_world(load_case(case_name), progress=False)
    e = world.config.env
    _, results = read_results_json(folder / "results.json")
    episodes = read_episodes_csv(folder / "episodes.csv")
    hours, steps = hour_steps(e.step_s, e.max_steps)  # as pos.json reports them
    hours, steps = hours[1:], steps[1:]  # nothing is found at the start
    rows = {}
    for result in results:
        name = result["policy"]
        ep = episodes[name]
        found = _found_by(ep["outcome"], ep["search_time"], e.max_steps)
        rows[name] = {
            "pos_by_hour": [
                float(_found_by(ep["outcome"], ep["search_time"], t).mean()) for t in steps
            ],
            "pos": float(found.mean()),
            "pos_ci95": list(bootstrap_ci(found.astype(float))),
            "privileged": bool(result.get("privileged", False)),
        }
    patterns = [p for p in PATTERNS if p in rows]
    best = max(patterns, key=lambda p: rows[p]["pos"])
    gain_by_hour = []
    if "optimized" in episodes:
        opt, ref = episodes["optimized"], episodes[best]
        for t in steps:
            a = _found_by(opt["outcome"], opt["search_time"], t)
            b = _found_by(ref["outcome"], ref["search_time"], t)
            gain_by_hour.append(paired_difference(a.astype(float), b.astype(float)))
    sweep = e.num_agents * e.max_speed_mps * e.max_steps * e.step_s * 2.0 * e.sonar_range_m
    tracks = particle_tracks(world.config)
    bound, at = coverage_bound(tracks, sweep, e.area_m)
    return {
        "case": case_name,
        "episodes": len(next(iter(episodes.values()))["outcome"]),
        "hours": hours,
        "policies": rows,
        "best_pattern": best,
        "optimized_minus_best_pattern_by_hour": gain_by_hour,
        "coverage_bound": {
            "pos": bound,
            "hour": round(at * e.step_s / 3600.0, 3),
            "sweep_km2": sweep / 1e6,
        },
        "cloud_change": cloud_change(tracks),
        "world": {"area_m": e.area_m, "step_s": e.step_s, "max_steps": e.max_steps},
    }


def summary_markdown(summary: dict) -> str:
    """The tables of the case's section in docs/results/cases.md."""
    hours = summary["hours"]
    head = "| planner | " + " | ".join(f"{h:g} h" for h in hours) + " | POS % [95% CI] |"
    lines = [head, "| --- |" + " ---: |" * len(hours) + " --- |"]
    for name, row in summary["policies"].items():
        label = f"{name} (privileged)" if row["privileged"] else name
        cells = " | ".join(f"{100 * v:.1f}" for v in row["pos_by_hour"])
        low, high = row["pos_ci95"]
        lines.append(
            f"| {label} | {cells} | {100 * row['pos']:.1f} [{100 * low:.1f}, {100 * high:.1f}] |"
        )
    b = summary["coverage_bound"]
    lines.append(
        f"| coverage bound ({b['sweep_km2']:.0f} km² swept, densest at {b['hour']:g} h) | "
        + " | ".join("" for _ in hours)
        + f" | {100 * b['pos']:.1f} |"
    )
    c = summary["cloud_change"]
    lines += [
        "",
        "The cloud during the search: its principal standard deviations grow from "
        f"{c['std_start_km'][0]:.1f} x {c['std_start_km'][1]:.1f} km to "
        f"{c['std_end_km'][0]:.1f} x {c['std_end_km'][1]:.1f} km, and particles that start "
        f"among one another's {c['neighbours']} nearest end {c['neighbour_separation_km']:.1f} km "
        "apart (RMS about their mean).",
    ]
    by_hour = summary["optimized_minus_best_pattern_by_hour"]
    if by_hour:
        cells = " | ".join(
            f"{100 * g['mean']:+.1f} [{100 * g['ci95'][0]:+.1f}, {100 * g['ci95'][1]:+.1f}]"
            for g in by_hour
        )
        lines += [
            "",
            f"`optimized` minus the best pattern (`{summary['best_pattern']}`), paired over "
            f"{summary['episodes']} held-out particles, points of POS [95 % bootstrap interval]:",
            "",
            "| | " + " | ".join(f"{h:g} h" for h in hours) + " |",
            "| --- |" + " ---: |" * len(hours),
            f"| optimized - {summary['best_pattern']} | {cells} |",
        ]
    return "\n".join(lines) + "\n"


def case_figure(case_name: str, folder: Path, summary: dict, out: Path) -> None:
    """Density at the search start and at its end, the launch, the routes of the best pattern
    and of ``optimized`` (flown without noise), in lon/lat."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from matsmi.evaluation.evaluate import build_policy
    from matsmi.planning.routes import fly_policy_routes
    from matsmi.sim.world import World

    world = case_world(load_case(case_name), progress=False)
    config, e = world.config, world.config.env
    tracks = particle_tracks(config)
    fig, axes = plt.subplots(1, 2, figsize=(12, 5.6), constrained_layout=True)
    names = [summary["best_pattern"], "optimized"]
    routes = {}
    for name in names:
        policy = build_policy(name, config, World(config, 1, seed=0), 0)
        routes[name] = world.to_lonlat(fly_policy_routes(policy, config, e.max_steps))
    for ax, t, title in zip(axes, (0, e.max_steps), ("search start", "search end"), strict=True):
        lonlat = world.to_lonlat(tracks[:, t].astype(np.float64))
        ax.hexbin(lonlat[:, 0], lonlat[:, 1], gridsize=60, cmap="Blues", mincnt=1)
        for name, style in zip(names, ("tab:orange", "tab:red"), strict=True):
            for k in range(e.num_agents):
                ax.plot(*routes[name][:, k].T, color=style, lw=1, label=name if k == 0 else None)
        ax.plot(*world.case.vehicles.launch_lonlat, "k^", label="launch")
        ax.set_title(f"{case_name}: particles at the {title}")
        ax.set_xlabel("longitude (°E)")
        ax.set_ylabel("latitude (°N)")
        ax.set_aspect(1.0 / math.cos(math.radians(world.center_lonlat[1])))
    axes[0].legend(loc="best", fontsize=8)
    write_palette_png(fig, out, dpi=90)
    plt.close(fig)


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("case", help="a shipped case's name or a case file")
    parser.add_argument("folder", type=Path, help="the case's `matsmi evaluate --out` folder")
    args = parser.parse_args(argv)
    summary = summarise_case(args.case, args.folder)
    atomic_write_text(
        args.folder.parent / f"{args.folder.name}-summary.json",
        json.dumps(summary, indent=1) + "\n",
    )
    atomic_write_text(
        args.folder.parent / f"{args.folder.name}-summary.md", summary_markdown(summary)
    )
    case_figure(args.case, args.folder, summary, args.folder.parent / f"{args.folder.name}.png")
    print(summary_markdown(summary))


if __name__ == "__main__":
    main()
