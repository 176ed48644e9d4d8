"""Singularities: where the Jacobian loses a direction, and what pinv and DLS do there.

Write the Jacobian's singular value decomposition as J = U Σ Vᵀ = Σ_i σ_i u_i v_iᵀ
(σ_1 ≥ σ_2 ≥ ... ≥ 0). The left singular vectors u_i are tool-motion directions, the right
ones v_i joint-motion combinations, and σ_i says how much tool motion (m, or rad for the
rotational rows) one radian of the combination v_i produces. A **singularity** is a
configuration where some σ_i is 0: the direction u_i cannot be produced at all, and near it
producing u_i takes joint motion of order 1/σ_i.

Two ways to turn a wanted tool step Δx into a joint step Δq:

    pseudo-inverse      Δq = J⁺ Δx           = Σ_i (1/σ_i)            v_i u_iᵀ Δx
    damped least sq.    Δq = Jᵀ(JJᵀ+λ²I)⁻¹Δx = Σ_i σ_i/(σ_i² + λ²)   v_i u_iᵀ Δx

The pseudo-inverse gain 1/σ grows without bound as σ → 0 (and is replaced by 0 below the
``rcond`` cut-off); the damped gain σ/(σ²+λ²) is at most 1/(2λ), reached at σ = λ.

**Which singular value is "σ_min" for a planar arm?** ``mj_jacSite`` returns a 3-row
position Jacobian. For an arm whose hinges all turn about world +Y the tip can only move in
the XZ plane, so the y-row is zero *by construction* and the third singular value is
identically 0 in every configuration; it says nothing about singularity. The question
"how close to singular is this arm?" is about the 2x3 XZ Jacobian, whose smallest
singular value is σ_2 of the 3x3 one (the chapter's code prints ``sv[1]`` for this reason).
:func:`armbook.jacobian.task_rows` drops the structurally zero row by naming the motion plane
(which :func:`armbook.jacobian.motion_plane` reads from the model's joint axes), and
:func:`sigma_min` refuses a Jacobian with an exactly zero row unless told what to do with it.

Units: position rows in m per rad (hinges), rotation rows in rad per rad; Δx in m (and rad
for a 6-D twist), Δq in rad, λ in the units of σ (m/rad for a position Jacobian).
"""

from __future__ import annotations

import math

import mujoco
import numpy as np

from armbook._checks import finite_number, finite_matrix, finite_vector, float_array
from armbook.errors import InputTypeError, InputValueError
from armbook.jacobian import site_jacobian, task_rows
from armbook.joints import path_joints
from armbook.so3 import skew

#: The pseudo-inverse's cut-off: σ_i <= rcond · σ_max counts as 0. numpy's own default for
#: np.linalg.pinv, so that the chapter shows pinv as a reader meets it.
PINV_RCOND = 1e-15


# --- input checks -------------------------------------------------------------------------


def _damping(lam) -> float:
    """λ (lam) as a float: finite, > 0, and with λ² neither underflowing to 0 nor overflowing."""
    lam = finite_number("lam", lam, "the damping λ")
    if not 1e-150 <= lam <= 1e150:
        raise InputValueError(f"lam (the damping λ) must be a number > 0 in [1e-150, 1e150], so that λ² is finite "
                              f"and > 0; got {lam}")
    return lam


def _singular_values_given(sigma) -> np.ndarray:
    sigma = float_array("sigma", sigma)
    if np.any(sigma < 0) or not np.all(np.isfinite(sigma)):
        raise InputValueError(f"sigma (singular values) must be finite and >= 0, got {sigma}")
    return sigma


def _step_sizes(dx_norm, sigma: np.ndarray):
    """|Δx| (m): one number, or one per singular value in ``sigma``."""
    dx_norm = float_array("dx_norm", dx_norm)
    if not np.all(np.isfinite(dx_norm)):
        raise InputValueError(f"dx_norm (|Δx|, m) must be finite, got {dx_norm}")
    if dx_norm.ndim == 0:
        return abs(float(dx_norm))
    if dx_norm.shape != sigma.shape:
        raise InputValueError(f"dx_norm must be one number or one per singular value {sigma.shape}, got {dx_norm.shape}")
    return np.abs(dx_norm)


def check_rcond(rcond) -> float:
    """``rcond`` as a float, or an error unless it is a relative cut-off in [0, 1) (a fraction of σ_max)."""
    try:
        rcond = float(rcond)
    except (TypeError, ValueError):
        raise InputTypeError(f"rcond must be a number, got {rcond!r}") from None
    if not math.isfinite(rcond) or not 0 <= rcond < 1:
        raise InputValueError(f"rcond must be a relative cut-off in [0, 1), got {rcond}")
    return rcond


# --- singular values -------------------------------------------------------------------------


def _rows(J, plane: str | None) -> np.ndarray:
    J = finite_matrix("J", J)
    return task_rows(J, plane) if plane is not None else J


def singular_values(J, plane: str | None = None) -> np.ndarray:
    """σ_1 ≥ σ_2 ≥ ... of J (or of its ``plane`` rows), min(rows, cols) of them.

    σ_i = ‖J v_i‖: the tool speed (m/s per rad/s for position rows) along u_i when the
    joints move along v_i at unit speed. Uses ``np.linalg.svd(..., compute_uv=False)``.
    """
    return np.linalg.svd(_rows(J, plane), compute_uv=False)


def sigma_min(J, plane: str | None = None, *, allow_zero_rows: bool = False) -> float:
    """The smallest singular value of J, or of its ``plane`` rows for a planar arm (same units as J).

    For a planar arm pass ``plane="xz"``: the answer is then σ_2 of the 3x3 position
    Jacobian, the one that goes to 0 at a singularity. Without a plane, a J with a row that
    is exactly zero raises ValueError, because its smallest singular value is 0 in every
    configuration and would report a singularity that is not there; pass
    ``allow_zero_rows=True`` if that is really what you want.
    """
    J = _rows(J, plane)
    zero = [k for k in range(J.shape[0]) if not np.any(J[k])]
    if plane is None and zero and not allow_zero_rows and J.shape[0] <= J.shape[1]:
        raise InputValueError(
            f"row(s) {zero} of J are exactly zero, so its smallest singular value is 0 by construction. "
            "For a planar arm pass plane='xz' (see motion_plane); pass allow_zero_rows=True to get that 0 anyway")
    return float(singular_values(J)[-1])


def lost_direction(J, plane: str | None = None) -> tuple[float, np.ndarray, np.ndarray]:
    """(σ_min, u_min, v_min): the weakest tool direction and the joint combination behind it.

    J v_min = σ_min u_min. At a singularity (σ_min = 0) the tool cannot move along u_min
    (a unit vector in task space: [v; ω] for a 6-row Jacobian with position rows first),
    and v_min (unit, rad) is a joint motion that does not move the tool at all. (With more
    joints than task rows the null space holds further such motions, Vt[m:], at every pose;
    v_min is the one that pairs with σ_min.) The signs
    of both vectors are arbitrary; they are flipped together so that the largest entry of
    u_min is positive.
    """
    J = _rows(J, plane)
    U, s, Vt = np.linalg.svd(J)
    k = min(J.shape) - 1
    u, v = U[:, k].copy(), Vt[k].copy()
    if u[np.argmax(np.abs(u))] < 0:
        u, v = -u, -v
    return float(s[k]), u, v


# --- the two steps ------------------------------------------------------------------------------


def pinv_step(J, dx, rcond: float = PINV_RCOND) -> np.ndarray:
    """Δq = J⁺ Δx with ``np.linalg.pinv`` (rad for Δx in m and J in m/rad).

    J⁺ = Σ_i (1/σ_i) v_i u_iᵀ over the σ_i > rcond · σ_max; smaller singular values are
    treated as exactly 0 and their directions get no joint motion at all.
    """
    J = finite_matrix("J", J)
    dx = finite_vector("dx", dx, J.shape[0], f"J's {J.shape[0]} rows")
    return np.linalg.pinv(J, rcond=check_rcond(rcond)) @ dx


def dls_step(J, dx, lam: float) -> np.ndarray:
    """Damped least squares: Δq = Jᵀ (J Jᵀ + λ² I)⁻¹ Δx, by a linear solve (no explicit inverse).

    Δq minimises ‖J Δq - Δx‖² + λ² ‖Δq‖². J Jᵀ + λ² I is symmetric positive definite for any
    λ > 0, so the step exists and is finite everywhere, also at an exact singularity and for
    J = 0 (then Δq = 0). If λ² is below the floating-point resolution of J Jᵀ the solve can
    meet an exactly zero pivot; the same step is then computed from the SVD,
    Δq = Σ_i σ_i/(σ_i² + λ²) v_i u_iᵀ Δx, which needs only σ_i² + λ² > 0.
    """
    J = finite_matrix("J", J)
    return _dls_step(J, finite_vector("dx", dx, J.shape[0], f"J's {J.shape[0]} rows"), _damping(lam))


def _dls_step(J: np.ndarray, dx: np.ndarray, lam: float) -> np.ndarray:
    """:func:`dls_step` without the input checks, for a solver whose J, Δx and λ (> 0) are its
    own, already-valid float arrays (it is called once per iteration, and the checks cost more
    than the linear solve)."""
    try:
        y = np.linalg.solve(J @ J.T + lam**2 * np.eye(J.shape[0]), dx)
        dq = J.T @ y
    except np.linalg.LinAlgError:
        dq = None
    if dq is None or not np.all(np.isfinite(dq)):
        dq = _dls_step_svd(J, dx, lam)
    return dq


def _dls_step_svd(J: np.ndarray, dx: np.ndarray, lam: float) -> np.ndarray:
    """Δq = Σ_i σ_i/(σ_i² + λ²) v_i u_iᵀ Δx: the same step from the SVD, which needs only σ_i² + λ² > 0."""
    U, s, Vt = np.linalg.svd(J, full_matrices=False)
    return Vt.T @ (s / (s**2 + lam**2) * (U.T @ dx))


def dls_step_fast(J: np.ndarray, dx: np.ndarray, lam: float) -> np.ndarray:
    """The DLS step of :func:`dls_step` for a solver's inner loop: no checks, and J Jᵀ + λ² I
    factored by MuJoCo's Cholesky routines (``mju_cholFactor``/``mju_cholSolve``), about 2.5x
    faster than ``np.linalg.solve`` for these small matrices; the SVD form where the factor fails.
    J, Δx: the solver's own valid float arrays; λ > 0. Agrees with :func:`dls_step` to round-off.
    """
    m = J.shape[0]
    A = J @ J.T
    A.flat[:: m + 1] += lam * lam
    if mujoco.mju_cholFactor(A, 0.0) < m:  # not positive definite in floating point (λ² lost in J Jᵀ)
        return _dls_step_svd(J, dx, lam)
    y = np.empty(m)
    mujoco.mju_cholSolve(y, A, np.ascontiguousarray(dx, dtype=float))
    return J.T @ y


# --- the analytic curves -----------------------------------------------------------------------


def pinv_gain(sigma, dx_norm: float = 1.0):
    """‖Δq‖ = |Δx| / σ (rad): the pinv step for a Δx of size ``dx_norm`` along one direction u_i.

    Infinite at σ = 0 (the formula; np.linalg.pinv itself cuts that direction to 0).
    """
    sigma = _singular_values_given(sigma)
    dx_norm = _step_sizes(dx_norm, sigma)
    with np.errstate(divide="ignore"):
        return dx_norm / sigma


def dls_gain(sigma, lam: float, dx_norm: float = 1.0):
    """‖Δq‖ = σ |Δx| / (σ² + λ²) (rad): the DLS step for a Δx of size ``dx_norm`` along u_i.

    ≈ |Δx|/σ (like pinv) for σ ≫ λ, ≈ σ|Δx|/λ² → 0 for σ ≪ λ, at most |Δx|/(2λ) at σ = λ.
    """
    sigma = _singular_values_given(sigma)
    lam, dx_norm = _damping(lam), _step_sizes(dx_norm, sigma)
    huge = sigma > 1e150  # σ² would overflow: there σ/(σ² + λ²) = 1/σ to the last digit
    with np.errstate(over="ignore"):
        return np.where(huge, dx_norm / np.where(huge, sigma, 1.0), sigma * dx_norm / (sigma**2 + lam**2))


def dls_gain_max(lam: float, dx_norm: float = 1.0) -> tuple[float, float]:
    """(σ*, ‖Δq‖_max) = (λ, |Δx| / (2λ)): where the DLS gain peaks, and its peak value.

    d/dσ [σ/(σ²+λ²)] = (λ² - σ²)/(σ²+λ²)² = 0 at σ = λ, giving λ/(2λ²) = 1/(2λ).
    """
    lam = _damping(lam)
    return lam, abs(finite_number("dx_norm", dx_norm, "m")) / (2 * lam)


def step_norms(J, dx, lam: float, rcond: float = PINV_RCOND) -> tuple[float, float]:
    """(‖Δq_pinv‖, ‖Δq_DLS‖) from the SVD: sqrt(Σ_i (g(σ_i) u_i·Δx)²) with g the two gains.

    Summing over every direction (not only the weakest) makes this exact; it is the check
    that the measured steps and the analytic gains are one and the same thing.
    """
    J = finite_matrix("J", J)
    dx = finite_vector("dx", dx, J.shape[0], f"J's {J.shape[0]} rows")
    U, s, _ = np.linalg.svd(J, full_matrices=False)
    c = U.T @ dx
    keep = s > check_rcond(rcond) * s[0] if s[0] > 0 else np.zeros_like(s, bool)
    g_pinv = np.where(keep, 1.0 / np.where(keep, s, 1.0), 0.0)
    return float(np.linalg.norm(g_pinv * c)), float(np.linalg.norm(dls_gain(s, lam) * c))


# --- the 6-axis arm: position and orientation in one matrix --------------------------------------


def twist_jacobian(model: mujoco.MjModel, data: mujoco.MjData, site: str = "end_effector",
                   joints: list[str] | None = None) -> np.ndarray:
    """The 6 x n Jacobian [J_pos; J_rot] of ``site`` (rows: v in m/rad, then ω in rad/rad).

    ``joints``: default the chain of joints from the world to the site. Recomputes the kinematics from ``data.qpos`` first. Mixing metres and radians in one
    matrix makes the singular values depend on the unit of length (and on which point is
    the TCP); whether a singular value is 0 does not.
    """
    chain = path_joints(model, site) if joints is None else list(joints)
    J_pos, J_rot = site_jacobian(model, data, site, chain)
    return np.vstack([J_pos, J_rot])


def shift_reference(J6, r) -> np.ndarray:
    """The 6 x n twist Jacobian of another point of the same body, r = p_new - p_old (m).

    A rigid body's velocity at p_new is v_new = v_old + ω × r, so J_pos_new = J_pos - [r]x J_rot
    and J_rot is unchanged. The rank (and so whether the pose is singular) does not depend on
    the point; the singular values and vectors do.
    """
    J6 = finite_matrix("J6", J6)
    if J6.shape[0] != 6:
        raise InputValueError(f"J6 must have 6 rows [J_pos; J_rot], got shape {J6.shape}")
    r = finite_vector("r", r, 3)
    return np.vstack([J6[:3] - skew(r) @ J6[3:], J6[3:]])


# --- switching to DLS by σ_min, and damping that adapts to σ_min ---------------------------------


def _threshold(threshold) -> float:
    threshold = finite_number("threshold", threshold, "σ₀, the units of σ")
    if threshold <= 0:
        raise InputValueError(f"threshold (σ₀, where damping starts) must be a number > 0, got {threshold}")
    return threshold


def _damping_cap(lam_max) -> float:
    lam_max = finite_number("lam_max", lam_max, "λ_max, the damping at σ_min = 0")
    if not 1e-150 <= lam_max <= 1e150:
        raise InputValueError(f"lam_max (λ_max) must be a number > 0 in [1e-150, 1e150], got {lam_max}")
    return lam_max


def adaptive_damping(sigma_min, threshold: float, lam_max: float) -> float:
    """λ from σ_min: λ² = λ_max² (1 - (σ_min/σ₀)²) for σ_min < σ₀, and λ = 0 for σ_min >= σ₀.

    σ₀ = ``threshold`` is the size of the singular region and λ_max the damping at the
    singularity itself, both in the units of σ (m/rad for a position Jacobian). Returns λ, not
    λ². Away from the singularity there is no damping (the exact pinv step); inside the region
    λ rises smoothly from 0 at σ_min = σ₀ to λ_max at σ_min = 0. This is the σ_min form of the
    rule of Nakamura and Hanafusa (1986) used by Chiaverini, Siciliano and Egeland (1994).
    """
    sigma = finite_number("sigma_min", sigma_min, "the smallest singular value")
    if sigma < 0:
        raise InputValueError(f"sigma_min (a singular value) must be >= 0, got {sigma}")
    threshold, lam_max = _threshold(threshold), _damping_cap(lam_max)
    if sigma >= threshold:
        return 0.0
    return lam_max * math.sqrt(1.0 - (sigma / threshold) ** 2)


def adaptive_dls_step(J, dx, threshold: float, lam_max: float) -> np.ndarray:
    """Δq = Jᵀ (J Jᵀ + λ² I)⁻¹ Δx with λ = :func:`adaptive_damping` (σ_min(J), σ₀, λ_max) (rad).

    Where λ = 0 (σ_min >= σ₀ > 0, so J has full row rank) this is the pseudo-inverse step.
    σ_min is the smallest singular value of the J given: for a planar arm pass its in-plane rows
    (:func:`armbook.jacobian.task_rows`), or the structurally zero row keeps λ at λ_max everywhere.
    """
    J = finite_matrix("J", J)
    dx = finite_vector("dx", dx, J.shape[0], f"J's {J.shape[0]} rows")
    threshold, lam_max = _threshold(threshold), _damping_cap(lam_max)
    lam = adaptive_damping(float(singular_values(J)[-1]), threshold, lam_max)
    return pinv_step(J, dx) if lam == 0.0 else _dls_step(J, dx, lam)


def switched_step(J, dx, threshold: float, lam: float) -> np.ndarray:
    """The pinv step while σ_min(J) >= σ₀ (``threshold``), the DLS step with a fixed λ below it (rad).

    The simplest switch, and a jerky one: at σ_min = σ₀ the gain along the weakest direction
    jumps from 1/σ₀ (pinv) to σ₀/(σ₀² + λ²) (DLS), half of it when σ₀ = λ.
    """
    J = finite_matrix("J", J)
    dx = finite_vector("dx", dx, J.shape[0], f"J's {J.shape[0]} rows")
    threshold, lam = _threshold(threshold), _damping(lam)
    return pinv_step(J, dx) if singular_values(J)[-1] >= threshold else _dls_step(J, dx, lam)
