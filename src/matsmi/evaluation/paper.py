"""The paper's published numbers (Table 1, Sensors 2022, 22, 8562, §4.2), for side-by-side tables.

These are quoted from the paper, never produced by matsmi: ASSR in % and AST in steps, mean ±
the spread the paper reports, per target speed in m/s.
"""

PAPER_TABLE1: dict[float, dict[str, tuple[str, str]]] = {
    1.0: {"matsmi": ("83.5 ± 6.5", "182.3 ± 20.0"), "spiral": ("64.5 ± 6.5", "255.8 ± 25.5")},
    2.0: {"matsmi": ("78.5 ± 4.5", "189.2 ± 26.0"), "spiral": ("61.0 ± 6.0", "277.1 ± 28.9")},
    3.0: {"matsmi": ("65.5 ± 9.5", "226.2 ± 29.5"), "spiral": ("44.5 ± 5.5", "292.1 ± 21.5")},
}


def paper_rows(target_speed: float | None) -> dict[str, tuple[str, str]]:
    """The paper's Table 1 entries at this speed (empty if the paper has none)."""
    if target_speed is None:
        return {}
    return PAPER_TABLE1.get(float(target_speed), {})
