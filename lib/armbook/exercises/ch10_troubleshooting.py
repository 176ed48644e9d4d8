"""Exercises of chapter 10 (troubleshooting): read failing IK runs, and repair one if it can be.

* Exercise 10.1: five recorded runs of the plain IK loop; name the gallery row of each.
* Exercise 10.2: two failing solver calls; choose α (and λ) that make each converge, or say that
  no setting can.

The runs are real: :func:`diagnosis_traces` records them with :func:`armbook.troubleshooting.naive_ik`,
and :func:`check_exercise_10_2` runs the reader's settings through :class:`armbook.ik.IKSolver`.
The feedback reads the evidence from the numbers (distance against reach, σ_min, the first step,
whether the error settles, the joints outside their limits) and says which of it contradicts the
answer given.
"""

from __future__ import annotations

import functools
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from armbook._checks import finite_number, positive_number
from armbook.arm import ArmState
from armbook.errors import InputTypeError, InputValueError
from armbook.exercises import Feedback, mark
from armbook.ik import IKResult, IKSolver
from armbook.language import N_, language, text_width, tr
from armbook.models import load
from armbook.singularity import sigma_min
from armbook.studies.ch07_singularities import near_straight_q
from armbook.troubleshooting import NaiveRun, naive_ik
from armbook.workspace import ReachBound, reach_bound

#: The gallery's rows: cause and fix, as the checkers quote them.
ROWS = {
    1: (N_("the target is outside the workspace"), N_("screen it with the quick distance test; no setting can reach it")),
    2: (N_("a plain pseudo-inverse near a singularity"), N_("damped least squares (λ ≈ 0.02)")),
    3: (N_("no clipping to the joint limits"), N_("clip q after every step")),
    4: (N_("only the position Jacobian was used for a pose"), N_("stack J_pos and J_rot (mode='pose')")),
    5: (N_("a stale Jacobian"), N_("mj_forward (or mj_kinematics + mj_comPos) before reading it")),
    6: (N_("several solutions"), N_("a warm start from the current configuration")),
    7: (N_("the step α is too large"), N_("a smaller α (0.1 to 0.3) or a joint-step limit")),
}


def _sentences(*parts: str) -> str:
    """Sentences in a row: a space between them in English, none in Chinese."""
    return ("" if language() == "zh" else " ").join(p for p in parts if p)


def _label(text: str, width: int = 20) -> str:
    """``text`` padded to ``width`` columns as a terminal shows them (a CJK character takes two)."""
    return text + " " * max(width - text_width(text), 1 if text.endswith(":") or text.endswith("：") else 0)

# --- Exercise 10.1: which row is it? -------------------------------------------------------------


@dataclass(frozen=True)
class Case:
    """One recorded run of the plain loop: arm, position target (m), start (rad) and loop settings."""

    label: str
    model: str
    site: str
    target: tuple[float, float, float]
    q0: tuple[float, ...]
    step: str
    alpha: float
    clip: bool
    row: int  # the truth


def _pulled_in_tip(eps: float, dz: float) -> tuple[tuple[float, ...], tuple[float, float, float]]:
    """(q0, target): the planar arm almost straight up (chapter 7's q(ε)) and its tip moved down by dz (m)."""
    arm = ArmState.load("planar_3link", "tip")
    q0 = near_straight_q(eps)
    arm.update(q0)
    return tuple(float(v) for v in q0), tuple(float(v) for v in arm.site_position() - np.array([0.0, 0.0, dz]))


_Q_STRAIGHT, _PULL_IN = _pulled_in_tip(0.002, 0.02)
CASES = (
    Case("A", "planar_3link", "tip", (-0.38, 0.0, -0.74), (0.1, 0.55, 0.05), "dls", 1.0, True, 7),
    Case("B", "planar_3link", "tip", (0.55, 0.0, 0.79), (0.2, 0.4, 0.1), "dls", 1.0, True, 1),
    Case("C", "planar_3link", "tip", _PULL_IN, _Q_STRAIGHT, "pinv", 1.0, True, 2),
    Case("D", "planar_3link", "tip", (0.45, 0.0, 0.1), (0.3, 0.3, 0.3), "dls", 0.5, False, 3),
    Case("E", "arm6", "end_effector", (0.2, -0.6, 0.72), (0.0,) * 6, "pinv", 1.0, False, 1),
)
#: Every case runs this many iterations (or stops earlier within 1e-4 m).
ITERATIONS = 15


@dataclass(frozen=True)
class Trace:
    """What a reader sees of one case: the run, the reach screen and σ_min along the way (m/rad)."""

    case: Case
    run: NaiveRun
    bound: ReachBound
    sigma: np.ndarray  # σ_min of the position Jacobian at each iterate

    @property
    def distance(self) -> float:
        """|target - shoulder| (m)."""
        return self.bound.distance(self.case.target)

    @property
    def reachable(self) -> bool:
        """False when the quick distance test proves the target out of reach."""
        return self.distance <= self.bound.radius

    @property
    def blow_up(self) -> float:
        """How many times larger the error is after the first step than before it."""
        return float(self.run.error[1] / self.run.error[0]) if self.run.iterations else 1.0

    def __str__(self) -> str:
        c, run = self.case, self.run
        loop = tr("{step}, α = {alpha:g}, {clipping}", step=tr("pseudo-inverse") if c.step == "pinv" else
                  tr("DLS, λ = 0.02"), alpha=c.alpha,
                  clipping=tr("clipped to the limits") if c.clip else tr("not clipped"))
        outside = ", ".join(run.outside_limits()) or tr("none")
        end = (tr("converged after {n} steps", n=run.iterations) if run.converged else
               tr("not converged after {n} steps", n=run.iterations))
        return "\n".join([
            tr("case {label}: {model}, target {target} m, loop: {loop}", label=c.label, model=c.model,
               target=np.round(c.target, 3).tolist(), loop=loop),
            "  " + tr("target {distance:.3f} m from the shoulder; reach {reach:.3f} m", distance=self.distance,
                      reach=self.bound.radius),
            "  " + tr("σ_min at the start {start:.5f} m/rad, smallest along the run {least:.5f} m/rad",
                      start=self.sigma[0], least=self.sigma.min()),
            "  " + _label(tr("error (m):")) + " ".join(f"{e:.3f}" for e in run.error),
            "  " + _label(tr("largest step (deg):")) + " ".join(f"{s:.0f}" for s in np.degrees(run.steps)),
            "  " + tr("end: {end}; joints outside their limits: {outside}", end=end, outside=outside),
        ])


def _record(case: Case) -> Trace:
    model, data = load(case.model)
    run = naive_ik(model, data, case.target, site=case.site, q0=case.q0, step=case.step, alpha=case.alpha,
                   clip=case.clip, iterations=ITERATIONS)
    arm = ArmState(model, case.site, data=data)
    plane = "xz" if case.model == "planar_3link" else None
    sigma = []
    for q in run.q:
        arm.update_unchecked(q)
        sigma.append(sigma_min(arm.site_jacobian()[0], plane))
    return Trace(case, run, reach_bound(model, case.site), np.array(sigma))


@functools.cache
def diagnosis_traces() -> dict[str, Trace]:
    """The five recorded runs of Exercise 10.1, by case label (printing one shows what the reader sees)."""
    return {case.label: _record(case) for case in CASES}


def _row_answer(label: str, value) -> int:
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
        raise InputTypeError(f"answer[{label!r}] must be a row number 1 to 7, got {value!r}")
    if not 1 <= value <= 7:
        raise InputValueError(f"answer[{label!r}] must be a row number 1 to 7, got {value}")
    return int(value)


def _labelled(answer, labels: tuple[str, ...]) -> Mapping:
    if not isinstance(answer, Mapping):
        raise InputTypeError(f"answer must be a dict with the keys {', '.join(labels)}, got {type(answer).__name__}")
    missing, extra = [k for k in labels if k not in answer], [k for k in answer if k not in labels]
    if missing or extra:
        raise InputValueError(f"answer must have exactly the keys {', '.join(labels)}; "
                              + "; ".join(p for p in (missing and f"missing {missing}", extra and f"unknown {extra}") if p))
    return answer


def _why_not(t: Trace, said: int) -> str:
    """Why the numbers of ``t`` contradict row ``said`` (which is not its row)."""
    run, true = t.run, t.case.row
    screen = tr("the target is {distance:.3f} m from the shoulder, beyond the reach of {reach:.3f} m, so no "
                "configuration comes closer than {gap:.3f} m", distance=t.distance, reach=t.bound.radius,
                gap=t.distance - t.bound.radius)
    if said == 1:
        if run.converged:
            return tr("the quick test cannot rule this target out: it is {distance:.3f} m from the shoulder, within "
                      "the reach of {reach:.3f} m, and the loop converged", distance=t.distance, reach=t.bound.radius)
        return tr("the quick test cannot rule this target out: it is {distance:.3f} m from the shoulder, within the "
                  "reach of {reach:.3f} m", distance=t.distance, reach=t.bound.radius)
    if said == 2:
        if t.sigma[0] > 0.01 and true == 1:
            if t.case.step == "dls":
                return tr("σ_min does fall to {least:.4f} m/rad, but only because the arm stretches towards a target "
                          "it cannot reach: {screen}. This loop already uses DLS; no damping, not even a larger λ, "
                          "makes the target reachable", least=t.sigma.min(), screen=screen)
            return tr("σ_min does fall to {least:.4f} m/rad, but only because the arm stretches towards a target it "
                      "cannot reach: {screen}. DLS would calm the steps, but no damping, not even a larger λ, makes "
                      "the target reachable", least=t.sigma.min(), screen=screen)
        return tr("σ_min at the start is {start:.3f} m/rad, far from 0; a twitch near a singularity shows a tiny "
                  "σ_min and a first step that throws the tool away", start=t.sigma[0])
    if said == 3:
        if run.outside_limits() and not run.converged:
            return tr("joints end outside their limits, but the loop never converged; row 3 is a converged answer "
                      "beyond a limit, and here {screen}", screen=screen)
        if t.case.clip:
            return tr("no joint ends outside its limits (this loop clips to them)")
        return tr("no joint ends outside its limits")
    if said in (4, 5, 6):
        return {4: tr("only a position was asked for, so orientation is not part of the question"),
                5: tr("the plain loop recomputes the kinematics at every iterate: σ_min changes from step to step"),
                6: tr("one start, one run: several solutions show only when you compare runs from different "
                      "starts")}[said]
    # said == 7
    if true == 1:
        return tr("the error never settles, but no step size can fix that: {screen}", screen=screen)
    if true == 2:
        return tr("the first step multiplies a {error:.0f} cm error by {factor:.0f}, from σ_min = {start:.5f} m/rad: "
                  "the pseudo-inverse divides by σ, and a smaller α would only shrink a step that still points "
                  "along the lost direction", error=run.error[0] * 100, factor=t.blow_up, start=t.sigma[0])
    return tr("the error falls steadily and the loop converged after {n} steps", n=run.iterations)


def check_exercise_10_1(answer) -> Feedback:
    """Check ``answer`` = {case label: gallery row number (1-7)} for the five runs of Exercise 10.1."""
    traces = diagnosis_traces()
    answer = _labelled(answer, tuple(traces))
    lines, ok = [], True
    for label, t in traces.items():
        said, true = _row_answer(label, answer[label]), t.case.row
        if said == true:
            cause, fix = ROWS[true]
            lines.append(mark(True, tr("case {label} is row {row}, {cause}; fix: {fix}.", label=label, row=true,
                                       cause=tr(cause), fix=tr(fix))))
            continue
        ok = False
        lines.append(mark(False, tr("case {label} is not row {row} ({cause}): {why}.", label=label, row=said,
                                    cause=tr(ROWS[said][0]), why=_why_not(t, said))))
    return Feedback(lines, ok)


# --- Exercise 10.2: make it converge, or say it cannot ---------------------------------------------

#: Exercise 10.2: the planar arm from q0, the solver with its step limit off (max_step=None).
EXERCISE_10_2 = {"q0": (0.2, 0.3, 0.9), "P": (-0.55, 0.0, 0.06), "Q": (0.62, 0.0, -0.68), "lam": 0.02}


@functools.cache
def _planar() -> tuple[IKSolver, ReachBound]:
    model, _ = load("planar_3link")
    return IKSolver(model, "tip"), reach_bound(model, "tip")


def _settings(label: str, value) -> tuple[float, float] | None:
    """(α, λ) from the reader's {"alpha": ..., "lam": ...} (λ optional), or None."""
    if value is None:
        return None
    if not isinstance(value, Mapping):
        raise InputTypeError(f"answer[{label!r}] must be None or a dict like {{'alpha': 0.5, 'lam': 0.02}}, "
                             f"got {type(value).__name__}")
    unknown = [k for k in value if k not in ("alpha", "lam")]
    if unknown or "alpha" not in value:
        raise InputValueError(f"answer[{label!r}] must hold 'alpha' (and optionally 'lam'), got the keys {list(value)}")
    alpha = positive_number(f"answer[{label!r}]['alpha']", value["alpha"])
    lam = positive_number(f"answer[{label!r}]['lam'] (m/rad)", value.get("lam", EXERCISE_10_2["lam"]))
    return alpha, lam


def run_settings(label: str, alpha: float, lam: float = EXERCISE_10_2["lam"]) -> IKResult:
    """The call Exercise 10.2 makes: the planar solver towards target ``label`` ("P" or "Q") with α and λ."""
    if label not in ("P", "Q"):
        raise InputValueError(f"label must be 'P' or 'Q', got {label!r}")
    solver, _ = _planar()
    return solver.solve(EXERCISE_10_2[label], q0=EXERCISE_10_2["q0"], alpha=finite_number("alpha", alpha),
                        lam=lam, max_step=None)


def _judge(label: str, chosen: tuple[float, float] | None) -> tuple[bool, str]:
    """(right, the feedback line's text without its marker) for target ``label`` and the reader's (α, λ)."""
    solver, bound = _planar()
    d, reach = bound.distance(EXERCISE_10_2[label]), bound.radius
    if chosen is not None and chosen[0] > 1:
        return False, tr("α = {alpha:g} would take more than the whole linearised step, the very thing that "
                         "overshoots; the solver accepts α in (0, 1] only.", alpha=chosen[0])
    if d > reach:  # nothing can converge
        if chosen is None:
            return True, tr("no setting can make {label} converge: {label} is {d:.3f} m from the shoulder, beyond "
                            "the reach of {reach:.3f} m (the quick test proves it); the fix is to screen the target, "
                            "not to tune the solver.", label=label, d=d, reach=reach)
        alpha, lam = chosen
        r = run_settings(label, alpha, lam)
        values = dict(alpha=alpha, lam=lam, residual=r.residual, label=label, d=d, reach=reach, gap=d - reach,
                      iterations=r.iterations)
        if r.reason == "stalled":
            text = tr("with α = {alpha:g}, λ = {lam:g} the solver stalled {residual:.4f} m from {label}, and so will "
                      "any setting: {label} is {d:.3f} m from the shoulder, beyond the reach of {reach:.3f} m, so no "
                      "configuration comes closer than {gap:.4f} m.", **values)
        else:
            text = tr("with α = {alpha:g}, λ = {lam:g} the solver ran out of iterations after {iterations}, "
                      "{residual:.4f} m from {label}, and so will any setting: {label} is {d:.3f} m from the "
                      "shoulder, beyond the reach of {reach:.3f} m, so no configuration comes closer than "
                      "{gap:.4f} m.", **values)
        damped = tr("Raising λ only damps the steps; it cannot bring a target within reach.") \
            if lam > EXERCISE_10_2["lam"] else ""
        return False, _sentences(text, damped, tr("Answer None."))
    if chosen is None:
        return False, tr("{label} is not out of reach ({label} is {d:.3f} m from the shoulder, within the reach of "
                         "{reach:.3f} m), and a small enough α gets there: try one.", label=label, d=d, reach=reach)
    alpha, lam = chosen
    r = run_settings(label, alpha, lam)
    values = dict(alpha=alpha, lam=lam, residual=r.residual, label=label, iterations=r.iterations)
    if r.success:
        return True, tr("with α = {alpha:g}, λ = {lam:g} the solver converged in {iterations} iterations, "
                        "{residual:.1e} m from {label}.", **values)
    if r.reason == "max_iter":
        return False, tr("with α = {alpha:g}, λ = {lam:g} the solver is still {residual:.3f} m from {label} after "
                         "{iterations} iterations: a step that small only crawls; take a larger α.", **values)
    pinned = [n for n, v, lo, hi in zip(r.joints, r.q, solver.lower, solver.upper)
              if abs(v - lo) < 1e-9 or abs(v - hi) < 1e-9]
    if len(pinned) == 1:
        text = tr("with α = {alpha:g}, λ = {lam:g} the solver stalled {residual:.3f} m from {label} after "
                  "{iterations} iterations, with {joints} pressed against its limit: steps this large carry the arm "
                  "into that corner; take a smaller fraction α.", joints=pinned[0], **values)
    elif pinned:
        text = tr("with α = {alpha:g}, λ = {lam:g} the solver stalled {residual:.3f} m from {label} after "
                  "{iterations} iterations, with {joints} pressed against their limits: steps this large carry the "
                  "arm into that corner; take a smaller fraction α.", joints=", ".join(pinned), **values)
    else:
        text = tr("with α = {alpha:g}, λ = {lam:g} the solver stalled {residual:.3f} m from {label} after "
                  "{iterations} iterations (last errors {tail} m): the step still overshoots; take a smaller "
                  "fraction α.", tail=" ".join(f"{e:.3f}" for e in r.history[-6:]), **values)
    raised = tr("Raising λ to {lam:g} was not enough here.", lam=lam) if lam > EXERCISE_10_2["lam"] else ""
    return False, _sentences(text, raised)


def check_exercise_10_2(answer) -> Feedback:
    """Check ``answer`` = {"P": settings or None, "Q": settings or None} for Exercise 10.2.

    Settings are {"alpha": α in (0, 1], "lam": λ in m/rad (optional, default 0.02)}; None says
    that no setting can make the call converge. The checker runs each setting with
    :func:`run_settings` (max_step=None, 200 iterations at most) and reports what happened.
    """
    answer = _labelled(answer, ("P", "Q"))
    chosen = {label: _settings(label, answer[label]) for label in ("P", "Q")}
    verdicts = [_judge(label, chosen[label]) for label in ("P", "Q")]
    return Feedback([mark(ok, text) for ok, text in verdicts], all(ok for ok, _ in verdicts))
