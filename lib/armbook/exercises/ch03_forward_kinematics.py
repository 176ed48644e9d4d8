"""Exercises of chapter 3 (forward kinematics), and the check of its write-it-yourself FK.

* Exercise 3.1 (exercise 2 of the source chapter): the 2-link tip by hand.
* Exercise 3.2: two DH rows of a changed arm6.
* Exercise 3.3: the tool pose in the DH base frame (which transform maps which frame).
* :func:`compare_fk`: the reader's FK as a product of transforms against MuJoCo.

Every checker recomputes the truth with the book's helpers (:func:`armbook.planar.fk_2link`,
:func:`armbook.dh.dh_table_from_model`, :class:`armbook.fk.KinematicChain`) and, for a wrong
answer, tries the usual slips to say which one the answer matches.
"""

from __future__ import annotations

import functools
import itertools
import math
from collections.abc import Callable

import numpy as np

from armbook._checks import callable_, finite_matrix, finite_vector, positive_length, whole_number
from armbook.dh import dh_table_from_model, fk_dh
from armbook.errors import InputValueError
from armbook.exercises import Feedback, compare_with, mark
from armbook.fk import KinematicChain, fk_mujoco
from armbook.frames import invert_transform
from armbook.language import N_, tr
from armbook.models import load
from armbook.planar import fk_2link

# --- Exercise 3.1: the 2-link tip by hand ---------------------------------------------------------

#: Exercise 3.1: a planar 2-link arm, L1 = L2 = 0.3 m, at q = (45°, -30°); where is the tip (x, z)?
EXERCISE_3_1 = {"L1": 0.3, "L2": 0.3, "q_deg": (45.0, -30.0)}

# Each slip changes one step of the calculation; the checker tries them alone and in pairs.
SLIPS = {
    "degrees": N_("the angles went into sin/cos as degrees where radians were expected "
                  "(np.sin(45) is the sine of 45 rad); convert with np.radians first"),
    "swapped": N_("sin and cos are swapped: the angle is measured from +Z (straight up) towards +X, "
                  "so x = L sin(θ) and z = L cos(θ), not the other way round (here, with q1 = 45°, "
                  "that is the same as swapping x and z)"),
    "relative": N_("the second link used q2 alone; its direction is the sum q1 + q2, because link 2 "
                   "is carried by link 1"),
}
ONE_LINK = {
    "link1_only": N_("that is the elbow, the end of link 1 only: add link 2's contribution"),
    "link2_only": N_("that is link 2's contribution alone: add the end of link 1 (the elbow)"),
}


def link_contributions(q_deg=EXERCISE_3_1["q_deg"], L1: float = EXERCISE_3_1["L1"], L2: float = EXERCISE_3_1["L2"]):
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


def _joined(reasons: list[str]) -> str:
    """The reasons of one, two or three slips in one sentence."""
    if len(reasons) == 1:
        return reasons[0]
    if len(reasons) == 2:
        return tr("{first}; and {second}", first=reasons[0], second=reasons[1])
    return tr("{first}; and {second}; and {third}", first=reasons[0], second=reasons[1], third=reasons[2])


def check_exercise_3_1(answer, tol: float = 5e-4) -> Feedback:
    """Check a hand-computed tip position ``answer`` = (x, z) in metres for :data:`EXERCISE_3_1`.

    Right when within ``tol`` m of the true tip in each coordinate (the default accepts answers
    rounded to 3 or 4 decimals). A wrong answer is compared with what the common slips give.
    """
    given = finite_vector("answer", answer, 2)
    tol = positive_length("tol", tol)
    L1, L2, q_deg = EXERCISE_3_1["L1"], EXERCISE_3_1["L2"], np.array(EXERCISE_3_1["q_deg"])
    truth = fk_2link(np.radians(q_deg), L1, L2)
    link1, link2 = link_contributions(q_deg, L1, L2)
    q1, q2 = q_deg
    work = [
        "  " + tr("link 1: L1 (sin q1, cos q1) = {L1:g} (sin {q1:g}°, cos {q1:g}°) = ({x:.4f}, {z:.4f}) m",
                  L1=L1, q1=q1, x=link1[0], z=link1[1]),
        "  " + tr("link 2: L2 (sin(q1+q2), cos(q1+q2)) = {L2:g} (sin {angle:g}°, cos {angle:g}°) = ({x:.4f}, {z:.4f}) m",
                  L2=L2, angle=q1 + q2, x=link2[0], z=link2[1]),
        "  " + tr("tip = link 1 + link 2 = ({x:.4f}, {z:.4f}) m", x=truth[0], z=truth[1]),
    ]
    if np.all(np.abs(given - truth) <= tol):
        return Feedback([mark(True, tr("you said (x, z) = ({x:.4f}, {z:.4f}) m, within {tol:g} m of the tip.",
                                       x=given[0], z=given[1], tol=tol)), *work], True)
    lines = [mark(False, tr("you said (x, z) = ({x:.4f}, {z:.4f}) m; the tip is ({tip_x:.4f}, {tip_z:.4f}) m.",
                            x=given[0], z=given[1], tip_x=truth[0], tip_z=truth[1]))]
    close = lambda p: bool(np.all(np.abs(given - p) <= tol))  # noqa: E731
    diagnosis = None
    for count in (1, 2, 3):
        for slips in itertools.combinations(SLIPS, count):
            if diagnosis is None and close(_with_slips(slips, q_deg, L1, L2)):
                reasons = _joined([tr(SLIPS[s]) for s in slips])
                diagnosis = (tr("it matches a common slip: {reasons}.", reasons=reasons) if count == 1 else
                             tr("it matches {count} common slips: {reasons}.", count=count, reasons=reasons))
    if diagnosis is None and close(link1):
        diagnosis = tr("it matches one link only: {reason}.", reason=tr(ONE_LINK["link1_only"]))
    if diagnosis is None and close(link2):
        diagnosis = tr("it matches one link only: {reason}.", reason=tr(ONE_LINK["link2_only"]))
    if diagnosis is None and np.all(np.abs(given / 1000.0 - truth) <= tol):
        diagnosis = tr("it is the right tip in millimetres; the exercise asks for metres.")
    lines.append("  " + (diagnosis or tr("it matches none of the usual slips; compare your two link contributions "
                                         "with these:")))
    return Feedback(lines + work, False)


# --- Exercise 3.2: two DH rows of a changed arm ---------------------------------------------------

#: Exercise 3.2: arm6 with link4 at (-0.32, 0, 0.05) m in link3 (instead of (-0.28, 0, 0.03));
#: give DH rows 3 and 4 as [[a, alpha (deg), d, theta offset (deg)], ...].
EXERCISE_3_2 = {"body": "link4", "pos": (-0.32, 0.0, 0.05), "rows": (3, 4)}
_ENTRIES = ("a", "α", "d", "θ offset")
#: How each entry is named in the feedback, in the reader's language.
_ENTRY_NAMES = {"a": "a", "α": "α", "d": "d", "θ offset": N_("θ offset")}
_ANGLE = (False, True, False, True)
_WHY_SIGN = {
    "α": N_("α_i turns z_(i-1) into z_i about x_i by the right-hand rule: check which way the next joint's "
            "axis points after the turn"),
    "d": N_("d_4 is measured along z_3, J4's axis, which points along +X, while the forearm reaches towards -X: "
            "the wrist centre lies behind frame 3, so d_4 is negative"),
    "a": N_("a_i is a distance along x_i, which points from z_(i-1) to z_i, so it is never negative"),
}


@functools.cache
def _dh_rows(pos: tuple[float, float, float] | None) -> np.ndarray:
    """Rows [a (m), alpha (deg), d (m), theta offset (deg)] of arm6's DH table, with link4 moved to ``pos``."""
    model, _ = load("arm6")
    if pos is not None:
        model.body(EXERCISE_3_2["body"]).pos[:] = pos
    table = dh_table_from_model(model, "end_effector")
    return np.array([[r.a, math.degrees(r.alpha), r.d, math.degrees(r.theta_offset)] for r in table.rows])


def exercise_3_2_reference() -> np.ndarray:
    """The right answer to Exercise 3.2: rows 3 and 4, shape (2, 4), angles in degrees."""
    return _dh_rows(EXERCISE_3_2["pos"])[[i - 1 for i in EXERCISE_3_2["rows"]]]


def _entry_diagnosis(key: str, given: float, truth: float, original: float, other_length: float,
                     close: Callable[[float, float], bool]) -> str:
    """Why one entry of a DH row is wrong, as far as the usual slips tell."""
    if truth != 0.0 and close(given, -truth):
        return tr("the sign is flipped: {why}", why=tr(_WHY_SIGN[key]))
    if key in ("α", "θ offset") and close(given, math.radians(truth)):
        return tr("that is the angle in radians; the table asks for degrees")
    if key in ("a", "d") and close(given / 1000.0, truth):
        return tr("that is millimetres; the table asks for metres")
    if not close(original, truth) and close(given, original):
        return tr("that is the unchanged arm6's value; in this variant link4 sits at {pos} m from link3, "
                  "so it changes", pos=EXERCISE_3_2["pos"])
    if key in ("a", "d") and abs(other_length) > 0 and close(abs(given), abs(other_length)):
        return tr("a_3 and d_4 are swapped: the rise of J4 above the elbow axis is the distance between the J3 and "
                  "J4 axes (a_3, along their common normal); the forearm runs along J4's own axis (d_4)")
    return tr("compare with the row-by-row reading of the arm6 table in the chapter")


def check_exercise_3_2(rows, tol_m: float = 5e-4, tol_deg: float = 0.5) -> Feedback:
    """Check DH rows 3 and 4 of the changed arm of :data:`EXERCISE_3_2`.

    ``rows``: [[a3, alpha3, d3, theta3 offset], [a4, alpha4, d4, theta4 offset]], lengths in m
    (within ``tol_m``), angles in degrees (within ``tol_deg``). The truth comes from
    :func:`armbook.dh.dh_table_from_model` on the changed model.
    """
    given = finite_matrix("rows", rows, "2 DH rows x (a, alpha, d, theta offset)")
    if given.shape != (2, 4):
        raise InputValueError(f"rows must have shape (2, 4): rows 3 and 4, each (a, alpha, d, theta offset); "
                              f"got shape {given.shape}")
    tol_m, tol_deg = positive_length("tol_m", tol_m), positive_length("tol_deg", tol_deg)
    truth, original = exercise_3_2_reference(), _dh_rows(None)[[i - 1 for i in EXERCISE_3_2["rows"]]]
    lines, ok = [], True
    for k, i in enumerate(EXERCISE_3_2["rows"]):
        for j, key in enumerate(_ENTRIES):
            tol = tol_deg if _ANGLE[j] else tol_m
            close = lambda u, v, tol=tol: abs(u - v) <= tol  # noqa: E731
            unit = "°" if _ANGLE[j] else " m"
            entry = tr(_ENTRY_NAMES[key])
            if close(given[k, j], truth[k, j]):
                lines.append(mark(True, tr("row {i} {entry}_{i} = {value:g}{unit}", i=i, entry=entry,
                                           value=given[k, j], unit=unit)))
                continue
            ok = False
            other = truth[1 - k, 2 if key == "a" else 0]  # a_3 <-> d_4, the pair readers swap
            why = _entry_diagnosis(key, given[k, j], truth[k, j], original[k, j], other, close)
            lines.append(mark(False, tr("row {i} {entry}_{i} = {value:g}{unit}; it is {truth:g}{unit}: {why}.",
                                        i=i, entry=entry, value=given[k, j], unit=unit,
                                        truth=round(truth[k, j], 4) + 0.0, why=why)))
    return Feedback(lines, ok)


# --- Exercise 3.3: the tool in the DH base frame --------------------------------------------------

#: Exercise 3.3: arm6 at these joint values (deg); give T_dh0_tool, the tool pose in DH frame 0.
EXERCISE_3_3 = {"q_deg": (20.0, -30.0, 45.0, 10.0, 60.0, -15.0)}


@functools.cache
def _arm6():
    """arm6's model, data, chain to the tool site and DH table, loaded once."""
    model, data = load("arm6")
    return model, data, KinematicChain.from_model(model, "end_effector"), dh_table_from_model(model, "end_effector")


def exercise_3_3_reference() -> np.ndarray:
    """T_dh0_tool = T_dh0_world · T_world_tool at the exercise's q (4x4, m)."""
    _, _, chain, table = _arm6()
    return invert_transform(table.T_world_dh0) @ chain.fk(np.radians(EXERCISE_3_3["q_deg"]))


def _exercise_3_3_slips() -> dict[str, tuple[np.ndarray, str]]:
    """The usual wrong answers to Exercise 3.3 and what each one is."""
    _, _, chain, table = _arm6()
    q = np.radians(EXERCISE_3_3["q_deg"])
    T_world_tool, T_world_dh0 = chain.fk(q), table.T_world_dh0
    T_dh0_world = invert_transform(T_world_dh0)
    return {
        "world": (T_world_tool, N_("that is T_world_tool, the tool in world coordinates; the exercise asks for "
                                   "the same pose in DH frame 0.")),
        "forward": (T_world_dh0 @ T_world_tool, N_("you multiplied by T_world_dh0, not by its inverse: the frame "
                    "names must chain, T_dh0_world · T_world_tool (the inner 'world's cancel), and T_dh0_world is "
                    "the inverse of T_world_dh0.")),
        "side": (T_world_tool @ T_dh0_world, N_("the inverse is on the wrong side: T_world_tool · T_dh0_world does "
                 "not chain (tool next to dh0); put T_dh0_world on the left.")),
        "inverse": (invert_transform(T_dh0_world @ T_world_tool), N_("that is T_tool_dh0, frame 0 seen from the "
                    "tool: the inverse of the pose asked for.")),
        "transpose": (T_world_dh0.T @ T_world_tool, N_("the transpose of a 4x4 transform is not its inverse (only "
                      "the rotation block inverts by transposing); use invert_transform or np.linalg.inv.")),
        "flange": (fk_dh(table, q), N_("that is DH frame 6 in frame 0, not the tool: the tool site is turned "
                   "against frame 6, so multiply by T_dh6_tool (table.T_dhn_site) on the right.")),
    }


def check_exercise_3_3(T_dh0_tool, tol: float = 1e-6) -> Feedback:
    """Check a 4x4 ``T_dh0_tool`` (m) for :data:`EXERCISE_3_3`: right when every entry is within ``tol``."""
    given = finite_matrix("T_dh0_tool", T_dh0_tool, "a 4x4 homogeneous transform")
    if given.shape != (4, 4):
        raise InputValueError(f"T_dh0_tool must be a 4x4 homogeneous transform, got shape {given.shape}")
    tol = positive_length("tol", tol)
    truth = exercise_3_3_reference()
    dp = float(np.abs(given[:3, 3] - truth[:3, 3]).max())
    dR = float(np.abs(given[:3, :3] - truth[:3, :3]).max())
    parts = "  " + tr("tool position in frame 0: yours {yours} m, right {right} m (largest difference {dp:.1e} m); "
                      "rotation: largest entry difference {dR:.1e}",
                      yours=np.array2string(given[:3, 3], precision=4),
                      right=np.array2string(truth[:3, 3] + 0.0, precision=4), dp=dp, dR=dR)
    if np.abs(given - truth).max() <= tol:
        return Feedback([mark(True, tr("T_dh0_tool = T_dh0_world · T_world_tool, with T_dh0_world = inv(T_world_dh0).")),
                         parts], True)
    for candidate, why in _exercise_3_3_slips().values():
        if np.abs(given - candidate).max() <= tol:
            return Feedback([mark(False, tr(why)), parts], False)
    where = tr("the rotation is right but the position is not") if dR <= tol else (
        tr("the position is right but the rotation is not") if dp <= tol else
        tr("both the position and the rotation differ"))
    return Feedback([mark(False, tr("{where}; it matches none of the usual slips. Chain the names: "
                                    "T_dh0_tool = T_dh0_world · T_world_tool.", where=where)), parts], False)


# --- write it yourself: FK as a product of transforms ---------------------------------------------


def fk_cases(n: int = 200, seed: int = 3) -> list[tuple[np.ndarray]]:
    """q = 0 and ``n - 1`` seeded random joint vectors within arm6's limits (rad), one per case."""
    n = whole_number("n", n, 2)
    _, _, chain, _ = _arm6()
    return [(np.zeros(chain.n),), *((q,) for q in chain.sample_q(n - 1, np.random.default_rng(seed)))]


def compare_fk(my_fk: Callable, n: int = 200, tol: float = 1e-12) -> Feedback:
    """Run ``my_fk(q)`` -> T_world_tool (4x4, m) next to MuJoCo's FK of arm6 (:func:`armbook.fk.fk_mujoco`)
    on :func:`fk_cases` (``n`` of them) and say whether they agree to ``tol`` or where they first differ.

    When they differ at q = 0 the way a missing fixed transform does, the feedback says which one.
    """
    callable_("my_fk", my_fk)
    model, data, chain, table = _arm6()
    cases = fk_cases(n)
    reference = lambda q: fk_mujoco(model, data, chain, q)  # noqa: E731
    describe = lambda args: "q = (" + ", ".join(f"{math.degrees(v):.1f}" for v in args[0]) + ")°"  # noqa: E731
    feedback = compare_with(my_fk, reference, cases, tr("T_world_tool (4x4, m)"), describe, tol=tol)
    if feedback.all_correct:
        return feedback
    try:
        mine = np.asarray(my_fk(*cases[0]), dtype=float)
    except Exception:  # noqa: BLE001 (already reported by compare_with)
        return feedback
    T_true = reference(*cases[0])
    missing = {N_("At q = 0 yours is the library's pose without T_world_dh0 on the left (the pedestal: world -> "
                  "DH frame 0): multiply it in."): invert_transform(table.T_world_dh0) @ T_true,
               N_("At q = 0 yours is the library's pose without T_dh6_tool on the right (DH frame 6 -> tool site): "
                  "multiply it in."): T_true @ invert_transform(table.T_dhn_site)}
    for message, T in missing.items():
        if mine.shape == (4, 4) and np.abs(mine - T).max() <= 1e-9:
            feedback.lines.append("  " + tr(message))
    return feedback
