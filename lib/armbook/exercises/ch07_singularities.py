"""Exercise 4 (chapter 7, singularities): σ_min, the pinv step and the DLS step near the stretched pose."""

from __future__ import annotations

import math

import numpy as np

from armbook.arm import ArmState
from armbook.errors import InputTypeError, InputValueError
from armbook.exercises import Feedback
from armbook.singularity import dls_step, pinv_step, sigma_min, singular_values
from armbook.studies.ch07_singularities import SWEEP_DX, SWEEP_LAMBDA, near_straight_q

#: Exercise 4: the 3-link arm at q = (ε, -ε, ε/2) with ε = 0.005 rad, asked for Δx = 1 cm along +Z.
EXERCISE_4 = {"eps": 0.005, "dx": SWEEP_DX, "lam": SWEEP_LAMBDA, "rtol": 0.01}


def exercise_4_answers() -> dict[str, float]:
    """The reference answers to exercise 4 (and some common wrong ones, for the checker).

    Keys: sigma_min (m/rad), dq_pinv and dq_dls (rad), and the values a reader gets from
    typical mistakes: sigma_3 (the zero third singular value), dls_lambda_not_squared
    (J Jᵀ + λ I), and the answers in degrees.
    """
    arm = ArmState.load("planar_3link", "tip")
    arm.update(near_straight_q(EXERCISE_4["eps"]))
    J_pos, _ = arm.site_jacobian()
    dx, lam = np.array(EXERCISE_4["dx"]), EXERCISE_4["lam"]
    sv = singular_values(J_pos)
    wrong_dls = J_pos.T @ np.linalg.solve(J_pos @ J_pos.T + lam * np.eye(3), dx)
    answers = {
        "sigma_min": sigma_min(J_pos, "xz"),
        "dq_pinv": float(np.linalg.norm(pinv_step(J_pos, dx))),
        "dq_dls": float(np.linalg.norm(dls_step(J_pos, dx, lam))),
        "sigma_3": float(sv[-1]),
        "sigma_1": float(sv[0]),
        "dls_lambda_not_squared": float(np.linalg.norm(wrong_dls)),
    }
    answers["dq_pinv_deg"] = math.degrees(answers["dq_pinv"])
    answers["dq_dls_deg"] = math.degrees(answers["dq_dls"])
    return answers


def _close(a: float, b: float, rtol: float) -> bool:
    return abs(a - b) <= rtol * abs(b)


def check_exercise_4(sigma_min: float, dq_pinv: float, dq_dls: float) -> Feedback:
    """Check the three numbers of exercise 4 (relative tolerance 1 %), and name common mistakes.

    ``sigma_min`` in m/rad (smallest singular value of the XZ Jacobian), ``dq_pinv`` and
    ``dq_dls`` = ‖Δq‖ in rad for the pseudo-inverse and for DLS with λ = 0.02.
    """
    given = {"sigma_min": sigma_min, "dq_pinv": dq_pinv, "dq_dls": dq_dls}
    for key, value in given.items():
        if isinstance(value, bool) or not isinstance(value, (int, float, np.floating, np.integer)):
            raise InputTypeError(f"{key} must be a number, got {value!r}")
        if not math.isfinite(float(value)):
            raise InputValueError(f"{key} must be a finite number, got {value}")
    ref, rtol = exercise_4_answers(), EXERCISE_4["rtol"]
    lines, ok = [], True

    def verdict(key: str, unit: str, hints: list[tuple[float, str]]) -> None:
        nonlocal ok
        value = float(given[key])
        if _close(value, ref[key], rtol):
            lines.append(f"  right: {key} = {value:.4g} {unit} (reference {ref[key]:.4g} {unit})")
            return
        ok = False
        why = next((text for target, text in hints if (target == 0 and abs(value) < 1e-9) or
                    (target != 0 and _close(value, target, rtol))), None)
        lines.append(f"  WRONG: {key} = {value:.4g} {unit}, expected {ref[key]:.4g} {unit} within {rtol:.0%}"
                     + (f"; {why}" if why else ""))

    verdict("sigma_min", "m/rad", [
        (0, "that is σ_3 of the 3x3 J_pos, which is 0 in every pose because the y-row is zero by construction; "
            "take the smallest singular value of the XZ rows (σ_2 of the 3x3)"),
        (ref["sigma_1"], "that is the largest singular value σ_1, not the smallest"),
    ])
    verdict("dq_pinv", "rad", [
        (ref["dq_pinv_deg"], "that is the right step in degrees; the question asks for radians"),
        (ref["dq_dls"], "that is the DLS step; pinv has no damping"),
        (0, "np.linalg.pinv returns 0 only when σ falls below its rcond cut-off: at ε = 0.005 it does not"),
    ])
    verdict("dq_dls", "rad", [
        (ref["dls_lambda_not_squared"], "you added λ·I instead of λ²·I to J Jᵀ"),
        (ref["dq_pinv"], "that is the undamped (pinv) step: the + λ² I term is missing"),
        (ref["dq_dls_deg"], "that is the right step in degrees; the question asks for radians"),
    ])
    return Feedback(lines, ok)
