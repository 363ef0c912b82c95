"""Learning-curve figures of training runs (paper Figures 3-4).

Detection-over-time figures and the results table are the evaluation's
(:mod:`matsmi.evaluation.figures`, :mod:`matsmi.evaluation.outputs`).

Drawn with matplotlib's Agg canvas (headless). Numbers behind every figure are written next
to it, so a figure can always be checked against its data.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np

from matsmi.evaluation.figures import figure, write_png
from matsmi.evaluation.learning import read_run, rolling


def _group(run_dirs: Sequence[Path], window: int) -> dict[str, dict[str, np.ndarray]]:
    """label -> rolling curves [S, E] over the S seeds of that setting (truncated to the shortest)."""
    groups: dict[str, list[dict[str, np.ndarray]]] = {}
    for run_dir in run_dirs:
        label, cols = read_run(run_dir)
        groups.setdefault(label, []).append(
            {
                "assr": rolling(cols["success"], window),
                "ast": rolling(cols["search_time"], window),
                "return": rolling(cols["return"], window),
            }
        )
    out = {}
    for label, runs in groups.items():
        length = min(len(r["assr"]) for r in runs)
        out[label] = {k: np.stack([r[k][:length] for r in runs]) for k in ("assr", "ast", "return")}
    return out


def _band(ax, curves: np.ndarray, label: str, colour=None) -> None:
    """Mean over seeds, shaded between the lowest and highest seed."""
    x = np.arange(1, curves.shape[1] + 1)
    mean = curves.mean(axis=0)
    (line,) = ax.plot(
        x,
        mean,
        lw=1.4,
        label=f"{label} ({curves.shape[0]} seed{'s' * (curves.shape[0] > 1)})",
        color=colour,
    )
    if curves.shape[0] > 1:
        ax.fill_between(
            x, curves.min(axis=0), curves.max(axis=0), alpha=0.2, color=line.get_color()
        )


def plot_learning_curves(run_dirs: Sequence[Path], out: Path, window: int = 100) -> list[Path]:
    """Figure 3 (ASSR, AST, reward against episodes) and, with both algorithms, Figure 4.

    Every run is read and ``out`` checked before anything is drawn."""
    from matsmi.files import check_output_dir

    check_output_dir(out)
    groups = _group(run_dirs, window)
    out.mkdir(parents=True, exist_ok=True)
    fig, canvas = figure(12.0, 3.6)
    axes = [fig.add_subplot(1, 3, k + 1) for k in range(3)]
    for label, curves in groups.items():
        for ax, key in zip(axes, ("assr", "ast", "return"), strict=True):
            _band(ax, curves[key], label)
    for ax, title in zip(
        axes,
        (
            f"(a) ASSR, rolling {window}",
            f"(b) AST (steps), rolling {window}",
            f"(c) episode reward, rolling {window}",
        ),
        strict=True,
    ):
        ax.set_title(title, fontsize=9)
        ax.set_xlabel("episode")
        ax.grid(alpha=0.3)
    axes[0].set_ylim(0, 1)
    axes[0].legend(fontsize=7)
    fig.tight_layout()
    paths = [out / "fig3_learning_curves.png"]
    write_png(canvas, paths[0])
    algos = {label.split()[0] for label in groups}
    if {"MATSMI", "MADDPG"} <= algos:
        fig, canvas = figure(9.0, 3.6)
        axes = [fig.add_subplot(1, 2, k + 1) for k in range(2)]
        for label, curves in groups.items():
            for ax, key in zip(axes, ("assr", "ast"), strict=True):
                _band(ax, curves[key], label)
        axes[0].set_title(f"ASSR, rolling {window}", fontsize=9)
        axes[1].set_title(f"AST (steps), rolling {window}", fontsize=9)
        for ax in axes:
            ax.set_xlabel("episode")
            ax.grid(alpha=0.3)
        axes[0].set_ylim(0, 1)
        axes[0].legend(fontsize=7)
        fig.tight_layout()
        paths.append(out / "fig4_matsmi_vs_maddpg.png")
        write_png(canvas, paths[-1])
    return paths
