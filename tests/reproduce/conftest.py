"""Fixtures of the ``matsmi reproduce`` tests."""

from __future__ import annotations

import pytest


@pytest.fixture
def no_figures(monkeypatch) -> list:
    """Skip drawing a grid's figures, for tests of what a grid runs and reports rather than what
    it draws (the smoke grid's tests draw them): drawing takes most of a tiny grid's time. The
    list holds the output folder of every drawing skipped."""
    from matsmi.reproduce import report

    skipped: list = []
    monkeypatch.setattr(
        report, "write_figures", lambda grid, results, out: skipped.append(out) or []
    )
    return skipped
