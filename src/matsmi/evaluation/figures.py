"""Figures of evaluations: the fraction of episodes found by each step, beside the bounds.

Drawn with matplotlib's Agg canvas (headless). Numbers behind every figure are written next
to it (``detection_curves.json``, :mod:`matsmi.evaluation.outputs`), so a figure can always be
checked against its data. :mod:`matsmi.plots` draws its learning curves with the same canvas.
"""

from __future__ import annotations

import io
from pathlib import Path

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from matsmi.files import atomic_write_bytes


def figure(width_in: float = 7.0, height_in: float = 4.5) -> tuple[Figure, FigureCanvasAgg]:
    """A headless matplotlib figure and the canvas that renders it."""
    fig = Figure(figsize=(width_in, height_in), dpi=110)
    return fig, FigureCanvasAgg(fig)


def write_png(canvas: FigureCanvasAgg, path: Path) -> None:
    """The canvas as a PNG at ``path``, whole or not at all (a kill mid-write leaves no
    half-drawn figure)."""
    data = io.BytesIO()
    canvas.print_png(data)
    atomic_write_bytes(path, data.getvalue())


def write_palette_png(fig: Figure, path: Path, dpi: int) -> Path:
    """``fig`` at ``dpi`` as a 256-colour palette PNG at ``path``, whole or not at all.

    For the figures the docs embed and git keeps: line plots and density maps read the same in
    256 colours (Pillow's median cut, deterministic) and take about 40 % of the bytes of the
    full-colour PNG, which keeps the tracked tree inside its size budget.
    """
    from PIL import Image

    rendered = io.BytesIO()
    fig.savefig(rendered, format="png", dpi=dpi)
    rendered.seek(0)
    palette = Image.open(rendered).convert("RGB").quantize(256)
    data = io.BytesIO()
    palette.save(data, format="PNG", optimize=True)
    atomic_write_bytes(path, data.getvalue())
    return path


def plot_detection_curves(
    curves: dict[str, np.ndarray], references: dict[str, np.ndarray], path: Path, title: str
) -> Path:
    """Fraction of episodes found by step n for each policy, with the reference curves dashed."""
    fig, canvas = figure()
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
    write_png(canvas, path)
    return path
