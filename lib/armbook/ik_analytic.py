"""Closed-form inverse kinematics of the 6-axis arm: all (up to 8) answers for one tool pose.

arm6 has a *spherical wrist*: the axes of J4, J5 and J6 meet in one point, the wrist centre.
Pieper's observation is that such an arm splits into two small problems:

1. **Position.** The wrist joints turn the tool about the wrist centre but never move the
   centre itself, so the centre follows from the target alone:

       p_wc = p_tcp - R_world_flange · p_flange_tcp

   (the tool offset, read from the model, taken back along the tool). J1, J2 and J3 must
   put the wrist centre there: J1 turns the arm's vertical plane towards it (two ways: the
   forearm facing it, "front", or turned half a turn and leaning back over, "back"), and in
   that plane the upper arm (shoulder to elbow, length a) and the forearm (elbow to wrist
   centre, length b) form a triangle. The law of cosines gives the elbow angle, two ways
   (elbow up / down):

       cos θ₂ = (r² - a² - b²) / (2ab),     θ₁ = atan2(u, w) - atan2(b sin θ₂, a + b cos θ₂)

   where (u, w) is the wrist centre seen from the shoulder in the arm's plane and r = |(u, w)|.
   The forearm is not a straight bar along the J3 frame's axis: the wrist centre sits at
   (-0.28, 0, 0.03) m from the elbow in the J3 frame, so the elbow angle of the triangle is
   θ₂ = q3 + φ with φ = atan2(-0.28, 0.03), the direction of that offset. (Likewise a
   sideways shoulder-to-elbow offset would give θ₁ = q2 + ψ; in arm6 ψ = 0.)

2. **Orientation.** With J1..J3 known, R_world_link3 is known, and the wrist must supply the
   rest: Rx(q4) Ry(q5) Rx(q6) = R_world_link3ᵀ R_world_flange, an X-Y-X Euler-angle problem
   with two answers, (q4, q5, q6) and (q4 + π, -q5, q6 + π) (wrist "no flip" / "flip").

2 x 2 x 2 = 8 candidate solutions. Each is checked by forward kinematics and flagged when it
breaks a joint limit (angles are first moved into a joint's range by ±2π where that is
possible: J6 has ±360°). Degenerate poses are reported, never hidden: with J5 = 0 (wrist
singularity) only q4 + q6 is fixed, so one representative is returned per arm branch; with the
wrist centre on the J1 axis (shoulder singularity) J1 is arbitrary; an unreachable wrist centre
gives no solutions and a reason.

Every length, offset and axis comes from the MJCF model (through
:class:`armbook.fk.KinematicChain`); :class:`SphericalWristIK` checks that the model has this
structure and refuses one that does not. Angles in rad, lengths in m.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import mujoco
import numpy as np

from armbook._checks import finite_number, finite_vector
from armbook.errors import InputValueError
from armbook.fk import KinematicChain
from armbook.frames import check_transform, make_transform
from armbook.models import body_id
from armbook.joint_space import JointSpace
from armbook.language import N_, tr
from armbook.so3 import check_rotation, rot_x, rot_y, rot_z, wrap_angle

#: |sin q5| below this is the wrist singularity (J4 and J6 axes aligned).
WRIST_SINGULAR = 1e-9
#: Horizontal distance (m) of the wrist centre from the J1 axis below which J1 is arbitrary.
SHOULDER_SINGULAR = 1e-9
#: How far past ±1 the elbow cosine may be (rounding) before the wrist centre counts as out of reach.
ELBOW_COS_SLACK = 1e-10

_EXPECTED_AXES = ("z", "y", "y", "x", "y", "x")
_UNIT = {"x": np.array([1.0, 0.0, 0.0]), "y": np.array([0.0, 1.0, 0.0]), "z": np.array([0.0, 0.0, 1.0])}


@dataclass(frozen=True, eq=False)
class Solution:
    """One closed-form answer: joint values ``q`` (rad), whether they respect every limit,
    which branch they are, and the forward-kinematics check.

    ``branch`` reads like "front, elbow up, no flip", from the three labels: ``shoulder``
    "front" (the arm's forearm side, -X of link1, faces the wrist centre) or "back" (turned half
    a turn, leaning back over); ``elbow`` "up" or "down" (the elbow above or below the straight
    line from the shoulder to the wrist centre); ``wrist`` "no flip" (q5 < 0), "flip" (q5 > 0) or
    "J5 = 0" (the wrist singularity, one representative). ``fk_error`` is the largest entry of
    |FK(q) - T_target| (position entries in m, rotation entries dimensionless), computed by
    :meth:`KinematicChain.fk_batch`. ``limit_breaks`` names the joints outside their ranges.
    """

    q: np.ndarray
    within_limits: bool
    branch: str
    fk_error: float
    limit_breaks: tuple[str, ...] = ()
    shoulder: str = "front"
    elbow: str = "up"
    wrist: str = "no flip"
    space: JointSpace | None = field(default=None, repr=False, compare=False)

    def describe(self) -> str:
        """One line: branch, q in degrees, and the limits it breaks."""
        q_deg = ", ".join(f"{math.degrees(v) + 0.0:7.1f}" for v in np.round(self.q, 10))
        status = tr("within limits") if self.within_limits else tr("breaks {joints}", joints=", ".join(self.limit_breaks))
        return tr("{branch:<26} q = ({q}) deg  {status}", branch=self.branch, q=q_deg, status=status)


@dataclass(frozen=True)
class AnalyticIK:
    """All closed-form solutions for one target pose, and what happened.

    ``reason`` is a sentence for a human (how many solutions, how many respect the limits,
    or why there are none); ``degenerate`` lists the special cases met ("wrist singularity",
    "shoulder singularity", "elbow boundary"), empty for an ordinary pose.
    """

    target: np.ndarray
    solutions: list[Solution]
    reason: str
    wrist_centre: np.ndarray
    degenerate: tuple[str, ...] = ()

    @property
    def reachable(self) -> bool:
        return bool(self.solutions)

    @property
    def valid(self) -> list[Solution]:
        """The solutions that respect every joint limit."""
        return [s for s in self.solutions if s.within_limits]

    def __len__(self) -> int:
        return len(self.solutions)

    def __str__(self) -> str:
        lines = [self.reason] + [f"  {k}: {s.describe()}" for k, s in enumerate(self.solutions)]
        return "\n".join(lines)


class SphericalWristIK:
    """Closed-form IK for an arm shaped like arm6, with every dimension read from the model.

    The structure it needs (checked in the constructor, ValueError otherwise): six hinges
    about +Z, +Y, +Y, +X, +Y, +X of their bodies (turret, shoulder, elbow, forearm roll,
    wrist pitch, tool roll), no fixed rotations between the arm's bodies, all links in the
    arm's vertical plane (no sideways offsets), and J4, J5, J6 through one point (the bodies
    of J5 and J6 sit at J4's origin). The base may stand anywhere: the pose of the J1 frame in
    the world is read from the model when the solver is made (make a new solver after moving
    the base).
    """

    def __init__(self, model: mujoco.MjModel, site: str = "end_effector") -> None:
        self.model = model
        self.site = site
        self.chain = KinematicChain.from_model(model, site)
        joint_links = [link for link in self.chain.links if link.joint is not None]
        problems = []
        if len(joint_links) != 6:
            problems.append(f"the chain to {site!r} has {len(joint_links)} joints, not 6")
        else:
            for k, (link, axis) in enumerate(zip(joint_links, _EXPECTED_AXES)):
                if link.kind != "hinge" or not np.allclose(link.axis, _UNIT[axis], atol=1e-12):
                    problems.append(f"joint {link.joint} should be a hinge about +{axis.upper()}")
                if np.any(np.abs(link.anchor) > 1e-12):
                    problems.append(f"joint {link.joint} should pass through its body's origin")
                if k > 0 and not np.allclose(link.R_parent_body, np.eye(3), atol=1e-12):
                    problems.append(f"body {link.body} should not be rotated against its parent")
                if k > 0 and abs(link.p_parent_body[1]) > 1e-12:
                    problems.append(f"body {link.body} has a sideways (y) offset")
            for link in joint_links[4:]:
                if np.any(np.abs(link.p_parent_body) > 1e-12):
                    problems.append(f"body {link.body} should sit at the wrist centre (J4's origin): no spherical wrist")
            after_j1 = self.chain.links[self.chain.links.index(joint_links[0]) + 1:]
            extra = [link.body for link in after_j1 if link.joint is None]
            if extra:
                problems.append(f"rigid bodies inside the arm ({', '.join(extra)}) are not supported")
        if problems:
            raise InputValueError(f"{model_name(model)} is not a 6-axis arm with a spherical wrist: " + "; ".join(problems))

        # The J1 frame (link1's frame at q1 = 0) in the world: the fixed transforms up to link1.
        T_world_j1 = np.eye(4)
        for link in self.chain.links:
            T_world_j1 = T_world_j1 @ make_transform(link.R_parent_body, link.p_parent_body)
            if link.joint is not None:
                break
        self.T_world_j1 = T_world_j1
        self.T_j1_world = np.linalg.inv(T_world_j1)
        l2, l3, l4 = joint_links[1], joint_links[2], joint_links[3]
        #: Shoulder (J2 axis point) in the J1 frame: (s_x, 0, s_z).
        self.p_j1_shoulder = l2.p_parent_body.copy()
        e, f = l3.p_parent_body, l4.p_parent_body
        #: Upper arm: J2 to J3, length a (m), direction ψ from the link2 z-axis towards x.
        self.a, self.psi = math.hypot(e[0], e[2]), math.atan2(e[0], e[2])
        #: Forearm: J3 to the wrist centre, length b (m), direction φ in the link3 frame.
        self.b, self.phi = math.hypot(f[0], f[2]), math.atan2(f[0], f[2])
        #: The tool offset: TCP in the flange (link6) frame, and its rotation.
        self.p_flange_tcp = self.chain.p_body_site.copy()
        self.R_flange_tcp = self.chain.R_body_site.copy()
        self.q_ref = np.array([link.q_ref for link in joint_links])
        masses = np.array([model.body_subtreemass[body_id(model, link.body)] for link in joint_links])
        self.space = JointSpace(tuple(j.name for j in self.chain.joints), self.chain.lower, self.chain.upper, masses)

    # --- the two sub-problems -------------------------------------------------------------

    def wrist_centre(self, T_world_tcp) -> np.ndarray:
        """p_wc = p_tcp - R_world_flange p_flange_tcp: the wrist centre (world, m) for a TCP pose."""
        return self._wrist_centre(check_transform(T_world_tcp, "T_world_tcp"))[0]

    def _wrist_centre(self, T: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(p_world_wc, R_world_flange) for a checked 4x4 TCP pose T."""
        R_world_flange = T[:3, :3] @ self.R_flange_tcp.T
        return T[:3, 3] - R_world_flange @ self.p_flange_tcp, R_world_flange

    def arm_solutions(self, p_j1_wc, q1_hint: float = 0.0):
        """J1, J2, J3 (rad) that put the wrist centre at ``p_j1_wc`` (J1 frame, m).

        Returns (list of (q1, q2, q3, shoulder, elbow), notes, reason-if-empty).
        """
        return self._arm_solutions(finite_vector("p_j1_wc", p_j1_wc, 3), finite_number("q1_hint", q1_hint, "rad"))

    def _arm_solutions(self, p_j1_wc: np.ndarray, q1_hint: float):
        x, y, z = p_j1_wc
        rho = math.hypot(x, y)
        notes = []
        if rho < SHOULDER_SINGULAR:
            q1_options = [(q1_hint, "front")]
            notes.append("shoulder singularity")
        else:
            q1_front = math.atan2(-y, -x)  # link1's -X (the arm's front) faces the wrist centre
            q1_options = [(q1_front, "front"), (wrap_angle(q1_front + math.pi), "back")]
        s_x, s_z = self.p_j1_shoulder[0], self.p_j1_shoulder[2]
        a, b = self.a, self.b
        out = []
        r_seen = None
        for q1, shoulder in q1_options:
            u = math.cos(q1) * x + math.sin(q1) * y - s_x
            w = z - s_z
            r2 = u * u + w * w
            r_seen = math.sqrt(r2)
            c = (r2 - a * a - b * b) / (2 * a * b)
            if abs(c) > 1 + ELBOW_COS_SLACK:
                continue
            c = min(1.0, max(-1.0, c))
            theta2_abs = math.acos(c)
            elbows = [theta2_abs, -theta2_abs]
            if theta2_abs < 1e-9 or math.pi - theta2_abs < 1e-9:
                elbows = elbows[:1]
                if "elbow boundary" not in notes:
                    notes.append("elbow boundary")
            for theta2 in elbows:
                theta1 = math.atan2(u, w) - math.atan2(b * math.sin(theta2), a + b * math.cos(theta2))
                q2 = theta1 - self.psi
                q3 = theta2 - self.phi + self.psi
                up = u * math.sin(theta2) > 0 if abs(u) > 1e-12 else theta2 < 0
                out.append((q1, q2, q3, shoulder, "up" if up else "down"))
        reason = ""
        if not out:
            reason = tr("no solution: the wrist centre is {r:.3f} m from the shoulder (J2 axis), but upper arm "
                        "({a:.3f} m) and forearm ({b:.3f} m) only reach distances from {r_min:.3f} to {r_max:.3f} m",
                        r=r_seen, a=a, b=b, r_min=abs(a - b), r_max=a + b)
        return out, notes, reason

    @staticmethod
    def wrist_solutions(M, q4_hint: float = 0.0):
        """(q4, q5, q6) with Rx(q4) Ry(q5) Rx(q6) = M (rad), and whether the wrist is singular
        (see :meth:`_wrist_solutions`); M must be a rotation matrix."""
        return SphericalWristIK._wrist_solutions(check_rotation(M, "M"), finite_number("q4_hint", q4_hint, "rad"))

    @staticmethod
    def _wrist_solutions(M: np.ndarray, q4_hint: float):
        """(q4, q5, q6) with Rx(q4) Ry(q5) Rx(q6) = M (rad), and whether the wrist is singular.

        From the product: M[0,0] = cos q5, (M[0,1], M[0,2]) = sin q5 (sin q6, cos q6) and
        (M[1,0], M[2,0]) = sin q5 (sin q4, -cos q4). q5 = atan2(±|sin q5|, M[0,0]), q4 from the
        first column, and q6 from what is left, Rx(q6) = Ry(q5)ᵀ Rx(q4)ᵀ M, so that the three
        angles always multiply back to M even when sin q5 is tiny.
        """
        s5 = math.hypot(M[0, 1], M[0, 2])
        singular = s5 < WRIST_SINGULAR
        out = []
        for sign in ((1.0,) if singular else (1.0, -1.0)):
            q5 = math.atan2(sign * s5, M[0, 0])
            q4 = q4_hint if singular else math.atan2(sign * M[1, 0], -sign * M[2, 0])
            N = rot_y(q5).T @ rot_x(q4).T @ M
            q6 = math.atan2(N[2, 1], N[1, 1])
            out.append((q4, q5, q6))
        return out, singular

    # --- the whole solve ------------------------------------------------------------------

    def solve(self, T_world_tcp, q_hint=None) -> AnalyticIK:
        """Every closed-form solution for the TCP pose ``T_world_tcp`` (4x4, m), verified by FK.

        ``q_hint`` (6 angles, rad; default zeros) only matters in degenerate cases: it gives the
        free J1 (wrist centre on the J1 axis) and the free J4 (J5 = 0). Solutions come in a
        fixed order: shoulder front before back, elbow up before down, no flip before flip.
        """
        T = check_transform(T_world_tcp, "T_world_tcp")
        hint = np.zeros(6) if q_hint is None else finite_vector("q_hint", q_hint, 6)
        p_world_wc, R_world_flange = self._wrist_centre(T)
        R_j1_world, p_j1_world = self.T_j1_world[:3, :3], self.T_j1_world[:3, 3]
        p_j1_wc = R_j1_world @ p_world_wc + p_j1_world  # the wrist centre seen from the J1 frame
        R_j1_flange = R_j1_world @ R_world_flange
        hint_rel = hint - self.q_ref
        arms, notes, reason = self._arm_solutions(p_j1_wc, float(hint_rel[0]))
        if not arms:
            return AnalyticIK(T, [], reason, p_world_wc, tuple(notes))
        solutions = self._verified(T, self._candidates(arms, R_j1_flange, hint_rel[3], notes))
        if "shoulder singularity" in notes and not any(s.within_limits for s in solutions):
            solutions = self._free_j1(T, arms, R_j1_flange, hint_rel, notes) or solutions
        return AnalyticIK(T, solutions, _summary(solutions, notes), p_world_wc, tuple(n for n in notes if n in DEGENERACIES))

    def _candidates(self, arms, R_j1_flange: np.ndarray, q4_hint: float, notes: list[str]) -> list:
        """(q relative to q_ref, shoulder, elbow, wrist) for every arm branch and its wrist solutions, in branch order."""
        candidates = []
        for q1, q2, q3, shoulder, elbow in arms:
            R_j1_link3 = rot_z(q1) @ rot_y(q2 + q3)
            wrists, singular = self._wrist_solutions(R_j1_link3.T @ R_j1_flange, q4_hint)
            if singular and "wrist singularity" not in notes:
                notes.append("wrist singularity")
            for q4, q5, q6 in wrists:
                wrist = "J5 = 0" if singular else ("flip" if q5 > 0 else "no flip")
                candidates.append(([q1, q2, q3, q4, q5, q6], shoulder, elbow, wrist))
        return sorted(candidates, key=lambda c: _BRANCH_ORDER[c[1]] + _BRANCH_ORDER[c[2]] + _BRANCH_ORDER[c[3]])

    def _verified(self, T: np.ndarray, candidates: list) -> list[Solution]:
        """The candidates moved into the joint ranges, checked by FK and against the limits."""
        Q = self.space.into_range(np.array([c[0] for c in candidates]) + self.q_ref)
        p_fk, R_fk = self.chain.fk_batch(Q, check_limits=False, with_rotation=True)
        errors = np.maximum(np.abs(p_fk - T[:3, 3]).max(axis=1), np.abs(R_fk - T[:3, :3]).max(axis=(1, 2)))
        inside = self.space.within(Q)
        solutions = []
        for k, (_, shoulder, elbow, wrist) in enumerate(candidates):
            breaks = tuple(n for n, ok in zip(self.space.names, inside[k]) if not ok)
            solutions.append(Solution(Q[k], not breaks, f"{shoulder}, elbow {elbow}, {wrist}", float(errors[k]),
                                      breaks, shoulder, elbow, wrist, self.space))
        return solutions

    def _free_j1(self, T, arms, R_j1_flange, hint_rel, notes: list[str]) -> list[Solution]:
        """At the shoulder singularity J1 is free (J2 and J3 do not depend on it): the J1 nearest
        the hint, on a 1° grid over J1's range, for which some solution keeps every limit."""
        lower, upper = self.space.lower[0] - self.q_ref[0], self.space.upper[0] - self.q_ref[0]
        grid = np.arange(lower, upper + 1e-12, math.radians(1.0))
        for q1 in grid[np.argsort(np.abs(grid - hint_rel[0]), kind="stable")]:
            moved = [(float(q1), q2, q3, shoulder, elbow) for _, q2, q3, shoulder, elbow in arms]
            solutions = self._verified(T, self._candidates(moved, R_j1_flange, hint_rel[3], []))
            if any(s.within_limits for s in solutions):
                notes.append(tr("J1 = {q1:.1f} deg chosen", q1=math.degrees(q1 + self.q_ref[0])))
                return solutions
        return []


#: The special cases a solve may meet (:attr:`AnalyticIK.degenerate`).
DEGENERACIES = ("wrist singularity", "shoulder singularity", "elbow boundary")

_BRANCH_ORDER = {"front": 0, "back": 4, "up": 0, "down": 2, "no flip": 0, "flip": 1, "J5 = 0": 0}


#: What each special case means, for the reason (:func:`_summary`); shown through tr().
_NOTES = {
    "wrist singularity": N_("J5 = 0 in some arm branch (wrist singularity): there J4 and J6 turn about the same "
                            "axis, so only q4 + q6 is fixed and one representative split is returned instead of "
                            "two wrist solutions (J4 taken from q_hint)"),
    "shoulder singularity": N_("the wrist centre lies on the J1 axis (shoulder singularity): any J1 works "
                               "(J1 is free); J1 is taken from q_hint, or, when no solution keeps the limits there, "
                               "the J1 nearest to it that gives one, and the back branch is not listed separately"),
    "elbow boundary": N_("the arm is fully stretched or folded (elbow boundary): elbow up and down coincide"),
}


def _summary(solutions: list[Solution], notes: list[str]) -> str:
    n_valid = sum(s.within_limits for s in solutions)
    if len(solutions) == 1:
        text = tr("{n} solution, {n_valid} within the joint limits", n=len(solutions), n_valid=n_valid)
    else:
        text = tr("{n} solutions, {n_valid} within the joint limits", n=len(solutions), n_valid=n_valid)
    for note in notes:
        text = tr("{text}; {note}", text=text, note=tr(_NOTES[note]) if note in _NOTES else note)
    return text


def model_name(model: mujoco.MjModel) -> str:
    """The model's name from its MJCF <mujoco model="..."> attribute (for messages)."""
    try:
        return repr(model.names[: model.names.index(b"\0")].decode() or "the model")
    except Exception:  # pragma: no cover - names buffer always starts with the model name
        return "the model"


def analytic_ik(model: mujoco.MjModel, T_world_tcp, *, site: str = "end_effector", q_hint=None) -> AnalyticIK:
    """All closed-form solutions for ``T_world_tcp`` (4x4) of ``site``: :meth:`SphericalWristIK.solve`.

    Builds the solver each call (about a fifth of a millisecond); keep a
    :class:`SphericalWristIK` to solve many poses.
    """
    return SphericalWristIK(model, site).solve(T_world_tcp, q_hint)
