"""The reader's write-it-yourself functions, taken from the stored notebooks, for the tests.

A test of a comparer must show that the notebook's own version passes and that a typical slip
in it fails. Rather than keep a copy of the cell in the test (which would go on passing after
the notebook changed), the test takes the functions from the notebook's cell itself; a planted
bug is a text replacement that must match the cell exactly once.
"""

from __future__ import annotations

import ast
from pathlib import Path

import nbformat

NOTEBOOKS = Path(__file__).resolve().parents[1] / "notebooks"


def reader_functions(notebook: str, names: tuple[str, ...], namespace: dict,
                     replace: tuple[tuple[str, str], ...] = ()) -> tuple:
    """The functions ``names`` as the code cell of ``notebook`` (a stem, e.g. "06_jacobian") that
    defines them writes them, with the planted bugs ``replace`` = ((old, new), ...).

    Only the cell's function definitions are run, with ``namespace`` as their globals (the names
    the functions use from earlier cells: ``np``, ``table``, ``lower``, ...).
    """
    cells = [c for c in nbformat.read(NOTEBOOKS / f"{notebook}.ipynb", as_version=4).cells if c.cell_type == "code"]
    source = next((c.source for c in cells if all(f"def {n}(" in c.source for n in names)), None)
    assert source is not None, f"{notebook} has no code cell that defines {names}"
    for old, new in replace:
        assert source.count(old) == 1, f"the planted bug {old!r} no longer matches the cell of {notebook}"
        source = source.replace(old, new)
    defs = [node for node in ast.parse(source).body if isinstance(node, ast.FunctionDef)]
    globals_ = dict(namespace)
    exec(compile(ast.Module(body=defs, type_ignores=[]), f"<{notebook}: write it yourself>", "exec"), globals_)
    return tuple(globals_[n] for n in names)
