// Small dense linear algebra for the live readouts and the IK step (row-major Float64Arrays).

// Singular values of an (r x c) matrix, largest first, by one-sided Jacobi (Hestenes) on the
// columns of Aᵀ: accurate also for tiny σ (no squaring, unlike the eigenvalues of A Aᵀ).
// Returns max(r, c)... no: min(r, c) values, padded with zeros when rank-deficient.
export function singularValues(A, r, c) {
  // Work on B = Aᵀ (c x r) when r < c so that there are fewer columns to orthogonalise.
  const transpose = r < c;
  const rows = transpose ? c : r, cols = transpose ? r : c;
  const B = new Float64Array(rows * cols);
  for (let i = 0; i < r; i++) for (let j = 0; j < c; j++) {
    if (transpose) B[j * cols + i] = A[i * c + j]; else B[i * cols + j] = A[i * c + j];
  }
  for (let sweep = 0; sweep < 60; sweep++) {
    let rotated = false;
    for (let p = 0; p < cols - 1; p++) for (let q = p + 1; q < cols; q++) {
      let alpha = 0, beta = 0, gamma = 0;
      for (let i = 0; i < rows; i++) {
        const bp = B[i * cols + p], bq = B[i * cols + q];
        alpha += bp * bp; beta += bq * bq; gamma += bp * bq;
      }
      if (gamma === 0 || Math.abs(gamma) <= 1e-15 * Math.sqrt(alpha * beta)) continue;
      rotated = true;
      const zeta = (beta - alpha) / (2 * gamma);
      const t = Math.sign(zeta || 1) / (Math.abs(zeta) + Math.sqrt(1 + zeta * zeta));
      const cs = 1 / Math.sqrt(1 + t * t), sn = cs * t;
      for (let i = 0; i < rows; i++) {
        const bp = B[i * cols + p], bq = B[i * cols + q];
        B[i * cols + p] = cs * bp - sn * bq;
        B[i * cols + q] = sn * bp + cs * bq;
      }
    }
    if (!rotated) break;
  }
  const s = [];
  for (let j = 0; j < cols; j++) {
    let n = 0;
    for (let i = 0; i < rows; i++) n += B[i * cols + j] * B[i * cols + j];
    s.push(Math.sqrt(n));
  }
  return s.sort((a, b) => b - a);
}

// Solve (A) y = b for a symmetric positive definite m x m A by Cholesky, as MuJoCo's
// mju_cholFactor / mju_cholSolve do; returns null when A is not positive definite.
export function cholSolve(A, b, m) {
  const L = Float64Array.from(A);
  for (let j = 0; j < m; j++) {
    let d = L[j * m + j];
    for (let k = 0; k < j; k++) d -= L[j * m + k] * L[j * m + k];
    if (!(d > 0)) return null;
    d = Math.sqrt(d);
    L[j * m + j] = d;
    for (let i = j + 1; i < m; i++) {
      let v = L[i * m + j];
      for (let k = 0; k < j; k++) v -= L[i * m + k] * L[j * m + k];
      L[i * m + j] = v / d;
    }
  }
  const y = Float64Array.from(b);
  for (let i = 0; i < m; i++) {
    for (let k = 0; k < i; k++) y[i] -= L[i * m + k] * y[k];
    y[i] /= L[i * m + i];
  }
  for (let i = m - 1; i >= 0; i--) {
    for (let k = i + 1; k < m; k++) y[i] -= L[k * m + i] * y[k];
    y[i] /= L[i * m + i];
  }
  return y;
}

// The quaternion (w, x, y, z) of a row-major rotation matrix, w >= 0 (MuJoCo's mju_mat2Quat).
export function matToQuat(R) {
  const tr = R[0] + R[4] + R[8];
  let q;
  if (tr > 0) {
    const s = 0.5 / Math.sqrt(tr + 1);
    q = [0.25 / s, (R[7] - R[5]) * s, (R[2] - R[6]) * s, (R[3] - R[1]) * s];
  } else if (R[0] > R[4] && R[0] > R[8]) {
    const s = 2 * Math.sqrt(1 + R[0] - R[4] - R[8]);
    q = [(R[7] - R[5]) / s, 0.25 * s, (R[1] + R[3]) / s, (R[2] + R[6]) / s];
  } else if (R[4] > R[8]) {
    const s = 2 * Math.sqrt(1 + R[4] - R[0] - R[8]);
    q = [(R[2] - R[6]) / s, (R[1] + R[3]) / s, 0.25 * s, (R[5] + R[7]) / s];
  } else {
    const s = 2 * Math.sqrt(1 + R[8] - R[0] - R[4]);
    q = [(R[3] - R[1]) / s, (R[2] + R[6]) / s, (R[5] + R[7]) / s, 0.25 * s];
  }
  if (q[0] < 0) q = q.map((v) => -v);
  const n = Math.hypot(...q);
  return q.map((v) => v / n);
}

// The left singular vectors and singular values of a 3 x n matrix J (n >= 3), largest first:
// one-sided Jacobi on B = Jᵀ (n x 3) with the rotations accumulated in W (3 x 3); the columns
// of W are then the left singular vectors of J. Returns {sigma: [3], U: [3][3] (U[i] = column i)}.
export function leftSingular3(J, n) {
  const B = new Float64Array(n * 3), W = [1, 0, 0, 0, 1, 0, 0, 0, 1];
  for (let r = 0; r < 3; r++) for (let i = 0; i < n; i++) B[i * 3 + r] = J[r * n + i];
  for (let sweep = 0; sweep < 60; sweep++) {
    let rotated = false;
    for (let p = 0; p < 2; p++) for (let q = p + 1; q < 3; q++) {
      let a = 0, b = 0, g = 0;
      for (let i = 0; i < n; i++) { a += B[i * 3 + p] ** 2; b += B[i * 3 + q] ** 2; g += B[i * 3 + p] * B[i * 3 + q]; }
      if (g === 0 || Math.abs(g) <= 1e-15 * Math.sqrt(a * b)) continue;
      rotated = true;
      const zeta = (b - a) / (2 * g), t = Math.sign(zeta || 1) / (Math.abs(zeta) + Math.sqrt(1 + zeta * zeta));
      const c = 1 / Math.sqrt(1 + t * t), s = c * t;
      for (let i = 0; i < n; i++) { const x = B[i * 3 + p], y = B[i * 3 + q]; B[i * 3 + p] = c * x - s * y; B[i * 3 + q] = s * x + c * y; }
      for (let i = 0; i < 3; i++) { const x = W[i * 3 + p], y = W[i * 3 + q]; W[i * 3 + p] = c * x - s * y; W[i * 3 + q] = s * x + c * y; }
    }
    if (!rotated) break;
  }
  const cols = [0, 1, 2].map((j) => {
    let s = 0;
    for (let i = 0; i < n; i++) s += B[i * 3 + j] ** 2;
    return { sigma: Math.sqrt(s), u: [W[j], W[3 + j], W[6 + j]] };
  }).sort((x, y) => y.sigma - x.sigma);
  return { sigma: cols.map((c) => c.sigma), U: cols.map((c) => c.u) };
}
