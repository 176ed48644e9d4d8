"""Chapter 1's exercise checkers: each accepts the answer MuJoCo gives and explains the usual miscounts."""

import mujoco
import pytest

from armbook.errors import InputTypeError, InputValueError
from armbook.exercises.ch01_anatomy import (EXERCISE_1_2, EXERCISE_1_2_XML, check_exercise_1_2, check_exercise_1_1,
                                            joints_moving_body, state_counts)
from armbook.models import load_model
from chinese_feedback import assert_chinese, assert_same_verdicts_in_chinese

ARM = ["j1", "j2", "j3", "j4", "j5", "j6"]


def test_the_counts_are_mujocos_own():
    model = mujoco.MjModel.from_xml_string(EXERCISE_1_2_XML)
    counts = state_counts(model, "tcp", EXERCISE_1_2["fingers"])
    assert (counts["nq"], counts["nv"], counts["tool_dof"]) == (model.nq, model.nv, 6) == (17, 15, 6)


def test_exercise_1_2_accepts_the_right_counts():
    feedback = check_exercise_1_2(17, 15, 6)
    assert feedback.all_correct and str(feedback).startswith("All correct")


@pytest.mark.parametrize("answer,phrase", [
    ((15, 15, 6), "counted with its velocity width"),      # nq = nv: the quaternions counted as 3 and 6
    ((17, 17, 6), "counted with its position width"),      # nv = nq
    ((14, 15, 6), "counted as one number like a hinge"),  # the ball joint as a hinge
    ((10, 15, 6), "free joint is missing"),
    ((17, 12, 6), "finger slides are missing"),
    ((17, 15, 9), "finger slides were counted"),
    ((17, 15, 12), "free joint was counted"),
    ((17, 15, 4), "ball joint was counted as one"),
    ((17, 15, 7), "counted as 4 (its qpos width)"),
    ((17, 15, 15), "that is nv"),
    ((40, 15, 6), "none of the usual slips"),
])
def test_exercise_1_2_explains_each_miscount(answer, phrase):
    feedback = check_exercise_1_2(*answer)
    assert not feedback.all_correct and phrase in str(feedback)


def test_exercise_1_2_the_stored_first_attempt():
    text = str(check_exercise_1_2(15, 15, 9))
    assert "nq (qpos entries) = 15; it is 17" in text and "right: nv" in text and "it is 6" in text


@pytest.mark.parametrize("bad,error,name", [(("17", 15, 6), InputTypeError, "nq"), ((17, 15.5, 6), InputTypeError, "nv"),
                                            ((17, 15, -6), InputValueError, "tool_dof"),
                                            ((True, 15, 6), InputTypeError, "nq")])
def test_exercise_1_2_malformed_answers(bad, error, name):
    with pytest.raises(error, match=name):
        check_exercise_1_2(*bad)


def test_joints_moving_a_body_run_from_the_base():
    assert joints_moving_body(load_model("arm6"), "finger_right") == [*ARM, "finger_right"]
    assert joints_moving_body(load_model("arm6"), "block") == ["block_free"]


def test_exercise_1_1_accepts_the_right_answer_in_any_order():
    assert check_exercise_1_1(["finger_right", *reversed(ARM)], "slide", (0, -1, 0)).all_correct
    assert check_exercise_1_1([*ARM, "finger_right"], "slide", (0, -0.5, 0)).all_correct  # any positive multiple


@pytest.mark.parametrize("joints,kind,axis,phrase", [
    (["finger_left", "finger_right"], "slide", (0, -1, 0), "finger_left moves the body finger_left"),
    (["finger_right"], "slide", (0, -1, 0), "missing j1, j2, j3, j4, j5, j6"),
    (ARM, "slide", (0, -1, 0), "missing finger_right: the body's own joint"),
    ([*ARM, "finger_right", "block_free"], "slide", (0, -1, 0), "block_free moves the body block"),
    ([*ARM, "finger_right", "j7"], "slide", (0, -1, 0), "no joint named 'j7'"),
    ([*ARM, "finger_right"], "hinge", (0, -1, 0), "that is a slide"),
    ([*ARM, "finger_right"], "prismatic", (0, -1, 0), "not a MuJoCo joint type"),
    ([*ARM, "finger_right"], "slide", (0, 1, 0), "the sign is flipped"),
    ([*ARM, "finger_right"], "slide", (0, 0, 1), "read the axis attribute"),
])
def test_exercise_1_1_explains_each_mistake(joints, kind, axis, phrase):
    feedback = check_exercise_1_1(joints, kind, axis)
    assert not feedback.all_correct and phrase in str(feedback)


@pytest.mark.parametrize("args,error,name", [
    (("j1", "slide", (0, -1, 0)), InputTypeError, "joints"),
    ((ARM, 1, (0, -1, 0)), InputTypeError, "kind"),
    ((ARM, "slide", (0, -1)), InputValueError, "axis"),
    ((ARM, "slide", (0, 0, 0)), InputValueError, "axis"),
])
def test_exercise_1_1_malformed_answers(args, error, name):
    with pytest.raises(error, match=name):
        check_exercise_1_1(*args)


# --- the Chinese edition ---------------------------------------------------------------------------


@pytest.mark.parametrize("check,answer", [
    (check_exercise_1_2, (17, 15, 6)), (check_exercise_1_2, (15, 14, 9)), (check_exercise_1_2, (99, 0, 7)),
    (check_exercise_1_1, (ARM + ["finger_right"], "slide", (0, -1, 0))),
    (check_exercise_1_1, (["finger_left", "finger_right", "nope"], "hinge", (0, 1, 0))),
    (check_exercise_1_1, ([], "bogus", (1, 0, 0))),
])
def test_feedback_in_chinese_keeps_the_verdict(check, answer):
    english = check(*answer)
    assert_same_verdicts_in_chinese([(check, answer)], every_line=True, same_line_count=True,
                                    forbidden=("All correct",))
    assert str(check(*answer)) == str(english)  # English again after the Chinese block


def test_compare_with_reports_in_chinese():
    import numpy as np
    from armbook.exercises import compare_with
    from armbook.language import in_language

    cases = [(x,) for x in range(5)]
    reference = lambda x: np.array([x, 2.0 * x])  # noqa: E731
    mines = [reference, lambda x: np.array([x, 2.0 * x + 1e-3]), lambda x: 1 / 0, lambda x: "no",
             lambda x: np.array([x]), lambda x: np.array([np.nan, 0.0])]
    with in_language("zh"):
        chinese = [compare_with(m, reference, cases, "末端位置 (m)", shown=2) for m in mines]
        texts = [str(f) for f in chinese]
    english = [compare_with(m, reference, cases, "the tip position (m)", shown=2) for m in mines]
    assert [bool(f) for f in chinese] == [bool(f) for f in english] == [True] + [False] * 5
    for text in texts:
        assert_chinese(text, forbidden=("All correct",))
