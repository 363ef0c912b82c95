"""Writes lose nothing: a folder of someone else's is never written into, every output path is
checked before any work (and the check makes nothing), and a write that dies before its rename
leaves the old file whole (matsmi.files: check_output_dir, check_output_file, atomic writes).

Each command is run in-process (typer's CliRunner); a refusal is the ConfigError / DataError
that ``matsmi.cli.main`` prints as one ``error:`` line with exit status 2.
"""

from __future__ import annotations

import numpy as np
import pytest
from refusal_helpers import TINY_TRAIN, refusal, tiny_run

from matsmi.errors import ConfigError
from matsmi.files import check_output_dir, check_output_file


def test_train_never_replaces_files_of_something_else(tmp_path):
    for name, text in (("config.yaml", "my: own notes\n"), ("metrics.csv", "a,b\n1,2\n")):
        run = tmp_path / name.replace(".", "-")
        run.mkdir()
        (run / name).write_text(text)
        message = refusal(
            "train", "--algo", "maddpg", "--scenario", "tiny", "--episodes", "2",
            "--run-dir", run, *TINY_TRAIN,
        )  # fmt: skip
        assert message == (
            f"--run-dir {str(run)!r} holds files matsmi did not write ({name}); matsmi writes "
            "only into a new or empty folder or one it wrote: choose another --run-dir"
        )
        assert (run / name).read_text() == text
        assert sorted(p.name for p in run.iterdir()) == [name]


def test_output_paths_are_checked_before_any_work(tmp_path):
    a_file = tmp_path / "a_file"
    a_file.write_text("x")
    a_dir = tmp_path / "a_dir.png"
    a_dir.mkdir()
    tiny = ("--scenario", "tiny", "--episodes", "2")
    assert refusal("evaluate", "--policy", "spiral", *tiny, "--json", tmp_path) == (
        f"--json {str(tmp_path)!r} is a directory: give the path of a file"
    )
    assert refusal("evaluate", "--policy", "spiral", *tiny, "--out", a_file) == (
        f"--out {str(a_file)!r} is a file: give the path of a directory"
    )
    below = a_file / "deeper" / "out.json"
    assert refusal("evaluate", "--policy", "spiral", *tiny, "--json", below) == (
        f"--json {str(below)!r} cannot be written: {str(a_file)!r} is a file, not a directory"
    )
    assert "is a file: give the path of a directory" in refusal("simulate", *tiny, "--out", a_file)
    assert "is a directory: give the path of a file" in refusal(
        "render", "--policy", "spiral", "--scenario", "tiny", "--out", a_dir
    )
    assert "--run-dir" in refusal(
        "train", "--algo", "maddpg", "--scenario", "tiny", "--run-dir", a_file
    )
    assert "is a file" in refusal("reproduce", "--preset", "smoke", "--out", a_file)
    run = tiny_run(tmp_path / "run")
    assert "is a file" in refusal("plot", run, "--out", a_file)
    assert "--markdown" in refusal("bench", "--quick", "--markdown", a_dir)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a_dir.png", "a_file", "good.yaml", "run"]


def test_output_checks_create_nothing_and_name_an_unwritable_folder(tmp_path, monkeypatch):
    target = tmp_path / "new" / "deeper"
    assert check_output_dir(target) == target
    assert check_output_file(target / "x.json") == target / "x.json"
    assert list(tmp_path.iterdir()) == []  # the write probe is removed, no folder made

    def refuse(*args, **kwargs):
        raise PermissionError(13, "Permission denied")

    monkeypatch.setattr("matsmi.files.tempfile.mkstemp", refuse)
    with pytest.raises(ConfigError) as err:
        check_output_file(target / "x.json", "--json")
    assert str(err.value) == (
        f"--json {str(target / 'x.json')!r} cannot be written: {str(tmp_path)!r} is not "
        "writable (Permission denied)"
    )


def test_an_interrupted_write_leaves_the_old_file_whole(tmp_path, monkeypatch):
    """Results, tables and figures are written beside their place and renamed over it: a
    write that dies before the rename leaves the previous file as it was."""
    import os

    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    from matsmi import files, render
    from matsmi.evaluation import figures

    text, png = tmp_path / "results.json", tmp_path / "curves.png"
    files.atomic_write_text(text, "old")
    png.write_bytes(b"old figure")

    def dies(src, dst):
        raise KeyboardInterrupt

    monkeypatch.setattr(os, "replace", dies)
    with pytest.raises(KeyboardInterrupt):
        files.atomic_write_text(text, "new")
    with pytest.raises(KeyboardInterrupt):
        figures.write_png(FigureCanvasAgg(Figure()), png)
    with pytest.raises(KeyboardInterrupt):
        figures.write_palette_png(Figure(), png, dpi=20)
    with pytest.raises(KeyboardInterrupt):
        render.save_png(np.zeros((4, 4, 3), dtype=np.uint8), png)
    assert text.read_text() == "old" and png.read_bytes() == b"old figure"
    monkeypatch.undo()
    render.save_png(np.zeros((4, 4, 3), dtype=np.uint8), png)
    assert png.read_bytes().startswith(b"\x89PNG")
    nested = tmp_path / "figures" / "paths" / "episode.gif"  # folders made on the way
    render.save_gif([np.zeros((4, 4, 3), dtype=np.uint8)] * 2, nested)
    assert nested.read_bytes().startswith(b"GIF")


def test_a_palette_figure_keeps_its_size_and_colours(tmp_path):
    """The docs' figures are 256-colour PNGs of the rendered figure: the same pixel size, and a
    colour drawn on it comes back within the palette's rounding."""
    from matplotlib.figure import Figure
    from PIL import Image

    from matsmi.evaluation.figures import write_palette_png

    fig = Figure(figsize=(2.0, 1.0))
    fig.patch.set_facecolor((1.0, 0.0, 0.0))
    path = write_palette_png(fig, tmp_path / "docs" / "red.png", dpi=50)
    image = Image.open(path)
    assert image.mode == "P" and image.size == (100, 50)
    assert image.convert("RGB").getpixel((50, 25)) == (255, 0, 0)
