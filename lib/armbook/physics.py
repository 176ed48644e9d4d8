"""Running a planned pick and place on MuJoCo's physics: servos, contacts and friction.

Planning (:mod:`armbook.motion_plan`) only says where the joints should be. Here the plan
becomes **commands**: at every physics step (``mj_step``, 2 ms) the position servos of the six
arm joints get the planned q and the two finger servos the planned opening. Nothing is put in
place by hand: the fingers squeeze the block, friction at the pads carries it, and gravity
puts it down. What the run reports is measured, never assumed:

* the **placement error**, |p_block - p_place| (m), and the **tilt**, the angle between the
  world's z axis and the block's nearest face normal (rad);
* the **slip** of the block in the gripper while it is held: the block's centre seen from
  the TCP frame, p_tcp_block = R_world_tcpᵀ (p_block - p_tcp), against where it sat when the
  fingers had closed (m); more than :data:`SLIP_LIMIT` is a failed grasp, more than
  :data:`LOST` means the block left the gripper;
* the **joint ranges**: how far any arm joint went outside its limits (rad).

Contact settings that keep the grasp stable at this 2 ms step on a CPU (:data:`GRASP_SETTINGS`):
elliptic friction cones and impratio 10 (friction that does not creep), and a stiffer contact
(solref 0.004 s, damping ratio 1) on the finger pads and the block.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

import mujoco
import numpy as np

from armbook.arm import ArmState
from armbook.errors import InputTypeError, InputValueError
from armbook.grasp import BLOCK_HALF
from armbook.joints import check_q
from armbook.language import N_, tr
from armbook.models import check_model, load_model, name_to_id
from armbook.motion_plan import Plan, segment_label

#: The simulation settings the grasp needs, as MJCF would write them.
GRASP_SETTINGS = {"cone": "elliptic", "impratio": 10.0, "solref": (0.004, 1.0),
                  "geoms": ("finger_left_pad", "finger_right_pad", "block_geom")}
#: Largest slip of the block in the gripper that still counts as held (m), and the slip at which it is lost.
SLIP_LIMIT, LOST = 0.005, 0.02
#: How far past a limit a joint may be pushed by the soft limit constraint before it counts (rad, 0.5°).
JOINT_SLACK = math.radians(0.5)
#: Frames recorded per simulated second (for the animation and the checks), and seconds simulated after the plan.
RECORD_RATE, SETTLE_AFTER = 50, 0.5
ARM_ACTUATORS = ("j1", "j2", "j3", "j4", "j5", "j6")
FINGER_ACTUATORS = ("finger_left", "finger_right")


def apply_grasp_settings(model: mujoco.MjModel) -> dict:
    """Set :data:`GRASP_SETTINGS` on ``model`` (in place) and return them."""
    check_model(model)
    model.opt.cone = mujoco.mjtCone.mjCONE_ELLIPTIC
    model.opt.impratio = GRASP_SETTINGS["impratio"]
    for geom in GRASP_SETTINGS["geoms"]:
        model.geom_solref[name_to_id(model, "geom", geom)] = GRASP_SETTINGS["solref"]
    return dict(GRASP_SETTINGS)


@dataclass
class Recording:
    """What the run recorded at :data:`RECORD_RATE`: times (s), the whole qpos, the TCP and block poses."""

    t: list = field(default_factory=list)
    qpos: list = field(default_factory=list)
    p_tcp: list = field(default_factory=list)
    R_tcp: list = field(default_factory=list)
    p_block: list = field(default_factory=list)
    R_block: list = field(default_factory=list)

    def arrays(self) -> dict[str, np.ndarray]:
        return {k: np.array(v) for k, v in vars(self).items()}


@dataclass
class RunResult:
    """The measured outcome of one simulated pick and place (see the module docstring)."""

    ok: bool
    message: str
    placement_error: float | None  # None: the plan was refused, nothing ran
    tilt: float | None
    max_slip: float | None
    joint_excess: float | None
    t: np.ndarray
    qpos: np.ndarray
    p_tcp: np.ndarray
    p_block: np.ndarray
    held: np.ndarray  # per frame: is the block held (fingers closed, not yet opening)?
    slip: np.ndarray  # per frame: the slip while held (m), 0 where it is not held
    sim_seconds: float
    wall_seconds: float
    problems: tuple[str, ...] = ()


class Simulation:
    """arm6 with the grasp settings, its servos, and one MjData that every run resets.

    ``grasp_settings=False`` keeps the model's contact settings as they are (to compare others).
    """

    def __init__(self, model: mujoco.MjModel, grasp_settings: bool = True) -> None:
        if not isinstance(grasp_settings, bool):
            raise InputTypeError(f"grasp_settings must be True or False, got {grasp_settings!r}")
        check_model(model)
        self.settings = apply_grasp_settings(model) if grasp_settings else {}
        self.arm = ArmState(model)
        self.model, self.data = model, self.arm.data
        self.arm_ctrl = np.array([name_to_id(model, "actuator", a) for a in ARM_ACTUATORS])
        self.finger_ctrl = np.array([name_to_id(model, "actuator", a) for a in FINGER_ACTUATORS])
        self.block = name_to_id(model, "body", "block")
        self.site = self.arm.site_id

    @classmethod
    def load(cls) -> "Simulation":
        return cls(load_model("arm6"))

    def reset(self, plan: Plan, q_start: np.ndarray) -> None:
        """The home keyframe, the arm at q_start with its servos holding it, the block at the task's start."""
        mujoco.mj_resetDataKeyframe(self.model, self.data, name_to_id(self.model, "keyframe", "home"))
        self.arm.update(q_start)
        yaw = plan.task.block_yaw
        self.arm.set_free_joint("block_free", plan.task.block_centre, [math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2)])
        self.data.ctrl[self.arm_ctrl] = q_start
        self.data.ctrl[self.finger_ctrl] = 0.0
        mujoco.mj_forward(self.model, self.data)

    def run(self, plan: Plan, q_start=None) -> RunResult:
        """Simulate ``plan``, the arm starting at rest where the plan starts; a refused plan is not run.

        ``q_start`` (rad), if given, must be that start (the arm the plan was made from): a plan
        from elsewhere would make the servos jump, so it is refused instead.
        """
        if not isinstance(plan, Plan):
            raise InputTypeError(f"plan must be a motion_plan.Plan, got {type(plan).__name__}")
        if not plan.ok:
            return _not_run(plan)
        times, q_plan, g_plan, names = plan.samples()
        if q_start is not None:
            q_start = check_q(self.arm.joints, q_start, name="q_start")[0]
            if np.abs(q_start - q_plan[0]).max() > 1e-9:
                raise InputValueError(f"q_start must be where the plan starts, {np.round(np.degrees(q_plan[0]), 2)} deg; "
                                      f"got {np.round(np.degrees(q_start), 2)} deg: plan again from q_start")
        q_start = q_plan[0]
        self.reset(plan, q_start)
        dt = self.model.opt.timestep
        n_steps = int(round((plan.duration + SETTLE_AFTER) / dt))
        t_steps = dt * np.arange(1, n_steps + 1)
        q_cmd = np.column_stack([np.interp(t_steps, times, q_plan[:, j]) for j in range(q_plan.shape[1])])
        g_cmd = np.interp(t_steps, times, g_plan)
        every = max(1, int(round(1.0 / (RECORD_RATE * dt))))
        rec = Recording()
        self._record(rec)
        wall = time.perf_counter()
        for k in range(n_steps):
            self.data.ctrl[self.arm_ctrl] = q_cmd[k]
            self.data.ctrl[self.finger_ctrl] = g_cmd[k]
            mujoco.mj_step(self.model, self.data)
            if (k + 1) % every == 0 or k == n_steps - 1:
                self._record(rec)
        wall = time.perf_counter() - wall
        return self._judge(plan, rec.arrays(), wall)

    def _record(self, rec: Recording) -> None:
        self.arm.recompute()  # mj_step leaves the poses of the step's start: bring them to this qpos
        d = self.data
        rec.t.append(d.time)
        rec.qpos.append(d.qpos.copy())
        rec.p_tcp.append(d.site_xpos[self.site].copy())
        rec.R_tcp.append(d.site_xmat[self.site].reshape(3, 3).copy())
        rec.p_block.append(d.xpos[self.block].copy())
        rec.R_block.append(d.xmat[self.block].reshape(3, 3).copy())

    def _judge(self, plan: Plan, r: dict[str, np.ndarray], wall: float) -> RunResult:
        held_from, held_to = hold_interval(plan)
        p_rel = np.einsum("kji,kj->ki", r["R_tcp"], r["p_block"] - r["p_tcp"])  # R_tcpᵀ (p_block - p_tcp)
        held = (r["t"] >= held_from) & (r["t"] <= held_to)
        k0 = int(np.argmax(held))
        slip = np.zeros(len(r["t"]))
        slip[held] = np.linalg.norm(p_rel[held] - p_rel[k0], axis=1)
        max_slip = float(slip.max())
        p_final, R_final = r["p_block"][-1], r["R_block"][-1]
        error = float(np.linalg.norm(p_final - plan.task.place_centre))
        tilt = float(math.acos(min(1.0, np.abs(R_final[2]).max())))
        q_arm = r["qpos"][:, self.arm.qpos_adr]
        excess = float(np.max(np.maximum(self.arm.lower - q_arm, 0) + np.maximum(q_arm - self.arm.upper, 0)))
        problems = []
        seg_at = _segment_lookup(plan)
        if max_slip > SLIP_LIMIT:
            k = int(np.argmax(slip > SLIP_LIMIT))
            shown = _mm(slip[k]) if _mm(slip[k]) != _mm(SLIP_LIMIT) else f"{slip[k] * 1000:.2f} mm"
            slipped = dict(slip=shown, t=r['t'][k], segment=seg_at(r['t'][k]), limit=_mm(SLIP_LIMIT))
            lost = slip > LOST
            if lost.any():
                k = int(np.argmax(lost))
                text = tr("the block slipped {slip} in the gripper by t = {t:.2f} s ({segment}); the limit is {limit}; "
                          "the block left the gripper at t = {t_lost:.2f} s ({segment_lost})", **slipped,
                          t_lost=r['t'][k], segment_lost=seg_at(r['t'][k]))
            else:
                text = tr("the block slipped {slip} in the gripper by t = {t:.2f} s ({segment}); the limit is {limit}",
                          **slipped)
            problems.append(text)
        if error > SLIP_LIMIT:
            problems.append(tr("the block ended {error} from its place target (allowed {allowed})", error=_mm(error),
                               allowed=_mm(SLIP_LIMIT)))
        if tilt > math.radians(5):
            problems.append(tr("the block ended tilted by {tilt:.1f} deg (allowed 5 deg)", tilt=math.degrees(tilt)))
        if excess > JOINT_SLACK:
            problems.append(tr("a joint went {excess:.2f} deg past its limit", excess=math.degrees(excess)))
        ok = not problems
        if ok:
            message = tr("placed: {error} from the target, tilt {tilt:.2f} deg, largest slip in the gripper {slip}",
                         error=_mm(error), tilt=math.degrees(tilt), slip=_mm(max_slip))
        else:
            message = tr("failed: {problems}", problems=tr("; ").join(problems))
        return RunResult(ok, message, error, tilt, max_slip, excess, r["t"], r["qpos"], r["p_tcp"], r["p_block"],
                         held, slip, float(r["t"][-1]), wall, tuple(problems))


def hold_interval(plan: Plan) -> tuple[float, float]:
    """(t_from, t_to) in s: from the fingers having closed to the fingers starting to open."""
    if not isinstance(plan, Plan):
        raise InputTypeError(f"plan must be a motion_plan.Plan, got {type(plan).__name__}")
    if not plan.ok:
        raise InputValueError(f"the plan was refused, it holds nothing: {plan.message}")
    close = next(s for s in plan.segments if s.name == "close")
    release = next(s for s in plan.segments if s.name == "release")
    opening = release.t[np.argmax(release.gripper > release.gripper[0])]  # first sample that opens
    return float(close.t[-1]), float(opening)


#: What the messages call a time after the plan's last segment.
AFTER_THE_PLAN = N_("after the plan")


def _segment_lookup(plan: Plan):
    def name_at(t: float) -> str:
        for seg in plan.segments:
            if t <= seg.t[-1]:
                return segment_label(seg.name)
        return tr(AFTER_THE_PLAN)
    return name_at


def _mm(metres: float) -> str:
    return f"{metres * 1000:.1f} mm"


def _not_run(plan: Plan) -> RunResult:
    """The result of a refused plan: nothing ran, nothing was measured (None), the refusal is the message."""
    empty = np.zeros((0,))
    return RunResult(False, plan.message, None, None, None, None, empty, np.zeros((0, 0)), np.zeros((0, 3)),
                     np.zeros((0, 3)), np.zeros((0,), bool), empty, 0.0, 0.0, (plan.message,))


__all__ = ["GRASP_SETTINGS", "Simulation", "RunResult", "apply_grasp_settings", "hold_interval", "BLOCK_HALF"]
