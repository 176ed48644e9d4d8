"""The package's shape: small concept modules, dependencies one way, one place where q enters MuJoCo.

Read from the source files (nothing is imported), so each test fails on the line that breaks
the rule.
"""

from __future__ import annotations

import ast
import json
import re
from pathlib import Path

import pytest

LIB = Path(__file__).resolve().parents[1] / "lib" / "armbook"
NOTEBOOKS = Path(__file__).resolve().parents[1] / "notebooks"

#: Data tables, not code: allowed to be long.
DATA_MODULES = {"armbook.glossary"}
MAX_LINES = 400

#: The upper layers, in order: a module may import from its own layer and the ones before it.
#: Everything else in armbook (the core and the concept modules) is layer 0.
LAYERS = {"armbook.studies": 1, "armbook.exercises": 2, "armbook.interactive": 3, "armbook.demos": 3,
          "armbook.export": 4, "armbook.live": 4, "armbook.live_specs": 4, "armbook.authoring": 4, "armbook.outline": 4,
          "armbook.translation": 4, "armbook.translation_checks": 4, "armbook.translate": 4}


def module_name(path: Path) -> str:
    return ".".join(("armbook", *path.relative_to(LIB).with_suffix("").parts)).removesuffix(".__init__")


MODULES = {module_name(p): p for p in sorted(LIB.rglob("*.py"))}


def layer(module: str) -> int:
    return max((n for prefix, n in LAYERS.items() if module == prefix or module.startswith(prefix + ".")), default=0)


def armbook_imports(path: Path) -> set[str]:
    """Every armbook module ``path`` imports, at the top or inside a function."""
    found = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.ImportFrom) and node.module and node.module.startswith("armbook") and node.level == 0:
            found.add(node.module)
            found |= {f"{node.module}.{a.name}" for a in node.names if f"{node.module}.{a.name}" in MODULES}
        elif isinstance(node, ast.Import):
            found |= {a.name for a in node.names if a.name.startswith("armbook")}
    return {m for m in found if m in MODULES}


GRAPH = {name: armbook_imports(path) - {name} for name, path in MODULES.items()}


@pytest.mark.parametrize("module", sorted(MODULES))
def test_every_module_is_small(module):
    lines = len(MODULES[module].read_text().splitlines())
    if module in DATA_MODULES:
        return
    assert lines <= MAX_LINES, f"{module} has {lines} lines; a concept module holds one concept (at most {MAX_LINES})"


def test_the_import_graph_has_no_cycles():
    state: dict[str, int] = {}  # 1: on the current path, 2: done

    def visit(module: str, path: list[str]) -> None:
        state[module] = 1
        for dep in sorted(GRAPH[module]):
            if dep == "armbook":
                continue
            if state.get(dep) == 1:
                cycle = path[path.index(dep):] + [dep] if dep in path else [module, dep]
                pytest.fail("import cycle: " + " -> ".join(cycle))
            if dep not in state:
                visit(dep, [*path, dep])
        state[module] = 2

    for module in sorted(GRAPH):
        if module not in state:
            visit(module, [module])


def test_imports_point_down_the_layers():
    upward = [f"{module} (layer {layer(module)}) imports {dep} (layer {layer(dep)})"
              for module, deps in GRAPH.items() for dep in deps if layer(dep) > layer(module)]
    assert not upward, "imports that point upwards:\n" + "\n".join(upward)


def test_demos_import_no_other_chapters_demo():
    demos = [m for m in GRAPH if m.startswith("armbook.demos.")]
    crossing = [f"{m} imports {d}" for m in demos for d in GRAPH[m] if d.startswith("armbook.demos.")]
    assert not crossing, crossing


def calls_in_lib(function: str) -> dict[str, int]:
    """Module -> number of calls of ``mujoco.<function>`` in its code (docstrings and comments aside)."""
    counts = {}
    for name, path in MODULES.items():
        n = sum(1 for node in ast.walk(ast.parse(path.read_text()))
                if isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute) and node.func.attr == function)
        if n:
            counts[name] = n
    return counts


def test_joint_values_enter_mujoco_in_one_place():
    """mj_kinematics runs in the arm-state object, in the view before it draws, in site_jacobian's
    ``recompute`` and after a base move; a private MjData is made only by the arm state and the loaders."""
    assert set(calls_in_lib("mj_kinematics")) <= {"armbook.arm", "armbook.view", "armbook.jacobian", "armbook.base"}
    assert set(calls_in_lib("MjData")) <= {"armbook.arm", "armbook.models", "armbook.base", "armbook.studies.ch06_jacobian"}
    writes = [name for name, path in MODULES.items() if re.search(r"data\.qpos\[[^\]]*\]\s*=[^=]", path.read_text())]
    assert writes == ["armbook.arm", "armbook.joints"], writes


def test_every_chapter_names_its_concept_modules_in_its_first_code_cell():
    for path in sorted(NOTEBOOKS.glob("[01][0-9]_*.ipynb")):
        if path.name.startswith("00_"):
            continue
        cells = [c for c in json.loads(path.read_text())["cells"] if c["cell_type"] == "code"]
        first = "".join(cells[0]["source"])
        match = re.search(r"^# Built on (.+?) \(this chapter's concept modules?\)$", first, re.M)
        assert match, f"{path.name}: the first code cell does not say which concept modules it is built on"
        for module in (m.strip() for m in match.group(1).split(",")):
            assert module in MODULES and layer(module) == 0, f"{path.name}: {module} is not a concept module"
            assert re.search(rf"^from {re.escape(module)} import ", first, re.M), f"{path.name}: does not import {module}"
