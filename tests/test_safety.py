"""Safe files and honest failures: every bad input a user can give ends in one clear refusal.

Each command is run in-process (typer's CliRunner); a refusal is the ConfigError / DataError
that ``matsmi.cli.main`` prints as one ``error:`` line with exit status 2. The hypothesis tests
feed random bytes and random YAML to every reader of scenario, grid, run-config and trial-result
files: each returns a result or raises one of those two errors, never anything else.
"""

from __future__ import annotations

import contextlib
import csv
import json
import socket
import string

import numpy as np
import pytest
import yaml
from hypothesis import given
from hypothesis import strategies as st
from typer.testing import CliRunner

from matsmi.cli import app
from matsmi.config import (
    load_scenario,
    make_train_config,
    parse_override,
)
from matsmi.errors import ConfigError, DataError
from matsmi.files import check_output_dir, check_output_file, parse_yaml
from matsmi.reproduce.grid import load_grid
from matsmi.rl.run_dir import read_run_config

TINY_TRAIN = [
    "--train-set=num_envs=2",
    "--train-set=batch_size=16",
    "--train-set=learning_starts=50",
    "--train-set=buffer_size=500",
    "--train-set=eval_every=4",
    "--train-set=eval_episodes=2",
    "--train-set=checkpoint_every=4",
    "--train-set=hidden=8",
]


def invoke(*args: str):
    return CliRunner().invoke(app, [str(a) for a in args])


def refusal(*args: str) -> str:
    """The message a command refuses with (``main()`` prints it as ``error: ...``, exit 2)."""
    result = invoke(*args)
    assert isinstance(result.exception, (ConfigError, DataError)), (
        result.output,
        result.exception,
    )
    return str(result.exception)


def override(text: str):
    """``load_scenario`` with one ``--set`` value."""
    key, value = parse_override(text)
    return load_scenario("tiny", **{key: value})


# ------------------------------------------------------------ item 4: never overwrite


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


# ------------------------------------------------- item 5: outputs checked before work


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
    run = _tiny_run(tmp_path / "run")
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


# ------------------------------------------------ item 6: an unreachable Ray cluster


def _closed_port() -> int:
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        return sock.getsockname()[1]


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
        render.save_png(np.zeros((4, 4, 3), dtype=np.uint8), png)
    assert text.read_text() == "old" and png.read_bytes() == b"old figure"
    monkeypatch.undo()
    render.save_png(np.zeros((4, 4, 3), dtype=np.uint8), png)
    assert png.read_bytes().startswith(b"\x89PNG")
    nested = tmp_path / "figures" / "paths" / "episode.gif"  # folders made on the way
    render.save_gif([np.zeros((4, 4, 3), dtype=np.uint8)] * 2, nested)
    assert nested.read_bytes().startswith(b"GIF")


def test_an_unreachable_ray_address_is_refused_at_once(tmp_path):
    from matsmi.reproduce.runner import check_ray_address

    address = f"127.0.0.1:{_closed_port()}"
    expected = (
        f"cannot reach the Ray cluster at {address!r} (connection refused): is its head node "
        "running (ray start --head) and the port open?"
    )
    with pytest.raises(ConfigError) as err:
        check_ray_address(address)
    assert str(err.value) == expected
    with pytest.raises(ConfigError, match=r"--ray-address 'head' is not allowed: 'local', 'auto'"):
        check_ray_address("head")
    pytest.importorskip("ray")
    out = tmp_path / "out"
    assert refusal("reproduce", "--preset", "smoke", "--out", out, "--ray-address", address) == (
        expected
    )
    assert not out.exists()


# --------------------------------------------------- item 7: any episode id, directly


def test_render_starts_the_requested_episode_directly(tmp_path):
    from matsmi.policies.registry import make_policy
    from matsmi.policies.rollout import record_episode, run_episodes
    from matsmi.sim.world import World

    config = load_scenario("tiny")
    batch = World(config, num_envs=3, seed=5)
    records = run_episodes(batch, make_policy("spiral", config, 3, 5), 7, 5)
    for k in (0, 4, 6):
        world = World(config, num_envs=1, seed=5)
        auv, target, one = record_episode(world, make_policy("spiral", config, 1, 5), 5, k)
        np.testing.assert_allclose(target[0], records.target_start_m[k])
        assert bool(one.found[0]) == records.found[k]
        assert len(auv) - 1 == records.search_time[k] or not records.found[k]
    far = World(config, num_envs=1, seed=5)
    _, target, _ = record_episode(far, make_policy("spiral", config, 1, 5), 5, 10**12)
    assert far.episode_id[0] >= 10**12 and target[0].min() >= 0 and target[0].max() <= 6000
    out = tmp_path / "far.png"
    result = invoke(
        "render", "--policy", "spiral", "--scenario", "tiny", "--episode", 10**12, "--out", out
    )
    assert result.exit_code == 0, result.output
    assert out.stat().st_size > 5_000
    past = invoke(
        "render", "--policy", "spiral", "--scenario", "tiny", "--episode", 2**63, "--out", out
    )  # refused by the option's bound (MAX_EPISODE_ID), a usage error: exit 2
    assert past.exit_code == 2 and "Invalid value for '--episode'" in past.output


# ------------------------------------------- items 8 and 9: values mean what they say


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("wind_mps='12'", "wind_mps='12' is not allowed: must be two finite numbers"),
        ("wind_mps=abc", "wind_mps='abc' is not allowed: must be two finite numbers"),
        ("min_separation_m=true", "min_separation_m=True is not allowed: must be a number from 0"),
        ("observe_step_fraction=1", "observe_step_fraction=1 is not allowed: true/false"),
        (
            "start_positions_m=5",
            "start_positions_m=5 is not allowed: must be a list of (x, y) positions in metres",
        ),
        ("start_positions_m=[[0, a]]", "start_positions_m[0]=(0, 'a') is not allowed"),
        (
            "cell_m=0.5",
            "cell_m=0.5 is not allowed: gives a 12000 x 12000 exploration map on area_m=6000, "
            "1.3 GB per environment; at most 16777216 cells",
        ),
        (
            "max_steps=100000000",
            "max_steps=100000000 is not allowed: at most 100000 steps: every drift window would "
            "hold 100000001 positions, 800 MB per window",
        ),
        ("area_m=" + "9" * 400, "is not allowed: must be a number from 1 to 1e+07"),
        ("name=[1]", "name=[1] is not allowed: must be a short text"),
    ],
)
def test_set_values_that_are_refused(text, message):
    with pytest.raises(ConfigError) as err:
        override(text)
    assert message in str(err.value)


def test_numbers_are_the_numbers_a_user_means():
    assert override("sonar_range_m=1e6").env.sonar_range_m == 1e6
    assert override("max_steps=1e3").env.max_steps == 1000  # a whole float where an int is
    assert override("wind_mps=[3, -2E1]").drift.wind_mps == (3.0, -20.0)
    train = make_train_config(**dict([parse_override("actor_lr=1e3")]))
    assert train.actor_lr == 1000.0
    assert isinstance(parse_override("x=12")[1], int)
    assert parse_override("x=1e")[1] == "1e"  # not a number: left for the field to refuse


def test_booleans_are_not_numbers_in_training_values():
    for text in ("learning_starts=true", "actor_lr=false", "episodes=true"):
        with pytest.raises(ConfigError, match="is not allowed: must be"):
            make_train_config(**dict([parse_override(text)]))
    message = refusal(
        "train", "--algo", "maddpg", "--run-dir", "unused", "--train-set", "learning_starts=true"
    )
    assert message == "learning_starts=True is not allowed: must be an integer >= 0"


def test_duplicate_keys_are_refused_with_the_key_named(tmp_path):
    scenario = tmp_path / "dup.yaml"
    scenario.write_text("env:\n  max_steps: 30\nmap:\n  cell_m: 500\nenv:\n  area_m: 7000\n")
    with pytest.raises(ConfigError) as err:
        load_scenario(scenario)
    assert str(err.value) == (
        f"{scenario}: key 'env' is given twice (lines 1 and 5): give each key once"
    )
    scenario.write_text("env:\n  max_steps: 30\n  max_steps: 31\n")
    with pytest.raises(ConfigError, match=r"key 'max_steps' is given twice \(lines 2 and 3\)"):
        load_scenario(scenario)
    scenario.write_text("env:\n  max_steps: 30\nmax_steps: 31\n")
    with pytest.raises(ConfigError, match=r"'max_steps' is given twice \(env.max_steps and "):
        load_scenario(scenario)
    grid = tmp_path / "grid.yaml"
    grid.write_text("scenario: tiny\nseeds: [0]\nseeds: [1]\n")
    with pytest.raises(ConfigError, match=r"grid '.*grid\.yaml': key 'seeds' is given twice"):
        load_grid(grid)
    run = _tiny_run(tmp_path / "run")
    text = (run / "config.yaml").read_text()
    (run / "config.yaml").write_text(text + "train: {}\n")
    with pytest.raises(ConfigError, match=r"config\.yaml: key 'train' is given twice"):
        read_run_config(run)
    # a merge key may be overridden: that is not a duplicate
    assert parse_yaml("base: &b {x: 1}\nother:\n  <<: *b\n  x: 2\n", "t")["other"] == {"x": 2}


# --------------------------------------------- item 10: an error line, not a traceback


def test_text_encodings_and_binary_files(tmp_path):
    path = tmp_path / "utf16.yaml"
    path.write_bytes("env:\n  max_steps: 33\n".encode("utf-16"))  # with its byte-order mark
    assert load_scenario(path).env.max_steps == 33
    path.write_bytes("env:\n  max_steps: 33\n".encode("utf-16-le"))  # no mark: not text
    with pytest.raises(ConfigError, match=r"utf16\.yaml: not a YAML text file \(it must be UTF-8"):
        load_scenario(path)
    grid = tmp_path / "grid.yaml"
    grid.write_bytes(bytes(range(256)))
    with pytest.raises(ConfigError, match=r"grid '.*grid\.yaml': not a YAML text file"):
        load_grid(grid)


def test_yaml_never_builds_objects(tmp_path):
    marker = tmp_path / "ran"
    payload = f"!!python/object/apply:os.system ['touch {marker}']"
    scenario = tmp_path / "evil.yaml"
    scenario.write_text(f"env:\n  max_steps: {payload}\n")
    with pytest.raises(ConfigError, match="not valid YAML: could not determine a constructor"):
        load_scenario(scenario)
    with pytest.raises(ConfigError, match="not valid YAML"):
        parse_override(f"max_steps={payload}")
    assert not marker.exists()


def test_a_damaged_run_config_is_refused_by_name(tmp_path):
    from matsmi.rl.train import run_configs_from_dict

    run = _tiny_run(tmp_path / "run")
    path = run / "config.yaml"
    args = ("train", "--algo", "maddpg", "--scenario", "tiny", "--episodes", "4", "--run-dir")
    for text, problem in (
        ("", "it is not a mapping"),
        ("\x00\x01garbage", "not a YAML text file"),
        ("train: {}\nscenario: {}\nmatsmi_version: x\n", "scenario has no env mapping"),
        ("[1, 2]", "it is not a mapping"),
    ):
        path.write_text(text)
        message = refusal(*args, run, "--resume", *TINY_TRAIN)
        assert message.startswith(f"cannot resume {str(run)!r}: ") and problem in message
    with pytest.raises(ConfigError, match=r"policy\.pt: max_steps=-3 is not allowed"):
        saved = yaml.safe_load((tmp_path / "good.yaml").read_text())
        saved["scenario"]["env"]["max_steps"] = -3
        run_configs_from_dict(saved, "policy.pt")
    with pytest.raises(ConfigError, match=r"policy\.pt is not a matsmi run's config: it lacks"):
        run_configs_from_dict({"train": {}}, "policy.pt")


def test_plot_refuses_a_missing_or_empty_run(tmp_path):
    out = tmp_path / "plots"
    missing = tmp_path / "nowhere"
    assert refusal("plot", missing, "--out", out) == (
        f"run directory {str(missing)!r} does not exist"
    )
    assert refusal("plot", tmp_path, "--out", out) == (
        f"{str(tmp_path)!r} is not a matsmi run: it has no config.yaml"
    )
    run = _tiny_run(tmp_path / "run")
    (run / "metrics.csv").write_text(",".join(_metrics_header(run)) + "\r\n")
    assert refusal("plot", run, "--out", out) == (
        f"run {str(run)!r} has no finished episode yet (metrics.csv is empty)"
    )
    (run / "metrics.csv").write_text("episode,success\r\n1,banana\r\n")
    assert "metrics.csv' is damaged (ValueError" in refusal("plot", run, "--out", out)
    assert not out.exists()


def test_a_torn_or_garbled_last_metrics_row_is_cut_at_resume(tmp_path):
    run = _tiny_run(tmp_path / "run")  # 4 episodes, checkpoint at 4
    path = run / "metrics.csv"
    good = path.read_bytes()
    rows = list(csv.reader(good.decode().splitlines()))
    assert [r[0] for r in rows[1:]] == ["1", "2", "3", "4"]
    for tail in (b"5,1,0,3", b"\x00\xff garbage\r\n", b"2,1,0\r\n"):
        path.write_bytes(good + tail)
        result = invoke(*_tiny_train_args(run), "--resume")
        assert result.exit_code == 0, result.output
        assert path.read_bytes() == good


def test_refused_sizes():
    assert refusal("evaluate", "--policy", "spiral", "--episodes", "100000000000000") == (
        "--episodes=100000000000000 is not allowed: at most 10000000 episodes (their records "
        "alone would need 3.4 PB)"
    )
    assert "--num-envs=1000000 is not allowed: must be an integer from 1 to 100000" in refusal(
        "simulate", "--num-envs", "1000000"
    )
    with pytest.raises(ConfigError, match="batch_size=64 is not allowed: must be an integer"):
        make_train_config(buffer_size=32, batch_size=64)


def test_damaged_reproduce_files_are_refused_before_any_trial(tmp_path):
    from matsmi.reproduce.runner import run_grid
    from matsmi.reproduce.trials import trial_specs

    grid = load_grid("smoke")
    out = tmp_path / "out"
    out.mkdir()
    (out / "grid.yaml").write_text("- not\n- a grid\n")
    with pytest.raises(ConfigError) as err:
        run_grid(grid, out)
    assert str(err.value) == (
        f"{str(out / 'grid.yaml')!r} is not a matsmi grid file (no grid mapping in it): "
        "choose another --out or remove it"
    )
    (out / "grid.yaml").write_bytes(b"\x00\x01garbage\xff")
    with pytest.raises(ConfigError, match=r"grid\.yaml: not a YAML text file"):
        run_grid(grid, out)
    (out / "grid.yaml").unlink()
    first = trial_specs(grid)[0]["id"]
    result = out / "trials" / first / "result.json"
    result.parent.mkdir(parents=True)
    for text, problem in (('{"id": "x"', "cannot be read"), ("[]", "is not a matsmi result")):
        result.write_text(text)
        with pytest.raises(ConfigError) as err:
            run_grid(grid, out)
        assert str(err.value).startswith(f"trial result {str(result)!r} {problem}")
        assert str(err.value).endswith("remove it and rerun to run that trial again")
    assert sorted(p.name for p in (out / "trials").iterdir()) == [first]


# ------------------------------------------------------------ item 11: help that reads


def test_reproduce_help_shows_the_ray_extra():
    result = CliRunner().invoke(app, ["reproduce", "--help"], env={"COLUMNS": "400"})
    assert "Needs pip install 'matsmi[ray]'." in result.output


# ------------------------------------------- random files: a result or a clear refusal


def _tiny_train_args(run):
    return (
        "train", "--algo", "maddpg", "--scenario", "tiny", "--episodes", "4", "--run-dir", run,
        *TINY_TRAIN,
    )  # fmt: skip


def _tiny_run(run):
    """A finished 4-episode run of the tiny scenario (about a second)."""
    result = invoke(*_tiny_train_args(run))
    assert result.exit_code == 0, result.output
    (run.parent / "good.yaml").write_text((run / "config.yaml").read_text())
    return run


def _metrics_header(run) -> list[str]:
    return next(csv.reader((run / "metrics.csv").open()))


SCALARS = (
    st.none()
    | st.booleans()
    | st.integers(-(10**20), 10**20)
    | st.floats(allow_nan=True, allow_infinity=True)
    | st.text(string.printable, max_size=8)
)
VALUES = st.recursive(SCALARS, lambda inner: st.lists(inner, max_size=3), max_leaves=6)
FIELDS = st.sampled_from(
    [
        "max_steps", "area_m", "num_agents", "start_positions_m", "wind_mps", "cell_m",
        "visual_cells", "sonar", "target_speed", "drift", "shared_reward", "name", "bogus",
    ]
)  # fmt: skip
SECTION = st.sampled_from(["env", "drift", "map", "reward", "other"])
DOCS = st.dictionaries(
    SECTION | FIELDS,
    VALUES | st.dictionaries(FIELDS | SCALARS.filter(lambda v: v is not None), VALUES, max_size=4),
    max_size=4,
)
GRID_DOCS = st.dictionaries(
    st.sampled_from(
        [
            "name", "scenario", "algos", "target_speeds", "seeds", "planners", "train_episodes",
            "eval_episodes", "eval_seed", "render_episode", "scenario_set", "train_set", "x",
        ]
    ),
    VALUES | st.dictionaries(st.text(max_size=4), VALUES, max_size=2),
    max_size=5,
)  # fmt: skip
FILE_BYTES = st.binary(max_size=200) | DOCS.map(lambda d: yaml.safe_dump(d).encode())


def _a_result_or_a_refusal(read, *args) -> None:
    with contextlib.suppress(ConfigError, DataError):  # anything else fails the test
        read(*args)


@given(data=FILE_BYTES)
def test_random_scenario_files(tmp_path_factory, data):
    path = tmp_path_factory.mktemp("scenario") / "s.yaml"
    path.write_bytes(data)
    _a_result_or_a_refusal(load_scenario, path)


@given(data=FILE_BYTES | GRID_DOCS.map(lambda d: yaml.safe_dump(d).encode()))
def test_random_grid_files(tmp_path_factory, data):
    path = tmp_path_factory.mktemp("grid") / "g.yaml"
    path.write_bytes(data)
    _a_result_or_a_refusal(load_grid, path)


@given(data=FILE_BYTES, scenario=DOCS, train=DOCS)
def test_random_run_configs(tmp_path_factory, data, scenario, train):
    from matsmi.rl.train import load_run_config

    run = tmp_path_factory.mktemp("run")
    (run / "config.yaml").write_bytes(data)
    _a_result_or_a_refusal(load_run_config, run)
    doc = {"matsmi_version": "0", "train": train, "scenario": scenario}
    (run / "config.yaml").write_text(yaml.safe_dump(doc))
    _a_result_or_a_refusal(load_run_config, run)


@given(data=st.binary(max_size=200) | VALUES.map(lambda v: json.dumps(v).encode()))
def test_random_trial_results(tmp_path_factory, data):
    from matsmi.reproduce.runner import read_result

    path = tmp_path_factory.mktemp("trial") / "result.json"
    path.write_bytes(data)
    _a_result_or_a_refusal(read_result, path)


@given(text=st.text(max_size=30))
def test_random_overrides(text):
    with contextlib.suppress(ConfigError):
        key, value = parse_override(text)
        load_scenario("tiny", **{key: value})
