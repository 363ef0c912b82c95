"""Figures and tables of results: detection-over-time curves and Markdown tables.

Drawn with matplotlib's Agg canvas (headless). Numbers behind every figure are written next
to it, so a figure can always be checked against its data.
"""

from __future__ import annotations

import io
from collections.abc import Sequence
from pathlib import Path

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from matsmi.config import speed_text
from matsmi.evaluation.learning import read_run, rolling
from matsmi.files import atomic_write_bytes


def _figure(width_in: float = 7.0, height_in: float = 4.5) -> tuple[Figure, FigureCanvasAgg]:
    fig = Figure(figsize=(width_in, height_in), dpi=110)
    return fig, FigureCanvasAgg(fig)


def _write_png(canvas: FigureCanvasAgg, path: Path) -> None:
    """The canvas as a PNG at ``path``, whole or not at all (a kill mid-write leaves no
    half-drawn figure)."""
    data = io.BytesIO()
    canvas.print_png(data)
    atomic_write_bytes(path, data.getvalue())


def plot_detection_curves(
    curves: dict[str, np.ndarray], references: dict[str, np.ndarray], path: Path, title: str
) -> Path:
    """Fraction of episodes found by step n for each policy, with the reference curves dashed."""
    fig, canvas = _figure()
    ax = fig.add_subplot(1, 1, 1)
    for name, curve in curves.items():
        ax.plot(np.arange(len(curve)), curve, lw=1.6, label=name)
    for name, curve in references.items():
        ax.plot(
            np.arange(len(curve)),
            curve,
            lw=1.0,
            ls="--",
            color="grey" if "Koopman" in name else "black",
            label=name,
        )
    ax.set_xlabel("step n")
    ax.set_ylabel("fraction of episodes found by step n")
    ax.set_ylim(0, 1.02)
    ax.set_xlim(0, len(next(iter(references.values()))) - 1)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, loc="lower right")
    ax.set_title(title, fontsize=9)
    fig.tight_layout()
    _write_png(canvas, path)
    return path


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
    fig, canvas = _figure(12.0, 3.6)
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
    _write_png(canvas, paths[0])
    algos = {label.split()[0] for label in groups}
    if {"MATSMI", "MADDPG"} <= algos:
        fig, canvas = _figure(9.0, 3.6)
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
        _write_png(canvas, paths[-1])
    return paths
