"""The plan cache when it cannot be used: a damaged entry is planned again, an unwritable cache
is warned of before the work and the plan used uncached, and two writers of one key both
succeed."""

from __future__ import annotations

import contextlib
import copy
import dataclasses
import json
import multiprocessing
import os
import re
from pathlib import Path

import numpy as np
import pytest
from cli_helpers import run
from hypothesis import given, settings
from hypothesis import strategies as st
from json_edits import edited

from matsmi.config import load_scenario
from matsmi.errors import ConfigError, DataError
from matsmi.planning import cache
from matsmi.planning.cache import cached_plan, plan_key, plan_scenario
from matsmi.planning.optimize import OptimizerSettings
from matsmi.planning.plan_file import _checksum, load_plan, read_plan, save_plan

SMALL = OptimizerSettings(rounds=1, patrol_insets_m=(1500.0,))
SAMPLES = 40


@pytest.fixture(scope="module")
def planned():
    """The tiny scenario and a small plan of it (planned once for the module)."""
    config = load_scenario("tiny")
    return config, plan_scenario(config, samples=SAMPLES, settings=SMALL)


@pytest.fixture
def plans(planned, monkeypatch, capsys):
    """Planning replaced by the module's plan; each call records what stderr held by then."""
    _, plan_file = planned
    calls: list[str] = []

    def plan(*args, **kwargs):
        calls.append(capsys.readouterr().err)
        return plan_file

    monkeypatch.setattr(cache, "plan_scenario", plan)
    return calls


def _entry(tmp_path: Path, config) -> Path:
    key = plan_key(config, SAMPLES, 0, SMALL)
    return tmp_path / "cache" / "plans" / f"{key}.json"


def _tree(folder: Path) -> list[str]:
    return sorted(str(p.relative_to(folder)) for p in folder.rglob("*"))


def _unwritable_cache(tmp_path: Path, kind: str) -> Path:
    if kind == "dev-null":
        return Path("/dev/null")
    if kind == "under-a-file":
        (tmp_path / "a-file").write_text("mine")
        return tmp_path / "a-file" / "cache"
    if os.geteuid() == 0:  # root writes through file modes: /proc refuses even root
        return Path("/proc/matsmi-cache")
    folder = tmp_path / "read-only"
    folder.mkdir(mode=0o555)
    return folder


@pytest.mark.parametrize("kind", ["dev-null", "under-a-file", "read-only"])
def test_an_unwritable_cache_is_warned_of_before_the_work_and_the_plan_used(
    planned, plans, monkeypatch, capsys, tmp_path, kind
):
    config, plan_file = planned
    folder = _unwritable_cache(tmp_path, kind)
    monkeypatch.setenv("MATSMI_CACHE_DIR", str(folder))
    before = _tree(tmp_path)
    got, path, hit = cached_plan(config, samples=SAMPLES, settings=SMALL)
    assert not hit and got.predicted == plan_file.predicted
    assert len(plans) == 1
    warning = plans[0].strip()  # stderr before the planning began
    assert warning.startswith(f"warning: plan cache entry {str(path)!r} cannot be written: ")
    assert warning.endswith(
        "; the plan is made and used without being cached (set MATSMI_CACHE_DIR to a "
        "writable folder to keep it)"
    )
    assert capsys.readouterr().err == ""  # one warning only
    assert _tree(tmp_path) == before


def test_an_entry_that_is_a_directory_is_left_alone_and_the_plan_used(
    planned, plans, monkeypatch, tmp_path
):
    config, _ = planned
    monkeypatch.setenv("MATSMI_CACHE_DIR", str(tmp_path / "cache"))
    entry = _entry(tmp_path, config)
    (entry / "inside").mkdir(parents=True)
    _, path, hit = cached_plan(config, samples=SAMPLES, settings=SMALL)
    assert path == entry and not hit and entry.is_dir() and (entry / "inside").is_dir()
    assert (
        plans[0]
        .strip()
        .startswith(
            f"warning: plan cache entry {str(entry)!r} is a directory: give the path of a file; "
            "the plan is made and used without being cached"
        )
    )


def _nan_pod(text: str) -> str:
    doc = json.loads(text)
    doc["predicted"]["pod"] = float("nan")
    return json.dumps(doc)


def _edited(plan_file, **predicted) -> str:
    """An entry edited consistently: its checksum matches what it holds."""
    edited = dataclasses.replace(plan_file, predicted={**plan_file.predicted, **predicted})
    return json.dumps(edited.document())


@pytest.mark.parametrize(
    ("damage", "named"),
    [
        (lambda text, plan: "{not json", ["not valid JSON"]),
        (lambda text, plan: _nan_pod(text), ["NaN"]),
        (lambda text, plan: _edited(plan, pod="high"), ["pod", "'high'"]),
        (lambda text, plan: _edited(plan, pod=7.0), ["pod", "7.0"]),
        (lambda text, plan: _edited(plan, pod_curve=[0.5]), ["curve"]),
        (
            lambda text, plan: json.dumps(dataclasses.replace(plan, samples=3).document()),
            ["planned on 3 futures of seed 0"],
        ),
    ],
)
def test_a_damaged_entry_is_planned_again_and_replaced(
    planned, plans, monkeypatch, capsys, tmp_path, damage, named
):
    config, plan_file = planned
    monkeypatch.setenv("MATSMI_CACHE_DIR", str(tmp_path / "cache"))
    entry = _entry(tmp_path, config)
    save_plan(plan_file, entry)
    entry.write_text(damage(entry.read_text(), plan_file))
    _, path, hit = cached_plan(config, samples=SAMPLES, settings=SMALL)
    assert path == entry and not hit and len(plans) == 1
    assert plans[0].startswith(f"warning: plan cache entry {str(entry)!r} is damaged (")
    assert plans[0].strip().endswith("): planning it again")
    assert all(word.lower() in plans[0].lower() for word in named), plans[0]  # what is wrong
    again, _, hit = cached_plan(config, samples=SAMPLES, settings=SMALL)
    assert hit and len(plans) == 1 and again.predicted == plan_file.predicted
    assert capsys.readouterr().err == ""


def test_a_hit_stored_by_another_scenario_of_the_key_records_the_callers_scenario(
    planned, plans, monkeypatch, tmp_path
):
    """Scenarios that differ only in name and reward share one plan; the plan a hit gives
    records the caller's scenario, as the plan a miss gives does, not the one that stored it."""
    config, _ = planned
    other = config.replace(name="tiny-renamed", reward="belief")
    assert plan_key(other, SAMPLES, 0, SMALL) == plan_key(config, SAMPLES, 0, SMALL)
    monkeypatch.setenv("MATSMI_CACHE_DIR", str(tmp_path / "cache"))
    stored, _, hit = cached_plan(config, samples=SAMPLES, settings=SMALL)
    assert not hit and stored.scenario["name"] == "tiny"
    given_back, _, hit = cached_plan(other, samples=SAMPLES, settings=SMALL)
    assert hit and len(plans) == 1
    assert given_back.scenario == json.loads(json.dumps(other.to_dict()))
    assert given_back.scenario["name"] == "tiny-renamed"
    steps = config.env.max_steps
    assert np.array_equal(given_back.plan.positions_m(steps), stored.plan.positions_m(steps))
    assert given_back.predicted == stored.predicted


def test_two_writers_of_one_key_both_succeed(planned, monkeypatch, tmp_path):
    """Processes that plan one key and finish at the same moment write the entry together
    (a few rounds, as a race shows only sometimes): every one succeeds."""
    config, plan_file = planned
    monkeypatch.setenv("MATSMI_CACHE_DIR", str(tmp_path / "cache"))
    context = multiprocessing.get_context("fork")
    writers, rounds = 4, 5
    entry = _entry(tmp_path, config)
    for _ in range(rounds):
        together = context.Barrier(writers)

        def plan(*args, together=together, **kwargs):
            together.wait(timeout=30)
            return plan_file

        monkeypatch.setattr(cache, "plan_scenario", plan)

        def write() -> None:
            warnings: list[str] = []
            cache._warn = warnings.append  # in this child only: a writer that fell back warns
            _, path, hit = cached_plan(config, samples=SAMPLES, settings=SMALL)
            os._exit(0 if (path, hit, warnings) == (entry, False, []) else 3)

        processes = [context.Process(target=write) for _ in range(writers)]
        for process in processes:
            process.start()
        for process in processes:
            process.join(timeout=60)
        assert [p.exitcode for p in processes] == [0] * writers
        assert read_plan(entry).predicted == plan_file.predicted
        assert [p.name for p in entry.parent.iterdir()] == [entry.name]  # no temporary left
        entry.unlink()


def test_cli_plan_with_an_unwritable_cache_writes_the_plan_and_warns(
    planned, plans, monkeypatch, tmp_path
):
    monkeypatch.setenv("MATSMI_CACHE_DIR", "/dev/null")
    out = tmp_path / "plan.json"
    proc = run("plan", "--scenario", "tiny", "--samples", str(SAMPLES), "--out", str(out))
    assert read_plan(out).predicted == planned[1].predicted
    assert "warning: plan cache entry '/dev/null/plans/" in plans[0] + proc.stderr
    assert "wrote" in proc.stdout


# ------------------------------------------------- any edit of a plan file or a cache entry


def signed(doc, data):
    """Mostly with the checksum made anew, as a deliberate edit would: the checks behind the
    checksum are what is tested."""
    if isinstance(doc, dict) and data.draw(st.integers(0, 4)) > 0:
        with contextlib.suppress(TypeError, ValueError):  # keys json cannot sort or write
            doc["checksum"] = _checksum(doc)
    return doc


@pytest.fixture(scope="module")
def plan_doc(planned, tmp_path_factory) -> dict:
    path = tmp_path_factory.mktemp("plan") / "plan.json"
    save_plan(planned[1], path)
    return json.loads(path.read_text())


@pytest.mark.filterwarnings("ignore:plan file .* was planned for")  # edited scenario fields
@settings(max_examples=25, deadline=None)
@given(data=st.data())
def test_a_plan_file_with_any_edit_is_flown_or_refused_in_one_line(
    planned, plan_doc, tmp_path_factory, data
):
    """Any one value of a valid plan file replaced (or removed): it is read and flown, or
    refused with a DataError / ConfigError of one line, never another exception."""
    from matsmi.evaluation.evaluate import evaluate

    config, _ = planned
    path = tmp_path_factory.mktemp("edit") / "plan.json"
    path.write_text(json.dumps(signed(edited(plan_doc, data), data)))
    try:
        load_plan(path, config)
        result = evaluate(str(path), config, episodes=2, seed=0)
    except (ConfigError, DataError) as exc:
        assert "\n" not in str(exc)
        return
    assert 0.0 <= result.summary["assr"] <= 1.0


@pytest.mark.parametrize("starts", [[], [[0.0, 0.0]], [[0.0, 0.0, 0.0]] * 4])
def test_starts_of_another_shape_are_refused_naming_the_shape(planned, plan_doc, tmp_path, starts):
    """Found by the test above: ``starts_m: []`` (re-signed) reached numpy's broadcasting."""
    doc = copy.deepcopy(plan_doc)
    doc["starts_m"] = starts
    doc["checksum"] = _checksum(doc)
    path = tmp_path / "plan.json"
    path.write_text(json.dumps(doc))
    shape = np.asarray(starts, dtype=float).shape
    with pytest.raises(
        DataError,
        match=re.escape(
            f"starts_m must hold one (x_m, y_m) pair per route (4 routes), not an array of "
            f"shape {shape}"
        ),
    ):
        load_plan(path, planned[0])


@settings(max_examples=25, deadline=None)
@given(data=st.data())
def test_a_cache_entry_with_any_edit_is_used_or_planned_again(
    planned, plan_doc, tmp_path_factory, data
):
    """Any one value of a cache entry replaced (or removed): the entry is used, or planned
    again with one warning line; never an exception."""
    config, plan_file = planned
    folder = tmp_path_factory.mktemp("cache")
    entry = folder / "plans" / f"{plan_key(config, SAMPLES, 0, SMALL)}.json"
    entry.parent.mkdir()
    entry.write_text(json.dumps(signed(edited(plan_doc, data), data)))
    warnings: list[str] = []
    with pytest.MonkeyPatch.context() as patch:
        patch.setenv("MATSMI_CACHE_DIR", str(folder))
        patch.setattr(cache, "plan_scenario", lambda *_a, **_k: plan_file)
        patch.setattr(cache, "_warn", warnings.append)
        got, path, hit = cached_plan(config, samples=SAMPLES, settings=SMALL)
    assert path == entry
    if hit:
        assert warnings == []
    else:
        assert len(warnings) == 1 and "\n" not in warnings[0]
        assert got.predicted == plan_file.predicted
