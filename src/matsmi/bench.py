"""Throughput benchmarks of the world and the PettingZoo env (``matsmi bench``).

Every figure is env-steps per second (one env-step = one step of one environment, all agents),
best of a few repeats, measured in the same run as a reference: PettingZoo's MPE
``simple_spread`` (package ``mpe2``) stepped the same way, so the ratio survives a noisy,
shared machine. Timings are reported, never asserted.
"""

from __future__ import annotations

import json
import os
import platform
import re
import time
from collections.abc import Callable
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

import numpy as np

from matsmi import __version__, make_env, make_world
from matsmi.files import atomic_write_text


def _best_rate(run: Callable[[], int], repeats: int) -> float:
    """Best env-steps/s over ``repeats`` calls of ``run`` (which returns env-steps done)."""
    best = 0.0
    for _ in range(repeats):
        start = time.perf_counter()
        done = run()
        best = max(best, done / (time.perf_counter() - start))
    return best


def world_rate(num_envs: int, steps: int, repeats: int, **overrides: Any) -> float:
    """Env-steps/s of the batched world under uniform random actions."""
    world = make_world(num_envs, seed=0, **overrides)
    world.reset(0)
    actions = np.random.default_rng(0).uniform(-1, 1, (8, num_envs, world.num_agents, 2))

    def run() -> int:
        for k in range(steps):
            world.step(actions[k % 8])
        return steps * num_envs

    run()  # warm-up
    return _best_rate(run, repeats)


def torchrl_env_rate(num_envs: int, steps: int, repeats: int, **overrides: Any) -> float:
    """Env-steps/s of :func:`matsmi.make_torchrl_env` under the same actions as
    :func:`world_rate`, stepped as TorchRL's rollouts and collectors do
    (``step_and_maybe_reset``: the step, then the partial reset of finished environments)."""
    import torch

    from matsmi import make_torchrl_env

    env = make_torchrl_env(num_envs, seed=0, **overrides)
    n = env.world.num_agents
    actions = torch.from_numpy(
        np.random.default_rng(0).uniform(-1, 1, (8, num_envs, n, 2)).astype(np.float32)
    )
    state = {"td": env.reset()}

    def run() -> int:
        td = state["td"]
        for k in range(steps):
            td.set(("agents", "action"), actions[k % 8])
            _, td = env.step_and_maybe_reset(td)
        state["td"] = td
        return steps * num_envs

    run()  # warm-up
    return _best_rate(run, repeats)


def parallel_env_rate(env, steps: int, repeats: int) -> float:
    """Env-steps/s of a PettingZoo ParallelEnv under random actions, resetting when done."""
    env.reset(seed=0)
    rng = np.random.default_rng(0)
    spaces = {a: env.action_space(a) for a in env.possible_agents}
    table = {
        a: rng.uniform(s.low, s.high, (64, *s.shape)).astype(s.dtype) for a, s in spaces.items()
    }

    def run() -> int:
        for k in range(steps):
            if not env.agents:
                env.reset()
            env.step({a: table[a][k % 64] for a in env.agents})
        return steps

    run()
    return _best_rate(run, repeats)


def mpe_rate(steps: int, repeats: int) -> float | None:
    """Reference: MPE simple_spread (continuous actions), or None without ``mpe2``.

    ``mpe2`` 1.2 renamed ``simple_spread_v3`` to ``simple_spread_v4`` (the same task); the
    newer name is used when present.
    """
    try:
        from mpe2 import simple_spread_v4 as simple_spread
    except ImportError:
        try:
            from mpe2 import simple_spread_v3 as simple_spread
        except ImportError:
            return None
    env = simple_spread.parallel_env(N=4, max_cycles=400, continuous_actions=True)
    return parallel_env_rate(env, steps, repeats)


def machine() -> str:
    cpu = platform.processor() or platform.machine()
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return f"{cpu}, {os.cpu_count()} cores, Python {platform.python_version()}"


def run_benchmarks(
    *,
    quick: bool = False,
    json_path: Path | None = None,
    markdown_path: Path | None = None,
    echo: Callable[[str], None] = print,
) -> dict[str, Any]:
    """Measure, print, and optionally save every figure; returns them as a dict."""
    steps = 50 if quick else 300
    repeats = 2 if quick else 3
    rows: list[tuple[str, float | None, str]] = []
    reference = mpe_rate(steps * 4, repeats)
    rows.append(("MPE simple_spread ParallelEnv (reference)", reference, "-"))
    pz = parallel_env_rate(make_env(), steps * 4, repeats)
    rows.append(("matsmi PettingZoo env, coords", pz, ">= 10 000"))
    pz_matsmi = parallel_env_rate(make_env(observation="matsmi"), steps * 4, repeats)
    rows.append(("matsmi PettingZoo env, matsmi obs", pz_matsmi, "-"))
    for num_envs in (1, 64, 1024):
        rate = world_rate(num_envs, steps if num_envs > 1 else steps * 4, repeats)
        rows.append(
            (
                f"batched world, coords, {num_envs} envs",
                rate,
                ">= 250 000" if num_envs == 1024 else "-",
            )
        )
    coords_1024 = rows[-1][1]
    for cell_m, grid in ((1_000.0, "20x20"), (500.0, "40x40")):
        rate = world_rate(1024, steps, repeats, observation="matsmi", cell_m=cell_m)
        goal = ">= 250 000; <= 2x coords cost" if grid == "20x20" else "-"
        rows.append((f"batched world, matsmi obs, {grid} map, 1024 envs", rate, goal))
    world = make_world(1024, observation="matsmi")
    world.reset(0)
    memory_mb = world.memory_bytes() / 1e6

    figures = {
        "date": datetime.now(UTC).strftime("%Y-%m-%d"),
        "machine": machine(),
        "matsmi_version": __version__,
        "steps_per_repeat": steps,
        "env_steps_per_s": {name: rate for name, rate, _ in rows},
        "world_memory_mb_1024_envs_matsmi": memory_mb,
    }
    name_w = max(len(r[0]) for r in rows)
    echo(f"{'benchmark':<{name_w}}  {'env-steps/s':>12}  {'x MPE':>7}  goal")
    for name, rate, goal in rows:
        shown = "n/a" if rate is None else f"{rate:,.0f}"
        ratio = "-" if rate is None or not reference else f"{rate / reference:.1f}"
        echo(f"{name:<{name_w}}  {shown:>12}  {ratio:>7}  {goal}")
    matsmi_20 = figures["env_steps_per_s"]["batched world, matsmi obs, 20x20 map, 1024 envs"]
    if coords_1024:
        echo(f"matsmi obs cost vs coords at 20x20, 1024 envs: {coords_1024 / matsmi_20:.2f}x")
        figures["matsmi_cost_ratio_20x20"] = coords_1024 / matsmi_20
    echo(f"world memory at 1024 envs (matsmi obs): {memory_mb:.1f} MB (goal < 50 MB)")
    if json_path is not None:
        atomic_write_text(json_path, json.dumps(figures, indent=2))
    if markdown_path is not None:
        _write_markdown(markdown_path, figures, rows, reference, quick)
    return figures


def write_markdown_section(
    path: Path, title: str, command: str, about: str, table: list[str], after: list[str]
) -> None:
    """Write a dated benchmark section into ``path``: a heading ``### {title}, {today}``, the
    command, a line about the machine and the run, a table and closing lines.

    The section replaces the one of the same title (from its heading to the next heading of
    level 3 or above), so the file keeps one current table per figure and earlier runs live in
    git history; a new title is appended at the end. The page's index row of that title, if it
    has one, follows: its link to the new heading's anchor, its date, and one more run recorded
    before (a stale anchor was a dead link)."""
    date = datetime.now(UTC).strftime("%Y-%m-%d")
    lines = [f"### {title}, {date}", "", f"Command: `{command}`  ", about, "", *table]
    if after:
        lines += ["", *after]
    section = "\n".join(lines) + "\n"
    text = path.read_text() if path.exists() else ""
    path.parent.mkdir(parents=True, exist_ok=True)
    text = _replace_section(text, title, section)
    atomic_write_text(path, _update_index_row(text, title, date))


def heading_anchor(heading: str) -> str:
    """GitHub's anchor of a Markdown heading: lower case, punctuation dropped, spaces to '-'."""
    return re.sub(r"[^\w\- ]", "", heading.strip().lower()).replace(" ", "-")


def _update_index_row(text: str, title: str, date: str) -> str:
    """``text`` with the index row ``| [title](#anchor) | date | machine | runs before |``
    pointing at the section written on ``date``, its count of earlier runs one higher."""
    row = re.compile(
        rf"^\| \[{re.escape(title)}\]\(#[^)]*\) \| [^|]* \| (?P<machine>[^|]*) \| (?P<runs>\d+) \|$",
        re.MULTILINE,
    )
    found = row.search(text)
    if found is None:
        return text
    anchor = heading_anchor(f"{title}, {date}")
    runs = int(found["runs"]) + 1
    new = f"| [{title}](#{anchor}) | {date} | {found['machine']} | {runs} |"
    return text[: found.start()] + new + text[found.end() :]


_HEADING = re.compile(r"^#{1,3} ", re.MULTILINE)


def _replace_section(text: str, title: str, section: str) -> str:
    """``text`` with the section headed ``### {title}`` (dated or not) replaced by ``section``,
    or with ``section`` appended after a blank line where no heading has that title."""
    heading = re.compile(rf"^### {re.escape(title)}(, \d{{4}}-\d{{2}}-\d{{2}})?$", re.MULTILINE)
    found = heading.search(text)
    if found is None:
        return f"{text}\n{section}"
    following = _HEADING.search(text, found.end())
    end = len(text) if following is None else following.start()
    rest = text[end:]
    return text[: found.start()] + section + ("\n" + rest if rest else "")


def _write_markdown(
    path: Path,
    figures: dict[str, Any],
    rows: list[tuple[str, float | None, str]],
    reference: float | None,
    quick: bool,
) -> None:
    table = ["| benchmark | env-steps/s | x MPE | goal |", "| --- | ---: | ---: | --- |"]
    for name, rate, goal in rows:
        shown = "n/a" if rate is None else f"{rate:,.0f}"
        ratio = "-" if rate is None or not reference else f"{rate / reference:.1f}"
        table.append(f"| {name} | {shown} | {ratio} | {goal} |")
    after = []
    if "matsmi_cost_ratio_20x20" in figures:
        after.append(
            f"`matsmi` observation cost vs `coords` at 20x20, 1024 envs: "
            f"{figures['matsmi_cost_ratio_20x20']:.2f}x (goal <= 2x).  "
        )
    after.append(
        f"World memory at 1024 envs (`matsmi` observation, drift windows included): "
        f"{figures['world_memory_mb_1024_envs_matsmi']:.1f} MB (goal < 50 MB)."
    )
    write_markdown_section(
        path,
        "World throughput",
        f"matsmi bench{' --quick' if quick else ''} --markdown {path}",
        f"Machine: {figures['machine']}; matsmi {figures['matsmi_version']}.",
        table,
        after,
    )
