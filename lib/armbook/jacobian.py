"""The Jacobian: how small joint motions move the tool.

For a site with world position p(q), the positional Jacobian is J_pos = ∂p/∂q (m/rad for a
hinge column, m/m for a slide), so that Δp ≈ J_pos Δq for small Δq; the rotational
Jacobian J_rot maps joint rates to the site's angular velocity in the world frame
(rad/s per rad/s). Column k is the velocity the tool gets when joint k alone moves at unit
speed.

* from MuJoCo: :func:`site_jacobian` (``mj_jacSite``, columns picked by dof address);
* by finite differences: :func:`numeric_jacobian`, and :func:`numeric_pose_jacobian`, whose
  rotation columns go through the log map (:func:`armbook.so3.rotation_difference`);
* which rows count for a planar arm: :func:`motion_plane` and :func:`task_rows`;
* what J says about the arm: its singular values as the manipulability ellipse and Yoshikawa's
  measure (:func:`manipulability`, :func:`ellipse_outline`), and how far the linear
  prediction Δp ≈ J Δq holds (:func:`linearisation_error`);
* statics, the same matrix transposed: joint torques τ = Jᵀ F (:func:`joint_torques`) and the
  force ellipsoid with the inverse semi-axes (:func:`force_ellipsoid`);
* world (space) against site-frame (body) Jacobians: :func:`body_jacobian`.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import mujoco
import numpy as np

from armbook._checks import callable_, finite_matrix, finite_vector, float_array, one_of, positive_number, whole_number
from armbook.errors import InputValueError
from armbook.joints import Joint, path_joints, scalar_joints
from armbook.models import check_data, joint_id, site_id
from armbook.so3 import check_rotation, rotation_difference

#: Rows kept for each motion plane of a planar arm (x = 0, y = 1, z = 2).
PLANE_ROWS = {"xz": (0, 2), "xy": (0, 1), "yz": (1, 2)}


# --- the Jacobian from MuJoCo -------------------------------------------------------------------


def site_jacobian(
    model: mujoco.MjModel,
    data: mujoco.MjData,
    site: str,
    joints: list[Joint] | list[str] | None = None,
    *,
    recompute: bool = True,
) -> tuple[np.ndarray, np.ndarray]:
    """(J_pos, J_rot) of ``site``, each (3, n), with one column per joint in ``joints``.

    ``mj_jacSite`` returns (3, nv) matrices over *every* degree of freedom of the model (a
    free-floating block adds 6); the columns of the named joints (default: the chain of hinges
    and slides from the world to the site) are picked by their dof addresses, never by slicing
    the first n. With ``recompute`` the minimal kinematics the Jacobian needs (mj_kinematics,
    mj_comPos) are run first, so a changed qpos cannot give a stale answer; with
    ``recompute=False`` it is ``mj_jacSite`` exactly as MuJoCo gives it, stale or not.
    """
    sid = site_id(model, site)
    check_data(model, data)
    if joints is None:
        joints = path_joints(model, site)
    elif joints and isinstance(joints[0], str):
        joints = scalar_joints(model, joints)
    if recompute:
        mujoco.mj_kinematics(model, data)
        mujoco.mj_comPos(model, data)
    return jac_site_columns(model, data, sid, [j.dof_adr for j in joints])


def jac_site_columns(model: mujoco.MjModel, data: mujoco.MjData, sid: int, dof_adr) -> tuple[np.ndarray, np.ndarray]:
    """``mj_jacSite`` for site id ``sid``, keeping the columns of the dofs ``dof_adr``: (J_pos, J_rot).

    Nothing is checked or recomputed: this is the step inside :func:`site_jacobian`, for a caller
    (:class:`armbook.arm.ArmState`) that has validated its site and dofs once and keeps the
    kinematics current itself.
    """
    J_pos_all = np.zeros((3, model.nv))
    J_rot_all = np.zeros((3, model.nv))
    mujoco.mj_jacSite(model, data, J_pos_all, J_rot_all, sid)
    return J_pos_all[:, dof_adr], J_rot_all[:, dof_adr]


# --- which rows: planar arms ----------------------------------------------------------------


def motion_plane(model: mujoco.MjModel, data: mujoco.MjData, joints: Sequence[Joint] | Sequence[str] | None = None,
                 tol: float = 1e-12) -> str | None:
    """The world plane ("xz", "xy" or "yz") a planar arm moves in, read from its joint axes.

    If every joint is a hinge whose world axis (``data.xaxis``, needs kinematics) is parallel
    to one world axis e, every point of the arm moves perpendicular to e, so the row of e in
    the position Jacobian is zero by construction. Returns None when the arm is not planar
    in that sense (mixed axes, or a slide joint).
    """
    check_data(model, data)
    tol = positive_number("tol", tol)
    if joints is None or (joints and isinstance(joints[0], str)):
        joints = scalar_joints(model, joints)
    if not joints:
        raise InputValueError("motion_plane needs at least one joint")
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
    J_pos = finite_matrix("J_pos", J_pos)
    if J_pos.shape[0] != 3:
        raise InputValueError(f"J_pos must have shape (3, n), rows x, y, z; got shape {J_pos.shape}")
    one_of("plane", plane, tuple(PLANE_ROWS))
    keep = PLANE_ROWS[plane]
    dropped = ({0, 1, 2} - set(keep)).pop()
    tol = positive_number("tol", tol)
    scale = max(1.0, float(np.abs(J_pos).max()))
    if np.abs(J_pos[dropped]).max() > tol * scale:
        raise InputValueError(
            f"the {'xyz'[dropped]}-row of J_pos is {np.round(J_pos[dropped], 6)}, not zero: this arm does not move "
            f"in the {plane} plane, so that row carries real motion and must not be dropped")
    return J_pos[list(keep)]


# --- finite differences -------------------------------------------------------------------------


def _check_step(eps: float, method: str) -> float:
    eps = positive_number("eps", eps, "the finite-difference step")
    if method not in ("forward", "central"):
        raise InputValueError(f"method must be 'forward' or 'central', got {method!r}")
    return eps


def _joint_vector(q) -> np.ndarray:
    q = finite_vector("q", q)
    if q.size == 0:
        raise InputValueError("q must hold at least one joint value")
    return q


def numeric_jacobian(f: Callable[[np.ndarray], np.ndarray], q, eps: float = 1e-6, method: str = "forward") -> np.ndarray:
    """Finite-difference Jacobian of f at q, shape (len(f(q)), len(q)).

    forward:  J[:, k] ≈ (f(q + ε e_k) - f(q)) / ε            (error O(ε) + round-off O(u/ε))
    central:  J[:, k] ≈ (f(q + ε e_k) - f(q - ε e_k)) / (2ε)  (error O(ε²) + round-off O(u/ε))

    with u the machine epsilon (relative to |f|). ``q`` must be finite, ``eps`` > 0.
    """
    callable_("f", f)
    q = _joint_vector(q)
    eps = _check_step(eps, method)
    f0 = np.asarray(f(q), dtype=float).ravel()
    J = np.empty((f0.size, q.size))
    for k in range(q.size):
        step = np.zeros_like(q)
        step[k] = eps
        if method == "forward":
            J[:, k] = (np.asarray(f(q + step), float).ravel() - f0) / eps
        else:
            J[:, k] = (np.asarray(f(q + step), float).ravel() - np.asarray(f(q - step), float).ravel()) / (2 * eps)
    return J


def numeric_pose_jacobian(fk: Callable[[np.ndarray], np.ndarray], q, eps: float = 1e-6,
                          method: str = "forward") -> tuple[np.ndarray, np.ndarray]:
    """(J_pos, J_rot) by finite differences of a pose function ``fk(q) -> T_world_site`` (4x4).

    Position columns difference the translation as in :func:`numeric_jacobian`. An
    orientation cannot be subtracted entry by entry (R(q + ε e_k) - R(q) is not a rotation,
    and its nine numbers are not an angular velocity), so the rotation columns use the
    rotation that carries one orientation to the other:

        forward:  J_rot[:, k] ≈ log(R(q + ε e_k) R(q)ᵀ) / ε
        central:  J_rot[:, k] ≈ log(R(q + ε e_k) R(q - ε e_k)ᵀ) / (2ε)

    (world frame, rad/rad). For a serial chain this has no truncation error at all: moving
    joint k alone turns the tool about one fixed world axis, so the log is exactly ε times
    that axis and only round-off remains. Note ``KinematicChain.fk`` rejects q ± ε outside
    the joint ranges.
    """
    callable_("fk", fk)
    q = _joint_vector(q)
    eps = _check_step(eps, method)
    T0 = np.asarray(fk(q), float)
    J_pos, J_rot = np.empty((3, q.size)), np.empty((3, q.size))
    for k in range(q.size):
        step = np.zeros_like(q)
        step[k] = eps
        T_plus = np.asarray(fk(q + step), float)
        if method == "forward":
            T_minus, width = T0, eps
        else:
            T_minus, width = np.asarray(fk(q - step), float), 2 * eps
        J_pos[:, k] = (T_plus[:3, 3] - T_minus[:3, 3]) / width
        J_rot[:, k] = rotation_difference(T_plus[:3, :3], T_minus[:3, :3]) / width
    return J_pos, J_rot


# --- what the Jacobian says about the arm ----------------------------------------------------------


@dataclass(frozen=True)
class Manipulability:
    """Singular value decomposition of an (m, n) Jacobian, read as the manipulability ellipsoid.

    Unit joint speed ‖q̇‖ ≤ 1 maps to the ellipsoid {J q̇}, whose semi-axes are σ_i u_i: the
    columns of ``U`` (unit directions, sign chosen so the largest entry is positive) scaled
    by the singular values ``sigma`` (descending, m of them, zero-padded if n < m).
    ``w`` = √det(J Jᵀ) = σ_1 ⋯ σ_m is Yoshikawa's measure: 0 exactly at a singularity.
    """

    sigma: np.ndarray
    U: np.ndarray
    w: float

    @property
    def axes(self) -> np.ndarray:
        """The semi-axes σ_i u_i as the columns of an (m, m) matrix (units of J)."""
        return self.U * self.sigma

    @property
    def condition(self) -> float:
        """σ_max / σ_min (inf at a singularity)."""
        return float(self.sigma[0] / self.sigma[-1]) if self.sigma[-1] > 0 else math.inf


def manipulability(J) -> Manipulability:
    """SVD, ellipsoid axes and Yoshikawa's w = √det(J Jᵀ) of a finite (m, n) Jacobian."""
    J = finite_matrix("J", J)
    return _svd_ellipsoid(J)


def _svd_ellipsoid(J: np.ndarray) -> Manipulability:
    U, s, _ = np.linalg.svd(J, full_matrices=True)
    m = J.shape[0]
    sigma = np.zeros(m)
    sigma[: s.size] = s
    signs = np.sign(U[np.argmax(np.abs(U), axis=0), np.arange(m)])
    U = U * np.where(signs == 0, 1.0, signs)
    return Manipulability(sigma, U, float(np.prod(sigma)))


def ellipse_outline(J2, n: int = 121) -> np.ndarray:
    """Points (n, 2) on the ellipse {J q̇ : ‖q̇‖ = 1} of a (2, k) Jacobian: U diag(σ) (cos t, sin t)."""
    J2 = finite_matrix("J2", J2)
    if J2.shape[0] != 2:
        raise InputValueError(f"J2 must have shape (2, k); for a planar arm use task_rows(J_pos, plane), got {J2.shape}")
    n = whole_number("n", n, 3)
    axes = manipulability(J2).axes
    t = np.linspace(0.0, 2 * np.pi, n)
    return (axes @ np.vstack([np.cos(t), np.sin(t)])).T


# --- statics: the transpose maps forces to torques ------------------------------------------------


def joint_torques(J, F) -> np.ndarray:
    """The joint torques τ = Jᵀ F (N·m for a hinge, N for a slide) that hold the tool force F (N).

    By virtual work, τᵀ Δq = Fᵀ Δx = Fᵀ J Δq for every small Δq, so τ = Jᵀ F: the force the
    tool applies to its surroundings, ``F`` with one entry per row of ``J`` (m/rad), in the
    frame of J's rows (a wrench [F; M] with [J_pos; J_rot]). Gravity and friction are not in it.
    """
    J = finite_matrix("J", J)
    F = finite_vector("F", F, J.shape[0], f"J's {J.shape[0]} rows")
    return J.T @ F


@dataclass(frozen=True)
class ForceEllipsoid:
    """The tool forces that unit joint torques ‖τ‖ ≤ 1 can hold: {F : Fᵀ J Jᵀ F ≤ 1}.

    Same directions ``U`` as the velocity ellipsoid (:class:`Manipulability`), inverse
    semi-axes ``radii`` = 1/σ_i (N per N·m; inf where σ_i = 0: at a singularity the arm holds
    any force along the lost direction, the structure takes it, not the motors).
    """

    radii: np.ndarray
    U: np.ndarray

    @property
    def axes(self) -> np.ndarray:
        """The semi-axes u_i / σ_i as the columns of an (m, m) matrix (N per N·m)."""
        return self.U * self.radii


def force_ellipsoid(J) -> ForceEllipsoid:
    """The force ellipsoid of a finite (m, n) Jacobian: semi-axes u_i / σ_i from J = U Σ Vᵀ.

    Where σ_i = 0 (a singular J) that semi-axis is infinite (``math.inf``): along u_i the arm
    holds any force with no joint torque at all.
    """
    m = _svd_ellipsoid(finite_matrix("J", J))
    with np.errstate(divide="ignore"):
        radii = np.where(m.sigma > 0, 1.0 / np.where(m.sigma > 0, m.sigma, 1.0), math.inf)
    return ForceEllipsoid(radii, m.U)


# --- world (space) against site-frame (body) Jacobians -------------------------------------------


def body_jacobian(J_pos, J_rot, R_world_site) -> tuple[np.ndarray, np.ndarray]:
    """The site-frame ("body") Jacobian (R_world_siteᵀ J_pos, R_world_siteᵀ J_rot) of a world one.

    ``mj_jacSite`` gives the velocity of the site's origin and the angular velocity, both in
    world coordinates; the same two vectors in the site's own axes are Rᵀ v and Rᵀ ω (rows x, y,
    z of the tool, m/rad and rad/rad). Only the coordinates change, not the point.
    """
    J_pos, J_rot = finite_matrix("J_pos", J_pos), finite_matrix("J_rot", J_rot)
    if J_pos.shape[0] != 3 or J_pos.shape != J_rot.shape:
        raise InputValueError(f"J_pos and J_rot must both have shape (3, n), got {J_pos.shape} and {J_rot.shape}")
    R = check_rotation(R_world_site, "R_world_site")
    return R.T @ J_pos, R.T @ J_rot


# --- how far the linear prediction goes ---------------------------------------------------------


def linearisation_error(fk_p: Callable[[np.ndarray], np.ndarray], J, q, direction, norms) -> np.ndarray:
    """Relative error ‖Δp - J Δq‖ / ‖Δp‖ of the prediction Δp ≈ J Δq for Δq = s · direction/‖direction‖.

    Δp = p(q + Δq) - p(q) is the true displacement from ``fk_p`` (m), one value per step
    length s in ``norms`` (rad). Second-order terms make it grow about linearly with s.
    """
    callable_("fk_p", fk_p)
    q = _joint_vector(q)
    d = finite_vector("direction", direction, q.size)
    if np.linalg.norm(d) == 0:
        raise InputValueError("direction must be non-zero")
    d = d / np.linalg.norm(d)
    J = finite_matrix("J", J)
    if J.shape[1] != q.size:
        raise InputValueError(f"J must have {q.size} columns, one per joint of q, got shape {J.shape}")
    norms = finite_vector("norms", np.atleast_1d(float_array("norms", norms)))
    if np.any(norms <= 0) or np.any(norms > 2 * math.pi):
        raise InputValueError(f"norms must be step lengths in (0, 2π] rad (a longer step is a whole turn and more), "
                              f"got {norms}")
    p0 = np.asarray(fk_p(q), float)
    out = []
    for s in norms:
        dp = np.asarray(fk_p(q + s * d), float) - p0
        out.append(np.linalg.norm(dp - J @ (s * d)) / np.linalg.norm(dp))
    return np.array(out)
