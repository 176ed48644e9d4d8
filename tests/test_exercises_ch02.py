"""Chapter 2's exercise checkers: each accepts the composed answer and names the usual slip."""

import numpy as np
import pytest

from armbook.errors import InputTypeError, InputValueError
from armbook.exercises.ch02_pose_and_frames import EXERCISE_2_1, EXERCISE_2_2, check_exercise_2_1, check_exercise_2_2
from armbook.frames import invert_transform, make_transform, transform_point
from armbook.so3 import quat_to_mat
from chinese_feedback import assert_same_verdicts_in_chinese

T_WB, T_BT = EXERCISE_2_1["T_world_base"], EXERCISE_2_1["T_base_tool"]


def test_exercise_2_1_accepts_the_chained_transform():
    feedback = check_exercise_2_1(T_WB @ T_BT)
    assert feedback.all_correct and "approach axis -x along (0.0000, 0.0000, -1.0000)" in str(feedback)
    assert check_exercise_2_1((T_WB @ T_BT).round(7)).all_correct  # rounded to 7 decimals is still right


def _offset_not_turned():
    T = T_WB @ T_BT
    T[:3, 3] = T_WB[:3, 3] + T_BT[:3, 3]
    return T


@pytest.mark.parametrize("answer,phrase", [
    (T_BT @ T_WB, "the wrong order"),
    (invert_transform(T_WB) @ T_BT, "inverse of the base pose"),
    (T_BT, "the tool in base coordinates"),
    (_offset_not_turned(), "added without turning it"),
    (T_WB * T_BT, "entry-by-entry product"),
    ((T_WB @ T_BT).T, "transpose"),
    (T_WB @ T_BT + np.diag([0, 0, 0.01, 0]), "rotation part wrong"),
])
def test_exercise_2_1_names_each_slip(answer, phrase):
    feedback = check_exercise_2_1(answer)
    assert not feedback.all_correct and phrase in str(feedback)


@pytest.mark.parametrize("bad,error", [(np.eye(3), InputValueError), ("T", InputTypeError),
                                       (np.full((4, 4), np.nan), InputValueError)])
def test_exercise_2_1_malformed_answers(bad, error):
    with pytest.raises(error, match="T_world_tool"):
        check_exercise_2_1(bad)


def _pose(quat_wxyz):
    return make_transform(quat_to_mat(quat_wxyz), EXERCISE_2_2["p_world_base"])


X, Y, Z, W = EXERCISE_2_2["quat_xyzw"]
RIGHT = transform_point(_pose([W, X, Y, Z]), EXERCISE_2_2["p_base"])


def test_exercise_2_2_accepts_the_reordered_quaternion():
    assert check_exercise_2_2(RIGHT).all_correct
    assert check_exercise_2_2(RIGHT.round(4)).all_correct
    assert np.allclose(RIGHT, [1.2 + 0.2 + 0.0866, 0.5 + 0.3464 - 0.05, 0.3], atol=1e-4)  # 60° about Z, by hand


@pytest.mark.parametrize("answer,phrase", [
    (transform_point(_pose([X, Y, Z, W]), EXERCISE_2_2["p_base"]), "(x, y, z, w) order"),
    (transform_point(invert_transform(_pose([W, X, Y, Z])), EXERCISE_2_2["p_base"]), "inverse transform"),
    (np.add(EXERCISE_2_2["p_world_base"], EXERCISE_2_2["p_base"]), "rotation is missing"),
    (quat_to_mat([W, X, Y, Z]) @ EXERCISE_2_2["p_base"], "position is missing"),
    (transform_point(_pose([W, -X, -Y, -Z]), EXERCISE_2_2["p_base"]), "turned the wrong way"),
    (1000 * RIGHT, "millimetres"),
    ((0.0, 0.0, 0.0), "none of the usual slips"),
])
def test_exercise_2_2_names_each_slip(answer, phrase):
    feedback = check_exercise_2_2(answer)
    assert not feedback.all_correct and phrase in str(feedback)


@pytest.mark.parametrize("bad,error", [((1.0, 2.0), InputValueError), ("p", InputTypeError), ((np.inf, 0, 0), InputValueError)])
def test_exercise_2_2_malformed_answers(bad, error):
    with pytest.raises(error, match="p_world"):
        check_exercise_2_2(bad)


@pytest.mark.parametrize("check,answer", [
    (check_exercise_2_1, T_WB @ T_BT), (check_exercise_2_1, T_BT @ T_WB),
    (check_exercise_2_1, T_WB @ T_BT + np.diag([0, 0, 0.01, 0])),
    (check_exercise_2_2, RIGHT), (check_exercise_2_2, transform_point(_pose([X, Y, Z, W]), EXERCISE_2_2["p_base"])),
    (check_exercise_2_2, 1000 * RIGHT), (check_exercise_2_2, (0.0, 0.0, 0.0)),
])
def test_feedback_in_chinese_keeps_the_verdict(check, answer):
    assert_same_verdicts_in_chinese([(check, (answer,))], same_line_count=True)
