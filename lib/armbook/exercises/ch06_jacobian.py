"""Exercise 3 (chapter 6, the Jacobian): a numeric Jacobian of the 3-link arm's tip, checked
against ``mj_jacSite``, with the likely mistake named when it is off."""

from __future__ import annotations

import functools
import math

import numpy as np

from armbook.arm import ArmState
from armbook.exercises import Feedback
from armbook.jacobian import numeric_jacobian

#: Exercise 3: a numeric Jacobian of the 3-link planar arm's tip in its "bent" keyframe, q = (0.4, -0.6, 0.3) rad.
EXERCISE_3 = {"model": "planar_3link", "site": "tip", "keyframe": "bent"}

#: An answer within this (max entry-wise, m/rad) of mj_jacSite counts as right: a forward
#: difference with ε between about 1e-9 and 1e-5 lands here.
EXERCISE_3_TOLERANCE = 1e-5


@functools.cache
def _exercise_arm() -> ArmState:
    """The exercise's arm in an MjData of the checker's own, loaded once."""
    return ArmState.load(EXERCISE_3["model"], EXERCISE_3["site"])


def exercise_3_q() -> np.ndarray:
    """The exercise's configuration (rad), read from the model's keyframe."""
    return _exercise_arm().keyframe_q(EXERCISE_3["keyframe"])


def exercise_3_reference(q=None) -> np.ndarray:
    """The analytic J_pos (3x3, m/rad) of the exercise arm's tip at q (default: the exercise's q)."""
    arm = _exercise_arm()
    arm.update(exercise_3_q() if q is None else q)
    return arm.site_jacobian()[0]


def _tip_position(q) -> np.ndarray:
    arm = _exercise_arm()
    arm.update(q, clip=True)
    return arm.site_position()


def _diagnose(J: np.ndarray, J_true: np.ndarray) -> list[str]:
    """Reasons a (3, 3) answer may be off, most specific first (empty if nothing matches)."""
    q = exercise_3_q()
    close = lambda A, tol=1e-4: np.abs(J - A).max() < tol * max(1.0, np.abs(A).max())  # noqa: E731
    if close(J_true.T):
        return ["this is the transpose: rows must be x, y, z and columns the joints j1, j2, j3"]
    if np.abs(J).max() > 100 * np.abs(J_true).max():
        return [f"entries up to {np.abs(J).max():.3g} m/rad for an arm 0.9 m long: f(q) and f(q + ε e_k) come "
                "from different states, e.g. f(q) was read before mj_forward (a stale position divided by a tiny ε)"]
    zero_cols = [k + 1 for k in range(3) if np.abs(J[:, k]).max() < 1e-12]
    if len(zero_cols) == 3:
        return ["every entry is 0: the perturbed positions were read without recomputing the kinematics "
                "(call mujoco.mj_forward, or at least mj_kinematics, after each change of qpos)"]
    if zero_cols:
        return [f"column(s) {zero_cols} are 0: the tip position for those joints was read before the "
                "kinematics were recomputed (mj_forward after each qpos change)"]
    if close(-J_true):
        return ["every column has the wrong sign: a forward difference is (f(q + ε e_k) - f(q)) / ε, "
                "not (f(q) - f(q + ε e_k)) / ε"]
    flipped = [k + 1 for k in range(3) if np.abs(J[:, k] + J_true[:, k]).max() < 1e-4 < np.abs(J_true[:, k]).max()]
    if flipped:
        return [f"column(s) {flipped} have the wrong sign (check the order of the subtraction for those joints)"]
    if close(J_true * math.pi / 180):
        return ["the columns are π/180 times too small: you differentiated per degree; the Jacobian is per radian "
                "(MuJoCo's qpos is in radians)"]
    if close(J_true * 180 / math.pi):
        return ["the columns are 180/π times too large: the step was added in radians but divided in degrees "
                "(or the other way round)"]
    for label, q_wrong in (("np.radians(q): you treated the radians as degrees", np.radians(q)),
                           ("q = 0: the Jacobian is stale, taken before qpos was set (or without mj_forward after it)",
                            np.zeros(3))):
        if close(exercise_3_reference(q_wrong)):
            return [f"this is the Jacobian at {label}"]
    error = np.abs(J - J_true).max()
    best = None
    for method in ("forward", "central"):
        for eps in np.logspace(-1, -5, 17):
            e = np.abs(numeric_jacobian(_tip_position, q, eps, method) - J_true).max()
            d = np.abs(numeric_jacobian(_tip_position, q, eps, method) - J).max()
            if d < 0.05 * error and (best is None or d < best[2]):
                best = (method, eps, d, e)
    if best is not None:
        method, eps, _, _ = best
        return [f"the error looks like the truncation error of a {method} difference with a step of about "
                f"{eps:.0e}: that error shrinks like ε{'²' if method == 'central' else ''}, so use a smaller step "
                "(about 1e-6 for a forward difference)"]
    return []


def check_exercise_3(J_reader) -> Feedback:
    """Compare a numeric J_pos of the 3-link arm's tip at q = (0.4, -0.6, 0.3) with mj_jacSite.

    ``J_reader`` should be (3, 3): rows x, y, z of the tip position (m), columns j1, j2, j3
    (per rad). Reports the largest error and, when it is too large, the likely mistake:
    shape, degrees, a step too large, a stale (unrecomputed) state, or a sign.
    """
    J_true = exercise_3_reference()
    try:
        J = np.asarray(J_reader, dtype=float)
    except (TypeError, ValueError):
        return Feedback([f"  WRONG: could not read your answer as a matrix of numbers ({type(J_reader).__name__})"], False)
    if J.shape == (6, 3):
        J = J[:3]
        note = ["  note: you passed a 6x3 [J_pos; J_rot]; only the top three (position) rows are checked"]
    else:
        note = []
    if J.shape != (3, 3):
        hint = {(2, 3): "you kept only two rows (x, z?); the exercise asks for all three rows x, y, z (y is 0)",
                (3,): "that is one column; stack one column per joint into a (3, 3) matrix",
                (3, 1): "that is one column; stack one column per joint into a (3, 3) matrix"}.get(
            J.shape, "expected (3, 3): 3 rows (x, y, z) by 3 columns (j1, j2, j3)")
        if J.ndim == 2 and J.shape[0] == 3 and J.shape[1] > 3:
            hint = (f"(3, {J.shape[1]}) has more columns than the arm has joints: pick the joints' columns "
                    "(by dof address), don't pass every dof")
        return Feedback([f"  WRONG: shape {J.shape}: {hint}"], False)
    if not np.all(np.isfinite(J)):
        return Feedback(["  WRONG: your matrix contains NaN or inf (a division by a zero step?)"], False)
    error = float(np.abs(J - J_true).max())
    if error <= EXERCISE_3_TOLERANCE:
        return Feedback([*note, f"  right: largest difference from mj_jacSite {error:.1e} m/rad "
                                f"(tolerance {EXERCISE_3_TOLERANCE:.0e})"], True)
    lines = [*note, f"  WRONG: largest difference from mj_jacSite {error:.2g} m/rad "
                    f"(tolerance {EXERCISE_3_TOLERANCE:.0e})"]
    reasons = _diagnose(J, J_true)
    lines += [f"  likely cause: {r}" for r in reasons] or [
        "  no common mistake matches; compare column by column with the analytic Jacobian"]
    return Feedback(lines, False)
