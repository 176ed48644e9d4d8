"""Chapter 5's exercise checkers tell right from wrong, and say why."""

import math

import pytest

from armbook.errors import ArmbookError
from armbook.exercises.ch05_workspace_6axis import (check_exercise_5_1, check_exercise_5_2, truth_5_1,
                                                    variant_5_1, variant_5_2)
from armbook.fk import KinematicChain
from armbook.workspace6 import expected_in_limit_fraction, sample_workspace
from chinese_feedback import assert_same_verdicts_in_chinese


# --- 5.1 ---------------------------------------------------------------------------------------

def test_5_1_truth_is_the_triangle_sum_and_is_attained():
    R, z_top, shoulder = truth_5_1()
    assert R == pytest.approx(0.26 + math.hypot(0.32, 0.04) + 0.14, abs=1e-12)
    assert shoulder == pytest.approx(0.32) and z_top == pytest.approx(shoulder + R, abs=1e-12)
    chain = KinematicChain.from_model(variant_5_1(), "end_effector")
    p = chain.fk_batch(chain.sample_q(20_000, __import__("numpy").random.default_rng(1)))
    assert (((p - [0, 0, shoulder]) ** 2).sum(axis=1) ** 0.5).max() <= R + 1e-9


def test_5_1_reference_answer():
    R, z_top, _ = truth_5_1()
    assert check_exercise_5_1((R, z_top)).all_correct
    assert check_exercise_5_1((round(R, 4), round(z_top, 4))).all_correct


@pytest.mark.parametrize("answer,phrase", [
    ((0.72, 1.04), "only the offset's x part"),          # the notebook's first attempt
    ((0.76, 1.08), "added the offset's components"),
    ((0.5825, 0.9025), "reaches the wrist centre only"),
    ((1.0425, 1.0425), "measured from the floor"),
    ((722.49, 1.0425), "millimetres"),
    ((0.6566, 0.9766), "this chapter's arm6"),
])
def test_5_1_typical_wrong_radius(answer, phrase):
    feedback = check_exercise_5_1(answer)
    assert not feedback.all_correct and "WRONG: R" in str(feedback) and phrase in str(feedback)


def test_5_1_height_measured_from_the_shoulder():
    R, _, _ = truth_5_1()
    feedback = check_exercise_5_1((R, R))
    assert not feedback.all_correct and feedback.lines[0].startswith("  right") and "measured from the shoulder" in feedback.lines[1]


@pytest.mark.parametrize("bad,err", [((0.7,), ValueError), ("0.7", TypeError), ((0.7, float("nan")), ValueError)])
def test_5_1_malformed(bad, err):
    with pytest.raises(err) as info:
        check_exercise_5_1(bad)
    assert isinstance(info.value, ArmbookError) and "answer" in str(info.value)


# --- 5.2 ---------------------------------------------------------------------------------------

def test_5_2_truth_matches_counting():
    chain = variant_5_2()
    truth = expected_in_limit_fraction(chain)
    assert truth == pytest.approx(300 / 360 * 180 / 360 * 240 / 360 * 240 / 360)
    assert sample_workspace(chain, 100_000, seed=3).n_limited / 100_000 == pytest.approx(truth, abs=0.005)
    assert check_exercise_5_2(truth).all_correct and check_exercise_5_2(0.1852).all_correct


@pytest.mark.parametrize("answer,phrase", [
    (0.4115, "more than a full turn"),                    # the notebook's first attempt: j4, j6 not capped
    (18.52, "percent"),
    (0.3704, "j6 may turn more than a full turn"),
    (0.5 * 0.6667 * 0.6667, "factor of j1"),
    (0.8333 * 0.5 * 0.6667, "j3 or j5"),
    ((0.8333 + 0.5 + 0.6667 + 1 + 0.6667 + 1) / 6, "mean of the factors"),
])
def test_5_2_typical_wrong_answers(answer, phrase):
    feedback = check_exercise_5_2(answer)
    assert not feedback.all_correct and phrase in str(feedback)


def test_5_2_unexplained_wrong_answer_still_shows_the_work():
    feedback = check_exercise_5_2(0.5)
    assert not feedback.all_correct and "Π min(1, span / 360°)" in str(feedback)


@pytest.mark.parametrize("bad,err", [("0.18", TypeError), (float("nan"), ValueError), (None, TypeError)])
def test_5_2_malformed(bad, err):
    with pytest.raises(err) as info:
        check_exercise_5_2(bad)
    assert isinstance(info.value, ArmbookError) and "answer" in str(info.value)


# --- the Chinese edition ----------------------------------------------------------------------

def test_feedback_is_chinese_with_the_same_verdicts():
    R, z_top, _ = truth_5_1()
    answers = [
        (check_exercise_5_1, ((R, z_top),)), (check_exercise_5_1, ((0.72, 1.04),)), (check_exercise_5_1, ((R, R),)),
        (check_exercise_5_1, ((0.5, 0.5),)),
        (check_exercise_5_2, (0.1852,)), (check_exercise_5_2, (0.4115,)), (check_exercise_5_2, (18.52,)),
        (check_exercise_5_2, (0.5 * 0.6667 * 0.6667,)), (check_exercise_5_2, (0.5,)),
    ]
    english = assert_same_verdicts_in_chinese(answers, every_line=True)  # every line, not only the marker
    assert english == [True, False, False, False, True, False, False, False, False]
    assert str(check_exercise_5_2(0.5)).startswith("Not quite;")
