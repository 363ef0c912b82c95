"""Figures and tables of results: detection-over-time curves and Markdown tables.

Drawn with matplotlib's Agg canvas (headless). Numbers behind every figure are written next
to it, so a figure can always be checked against its data.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure


def _figure(width_in: float = 7.0, height_in: float = 4.5) -> tuple[Figure, FigureCanvasAgg]:
    fig = Figure(figsize=(width_in, height_in), dpi=110)
    return fig, FigureCanvasAgg(fig)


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
    path.parent.mkdir(parents=True, exist_ok=True)
    canvas.print_png(str(path))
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
        speed = "native" if s["target_speed"] is None else f"{s['target_speed']:g}"
        lines.append(
            f"| {name} | {speed} | {s['episodes']} | {_pct(s['assr'])} [{_pct(lo)}, {_pct(hi)}] | "
            f"{s['ast']:.1f} [{alo:.1f}, {ahi:.1f}] | {success} | {_pct(s['failures_left_area'])} | {ref} |"
        )
    return "\n".join(lines) + "\n"
