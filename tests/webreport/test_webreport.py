"""``matsmi report``: the web page of an evaluate or reproduce output, opened in a real headless
Chromium (Debian's ``chromium`` and ``chromium-driver``; ``scripts/test`` installs them), and
the refusals of bad input. Screenshots of every browser test are kept in its ``tmp_path``."""

from __future__ import annotations

import csv
import dataclasses
import io
import json
import shutil
import time
from pathlib import Path

import numpy as np
import pytest
import yaml
from browser_helpers import open_page
from PIL import Image
from typer.testing import CliRunner

from matsmi import __version__
from matsmi.cli import app
from matsmi.config import load_scenario
from matsmi.errors import ConfigError, DataError
from matsmi.evaluation.outputs import OUTCOMES
from matsmi.sim.exploration import ExplorationMap
from matsmi.webreport import write_report

EPISODES = 12


def invoke(*args: str):
    result = CliRunner().invoke(app, list(args))
    assert result.exit_code == 0, (result.output, result.exception)
    return result


def snapshot(folder: Path) -> dict[str, tuple[int, int]]:
    """Every file under ``folder`` with its size and modification time."""
    return {
        str(p.relative_to(folder)): (p.stat().st_size, p.stat().st_mtime_ns)
        for p in sorted(folder.rglob("*"))
        if p.is_file()
    }


@pytest.fixture(scope="module")
def evaluated(tmp_path_factory) -> dict[str, Path]:
    """Two planners evaluated apart on the same tiny episode set (as two --out directories)."""
    root = tmp_path_factory.mktemp("evaluated")
    dirs = {}
    for policy in ("spiral", "random"):
        dirs[policy] = root / policy
        invoke(
            "evaluate", "--policy", policy, "--scenario", "tiny", "--episodes", str(EPISODES),
            "--seed", "0", "--out", str(dirs[policy]),
        )  # fmt: skip
    return dirs


@pytest.fixture(scope="module")
def site(evaluated, tmp_path_factory) -> Path:
    before = {k: snapshot(d) for k, d in evaluated.items()}
    out = tmp_path_factory.mktemp("site") / "report"
    result = invoke("report", str(evaluated["spiral"]), str(evaluated["random"]), "--out", str(out))
    assert "index.html" in result.output
    assert {k: snapshot(d) for k, d in evaluated.items()} == before  # nothing in DIR changed
    return out


@pytest.fixture(scope="module")
def report(site) -> dict:
    return json.loads((site / "report.json").read_text())


def severe(browser) -> list[dict]:
    return [e for e in browser.get_log("browser") if e["level"] == "SEVERE"]


def colours(png: bytes) -> int:
    """Distinct colours of a screenshot: a blank or failed render has a handful."""
    found = Image.open(io.BytesIO(png)).convert("RGB").getcolors(maxcolors=1 << 20)
    return len(found)


def shoot(browser, path: Path, element=None) -> bytes:
    png = element.screenshot_as_png if element is not None else browser.get_screenshot_as_png()
    path.write_bytes(png)
    return png


def panel_trace(browser, name: str, side: str = "a") -> dict:
    return browser.execute_script(
        "const t = document.getElementById('replay-' + arguments[1]).data"
        ".find((d) => d.name === arguments[0]); return {x: Array.from(t.x), y: Array.from(t.y)};",
        name,
        side,
    )


# --------------------------------------------------------------- files and data
def test_evaluate_writes_episodes_csv_and_results_json(evaluated):
    rows = {}
    for policy, folder in evaluated.items():
        with (folder / "episodes.csv").open() as fh:
            rows[policy] = list(csv.DictReader(fh))
        results = json.loads((folder / "results.json").read_text())
        summary = results["results"][0]
        assert results["matsmi_version"] == __version__ and summary["policy"] == policy
        mine = rows[policy]
        assert [int(r["episode_id"]) for r in mine] == list(range(EPISODES))
        assert {r["outcome"] for r in mine} <= set(OUTCOMES)
        found = np.array([r["outcome"] == "found" for r in mine])
        times = np.array([int(r["search_time_steps"]) for r in mine])
        assert found.mean() == pytest.approx(summary["assr"])
        assert times.mean() == pytest.approx(summary["ast"])
        assert (times[~found] == summary["max_steps"]).all()
    for a, b in zip(rows["spiral"], rows["random"], strict=True):  # paired: the same targets
        assert (a["target_start_x_m"], a["target_start_y_m"]) == (
            b["target_start_x_m"],
            b["target_start_y_m"],
        )


def test_report_json_is_embedded_and_holds_the_replays(site, report, evaluated):
    html = (site / "index.html").read_text()
    start = html.index('<script type="application/json" id="report-data">') + 49
    embedded = json.loads(html[start : html.index("</script>", start)])
    assert embedded == report
    assert report["format"] == "matsmi-report/1" and report["matsmi_version"] == __version__
    assert "http://" not in html and "https://" not in html  # nothing from the network
    assert '<script src="plotly.min.js">' in html and (site / "plotly.min.js").stat().st_size
    replay = report["replay"]["1"]
    assert replay["methods"] == ["spiral", "random"]
    assert replay["episode_ids"][:4] == [0, 1, 2, 3]
    n = report["world"]["num_agents"]
    csv_rows = list(csv.DictReader((evaluated["spiral"] / "episodes.csv").open()))
    for k in replay["episode_ids"]:
        ep = replay["episodes"]["spiral"][str(k)]
        assert len(ep["auv_m"]) == (ep["steps"] + 1) * n * 2
        assert len(ep["target_m"]) == (ep["steps"] + 1) * 2
        # spiral is deterministic: its replay is the evaluated episode
        assert ep["matches_evaluation"] is True
        assert ep["outcome"] == csv_rows[k]["outcome"]
        start_m = np.array(ep["target_m"][:2], dtype=float)
        row = csv_rows[k]
        np.testing.assert_allclose(
            start_m, [float(row["target_start_x_m"]), float(row["target_start_y_m"])], atol=1.0
        )
    for pair in replay["pairs"]:
        k = str(pair["episode_id"])
        assert replay["episodes"][pair["found"]][k]["outcome"] == "found"
        assert replay["episodes"][pair["missed"]][k]["outcome"] != "found"


# --------------------------------------------------------------------- browser
def test_page_renders_table_and_every_plot_without_console_errors(browser, site, report, tmp_path):
    open_page(browser, site)
    assert severe(browser) == []
    rows = browser.find_elements("css selector", "#report-table tbody tr")
    assert [r.find_elements("tag name", "td")[0].text for r in rows] == ["spiral", "random"]
    assert "[" in rows[0].find_elements("tag name", "td")[1].text  # the interval is shown
    plots = browser.execute_script(
        "return Array.from(document.querySelectorAll('.js-plotly-plot')).map((d) => "
        "[d.id, d.data.length, d.querySelectorAll('.main-svg').length, d.clientWidth])"
    )
    ids = {p[0] for p in plots}
    assert {"detection-1", "replay-a", "replay-b"} <= ids
    for plot_id, traces, svgs, width in plots:
        assert traces > 0 and svgs > 0 and width > 100, plot_id
    png = shoot(browser, tmp_path / "page.png")
    assert colours(png) > 50
    for plot_id in ids:
        element = browser.find_element("id", plot_id)
        assert colours(shoot(browser, tmp_path / f"{plot_id}.png", element)) > 20, plot_id


def test_a_scenario_whose_speed_varies_per_episode_gets_one_speed_key(browser, tmp_path):
    """Episodes of a varying speed class are one setting, shown as "1/2/3" m/s: the table's
    columns, the detection plot and the replay all use it, with no console error."""
    dirs = []
    for policy in ("spiral", "random"):
        dirs.append(str(tmp_path / policy))
        invoke(
            "evaluate", "--policy", policy, "--scenario", "tiny", "--episodes", "8", "--seed",
            "0", "--set", "drift.target_speed_choices=[1,2,3]", "--out", dirs[-1],
        )  # fmt: skip
    invoke("report", *dirs, "--out", str(tmp_path / "report"))
    report = json.loads((tmp_path / "report" / "report.json").read_text())
    assert list(report["replay"]) == ["1/2/3"]
    open_page(browser, tmp_path / "report")
    headers = [h.text for h in browser.find_elements("css selector", "#report-table th")]
    assert headers[1:] == ["ASSR % at 1/2/3 m/s", "AST steps at 1/2/3 m/s"], headers
    plots = browser.execute_script(
        "return Array.from(document.querySelectorAll('.js-plotly-plot')).map((d) => "
        "[d.id, d.data.length])"
    )
    assert {"detection-1/2/3", "replay-a", "replay-b"} <= {p[0] for p in plots}, plots
    assert all(traces > 0 for _, traces in plots)
    assert replay_state(browser) == (0, 0, 1)
    assert colours(shoot(browser, tmp_path / "varying.png")) > 50
    assert severe(browser) == []


def test_table_sorts_by_any_column(browser, site, tmp_path):
    open_page(browser, site)
    headers = browser.find_elements("css selector", "#report-table th")
    assert len(headers) == 3  # method, ASSR at 1 m/s, AST at 1 m/s
    for i, header in enumerate(headers):
        for direction in (1, -1):
            header.click()
            cells = [
                r.find_elements("tag name", "td")[i].text
                for r in browser.find_elements("css selector", "#report-table tbody tr")
            ]
            keys = cells if i == 0 else [float(c.split()[0]) for c in cells]
            assert keys == sorted(keys, reverse=direction < 0), (header.text, cells)
    shoot(browser, tmp_path / "sorted.png")
    assert severe(browser) == []


def replay_state(browser) -> tuple[int, int, int]:
    """(step in the step text, step in the page's state, points of AUV 1's drawn track)."""
    text, step, points = browser.execute_script(
        "const S = window.matsmiReport.state;"
        "const t = document.getElementById('replay-a').data.find((d) => d.name === 'AUV 1');"
        "return [document.getElementById('replay-step-text').textContent, S.step, t.x.length];"
    )
    return int(text.split()[1]), step, points


def test_play_advances_the_step_and_changes_the_frame(browser, site, report, tmp_path):
    open_page(browser, site)
    panel = browser.find_element("id", "replay-a")
    assert replay_state(browser) == (0, 0, 1)
    before_png = shoot(browser, tmp_path / "before.png", panel)
    browser.find_element("id", "replay-play").click()
    # generous deadlines: on a loaded 2-core machine the page's frames and clicks queue for
    # seconds (a pause click once took more than 5 s to be handled)
    deadline = time.monotonic() + 20
    while replay_state(browser)[1] < 3:
        assert time.monotonic() < deadline, "play did not advance the step"
        time.sleep(0.05)
    button = browser.find_element("id", "replay-play")
    button.click()  # pause
    deadline = time.monotonic() + 20
    while button.text != "play":  # the click handled (a busy page can queue it behind frames)
        assert time.monotonic() < deadline, "pause did not stop the replay"
        time.sleep(0.05)
    shown, step, points = replay_state(browser)
    steps_a = report["replay"]["1"]["episodes"]["spiral"]["0"]["steps"]
    assert shown == step >= 3 and points == min(step, steps_a) + 1
    time.sleep(0.3)
    assert replay_state(browser)[1] == step  # paused
    assert shoot(browser, tmp_path / "after.png", panel) != before_png
    assert severe(browser) == []


def test_another_episode_changes_the_target_track(browser, site, report, tmp_path):
    from selenium.webdriver.support.select import Select

    open_page(browser, site)
    replay = report["replay"]["1"]
    first = panel_trace(browser, "target track")
    other = replay["episode_ids"][2]
    Select(browser.find_element("id", "replay-episode")).select_by_value(str(other))
    browser.execute_script(  # scrub to the end of the episode
        "const s = document.getElementById('replay-step'); s.value = s.max;"
        "s.dispatchEvent(new Event('input'));"
    )
    track = panel_trace(browser, "target track")
    assert track != first
    expected = np.array(replay["episodes"]["spiral"][str(other)]["target_m"]).reshape(-1, 2)
    np.testing.assert_allclose(np.c_[track["x"], track["y"]], expected / 1000.0, atol=1e-9)
    outcome = browser.find_element("id", "replay-outcome-a").text
    assert outcome.startswith("spiral: found at step") or "not found" in outcome
    shoot(browser, tmp_path / "episode.png")
    assert severe(browser) == []


def test_pair_button_picks_an_episode_where_a_found_and_b_did_not(browser, site, report, tmp_path):
    from selenium.webdriver.support.select import Select

    open_page(browser, site)
    pair = report["replay"]["1"]["pairs"][0]  # the tiny set has one: spiral found, random not
    Select(browser.find_element("id", "replay-method-a")).select_by_value(pair["found"])
    Select(browser.find_element("id", "replay-method-b")).select_by_value(pair["missed"])
    browser.find_element("id", "replay-pair").click()
    chosen = Select(browser.find_element("id", "replay-episode")).first_selected_option
    assert chosen.get_attribute("value") == str(pair["episode_id"])
    assert "the first where" in browser.find_element("id", "replay-pair-note").text
    # the reverse pair does not exist among the replayed episodes: the page says so
    Select(browser.find_element("id", "replay-method-a")).select_by_value(pair["missed"])
    Select(browser.find_element("id", "replay-method-b")).select_by_value(pair["found"])
    reverse = [p for p in report["replay"]["1"]["pairs"] if p["found"] == pair["missed"]]
    browser.find_element("id", "replay-pair").click()
    note = browser.find_element("id", "replay-pair-note").text
    assert ("no episode among the first" in note) == (not reverse)
    shoot(browser, tmp_path / "pair.png")
    assert severe(browser) == []


def test_page_exploration_map_is_the_simulators(browser, site, report):
    """The heat map is recomputed in the page: it must equal ExplorationMap on the same track."""
    open_page(browser, site)
    config = load_scenario("tiny")
    w = report["world"]
    for k in report["replay"]["1"]["episode_ids"][:3]:
        ep = report["replay"]["1"]["episodes"]["spiral"][str(k)]
        auv = np.array(ep["auv_m"], dtype=float).reshape(-1, w["num_agents"], 2)  # [T+1, N, 2]
        grid = ExplorationMap(
            config.map,
            area_m=w["area_m"],
            sonar_range_m=w["sonar_range_m"],
            num_envs=1,
            num_agents=w["num_agents"],
        )
        for t in range(1, ep["steps"] + 1):
            grid.update(auv[t][None], np.array([t]))
            remembered = t - grid.shared_last_visit[0] < w["map_memory_steps"]
            expected = np.where(remembered, grid.shared_count[0], 0)
            page = browser.execute_script(
                "return window.matsmiReport.explorationMap('spiral', arguments[0], arguments[1]);",
                k,
                t,
            )
            np.testing.assert_array_equal(page, expected)
            assert expected.sum() > 0


# ------------------------------------------------------------- a reproduce grid
@pytest.fixture(scope="module")
def half_grid(tmp_path_factory) -> Path:
    """A grid with its planner trials and one of its two learned trials finished.

    The learned trial's files are made by hand from the spiral's result and a short synthetic
    metrics.csv (no training: this tests the report's reading, not learning); it has no
    policy.pt, so the page must say it cannot be replayed.
    """
    from matsmi.config import make_train_config
    from matsmi.reproduce.grid import load_grid
    from matsmi.reproduce.report import write_outputs
    from matsmi.reproduce.trials import RESULT, run_trial, scenario_at, trial_dir, trial_specs
    from matsmi.rl.train import training_scenario

    root = tmp_path_factory.mktemp("grid")
    preset = root / "half.yaml"
    preset.write_text(
        yaml.safe_dump(
            {
                "name": "half",
                "scenario": "tiny",
                "algos": ["matsmi"],
                "target_speeds": [1.0],
                "seeds": [0, 1],
                "train_episodes": 30,
                "planners": ["spiral", "random"],
                "eval_episodes": 10,
            }
        )
    )
    grid = load_grid(preset)
    out = root / "out"
    out.mkdir()
    (out / "grid.yaml").write_text(
        yaml.safe_dump({"grid": grid.to_dict(), "matsmi_version": __version__})
    )
    specs = {s["id"]: s for s in trial_specs(grid)}
    for spec in specs.values():
        if spec["kind"] == "planner":
            run_trial(spec, str(trial_dir(out, spec["id"])))
    learned = trial_dir(out, "matsmi-1mps-seed0")
    (learned / "run").mkdir(parents=True)
    spiral = json.loads((trial_dir(out, "spiral-1mps") / RESULT).read_text())
    keys = ("id", "kind", "policy", "target_speed", "seed")
    fake = {**spiral, **{k: specs["matsmi-1mps-seed0"][k] for k in keys}}
    (learned / RESULT).write_text(json.dumps({**fake, "episodes_to_95pct_assr": 12}))
    train = make_train_config(**specs["matsmi-1mps-seed0"]["train"])
    run_config = {
        "matsmi_version": __version__,
        "train": dataclasses.asdict(train),
        "scenario": training_scenario(train, scenario_at("tiny", {}, 1.0)).to_dict(),
    }
    (learned / "run" / "config.yaml").write_text(yaml.safe_dump(run_config))
    rng = np.random.default_rng(0)
    with (learned / "run" / "metrics.csv").open("w") as fh:
        fh.write("episode,success,search_time,return\n")
        for k in range(30):
            fh.write(f"{k + 1},{int(rng.random() < 0.5)},{rng.integers(1, 41)},{rng.normal()}\n")
    write_outputs(grid, out, figures=False)
    return out


def test_half_finished_grid_is_reported_as_partial(half_grid, tmp_path, browser):
    before = snapshot(half_grid)
    paths = write_report([half_grid], tmp_path / "site")
    assert snapshot(half_grid) == before
    data = json.loads(paths[1].read_text())
    assert any("partial grid" in n and "matsmi-1mps-seed1" in n for n in data["notes"])
    assert [r["method"] for r in data["table"]["rows"]] == ["matsmi", "spiral", "random"]
    table1 = (half_grid / "table1.md").read_text()
    for row in data["table"]["rows"]:  # the page's numbers are table1.md's
        cell = row["cells"]["1"]
        lo, hi = cell["assr_ci95"]
        text = f"| {row['label']} | {100 * cell['assr']:.1f} [{100 * lo:.1f}, {100 * hi:.1f}] |"
        assert text in table1
    series = data["learning"]["1"]["series"]
    assert [s["label"] for s in series] == ["MATSMI 1.0 m/s"] and series[0]["seeds"] == 1
    replay = data["replay"]["1"]
    assert replay["methods"] == ["spiral", "random"]
    assert "policy.pt is missing" in replay["notes"]["matsmi"]
    open_page(browser, tmp_path / "site")
    notes = browser.find_element("id", "notes").text
    assert "partial grid" in notes and "matsmi-1mps-seed1" in notes
    assert "MATSMI: not replayed" in browser.find_element("id", "replay-missing").text
    learning = browser.find_element("id", "learning-1")
    assert colours(shoot(browser, tmp_path / "learning.png", learning)) > 20
    shoot(browser, tmp_path / "partial.png")
    assert severe(browser) == []


def test_grid_of_another_version_or_without_results_is_refused(half_grid, tmp_path):
    other = tmp_path / "other"
    shutil.copytree(half_grid, other)
    saved = yaml.safe_load((other / "grid.yaml").read_text())
    (other / "grid.yaml").write_text(yaml.safe_dump({**saved, "matsmi_version": "0.0.1"}))
    with pytest.raises(DataError, match=r"written by matsmi 0\.0\.1, this is matsmi"):
        write_report([other], tmp_path / "site")
    empty = tmp_path / "empty"
    empty.mkdir()
    (empty / "grid.yaml").write_text(yaml.safe_dump(saved))
    with pytest.raises(DataError, match="no finished trial"):
        write_report([empty], tmp_path / "site")
    assert not (tmp_path / "site").exists()


# ------------------------------------------------------------------- bad input
def test_a_folder_that_is_no_matsmi_output_is_refused(tmp_path, evaluated):
    with pytest.raises(ConfigError, match="is not a directory"):
        write_report([tmp_path / "missing"], tmp_path / "site")
    (tmp_path / "plain").mkdir()
    with pytest.raises(ConfigError, match="neither a matsmi reproduce output"):
        write_report([tmp_path / "plain"], tmp_path / "site")
    old = tmp_path / "old"
    shutil.copytree(evaluated["spiral"], old)
    (old / "results.json").unlink()
    with pytest.raises(ConfigError, match="older matsmi evaluate"):
        write_report([old], tmp_path / "site")
    result = CliRunner().invoke(app, ["report", str(tmp_path / "plain"), "--out", "x"])
    assert isinstance(result.exception, ConfigError)


def test_results_of_another_version_or_scenario_are_refused(tmp_path, evaluated):
    old = tmp_path / "old"
    shutil.copytree(evaluated["spiral"], old)
    doc = json.loads((old / "results.json").read_text())
    (old / "results.json").write_text(json.dumps({**doc, "matsmi_version": "0.0.1"}))
    with pytest.raises(DataError, match=r"written by matsmi 0\.0\.1"):
        write_report([old], tmp_path / "site")
    (old / "results.json").write_text("{not json")
    with pytest.raises(DataError, match="cannot be read as JSON"):
        write_report([old], tmp_path / "site")
    other = tmp_path / "bigger"
    shutil.copytree(evaluated["random"], other)
    doc = json.loads((other / "results.json").read_text())
    doc["config"]["env"]["area_m"] = 8000.0
    (other / "results.json").write_text(json.dumps(doc))
    with pytest.raises(ConfigError, match=r"hold different scenarios \(differ in env\.area_m\)"):
        write_report([evaluated["spiral"], other], tmp_path / "site")
    with pytest.raises(ConfigError, match="'spiral' at 1 m/s appears twice"):
        write_report([evaluated["spiral"], evaluated["spiral"]], tmp_path / "site")
    broken = tmp_path / "broken"
    shutil.copytree(evaluated["spiral"], broken)
    (broken / "episodes.csv").write_text("policy,episode\nspiral,0\n")
    with pytest.raises(DataError, match="has columns"):
        write_report([broken], tmp_path / "site")
    assert not (tmp_path / "site").exists()


def test_an_unusable_site_folder_is_refused_before_any_work(tmp_path, evaluated):
    a_file = tmp_path / "file.txt"
    a_file.write_text("x")
    with pytest.raises(ConfigError, match="is a file: give the path of a directory"):
        write_report([evaluated["spiral"]], a_file)
    with pytest.raises(ConfigError, match="is a file, not a directory"):
        write_report([evaluated["spiral"]], a_file / "site")
    with pytest.raises(ConfigError, match="is the directory being reported"):
        write_report([evaluated["spiral"]], evaluated["spiral"])


# ------------------------------------------------------------ plan files and hostile text
@pytest.fixture(scope="module")
def plan_path(tmp_path_factory) -> Path:
    """A small search plan of the tiny scenario (as tests/planning/test_plan.py makes one)."""
    from matsmi.planning.cache import plan_scenario
    from matsmi.planning.optimize import OptimizerSettings
    from matsmi.planning.plan_file import save_plan

    made = plan_scenario(
        load_scenario("tiny"),
        samples=200,
        seed=0,
        settings=OptimizerSettings(rounds=1, patrol_insets_m=(1500.0,)),
    )
    return save_plan(made, tmp_path_factory.mktemp("plan") / "base_plan.json")


@pytest.fixture(scope="module")
def plan_evaluated(plan_path, tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("plan-eval") / "plan"
    invoke(
        "evaluate", "--policy", str(plan_path), "--scenario", "tiny", "--episodes",
        str(EPISODES), "--seed", "0", "--out", str(out),
    )  # fmt: skip
    return out


def test_an_evaluated_plan_file_is_reported_and_replayed(plan_evaluated, plan_path, tmp_path):
    """Every evaluate output is reportable: a plan file's result names the file and its
    sha256, and the report flies that plan again (it used to refuse the policy name)."""
    import hashlib

    result = json.loads((plan_evaluated / "results.json").read_text())["results"][0]
    assert result["policy"] == "plan base_plan.json"
    assert result["plan_file"] == str(plan_path.resolve())
    assert result["plan_sha256"] == hashlib.sha256(plan_path.read_bytes()).hexdigest()
    paths = write_report([plan_evaluated], tmp_path / "site")
    replay = json.loads(paths[1].read_text())["replay"]["1"]
    assert replay["methods"] == ["plan base_plan.json"]
    csv_rows = list(csv.DictReader((plan_evaluated / "episodes.csv").open()))
    for k in replay["episode_ids"]:  # the plan is flown open-loop: the evaluated episode again
        ep = replay["episodes"]["plan base_plan.json"][str(k)]
        assert ep["matches_evaluation"] is True and ep["outcome"] == csv_rows[k]["outcome"]


def test_a_plan_file_changed_or_gone_since_its_evaluation(plan_evaluated, plan_path, tmp_path):
    moved = tmp_path / "plan"
    shutil.copytree(plan_evaluated, moved)
    doc = json.loads((moved / "results.json").read_text())
    changed = tmp_path / "changed.json"
    changed.write_text(plan_path.read_text() + "\n")
    doc["results"][0]["plan_file"] = str(changed)
    (moved / "results.json").write_text(json.dumps(doc))
    with pytest.raises(DataError, match=r"changed\.json' is not the file evaluated \(its sha256"):
        write_report([moved], tmp_path / "site")
    doc["results"][0]["plan_file"] = str(tmp_path / "gone.json")
    (moved / "results.json").write_text(json.dumps(doc))
    data = json.loads(write_report([moved], tmp_path / "site")[1].read_text())
    assert data["replay"]["1"]["methods"] == []
    assert "gone.json is missing" in data["replay"]["1"]["notes"]["plan base_plan.json"]


HOSTILE = (
    '<a href="https://evil.example">x</a>',
    "<b>bold</b>",
    '<span style="color:red;font-size:80px">big</span>',
)


def _rename_policy(folder: Path, old: str, new: str) -> None:
    """A hand-edited evaluate output: policy ``old`` renamed ``new`` in both its files."""
    doc = json.loads((folder / "results.json").read_text())
    for result in doc["results"]:
        if result["policy"] == old:
            result["policy"] = new
    (folder / "results.json").write_text(json.dumps(doc))
    with (folder / "episodes.csv").open(newline="") as fh:
        rows = list(csv.reader(fh))
    for row in rows[1:]:
        row[0] = new if row[0] == old else row[0]
    with (folder / "episodes.csv").open("w", newline="") as fh:
        csv.writer(fh, lineterminator="\n").writerows(rows)


def markup_in_plots(browser) -> list[str]:
    """Elements that markup in a label would make in the plots' SVG: links, bold or styled
    text (Plotly turns <a>, <b> and <span style> into <a> and styled <tspan>)."""
    return browser.execute_script(
        "return Array.from(document.querySelectorAll("
        "'svg a, svg b, svg span, svg tspan[style]'))"
        ".map((e) => e.outerHTML.slice(0, 200));"
    )


def plot_texts(browser) -> str:
    return browser.execute_script(
        "return Array.from(document.querySelectorAll('svg text')).map((t) => t.textContent)"
        ".join('\\n');"
    )


def test_hostile_labels_reach_the_page_as_plain_text(
    browser, evaluated, plan_evaluated, half_grid, tmp_path
):
    """Policy names in results.json and a run's config.yaml are shown literally: no link, no
    bold or styled text in any plot, no console error."""
    plan_dir, spiral_dir = tmp_path / "plan", tmp_path / "spiral"
    shutil.copytree(plan_evaluated, plan_dir)
    shutil.copytree(evaluated["spiral"], spiral_dir)
    _rename_policy(plan_dir, "plan base_plan.json", HOSTILE[0])
    _rename_policy(spiral_dir, "spiral", HOSTILE[1])
    write_report([plan_dir, spiral_dir], tmp_path / "site")
    open_page(browser, tmp_path / "site")
    assert markup_in_plots(browser) == []
    texts = plot_texts(browser)
    assert HOSTILE[0] in texts and HOSTILE[1] in texts  # legend and replay title, as written
    cells = [r.find_elements("tag name", "td")[0].text for r in browser.find_elements(
        "css selector", "#report-table tbody tr")]  # fmt: skip
    assert cells == list(HOSTILE[:2])
    assert HOSTILE[1] in browser.find_element("id", "replay-missing").text
    options = browser.find_elements("css selector", "#replay-method-a option")
    assert [o.text for o in options] == [HOSTILE[0]]
    assert browser.find_elements("css selector", "a[href^='https://evil']") == []
    shoot(browser, tmp_path / "hostile-evaluate.png")
    assert severe(browser) == []

    grid = tmp_path / "grid"
    shutil.copytree(half_grid, grid)
    run_config = grid / "trials" / "matsmi-1mps-seed0" / "run" / "config.yaml"
    saved = yaml.safe_load(run_config.read_text())
    saved["scenario"]["drift"]["target_speed"] = HOSTILE[2]
    run_config.write_text(yaml.safe_dump(saved))
    write_report([grid], tmp_path / "grid-site")
    open_page(browser, tmp_path / "grid-site")
    assert markup_in_plots(browser) == []
    assert f"MATSMI {HOSTILE[2]} m/s (1 seed)" in plot_texts(browser)
    shoot(browser, tmp_path / "hostile-grid.png")
    assert severe(browser) == []


def test_the_plain_text_check_finds_markup(browser, site):
    """The check above can fail: markup handed to Plotly unescaped is found."""
    open_page(browser, site)
    browser.execute_script(
        "const d = document.getElementById('detection-1');"
        "Plotly.relayout(d, {'title.text': arguments[0]});",
        "".join(HOSTILE),
    )
    assert len(markup_in_plots(browser)) == 3
