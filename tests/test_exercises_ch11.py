"""Chapter 11's checkers: each accepts the reference answer, rejects the typical wrong answers with the
right explanation, and refuses malformed answers; the scenarios' facts are recomputed here."""

import math

import mujoco
import numpy as np
import pytest

from armbook.arm import ArmState
from armbook.errors import InputTypeError, InputValueError
from armbook.exercises.ch11_pick_and_place import (
    EXERCISE_11_1, EXERCISE_11_3, _arm6, check_exercise_11_1, check_exercise_11_2, check_exercise_11_3,
    exercise_11_1_truth, exercise_11_2_pose, exercise_11_2_solutions, exercise_11_2_tray, exercise_11_3_facts,
    exercise_11_3_task, plan_task)
from armbook.grasp import BLOCK_HALF, BlockTask, key_poses
from armbook.ik_analytic import SphericalWristIK
from armbook.language import in_language
from armbook.motion_plan import LINKED, SIGMA_MIN_SAFE
from chinese_feedback import assert_same_verdicts_in_chinese

MODEL, ARM, PLANNER = _arm6()
PAD = MODEL.geom_size[mujoco.mj_name2id(MODEL, mujoco.mjtObj.mjOBJ_GEOM, "finger_left_pad")]
CLEARANCE = EXERCISE_11_1["tip_clearance"]


# --- exercise 11.1 ---------------------------------------------------------------------------------


def test_exercise_11_1_truth_is_the_height_key_poses_grasps_at():
    truth = CLEARANCE + PAD[0]  # the TCP sits at the pads' middle, half a pad length above their tips
    task = BlockTask((-0.4, 0.1), 0.3, (-0.2, 0.3))
    assert exercise_11_1_truth() == pytest.approx(truth, abs=1e-12)
    assert key_poses(task, 0.3, 0.0)["grasp"][2, 3] == pytest.approx(truth, abs=1e-12)
    assert truth == pytest.approx(0.030, abs=1e-12)  # with today's constants
    assert check_exercise_11_1(truth).all_correct and "All correct." in str(check_exercise_11_1(truth))


@pytest.mark.parametrize("z,phrase", [
    (BLOCK_HALF, "the block's centre"),
    (2 * BLOCK_HALF, "the block's top: the height of the block is not what decides"),
    (CLEARANCE, "only the 5 mm clearance"),
    (CLEARANCE + 2 * PAD[0], "the full pad length"),
    (2 * BLOCK_HALF + CLEARANCE, "the block's top plus the clearance"),
    (PAD[0], "only the pads' reach beyond the TCP"),
    (1000 * (CLEARANCE + PAD[0]), "looks like millimetres"),
    (0.1, "Start from the table"),
])
def test_exercise_11_1_explains_the_typical_slips(z, phrase):
    feedback = check_exercise_11_1(z)
    text = str(feedback)
    assert not feedback.all_correct and text.startswith("Not quite;")
    assert phrase in text and "the TCP must be at 0.030 m" in text


def test_exercise_11_1_block_centre_says_the_tips_would_hit_the_table():
    assert "inside the table" in str(check_exercise_11_1(BLOCK_HALF))


@pytest.mark.parametrize("bad,err", [(True, InputTypeError), ("0.03", InputTypeError), (None, InputTypeError),
                                     ([0.03], InputTypeError), (math.nan, InputValueError), (1 + 2j, InputTypeError)])
def test_exercise_11_1_malformed(bad, err):
    with pytest.raises(err, match="z"):
        check_exercise_11_1(bad)


# --- exercise 11.2 ---------------------------------------------------------------------------------

RESULT, ELBOWS, WRIST = exercise_11_2_solutions()
TRAY = exercise_11_2_tray()


def elbow_and_wrist_heights(q):
    arm = ArmState(MODEL, "end_effector")
    arm.update_unchecked(np.asarray(q, dtype=float))
    anchors = arm.joint_anchors()
    return anchors[arm.names.index("j3"), 2], anchors[arm.names.index("j4"), 2]


def test_exercise_11_2_scenario_some_but_not_all_in_limit_solutions_clear_the_tray():
    notebook = SphericalWristIK(MODEL).solve(exercise_11_2_pose())  # what the notebook prints
    assert [s.branch for s in notebook.solutions] == [s.branch for s in RESULT.solutions]
    clear, valid = [], []
    for k, s in enumerate(notebook.solutions):
        elbow, wrist = elbow_and_wrist_heights(s.q)
        assert elbow == pytest.approx(ELBOWS[k], abs=1e-12)
        assert wrist <= TRAY["clearance"]  # the pose fixes the wrist centre: the same for every solution
        if s.within_limits:
            valid.append(k)
            if elbow <= TRAY["clearance"]:
                clear.append(k)
    assert 0 < len(clear) < len(valid)
    assert tuple(clear) == TRAY["clear"] and tuple(valid) == TRAY["valid"]
    assert any(not s.within_limits for s in notebook.solutions)  # a limit-breaker to pick wrongly
    assert TRAY["underside"] > TRAY["clearance"] > WRIST


def test_exercise_11_2_accepts_every_clearing_solution():
    for k in TRAY["clear"]:
        feedback = check_exercise_11_2(k)
        assert feedback.all_correct, str(feedback)
        assert f"right: solution {k}" in str(feedback)


def test_exercise_11_2_names_the_elbow_above_the_tray():
    too_high = [k for k in TRAY["valid"] if k not in TRAY["clear"]]
    assert too_high
    for k in too_high:
        feedback = check_exercise_11_2(k)
        text = str(feedback)
        above = ELBOWS[k] - TRAY["clearance"]
        assert not feedback.all_correct
        assert f"its elbow is at {ELBOWS[k]:.2f} m, {above:.2f} m above the tray's clearance" in text
        assert "breaks the limit" not in text


def test_exercise_11_2_names_the_broken_limits():
    breakers = [k for k, s in enumerate(RESULT.solutions) if not s.within_limits]
    for k in breakers:
        feedback = check_exercise_11_2(k)
        assert not feedback.all_correct
        assert f"breaks the limit of {', '.join(RESULT.solutions[k].limit_breaks)}" in str(feedback)


@pytest.mark.parametrize("bad,err", [(True, InputTypeError), (2.0, InputTypeError), ("2", InputTypeError),
                                     (None, InputTypeError), (8, InputValueError), (-1, InputValueError)])
def test_exercise_11_2_malformed(bad, err):
    with pytest.raises(err, match="answer"):
        check_exercise_11_2(bad)


# --- exercise 11.3 ---------------------------------------------------------------------------------

H = EXERCISE_11_3["platform_height"]
FACTS = exercise_11_3_facts()


def usable_elbows(task):
    """The elbows with which one branch serves every pose of the place group within the limits and away
    from singularities, for some place yaw (recomputed here, independently of the checker)."""
    found = set()
    for k in range(4):
        poses = key_poses(task, 0.0, task.place_yaw + k * math.pi / 2)
        sets = []
        for name in LINKED[1]:
            sets.append({(s.branch, s.elbow) for s in PLANNER.ik.solve(poses[name]).solutions
                         if s.within_limits and PLANNER.sigma_min_at(s.q) >= SIGMA_MIN_SAFE})
        found |= {elbow for _, elbow in set.intersection(*sets)}
    return found


def test_exercise_11_3_scenario_the_platform_takes_the_other_elbow_away():
    # The scenario as the issue words it (the platform *needs* the other elbow) does not exist for arm6:
    # front, elbow up is usable wherever any branch is. What the platform does here: on the table both
    # elbows work, on the platform only elbow up does.
    assert usable_elbows(exercise_11_3_task(0.0)) == {"up", "down"}
    assert usable_elbows(exercise_11_3_task()) == {"up"}
    assert FACTS["table"].ok and FACTS["platform"].ok
    assert "elbow up" in FACTS["platform"].branches[1] and FACTS["elbow"] == "up"
    assert FACTS["other_on_table"] is None and "j5" in FACTS["other_on_platform"]


def test_exercise_11_3_the_planned_place_is_on_the_platform():
    plan = FACTS["platform"]
    arm = ArmState(MODEL, "end_effector")
    arm.update(plan.key_q["place"])
    assert arm.site_position()[2] == pytest.approx(H + BLOCK_HALF + exercise_11_1_truth() - BLOCK_HALF, abs=1e-6)


def test_exercise_11_3_accepts_the_reference_answer():
    feedback = check_exercise_11_3(exercise_11_3_task(), "up")
    text = str(feedback)
    assert feedback.all_correct, text
    assert "the planner places on the front, elbow up" in text
    assert "Elbow down on the platform fails" in text and "j5 = -140° outside -135..135°" in text
    assert "On the table (place_height 0) both elbows would work" in text
    assert "the place pose alone has one (front, elbow down" in text and "need the same branch" in text


def test_exercise_11_3_elbow_down_breaks_j5_at_the_carry_and_the_pre_place_recomputed():
    poses = key_poses(exercise_11_3_task(), 0.0, 0.0)
    for name in ("carry", "pre_place"):
        downs = [s for s in PLANNER.ik.solve(poses[name]).solutions if s.elbow == "down"]
        assert downs and all("j5" in s.limit_breaks for s in downs)
        assert all(abs(s.q[4]) > PLANNER.arm.upper[4] for s in downs)
    downs = [s for s in PLANNER.ik.solve(poses["place"]).solutions if s.elbow == "down" and s.within_limits]
    assert downs  # the place pose alone could take elbow down; the linked lines cannot


@pytest.mark.parametrize("height,elbow,phrases", [
    (H + BLOCK_HALF, "up", ["the block's centre on the platform"]),
    (0.0, "up", ["the platform is forgotten"]),
    (H, "down", ["WRONG: elbow down", "must use elbow up"]),
    (H + BLOCK_HALF, "down", ["the block's centre on the platform", "WRONG: elbow down"]),
    (0.0, "down", ["the platform is forgotten", "WRONG: elbow down"]),
    (0.1, "up", ["it must be 0.200 m"]),
])
def test_exercise_11_3_explains_the_typical_mistakes(height, elbow, phrases):
    feedback = check_exercise_11_3(exercise_11_3_task(height), elbow)
    text = str(feedback)
    assert not feedback.all_correct and text.startswith("Not quite;")
    for phrase in phrases:
        assert phrase in text
    if abs(height - H) > 1e-9:
        assert "the gripper opens with the TCP at z =" in text


def test_exercise_11_3_names_a_wrong_place():
    e = EXERCISE_11_3
    task = BlockTask(e["block_xy"], 0.0, (-0.40, 0.0), place_height=H)
    feedback = check_exercise_11_3(task, "up")
    assert not feedback.all_correct and "WRONG: place_xy" in str(feedback)


def test_plan_task_plans_from_home():
    assert plan_task(exercise_11_3_task()).key_q.keys() == FACTS["platform"].key_q.keys()


@pytest.mark.parametrize("task,elbow,err,name", [
    ("task", "up", InputTypeError, "task"), (None, "up", InputTypeError, "task"),
    (exercise_11_3_task(), "UP", InputValueError, "elbow"), (exercise_11_3_task(), 1, InputTypeError, "elbow"),
    (exercise_11_3_task(), None, InputTypeError, "elbow"), (exercise_11_3_task(), "elbow up", InputValueError, "elbow"),
])
def test_exercise_11_3_malformed(task, elbow, err, name):
    with pytest.raises(err, match=name):
        check_exercise_11_3(task, elbow)


def test_a_negative_platform_is_refused_by_blocktask_itself():
    with pytest.raises(InputValueError, match="place_height"):
        exercise_11_3_task(-0.2)


def test_feedback_is_chinese_with_the_same_verdicts():
    e, tray = EXERCISE_11_3, exercise_11_2_tray()
    right_task = exercise_11_3_task()
    high_task = BlockTask(e["block_xy"], e["block_yaw"], e["place_xy"], e["place_yaw"],
                          place_height=e["platform_height"] + BLOCK_HALF)
    up = exercise_11_3_facts()["elbow"]
    down = exercise_11_3_facts()["other"]
    answers = [
        (check_exercise_11_1, (exercise_11_1_truth(),)), (check_exercise_11_1, (BLOCK_HALF,)),
        (check_exercise_11_1, (1000 * exercise_11_1_truth(),)), (check_exercise_11_1, (0.3,)),
        (check_exercise_11_2, (tray["clear"][0],)),
        (check_exercise_11_2, (next(k for k in tray["valid"] if k not in tray["clear"]),)),
        (check_exercise_11_3, (right_task, up)), (check_exercise_11_3, (high_task, down)),
    ]
    english = assert_same_verdicts_in_chinese(answers, every_line=True)  # every line, not only the marker
    assert english == [True, False, False, False, True, False, True, False]
    with in_language("zh"):
        assert "在平台上肘部" in str(check_exercise_11_3(high_task, down))  # the elbow failure, in Chinese too
    assert str(check_exercise_11_1(BLOCK_HALF)).startswith("Not quite;")
    assert "Elbow " in str(check_exercise_11_3(high_task, down))  # the English facts are cached apart
