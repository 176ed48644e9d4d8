"""The anatomy of an arm: its kinematic tree, its joints, its state sizes, and its wrist.

Everything here reads a compiled ``mujoco.MjModel`` (and, for world-frame quantities, an
``MjData`` whose kinematics are up to date), so the tables in the book are computed from
the MJCF file rather than typed. Units: metres for positions and slide joints, radians for
hinge joints inside the model (the ``*_text`` helpers show degrees).

The geometric helper :func:`closest_point_to_lines` is plain NumPy: given lines
``p_i + t d_i`` it returns the point with the smallest sum of squared distances to them,
which for the three wrist axes of a spherical wrist is the wrist centre.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import mujoco
import numpy as np

from armbook._checks import finite_vector, float_array, positive_number
from armbook.errors import InputTypeError, InputValueError
from armbook.jacobian import site_jacobian
from armbook.joints import names_list as _names, scalar_joints
from armbook.language import N_, pad, tr
from armbook.models import check_data, check_id, joint_id, names

#: qpos and qvel entries of each joint type: (name, qpos width, qvel width).
_JOINT_KINDS = {
    int(mujoco.mjtJoint.mjJNT_FREE): ("free", 7, 6),
    int(mujoco.mjtJoint.mjJNT_BALL): ("ball", 4, 3),
    int(mujoco.mjtJoint.mjJNT_SLIDE): ("slide", 1, 1),
    int(mujoco.mjtJoint.mjJNT_HINGE): ("hinge", 1, 1),
}

#: Below this smallest eigenvalue of sum(I - d d^T) the lines count as parallel
#: (two lines at an angle theta give about theta^2 / 2, so this is theta < ~1e-5 rad).
PARALLEL_TOL = 1e-10


# --- the kinematic tree -----------------------------------------------------------------


def joint_kind(model: mujoco.MjModel, j: int) -> str:
    """Type of joint ``j`` as a word: "hinge", "slide", "ball" or "free"."""
    j = check_id(model, "joint", j)
    return _JOINT_KINDS[int(model.jnt_type[j])][0]


def geom_kind(model: mujoco.MjModel, g: int) -> str:
    """Type of geom ``g`` as a word: "sphere", "capsule", "cylinder", "box", "plane", ..."""
    g = check_id(model, "geom", g)
    return mujoco.mjtGeom(int(model.geom_type[g])).name.removeprefix("mjGEOM_").lower()


#: What a geom's three size numbers say, per geom type (m).
_SIZE_TEXT = {
    "sphere": N_("radius {a:.3f}"),
    "capsule": N_("radius {a:.3f}, half-length {b:.3f}"),
    "cylinder": N_("radius {a:.3f}, half-height {b:.3f}"),
    "box": N_("half-sizes {a:.3f} x {b:.3f} x {c:.3f}"),
    "ellipsoid": N_("semi-axes {a:.3f} x {b:.3f} x {c:.3f}"),
    "plane": N_("half-sizes {a:.3f} x {b:.3f}, grid {c:.3f}"),
}


def geom_size_text(kind: str, size: Sequence[float]) -> str:
    """What MuJoCo's three ``size`` numbers mean for a geom of type ``kind``, with their values (m).

    sphere: radius; capsule: radius and half-length of the cylindrical part (the caps add a
    radius at each end); cylinder: radius and half-height; box: half-sizes along x, y, z;
    ellipsoid: semi-axes; plane: half-sizes in x and y and the grid spacing.
    """
    if not isinstance(kind, str):
        raise InputTypeError(f"kind must be a geom type name such as 'box', got {kind!r}")
    s = [float(v) for v in finite_vector("size", size, 3, "a geom size's 3 numbers")]
    if kind not in _SIZE_TEXT:
        return tr("size {values}", values=" ".join(f"{v:.3f}" for v in s))
    return tr(_SIZE_TEXT[kind], a=s[0], b=s[1], c=s[2])


@dataclass(frozen=True)
class BodyRow:
    """One body of the kinematic tree.

    ``pos`` is the body frame's origin in its parent's frame (m): the "link length" offset.
    """

    id: int
    name: str
    parent: str | None  # None for the world body
    depth: int
    pos: np.ndarray
    joints: tuple[str, ...]
    geoms: tuple[str, ...]
    sites: tuple[str, ...]


def body_tree(model: mujoco.MjModel) -> list[BodyRow]:
    """All bodies (the world first) with their parent, depth in the tree, offset and children.

    MuJoCo numbers bodies depth-first, so listing them by id and indenting by depth draws
    the tree.
    """
    body_names = names(model, "body")
    joint_names, geom_names, site_names = names(model, "joint"), names(model, "geom"), names(model, "site")
    rows = []
    depth = [0] * model.nbody
    for b in range(model.nbody):
        parent = int(model.body_parentid[b])
        if b > 0:
            depth[b] = depth[parent] + 1
        rows.append(BodyRow(
            id=b,
            name=body_names[b],
            parent=None if b == 0 else body_names[parent],
            depth=depth[b],
            pos=model.body_pos[b].copy(),
            joints=tuple(joint_names[j] for j in range(model.njnt) if model.jnt_bodyid[j] == b),
            geoms=tuple(geom_names[g] for g in range(model.ngeom) if model.geom_bodyid[g] == b),
            sites=tuple(site_names[s] for s in range(model.nsite) if model.site_bodyid[s] == b),
        ))
    return rows


def _vec(v, digits: int = 3) -> str:
    return "(" + ", ".join(f"{x:.{digits}f}" for x in np.asarray(v, float) + 0.0) + ")"



def _axis(v) -> str:
    return "(" + ", ".join(f"{x:.3g}" for x in np.asarray(v, float) + 0.0) + ")"


def format_body_tree(model: mujoco.MjModel, details: bool = True) -> str:
    """The body tree as indented text; with ``details`` each body's joints, geoms and sites too."""
    joint_names, geom_names, site_names = names(model, "joint"), names(model, "geom"), names(model, "site")
    lines = []
    for row in body_tree(model):
        pad = "    " * row.depth
        if row.parent is None:
            lines.append(pad + tr("{name}  (the fixed world frame)", name=row.name))
        else:
            lines.append(pad + tr("body {name}  pos {pos} in {parent}", name=row.name, pos=_vec(row.pos),
                                  parent=row.parent))
        if not details:
            continue
        # by id, not by name: an unnamed geom's "<unnamed geom 0>" is no name mj_name2id knows
        for j in np.flatnonzero(model.jnt_bodyid == row.id):
            lines.append(f"{pad}  | joint {joint_names[j]}: {joint_text(model, int(j))}")
        for g in np.flatnonzero(model.geom_bodyid == row.id):
            kind = geom_kind(model, int(g))
            lines.append(pad + tr("  | geom  {name}: {kind}, {size}, centre {centre}", name=geom_names[g], kind=kind,
                                  size=geom_size_text(kind, model.geom_size[g]), centre=_vec(model.geom_pos[g])))
        for k in np.flatnonzero(model.site_bodyid == row.id):
            lines.append(pad + tr("  | site  {name}: at {pos} (no mass, no collision)", name=site_names[k],
                                  pos=_vec(model.site_pos[k])))
    return "\n".join(lines)


# --- joints -----------------------------------------------------------------------------


@dataclass(frozen=True)
class JointRow:
    """One joint: its type, the body it moves, its axis in that body's frame, and its range.

    ``lower``/``upper`` are in model units (rad for a hinge, m for a slide) and are None for
    an unlimited joint; a free joint has no axis (``axis`` is None).
    """

    name: str
    kind: str
    body: str
    axis: np.ndarray | None
    lower: float | None
    upper: float | None

    @property
    def range_text(self) -> str:
        """The range in readable units: degrees for a hinge, metres for a slide."""
        if self.lower is None:
            return tr("unlimited")
        if self.kind == "hinge":
            return tr("{lower:.1f} .. {upper:.1f} deg", lower=math.degrees(self.lower), upper=math.degrees(self.upper))
        return f"{self.lower:.3f} .. {self.upper:.3f} m"


def joint_table(model: mujoco.MjModel) -> list[JointRow]:
    """Every joint of ``model`` in id order, read from the compiled model."""
    rows = []
    joint_names, body_names = names(model, "joint"), names(model, "body")
    for j in range(model.njnt):
        kind = joint_kind(model, j)
        limited = bool(model.jnt_limited[j]) and kind in ("hinge", "slide")
        rows.append(JointRow(
            name=joint_names[j],
            kind=kind,
            body=body_names[int(model.jnt_bodyid[j])],
            axis=model.jnt_axis[j].copy() if kind in ("hinge", "slide") else None,
            lower=float(model.jnt_range[j, 0]) if limited else None,
            upper=float(model.jnt_range[j, 1]) if limited else None,
        ))
    return rows


def joint_text(model: mujoco.MjModel, j: int) -> str:
    """One-line description of joint ``j``: type, axis (body frame) and range."""
    row = joint_table(model)[check_id(model, "joint", j)]
    if row.axis is None:
        return tr("{kind} (3 translations + 3 rotations)", kind=row.kind)
    return tr("{kind}, axis {axis}, range {range}", kind=row.kind, axis=_axis(row.axis), range=row.range_text)


def format_body_table(model: mujoco.MjModel) -> str:
    """A text table of the bodies: parent, offset from the parent (m) and its length."""
    lines = [pad(tr("body"), 14) + pad(tr("parent"), 10) + pad(tr("pos in parent [m]"), 26)
             + pad(tr("|pos| [m]"), 9, align='>')]
    for row in body_tree(model)[1:]:
        lines.append(f"{row.name:<14}{row.parent:<10}{_vec(row.pos):<26}{np.linalg.norm(row.pos):>9.4f}")
    return "\n".join(lines)


def format_joint_table(model: mujoco.MjModel) -> str:
    """A text table of the joints: type, the body they move, axis in that body's frame, range."""
    lines = [pad(tr("joint"), 14) + pad(tr("type"), 7) + pad(tr("in body"), 14) + pad(tr("axis (body frame)"), 20)
             + tr("range")]
    for row in joint_table(model):
        axis = _axis(row.axis) if row.axis is not None else "-"
        rng = row.range_text if row.kind in ("hinge", "slide") else "-"
        lines.append(f"{row.name:<14}{row.kind:<7}{row.body:<14}{axis:<20}{rng}")
    return "\n".join(lines)


# --- state sizes ------------------------------------------------------------------------


@dataclass(frozen=True)
class DofRow:
    """How many qpos and qvel entries one joint owns, and where they start."""

    name: str
    kind: str
    qpos_width: int
    qvel_width: int
    qpos_adr: int
    dof_adr: int


def dof_table(model: mujoco.MjModel) -> list[DofRow]:
    """One row per joint: qpos width (free 7, ball 4, hinge/slide 1) and qvel width (6, 3, 1).

    The qpos widths sum to ``model.nq`` and the qvel widths to ``model.nv``.
    """
    joint_names = names(model, "joint")
    rows = []
    for j in range(model.njnt):
        kind, nq, nv = _JOINT_KINDS[int(model.jnt_type[j])]
        rows.append(DofRow(joint_names[j], kind, nq, nv, int(model.jnt_qposadr[j]), int(model.jnt_dofadr[j])))
    return rows


def format_dof_table(model: mujoco.MjModel) -> str:
    """The :func:`dof_table` as text, with the column sums and MuJoCo's nq and nv."""
    rows = dof_table(model)
    lines = [pad(tr("joint"), 14) + pad(tr("type"), 7) + f"{'qpos':>5}{'qvel':>5}   "
             + pad(tr("qpos index"), 13) + tr("qvel index")]
    for r in rows:
        qpos_idx = f"{r.qpos_adr}" if r.qpos_width == 1 else f"{r.qpos_adr}..{r.qpos_adr + r.qpos_width - 1}"
        qvel_idx = f"{r.dof_adr}" if r.qvel_width == 1 else f"{r.dof_adr}..{r.dof_adr + r.qvel_width - 1}"
        lines.append(f"{r.name:<14}{r.kind:<7}{r.qpos_width:>5}{r.qvel_width:>5}   {qpos_idx:<13}{qvel_idx}")
    lines.append(pad(tr("sum"), 21) + f"{sum(r.qpos_width for r in rows):>5}{sum(r.qvel_width for r in rows):>5}"
                 f"   (model.nq = {model.nq}, model.nv = {model.nv})")
    return "\n".join(lines)


def qpos_slice(model: mujoco.MjModel, joint_name: str) -> slice:
    """The slice of ``data.qpos`` that holds joint ``joint_name`` (7 entries for a free joint)."""
    row = dof_table(model)[joint_id(model, joint_name)]
    return slice(row.qpos_adr, row.qpos_adr + row.qpos_width)


def qvel_slice(model: mujoco.MjModel, joint_name: str) -> slice:
    """The slice of ``data.qvel`` that holds joint ``joint_name`` (6 entries for a free joint)."""
    row = dof_table(model)[joint_id(model, joint_name)]
    return slice(row.dof_adr, row.dof_adr + row.qvel_width)


# --- joint axes in the world, and where they meet ----------------------------------------


def joint_axes_world(model: mujoco.MjModel, data: mujoco.MjData, joint_names: Sequence[str]) -> tuple[np.ndarray, np.ndarray]:
    """Anchor points (n, 3) in m and unit axis directions (n, 3) of hinge/slide joints, world frame.

    Read from ``data.xanchor`` and ``data.xaxis``, so call ``mujoco.mj_kinematics`` (or
    ``mj_forward``) after changing ``data.qpos``. Each axis is the line ``anchor + t * axis``.
    """
    check_data(model, data)
    ids = [joint_id(model, n) for n in _names("joint_names", joint_names)]
    if not ids:
        raise InputValueError("joint_names is empty")
    for name, j in zip(joint_names, ids):
        kind = joint_kind(model, j)
        if kind not in ("hinge", "slide"):
            raise InputValueError(f"joint {name!r} is a {kind} joint, which has no single axis")
    return data.xanchor[ids].copy(), data.xaxis[ids].copy()


def closest_point_to_lines(points, directions) -> tuple[np.ndarray, np.ndarray]:
    """The point x closest (least squares) to the lines p_i + t d_i, and each line's distance to it.

    With P_i = I - d_i d_iᵀ (unit d_i) the projector across line i, the squared distance of
    x to the line is |P_i (x - p_i)|², and minimising the sum gives the 3x3 system
    (Σ P_i) x = Σ P_i p_i. Returns (x, distances), both in the units of ``points`` (m).

    Raises ValueError for fewer than two lines, shapes other than (n, 3), NaN or inf,
    a zero direction, or lines that are all parallel (then no single closest point exists).
    """
    P = float_array("points", points)
    D = float_array("directions", directions)
    if P.ndim != 2 or P.shape[1] != 3:
        raise InputValueError(f"points must have shape (n, 3), got {P.shape}")
    if D.shape != P.shape:
        raise InputValueError(f"directions must have the same shape as points {P.shape}, got {D.shape}")
    if P.shape[0] < 2:
        raise InputValueError(f"need at least 2 lines to find a closest point, got {P.shape[0]}")
    if not (np.all(np.isfinite(P)) and np.all(np.isfinite(D))):
        raise InputValueError("points and directions must be finite (no NaN or inf)")
    norms = np.linalg.norm(D, axis=1)
    zero = np.flatnonzero(norms < 1e-12)
    if zero.size:
        raise InputValueError(f"direction {int(zero[0])} is the zero vector; a line needs a non-zero direction")
    D = D / norms[:, None]
    projectors = np.eye(3)[None, :, :] - D[:, :, None] * D[:, None, :]
    A = projectors.sum(axis=0)
    b = np.einsum("nij,nj->i", projectors, P)
    if np.linalg.eigvalsh(A)[0] < PARALLEL_TOL * P.shape[0]:
        raise InputValueError("the lines are (nearly) parallel, so there is no single closest point")
    x = np.linalg.solve(A, b)
    distances = np.linalg.norm(np.einsum("nij,nj->ni", projectors, x[None, :] - P), axis=1)
    return x, distances


def wrist_axes_centre(model: mujoco.MjModel, data: mujoco.MjData,
                 wrist_joints: Sequence[str] = ("j4", "j5", "j6")) -> tuple[np.ndarray, np.ndarray]:
    """The point closest to the wrist joints' axes (world, m) and each axis' distance to it (m)."""
    anchors, axes = joint_axes_world(model, data, wrist_joints)
    return closest_point_to_lines(anchors, axes)


def axis_angle_deg(u, v) -> float:
    """Angle between two direction vectors in degrees, atan2(|u x v|, u . v) (accurate near 0 and 180)."""
    a, b = float_array("u", u), float_array("v", v)
    if a.shape != (3,) or b.shape != (3,):
        raise InputValueError(f"u and v must be 3-vectors, got shapes {a.shape} and {b.shape}")
    if not (np.all(np.isfinite(a)) and np.all(np.isfinite(b))):
        raise InputValueError("u and v must be finite")
    if np.linalg.norm(a) < 1e-12 or np.linalg.norm(b) < 1e-12:
        raise InputValueError("u and v must be non-zero vectors")
    return math.degrees(math.atan2(np.linalg.norm(np.cross(a, b)), float(a @ b)))


def end_effector_dof(model: mujoco.MjModel, data: mujoco.MjData, site_name: str,
                     joint_names: Sequence[str] | None = None, tol: float = 1e-9) -> int:
    """How many independent ways the site can move right now: the rank of its 6 x n Jacobian.

    The Jacobian (rows: 3 linear, 3 angular velocity; columns: the named joints, or all
    hinges and slides) comes from ``mujoco.mj_jacSite``; singular values below ``tol`` times
    the largest count as zero. The kinematics are recomputed from ``data.qpos`` first
    (``mj_kinematics`` and ``mj_comPos``, which the Jacobian needs).
    """
    tol = positive_number("tol", tol)
    joints = scalar_joints(model, None if joint_names is None else list(joint_names))
    J = np.vstack(site_jacobian(model, data, site_name, joints))  # recomputes the kinematics first
    sv = np.linalg.svd(J, compute_uv=False)
    return int(np.sum(sv > tol * max(sv[0], 1e-300)))
