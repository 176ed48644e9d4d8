"""Chapter 8's checkers and write-it-yourself comparers: each accepts the reference answer, rejects
the typical wrong answers with the right explanation, and refuses malformed answers."""

import numpy as np
import pytest

from armbook.errors import InputTypeError, InputValueError
from armbook.exercises.ch08_inverse_kinematics import (
    EXERCISE_8_1, _arm6, check_exercise_8_1, check_exercise_8_2, check_exercise_8_3, compare_arm_angles,
    compare_ik_loop, compare_wrist_centre, exercise_8_2_solutions, exercise_8_3_setup, exercise_8_3_truth)
from armbook.ik_choice import select_solution
from chinese_feedback import assert_same_verdicts_in_chinese
from reader_cells import reader_functions

MODEL, CHAIN, SOLVER, ANALYTIC = _arm6()
LOWER, UPPER, WRAPS = SOLVER.lower, SOLVER.upper, SOLVER.wraps


NAMESPACE = {"np": np, "lower": LOWER, "upper": UPPER, "wraps": WRAPS}
(notebook_ik,) = reader_functions("08_inverse_kinematics", ("my_ik",), NAMESPACE)
#: The notebook's loop without its limit block: joints pressed against a limit keep their share.
(loop_without_holding,) = reader_functions("08_inverse_kinematics", ("my_ik",), NAMESPACE,
                                           (("for _ in range(2):", "for _ in range(0):"),))


def library_ik(arm, p_target, q0):
    r = SOLVER.solve(p_target, q0=q0)
    return r.q, r.success, r.iterations


@pytest.mark.parametrize("mine", [notebook_ik, library_ik])
def test_compare_ik_loop_accepts_the_library_and_the_notebook_loop(mine):
    feedback = compare_ik_loop(mine, n=30)
    assert feedback.all_correct, str(feedback)
    assert "agrees with the library on all 30 cases" in str(feedback)
    assert "iteration counts agree on all 30" in str(feedback)


def test_compare_ik_loop_names_the_case_where_a_loop_without_limit_holding_differs():
    feedback = compare_ik_loop(loop_without_holding, n=30)
    text = str(feedback)
    assert not feedback.all_correct
    assert "WRONG: for the target" in text and "from q0 =" in text and "iteration counts differ" in text


def test_compare_ik_loop_reports_a_wrong_step_size_and_a_counting_slip():
    full_step = compare_ik_loop(lambda arm, p, q0: notebook_ik(arm, p, q0, alpha=1.0), n=10)
    assert not full_step.all_correct and "yours differs by" in str(full_step)

    def counts_fk_calls(arm, p, q0):
        q, ok, k = notebook_ik(arm, p, q0)
        return q, ok, k + 1
    counting = compare_ik_loop(counts_fk_calls, n=10)
    assert not counting.all_correct and "the counting differs" in str(counting)


def test_compare_ik_loop_reports_a_wrong_return_shape():
    feedback = compare_ik_loop(lambda arm, p, q0: notebook_ik(arm, p, q0)[0], n=5)
    assert not feedback.all_correct and "must return a tuple (q, converged, iterations)" in str(feedback)
    with pytest.raises(InputTypeError, match="my_ik"):
        compare_ik_loop("my_ik")


D6 = np.linalg.norm(ANALYTIC.p_flange_tcp)
S_X, S_Z = ANALYTIC.p_j1_shoulder[0], ANALYTIC.p_j1_shoulder[2]


def notebook_wrist_centre(T, sign=-1.0):
    return T[:3, 3] - D6 * (sign * T[:3, 0])


def notebook_arm_angles(p_wc, s_z=S_Z, phi=ANALYTIC.phi):
    x, y, z = p_wc
    q1_front = np.arctan2(-y, -x)
    rows = []
    for q1 in (q1_front, q1_front + np.pi):
        u = np.cos(q1) * x + np.sin(q1) * y - S_X
        w = z - s_z
        c = (u**2 + w**2 - ANALYTIC.a**2 - ANALYTIC.b**2) / (2 * ANALYTIC.a * ANALYTIC.b)
        for t2 in (np.arccos(c), -np.arccos(c)):
            q2 = np.arctan2(u, w) - np.arctan2(ANALYTIC.b * np.sin(t2), ANALYTIC.a + ANALYTIC.b * np.cos(t2))
            rows.append([q1, q2, t2 - phi])
    return np.array(rows)


def test_compare_wrist_centre_accepts_the_library_and_the_notebook_version():
    assert compare_wrist_centre(ANALYTIC.wrist_centre).all_correct
    feedback = compare_wrist_centre(notebook_wrist_centre)
    assert feedback.all_correct and "all 200 cases" in str(feedback)


def test_compare_wrist_centre_rejects_the_wrong_approach_axis():
    feedback = compare_wrist_centre(lambda T: notebook_wrist_centre(T, sign=+1.0))
    text = str(feedback)
    assert not feedback.all_correct and "WRONG: for the TCP at" in text and "more of the 200 cases differ" in text


def test_compare_arm_angles_accepts_the_library_and_the_notebook_version():
    library = lambda p: np.array([b[:3] for b in ANALYTIC.arm_solutions(p)[0]])  # noqa: E731
    assert compare_arm_angles(library).all_correct
    assert compare_arm_angles(notebook_arm_angles).all_correct


@pytest.mark.parametrize("bug", [dict(s_z=0.0), dict(phi=0.0)])
def test_compare_arm_angles_rejects_a_forgotten_offset(bug):
    with np.errstate(invalid="ignore"):  # without s_z some triangles do not close: arccos of > 1 is NaN
        feedback = compare_arm_angles(lambda p: notebook_arm_angles(p, **bug))
    assert not feedback.all_correct and "WRONG: for the wrist centre" in str(feedback)


def test_compare_arm_angles_reports_a_missing_branch():
    feedback = compare_arm_angles(lambda p: notebook_arm_angles(p)[:2])
    assert not feedback.all_correct and "shape (2, 3)" in str(feedback)


# --- exercise 8.1 ---------------------------------------------------------------------------------

TRUTH_8_1 = [bool(SOLVER.reach.distance(p) > SOLVER.reach.radius) for p in EXERCISE_8_1["targets"]]


def test_exercise_8_1_accepts_the_reach_bound():
    assert TRUTH_8_1 == [True, False, True, False, False]
    assert check_exercise_8_1(TRUTH_8_1).all_correct


@pytest.mark.parametrize("centre,radius,phrase", [
    ((0.0, 0.0, 0.0), SOLVER.reach.radius, "measured from the world origin"),
    (SOLVER.reach.p_world, sum(SOLVER.reach.lengths[:2]), "the tool's 0.115 m"),
    ((0.0, 0.0, 0.0), sum(SOLVER.reach.lengths[:2]), "two slips at once"),
])
def test_exercise_8_1_explains_the_typical_slips(centre, radius, phrase):
    answer = [bool(np.linalg.norm(np.array(p) - centre) > radius) for p in EXERCISE_8_1["targets"]]
    feedback = check_exercise_8_1(answer)
    assert not feedback.all_correct and phrase in str(feedback)


def test_exercise_8_1_says_that_a_far_target_is_proved_unreachable():
    feedback = check_exercise_8_1([False] * 5)
    assert not feedback.all_correct and "proved unreachable" in str(feedback)


@pytest.mark.parametrize("bad,err", [([True] * 4, InputValueError), ("TFTFF", InputTypeError),
                                     ([1, 0, 1, 0, 0], InputTypeError), (None, InputTypeError)])
def test_exercise_8_1_malformed(bad, err):
    with pytest.raises(err, match="answer"):
        check_exercise_8_1(bad)


# --- exercise 8.2 ---------------------------------------------------------------------------------

GOAL, Q_NOW = exercise_8_2_solutions()
BRANCHES = [s.branch for s in GOAL.solutions]
TRUTH_8_2 = BRANCHES.index(select_solution(GOAL, Q_NOW, "nearest").branch)


def test_exercise_8_2_accepts_the_nearest_valid_solution():
    assert TRUTH_8_2 == 1
    assert check_exercise_8_2(TRUTH_8_2).all_correct


@pytest.mark.parametrize("answer,phrase", [
    (min(range(8), key=lambda k: np.linalg.norm(GOAL.solutions[k].q - Q_NOW)), "breaks the limit of j2"),
    (min((k for k, s in enumerate(GOAL.solutions) if s.within_limits),
         key=lambda k: np.linalg.norm(GOAL.solutions[k].q - Q_NOW)), "nearest 2π alias"),
    (0, "first solution within the limits"),
    (BRANCHES.index(select_solution(GOAL, Q_NOW, "least_motion").branch), "least *weighted* motion"),
    (2, "compute ‖q - q_current‖"),
])
def test_exercise_8_2_explains_the_typical_wrong_picks(answer, phrase):
    feedback = check_exercise_8_2(answer)
    assert not feedback.all_correct and phrase in str(feedback) and "the answer is solution 1" in str(feedback)


@pytest.mark.parametrize("bad,err", [(1.0, InputTypeError), ("1", InputTypeError), (True, InputTypeError),
                                     (8, InputValueError), (-1, InputValueError)])
def test_exercise_8_2_malformed(bad, err):
    with pytest.raises(err, match="answer"):
        check_exercise_8_2(bad)


# --- exercise 8.3 ---------------------------------------------------------------------------------


def test_exercise_8_3_truth_is_what_a_restart_loop_measures():
    targets, starts = exercise_8_3_setup()
    assert len(targets) == 200 and len(starts) == 5 and starts[0].shape == (200, 6)
    reached, valid, n_solutions = exercise_8_3_truth()
    counts = [reached[b] for b in (1, 2, 3, 5)]
    assert counts == sorted(counts) and 0 < counts[0] < counts[-1] <= 200
    assert valid == 200 and n_solutions > valid
    # the first start alone, counted independently of the checker
    assert counts[0] == sum(SOLVER.solve(T, q0=starts[0][i], mode="pose").success for i, T in enumerate(targets))


def test_exercise_8_3_accepts_the_reference_answer():
    reached, valid, _ = exercise_8_3_truth()
    assert check_exercise_8_3(dict(reached), valid).all_correct


def test_exercise_8_3_explains_the_typical_slips():
    reached, valid, n_solutions = exercise_8_3_truth()
    same_start = check_exercise_8_3({b: reached[1] for b in reached}, n_solutions)
    assert not same_start.all_correct
    assert "every attempt begins from the same configuration" in str(same_start)
    assert "counts solutions (up to 8 per pose), not poses" in str(same_start)
    fractions = check_exercise_8_3({b: v / 200 for b, v in reached.items()}, valid)
    assert not fractions.all_correct and "look like fractions" in str(fractions)
    shrinking = check_exercise_8_3({1: reached[1], 2: reached[1] - 5, 3: reached[1] - 9, 5: reached[1] - 7}, reached[5])
    assert not shrinking.all_correct and "shrink with more starts" in str(shrinking)
    assert "what five restarts reach" in str(shrinking)


@pytest.mark.parametrize("reached,valid,err", [([131, 164, 179, 190], 200, InputTypeError),
                                               ({1: 131, 2: 164, 3: 179}, 200, InputValueError),
                                               ({1: 131, 2: 164, 3: 179, 5: "190"}, 200, InputTypeError),
                                               ({1: 131, 2: 164, 3: 179, 5: 190}, np.nan, InputValueError)])
def test_exercise_8_3_malformed(reached, valid, err):
    with pytest.raises(err):
        check_exercise_8_3(reached, valid)


# --- the Chinese edition ----------------------------------------------------------------------------


def test_feedback_is_chinese_with_the_same_verdicts():
    reached, valid, n_solutions = exercise_8_3_truth()
    answers = [
        lambda: check_exercise_8_1([False] * 5), lambda: check_exercise_8_1(TRUTH_8_1),
        lambda: check_exercise_8_2(6), lambda: check_exercise_8_2(TRUTH_8_2),
        lambda: check_exercise_8_3({b: reached[1] for b in reached}, n_solutions),
        lambda: check_exercise_8_3(dict(reached), valid),
        lambda: compare_wrist_centre(lambda T: notebook_wrist_centre(T, sign=+1.0), n=20),
        lambda: compare_wrist_centre(notebook_wrist_centre, n=20),
        lambda: compare_ik_loop(lambda arm, p, q0: notebook_ik(arm, p, q0, alpha=1.0), n=5),
    ]
    english = assert_same_verdicts_in_chinese([(answer, ()) for answer in answers])
    assert english == [False, True, False, True, False, True, False, True, False]
