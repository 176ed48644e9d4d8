"""Live MuJoCo views in the HTML book: which demos run live, and the spec each one hands the page.

The exported book runs real MuJoCo in the reader's browser (the official WebAssembly build,
bundled with three.js into ``armbook/static/armbook-live.js`` by ``web/build.mjs``). A live
view needs the facts that the WebAssembly bindings cannot give (their boolean arrays, such as
``jnt_limited``, do not bind) or that only the Python demo knows: the sliders with their names,
ranges and units as in JupyterLab, the start configuration, the camera and the readouts.

They are derived here **at build time**, from the stored notebook alone: :func:`attach_live`
finds each code cell whose stored output holds a pre-rendered scrubber, reads the demo call in
its source (``arm_explorer()``, ``follow_target(start=(...))``), binds its literal arguments
to the real function's signature (so the defaults are the function's own) and writes, next to
the scrubber, a ``<div class="armbook-live" data-spec=...>`` that the page script turns into
the live view. The scrubber stays, folded, as the fallback where WebGL or the script is
missing; the page says which of the two is showing. Nothing is re-executed, so the stored
outputs do not change. A call whose arguments are computed in the notebook (a variable, not
a literal) takes them from the inputs the demo stored with its scrubbers
(:attr:`armbook.interactive.Demo.inputs`); without them it stays pre-rendered, and its page
says why. The spec builders are in :mod:`armbook.live_specs`.

:data:`LIVE` lists the demos that run live; :data:`PRE_RENDERED` the ones that stay
pre-rendered, each with the reason.
"""

from __future__ import annotations

import ast
import html
import inspect
import json
import re
import shutil
from collections.abc import Callable
from pathlib import Path

import numpy as np

from armbook.interactive import INPUTS_CLASS
from armbook.joints import scalar_joints
from armbook.language import tr
from armbook.live_specs import (
    base_frames_spec,
    dh_frames_spec,
    explorer_spec,
    follow_spec,
    jacobian_spec,
    self_motion_spec,
    singularity_spec,
    solutions_spec,
    tip_trace_spec,
)
from armbook.live_text import COMPUTED_ARGUMENTS, PRE_RENDERED
from armbook.models import MODELS_DIR

STATIC_DIR = Path(__file__).resolve().parent / "static"
BUNDLE = "armbook-live.js"
MODELS_JS = "armbook-models.js"
LOADER_JS = "armbook-live-loader.js"

#: The page script, once per page: if the page has a live view, load the models, then the bundle.
LOADER = """(function () {
  var dir = document.currentScript.src.replace(/[^/]*$/, "");
  function missing() {  // the script is not in this copy of the book: say that the frames are pre-rendered
    document.querySelectorAll(".armbook-live").forEach(function (root) {
      root.dataset.state = "failed";
      root.querySelector(".armbook-live-status").textContent = JSON.parse(root.dataset.spec).text.no_script;
    });
  }
  function go() {
    if (!document.querySelector(".armbook-live")) return;
    ["%s", "%s"].forEach(function (name) {
      var s = document.createElement("script");
      s.src = dir + name;
      s.async = false;  // run in this order
      s.onerror = missing;
      document.head.appendChild(s);
    });
  }
  if (document.readyState === "loading") document.addEventListener("DOMContentLoaded", go); else go();
})();
""" % (MODELS_JS, BUNDLE)


def _lazy(module: str, name: str) -> Callable:
    def get():
        import importlib

        return getattr(importlib.import_module(module), name)
    return get


#: Demo function -> (where it lives, the spec builder, the arguments the live view does without:
#: the reader's own functions, which change a readout in JupyterLab but not the arm).
LIVE = {
    "arm_explorer": (_lazy("armbook.demos.anatomy", "arm_explorer"), explorer_spec, ()),
    "base_frames_explorer": (_lazy("armbook.demos.frames", "base_frames_explorer"), base_frames_spec, ()),
    "arm6_dh_frames": (_lazy("armbook.demos.fk", "arm6_dh_frames"), dh_frames_spec, ("fk",)),
    "mujoco_tip_trace": (_lazy("armbook.demos.workspace", "mujoco_tip_trace"), tip_trace_spec, ()),
    "arm6_jacobian_demo": (_lazy("armbook.demos.jacobian", "arm6_jacobian_demo"), jacobian_spec, ()),
    "arm6_singularity_explorer": (_lazy("armbook.demos.singularity", "arm6_singularity_explorer"), singularity_spec, ()),
    "follow_target": (_lazy("armbook.demos.ik", "follow_target"), follow_spec, ()),
    "solution_browser": (_lazy("armbook.demos.ik", "solution_browser"), solutions_spec, ()),
    "self_motion_explorer": (_lazy("armbook.demos.redundancy", "self_motion_explorer"), self_motion_spec, ("projector",)),
}


# --- from a stored notebook to live views ---------------------------------------------------------


class _NotLiteral:
    """An argument of the demo call that is not a literal (a reader's function, a variable)."""


def demo_call(source: str) -> tuple[str, dict] | None:
    """(name, arguments) of the first call of a live demo in a cell's source, bound to its signature.

    Literal arguments keep their value; others are a :class:`_NotLiteral`; missing ones get the
    function's own defaults. None when the cell calls no live demo (or does not parse).
    """
    try:
        tree = ast.parse(source)
    except SyntaxError:
        return None
    for node in ast.walk(tree):
        if not isinstance(node, ast.Call):
            continue
        name = node.func.id if isinstance(node.func, ast.Name) else getattr(node.func, "attr", None)
        if name not in LIVE:
            continue

        def value(expr):
            try:
                return ast.literal_eval(expr)
            except ValueError:
                return _NotLiteral()

        bound = inspect.signature(LIVE[name][0]()).bind(*map(value, node.args),
                                                        **{k.arg: value(k.value) for k in node.keywords if k.arg})
        bound.apply_defaults()
        return name, dict(bound.arguments)
    return None


def recorded_inputs(output_html: str) -> dict:
    """The inputs a demo stored with its scrubbers (:attr:`armbook.interactive.Demo.inputs`), or {}."""
    match = re.search(rf'<script type="application/json" class="{INPUTS_CLASS}">(.*?)</script>', output_html, re.S)
    return json.loads(match.group(1)) if match else {}


def live_html(spec: dict, fallback: str) -> str:
    """The live view's placeholder (the page script fills it) and the scrubbers folded under it."""
    note = f'<div class="armbook-live-note" style="font-size:90%">{html.escape(spec["note"])}</div>' if spec.get("note") else ""
    return (f'<div class="armbook-demo"><div class="armbook-live" data-state="pending" data-spec="{html.escape(json.dumps(spec))}" '
            'style="border:1px solid #9ab;padding:8px;margin:6px 0;max-width:980px">'
            f'<div style="font-weight:bold">{html.escape(spec["title"])}</div>'
            '<div class="armbook-live-status" style="font-size:90%;color:#555">'
            + html.escape(tr("Pre-rendered: the frames below were recorded in JupyterLab (a live view starts here "
                             "where JavaScript and WebGL are available).")) + "</div>"
            f'{note}<div class="armbook-live-view"></div></div>'
            '<details class="armbook-fallback" open><summary>'
            + html.escape(tr("Pre-rendered frames (recorded in JupyterLab)")) + "</summary>"
            f"{fallback}</details></div>")


def called_demo(source: str) -> str | None:
    """The name of the first demo of :data:`LIVE` or :data:`PRE_RENDERED` that a cell's source calls."""
    try:
        tree = ast.parse(source)
    except SyntaxError:
        return None
    for node in ast.walk(tree):
        if isinstance(node, ast.Call):
            name = node.func.id if isinstance(node.func, ast.Name) else getattr(node.func, "attr", None)
            if name in LIVE or name in PRE_RENDERED:
                return name
    return None


def prerendered_html(reason: str, fallback: str) -> str:
    """A demo that stays pre-rendered: its scrubbers, with a line that says so and why."""
    return ('<div class="armbook-prerendered-note" style="font-size:90%;color:#555;margin-top:6px">'
            + html.escape(tr("Pre-rendered only (no live view in the book: {reason}).", reason=reason))
            + f"</div>{fallback}")


def attach_live(nb) -> int:
    """Give every live demo's stored scrubber output of ``nb`` its live view, in place; return how many.

    The scrubbers of a demo in :data:`PRE_RENDERED` get a line that says why they stay the only form.
    """
    count = 0
    for cell in nb.cells:
        if cell.cell_type != "code":
            continue
        for out in cell.get("outputs", []):
            text = out.get("data", {}).get("text/html")
            if not text or "armbook-scrubber" not in "".join(text):
                continue
            name = called_demo(cell.source)
            if name in PRE_RENDERED:
                out["data"]["text/html"] = prerendered_html(tr(PRE_RENDERED[name]), "".join(text))
            elif name in LIVE:
                _, args = demo_call(cell.source)
                args.update({k: v for k, v in recorded_inputs("".join(text)).items()
                             if isinstance(args.get(k), _NotLiteral)})  # what the notebook computed, as the demo stored it
                computed = [k for k, v in args.items() if isinstance(v, _NotLiteral) and k not in LIVE[name][2]]
                if computed:
                    out["data"]["text/html"] = prerendered_html(tr(COMPUTED_ARGUMENTS, names=", ".join(computed)), "".join(text))
                    continue
                out["data"]["text/html"] = live_html(LIVE[name][1](args), "".join(text))
                count += 1
    return count


def models_js(folder: Path = MODELS_DIR) -> str:
    """Every MJCF model of the book as ``window.ARMBOOK_MODELS = {name: xml}``."""
    models = {p.stem: p.read_text(encoding="utf-8") for p in sorted(Path(folder).glob("*.xml"))}
    return "window.ARMBOOK_MODELS = " + json.dumps(models, sort_keys=True).replace("</", "<\\/") + ";\n"


def copy_live_static(static: Path) -> None:
    """Put the bundle, the models and the loader into the book's ``_static``."""
    bundle = STATIC_DIR / BUNDLE
    if not bundle.is_file():
        raise FileNotFoundError(f"{bundle} is missing: build it with `cd web && npm ci && node build.mjs`")
    shutil.copyfile(bundle, static / BUNDLE)
    (static / MODELS_JS).write_text(models_js(), encoding="utf-8")
    (static / LOADER_JS).write_text(LOADER, encoding="utf-8")


def random_configurations(model, n: int, seed: int = 0) -> np.ndarray:
    """``n`` qpos vectors of ``model`` with every scalar joint uniform in its range (the tests' FK check)."""
    rng = np.random.default_rng(seed)
    out = np.tile(np.array(model.qpos0, dtype=float), (n, 1))
    for j in scalar_joints(model):
        out[:, j.qpos_adr] = rng.uniform(j.lower, j.upper, n)
    return out

