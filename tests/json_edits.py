"""Hypothesis edits of a JSON document: one value anywhere replaced by any JSON value (NaN and
huge integers included) or removed, for the tests that every reader of matsmi's JSON files
returns checked data or refuses the file in one line, never anything else."""

from __future__ import annotations

import copy
from typing import Any

from hypothesis import strategies as st

JSON_VALUES = st.recursive(
    st.none()
    | st.booleans()
    | st.integers(min_value=-(2**70), max_value=2**70)
    | st.floats(allow_nan=True, allow_infinity=True)
    | st.text(max_size=8),
    lambda inner: (
        st.lists(inner, max_size=3) | st.dictionaries(st.text(max_size=4), inner, max_size=3)
    ),
    max_leaves=6,
)


def places(doc: Any, prefix: tuple = ()) -> list[tuple]:
    """Every path in plain data: mapping keys and list indices, leaves and containers."""
    out = [prefix] if prefix else []
    if isinstance(doc, dict):
        for k, v in doc.items():
            out += places(v, (*prefix, k))
    elif isinstance(doc, list):
        for i, v in enumerate(doc[:3]):  # a long curve: its first points stand for it
            out += places(v, (*prefix, i))
    return out


def edited(doc: Any, data: st.DataObject) -> Any:
    """A copy of ``doc`` with one value, drawn from ``data``, replaced or removed."""
    doc = copy.deepcopy(doc)
    place = data.draw(st.sampled_from(places(doc)))
    parent = doc
    for key in place[:-1]:
        parent = parent[key]
    if data.draw(st.booleans()) and isinstance(parent, dict):
        del parent[place[-1]]
    else:
        parent[place[-1]] = data.draw(JSON_VALUES)
    return doc
