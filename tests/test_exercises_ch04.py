"""Chapter 4's exercise checkers tell right from wrong, and say why."""

import math

import numpy as np
import pytest

from armbook.errors import ArmbookError
from armbook.exercises.ch04_workspace import (EXERCISE_4_1, EXERCISE_4_2, EXERCISE_4_3, check_exercise_4_1,
                                              check_exercise_4_2, check_exercise_4_3)
from armbook.language import in_language
from armbook.planar import fk_2link, ik_2link
from chinese_feedback import assert_same_verdicts_in_chinese


# --- 4.1 ---------------------------------------------------------------------------------------

def test_4_1_right_answers():
    feedback = check_exercise_4_1([True, False, True])
    assert feedback.all_correct
    assert str(feedback).startswith("All correct")


def test_4_1_wrong_answer_is_flagged_with_the_reason():
    feedback = check_exercise_4_1([True, True, True])
    assert not feedback.all_correct
    wrong = [line for line in feedback.lines if "WRONG" in line]
    assert len(wrong) == 1 and "(0.6, 0.0)" in wrong[0] and "0.550" in wrong[0]


def test_4_1_hole_point_is_explained():
    feedback = check_exercise_4_1({(0.4, 0.2): True, (0.6, 0.0): False, (0.1, 0.05): False})
    assert not feedback.all_correct and "lies in [0.050, 0.550]" in feedback.lines[2]


def test_4_1_dict_answers():
    answers = dict(zip(EXERCISE_4_1["points"], [True, False, True]))
    assert check_exercise_4_1(answers).all_correct


@pytest.mark.parametrize("bad,err", [([True, False], ValueError), ([1, 0, 1], TypeError), ({(0.4, 0.2): True}, ValueError)])
def test_4_1_malformed_answers(bad, err):
    with pytest.raises(err):
        check_exercise_4_1(bad)


# --- 4.2 ---------------------------------------------------------------------------------------

def solutions_deg():
    result = ik_2link(EXERCISE_4_2["target"], EXERCISE_4_2["L1"], EXERCISE_4_2["L2"])
    return [np.degrees(q) for q in result.solutions.values()]


def test_4_2_reference_answer_reaches_the_target():
    a, b = solutions_deg()
    for q in (a, b):
        assert np.allclose(fk_2link(np.radians(q), EXERCISE_4_2["L1"], EXERCISE_4_2["L2"]), EXERCISE_4_2["target"])
    assert check_exercise_4_2([a, b]).all_correct
    assert check_exercise_4_2([b.round(1), a.round(1)]).all_correct  # either order, rounded to 0.1°
    assert check_exercise_4_2([a + [360.0, 0.0], b - [0.0, 360.0]]).all_correct  # whole turns are the same angle


def test_4_2_the_notebooks_first_attempt_is_the_mirror_mistake():
    a, _ = solutions_deg()
    feedback = check_exercise_4_2([(-8.5, 86.2), (-8.5, -86.2)])
    assert not feedback.all_correct
    assert feedback.lines[0].startswith("  right") and "mirror mistake" in feedback.lines[1]


def test_4_2_radians_interior_angle_from_x_and_twice_the_same():
    a, b = solutions_deg()
    assert "in radians" in str(check_exercise_4_2([np.radians(a), b]))
    interior = [a[0], 180.0 - a[1]]
    assert "interior angle" in str(check_exercise_4_2([interior, b]))
    x, z = EXERCISE_4_2["target"]
    L1, L2 = EXERCISE_4_2["L1"], EXERCISE_4_2["L2"]
    beta = math.degrees(math.atan2(L2 * math.sin(math.radians(a[1])), L1 + L2 * math.cos(math.radians(a[1]))))
    from_x = [math.degrees(math.atan2(z, x)) - beta, a[1]]
    assert "measured from +X" in str(check_exercise_4_2([from_x, b]))
    assert "again" in str(check_exercise_4_2([a, a]))
    assert "put the tip at" in str(check_exercise_4_2([(10.0, 10.0), b]))


@pytest.mark.parametrize("bad,err", [([(1.0, 2.0)], ValueError), ("angles", TypeError),
                                     ([(1.0, float("nan")), (0.0, 0.0)], ValueError)])
def test_4_2_malformed_answers(bad, err):
    with pytest.raises(err) as info:
        check_exercise_4_2(bad)
    assert isinstance(info.value, ArmbookError) and "answer" in str(info.value)


# --- 4.3 ---------------------------------------------------------------------------------------

def test_4_3_reference_answer_and_sampling_agree():
    from armbook.planar import planar_chain_points
    from armbook.workspace import annulus_radii_chain

    r_min, r_max = annulus_radii_chain(EXERCISE_4_3["lengths"])
    assert check_exercise_4_3((r_min, r_max)).all_correct
    assert check_exercise_4_3((0.05, 0.85)).all_correct
    rng = np.random.default_rng(0)
    r = [np.linalg.norm(planar_chain_points(q, EXERCISE_4_3["lengths"])[-1]) for q in rng.uniform(-np.pi, np.pi, (4000, 3))]
    assert r_min - 1e-12 <= min(r) < r_min + 0.01 and r_max - 0.01 < max(r) <= r_max + 1e-12


@pytest.mark.parametrize("answer,phrase", [
    ((0.15, 0.85), "2-link |L1 - L2|"),
    ((0.0, 0.85), "r_min = 0 holds only"),
    ((0.25, 0.85), "|L1 - L2 - L3|"),
    ((0.05, 0.75), "is L1 + L2"),
    ((50.0, 850.0), "millimetres"),
    ((0.85, 0.05), "wrong order"),
])
def test_4_3_typical_wrong_answers(answer, phrase):
    feedback = check_exercise_4_3(answer)
    assert not feedback.all_correct and phrase in str(feedback)


@pytest.mark.parametrize("bad,err", [((0.1,), ValueError), ("0.1 0.8", TypeError), ((0.1, float("inf")), ValueError)])
def test_4_3_malformed_answers(bad, err):
    with pytest.raises(err) as info:
        check_exercise_4_3(bad)
    assert isinstance(info.value, ArmbookError) and "answer" in str(info.value)


# --- the Chinese edition ----------------------------------------------------------------------

def test_feedback_is_chinese_with_the_same_verdicts():
    a, b = solutions_deg()
    answers = [
        (check_exercise_4_1, ([True, False, True],)), (check_exercise_4_1, ([True, True, True],)),
        (check_exercise_4_2, ([a, b],)), (check_exercise_4_2, ([(-8.5, 86.2), (-8.5, -86.2)],)),
        (check_exercise_4_2, ([np.radians(a), b],)), (check_exercise_4_2, ([a, a],)),
        (check_exercise_4_2, ([(10.0, 10.0), b],)),
        (check_exercise_4_3, ((0.05, 0.85),)), (check_exercise_4_3, ((0.15, 0.85),)),
        (check_exercise_4_3, ((50.0, 850.0),)), (check_exercise_4_3, ((0.85, 0.05),)),
    ]
    english = assert_same_verdicts_in_chinese(answers, every_line=True)  # every line, not only the marker
    assert english == [True, False, True, False, False, False, False, True, False, False, False]
    with in_language("zh"):
        assert "肘部" in check_exercise_4_2([a, a]).lines[1]  # the elbow's name is translated too
    assert str(check_exercise_4_1([True, True, True])).startswith("Not quite;")
