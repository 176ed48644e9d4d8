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
:func:`task_rows` drops the structurally zero row by naming the motion plane (which
:func:`motion_plane` reads from the model's joint axes), and :func:`sigma_min` refuses a
Jacobian with an exactly zero row unless told what to do with it.

Units: position rows in m per rad (hinges), rotation rows in rad per rad; Δx in m (and rad
for a 6-D twist), Δq in rad, λ in the units of σ (m/rad for a position Jacobian).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import mujoco
import numpy as np

from armbook.exercises import Feedback
from armbook.frames import skew, wrap_angle
from armbook.jacobian import site_jacobian
from armbook.joints import Joint, check_q, scalar_joints, set_q
from armbook.models import joint_id, load

#: numpy's own default cut-off for np.linalg.pinv: σ_i <= rcond · σ_max counts as 0.
DEFAULT_RCOND = 1e-15

#: Rows kept for each motion plane of a planar arm (x = 0, y = 1, z = 2).
PLANE_ROWS = {"xz": (0, 2), "xy": (0, 1), "yz": (1, 2)}

#: The chapter's sweep on models/planar_3link.xml: q = (ε, -ε, ε/2), Δx along +Z, λ = 0.02.
SWEEP_EPS = (0.3, 0.1, 0.03, 0.01, 0.003, 0.001)
SWEEP_DX = (0.0, 0.0, 0.01)
SWEEP_LAMBDA = 0.02


# --- input checks -------------------------------------------------------------------------


def _jacobian(J, name: str = "J") -> np.ndarray:
    try:
        J = np.asarray(J, dtype=float)
    except (TypeError, ValueError):
        raise TypeError(f"{name} must be a matrix of numbers, got {J!r}") from None
    if J.ndim != 2 or J.shape[0] == 0 or J.shape[1] == 0:
        raise ValueError(f"{name} must be a 2-D matrix (task rows x joints), got shape {J.shape}")
    if not np.all(np.isfinite(J)):
        raise ValueError(f"{name} must be finite; it holds NaN or inf at {np.argwhere(~np.isfinite(J)).tolist()[:3]}")
    return J


def _step(dx, rows: int, name: str = "dx") -> np.ndarray:
    try:
        dx = np.asarray(dx, dtype=float)
    except (TypeError, ValueError):
        raise TypeError(f"{name} must be a vector of numbers, got {dx!r}") from None
    if dx.shape != (rows,):
        raise ValueError(f"{name} must have shape ({rows},) to match J's {rows} rows, got shape {dx.shape}")
    if not np.all(np.isfinite(dx)):
        raise ValueError(f"{name} must be finite, got {dx}")
    return dx


def _damping(lam) -> float:
    try:
        lam = float(lam)
    except (TypeError, ValueError):
        raise TypeError(f"the damping λ must be a number, got {lam!r}") from None
    if not math.isfinite(lam) or lam <= 0:
        raise ValueError(f"the damping λ must be a finite number > 0, got {lam}")
    if lam * lam < np.finfo(float).tiny:
        raise ValueError(f"the damping λ = {lam} is so small that λ² underflows to 0; use λ >= 1e-150")
    return lam


def check_rcond(rcond) -> float:
    """``rcond`` as a float, or an error unless it is a relative cut-off in [0, 1) (a fraction of σ_max)."""
    try:
        rcond = float(rcond)
    except (TypeError, ValueError):
        raise TypeError(f"rcond must be a number, got {rcond!r}") from None
    if not math.isfinite(rcond) or not 0 <= rcond < 1:
        raise ValueError(f"rcond must be a relative cut-off in [0, 1), got {rcond}")
    return rcond


# --- which rows: planar arms ----------------------------------------------------------------


def motion_plane(model: mujoco.MjModel, data: mujoco.MjData, joints: Sequence[Joint] | Sequence[str] | None = None,
                 tol: float = 1e-12) -> str | None:
    """The world plane ("xz", "xy" or "yz") a planar arm moves in, read from its joint axes.

    If every joint is a hinge whose world axis (``data.xaxis``, needs kinematics) is parallel
    to one world axis e, every point of the arm moves perpendicular to e, so the row of e in
    the position Jacobian is zero by construction. Returns None when the arm is not planar
    in that sense (mixed axes, or a slide joint).
    """
    if joints is None or (joints and isinstance(joints[0], str)):
        joints = scalar_joints(model, joints)
    if not joints:
        raise ValueError("motion_plane needs at least one joint")
    normal = None
    for j in joints:
        if j.kind != "hinge":
            return None
        axis = np.abs(data.xaxis[joint_id(model, j.name)])
        k = int(np.argmax(axis))
        if np.linalg.norm(np.delete(axis, k)) > tol or (normal is not None and k != normal):
            return None
        normal = k
    return {0: "yz", 1: "xz", 2: "xy"}[normal]


def task_rows(J_pos, plane: str, tol: float = 1e-9) -> np.ndarray:
    """The rows of a 3-row position Jacobian that span ``plane`` ("xz", "xy", "yz"), shape (2, n).

    The dropped row is the one that is zero *by construction* for an arm moving in that
    plane (all hinges perpendicular to it). As a guard against naming the wrong plane, the
    dropped row must be zero up to ``tol`` times the largest entry; otherwise ValueError.
    """
    J_pos = _jacobian(J_pos, "J_pos")
    if J_pos.shape[0] != 3:
        raise ValueError(f"J_pos must have 3 rows (x, y, z), got shape {J_pos.shape}")
    if plane not in PLANE_ROWS:
        raise ValueError(f"plane must be one of {', '.join(PLANE_ROWS)}, got {plane!r}")
    keep = PLANE_ROWS[plane]
    dropped = ({0, 1, 2} - set(keep)).pop()
    scale = max(1.0, float(np.abs(J_pos).max()))
    if np.abs(J_pos[dropped]).max() > tol * scale:
        raise ValueError(
            f"the {'xyz'[dropped]}-row of J_pos is {np.round(J_pos[dropped], 6)}, not zero: this arm does not move "
            f"in the {plane} plane, so that row carries real motion and must not be dropped")
    return J_pos[list(keep)]


def _rows(J, plane: str | None) -> np.ndarray:
    J = _jacobian(J)
    return task_rows(J, plane) if plane is not None else J


# --- singular values -------------------------------------------------------------------------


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
        raise ValueError(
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


def pinv_step(J, dx, rcond: float = DEFAULT_RCOND) -> np.ndarray:
    """Δq = J⁺ Δx with ``np.linalg.pinv`` (rad for Δx in m and J in m/rad).

    J⁺ = Σ_i (1/σ_i) v_i u_iᵀ over the σ_i > rcond · σ_max; smaller singular values are
    treated as exactly 0 and their directions get no joint motion at all.
    """
    J = _jacobian(J)
    dx = _step(dx, J.shape[0])
    return np.linalg.pinv(J, rcond=check_rcond(rcond)) @ dx


def dls_step(J, dx, lam: float) -> np.ndarray:
    """Damped least squares: Δq = Jᵀ (J Jᵀ + λ² I)⁻¹ Δx, by a linear solve (no explicit inverse).

    Δq minimises ‖J Δq - Δx‖² + λ² ‖Δq‖². J Jᵀ + λ² I is symmetric positive definite for any
    λ > 0, so the step exists and is finite everywhere, also at an exact singularity and for
    J = 0 (then Δq = 0). If λ² is below the floating-point resolution of J Jᵀ the solve can
    meet an exactly zero pivot; the same step is then computed from the SVD,
    Δq = Σ_i σ_i/(σ_i² + λ²) v_i u_iᵀ Δx, which needs only σ_i² + λ² > 0.
    """
    J = _jacobian(J)
    return dls_step_unchecked(J, _step(dx, J.shape[0]), _damping(lam))


def dls_step_unchecked(J: np.ndarray, dx: np.ndarray, lam: float) -> np.ndarray:
    """:func:`dls_step` without the input checks, for a solver whose J, Δx and λ (> 0) are its
    own, already-valid float arrays (it is called once per iteration, and the checks cost more
    than the linear solve)."""
    try:
        y = np.linalg.solve(J @ J.T + lam**2 * np.eye(J.shape[0]), dx)
        dq = J.T @ y
    except np.linalg.LinAlgError:
        dq = None
    if dq is None or not np.all(np.isfinite(dq)):
        U, s, Vt = np.linalg.svd(J, full_matrices=False)
        dq = Vt.T @ (s / (s**2 + lam**2) * (U.T @ dx))
    return dq


# --- the analytic curves -----------------------------------------------------------------------


def pinv_gain(sigma, dx_norm: float = 1.0):
    """‖Δq‖ = |Δx| / σ (rad): the pinv step for a Δx of size ``dx_norm`` along one direction u_i.

    Infinite at σ = 0 (the formula; np.linalg.pinv itself cuts that direction to 0).
    """
    sigma = np.asarray(sigma, dtype=float)
    if np.any(sigma < 0) or not np.all(np.isfinite(sigma)):
        raise ValueError("singular values must be finite and >= 0")
    with np.errstate(divide="ignore"):
        return abs(dx_norm) / sigma


def dls_gain(sigma, lam: float, dx_norm: float = 1.0):
    """‖Δq‖ = σ |Δx| / (σ² + λ²) (rad): the DLS step for a Δx of size ``dx_norm`` along u_i.

    ≈ |Δx|/σ (like pinv) for σ ≫ λ, ≈ σ|Δx|/λ² → 0 for σ ≪ λ, at most |Δx|/(2λ) at σ = λ.
    """
    sigma = np.asarray(sigma, dtype=float)
    if np.any(sigma < 0) or not np.all(np.isfinite(sigma)):
        raise ValueError("singular values must be finite and >= 0")
    lam = _damping(lam)
    return sigma * abs(dx_norm) / (sigma**2 + lam**2)


def dls_gain_max(lam: float, dx_norm: float = 1.0) -> tuple[float, float]:
    """(σ*, ‖Δq‖_max) = (λ, |Δx| / (2λ)): where the DLS gain peaks, and its peak value.

    d/dσ [σ/(σ²+λ²)] = (λ² - σ²)/(σ²+λ²)² = 0 at σ = λ, giving λ/(2λ²) = 1/(2λ).
    """
    lam = _damping(lam)
    return lam, abs(dx_norm) / (2 * lam)


def step_norms(J, dx, lam: float, rcond: float = DEFAULT_RCOND) -> tuple[float, float]:
    """(‖Δq_pinv‖, ‖Δq_DLS‖) from the SVD: sqrt(Σ_i (g(σ_i) u_i·Δx)²) with g the two gains.

    Summing over every direction (not only the weakest) makes this exact; it is the check
    that the measured steps and the analytic gains are one and the same thing.
    """
    J = _jacobian(J)
    dx = _step(dx, J.shape[0])
    U, s, _ = np.linalg.svd(J, full_matrices=False)
    c = U.T @ dx
    keep = s > check_rcond(rcond) * s[0] if s[0] > 0 else np.zeros_like(s, bool)
    g_pinv = np.where(keep, 1.0 / np.where(keep, s, 1.0), 0.0)
    return float(np.linalg.norm(g_pinv * c)), float(np.linalg.norm(dls_gain(s, lam) * c))


# --- the planar sweep --------------------------------------------------------------------------


def near_straight_q(eps: float) -> np.ndarray:
    """The chapter's near-singular pose of the 3-link arm: q = (ε, -ε, ε/2) rad.

    At ε = 0 the arm stands straight up, fully stretched (a boundary singularity); the
    tip's distance from the base then falls short of 0.9 m by O(ε²).
    """
    eps = float(eps)
    if not math.isfinite(eps):
        raise ValueError(f"eps must be finite, got {eps}")
    return np.array([eps, -eps, eps / 2])


@dataclass(frozen=True)
class SweepRow:
    """One row of the sweep: ε (rad), σ_min (m/rad), the pinv and DLS step sizes (rad)."""

    eps: float
    sigma_min: float
    dq_pinv: float
    dq_dls: float
    sigma: tuple[float, ...]  # all singular values of the 3x3 position Jacobian

    @property
    def dq_pinv_deg(self) -> float:
        return math.degrees(self.dq_pinv)

    @property
    def pinv_turns(self) -> float:
        """‖Δq_pinv‖ in full turns (2π rad)."""
        return self.dq_pinv / (2 * math.pi)


def planar_jacobian(model: mujoco.MjModel, data: mujoco.MjData, q, site: str = "tip",
                    joints: Sequence[Joint] | None = None) -> tuple[np.ndarray, str]:
    """(J, plane): the position Jacobian of a planar arm at q reduced to its motion plane (2 x n).

    Sets q (range-checked), recomputes the kinematics, reads the plane from the joint axes
    (:func:`motion_plane`) and drops the row that is zero by construction.
    """
    joints = list(joints or scalar_joints(model))
    set_q(model, data, joints, q)
    J_pos, _ = site_jacobian(model, data, site, joints)  # runs mj_kinematics + mj_comPos
    plane = motion_plane(model, data, joints)
    if plane is None:
        raise ValueError("this arm is not planar: its hinge axes are not all parallel to one world axis")
    return task_rows(J_pos, plane), plane


def planar_sweep(model: mujoco.MjModel, data: mujoco.MjData, eps_values: Sequence[float] = SWEEP_EPS,
                 dx=SWEEP_DX, lam: float = SWEEP_LAMBDA, site: str = "tip",
                 rcond: float = DEFAULT_RCOND) -> list[SweepRow]:
    """The chapter's sweep: at q = (ε, -ε, ε/2) ask for the tool step dx (3-D, m) and solve.

    σ_min is taken from the XZ rows; the pinv and DLS steps use the full 3x3 J_pos and the
    3-D dx (its y-row is zero, so the answers are the same as with the 2x3 rows).
    """
    joints = scalar_joints(model)
    dx = _step(dx, 3)
    rows = []
    for eps in eps_values:
        set_q(model, data, joints, near_straight_q(eps))
        J_pos, _ = site_jacobian(model, data, site, joints)
        plane = motion_plane(model, data, joints)
        rows.append(SweepRow(float(eps), sigma_min(J_pos, plane),
                             float(np.linalg.norm(pinv_step(J_pos, dx, rcond))),
                             float(np.linalg.norm(dls_step(J_pos, dx, lam))),
                             tuple(float(s) for s in singular_values(J_pos))))
    return rows


def format_sweep_table(rows: Sequence[SweepRow], lam: float = SWEEP_LAMBDA) -> str:
    """The sweep as text, with the chapter code's digits: σ 5 decimals, pinv 3, DLS 4."""
    lines = [f"{'ε [rad]':>8} | {'σ_min [m/rad]':>13} | {'‖Δq‖ pinv [rad]':>15} | {'(deg)':>7} | "
             f"{f'‖Δq‖ DLS λ={lam:g} [rad]':>22}", "-" * 78]
    for r in rows:
        lines.append(f"{r.eps:>8g} | {r.sigma_min:>13.5f} | {r.dq_pinv:>15.3f} | {r.dq_pinv_deg:>7.0f} | {r.dq_dls:>22.4f}")
    return "\n".join(lines)


# --- the 6-axis arm's singular configurations ---------------------------------------------------

ARM6_JOINTS = ("j1", "j2", "j3", "j4", "j5", "j6")
ARM6_SITE = "end_effector"


def twist_jacobian(model: mujoco.MjModel, data: mujoco.MjData, site: str = ARM6_SITE,
                   joints: Sequence[str] = ARM6_JOINTS) -> np.ndarray:
    """The 6 x n Jacobian [J_pos; J_rot] of ``site`` (rows: v in m/rad, then ω in rad/rad).

    Recomputes the kinematics from ``data.qpos`` first. Mixing metres and radians in one
    matrix makes the singular values depend on the unit of length (and on which point is
    the TCP); whether a singular value is 0 does not.
    """
    J_pos, J_rot = site_jacobian(model, data, site, list(joints))
    return np.vstack([J_pos, J_rot])


def shift_reference(J6, r) -> np.ndarray:
    """The 6 x n twist Jacobian of another point of the same body, r = p_new - p_old (m).

    A rigid body's velocity at p_new is v_new = v_old + ω × r, so J_pos_new = J_pos - [r]x J_rot
    and J_rot is unchanged. The rank (and so whether the pose is singular) does not depend on
    the point; the singular values and vectors do.
    """
    J6 = _jacobian(J6, "J6")
    if J6.shape[0] != 6:
        raise ValueError(f"J6 must have 6 rows [J_pos; J_rot], got shape {J6.shape}")
    r = _step(r, 3, "r")
    return np.vstack([J6[:3] - skew(r) @ J6[3:], J6[3:]])


@dataclass(frozen=True)
class ArmPlaneGeometry:
    """The arm6 shoulder-elbow-wrist triangle, read from the model (m, rad).

    In the plane of the arm, a vector is given by its length and its angle from +Z towards
    +X (a hinge about +Y adds to that angle). ``upper``: J2 axis -> J3 axis; ``fore``: J3
    axis -> wrist centre (the (-0.28, 0, 0.03) m offset of link4 in link3).
    """

    upper_length: float
    upper_angle: float
    fore_length: float
    fore_angle: float
    shoulder_offset: float  # horizontal distance of the J2 axis from the J1 axis at J1 = 0 (m)

    @property
    def j3_outstretched(self) -> float:
        """J3 (rad) that puts the forearm in line with the upper arm, pointing away from it."""
        return wrap_angle(self.upper_angle - self.fore_angle)

    @property
    def j3_folded(self) -> float:
        """J3 (rad) that folds the forearm back along the upper arm."""
        return wrap_angle(self.upper_angle - self.fore_angle + math.pi)

    def wrist_centre_xz(self, j2: float, j3: float) -> np.ndarray:
        """Wrist centre (x, z) relative to the J2 axis at J1 = 0 (m)."""
        a, b = j2 + self.upper_angle, j2 + j3 + self.fore_angle
        return np.array([self.upper_length * math.sin(a) + self.fore_length * math.sin(b),
                         self.upper_length * math.cos(a) + self.fore_length * math.cos(b)])

    def j3_on_j1_axis(self, j2: float, branch: int = 0) -> float:
        """J3 (rad) that puts the wrist centre on the J1 axis for a given J2 (shoulder singularity).

        Solves shoulder_offset + L_u sin(j2 + α_u) + L_f sin(j2 + j3 + α_f) = 0 for j3;
        ``branch`` 0 or 1 picks one of the two solutions. ValueError if there is none.
        """
        s = -(self.shoulder_offset + self.upper_length * math.sin(j2 + self.upper_angle)) / self.fore_length
        if abs(s) > 1:
            raise ValueError(f"for J2 = {j2} rad the forearm cannot bring the wrist centre to the J1 axis")
        b = math.asin(s) if branch == 0 else math.pi - math.asin(s)
        return wrap_angle(b - self.fore_angle - j2)


def arm_plane_geometry(model: mujoco.MjModel) -> ArmPlaneGeometry:
    """:class:`ArmPlaneGeometry` of arm6 from its body offsets (link3 in link2, link4 in link3).

    Raises ValueError if an offset leaves the arm's plane (a y component), since the planar
    triangle would then not describe the arm.
    """
    upper = np.array(model.body("link3").pos, float)
    fore = np.array(model.body("link4").pos, float)
    shoulder = np.array(model.body("link2").pos, float) + np.array(model.body("link1").pos, float)
    if abs(upper[1]) > 1e-12 or abs(fore[1]) > 1e-12 or abs(shoulder[1]) > 1e-12:
        raise ValueError("arm6's shoulder, upper arm and forearm offsets must lie in the arm's XZ plane")
    return ArmPlaneGeometry(float(np.hypot(upper[0], upper[2])), math.atan2(upper[0], upper[2]),
                            float(np.hypot(fore[0], fore[2])), math.atan2(fore[0], fore[2]), float(shoulder[0]))


@dataclass(frozen=True)
class SingularPose:
    """A singular configuration of arm6 and the joint a demo slider moves through it.

    ``q`` (rad) is singular; ``joint`` is the index of the joint whose offset (rad) from
    q[joint] the slider sets; ``why`` says what lines up.
    """

    kind: str
    q: np.ndarray
    joint: int
    why: str


def arm6_singular_poses(model: mujoco.MjModel) -> dict[str, SingularPose]:
    """The three classic singularities of arm6, computed from its geometry, all within its joint limits.

    boundary: J3 puts the forearm in line with the upper arm (J3 = α_u - α_f, not 0, because
              of the elbow offset); J2 leans forward so the wrist centre is off the J1 axis.
    wrist:    J5 = 0, so the J4 and J6 axes coincide.
    shoulder: J3 solved for J2 = 0.6 rad so that the wrist centre lies on the J1 axis.
    """
    g = arm_plane_geometry(model)
    poses = {
        "boundary": SingularPose("boundary", np.array([0.0, -1.0, g.j3_outstretched, 0.0, 0.8, 0.0]), 2,
                                 "upper arm and forearm in line (shoulder, elbow and wrist centre collinear)"),
        "wrist": SingularPose("wrist", np.array([0.0, -0.3, 1.2, 0.4, 0.0, 0.0]), 4,
                              "J5 = 0: the J4 and J6 axes coincide"),
        "shoulder": SingularPose("shoulder", np.array([0.0, 0.6, g.j3_on_j1_axis(0.6), 0.0, 0.8, 0.0]), 1,
                                 "the wrist centre lies on the J1 axis"),
    }
    joints = scalar_joints(model, list(ARM6_JOINTS))
    for pose in poses.values():
        check_q(joints, pose.q)  # raises if a pose left the joint limits
    return poses


def arm6_sigma(model: mujoco.MjModel, data: mujoco.MjData, q) -> np.ndarray:
    """Singular values of arm6's 6x6 [J_pos; J_rot] at the end_effector site, for arm joints q (rad)."""
    set_q(model, data, scalar_joints(model, list(ARM6_JOINTS)), q)
    return singular_values(twist_jacobian(model, data))


# --- exercise 4 ---------------------------------------------------------------------------------

#: Exercise 4: the 3-link arm at q = (ε, -ε, ε/2) with ε = 0.005 rad, asked for Δx = 1 cm along +Z.
EXERCISE_4 = {"eps": 0.005, "dx": SWEEP_DX, "lam": SWEEP_LAMBDA, "rtol": 0.01}


def exercise_4_answers() -> dict[str, float]:
    """The reference answers to exercise 4 (and some common wrong ones, for the checker).

    Keys: sigma_min (m/rad), dq_pinv and dq_dls (rad), and the values a reader gets from
    typical mistakes: sigma_3 (the zero third singular value), dls_lambda_not_squared
    (J Jᵀ + λ I), and the answers in degrees.
    """
    model, data = load("planar_3link")
    joints = scalar_joints(model)
    set_q(model, data, joints, near_straight_q(EXERCISE_4["eps"]))
    J_pos, _ = site_jacobian(model, data, "tip", joints)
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
            raise TypeError(f"{key} must be a number, got {value!r}")
        if not math.isfinite(float(value)):
            raise ValueError(f"{key} must be a finite number, got {value}")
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
