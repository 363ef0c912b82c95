"""Pictures of a search: AUV paths, detection circles, the target's track, the map (Figs. 5-7).

Drawn with matplotlib's Agg canvas (no window, no global pyplot state), so it works headless
and in tests. :func:`draw_episode` returns an HxWx3 uint8 array; :func:`save_png` writes one.
"""

from __future__ import annotations

import io
from pathlib import Path

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.colors import ListedColormap
from matplotlib.figure import Figure
from matplotlib.patches import Circle

from matsmi.files import atomic_write_bytes

AUV_COLOURS = ("tab:green", "tab:blue", "black", "tab:purple", "tab:brown", "tab:cyan")
TARGET_COLOUR = "tab:orange"


def draw_episode(
    area_m: float,
    auv_paths_m: np.ndarray,
    target_path_m: np.ndarray,
    sonar_range_m: float,
    *,
    found_at_m: np.ndarray | None = None,
    map_recency: np.ndarray | None = None,
    shade_coverage: bool = False,
    title: str = "",
    size_px: int = 640,
) -> np.ndarray:
    """One frame: auv_paths_m [T, N, 2], target_path_m [T, 2], map_recency [ny, nx] in [0, 1].

    The map is shaded darker where the team explored more recently (or, with
    ``shade_coverage``, each AUV's swept area is shaded in its colour, as in the paper's
    Figures 5-7); each AUV's path is a line
    with its detection circle at its last position; the target's track is orange, and a red
    circle marks where it was found.
    """
    dpi = 100
    fig = Figure(figsize=(size_px / dpi, size_px / dpi), dpi=dpi)
    canvas = FigureCanvasAgg(fig)
    ax = fig.add_axes((0.08, 0.08, 0.88, 0.86))
    km = 1e-3
    side = area_m * km
    if map_recency is not None:
        ax.imshow(
            map_recency,
            origin="lower",
            extent=(0, side, 0, side),
            cmap="Blues",
            vmin=0.0,
            vmax=1.5,
            interpolation="nearest",
        )
    for n in range(auv_paths_m.shape[1]):
        colour = AUV_COLOURS[n % len(AUV_COLOURS)]
        path = auv_paths_m[:, n] * km
        if shade_coverage:
            mask = coverage_mask(auv_paths_m[:, n], area_m, sonar_range_m)
            ax.imshow(
                np.where(mask, 1.0, np.nan),
                origin="lower",
                extent=(0, side, 0, side),
                cmap=ListedColormap([colour]),
                alpha=0.18,
                interpolation="nearest",
            )
        ax.plot(path[:, 0], path[:, 1], color=colour, lw=1.2, label=f"auv_{n}")
        ax.add_patch(Circle(tuple(path[-1]), sonar_range_m * km, color=colour, alpha=0.25))
        ax.plot(*path[-1], marker="o", ms=4, color=colour)
    target = target_path_m * km
    ax.plot(target[:, 0], target[:, 1], color=TARGET_COLOUR, lw=1.5, label="target")
    ax.plot(*target[0], marker="x", color=TARGET_COLOUR)
    if found_at_m is not None:
        ax.add_patch(
            Circle(tuple(found_at_m * km), sonar_range_m * km, fill=False, color="red", lw=2)
        )
    ax.set_xlim(0, side)
    ax.set_ylim(0, side)
    ax.set_aspect("equal")
    ax.set_xlabel("x (km)")
    ax.set_ylabel("y (km)")
    ax.set_title(title, fontsize=9)
    ax.legend(loc="upper right", fontsize=7, framealpha=0.7)
    canvas.draw()
    frame = np.asarray(canvas.buffer_rgba())[..., :3].copy()
    return frame


def coverage_mask(
    path_m: np.ndarray, area_m: float, range_m: float, cells: int = 256
) -> np.ndarray:
    """[cells, cells] bool raster of D: True where a point of ``path_m`` [T, 2] was in range."""
    size = area_m / cells
    centres = (np.arange(cells) + 0.5) * size
    mask = np.zeros((cells, cells), dtype=bool)
    reach = int(np.ceil(range_m / size)) + 1
    for x, y in path_m:
        ix, iy = int(x / size), int(y / size)
        xs = slice(max(ix - reach, 0), min(ix + reach + 1, cells))
        ys = slice(max(iy - reach, 0), min(iy + reach + 1, cells))
        dx = centres[xs][None, :] - x
        dy = centres[ys][:, None] - y
        mask[ys, xs] |= dx * dx + dy * dy <= range_m * range_m
    return mask


def save_png(frame: np.ndarray, path: str | Path) -> Path:
    """Write an HxWx3 uint8 frame as PNG."""
    from PIL import Image

    path = Path(path)
    data = io.BytesIO()
    Image.fromarray(frame).save(data, format="PNG")
    atomic_write_bytes(path, data.getvalue())  # whole or not at all
    return path


def save_gif(frames: list[np.ndarray], path: str | Path, fps: int = 8) -> Path:
    """Write HxWx3 uint8 frames as an animated GIF."""
    from PIL import Image

    path = Path(path)
    images = [Image.fromarray(f) for f in frames]
    data = io.BytesIO()
    images[0].save(
        data,
        format="GIF",
        save_all=True,
        append_images=images[1:],
        duration=int(1000 / fps),
        loop=0,
    )
    atomic_write_bytes(path, data.getvalue())
    return path
