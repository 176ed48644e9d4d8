"""The exercise self-checks tell right from wrong, and say why."""

import pytest

from armbook.exercises.ch04_workspace import EXERCISE_2, check_exercise_2


def test_right_answers():
    feedback = check_exercise_2([True, False, True])
    assert feedback.all_correct
    assert str(feedback).startswith("All correct")


def test_wrong_answer_is_flagged_with_the_reason():
    feedback = check_exercise_2([True, True, True])
    assert not feedback.all_correct
    wrong = [line for line in feedback.lines if "WRONG" in line]
    assert len(wrong) == 1 and "(0.6, 0.0)" in wrong[0] and "0.550" in wrong[0]


def test_dict_answers():
    answers = dict(zip(EXERCISE_2["points"], [True, False, True]))
    assert check_exercise_2(answers).all_correct


@pytest.mark.parametrize("bad,err", [([True, False], ValueError), ([1, 0, 1], TypeError), ({(0.4, 0.2): True}, ValueError)])
def test_malformed_answers(bad, err):
    with pytest.raises(err):
        check_exercise_2(bad)
