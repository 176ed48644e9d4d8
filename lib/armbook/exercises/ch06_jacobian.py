"""Chapter 6 (the Jacobian): exercises 6.1-6.4 and the write-it-yourself numeric Jacobian.

* 6.1 (exercise 3 of the source chapter): a numeric Jacobian of the 3-link arm's tip, checked
  against ``mj_jacSite``, with the likely mistake named when it is off;
* 6.2: a column of J read as a tip velocity (joint rates in degrees per second);
* 6.3: the joint torques τ = Jᵀ F that hold a tip force;
* 6.4: the weakest direction of the velocity ellipse, and the force the arm holds along it;
* :func:`compare_numeric_jacobian`: the reader's central differences against
  :func:`armbook.jacobian.numeric_jacobian` on many configurations of both arms.
"""

from __future__ import annotations

import functools
import math

import numpy as np

from armbook._checks import finite_number, finite_vector, float_array
from armbook.arm import ArmState
from armbook.errors import InputTypeError, InputValueError
from armbook.exercises import Feedback, compare_with, mark
from armbook.fk import KinematicChain
from armbook.jacobian import force_ellipsoid, joint_torques, manipulability, numeric_jacobian, task_rows
from armbook.language import N_, tr
from armbook.models import load_model

#: The exercises' arm: the 3-link planar arm's tip in its "bent" keyframe, q = (0.4, -0.6, 0.3) rad.
EXERCISE_6_1 = {"model": "planar_3link", "site": "tip", "keyframe": "bent"}

#: An answer to 6.1 within this (max entry-wise, m/rad) of mj_jacSite counts as right: a forward
#: difference with ε between about 1e-9 and 1e-5 lands here.
EXERCISE_6_1_TOLERANCE = 1e-5

#: 6.2: joint rates (deg/s) of j1, j2, j3; the reader gives the tip velocity (x, y, z) in m/s.
EXERCISE_6_2 = {"rates_deg_s": (0.0, 20.0, -45.0)}

#: 6.3: the force (N, world x, y, z) the tip applies; the reader gives τ (N·m) of j1, j2, j3.
EXERCISE_6_3 = {"F": (15.0, 0.0, -20.0)}

#: Relative tolerance of the answers to 6.2-6.4 (answers rounded to 3 digits pass).
RTOL = 2e-3

#: 6.4: a direction within about 0.3° (1 - cos) of the right one counts as that direction.
DIRECTION_TOL = 1.5e-5


@functools.cache
def _exercise_arm() -> ArmState:
    """The exercise's arm in an MjData of the checker's own, loaded once."""
    return ArmState.load(EXERCISE_6_1["model"], EXERCISE_6_1["site"])


def exercise_6_1_q() -> np.ndarray:
    """The exercises' configuration (rad), read from the model's keyframe."""
    return _exercise_arm().keyframe_q(EXERCISE_6_1["keyframe"])


def exercise_6_1_reference(q=None) -> np.ndarray:
    """The analytic J_pos (3x3, m/rad) of the exercise arm's tip at q (default: the exercise's q)."""
    arm = _exercise_arm()
    arm.update(exercise_6_1_q() if q is None else q)
    return arm.site_jacobian()[0]


def _tip_position(q) -> np.ndarray:
    arm = _exercise_arm()
    arm.update(q, clip=True)
    return arm.site_position()


def _diagnose_6_1(J: np.ndarray, J_true: np.ndarray) -> list[str]:
    """Reasons a (3, 3) answer may be off, most specific first (empty if nothing matches)."""
    q = exercise_6_1_q()
    close = lambda A, tol=1e-4: np.abs(J - A).max() < tol * max(1.0, np.abs(A).max())  # noqa: E731
    if close(J_true.T):
        return [tr("this is the transpose: rows must be x, y, z and columns the joints j1, j2, j3")]
    if np.abs(J).max() > 100 * np.abs(J_true).max():
        return [tr("entries up to {largest:.3g} m/rad for an arm 0.9 m long: f(q) and f(q + ε e_k) come "
                   "from different states, e.g. f(q) was read before mj_forward (a stale position divided by a tiny ε)",
                   largest=np.abs(J).max())]
    zero_cols = [k + 1 for k in range(3) if np.abs(J[:, k]).max() < 1e-12]
    if len(zero_cols) == 3:
        return [tr("every entry is 0: the perturbed positions were read without recomputing the kinematics "
                   "(call mujoco.mj_forward, or at least mj_kinematics, after each change of qpos)")]
    if zero_cols:
        return [tr("column(s) {columns} are 0: the tip position for those joints was read before the "
                   "kinematics were recomputed (mj_forward after each qpos change)", columns=zero_cols)]
    if close(-J_true):
        return [tr("every column has the wrong sign: a forward difference is (f(q + ε e_k) - f(q)) / ε, "
                   "not (f(q) - f(q + ε e_k)) / ε")]
    flipped = [k + 1 for k in range(3) if np.abs(J[:, k] + J_true[:, k]).max() < 1e-4 < np.abs(J_true[:, k]).max()]
    if flipped:
        return [tr("column(s) {columns} have the wrong sign (check the order of the subtraction for those joints)",
                   columns=flipped)]
    if close(J_true * math.pi / 180):
        return [tr("the columns are π/180 times too small: you differentiated per degree; the Jacobian is per radian "
                   "(MuJoCo's qpos is in radians)")]
    if close(J_true * 180 / math.pi):
        return [tr("the columns are 180/π times too large: the step was added in radians but divided in degrees "
                   "(or the other way round)")]
    for reason, q_wrong in ((N_("this is the Jacobian at np.radians(q): you treated the radians as degrees"),
                             np.radians(q)),
                            (N_("this is the Jacobian at q = 0: the Jacobian is stale, taken before qpos was set "
                                "(or without mj_forward after it)"), np.zeros(3))):
        if close(exercise_6_1_reference(q_wrong)):
            return [tr(reason)]
    error = np.abs(J - J_true).max()
    best = None
    for method in ("forward", "central"):
        for eps in np.logspace(-1, -5, 17):
            d = np.abs(numeric_jacobian(_tip_position, q, eps, method) - J).max()
            if d < 0.05 * error and (best is None or d < best[2]):
                best = (method, eps, d)
    if best is not None:
        method, eps, _ = best
        if method == "central":
            return [tr("the error looks like the truncation error of a central difference with a step of about "
                       "{eps:.0e}: that error shrinks like ε², so use a smaller step "
                       "(about 1e-6 for a forward difference)", eps=eps)]
        return [tr("the error looks like the truncation error of a forward difference with a step of about "
                   "{eps:.0e}: that error shrinks like ε, so use a smaller step "
                   "(about 1e-6 for a forward difference)", eps=eps)]
    return []


def check_exercise_6_1(J_reader) -> Feedback:
    """Compare a numeric J_pos of the 3-link arm's tip at q = (0.4, -0.6, 0.3) with mj_jacSite.

    ``J_reader`` should be (3, 3): rows x, y, z of the tip position (m), columns j1, j2, j3
    (per rad). Reports the largest error and, when it is too large, the likely mistake:
    shape, degrees, a step too large, a stale (unrecomputed) state, or a sign. Not numbers:
    InputTypeError; not a vector or matrix: InputValueError.
    """
    J_true = exercise_6_1_reference()
    J = float_array("J_reader", J_reader)
    if J.ndim not in (1, 2):
        raise InputValueError(f"J_reader must be a (3, 3) matrix, got an array of shape {J.shape}")
    note = []
    if J.shape == (6, 3):
        J = J[:3]
        note = ["  " + tr("note: you passed a 6x3 [J_pos; J_rot]; only the top three (position) rows are checked")]
    if J.shape != (3, 3):
        one_column = N_("that is one column; stack one column per joint into a (3, 3) matrix")
        hint = tr({(2, 3): N_("you kept only two rows (x, z?); the exercise asks for all three rows x, y, z (y is 0)"),
                   (3,): one_column, (3, 1): one_column}.get(
            J.shape, N_("expected (3, 3): 3 rows (x, y, z) by 3 columns (j1, j2, j3)")))
        if J.ndim == 2 and J.shape[0] == 3 and J.shape[1] > 3:
            hint = tr("(3, {n}) has more columns than the arm has joints: pick the joints' columns "
                      "(by dof address), don't pass every dof", n=J.shape[1])
        return Feedback([mark(False, tr("shape {shape}: {hint}", shape=J.shape, hint=hint))], False)
    if not np.all(np.isfinite(J)):
        return Feedback([mark(False, tr("your matrix contains NaN or inf (a division by a zero step?)"))], False)
    error = float(np.abs(J - J_true).max())
    tol = EXERCISE_6_1_TOLERANCE
    if error <= tol:
        return Feedback([*note, mark(True, tr("largest difference from mj_jacSite {error:.1e} m/rad (tolerance {tol:.0e})",
                                              error=error, tol=tol))], True)
    lines = [*note, mark(False, tr("largest difference from mj_jacSite {error:.2g} m/rad (tolerance {tol:.0e})",
                                   error=error, tol=tol))]
    reasons = _diagnose_6_1(J, J_true)
    lines += ["  " + tr("likely cause: {reason}", reason=r) for r in reasons] or [
        "  " + tr("no common mistake matches; compare column by column with the analytic Jacobian")]
    return Feedback(lines, False)


# --- 6.2, 6.3, 6.4: reading J ---------------------------------------------------------------------


def _verdict(name: str, given: np.ndarray, truth: np.ndarray, unit: str, slips: dict[str, np.ndarray]) -> tuple[str, bool]:
    """One line: right, or WRONG with the first slip the answer matches (relative tolerance RTOL)."""
    scale = max(float(np.linalg.norm(truth)), 1e-12)
    fmt = lambda v: (f"{float(np.ravel(v)[0]):.4g}" if np.size(v) == 1  # noqa: E731
                     else np.array2string(np.asarray(v), precision=4, suppress_small=True))
    if np.linalg.norm(given - truth) <= RTOL * scale:
        return mark(True, f"{name} = {fmt(given)} {unit}"), True
    why = next((text for text, wrong in slips.items()
                if np.linalg.norm(given - wrong) <= RTOL * max(float(np.linalg.norm(wrong)), 1e-12)), None)
    values = dict(name=name, given=fmt(given), expected=fmt(truth), unit=unit)
    if why:
        return mark(False, tr("{name} = {given} {unit}, expected {expected} {unit}; it matches a common slip: {why}",
                              why=why, **values)), False
    return mark(False, tr("{name} = {given} {unit}, expected {expected} {unit}; it matches none of the usual slips",
                          **values)), False


def exercise_6_2_answer() -> np.ndarray:
    """The tip velocity (m/s, world x, y, z) for the rates of EXERCISE_6_2: J_pos q̇ with q̇ in rad/s."""
    return exercise_6_1_reference() @ np.radians(EXERCISE_6_2["rates_deg_s"])


def check_exercise_6_2(v_tip) -> Feedback:
    """Check the tip velocity ``v_tip`` = (x, y, z) in m/s for joint rates (0, 20, -45) °/s at the chapter's q."""
    given = finite_vector("v_tip", v_tip, 3, "the tip velocity (x, y, z)")
    J, rates = exercise_6_1_reference(), np.array(EXERCISE_6_2["rates_deg_s"])
    truth, r = exercise_6_2_answer(), np.radians(rates)
    slips = {
        tr("the rates went in as degrees per second; a column of J is m/s per rad/s, so convert with np.radians"):
            J @ rates,
        tr("that is Jᵀ q̇: the velocity is J q̇, a sum of columns (column k times the rate of joint k)"): J.T @ r,
        tr("j3's rate has lost its minus sign (it turns at -45 °/s)"): J @ (r * [1, 1, -1]),
        tr("only j2 is counted: every moving joint adds its column (j3 moves too)"): J[:, 1] * r[1],
        tr("only j3 is counted: every moving joint adds its column (j2 moves too)"): J[:, 2] * r[2],
        tr("the columns are shifted by one: column 0 belongs to j1, so j2 is J[:, 1] and j3 is J[:, 2]"):
            J[:, :2] @ r[1:],
        tr("that is mm/s; the exercise asks for m/s"): 1000 * truth,
    }
    line, ok = _verdict("v_tip", given, truth, "m/s", slips)
    work = "  " + tr("v = J_pos q̇ = {rate2:.4f} J[:, 1] - {rate3:.4f} J[:, 2] (rad/s, columns j2, j3)",
                     rate2=np.radians(20), rate3=np.radians(45))
    return Feedback([line, work], ok)


def exercise_6_3_answer() -> np.ndarray:
    """The joint torques τ = J_posᵀ F (N·m) that hold the tip force of EXERCISE_6_3 at the chapter's q."""
    return joint_torques(exercise_6_1_reference(), EXERCISE_6_3["F"])


def check_exercise_6_3(tau) -> Feedback:
    """Check ``tau`` (N·m for j1, j2, j3): the torques for the tip to push with F = (15, 0, -20) N."""
    given = finite_vector("tau", tau, 3, "the three joints j1, j2, j3")
    J, F = exercise_6_1_reference(), np.array(EXERCISE_6_3["F"])
    truth = exercise_6_3_answer()
    slips = {
        tr("that is J F; forces go through the transpose, τ = Jᵀ F (by virtual work, τᵀ Δq = Fᵀ J Δq)"): J @ F,
        tr("the signs are all flipped: that is the torque for the force the surroundings apply to the tip, -F"): -truth,
        tr("that is pinv(J) F, the joint motion for a tip motion F; torques for a force are Jᵀ F"):
            np.linalg.pinv(J) @ F,
        tr("the z-force went into the y entry: F = (x, y, z) = (15, 0, -20), y is the 0"): J.T @ F[[0, 2, 1]],
        tr("that used a Jacobian per degree (J π/180); torques per radian are in N·m"): truth * math.pi / 180,
    }
    line, ok = _verdict("tau", given, truth, "N·m", slips)
    return Feedback([line, "  " + tr("τ_k = column k of J_pos · F: the force times the lever arm of joint k")], ok)


def exercise_6_4_answer() -> tuple[np.ndarray, float]:
    """(u_2, 1/σ_2): the weakest tip direction (x, z) of the chapter's q, and the force (N) it holds with ‖τ‖ = 1 N·m."""
    J_xz = task_rows(exercise_6_1_reference(), "xz")
    fe = force_ellipsoid(J_xz)
    return fe.U[:, 1], float(fe.radii[1])


def check_exercise_6_4(weak_dir, F_max) -> Feedback:
    """Check the weakest tip direction ``weak_dir`` (x, z) (or (x, y, z) with y = 0) and the force ``F_max`` (N).

    The direction is right up to its sign; it must be a unit vector. ``F_max`` is the largest
    force along it that joint torques with ‖τ‖ ≤ 1 N·m hold.
    """
    d = finite_vector("weak_dir", np.ravel(float_array("weak_dir", weak_dir)))
    if d.size not in (2, 3):
        raise InputValueError(f"weak_dir must hold (x, z) or (x, y, z), got {d.size} numbers")
    F_max = finite_number("F_max", F_max, "N")
    J = exercise_6_1_reference()
    J_xz = task_rows(J, "xz")
    m = manipulability(J_xz)
    u2, F_true = exercise_6_4_answer()
    lines, ok = [], True
    _, _, Vt = np.linalg.svd(J)
    if d.size == 3 and abs(d[1]) > 1e-6:
        ok = False
        v2 = Vt[1]
        is_v = min(np.linalg.norm(d - v2), np.linalg.norm(d + v2)) < 1e-2
        if is_v:
            lines.append(mark(False, tr("weak_dir has a y entry, but the tip moves in the XZ plane; it is the right "
                                        "singular vector v_2, a joint motion (rad), not a tip direction: "
                                        "take the column u_2 of U")))
        else:
            lines.append(mark(False, tr("weak_dir has a y entry, but the tip moves in the XZ plane")))
        d = d[[0, 2]]
    elif d.size == 3:
        d = d[[0, 2]]
    if ok:
        norm = float(np.linalg.norm(d))
        cos_to = lambda a: abs(float(d @ a)) / (max(norm, 1e-12) * float(np.linalg.norm(a)))  # noqa: E731
        shortest = J_xz[:, int(np.argmin(np.linalg.norm(J_xz, axis=0)))]
        if cos_to(u2) > 1 - DIRECTION_TOL:
            if abs(norm - 1) > RTOL:
                ok = False
                lines.append(mark(False, tr("weak_dir points the right way but has length {length:.4g}: "
                                            "give a unit vector", length=norm)))
            else:
                lines.append(mark(True, tr("weak_dir = ±({x:.4f}, {z:.4f}), the short axis u_2 of the ellipse",
                                           x=u2[0], z=u2[1])))
        else:
            ok = False
            if cos_to(shortest) > 1 - DIRECTION_TOL:
                why = tr("that is the direction of the shortest column (j3's): columns combine, so the weakest "
                         "direction is the short axis of the ellipse, u_2 of the SVD, not any single column")
            elif cos_to(m.U[:, 0]) > 1 - DIRECTION_TOL:
                why = tr("that is u_1, the long axis: the direction the tip moves fastest")
            else:
                why = tr("the angle to u_2 is {angle:.1f}°", angle=math.degrees(math.acos(min(cos_to(u2), 1.0))))
            lines.append(mark(False, tr("weak_dir = {given}, expected ±({x:.4f}, {z:.4f}); {why}",
                                        given=np.round(d, 4), x=u2[0], z=u2[1], why=why)))
    slips = {tr("that is σ_2 itself, the speed along u_2 (m/s per rad/s); the force axes are the inverse, 1/σ_2"):
             np.array([m.sigma[1]]),
             tr("that is 1/σ_1, the force along the long axis u_1"): np.array([1 / m.sigma[0]]),
             tr("that is σ_1"): np.array([m.sigma[0]])}
    line, good = _verdict("F_max", np.array([F_max]), np.array([F_true]), "N", slips)
    lines.append(line)
    return Feedback(lines, ok and good)


# --- write it yourself: the numeric Jacobian ------------------------------------------------------------


#: The step of the comparison, and the number of random configurations per arm.
COMPARE_EPS = 1e-6
COMPARE_CASES = 60


@functools.cache
def _tip_functions() -> dict[str, object]:
    """Tip position functions p(q) (m) of both arms, by chained transforms, with no joint-range check."""
    out = {}
    for name, site in (("planar_3link", "tip"), ("arm6", "end_effector")):
        chain = KinematicChain.from_model(load_model(name), site)
        out[name] = (chain, lambda q, chain=chain: chain.fk_batch(np.asarray(q, float)[None], check_limits=False)[0])
    return out


def numeric_jacobian_cases(n: int = COMPARE_CASES, seed: int = 6) -> list[tuple]:
    """(f, q, ε) for ``n`` random in-range configurations of each arm (planar_3link, then arm6)."""
    rng = np.random.default_rng(seed)
    return [(f, q, COMPARE_EPS) for chain, f in _tip_functions().values() for q in chain.sample_q(n, rng)]


def _describe(args: tuple) -> str:
    name = next(n for n, (_, f) in _tip_functions().items() if f is args[0])
    return tr("{name} at q = {q} rad (ε = {eps:g})", name=name, q=np.array2string(args[1], precision=3), eps=args[2])


def compare_numeric_jacobian(my_jacobian) -> Feedback:
    """Run ``my_jacobian(f, q, eps)`` against ``numeric_jacobian(f, q, eps, "central")`` on both arms.

    ``f`` is a tip position function (3 numbers, m), ``q`` a random in-range configuration,
    ``eps`` = 1e-6; 60 configurations per arm, agreement to 1e-12 m/rad.
    """
    if not callable(my_jacobian):
        raise InputTypeError(f"my_jacobian must be a function (f, q, eps) -> J, got {type(my_jacobian).__name__}")
    return compare_with(my_jacobian, lambda f, q, eps: numeric_jacobian(f, q, eps, "central"),
                        numeric_jacobian_cases(), tr("the central-difference J_pos (m/rad)"), _describe)
