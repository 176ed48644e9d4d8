// Position-only damped-least-squares IK, step for step the algorithm of armbook.ik.IKSolver.solve
// (mode="position", no custom step): error, stall test, DLS step with joints held at a limit
// ("clamping"), the step shortened to max_step, advance with wrap-around or clipping. The
// options (lam, alpha, tol, maxIter, stallIter, maxStep, stallProgress) come from Python's solver.
import { cholSolve } from "./linalg.js";

// arm: {kinematics(q) -> void (writes q, runs mj_kinematics + mj_comPos), sitePos() -> [3],
//       jacobian() -> Float64Array (3 x n, row-major)}; joints: [{lower, upper, limited, wraps}].
export function solveIK(arm, joints, target, q0, opts = {}) {
  const { lam = 0.02, alpha = 0.5, tol = 1e-4, maxIter = 200, stallIter = 25, maxStep = 0.5, stallProgress = 0.01 } = opts;
  const n = joints.length;
  const lower = joints.map((j) => j.lower), upper = joints.map((j) => j.upper);
  const limited = joints.map((j) => j.limited), wraps = joints.map((j) => j.wraps);
  const canHold = joints.map((j) => j.limited && !j.wraps);
  const allLimited = limited.every(Boolean);
  let q = Float64Array.from(q0);
  const history = [];
  let best = { score: Infinity, q: null, err: Infinity };
  let refScore = Infinity, refIter = 0;
  let reason = "max_iter", k = 0;
  for (k = 0; k <= maxIter; k++) {
    arm.kinematics(q);
    const p = arm.sitePos();
    const e = [target[0] - p[0], target[1] - p[1], target[2] - p[2]];
    const err = Math.sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
    const score = err;
    history.push(err);
    if (score < best.score) best = { score, q, err };
    if (err < tol) { reason = "converged"; break; }
    let stalled;
    if (score < refScore * (1 - stallProgress)) { refScore = score; refIter = k; stalled = false; } else stalled = k - refIter >= stallIter;
    if (stalled) { reason = "stalled"; break; }
    if (k === maxIter) break;
    const J = arm.jacobian();
    const dq = clampedStep(J, e, q, lam, n, lower, upper, limited, wraps, canHold);
    for (let i = 0; i < n; i++) dq[i] *= alpha;
    let biggest = 0;
    for (let i = 0; i < n; i++) biggest = Math.max(biggest, Math.abs(dq[i]));
    if (maxStep !== null && biggest > maxStep) for (let i = 0; i < n; i++) dq[i] *= maxStep / biggest;
    const next = new Float64Array(n);
    for (let i = 0; i < n; i++) {
      let v = q[i] + dq[i];
      if (wraps[i] && v > upper[i]) v -= 2 * Math.PI;
      else if (wraps[i] && v < lower[i]) v += 2 * Math.PI;
      if (allLimited || limited[i]) v = Math.min(Math.max(v, lower[i]), upper[i]);
      next[i] = v;
    }
    q = next;
  }
  let err;
  if (reason !== "converged") { q = best.q; err = best.err; } else err = history[history.length - 1];
  arm.kinematics(q);
  return { q: Array.from(q), success: reason === "converged", iterations: k, residual: err, reason, history };
}

function dlsStep(J, e, lam, n) {
  // Δq = Jᵀ (J Jᵀ + λ² I)⁻¹ e with J 3 x n
  const A = new Float64Array(9);
  for (let r = 0; r < 3; r++) for (let c = 0; c < 3; c++) {
    let s = 0;
    for (let i = 0; i < n; i++) s += J[r * n + i] * J[c * n + i];
    A[r * 3 + c] = s;
  }
  for (let r = 0; r < 3; r++) A[r * 4] += lam * lam;
  const y = cholSolve(A, e, 3);
  if (y === null) throw new Error("J Jᵀ + λ² I is not positive definite in floating point");
  const dq = new Float64Array(n);
  for (let i = 0; i < n; i++) dq[i] = J[i] * y[0] + J[n + i] * y[1] + J[2 * n + i] * y[2];
  return dq;
}

function clampedStep(J, e, q, lam, n, lower, upper, limited, wraps, canHold) {
  let dq = dlsStep(J, e, lam, n);
  for (let pass = 0; pass < 2; pass++) {
    let atLimit = false;
    for (let i = 0; i < n; i++) if (canHold[i] && (q[i] <= lower[i] || q[i] >= upper[i])) atLimit = true;
    if (!atLimit) break;
    const held = [];
    for (let i = 0; i < n; i++) {
      held.push(limited[i] && !wraps[i] && ((q[i] <= lower[i] && dq[i] < 0) || (q[i] >= upper[i] && dq[i] > 0)));
    }
    if (!held.some(Boolean)) break;
    J = Float64Array.from(J);
    for (let i = 0; i < n; i++) if (held[i]) for (let r = 0; r < 3; r++) J[r * n + i] = 0;
    dq = dlsStep(J, e, lam, n);
    for (let i = 0; i < n; i++) if (held[i]) dq[i] = 0;
  }
  return dq;
}
