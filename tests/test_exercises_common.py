"""compare_with, the check behind every write-it-yourself cell: it accepts an equal function and
says where an unequal one differs."""

import numpy as np
import pytest

from armbook.errors import InputValueError
from armbook.exercises import Feedback, compare_with

CASES = [(0.1 * k,) for k in range(40)]


def describe(args):
    return f"x = {args[0]:.2f}"


def test_an_equal_function_is_accepted_with_the_largest_difference():
    feedback = compare_with(lambda x: np.sin(x) + 1e-15, np.sin, CASES, "sin x", describe)
    assert feedback.all_correct and "all 40 cases" in str(feedback) and "1.0e-15" in str(feedback)


def test_a_difference_names_the_case_both_results_and_the_count():
    feedback = compare_with(lambda x: np.sin(x) + (x > 2) * 1e-3, np.sin, CASES, "sin x", describe)
    text = str(feedback)
    assert not feedback.all_correct
    assert "x = 2.10" in text and "0.001" in text and "yours:" in text and "library:" in text
    assert "and 16 more of the 40 cases differ" in text


@pytest.mark.parametrize("mine,words", [
    (lambda x: 1 / 0, "raised ZeroDivisionError"),
    (lambda x: "sin", "not numbers"),
    (lambda x: np.array([np.sin(x), 0.0]), "shape (2,)"),
    (lambda x: np.nan, "NaN or inf"),
])
def test_a_broken_function_is_reported_not_raised(mine, words):
    feedback = compare_with(mine, np.sin, CASES[:2], "sin x")
    assert isinstance(feedback, Feedback) and not feedback.all_correct and words in str(feedback)


def test_bad_arguments_get_armbooks_errors():
    with pytest.raises(InputValueError, match="cases"):
        compare_with(np.sin, np.sin, [], "sin x")
    with pytest.raises(TypeError, match="mine"):
        compare_with(3, np.sin, CASES, "sin x")
