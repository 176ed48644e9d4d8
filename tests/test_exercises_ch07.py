"""Chapter 7's checkers accept the reference answers, explain the typical wrong ones, and refuse malformed input;
compare_steps accepts the library's and the notebook's steps and names the case where a planted bug differs."""

import math

import numpy as np
import pytest
from armbook.errors import InputTypeError, InputValueError
from armbook.exercises.ch07_singularities import (EXERCISE_7_2, check_exercise_7_1, check_exercise_7_2,
                                                  check_exercise_7_3, check_exercise_7_4, compare_steps,
                                                  exercise_7_1_answers, exercise_7_3_answers, exercise_7_4_poses,
                                                  pose_facts, step_cases)
from armbook.singularity import dls_step, pinv_step
from chinese_feedback import assert_same_verdicts_in_chinese
from reader_cells import reader_functions


def rejected(feedback, phrase):
    text = str(feedback)
    return not feedback.all_correct and text.startswith("Not quite;") and phrase in text


# --- 7.1 (exercise 4 of the source chapter) ------------------------------------------------------------------


def test_7_1_accepts_the_reference():
    ref = exercise_7_1_answers()
    assert ref["dq_pinv"] == pytest.approx(2 * 7.888, rel=1e-3)  # half the ε of the table's 0.01 row
    right = check_exercise_7_1(ref["sigma_min"], ref["dq_pinv"], ref["dq_dls"])
    assert right.all_correct and "WRONG" not in str(right)
    assert check_exercise_7_1(ref["sigma_min"] * 1.005, ref["dq_pinv"] * 0.995, ref["dq_dls"]).all_correct  # 1 %


@pytest.mark.parametrize("slip,phrase", [
    ("sigma_3", "σ_3"), ("sigma_1", "largest"), ("pinv_deg", "degrees"), ("pinv_is_dls", "DLS step"),
    ("lambda_not_squared", "λ·I instead of λ²·I"), ("dls_is_pinv", "+ λ² I term is missing"),
    ("dls_deg", "degrees"), ("other", "expected")])
def test_7_1_explains_the_typical_slips(slip, phrase):
    ref = exercise_7_1_answers()
    s, p, d = ref["sigma_min"], ref["dq_pinv"], ref["dq_dls"]
    args = {"sigma_3": (0.0, p, d), "sigma_1": (ref["sigma_1"], p, d), "pinv_deg": (s, ref["dq_pinv_deg"], d),
            "pinv_is_dls": (s, d, d), "lambda_not_squared": (s, p, ref["dls_lambda_not_squared"]),
            "dls_is_pinv": (s, p, p), "dls_deg": (s, p, ref["dq_dls_deg"]), "other": (s, p, 1.23)}[slip]
    assert rejected(check_exercise_7_1(*args), phrase)


def test_7_1_malformed():
    with pytest.raises(InputTypeError, match="dq_pinv"):
        check_exercise_7_1(0.1, "7.9", 0.03)
    with pytest.raises(InputValueError, match="finite"):
        check_exercise_7_1(math.nan, 7.9, 0.03)


# --- 7.2 ---------------------------------------------------------------------------------------------------


def test_7_2_accepts_the_reference():
    truth = EXERCISE_7_2["dx"] / (2 * math.radians(EXERCISE_7_2["cap_deg"]))
    assert truth == pytest.approx(0.0716, abs=1e-4)
    assert check_exercise_7_2(truth).all_correct and check_exercise_7_2(truth * 1.005).all_correct


@pytest.mark.parametrize("value,phrase", [
    (0.005 / (2 * 2.0), "cap in degrees"), (0.005 / math.radians(2), "factor 2 is missing"),
    ((0.005 / (2 * math.radians(2))) ** 2, "that is λ²"), (math.sqrt(0.005 / (2 * math.radians(2))), "not |Δx|/(2λ²)"),
    (2 * math.radians(2) / 0.005, "upside down"), (0.05, "above the cap"), (0.2, "more damping than needed"),
    (0.0, "λ must be > 0")])
def test_7_2_explains_the_typical_slips(value, phrase):
    assert rejected(check_exercise_7_2(value), phrase)


def test_7_2_malformed():
    with pytest.raises(InputTypeError, match="lam"):
        check_exercise_7_2([0.07])
    with pytest.raises(InputValueError, match="finite"):
        check_exercise_7_2(math.inf)


# --- 7.3 ---------------------------------------------------------------------------------------------------


def test_7_3_accepts_the_reference():
    ref = exercise_7_3_answers()
    assert ref["sigma_min"] < 0.04 and ref["lam"] == pytest.approx(0.02 * math.sqrt(1 - (ref["sigma_min"] / 0.04) ** 2))
    right = check_exercise_7_3(ref["lam"], ref["dq"])
    assert right.all_correct and "WRONG" not in str(right)


@pytest.mark.parametrize("slip,phrase", [
    ("lam_squared", "that is λ²"), ("lam_no_sqrt", "the rule is for λ²"), ("lam_not_squared_ratio", "is squared"),
    ("lam_max", "that is λ_max"), ("zero", "only for σ_min >= σ₀"), ("dq_deg", "degrees"),
    ("dq_fixed", "fixed λ_max"), ("dq_pinv", "pinv step")])
def test_7_3_explains_the_typical_slips(slip, phrase):
    ref = exercise_7_3_answers()
    lam, dq = ref["lam"], ref["dq"]
    if slip.startswith("dq"):
        dq = ref[slip]
    else:
        lam = 0.0 if slip == "zero" else ref[slip]
    assert rejected(check_exercise_7_3(lam, dq), phrase)


def test_7_3_a_step_consistent_with_a_wrong_lambda_is_recognised():
    from armbook.exercises.ch07_singularities import _dls_norm

    ref = exercise_7_3_answers()
    feedback = check_exercise_7_3(ref["lam_no_sqrt"], _dls_norm(ref["lam_no_sqrt"]))
    assert rejected(feedback, "the DLS step for your λ")


def test_7_3_malformed():
    with pytest.raises(InputTypeError, match="dq"):
        check_exercise_7_3(0.015, None)


# --- 7.4 ---------------------------------------------------------------------------------------------------


def test_7_4_the_kinds_agree_with_sigma_and_the_geometry():
    for q, kind in exercise_7_4_poses():
        f = pose_facts(q)
        assert (f["sigma_min"] < 1e-12) == (kind != "none"), (kind, f)
        assert (f["sin_j5"] < 1e-12) == (kind == "wrist")
        assert (f["wc_off_axis"] < 1e-12) == (kind == "shoulder")
        assert (f["j3_from_outstretched"] < 1e-12) == (kind == "boundary")
        if kind == "none":
            assert f["sigma_min"] > 0.01


def test_7_4_accepts_the_reference():
    kinds = [k for _, k in exercise_7_4_poses()]
    assert kinds == ["none", "shoulder", "wrist", "boundary", "none"]
    assert check_exercise_7_4(kinds).all_correct
    assert check_exercise_7_4(tuple(kinds)).all_correct


@pytest.mark.parametrize("index,wrong,phrase", [
    (0, "boundary", "J3 = 0 is not outstretched"), (4, "wrist", "the wrist singularity is J5 = 0"),
    (1, "none", "on the J1 axis"), (3, "none", "in line with the upper arm"), (2, "shoulder", "J4 and J6 axes coincide"),
    (0, "shoulder", "the shoulder singularity is the wrist centre on the J1 axis")])
def test_7_4_explains_the_typical_slips(index, wrong, phrase):
    kinds = [k for _, k in exercise_7_4_poses()]
    kinds[index] = wrong
    feedback = check_exercise_7_4(kinds)
    assert rejected(feedback, phrase) and f"pose {index + 1} is" in str(feedback)


@pytest.mark.parametrize("bad", ["wrist", ["none"] * 4, ["none", "shoulder", "wrist", "boundary", "elbow"], 5])
def test_7_4_malformed(bad):
    with pytest.raises(InputValueError, match="kinds"):
        check_exercise_7_4(bad)


# --- write it yourself: compare_steps ----------------------------------------------------------------------


notebook_pinv_step, notebook_dls_step = reader_functions("07_singularities", ("my_pinv_step", "my_dls_step"),
                                                         {"np": np})


def test_the_cases_are_many_near_singular_and_of_modest_size():
    cases = step_cases()
    assert len(cases) >= 100
    ratios = [np.linalg.svd(J, compute_uv=False)[[0, -1]] for J, *_ in cases]
    assert min(s[1] / s[0] for s in ratios) < 2e-3  # near-singular ones included
    assert max(np.linalg.norm(pinv_step(J, dx)) for J, dx, *_ in cases) <= 0.11  # absolute 1e-12 is meaningful


@pytest.mark.parametrize("mine", [(pinv_step, dls_step), (notebook_pinv_step, notebook_dls_step),
                                  (lambda J, dx: np.linalg.lstsq(J, dx, rcond=None)[0],
                                   lambda J, dx, lam: np.linalg.solve(J.T @ J + lam**2 * np.eye(J.shape[1]), J.T @ dx))])
def test_compare_steps_accepts_correct_versions(mine):
    feedback = compare_steps(*mine)
    assert feedback.all_correct and str(feedback).startswith("All correct.")
    assert str(feedback).count("agrees with the library on all 140 cases") == 2


def test_compare_steps_names_the_case_of_a_planted_bug():
    lam_not_squared = lambda J, dx, lam: J.T @ np.linalg.solve(J @ J.T + lam * np.eye(J.shape[0]), dx)  # noqa: E731
    feedback = compare_steps(notebook_pinv_step, lam_not_squared)
    text = str(feedback)
    assert not feedback.all_correct and "right: the pinv step" in text
    assert "WRONG: for random 2x3 J, σ from" in text and "λ = " in text and "cases differ" in text
    only_the_arm = [c for c in step_cases() if c[3].startswith("the 3-link arm")]
    no_transpose = lambda J, dx: np.linalg.pinv(J.T).T @ dx * 1.0001  # noqa: E731
    text = str(compare_steps(no_transpose, notebook_dls_step, only_the_arm))
    assert "WRONG: for the 3-link arm at ε = 1 rad" in text and "right: the DLS step" in text


def test_compare_steps_reports_a_crash_and_refuses_non_callables():
    def crashes(J, dx):
        raise RuntimeError("boom")

    text = str(compare_steps(crashes, notebook_dls_step))
    assert "raised RuntimeError: boom" in text
    with pytest.raises(InputTypeError, match="my_dls_step"):
        compare_steps(notebook_pinv_step, "J.T @ dx")


# --- the Chinese edition -----------------------------------------------------------------------------------


def test_feedback_is_chinese_with_the_same_verdicts():
    ref1, ref3 = exercise_7_1_answers(), exercise_7_3_answers()
    truth = EXERCISE_7_2["dx"] / (2 * math.radians(EXERCISE_7_2["cap_deg"]))
    kinds = [k for _, k in exercise_7_4_poses()]
    answers = [
        (check_exercise_7_1, (ref1["sigma_min"], ref1["dq_pinv"], ref1["dq_dls"])),
        (check_exercise_7_1, (0.0, ref1["dq_pinv_deg"], ref1["dls_lambda_not_squared"])),
        (check_exercise_7_2, (truth,)), (check_exercise_7_2, (0.05,)), (check_exercise_7_2, (0.0,)),
        (check_exercise_7_3, (ref3["lam"], ref3["dq"])), (check_exercise_7_3, (ref3["lam_no_sqrt"], ref3["dq_pinv"])),
        (check_exercise_7_4, (kinds,)), (check_exercise_7_4, (["boundary", "none", "wrist", "boundary", "wrist"],)),
    ]
    english = assert_same_verdicts_in_chinese(answers, every_line=True)  # every line, not only the marker
    assert english == [True, False, True, False, False, True, False, True, False]
    assert str(check_exercise_7_2(0.05)).startswith("Not quite;")
