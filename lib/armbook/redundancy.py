"""Redundancy: more joints than the task needs, and how to use the spare ones.

A task of m independent numbers (a tool position: m = 3; a position in a plane: m = 2)
done by n > m joints leaves n - rank(J) joint directions that do not move the task at all.
They form the **null space** of the task Jacobian J (m x n), and the matrix

    N = I - J⁺ J                                          (n x n, dimensionless)

projects any joint vector onto it: J N = 0, N N = N, Nᵀ = N, rank N = n - rank J.
Whatever z is, the joint motion Δq = N z leaves the tool where it is, to first order.

A secondary objective enters IK as a joint-space "bias" b added to the task step. The one
used here pulls every joint towards the middle of its range (the chapter's
``center_bias = 0.05 * (joint_centers - q)``):

    b = k (q_c - q),     q_c = (q_min + q_max) / 2        (rad; k dimensionless)

Two ways of adding it to the damped least-squares step Δq_DLS = Jᵀ (J Jᵀ + λ² I)⁻¹ e:

    naive        Δq = Δq_DLS + b          J Δq = J Δq_DLS + J b   (the bias moves the tool)
    projected    Δq = Δq_DLS + N b        J Δq = J Δq_DLS         (it cannot)

The naive sum has a fixed point short of the target: the iteration stops moving when
Δq_DLS = -b, that is (for σ ≫ λ) when the remaining error is e ≈ -J b. The tool then
rests about |J b| from the target, however many iterations are run and whatever the step
fraction α (which scales both terms alike).

Moving the joints along the null space with the tool held still (self-motion) is
:mod:`armbook.self_motion`.

Units: q in rad (hinges), J in m/rad, e in m, N and the gain k dimensionless.
"""

from __future__ import annotations


import numpy as np

from armbook._checks import finite_matrix, finite_number, finite_vector, float_array, positive_number
from armbook.errors import InputTypeError, InputValueError
from armbook.ik import Step
from armbook.singularity import check_rcond, dls_step, dls_step_fast

#: The chapter's IK_CENTER_BIAS: the gain k of the centring bias b = k (q_c - q).
CENTRE_GAIN = 0.05
#: The chapter's IK_DAMPING: λ of the damped least-squares step (m/rad).
IK_DAMPING = 0.02
#: Relative cut-off for the rank of J in N = I - J⁺J: σ_i <= rcond · σ_max counts as 0. Above
#: round-off (about 1e-16 σ_max), so that a direction that is lost only up to rounding counts
#: as lost; :data:`armbook.singularity.PINV_RCOND` is numpy's raw default, for showing pinv itself.
RANK_RCOND = 1e-10


# --- input checks -----------------------------------------------------------------------------


def _limits(lower, upper) -> tuple[np.ndarray, np.ndarray]:
    lower, upper = float_array("lower", lower), float_array("upper", upper)
    if lower.ndim != 1 or lower.shape != upper.shape or lower.size == 0:
        raise InputValueError(f"lower and upper must be 1-D vectors of the same length, got shapes {lower.shape} and {upper.shape}")
    if not (np.all(np.isfinite(lower)) and np.all(np.isfinite(upper))):
        raise InputValueError("lower and upper (the joint limits) must be finite: a joint without limits has no centre "
                              "to pull towards")
    bad = np.flatnonzero(upper <= lower)
    if bad.size:
        raise InputValueError(f"each upper limit must exceed its lower limit; not so for joint index(es) {bad.tolist()} "
                              "of lower and upper")
    return lower, upper


def _gain(gain) -> float:
    g = finite_number("gain", gain)
    if g < 0:
        raise InputValueError(f"gain must be a finite number >= 0, got {gain!r}")
    return g


# --- the null space --------------------------------------------------------------------------


def nullspace_projector(J, rcond: float = RANK_RCOND) -> np.ndarray:
    """N = I - J⁺ J (n x n) for a task Jacobian J (m x n): the projector onto J's null space.

    J⁺ is ``np.linalg.pinv(J, rcond)``: singular values below rcond · σ_max count as 0, so
    their joint directions belong to the null space. N is symmetric and idempotent
    (Nᵀ = N, N N = N), J N = 0 (up to the cut-off), and its rank (= its trace) is
    n - rank J. A row of J that is zero by construction (the y-row of a planar arm) changes
    nothing: J⁺J only sees J's row space.
    """
    return _projector(finite_matrix("J", J), check_rcond(rcond))


def _projector(J: np.ndarray, rcond: float) -> np.ndarray:
    """N = I - J⁺ J for an already checked J and rcond (the hooks' inner loop)."""
    N = np.eye(J.shape[1]) - np.linalg.pinv(J, rcond=rcond) @ J
    return 0.5 * (N + N.T)  # exactly symmetric (the product is only up to round-off)


def task_rank(J, rcond: float = RANK_RCOND) -> int:
    """rank J: the number of singular values above rcond · σ_max (0 for J = 0)."""
    J = finite_matrix("J", J)
    s = np.linalg.svd(J, compute_uv=False)
    return int(np.sum(s > check_rcond(rcond) * s[0])) if s[0] > 0 else 0


def degree_of_redundancy(J, rcond: float = RANK_RCOND) -> int:
    """n - rank J: how many independent joint motions leave the task unchanged."""
    J = finite_matrix("J", J)
    return J.shape[1] - task_rank(J, rcond)


def self_motion_step(J, q, z, *, rcond: float = RANK_RCOND) -> np.ndarray:
    """Δq = N z: the part of the joint motion z (rad) that does not move the task (to first order).

    ``q`` is only checked against J (one value per column); N depends on q through J.
    """
    J = finite_matrix("J", J)
    n = J.shape[1]
    finite_vector("q", q, n, f"J's {n} columns")
    z = finite_vector("z", z, n, f"J's {n} columns")
    return nullspace_projector(J, rcond) @ z


# --- the secondary objective: stay away from the joint limits -----------------------------------


def joint_centres(lower, upper) -> np.ndarray:
    """q_c = (q_min + q_max) / 2 for every joint (rad)."""
    lower, upper = _limits(lower, upper)
    return 0.5 * (lower + upper)


def joint_centring_bias(q, lower, upper, gain: float = CENTRE_GAIN, *, normalise: bool = False) -> np.ndarray:
    """b = k (q_c - q) (rad): a pull of every joint towards the middle of its range.

    With ``normalise=True`` each joint's pull is divided by its half range h = (q_max - q_min)/2,
    b_k = k (q_c,k - q_k) / h_k, so that a joint with a wide range (J6's ±360°) is not pulled
    harder than one with a narrow range for the same *fraction* of its travel. The default is
    the chapter's plain form.
    """
    lower, upper = _limits(lower, upper)
    q = finite_vector("q", q, lower.size, f"the {lower.size} joint limits")
    return _centring_bias(q, lower, upper, _gain(gain), normalise)


def _centring_bias(q: np.ndarray, lower: np.ndarray, upper: np.ndarray, gain: float, normalise: bool) -> np.ndarray:
    """b = k (q_c - q) (or / h) for already checked arrays and gain (the hooks' inner loop)."""
    b = gain * (0.5 * (lower + upper) - q)
    return b / (0.5 * (upper - lower)) if normalise else b


def limit_margins(q, lower, upper) -> np.ndarray:
    """Per joint, the distance to the nearer limit as a fraction of the range, in [0, 0.5].

    min(q - q_min, q_max - q) / (q_max - q_min): 0 at a limit, 0.5 at the centre, negative
    outside the range.
    """
    lower, upper = _limits(lower, upper)
    q = finite_vector("q", q, lower.size, f"the {lower.size} joint limits")
    return np.minimum(q - lower, upper - q) / (upper - lower)


def limit_margin(q, lower, upper) -> float:
    """min over the joints of :func:`limit_margins`: how close the *closest* joint is to a limit (0 .. 0.5)."""
    return float(limit_margins(q, lower, upper).min())


# --- the two ways to add the bias to an IK step ---------------------------------------------------


def _step_inputs(J, e, q, lower, upper):
    J = finite_matrix("J", J)
    m, n = J.shape
    e = finite_vector("e", e, m, f"J's {m} rows")
    lower, upper = _limits(lower, upper)
    if lower.size != n:
        raise InputValueError(f"J has {n} columns (joints) but the limits are for {lower.size} joints")
    q = finite_vector("q", q, n, f"J's {n} columns")
    return J, e, q, lower, upper


def naive_bias_step(J, e, q, lower, upper, *, gain: float = CENTRE_GAIN, lam: float = IK_DAMPING,
                    normalise: bool = False) -> np.ndarray:
    """Δq = Δq_DLS + b: the chapter's "simplified" step, the bias added as it is (rad).

    J Δq = J Δq_DLS + J b: the bias moves the tool too, and fights the task (see the module
    docstring for where the two balance).
    """
    J, e, q, lower, upper = _step_inputs(J, e, q, lower, upper)
    return dls_step(J, e, lam) + joint_centring_bias(q, lower, upper, gain, normalise=normalise)


def projected_bias_step(J, e, q, lower, upper, *, gain: float = CENTRE_GAIN, lam: float = IK_DAMPING,
                        rcond: float = RANK_RCOND, normalise: bool = False) -> np.ndarray:
    """Δq = Δq_DLS + N b (rad): the bias projected onto the null space, J Δq = J Δq_DLS."""
    J, e, q, lower, upper = _step_inputs(J, e, q, lower, upper)
    b = joint_centring_bias(q, lower, upper, gain, normalise=normalise)
    return dls_step(J, e, lam) + nullspace_projector(J, rcond) @ b


def naive_bias(lower, upper, *, gain: float = CENTRE_GAIN, lam: float = IK_DAMPING, alpha: float | None = None,
               normalise: bool = False) -> Step:
    """A ``step=`` hook for :func:`armbook.ik.solve_ik`: :func:`naive_bias_step` with the limits bound.

    solve_ik multiplies the whole step by its α, so by default the update is
    q ← q + α (Δq_DLS + b). Some code writes q ← q + α Δq_DLS + b instead (the bias not scaled
    by α); pass that α here to get it (the hook then returns Δq_DLS + b / α). Pass the same λ
    as to solve_ik: the hook replaces the solver's own DLS step.
    """
    lower, upper = _limits(lower, upper)
    gain, lam = _gain(gain), positive_number("lam", lam)
    scale = 1.0 if alpha is None else 1.0 / positive_number("alpha", alpha)

    def step(J, e, q):  # called by the solver with its own valid arrays: checked once above, not per call
        return dls_step_fast(J, e, lam) + scale * _centring_bias(q, lower, upper, gain, normalise)

    step.__name__ = "naive_bias"
    return step


def projected_bias(lower, upper, *, gain: float = CENTRE_GAIN, lam: float = IK_DAMPING, rcond: float = RANK_RCOND,
                   normalise: bool = False) -> Step:
    """A ``step=`` hook for :func:`armbook.ik.solve_ik`: :func:`projected_bias_step` with the limits bound.

    When solve_ik holds a joint at a limit it zeroes that joint's column of J and calls the
    hook again; N is then computed from that J, so the held joint counts as free null-space
    motion, and solve_ik removes its share afterwards.
    """
    lower, upper = _limits(lower, upper)
    gain, lam, rcond = _gain(gain), positive_number("lam", lam), check_rcond(rcond)

    def step(J, e, q):  # called by the solver with its own valid arrays: checked once above, not per call
        b = _centring_bias(q, lower, upper, gain, normalise)
        return dls_step_fast(J, e, lam) + _projector(J, rcond) @ b

    step.__name__ = "projected_bias"
    return step


def naive_equilibrium_error(J, q, lower, upper, *, gain: float = CENTRE_GAIN, lam: float = IK_DAMPING) -> np.ndarray:
    """The error e* at which the naive step stops moving: Δq_DLS(e*) = -b, so e* = -(J Jᵀ + λ² I) J⁺ᵀ b.

    For σ ≫ λ this is e* ≈ -J b: the distance at which the naive iteration settles is about
    |J b| = k |J (q_c - q)| (m), independent of α. Exact when the row-space part of b is all
    of it (b has no null-space part left), which is where the iteration ends.
    """
    J = finite_matrix("J", J)
    lower, upper = _limits(lower, upper)
    if J.shape[1] != lower.size:
        raise InputValueError(f"J has {J.shape[1]} columns (joints) but lower and upper hold {lower.size} limits")
    b = joint_centring_bias(q, lower, upper, gain)
    m = J.shape[0]
    return -(J @ J.T + lam**2 * np.eye(m)) @ (np.linalg.pinv(J).T @ b)


def dls_only(lam: float = IK_DAMPING) -> Step:
    """A ``step=`` hook that is solve_ik's own step, Δq = Δq_DLS (for recording it, see :class:`RecordingStep`)."""
    positive_number("lam", lam)

    def step(J, e, q):
        return dls_step(J, e, lam)

    step.__name__ = "dls_only"
    return step


class RecordingStep:
    """Wrap a ``step=`` hook and keep every iterate q it is called with.

    solve_ik returns its *best* q, not its last; the hook sees each q the iteration visits
    (``qs[k]`` is the q at iteration k, whose error is ``history[k]``). When solve_ik calls
    the hook again within one iteration (a joint held at a limit) the same q is kept once.
    """

    def __init__(self, step: Step) -> None:
        if not callable(step):
            raise InputTypeError(f"step must be a callable (J, e, q) -> Δq, got {step!r}")
        self.step = step
        self.qs: list[np.ndarray] = []
        self._last_e: np.ndarray | None = None

    def __call__(self, J, e, q):
        e = np.asarray(e, float)
        if not self.qs or self._last_e is None or not (np.array_equal(q, self.qs[-1]) and np.array_equal(e, self._last_e)):
            self.qs.append(np.array(q, dtype=float))
            self._last_e = e.copy()
        return self.step(J, e, q)
