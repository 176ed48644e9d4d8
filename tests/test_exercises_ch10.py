"""Chapter 10's checkers: each accepts the reference answer, rejects the typical wrong ones with
the right explanation, and raises armbook's errors for malformed answers."""

import numpy as np
import pytest

from armbook.errors import ArmbookError, InputTypeError, InputValueError
from armbook.exercises.ch10_troubleshooting import (
    CASES,
    EXERCISE_10_2,
    check_exercise_10_1,
    check_exercise_10_2,
    diagnosis_traces,
    run_settings,
)
from armbook.language import in_language
from armbook.workspace import quick_distance_test, reach_bound
from armbook.models import load
from chinese_feedback import WRONG_MARK, assert_same_verdicts_in_chinese, has_cjk

REFERENCE_10_1 = {"A": 7, "B": 1, "C": 2, "D": 3, "E": 1}


def line_of(feedback, case: str) -> str:
    return next(line for line in feedback.lines if f"case {case} " in line)


# --- Exercise 10.1 -------------------------------------------------------------------------------


def test_the_recorded_runs_show_what_the_solution_says():
    t = diagnosis_traces()
    assert [c.label for c in CASES] == list(t) == list(REFERENCE_10_1)
    assert {k: v.case.row for k, v in t.items()} == REFERENCE_10_1
    # A: reachable, not singular, the error alternates without settling
    assert t["A"].reachable and t["A"].sigma.min() > 0.1 and not t["A"].run.converged
    tail = t["A"].run.error[-6:]
    np.testing.assert_allclose(tail[::2], tail[0], atol=0.01)
    assert abs(tail[1] - tail[0]) > 0.1
    # B and E: out of reach, never closer than distance - reach; σ_min dips on the way
    for k in ("B", "E"):
        assert not t[k].reachable and not t[k].run.converged
        assert t[k].run.error.min() >= t[k].distance - t[k].bound.radius - 1e-9
        assert t[k].sigma.min() < t[k].sigma[0] / 5
    assert t["E"].run.outside_limits() and t["E"].run.steps.max() > np.pi  # the twitch and the limits, as decoys
    # C: near singular at the start, the first step blows the error up, reachable
    assert t["C"].reachable and t["C"].sigma[0] < 1e-3 and t["C"].blow_up > 20
    # D: converges with j2 beyond its limit
    assert t["D"].run.converged and t["D"].run.outside_limits() == ["j2"]
    assert all(not t[k].run.outside_limits() for k in "ABC")
    text = str(t["A"])
    assert text.startswith("case A: planar_3link") and "0.832 m from the shoulder; reach 0.900 m" in text


def test_10_1_accepts_the_reference_and_names_the_fixes():
    feedback = check_exercise_10_1(REFERENCE_10_1)
    assert feedback.all_correct and str(feedback).startswith("All correct.")
    assert "fix: clip q after every step" in line_of(feedback, "D")
    assert "quick distance test" in line_of(feedback, "B")
    assert "damped least squares" in line_of(feedback, "C")
    assert check_exercise_10_1({k: np.int64(v) for k, v in REFERENCE_10_1.items()}).all_correct


@pytest.mark.parametrize("case,said,phrase", [
    ("A", 1, "the quick test cannot rule this target out: it is 0.832 m from the shoulder"),
    ("A", 2, "σ_min at the start is 0.103 m/rad, far from 0"),
    ("B", 7, "no step size can fix that: the target is 0.963 m from the shoulder, beyond the reach of 0.900 m"),
    ("B", 2, "This loop already uses DLS; no damping, not even a larger λ, makes the target reachable"),
    ("C", 7, "a smaller α would only shrink a step that still points along the lost direction"),
    ("C", 1, "within the reach of 0.900 m"),
    ("D", 7, "the error falls steadily and the loop converged"),
    ("D", 1, "and the loop converged"),
    ("E", 2, "only because the arm stretches towards a target it cannot reach"),
    ("E", 3, "row 3 is a converged answer beyond a limit"),
    ("A", 3, "no joint ends outside its limits (this loop clips to them)"),
    ("A", 4, "only a position was asked for"),
    ("B", 5, "recomputes the kinematics at every iterate"),
    ("C", 6, "several solutions show only when you compare runs"),
])
def test_10_1_explains_each_typical_wrong_row(case, said, phrase):
    feedback = check_exercise_10_1(REFERENCE_10_1 | {case: said})
    assert not feedback.all_correct
    line = line_of(feedback, case)
    assert line.startswith(f"  WRONG: case {case} is not row {said}") and phrase in line
    assert sum("WRONG" in line for line in feedback.lines) == 1


def test_10_1_the_stored_first_attempt_gets_four_explanations():
    feedback = check_exercise_10_1({"A": 1, "B": 7, "C": 7, "D": 3, "E": 2})
    assert not feedback.all_correct
    assert [("WRONG" in line) for line in feedback.lines] == [True, True, True, False, True]


@pytest.mark.parametrize("bad,error,match", [
    ([7, 1, 2, 3, 1], InputTypeError, "answer must be a dict"),
    ({"A": 7, "B": 1, "C": 2, "D": 3}, InputValueError, r"missing \['E'\]"),
    (REFERENCE_10_1 | {"F": 2}, InputValueError, r"unknown \['F'\]"),
    (REFERENCE_10_1 | {"C": 8}, InputValueError, r"answer\['C'\] must be a row number 1 to 7"),
    (REFERENCE_10_1 | {"C": 0}, InputValueError, r"answer\['C'\]"),
    (REFERENCE_10_1 | {"C": "2"}, InputTypeError, r"answer\['C'\]"),
    (REFERENCE_10_1 | {"C": 2.0}, InputTypeError, r"answer\['C'\]"),
    (REFERENCE_10_1 | {"C": True}, InputTypeError, r"answer\['C'\]"),
])
def test_10_1_malformed_answers_raise_armbooks_errors(bad, error, match):
    with pytest.raises(error, match=match):
        check_exercise_10_1(bad)


# --- Exercise 10.2 -------------------------------------------------------------------------------


def test_10_2_the_two_calls_fail_at_full_step_and_the_screen_tells_them_apart():
    model, _ = load("planar_3link")
    bound = reach_bound(model, "tip")
    assert not run_settings("P", 1.0).success and not run_settings("Q", 1.0).success
    assert not quick_distance_test(EXERCISE_10_2["P"], bound.p_world, bound.lengths).certainly_unreachable
    assert quick_distance_test(EXERCISE_10_2["Q"], bound.p_world, bound.lengths).certainly_unreachable
    assert run_settings("P", 0.2).success  # the solution's setting
    with pytest.raises(InputValueError, match="label"):
        run_settings("R", 0.2)


def test_10_2_accepts_the_reference_and_other_converging_settings():
    feedback = check_exercise_10_2({"P": {"alpha": 0.2}, "Q": None})
    assert feedback.all_correct
    assert "converged in" in feedback.lines[0] and "no setting can make Q converge" in feedback.lines[1]
    assert check_exercise_10_2({"P": {"alpha": 0.3, "lam": 0.02}, "Q": None}).all_correct
    assert check_exercise_10_2({"P": {"alpha": 1.0, "lam": 0.5}, "Q": None}).all_correct  # heavy damping also shortens steps


@pytest.mark.parametrize("answer,index,phrases", [
    ({"P": {"alpha": 0.5, "lam": 0.1}, "Q": None}, 0,
     ["stalled 0.190 m from P", "j2, j3 pressed against their limits", "take a smaller fraction α",
      "Raising λ to 0.1 was not enough"]),
    ({"P": {"alpha": 0.01}, "Q": None}, 0, ["after 200 iterations", "only crawls; take a larger α"]),
    ({"P": None, "Q": None}, 0, ["P is not out of reach", "within the reach of 0.900 m"]),
    ({"P": {"alpha": 2.0}, "Q": None}, 0, ["α = 2 would take more than the whole linearised step"]),
    ({"P": {"alpha": 0.2}, "Q": {"alpha": 0.2, "lam": 0.1}}, 1,
     ["Q is 0.920 m from the shoulder, beyond the reach of 0.900 m", "Raising λ only damps the steps", "Answer None"]),
    ({"P": {"alpha": 0.2}, "Q": {"alpha": 0.2}}, 1, ["and so will any setting", "Answer None"]),
])
def test_10_2_explains_each_typical_wrong_answer(answer, index, phrases):
    feedback = check_exercise_10_2(answer)
    assert not feedback.all_correct
    line = feedback.lines[index]
    assert line.startswith("  WRONG")
    for phrase in phrases:
        assert phrase in line
    other = feedback.lines[1 - index]
    assert other.startswith("  right")
    if "Raising λ only" not in line:
        assert "Raising λ only" not in other


@pytest.mark.parametrize("bad,error,match", [
    ((0.2, None), InputTypeError, "answer must be a dict"),
    ({"P": {"alpha": 0.2}}, InputValueError, r"missing \['Q'\]"),
    ({"P": 0.2, "Q": None}, InputTypeError, r"answer\['P'\] must be None or a dict"),
    ({"P": {"lam": 0.1}, "Q": None}, InputValueError, r"answer\['P'\] must hold 'alpha'"),
    ({"P": {"alpha": 0.2, "beta": 1}, "Q": None}, InputValueError, r"answer\['P'\] must hold 'alpha'"),
    ({"P": {"alpha": 0.0}, "Q": None}, InputValueError, r"answer\['P'\]\['alpha'\]"),
    ({"P": {"alpha": "0.2"}, "Q": None}, InputTypeError, r"answer\['P'\]\['alpha'\]"),
    ({"P": {"alpha": 0.2, "lam": -0.1}, "Q": None}, InputValueError, r"answer\['P'\]\['lam'\]"),
    ({"P": {"alpha": 0.2}, "Q": {"alpha": float("nan")}}, InputValueError, r"answer\['Q'\]\['alpha'\]"),
])
def test_10_2_malformed_answers_raise_armbooks_errors(bad, error, match):
    with pytest.raises(error, match=match) as raised:
        check_exercise_10_2(bad)
    assert isinstance(raised.value, ArmbookError)


# --- the Chinese edition ---------------------------------------------------------------------------

@pytest.mark.parametrize("check,answer", [
    (check_exercise_10_1, {"A": 1, "B": 7, "C": 7, "D": 3, "E": 2}),
    (check_exercise_10_1, REFERENCE_10_1),
    (check_exercise_10_2, {"P": {"alpha": 0.5, "lam": 0.1}, "Q": {"alpha": 0.5, "lam": 0.1}}),
    (check_exercise_10_2, {"P": {"alpha": 0.5, "lam": 0.1}, "Q": None}),
    (check_exercise_10_2, {"P": None, "Q": {"alpha": 2.0}}),
    (check_exercise_10_2, {"P": {"alpha": 0.2}, "Q": None}),
])
def test_feedback_is_chinese_in_the_chinese_edition_with_the_same_verdict(check, answer):
    assert_same_verdicts_in_chinese([(check, (answer,))], every_line=True, same_line_count=True)
    english = check(answer)
    with in_language("zh"):
        chinese = check(answer)
        head = str(chinese).splitlines()[0]  # the verdict line is written when shown
        traces = [str(t) for t in diagnosis_traces().values()]
    for zh, en in zip(chinese.lines, english.lines, strict=True):
        assert zh.startswith(WRONG_MARK) == en.startswith("  WRONG: ")
    assert has_cjk(head) and not has_cjk(str(english))
    for text in traces:  # what the reader reads before answering: Chinese too
        assert has_cjk(text) and "from the shoulder" not in text and "loop:" not in text
    assert str(diagnosis_traces()["A"]).startswith("case A: planar_3link")  # and English again
