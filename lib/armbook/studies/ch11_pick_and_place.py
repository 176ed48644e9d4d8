"""What chapter 11 measures: many seeded pick and places, the contact settings, the null-space bias.

Each function runs the chapter's own planner and simulation and returns what it measured; the
notebook prints it. Nothing here is a result typed in.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import mujoco
import numpy as np

from armbook.arm import ArmState
from armbook.grasp import BlockTask
from armbook.models import load_model, name_to_id
from armbook.motion_plan import Plan, PickPlacePlanner
from armbook.physics import GRASP_SETTINGS, RunResult, Simulation, apply_grasp_settings
from armbook.redundancy import CENTRE_GAIN, joint_centring_bias, nullspace_projector


#: The table area the chapter calls reachable: a ring around the J1 axis (m), and at most
#: :func:`table_turn` round from the arm's front (world -x). J1 turns ±170°, so the front cannot face
#: the last 10° behind the arm (around +x); only the "back" branch could, and it breaks J2's limit there.
TABLE_RING = (0.28, 0.45)
#: Kept clear of J1's limit when the reachable area is sampled (rad).
TABLE_MARGIN = math.radians(2.0)


def table_turn() -> float:
    """How far round from the front (rad) the area reaches: J1's upper limit (read from arm6) less the margin."""
    model = load_model("arm6")
    return float(model.jnt_range[name_to_id(model, "joint", "j1")][1]) - TABLE_MARGIN


def table_tasks(n: int, seed: int, ring: tuple[float, float] = TABLE_RING, turn: float | None = None) -> list[BlockTask]:
    """n seeded tasks: block and place target uniformly over the ring (r_min, r_max) m around the J1
    axis, at most ``turn`` rad round from the arm's front (default :func:`table_turn`); random yaws."""
    turn = table_turn() if turn is None else turn
    rng = np.random.default_rng(seed)
    r_min, r_max = ring
    tasks = []
    for _ in range(n):
        r = np.sqrt(rng.uniform(r_min**2, r_max**2, 2))  # uniform over the ring's area
        a = math.pi + rng.uniform(-turn, turn, 2)  # the front is world -x, azimuth π
        yaw = rng.uniform(-math.pi / 4, math.pi / 4, 2)
        tasks.append(BlockTask((r[0] * math.cos(a[0]), r[0] * math.sin(a[0])), float(yaw[0]),
                               (r[1] * math.cos(a[1]), r[1] * math.sin(a[1])), float(yaw[1])))
    return tasks


@dataclass
class TaskRun:
    task: BlockTask
    plan: Plan
    result: RunResult


def run_tasks(tasks: list[BlockTask], keyframe: str = "home") -> list[TaskRun]:
    """Plan and simulate every task from the model's ``keyframe``."""
    sim = Simulation.load()
    arm = ArmState(sim.model)
    arm.go_to_keyframe(keyframe)
    planner = PickPlacePlanner(arm)
    runs = []
    for task in tasks:
        plan = planner.plan(task)
        runs.append(TaskRun(task, plan, sim.run(plan, arm.q)))
    return runs


def summarise(runs: list[TaskRun]) -> dict:
    """Counts (placed, refused before any motion, failed during the run) and the worst figures of the placed runs."""
    placed = [r.result for r in runs if r.result.ok]
    return {
        "tasks": len(runs),
        "placed": len(placed),
        "refused": sum(not r.plan.ok for r in runs),
        "failed in the run": sum(r.plan.ok and not r.result.ok for r in runs),
        "worst placement error (mm)": max((p.placement_error for p in placed), default=math.nan) * 1000,
        "largest slip in the gripper (mm)": max((p.max_slip for p in placed), default=math.nan) * 1000,
        "largest tilt (deg)": math.degrees(max((p.tilt for p in placed), default=math.nan)),
        "median simulated time (s)": float(np.median([p.sim_seconds for p in placed])) if placed else math.nan,
    }


#: The contact settings compared by :func:`contact_study`: name -> what changes from the chapter's settings.
VARIANTS = ("the chapter's settings", "MuJoCo's default solref (0.02 s) on pads and block",
            "pyramidal friction cones", "default solref, plus noslip (10 iterations)", "default solref, 1 ms time step")


def variant_model(name: str) -> mujoco.MjModel:
    """arm6 with the chapter's contact settings, then changed as the variant ``name`` says."""
    model = load_model("arm6")
    apply_grasp_settings(model)
    if "default solref" in name:
        for geom in GRASP_SETTINGS["geoms"]:
            model.geom_solref[name_to_id(model, "geom", geom)] = (0.02, 1.0)
    if "pyramidal" in name:
        model.opt.cone = mujoco.mjtCone.mjCONE_PYRAMIDAL
    if "noslip" in name:
        model.opt.noslip_iterations = 10
    if "1 ms" in name:
        model.opt.timestep = 0.001
    return model


def contact_study(task: BlockTask) -> list[tuple[str, RunResult]]:
    """The same task under each of :data:`VARIANTS`: the largest slip in the gripper tells the settings apart."""
    out = []
    for name in VARIANTS:
        sim = Simulation(variant_model(name), grasp_settings=False)
        arm = ArmState(sim.model)
        arm.go_to_keyframe("home")
        out.append((name, sim.run(PickPlacePlanner(arm).plan(task), arm.q)))
    return out


def nullspace_bias(planner: PickPlacePlanner, plan: Plan) -> tuple[float, float]:
    """(largest |b|, largest |N b|) over the plan's line waypoints (rad): how much of the centring bias
    b = k (q_c - q) survives the projection N = I - J⁺J of the 6-D pose task on six joints."""
    arm = planner.arm
    b_max, nb_max = 0.0, 0.0
    for seg in plan.segments:
        if seg.kind != "line":
            continue
        for q in seg.q:
            arm.update_unchecked(q)
            b = joint_centring_bias(q, arm.lower, arm.upper, CENTRE_GAIN)
            nb = nullspace_projector(arm.twist_jacobian()) @ b
            b_max, nb_max = max(b_max, float(np.linalg.norm(b))), max(nb_max, float(np.linalg.norm(nb)))
    return b_max, nb_max
