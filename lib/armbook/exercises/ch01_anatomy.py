"""Exercises 1.1 and 1.2 (chapter 1, anatomy): which joints move a body, and counting a model's state.

Both checkers compile or load the model and read the truth from it with the chapter's own
helpers (:func:`armbook.anatomy.dof_table`, :func:`armbook.anatomy.joint_table`, the body tree),
so a wrong answer is compared with the numbers the usual miscounts give.
"""

from __future__ import annotations

import itertools

import mujoco
import numpy as np

from armbook._checks import finite_vector
from armbook.anatomy import dof_table, joint_table
from armbook.errors import InputTypeError, InputValueError
from armbook.exercises import Feedback, mark
from armbook.joints import names_list
from armbook.language import N_, tr
from armbook.models import body_id, load_model, names, site_id

#: Exercise 1.2: a small arm with a ball-joint shoulder, a three-finger gripper and a free parcel.
EXERCISE_1_2_XML = """
<mujoco model="exercise_1_2">
  <compiler angle="radian"/>
  <worldbody>
    <body name="turret" pos="0 0 0.1">
      <joint name="waist" type="hinge" axis="0 0 1"/>
      <geom type="cylinder" size="0.06 0.05"/>
      <body name="upper_arm" pos="0 0 0.1">
        <joint name="shoulder" type="ball"/>
        <geom type="capsule" fromto="0 0 0  0 0 0.3" size="0.03"/>
        <body name="forearm" pos="0 0 0.3">
          <joint name="elbow" type="hinge" axis="0 1 0"/>
          <geom type="capsule" fromto="0 0 0  0.25 0 0" size="0.025"/>
          <body name="hand" pos="0.25 0 0">
            <joint name="wrist" type="hinge" axis="1 0 0"/>
            <geom type="box" size="0.02 0.04 0.04"/>
            <site name="tcp" pos="0.09 0 0"/>
            <body name="finger_a" pos="0.05 0 0.03">
              <joint name="finger_a" type="slide" axis="0 0 1" range="0 0.02"/>
              <geom type="box" size="0.025 0.006 0.006"/>
            </body>
            <body name="finger_b" pos="0.05 0.026 -0.015">
              <joint name="finger_b" type="slide" axis="0 0.866 -0.5" range="0 0.02"/>
              <geom type="box" size="0.025 0.006 0.006"/>
            </body>
            <body name="finger_c" pos="0.05 -0.026 -0.015">
              <joint name="finger_c" type="slide" axis="0 -0.866 -0.5" range="0 0.02"/>
              <geom type="box" size="0.025 0.006 0.006"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="parcel" pos="0.45 0 0.05">
      <freejoint name="parcel_free"/>
      <geom type="box" size="0.05 0.05 0.05"/>
    </body>
  </worldbody>
</mujoco>
"""

#: The tool site of Exercise 1.2, and the slide joints that are the gripper's fingers.
EXERCISE_1_2 = {"tool_site": "tcp", "fingers": ("finger_a", "finger_b", "finger_c")}

#: Exercise 1.1: which joints move this body of arm6, and what is this joint's type and axis?
EXERCISE_1_1 = {"model": "arm6", "body": "finger_right", "joint": "finger_right"}

# What each miscount does to the widths MuJoCo gives (qpos width, qvel width) per joint kind.
_COUNT_SLIPS = {
    "nq": {
        "quat_as_rotation": N_("a quaternion joint was counted with its velocity width: a ball joint stores its "
                            "orientation as a unit quaternion, 4 numbers in qpos (3 in qvel), and a free joint "
                            "7 (3 position + 4 quaternion), not 6"),
        "ball_as_hinge": N_("the ball joint was counted as one number like a hinge; it turns about any axis and "
                         "stores a quaternion (4 numbers in qpos)"),
        "no_free": N_("the parcel's free joint is missing: qpos holds every joint of the model, not only the arm's"),
        "no_fingers": N_("the finger slides are missing: every joint of the model has its entries in qpos and qvel"),
    },
    "nv": {
        "quat_as_rotation": N_("a quaternion joint was counted with its position width: a ball joint's velocity is an "
                            "angular velocity, 3 numbers (not the quaternion's 4), and a free joint's 6, not 7"),
        "ball_as_hinge": N_("the ball joint was counted as one velocity like a hinge; it turns about any axis, so its "
                         "angular velocity has 3 components"),
        "no_free": N_("the parcel's free joint is missing: qvel holds every joint of the model, not only the arm's"),
        "no_fingers": N_("the finger slides are missing: every joint of the model has its entries in qpos and qvel"),
    },
    "tool_dof": {
        "with_fingers": N_("the finger slides were counted: they move the fingers, not the tool site (they are "
                        "not on the path from the world to the tcp's body)"),
        "with_free": N_("the parcel's free joint was counted: it moves the parcel, a separate branch of the tree"),
        "ball_as_hinge": N_("the ball joint was counted as one; it gives 3 independent rotations"),
        "ball_as_quat": N_("the ball joint was counted as 4 (its qpos width); a unit quaternion has only 3 "
                        "independent numbers, so it gives 3 degrees of freedom"),
    },
}


def _widths(row, quantity: str, slips: tuple[str, ...], on_path: set[str], fingers: set[str]) -> int:
    """How many numbers joint ``row`` adds to ``quantity`` when counted with ``slips``."""
    kind, nq, nv = row.kind, row.qpos_width, row.qvel_width
    if quantity == "tool_dof":
        if row.name in fingers:
            return nv if "with_fingers" in slips else 0
        if kind == "free":
            return nv if "with_free" in slips else 0
        if row.name not in on_path:
            return 0
        if kind == "ball":
            return 1 if "ball_as_hinge" in slips else nq if "ball_as_quat" in slips else nv
        return nv
    if kind == "free" and "no_free" in slips or row.name in fingers and "no_fingers" in slips:
        return 0
    width = nq if quantity == "nq" else nv
    if kind == "ball" and "ball_as_hinge" in slips:
        return 1
    if kind in ("ball", "free") and "quat_as_rotation" in slips:
        return nv if quantity == "nq" else nq
    return width


def state_counts(model: mujoco.MjModel, tool_site: str, fingers: tuple[str, ...] = (),
                 slips: tuple[str, ...] = ()) -> dict[str, int]:
    """nq, nv and the tool's degrees of freedom of ``model``, summed from :func:`dof_table`.

    The tool's DoF are the qvel widths of the joints on the path from the world to
    ``tool_site``'s body; ``slips`` (keys of the miscount tables) change the widths the way a
    miscount does, so the same sum gives the wrong answers the checker recognises.
    """
    body = int(model.site_bodyid[site_id(model, tool_site)])
    path = set()
    while body != 0:
        path |= {n for n in names(model, "joint")[int(model.body_jntadr[body]):
                                                   int(model.body_jntadr[body]) + int(model.body_jntnum[body])]}
        body = int(model.body_parentid[body])
    rows = dof_table(model)
    return {q: sum(_widths(r, q, slips, path, set(fingers)) for r in rows) for q in ("nq", "nv", "tool_dof")}


def _whole(name: str, value) -> int:
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
        if isinstance(value, float) and value.is_integer():
            return int(value)
        raise InputTypeError(f"{name} must be a whole number (a count), got {value!r}")
    if value < 0:
        raise InputValueError(f"{name} must be a count >= 0, got {value!r}")
    return int(value)


def check_exercise_1_2(nq, nv, tool_dof) -> Feedback:
    """Check the counts ``nq``, ``nv`` and ``tool_dof`` for the model :data:`EXERCISE_1_2_XML`.

    The truth is MuJoCo's ``model.nq`` and ``model.nv`` and the qvel widths of the joints that
    move the ``tcp`` site. A wrong count is matched against the usual miscounts (alone and in
    pairs), and the one it matches is explained.
    """
    given = {"nq": _whole("nq", nq), "nv": _whole("nv", nv), "tool_dof": _whole("tool_dof", tool_dof)}
    model = mujoco.MjModel.from_xml_string(EXERCISE_1_2_XML)
    site, fingers = EXERCISE_1_2["tool_site"], EXERCISE_1_2["fingers"]
    truth = state_counts(model, site, fingers)
    assert truth["nq"] == model.nq and truth["nv"] == model.nv
    what = {"nq": N_("nq (qpos entries)"), "nv": N_("nv (qvel entries)"),
            "tool_dof": N_("the tool's degrees of freedom")}
    lines, ok = [], True
    for quantity, value in given.items():
        if value == truth[quantity]:
            lines.append(mark(True, tr("{what} = {value}.", what=tr(what[quantity]), value=value)))
            continue
        ok = False
        lines.append(mark(False, tr("you said {what} = {value}; it is {truth}.", what=tr(what[quantity]),
                                    value=value, truth=truth[quantity])))
        reasons = []
        for count in (1, 2):
            for slips in itertools.combinations(_COUNT_SLIPS[quantity], count):
                if state_counts(model, site, fingers, slips)[quantity] == value:
                    texts = [tr(_COUNT_SLIPS[quantity][s]) for s in slips]
                    reasons.append(texts[0] if len(texts) == 1 else
                                   tr("{first}; and {second}", first=texts[0], second=texts[1]))
            if reasons:
                break
        if quantity == "tool_dof" and value == truth["nv"]:
            reasons.append(tr("that is nv, every velocity of the model; count only the joints between the world "
                              "and the tool site's body"))
        if reasons:
            lines.extend("    " + (tr("it matches a usual slip: {reason}.", reason=r) if k == 0 else
                                   tr("or: {reason}.", reason=r)) for k, r in enumerate(reasons))
        else:
            lines.append("    " + tr("it matches none of the usual slips; add up each joint's widths: hinge and slide "
                                     "1 and 1, ball 4 and 3, free 7 and 6."))
    return Feedback(lines, ok)


def joints_moving_body(model: mujoco.MjModel, body: str) -> list[str]:
    """Names of the joints that move ``body``: those of the body itself and of every ancestor."""
    b = body_id(model, body)
    joint_names, found = names(model, "joint"), []
    while b != 0:
        adr, num = int(model.body_jntadr[b]), int(model.body_jntnum[b])
        found = joint_names[adr:adr + num] + found
        b = int(model.body_parentid[b])
    return found


def check_exercise_1_1(joints, kind, axis) -> Feedback:
    """Check the answer to Exercise 1.1 on arm6.

    ``joints``: the names of every joint that moves the body ``finger_right``; ``kind``: the
    type of the joint ``finger_right`` ("hinge", "slide", "ball" or "free"); ``axis``: its axis
    in its body's frame (any positive multiple of the unit axis counts).
    """
    given_joints = names_list("joints", joints)
    if not isinstance(kind, str):
        raise InputTypeError(f"kind must be a joint type such as 'hinge', got {kind!r}")
    given_axis = finite_vector("axis", axis, 3, "a direction (x, y, z)")
    if np.linalg.norm(given_axis) < 1e-12:
        raise InputValueError("axis must be a non-zero direction")
    model = load_model(EXERCISE_1_1["model"])
    body, joint = EXERCISE_1_1["body"], EXERCISE_1_1["joint"]
    all_joints = names(model, "joint")
    truth = joints_moving_body(model, body)
    row = next(r for r in joint_table(model) if r.name == joint)
    lines, ok = [], True

    unknown = [n for n in given_joints if n not in all_joints]
    extra = [n for n in given_joints if n in all_joints and n not in truth]
    missing = [n for n in truth if n not in given_joints]
    if not (unknown or extra or missing):
        lines.append(mark(True, tr("{body} is moved by {joints}.", body=body, joints=", ".join(truth))))
    else:
        ok = False
        lines.append(mark(False, tr("you said {body} is moved by {given}; it is moved by {joints}.", body=body,
                                    given=", ".join(given_joints) or tr("no joint"), joints=", ".join(truth))))
        if unknown:
            lines.append("    " + tr("arm6 has no joint named {unknown}; its joints are {joints}.",
                                     unknown=", ".join(map(repr, unknown)), joints=", ".join(all_joints)))
        for name in extra:
            moved = [r.body for r in joint_table(model) if r.name == name][0]
            lines.append("    " + tr("{name} moves the body {moved} (and whatever hangs below it), a branch that does "
                                     "not hold {body}: a joint moves only its own body and that body's descendants.",
                                     name=name, moved=moved, body=body))
        arm_missing = [n for n in missing if n != joint]
        if arm_missing:
            lines.append("    " + tr("missing {joints}: every joint on the path from the world down to {body} moves "
                                     "it, not only its own joint (turning j1 swings the whole gripper).",
                                     joints=", ".join(arm_missing), body=body))
        if joint in missing:
            lines.append("    " + tr("missing {joint}: the body's own joint moves it too.", joint=joint))

    if kind == row.kind:
        lines.append(mark(True, tr("{joint} is a {kind} joint.", joint=joint, kind=row.kind)))
    else:
        ok = False
        known = {"hinge", "slide", "ball", "free"}
        if kind in known:
            lines.append(mark(False, tr("you said {joint} is a {kind} joint; its range is in metres ({range}) and it "
                                        "moves along its axis: that is a slide.", joint=joint, kind=repr(kind),
                                        range=row.range_text)))
        else:
            lines.append(mark(False, tr("you said {joint} is a {kind} joint; {kind} is not a MuJoCo joint type; use "
                                        "hinge, slide, ball or free.", joint=joint, kind=repr(kind))))

    unit = given_axis / np.linalg.norm(given_axis)
    if np.allclose(unit, row.axis, atol=1e-6):
        lines.append(mark(True, tr("its axis in {body}'s frame is {axis}.", body=row.body,
                                   axis=tuple(float(v) + 0.0 for v in row.axis))))
    else:
        ok = False
        lines.append(mark(False, tr("you said the axis is {given}; in {body}'s frame it is {axis}.",
                                    given=tuple(float(v) for v in given_axis), body=row.body,
                                    axis=tuple(float(v) + 0.0 for v in row.axis))))
        if np.allclose(unit, -row.axis, atol=1e-6):
            lines.append("    " + tr("the sign is flipped: (0, 1, 0) is finger_left's axis; the two fingers open in "
                                     "opposite directions, and finger_right's axis attribute says 0 -1 0."))
        else:
            lines.append("    " + tr("read the axis attribute of the joint in the XML (or model.jnt_axis): it is "
                                     "written in the frame of the body that holds the joint."))
    return Feedback(lines, ok)
