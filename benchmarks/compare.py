"""Benchmark: armbook against the tools a reader would otherwise use, side by side in one run.

    .venv/bin/python benchmarks/compare.py [--targets 1000] [--unreachable 300] [--out benchmarks/RESULTS.md]
    .venv/bin/python benchmarks/compare.py --smoke --out /tmp/results.md      (a few of everything, ~30 s)

On the same 6-axis model (models/arm6.xml, site end_effector, joints j1..j6) and the same
seeded targets, in this one process:

1. IK. armbook's iterative solver (position-only and full pose) and its analytic solver
   against ikpy, dm_control and mink (adapters in benchmarks/peers.py). Every answer is
   judged here, not by the solver: MuJoCo's mj_kinematics recomputes the site pose from the
   returned q, and the answer counts as a success only if the position error is < 1e-4 m
   (and the orientation error < 1e-3 rad in pose mode) AND every joint is inside its range.
   Per solver and mode: success rate, false successes (the solver says "success" but FK or
   the limits refute it), answers that reach the target but break a limit, and the median
   and 95th-percentile wall time per solve. Unreachable targets: how many each solver
   reports as failures, and its false successes.
2. FK. armbook's batched, vectorised FK against a Python loop over mj_kinematics and a loop
   over ikpy's forward_kinematics, in ns per configuration.
3. Interaction. The median slider-update time of each chapter's main demo, built by its
   builder in lib/armbook/demos and moved through one control.
4. The book. Every notebook executed in a fresh kernel (nbconvert's ExecutePreprocessor, as
   lib/armbook/authoring.py does, but nothing is written back), with the sum.

The IK solvers take turns in blocks of targets (see :func:`run_interleaved`), so that load
from other processes on this shared machine falls on all of them alike. The report (machine,
package versions, date, every table, the goals of issue 7 as measured ratios and in words,
cProfile profiles of the armbook solvers and "what-if" timings of the cheap fixes they point
at, measured by patching armbook in this process only) goes to --out and to stdout. A peer
that is not installed gets rows that say so. Nothing is asserted about times.
"""

from __future__ import annotations

import argparse
import contextlib
import cProfile
import datetime
import math
import os
import platform
import pstats
import sys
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
from armbook.models import load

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

IK_ROWS = [  # (solver, mode), in table order
    ("armbook iterative", "position"), ("armbook iterative", "pose"), ("armbook analytic", "pose"),
    ("ikpy", "position"), ("ikpy", "pose"),
    ("dm_control", "position"), ("dm_control", "pose"),
    ("mink", "position"), ("mink", "pose"),
]
PEER_OF = {"ikpy": "ikpy", "dm_control": "dm_control", "mink": "mink"}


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

    # Geometry, read from the model at q = 0: the J2 anchor (shoulder, on the J1 axis), the J3
    # anchor (elbow), the J4 anchor (wrist centre) and the TCP. Consecutive points sit in one
    # rigid body each, so whatever the joints do, |wrist centre - shoulder| <= a + b and
    # |TCP - shoulder| <= a + b + c (triangle inequality).
    data = mujoco.MjData(model)
    mujoco.mj_kinematics(model, data)
    anchor = {j: data.xanchor[model.joint(j).id].copy() for j in ("j2", "j3", "j4")}
    tcp = data.site_xpos[model.site(SITE).id].copy()
    a = float(np.linalg.norm(anchor["j3"] - anchor["j2"]))
    b = float(np.linalg.norm(anchor["j4"] - anchor["j3"]))
    c = float(np.linalg.norm(tcp - anchor["j4"]))
    shoulder = anchor["j2"]
    reach, arm_reach = a + b + c, a + b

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
    note: str = ""

    @property
    def rate(self) -> float:
        return self.success / self.n if self.n else math.nan

    def ms(self) -> tuple[float, float]:
        return _timing.median_p95([1e3 * s for s in self.seconds])


@dataclass
class Job:
    """One thing to time on every target: ``fn(T)``, optionally inside ``patch`` (a context
    manager entered and left around each block of calls)."""

    key: object
    fn: Callable[[np.ndarray], object]
    patch: Callable[[], contextlib.AbstractContextManager] | None = None  # entered once per block


#: Targets per block in :func:`run_interleaved`.
BLOCK = 50


def run_interleaved(jobs: list[Job], targets: list[np.ndarray], block: int = BLOCK) -> dict:
    """Time every job on every target, interleaved in blocks: the targets are cut into blocks of
    ``block``, and each job solves a whole block before the next job does (the job order rotated
    by one per block). Each job first solves the block's first target once, untimed, so that its
    timed calls run warm, as in a loop over many targets with one solver; and a burst of load
    from another process on this shared machine falls on all jobs alike instead of on whichever
    ran at that moment. Returns {key: (outputs, seconds)}, in target order.
    """
    out = {job.key: ([], []) for job in jobs}
    for b, start in enumerate(range(0, len(targets), block)):
        chunk = targets[start:start + block]
        for i in range(len(jobs)):
            job = jobs[(b + i) % len(jobs)]
            outputs, seconds = out[job.key]
            with job.patch() if job.patch else contextlib.nullcontext():
                job.fn(chunk[0])  # warm-up, untimed
                for T in chunk:
                    t0 = time.perf_counter()
                    answer = job.fn(T)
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


def judge_analytic(results: list, seconds: list[float], targets: list[np.ndarray], judge: Judge) -> Outcome:
    """Analytic solver (time per pose for ALL solutions): success = at least one within-limit
    solution that MuJoCo's FK confirms; it claims success when it lists a within-limit solution."""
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
    """({(solver, mode): Outcome or "not installed"} on the reachable targets, and on the unreachable ones)."""
    reach, unreach = {}, {}
    available = []
    for solver, mode in IK_ROWS:
        peer = PEER_OF.get(solver)
        if peer is not None and (solver, mode) not in solvers:
            reach[(solver, mode)] = unreach[(solver, mode)] = (
                "not installed" if not peers.installed(peer) else "set-up failed")
            continue
        available.append((solver, mode))
    fn = lambda key: analytic.solve if key[0] == "armbook analytic" else solvers[key]  # noqa: E731

    def judged(raw: dict, T_list: list[np.ndarray]) -> dict:
        return {key: judge_analytic(*raw[key], T_list, judge) if key[0] == "armbook analytic"
                else judge_answers(*raw[key], T_list, key[1], judge) for key in raw}

    log(f"IK, {len(targets.reachable)} reachable targets: " + "; ".join(f"{s} {m}" for s, m in available))
    reach.update(judged(run_interleaved([Job(k, fn(k)) for k in available], targets.reachable), targets.reachable))
    for mode, bad in (("position", targets.unreachable_position), ("pose", targets.unreachable_pose)):
        keys = [k for k in available if k[1] == mode]
        log(f"IK, {len(bad)} unreachable targets, {mode} mode")
        unreach.update(judged(run_interleaved([Job(k, fn(k)) for k in keys], bad), bad))
    for key, o in unreach.items():  # a "success" on an unreachable target would mean the targets are wrong
        if isinstance(o, Outcome) and o.success:
            raise RuntimeError(f"{key}: {o.success} 'unreachable' targets were reached: the target construction is wrong")
    return reach, unreach


# --- the solvers ------------------------------------------------------------------------------


def build_solvers(model: mujoco.MjModel, chain: KinematicChain, q0: np.ndarray) -> tuple[dict, dict]:
    """{(solver, mode): solve(T) -> Answer} for every available solver, and {solver: settings}."""
    solve, settings, errors = {}, {}, {}
    iterative = IKSolver(model, SITE, ARM_JOINTS)

    def armbook(mode: str):
        def run(T: np.ndarray) -> peers.Answer:
            r = iterative.solve(T[:3, 3] if mode == "position" else T, q0=q0, mode=mode, tol=TOL, tol_rot=TOL_ROT,
                                max_iter=MAX_ITER)
            return peers.Answer(r.q, r.success, r.iterations)
        return run

    for mode in ("position", "pose"):
        solve[("armbook iterative", mode)] = armbook(mode)
    settings["armbook iterative"] = (
        f"armbook {peers.version('armbook')}: `IKSolver(model, \"{SITE}\", j1..j6).solve(target, q0=q0, mode=..., "
        f"tol={TOL:g}, tol_rot={TOL_ROT:g}, max_iter={MAX_ITER})`, the other settings at their defaults (damped least "
        "squares λ = 0.02, step fraction α = 0.5, at most 0.5 rad per joint per step, stall test over 25 "
        "iterations, joints clamped at their limits); built once, solves reuse its scratch MjData.")
    settings["armbook analytic"] = (
        f"armbook {peers.version('armbook')}: `SphericalWristIK(model, \"{SITE}\").solve(T)`, built once; the time is "
        "per pose for all (up to 8) solutions, each already checked by its own batched FK; success = at least one "
        "solution inside the limits that MuJoCo's FK confirms; it \"claims\" success when it lists one within the "
        "limits (`result.valid`).")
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
            errors[name] = f"{type(exc).__name__}: {exc}"
            settings[name] = f"{name}: could not be set up: {errors[name]}"
            continue
        settings[name] = peer.settings
        for mode in ("position", "pose"):
            solve[(name, mode)] = (lambda p, m: (lambda T: p.solve(T, m)))(peer, mode)
    return solve, settings


# --- FK ---------------------------------------------------------------------------------------


@dataclass
class FKRow:
    method: str
    n: int
    ns_per_config: float
    worst: float | None  # worst |Δp| against mj_kinematics (m)
    note: str = ""


def fk_benchmark(model, data, chain: KinematicChain, n_batch: int, n_loop: int, n_ikpy: int) -> list[FKRow]:
    """Batched armbook FK vs loops over mj_kinematics, armbook's one-pose fk and ikpy's FK."""
    Q = chain.sample_q(n_batch, np.random.default_rng(11))
    adr = [j.qpos_adr for j in chain.joints]
    sid = model.site(SITE).id
    chain.fk_batch(Q[:1000])  # warm-up
    p_batch, t_batch = _timing.timed(lambda: chain.fk_batch(Q))
    Q_loop = Q[:n_loop]
    p_mj, t_mj = _timing.mj_kinematics_loop(model, data, adr, sid, Q_loop)
    rows = [FKRow("armbook `KinematicChain.fk_batch(Q)` (vectorised, positions)", n_batch, 1e9 * t_batch / n_batch,
                  float(np.abs(p_batch[:n_loop] - p_mj).max())),
            FKRow("Python loop over `mujoco.mj_kinematics` (write qpos, read site_xpos)", n_loop, 1e9 * t_mj / n_loop, 0.0)]
    p_one, t_one = _timing.timed(lambda: np.array([chain.fk(q)[:3, 3] for q in Q_loop[:n_ikpy]]))
    rows.append(FKRow("Python loop over armbook `KinematicChain.fk(q)` (one 4x4 each)", n_ikpy, 1e9 * t_one / n_ikpy,
                      float(np.abs(p_one - p_mj[:n_ikpy]).max())))
    if peers.installed("ikpy"):
        ik = peers.IkpyPeer(model, SITE, np.zeros(chain.n), MAX_ITER)
        full = np.zeros((n_ikpy, len(ik.chain.links)))
        full[:, ik.active] = Q_loop[:n_ikpy]
        p_ik, t_ik = _timing.timed(lambda: np.array([ik.chain.forward_kinematics(f)[:3, 3] for f in full]))
        rows.append(FKRow("Python loop over ikpy `Chain.forward_kinematics` (numpy backend)", n_ikpy,
                          1e9 * t_ik / n_ikpy, float(np.abs(p_ik - p_mj[:n_ikpy]).max())))
    else:
        rows.append(FKRow("Python loop over ikpy `Chain.forward_kinematics` (numpy backend)", 0, math.nan, None,
                          "not installed"))
    return rows


# --- interaction ------------------------------------------------------------------------------


@dataclass
class SliderRow:
    chapter: str
    builder: str
    control: str
    n: int = 0
    median: float = math.nan
    p95: float = math.nan
    note: str = ""


def _values(control, n: int, rng: np.random.Generator) -> np.ndarray:
    """n seeded values across a control's range (log-uniform for a log slider)."""
    lo, hi = float(control.min), float(control.max)
    if type(control).__name__ == "FloatLogSlider":  # its min and max are exponents of its base
        lo, hi = control.base ** lo, control.base ** hi
        return np.exp(rng.uniform(math.log(lo), math.log(hi), n))
    step = getattr(control, "step", None)
    values = rng.uniform(lo, hi, n)
    if isinstance(step, int) or type(control).__name__ == "IntSlider":
        values = np.round(values).astype(int)
    return values


def chapter_demos(smoke: bool) -> list[tuple[str, str, str, Callable]]:
    """(chapter, builder call, control, build()) for every chapter with a live demo."""
    from armbook.demos.anatomy import arm_explorer
    from armbook.demos.fk import arm6_dh_frames
    from armbook.demos.frames import base_frames_explorer
    from armbook.demos.ik import follow_target
    from armbook.demos.jacobian import arm6_jacobian_demo
    from armbook.demos.redundancy import self_motion_explorer
    from armbook.demos.singularity import SWEEP_LAMBDA, sweep_explorer
    from armbook.demos.workspace import annulus_explorer

    n_free, n_confirm = (33_000, 30_000) if smoke else (3_300_000, 3_000_000)

    def slice_demo():  # the cloud of chapter 5, with the notebook's sample sizes and seeds
        from armbook.demos.workspace6 import slice_explorer
        from armbook.workspace6 import sample_workspace

        model, data = load("arm6")
        chain = KinematicChain.from_model(model, SITE)
        samples = sample_workspace(chain, n_free, seed=5)
        q_lim = samples.q_limited
        q_confirm = chain.sample_q(n_confirm, np.random.default_rng(50))
        q_all = np.vstack([q_lim, q_confirm])
        p_all = np.vstack([chain.fk_batch(q_lim), chain.fk_batch(q_confirm)])
        p_shoulder = data.xpos[model.body("link2").id].copy()
        bound = (np.linalg.norm(model.body("link3").pos) + np.linalg.norm(model.body("link4").pos)
                 + np.linalg.norm(model.site(SITE).pos))
        return slice_explorer(p_all, q_all, samples.p_world, p_shoulder, bound, half_width=0.02, min_count=5,
                              mode="compare")

    return [
        ("01 anatomy", "`anatomy.arm_explorer()`", "j1", arm_explorer),
        ("02 pose and frames", "`frames.base_frames_explorer()`", "yaw", base_frames_explorer),
        ("03 forward kinematics", "`fk.arm6_dh_frames()`", "j2", arm6_dh_frames),
        ("04 workspace", "`workspace.annulus_explorer(0.3, 0.25, point=(0.4, 0.2))`", "x",
         lambda: annulus_explorer(0.3, 0.25, point=(0.4, 0.2))),
        ("05 workspace (6-axis)", f"`workspace6.slice_explorer(...)` ({n_free + n_confirm:,} sampled poses, "
         "mode compare)", "slice", slice_demo),
        ("06 Jacobian", "`jacobian.arm6_jacobian_demo()`", "j3", arm6_jacobian_demo),
        ("07 singularities", "`singularity.sweep_explorer(eps=0.01, lam=SWEEP_LAMBDA)`", "eps",
         lambda: sweep_explorer(eps=0.01, lam=SWEEP_LAMBDA)),
        ("08 inverse kinematics", "`ik.follow_target(start=(-0.35, 0.15, 0.30))` (one IK solve per move)", "x",
         lambda: follow_target(start=(-0.35, 0.15, 0.30))),
        ("09 redundancy", "`redundancy.self_motion_explorer()`", "s", self_motion_explorer),
    ]


NO_DEMO = [("00 index", "front page"), ("10 troubleshooting", "static figures only"),
           ("11 concept map", "static figures only")]


def interaction_benchmark(n_moves: int, smoke: bool) -> list[SliderRow]:
    rows = []
    for chapter, builder, control, build in chapter_demos(smoke):
        row = SliderRow(chapter, builder, control)
        try:
            demo = build()
            c = demo.controls[control]
            rng = np.random.default_rng(3)
            _timing.set_times_ms(c, _values(c, 3, rng))  # warm-up
            times = _timing.set_times_ms(c, _values(c, n_moves, rng))
            row.n, (row.median, row.p95) = len(times), _timing.median_p95(times)
            view = getattr(demo, "view", None)
            if view is not None and hasattr(view, "close"):
                view.close()
        except Exception as exc:
            row.note = f"failed: {type(exc).__name__}: {exc}"
        rows.append(row)
    return rows


# --- the book ---------------------------------------------------------------------------------


def book_benchmark(which: str) -> tuple[list[tuple[str, float, str]], str]:
    """Execute notebooks in fresh kernels without writing them back: [(name, seconds, note)]."""
    if which == "none":
        return [], "nothing (--book none)"
    import nbformat
    from nbconvert.preprocessors import ExecutePreprocessor

    from armbook.export import book_notebooks

    paths = book_notebooks()
    if which == "index":
        paths = paths[:1]
    rows = []
    for path in paths:
        nb = nbformat.read(path, as_version=4)
        t0 = time.perf_counter()
        note = ""
        try:
            ExecutePreprocessor(timeout=900, kernel_name="python3", store_widget_state=False).preprocess(
                nb, {"metadata": {"path": str(path.parent)}})
        except Exception as exc:
            note = f"failed: {type(exc).__name__}"
        rows.append((path.name, time.perf_counter() - t0, note))
    return rows, ("every notebook" if which == "all" else "only the front page (smoke run)")


# --- profiles ---------------------------------------------------------------------------------


def profile(fn: Callable[[], None], focus: list[tuple[str, str]],
            top: int = 10) -> tuple[float, list[str], list[str], dict[str, float]]:
    """cProfile ``fn``; return (total s, top functions by own time, cumulative share of ``focus``
    as table rows, and the same shares in % by focus key).

    ``focus``: (label, "file-suffix:function") pairs whose cumulative time is reported (several
    keys joined by "|" are added up).
    """
    pr = cProfile.Profile()
    pr.enable()
    fn()
    pr.disable()
    st = pstats.Stats(pr)
    total = max(st.total_tt, 1e-12)
    entries = sorted(st.stats.items(), key=lambda kv: kv[1][2], reverse=True)[:top]
    lines = []
    for (file, line, func), (cc, nc, tt, ct, _) in entries:
        where = _short(file)
        lines.append(f"| `{func}` ({where}:{line}) | {nc:,} | {100 * tt / total:.1f} % | {100 * ct / total:.1f} % |")
    shares, by_key = [], {}
    for label, keys in focus:
        ct = 0.0
        for key in keys.split("|"):
            suffix, func = key.rsplit(":", 1)
            ct += sum(v[3] for (file, _, f), v in st.stats.items() if f == func and file.endswith(suffix))
        shares.append(f"| {label} | {100 * ct / total:.1f} % |")
        by_key[keys] = 100 * ct / total
    return total, lines, shares, by_key


def _short(file: str) -> str:
    """A profile entry's file, short: "armbook/ik.py", "numpy/linalg/_linalg.py", or "~" (built-in)."""
    path = file.replace("\\", "/")
    for marker in ("site-packages/", "/lib/", "/benchmarks/"):
        if marker in path:
            return path.split(marker, 1)[1]
    return path


def what_if(model: mujoco.MjModel, analytic: SphericalWristIK, targets: list[np.ndarray], q0: np.ndarray,
            judge: Judge, solvers: dict) -> dict[str, tuple[str, float, int, int]]:
    """Cheap changes the profiles point at, measured on the same targets by patching armbook IN
    THIS PROCESS ONLY (each patch is in force only around its own blocks of calls; lib/ is not
    edited), all variants interleaved in blocks as in :func:`run_interleaved`.

    dm_control and mink (when installed) are timed again on the same targets for a like-for-like
    comparison. Returns {key: (label, median ms per solve, successes, targets)}.
    """
    import armbook.fk as fk_module
    import armbook.ik as ik_module

    jobs, labels, modes = [], {}, {}

    def add(key: str, label: str, fn, mode: str, patch=None) -> None:
        jobs.append(Job(key, fn, patch))
        labels[key], modes[key] = label, mode

    identity: dict[int, bool] = {}
    original_times_constant = fk_module._times_constant

    def times_constant_cached(R, C, N):  # the identity test done once per constant, not per call
        key = id(C)
        if key not in identity:
            identity[key] = bool(np.allclose(C, np.eye(3), atol=1e-15, rtol=0))
        return R if identity[key] else original_times_constant(R, C, N)

    @contextlib.contextmanager
    def patched(module, name: str, replacement):
        original = getattr(module, name)
        setattr(module, name, replacement)
        try:
            yield
        finally:
            setattr(module, name, original)

    def raw_dls(J, dx, lam):  # the same step without dls_step's input checks (J, dx, λ are already valid here)
        return J.T @ np.linalg.solve(J @ J.T + lam * lam * np.eye(J.shape[0]), dx)

    solver = IKSolver(model, SITE, ARM_JOINTS)

    def iterative(mode: str, **options):
        def run(T):
            r = solver.solve(T[:3, 3] if mode == "position" else T, q0=q0, mode=mode, tol=TOL, tol_rot=TOL_ROT,
                             max_iter=MAX_ITER, **options)
            return peers.Answer(r.q, r.success, r.iterations)
        return run

    no_checks = lambda: patched(ik_module, "dls_step", raw_dls)  # noqa: E731
    add("analytic", "analytic, as shipped", analytic.solve, "analytic")
    add("analytic cached", "analytic, `fk._times_constant` told once which link rotations are the identity",
        analytic.solve, "analytic", lambda: patched(fk_module, "_times_constant", times_constant_cached))
    for mode in ("position", "pose"):
        add(mode, f"iterative {mode}, as shipped (α = 0.5)", iterative(mode), mode)
        add(f"{mode} raw", f"iterative {mode}, `dls_step` without its per-call input checks", iterative(mode), mode,
            no_checks)
        add(f"{mode} raw alpha1", f"iterative {mode}, the same and α = 1 (full DLS steps; a solver setting)",
            iterative(mode, alpha=1.0), mode, no_checks)
        add(f"{mode} alpha1", f"iterative {mode}, α = 1 only", iterative(mode, alpha=1.0), mode)
        for peer in ("dm_control", "mink"):
            if (peer, mode) in solvers:
                add(f"{mode} {peer}", f"{peer} {mode}, the same targets (for comparison)", solvers[(peer, mode)], mode)
    raw = run_interleaved(jobs, targets)
    rows: dict[str, tuple[str, float, int, int]] = {}
    for key, (outputs, seconds) in raw.items():
        if modes[key] == "analytic":
            o = judge_analytic(outputs, seconds, targets, judge)
        else:
            o = judge_answers(outputs, seconds, targets, modes[key], judge)
        rows[key] = (labels[key], o.ms()[0], o.success, o.n)
    return rows


def profile_section(n: int, model, chain: KinematicChain, analytic: SphericalWristIK, solvers: dict,
                    targets: Targets, q0: np.ndarray, judge: Judge, log: Callable[[str], None]):
    """Profiles of the armbook solvers and the one-pose FK on ``n`` calls, and the what-if rows.

    Returns (markdown lines, {focus key: % of the call}, what-if rows).
    """
    if not n:
        return ["Not run (--profile 0).", ""], {}, {}
    P = targets.reachable[:n]
    Q_prof = chain.sample_q(len(P), np.random.default_rng(5))
    solver_pose = solvers[("armbook iterative", "pose")]
    prof = [
        ("armbook analytic, `SphericalWristIK.solve`", lambda: [analytic.solve(T) for T in P],
         [("`KinematicChain.fk_batch` (the FK check of the candidates)", "fk.py:fk_batch"),
          ("`fk._times_constant` (inside fk_batch)", "fk.py:_times_constant"),
          ("`numpy.allclose` (all callers)", "numeric.py:allclose"),
          ("`frames.check_transform` (input validation)", "frames.py:check_transform"),
          ("`JointSpace.into_range` + `JointSpace.within`", "ik_analytic.py:into_range|ik_analytic.py:within"),
          ("`SphericalWristIK.wrist_solutions`", "ik_analytic.py:wrist_solutions"),
          ("`SphericalWristIK.arm_solutions`", "ik_analytic.py:arm_solutions")]),
        ("armbook iterative, pose mode, `IKSolver.solve`", lambda: [solver_pose(T) for T in P],
         [("`jacobian.site_jacobian` (mj_kinematics + mj_comPos + mj_jacSite)", "jacobian.py:site_jacobian"),
          ("`singularity.dls_step` (validation + solve)", "singularity.py:dls_step"),
          ("  of which `numpy.linalg.solve`", "_linalg.py:solve"),
          ("`IKSolver._step` (clamping, incl. dls_step)", "ik.py:_step"),
          ("`IKSolver._advance` (limits, wrapping)", "ik.py:_advance"),
          ("`frames.so3_log` (the orientation error)", "frames.py:so3_log"),
          ("`mujoco.mj_kinematics` (all callers)", "~:<built-in method mujoco._functions.mj_kinematics>")]),
        ("armbook one-pose FK, `KinematicChain.fk(q)` (not used inside the solvers)",
         lambda: [chain.fk(q) for q in Q_prof],
         [("`frames.make_transform` (26 per call)", "frames.py:make_transform"),
          ("  of which `frames.check_rotation` (validating constant rotations)", "frames.py:check_rotation"),
          ("`frames.rot_axis`", "frames.py:rot_axis"),
          ("`joints.check_q`", "joints.py:check_q")]),
    ]
    lines, shares = [], {}
    for title, fn, focus in prof:
        total, top, rows, by_key = profile(fn, focus)
        shares.update(by_key)
        lines += [f"**{title}**, {len(P)} calls under cProfile: {1e3 * total / len(P):.3f} ms per call "
                  "(profiled, so slower than the timings above).", "",
                  "| function | calls | own time | cumulative |", "|---|---|---|---|", *top, "",
                  "| part | share of the call (cumulative) |", "|---|---|", *rows, ""]
    log("what-if")
    whatif = what_if(model, analytic, P, q0, judge, solvers)
    lines += ["**What the profiles point at, measured.** The same first "
              f"{len(P)} reachable targets, with armbook patched in this process only (lib/ is unchanged; "
              f"each patch is in force only around its own calls), all variants interleaved in blocks of {BLOCK} "
              "targets as above:", "",
              "| variant | median ms/solve | success (FK + limits) |", "|---|---|---|",
              *[f"| {label} | {ms:.3f} | {fmt_pct(ok, n_t)} |" for label, ms, ok, n_t in whatif.values()], ""]
    return lines, shares, whatif


def plain_words(reach: dict, unreach: dict, shares: dict, whatif: dict, fk_rows: list[FKRow]) -> list[str]:
    """The goals and the profiles' findings in sentences, every number from this run."""
    ok = lambda o: isinstance(o, Outcome)  # noqa: E731
    pct = lambda o: f"{100 * o.rate:.1f} %"  # noqa: E731
    med = lambda o: o.ms()[0]  # noqa: E731
    iters = lambda o: float(np.median(o.iterations)) if o.iterations else math.nan  # noqa: E731
    out = []
    for mode in ("position", "pose"):
        mine = reach.get(("armbook iterative", mode))
        others = [(p, reach[(p, mode)]) for p in PEER_OF if ok(reach.get((p, mode)))]
        if not (ok(mine) and others):
            continue
        better = [p for p, o in others if o.rate > mine.rate]
        text = (f"**Success, {mode} mode: {'met' if not better else 'NOT met'}.** armbook's iterative solver reaches "
                f"{pct(mine)} of the reachable targets within tolerance and limits; " +
                ", ".join(f"{p} {pct(o)}" for p, o in others) + ".")
        dm = reach.get(("dm_control", mode))
        if ok(dm) and dm.reach_outside:
            text += (f" dm_control gets the tool onto the target in {100 * (dm.success + dm.reach_outside) / dm.n:.1f} % "
                     f"of the cases, but it does not enforce joint limits: {100 * dm.reach_outside / dm.n:.1f} % of its "
                     f"answers break one ({dm.wrap_fixable} of those would fit after moving joint angles by whole turns), "
                     f"and it calls "
                     f"{100 * dm.false_success / dm.n:.1f} % of its answers successes that are not.")
        out.append(text)
    for mode in ("position", "pose"):
        mine = reach.get(("armbook iterative", mode))
        for peer in ("dm_control", "mink"):
            theirs = reach.get((peer, mode))
            if not (ok(mine) and ok(theirs)):
                continue
            a, b = med(mine), med(theirs)
            if a < b:
                out.append(f"**Speed vs {peer}, {mode} mode: met.** Median {a:.3f} ms against {b:.3f} ms "
                           f"({b / a:.2f}x).")
                continue
            out.append(f"**Speed vs {peer}, {mode} mode: NOT met.** armbook's median solve takes {a:.3f} ms, {peer}'s "
                       f"{b:.3f} ms: armbook is {a / b:.1f}x slower. armbook needs a median of {iters(mine):.0f} "
                       f"iterations against {peer}'s {iters(theirs):.0f}, at roughly {1e3 * a / iters(mine):.0f} µs "
                       f"against {1e3 * b / iters(theirs):.0f} µs per iteration (median time / median iterations).")
    analytic = reach.get(("armbook analytic", "pose"))
    iter_pose = {s: reach[(s, "pose")] for s in ("armbook iterative", *PEER_OF) if ok(reach.get((s, "pose")))}
    if ok(analytic) and iter_pose:
        fastest = min(iter_pose, key=lambda s: med(iter_pose[s]))
        f, a = med(iter_pose[fastest]), med(analytic)
        own = med(iter_pose["armbook iterative"]) if "armbook iterative" in iter_pose else math.nan
        text = (f"**Analytic 100x faster than any iterative solver: {'met' if f / a >= 100 else 'NOT met'}.** "
                f"{a:.3f} ms per pose (all solutions) against {f:.3f} ms for the fastest iterative pose solve "
                f"({fastest}): {f / a:.1f}x; against armbook's own iterative pose solve {own / a:.1f}x.")
        bad = unreach.get(("armbook analytic", "pose"))
        if f / a < 100 and ok(bad):
            text += (f" 100x would mean at most {1e3 * f / 100:.1f} µs per pose ({1e3 * own / 100:.1f} µs against "
                     "armbook's own iterative solve), while the analytic solver's early exit on an unreachable pose "
                     f"(input checks and the wrist-centre test, no candidates to verify) alone takes "
                     f"{1e3 * med(bad):.1f} µs (median). No trimming of the kind found below gets this Python "
                     "implementation there.")
        out.append(text)
    if whatif:
        w = {k: v[1] for k, v in whatif.items()}
        s = {k: v[2] for k, v in whatif.items()}
        out.append(
            "**Cheap causes in armbook (profiles and what-if rows below).** Two were found by the first run of "
            "this benchmark and fixed in lib/ since: `fk._times_constant` called `np.allclose(C, I)` for every link on "
            "every call (it now reads the rotation's diagonal), and `solve_ik` re-validated J, Δx and λ inside "
            "`singularity.dls_step` on every iteration (it now calls `dls_step_unchecked` on its own arrays). What "
            f"is left: (1) the analytic solver spends {shares.get('fk.py:fk_batch', math.nan):.0f} % of its time in "
            "`KinematicChain.fk_batch` verifying its 8 candidates, and "
            f"{shares.get('fk.py:_times_constant', math.nan):.0f} % in `fk._times_constant`; caching the identity "
            f"test per chain would change the median solve from {w['analytic']:.3f} to {w['analytic cached']:.3f} ms "
            f"({w['analytic'] / w['analytic cached']:.2f}x). (2) In the iterative solver, `singularity.dls_step` (the "
            f"checked version) takes {shares.get('singularity.py:dls_step', math.nan):.0f} % of a pose solve, and "
            f"`numpy.linalg.solve` {shares.get('_linalg.py:solve', math.nan):.0f} %; the what-if without any checks: "
            f"position {w['position']:.3f} -> {w['position raw']:.3f} ms, pose {w['pose']:.3f} -> {w['pose raw']:.3f} ms. "
            "(3) Not a defect but a setting: α = 0.5 takes half of each DLS step, so the error shrinks about "
            "geometrically by half per iteration where the peers take full Gauss-Newton steps. With α = 1 as well: "
            f"position {w['position raw alpha1']:.3f} ms (success {s['position']} -> {s['position raw alpha1']} of "
            f"{whatif['position'][3]}), pose {w['pose raw alpha1']:.3f} ms (success {s['pose']} -> "
            f"{s['pose raw alpha1']}).")
        for mode in ("position", "pose"):
            mine_fixed = w.get(f"{mode} raw alpha1")
            verdict = [f"{peer} {w[f'{mode} {peer}']:.3f} ms ({'faster' if mine_fixed < w[f'{mode} {peer}'] else 'still slower'})"
                       for peer in ("dm_control", "mink") if f"{mode} {peer}" in w]
            if verdict and mine_fixed is not None:
                out.append(f"On those same {whatif[mode][3]} targets, armbook's {mode} solve with (2) and (3) takes "
                           f"{mine_fixed:.3f} ms (as shipped {w[mode]:.3f} ms) against " + ", ".join(verdict) + ".")
    one = next((r for r in fk_rows if "KinematicChain.fk(q)" in r.method), None)
    mj = next((r for r in fk_rows if "mj_kinematics" in r.method), None)
    ik = next((r for r in fk_rows if "ikpy" in r.method and not r.note), None)
    if one and mj:
        text = (f"**One-pose FK.** `KinematicChain.fk(q)` takes {one.ns_per_config / 1e3:.0f} µs per pose, "
                f"{one.ns_per_config / mj.ns_per_config:.0f}x a Python loop over `mj_kinematics`")
        if ik:
            text += f" and {one.ns_per_config / ik.ns_per_config:.0f}x ikpy's `forward_kinematics`"
        text += (f"; {shares.get('frames.py:make_transform', math.nan):.0f} % of it is in `frames.make_transform` "
                 "(26 calls per pose), which re-validates every constant link rotation each time "
                 f"(`check_rotation`, {shares.get('frames.py:check_rotation', math.nan):.0f} %). The IK solvers do "
                 "not use it (the analytic one uses `fk_batch`), so it does not enter the IK times above.")
        out.append(text)
    return [f"- {t}" for t in out]


# --- report -----------------------------------------------------------------------------------


def machine() -> list[str]:
    cpu = "unknown"
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.lower().startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    try:
        usable = len(os.sched_getaffinity(0))
    except AttributeError:
        usable = os.cpu_count()
    return [f"platform: {platform.platform()}, Python {platform.python_version()}",
            f"CPU: {cpu}; {os.cpu_count()} logical cores ({usable} usable by this process)",
            f"rendering: MUJOCO_GL={armbook.GL_BACKEND}"]


def fmt_pct(k: int, n: int) -> str:
    return f"{100 * k / n:.1f} % ({k:,}/{n:,})" if n else "—"


def ik_table(outcomes: dict, reachable: bool) -> list[str]:
    if reachable:
        head = ["| solver | mode | success (FK + limits) | says success | false successes | reaches but breaks a limit "
                "| median ms/solve | p95 ms/solve | median iterations |",
                "|---|---|---|---|---|---|---|---|---|"]
    else:
        head = ["| solver | mode | targets | reported as failure | false successes | median ms/solve | p95 ms/solve |",
                "|---|---|---|---|---|---|---|"]
    rows = []
    for solver, mode in IK_ROWS:
        o = outcomes.get((solver, mode))
        if isinstance(o, str) or o is None:
            text = o or "not run"
            cells = [text] * (7 if reachable else 5)
            rows.append(f"| {solver} | {mode} | " + " | ".join(cells) + " |")
            continue
        med, p95 = o.ms()
        iters = str(int(np.median(o.iterations))) if o.iterations else "—"
        if reachable:
            says = fmt_pct(o.claimed, o.n) if o.has_flag else "no flag"
            false = fmt_pct(o.false_success, o.n) if o.has_flag else "no flag"
            outside = fmt_pct(o.reach_outside, o.n)
            if o.reach_outside:
                outside += f"; {o.wrap_fixable:,} fixable by whole turns"
            rows.append(f"| {solver} | {mode} | {fmt_pct(o.success, o.n)} | {says} | {false} | "
                        f"{outside} | {med:.3f} | {p95:.3f} | {iters} |")
        else:
            failed = fmt_pct(o.n - o.claimed, o.n) if o.has_flag else "0 % (no flag: never reports a failure)"
            false = fmt_pct(o.false_success, o.n) if o.has_flag else "no flag"
            rows.append(f"| {solver} | {mode} | {o.n:,} | {failed} | {false} | {med:.3f} | {p95:.3f} |")
    return head + rows


def goals(reach: dict) -> tuple[list[str], list[str]]:
    """The issue's goals, as ratios from this run: (markdown lines, one-line verdicts)."""
    lines, verdicts = [], []
    ok = lambda o: isinstance(o, Outcome)  # noqa: E731
    lines.append("| goal | measured | met? |")
    lines.append("|---|---|---|")
    for mode in ("position", "pose"):
        mine = reach.get(("armbook iterative", mode))
        for peer in ("ikpy", "dm_control", "mink"):
            theirs = reach.get((peer, mode))
            if not (ok(mine) and ok(theirs)):
                lines.append(f"| armbook iterative ({mode}) at least as successful as {peer} | {peer}: "
                             f"{theirs if isinstance(theirs, str) else 'not run'} | — |")
                continue
            met = mine.rate >= theirs.rate
            lines.append(f"| armbook iterative ({mode}) at least as successful as {peer} | {100 * mine.rate:.1f} % vs "
                         f"{100 * theirs.rate:.1f} % (ratio {mine.rate / theirs.rate if theirs.rate else math.inf:.2f}) "
                         f"| {'yes' if met else '**no**'} |")
            verdicts.append(f"success {mode} vs {peer}: {100 * mine.rate:.1f} % vs {100 * theirs.rate:.1f} % -> "
                            f"{'met' if met else 'NOT met'}")
        for peer in ("dm_control", "mink"):
            theirs = reach.get((peer, mode))
            if not (ok(mine) and ok(theirs)):
                lines.append(f"| armbook iterative ({mode}) faster per solve than {peer} | {peer}: "
                             f"{theirs if isinstance(theirs, str) else 'not run'} | — |")
                continue
            a, b = mine.ms()[0], theirs.ms()[0]
            met = a < b
            lines.append(f"| armbook iterative ({mode}) faster per solve than {peer} | median {a:.3f} ms vs {b:.3f} ms: "
                         f"{peer} / armbook = {b / a:.2f} | {'yes' if met else '**no**'} |")
            verdicts.append(f"speed {mode} vs {peer}: {a:.3f} vs {b:.3f} ms median, {peer}/armbook = {b / a:.2f} -> "
                            f"{'met' if met else 'NOT met'}")
    analytic = reach.get(("armbook analytic", "pose"))
    iter_pose = {s: reach[(s, "pose")] for s, m in IK_ROWS if m == "pose" and s != "armbook analytic"
                 and ok(reach.get((s, "pose")))}
    if ok(analytic) and iter_pose:
        a = analytic.ms()[0]
        fastest = min(iter_pose, key=lambda s: iter_pose[s].ms()[0])
        f = iter_pose[fastest].ms()[0]
        met = f / a >= 100
        each = ", ".join(f"{s} {iter_pose[s].ms()[0] / a:.1f}x" for s in iter_pose)
        lines.append(f"| analytic at least 100x faster per pose than any iterative solver | analytic {a:.3f} ms vs the "
                     f"fastest iterative (pose mode), {fastest}, {f:.3f} ms: {f / a:.1f}x ({each}) "
                     f"| {'yes' if met else '**no**'} |")
        verdicts.append(f"analytic vs fastest iterative ({fastest}): {f / a:.1f}x (goal 100x) -> "
                        f"{'met' if met else 'NOT met'}")
    return lines, verdicts


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--targets", type=int, default=1000, help="reachable targets")
    parser.add_argument("--unreachable", type=int, default=300, help="unreachable targets (per mode)")
    parser.add_argument("--fk", type=int, default=200_000, help="configurations for the batched FK")
    parser.add_argument("--moves", type=int, default=100, help="slider moves per chapter demo")
    parser.add_argument("--book", choices=("all", "index", "none"), default="all",
                        help="notebooks to execute: all, only the front page, or none")
    parser.add_argument("--profile", type=int, default=200, help="solves per armbook profile (0: none)")
    parser.add_argument("--smoke", action="store_true",
                        help="a few of everything: 5 + 4 targets, small FK and interaction counts, only the front page")
    parser.add_argument("--out", type=Path, default=REPO / "benchmarks" / "RESULTS.md")
    args = parser.parse_args(argv)
    if args.smoke:
        args.targets, args.unreachable, args.fk, args.moves, args.profile = 5, 4, 2_000, 3, 10
        if args.book == "all":
            args.book = "index"
    if args.targets < 1 or args.unreachable < 2 or args.fk < 10 or args.moves < 1:
        parser.error("--targets >= 1, --unreachable >= 2, --fk >= 10, --moves >= 1")
    started = time.perf_counter()
    load_before = os.getloadavg()
    date = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")

    model, data = load("arm6")
    chain = KinematicChain.from_model(model, SITE)
    q0 = np.zeros(chain.n)
    targets = make_targets(model, chain, args.targets, args.unreachable)
    judge = Judge(model, chain)
    solvers, settings = build_solvers(model, chain, q0)
    analytic = SphericalWristIK(model, SITE)

    def log(msg: str) -> None:
        print(f"[{time.perf_counter() - started:7.1f} s] {msg}", file=sys.stderr, flush=True)

    reach, unreach = ik_benchmark(solvers, analytic, targets, judge, log)

    log("profiles")
    prof_lines, shares, whatif = profile_section(args.profile, model, chain, analytic, solvers, targets, q0, judge, log)

    log("FK")
    n_loop = min(args.fk, 100_000)
    fk_rows = fk_benchmark(model, data, chain, args.fk, n_loop, min(n_loop, 2_000 if not args.smoke else 200))
    log("interaction")
    slider_rows = interaction_benchmark(args.moves, args.smoke)
    log(f"book ({args.book})")
    book_rows, book_what = book_benchmark(args.book)
    load_after = os.getloadavg()
    goal_lines, verdicts = goals(reach)
    summary = plain_words(reach, unreach, shares, whatif, fk_rows)

    # --- the report ---
    cmd = "benchmarks/compare.py " + " ".join(argv if argv is not None else sys.argv[1:])
    L = [f"# armbook against its peers: one run of `{cmd.strip()}`", "",
         f"Written by `benchmarks/compare.py` on {date}; the whole run took {time.perf_counter() - started:.0f} s. "
         "All figures below come from this one run, on one machine, in one process (the book execution in kernels "
         "it started). Times are wall-clock (`time.perf_counter`) around one call; ms = milliseconds.", "",
         "## Machine and versions", "", *[f"- {m}" for m in machine()],
         f"- load average (1, 5, 15 min) at the start {load_before[0]:.2f}, {load_before[1]:.2f}, {load_before[2]:.2f}; "
         f"at the end {load_after[0]:.2f}, {load_after[1]:.2f}, {load_after[2]:.2f} (the machine is shared: other "
         "processes' load shows up in the times)",
         "- versions: " + ", ".join(f"{d} {peers.version(d)}" for d in peers.VERSIONED), "",
         "## Goals of issue 7, measured", "", *goal_lines, "", "In words:", "", *summary, "",
         "## Inverse kinematics", "",
         f"One model, `models/arm6.xml` (site `{SITE}`, the six arm joints j1..j6; the gripper slides and the block "
         f"stay put). Every solver starts every solve from the same q0 = 0 (the model's qpos0, the home pose), gets "
         f"the same iteration cap ({MAX_ITER}) and the same tolerances where it takes them, and is judged the same "
         f"way (judging is not timed): MuJoCo's `mj_kinematics` recomputes the site pose from the returned q; **success** = position error "
         f"< {TOL:g} m (and, in pose mode, orientation error angle < {TOL_ROT:g} rad) **and** every joint inside its "
         f"range (slack {LIMIT_SLACK:g} rad). **Says success**: the solver's own flag; **false success**: the flag "
         f"says success, the judge does not. The solvers take turns in blocks of {BLOCK} targets (each solver "
         "solves a whole block, after one untimed warm-up solve of its first target, before the next solver "
         "starts on it; the order rotated per block), so that each solver runs warm as in a loop of its own while "
         "load from other processes on this shared machine falls on all of them alike.", "",
         "Targets:", "", *[f"- {d}" for d in targets.description], "",
         f"### {args.targets:,} reachable targets", "", *ik_table(reach, True), "",
         f"### {args.unreachable:,} unreachable targets", "",
         "\"Reported as failure\": the solver's flag says it failed (for the analytic solver: it lists no "
         "solution within the limits). No solver reached any of these targets (checked).", "",
         *ik_table(unreach, False), "",
         "### Settings", "", *[f"- {settings[s]}" for s in ("armbook iterative", "armbook analytic", "ikpy",
                                                             "dm_control", "mink")], "",
         "## Where armbook's solve time goes (cProfile)", "",
         *(prof_lines or ["Not run (--profile 0)."]),
         "## Forward kinematics", "",
         "Same seeded in-limit configurations for every method; ns per configuration (total / count). "
         "\"worst |Δp|\": the largest difference from mj_kinematics' site position on the configurations both did.", "",
         "| method | configurations | ns per configuration | vs batched | worst \\|Δp\\| (m) |", "|---|---|---|---|---|"]
    batched = fk_rows[0].ns_per_config
    for r in fk_rows:
        if r.note:
            L.append(f"| {r.method} | {r.note} | {r.note} | {r.note} | {r.note} |")
            continue
        worst = "reference" if r.worst == 0.0 and "mj_kinematics" in r.method else f"{r.worst:.1e}"
        L.append(f"| {r.method} | {r.n:,} | {r.ns_per_config:,.0f} | {r.ns_per_config / batched:.1f}x | {worst} |")
    L += ["", "## Interaction: one slider move of each chapter's main demo", "",
          f"Each demo is built by its builder (as the notebook does), given 3 untimed moves, then {args.moves} timed "
          "moves of the listed control to seeded random values across its range (log-uniform for a log slider). A "
          "move is everything a drag triggers in the kernel: the observers, MuJoCo kinematics, the 320x240 render "
          "and JPEG, plot redraws and readouts (not the browser's repaint).", "",
          "| chapter | demo (lib/armbook/demos) | control moved | moves | median ms | p95 ms |", "|---|---|---|---|---|---|"]
    for r in slider_rows:
        if r.note:
            L.append(f"| {r.chapter} | {r.builder} | `{r.control}` | {r.note} | — | — |")
        else:
            L.append(f"| {r.chapter} | {r.builder} | `{r.control}` | {r.n} | {r.median:.2f} | {r.p95:.2f} |")
    for chapter, why in NO_DEMO:
        L.append(f"| {chapter} | no live demo ({why}) | — | — | — | — |")
    L += ["", "## The book's execution time", "",
          f"Measured: {book_what}; each notebook executed top to bottom in a fresh python3 kernel by nbconvert's "
          "`ExecutePreprocessor` (timeout 900 s per notebook, from the notebooks folder, as "
          "`lib/armbook/authoring.py` does) and NOT written back. Kernel start-up is included. This is the notebooks' "
          "share of the test command (`pytest` with nbval re-executes them the same way and compares outputs); "
          "the unit, export and browser tests come on top.", ""]
    if book_rows:
        L += ["| notebook | seconds |", "|---|---|"]
        L += [f"| {name} | {sec:.1f}{' (' + note + ')' if note else ''} |" for name, sec, note in book_rows]
        L.append(f"| **sum** | **{sum(s for _, s, _ in book_rows):.1f}** |")
    else:
        L.append(book_what + ".")
    L.append("")
    text = "\n".join(L)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(text)
    print(text)
    print("\n".join(["", "goals:", *[f"  {v}" for v in verdicts]]))
    log(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
