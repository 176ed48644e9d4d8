"""Chapter 7's studies: σ_min and the two steps along a path into a singularity, and arm6's singular poses.

The concept (singular values, the pinv and DLS steps) is :mod:`armbook.singularity`; this
module holds what the chapter measures with it: the sweep of the 3-link arm towards its
stretched pose, q = (ε, -ε, ε/2), and the three classic singular configurations of the 6-axis
arm, computed from its geometry. Angles in rad, lengths in m.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import mujoco
import numpy as np

from armbook._checks import finite_number, finite_vector
from armbook.arm import ArmState
from armbook.errors import InputValueError
from armbook.jacobian import PLANE_ROWS, motion_plane, task_rows
from armbook.joints import Joint, check_q, path_joints
from armbook.language import N_, pad, tr
from armbook.singularity import (
    PINV_RCOND,
    adaptive_damping,
    adaptive_dls_step,
    dls_step,
    pinv_step,
    sigma_min,
    singular_values,
)
from armbook.so3 import wrap_angle

#: The chapter's sweep on models/planar_3link.xml: q = (ε, -ε, ε/2), Δx along +Z, λ = 0.02.
SWEEP_EPS = (0.3, 0.1, 0.03, 0.01, 0.003, 0.001)
SWEEP_DX = (0.0, 0.0, 0.01)
SWEEP_LAMBDA = 0.02
#: Adaptive damping on the same sweep: no damping above σ₀ = 0.04 m/rad, λ rising to 0.02 m/rad at σ_min = 0.
#: The sweep is extended by two less-bent poses (ε = 1 and 0.5 rad), so that σ_min also lies above σ₀.
ADAPTIVE_THRESHOLD = 0.04
ADAPTIVE_EPS = (1.0, 0.5) + SWEEP_EPS


# --- the planar sweep --------------------------------------------------------------------------


def near_straight_q(eps: float) -> np.ndarray:
    """The chapter's near-singular pose of the 3-link arm: q = (ε, -ε, ε/2) rad.

    At ε = 0 the arm stands straight up, fully stretched (a boundary singularity); the
    tip's distance from the base then falls short of 0.9 m by O(ε²).
    """
    eps = finite_number("eps", eps, "rad")
    return np.array([eps, -eps, eps / 2])


@dataclass(frozen=True)
class SweepRow:
    """One row of the sweep: ε (rad), σ_min (m/rad), the pinv and DLS step sizes (rad)."""

    eps: float
    sigma_min: float
    dq_pinv: float
    dq_dls: float
    sigma: tuple[float, ...]  # all singular values of the 3x3 position Jacobian

    @property
    def dq_pinv_deg(self) -> float:
        return math.degrees(self.dq_pinv)

    @property
    def pinv_turns(self) -> float:
        """‖Δq_pinv‖ in full turns (2π rad)."""
        return self.dq_pinv / (2 * math.pi)


def planar_jacobian(model: mujoco.MjModel, data: mujoco.MjData, q, site: str = "tip",
                    joints: Sequence[Joint] | None = None) -> tuple[np.ndarray, str]:
    """(J, plane): the position Jacobian of a planar arm at q reduced to its motion plane (2 x n).

    Sets q (range-checked), recomputes the kinematics, reads the plane from the joint axes
    (:func:`motion_plane`) and drops the row that is zero by construction.
    """
    arm = ArmState(model, site, [j.name for j in joints] if joints else None, data)
    arm.update(q)
    J_pos, _ = arm.site_jacobian()
    plane = motion_plane(model, data, arm.joints)
    if plane is None:
        raise InputValueError("this arm is not planar: its hinge axes are not all parallel to one world axis")
    return task_rows(J_pos, plane), plane


def planar_sweep(model: mujoco.MjModel, data: mujoco.MjData, eps_values: Sequence[float] = SWEEP_EPS,
                 dx=SWEEP_DX, lam: float = SWEEP_LAMBDA, site: str = "tip",
                 rcond: float = PINV_RCOND) -> list[SweepRow]:
    """The chapter's sweep: at q = (ε, -ε, ε/2) ask for the tool step dx (3-D, m) and solve.

    σ_min is taken from the XZ rows; the pinv and DLS steps use the full 3x3 J_pos and the
    3-D dx (its y-row is zero, so the answers are the same as with the 2x3 rows).
    """
    arm = ArmState(model, site, data=data)
    dx = finite_vector("dx", dx, 3)
    rows = []
    for eps in eps_values:
        arm.update(near_straight_q(eps))
        J_pos, _ = arm.site_jacobian()
        plane = motion_plane(model, data, arm.joints)
        rows.append(SweepRow(float(eps), sigma_min(J_pos, plane),
                             float(np.linalg.norm(pinv_step(J_pos, dx, rcond))),
                             float(np.linalg.norm(dls_step(J_pos, dx, lam))),
                             tuple(float(s) for s in singular_values(J_pos))))
    return rows



def format_sweep_table(rows: Sequence[SweepRow], lam: float = SWEEP_LAMBDA) -> str:
    """The sweep as text, with the chapter code's digits: σ 5 decimals, pinv 3, DLS 4."""
    lines = [f"{'ε [rad]':>8} | {'σ_min [m/rad]':>13} | {'‖Δq‖ pinv [rad]':>15} | {pad(tr('(deg)'), 7, align='>')} | "
             f"{f'‖Δq‖ DLS λ={lam:g} [rad]':>22}", "-" * 78]
    for r in rows:
        lines.append(f"{r.eps:>8g} | {r.sigma_min:>13.5f} | {r.dq_pinv:>15.3f} | {r.dq_pinv_deg:>7.0f} | {r.dq_dls:>22.4f}")
    return "\n".join(lines)


@dataclass(frozen=True)
class StrategyRow:
    """One pose of the strategy comparison: ε (rad), σ_min (m/rad), the adaptive λ (m/rad), and for
    each strategy ("pinv", "DLS", "adaptive") the step size ‖Δq‖ (rad) and the linear task error
    ‖J Δq - Δx‖ (m)."""

    eps: float
    sigma_min: float
    lam_adaptive: float
    dq: dict[str, float]
    error: dict[str, float]


def strategy_sweep(model: mujoco.MjModel, data: mujoco.MjData, eps_values: Sequence[float] = ADAPTIVE_EPS,
                   dx=SWEEP_DX, lam: float = SWEEP_LAMBDA, threshold: float = ADAPTIVE_THRESHOLD,
                   lam_max: float = SWEEP_LAMBDA) -> list[StrategyRow]:
    """pinv, DLS with a fixed λ and adaptive DLS (λ from σ_min) at q = (ε, -ε, ε/2) for the tool step dx (3-D, m).

    The steps use the 2x3 in-plane Jacobian, so that σ_min (and with it the adaptive λ) is the
    in-plane one.
    """
    dx = finite_vector("dx", dx, 3)
    rows = []
    for eps in eps_values:
        J, plane = planar_jacobian(model, data, near_straight_q(eps))
        d = dx[list(PLANE_ROWS[plane])]
        s = float(singular_values(J)[-1])
        steps = {"pinv": pinv_step(J, d), "DLS": dls_step(J, d, lam), "adaptive": adaptive_dls_step(J, d, threshold, lam_max)}
        rows.append(StrategyRow(float(eps), s, adaptive_damping(s, threshold, lam_max),
                                {k: float(np.linalg.norm(v)) for k, v in steps.items()},
                                {k: float(np.linalg.norm(J @ v - d)) for k, v in steps.items()}))
    return rows


def format_strategy_table(rows: Sequence[StrategyRow]) -> str:
    """The strategy comparison as text: ‖Δq‖ in rad, the task error in mm."""
    names = ("pinv", "DLS", "adaptive")
    shown = {"pinv": "pinv", "DLS": "DLS", "adaptive": tr("adaptive")}  # the strategies' names in the header
    lines = [f"{'ε [rad]':>7} | {'σ_min':>7} | {pad(tr('λ adapt'), 7, align='>')} | "
             + " | ".join(pad(f"‖Δq‖ {shown[n]}", 13, align='>') for n in names)
             + " | " + " | ".join(pad(tr("error {name}", name=shown[n]), 12, align='>') for n in names[1:]),
             f"{'':>7} | {'[m/rad]':>7} | {'[m/rad]':>7} | " + " | ".join(f"{'[rad]':>13}" for _ in names)
             + " | " + " | ".join(f"{'[mm]':>12}" for _ in names[1:]), "-" * 107]
    for r in rows:
        lines.append(f"{r.eps:>7g} | {r.sigma_min:>7.4f} | {r.lam_adaptive:>7.4f} | "
                     + " | ".join(f"{r.dq[n]:>13.4f}" for n in names)
                     + " | " + " | ".join(f"{1000 * r.error[n]:>12.3f}" for n in names[1:]))
    return "\n".join(lines)


# --- the 6-axis arm's singular configurations ---------------------------------------------------


@dataclass(frozen=True)
class ArmPlaneGeometry:
    """The arm6 shoulder-elbow-wrist triangle, read from the model (m, rad).

    In the plane of the arm, a vector is given by its length and its angle from +Z towards
    +X (a hinge about +Y adds to that angle). ``upper``: J2 axis -> J3 axis; ``fore``: J3
    axis -> wrist centre (the (-0.28, 0, 0.03) m offset of link4 in link3).
    """

    upper_length: float
    upper_angle: float
    fore_length: float
    fore_angle: float
    shoulder_offset: float  # horizontal distance of the J2 axis from the J1 axis at J1 = 0 (m)

    @property
    def j3_outstretched(self) -> float:
        """J3 (rad) that puts the forearm in line with the upper arm, pointing away from it."""
        return wrap_angle(self.upper_angle - self.fore_angle)

    @property
    def j3_folded(self) -> float:
        """J3 (rad) that folds the forearm back along the upper arm."""
        return wrap_angle(self.upper_angle - self.fore_angle + math.pi)

    def wrist_centre_xz(self, j2: float, j3: float) -> np.ndarray:
        """Wrist centre (x, z) relative to the J2 axis at J1 = 0 (m)."""
        a, b = j2 + self.upper_angle, j2 + j3 + self.fore_angle
        return np.array([self.upper_length * math.sin(a) + self.fore_length * math.sin(b),
                         self.upper_length * math.cos(a) + self.fore_length * math.cos(b)])

    def j3_on_j1_axis(self, j2: float, branch: int = 0) -> float:
        """J3 (rad) that puts the wrist centre on the J1 axis for a given J2 (shoulder singularity).

        Solves shoulder_offset + L_u sin(j2 + α_u) + L_f sin(j2 + j3 + α_f) = 0 for j3;
        ``branch`` 0 or 1 picks one of the two solutions. ValueError if there is none.
        """
        s = -(self.shoulder_offset + self.upper_length * math.sin(j2 + self.upper_angle)) / self.fore_length
        if abs(s) > 1:
            raise InputValueError(f"for J2 = {j2} rad the forearm cannot bring the wrist centre to the J1 axis")
        b = math.asin(s) if branch == 0 else math.pi - math.asin(s)
        return wrap_angle(b - self.fore_angle - j2)


def arm_plane_geometry(model: mujoco.MjModel) -> ArmPlaneGeometry:
    """:class:`ArmPlaneGeometry` of arm6 from its body offsets (link3 in link2, link4 in link3).

    Raises ValueError if an offset leaves the arm's plane (a y component), since the planar
    triangle would then not describe the arm.
    """
    upper = np.array(model.body("link3").pos, float)
    fore = np.array(model.body("link4").pos, float)
    shoulder = np.array(model.body("link2").pos, float) + np.array(model.body("link1").pos, float)
    if abs(upper[1]) > 1e-12 or abs(fore[1]) > 1e-12 or abs(shoulder[1]) > 1e-12:
        raise InputValueError("arm6's shoulder, upper arm and forearm offsets must lie in the arm's XZ plane")
    return ArmPlaneGeometry(float(np.hypot(upper[0], upper[2])), math.atan2(upper[0], upper[2]),
                            float(np.hypot(fore[0], fore[2])), math.atan2(fore[0], fore[2]), float(shoulder[0]))


@dataclass(frozen=True)
class SingularPose:
    """A singular configuration of arm6 and the joint a demo slider moves through it.

    ``q`` (rad) is singular; ``joint`` is the index of the joint whose offset (rad) from
    q[joint] the slider sets; ``why`` says what lines up (in English: show it with ``tr(pose.why)``).
    """

    kind: str
    q: np.ndarray
    joint: int
    why: str


def arm6_singular_poses(model: mujoco.MjModel) -> dict[str, SingularPose]:
    """The three classic singularities of arm6, computed from its geometry, all within its joint limits.

    boundary: J3 puts the forearm in line with the upper arm (J3 = α_u - α_f, not 0, because
              of the elbow offset); J2 leans forward so the wrist centre is off the J1 axis.
    wrist:    J5 = 0, so the J4 and J6 axes coincide.
    shoulder: J3 solved for J2 = 0.6 rad so that the wrist centre lies on the J1 axis.
    """
    g = arm_plane_geometry(model)
    poses = {
        "boundary": SingularPose("boundary", np.array([0.0, -1.0, g.j3_outstretched, 0.0, 0.8, 0.0]), 2,
                                 N_("upper arm and forearm in line (shoulder, elbow and wrist centre collinear)")),
        "wrist": SingularPose("wrist", np.array([0.0, -0.3, 1.2, 0.4, 0.0, 0.0]), 4,
                              N_("J5 = 0: the J4 and J6 axes coincide")),
        "shoulder": SingularPose("shoulder", np.array([0.0, 0.6, g.j3_on_j1_axis(0.6), 0.0, 0.8, 0.0]), 1,
                                 N_("the wrist centre lies on the J1 axis")),
    }
    joints = path_joints(model, "end_effector")
    for pose in poses.values():
        check_q(joints, pose.q)  # raises if a pose left the joint limits
    return poses


def arm6_sigma(model: mujoco.MjModel, data: mujoco.MjData, q) -> np.ndarray:
    """Singular values of arm6's 6x6 [J_pos; J_rot] at the end_effector site, for arm joints q (rad)."""
    arm = ArmState(model, data=data)
    arm.update(q)
    return singular_values(np.vstack(arm.site_jacobian()))
