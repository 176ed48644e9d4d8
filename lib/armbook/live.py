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
a literal) cannot be reproduced that way: it stays pre-rendered, and its page says why.

:data:`LIVE` lists the demos that run live; :data:`PRE_RENDERED` the ones that stay
pre-rendered, each with the reason.
"""

from __future__ import annotations

import ast
import html
import inspect
import json
import math
import re
import shutil
from collections.abc import Callable
from pathlib import Path

import numpy as np

from armbook.arm import ArmState
from armbook.interactive import INPUTS_CLASS
from armbook.joints import Joint, scalar_joints
from armbook.language import tr
from armbook.live_text import COMPUTED_ARGUMENTS, PRE_RENDERED, SINGULARITY_KINDS, page_text
from armbook.models import MODELS_DIR

STATIC_DIR = Path(__file__).resolve().parent / "static"
BUNDLE = "armbook-live.js"
MODELS_JS = "armbook-models.js"
LOADER_JS = "armbook-live-loader.js"
ARM_JOINTS = ["j1", "j2", "j3", "j4", "j5", "j6"]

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


# --- the parts of a spec ----------------------------------------------------------------------


def joint_slider_spec(joint: Joint, value: float) -> dict:
    """A slider as :func:`armbook.sliders.joint_slider` makes it: hinges in degrees, slides in metres."""
    if joint.kind == "hinge":
        return {"name": joint.name, "label": f"{joint.name} [deg]", "unit": "deg", "qpos": [joint.qpos_adr],
                "min": math.degrees(joint.lower), "max": math.degrees(joint.upper), "step": 0.5,
                "value": math.degrees(value), "decimals": 1}
    return {"name": joint.name, "label": f"{joint.name} [m]", "unit": "m", "qpos": [joint.qpos_adr],
            "min": joint.lower, "max": joint.upper, "step": 0.0005, "value": value, "decimals": 4}


def camera_spec(model, camera) -> dict:
    """A model camera by name, or a :class:`armbook.view.FreeCamera` with MuJoCo's free-camera fovy."""
    if isinstance(camera, str):
        return {"name": camera}
    return {"lookat": list(map(float, camera.lookat)), "distance": float(camera.distance),
            "azimuth": float(camera.azimuth), "elevation": float(camera.elevation),
            "fovy": float(model.vis.global_.fovy)}


def arm_spec(arm: ArmState, title: str, camera, *, extra_sliders=(), readouts=("pose",), width=480, height=360) -> dict:
    """The spec of a joint-slider view of ``arm``, starting at its current configuration."""
    spec = {"model": arm.model_name, "title": title, "text": page_text(), "site": "end_effector",
            "width": width, "height": height,
            "qpos": [float(v) for v in arm.data.qpos], "camera": camera_spec(arm.model, camera),
            "sliders": [joint_slider_spec(j, float(v)) for j, v in zip(arm.joints, arm.q)] + list(extra_sliders)}
    if "sigma" in readouts:
        spec["jac_dofs"] = [int(j.dof_adr) for j in arm.joints]
    return spec


# --- the live demos -------------------------------------------------------------------------


def _arm(model_name: str, keyframe: str | None = None, site: str = "end_effector", joints=None) -> ArmState:
    arm = ArmState.load(model_name, site=site, joints=joints, keyframe=keyframe)
    arm.model_name = model_name
    return arm


def _explorer(args: dict) -> dict:
    from armbook.demos.anatomy import FINGERS, WRIST_AXIS_RGBA

    arm = _arm("arm6", args["keyframe"], joints=ARM_JOINTS)
    fingers = scalar_joints(arm.model, list(FINGERS))
    ArmState(arm.model, None, list(FINGERS), arm.data).update([args["opening"]] * len(FINGERS))
    gripper = {"name": "gripper", "label": tr("gripper [m]"), "unit": "m", "qpos": [f.qpos_adr for f in fingers],
               "min": max(f.lower for f in fingers), "max": min(f.upper for f in fingers), "step": 0.0005,
               "value": float(args["opening"]), "decimals": 4}
    spec = arm_spec(arm, tr("The 6-axis arm, joint by joint"), "iso", extra_sliders=[gripper],
                    width=args["width"], height=args["height"])
    if args["show_wrist_axes"]:
        spec["lines"] = [{"joint": _joint_index(arm.model, name), "half": half, "radius": r, "rgba": list(rgba)}
                         for (name, rgba), half, r in zip(WRIST_AXIS_RGBA.items(), (0.17, 0.17, 0.27), (0.006, 0.006, 0.0042))]
    return spec


def _joint_index(model, name: str) -> int:
    from armbook.models import joint_id

    return int(joint_id(model, name))


def _dh_frames(args: dict) -> dict:
    from armbook.view import FreeCamera

    camera = args["camera"] or FreeCamera(lookat=(-0.15, 0.0, 0.42), distance=1.25, azimuth=30.0, elevation=-20.0)
    spec = arm_spec(_arm("arm6", joints=ARM_JOINTS), tr("FK of the 6-axis arm, live"), camera)
    spec["note"] = tr("The DH frames are drawn in the pre-rendered frames below; the live view shows MuJoCo's FK.")
    return spec


def _base_frames(args: dict) -> dict:
    from armbook.base import MovableBase
    from armbook.demos.frames import BASE_CAMERA, BASE_FADE, BASE_SLIDERS
    from armbook.models import name_to_id

    arm = _arm("arm6", args["keyframe"], joints=ARM_JOINTS)
    base = MovableBase(arm.model)
    spec = arm_spec(arm, tr("A moved base: the world, base and tool frames, live"), args["camera"] or BASE_CAMERA,
                    width=args["width"], height=args["height"])
    labels = {"x": tr("base x [m]"), "y": tr("base y [m]"), "yaw": tr("base yaw [deg]")}
    spec["sliders"] = [{"name": k, "label": labels[k], "unit": "deg" if k == "yaw" else "m", "base": i, "qpos": [],
                        "min": lo, "max": hi, "step": step, "value": 0.0, "decimals": 0 if k == "yaw" else 2}
                       for i, (k, (lo, hi, step)) in enumerate(BASE_SLIDERS.items())]
    spec["sliders"].append({**joint_slider_spec(arm.joints[0], float(arm.q[0])), "step": 1.0, "decimals": 0})
    spec["base"] = {"body": int(base.body), "pick": [float(v) for v in args["pick_base"]], "fade": BASE_FADE,
                    "fade_bodies": [int(base.body), int(name_to_id(arm.model, "body", "link1"))],
                    "frames": [{"frame": "world", "length": 0.45, "radius": 0.0035, "alpha": 0.8},  # as in JupyterLab
                               {"frame": "base", "length": 0.28, "radius": 0.007, "alpha": 1.0},
                               {"frame": "tool", "length": 0.12, "radius": 0.0045, "alpha": 1.0}]}
    return spec


def _jacobian(args: dict) -> dict:
    from armbook.demos.jacobian import AXIS_RGBA, ELLIPSOID_RGBA, VELOCITY_SCALE

    spec = arm_spec(_arm("arm6", args["keyframe"], joints=ARM_JOINTS), tr("The Jacobian of the 6-axis arm, live"), "iso",
                    readouts=("pose", "sigma"), width=args["width"], height=args["height"])
    spec["ellipsoid"] = {"scale": VELOCITY_SCALE, "rgba": list(ELLIPSOID_RGBA), "axes_rgba": [list(c) for c in AXIS_RGBA]}
    return spec


def _singularity(args: dict) -> dict:
    from armbook.studies.ch07_singularities import arm6_singular_poses
    from armbook.demos.singularity import ARM6_SLIDER_RANGE_DEG

    arm = _arm("arm6", joints=ARM_JOINTS)
    pose = arm6_singular_poses(arm.model)[args["kind"]]
    q = pose.q.copy()
    q[pose.joint] += math.radians(ARM6_SLIDER_RANGE_DEG / 2)  # where the JupyterLab slider starts
    arm.update(q)
    spec = arm_spec(arm, tr("The {kind} singularity, live", kind=tr(SINGULARITY_KINDS[args["kind"]])), args["camera"],
                    readouts=("pose", "sigma"))
    spec["note"] = tr("{why}: move {joint} towards {angle:.1f} deg.", why=pose.why, joint=arm.names[pose.joint],
                      angle=math.degrees(pose.q[pose.joint]))
    return spec


def _follow(args: dict) -> dict:
    from armbook.ik import STALL_PROGRESS, IKSolver

    arm = _arm("arm6", args["keyframe"])
    solver = IKSolver(arm.model, "end_effector")
    defaults = {k: p.default for k, p in inspect.signature(IKSolver.solve).parameters.items()}  # the demo passes none of these
    spec = arm_spec(arm, tr("Drag the target: DLS IK in the browser"), args["camera"])
    ranges = {"x": (-0.8, 0.8), "y": (-0.8, 0.8), "z": (-0.3, 1.0)}  # as armbook.demos.ik.follow_target
    spec["sliders"] = [{"name": k, "label": f"{k} [m]", "unit": "m", "target": i, "qpos": [], "min": lo, "max": hi,
                        "step": 0.01, "value": float(v), "decimals": 2}
                       for i, ((k, (lo, hi)), v) in enumerate(zip(ranges.items(), args["start"]))]
    spec["ik"] = {"target": [float(v) for v in args["start"]],
                  "qpos": [int(j.qpos_adr) for j in solver.joints], "dofs": [int(j.dof_adr) for j in solver.joints],
                  "joints": [{"name": j.name, "lower": float(lo), "upper": float(hi), "limited": bool(lim), "wraps": bool(w)}
                             for j, lo, hi, lim, w in zip(solver.joints, solver.lower, solver.upper, solver.limited, solver.wraps)],
                  "options": {"lam": float(args["lam"]), "alpha": float(args["alpha"]), "tol": float(args["tol"]),
                              **{"maxIter": defaults["max_iter"], "stallIter": defaults["stall_iter"],
                                 "maxStep": defaults["max_step"]}, "stallProgress": STALL_PROGRESS}}
    return spec


def _solutions(args: dict) -> dict:
    from armbook.demos.ik import CAMERA
    from armbook.ik_analytic import SphericalWristIK

    arm = _arm("arm6", joints=ARM_JOINTS)
    result = SphericalWristIK(arm.model, "end_effector").solve(np.array(args["T_world_tcp"], dtype=float))
    Q = np.array([s.q for s in result.solutions])
    arm.update_unchecked(Q[0])
    spec = arm_spec(arm, tr("The analytic solutions for the target pose, drawn by MuJoCo in your browser"),
                    args["camera"] if args["camera"] is not None else CAMERA)
    spec["sliders"].insert(0, path_slider("solution", tr("solution"), range(len(Q)), Q, arm.joints, 0, 0))
    spec["solutions"] = {"target": [float(v) for v in result.target[:3, 3]],
                         "names": [s.describe() for s in result.solutions],
                         "within_limits": [bool(s.within_limits) for s in result.solutions]}
    return spec


def path_slider(name: str, label: str, values, Q, joints, start: int, decimals: int, **extra) -> dict:
    """A slider over a stored path of configurations ``Q`` (one row per value), for the page script."""
    return {"name": name, "label": label, "unit": "", "qpos": [int(j.qpos_adr) for j in joints], "min": 0,
            "max": len(Q) - 1, "step": 1, "value": start, "start": start, "decimals": decimals,
            "values": [float(v) for v in values], "path": np.asarray(Q, dtype=float).tolist(), **extra}


def _tip_trace(args: dict) -> dict:
    from armbook.workspace import raster_2link

    arm = _arm(args["model_name"], site="tip")
    spec = arm_spec(arm, tr("The planar arm, live"), "side")
    path = raster_2link(args["n_explore"], arm.lower, arm.upper)
    spec["sliders"].append(path_slider("explore", tr("explore step"), range(len(path)), path, arm.joints, 0, 0,
                                       trace_between=True))
    spec["site"], spec["trace"] = "tip", True
    return spec


def _self_motion(args: dict) -> dict:
    from armbook.demos.redundancy import HOLD_RGBA
    from armbook.self_motion import SelfMotion

    arm = _arm("planar_3link", args["keyframe"], site="tip")
    motion = SelfMotion(arm.model, "tip", plane="xz")  # the library's projector (the reader's is a notebook function)
    path = motion.path(arm.q, args["direction"], h=args["h"], s_max=args["s_max"], correct=True)
    start = path.index(0.0)
    spec = arm_spec(arm, tr("Self-motion of the planar 3-link arm, live"), "side")
    spec["sliders"] = [path_slider("s", "s [rad]", path.s, path.Q, arm.joints, start, 2)]
    spec["site"] = "tip"
    spec["hold"] = {"p": [float(path.p_hold[0]), 0.0, float(path.p_hold[1])], "radius": 0.045,  # 0.035 in JupyterLab: inside the link
                    "rgba": list(HOLD_RGBA)}
    spec["note"] = tr("The path (corrected null-space steps) is integrated by armbook.self_motion when the book is built; "
                      "MuJoCo in this page draws each configuration and measures the tip's drift.")
    return spec


def _lazy(module: str, name: str) -> Callable:
    def get():
        import importlib

        return getattr(importlib.import_module(module), name)
    return get


#: Demo function -> (where it lives, the spec builder, the arguments the live view does without:
#: the reader's own functions, which change a readout in JupyterLab but not the arm).
LIVE = {
    "arm_explorer": (_lazy("armbook.demos.anatomy", "arm_explorer"), _explorer, ()),
    "base_frames_explorer": (_lazy("armbook.demos.frames", "base_frames_explorer"), _base_frames, ()),
    "arm6_dh_frames": (_lazy("armbook.demos.fk", "arm6_dh_frames"), _dh_frames, ("fk",)),
    "mujoco_tip_trace": (_lazy("armbook.demos.workspace", "mujoco_tip_trace"), _tip_trace, ()),
    "arm6_jacobian_demo": (_lazy("armbook.demos.jacobian", "arm6_jacobian_demo"), _jacobian, ()),
    "arm6_singularity_explorer": (_lazy("armbook.demos.singularity", "arm6_singularity_explorer"), _singularity, ()),
    "follow_target": (_lazy("armbook.demos.ik", "follow_target"), _follow, ()),
    "solution_browser": (_lazy("armbook.demos.ik", "solution_browser"), _solutions, ()),
    "self_motion_explorer": (_lazy("armbook.demos.redundancy", "self_motion_explorer"), _self_motion, ("projector",)),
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

