"""Chapter 9's checkers: each accepts the reference answer and explains the typical wrong ones."""

import numpy as np
import pytest

from armbook.errors import InputTypeError, InputValueError
from armbook.exercises.ch09_redundancy import (
    EXERCISE_9_2,
    check_exercise_9_1,
    check_exercise_9_2,
    check_exercise_9_3,
    compare_nullspace,
    exercise_9_1_answers,
    exercise_9_3_answers,
    self_motion_direction,
)
from armbook.language import in_language
from armbook.redundancy import nullspace_projector, projected_bias_step
from chinese_feedback import assert_same_verdicts_in_chinese, has_cjk
from reader_cells import reader_functions


def text(feedback) -> str:
    return str(feedback)


# --- exercise 9.1: n - rank J ------------------------------------------------------------------


def test_9_1_reference_answer():
    assert exercise_9_1_answers() == [3, 0, 1, 2]
    assert check_exercise_9_1([3, 0, 1, 2]).all_correct
    assert check_exercise_9_1(np.array([3, 0, 1, 2])).all_correct


def test_9_1_n_minus_m_misses_the_singular_configurations():
    f = check_exercise_9_1([3, 0, 0, 1])
    assert not f.all_correct
    assert "wrist singularity" in text(f)
    assert "that is rank J" in text(f)  # (d): 1 is also the rank of the stretched planar J


def test_9_1_rank_instead_of_spare():
    f = check_exercise_9_1([3, 6, 5, 1])
    assert not f.all_correct
    assert text(f).count("that is rank J") == 3


def test_9_1_other_slips():
    assert "cannot be negative" in text(check_exercise_9_1([-3, 0, 1, 2]))
    assert "number of joints" in text(check_exercise_9_1([6, 0, 1, 2]))
    assert "build J for this task and count: n = 3, rank J = 1" in text(check_exercise_9_1([3, 0, 1, 7]))


def test_9_1_malformed():
    with pytest.raises(InputValueError, match="spare"):
        check_exercise_9_1([3, 0, 1])
    with pytest.raises(InputValueError, match="whole numbers"):
        check_exercise_9_1([3, 0, 1.5, 2])
    with pytest.raises(InputTypeError, match="spare"):
        check_exercise_9_1("three")


# --- exercise 9.2: a self-motion direction ------------------------------------------------------


def test_9_2_reference_answer():
    dq = self_motion_direction(np.radians(EXERCISE_9_2["q_deg"]))
    assert dq[0] > 0 and abs(np.linalg.norm(dq) - 1) < 1e-12
    assert check_exercise_9_2(dq).all_correct
    assert check_exercise_9_2(np.round(dq, 5)).all_correct


def test_9_2_typical_wrong_answers():
    dq = self_motion_direction(np.radians(EXERCISE_9_2["q_deg"]))
    assert "other way round" in text(check_exercise_9_2(-dq))
    assert "not a unit vector" in text(check_exercise_9_2(3 * dq))
    degrees = self_motion_direction(np.array(EXERCISE_9_2["q_deg"], float))
    f = check_exercise_9_2(degrees)
    assert not f.all_correct and "np.radians" in text(f)
    f = check_exercise_9_2([1.0, 0.0, 0.0])
    assert not f.all_correct and "It moves the tip" in text(f)


def test_9_2_malformed():
    with pytest.raises(InputValueError, match="dq"):
        check_exercise_9_2([1.0, 0.0])
    with pytest.raises(InputValueError, match="dq"):
        check_exercise_9_2([np.nan, 0.0, 0.0])


# --- exercise 9.3: where the naive sum rests -------------------------------------------------------


def test_9_3_reference_answer():
    ref = exercise_9_3_answers()
    assert 2.0 < ref["J b"] < 3.0
    assert abs(ref["exact"] - ref["J b"]) < 0.01 * ref["J b"]
    assert check_exercise_9_3(ref["J b"]).all_correct
    assert check_exercise_9_3(ref["exact"]).all_correct
    assert check_exercise_9_3(round(ref["J b"], 2)).all_correct


@pytest.mark.parametrize("key, phrase", [
    ("over alpha", "you divided by α"),
    ("no gain", "gain k = 0.05 is missing"),
    ("b", "the bias in joint space"),
    ("degrees", "np.radians"),
])
def test_9_3_typical_wrong_answers(key, phrase):
    f = check_exercise_9_3(exercise_9_3_answers()[key])
    assert not f.all_correct
    assert phrase in text(f)


def test_9_3_units_and_projected_bias():
    jb = exercise_9_3_answers()["J b"]
    assert "in metres" in text(check_exercise_9_3(jb / 100))
    assert "in millimetres" in text(check_exercise_9_3(jb * 10))
    assert "times 100" in text(check_exercise_9_3(100 * exercise_9_3_answers()["b"]))
    assert "projected bias" in text(check_exercise_9_3(0.0))
    assert "compute b = k" in text(check_exercise_9_3(7.0))


def test_9_3_malformed():
    with pytest.raises(InputTypeError, match="rest_cm"):
        check_exercise_9_3("2.5 cm")
    with pytest.raises(InputValueError, match="rest_cm"):
        check_exercise_9_3(float("inf"))


# --- write it yourself: N = I - J⁺J and the projected bias step -------------------------------------


notebook_projector, notebook_step = reader_functions("09_redundancy", ("my_projector", "my_step"), {"np": np})


def test_compare_accepts_the_library_and_the_notebook_versions():
    f = compare_nullspace(nullspace_projector, projected_bias_step)
    assert f.all_correct and "all 120 cases" in text(f)
    f = compare_nullspace(notebook_projector, notebook_step)
    assert f.all_correct and text(f).count("agrees with the library on all 120 cases") == 2


def test_compare_names_the_bias_outside_the_projector():
    def naive(J, e, q, lower, upper, k=0.05, lam=0.02):
        dq_dls = J.T @ np.linalg.solve(J @ J.T + lam**2 * np.eye(J.shape[0]), e)
        return dq_dls + k * (0.5 * (lower + upper) - q)

    f = compare_nullspace(notebook_projector, naive)
    assert not f.all_correct
    assert "WRONG: for arm6 at q = (" in text(f)  # the first case where it differs, by its configuration
    assert "outside the projector" in text(f)
    assert "N = I - J⁺J agrees with the library on all 120 cases" in text(f)


def test_compare_names_projecting_the_task_step_and_the_sign():
    def all_projected(J, e, q, lower, upper):
        return notebook_projector(J) @ (J.T @ np.linalg.solve(J @ J.T + 0.02**2 * np.eye(J.shape[0]), e)
                                        + 0.05 * (0.5 * (lower + upper) - q))

    def flipped(J, e, q, lower, upper):
        return notebook_step(J, e, q, lower, upper, k=-0.05)

    assert "N multiplies the task step too" in text(compare_nullspace(notebook_projector, all_projected))
    assert "wrong sign" in text(compare_nullspace(notebook_projector, flipped))


def test_compare_names_projector_slips():
    f = compare_nullspace(lambda J: np.eye(J.shape[1]) - J.T @ J, notebook_step)
    assert not f.all_correct and "Jᵀ where the pseudo-inverse" in text(f)
    f = compare_nullspace(lambda J: np.linalg.pinv(J) @ J, notebook_step)
    assert "projector onto the row space" in text(f)


def test_compare_reports_a_crash_with_its_case():
    f = compare_nullspace(notebook_projector, lambda J, e, q, lower, upper: 1 / 0)
    assert not f.all_correct and "raised ZeroDivisionError" in text(f) and "arm6 at q = (" in text(f)


def test_compare_malformed():
    with pytest.raises(InputTypeError, match="my_step"):
        compare_nullspace(notebook_projector, None)
    with pytest.raises(InputTypeError, match="my_projector"):
        compare_nullspace("N", notebook_step)


def test_feedback_is_chinese_with_the_same_verdicts():
    from armbook.exercises.ch09_redundancy import EXERCISE_9_3

    right_dq = self_motion_direction(np.radians(EXERCISE_9_2["q_deg"]))
    answers = [
        (check_exercise_9_1, ([3, 0, 1, 2],)), (check_exercise_9_1, ([3, 0, 0, 1],)),
        (check_exercise_9_1, ([-3, 6, 6, 3],)),
        (check_exercise_9_2, (right_dq,)), (check_exercise_9_2, (-right_dq,)), (check_exercise_9_2, (2 * right_dq,)),
        (check_exercise_9_2, ((1.0, 0.0, 0.0),)),
        (check_exercise_9_3, (exercise_9_3_answers()["J b"],)),
        (check_exercise_9_3, (100 * exercise_9_3_answers()["b"],)), (check_exercise_9_3, (123.0,)),
    ]
    english = assert_same_verdicts_in_chinese(answers, every_line=True)  # every line, not only the marker
    assert english == [True, False, False, True, False, False, False, True, False, False]
    assert EXERCISE_9_3["alpha"] == 0.5
    with in_language("zh"):
        slip = compare_nullspace(notebook_projector, lambda J, e, q, lo, up: notebook_step(J, e, q, lo, up) + 1.0)
        assert not slip.all_correct and has_cjk(str(slip)) and "WRONG" not in str(slip)
        assert "投影偏置步长" in str(slip)
    assert str(check_exercise_9_1([3, 0, 0, 1])).startswith("Not quite;")
