"""Chapter 3's exercises and its write-it-yourself FK: each checker accepts the right answer,
recognises the typical wrong ones and says why, and refuses malformed answers."""

import math

import numpy as np
import pytest

from armbook.demos.fk import arm6_dh_frames
from armbook.dh import dh_table_from_model, fk_dh
from armbook.errors import InputTypeError, InputValueError
from armbook.exercises.ch03_forward_kinematics import (
    EXERCISE_3_1,
    EXERCISE_3_2,
    EXERCISE_3_3,
    check_exercise_3_1,
    check_exercise_3_2,
    check_exercise_3_3,
    compare_fk,
    exercise_3_2_reference,
    exercise_3_3_reference,
    fk_cases,
)
from armbook.fk import KinematicChain
from armbook.frames import invert_transform, make_transform
from armbook.language import in_language
from armbook.models import load
from armbook.planar import fk_2link
from armbook.so3 import rot_x, rot_z
from chinese_feedback import assert_same_verdicts_in_chinese, has_cjk
from reader_cells import reader_functions


@pytest.fixture(scope="module")
def arm6():
    model, _ = load("arm6")
    return KinematicChain.from_model(model, "end_effector"), dh_table_from_model(model, "end_effector")


# --- Exercise 3.1 (exercise 2 of the source chapter) ------------------------------------------


def test_exercise_3_1_right_answers():
    truth = fk_2link(np.radians(EXERCISE_3_1["q_deg"]), EXERCISE_3_1["L1"], EXERCISE_3_1["L2"])
    for answer in (truth, truth.round(4), truth.round(3), (0.2897, 0.5019)):  # the last: rounded parts added
        feedback = check_exercise_3_1(answer)
        assert feedback.all_correct, str(feedback)
        assert "(0.2121, 0.2121)" in str(feedback) and "(0.0776, 0.2898)" in str(feedback)


@pytest.mark.parametrize("answer,words", [
    ((0.0621, 0.4719), ["q2 alone"]),
    ((0.5019, 0.2898), ["sin and cos are swapped"]),
    ((0.4504, -0.0703), ["as degrees"]),
    ((0.5517, 0.2039), ["2 common slips", "as degrees", "q2 alone"]),
    ((0.2121, 0.2121), ["end of link 1 only"]),
    ((0.0776, 0.2898), ["link 2's contribution alone"]),
    ((289.78, 501.86), ["millimetres"]),
    ((0.1, 0.1), ["none of the usual slips"]),
])
def test_exercise_3_1_wrong_answers_say_why(answer, words):
    feedback = check_exercise_3_1(answer)
    assert not feedback.all_correct
    text = str(feedback)
    assert "WRONG" in text and "(0.2898, 0.5019)" in text
    for w in words:
        assert w in text


def test_exercise_3_1_tolerance():
    assert not check_exercise_3_1((0.2898 + 0.002, 0.5019)).all_correct
    assert check_exercise_3_1((0.2898 + 0.002, 0.5019), tol=0.005).all_correct


@pytest.mark.parametrize("bad", [(0.29,), (0.29, 0.5, 0.0), (float("nan"), 0.5), "0.29, 0.50"])
def test_exercise_3_1_bad_answers_raise(bad):
    with pytest.raises((InputValueError, InputTypeError), match="answer"):
        check_exercise_3_1(bad)


def test_exercise_3_1_bad_tolerance_raises():
    with pytest.raises(InputValueError, match="tol"):
        check_exercise_3_1((0.29, 0.5), tol=0.0)


# --- Exercise 3.2: two DH rows of a changed arm ------------------------------------------------

RIGHT_ROWS = [[0.05, -90.0, 0.0, 0.0], [0.0, 90.0, -0.32, 0.0]]


def test_exercise_3_2_reference_is_the_changed_models_table():
    np.testing.assert_allclose(exercise_3_2_reference(), RIGHT_ROWS, atol=1e-12)
    model, _ = load("arm6")
    model.body("link4").pos[:] = EXERCISE_3_2["pos"]
    rows = dh_table_from_model(model).rows
    assert rows[3].d == pytest.approx(-0.32, abs=1e-12) and rows[2].a == pytest.approx(0.05, abs=1e-12)


def test_exercise_3_2_accepts_the_right_rows():
    for rows in (RIGHT_ROWS, np.array(RIGHT_ROWS) + 1e-4):
        feedback = check_exercise_3_2(rows)
        assert feedback.all_correct, str(feedback)
        assert "WRONG" not in str(feedback)


def _with(row: int, col: int, value: float) -> list[list[float]]:
    rows = [list(r) for r in RIGHT_ROWS]
    rows[row][col] = value
    return rows


@pytest.mark.parametrize("rows,entry,phrase", [
    (_with(1, 2, 0.32), "d_4 = 0.32", "the wrist centre lies behind frame 3"),  # the sign of d4
    (_with(0, 1, 90.0), "α_3 = 90", "right-hand rule"),  # the sign of alpha3
    (_with(0, 1, -math.pi / 2), "α_3 = -1.5708", "in radians"),
    (_with(0, 0, 0.03), "a_3 = 0.03", "unchanged arm6's value"),
    (_with(1, 2, -0.28), "d_4 = -0.28", "unchanged arm6's value"),
    (_with(0, 0, 50.0), "a_3 = 50", "millimetres"),
    (_with(0, 0, 0.32), "a_3 = 0.32", "a_3 and d_4 are swapped"),
    (_with(1, 2, -0.05), "d_4 = -0.05", "a_3 and d_4 are swapped"),
    (_with(0, 0, -0.05), "a_3 = -0.05", "never negative"),
    (_with(1, 3, 90.0), "θ offset_4 = 90", "row-by-row reading"),
])
def test_exercise_3_2_wrong_entries_say_why(rows, entry, phrase):
    feedback = check_exercise_3_2(rows)
    assert not feedback.all_correct
    wrong = [line for line in feedback.lines if "WRONG" in line]
    assert len(wrong) == 1 and entry in wrong[0] and phrase in wrong[0], str(feedback)


def test_exercise_3_2_the_notebooks_first_attempt_is_the_sign_of_d4():
    feedback = check_exercise_3_2([[0.05, -90.0, 0.0, 0.0], [0.0, 90.0, 0.32, 0.0]])
    assert not feedback.all_correct and "so d_4 is negative" in str(feedback)


@pytest.mark.parametrize("bad,error", [
    ([0.05, -90.0, 0.0, 0.0], InputValueError),  # one row only
    ([[0.05, -90.0, 0.0], [0.0, 90.0, -0.32]], InputValueError),  # three entries per row
    ([[0.05, -90.0, 0.0, float("nan")], [0.0, 90.0, -0.32, 0.0]], InputValueError),
    ("0.05 -90 0 0", InputTypeError),
])
def test_exercise_3_2_malformed_answers_raise(bad, error):
    with pytest.raises(error, match="rows"):
        check_exercise_3_2(bad)


# --- Exercise 3.3: the tool in the DH base frame -----------------------------------------------


def _q33():
    return np.radians(EXERCISE_3_3["q_deg"])


def test_exercise_3_3_accepts_both_right_constructions(arm6):
    chain, table = arm6
    for T in (invert_transform(table.T_world_dh0) @ chain.fk(_q33()), fk_dh(table, _q33()) @ table.T_dhn_site):
        feedback = check_exercise_3_3(T)
        assert feedback.all_correct, str(feedback)
    np.testing.assert_allclose(exercise_3_3_reference(), T, atol=1e-12)


@pytest.mark.parametrize("make,phrase", [
    (lambda W, T, table: T, "the tool in world coordinates"),
    (lambda W, T, table: W @ T, "not by its inverse"),
    (lambda W, T, table: T @ invert_transform(W), "on the wrong side"),
    (lambda W, T, table: invert_transform(invert_transform(W) @ T), "T_tool_dh0"),
    (lambda W, T, table: W.T @ T, "transpose of a 4x4 transform is not its inverse"),
    (lambda W, T, table: fk_dh(table, _q33()), "multiply by T_dh6_tool"),
    (lambda W, T, table: invert_transform(W) @ T + _shift(0.01), "rotation is right but the position"),
])
def test_exercise_3_3_wrong_answers_say_why(arm6, make, phrase):
    chain, table = arm6
    feedback = check_exercise_3_3(make(table.T_world_dh0, chain.fk(_q33()), table))
    assert not feedback.all_correct
    assert phrase in str(feedback), str(feedback)


def _shift(dz: float) -> np.ndarray:
    S = np.zeros((4, 4))
    S[2, 3] = dz
    return S


@pytest.mark.parametrize("bad,error", [(np.eye(3), InputValueError), (np.full((4, 4), np.nan), InputValueError),
                                       ("eye(4)", InputTypeError)])
def test_exercise_3_3_malformed_answers_raise(bad, error):
    with pytest.raises(error, match="T_dh0_tool"):
        check_exercise_3_3(bad)


# --- write it yourself: FK as a product of transforms -------------------------------------------


#: Planted bugs in the notebook's my_fk: (old text, new text) of its cell.
BUGS = {
    "drop_base": ("T_world_tool = table.T_world_dh0", "T_world_tool = np.eye(4)"),
    "drop_tool": ("return T_world_tool @ table.T_dhn_site", "return T_world_tool"),
    "swap": ("Rot_z(theta_i) @ Trans(0, 0, row.d) @ Trans(row.a, 0, 0)",
             "Trans(row.a, 0, 0) @ Rot_z(theta_i) @ Trans(0, 0, row.d)"),
}


def _notebook_fk(table, bug: str | None = None):
    """The notebook's my_fk, taken from its cell, with an optional planted bug."""
    namespace = {"np": np, "make_transform": make_transform, "rot_x": rot_x, "rot_z": rot_z, "table": table}
    return reader_functions("03_forward_kinematics", ("my_fk",), namespace, (BUGS[bug],) if bug else ())[0]


def test_compare_fk_accepts_the_library_and_the_notebook(arm6):
    chain, table = arm6
    for fk in (chain.fk, _notebook_fk(table)):
        feedback = compare_fk(fk)
        assert feedback.all_correct, str(feedback)
        assert "all 200 cases" in str(feedback)


def test_compare_fk_cases_start_at_zero_and_stay_in_the_limits(arm6):
    chain, _ = arm6
    cases = fk_cases()
    assert len(cases) == 200 and not cases[0][0].any()
    Q = np.array([c[0] for c in cases])
    assert np.all(Q >= chain.lower) and np.all(Q <= chain.upper)


@pytest.mark.parametrize("bug,phrase", [
    ("drop_base", "without T_world_dh0"),
    ("drop_tool", "without T_dh6_tool"),
    ("swap", "differ"),
])
def test_compare_fk_rejects_a_planted_bug_and_names_the_case(arm6, bug, phrase):
    _, table = arm6
    feedback = compare_fk(_notebook_fk(table, bug))
    text = str(feedback)
    assert not feedback.all_correct and "WRONG: for q = (" in text and phrase in text, text


def test_compare_fk_reports_an_exception_with_its_case():
    def broken(q):
        raise ZeroDivisionError("oops")
    feedback = compare_fk(broken)
    assert not feedback.all_correct and "raised ZeroDivisionError" in str(feedback)


def test_compare_fk_refuses_a_non_function():
    with pytest.raises(InputTypeError, match="my_fk"):
        compare_fk("my_fk")


def test_the_dh_demo_reports_the_readers_fk(arm6):
    _, table = arm6
    demo = arm6_dh_frames(fk=_notebook_fk(table))
    assert "tool by your FK" in demo.caption.value and "largest difference" in demo.caption.value
    gap = float(demo.caption.value.rsplit("largest difference", 1)[1].split()[0])
    assert gap < 1e-12
    broken = arm6_dh_frames(fk=_notebook_fk(table, "drop_base"))
    assert float(broken.caption.value.rsplit("largest difference", 1)[1].split()[0]) > 0.05
    with pytest.raises(InputTypeError, match="fk"):
        arm6_dh_frames(fk=42)


@pytest.mark.parametrize("check,answer", [
    (check_exercise_3_1, (0.2898, 0.5019)), (check_exercise_3_1, (0.0621, 0.4719)),
    (check_exercise_3_1, (0.5517, 0.2039)), (check_exercise_3_1, (0.1, 0.1)),
    (check_exercise_3_2, RIGHT_ROWS), (check_exercise_3_2, _with(1, 2, 0.32)), (check_exercise_3_2, _with(1, 3, 90.0)),
    (check_exercise_3_3, "right"), (check_exercise_3_3, "world"), (check_exercise_3_3, "shifted"),
])
def test_feedback_in_chinese_keeps_the_verdict(arm6, check, answer):
    chain, table = arm6
    if check is check_exercise_3_3:
        T_dh0_tool = invert_transform(table.T_world_dh0) @ chain.fk(_q33())
        answer = {"right": T_dh0_tool, "world": chain.fk(_q33()), "shifted": T_dh0_tool + _shift(0.01)}[answer]
    assert_same_verdicts_in_chinese([(check, (answer,))], same_line_count=True)


@pytest.mark.parametrize("bug,missing", [(None, None), ("drop_base", "T_world_dh0"), ("drop_tool", "T_dh6_tool")])
def test_compare_fk_in_chinese_keeps_the_verdict(arm6, bug, missing):
    _, table = arm6
    fk = _notebook_fk(table, bug)
    assert assert_same_verdicts_in_chinese([(compare_fk, (fk, 20))]) == [bug is None]
    if missing:
        with in_language("zh"):
            last = compare_fk(fk, 20).lines[-1]
        assert has_cjk(last) and missing in last, last


def test_the_dh_table_and_the_demo_readout_in_chinese(arm6):
    _, table = arm6
    with in_language("zh"):
        text = str(table)
        demo = arm6_dh_frames(0.15, None, 0.25, _notebook_fk(table))
    assert has_cjk(text) and "-0.2800" in text
    assert has_cjk(demo.caption.value) and "MuJoCo" in demo.caption.value
