"""The workspace: every position the tool can reach.

A planar 2-link arm with link lengths L1 and L2 reaches exactly the annulus

    |L1 - L2| <= r <= L1 + L2,      r = sqrt(x² + z²)

(fully folded to fully stretched; lengths in m). Joint limits, self-collision and a third
link change that picture; :func:`quick_distance_test` is the rough screen the chapter
recommends for any arm, and it can only ever prove that a target is *unreachable*.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from armbook._checks import finite_vector, positive_length, whole_number
from armbook.errors import InputValueError
from armbook.language import tr

#: Points this close (m) to a boundary circle count as on it, so that round-off does not
#: turn a fully stretched arm's own tip into "unreachable".
BOUNDARY_TOL = 1e-12


def annulus_radii(L1: float, L2: float) -> tuple[float, float]:
    """(r_min, r_max) = (|L1 - L2|, L1 + L2) in m, for link lengths L1, L2 > 0 (m)."""
    L1, L2 = positive_length("L1", L1), positive_length("L2", L2)
    return abs(L1 - L2), L1 + L2


def annulus_radii_chain(lengths) -> tuple[float, float]:
    """(r_min, r_max) of a planar chain of links with free hinges, lengths in m (> 0).

    r_max = L_1 + ... + L_n (stretched); r_min = max(0, L_longest - (sum of the others)): the
    tip can come back to the shoulder unless one link is longer than all the others together.
    For two links this is |L1 - L2|, as :func:`annulus_radii` says.
    """
    lengths = finite_vector("lengths", lengths)
    if lengths.size == 0 or np.any(lengths <= 0):
        raise InputValueError(f"lengths must be link lengths > 0 m, got {lengths}")
    total = float(lengths.sum())
    return max(0.0, 2.0 * float(lengths.max()) - total), total


@dataclass(frozen=True)
class Reachability:
    """Whether a point is in a 2-link arm's annulus, and why."""

    reachable: bool
    r: float
    r_min: float
    r_max: float
    reason: str

    def __bool__(self) -> bool:
        return self.reachable


def reach_report(p, L1: float, L2: float) -> Reachability:
    """Decide if p = (x, z) in m is reachable by a 2-link arm and say why (distance vs radii)."""
    x, z = finite_vector("p", p, 2)
    r_min, r_max = annulus_radii(L1, L2)
    r = math.hypot(x, z)
    if r > r_max + BOUNDARY_TOL:
        return Reachability(False, r, r_min, r_max, tr("too far: r = {r:.3f} m > L1 + L2 = {r_max:.3f} m", r=r, r_max=r_max))
    if r < r_min - BOUNDARY_TOL:
        return Reachability(False, r, r_min, r_max, tr("too close: r = {r:.3f} m < |L1 - L2| = {r_min:.3f} m", r=r, r_min=r_min))
    return Reachability(True, r, r_min, r_max, tr("r = {r:.3f} m lies in [{r_min:.3f}, {r_max:.3f}] m", r=r, r_min=r_min, r_max=r_max))


def is_reachable_2link(p, L1: float, L2: float) -> bool:
    """True if p = (x, z) in m lies in the annulus |L1 - L2| <= r <= L1 + L2."""
    return reach_report(p, L1, L2).reachable


@dataclass(frozen=True)
class QuickVerdict:
    """Result of the distance screen: ``certainly_unreachable`` or "not ruled out"."""

    certainly_unreachable: bool
    distance: float
    total_length: float

    def __str__(self) -> str:
        if self.certainly_unreachable:
            return tr("certainly unreachable: the target is {distance:.3f} m from the base, "
                      "more than the {total:.3f} m of all links end to end",
                      distance=self.distance, total=self.total_length)
        return tr("not ruled out: {distance:.3f} m <= {total:.3f} m, but joint limits, "
                  "an inner hole or self-collision may still make it unreachable",
                  distance=self.distance, total=self.total_length)


def quick_distance_test(p_target, p_base, link_lengths) -> QuickVerdict:
    """The chapter's screen: if |p_target - p_base| > sum(link_lengths) the target is unreachable.

    Positions in m (any dimension, both the same), lengths in m. The test is necessary, not
    sufficient: passing it does not mean the target can be reached.
    """
    p_target = finite_vector("p_target", p_target)
    p_base = finite_vector("p_base", p_base, p_target.shape[0], f"p_target's {p_target.shape[0]} coordinates")
    lengths = [positive_length(f"link length {i + 1}", L) for i, L in enumerate(np.atleast_1d(link_lengths))]
    if not lengths:
        raise InputValueError("link_lengths must hold at least one length")
    distance = float(np.linalg.norm(p_target - p_base))
    total = float(sum(lengths))
    return QuickVerdict(distance > total + BOUNDARY_TOL, distance, total)


def raster_2link(n_steps: int, q_lower=(-math.pi, -math.pi), q_upper=(math.pi, math.pi), turns: int = 24) -> np.ndarray:
    """A joint-space path that sweeps q1 back and forth while q2 climbs slowly, shape (n_steps, 2).

    Moving along it fills the workspace row by row; used to "explore" the reachable set.
    """
    n_steps, turns = whole_number("n_steps", n_steps, 2), whole_number("turns", turns)
    s = np.linspace(0.0, 1.0, n_steps)
    lo, hi = finite_vector("q_lower", q_lower, 2), finite_vector("q_upper", q_upper, 2)
    if np.any(hi <= lo):
        raise InputValueError(f"q_upper must exceed q_lower for both joints, got {lo} and {hi}")
    q1 = lo[0] + (hi[0] - lo[0]) * (1 - np.abs(((s * turns) % 2) - 1))  # triangle wave
    q2 = lo[1] + (hi[1] - lo[1]) * s
    return np.column_stack([q1, q2])


# --- any arm: how far the tool can be from the shoulder ---------------------------------------


@dataclass(frozen=True)
class ReachBound:
    """The sphere around the shoulder that holds every position the tool can reach.

    ``joint``: the "shoulder", the last joint on the chain whose anchor stays put whatever the
    joints before it do (arm6: J2, which lies on the J1 axis); ``p_world``: that anchor (m);
    ``lengths``: the fixed distances (m) from it along the chain, anchor to anchor and then to
    the site (each pair of points sits in one body), plus the travel of any slide joint. By
    the triangle inequality the site is never farther than ``radius`` = their sum from
    ``p_world``, whatever the joints do.
    """

    joint: str
    p_world: np.ndarray
    lengths: tuple[float, ...]

    @property
    def radius(self) -> float:
        """The reach from the shoulder, sum of :attr:`lengths` (m)."""
        return float(sum(self.lengths))

    def distance(self, p_target) -> float:
        """|p_target - p_shoulder| (m)."""
        return float(np.linalg.norm(finite_vector("p_target", p_target, 3) - self.p_world))

    def quick_test(self, p_target) -> QuickVerdict:
        """:func:`quick_distance_test` of ``p_target`` from the shoulder with these lengths."""
        return quick_distance_test(p_target, self.p_world, self.lengths)


def reach_bound(model, site: str = "end_effector") -> ReachBound:
    """The :class:`ReachBound` of the chain from the world to ``site``, read from the model.

    The shoulder is found by moving the chain to qpos0 (clipped into the limits) and three
    seeded random in-limit configurations: it is the last joint whose anchor is the same in
    all of them. Every joint on the path counts.
    """
    from armbook.arm import ArmState  # the planar closed forms above need no MuJoCo

    arm = ArmState(model, site)
    rng = np.random.default_rng(0)
    configurations = [np.clip(np.zeros(arm.n), arm.lower, arm.upper), *rng.uniform(arm.lower, arm.upper, (3, arm.n))]
    anchors, sites = [], []
    for q in configurations:
        arm.update(q)
        anchors.append(arm.joint_anchors())
        sites.append(arm.site_position())
    k = 0
    while k + 1 < arm.n and all(np.allclose(A[k + 1], anchors[0][k + 1], atol=1e-9) for A in anchors):
        k += 1
    points = np.vstack([anchors[0][k:], sites[0]])
    steps = [float(s) for s in np.linalg.norm(np.diff(points, axis=0), axis=1) if s > 1e-12]
    slides = [max(abs(j.lower), abs(j.upper)) for j in arm.joints[k:] if j.kind == "slide"]
    return ReachBound(arm.names[k], anchors[0][k].copy(), tuple(steps + slides))
