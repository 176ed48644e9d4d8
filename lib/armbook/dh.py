"""Denavit-Hartenberg (DH) parameters: one 4x4 transform per joint, from four numbers.

Standard (distal) DH, as in the chapter: frame i-1's z axis is joint i's axis, and

    T_{i-1,i} = Rot_z(θ_i) · Trans_z(d_i) · Trans_x(a_i) · Rot_x(α_i)

    a_i  (m)    distance between the axes z_{i-1} and z_i along their common normal x_i
    α_i  (rad)  angle from z_{i-1} to z_i about x_i
    d_i  (m)    distance from the origin of frame i-1 to the common normal, along z_{i-1}
    θ_i  (rad)  angle from x_{i-1} to x_i about z_{i-1}: θ_i = q_i + θ_offset_i for a hinge

so that T_dh0_dhn = T_01 T_12 ... T_(n-1)n. A robot's pose in the world adds two fixed
transforms, one before the first DH frame and one after the last:

    T_world_site(q) = T_world_dh0 · T_dh0_dhn(q) · T_dhn_site

:func:`dh_table_from_model` derives all of it from a MuJoCo model (the joint axes at q = 0),
so the numbers in the table are the model's, not typed in.

Many books (Craig's among them) use the *modified* (proximal) convention instead, with frame i
on joint i's own axis and the factors in the other order:

    T_{i-1,i} = Rot_x(α_{i-1}) · Trans_x(a_{i-1}) · Rot_z(θ_i) · Trans_z(d_i)

:func:`modified_dh_table` rewrites a standard table in that form (the same chain, the same
tool pose); :func:`fk_modified_dh_world` multiplies it out.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import mujoco
import numpy as np

from armbook._checks import finite_number, float_array, instance
from armbook.errors import InputValueError
from armbook.fk import KinematicChain
from armbook.frames import invert_transform, make_transform
from armbook.joints import Joint, check_q
from armbook.language import tr
from armbook.so3 import rot_axis

#: Lines closer than this (m), or axes more parallel than this (|sin| of their angle), count as
#: intersecting / parallel when the DH frames are placed.
GEOMETRY_TOL = 1e-9


def dh_transform(a: float, alpha: float, d: float, theta: float) -> np.ndarray:
    """T_{i-1,i} = Rot_z(θ) Trans_z(d) Trans_x(a) Rot_x(α) (a, d in m; α, θ in rad), written out:

        [[cθ, -sθ cα,  sθ sα, a cθ],
         [sθ,  cθ cα, -cθ sα, a sθ],
         [ 0,     sα,     cα,    d],
         [ 0,      0,      0,    1]]
    """
    a, alpha, d, theta = (finite_number(n, v) for n, v in (("a", a), ("alpha", alpha), ("d", d), ("theta", theta)))
    ct, st, ca, sa = math.cos(theta), math.sin(theta), math.cos(alpha), math.sin(alpha)
    return np.array([
        [ct, -st * ca, st * sa, a * ct],
        [st, ct * ca, -ct * sa, a * st],
        [0.0, sa, ca, d],
        [0.0, 0.0, 0.0, 1.0],
    ])


@dataclass(frozen=True)
class DHRow:
    """One row of a DH table: a, d in m; alpha, theta_offset in rad; θ = q + theta_offset."""

    a: float
    alpha: float
    d: float
    theta_offset: float = 0.0
    joint: str = ""

    def transform(self, q: float) -> np.ndarray:
        """T_{i-1,i} at joint value ``q`` (rad)."""
        return dh_transform(self.a, self.alpha, self.d, q + self.theta_offset)


@dataclass(frozen=True)
class DHTable:
    """A DH table plus the fixed transforms that place it in the world and on the tool.

    ``T_world_dh0``: the DH base frame (frame 0) in the world; ``T_dhn_site``: the tool site in
    the last DH frame. ``joints`` (optional) are the model's joints, used to check q's range.
    """

    rows: tuple[DHRow, ...]
    T_world_dh0: np.ndarray
    T_dhn_site: np.ndarray
    joints: tuple[Joint, ...] = ()
    site: str = ""

    @property
    def n(self) -> int:
        return len(self.rows)

    def lines(self) -> list[str]:
        """The table as text: a [m], alpha [deg], d [m], theta offset [deg], one line per joint."""
        # the column titles, aligned with the rows below (in Chinese too)
        out = [tr(" i  joint    a [m]  alpha [deg]    d [m]  theta offset [deg]")]
        for i, r in enumerate(self.rows, start=1):
            clean = lambda v, k: round(v, k) + 0.0  # noqa: E731  (no "-0.0")
            out.append(f"{i:>2} {r.joint:>6} {clean(r.a, 4):>8.4f} {clean(math.degrees(r.alpha), 2):>12.2f} "
                       f"{clean(r.d, 4):>8.4f} {clean(math.degrees(r.theta_offset), 2):>19.2f}")
        return out

    def __str__(self) -> str:
        return "\n".join(self.lines())


def _check_table_q(table: DHTable, q) -> np.ndarray:
    instance("table", table, DHTable, " (from dh_table_from_model)")
    return _check_q_for(table, q)


def _check_q_for(table, q) -> np.ndarray:
    """q (rad) checked against a (standard or modified) table: its joints' ranges, or its length."""
    if table.joints:
        q, _ = check_q(list(table.joints), q)
        return q
    q = float_array("q", q)
    if q.ndim != 1 or q.shape[0] != table.n:
        raise InputValueError(f"expected {table.n} joint values, one per DH row, got shape {q.shape}")
    if not np.all(np.isfinite(q)):
        raise InputValueError(f"joint values must be finite numbers, got {q}")
    return q


def fk_dh(table: DHTable, q) -> np.ndarray:
    """T_dh0_dhn(q) = Π_i dh_transform(a_i, α_i, d_i, q_i + θ_offset_i): the last DH frame
    (the "flange" end of the table) in the DH base frame (4x4, m). q in rad, checked against
    the table's joints (length, NaN, range)."""
    q = _check_table_q(table, q)
    T = np.eye(4)
    for row, value in zip(table.rows, q):
        T = T @ row.transform(value)
    return T


def fk_dh_world(table: DHTable, q) -> np.ndarray:
    """T_world_site(q) = T_world_dh0 · fk_dh(table, q) · T_dhn_site (4x4, m)."""
    T_table_q = fk_dh(table, q)  # checks table and q
    return table.T_world_dh0 @ T_table_q @ table.T_dhn_site


def dh_frames_world(table: DHTable, q) -> list[np.ndarray]:
    """The world poses of DH frames 0..n at q: [T_world_dh0, T_world_dh1, ..., T_world_dhn]."""
    q = _check_table_q(table, q)
    frames = [table.T_world_dh0.copy()]
    for row, value in zip(table.rows, q):
        frames.append(frames[-1] @ row.transform(value))
    return frames


# --- deriving the table from a model -------------------------------------------------------


def joint_axes_at_zero(chain: KinematicChain) -> tuple[list[np.ndarray], list[np.ndarray], np.ndarray]:
    """Every joint axis of ``chain`` as a world line (point, unit direction) at q = 0, and T_world_site.

    Walks the chain's bodies exactly as :meth:`KinematicChain.fk` does, reading the body offsets,
    joint anchors and axes the model holds; a joint at q = 0 is turned by -q_ref from its
    modelled pose (q_ref = qpos0, zero for the book's arms).
    """
    points, directions = [], []
    T = np.eye(4)
    for link in chain.links:
        T = T @ make_transform(link.R_parent_body, link.p_parent_body)
        if link.joint is None:
            continue
        if link.kind != "hinge":
            raise InputValueError(f"joint {link.joint!r} is a {link.kind}; this DH derivation handles hinge joints only")
        R = T[:3, :3]
        points.append(R @ link.anchor + T[:3, 3])
        directions.append(R @ link.axis)
        T = (T @ make_transform(np.eye(3), link.anchor) @ make_transform(rot_axis(link.axis, -link.q_ref), np.zeros(3))
             @ make_transform(np.eye(3), -link.anchor))
    return points, directions, T @ make_transform(chain.R_body_site, chain.p_body_site)


def _angle_about(u: np.ndarray, v: np.ndarray, axis: np.ndarray) -> float:
    """Signed angle (rad) that turns unit vector u into v about ``axis`` (both ⟂ axis)."""
    return math.atan2(float(np.cross(u, v) @ axis), float(u @ v))


def _common_normal(o_prev: np.ndarray, z_prev: np.ndarray, x_prev: np.ndarray | None, p: np.ndarray, z: np.ndarray):
    """Place DH frame i on the axis line (p, z) after frame i-1 (origin o_prev, axes z_prev, x_prev).

    Returns (origin_i, x_i, foot on z_prev). Skew axes: the unique common normal. Intersecting
    axes: x_i = ±(z_prev × z), the sign that keeps x_i closest to x_prev. Parallel axes: the
    normal through o_prev (so d_i = 0); coincident axes: x_i = x_prev.
    """
    w = p - o_prev
    cross = np.cross(z_prev, z)
    s = np.linalg.norm(cross)
    if s < GEOMETRY_TOL:  # parallel (or the same line)
        offset = w - (w @ z_prev) * z_prev
        a = np.linalg.norm(offset)
        if a < GEOMETRY_TOL:
            if x_prev is None:
                raise InputValueError("the first two joint axes are the same line: frame 1 is not defined")
            return o_prev.copy(), x_prev.copy(), o_prev.copy()
        return o_prev + offset, offset / a, o_prev.copy()
    # closest points o_prev + t z_prev and p + u z on the two lines
    b = float(z_prev @ z)
    denom = 1.0 - b * b
    t = float((w @ z_prev - b * (w @ z)) / denom)
    u = float((b * (w @ z_prev) - w @ z) / denom)
    foot_prev, foot = o_prev + t * z_prev, p + u * z
    gap = foot - foot_prev
    a = np.linalg.norm(gap)
    if a > GEOMETRY_TOL:
        return foot, gap / a, foot_prev
    x = cross / s
    if x_prev is not None and float(x @ x_prev) < -GEOMETRY_TOL:
        x = -x
    return foot, x, foot_prev


def dh_table_from_model(model: mujoco.MjModel, site: str = "end_effector") -> DHTable:
    """The standard DH table of the chain from the world to ``site``, derived from the model.

    The joint axes are read at q = 0 (:func:`joint_axes_at_zero`). Then, as the textbook recipe
    says: z_{i-1} is joint i's axis (pointing along its positive rotation); x_i lies on the common
    normal of z_{i-1} and z_i, from z_{i-1} to z_i (for intersecting axes along ±z_{i-1} × z_i,
    the sign closest to x_{i-1}; for frame 1, +z_0 × z_1);
    a_i, α_i, d_i, θ_offset_i are then measured between consecutive frames. Free choices:
    frame 0 sits at joint 1's anchor with x_0 = x_1 (so θ_offset_1 = 0), and the last frame n
    shares axes with frame n-1 at q = 0 (a_n = α_n = θ_offset_n = 0), its origin at the foot
    of the site on the last axis. Whatever is left between frame n and the site, and between
    the world and frame 0, goes into the two fixed transforms.
    """
    chain = KinematicChain.from_model(model, site)
    points, axes, T_world_site0 = joint_axes_at_zero(chain)
    n = len(axes)
    if n < 2:
        raise InputValueError(f"the chain to {site!r} has {n} joint(s); a DH table needs at least two")
    # frame 1 first (it fixes x_0), then frames 2..n-1
    origins, xs, feet = [None] * n, [None] * n, [None] * n  # index i holds frame i (0..n-1)
    origins[1], xs[1], feet[1] = _common_normal(points[0], axes[0], None, points[1], axes[1])
    xs[0], origins[0] = xs[1], points[0]
    for i in range(2, n):
        origins[i], xs[i], feet[i] = _common_normal(origins[i - 1], axes[i - 1], xs[i - 1], points[i], axes[i])
    # frame i has z_i = axes[i] (joint i+1's axis) for i < n; frame n reuses frame n-1's axes
    zs = list(axes)
    rows = []
    for i in range(1, n):
        z_prev, x_prev, o_prev = zs[i - 1], xs[i - 1], origins[i - 1]
        rows.append(DHRow(
            a=float((origins[i] - feet[i]) @ xs[i]),
            alpha=_angle_about(z_prev, zs[i], xs[i]),
            d=float((feet[i] - o_prev) @ z_prev),
            theta_offset=_angle_about(x_prev, xs[i], z_prev),
            joint=chain.joints[i - 1].name,
        ))
    z_last, o_last = zs[n - 1], origins[n - 1]
    d_n = float((T_world_site0[:3, 3] - o_last) @ z_last)
    rows.append(DHRow(a=0.0, alpha=0.0, d=d_n, theta_offset=0.0, joint=chain.joints[n - 1].name))
    T_world_dh0 = make_transform(np.column_stack([xs[0], np.cross(zs[0], xs[0]), zs[0]]), origins[0])
    T_world_dhn0 = make_transform(np.column_stack([xs[n - 1], np.cross(z_last, xs[n - 1]), z_last]), o_last + d_n * z_last)
    # T_dhn_site from the zero pose: the site and frame n both ride on the last link
    T_dhn_site = invert_transform(T_world_dhn0) @ T_world_site0
    T_dhn_site[np.abs(T_dhn_site) < 1e-15] = 0.0
    table = DHTable(tuple(rows), T_world_dh0, T_dhn_site, chain.joints, site)
    _check_zero_pose(table, T_world_site0)
    return table


def _check_zero_pose(table: DHTable, T_world_site0: np.ndarray) -> None:
    """The derived table must reproduce the model's site pose at q = 0 (a guard on the derivation)."""
    T = table.T_world_dh0
    for row in table.rows:
        T = T @ row.transform(0.0)
    err = np.abs(T @ table.T_dhn_site - T_world_site0).max()
    if err > 1e-9:
        raise RuntimeError(f"DH derivation does not reproduce the zero pose (error {err:.2e}); please report this model")


# --- the modified (proximal, Craig) convention --------------------------------------------------


def modified_dh_transform(a_prev: float, alpha_prev: float, d: float, theta: float) -> np.ndarray:
    """Modified (Craig) DH: T_{i-1,i} = Rot_x(α_{i-1}) Trans_x(a_{i-1}) Rot_z(θ_i) Trans_z(d_i).

    Frame i sits on joint i's own axis (z_i), where standard DH puts frame i-1 there. a_{i-1}, d_i
    in m; α_{i-1}, θ_i in rad. Written out:

        [[   cθ,    -sθ,   0,      a],
         [sθ cα,  cθ cα, -sα, -sα d],
         [sθ sα,  cθ sα,  cα,  cα d],
         [    0,      0,   0,      1]]
    """
    a, alpha, d, theta = (finite_number(n, v) for n, v in
                          (("a_prev", a_prev), ("alpha_prev", alpha_prev), ("d", d), ("theta", theta)))
    ct, st, ca, sa = math.cos(theta), math.sin(theta), math.cos(alpha), math.sin(alpha)
    return np.array([
        [ct, -st, 0.0, a],
        [st * ca, ct * ca, -sa, -sa * d],
        [st * sa, ct * sa, ca, ca * d],
        [0.0, 0.0, 0.0, 1.0],
    ])


@dataclass(frozen=True)
class ModifiedDHRow:
    """One row of a modified DH table: a_prev, d in m; alpha_prev, theta_offset in rad; θ = q + theta_offset."""

    a_prev: float
    alpha_prev: float
    d: float
    theta_offset: float = 0.0
    joint: str = ""

    def transform(self, q: float) -> np.ndarray:
        """T_{i-1,i} at joint value ``q`` (rad), modified convention."""
        return modified_dh_transform(self.a_prev, self.alpha_prev, self.d, q + self.theta_offset)


@dataclass(frozen=True)
class ModifiedDHTable:
    """A modified DH table with its two fixed transforms (world -> frame 0, frame n -> tool site)."""

    rows: tuple[ModifiedDHRow, ...]
    T_world_dh0: np.ndarray
    T_dhn_site: np.ndarray
    joints: tuple[Joint, ...] = ()
    site: str = ""

    @property
    def n(self) -> int:
        return len(self.rows)

    def lines(self) -> list[str]:
        """The table as text in Craig's column order: alpha_(i-1) [deg], a_(i-1) [m], d_i [m], theta offset [deg]."""
        # the column titles, aligned with the rows below (in Chinese too)
        out = [tr(" i  joint  alpha_(i-1) [deg]  a_(i-1) [m]  d_i [m]  theta offset [deg]")]
        for i, r in enumerate(self.rows, start=1):
            clean = lambda v, k: round(v, k) + 0.0  # noqa: E731  (no "-0.0")
            out.append(f"{i:>2} {r.joint:>6} {clean(math.degrees(r.alpha_prev), 2):>18.2f} {clean(r.a_prev, 4):>12.4f} "
                       f"{clean(r.d, 4):>8.4f} {clean(math.degrees(r.theta_offset), 2):>19.2f}")
        return out

    def __str__(self) -> str:
        return "\n".join(self.lines())


def modified_dh_table(table: DHTable) -> ModifiedDHTable:
    """The same chain in the modified convention: the standard product regrouped.

    Standard DH multiplies Rot_z(θ_i) Trans_z(d_i) · Trans_x(a_i) Rot_x(α_i) per joint; cutting
    the product between the z part and the x part of each row gives the modified rows

        row i = Rot_x(α_{i-1}) Trans_x(a_{i-1}) · Rot_z(θ_i) Trans_z(d_i),   α_0 = a_0 = 0,

    (Trans_x and Rot_x commute), and the last row's x part, Trans_x(a_n) Rot_x(α_n), moves
    into the tool transform. Frame i of the result lies on joint i's axis, as Craig places it;
    frame 0 and the tool pose are unchanged.
    """
    instance("table", table, DHTable, " (from dh_table_from_model)")
    rows, a_prev, alpha_prev = [], 0.0, 0.0
    for r in table.rows:
        rows.append(ModifiedDHRow(a_prev, alpha_prev, r.d, r.theta_offset, r.joint))
        a_prev, alpha_prev = r.a, r.alpha
    T_tail = make_transform(np.eye(3), [a_prev, 0.0, 0.0]) @ make_transform(rot_axis([1.0, 0.0, 0.0], alpha_prev), np.zeros(3))
    return ModifiedDHTable(tuple(rows), table.T_world_dh0.copy(), T_tail @ table.T_dhn_site, table.joints, table.site)


def fk_modified_dh_world(table: ModifiedDHTable, q) -> np.ndarray:
    """T_world_site(q) = T_world_dh0 · Π_i modified_dh_transform(a_{i-1}, α_{i-1}, d_i, q_i + θ_offset_i) · T_dhn_site
    (4x4, m); q in rad, checked against the table's joints (length, NaN, range)."""
    instance("table", table, ModifiedDHTable, " (from modified_dh_table)")
    q = _check_q_for(table, q)
    T = table.T_world_dh0
    for row, value in zip(table.rows, q):
        T = T @ row.transform(value)
    return T @ table.T_dhn_site
