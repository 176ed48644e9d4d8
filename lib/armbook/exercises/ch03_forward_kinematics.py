"""Exercise 1 (chapter 3, forward kinematics): the 2-link tip by hand.

The checker recomputes the answer with :func:`armbook.planar.fk_2link`, shows the two link
contributions, and, for a wrong answer, tries the usual slips one by one (and in pairs) to
say which one the answer matches.
"""

from __future__ import annotations

import itertools
import math

import numpy as np

from armbook._checks import finite_vector, positive_length
from armbook.exercises import Feedback
from armbook.planar import fk_2link

#: Exercise 1: a planar 2-link arm, L1 = L2 = 0.3 m, at q = (45°, -30°); where is the tip (x, z)?
EXERCISE_1 = {"L1": 0.3, "L2": 0.3, "q_deg": (45.0, -30.0)}

# Each slip changes one step of the calculation; the checker tries them alone and in pairs.
SLIPS = {
    "degrees": "the angles went into sin/cos as degrees where radians were expected "
               "(np.sin(45) is the sine of 45 rad); convert with np.radians first",
    "swapped": "sin and cos are swapped: the angle is measured from +Z (straight up) towards +X, "
               "so x = L sin(θ) and z = L cos(θ), not the other way round (here, with q1 = 45°, "
               "that is the same as swapping x and z)",
    "relative": "the second link used q2 alone; its direction is the sum q1 + q2, because link 2 "
                "is carried by link 1",
}
ONE_LINK = {
    "link1_only": "that is the elbow, the end of link 1 only: add link 2's contribution",
    "link2_only": "that is link 2's contribution alone: add the end of link 1 (the elbow)",
}


def link_contributions(q_deg=EXERCISE_1["q_deg"], L1: float = EXERCISE_1["L1"], L2: float = EXERCISE_1["L2"]):
    """(link 1, link 2) contributions to the tip, each (x, z) in m: L1 (sin q1, cos q1) and
    L2 (sin(q1 + q2), cos(q1 + q2)); angles given in degrees."""
    q1, q2 = np.radians(finite_vector("q_deg", q_deg, 2))
    L1, L2 = positive_length("L1", L1), positive_length("L2", L2)
    return L1 * np.array([math.sin(q1), math.cos(q1)]), L2 * np.array([math.sin(q1 + q2), math.cos(q1 + q2)])


def _with_slips(slips: tuple[str, ...], q_deg, L1: float, L2: float) -> np.ndarray:
    """The tip (x, z) as computed with the given slips."""
    q1, q2 = q_deg if "degrees" in slips else np.radians(q_deg)
    theta2 = q2 if "relative" in slips else q1 + q2
    fx, fz = (math.cos, math.sin) if "swapped" in slips else (math.sin, math.cos)
    return np.array([L1 * fx(q1) + L2 * fx(theta2), L1 * fz(q1) + L2 * fz(theta2)])


def check_exercise_1(answer, tol: float = 5e-4) -> Feedback:
    """Check a hand-computed tip position ``answer`` = (x, z) in metres for :data:`EXERCISE_1`.

    Right when within ``tol`` m of the true tip in each coordinate (the default accepts answers
    rounded to 3 or 4 decimals). A wrong answer is compared with what the common slips give.
    """
    given = finite_vector("answer", answer, 2)
    tol = positive_length("tol", tol)
    L1, L2, q_deg = EXERCISE_1["L1"], EXERCISE_1["L2"], np.array(EXERCISE_1["q_deg"])
    truth = fk_2link(np.radians(q_deg), L1, L2)
    link1, link2 = link_contributions(q_deg, L1, L2)
    q1, q2 = q_deg
    work = [
        f"  link 1: L1 (sin q1, cos q1) = {L1:g} (sin {q1:g}°, cos {q1:g}°) = ({link1[0]:.4f}, {link1[1]:.4f}) m",
        f"  link 2: L2 (sin(q1+q2), cos(q1+q2)) = {L2:g} (sin {q1 + q2:g}°, cos {q1 + q2:g}°) = ({link2[0]:.4f}, {link2[1]:.4f}) m",
        f"  tip = link 1 + link 2 = ({truth[0]:.4f}, {truth[1]:.4f}) m",
    ]
    said = f"you said (x, z) = ({given[0]:.4f}, {given[1]:.4f}) m"
    if np.all(np.abs(given - truth) <= tol):
        return Feedback([f"  right: {said}, within {tol:g} m of the tip.", *work], True)
    lines = [f"  WRONG: {said}; the tip is ({truth[0]:.4f}, {truth[1]:.4f}) m."]
    diagnosis = _diagnose(given, tol, q_deg, L1, L2, link1, link2, truth)
    lines.append("  " + (diagnosis or "it matches none of the usual slips; compare your two link contributions with these:"))
    return Feedback(lines + work, False)


def _diagnose(given, tol, q_deg, L1, L2, link1, link2, truth) -> str | None:
    close = lambda p: bool(np.all(np.abs(given - p) <= tol))  # noqa: E731
    for count in (1, 2, 3):
        for slips in itertools.combinations(SLIPS, count):
            if close(_with_slips(slips, q_deg, L1, L2)):
                reasons = "; and ".join(SLIPS[s] for s in slips)
                return f"it matches {'a' if count == 1 else str(count)} common slip{'s' if count > 1 else ''}: {reasons}."
    if close(link1):
        return f"it matches one link only: {ONE_LINK['link1_only']}."
    if close(link2):
        return f"it matches one link only: {ONE_LINK['link2_only']}."
    if np.all(np.abs(given / 1000.0 - truth) <= tol):
        return "it is the right tip in millimetres; the exercise asks for metres."
    return None
