"""Exercises 9.1-9.3 and the write-it-yourself check of chapter 9 (redundancy and the null space).

Every checker recomputes the truth with :mod:`armbook.redundancy` and :mod:`armbook.self_motion`
and tries the usual slips (rank J for n - rank J, a configuration in degrees, a missing gain,
the bias outside the projector, ...) to say which one a wrong answer matches.
"""

from __future__ import annotations

import functools
from collections.abc import Callable

import numpy as np

from armbook._checks import callable_, finite_number, finite_vector
from armbook.arm import ArmState
from armbook.errors import InputValueError
from armbook.exercises import Feedback, compare_with, mark
from armbook.language import N_, tr
from armbook.redundancy import (
    CENTRE_GAIN,
    IK_DAMPING,
    degree_of_redundancy,
    joint_centring_bias,
    naive_equilibrium_error,
    nullspace_projector,
    projected_bias_step,
)
from armbook.self_motion import SelfMotion
from armbook.singularity import dls_step

#: Exercise 9.1: four tasks; for each, n - rank J. (label, model, site, rows, q in degrees, why the rank drops).
EXERCISE_9_1 = (
    (N_("(a) arm6, the tool position"), "arm6", "end_effector", "position", (40.0, -60.0, 100.0, 30.0, -70.0, 0.0), ""),
    (N_("(b) arm6, tool position and orientation"), "arm6", "end_effector", "pose",
     (40.0, -60.0, 100.0, 30.0, -70.0, 0.0), ""),
    (N_("(c) arm6, position and orientation at j5 = 0"), "arm6", "end_effector", "pose",
     (40.0, -60.0, 100.0, 30.0, 0.0, 0.0),
     N_("at j5 = 0 the axes of j4 and j6 line up (a wrist singularity), so the 6 x 6 J has rank 5")),
    (N_("(d) planar 3-link, the tip in XZ, stretched"), "planar_3link", "tip", "xz", (0.0, 0.0, 0.0),
     N_("stretched straight up, all three columns of J point along x, so the 2 x 3 J has rank 1")),
)

#: Exercise 9.2: the planar 3-link arm at q (degrees); a unit self-motion direction with dq_1 > 0.
EXERCISE_9_2 = {"q_deg": (20.0, -50.0, 80.0), "tol": 1e-4}

#: Exercise 9.3: the naive iteration rests at q (degrees) on arm6; its distance from the target in cm.
EXERCISE_9_3 = {"q_deg": (-30.0, -40.0, 120.0, -20.0, 50.0, 90.0), "alpha": 0.5, "rtol": 0.02}


@functools.cache
def _arm(model: str, site: str) -> ArmState:
    return ArmState.load(model, site)


@functools.cache
def _task(model: str, site: str, plane: str | None) -> SelfMotion:
    return SelfMotion(_arm(model, site).model, site, plane=plane)


def task_jacobian(model: str, site: str, rows: str, q) -> np.ndarray:
    """The task Jacobian of exercise 9.1: "position" (3 x n, m/rad), "pose" (6 x n: [J_pos; J_rot])
    or "xz" (the planar arm's 2 x n rows)."""
    if rows == "pose":
        arm = _arm(model, site)
        arm.update(q)
        return arm.twist_jacobian()
    return _task(model, site, "xz" if rows == "xz" else None).jacobian(q)


def exercise_9_1_answers() -> list[int]:
    """n - rank J for each task of :data:`EXERCISE_9_1`."""
    return [degree_of_redundancy(task_jacobian(m, s, r, np.radians(q))) for _, m, s, r, q, _ in EXERCISE_9_1]


def check_exercise_9_1(spare) -> Feedback:
    """Check ``spare``: four whole numbers, n - rank J for the tasks (a)-(d) of :data:`EXERCISE_9_1`."""
    given = finite_vector("spare", spare, len(EXERCISE_9_1), "one count per task (a)-(d)")
    if not np.all(given == np.round(given)):
        raise InputValueError(f"spare must hold whole numbers (a count of joint directions), got {given.tolist()}")
    lines, ok = [], True
    for g, truth, (label, model, site, rows, q_deg, why) in zip(given.astype(int), exercise_9_1_answers(), EXERCISE_9_1):
        J = task_jacobian(model, site, rows, np.radians(q_deg))
        m, n = J.shape
        if rows == "xz":
            m = 2
        rank = n - truth
        if g == truth:
            lines.append(mark(True, tr("{label}: {g} (n = {n} joints, rank J = {rank})", label=tr(label), g=g, n=n,
                                       rank=rank)))
            continue
        ok = False
        if g < 0:
            reason = tr("a count of joint directions cannot be negative: it is n - rank J, not rank J - n")
        elif g == rank:
            reason = tr("that is rank J, the task directions the joints can move; the spare ones are n - rank J = "
                        "{n} - {rank}", n=n, rank=rank)
        elif g == n - m and why:
            reason = tr("n - m = {n} - {m} counts the task's numbers, but {why}: n - rank J = {truth}", n=n, m=m,
                        why=tr(why), truth=truth)
        elif g == n:
            reason = tr("that is the number of joints; subtract the rank of the task Jacobian")
        else:
            reason = tr("build J for this task and count: n = {n}, rank J = {rank}", n=n, rank=rank)
        lines.append(mark(False, tr("{label}: {g}, expected {truth}; {reason}.", label=tr(label), g=g, truth=truth,
                                    reason=reason)))
    return Feedback(lines, ok)


def self_motion_direction(q) -> np.ndarray:
    """The unit null-space direction of the planar 3-link tip task at q (rad), with dq_1 > 0."""
    d = nullspace_projector(_task("planar_3link", "tip", "xz").jacobian(q)) @ np.array([1.0, 0.0, 0.0])
    return d / np.linalg.norm(d)


def check_exercise_9_2(dq) -> Feedback:
    """Check ``dq`` (3 values, rad per unit of travel): a unit self-motion direction of the planar arm
    at :data:`EXERCISE_9_2`'s q, J dq = 0, with dq_1 > 0."""
    given = finite_vector("dq", dq, 3, "one value per joint j1, j2, j3")
    tol = EXERCISE_9_2["tol"]
    q = np.radians(EXERCISE_9_2["q_deg"])
    task = _task("planar_3link", "tip", "xz")
    J = task.jacobian(q)
    truth = self_motion_direction(q)
    moves = float(np.linalg.norm(J @ given))
    size = float(np.linalg.norm(given))
    said = tr("you said dq = {dq}: |dq| = {size:.4f}, |J dq| = {moves:.3f} mm/rad",
              dq=np.array2string(given, precision=4), size=size, moves=moves * 1000)
    if np.all(np.abs(given - truth) <= tol):
        return Feedback([mark(True, tr("{said}; the tip does not move, to first order.", said=said))], True)
    lines = [mark(False, tr("{said}; the answer is {truth}.", said=said, truth=np.array2string(truth, precision=4)))]
    wrong_q = np.asarray(EXERCISE_9_2["q_deg"], float)  # the angles in degrees read as radians
    if size > 0 and np.all(np.abs(given / size - truth) <= tol):
        lines.append("  " + tr("The direction is right, but it is not a unit vector: divide it by its norm."))
    elif np.all(np.abs(given + truth) <= tol):
        lines.append("  " + tr("It is a self-motion, but the other way round: the exercise asks for the one with "
                               "dq_1 > 0."))
    elif np.all(np.abs(np.abs(given) - np.abs(self_motion_direction(wrong_q))) <= tol):
        lines.append("  " + tr("That is the self-motion at q = {q} *radians*: the angles went in as degrees. Convert "
                               "with np.radians before computing J.", q=tuple(EXERCISE_9_2['q_deg'])))
    elif moves > 1e-6:
        lines.append("  " + tr("It moves the tip: J dq = {Jdq} mm/rad, not 0. A self-motion lies in the null space of "
                               "J: take N z for some z, e.g. z = (1, 0, 0).",
                               Jdq=np.array2string(J @ given * 1000, precision=3)))
    else:
        lines.append("  " + tr("It keeps the tip still, but is not the unit vector with dq_1 > 0."))
    return Feedback(lines, False)


def exercise_9_3_answers() -> dict[str, float]:
    """The resting distance of exercise 9.3 in cm (exact |e*| and the estimate |J b|) and common wrong values."""
    task = _task("arm6", "end_effector", None)
    q = np.radians(EXERCISE_9_3["q_deg"])
    J = task.jacobian(q)
    b = joint_centring_bias(q, task.lower, task.upper)
    q_deg = np.asarray(EXERCISE_9_3["q_deg"], float)
    b_deg = CENTRE_GAIN * (0.5 * (task.lower + task.upper) - q_deg)  # q in degrees, limits in rad
    return {
        "exact": 100 * float(np.linalg.norm(naive_equilibrium_error(J, q, task.lower, task.upper))),
        "J b": 100 * float(np.linalg.norm(J @ b)),
        "no gain": 100 * float(np.linalg.norm(J @ b)) / CENTRE_GAIN,
        "over alpha": 100 * float(np.linalg.norm(J @ b)) / EXERCISE_9_3["alpha"],
        "b": float(np.linalg.norm(b)),
        "degrees": 100 * float(np.linalg.norm(J @ b_deg)),
    }


def check_exercise_9_3(rest_cm) -> Feedback:
    """Check ``rest_cm``: how far from its target (cm) the naive iteration rests at :data:`EXERCISE_9_3`'s q."""
    given = finite_number("rest_cm", rest_cm, "cm")
    ref, rtol = exercise_9_3_answers(), EXERCISE_9_3["rtol"]
    close = lambda target: abs(given - target) <= rtol * abs(target)  # noqa: E731
    said = tr("you said {given:.4g} cm", given=given)
    if close(ref["exact"]) or close(ref["J b"]):
        return Feedback([mark(True, tr("{said}; |J b| = {Jb:.3f} cm (the exact e* = -(J Jᵀ + λ²I) J⁺ᵀ b gives "
                                       "{exact:.3f} cm: for σ ≫ λ the two agree).", said=said, Jb=ref['J b'],
                                       exact=ref['exact']))], True)
    hints = [
        (ref["over alpha"], N_("you divided by α: in q ← q + α (Δq_DLS + b) α scales both parts alike, so the balance "
                               "Δq_DLS = -b does not depend on it")),
        (ref["no gain"], N_("the gain k = 0.05 is missing: b = k (q_c - q)")),
        (ref["b"], N_("that is |b|, the bias in joint space (rad); the tool's offset is J b (m), then convert to cm")),
        (100 * ref["b"], N_("that is |b| (rad) times 100, the bias in joint space; the tool's offset is |J b| (m)")),
        (ref["J b"] / 100, N_("the right distance in metres; the exercise asks for centimetres")),
        (ref["J b"] * 10, N_("the right distance in millimetres; the exercise asks for centimetres")),
        (ref["degrees"], N_("the bias was computed with q in degrees against limits in radians; convert q with "
                            "np.radians")),
    ]
    why = next((text for target, text in hints if close(target)), None)
    if why is None and abs(given) < 1e-3:
        why = N_("that is |J N b|, the projected bias, which does not move the tool; the naive step adds b itself")
    if why:
        text = tr("{said}; the tool rests about {Jb:.2f} cm from the target: {why}.", said=said, Jb=ref['J b'],
                  why=tr(why))
    else:
        text = tr("{said}; the tool rests about {Jb:.2f} cm from the target: compute b = k (q_c - q), then |J b|.",
                  said=said, Jb=ref['J b'])
    return Feedback([mark(False, text)], False)


# --- write it yourself: N = I - J⁺J and the projected bias step ------------------------------------


@functools.cache
def nullspace_cases(count: int = 60, seed: int = 909) -> tuple[tuple, ...]:
    """``count`` configurations of each arm (arm6's tool position, the planar arm's tip in XZ), with a
    random error e (up to 5 cm per coordinate): (J, e, q, lower, upper, label). Well away from singular
    configurations (σ_min / σ_max > 0.01), where every pseudo-inverse agrees."""
    rng = np.random.default_rng(seed)
    cases = []
    for model, site, plane in (("arm6", "end_effector", None), ("planar_3link", "tip", "xz")):
        task = _task(model, site, plane)
        while sum(1 for c in cases if c[5].startswith(model)) < count:
            q = rng.uniform(task.lower, task.upper)
            J = task.jacobian(q)
            s = np.linalg.svd(J, compute_uv=False)
            if s[-1] < 0.01 * s[0]:
                continue
            e = rng.uniform(-0.05, 0.05, J.shape[0])
            label = f"{model} at q = ({', '.join(f'{v:.1f}' for v in np.degrees(q))}) deg"
            cases.append((J, e, q, task.lower.copy(), task.upper.copy(), label))
    return tuple(cases)


def _library_step(J, e, q, lower, upper) -> np.ndarray:
    return projected_bias_step(J, e, q, lower, upper)


#: The usual wrong versions of the step Δq = Δq_DLS + N b, and what each means.
STEP_SLIPS: dict[str, tuple[Callable, str]] = {
    "naive": (lambda J, e, b, N, lam: dls_step(J, e, lam) + b,
              N_("the bias is added outside the projector (Δq_DLS + b): that is the naive step, and J b moves the tool")),
    "all projected": (lambda J, e, b, N, lam: N @ (dls_step(J, e, lam) + b),
                      N_("N multiplies the task step too: N Δq_DLS = 0, so the step no longer moves the tool towards the target")),
    "no bias": (lambda J, e, b, N, lam: dls_step(J, e, lam),
                N_("the bias term is missing: that is the plain DLS step")),
    "sign": (lambda J, e, b, N, lam: dls_step(J, e, lam) - N @ b,
             N_("the bias has the wrong sign: b = k (q_c - q) pulls towards the centre, k (q - q_c) pushes to the limits")),
    "lambda": (lambda J, e, b, N, lam: J.T @ np.linalg.solve(J @ J.T + lam * np.eye(J.shape[0]), e) + N @ b,
               N_("the DLS step adds λ I instead of λ² I to J Jᵀ")),
    "pinv": (lambda J, e, b, N, lam: np.linalg.pinv(J) @ e + N @ b,
             N_("the task step is the undamped J⁺ e; the chapter's step is damped, Jᵀ (J Jᵀ + λ² I)⁻¹ e")),
}


def _step_slip(my_step: Callable, cases) -> str | None:
    """The slip of :data:`STEP_SLIPS` that ``my_step`` matches on the first cases, if any."""
    for name, (slip, text) in STEP_SLIPS.items():
        try:
            if all(np.allclose(np.asarray(my_step(J, e, q, lo, up), float),
                               slip(J, e, joint_centring_bias(q, lo, up), nullspace_projector(J), IK_DAMPING),
                               rtol=0, atol=1e-9) for J, e, q, lo, up, _ in cases[:5]):
                return text
        except Exception:  # noqa: BLE001 (the reader's code: its errors are reported by compare_with)
            return None
    return None


def _projector_slip(my_projector: Callable, cases) -> str | None:
    slips = {"J^T": (lambda J: np.eye(J.shape[1]) - J.T @ J, N_("you used Jᵀ where the pseudo-inverse J⁺ belongs")),
             "row space": (lambda J: np.linalg.pinv(J) @ J, N_("that is J⁺J, the projector onto the row space (the "
                                                                "motions that move the tool); N is I minus it"))}
    for slip, text in slips.values():
        try:
            if all(np.allclose(np.asarray(my_projector(c[0]), float), slip(c[0]), rtol=0, atol=1e-9) for c in cases[:5]):
                return text
        except Exception:  # noqa: BLE001
            return None
    return None


def compare_nullspace(my_projector: Callable, my_step: Callable, count: int = 60) -> Feedback:
    """Compare the reader's ``my_projector(J)`` with N = I - J⁺J and ``my_step(J, e, q, lower, upper)``
    with Δq = Δq_DLS + N b (k = 0.05, λ = 0.02), on ``count`` configurations of each arm, to 1e-12.

    Where a version differs, the feedback shows the first cases and, when the answer matches a usual
    slip (the bias outside the projector, Jᵀ for J⁺, ...), says which.
    """
    callable_("my_projector", my_projector)
    callable_("my_step", my_step)
    cases = nullspace_cases(count)
    describe = lambda args: tr("{model} at q = ({q}) deg", model=args[-1].split(" at q = ")[0],  # noqa: E731
                               q=", ".join(f"{v:.1f}" for v in np.degrees(args[2])))
    proj = compare_with(lambda J, *rest: my_projector(J), lambda J, *rest: nullspace_projector(J), cases,
                        "N = I - J⁺J", describe, shown=1)
    step = compare_with(lambda J, e, q, lo, up, _label: my_step(J, e, q, lo, up), lambda *args: _library_step(*args[:5]),
                        cases, tr("the step Δq = Δq_DLS + N b (rad)"), describe, shown=2)
    lines = ["  N = I - J⁺J:"] + proj.lines
    if not proj.all_correct and (slip := _projector_slip(my_projector, cases)):
        lines.append("  " + tr("It matches a usual slip: {slip}.", slip=tr(slip)))
    lines += ["  " + tr("the projected bias step:")] + step.lines
    if not step.all_correct and (slip := _step_slip(my_step, cases)):
        lines.append("  " + tr("It matches a usual slip: {slip}.", slip=tr(slip)))
    return Feedback(lines, proj.all_correct and step.all_correct)

