"""Chapter 7 (singularities): exercises 7.1-7.4 and the check of the reader's pinv and DLS steps.

7.1 (exercise 4 of the source chapter): σ_min, the pinv step and the DLS step near the stretched pose.
7.2: the smallest λ that caps every DLS step at a given joint step.
7.3: the adaptive damping rule at one pose: λ and the step it gives.
7.4: which of five arm6 poses are singular, and of which kind.
:func:`compare_steps`: the reader's ``pinv`` and ``dls`` steps against the library's, on 140 cases.
"""

from __future__ import annotations

import math

import numpy as np

from armbook._checks import callable_, finite_number, finite_vector
from armbook.arm import ArmState
from armbook.errors import InputTypeError, InputValueError
from armbook.exercises import Feedback, compare_with, is_close, mark
from armbook.language import N_, tr
from armbook.models import load
from armbook.singularity import adaptive_damping, adaptive_dls_step, dls_step, pinv_step, sigma_min, singular_values
from armbook.so3 import wrap_angle
from armbook.studies.ch07_singularities import (ADAPTIVE_THRESHOLD, SWEEP_DX, SWEEP_LAMBDA, arm6_sigma,
                                                arm_plane_geometry, near_straight_q, planar_jacobian)

#: Exercise 7.1: the 3-link arm at q = (ε, -ε, ε/2) with ε = 0.005 rad, asked for Δx = 1 cm along +Z.
EXERCISE_7_1 = {"eps": 0.005, "dx": SWEEP_DX, "lam": SWEEP_LAMBDA, "rtol": 0.01}
#: Exercise 7.2: tool steps of 5 mm; no joint step may exceed 2° however close to singular the arm is.
EXERCISE_7_2 = {"dx": 0.005, "cap_deg": 2.0, "rtol": 0.01}
#: Exercise 7.3: adaptive damping (σ₀ = 0.04, λ_max = 0.02 m/rad) at ε = 0.2 rad, Δx = 1 cm along +Z.
EXERCISE_7_3 = {"eps": 0.2, "dx": SWEEP_DX, "threshold": ADAPTIVE_THRESHOLD, "lam_max": SWEEP_LAMBDA, "rtol": 0.01}
KINDS = ("boundary", "wrist", "shoulder", "none")


def _number(name: str, value) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float, np.floating, np.integer)):
        raise InputTypeError(f"{name} must be a number, got {value!r}")
    return finite_number(name, value)


def _verdict(lines: list[str], name: str, value: float, truth: float, unit: str, rtol: float,
             hints: list[tuple[float, str]]) -> bool:
    """Append a right/WRONG line for one number; a WRONG line names the first hint whose value it matches."""
    if is_close(value, truth, rtol):
        lines.append(mark(True, tr("{name} = {value:.4g} {unit} (reference {truth:.4g} {unit})",
                                   name=name, value=value, unit=unit, truth=truth)))
        return True
    why = next((text for target, text in hints if (target == 0 and abs(value) < 1e-9) or
                (target != 0 and is_close(value, target, rtol))), None)
    values = dict(name=name, value=value, unit=unit, truth=truth, rtol=rtol, why=why)
    lines.append(mark(False, tr("{name} = {value:.4g} {unit}, expected {truth:.4g} {unit} within {rtol:.0%}; {why}",
                                **values) if why else
                      tr("{name} = {value:.4g} {unit}, expected {truth:.4g} {unit} within {rtol:.0%}", **values)))
    return False


# --- 7.1 ----------------------------------------------------------------------------------------------------


def exercise_7_1_answers() -> dict[str, float]:
    """The reference answers to exercise 7.1 and the values of typical mistakes.

    Keys: sigma_min (m/rad), dq_pinv and dq_dls (rad); sigma_3 (the zero third singular value),
    sigma_1, dls_lambda_not_squared (J Jᵀ + λ I), and the two steps in degrees.
    """
    arm = ArmState.load("planar_3link", "tip")
    arm.update(near_straight_q(EXERCISE_7_1["eps"]))
    J_pos, _ = arm.site_jacobian()
    dx, lam = np.array(EXERCISE_7_1["dx"]), EXERCISE_7_1["lam"]
    sv = singular_values(J_pos)
    wrong_dls = J_pos.T @ np.linalg.solve(J_pos @ J_pos.T + lam * np.eye(3), dx)
    answers = {"sigma_min": sigma_min(J_pos, "xz"), "dq_pinv": float(np.linalg.norm(pinv_step(J_pos, dx))),
               "dq_dls": float(np.linalg.norm(dls_step(J_pos, dx, lam))), "sigma_3": float(sv[-1]),
               "sigma_1": float(sv[0]), "dls_lambda_not_squared": float(np.linalg.norm(wrong_dls))}
    answers["dq_pinv_deg"] = math.degrees(answers["dq_pinv"])
    answers["dq_dls_deg"] = math.degrees(answers["dq_dls"])
    return answers


def check_exercise_7_1(sigma_min: float, dq_pinv: float, dq_dls: float) -> Feedback:
    """Check the three numbers of exercise 7.1 (relative tolerance 1 %), and name common mistakes.

    ``sigma_min`` in m/rad (smallest singular value of the XZ Jacobian), ``dq_pinv`` and
    ``dq_dls`` = ‖Δq‖ in rad for the pseudo-inverse and for DLS with λ = 0.02.
    """
    given = {k: _number(k, v) for k, v in (("sigma_min", sigma_min), ("dq_pinv", dq_pinv), ("dq_dls", dq_dls))}
    ref, rtol, lines = exercise_7_1_answers(), EXERCISE_7_1["rtol"], []
    ok = _verdict(lines, "sigma_min", given["sigma_min"], ref["sigma_min"], "m/rad", rtol, [
        (0, tr("that is σ_3 of the 3x3 J_pos, which is 0 in every pose because the y-row is zero by construction; "
               "take the smallest singular value of the XZ rows (σ_2 of the 3x3)")),
        (ref["sigma_1"], tr("that is the largest singular value σ_1, not the smallest"))])
    ok &= _verdict(lines, "dq_pinv", given["dq_pinv"], ref["dq_pinv"], "rad", rtol, [
        (ref["dq_pinv_deg"], tr("that is the right step in degrees; the question asks for radians")),
        (ref["dq_dls"], tr("that is the DLS step; pinv has no damping")),
        (0, tr("np.linalg.pinv returns 0 only when σ falls below its rcond cut-off: at ε = 0.005 it does not"))])
    ok &= _verdict(lines, "dq_dls", given["dq_dls"], ref["dq_dls"], "rad", rtol, [
        (ref["dls_lambda_not_squared"], tr("you added λ·I instead of λ²·I to J Jᵀ")),
        (ref["dq_pinv"], tr("that is the undamped (pinv) step: the + λ² I term is missing")),
        (ref["dq_dls_deg"], tr("that is the right step in degrees; the question asks for radians"))])
    return Feedback(lines, ok)


# --- 7.2 ----------------------------------------------------------------------------------------------------


def check_exercise_7_2(lam: float) -> Feedback:
    """Check the smallest damping λ (m/rad) for which no DLS step exceeds 2° for a 5 mm tool step.

    The DLS gain σ/(σ² + λ²) peaks at σ = λ with 1/(2λ), so λ = |Δx| / (2 Δq_max), Δq_max in rad.
    """
    lam = _number("lam", lam)
    dx, cap_deg, rtol = EXERCISE_7_2["dx"], EXERCISE_7_2["cap_deg"], EXERCISE_7_2["rtol"]
    cap = math.radians(cap_deg)
    truth = dx / (2 * cap)
    lines = ["  " + tr("the DLS step peaks at σ = λ with |Δx|/(2λ); it must be at most {cap_deg:g}° = {cap:.5f} rad",
                       cap_deg=cap_deg, cap=cap)]
    if _verdict(lines, "lam", lam, truth, "m/rad", rtol, [
            (dx / (2 * cap_deg), tr("that uses the cap in degrees ({cap_deg:g}); the gain σ/(σ²+λ²) gives radians",
                                    cap_deg=cap_deg)),
            (dx / cap, tr("the factor 2 is missing: the peak of σ/(σ²+λ²) is 1/(2λ), so that λ caps at half the limit")),
            (truth**2, tr("that is λ², not λ")),
            (math.sqrt(dx / (2 * cap)), tr("the peak step is |Δx|/(2λ), not |Δx|/(2λ²)")),
            (2 * cap / dx, tr("that is 1/λ: the formula is upside down"))]):
        return Feedback(lines, True)
    if lam > 0:
        peak = dx / (2 * lam)
        values = dict(peak=peak, peak_deg=math.degrees(peak))
        lines.append("  " + (tr("with your λ the largest step is |Δx|/(2λ) = {peak:.4g} rad = {peak_deg:.3g}°, "
                                "above the cap: too little damping", **values) if peak > cap else
                             tr("with your λ the largest step is |Δx|/(2λ) = {peak:.4g} rad = {peak_deg:.3g}°, "
                                "below the cap, which is safe, but more damping than needed: the question asks for "
                                "the smallest λ", **values)))
    else:
        lines.append("  " + tr("λ must be > 0: without damping there is no cap at all"))
    return Feedback(lines, False)


# --- 7.3 ----------------------------------------------------------------------------------------------------


def exercise_7_3_answers() -> dict[str, float]:
    """σ_min (m/rad), the adaptive λ (m/rad) and ‖Δq‖ (rad) for exercise 7.3, and the values of typical slips."""
    ex = EXERCISE_7_3
    model, data = load("planar_3link")
    J, _ = planar_jacobian(model, data, near_straight_q(ex["eps"]))
    dx = np.array(ex["dx"])[[0, 2]]
    s, s0, lam_max = float(singular_values(J)[-1]), ex["threshold"], ex["lam_max"]
    lam = adaptive_damping(s, s0, lam_max)
    norm = lambda v: float(np.linalg.norm(v))  # noqa: E731
    return {"sigma_min": s, "lam": lam, "dq": norm(adaptive_dls_step(J, dx, s0, lam_max)),
            "lam_squared": lam**2, "lam_no_sqrt": lam_max * (1 - (s / s0) ** 2), "lam_not_squared_ratio":
            lam_max * math.sqrt(1 - s / s0), "lam_max": lam_max, "dq_fixed": norm(dls_step(J, dx, lam_max)),
            "dq_pinv": norm(pinv_step(J, dx)), "dq_deg": math.degrees(norm(adaptive_dls_step(J, dx, s0, lam_max)))}


def check_exercise_7_3(lam: float, dq: float) -> Feedback:
    """Check λ (m/rad) from the adaptive rule and the size ‖Δq‖ (rad) of the step it gives (1 %)."""
    lam, dq = _number("lam", lam), _number("dq", dq)
    ref, rtol = exercise_7_3_answers(), EXERCISE_7_3["rtol"]
    lines = ["  " + tr("at ε = {eps:g} rad the in-plane σ_min is {sigma_min:.5f} m/rad, below σ₀ = {threshold:g} m/rad",
                       eps=EXERCISE_7_3["eps"], sigma_min=ref["sigma_min"], threshold=EXERCISE_7_3["threshold"])]
    ok = _verdict(lines, "lam", lam, ref["lam"], "m/rad", rtol, [
        (ref["lam_squared"], tr("that is λ²: the rule gives λ², take the square root")),
        (ref["lam_no_sqrt"], tr("that is λ_max (1 - (σ/σ₀)²): the rule is for λ², so λ = λ_max sqrt(1 - (σ/σ₀)²)")),
        (ref["lam_not_squared_ratio"], tr("the ratio σ_min/σ₀ is squared in the rule")),
        (ref["lam_max"], tr("that is λ_max, the damping at σ_min = 0 (or σ_3 = 0 of the 3x3 J_pos was used as σ_min)")),
        (0, tr("λ = 0 only for σ_min >= σ₀; here σ_min is below σ₀"))])
    consistent = lam > 0 and not ok and is_close(dq, _dls_norm(lam), rtol)
    ok &= _verdict(lines, "dq", dq, ref["dq"], "rad", rtol, [
        (ref["dq_deg"], tr("that is the right step in degrees; the question asks for radians")),
        (ref["dq_fixed"], tr("that is the DLS step with the fixed λ_max, not with the adaptive λ")),
        (ref["dq_pinv"], tr("that is the pinv step (λ = 0)"))])
    if consistent:
        lines.append("  " + tr("your ‖Δq‖ is the DLS step for your λ: fix λ and the step follows"))
    return Feedback(lines, ok)


def _dls_norm(lam: float) -> float:
    """‖Δq_DLS‖ (rad) at the pose of exercise 7.3 for a given λ > 0."""
    model, data = load("planar_3link")
    J, _ = planar_jacobian(model, data, near_straight_q(EXERCISE_7_3["eps"]))
    return float(np.linalg.norm(dls_step(J, np.array(EXERCISE_7_3["dx"])[[0, 2]], lam)))


# --- 7.4 ----------------------------------------------------------------------------------------------------


def exercise_7_4_poses() -> list[tuple[np.ndarray, str]]:
    """The five arm6 poses of exercise 7.4 (rad) with their kinds, computed from the arm's geometry."""
    g = arm_plane_geometry(load("arm6")[0])
    return [(np.array([0.0, -0.5, 0.0, 0.3, 0.9, 0.0]), "none"),
            (np.array([1.0, 0.6, g.j3_on_j1_axis(0.6), 0.3, 0.8, 0.2]), "shoulder"),
            (np.array([0.3, -0.2, 1.0, 1.0, 0.0, -0.5]), "wrist"),
            (np.array([-0.7, -0.8, g.j3_outstretched, 0.5, -0.9, 0.0]), "boundary"),
            (np.array([0.8, 0.4, 1.1, 0.0, 0.7, 0.0]), "none")]


def pose_facts(q) -> dict[str, float]:
    """σ_min of the 6x6 twist Jacobian, |sin J5|, the wrist centre's distance from the J1 axis (m) and
    |J3 - J3_outstretched| (rad) for arm6 at q: the four numbers that tell the kinds apart."""
    model, data = load("arm6")
    q = finite_vector("q", q, 6)
    sigma = arm6_sigma(model, data, q)
    axis, anchor = data.xaxis[model.joint("j1").id], data.xanchor[model.joint("j1").id]
    wc = data.xpos[model.body("link4").id]
    g = arm_plane_geometry(model)
    return {"sigma_min": float(sigma[-1]), "sin_j5": abs(math.sin(q[4])),
            "wc_off_axis": float(np.linalg.norm(np.cross(wc - anchor, axis))),
            "j3_from_outstretched": abs(wrap_angle(q[2] - g.j3_outstretched))}


WHY = {"boundary": N_("J3 = {j3:.2f}° puts the forearm in line with the upper arm (outstretched)"),
       "wrist": N_("J5 = 0, so the J4 and J6 axes coincide"),
       "shoulder": N_("the wrist centre is on the J1 axis ({off:.1e} m from it)"),
       "none": N_("σ_min = {s:.3f} is not small: nothing lines up")}
TRAPS = {("none", "boundary"): N_("J3 = 0 is not outstretched for arm6: its elbow offset puts the forearm in line "
                                  "at J3 = {out:.2f}°"),
         ("none", "wrist"): N_("the wrist singularity is J5 = 0; J4 = 0 or J6 = 0 is an ordinary pose"),
         ("none", "shoulder"): N_("J1 = 0 says nothing; the shoulder singularity is the wrist centre on the J1 axis, "
                                  "here {off:.3f} m from it")}


def check_exercise_7_4(kinds) -> Feedback:
    """Check the kind ("boundary", "wrist", "shoulder" or "none") named for each of the five poses."""
    poses = exercise_7_4_poses()
    if isinstance(kinds, str) or not hasattr(kinds, "__len__") or len(kinds) != len(poses):
        raise InputValueError(f"kinds must be a list of {len(poses)} names, one per pose, got {kinds!r}")
    for k in kinds:
        if k not in KINDS:
            raise InputValueError(f"kinds: each entry must be one of {KINDS}, got {k!r}")
    out = math.degrees(arm_plane_geometry(load("arm6")[0]).j3_outstretched)
    lines, ok = [], True
    for i, ((q, truth), given) in enumerate(zip(poses, kinds), 1):
        f = pose_facts(q)
        facts = dict(j3=math.degrees(q[2]), off=f["wc_off_axis"], s=f["sigma_min"], out=out)
        names = dict(i=i, truth=truth, given=given, sigma=f["sigma_min"])  # kinds as the reader types them
        if given == truth:
            lines.append(mark(True, tr("pose {i} is {truth}: {why}", why=tr(WHY[truth], **facts), **names)))
            continue
        ok = False
        if truth != "none":
            text = tr("pose {i} is {truth}, not {given}; σ_min = {sigma:.1e}: {why}", why=tr(WHY[truth], **facts),
                      **names)
        else:
            text = tr("pose {i} is {truth}, not {given}; σ_min = {sigma:.1e}: not singular; {trap}",
                      trap=tr(TRAPS.get((truth, given), ""), **facts) if (truth, given) in TRAPS else "", **names)
        lines.append(mark(False, text))
    return Feedback(lines, ok)


# --- write it yourself: the pinv and DLS steps --------------------------------------------------------------


def _random_jacobian(rng: np.random.Generator, m: int, n: int, log_ratio: float) -> np.ndarray:
    """J = U diag(σ) Vᵀ with random orthonormal U, V, σ_max in [0.3, 1.5] m/rad and σ_min = σ_max·10^-log_ratio."""
    U = np.linalg.qr(rng.standard_normal((m, m)))[0]
    V = np.linalg.qr(rng.standard_normal((n, m)))[0]
    top = rng.uniform(0.3, 1.5)
    return U @ np.diag(top * np.geomspace(1.0, 10.0 ** -log_ratio, m)) @ V.T


def step_cases(n_random: int = 120, seed: int = 7) -> list[tuple]:
    """(J, Δx, λ, label): random Jacobians of four shapes, σ_min/σ_max from 1 down to 1e-3, and the 3-link
    arm's in-plane Jacobian at 20 poses towards straight (ε from 1 to 1e-3 rad). |Δx| = σ_min/10, so that
    the pinv step is 0.1 rad or less and an absolute tolerance of 1e-12 means 11 significant digits."""
    rng = np.random.default_rng(seed)
    cases = []
    for k in range(n_random):
        m, n = ((2, 3), (3, 3), (3, 6), (6, 6))[k % 4]
        J = _random_jacobian(rng, m, n, rng.uniform(0.0, 3.0))
        s = np.linalg.svd(J, compute_uv=False)
        u = rng.standard_normal(m)
        cases.append((J, 0.1 * s[-1] * u / np.linalg.norm(u), float(rng.choice([0.01, 0.02, 0.05])),
                      tr("random {m}x{n} J, σ from {top:.3g} to {bottom:.2g} m/rad", m=m, n=n, top=s[0], bottom=s[-1])))
    model, data = load("planar_3link")
    for eps in np.geomspace(1.0, 1e-3, 20):
        J, _ = planar_jacobian(model, data, near_straight_q(eps))
        s = float(singular_values(J)[-1])
        cases.append((J, np.array([0.0, 0.1 * s]), SWEEP_LAMBDA,
                      tr("the 3-link arm at ε = {eps:.3g} rad (σ_min = {s:.2g} m/rad)", eps=eps, s=s)))
    return cases


def compare_steps(my_pinv_step, my_dls_step, cases: list[tuple] | None = None) -> Feedback:
    """Compare ``my_pinv_step(J, dx)`` with :func:`pinv_step` and ``my_dls_step(J, dx, lam)`` with
    :func:`dls_step` on :func:`step_cases` (to 1e-12 rad), saying where they first differ."""
    callable_("my_pinv_step", my_pinv_step)
    callable_("my_dls_step", my_dls_step)
    cases = step_cases() if cases is None else cases
    what = lambda c: f"{c[3]}, |Δx| = {np.linalg.norm(c[1]):.2g} m, λ = {c[2]:g}"  # noqa: E731
    pinv = compare_with(lambda J, dx, lam, label: my_pinv_step(J, dx), lambda J, dx, lam, label: pinv_step(J, dx),
                        cases, tr("the pinv step Δq (rad)"), what)
    dls = compare_with(lambda J, dx, lam, label: my_dls_step(J, dx, lam), lambda J, dx, lam, label: dls_step(J, dx, lam),
                       cases, tr("the DLS step Δq (rad)"), what)
    return Feedback(pinv.lines + dls.lines, pinv.all_correct and dls.all_correct)
