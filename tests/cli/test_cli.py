"""End-to-end smoke tests of every command on a tiny config, and the CLI's refusals."""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from cli_helpers import run

from matsmi.ocean.library import load_library


def test_entry_points_run_in_a_fresh_process():
    """``python -m matsmi`` and the ``matsmi`` console script, as a user starts them: help,
    and bad input as one error line with exit status 2 (no traceback)."""
    assert "reproduce" in run("--help", fresh=True).stdout
    proc = run("config", "--set", "max_steps=0", check=False, fresh=True)
    assert proc.returncode == 2 and proc.stderr.startswith("error: max_steps=0 is not allowed")
    assert "Traceback" not in proc.stderr
    script = shutil.which("matsmi") or str(Path(sys.executable).with_name("matsmi"))
    console = subprocess.run([script, "--version"], capture_output=True, text=True, timeout=120)
    assert console.returncode == 0 and console.stdout.strip()


def test_help_lists_every_command():
    out = run("--help").stdout
    for command in (
        "simulate",
        "config",
        "data",
        "bench",
        "evaluate",
        "train",
        "plot",
        "reproduce",
    ):
        assert command in out
    assert "build-library" in run("data", "--help").stdout
    assert "--target-speed" in run("simulate", "--help").stdout
    assert run("--version").stdout.startswith("matsmi ")


def test_simulate_writes_a_picture_and_a_summary(tmp_path):
    out = tmp_path / "sim"
    proc = run(
        "simulate", "--scenario", "tiny", "--episodes", "6", "--seed", "3", "--out", str(out)
    )
    assert "ASSR" in proc.stdout
    summary = json.loads((out / "summary.json").read_text())
    assert summary["episodes"] == 6 and 0.0 <= summary["assr"] <= 1.0
    assert summary["config"]["name"] == "tiny" and summary["matsmi_version"]
    assert (out / "episode0.png").stat().st_size > 5_000


def test_config_prints_the_resolved_scenario():
    out = run("config", "--target-speed", "3", "--set", "sonar=sector_scan").stdout
    assert "target_speed: 3.0" in out and "sonar: sector_scan" in out
    assert "target_speed: null" in run("config", "--target-speed", "native").stdout


def test_build_library_round_trips(tmp_path, data_dir):
    out = tmp_path / "lib.npz"
    proc = run("data", "build-library", str(data_dir / "barents_drifters_2022.nc"), "-o", str(out))
    assert "tracks" in proc.stdout
    built = load_library(out)
    from matsmi.sim.drift import default_library_path

    shipped = load_library(default_library_path())
    assert built.track_ids == shipped.track_ids
    for a, b in zip(built.xy_m, shipped.xy_m, strict=True):
        np.testing.assert_allclose(a, b, atol=1e-3)
    assert built.provenance["sha256"] == shipped.provenance["sha256"]
    used = run(
        "simulate",
        "--scenario",
        "tiny",
        "--episodes",
        "2",
        "--set",
        f"library={out}",
        "--out",
        str(tmp_path / "s"),
    )
    assert used.returncode == 0


def test_user_tracks_flag(tmp_path):
    tracks = tmp_path / "t.csv"
    rows = ["track_id,time_s,x_m,y_m"] + [f"z,{k * 600},0,{k * 400.0}" for k in range(100)]
    tracks.write_text("\n".join(rows) + "\n")
    proc = run(
        "simulate",
        "--scenario",
        "tiny",
        "--episodes",
        "3",
        "--tracks",
        str(tracks),
        "--out",
        str(tmp_path / "s"),
    )
    assert proc.returncode == 0


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (("simulate", "--set", "max_steps=0"), "error: max_steps=0 is not allowed"),
        (("simulate", "--scenario", "atlantis"), "error: unknown scenario preset 'atlantis'"),
        (("simulate", "--set", "warp=9"), "error: unknown config key 'warp'"),
        (("simulate", "--set", "sonar"), "error: override 'sonar' must look like key=value"),
        (("config", "--target-speed", "fast"), "error: --target-speed 'fast' is not allowed"),
        (("simulate", "--tracks", "missing.csv"), "error: "),
        (("data", "build-library", "x.txt", "-o", "y.npz"), "error: "),
    ],
)
def test_bad_input_is_one_clear_line(args, message):
    proc = run(*args, check=False)
    assert proc.returncode == 2
    assert message in proc.stderr
    assert "Traceback" not in proc.stderr


def test_bench_quick_runs(tmp_path):
    md = tmp_path / "bench.md"
    proc = run("bench", "--quick", "--json", str(tmp_path / "b.json"), "--markdown", str(md))
    figures = json.loads((tmp_path / "b.json").read_text())
    assert figures["env_steps_per_s"]["batched world, coords, 1024 envs"] > 0
    assert "MPE" in proc.stdout and "| benchmark |" in md.read_text()
    mpe = next(line for line in proc.stdout.splitlines() if line.startswith("MPE"))
    assert "n/a" not in mpe  # the reference is measured: mpe2 comes with the test tools


def test_evaluate_all_on_a_tiny_config(tmp_path):
    out = tmp_path / "ev"
    js = tmp_path / "all.json"
    proc = run(
        "evaluate",
        "--policy",
        "all",
        "--scenario",
        "tiny",
        "--episodes",
        "8",
        "--seed",
        "2",
        "--out",
        str(out),
        "--json",
        str(js),
    )
    assert "| policy |" in proc.stdout and "oracle (privileged)" in proc.stdout
    payload = json.loads(js.read_text())
    names = [r["policy"] for r in payload["results"]]
    assert {"random", "spiral", "sweep", "bayes", "oracle"} <= set(names)
    for r in payload["results"]:
        for key in (
            "assr",
            "assr_ci95",
            "ast",
            "ast_std",
            "ast_ci95",
            "ast_success_only",
            "episodes",
            "seed",
            "target_speed",
            "policy",
        ):
            assert key in r
        assert len(r["detection_curve"]) == 41
    assert (out / "table.md").read_text().startswith("| policy |")
    assert (out / "detection_curves.png").stat().st_size > 5_000
    curves = json.loads((out / "detection_curves.json").read_text())
    assert "Koopman random search" in curves and len(curves["step"]) == 41


def test_evaluate_one_policy_json_fields(tmp_path):
    js = tmp_path / "r.json"
    run(
        "evaluate",
        "--policy",
        "random",
        "--scenario",
        "tiny",
        "--episodes",
        "5",
        "--json",
        str(js),
        "--target-speed",
        "2",
    )
    r = json.loads(js.read_text())
    assert r["policy"] == "random" and r["target_speed"] == 2.0 and r["episodes"] == 5
    assert r["assr_ci95"][0] <= r["assr"] <= r["assr_ci95"][1]


def test_evaluate_with_user_tracks_native_speed(tmp_path):
    tracks = tmp_path / "t.csv"
    rows = ["track_id,time_s,lon,lat"] + [
        f"d1,{k * 1800},{5 + k * 0.01},{60 + k * 0.005}" for k in range(60)
    ]
    tracks.write_text("\n".join(rows) + "\n")
    base = ("evaluate", "--policy", "random", "--scenario", "tiny", "--episodes", "4")
    user, default = tmp_path / "user.json", tmp_path / "default.json"
    run(*base, "--tracks", str(tracks), "--target-speed", "native", "--json", str(user))
    run(*base, "--json", str(default))
    got, shipped = json.loads(user.read_text()), json.loads(default.read_text())
    assert got["config"]["drift"]["tracks"] == str(tracks)  # the user's drifter flies the target
    assert got["target_speed"] is None and got["config"]["drift"]["target_speed"] is None
    assert shipped["config"]["drift"]["tracks"] is None and shipped["target_speed"] == 1.0
    assert got["mean_return"] != shipped["mean_return"]  # ... so the episodes are others


def test_evaluate_refuses_bad_tracks_naming_track_and_row(tmp_path):
    tracks = tmp_path / "bad.csv"
    tracks.write_text("track_id,time_s,x_m,y_m\na,0,0,0\na,60,nan,0\n")
    proc = run(
        "evaluate",
        "--policy",
        "random",
        "--scenario",
        "tiny",
        "--episodes",
        "2",
        "--tracks",
        str(tracks),
        check=False,
    )
    assert proc.returncode == 2
    assert "row 3" in proc.stderr and "track 'a'" in proc.stderr and "NaN" in proc.stderr


@pytest.mark.parametrize("suffix", [".png", ".gif"])
def test_render_an_episode(tmp_path, suffix):
    path = tmp_path / f"ep{suffix}"
    proc = run(
        "render", "--policy", "random", "--scenario", "tiny", "--seed", "1", "--out", str(path)
    )
    assert path.stat().st_size > 5_000 and "wrote" in proc.stdout


def test_render_refuses_other_formats(tmp_path):
    proc = run("render", "--policy", "random", "--out", str(tmp_path / "x.jpg"), check=False)
    assert proc.returncode == 2 and "must end in .png or .gif" in proc.stderr


def test_shipped_pretrained_policies_evaluate_at_each_speed(tmp_path):
    for speed, name in (
        ("1", "matsmi-pretrained"),
        ("2", "mappo-pretrained"),
        ("3", "mappo-pretrained"),
    ):
        js = tmp_path / f"p{speed}.json"
        run(
            "evaluate",
            "--policy",
            name,
            "--target-speed",
            speed,
            "--episodes",
            "16",
            "--json",
            str(js),
        )
        payload = json.loads(js.read_text())
        assert payload["policy"] == name and payload["episodes"] == 16
        assert payload["target_speed"] == float(speed)
    proc = run("evaluate", "--policy", "all", "--scenario", "tiny", "--episodes", "4")
    for name in ("matsmi-pretrained", "maddpg-pretrained", "mappo-pretrained"):
        assert f"| {name} |" in proc.stdout


def test_a_preset_with_its_own_shipped_policy_flies_it(tmp_path):
    """In the pinger world ``mappo-pretrained`` is the MAPPO trained there (1, 2 and 3 m/s,
    docs/results/information.md), which observes the beacon and the belief, and in the
    measured-currents world at 2 and 3 m/s the one trained there; at other speeds, and in worlds
    with no file of their own, it is the paper world's. The pinger file hears: on the
    same 32 episodes it finds more than the paper world's file flown in the pinger world."""
    import shutil

    from matsmi.config import load_scenario
    from matsmi.rl.policy import policy_file, policy_scenario

    pinger = load_scenario("pinger", target_speed=1.0)
    assert policy_file("mappo-pretrained", pinger).name == "mappo-pinger-1mps.pt"
    assert policy_scenario("mappo-pretrained", pinger).env.observe_belief
    assert policy_file("mappo-pretrained", pinger.replace(target_speed=2.0)).name == (
        "mappo-pinger-2mps.pt"
    )
    assert policy_scenario(
        "mappo-pretrained", pinger.replace(target_speed=2.0)
    ).env.observe_belief_sectors
    assert policy_file("matsmi-pretrained", pinger).name == "matsmi-1mps.pt"
    currents = load_scenario("measured-currents", target_speed=2.0)
    assert policy_file("mappo-pretrained", currents).name == "mappo-measured-currents-2mps.pt"
    flown = policy_scenario("mappo-pretrained", currents).env
    assert flown.measure_currents and flown.observe_belief and flown.observe_belief_sectors
    assert policy_file("mappo-pretrained", currents.replace(target_speed=3.0)).name == (
        "mappo-measured-currents-3mps.pt"
    )
    assert policy_file("mappo-pretrained", currents.replace(target_speed=1.0)).name == (
        "mappo-1mps.pt"
    )
    paper_file = tmp_path / "paper-mappo"
    paper_file.mkdir()
    shutil.copy(
        policy_file("mappo-pretrained", load_scenario(target_speed=1.0)), paper_file / "policy.pt"
    )
    found = {}
    for policy in ("mappo-pretrained", str(paper_file)):
        js = tmp_path / f"{len(found)}.json"
        args = ["--scenario", "pinger", "--target-speed", "1", "--episodes", "32", "--seed", "7"]
        run("evaluate", "--policy", policy, *args, "--json", str(js))
        found[policy] = json.loads(js.read_text())["assr"]
    assert found["mappo-pretrained"] > found[str(paper_file)] + 0.1, found


def test_pretrained_policy_for_an_unshipped_speed_is_refused():
    proc = run(
        "evaluate",
        "--policy",
        "maddpg-pretrained",
        "--target-speed",
        "1.5",
        "--episodes",
        "4",
        check=False,
    )
    assert proc.returncode == 2
    assert proc.stderr.strip() == (
        "error: no pretrained maddpg policy for target speed 1.5 m/s; shipped: "
        "maddpg-1mps, maddpg-2mps, maddpg-3mps"
    )
