"""The specs of the HTML book's live views: what each live demo hands the page script.

One builder per live demo of :data:`armbook.live.LIVE`, from the demo call's arguments (bound to
the demo function's signature at build time): the model, the sliders with JupyterLab's names,
ranges and units, the start configuration, the camera, the readouts, and whatever the demo
computes in Python and the page only draws (a self-motion path, the closed-form IK solutions).
"""

from __future__ import annotations

import inspect
import math

import numpy as np

from armbook.arm import ArmState
from armbook.joints import Joint, scalar_joints
from armbook.language import tr
from armbook.live_text import SINGULARITY_KINDS, page_text

ARM_JOINTS = ["j1", "j2", "j3", "j4", "j5", "j6"]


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


def explorer_spec(args: dict) -> dict:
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


def dh_frames_spec(args: dict) -> dict:
    from armbook.view import FreeCamera

    camera = args["camera"] or FreeCamera(lookat=(-0.15, 0.0, 0.42), distance=1.25, azimuth=30.0, elevation=-20.0)
    spec = arm_spec(_arm("arm6", joints=ARM_JOINTS), tr("FK of the 6-axis arm, live"), camera)
    spec["note"] = tr("The DH frames are drawn in the pre-rendered frames below; the live view shows MuJoCo's FK.")
    return spec


def base_frames_spec(args: dict) -> dict:
    from armbook.base import MovableBase
    from armbook.demos.frames import BASE_CAMERA, BASE_FADE, BASE_FRAMES, BASE_SLIDERS, PICK_MARKER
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
                    "frames": [{"frame": f, "length": length, "radius": width / 2, "alpha": alpha}
                               for f, length, width, alpha in BASE_FRAMES],
                    "pick_marker": {"radius": PICK_MARKER[0], "rgba": list(PICK_MARKER[1])}}
    return spec


def jacobian_spec(args: dict) -> dict:
    from armbook.demos.jacobian import AXIS_RGBA, ELLIPSOID_RGBA, VELOCITY_SCALE

    spec = arm_spec(_arm("arm6", args["keyframe"], joints=ARM_JOINTS), tr("The Jacobian of the 6-axis arm, live"), "iso",
                    readouts=("pose", "sigma"), width=args["width"], height=args["height"])
    spec["ellipsoid"] = {"scale": VELOCITY_SCALE, "rgba": list(ELLIPSOID_RGBA), "axes_rgba": [list(c) for c in AXIS_RGBA]}
    return spec


def singularity_spec(args: dict) -> dict:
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


def follow_spec(args: dict) -> dict:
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


def solutions_spec(args: dict) -> dict:
    from armbook.ik_analytic import SphericalWristIK

    arm = _arm("arm6", joints=ARM_JOINTS)
    result = SphericalWristIK(arm.model, "end_effector").solve(np.array(args["T_world_tcp"], dtype=float))
    Q = np.array([s.q for s in result.solutions])
    arm.update_unchecked(Q[0])
    spec = arm_spec(arm, tr("The analytic solutions for the target pose, drawn by MuJoCo in your browser"),
                    args["camera"])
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


def tip_trace_spec(args: dict) -> dict:
    from armbook.workspace import raster_2link

    arm = _arm(args["model_name"], site="tip")
    spec = arm_spec(arm, tr("The planar arm, live"), "side")
    path = raster_2link(args["n_explore"], arm.lower, arm.upper)
    spec["sliders"].append(path_slider("explore", tr("explore step"), range(len(path)), path, arm.joints, 0, 0,
                                       trace_between=True))
    spec["site"], spec["trace"] = "tip", True
    return spec


def self_motion_spec(args: dict) -> dict:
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
