"""Chapter 6's checkers: each accepts the reference answer and explains each typical wrong one."""

import math

import numpy as np
import pytest

import armbook  # noqa: F401  (GL backend before mujoco)
from armbook.errors import ArmbookError, InputTypeError, InputValueError
from armbook.exercises.ch06_jacobian import (check_exercise_6_1, check_exercise_6_2, check_exercise_6_3,
                                             check_exercise_6_4, compare_numeric_jacobian, exercise_6_1_q,
                                             exercise_6_1_reference, exercise_6_2_answer, exercise_6_3_answer,
                                             exercise_6_4_answer)
from armbook.fk import KinematicChain
from armbook.jacobian import manipulability, numeric_jacobian, task_rows
from armbook.language import in_language
from armbook.models import load
from chinese_feedback import assert_same_verdicts_in_chinese
from reader_cells import reader_functions


def _chain_tip():
    model, _ = load("planar_3link")
    chain = KinematicChain.from_model(model, "tip")
    return lambda q: chain.fk(q)[:3, 3]


J = exercise_6_1_reference()
RATES = np.radians([0.0, 20.0, -45.0])
F = np.array([15.0, 0.0, -20.0])


# --- 6.1 (exercise 3 of the source chapter) ---------------------------------------------------------


def test_exercise_6_1_accepts_a_good_numeric_jacobian():
    feedback = check_exercise_6_1(numeric_jacobian(_chain_tip(), exercise_6_1_q(), 1e-6))
    assert feedback.all_correct and "right" in str(feedback)


@pytest.mark.parametrize("make, phrase", [
    (lambda J, f: J[[0, 2]], "two rows"),
    (lambda J, f: np.zeros((3, 14)), "more columns"),
    (lambda J, f: J * math.pi / 180, "per degree"),
    (lambda J, f: numeric_jacobian(f, exercise_6_1_q(), 1e-2), "step of about 1e-02"),
    (lambda J, f: np.zeros((3, 3)), "recomputing the kinematics"),
    (lambda J, f: exercise_6_1_reference([0.0, 0.0, 0.0]), "stale"),
    (lambda J, f: -J, "wrong sign"),
    (lambda J, f: J * np.array([1, -1, 1]), "column(s) [2] have the wrong sign"),
    (lambda J, f: J.T, "transpose"),
    (lambda J, f: J + 1e-3 * (np.arange(9).reshape(3, 3) % 2 - 0.5), "no common mistake"),
])
def test_exercise_6_1_diagnoses_common_mistakes(make, phrase):
    feedback = check_exercise_6_1(make(exercise_6_1_reference(), _chain_tip()))
    assert not feedback.all_correct
    assert phrase in str(feedback), str(feedback)


@pytest.mark.parametrize("bad, error", [("J", InputTypeError), (None, InputTypeError), (np.zeros((3, 3, 3)), InputValueError)])
def test_exercise_6_1_malformed(bad, error):
    with pytest.raises(error, match="J_reader"):
        check_exercise_6_1(bad)


# --- 6.2: a column as a tip velocity -----------------------------------------------------------------


def test_exercise_6_2_accepts_the_reference_and_a_rounded_answer():
    assert check_exercise_6_2(J @ RATES).all_correct
    assert check_exercise_6_2(np.round(exercise_6_2_answer(), 4)).all_correct


@pytest.mark.parametrize("answer, phrase", [
    (J @ np.degrees(RATES), "degrees per second"),
    (J.T @ RATES, "Jᵀ q̇"),
    (J @ (RATES * [1, 1, -1]), "lost its minus sign"),
    (J[:, 1] * RATES[1], "only j2"),
    (J[:, 2] * RATES[2], "only j3"),
    (J[:, :2] @ RATES[1:], "shifted by one"),
    (1000 * J @ RATES, "mm/s"),
    (np.array([0.1, 0.0, 0.1]), "none of the usual slips"),
])
def test_exercise_6_2_explains_wrong_answers(answer, phrase):
    feedback = check_exercise_6_2(answer)
    assert not feedback.all_correct and phrase in str(feedback), str(feedback)


def test_exercise_6_2_malformed():
    with pytest.raises(InputValueError, match="v_tip"):
        check_exercise_6_2([0.1, 0.2])
    with pytest.raises(InputTypeError, match="v_tip"):
        check_exercise_6_2("fast")


# --- 6.3: joint torques for a tip force --------------------------------------------------------------


def test_exercise_6_3_accepts_the_reference():
    assert check_exercise_6_3(J.T @ F).all_correct
    assert np.allclose(exercise_6_3_answer(), J.T @ F)


@pytest.mark.parametrize("answer, phrase", [
    (J @ F, "that is J F"),
    (-J.T @ F, "signs are all flipped"),
    (np.linalg.pinv(J) @ F, "pinv(J) F"),
    (J.T @ F[[0, 2, 1]], "y entry"),
    (J.T @ F * math.pi / 180, "per degree"),
    (np.array([1.0, 2.0, 3.0]), "none of the usual slips"),
])
def test_exercise_6_3_explains_wrong_answers(answer, phrase):
    feedback = check_exercise_6_3(answer)
    assert not feedback.all_correct and phrase in str(feedback), str(feedback)


def test_exercise_6_3_malformed():
    with pytest.raises(ArmbookError, match="tau"):
        check_exercise_6_3([1.0, np.nan, 2.0])


# --- 6.4: the weakest direction -------------------------------------------------------------------------


def test_exercise_6_4_accepts_either_sign_and_three_entries():
    u2, F_max = exercise_6_4_answer()
    m = manipulability(task_rows(J, "xz"))
    assert math.isclose(F_max, 1 / m.sigma[1]) and np.allclose(np.abs(u2), np.abs(m.U[:, 1]))
    assert check_exercise_6_4(u2, F_max).all_correct
    assert check_exercise_6_4(-u2, round(F_max, 2)).all_correct
    assert check_exercise_6_4([u2[0], 0.0, u2[1]], F_max).all_correct


@pytest.mark.parametrize("make, phrase", [
    (lambda m, J2, u2, F: (J2[:, 2] / np.linalg.norm(J2[:, 2]), F), "shortest column"),
    (lambda m, J2, u2, F: (m.U[:, 0], F), "u_1, the long axis"),
    (lambda m, J2, u2, F: (3 * u2, F), "unit vector"),
    (lambda m, J2, u2, F: (np.linalg.svd(J)[2][1], F), "right singular vector v_2"),
    (lambda m, J2, u2, F: (u2, m.sigma[1]), "σ_2 itself"),
    (lambda m, J2, u2, F: (u2, 1 / m.sigma[0]), "1/σ_1"),
    (lambda m, J2, u2, F: ([1.0, 1.0], F), "angle to u_2"),
])
def test_exercise_6_4_explains_wrong_answers(make, phrase):
    J2 = task_rows(J, "xz")
    u2, F_max = exercise_6_4_answer()
    feedback = check_exercise_6_4(*make(manipulability(J2), J2, u2, F_max))
    assert not feedback.all_correct and phrase in str(feedback), str(feedback)


def test_exercise_6_4_malformed():
    with pytest.raises(InputValueError, match="weak_dir"):
        check_exercise_6_4([1.0, 0.0, 0.0, 0.0], 1.0)
    with pytest.raises(InputTypeError, match="F_max"):
        check_exercise_6_4([0.0, 1.0], "13 N")


# --- write it yourself: the numeric Jacobian ---------------------------------------------------------


(_notebook_version,) = reader_functions("06_jacobian", ("my_jacobian",), {"np": np})


def test_compare_accepts_the_library_and_the_notebook_version():
    for mine in (lambda f, q, eps: numeric_jacobian(f, q, eps, "central"), _notebook_version):
        feedback = compare_numeric_jacobian(mine)
        assert feedback.all_correct and "all 120 cases" in str(feedback), str(feedback)


def test_compare_names_the_case_of_a_planted_bug():
    def forward(f, q, eps):
        return numeric_jacobian(f, q, eps, "forward")

    feedback = compare_numeric_jacobian(forward)
    assert not feedback.all_correct and "planar_3link at q = [" in str(feedback) and "differs by" in str(feedback)

    def arm6_only_bug(f, q, eps):
        J = numeric_jacobian(f, q, eps, "central")
        return J * 2 if q.size == 6 else J

    text = str(compare_numeric_jacobian(arm6_only_bug))
    assert "arm6 at q = [" in text and "planar_3link at" not in text and "57 more of the 120 cases differ" in text
    with pytest.raises(InputTypeError, match="my_jacobian"):
        compare_numeric_jacobian("central")


# --- the Chinese edition --------------------------------------------------------------------------------


def test_feedback_is_chinese_with_the_same_verdicts():
    J2 = task_rows(J, "xz")
    u2, F_max = exercise_6_4_answer()
    shortest = J2[:, 2] / np.linalg.norm(J2[:, 2])
    answers = [
        (check_exercise_6_1, (numeric_jacobian(_chain_tip(), exercise_6_1_q(), 1e-6),)),
        (check_exercise_6_1, (numeric_jacobian(_chain_tip(), exercise_6_1_q(), 1e-2),)),
        (check_exercise_6_1, (J * math.pi / 180,)), (check_exercise_6_1, (J[[0, 2]],)),
        (check_exercise_6_1, (J + 1e-3 * (np.arange(9).reshape(3, 3) % 2 - 0.5),)),
        (check_exercise_6_2, (J @ RATES,)), (check_exercise_6_2, (J @ np.degrees(RATES),)),
        (check_exercise_6_2, (np.array([0.1, 0.0, 0.1]),)),
        (check_exercise_6_3, (J.T @ F,)), (check_exercise_6_3, (J @ F,)),
        (check_exercise_6_4, (u2, F_max)), (check_exercise_6_4, (shortest, manipulability(J2).sigma[1])),
        (check_exercise_6_4, (np.linalg.svd(J)[2][1], F_max)),
    ]
    # a wrong line says in Chinese what went wrong
    english = assert_same_verdicts_in_chinese(answers, wrong_lines=True, forbidden=("likely cause",))
    assert english == [True, False, False, False, False, True, False, False, True, False, True, False, False]
    with in_language("zh"):
        assert "雅可比" in str(check_exercise_6_1(J * math.pi / 180))
        wrong = compare_numeric_jacobian(lambda f, q, eps: numeric_jacobian(f, q, eps, "forward"))
        assert not wrong and "planar_3link 在 q = [" in str(wrong), str(wrong)
        right = compare_numeric_jacobian(lambda f, q, eps: numeric_jacobian(f, q, eps, "central"))
        assert right and "中心差分 J_pos" in str(right), str(right)
    assert str(check_exercise_6_2(J @ np.degrees(RATES))).startswith("Not quite;")
