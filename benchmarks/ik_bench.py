"""The IK part of benchmarks/compare.py: seeded targets, the judge, interleaved runs, the solvers, profiles.

Every answer is judged here, not by the solver: MuJoCo's mj_kinematics recomputes the site
pose from the returned q, and the answer counts as a success only if the position error is
< TOL (and the orientation error < TOL_ROT in pose mode) AND every joint is inside its range.
"""

from __future__ import annotations

import cProfile
import functools
import inspect
import math
import pstats
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import armbook  # noqa: F401  (chooses MUJOCO_GL before mujoco is imported)
import mujoco
import numpy as np

import _timing
import peers
from armbook.fk import KinematicChain
from armbook.ik import IKSolver
from armbook.ik_analytic import SphericalWristIK
from armbook.workspace import reach_bound

REPO = Path(__file__).resolve().parents[1]
XML = REPO / "models" / "arm6.xml"
SITE = "end_effector"
ARM_JOINTS = [f"j{i}" for i in range(1, 7)]
#: The one tolerance every solver is held to, and judged by (m, rad).
TOL, TOL_ROT = 1e-4, 1e-3
#: The one iteration cap every iterative solver gets.
MAX_ITER = 200
#: A joint value this far outside its range (rad) still counts as inside (rounding at a clip).
LIMIT_SLACK = 1e-9
SEED_REACHABLE, SEED_UNREACHABLE = 2024, 7

#: armbook's iterative solver twice: with the full step (α = 1) and the joint-speed cap max_step, the
#: setting chapter 8's deep dive recommends and goal 1 is measured with, and with the library defaults.
ARMBOOK_FULL, ARMBOOK_DEFAULT = "armbook iterative, α = 1", "armbook iterative, α = 0.5 (default)"
ARMBOOK_ALPHA = {ARMBOOK_FULL: 1.0, ARMBOOK_DEFAULT: 0.5}

IK_ROWS = [  # (solver, mode), in table order
    (ARMBOOK_FULL, "position"), (ARMBOOK_FULL, "pose"), (ARMBOOK_DEFAULT, "position"), (ARMBOOK_DEFAULT, "pose"),
    ("armbook analytic", "pose"),
    ("ikpy", "position"), ("ikpy", "pose"),
    ("dm_control", "position"), ("dm_control", "pose"),
    ("mink", "position"), ("mink", "pose"),
]


# --- targets ----------------------------------------------------------------------------------


@dataclass
class Targets:
    """The seeded targets every solver gets (4x4 T_world_tcp; position mode uses T[:3, 3])."""

    reachable: list[np.ndarray]
    unreachable_position: list[np.ndarray]
    unreachable_pose: list[np.ndarray]
    shoulder: np.ndarray
    reach: float
    arm_reach: float
    description: list[str] = field(default_factory=list)


def random_rotations(n: int, rng: np.random.Generator) -> np.ndarray:
    """n rotation matrices, uniform over SO(3) (normalised Gaussian quaternions)."""
    out = np.empty((n, 3, 3))
    for k, quat in enumerate(rng.standard_normal((n, 4))):
        mujoco.mju_quat2Mat(out[k].ravel(), quat / np.linalg.norm(quat))
    return out


def unit_vectors(n: int, rng: np.random.Generator) -> np.ndarray:
    v = rng.standard_normal((n, 3))
    return v / np.linalg.norm(v, axis=1, keepdims=True)


def make_targets(model: mujoco.MjModel, chain: KinematicChain, n_reachable: int, n_unreachable: int) -> Targets:
    """Reachable targets: FK of n seeded in-limit configurations. Unreachable ones: see the text."""
    rng = np.random.default_rng(SEED_REACHABLE)
    reachable = [chain.fk(q) for q in chain.sample_q(n_reachable, rng)]

    # The reach sphere around the shoulder (J2 anchor, on the J1 axis), read from the model: the
    # fixed lengths a (J2 to J3), b (J3 to the wrist centre) and c (wrist centre to TCP). By the
    # triangle inequality |wrist centre - shoulder| <= a + b and |TCP - shoulder| <= a + b + c.
    bound = reach_bound(model, SITE)
    a, b, c = bound.lengths
    shoulder = bound.p_world
    reach, arm_reach = bound.radius, a + b

    rng = np.random.default_rng(SEED_UNREACHABLE)
    # (1) TCP points beyond the reach sphere: shoulder + u * reach * s, s ~ U(1.05, 1.5).
    far = shoulder + unit_vectors(n_unreachable, rng) * reach * rng.uniform(1.05, 1.5, (n_unreachable, 1))
    unreachable_position = [_pose(np.eye(3), p) for p in far]
    # (2) pose mode: half of those points with uniformly random orientations, and half poses
    # whose TCP lies INSIDE the reach sphere but whose wrist centre does not: wrist centre at
    # shoulder + u * (a + b) * s, s ~ U(1.02, 1.25), the tool axis (flange -X) pointing back
    # within 30 deg of the shoulder direction, a random roll about it.
    n_far = n_unreachable // 2
    R_far = random_rotations(n_far, rng)
    unreachable_pose = [_pose(R, p) for R, p in zip(R_far, far[:n_far])]
    R_flange_tcp = chain.R_body_site
    p_flange_tcp = chain.p_body_site
    n_wc = n_unreachable - n_far
    for u, s, tilt, spin, roll in zip(unit_vectors(n_wc, rng), rng.uniform(1.02, 1.25, n_wc),
                                      rng.uniform(0, math.radians(30), n_wc), rng.uniform(-math.pi, math.pi, n_wc),
                                      rng.uniform(-math.pi, math.pi, n_wc)):
        p_wc = shoulder + u * arm_reach * s
        x_axis = _tilted(u, tilt, spin)  # flange x: away from the shoulder (the tool points along -x)
        R_world_flange = _frame_with_x(x_axis, roll)
        R_world_tcp = R_world_flange @ R_flange_tcp
        p_tcp = p_wc + R_world_flange @ p_flange_tcp
        assert np.linalg.norm(p_tcp - shoulder) < reach and np.linalg.norm(p_wc - shoulder) > arm_reach
        unreachable_pose.append(_pose(R_world_tcp, p_tcp))

    description = [
        f"**Reachable** ({n_reachable:,}): the TCP pose (FK) of configurations drawn uniformly inside the joint "
        f"ranges (`KinematicChain.sample_q`, seed {SEED_REACHABLE}); position mode uses the same targets' positions.",
        f"**Unreachable, position mode** ({n_unreachable:,}): points at {reach:.4f} m x U(1.05, 1.5) from the "
        f"shoulder (J2 anchor, {_fmt_vec(shoulder)} m) in uniformly random directions (seed {SEED_UNREACHABLE}). "
        f"{reach:.4f} m = a + b + c, upper arm a = {a:.4f} m (J2 to J3), forearm b = {b:.4f} m (J3 to the wrist "
        f"centre), tool c = {c:.4f} m (wrist centre to TCP): by the triangle inequality no configuration, "
        "whatever the limits, puts the TCP farther from the shoulder.",
        f"**Unreachable, pose mode** ({n_unreachable:,}): {n_far} of those far points with uniformly random "
        f"orientations, and {n_wc} poses whose TCP lies inside the reach sphere (a position-only solver might reach "
        f"it) but whose wrist centre is at (a + b) x U(1.02, 1.25) from the shoulder, beyond the {arm_reach:.4f} m "
        "that upper arm and forearm can span; the tool axis points back within 30 deg of the shoulder direction, "
        "with a random roll about it.",
    ]
    return Targets(reachable, unreachable_position, unreachable_pose, shoulder, reach, arm_reach, description)


def _pose(R: np.ndarray, p: np.ndarray) -> np.ndarray:
    T = np.eye(4)
    T[:3, :3], T[:3, 3] = R, p
    return T


def _tilted(u: np.ndarray, tilt: float, spin: float) -> np.ndarray:
    """u turned by ``tilt`` rad towards a direction perpendicular to it chosen by ``spin``."""
    e1 = np.cross(u, [0.0, 0.0, 1.0] if abs(u[2]) < 0.9 else [1.0, 0.0, 0.0])
    e1 /= np.linalg.norm(e1)
    e2 = np.cross(u, e1)
    return math.cos(tilt) * u + math.sin(tilt) * (math.cos(spin) * e1 + math.sin(spin) * e2)


def _frame_with_x(x: np.ndarray, roll: float) -> np.ndarray:
    """A rotation matrix whose first column is the unit vector x, rolled by ``roll`` about it."""
    y0 = np.cross([0.0, 0.0, 1.0] if abs(x[2]) < 0.9 else [1.0, 0.0, 0.0], x)
    y0 /= np.linalg.norm(y0)
    z0 = np.cross(x, y0)
    y = math.cos(roll) * y0 + math.sin(roll) * z0
    return np.column_stack([x, y, np.cross(x, y)])


def _fmt_vec(v) -> str:
    return "(" + ", ".join(f"{x:.3f}" for x in v) + ")"


# --- judging ----------------------------------------------------------------------------------


class Judge:
    """Recomputes the site pose of an answer with MuJoCo and checks the joint limits."""

    def __init__(self, model: mujoco.MjModel, chain: KinematicChain) -> None:
        self.model, self.data = model, mujoco.MjData(model)
        self.adr = np.array([j.qpos_adr for j in chain.joints])
        self.lower, self.upper = chain.lower, chain.upper
        self.sid = model.site(SITE).id

    def errors(self, q: np.ndarray, T: np.ndarray) -> tuple[float, float]:
        """(position error in m, orientation error angle in rad) of the site at q against T."""
        self.data.qpos[self.adr] = q
        mujoco.mj_kinematics(self.model, self.data)
        e_pos = float(np.linalg.norm(self.data.site_xpos[self.sid] - T[:3, 3]))
        R_err = T[:3, :3] @ self.data.site_xmat[self.sid].reshape(3, 3).T
        e_rot = math.acos(max(-1.0, min(1.0, (np.trace(R_err) - 1.0) / 2.0)))
        return e_pos, e_rot

    def reaches(self, q: np.ndarray, T: np.ndarray, mode: str) -> bool:
        q = np.asarray(q, dtype=float)
        if q.shape != (len(self.adr),) or not np.all(np.isfinite(q)):
            return False
        e_pos, e_rot = self.errors(q, T)
        return e_pos < TOL and (mode == "position" or e_rot < TOL_ROT)

    def within_limits(self, q: np.ndarray) -> bool:
        q = np.asarray(q, dtype=float)
        return bool(np.all(q >= self.lower - LIMIT_SLACK) and np.all(q <= self.upper + LIMIT_SLACK))

    def wrappable(self, q: np.ndarray) -> bool:
        """Would every hinge angle fit its range after adding a whole number of turns (-3..3)?"""
        turns = 2 * np.pi * np.arange(-3, 4)
        cands = np.asarray(q, dtype=float)[:, None] + turns
        fits = (cands >= self.lower[:, None] - LIMIT_SLACK) & (cands <= self.upper[:, None] + LIMIT_SLACK)
        return bool(fits.any(axis=1).all())




@dataclass
class Outcome:
    """One solver on one target set: per-target verdicts and times."""

    n: int = 0
    success: int = 0          # FK reaches the target AND within the limits
    claimed: int = 0          # the solver said success
    has_flag: bool = True     # False: the solver has no success flag (ikpy)
    false_success: int = 0    # said success, FK or limits refute it
    reach_outside: int = 0    # FK reaches the target, but a joint is outside its range
    wrap_fixable: int = 0     # ... and moving angles by whole turns would bring every joint into range
    seconds: list[float] = field(default_factory=list)
    iterations: list[int] = field(default_factory=list)

    @property
    def rate(self) -> float:
        return self.success / self.n if self.n else math.nan

    def ms(self) -> tuple[float, float]:
        """(median, 95th percentile) ms per solve."""
        return _timing.median_p95([1e3 * s for s in self.seconds])


# --- running ----------------------------------------------------------------------------------


#: Targets per block in :func:`run_interleaved`.
BLOCK = 50


def run_interleaved(jobs: dict[object, Callable[[np.ndarray], object]], targets: list[np.ndarray],
                    block: int = BLOCK) -> dict:
    """Time every job ``fn(T)`` on every target, interleaved in blocks: the targets are cut into
    blocks of ``block``, and each job solves a whole block before the next job does (the job
    order rotated by one per block). Each job first solves the block's first target once,
    untimed, so that its timed calls run warm, as in a loop over many targets with one solver;
    and a burst of load from another process falls on all jobs alike instead of on whichever
    ran at that moment. Returns {key: (outputs, seconds)}, in target order.
    """
    keys = list(jobs)
    out = {key: ([], []) for key in keys}
    for b, start in enumerate(range(0, len(targets), block)):
        chunk = targets[start:start + block]
        for i in range(len(keys)):
            key = keys[(b + i) % len(keys)]
            fn, (outputs, seconds) = jobs[key], out[key]
            fn(chunk[0])  # warm-up, untimed
            for T in chunk:
                t0 = time.perf_counter()
                answer = fn(T)
                seconds.append(time.perf_counter() - t0)
                outputs.append(answer)
    return out


def judge_answers(answers: list[peers.Answer], seconds: list[float], targets: list[np.ndarray], mode: str,
                  judge: Judge) -> Outcome:
    """An iterative solver's answers, judged by MuJoCo's FK and the limits."""
    out = Outcome(seconds=list(seconds))
    for answer, T in zip(answers, targets):
        out.n += 1
        if answer.iterations is not None:
            out.iterations.append(answer.iterations)
        reaches = judge.reaches(answer.q, T, mode)
        inside = judge.within_limits(answer.q)
        ok = reaches and inside
        out.success += ok
        out.reach_outside += reaches and not inside
        out.wrap_fixable += reaches and not inside and judge.wrappable(answer.q)
        if answer.claimed is None:
            out.has_flag = False
        else:
            out.claimed += answer.claimed
            out.false_success += answer.claimed and not ok
    return out


@dataclass
class BatchOutcome:
    """One call of the batched analytic solver over all targets: time per target, and how many it solved
    (an in-limit solution that MuJoCo's FK confirms, judged per target as for the single solve)."""

    n: int
    us_per_target: float
    success: int


#: Timed calls of each batched solver (the median is reported).
BATCH_RUNS = 3


def batched_analytic(analytic: SphericalWristIK, targets: list[np.ndarray], judge: Judge,
                     runs: int = BATCH_RUNS) -> BatchOutcome:
    """Time ``ik_analytic_batch.solve_batch`` on every target in one call (after a warm-up; the median of
    ``runs`` calls, as for the batched iterative solver), then judge it."""
    from armbook.ik_analytic_batch import solve_batch

    T = np.array(targets)
    solve_batch(analytic, T[:10])
    times = []
    for _ in range(runs):
        started = time.perf_counter()
        batch = solve_batch(analytic, T)
        times.append(time.perf_counter() - started)
    seconds = float(np.median(times))
    success = sum(any(batch.exists[k, j] and judge.reaches(batch.Q[k, j], T_k, "pose") and
                      judge.within_limits(batch.Q[k, j]) for j in range(batch.Q.shape[1]))
                  for k, T_k in enumerate(T))
    return BatchOutcome(len(T), 1e6 * seconds / len(T), success)


@dataclass
class IterativeBatchOutcome:
    """The batched iterative solver (``ik_batch.solve_batch``) on all targets of one mode in one call:
    the median time per target over ``runs`` calls, and how many answers the judge confirms."""

    mode: str
    n: int
    runs: int
    us_per_target: float
    success: int
    claimed: int
    false_success: int

    @property
    def rate(self) -> float:
        return self.success / self.n if self.n else math.nan


def batched_iterative(chain: KinematicChain, targets: list[np.ndarray], judge: Judge, q0: np.ndarray,
                      runs: int = BATCH_RUNS) -> dict[str, IterativeBatchOutcome]:
    """Time ``ik_batch.solve_batch`` on every target in one call per mode, with the settings of ARMBOOK_FULL
    (after a warm-up on 10 targets; the median of ``runs`` calls), then judge every answer as a single solve's."""
    from armbook.ik_batch import solve_batch

    T = np.array(targets)
    out = {}
    for mode in ("position", "pose"):
        goal = T[:, :3, 3] if mode == "position" else T
        kwargs = dict(q0=q0, mode=mode, tol=TOL, tol_rot=TOL_ROT, max_iter=MAX_ITER, alpha=ARMBOOK_ALPHA[ARMBOOK_FULL])
        solve_batch(chain, goal[:10], **kwargs)
        seconds = []
        for _ in range(runs):
            started = time.perf_counter()
            batch = solve_batch(chain, goal, **kwargs)
            seconds.append(time.perf_counter() - started)
        ok = [judge.reaches(q, T_k, mode) and judge.within_limits(q) for q, T_k in zip(batch.Q, T)]
        out[mode] = IterativeBatchOutcome(mode, len(T), runs, 1e6 * float(np.median(seconds)) / len(T), sum(ok),
                                          int(batch.success.sum()), int(sum(c and not o for c, o in zip(batch.success, ok))))
    return out


def judge_analytic(results: list, seconds: list[float], targets: list[np.ndarray], judge: Judge) -> Outcome:
    """Analytic solver (time per call of solve, which returns all solutions): success = at least
    one within-limit solution that MuJoCo's FK confirms; it claims success when it lists a
    within-limit solution."""
    out = Outcome(seconds=list(seconds))
    for result, T in zip(results, targets):
        out.n += 1
        claimed = bool(result.valid)
        ok = any(judge.reaches(s.q, T, "pose") and judge.within_limits(s.q) for s in result.solutions)
        reaches_any = any(judge.reaches(s.q, T, "pose") for s in result.solutions)
        out.success += ok
        out.reach_outside += reaches_any and not ok
        out.claimed += claimed
        out.false_success += claimed and not ok
    return out


def ik_benchmark(solvers: dict, analytic: SphericalWristIK, targets: Targets, judge: Judge,
                 log: Callable[[str], None]) -> tuple[dict, dict]:
    """({(solver, mode): Outcome or why not} on the reachable targets, and on the unreachable ones)."""
    reach, unreach = {}, {}
    jobs = {}
    for solver, mode in IK_ROWS:
        key = (solver, mode)
        if solver == "armbook analytic":
            jobs[key] = analytic.solve
        elif key in solvers:
            jobs[key] = solvers[key]
        else:
            reach[key] = unreach[key] = "not installed" if not peers.installed(solver) else "set-up failed"

    def judged(raw: dict, T_list: list[np.ndarray]) -> dict:
        return {key: judge_analytic(*raw[key], T_list, judge) if key[0] == "armbook analytic"
                else judge_answers(*raw[key], T_list, key[1], judge) for key in raw}

    log(f"IK, {len(targets.reachable)} reachable targets: " + "; ".join(f"{s} {m}" for s, m in jobs))
    reach.update(judged(run_interleaved(jobs, targets.reachable), targets.reachable))
    for mode, bad in (("position", targets.unreachable_position), ("pose", targets.unreachable_pose)):
        log(f"IK, {len(bad)} unreachable targets, {mode} mode")
        unreach.update(judged(run_interleaved({k: fn for k, fn in jobs.items() if k[1] == mode}, bad), bad))
    for key, o in unreach.items():  # a "success" on an unreachable target would mean the targets are wrong
        if isinstance(o, Outcome) and o.success:
            raise RuntimeError(f"{key}: {o.success} 'unreachable' targets were reached: the target construction is wrong")
    return reach, unreach


# --- the solvers ------------------------------------------------------------------------------


def _defaults(fn: Callable, passed: set[str]) -> str:
    """The keyword arguments of ``fn`` that have defaults and are not in ``passed``, as name=value."""
    return ", ".join(f"{p.name}={p.default!r}" for p in inspect.signature(fn).parameters.values()
                     if p.default is not inspect.Parameter.empty and p.name not in passed)


def _peer_solve(peer, mode: str, T: np.ndarray) -> peers.Answer:
    return peer.solve(T, mode)


def build_solvers(model: mujoco.MjModel, chain: KinematicChain, q0: np.ndarray) -> tuple[dict, dict]:
    """{(solver, mode): solve(T) -> Answer} for every available solver, and {solver: settings}."""
    solve, settings = {}, {}
    iterative = IKSolver(model, SITE, ARM_JOINTS)

    def armbook(mode: str, alpha: float):
        def run(T: np.ndarray) -> peers.Answer:
            r = iterative.solve(T[:3, 3] if mode == "position" else T, q0=q0, mode=mode, tol=TOL, tol_rot=TOL_ROT,
                                max_iter=MAX_ITER, alpha=alpha)
            return peers.Answer(r.q, r.success, r.iterations)
        return run

    for name, alpha in ARMBOOK_ALPHA.items():
        for mode in ("position", "pose"):
            solve[(name, mode)] = armbook(mode, alpha)
    others = _defaults(IKSolver.solve, {"data", "q0", "mode", "tol", "tol_rot", "max_iter", "alpha"})
    for name, alpha in ARMBOOK_ALPHA.items():
        settings[name] = (
            f"{name}: armbook {peers.version('armbook')}, `IKSolver(model, \"{SITE}\", j1..j6).solve(target, q0=q0, "
            f"mode=..., tol={TOL:g}, tol_rot={TOL_ROT:g}, max_iter={MAX_ITER}, alpha={alpha:g})`, built once (its fast "
            f"path, `armbook.ik_fast`); the other keyword arguments at their defaults ({others}).")
    settings["armbook analytic"] = (
        f"armbook {peers.version('armbook')}: `SphericalWristIK(model, \"{SITE}\").solve(T)`, built once; the time is "
        "per call, which returns all solutions; success = at least one solution inside the limits that MuJoCo's "
        "FK confirms; it \"claims\" success when it lists one within the limits (`result.valid`).")
    makers = {
        "ikpy": lambda: peers.IkpyPeer(model, SITE, q0, MAX_ITER),
        "dm_control": lambda: peers.DmControlPeer(str(XML), SITE, ARM_JOINTS, q0, TOL, TOL_ROT, MAX_ITER),
        "mink": lambda: peers.MinkPeer(model, SITE, np.array([j.qpos_adr for j in chain.joints]), q0, TOL, TOL_ROT,
                                       MAX_ITER),
    }
    for name, make in makers.items():
        if not peers.installed(name):
            settings[name] = f"{name}: not installed (`pip install -e \".[bench]\"`)."
            continue
        try:
            peer = make()
        except Exception as exc:  # report, don't hide: the rows then say why
            settings[name] = f"{name}: could not be set up: {type(exc).__name__}: {exc}"
            continue
        settings[name] = peer.settings
        for mode in ("position", "pose"):
            solve[(name, mode)] = functools.partial(_peer_solve, peer, mode)
    return solve, settings


# --- profiles ---------------------------------------------------------------------------------


@dataclass
class Entry:
    """One function in a profile: name, "file:line", calls, own and cumulative seconds."""

    func: str
    where: str
    calls: int
    own: float
    cumulative: float


@dataclass
class Profile:
    """One cProfile run of ``calls`` calls of the thing profiled (``total``: profiled seconds)."""

    title: str
    calls: int
    total: float
    by_own: list[Entry]       # every function, most own time first
    armbook: list[Entry]      # armbook's functions, most cumulative time first


#: Rows per profile table.
TOP = 10


def profile(title: str, fn: Callable[[], None], calls: int, top: int = TOP) -> Profile:
    """cProfile ``fn`` (which makes ``calls`` calls of the thing profiled)."""
    pr = cProfile.Profile()
    pr.enable()
    fn()
    pr.disable()
    st = pstats.Stats(pr)
    package = Path(armbook.__file__).resolve().parent
    entries, ours = [], []
    for (file, line, func), (_, nc, tt, ct, _) in st.stats.items():
        entry = Entry(func, f"{_short(file)}:{line}", nc, tt, ct)
        entries.append(entry)
        if Path(file).resolve().is_relative_to(package):
            ours.append(entry)
    return Profile(title, calls, max(st.total_tt, 1e-12),
                   sorted(entries, key=lambda e: e.own, reverse=True)[:top],
                   sorted(ours, key=lambda e: e.cumulative, reverse=True)[:top])


def _short(file: str) -> str:
    """A profile entry's file, short: "armbook/ik.py", "numpy/linalg/_linalg.py", or "~" (built-in)."""
    path = file.replace("\\", "/")
    for marker in ("site-packages/", "/lib/", "/benchmarks/"):
        if marker in path:
            return path.split(marker, 1)[1]
    return path


def profiles(n: int, chain: KinematicChain, analytic: SphericalWristIK, solvers: dict,
             targets: Targets) -> list[Profile]:
    """The armbook solvers and the one-pose FK, each on ``n`` calls under cProfile."""
    P = targets.reachable[:n]
    Q = chain.sample_q(len(P), np.random.default_rng(5))
    pose = solvers[(ARMBOOK_FULL, "pose")]
    return [profile("armbook analytic, `SphericalWristIK.solve`", lambda: [analytic.solve(T) for T in P], len(P)),
            profile(f"{ARMBOOK_FULL}, pose mode, `IKSolver.solve`", lambda: [pose(T) for T in P], len(P)),
            profile("armbook one-pose FK, `KinematicChain.fk(q)`", lambda: [chain.fk(q) for q in Q], len(Q))]
