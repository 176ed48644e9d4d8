"""The site Jacobian for many configurations at once, from the kinematic chain (no MuJoCo calls).

For a hinge k with world axis w_k through the world point a_k, the site at p moves with

    J_pos[:, k] = w_k × (p - a_k)      J_rot[:, k] = w_k

(a slide along w_k: J_pos[:, k] = w_k, J_rot[:, k] = 0), the same columns ``mj_jacSite`` gives.
:func:`jacobian_batch` runs the recursion of :meth:`armbook.fk.KinematicChain.fk` over N
configurations and records w_k and a_k as it passes each joint, so that one pass gives the site
poses and the Jacobians of all N. Inside, every quantity is kept with the configurations on the
last axis (R as (3, 3, N), J as (6, n, N)), so that each step is one whole-array operation
whatever N is; a joint about a coordinate axis only mixes two columns of R, and only the
non-zero components of a fixed offset are added. It exists for speed (the batched iterative
IK, :mod:`armbook.ik_batch`); the tests check it against MuJoCo's mj_jacSite. Units: m/rad
(position rows), rad/rad.
"""

from __future__ import annotations

import numpy as np

from armbook._checks import float_array, instance
from armbook.errors import InputTypeError, InputValueError
from armbook.fk import KinematicChain

_CYCLIC = {0: (1, 2), 1: (2, 0), 2: (0, 1)}


def jacobian_batch(chain: KinematicChain, Q, *, rotation: bool = True):
    """(p, R, J) for the rows of Q (N, n): site positions (N, 3) m, rotations (N, 3, 3) and the
    Jacobians (N, 6, n) [J_pos; J_rot] (``rotation=True``) or (N, 3, n) J_pos (then R is None).

    Q may lie outside the joint ranges (a solver's trial steps are clipped by the solver); NaN,
    inf and wrong shapes are rejected.
    """
    instance("chain", chain, KinematicChain, " (KinematicChain.from_model(model, site))")
    Q = float_array("Q", Q)
    if Q.ndim != 2 or Q.shape[1] != chain.n or Q.shape[0] == 0:
        raise InputValueError(f"Q must have shape (N, {chain.n}) for joints {', '.join(j.name for j in chain.joints)}; "
                              f"got {Q.shape}")
    if not np.all(np.isfinite(Q)):
        raise InputValueError("Q must be finite; it contains NaN or inf")
    if not isinstance(rotation, bool):
        raise InputTypeError(f"rotation must be True or False, got {rotation!r}")
    p, R, J = ChainPlan(chain).site_jacobians(np.ascontiguousarray(Q.T), rotation)
    return (np.moveaxis(p, 1, 0).copy(), None if R is None else np.moveaxis(R, 2, 0).copy(),
            np.moveaxis(J, 2, 0).copy())


def _offset(v: np.ndarray) -> list[tuple[int, float]]:
    """The non-zero components (index, value) of a fixed offset."""
    return [(c, np.float64(v[c])) for c in range(3) if v[c] != 0.0]


def _identity(C: np.ndarray) -> bool:
    """A rotation matrix whose diagonal is 1 is the identity (its rows are unit vectors)."""
    return bool(C[0, 0] >= 1.0 - 1e-15 and C[1, 1] >= 1.0 - 1e-15 and C[2, 2] >= 1.0 - 1e-15)


_EYE3 = np.eye(3)[:, :, None]


class ChainPlan:
    """The chain's links, read once into what each step of the recursion must do."""

    def __init__(self, chain: KinematicChain) -> None:
        self.n = chain.n
        self.steps = []
        for link in chain.links:
            R_const = None if _identity(link.R_parent_body) else link.R_parent_body
            joint = None
            if link.joint is not None:
                principal = np.flatnonzero(np.abs(link.axis) > 1 - 1e-15)
                axis = (int(principal[0]), float(np.sign(link.axis[principal[0]]))) if principal.size == 1 else None
                joint = (link.kind, axis, link.axis, link.anchor if np.any(link.anchor) else None, float(link.q_ref))
            self.steps.append((_offset(link.p_parent_body), R_const, joint))
        self.site_offset = _offset(chain.p_body_site)
        self.R_site = None if _identity(chain.R_body_site) else chain.R_body_site
        self.slides = np.array([j.kind == "slide" for j in chain.joints])
        self.any_slide = bool(self.slides.any())
        joints = [joint for _, _, joint in self.steps if joint is not None]
        self.q_ref = np.array([[joint[4]] for joint in joints])
        self.any_ref = bool(np.any(self.q_ref))
        # a turn about -X is a turn by -θ about +X: the sign goes into sin θ once, for all joints
        self.signs = np.array([[joint[1][1] if joint[1] is not None and joint[0] == "hinge" else 1.0] for joint in joints])

    def site_jacobians(self, Q: np.ndarray, rotation: bool):
        """(p (3, N), R (3, 3, N) or None, J (6 or 3, n, N)) for the columns of Q (n, N).

        R is kept as its three columns, each (3, N): a turn about a coordinate axis makes two new
        columns from two old ones.
        """
        N = Q.shape[1]
        theta = Q - self.q_ref if self.any_ref else Q
        C, S = np.cos(theta), np.sin(theta) * self.signs
        C3, S3 = np.repeat(C[:, None], 3, axis=1), np.repeat(S[:, None], 3, axis=1)  # (n, 3, N): no broadcast per step
        cols = list(np.repeat(_EYE3, N, axis=2))  # the identity's columns (its rows: it is symmetric), each (3, N)
        p = np.zeros((3, N))
        W, A = np.empty((self.n, 3, N)), np.empty((self.n, 3, N))  # world axes and axis points
        k = 0
        for offset, R_const, joint in self.steps:
            for c, v in offset:
                p = p + cols[c] * v
            if R_const is not None:
                cols = list(np.moveaxis(np.einsum("acn,cb->abn", np.stack(cols, axis=1), R_const), 1, 0))
            if joint is None:
                continue
            kind, principal, axis, anchor, _ = joint
            if principal is not None:
                W[k] = cols[principal[0]] if principal[1] > 0 else -cols[principal[0]]
            else:
                W[k] = np.einsum("can,c->an", np.stack(cols), axis)
            if kind == "slide":
                p = p + W[k] * Q[k]
                A[k] = p
                k += 1
                continue
            if anchor is not None:
                p = p + np.einsum("can,c->an", np.stack(cols), anchor)
            A[k] = p
            if principal is not None:  # about ±X, ±Y or ±Z: only two columns change
                i, j = _CYCLIC[principal[0]]
                c_k, s_k = C3[k], S3[k]
                cols[i], cols[j] = cols[i] * c_k + cols[j] * s_k, cols[j] * c_k - cols[i] * s_k
            else:
                cols = list(_turn(np.stack(cols, axis=1), axis, C[k], S[k]).swapaxes(0, 1))
            if anchor is not None:
                p = p - np.einsum("can,c->an", np.stack(cols), anchor)
            k += 1
        for c, v in self.site_offset:
            p = p + cols[c] * v
        L = np.subtract(p[None], A, out=A)                            # (n, 3, N): from each joint's axis to the site
        J = np.empty((6 if rotation else 3, self.n, N))
        J[0] = W[:, 1] * L[:, 2] - W[:, 2] * L[:, 1]
        J[1] = W[:, 2] * L[:, 0] - W[:, 0] * L[:, 2]
        J[2] = W[:, 0] * L[:, 1] - W[:, 1] * L[:, 0]
        if self.any_slide:
            J[:3, self.slides] = np.moveaxis(W[self.slides], 0, 1)
        if not rotation:
            return p, None, J
        J[3:] = W.transpose(1, 0, 2)
        if self.any_slide:
            J[3:, self.slides] = 0.0
        R = np.empty((3, 3, N))
        R[:, 0], R[:, 1], R[:, 2] = cols
        if self.R_site is not None:
            R = np.einsum("acn,cb->abn", R, self.R_site)
        return p, R, J


def _turn(R: np.ndarray, axis: np.ndarray, c: np.ndarray, s: np.ndarray) -> np.ndarray:
    """R @ Rot(axis, θ) for a stack R (3, 3, N), a general unit axis and N angles given by cos, sin."""
    x, y, z = axis  # a general axis: Rodrigues, R_joint = I + s K + (1 - c) K²
    K = np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])
    R_joint = np.eye(3)[:, :, None] + K[:, :, None] * s + (K @ K)[:, :, None] * (1 - c)
    return np.einsum("acn,cbn->abn", R, R_joint)
