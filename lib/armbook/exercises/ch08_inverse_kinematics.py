"""Exercises 8.1 to 8.3 and the write-it-yourself checks of chapter 8 (inverse kinematics).

Write it yourself: :func:`compare_ik_loop` (the DLS IK loop against :class:`armbook.ik.IKSolver`),
:func:`compare_wrist_centre` and :func:`compare_arm_angles` (the two pieces of the analytic
solve against :class:`armbook.ik_analytic.SphericalWristIK`). Exercises: 8.1 what the reach bound
proves, 8.2 the in-limit solution nearest the current configuration, 8.3 restarts from random
starts (the chapter's restart exercise). Each checker recomputes the truth with the book's solvers
and names the usual mistake a wrong answer matches. Angles in rad, lengths in m.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Callable, Mapping, Sequence

import numpy as np

from armbook._checks import callable_, finite_vector, whole_number
from armbook.arm import ArmState
from armbook.errors import InputTypeError, InputValueError
from armbook.exercises import Feedback, compare_with, mark
from armbook.fk import KinematicChain
from armbook.ik import IKSolver
from armbook.ik_analytic import SphericalWristIK
from armbook.ik_choice import select_solution
from armbook.language import tr
from armbook.models import load


@functools.lru_cache(maxsize=1)
def _arm6():
    """(model, chain, iterative solver, analytic solver) of arm6, made once."""
    model, _ = load("arm6")
    return model, KinematicChain.from_model(model, "end_effector"), IKSolver(model), SphericalWristIK(model)


def _wrap(angles) -> np.ndarray:
    """Angles moved by whole turns into [-π, π), so that q1 and q1 + 2π compare equal."""
    return (np.asarray(angles, dtype=float) + math.pi) % (2 * math.pi) - math.pi


# --- write it yourself: the DLS IK loop -----------------------------------------------------------


def ik_loop_cases(n: int = 60, seed: int = 8) -> list[tuple[np.ndarray, np.ndarray]]:
    """(p_target, q0) pairs: targets = FK positions of seeded random in-limit q, starts random in-limit
    q, keeping the first ``n`` pairs that the library's solver (position mode, defaults) reaches."""
    n = whole_number("n", n)
    _, chain, solver, _ = _arm6()
    rng = np.random.default_rng(seed)
    cases = []
    while len(cases) < n:
        for q_true, q0 in zip(chain.sample_q(2 * n, rng), chain.sample_q(2 * n, rng)):
            p = chain.fk(q_true)[:3, 3]
            if len(cases) < n and solver.solve(p, q0=q0).success:
                cases.append((p, q0))
    return cases


def compare_ik_loop(my_ik: Callable, n: int = 60) -> Feedback:
    """Run ``my_ik(arm, p_target, q0) -> (q, converged, iterations)`` and ``IKSolver.solve(p_target,
    q0=q0)`` (position mode, the library's defaults: α = 0.5, λ = 0.02, tol = 1e-4 m, max_step =
    0.5 rad, max_iter = 200) on ``n`` targets from the same random starts, and compare the returned
    q (to 1e-12 rad), whether each converged, and the iteration counts.

    ``arm`` is an :class:`armbook.arm.ArmState` of arm6's six arm joints and tool site.
    """
    callable_("my_ik", my_ik)
    model, _, solver, _ = _arm6()
    arm = ArmState(model, "end_effector")
    cases = ik_loop_cases(n)
    mine_runs: list[tuple[bool, int] | None] = []
    library = [solver.solve(p, q0=q0) for p, q0 in cases]

    def mine(p, q0):
        mine_runs.append(None)
        out = my_ik(arm, p.copy(), q0.copy())
        if not isinstance(out, tuple) or len(out) != 3:
            raise InputTypeError("my_ik must return a tuple (q, converged, iterations)")
        mine_runs[-1] = (bool(out[1]), int(out[2]))
        return out[0]

    by_case = {id(p): r for (p, _), r in zip(cases, library)}
    feedback = compare_with(mine, lambda p, q0: by_case[id(p)].q, cases, tr("the returned q (rad)"),
                            lambda c: tr("the target {p} m from q0 = {q0} rad", p=np.round(c[0], 3), q0=np.round(c[1], 2)))
    done = [(run, r) for run, r in zip(mine_runs, library) if run is not None]
    converged = sum(run[0] for run, _ in done)
    iterations_differ = [(run[1], r.iterations) for run, r in done if run[1] != r.iterations]
    lines = list(feedback.lines)
    if converged < len(cases):
        lines.append("  " + tr("your loop converged on {converged} of {n} targets, the library's on all {n} (each target "
                               "was picked so that the library reaches it).", converged=converged, n=len(cases)))
    else:
        lines.append("  " + tr("your loop converged on {converged} of {n} targets, the library's on all {n}.",
                               converged=converged, n=len(cases)))
    if iterations_differ:
        mine_k, lib_k = iterations_differ[0]
        if feedback.all_correct:
            text = tr("the iteration counts differ on {count} targets (the first: yours {mine}, the library's "
                      "{library}): the answers agree, so the counting differs (return the number of steps taken, k, "
                      "not the number of FK evaluations).", count=len(iterations_differ), mine=mine_k, library=lib_k)
        else:
            text = tr("the iteration counts differ on {count} targets (the first: yours {mine}, the library's "
                      "{library}).", count=len(iterations_differ), mine=mine_k, library=lib_k)
        lines.append(mark(False, text))
    else:
        lines.append("  " + tr("the iteration counts agree on all {n} targets that ran (median {median:.0f} iterations).",
                               n=len(done), median=np.median([r.iterations for r in library])))
    ok = feedback.all_correct and converged == len(cases) and not iterations_differ
    return Feedback(lines, ok)


# --- write it yourself: the wrist centre and the triangle -------------------------------------------


def analytic_cases(n: int = 200, seed: int = 3) -> list[np.ndarray]:
    """``n`` reachable TCP poses (4x4): FK of seeded random in-limit configurations of arm6."""
    _, chain, _, _ = _arm6()
    return [chain.fk(q) for q in chain.sample_q(whole_number("n", n), np.random.default_rng(seed))]


def compare_wrist_centre(my_wrist_centre: Callable, n: int = 200) -> Feedback:
    """``my_wrist_centre(T_world_tcp) -> p_wc`` (world, m) against
    :meth:`SphericalWristIK.wrist_centre` on ``n`` random reachable poses, to 1e-12 m."""
    callable_("my_wrist_centre", my_wrist_centre)
    analytic = _arm6()[3]
    return compare_with(my_wrist_centre, analytic.wrist_centre, [(T,) for T in analytic_cases(n)],
                        tr("the wrist centre (m)"), lambda c: tr("the TCP at {p} m", p=np.round(c[0][:3, 3], 3)))


def wrist_centre_j1(T_world_tcp) -> np.ndarray:
    """The wrist centre of a TCP pose in arm6's J1 frame (m): T_j1_world · p_wc."""
    analytic = _arm6()[3]
    p_wc = analytic.wrist_centre(T_world_tcp)
    return analytic.T_j1_world[:3, :3] @ p_wc + analytic.T_j1_world[:3, 3]


def compare_arm_angles(my_arm_angles: Callable, n: int = 200) -> Feedback:
    """``my_arm_angles(p_wc_j1) -> (4, 3)`` rows (q1, q2, q3) in rad, for shoulder front then back,
    each elbow θ₂ = +acos then -acos, against :meth:`SphericalWristIK.arm_solutions` on the wrist
    centres of ``n`` random reachable poses; angles compared modulo 2π, to 1e-12 rad."""
    callable_("my_arm_angles", my_arm_angles)
    analytic = _arm6()[3]

    def library(p):
        return _wrap([branch[:3] for branch in analytic.arm_solutions(p)[0]])

    def mine(p):
        got = np.asarray(my_arm_angles(p.copy()), dtype=float)
        return _wrap(got) if got.shape == (4, 3) else got

    cases = [(wrist_centre_j1(T),) for T in analytic_cases(n)]
    return compare_with(mine, library, cases, tr("(q1, q2, q3) of the four arm branches (rad, mod 2π)"),
                        lambda c: tr("the wrist centre {p} m (J1 frame)", p=np.round(c[0], 3)))


# --- exercise 8.1: what the reach bound proves ------------------------------------------------------

#: Exercise 8.1: for each target position (world, m), does the reach bound prove it unreachable?
EXERCISE_8_1 = {"targets": [(-0.62, 0.0, 0.0), (-0.45, 0.35, 0.55), (0.3, -0.45, 0.85), (-0.52, 0.1, 0.05),
                            (0.0, 0.35, 0.0)]}


def _beyond(centre, radius: float) -> list[bool]:
    return [bool(np.linalg.norm(np.array(p) - centre) > radius) for p in EXERCISE_8_1["targets"]]


def check_exercise_8_1(answers: Sequence[bool]) -> Feedback:
    """Check one boolean per target of :data:`EXERCISE_8_1` (True = the bound proves it unreachable)."""
    targets = EXERCISE_8_1["targets"]
    if isinstance(answers, (str, bytes, Mapping)) or not isinstance(answers, Sequence):
        raise InputTypeError(f"answers must be a list of {len(targets)} booleans, got {answers!r}")
    if len(answers) != len(targets):
        raise InputValueError(f"answers must hold {len(targets)} booleans, one per target, got {len(answers)}")
    for p, a in zip(targets, answers):
        if not isinstance(a, (bool, np.bool_)):
            raise InputTypeError(f"the answer for {p} must be True (proved unreachable) or False, got {a!r}")
    given = [bool(a) for a in answers]
    reach = _arm6()[2].reach
    upper_arm_forearm = sum(reach.lengths[:-1])
    truth = _beyond(reach.p_world, reach.radius)
    lines = []
    for p, a, t in zip(targets, given, truth):
        d = reach.distance(p)
        if t:
            verdict = tr("{d:.3f} m from the shoulder > {radius:.4f} m: no configuration gets there", d=d, radius=reach.radius)
        else:
            verdict = tr("{d:.3f} m from the shoulder <= {radius:.4f} m: inside the bound, which proves nothing",
                         d=d, radius=reach.radius)
        said = (tr("{p} you said unreachable; {verdict}", p=p, verdict=verdict) if a
                else tr("{p} you said not proved; {verdict}", p=p, verdict=verdict))
        lines.append(mark(a == t, said))
    if given == truth:
        return Feedback(lines, True)
    slips = [
        (tr("Your answers match distances measured from the world origin (the base plate), not from the shoulder: the "
            "bound is a sphere about the J2 axis, {height:.2f} m above the base.", height=reach.p_world[2]),
         _beyond(np.zeros(3), reach.radius)),
        (tr("Your answers match a reach of a + b = {ab:.4f} m: the tool's {tool:.3f} m from the wrist centre to the "
            "TCP belongs to the reach as well.", ab=upper_arm_forearm, tool=reach.lengths[-1]),
         _beyond(reach.p_world, upper_arm_forearm)),
        (tr("Your answers match distances from the world origin with a reach of a + b = {ab:.4f} m: two slips at once "
            "(measure from the shoulder, and add the tool).", ab=upper_arm_forearm),
         _beyond(np.zeros(3), upper_arm_forearm)),
    ]
    matched = [why for why, pattern in slips if pattern == given]
    if matched:
        lines.append("  " + matched[0])
    elif not any(given):
        lines.append("  " + tr("Some targets are farther from the shoulder than the whole chain is long: those are "
                               "proved unreachable."))
    return Feedback(lines, False)


# --- exercise 8.2: the in-limit solution nearest the current configuration -----------------------

#: Exercise 8.2: the chapter's goal pose; the arm stands at q_current_deg. Which solution should it take?
EXERCISE_8_2 = {"q_goal_deg": (20.0, -35.0, 40.0, 10.0, -60.0, 15.0),
                "q_current_deg": (-100.0, 45.0, -10.0, -95.0, -35.0, 340.0)}


def exercise_8_2_solutions():
    """(the analytic solutions for the goal pose, q_current in rad) of :data:`EXERCISE_8_2`."""
    _, chain, _, analytic = _arm6()
    goal = analytic.solve(chain.fk(np.radians(EXERCISE_8_2["q_goal_deg"])))
    return goal, np.radians(EXERCISE_8_2["q_current_deg"])


def check_exercise_8_2(answer: int) -> Feedback:
    """Check the index (into the analytic solutions, 0-7) of the within-limits solution nearest q_current."""
    if isinstance(answer, bool) or not isinstance(answer, (int, np.integer)):
        raise InputTypeError(f"answer must be the index of a solution (an int from 0 to 7), got {answer!r}")
    goal, q_current = exercise_8_2_solutions()
    if not 0 <= answer < len(goal.solutions):
        raise InputValueError(f"answer must be an index from 0 to {len(goal.solutions) - 1}, got {answer}")
    branches = [s.branch for s in goal.solutions]
    best = select_solution(goal, q_current, "nearest")
    truth = branches.index(best.branch)
    chosen = goal.solutions[answer]
    move = np.degrees(np.abs(best.q - q_current))
    work = "  " + tr("solution {truth} ({branch}), taken as {q} deg, is {distance:.2f} rad from q_current; its largest "
                     "joint move is {largest:.0f} deg", truth=truth, branch=best.branch, q=np.round(np.degrees(best.q), 1),
                     distance=np.linalg.norm(best.q - q_current), largest=move.max())
    if answer == truth:
        return Feedback([mark(True, tr("solution {answer}.", answer=answer)), work], True)
    valid = [k for k, s in enumerate(goal.solutions) if s.within_limits]
    plain = min(valid, key=lambda k: np.linalg.norm(goal.solutions[k].q - q_current))
    slips = []
    if not chosen.within_limits:
        slips.append(tr("Solution {answer}: it breaks the limit of {joints}: the nearest solution must be one the arm "
                        "can take (filter by within_limits first).", answer=answer, joints=", ".join(chosen.limit_breaks)))
    if answer == plain:
        slips.append(tr("Solution {answer}: it is nearest when angles are compared as they are listed; but J6 ({joint}) "
                        "spans ±360°, so {listed:.0f}° can also be reached as {alias:.0f}°, next to q_current's "
                        "{current:.0f}°: compare each angle with its nearest 2π alias in range.", answer=answer,
                        joint=chosen.space.names[5], listed=np.degrees(goal.solutions[truth].q[5]),
                        alias=np.degrees(best.q[5]), current=EXERCISE_8_2["q_current_deg"][5]))
    if answer == valid[0]:
        slips.append(tr("Solution {answer}: it is the first solution within the limits (the fixed 'within_limits' "
                        "preference, and the one the target was made from); it ignores where the arm is now.",
                        answer=answer))
    least = select_solution(goal, q_current, "least_motion")
    if least is not None and answer == branches.index(least.branch):
        slips.append(tr("Solution {answer}: it is the least *weighted* motion (big joints count more); the exercise asks "
                        "for the plain distance ‖q - q_current‖.", answer=answer))
    lines = [mark(False, tr("solution {answer} ({branch}); the answer is solution {truth}.", answer=answer,
                            branch=chosen.branch, truth=truth))]
    lines += ["  " + why for why in slips] or ["  " + tr(
        "Solution {answer} is {distance:.2f} rad away; compute ‖q - q_current‖ for every solution within the limits.",
        answer=answer, distance=np.linalg.norm(chosen.space.nearest_alias(chosen.q, q_current) - q_current))]
    return Feedback(lines + [work], False)


# --- exercise 8.3: restarts (the chapter's restart exercise) --------------------------------------

#: Exercise 8.3: 200 poses (FK of Q_true), starts[k][i] = start k of target i, pose mode, default settings.
EXERCISE_8_3 = {"n": 200, "seed": 8, "starts": 5, "budgets": (1, 2, 3, 5)}


def exercise_8_3_setup() -> tuple[list[np.ndarray], list[np.ndarray]]:
    """(target poses, starts): rng = default_rng(8); Q_true = sample_q(200, rng); then five (200, 6)
    arrays of starts from the same rng (starts[0] are the landing study's starts)."""
    _, chain, _, _ = _arm6()
    rng = np.random.default_rng(EXERCISE_8_3["seed"])
    Q_true = chain.sample_q(EXERCISE_8_3["n"], rng)
    starts = [chain.sample_q(EXERCISE_8_3["n"], rng) for _ in range(EXERCISE_8_3["starts"])]
    return [chain.fk(q) for q in Q_true], starts


@functools.lru_cache(maxsize=1)
def exercise_8_3_truth() -> tuple[dict[int, int], int, int]:
    """({budget: targets reached within that many starts}, poses with a solution within the limits,
    number of such solutions in all), computed with the book's two solvers."""
    _, _, solver, analytic = _arm6()
    targets, starts = exercise_8_3_setup()
    first = np.zeros(len(targets), dtype=int)  # the start (1-based) that first reached each target; 0 = none
    for i, T in enumerate(targets):
        for k, Q in enumerate(starts):
            if solver.solve(T, q0=Q[i], mode="pose").success:
                first[i] = k + 1
                break
    reached = {b: int(((first > 0) & (first <= b)).sum()) for b in EXERCISE_8_3["budgets"]}
    valid = [len(analytic.solve(T).valid) for T in targets]
    return reached, sum(v > 0 for v in valid), sum(valid)


def check_exercise_8_3(reached: Mapping[int, int], valid_poses: int) -> Feedback:
    """Check ``reached`` = {1: n1, 2: n2, 3: n3, 5: n5} (targets reached with at most that many starts)
    and ``valid_poses`` (poses with at least one analytic solution within the limits)."""
    budgets = EXERCISE_8_3["budgets"]
    if not isinstance(reached, Mapping):
        raise InputTypeError(f"reached must be a dict {{1: ..., 2: ..., 3: ..., 5: ...}}, got {reached!r}")
    if sorted(reached) != list(budgets):
        raise InputValueError(f"reached must have the keys {list(budgets)} (numbers of starts), got {sorted(reached)}")
    given = finite_vector("reached", [reached[b] for b in budgets], len(budgets))
    valid_given = finite_vector("valid_poses", [valid_poses], 1)[0]
    truth, valid_truth, n_solutions = exercise_8_3_truth()
    n = EXERCISE_8_3["n"]
    lines, ok = [], True
    for b, g in zip(budgets, given):
        right = g == truth[b]
        ok &= right
        if b > 1:
            text = tr("at most {b} starts: you said {given:g}, the solver reaches {truth} of {n}", b=b, given=g,
                      truth=truth[b], n=n)
        else:
            text = tr("at most {b} start: you said {given:g}, the solver reaches {truth} of {n}", b=b, given=g,
                      truth=truth[b], n=n)
        lines.append(mark(bool(right), text))
    if not ok:
        if np.all(given <= 1.0) and np.any(given > 0):
            lines.append("  " + tr("Your numbers look like fractions; the exercise asks for counts of targets (out of 200)."))
        elif np.any(np.diff(given) < 0):
            lines.append("  " + tr("Your counts shrink with more starts: 'at most k starts' can only reach more targets. "
                                   "Count a target once it is reached by any of its first k starts, not by the k-th "
                                   "start alone."))
        elif given[0] > 0 and np.all(given == given[0]):
            lines.append("  " + tr("Your count does not grow with more starts: either the restarts are not run yet, or "
                                   "every attempt begins from the same configuration (use starts[k][i] for attempt k, "
                                   "not starts[0][i]; a seeded generator made anew inside the loop repeats itself too)."))
    if valid_given == valid_truth:
        lines.append(mark(True, tr("{valid} of {n} poses have a solution within the limits. Each target is the FK of an "
                                   "in-limit q, so a perfect restart strategy would reach all of them.",
                                   valid=valid_truth, n=n)))
    else:
        ok = False
        why = {n_solutions: tr("that counts solutions (up to 8 per pose), not poses"),
               truth[budgets[-1]]: tr("that is what five restarts reach; the analytic solver answers for every pose")}
        if valid_given in why:
            text = tr("you said {given:g} poses have a solution within the limits; it is {valid}: {why}.",
                      given=valid_given, valid=valid_truth, why=why[valid_given])
        else:
            text = tr("you said {given:g} poses have a solution within the limits; it is {valid}.",
                      given=valid_given, valid=valid_truth)
        lines.append(mark(False, text))
    return Feedback(lines, bool(ok))
