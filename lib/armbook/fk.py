"""Forward kinematics of a serial chain read from a MuJoCo model: q -> T_world_site.

The chain is the path from the world to a site (the tool). Each body on it sits at a fixed
offset from its parent and may turn about (or slide along) one joint axis; FK multiplies
these transforms in order, exactly the recursion MuJoCo's ``mj_kinematics`` performs. The
2-link arm's closed form is :mod:`armbook.planar`; FK for many configurations at once is
:mod:`armbook.fk_batch`. Angles in rad, lengths and positions in m.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import mujoco
import numpy as np

from armbook._checks import finite_vector, instance
from armbook.arm import ArmState
from armbook.errors import InputTypeError, InputValueError
from armbook.frames import make_transform
from armbook.joints import (
    Joint,
    check_q,
    joint_by_id,
    joint_limits,
    path_bodies,
    sample_q,
)
from armbook.models import check_data, check_model, names, site_id
from armbook.so3 import quat_to_mat, rot_axis, skew


@dataclass(frozen=True)
class ChainLink:
    """One body on the path from the world to the tool, with its (at most one) joint.

    ``p_parent_body``/``R_parent_body``: the body frame in its parent's frame at q = 0 (m);
    ``axis``/``anchor``: the joint axis (unit) and the point it passes through, in the body
    frame; ``q_ref``: the joint value at which the body sits at its modelled pose (qpos0).
    """

    body: str
    p_parent_body: np.ndarray
    R_parent_body: np.ndarray
    joint: str | None = None
    kind: str | None = None  # "hinge", "slide" or None for a rigid connection
    axis: np.ndarray | None = None
    anchor: np.ndarray | None = None
    q_ref: float = 0.0


@dataclass(frozen=True)
class KinematicChain:
    """The serial chain from the world to a site, read from a MuJoCo model.

    FK multiplies, for each body on the path, the fixed offset from its parent and then the
    joint's motion about (or along) its axis:

        T_world_site = Π_k [ T(p_k) R_k · T(a_k) Rot(axis_k, q_k - q_ref_k) T(-a_k) ] · T_body_site

    This is the same recursion MuJoCo's ``mj_kinematics`` performs, written out with 4x4
    transforms (:meth:`fk`) and in a vectorised form for many configurations (:meth:`fk_batch`).
    """

    links: tuple[ChainLink, ...]
    site: str
    p_body_site: np.ndarray
    R_body_site: np.ndarray
    joints: tuple[Joint, ...]

    @classmethod
    def from_model(cls, model: mujoco.MjModel, site: str) -> "KinematicChain":
        """The chain from the world to ``site``; every body on it may have at most one hinge or slide."""
        check_model(model)
        sid = site_id(model, site)
        body_names = names(model, "body")
        path = path_bodies(model, site)
        links = []
        for b in path:
            first, count = int(model.body_jntadr[b]), int(model.body_jntnum[b])
            common = dict(body=body_names[b], p_parent_body=model.body_pos[b].copy(),
                          R_parent_body=quat_to_mat(model.body_quat[b] / np.linalg.norm(model.body_quat[b])))
            if count == 0:
                links.append(ChainLink(**common))
                continue
            if count > 1:
                raise InputValueError(f"body {body_names[b]!r} has {count} joints; a chain allows at most one per body")
            joint = joint_by_id(model, first)  # raises for free and ball joints
            axis = model.jnt_axis[first] / np.linalg.norm(model.jnt_axis[first])
            links.append(ChainLink(**common, joint=joint.name, kind=joint.kind, axis=axis,
                                   anchor=model.jnt_pos[first].copy(), q_ref=float(model.qpos0[joint.qpos_adr])))
        joints = tuple(joint_by_id(model, int(model.body_jntadr[b])) for b in path if model.body_jntnum[b])
        return cls(tuple(links), site, model.site_pos[sid].copy(),
                   quat_to_mat(model.site_quat[sid] / np.linalg.norm(model.site_quat[sid])), joints)

    @property
    def n(self) -> int:
        """Number of joints in the chain."""
        return len(self.joints)

    @property
    def lower(self) -> np.ndarray:
        return joint_limits(list(self.joints))[0]

    @property
    def upper(self) -> np.ndarray:
        return joint_limits(list(self.joints))[1]

    def fk(self, q, *, fast: bool = True) -> np.ndarray:
        """T_world_site (4x4, m) for one joint vector q (rad / m), by chained homogeneous transforms.

        q must lie inside the joint ranges (JointRangeError otherwise); :meth:`fk_batch` with
        ``check_limits=False`` computes FK for the arm without limits. ``fast=False`` runs the
        readable loop below; the default, :meth:`_fk_fast`, gives the same bits (tested).
        """
        q, _ = check_q(list(self.joints), q)
        if fast is True:
            return self._fk_fast(q)
        if fast is not False:
            raise InputTypeError(f"fast must be True or False, got {fast!r}")
        T = np.eye(4)
        k = 0
        for link in self.links:
            T = T @ make_transform(link.R_parent_body, link.p_parent_body)
            if link.joint is None:
                continue
            value = q[k] - link.q_ref
            k += 1
            if link.kind == "hinge":
                T_joint = (make_transform(np.eye(3), link.anchor) @ make_transform(rot_axis(link.axis, value), np.zeros(3))
                           @ make_transform(np.eye(3), -link.anchor))
            else:
                T_joint = make_transform(np.eye(3), link.axis * value)
            T = T @ T_joint
        return T @ make_transform(self.R_body_site, self.p_body_site)

    @cached_property
    def _fk_pieces(self) -> tuple[list, np.ndarray]:
        """What :meth:`fk` builds again for every q, built once by the same calls: per link its fixed
        transform, and for a hinge the anchor shifts and K = [a]×, K² of :func:`armbook.so3.rot_axis`."""
        pieces = []
        for link in self.links:
            fixed = make_transform(link.R_parent_body, link.p_parent_body)
            if link.joint is None:
                pieces.append((fixed, None, None))
            elif link.kind == "hinge":
                a = finite_vector("axis", link.axis, 3)
                K = skew(a / np.linalg.norm(a))
                pieces.append((fixed, "hinge", (link.q_ref, make_transform(np.eye(3), link.anchor), K, K @ K,
                                                make_transform(np.eye(3), -link.anchor))))
            else:
                pieces.append((fixed, "slide", (link.q_ref, link.axis)))
        return pieces, make_transform(self.R_body_site, self.p_body_site)

    def _fk_fast(self, q: np.ndarray) -> np.ndarray:
        """:meth:`fk`'s product for a checked q, the same operations in the same order, the fixed pieces reused."""
        pieces, site = self._fk_pieces
        T = np.eye(4)
        k = 0
        for fixed, kind, joint in pieces:
            T = T @ fixed
            if kind is None:
                continue
            value = float(q[k] - joint[0])
            k += 1
            T_joint = np.eye(4)
            if kind == "hinge":
                _, shift, K, K2, unshift = joint
                T_joint[:3, :3] = np.eye(3) + np.sin(value) * K + (1.0 - np.cos(value)) * K2
                T_joint = shift @ T_joint @ unshift
            else:
                T_joint[:3, 3] = joint[1] * value
            T = T @ T_joint
        return T @ site

    def fk_batch(self, Q, *, check_limits: bool = True, with_rotation: bool = False):
        """Site positions for many joint vectors at once: Q (N, n) -> p_world (N, 3) in m.

        The same FK as :meth:`fk`, vectorised over the rows of Q (see :mod:`armbook.fk_batch`);
        ``with_rotation=True`` returns (p_world, R_world_site (N, 3, 3)). ``check_limits=False``
        accepts values outside the joint ranges (the no-limits workspace).
        """
        from armbook.fk_batch import fk_batch

        return fk_batch(self, Q, check_limits=check_limits, with_rotation=with_rotation)

    def sample_q(self, n: int, rng: np.random.Generator, *, limits: bool = True) -> np.ndarray:
        """``n`` joint vectors uniform within the joint ranges, (n, self.n): :func:`armbook.joints.sample_q`."""
        return sample_q(list(self.joints), n, rng, limits=limits)


def fk_mujoco(model: mujoco.MjModel, data: mujoco.MjData, chain: KinematicChain, q) -> np.ndarray:
    """T_world_site from MuJoCo itself: q into ``data`` through an :class:`armbook.arm.ArmState`, then read the site."""
    instance("chain", chain, KinematicChain, " (KinematicChain.from_model)")
    check_data(model, data)
    arm = ArmState(model, chain.site, [j.name for j in chain.joints], data)
    arm.update(q)
    return arm.site_transform()
