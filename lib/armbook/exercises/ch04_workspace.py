"""Exercise 2 (chapter 4, the workspace): which points can a 2-link arm reach?"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

from armbook.errors import InputTypeError, InputValueError
from armbook.exercises import Feedback
from armbook.workspace import reach_report

#: Exercise 2: a 2-link arm with L1 = 0.3 m and L2 = 0.25 m; which points (x, z) can it reach?
EXERCISE_2 = {"L1": 0.3, "L2": 0.25, "points": [(0.4, 0.2), (0.6, 0.0), (0.1, 0.05)]}


def check_exercise_2(answers: Sequence[bool] | Mapping[tuple[float, float], bool]) -> Feedback:
    """Check reachable/unreachable answers for the points of :data:`EXERCISE_2`.

    ``answers`` is a list of three booleans in the exercise's order (True = reachable), or a
    dict from point to boolean.
    """
    points = EXERCISE_2["points"]
    if isinstance(answers, Mapping):
        missing = [p for p in points if p not in answers]
        if missing:
            raise InputValueError(f"answers is missing the point(s) {missing}; expected keys {points}")
        given = [answers[p] for p in points]
    else:
        given = list(answers)
        if len(given) != len(points):
            raise InputValueError(f"expected {len(points)} answers, one per point {points}, got {len(given)}")
    for p, a in zip(points, given):
        if not isinstance(a, bool):
            raise InputTypeError(f"the answer for {p} must be True (reachable) or False (unreachable), got {a!r}")
    lines, ok = [], True
    for p, a in zip(points, given):
        truth = reach_report(p, EXERCISE_2["L1"], EXERCISE_2["L2"])
        right = a == truth.reachable
        ok &= right
        said = "reachable" if a else "unreachable"
        lines.append(f"  {'right' if right else 'WRONG'}: {p} you said {said}; {truth.reason}")
    return Feedback(lines, ok)
