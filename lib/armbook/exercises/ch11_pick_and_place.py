"""Exercises 11.1 to 11.3 of chapter 11 (pick and place).

11.1 the TCP height of the top-down grasp, 11.2 the analytic solution that stays under a cable tray,
11.3 the task and the elbow for a raised platform. Each checker recomputes the truth with the book's
own helpers (the model's finger pads, :func:`armbook.grasp.key_poses`,
:class:`armbook.ik_analytic.SphericalWristIK`, :class:`armbook.motion_plan.PickPlacePlanner`) and
names the usual mistake a wrong answer matches. Lengths in m, angles in rad (degrees in the text).
"""

from __future__ import annotations

import functools
import math

import numpy as np

from armbook._checks import finite_number
from armbook.arm import ArmState
from armbook.errors import InputTypeError, InputValueError
from armbook.exercises import Feedback, mark
from armbook.grasp import BLOCK_HALF, BlockTask, grasp_yaws, key_poses, pose_label
from armbook.language import language, tr
from armbook.models import load, name_to_id
from armbook.motion_plan import LINKED, SIGMA_MIN_SAFE, Plan, PickPlacePlanner

#: Absolute tolerance of a height answer (m): half a millimetre.
HEIGHT_TOL = 5e-4


@functools.lru_cache(maxsize=1)
def _arm6():
    """(model, an ArmState at the "home" keyframe, a PickPlacePlanner of it), made once."""
    model, _ = load("arm6")
    arm = ArmState(model, "end_effector")
    arm.go_to_keyframe("home")
    return model, arm, PickPlacePlanner(arm)


def _usable(planner: PickPlacePlanner, solution) -> bool:
    """The planner's rule for a key configuration: within the limits and σ_min >= SIGMA_MIN_SAFE."""
    return solution.within_limits and planner.sigma_min_at(solution.q) >= SIGMA_MIN_SAFE


def _geom(model, name: str) -> int:
    return name_to_id(model, "geom", name)


# --- exercise 11.1: the grasp height --------------------------------------------------------------

#: Exercise 11.1: the block on the table; the finger-pad tips must stop this far above the table (m).
EXERCISE_11_1 = {"tip_clearance": 0.005}


def pad_tip_beyond_tcp() -> float:
    """How far (m) the finger-pad tips reach beyond the TCP along the tool, read from arm6's model:
    the pad's centre along the tool (its body and geom offsets against the TCP site, all in link6's
    frame, whose -x is the tool direction) plus its half length along the tool (``geom_size[0]``)."""
    model, _, _ = _arm6()
    pad = _geom(model, "finger_left_pad")
    body = model.geom_bodyid[pad]
    site = name_to_id(model, "site", "end_effector")
    centre_x = model.body_pos[body][0] + model.geom_pos[pad][0]
    return float(model.site_pos[site][0] - centre_x + model.geom_size[pad][0])


def pad_half_length() -> float:
    """Half the finger pad's length along the tool (m): ``geom_size[0]`` of ``finger_left_pad``."""
    model, _, _ = _arm6()
    return float(model.geom_size[_geom(model, "finger_left_pad")][0])


def exercise_11_1_truth() -> float:
    """The TCP height (world z, m) of the top-down grasp whose pad tips stop ``tip_clearance`` above the table."""
    return EXERCISE_11_1["tip_clearance"] + pad_tip_beyond_tcp()


def grasp_height_used() -> float:
    """The TCP height (m) that :func:`armbook.grasp.key_poses` gives the grasp of a block on the table."""
    task = BlockTask((-0.35, 0.0), 0.0, (-0.2, 0.3))
    return float(key_poses(task, 0.0, 0.0)["grasp"][2, 3])


def check_exercise_11_1(z: float) -> Feedback:
    """Check ``z``, the world height (m) of the TCP for the top-down grasp of the block on the table."""
    z = finite_number("z", z, "m")
    truth, clearance, half = exercise_11_1_truth(), EXERCISE_11_1["tip_clearance"], pad_half_length()
    reach = pad_tip_beyond_tcp()
    middle = (tr("the TCP sits at its middle") if abs(reach - half) < 1e-9
              else tr("its middle is {offset:.0f} mm beyond the TCP", offset=(reach - half) * 1000))
    work = "  " + tr("the pad tips reach {reach:.0f} mm beyond the TCP (the pad is {length:.0f} mm long along the tool "
                     "and {middle}), so the TCP is at {clearance:.0f} mm + {reach:.0f} mm = {truth:.3f} m; the "
                     "block's centre is at {centre:.3f} m, so the TCP grasps {above:.0f} mm above it, as key_poses "
                     "does (grasp z = {used:.3f} m)", reach=reach * 1000, length=2 * half * 1000, middle=middle,
                     clearance=clearance * 1000, truth=truth, centre=BLOCK_HALF, above=(truth - BLOCK_HALF) * 1000,
                     used=grasp_height_used())
    if abs(z - truth) <= HEIGHT_TOL:
        return Feedback([mark(True, tr("z = {z:.4f} m.", z=z)), work], True)
    mm = dict(clearance=clearance * 1000, reach=reach * 1000, half=half * 1000, tips=(BLOCK_HALF - reach) * 1000)
    slips = [
        (BLOCK_HALF, tr("the block's centre: the TCP sits between the pads, half a pad length above their tips, so "
                        "the tips would be at {tips:.0f} mm, inside the table", **mm)),
        (2 * BLOCK_HALF, tr("the block's top: the height of the block is not what decides; the pad tips do, and "
                            "they must stop {clearance:.0f} mm above the table", **mm)),
        (clearance, tr("only the {clearance:.0f} mm clearance: that is where the pad tips stop, not the TCP; add how "
                       "far the tips reach beyond the TCP", **mm)),
        (reach, tr("only the pads' reach beyond the TCP ({reach:.0f} mm): the tips would just touch the table; add "
                   "the {clearance:.0f} mm clearance", **mm)),
        (BLOCK_HALF + clearance, tr("the block's centre plus the clearance: the clearance belongs to the pad tips, "
                                    "and the tips are half a pad length below the TCP, not at the block's centre")),
        (clearance + 2 * half, tr("the full pad length: the TCP is midway along the pads, so only half the pad "
                                  "({half:.0f} mm) lies between the TCP and the tips", **mm)),
        (2 * BLOCK_HALF + clearance, tr("the block's top plus the clearance: the fingers hang down beside the "
                                        "block, so their tips are measured from the table, not from the block's top")),
    ]
    matched = [why for value, why in slips if abs(z - value) <= HEIGHT_TOL]
    lines = [mark(False, tr("z = {z:.4f} m; the TCP must be at {truth:.3f} m.", z=z, truth=truth))]
    if matched:
        lines.append("  " + tr("{z:.3f} m is {what}.", z=z, what=tr("; or ").join(matched)))
    elif abs(z / 1000 - truth) <= HEIGHT_TOL:
        lines.append("  " + tr("Your number looks like millimetres; give z in metres."))
    else:
        lines.append("  " + tr("Start from the table: where must the pad tips be, and how far beyond the TCP do they "
                               "reach?"))
    return Feedback(lines + [work], False)


# --- exercise 11.2: the branch that stays under a cable tray ----------------------------------------

#: Exercise 11.2: the block to pick up and the key pose the arm must reach under the tray.
EXERCISE_11_2 = {"block_xy": (-0.30, -0.20), "block_yaw": 0.0, "pose": "pre_grasp"}


def exercise_11_2_task() -> BlockTask:
    """The BlockTask of exercise 11.2 (the place does not matter here)."""
    return BlockTask(EXERCISE_11_2["block_xy"], EXERCISE_11_2["block_yaw"], (-0.2, 0.3))


def exercise_11_2_pose() -> np.ndarray:
    """T_world_tcp of the pre-grasp (fingers along the block's first grasp direction)."""
    yaw = float(grasp_yaws(EXERCISE_11_2["block_yaw"])[0])
    return key_poses(exercise_11_2_task(), yaw, yaw)[EXERCISE_11_2["pose"]]


@functools.lru_cache(maxsize=1)
def exercise_11_2_solutions():
    """(the analytic result for the pose, elbow heights (m, one per solution), the wrist centre's height (m))."""
    _, _, planner = _arm6()
    result = planner.ik.solve(exercise_11_2_pose())
    arm = ArmState(planner.arm.model, "end_effector")
    j3, j4 = arm.names.index("j3"), arm.names.index("j4")
    elbows, wrists = [], []
    for s in result.solutions:
        if s.within_limits:
            arm.update(s.q)
        else:  # ArmState.update refuses it; the elbow's height is still geometry
            arm.update_unchecked(s.q)
        anchors = arm.joint_anchors()
        elbows.append(float(anchors[j3, 2]))
        wrists.append(float(anchors[j4, 2]))
    return result, tuple(elbows), max(wrists)


def housing_radius() -> float:
    """The elbow housing's radius (m): ``link3_hub``'s cylinder radius, the margin below the tray."""
    model, _, _ = _arm6()
    return float(model.geom_size[_geom(model, "link3_hub")][0])


@functools.lru_cache(maxsize=1)
def exercise_11_2_tray() -> dict:
    """The tray, chosen from the computed elbow heights: its clearance (the highest the elbow point and the
    wrist centre may be, m) lies mid-way in the widest gap between the in-limit elbow heights, rounded to
    1 cm; its underside is one housing radius higher. Asserts that some, not all, in-limit solutions clear it."""
    result, elbows, wrist = exercise_11_2_solutions()
    heights = sorted({round(elbows[k], 9) for k, s in enumerate(result.solutions) if s.within_limits})
    if len(heights) < 2:
        raise AssertionError("exercise 11.2 needs in-limit solutions with different elbow heights")
    gap = max(range(len(heights) - 1), key=lambda i: heights[i + 1] - heights[i])
    clearance = round((heights[gap] + heights[gap + 1]) / 2, 2)
    clear = [k for k, s in enumerate(result.solutions) if s.within_limits and elbows[k] <= clearance]
    valid = [k for k, s in enumerate(result.solutions) if s.within_limits]
    if not (0 < len(clear) < len(valid)) or wrist > clearance:
        raise AssertionError(f"exercise 11.2: {len(clear)} of {len(valid)} solutions clear the tray, wrist at {wrist}")
    return {"clearance": clearance, "underside": clearance + housing_radius(), "clear": tuple(clear),
            "valid": tuple(valid)}


def check_exercise_11_2(answer: int) -> Feedback:
    """Check the index (into ``SphericalWristIK.solve(pose).solutions``) of a solution within the limits whose
    elbow and wrist centre stay below the tray's clearance."""
    if isinstance(answer, bool) or not isinstance(answer, (int, np.integer)):
        raise InputTypeError(f"answer must be the index of a solution (an int), got {answer!r}")
    result, elbows, wrist = exercise_11_2_solutions()
    tray = exercise_11_2_tray()
    n = len(result.solutions)
    if not 0 <= answer < n:
        raise InputValueError(f"answer must be an index from 0 to {n - 1}, got {answer}")
    answer = int(answer)
    clearance = tray["clearance"]
    chosen = result.solutions[answer]
    good = ", ".join(str(k) for k in tray["clear"])
    work = "  " + tr("the tray's clearance is {clearance:.2f} m (its underside at {underside:.2f} m less the "
                     "{housing:.0f} cm housing); the wrist centre is at {wrist:.3f} m for every solution (the pose "
                     "fixes it); solutions {good} are within the limits with the elbow at {elbow:.3f} m",
                     clearance=clearance, underside=tray['underside'], housing=housing_radius() * 100, wrist=wrist,
                     good=good, elbow=min(elbows[k] for k in tray['clear']))
    if answer in tray["clear"]:
        return Feedback([mark(True, tr("solution {answer} ({branch}): within the limits, its elbow at {elbow:.3f} m, "
                                       "{below:.2f} m below the clearance.", answer=answer, branch=chosen.branch,
                                       elbow=elbows[answer], below=clearance - elbows[answer])), work], True)
    lines = [mark(False, tr("solution {answer} ({branch}); take one of {good}.", answer=answer, branch=chosen.branch,
                            good=good))]
    if not chosen.within_limits:
        lines.append("  " + tr("Solution {answer} breaks the limit of {joints}: the arm cannot take it, whatever the "
                               "tray.", answer=answer, joints=", ".join(chosen.limit_breaks)))
    if elbows[answer] > clearance:
        lines.append("  " + tr("Solution {answer}: its elbow is at {elbow:.2f} m, {above:.2f} m above the tray's "
                               "clearance ({clearance:.2f} m): the elbow housing hits the tray.", answer=answer,
                               elbow=elbows[answer], above=elbows[answer] - clearance, clearance=clearance))
    return Feedback(lines + [work], False)


# --- exercise 11.3: a raised platform ---------------------------------------------------------------

#: Exercise 11.3: the block starts where the model puts it; the platform's top (a 20 cm box) at place_xy.
#: For arm6 no platform *needs* the other elbow (front, elbow up is usable wherever any branch is, for a
#: top-down place); here the table place could take either elbow, and the platform takes elbow down away.
EXERCISE_11_3 = {"block_xy": (-0.35, 0.0), "block_yaw": 0.0, "place_xy": (0.0, -0.40), "place_yaw": 0.0,
                 "platform_height": 0.20}


def exercise_11_3_task(place_height: float | None = None) -> BlockTask:
    """The reference BlockTask of exercise 11.3 (``place_height`` default the platform's height)."""
    e = EXERCISE_11_3
    h = e["platform_height"] if place_height is None else place_height
    return BlockTask(e["block_xy"], e["block_yaw"], e["place_xy"], e["place_yaw"], h)


def plan_task(task: BlockTask) -> Plan:
    """The planner's plan for ``task`` from the home keyframe (kinematics only: nothing is simulated)."""
    _, arm, planner = _arm6()
    return planner.plan(task, q_start=arm.keyframe_q("home"))


def _breaks(s) -> str:
    """The joints a solution puts outside their ranges, with the numbers (degrees)."""
    return tr(", ").join(tr("{joint} = {angle:.0f}° outside {lower:.0f}..{upper:.0f}°", joint=joint,
                            angle=math.degrees(s.q[j]), lower=math.degrees(s.space.lower[j]),
                            upper=math.degrees(s.space.upper[j]))
                         for j, joint in enumerate(s.space.names) if joint in s.limit_breaks)


def _elbow_failure(task: BlockTask, elbow: str) -> str | None:
    """Why no branch with this ``elbow`` serves the whole place group (carry, pre-place, place, retreat: joined
    by straight lines, so one branch) of ``task`` for any place yaw, with numbers; None when one does."""
    _, _, planner = _arm6()
    first = None
    for place_yaw in grasp_yaws(task.place_yaw):
        poses = key_poses(task, task.block_yaw, place_yaw)
        results = {name: planner.ik.solve(T) for name, T in poses.items()}
        usable = {name: [s for s in results[name].solutions if s.elbow == elbow and _usable(planner, s)]
                  for name in LINKED[1]}
        if set.intersection(*({s.branch for s in usable[name]} for name in LINKED[1])):
            return None
        if first is not None:
            continue
        reasons = []
        for name in LINKED[1]:
            # one per shoulder: a flip shares J1..J3 with its no-flip twin and mirrors its j5
            mine = list({s.shoulder: s for s in reversed(results[name].solutions) if s.elbow == elbow}.values())[::-1]
            if usable[name]:
                alone = usable[name][0]
                j5 = alone.space.names.index("j5")
                reasons.append(tr("the {key} pose alone has one ({branch}, j5 = {j5:.0f}°)", key=pose_label(name),
                                  branch=alone.branch, j5=math.degrees(alone.q[j5])))
                continue
            parts = [tr("{branch} has σ_min {sigma:.3f} < {safe}", branch=s.branch, sigma=planner.sigma_min_at(s.q),
                        safe=SIGMA_MIN_SAFE) if s.within_limits
                     else tr("{branch} needs {breaks}", branch=s.branch, breaks=_breaks(s)) for s in mine] \
                or [results[name].reason]
            # the retreat pose is the pre-place pose: its failure is said once, as the pre-place's
            reasons.append(tr("{key}: {reasons}", key=pose_label("pre_place" if name == "retreat" else name),
                              reasons=tr("; ").join(parts)))
        first = tr("; ").join(dict.fromkeys(reasons))
    return tr("{reasons}, but the straight lines join carry, pre-place, place and retreat, so all four need the same "
              "branch (each flip mirrors its twin's j5)", reasons=first)


def exercise_11_3_facts() -> dict:
    """What the planner does on the table and on the platform, and why the other elbow fails there."""
    return _exercise_11_3_facts(language())


@functools.lru_cache(maxsize=2)
def _exercise_11_3_facts(reader_language: str) -> dict:
    """:func:`exercise_11_3_facts` once per language (its sentences are in the reader's language)."""
    table, platform = plan_task(exercise_11_3_task(0.0)), plan_task(exercise_11_3_task())
    elbow = "up" if "elbow up" in platform.branches[1] else "down"
    other = "down" if elbow == "up" else "up"
    return {"table": table, "platform": platform, "elbow": elbow, "other": other,
            "other_on_table": _elbow_failure(exercise_11_3_task(0.0), other),
            "other_on_platform": _elbow_failure(exercise_11_3_task(), other)}


def check_exercise_11_3(task: BlockTask, elbow: str) -> Feedback:
    """Check ``task``, the BlockTask that puts the block onto the platform of :data:`EXERCISE_11_3`, and
    ``elbow`` ("up" or "down"), the elbow the place configuration must use there."""
    if not isinstance(task, BlockTask):
        raise InputTypeError(f"task must be a BlockTask, got {type(task).__name__}")
    if not isinstance(elbow, str):
        raise InputTypeError(f"elbow must be the string 'up' or 'down', got {elbow!r}")
    if elbow not in ("up", "down"):
        raise InputValueError(f"elbow must be 'up' or 'down', got {elbow!r}")
    e, facts = EXERCISE_11_3, exercise_11_3_facts()
    H = e["platform_height"]
    lines, ok = [], True
    where = [(name, getattr(task, name), e[name]) for name in ("block_xy", "place_xy")]
    for name, given, truth in where:
        if not np.allclose(given, truth, atol=1e-9):
            ok = False
            lines.append(mark(False, tr("{name} = {given}; the exercise's is {truth}.", name=name, given=given,
                                        truth=truth)))
    if abs(task.place_height - H) <= HEIGHT_TOL:
        lines.append(mark(True, tr("place_height = {height:.3f} m, the platform's top.", height=task.place_height)))
    else:
        ok = False
        if abs(task.place_height - (H + BLOCK_HALF)) <= HEIGHT_TOL:
            why = tr("the block's centre on the platform: place_height is the surface the block stands on; BlockTask "
                     "adds the half block ({half:.2f} m) itself, so yours would open the gripper {half_cm:.0f} cm "
                     "above the platform and drop the block", half=BLOCK_HALF, half_cm=BLOCK_HALF * 100)
        elif task.place_height <= HEIGHT_TOL:
            why = tr("the table: the platform is forgotten, so the arm would try to set the block down {depth:.0f} cm "
                     "below the platform's top, through the platform", depth=H * 100)
        else:
            why = tr("the height of the platform's top is what BlockTask needs")
        lines.append(mark(False, tr("place_height = {height:.3f} m; it must be {H:.3f} m: {why}.",
                                    height=task.place_height, H=H, why=why)))
    platform, table = facts["platform"], facts["table"]
    if not platform.ok:  # the scenario itself; exercise_11_3_facts is tested
        raise AssertionError(platform.message)
    chose = tr("the planner places on the {branch} branch", branch=platform.branches[1])
    if elbow == facts["elbow"]:
        lines.append(mark(True, tr("elbow {elbow}; {chose}.", elbow=elbow, chose=chose)))
    else:
        ok = False
        lines.append(mark(False, tr("elbow {elbow}; on the platform the place configuration must use elbow {right} "
                                    "({chose}).", elbow=elbow, right=facts['elbow'], chose=chose)))
    other = facts["other"]
    lines.append("  " + tr("Elbow {other} on the platform fails: {why}.", other=other, why=facts['other_on_platform']))
    if facts["other_on_table"] is None:
        lines.append("  " + tr("On the table (place_height 0) both elbows would work: the planner takes {branch} "
                               "there, the least joint motion; the platform's {H:.0f} cm take the elbow-{other} "
                               "choice away.", branch=table.branches[1], H=H * 100, other=other))
    if abs(task.place_height - H) > HEIGHT_TOL:
        z_yours = key_poses(task, task.block_yaw, task.place_yaw)["place"][2, 3]
        z_right = key_poses(exercise_11_3_task(), task.block_yaw, task.place_yaw)["place"][2, 3]
        lines.append("  " + tr("With your place_height the gripper opens with the TCP at z = {yours:.3f} m; on the "
                               "platform it must open at {right:.3f} m.", yours=z_yours, right=z_right))
    return Feedback(lines, ok)
