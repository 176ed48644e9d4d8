"""Exercises 5.1 and 5.2 (chapter 5, the workspace of the 6-axis arm).

5.1: the reach sphere of a longer variant of arm6, from its link offsets. 5.2: the share of
full-turn joint draws that fit a variant's joint ranges. Both checkers build the variant from
arm6 itself (the MJCF model with the offsets or ranges changed in memory) and recompute the
truth with the book's helpers (:func:`armbook.workspace.reach_bound`,
:func:`armbook.workspace6.expected_in_limit_fraction`, :func:`armbook.workspace6.sample_workspace`).
"""

from __future__ import annotations

import itertools
import math

import numpy as np

from armbook._checks import finite_number, finite_vector, positive_number
from armbook.exercises import Feedback, is_close, mark
from armbook.fk import KinematicChain
from armbook.language import tr
from armbook.models import load_model
from armbook.workspace import reach_bound
from armbook.workspace6 import expected_in_limit_fraction, sample_workspace

#: Exercise 5.1: arm6 with the wrist centre at (-0.32, 0, 0.04) m from the elbow and a 0.14 m tool.
EXERCISE_5_1 = {"wrist_from_elbow": (-0.32, 0.0, 0.04), "tool": 0.14}

#: Exercise 5.2: arm6 with these joint ranges (degrees); which share of full-turn draws fits them all?
EXERCISE_5_2 = {"ranges_deg": {"j1": (-150.0, 150.0), "j2": (-90.0, 90.0), "j3": (-60.0, 180.0),
                               "j4": (-200.0, 200.0), "j5": (-120.0, 120.0), "j6": (-360.0, 360.0)}}


def variant_5_1():
    """arm6 with the offsets of :data:`EXERCISE_5_1` (a fresh MjModel, changed in memory)."""
    model = load_model("arm6")
    model.body("link4").pos[:] = EXERCISE_5_1["wrist_from_elbow"]
    model.site("end_effector").pos[:] = (-EXERCISE_5_1["tool"], 0.0, 0.0)
    return model


def truth_5_1() -> tuple[float, float, float]:
    """(reach radius from the shoulder, highest tool height above the floor, shoulder height), m.

    The height is the stretched pose pointing straight up, q3 = atan2(-x, z) of the wrist offset
    and q5 = 90° - q3, run through the chain's FK (both angles are inside arm6's ranges).
    """
    model = variant_5_1()
    bound = reach_bound(model, "end_effector")
    x, _, z = EXERCISE_5_1["wrist_from_elbow"]
    q3 = math.atan2(-x, z)
    z_top = KinematicChain.from_model(model, "end_effector").fk([0.0, 0.0, q3, 0.0, math.pi / 2 - q3, 0.0])[2, 3]
    return bound.radius, float(z_top), float(bound.p_world[2])


def _diagnose_radius(value: float, parts: dict[str, float], rtol: float) -> str | None:
    """The usual slip a wrong reach radius matches, or None."""
    upper, forearm, tool, shoulder = parts["upper"], parts["forearm"], parts["tool"], parts["shoulder"]
    x, _, z = EXERCISE_5_1["wrist_from_elbow"]
    slips = [
        (upper + abs(x) + tool, lambda: tr("you took only the offset's x part, {x:g} m; the wrist centre is "
                                           "|(-0.32, 0, 0.04)| = {forearm:.4f} m from the elbow",
                                           x=abs(x), forearm=forearm)),
        (upper + abs(x) + abs(z) + tool, lambda: tr("you added the offset's components; its length is the square root "
                                                    "of the sum of squares, {forearm:.4f} m", forearm=forearm)),
        (upper + forearm, lambda: tr("that reaches the wrist centre only; the {tool:g} m tool adds to it", tool=tool)),
        (shoulder + upper + forearm + tool, lambda: tr("that is measured from the floor; the sphere is centred at the "
                                                       "shoulder, {shoulder:.2f} m up, so leave the pedestal out",
                                                       shoulder=shoulder)),
        (0.26 + math.hypot(0.28, 0.03) + 0.115, lambda: tr("that is this chapter's arm6, not the longer variant")),
    ]
    for wrong, reason in slips:
        if is_close(value, wrong, rtol):
            return reason()
    truth = upper + forearm + tool
    if is_close(value / 1000.0, truth, rtol):
        return tr("that is the right radius in millimetres; the exercise asks for metres")
    return None


def check_exercise_5_1(answer, rtol: float = 5e-4) -> Feedback:
    """Check ``answer`` = (R, z_top) in m for :data:`EXERCISE_5_1`.

    R: the radius of the quick distance sphere around the shoulder; z_top: the highest point
    above the floor the tool reaches. Each is right within the relative tolerance ``rtol``.
    """
    R, z_top = finite_vector("answer", answer, 2, "(R, z_top)")
    rtol = positive_number("rtol", rtol)
    true_R, true_top, shoulder = truth_5_1()
    x, y, z = EXERCISE_5_1["wrist_from_elbow"]
    parts = {"upper": true_R - math.hypot(x, y, z) - EXERCISE_5_1["tool"], "forearm": math.hypot(x, y, z),
             "tool": EXERCISE_5_1["tool"], "shoulder": shoulder}
    work = tr("upper arm {upper:.3f} + |({x:g}, {y:g}, {z:g})| = {forearm:.4f} + tool {tool:.3f} = {R:.4f} m",
              upper=parts["upper"], x=x, y=y, z=z, forearm=parts["forearm"], tool=parts["tool"], R=true_R)
    lines = []
    R_right = is_close(R, true_R, rtol)
    if R_right:
        lines.append(mark(True, tr("R = {R:g} m = {work}.", R=R, work=work)))
    else:
        reason = _diagnose_radius(R, parts, rtol) or tr("compare the three distances after the shoulder")
        lines.append(mark(False, tr("R = {R:g} m: {reason}. The bound is {work}.", R=R, reason=reason, work=work)))
    top_right = is_close(z_top, true_top, rtol)
    if top_right:
        lines.append(mark(True, tr("z_top = {z_top:g} m: the shoulder's {shoulder:.2f} m plus R, the arm stretched "
                                   "straight up (q3 and q5 for that pose are inside the ranges).",
                                   z_top=z_top, shoulder=shoulder)))
    elif is_close(z_top, true_R, rtol):
        lines.append(mark(False, tr("z_top = {z_top:g} m is R, measured from the shoulder; the floor is {shoulder:.2f} m "
                                    "lower, so z_top = {true_top:.4f} m.", z_top=z_top, shoulder=shoulder,
                                    true_top=true_top)))
    elif is_close(z_top - shoulder, R, rtol):
        lines.append(mark(False, tr("z_top = {z_top:g} m is the shoulder height plus your R; with the right R it is "
                                    "{true_top:.4f} m.", z_top=z_top, true_top=true_top)))
    else:
        lines.append(mark(False, tr("z_top = {z_top:g} m: stretched straight up, the tool is {shoulder:.2f} m + R "
                                    "= {true_top:.4f} m above the floor.", z_top=z_top, shoulder=shoulder,
                                    true_top=true_top)))
    return Feedback(lines, bool(R_right and top_right))


# --- 5.2: the in-limit fraction --------------------------------------------------------------------


def variant_5_2() -> KinematicChain:
    """arm6's chain to the tool with the ranges of :data:`EXERCISE_5_2` (changed in memory)."""
    model = load_model("arm6")
    for name, (lo, hi) in EXERCISE_5_2["ranges_deg"].items():
        model.joint(name).range[:] = np.radians([lo, hi])
    return KinematicChain.from_model(model, "end_effector")


def check_exercise_5_2(answer: float, rtol: float = 5e-3, n_draws: int = 200_000) -> Feedback:
    """Check ``answer``: the share (0 to 1) of full-turn draws inside every range of :data:`EXERCISE_5_2`.

    The truth is Π min(1, span_i / 360°) (:func:`armbook.workspace6.expected_in_limit_fraction`),
    right within the relative tolerance ``rtol``; ``n_draws`` seeded full-turn draws of the
    variant (:func:`armbook.workspace6.sample_workspace`) show the same share measured.
    """
    given = finite_number("answer", answer)
    rtol = positive_number("rtol", rtol)
    chain = variant_5_2()
    truth = expected_in_limit_fraction(chain)
    spans = {j.name: (j.upper - j.lower) / (2 * np.pi) for j in chain.joints}
    measured = sample_workspace(chain, n_draws, seed=52).n_limited / n_draws
    factors = " x ".join(f"{min(1.0, s):.4g}" for s in spans.values())
    work = "  " + tr("Π min(1, span / 360°) = {factors} = {truth:.4f}; measured on {n_draws:,} draws: {measured:.4f}",
                     factors=factors, truth=truth, n_draws=n_draws, measured=measured)
    if is_close(given, truth, rtol):
        return Feedback([mark(True, tr("{given:g} of the draws fit all six ranges.", given=given)), work], True)
    over = [n for n, s in spans.items() if s > 1]
    uncapped = [names for k in range(1, len(over) + 1) for names in itertools.combinations(over, k)
                if is_close(given, truth * float(np.prod([spans[n] for n in names])), rtol)]
    reason = None
    if uncapped:
        reason = tr("{joints} may turn more than a full turn; such a joint accepts every angle, so its "
                    "factor is 1, not span / 360° (that would make a probability above one for it alone)",
                    joints=tr(" and ").join(uncapped[0]))
    elif is_close(given / 100.0, truth, rtol):
        reason = tr("that is the right share in percent; give a fraction between 0 and 1")
    elif is_close(given, float(np.mean([min(1.0, s) for s in spans.values()])), rtol):
        reason = tr("that is the mean of the factors; all six joints must fit at once, so multiply them")
    else:
        missing = [n for n, s in spans.items() if s < 1 and is_close(given, truth / s, rtol)]
        halved = [n for n, s in spans.items() if s < 1 and is_close(given, truth / s * min(1.0, 2 * s), rtol)]
        if missing:
            reason = tr("a joint is missing: the factor of {joints}, {factor:.4g}, is left out; every limited joint "
                        "counts", joints=tr(" or ").join(missing), factor=min(1.0, spans[missing[0]]))
        elif halved:
            reason = tr("the span of {joints} was divided by 180° instead of by a full turn, 360°",
                        joints=tr(" or ").join(halved))
    if reason:
        said = tr("you said {given:g}: {reason}.", given=given, reason=reason)
    else:
        said = tr("you said {given:g}.", given=given)
    lines = [mark(False, said), work]
    return Feedback(lines, False)
