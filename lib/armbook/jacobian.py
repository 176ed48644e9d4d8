"""The Jacobian: how small joint motions move the tool.

For a site with world position p(q), the positional Jacobian is J_pos = ∂p/∂q (m/rad for a
hinge column, m/m for a slide), so that Δp ≈ J_pos Δq for small Δq; the rotational
Jacobian J_rot maps joint rates to the site's angular velocity in the world frame
(rad/s per rad/s). Column k is the velocity the tool gets when joint k alone moves at unit
speed.

This module has four parts:

* the Jacobian from MuJoCo (:func:`site_jacobian`), with columns picked by dof address;
* finite differences (:func:`numeric_jacobian`, :func:`numeric_pose_jacobian`), including the
  orientation part through the rotation log map (:func:`armbook.frames.so3_log`);
* what a Jacobian says about the arm: singular values, the manipulability ellipse and
  Yoshikawa's measure (:func:`manipulability`, :func:`ellipse_outline`, :func:`planar_rows`);
* the chapter's measurements and the self-check of exercise 3 (:func:`check_exercise_3`).
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import mujoco
import numpy as np

from armbook._checks import finite_vector
from armbook.exercises import Feedback
from armbook.frames import rotation_difference
from armbook.joints import Joint, scalar_joints, set_q
from armbook.models import UnknownNameError, load, model_path, site_id

#: Machine epsilon of float64 (the spacing of floats near 1): 2.2e-16.
MACHINE_EPS = float(np.finfo(float).eps)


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
    free-floating block adds 6); the columns of the named joints (default: every hinge and
    slide) are picked by their dof addresses, never by slicing the first n. With
    ``recompute`` the minimal kinematics the Jacobian needs (mj_kinematics, mj_comPos) are
    run first, so a changed qpos cannot give a stale answer.
    """
    sid = site_id(model, site)
    if joints is None or (joints and isinstance(joints[0], str)):
        joints = scalar_joints(model, joints)
    if recompute:
        mujoco.mj_kinematics(model, data)
        mujoco.mj_comPos(model, data)
    J_pos_all = np.zeros((3, model.nv))
    J_rot_all = np.zeros((3, model.nv))
    mujoco.mj_jacSite(model, data, J_pos_all, J_rot_all, sid)
    cols = [j.dof_adr for j in joints]
    return J_pos_all[:, cols], J_rot_all[:, cols]


def dof_table(model: mujoco.MjModel) -> list[tuple[int, str, str]]:
    """(dof address, joint name, joint type) for every dof of the model, in dof order.

    A free joint owns 6 dofs (3 translations, then 3 rotations), a ball 3, a hinge or slide 1.
    """
    kinds = {0: "free", 1: "ball", 2: "slide", 3: "hinge"}
    rows = []
    for dof in range(model.nv):
        j = int(model.dof_jntid[dof])
        name = mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_JOINT, j) or f"<joint {j}>"
        rows.append((dof, name, kinds[int(model.jnt_type[j])]))
    return rows


def load_with_body_first(model_name: str, body: str) -> tuple[mujoco.MjModel, mujoco.MjData]:
    """Load ``models/<model_name>.xml`` with the top-level body ``body`` moved first in <worldbody>.

    MuJoCo numbers bodies, joints and dofs in the order the XML lists them, depth first. The
    edit changes nothing but that order: the same bodies, joints and geometry, so every pose
    is the same, only the dof addresses move. (Comments are dropped; the file has no
    external assets, so it compiles from the edited string.) Returns (model, data) after
    mj_forward.
    """
    root = ET.parse(model_path(model_name)).getroot()
    worldbody = root.find("worldbody")
    tops = [] if worldbody is None else worldbody.findall("body")
    moved = [b for b in tops if b.get("name") == body]
    if not moved:
        known = [b.get("name") for b in tops]
        raise UnknownNameError(f"{model_name} has no top-level body named {body!r}; its top-level bodies are: "
                               f"{', '.join(str(k) for k in known) or '(none)'}")
    if moved[0] is not tops[0]:
        worldbody.remove(moved[0])
        worldbody.insert(list(worldbody).index(tops[0]), moved[0])
    model = mujoco.MjModel.from_xml_string(ET.tostring(root, encoding="unicode"))
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    return model, data


# --- finite differences -------------------------------------------------------------------------


def _check_step(eps: float, method: str) -> float:
    try:
        eps = float(eps)
    except (TypeError, ValueError):
        raise TypeError(f"eps must be a number (the finite-difference step), got {eps!r}") from None
    if not (np.isfinite(eps) and eps > 0):
        raise ValueError(f"eps must be a finite step > 0, got {eps}")
    if method not in ("forward", "central"):
        raise ValueError(f"method must be 'forward' or 'central', got {method!r}")
    return eps


def numeric_jacobian(f: Callable[[np.ndarray], np.ndarray], q, eps: float = 1e-6, method: str = "forward") -> np.ndarray:
    """Finite-difference Jacobian of f at q, shape (len(f(q)), len(q)).

    forward:  J[:, k] ≈ (f(q + ε e_k) - f(q)) / ε            (error O(ε) + round-off O(u/ε))
    central:  J[:, k] ≈ (f(q + ε e_k) - f(q - ε e_k)) / (2ε)  (error O(ε²) + round-off O(u/ε))

    with u the machine epsilon (relative to |f|). ``q`` must be finite, ``eps`` > 0.
    """
    q = finite_vector("q", q)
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
    q = finite_vector("q", q)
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


def fd_error_sweep(f: Callable[[np.ndarray], np.ndarray], q, J_true, eps_values: Sequence[float],
                   method: str = "forward") -> np.ndarray:
    """Largest entry-wise error max|J_fd(ε) - J_true| for each step ε in ``eps_values``."""
    J_true = np.asarray(J_true, float)
    return np.array([np.abs(numeric_jacobian(f, q, eps, method).reshape(J_true.shape) - J_true).max()
                     for eps in eps_values])


def optimal_step(method: str = "forward", u: float = MACHINE_EPS) -> float:
    """The textbook best step for unit-sized f and derivatives: √u (forward), ∛u (central).

    Forward: error ≈ ε/2 |f''| + 2u|f|/ε, smallest at ε ~ √u ≈ 1.5e-8;
    central: error ≈ ε²/6 |f'''| + u|f|/ε, smallest at ε ~ ∛u ≈ 6e-6.
    """
    _check_step(1.0, method)
    return math.sqrt(u) if method == "forward" else u ** (1.0 / 3.0)


# --- what the Jacobian says about the arm ----------------------------------------------------------


def planar_rows(J_pos, plane: str = "xz") -> np.ndarray:
    """The two rows of a (3, n) positional Jacobian that a planar arm can move in, shape (2, n).

    The book's planar arms turn about +Y, so their tip never leaves the XZ plane: the y-row
    of J_pos is zero by construction, one singular value of the 3x3 matrix is always 0, and
    that zero says nothing about singularity. Take the x- and z-rows instead.
    """
    J_pos = np.asarray(J_pos, dtype=float)
    if J_pos.ndim != 2 or J_pos.shape[0] != 3:
        raise ValueError(f"J_pos must have shape (3, n), got {J_pos.shape}")
    rows = {"xy": [0, 1], "xz": [0, 2], "yz": [1, 2]}
    if plane not in rows:
        raise ValueError(f"plane must be one of {', '.join(rows)}, got {plane!r}")
    return J_pos[rows[plane]]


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
    J = np.asarray(J, dtype=float)
    if J.ndim != 2 or J.size == 0:
        raise ValueError(f"J must be a non-empty 2-D matrix, got shape {J.shape}")
    if not np.all(np.isfinite(J)):
        raise ValueError("J must be finite; it contains NaN or inf")
    U, s, _ = np.linalg.svd(J, full_matrices=True)
    m = J.shape[0]
    sigma = np.zeros(m)
    sigma[: s.size] = s
    signs = np.sign(U[np.argmax(np.abs(U), axis=0), np.arange(m)])
    U = U * np.where(signs == 0, 1.0, signs)
    return Manipulability(sigma, U, float(np.prod(sigma)))


def ellipse_outline(J2, n: int = 121) -> np.ndarray:
    """Points (n, 2) on the ellipse {J q̇ : ‖q̇‖ = 1} of a (2, k) Jacobian: U diag(σ) (cos t, sin t)."""
    J2 = np.asarray(J2, dtype=float)
    if J2.ndim != 2 or J2.shape[0] != 2:
        raise ValueError(f"J2 must have shape (2, k); for a planar arm use planar_rows(J_pos), got {J2.shape}")
    if n < 3:
        raise ValueError(f"n must be at least 3, got {n}")
    axes = manipulability(J2).axes
    t = np.linspace(0.0, 2 * np.pi, n)
    return (axes @ np.vstack([np.cos(t), np.sin(t)])).T


# --- how far the linear prediction goes ---------------------------------------------------------


def linearisation_error(fk_p: Callable[[np.ndarray], np.ndarray], J, q, direction, norms) -> np.ndarray:
    """Relative error ‖Δp - J Δq‖ / ‖Δp‖ of the prediction Δp ≈ J Δq for Δq = s · direction/‖direction‖.

    Δp = p(q + Δq) - p(q) is the true displacement from ``fk_p`` (m), one value per step
    length s in ``norms`` (rad). Second-order terms make it grow about linearly with s.
    """
    q = finite_vector("q", q)
    d = finite_vector("direction", direction, q.size)
    if np.linalg.norm(d) == 0:
        raise ValueError("direction must be non-zero")
    d = d / np.linalg.norm(d)
    J = np.asarray(J, float)
    p0 = np.asarray(fk_p(q), float)
    out = []
    for s in np.asarray(norms, float):
        dp = np.asarray(fk_p(q + s * d), float) - p0
        out.append(np.linalg.norm(dp - J @ (s * d)) / np.linalg.norm(dp))
    return np.array(out)


def first_crossing(x, y, level: float) -> float:
    """The first x at which y reaches ``level``, interpolated on log-log axes (nan if never).

    ``x`` must be increasing and positive, ``y`` positive.
    """
    x, y = np.asarray(x, float), np.asarray(y, float)
    above = np.flatnonzero(y >= level)
    if above.size == 0:
        return math.nan
    i = int(above[0])
    if i == 0:
        return float(x[0])
    lx, ly = np.log(x[i - 1: i + 1]), np.log(y[i - 1: i + 1])
    t = (math.log(level) - ly[0]) / (ly[1] - ly[0])
    return float(math.exp(lx[0] + t * (lx[1] - lx[0])))


# --- exercise 3 ------------------------------------------------------------------------------------

#: Exercise 3: a numeric Jacobian of the 3-link planar arm's tip at the chapter's configuration.
EXERCISE_3 = {"model": "planar_3link", "site": "tip", "q": (0.4, -0.6, 0.3)}

#: An answer within this (max entry-wise, m/rad) of mj_jacSite counts as right: a forward
#: difference with ε between about 1e-9 and 1e-5 lands here.
EXERCISE_3_TOLERANCE = 1e-5


_EXERCISE_ARM: tuple[mujoco.MjModel, mujoco.MjData, list[Joint]] | None = None


def _exercise_arm() -> tuple[mujoco.MjModel, mujoco.MjData, list[Joint]]:
    """The exercise's model, a private MjData and its joints, loaded once."""
    global _EXERCISE_ARM
    if _EXERCISE_ARM is None:
        model, data = load(EXERCISE_3["model"])
        _EXERCISE_ARM = (model, data, scalar_joints(model))
    return _EXERCISE_ARM


def exercise_3_reference(q=None) -> np.ndarray:
    """The analytic J_pos (3x3, m/rad) of the exercise arm's tip at q (default: the exercise's q)."""
    model, data, joints = _exercise_arm()
    set_q(model, data, joints, EXERCISE_3["q"] if q is None else q)
    return site_jacobian(model, data, EXERCISE_3["site"], joints)[0]


def _tip_position(q) -> np.ndarray:
    model, data, joints = _exercise_arm()
    set_q(model, data, joints, q, clip=True)
    mujoco.mj_kinematics(model, data)
    return data.site_xpos[site_id(model, EXERCISE_3["site"])].copy()


def _diagnose(J: np.ndarray, J_true: np.ndarray) -> list[str]:
    """Reasons a (3, 3) answer may be off, most specific first (empty if nothing matches)."""
    q = np.array(EXERCISE_3["q"])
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
