"""docs/benchmarks.md keeps one current section per figure: a benchmark's new run replaces the
section of the same title instead of adding a dated duplicate (earlier runs live in git)."""

from __future__ import annotations

import re

from matsmi.bench import write_markdown_section

PAGE = """# Benchmarks

Intro.

### World throughput, 2026-12-17

Command: `old`

| old | table |

### Training throughput, MAPPO / IPPO against MADDPG, 2026-12-17

| ppo | table |

### Training throughput against its compute ceiling, 2026-12-17

| ceiling |
"""


def _write(path, title, table):
    write_markdown_section(path, title, "cmd", "Machine: here.", table, ["after."])


def test_a_new_run_replaces_the_section_of_its_title(tmp_path):
    path = tmp_path / "benchmarks.md"
    path.write_text(PAGE)
    _write(path, "World throughput", ["| new | table |"])
    _write(path, "Training throughput against its compute ceiling", ["| new ceiling |"])
    text = path.read_text()
    assert text.count("World throughput") == 1 and "| old | table |" not in text
    assert "| ceiling |" not in text and "| new ceiling |" in text
    assert "| ppo | table |" in text  # a title that only begins like another is left alone
    headings = re.findall(r"^### (.*?), \d{4}-\d{2}-\d{2}$", text, re.MULTILINE)
    assert headings == [
        "World throughput",
        "Training throughput, MAPPO / IPPO against MADDPG",
        "Training throughput against its compute ceiling",
    ]
    assert text.startswith("# Benchmarks\n\nIntro.\n\n### World throughput, ")
    assert "| new | table |\n\nafter.\n\n### Training throughput, MAPPO" in text


def test_a_new_title_is_appended_and_a_missing_file_made(tmp_path):
    path = tmp_path / "sub" / "benchmarks.md"
    _write(path, "Learner updates", ["| a |"])
    assert path.read_text().startswith("\n### Learner updates, ")
    _write(path, "Planner evaluation time", ["| b |"])
    _write(path, "Learner updates", ["| c |"])
    text = path.read_text()
    assert "| a |" not in text and text.index("| c |") < text.index("| b |")


def test_the_index_row_follows_the_new_section(tmp_path):
    """The page's index links each figure's dated heading: a new run moves the link to the new
    anchor and the date, and counts one more run recorded before."""
    path = tmp_path / "benchmarks.md"
    index = (
        "| figure | date | machine | runs recorded before (in git history) |\n"
        "| --- | --- | --- | ---: |\n"
        "| [World throughput](#world-throughput-2026-12-17) | 2026-12-17 | AMD EPYC | 5 |\n"
        "| [Search cases: drift, a pattern's step](#search-cases-drift-a-patterns-step-2026-12-20)"
        " | 2026-12-20 | AMD EPYC | 1 |\n"
    )
    path.write_text(PAGE.replace("Intro.\n", "Intro.\n\n" + index))
    _write(path, "Search cases: drift, a pattern's step", ["| new |"])
    text = path.read_text()
    (date,) = re.findall(r"^### Search cases: drift, a pattern's step, (\S+)$", text, re.MULTILINE)
    assert (
        f"| [Search cases: drift, a pattern's step](#search-cases-drift-a-patterns-step-{date}) "
        f"| {date} | AMD EPYC | 2 |"
    ) in text
    assert (
        "| [World throughput](#world-throughput-2026-12-17) | 2026-12-17 | AMD EPYC | 5 |" in text
    )
