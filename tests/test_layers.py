"""Imports run one way: config -> sim -> envs / policies -> rl -> evaluation -> reproduce / cli.

A module may import (at the top or inside a function) only modules of its own layer or a lower
one, so the simulator never pulls in torch or the learners, and evaluating a planner never
loads the training code. docs/design.md ("Layers") lists the layers.
"""

from __future__ import annotations

import ast
from pathlib import Path

SRC = Path(__file__).resolve().parents[1] / "src" / "matsmi"

# Layer of each top-level module or package of matsmi (lower numbers are imported by higher).
LAYERS = {
    "errors": 0,
    "extras": 0,
    "files": 0,
    "config": 0,
    "memory": 0,
    "tensorfile": 0,
    "ocean": 1,
    "sim": 2,
    "render": 3,
    "envs": 3,
    "policies": 3,
    "planning": 3,
    "rl": 4,
    "evaluation": 5,
    "plots": 5,
    "webreport": 6,
    "reproduce": 6,
    "bench": 6,
    "cli": 7,
    "__main__": 7,
}


def _layer(module: str) -> int | None:
    parts = module.split(".")
    if parts[0] != "matsmi":
        return None
    if len(parts) == 1:
        return 0  # `from matsmi import __version__`: the package's own metadata
    return LAYERS.get(parts[1])


def _imports(path: Path) -> list[tuple[int, str]]:
    tree = ast.parse(path.read_text())
    found = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            found += [(node.lineno, alias.name) for alias in node.names]
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            if node.module == "matsmi":
                found += [(node.lineno, f"matsmi.{alias.name}") for alias in node.names]
            else:
                found.append((node.lineno, node.module))
    return found


def test_every_module_has_a_layer():
    missing = [
        p.name for p in SRC.iterdir() if (p.suffix == ".py" or p.is_dir()) and p.stem not in LAYERS
    ]
    assert not [
        m
        for m in missing
        if m not in ("__init__.py", "__pycache__", "configs", "data", "pretrained")
    ]


def test_imports_run_one_way():
    offences = []
    for path in SRC.rglob("*.py"):
        rel = path.relative_to(SRC)
        if rel.name == "__init__.py" and len(rel.parts) == 1:
            continue  # the package's front door: make_world / make_env / make_torchrl_env
        own = LAYERS[rel.parts[0].removesuffix(".py")]
        for line, module in _imports(path):
            layer = _layer(module)
            if layer is not None and layer > own:
                offences.append(f"{rel}:{line} imports {module} (layer {layer} > {own})")
    assert not offences, "\n".join(offences)
