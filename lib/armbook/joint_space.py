"""Joint angles modulo 2π inside the joint ranges: which copy of an angle a joint can take.

A hinge whose range spans more than a full turn (arm6's J6 at ±360°) holds two copies of most
angles; closed-form IK returns angles in [-π, π) that must be moved into the range, and
choosing between solutions must compare the copies nearest to where the arm is. Angles in rad.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from armbook._checks import finite_vector, float_array
from armbook.errors import InputValueError
from armbook.so3 import wrap_angle

#: A joint value this close outside its range (rad) counts as on the limit (and is clipped onto it).
LIMIT_SLACK = 1e-12


@dataclass(frozen=True)
class JointSpace:
    """What a solution needs to know about the joints: names, limits (rad) and motion weights.

    ``weights`` say how much moving each joint costs, for the "least_motion" selection; by
    default the mass (kg) each joint has to swing: the subtree mass of its body, read from the
    model, so the big base joints weigh more than the wrist.
    """

    names: tuple[str, ...]
    lower: np.ndarray
    upper: np.ndarray
    weights: np.ndarray

    def _angles(self, name: str, q) -> np.ndarray:
        q = float_array(name, q)
        n = len(self.names)
        if q.ndim not in (1, 2) or q.shape[-1] != n:
            raise InputValueError(f"{name} must have shape ({n},) or (N, {n}) for joints {', '.join(self.names)}, "
                                  f"got shape {q.shape}")
        if not np.all(np.isfinite(q)):
            raise InputValueError(f"{name} must be finite, got NaN or inf")
        return q

    def within(self, q) -> np.ndarray:
        """Per joint: is q inside [lower, upper] (with :data:`LIMIT_SLACK`)?"""
        q = self._angles("q", q)
        return (q >= self.lower - LIMIT_SLACK) & (q <= self.upper + LIMIT_SLACK)

    def into_range(self, q) -> np.ndarray:
        """Each angle moved by a multiple of 2π into its joint's range where possible.

        The value in [-π, π) is kept if it is inside the range; otherwise q ± 2π (and ± 4π) are
        tried. A joint whose range no alias reaches keeps its [-π, π) value (and breaks the limit).
        ``q`` may be one vector (n,) or a stack (N, n).
        """
        v = wrap_angle(self._angles("q", q))  # (n,) or (N, n)
        inside = (v >= self.lower - LIMIT_SLACK) & (v <= self.upper + LIMIT_SLACK)
        out = np.where(inside, np.clip(v, self.lower, self.upper), v)  # the usual case: v itself fits
        if inside.all():
            return out
        lower, upper = np.broadcast_to(self.lower, v.shape)[~inside], np.broadcast_to(self.upper, v.shape)[~inside]
        cands = v[~inside][:, None] + 2 * np.pi * np.array([1.0, -1.0, 2.0, -2.0])  # the other aliases, in order
        ok = (cands >= lower[:, None] - LIMIT_SLACK) & (cands <= upper[:, None] + LIMIT_SLACK)
        chosen = cands[np.arange(cands.shape[0]), np.argmax(ok, axis=1)]
        out[~inside] = np.where(ok.any(axis=1), np.clip(chosen, lower, upper), v[~inside])
        return out

    def nearest_alias(self, q, q_ref) -> np.ndarray:
        """The same joint angles, each moved by a multiple of 2π to lie as close as possible to
        ``q_ref`` while staying inside its range (J6's ±360° holds two copies of every angle).

        A value whose joint range holds no alias is left as it is.
        """
        q = finite_vector("q", q, len(self.names), f"the {len(self.names)} joints")
        q_ref = finite_vector("q_ref", q_ref, len(self.names), f"the {len(self.names)} joints")
        out = q.copy()
        for k in range(len(q)):
            best = None
            for m in range(-3, 4):
                cand = q[k] + 2 * math.pi * m
                if self.lower[k] - LIMIT_SLACK <= cand <= self.upper[k] + LIMIT_SLACK:
                    if best is None or abs(cand - q_ref[k]) < abs(best - q_ref[k]):
                        best = cand
            if best is not None:
                out[k] = min(max(best, self.lower[k]), self.upper[k])
        return out
