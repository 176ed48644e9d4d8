"""Exercises 4.1 to 4.3 (chapter 4, the workspace of a 2-link arm).

4.1 (exercise 1 of the source chapter): which points can a 2-link arm reach? 4.2: both elbow
solutions for a point, in degrees. 4.3: the inner and outer radius of a 3-link arm's ring.
Each checker recomputes the truth with :mod:`armbook.workspace` and :mod:`armbook.planar` and
names the usual mistake a wrong answer matches.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence

import numpy as np

from armbook._checks import finite_vector, float_array, positive_number
from armbook.errors import InputTypeError, InputValueError
from armbook.exercises import Feedback, mark
from armbook.language import tr
from armbook.planar import fk_2link, ik_2link
from armbook.workspace import annulus_radii_chain, reach_report

#: Exercise 4.1: a 2-link arm with L1 = 0.3 m and L2 = 0.25 m; which points (x, z) can it reach?
EXERCISE_4_1 = {"L1": 0.3, "L2": 0.25, "points": [(0.4, 0.2), (0.6, 0.0), (0.1, 0.05)]}

#: Exercise 4.2: the same arm; both elbow solutions (q1, q2) in degrees that reach (x, z) = (0.2, 0.35) m.
EXERCISE_4_2 = {"L1": 0.3, "L2": 0.25, "target": (0.2, 0.35)}

#: Exercise 4.3: a planar 3-link arm with free hinges; its workspace ring (r_min, r_max) in m.
EXERCISE_4_3 = {"lengths": (0.3, 0.45, 0.1)}


def check_exercise_4_1(answers: Sequence[bool] | Mapping[tuple[float, float], bool]) -> Feedback:
    """Check reachable/unreachable answers for the points of :data:`EXERCISE_4_1`.

    ``answers`` is a list of three booleans in the exercise's order (True = reachable), or a
    dict from point to boolean.
    """
    points = EXERCISE_4_1["points"]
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
        truth = reach_report(p, EXERCISE_4_1["L1"], EXERCISE_4_1["L2"])
        right = a == truth.reachable
        ok &= right
        if a:
            text = tr("{p} you said reachable; {reason}", p=p, reason=truth.reason)
        else:
            text = tr("{p} you said unreachable; {reason}", p=p, reason=truth.reason)
        lines.append(mark(right, text))
    return Feedback(lines, ok)


# --- 4.2: both elbows ----------------------------------------------------------------------------


def _wrapped_deg(a) -> np.ndarray:
    """Angles (deg) wrapped into (-180, 180]."""
    return -((180.0 - np.asarray(a, dtype=float)) % 360.0) + 180.0


def _same_angles(a, b, tol_deg: float) -> bool:
    return bool(np.all(np.abs(_wrapped_deg(np.subtract(a, b))) <= tol_deg))


def _diagnose_elbow(pair: np.ndarray, solutions: dict[str, np.ndarray], tol_deg: float) -> str:
    """Which usual mistake the wrong (q1, q2) in degrees matches, for :func:`check_exercise_4_2`."""
    x, z = EXERCISE_4_2["target"]
    L1, L2 = EXERCISE_4_2["L1"], EXERCISE_4_2["L2"]
    for name, q in solutions.items():
        if np.all(np.abs(pair - np.radians(q)) <= math.radians(tol_deg)):
            return tr("these are the angles of {name} in radians; the exercise asks for degrees (np.degrees)",
                      name=tr(name))
        if _same_angles(pair, (q[0], -q[1]), tol_deg):
            return tr("the mirror mistake: q2 has the sign of the other elbow but q1 is still {name}'s. "
                      "Mirroring the elbow moves the upper arm too: q1 = atan2(x, z) - atan2(L2 sin q2, L1 + L2 cos q2) "
                      "with the signed q2", name=tr(name))
        q2_interior = math.copysign(180.0 - abs(q[1]), q[1])
        if abs(_wrapped_deg(pair[1] - q2_interior)) <= tol_deg or abs(_wrapped_deg(pair[1] + q2_interior)) <= tol_deg:
            return tr("q2 looks like the triangle's interior angle at the elbow; q2 is measured from the stretched arm, "
                      "so q2 = ±(180° - interior angle), and cos q2 = (r² - L1² - L2²) / (2 L1 L2)")
        beta = math.degrees(math.atan2(L2 * math.sin(math.radians(q[1])), L1 + L2 * math.cos(math.radians(q[1]))))
        if _same_angles(pair, (math.degrees(math.atan2(z, x)) - beta, q[1]), tol_deg):
            return tr("q1 was measured from +X (atan2(z, x)); in this book a joint angle is measured from +Z "
                      "towards +X, so the direction to the point is atan2(x, z)")
    tip = fk_2link(np.radians(pair), L1, L2)
    return tr("these angles put the tip at ({x:.3f}, {z:.3f}) m; run them through fk_2link "
              "and compare with the target", x=tip[0], z=tip[1])


def check_exercise_4_2(answer, tol_deg: float = 0.1) -> Feedback:
    """Check the two elbow solutions of :data:`EXERCISE_4_2`: ``answer`` = [(q1, q2), (q1, q2)] in degrees.

    Either order; angles that differ by whole turns are the same. Right when each pair is
    within ``tol_deg`` of a different one of the two solutions of :func:`armbook.planar.ik_2link`.
    """
    pairs = float_array("answer", answer)
    if pairs.shape != (2, 2):
        raise InputValueError(f"answer must be two (q1, q2) pairs in degrees, shape (2, 2), got shape {pairs.shape}")
    if not np.all(np.isfinite(pairs)):
        raise InputValueError(f"answer must be finite, got {pairs.tolist()}")
    tol_deg = positive_number("tol_deg", tol_deg, "degrees")
    L1, L2, target = EXERCISE_4_2["L1"], EXERCISE_4_2["L2"], EXERCISE_4_2["target"]
    solutions = ik_2link(target, L1, L2).solutions
    solutions_deg = {name: np.degrees(q) for name, q in solutions.items()}
    lines, matched, ok = [], [], True
    for pair in pairs:
        angles = dict(q1=pair[0], q2=pair[1])
        name = next((n for n, q in solutions_deg.items() if _same_angles(pair, q, tol_deg)), None)
        if name is None:
            ok = False
            lines.append(mark(False, tr("you said (q1, q2) = ({q1:.2f}°, {q2:.2f}°): {reason}.",
                                        reason=_diagnose_elbow(pair, solutions_deg, tol_deg), **angles)))
        elif name in matched:
            ok = False
            lines.append(mark(False, tr("you said (q1, q2) = ({q1:.2f}°, {q2:.2f}°): that is {name} again; the other "
                                        "elbow is the mirror image, q2 of the opposite sign and a different q1.",
                                        name=tr(name), **angles)))
        else:
            tip = fk_2link(np.radians(pair), L1, L2)
            lines.append(mark(True, tr("you said (q1, q2) = ({q1:.2f}°, {q2:.2f}°): {name}, tip at ({x:.4f}, {z:.4f}) m.",
                                       name=tr(name), x=tip[0], z=tip[1], **angles)))
        matched.append(name)
    return Feedback(lines + _elbow_work(solutions_deg), ok)


def _elbow_work(solutions_deg: dict[str, np.ndarray]) -> list[str]:
    """The worked steps of :data:`EXERCISE_4_2`: law of cosines, then q1 for each signed q2."""
    (x, z), L1, L2 = EXERCISE_4_2["target"], EXERCISE_4_2["L1"], EXERCISE_4_2["L2"]
    r2 = x * x + z * z
    cos_q2 = (r2 - L1 * L1 - L2 * L2) / (2 * L1 * L2)
    lines = ["  " + tr("r² = {r2:.4f} m² (r = {r:.4f} m, inside [{r_min:.2f}, {r_max:.2f}] m: two solutions); "
                       "cos q2 = (r² - L1² - L2²) / (2 L1 L2) = {cos_q2:.4f}; atan2(x, z) = {direction:.2f}°",
                       r2=r2, r=math.sqrt(r2), r_min=abs(L1 - L2), r_max=L1 + L2, cos_q2=cos_q2,
                       direction=math.degrees(math.atan2(x, z)))]
    for name, (q1, q2) in solutions_deg.items():
        beta = math.degrees(math.atan2(L2 * math.sin(math.radians(q2)), L1 + L2 * math.cos(math.radians(q2))))
        lines.append("  " + tr("{name}: q2 = {q2:+.2f}°, correction atan2(L2 sin q2, L1 + L2 cos q2) = {beta:+.2f}°, "
                               "q1 = {q1:.2f}°", name=tr(name), q1=q1, q2=q2, beta=beta))
    return lines


# --- 4.3: a 3-link ring ---------------------------------------------------------------------------


def check_exercise_4_3(answer, tol: float = 5e-4) -> Feedback:
    """Check ``answer`` = (r_min, r_max) in m for the 3-link arm of :data:`EXERCISE_4_3`.

    Right when both are within ``tol`` m of :func:`armbook.workspace.annulus_radii_chain`.
    """
    r_min, r_max = finite_vector("answer", answer, 2, "(r_min, r_max)")
    tol = positive_number("tol", tol, "m")
    lengths = np.array(EXERCISE_4_3["lengths"])
    true_min, true_max = annulus_radii_chain(lengths)
    L1, L2, L3 = lengths
    longest, others = lengths.max(), lengths.sum() - lengths.max()
    close = lambda a, b: abs(a - b) <= tol  # noqa: E731
    if close(r_min * 1e-3, true_min) and close(r_max * 1e-3, true_max):
        return Feedback([mark(False, tr("({r_min:g}, {r_max:g}) are the right radii in millimetres; "
                                        "the exercise asks for metres.", r_min=r_min, r_max=r_max))], False)
    if close(r_min, true_max) and close(r_max, true_min):
        return Feedback([mark(False, tr("({r_min:g}, {r_max:g}): the right radii in the wrong order; "
                                        "give (r_min, r_max).", r_min=r_min, r_max=r_max))], False)
    lines = []
    max_right = close(r_max, true_max)
    if max_right:
        lines.append(mark(True, tr("r_max = {r_max:g} m = L1 + L2 + L3, the arm stretched.", r_max=r_max)))
    elif close(r_max, L1 + L2):
        lines.append(mark(False, tr("r_max = {r_max:g} m is L1 + L2; the third link adds its {L3:g} m: "
                                    "r_max = {true_max:.3f} m.", r_max=r_max, L3=L3, true_max=true_max)))
    else:
        lines.append(mark(False, tr("r_max = {r_max:g} m; stretched, the links add up: r_max = {true_max:.3f} m.",
                                    r_max=r_max, true_max=true_max)))
    rule = tr("the tip can fold back to the shoulder unless one link is longer than the others together; "
              "here the {longest:g} m link beats {others:g} m, so r_min = {longest:g} - {others:g} = {true_min:.3f} m",
              longest=longest, others=others, true_min=true_min)
    min_right = close(r_min, true_min)
    if min_right:
        lines.append(mark(True, tr("r_min = {r_min:g} m: {rule}.", r_min=r_min, rule=rule)))
    elif close(r_min, abs(L1 - L2)):
        lines.append(mark(False, tr("r_min = {r_min:g} m is the 2-link |L1 - L2|; link 3 can fold back too: {rule}.",
                                    r_min=r_min, rule=rule)))
    elif close(r_min, 0.0):
        lines.append(mark(False, tr("r_min = 0 holds only when no link is longer than the other two together: {rule}.",
                                    rule=rule)))
    elif close(r_min, abs(L1 - L2 - L3)):
        lines.append(mark(False, tr("r_min = {r_min:g} m = |L1 - L2 - L3| is one way of folding the links back, "
                                    "which is not the closest fold: {rule}.", r_min=r_min, rule=rule)))
    else:
        lines.append(mark(False, tr("r_min = {r_min:g} m: {rule}.", r_min=r_min, rule=rule)))
    return Feedback(lines, bool(max_right and min_right))
