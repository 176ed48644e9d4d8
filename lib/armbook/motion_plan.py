"""Planning a pick and place with the book's own kinematics: key poses -> joint path.

1. **Key configurations** (chapter 8). Every key pose of :mod:`armbook.grasp` is solved in
   closed form (:class:`armbook.ik_analytic.SphericalWristIK`), and one answer is chosen with
   chapter 8's rule: within the joint limits, away from singularities (σ_min of the 6x6
   Jacobian at least :data:`SIGMA_MIN_SAFE`), nearest to where the arm comes from. The poses
   joined by straight lines (pre-grasp, grasp, lift; carry, pre-place, place, retreat) must
   share one arm branch ("front, elbow up, no flip", ...): a straight line cannot jump between
   branches. Each of the cube's four grasp directions is tried (:func:`armbook.grasp.grasp_yaws`).
2. **Straight lines** for the approach, the lift and the descent: the pose path
   :func:`armbook.trajectory.pose_line` (position on a line, rotation by slerp), timed by the
   minimum-jerk profile and tracked waypoint by waypoint by chapter 8's DLS solver with
   chapter 9's projected centring bias, Δq = Δq_DLS + N b, b = k (q_c - q).
3. **Joint-space moves** for the long carry (and the first move to the pre-grasp):
   :func:`armbook.trajectory.joint_line`, every joint arriving at once.

Every failure is found before anything moves and said with its numbers: an unreachable
pose (the wrist centre's distance from the shoulder against the arm's reach), a pose whose
every answer breaks a joint limit (which joint, by how much), a line the solver cannot follow.

Units: rad, m, s. The gripper command is the opening of each finger (m, 0 = closed).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from armbook.arm import ArmState
from armbook.errors import InputTypeError, InputValueError
from armbook.grasp import KEY_POSES, BlockTask, grasp_yaws, key_poses, pose_label
from armbook.ik import IKSolver
from armbook.ik_analytic import AnalyticIK, SphericalWristIK, Solution
from armbook.ik_choice import select_solution
from armbook.joints import check_q
from armbook.language import N_, tr
from armbook.redundancy import CENTRE_GAIN, IK_DAMPING, limit_margin, projected_bias
from armbook.singularity import sigma_min
from armbook.trajectory import PEAK_SPEED_FACTOR, joint_line, minimum_jerk, pose_line

#: Smallest σ_min of the 6x6 Jacobian [J_pos; J_rot] a key configuration may have (m/rad and rad/rad mixed).
SIGMA_MIN_SAFE = 0.02
#: Peak joint speed of the joint-space moves (rad/s) and peak tool speed on the lines (m/s).
JOINT_SPEED = 1.5
TOOL_SPEED = 0.15
#: Finger opening (m): open wide enough for the 4 cm block (0.03 = fully open), closed = 0.
OPEN, CLOSED = 0.03, 0.0
#: Waypoints per straight line, and the largest joint change allowed between two of them (rad).
LINE_WAYPOINTS = 30
MAX_WAYPOINT_JUMP = 0.15
#: Seconds to close or open the gripper, and to hold still before each.
GRIP_TIME, SETTLE_TIME = 0.5, 0.3
#: Which key poses are joined by straight lines, and must share an arm branch.
LINKED = (("pre_grasp", "grasp", "lift"), ("carry", "pre_place", "place", "retreat"))
#: The segments' names (``Segment.name`` stays English: code compares it); :func:`segment_label` translates one.
SEGMENT_NAMES = (N_("to pre-grasp"), N_("approach"), N_("close"), N_("lift"), N_("carry"), N_("lower"), N_("place"),
                 N_("release"), N_("retreat"))


def segment_label(name: str) -> str:
    """A segment's name (``"approach"``) in the reader's language."""
    return tr(name)


@dataclass(frozen=True)
class Segment:
    """One piece of the plan: arm and gripper commands at times ``t`` (s, from the plan's start)."""

    name: str
    kind: str  # "joint" (joint-space move), "line" (straight tool line), "grip" (gripper only)
    t: np.ndarray
    q: np.ndarray  # (len(t), 6) rad
    gripper: np.ndarray  # (len(t),) m


@dataclass
class Plan:
    """The planned task: ``ok`` and a ``message`` saying why not; the segments; the key configurations."""

    task: BlockTask
    ok: bool
    message: str
    segments: list[Segment] = field(default_factory=list)
    key_q: dict[str, np.ndarray] = field(default_factory=dict)
    branches: tuple[str, ...] = ()
    grasp_yaw: float = 0.0
    place_yaw: float = 0.0

    @property
    def duration(self) -> float:
        return float(self.segments[-1].t[-1]) if self.segments else 0.0

    def samples(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, list[str]]:
        """All segments joined: (t, q, gripper, segment name per sample), the shared end points once."""
        t, q, g, names = [], [], [], []
        for k, seg in enumerate(self.segments):
            start = 0 if k == 0 else 1
            t.append(seg.t[start:]), q.append(seg.q[start:]), g.append(seg.gripper[start:])
            names += [seg.name] * (len(seg.t) - start)
        return np.concatenate(t), np.vstack(q), np.concatenate(g), names

    def command(self, t: float) -> tuple[np.ndarray, float]:
        """(q, gripper) commanded at time t (s): linear between the samples, held after the end."""
        times, q, g, _ = self.samples()
        return np.array([np.interp(t, times, q[:, j]) for j in range(q.shape[1])]), float(np.interp(t, times, g))


class PickPlacePlanner:
    """Plans pick and places for arm6 (its closed-form IK, its DLS solver, its limits)."""

    def __init__(self, arm: ArmState) -> None:
        if not isinstance(arm, ArmState):
            raise InputTypeError(f"arm must be an ArmState, got {type(arm).__name__}")
        self.source = arm  # where a plan starts by default: this arm's q when plan() is called
        self.arm = ArmState(arm.model, arm.site, list(arm.names))  # private data: planning moves nothing
        self.ik = SphericalWristIK(arm.model, arm.site)
        self.solver = IKSolver(arm.model, arm.site, list(arm.names))
        self.bias = projected_bias(self.arm.lower, self.arm.upper, gain=CENTRE_GAIN, lam=IK_DAMPING)
        self._usable_memo: dict | None = None

    # --- 1. key configurations --------------------------------------------------------------------

    def sigma_min_at(self, q: np.ndarray) -> float:
        """σ_min of the 6x6 Jacobian [J_pos; J_rot] at q (the chapter-7 distance from a singularity)."""
        self.arm.update_unchecked(q)
        return sigma_min(self.arm.twist_jacobian())

    def _usable(self, solution: Solution) -> bool:
        memo = self._usable_memo  # while key_configurations runs: one answer, one σ_min (None: not kept)
        if memo is not None and id(solution) in memo:
            return memo[id(solution)][1]
        usable = solution.within_limits and self.sigma_min_at(solution.q) >= SIGMA_MIN_SAFE
        if memo is not None:
            memo[id(solution)] = (solution, usable)  # the solution kept alive, so that its id stays its own
        return usable

    def _branch_path(self, results: dict[str, AnalyticIK], names, branch: str, q_from: np.ndarray):
        """The key configurations of ``names`` on one branch, each the nearest alias to the one before, or None."""
        path, q_prev = [], q_from
        for name in names:
            pool = [s for s in results[name].solutions if s.branch == branch and self._usable(s)]
            chosen = select_solution(pool, q_prev, "nearest")
            if chosen is None:
                return None
            path.append(chosen.q)
            q_prev = chosen.q
        return path

    def _linked_group(self, results: dict[str, AnalyticIK], names, q_from: np.ndarray):
        """(cost, branch, configurations) of the best branch for a group of linked key poses, or the failure text."""
        for name in names:
            if not results[name].solutions:
                return tr("{key}: {reason}", key=pose_label(name), reason=results[name].reason)
        best = None
        for branch in dict.fromkeys(s.branch for s in results[names[0]].solutions):
            path = self._branch_path(results, names, branch, q_from)
            if path is None:
                continue
            cost = float(np.linalg.norm(path[0] - q_from)) + sum(float(np.linalg.norm(b - a)) for a, b in zip(path, path[1:]))
            if best is None or cost < best[0]:
                best = (cost, branch, path)
        return best if best is not None else _why_no_branch(results, names, self)

    def key_configurations(self, task: BlockTask, q_start: np.ndarray):
        """(key q by name, branches, grasp yaw, place yaw) with the least joint motion, or a failure sentence.

        The 16 yaw pairs share their poses (the pick poses depend on the grasp yaw only, the place
        poses on the place yaw only): each distinct pose is solved once, each answer's σ_min is
        computed once and the pick group's branch is chosen once per grasp yaw; the same
        computations as solving every pair afresh, done once.
        """
        best, failure = None, None
        solved, picks = {}, {}
        self._usable_memo = {}
        try:
            for grasp_yaw in grasp_yaws(task.block_yaw):
                for place_yaw in grasp_yaws(task.place_yaw):
                    poses = key_poses(task, grasp_yaw, place_yaw)
                    results = {name: self._solve_once(solved, T, q_start) for name, T in poses.items()}
                    if grasp_yaw not in picks:
                        picks[grasp_yaw] = self._linked_group(results, LINKED[0], q_start)
                    first = picks[grasp_yaw]
                    if isinstance(first, str):
                        failure = failure or first
                        continue
                    second = self._linked_group(results, LINKED[1], first[2][-1])
                    if isinstance(second, str):
                        failure = failure or second
                        continue
                    cost = first[0] + second[0]
                    if best is None or cost < best[0]:
                        key_q = dict(zip(LINKED[0] + LINKED[1], first[2] + second[2]))
                        best = (cost, {n: key_q[n] for n in KEY_POSES}, (first[1], second[1]), grasp_yaw, place_yaw,
                                poses)
        finally:
            self._usable_memo = None
        return best if best is not None else failure

    def _solve_once(self, solved: dict, T: np.ndarray, q_start: np.ndarray) -> AnalyticIK:
        """The closed-form answers for the pose T from q_start, solved at its first appearance in ``solved``."""
        key = T.tobytes()
        if key not in solved:
            solved[key] = self.ik.solve(T, q_hint=q_start)
        return solved[key]

    # --- 2. and 3. the motions between them ---------------------------------------------------------

    def track_line(self, T_a: np.ndarray, T_b: np.ndarray, q_a: np.ndarray, duration: float, t0: float):
        """Follow the straight pose line T_a -> T_b from q_a: (t, q) at the waypoints, or a failure sentence."""
        t = np.linspace(0.0, duration, LINE_WAYPOINTS + 1)
        poses = pose_line(T_a, T_b, minimum_jerk(t / duration))
        q, path = q_a.copy(), [q_a.copy()]
        for k, T in enumerate(poses[1:], start=1):
            result = self.solver.solve(T, q0=q, mode="pose", lam=IK_DAMPING, step=self.bias)
            if not result.success or np.abs(result.q - q).max() > MAX_WAYPOINT_JUMP:
                what = result.message if not result.success else tr(
                    "the joints would jump {jump:.1f} deg between two waypoints",
                    jump=math.degrees(np.abs(result.q - q).max()))
                return tr("the straight line cannot be followed at {fraction:.0%} of its length: {reason}",
                          fraction=k / LINE_WAYPOINTS, reason=what)
            q = result.q
            path.append(q.copy())
        return t0 + t, np.array(path)

    def plan(self, task: BlockTask, q_start=None) -> Plan:
        """The whole task from ``q_start`` (default the q of the arm the planner was made with), checked
        before anything moves."""
        if not isinstance(task, BlockTask):
            raise InputTypeError(f"task must be a BlockTask, got {type(task).__name__}")
        q_start = self.source.q if q_start is None else check_q(self.arm.joints, q_start, name="q_start")[0]
        found = self.key_configurations(task, q_start)
        if isinstance(found, str):
            return Plan(task, False, tr("refused before any motion: {reason}", reason=found))
        _, key_q, branches, grasp_yaw, place_yaw, poses = found
        segments: list[Segment] = []
        clock = [0.0]

        def joint_move(name: str, q_a, q_b, gripper: float) -> None:
            duration = max(1.0, PEAK_SPEED_FACTOR * float(np.abs(q_b - q_a).max()) / JOINT_SPEED)
            t = np.linspace(0.0, duration, 41)
            q = joint_line(q_a, q_b, minimum_jerk(t / duration))
            segments.append(Segment(name, "joint", clock[0] + t, q, np.full(t.size, gripper)))
            clock[0] += duration

        def line(name: str, a: str, b: str, q_a, gripper: float, speed: float = TOOL_SPEED) -> np.ndarray:
            length = float(np.linalg.norm(poses[b][:3, 3] - poses[a][:3, 3]))
            duration = max(0.6, PEAK_SPEED_FACTOR * length / speed)
            tracked = self.track_line(poses[a], poses[b], q_a, duration, clock[0])
            if isinstance(tracked, str):
                raise _Refused(tr("{segment} ({start} to {end}): {reason}", segment=segment_label(name),
                                  start=pose_label(a), end=pose_label(b), reason=tracked))
            segments.append(Segment(name, "line", tracked[0], tracked[1], np.full(tracked[0].size, gripper)))
            clock[0] += duration
            return tracked[1][-1]

        def grip(name: str, q, g_from: float, g_to: float) -> None:
            t = np.linspace(0.0, SETTLE_TIME + GRIP_TIME, 17)
            g = g_from + (g_to - g_from) * minimum_jerk(np.clip((t - SETTLE_TIME) / GRIP_TIME, 0.0, 1.0))
            segments.append(Segment(name, "grip", clock[0] + t, np.tile(q, (t.size, 1)), g))
            clock[0] += t[-1]

        try:
            joint_move("to pre-grasp", q_start, key_q["pre_grasp"], OPEN)
            q = line("approach", "pre_grasp", "grasp", key_q["pre_grasp"], OPEN, speed=TOOL_SPEED / 2)
            grip("close", q, OPEN, CLOSED)
            q = line("lift", "grasp", "lift", q, CLOSED)
            joint_move("carry", q, key_q["carry"], CLOSED)
            q = line("lower", "carry", "pre_place", key_q["carry"], CLOSED)
            q = line("place", "pre_place", "place", q, CLOSED, speed=TOOL_SPEED / 2)
            grip("release", q, CLOSED, OPEN)
            line("retreat", "place", "retreat", q, OPEN)
        except _Refused as refusal:
            return Plan(task, False, tr("refused before any motion: {reason}", reason=str(refusal)))
        message = tr("planned: {count} segments, {duration:.1f} s; grasp on the {grasp} branch, place on the {place} "
                     "branch", count=len(segments), duration=clock[0], grasp=branches[0], place=branches[1])
        return Plan(task, True, message, segments, key_q, branches, float(grasp_yaw), float(place_yaw))


class _Refused(Exception):
    """A segment the planner cannot build; its message says why (caught in :meth:`PickPlacePlanner.plan`)."""


@dataclass(frozen=True)
class PathProfile:
    """What the planned path asks of the arm, per sample of :meth:`Plan.samples`."""

    t: np.ndarray  # s
    q: np.ndarray  # rad, (len(t), 6)
    tool_speed: np.ndarray  # m/s, |dp/dt| of the planned TCP (central differences)
    sigma_min: np.ndarray  # σ_min of [J_pos; J_rot]
    limit_margin: np.ndarray  # the closest joint's distance to a limit, as a fraction of its range (0 .. 0.5)
    segment: list[str]


def path_profile(planner: PickPlacePlanner, plan: Plan) -> PathProfile:
    """The plan's joint trajectories, tool speed, σ_min and distance to the joint limits along the path."""
    if not isinstance(planner, PickPlacePlanner):
        raise InputTypeError(f"planner must be a PickPlacePlanner, got {type(planner).__name__}")
    if not isinstance(plan, Plan):
        raise InputTypeError(f"plan must be a Plan (from PickPlacePlanner.plan), got {type(plan).__name__}")
    if not plan.ok:
        raise InputValueError(f"the plan failed, it has no path: {plan.message}")
    t, q, _, names = plan.samples()
    arm = planner.arm
    p, sig = np.zeros((len(t), 3)), np.zeros(len(t))
    for k, qk in enumerate(q):
        arm.update_unchecked(qk)
        p[k] = arm.data.site_xpos[arm.site_id]
        sig[k] = sigma_min(arm.twist_jacobian())
    speed = np.linalg.norm(np.gradient(p, t, axis=0), axis=1)
    margin = np.array([limit_margin(qk, arm.lower, arm.upper) for qk in q])
    return PathProfile(t, q, speed, sig, margin, names)


def _why_no_branch(results: dict[str, AnalyticIK], names, planner: PickPlacePlanner) -> str:
    """The sentence for a group of key poses that no single branch reaches within the limits."""
    for name in names:
        solutions = results[name].solutions
        if not any(s.within_limits for s in solutions):
            closest = min(solutions, key=lambda s: _limit_excess(s).max())
            k = int(np.argmax(_limit_excess(closest)))
            space = closest.space
            return tr("{key}: every solution breaks a joint limit; the closest ({branch}) needs {joint} = "
                      "{angle:.1f} deg, outside its range {lower:.1f} .. {upper:.1f} deg", key=pose_label(name),
                      branch=closest.branch, joint=space.names[k], angle=math.degrees(closest.q[k]),
                      lower=math.degrees(space.lower[k]), upper=math.degrees(space.upper[k]))
        if not any(planner._usable(s) for s in solutions):
            worst = max(planner.sigma_min_at(s.q) for s in solutions if s.within_limits)
            return tr("{key}: every solution within the limits is near a singularity (largest σ_min {worst:.4f}, "
                      "below {safe})", key=pose_label(name), worst=worst, safe=SIGMA_MIN_SAFE)
    return tr("no arm branch reaches {keys} within the joint limits and away from singularities, so no straight "
              "line joins them", keys=tr(", ").join(pose_label(n) for n in names))


def _limit_excess(solution: Solution) -> np.ndarray:
    """Per joint, how far (rad) the solution lies outside its range (0 inside)."""
    space = solution.space
    return np.maximum(space.lower - solution.q, 0.0) + np.maximum(solution.q - space.upper, 0.0)
