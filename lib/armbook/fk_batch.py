"""Forward kinematics for many configurations at once: the vectorised form of KinematicChain.fk.

:meth:`armbook.fk.KinematicChain.fk` multiplies 4x4 transforms for one q; this module does
the same recursion for N configurations with whole-array arithmetic: rotations are kept as a
(3, 3, N) stack, positions as (3, N), and a joint about a coordinate axis only mixes two
columns of R. It exists for speed (chapter 5 maps the workspace with millions of
configurations; the analytic IK checks its candidates with it) and gives the same numbers as
``fk`` to about 1e-15 m. Angles in rad, positions in m.
"""

from __future__ import annotations

import numpy as np

from armbook._checks import float_array
from armbook.errors import InputValueError

#: Configurations per block: about 3x faster than one block of a million on this machine.
BATCH_BLOCK = 16384


def fk_batch(chain, Q, *, check_limits: bool = True, with_rotation: bool = False):
    """Site positions for many joint vectors at once: Q (N, n) -> p_world (N, 3) in m.

    With ``with_rotation=True`` returns (p_world, R_world_site) with R of shape (N, 3, 3).
    Rotations are kept as a (3, 3, N) stack so that every step is a few whole-array
    multiplications; a joint about a coordinate axis only mixes two columns of R.
    ``check_limits=False`` accepts values outside the joint ranges (e.g. for the
    no-limits workspace); NaN and wrong shapes are always rejected.
    """
    Q = float_array("Q", Q)
    if Q.ndim != 2 or Q.shape[1] != chain.n:
        raise InputValueError(f"Q must have shape (N, {chain.n}) for joints {', '.join(j.name for j in chain.joints)}; got {Q.shape}")
    if not np.all(np.isfinite(Q)):
        raise InputValueError("Q must be finite; it contains NaN or inf")
    if check_limits:
        outside = (Q < chain.lower) | (Q > chain.upper)
        limited = np.array([j.limited for j in chain.joints])
        bad = np.flatnonzero((outside & limited).any(axis=0))
        if bad.size:
            raise InputValueError(f"Q has values outside the range of joint(s) {', '.join(chain.joints[i].name for i in bad)} "
                             "(pass check_limits=False to allow it)")
    p_world = np.empty((Q.shape[0], 3))
    R_world_site = np.empty((Q.shape[0], 3, 3)) if with_rotation else None
    for start in range(0, Q.shape[0], BATCH_BLOCK):  # blocks small enough to stay in cache
        stop = start + BATCH_BLOCK
        p_block, R_block = _fk_block(chain, Q[start:stop], with_rotation)
        p_world[start:stop] = p_block.T
        if with_rotation:
            R_world_site[start:stop] = np.moveaxis(R_block, 2, 0)
    return (p_world, R_world_site) if with_rotation else p_world


def _fk_block(chain, Q: np.ndarray, with_rotation: bool):
    """fk_batch's arithmetic for one block: p (3, N) and, if asked, R (3, 3, N)."""
    N = Q.shape[0]
    R = None  # (3, 3, N); None means the identity so far
    p = np.zeros((3, N))
    k = 0
    for link in chain.links:
        p += _rotate(R, link.p_parent_body, N)
        R = _times_constant(R, link.R_parent_body, N)
        if link.joint is None:
            continue
        value = Q[:, k] - link.q_ref
        k += 1
        if link.kind == "slide":
            p += _rotate(R, link.axis, N) * value
            continue
        has_anchor = bool(np.any(link.anchor))
        if has_anchor:
            p += _rotate(R, link.anchor, N)
        R = _times_axis_rotation(R, link.axis, value, N)
        if has_anchor:
            p -= _rotate(R, link.anchor, N)
    p += _rotate(R, chain.p_body_site, N)
    if not with_rotation:
        return p, None
    R = _times_constant(R, chain.R_body_site, N)
    R = np.broadcast_to(np.eye(3)[:, :, None], (3, 3, N)) if R is None else R
    return p, R


def _rotate(R, v: np.ndarray, N: int) -> np.ndarray:
    """R @ v for a (3, 3, N) stack and a constant 3-vector, as (3, N) (or (3, 1) if R is the identity)."""
    if R is None:
        return v.reshape(3, 1)
    return R[:, 0] * v[0] + R[:, 1] * v[1] + R[:, 2] * v[2]


def _times_constant(R, C: np.ndarray, N: int):
    """R @ C for a constant rotation C (skipped when C is the identity).

    A rotation matrix whose diagonal is 1 is the identity (its rows are unit vectors), so three
    float comparisons decide it; np.allclose here cost a third of an analytic IK solve.
    """
    if C[0, 0] >= 1.0 - 1e-15 and C[1, 1] >= 1.0 - 1e-15 and C[2, 2] >= 1.0 - 1e-15:
        return R
    if R is None:
        return np.repeat(C[:, :, None], N, axis=2)
    return np.einsum("ijn,jk->ikn", R, C)


_CYCLIC = {0: (1, 2), 1: (2, 0), 2: (0, 1)}


def _times_axis_rotation(R, axis: np.ndarray, theta: np.ndarray, N: int) -> np.ndarray:
    """R @ Rot(axis, theta) for a (3, 3, N) stack and N angles (rad)."""
    c, s = np.cos(theta), np.sin(theta)
    principal = np.flatnonzero(np.abs(axis) > 1 - 1e-15)
    if principal.size == 1:  # about ±X, ±Y or ±Z: only two columns of R change
        k = int(principal[0])
        if axis[k] < 0:
            s = -s
        i, j = _CYCLIC[k]
        if R is None:
            R = np.zeros((3, 3, N))
            R[k, k] = 1.0
            R[i, i], R[j, i], R[i, j], R[j, j] = c, s, -s, c
            return R
        col_i, col_j = R[:, i].copy(), R[:, j]
        R[:, i] = c * col_i + s * col_j
        R[:, j] = c * col_j - s * col_i
        return R
    x, y, z = axis  # a general axis: Rodrigues, R_joint = I + s K + (1 - c) K²
    K = np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])
    K2 = K @ K
    R_joint = np.eye(3)[:, :, None] + K[:, :, None] * s + K2[:, :, None] * (1 - c)
    if R is None:
        return R_joint
    return np.einsum("ijn,jkn->ikn", R, R_joint)


def _fk_broadcast(chain, q):
    """fk_batch's recursion for joint values that broadcast against each other, component first.

    ``q`` holds one array per joint; their shapes broadcast to a common shape S, and a joint's
    rotation is computed once per value it actually has (the analytic IK's 8 candidates share
    J1 in fours and J2, J3 in pairs). Returns p (3, *S) and R (3, 3, *S). A fast path for
    :mod:`armbook.ik_analytic_batch`; the tests check it against :func:`fk_batch`.
    """
    nd = max(np.ndim(v) for v in q)
    one = (1,) * nd
    R = None  # (3, 3, *s); None means the identity so far
    p = np.zeros((3,) + one)
    k = 0
    for link in chain.links:
        if np.any(link.p_parent_body):
            p = p + _rotate_b(R, link.p_parent_body, one)
        if not (link.R_parent_body[0, 0] >= 1.0 - 1e-15 and link.R_parent_body[1, 1] >= 1.0 - 1e-15
                and link.R_parent_body[2, 2] >= 1.0 - 1e-15):
            C = link.R_parent_body
            R = C.reshape((3, 3) + one) if R is None else np.einsum("ij...,jk->ik...", R, C)
        if link.joint is None:
            continue
        value = np.asarray(q[k], dtype=float)
        value = value.reshape((1,) * (nd - value.ndim) + value.shape) - link.q_ref
        k += 1
        if link.kind == "slide":
            p = p + _rotate_b(R, link.axis, one) * value
            continue
        has_anchor = bool(np.any(link.anchor))
        if has_anchor:
            p = p + _rotate_b(R, link.anchor, one)
        R = _times_axis_rotation_b(R, link.axis, value, one)
        if has_anchor:
            p = p - _rotate_b(R, link.anchor, one)
    p = p + _rotate_b(R, chain.p_body_site, one)
    C = chain.R_body_site
    if not (C[0, 0] >= 1.0 - 1e-15 and C[1, 1] >= 1.0 - 1e-15 and C[2, 2] >= 1.0 - 1e-15):
        R = C.reshape((3, 3) + one) if R is None else np.einsum("ij...,jk->ik...", R, C)
    R = np.eye(3).reshape((3, 3) + one) if R is None else R
    shape = np.broadcast_shapes(p.shape[1:], R.shape[2:])
    return np.broadcast_to(p, (3,) + shape), np.broadcast_to(R, (3, 3) + shape)


def _rotate_b(R, v: np.ndarray, one: tuple):
    """R @ v for a (3, 3, *s) stack and a constant 3-vector, as (3, *s); zero entries of v are skipped."""
    if R is None:
        return v.reshape((3,) + one)
    terms = [R[:, m] * v[m] for m in range(3) if v[m] != 0.0]
    if not terms:
        return np.zeros((3,) + one)
    total = terms[0]
    for term in terms[1:]:
        total += term
    return total


def _times_axis_rotation_b(R, axis: np.ndarray, theta: np.ndarray, one: tuple) -> np.ndarray:
    """R @ Rot(axis, theta), broadcasting R (3, 3, *s) against the angles theta (*t)."""
    c, s = np.cos(theta), np.sin(theta)
    principal = np.flatnonzero(np.abs(axis) > 1 - 1e-15)
    if principal.size == 1:  # about ±X, ±Y or ±Z: only two columns of R change
        k = int(principal[0])
        if axis[k] < 0:
            s = -s
        i, j = _CYCLIC[k]
        if R is None:
            out = np.zeros((3, 3) + c.shape)
            out[k, k] = 1.0
            out[i, i], out[j, i], out[i, j], out[j, j] = c, s, -s, c
            return out
        out = np.empty((3, 3) + np.broadcast_shapes(R.shape[2:], c.shape))
        col_i, col_j = R[:, i], R[:, j]
        tmp = np.multiply(col_j, s)
        np.multiply(col_i, c, out=out[:, i])
        out[:, i] += tmp  # c col_i + s col_j
        np.multiply(col_i, s, out=tmp)
        np.multiply(col_j, c, out=out[:, j])
        out[:, j] -= tmp  # c col_j - s col_i
        out[:, k] = R[:, k]
        return out
    x, y, z = axis  # a general axis: Rodrigues, R_joint = I + s K + (1 - c) K²
    K = np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])
    K2 = K @ K
    R_joint = np.eye(3).reshape((3, 3) + one) + K.reshape((3, 3) + one) * s + K2.reshape((3, 3) + one) * (1 - c)
    if R is None:
        return R_joint
    return np.einsum("ij...,jk...->ik...", R, R_joint)
