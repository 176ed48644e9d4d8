"""Singularities: the chapter's sweep, pinv vs DLS, the gain formulas, the 6-axis singular poses, the demos."""

import math
import subprocess
import sys

import mujoco
import numpy as np
import pytest
from armbook.jacobian import site_jacobian
from armbook.joints import check_q, path_joints, scalar_joints, set_q
from armbook.models import load
from armbook.jacobian import motion_plane, task_rows
from armbook.singularity import adaptive_damping, adaptive_dls_step, dls_gain, dls_gain_max, dls_step, lost_direction, pinv_gain, pinv_step, shift_reference, sigma_min, singular_values, step_norms, switched_step, twist_jacobian
from armbook.studies.ch07_singularities import ADAPTIVE_EPS, ADAPTIVE_THRESHOLD, SWEEP_DX, SWEEP_EPS, SWEEP_LAMBDA, arm6_sigma, arm6_singular_poses, arm_plane_geometry, format_strategy_table, format_sweep_table, near_straight_q, planar_jacobian, planar_sweep, strategy_sweep

ARM6_JOINTS = [j.name for j in path_joints(load("arm6")[0], "end_effector")]  # j1..j6

RNG = np.random.default_rng(7)


@pytest.fixture(scope="module")
def planar():
    return load("planar_3link")


@pytest.fixture(scope="module")
def arm6():
    return load("arm6")


@pytest.fixture(scope="module")
def sweep(planar):
    return planar_sweep(*planar)


def random_jacobian(rows: int, cols: int, rng=RNG) -> np.ndarray:
    return rng.standard_normal((rows, cols))


# --- the chapter's table -----------------------------------------------------------------------

#: (ε, σ_min, ‖Δq‖ pinv, ‖Δq‖ DLS) with the digits the chapter's code prints (.5f, .3f, .4f).
CODE_TABLE = [
    (0.3, "0.03787", "0.262", "0.2048"),
    (0.1, "0.01267", "0.788", "0.2258"),
    (0.03, "0.00380", "2.629", "0.0918"),
    (0.01, "0.00127", "7.888", "0.0316"),
    (0.003, "0.00038", "26.294", "0.0095"),
    (0.001, "0.00013", "78.881", "0.0032"),
]
#: The chapter's text table, rounded further: σ to 4 decimals, pinv to 3 significant digits, DLS to 3 decimals.
TEXT_TABLE = [
    ("0.0379", "0.262", "0.205"), ("0.0127", "0.788", "0.226"), ("0.0038", "2.63", "0.092"),
    ("0.0013", "7.89", "0.032"), ("0.0004", "26.3", "0.010"), ("0.0001", "78.9", "0.003"),
]


def test_sweep_reproduces_the_code_table(sweep):
    assert [r.eps for r in sweep] == list(SWEEP_EPS)
    for r, (eps, s, p, d) in zip(sweep, CODE_TABLE):
        assert (r.eps, f"{r.sigma_min:.5f}", f"{r.dq_pinv:.3f}", f"{r.dq_dls:.4f}") == (eps, s, p, d)
    printed = [[cell.strip() for cell in line.split("|")] for line in format_sweep_table(sweep).splitlines()[2:]]
    for cells, (eps, s, p, d) in zip(printed, CODE_TABLE):
        assert [cells[0], cells[1], cells[2], cells[4]] == [f"{eps:g}", s, p, d]


def test_sweep_reproduces_the_text_table(sweep):
    for r, (s, p, d) in zip(sweep, TEXT_TABLE):
        assert f"{r.sigma_min:.4f}" == s
        assert f"{r.dq_pinv:.3g}" == p
        assert f"{r.dq_dls:.3f}" == d


def test_sweep_degrees_and_turns(sweep):
    by_eps = {r.eps: r for r in sweep}
    assert round(by_eps[0.01].dq_pinv_deg) == 452
    assert f"{by_eps[0.001].pinv_turns:.1f}" == "12.6"
    assert f"{by_eps[0.01].pinv_turns:.2f}" == "1.26"  # the chapter's "one and a half turns" overstates it


def test_sweep_sigma_is_the_second_of_three(sweep):
    for r in sweep:
        assert r.sigma[2] < 1e-15  # the y-row is zero by construction
        assert r.sigma_min == pytest.approx(r.sigma[1], rel=1e-12)


def test_sweep_matches_mj_jacsite_directly(planar):
    """The table's definition written out with raw MuJoCo calls, as the chapter does."""
    model, data = planar
    jacp, jacr = np.zeros((3, model.nv)), np.zeros((3, model.nv))
    dx = np.array(SWEEP_DX)
    for r in planar_sweep(model, data):
        data.qpos[:3] = near_straight_q(r.eps)
        mujoco.mj_forward(model, data)
        mujoco.mj_jacSite(model, data, jacp, jacr, model.site("tip").id)
        assert np.linalg.svd(jacp, compute_uv=False)[1] == pytest.approx(r.sigma_min, rel=1e-12)
        assert np.linalg.norm(np.linalg.pinv(jacp) @ dx) == pytest.approx(r.dq_pinv, rel=1e-9)
        lam2 = SWEEP_LAMBDA**2
        assert np.linalg.norm(jacp.T @ np.linalg.solve(jacp @ jacp.T + lam2 * np.eye(3), dx)) == pytest.approx(r.dq_dls, rel=1e-12)


def test_xz_rows_give_the_same_steps(planar):
    model, data = planar
    joints = scalar_joints(model)
    for eps in (0.3, 0.01, 1e-5):
        set_q(model, data, joints, near_straight_q(eps))
        J_pos, _ = site_jacobian(model, data, "tip", joints)
        J = task_rows(J_pos, "xz")
        dx3 = np.array(SWEEP_DX)
        np.testing.assert_allclose(pinv_step(J, dx3[[0, 2]]), pinv_step(J_pos, dx3), rtol=1e-9, atol=1e-12)
        np.testing.assert_allclose(dls_step(J, dx3[[0, 2]], 0.02), dls_step(J_pos, dx3, 0.02), rtol=1e-12, atol=1e-15)


# --- DLS and pinv --------------------------------------------------------------------------------


def test_dls_is_finite_everywhere(planar):
    model, data = planar
    cases = [np.zeros((3, 3)), np.zeros((6, 6)), np.zeros((2, 3)),
             planar_jacobian(model, data, near_straight_q(0.0))[0],  # exact singularity: z-row exactly zero
             np.array([[1.0, 1.0], [1.0, 1.0]]),  # rank 1
             np.array([[1e8, 0.0], [0.0, 1e-8]])]
    cases += [random_jacobian(3, 3) @ np.diag([1, 1, 0]) @ random_jacobian(3, 3) for _ in range(20)]
    for J in cases:
        for lam in (1e-150, 1e-12, 1e-6, 0.02, 10.0):
            dq = dls_step(J, np.ones(J.shape[0]), lam)
            assert dq.shape == (J.shape[1],) and np.all(np.isfinite(dq)), (J, lam)
    assert np.all(dls_step(np.zeros((3, 3)), [1.0, -2.0, 3.0], 0.02) == 0.0)
    J0, _ = planar_jacobian(model, data, near_straight_q(0.0))
    assert np.all(dls_step(J0, [0.0, 0.01], 0.02) == 0.0)  # nothing along the lost direction


def test_dls_minimises_its_cost():
    """Δq_DLS minimises ‖JΔq − Δx‖² + λ²‖Δq‖²: its gradient vanishes, and random perturbations cost more."""
    for _ in range(20):
        J, dx, lam = random_jacobian(3, 5), RNG.standard_normal(3), RNG.uniform(0.01, 1)
        dq = dls_step(J, dx, lam)
        np.testing.assert_allclose(J.T @ (J @ dq - dx) + lam**2 * dq, 0, atol=1e-12)
        cost = lambda d: np.sum((J @ d - dx) ** 2) + lam**2 * np.sum(d**2)  # noqa: E731
        assert all(cost(dq) <= cost(dq + 1e-3 * RNG.standard_normal(5)) for _ in range(10))


def test_dls_tends_to_pinv_away_from_singularities():
    for _ in range(50):
        rows, cols = RNG.choice([(2, 3), (3, 3), (3, 6), (6, 6)])
        J = random_jacobian(rows, cols)
        if singular_values(J)[-1] < 0.1:
            continue
        dx = RNG.standard_normal(rows)
        np.testing.assert_allclose(dls_step(J, dx, 1e-7), pinv_step(J, dx), rtol=1e-9, atol=1e-11)
        assert np.linalg.norm(dls_step(J, dx, 1e-3) - pinv_step(J, dx)) > np.linalg.norm(dls_step(J, dx, 1e-5) - pinv_step(J, dx))


def test_pinv_step_with_rcond():
    J = np.diag([1.0, 1e-3])
    dx = np.array([0.0, 1.0])
    assert np.linalg.norm(pinv_step(J, dx)) == pytest.approx(1e3)
    assert np.linalg.norm(pinv_step(J, dx, rcond=1e-4)) == pytest.approx(1e3)
    assert np.all(pinv_step(J, dx, rcond=1e-2) == 0.0)  # σ_2 = 1e-3 <= 1e-2 · σ_max: cut to zero
    assert np.all(pinv_step(np.diag([1.0, 0.0]), dx) == 0.0)  # exactly singular: no motion at all


def test_nearly_singular_is_worse_than_singular(planar):
    model, data = planar
    steps = [np.linalg.norm(pinv_step(planar_jacobian(model, data, near_straight_q(e))[0], [0.0, 0.01]))
             for e in (0.0, 1e-9, 1e-6, 1e-3)]
    assert steps[0] == 0.0 and steps[1] > steps[2] > steps[3] > 1.0


# --- the analytic gain curves -----------------------------------------------------------------------


@pytest.mark.parametrize("shape", [(2, 3), (3, 3), (3, 6), (6, 6)])
def test_gain_formulas_match_steps_along_singular_directions(shape):
    for _ in range(10):
        J = random_jacobian(*shape) @ np.diag(np.geomspace(1, 1e-4, shape[1]))
        U, s, _ = np.linalg.svd(J, full_matrices=False)
        lam, size = RNG.uniform(1e-3, 0.1), RNG.uniform(0.001, 0.1)
        for i in range(len(s)):
            dx = size * U[:, i]
            assert np.linalg.norm(pinv_step(J, dx)) == pytest.approx(pinv_gain(s[i], size), rel=1e-6)
            assert np.linalg.norm(dls_step(J, dx, lam)) == pytest.approx(dls_gain(s[i], lam, size), rel=1e-8)
        dx = RNG.standard_normal(shape[0])
        p, d = step_norms(J, dx, lam)
        assert p == pytest.approx(np.linalg.norm(pinv_step(J, dx)), rel=1e-6)
        assert d == pytest.approx(np.linalg.norm(dls_step(J, dx, lam)), rel=1e-9)


def test_dls_gain_peaks_at_lambda():
    for lam in (0.005, 0.02, 0.1):
        sigma = np.geomspace(lam / 100, lam * 100, 20001)
        gain = dls_gain(sigma, lam, 0.01)
        assert sigma[np.argmax(gain)] == pytest.approx(lam, rel=1e-3)
        assert gain.max() == pytest.approx(0.01 / (2 * lam), rel=1e-6)
        assert dls_gain_max(lam, 0.01) == (lam, pytest.approx(0.01 / (2 * lam)))
        assert np.all(gain <= 0.01 / (2 * lam) * (1 + 1e-12))
    assert dls_gain(np.array([0.0]), 0.02)[0] == 0.0 and np.isinf(pinv_gain(0.0))


def test_planar_analytic_curves_match_measured(planar):
    """Along the lost direction the one-direction formulas describe the arm to better than 0.5 %."""
    model, data = planar
    dx = np.array([0.0, 0.01])
    for eps in np.geomspace(1e-4, 1, 30):
        J, _ = planar_jacobian(model, data, near_straight_q(eps))
        s, u, _ = lost_direction(J)
        c = abs(u @ dx)
        assert np.linalg.norm(pinv_step(J, dx)) == pytest.approx(pinv_gain(s, c), rel=5e-3)
        assert np.linalg.norm(dls_step(J, dx, 0.02)) == pytest.approx(dls_gain(s, 0.02, c), rel=5e-3)


# --- which σ is σ_min -----------------------------------------------------------------------------------


def test_sigma_min_of_the_planar_arm_uses_the_xz_rows(planar):
    model, data = planar
    joints = scalar_joints(model)
    for q in RNG.uniform([j.lower for j in joints], [j.upper for j in joints], size=(20, 3)):
        set_q(model, data, joints, q)
        J_pos, _ = site_jacobian(model, data, "tip", joints)
        assert motion_plane(model, data, joints) == "xz"
        assert np.all(J_pos[1] == 0.0)
        sv = singular_values(J_pos)
        assert sv[2] < 1e-15 * sv[0]  # zero up to LAPACK's rounding, in every pose
        assert sigma_min(J_pos, "xz") == pytest.approx(sv[1], rel=1e-12)
        assert sigma_min(J_pos, "xz") == pytest.approx(np.linalg.svd(J_pos[[0, 2]], compute_uv=False)[-1], rel=1e-12)
        with pytest.raises(ValueError, match="exactly zero"):
            sigma_min(J_pos)
        assert sigma_min(J_pos, allow_zero_rows=True) < 1e-15


def test_task_rows_refuses_a_row_that_carries_motion(planar):
    model, data = planar
    set_q(model, data, scalar_joints(model), [0.3, 0.4, -0.5])
    J_pos, _ = site_jacobian(model, data, "tip")
    with pytest.raises(ValueError, match="not zero"):
        task_rows(J_pos, "xy")  # would drop the z-row, which is not zero here
    with pytest.raises(ValueError, match="plane"):
        task_rows(J_pos, "xyz")
    with pytest.raises(ValueError, match=r"\(3, n\)"):
        task_rows(J_pos[:2], "xz")


def test_motion_plane_of_a_spatial_arm_is_none(arm6):
    model, data = arm6
    assert motion_plane(model, data, ARM6_JOINTS) is None
    assert motion_plane(model, data) is None  # the finger slides are not hinges


# --- the 6-axis singularities ---------------------------------------------------------------------------


def test_outstretched_j3_from_the_geometry(arm6):
    model, data = arm6
    g = arm_plane_geometry(model)
    assert g.j3_outstretched == pytest.approx(math.atan2(0.28, 0.03), abs=1e-12)
    joints = scalar_joints(model, ARM6_JOINTS)

    def reach(j3):  # distance J2 axis -> wrist centre, from MuJoCo
        set_q(model, data, joints, [0.0, -0.4, j3, 0.0, 0.5, 0.0])
        mujoco.mj_kinematics(model, data)
        return np.linalg.norm(data.xpos[model.body("link4").id] - data.xanchor[model.joint("j2").id])

    best = reach(g.j3_outstretched)
    assert best == pytest.approx(g.upper_length + g.fore_length, abs=1e-12)
    assert reach(g.j3_outstretched + 0.01) < best and reach(g.j3_outstretched - 0.01) < best
    lo, hi = joints[2].lower, joints[2].upper
    assert not lo <= g.j3_folded <= hi  # the folded singularity is out of the elbow's range


def test_three_singular_poses(arm6):
    model, data = arm6
    joints = scalar_joints(model, ARM6_JOINTS)
    poses = arm6_singular_poses(model)
    assert set(poses) == {"boundary", "wrist", "shoulder"}
    for kind, pose in poses.items():
        check_q(joints, pose.q)  # inside the joint limits
        sigma = arm6_sigma(model, data, pose.q)
        assert sigma[-1] < 1e-9, kind
        assert sigma[-2] > 0.05, kind  # exactly one direction is lost
        for sign in (1, -1):  # moving away, either way, increases σ_min steadily
            away = []
            for offset in (0.2, 1.0, 3.0, 8.0):
                q = pose.q.copy()
                q[pose.joint] += sign * math.radians(offset)
                away.append(arm6_sigma(model, data, q)[-1])
            assert np.all(np.diff([sigma[-1], *away]) > 0), (kind, sign, away)
            assert away[0] > 1e-4, (kind, sign)


def test_singular_poses_line_up_what_they_claim(arm6):
    model, data = arm6
    poses = arm6_singular_poses(model)
    joints = scalar_joints(model, ARM6_JOINTS)
    xpos = lambda body: data.xpos[model.body(body).id].copy()  # noqa: E731

    set_q(model, data, joints, poses["boundary"].q)
    mujoco.mj_kinematics(model, data)
    shoulder, elbow, wrist = data.xanchor[model.joint("j2").id].copy(), xpos("link3"), xpos("link4")
    assert np.linalg.norm(np.cross(elbow - shoulder, wrist - elbow)) < 1e-12
    assert np.dot(elbow - shoulder, wrist - elbow) > 0  # outstretched, not folded
    assert np.hypot(*wrist[:2]) > 0.1  # not also a shoulder singularity

    set_q(model, data, joints, poses["wrist"].q)
    mujoco.mj_kinematics(model, data)
    assert np.linalg.norm(np.cross(data.xaxis[model.joint("j4").id], data.xaxis[model.joint("j6").id])) < 1e-12

    set_q(model, data, joints, poses["shoulder"].q)
    mujoco.mj_kinematics(model, data)
    assert np.hypot(*xpos("link4")[:2]) < 1e-12


def test_lost_directions(arm6):
    model, data = arm6
    poses = arm6_singular_poses(model)
    joints = scalar_joints(model, ARM6_JOINTS)
    for kind, pose in poses.items():
        set_q(model, data, joints, pose.q)
        J = twist_jacobian(model, data)
        s, u, v = lost_direction(J)
        assert np.linalg.norm(J @ v) < 1e-9 and np.linalg.norm(J.T @ u) < 1e-9
        r = data.xpos[model.body("link4").id] - data.site_xpos[model.site("end_effector").id]
        J_wc = shift_reference(J, r)
        assert singular_values(J_wc)[-1] < 1e-9  # singular at any reference point
        _, u_wc, _ = lost_direction(J_wc)
        if kind == "wrist":
            np.testing.assert_allclose(np.abs(v), [0, 0, 0, math.sqrt(0.5), 0, math.sqrt(0.5)], atol=1e-9)
            assert v[3] == pytest.approx(-v[5])
        elif kind == "shoulder":
            np.testing.assert_allclose(np.abs(u_wc), [0, 1, 0, 0, 0, 0], atol=1e-9)
        else:
            line = data.xpos[model.body("link4").id] - data.xanchor[model.joint("j2").id]
            assert abs(u_wc[:3] @ line) / np.linalg.norm(line) == pytest.approx(1, abs=1e-9)


def test_shift_reference_matches_mujoco(arm6):
    model, data = arm6
    joints = scalar_joints(model, ARM6_JOINTS)
    set_q(model, data, joints, [0.2, -0.4, 1.0, 0.3, 0.6, -0.2])
    J = twist_jacobian(model, data)
    p_wc = data.xpos[model.body("link4").id].copy()
    jacp, jacr = np.zeros((3, model.nv)), np.zeros((3, model.nv))
    mujoco.mj_jac(model, data, jacp, jacr, p_wc, model.body("link6").id)
    cols = [j.dof_adr for j in joints]
    J_mj = np.vstack([jacp[:, cols], jacr[:, cols]])
    np.testing.assert_allclose(shift_reference(J, p_wc - data.site_xpos[model.site("end_effector").id]), J_mj, atol=1e-12)


# --- bad input ------------------------------------------------------------------------------------------


@pytest.mark.parametrize("J, dx, match", [
    (np.array([[1.0, np.nan]]), [1.0], "finite"),
    (np.array([1.0, 2.0]), [1.0], "2-D"),
    (np.zeros((0, 3)), [], "2-D"),
    ("abc", [1.0], "matrix"),
    (np.eye(3), [1.0, 2.0], r"shape \(3,\)"),
    (np.eye(3), [[1.0, 2.0, 3.0]], r"shape \(3,\)"),
    (np.eye(3), [1.0, np.inf, 0.0], "finite"),
])
def test_bad_jacobian_or_step(J, dx, match):
    for step in (lambda: pinv_step(J, dx), lambda: dls_step(J, dx, 0.02)):
        with pytest.raises((ValueError, TypeError), match=match):
            step()


@pytest.mark.parametrize("lam", [0.0, -0.02, math.nan, math.inf, 1e-200])
def test_bad_damping(lam):
    with pytest.raises(ValueError, match="λ"):
        dls_step(np.eye(2), [1.0, 0.0], lam)
    with pytest.raises(ValueError, match="λ"):
        dls_gain(0.1, lam)


def test_other_bad_input():
    with pytest.raises(TypeError, match="λ"):
        dls_step(np.eye(2), [1.0, 0.0], "small")
    with pytest.raises(ValueError, match="rcond"):
        pinv_step(np.eye(2), [1.0, 0.0], rcond=-1e-3)
    with pytest.raises(ValueError, match="rcond"):
        pinv_step(np.eye(2), [1.0, 0.0], rcond=math.nan)
    with pytest.raises(ValueError, match=">= 0"):
        pinv_gain([-0.1])
    with pytest.raises(ValueError, match="6 rows"):
        shift_reference(np.eye(3), [0, 0, 0])
    with pytest.raises(ValueError, match="finite"):
        near_straight_q(math.nan)


# --- switching and adaptive damping -----------------------------------------------------------------------


def test_adaptive_damping_follows_the_rule():
    lam_max, s0 = 0.02, 0.04
    assert adaptive_damping(0.0, s0, lam_max) == lam_max
    assert adaptive_damping(s0, s0, lam_max) == 0.0 and adaptive_damping(1.0, s0, lam_max) == 0.0
    for s in (0.001, 0.01, 0.02, 0.039):
        lam = adaptive_damping(s, s0, lam_max)
        assert lam**2 == pytest.approx(lam_max**2 * (1 - (s / s0) ** 2), rel=1e-12)
    # continuous at σ₀ and monotone inside the region
    assert adaptive_damping(s0 * (1 - 1e-9), s0, lam_max) < 1e-5
    values = [adaptive_damping(s, s0, lam_max) for s in np.linspace(0, s0, 50)]
    assert all(a >= b for a, b in zip(values, values[1:]))


def test_adaptive_step_is_pinv_outside_and_dls_inside_the_region():
    J = np.array([[1.0, 0.5, 0.2], [0.0, 0.1, 0.05]])
    dx = np.array([0.01, 0.02])
    s = singular_values(J)[-1]
    np.testing.assert_allclose(adaptive_dls_step(J, dx, s / 2, 0.02), pinv_step(J, dx), rtol=0, atol=1e-15)
    lam = adaptive_damping(s, 2 * s, 0.02)
    np.testing.assert_allclose(adaptive_dls_step(J, dx, 2 * s, 0.02), dls_step(J, dx, lam), rtol=0, atol=1e-15)
    # a structurally zero row keeps σ_min at 0: full damping, finite
    J3 = np.vstack([J[0], np.zeros(3), J[1]])
    np.testing.assert_allclose(adaptive_dls_step(J3, [0.01, 0.0, 0.02], 0.04, 0.02),
                               dls_step(J3, [0.01, 0.0, 0.02], 0.02), atol=1e-15)


def test_switched_step_jumps_at_the_threshold():
    J_above, J_below = np.diag([1.0, 0.0400001]), np.diag([1.0, 0.0399999])
    dx = np.array([0.0, 0.01])
    above, below = np.linalg.norm(switched_step(J_above, dx, 0.04, 0.02)), np.linalg.norm(switched_step(J_below, dx, 0.04, 0.02))
    assert above == pytest.approx(0.01 / 0.04, rel=1e-5)
    assert below == pytest.approx(0.01 * 0.04 / (0.04**2 + 0.02**2), rel=1e-5)
    assert above / below == pytest.approx(1.25, rel=1e-4)  # a 20 % jump at the switch
    smooth = [np.linalg.norm(adaptive_dls_step(J, dx, 0.04, 0.02)) for J in (J_above, J_below)]
    assert smooth[0] == pytest.approx(smooth[1], rel=1e-4)


def test_strategy_sweep(planar):
    rows = strategy_sweep(*planar)
    assert [r.eps for r in rows] == list(ADAPTIVE_EPS)
    for r in rows:
        assert r.error["pinv"] < 1e-12
        if r.sigma_min >= ADAPTIVE_THRESHOLD:
            assert r.lam_adaptive == 0 and r.dq["adaptive"] == pytest.approx(r.dq["pinv"], rel=1e-12)
            assert r.error["adaptive"] < 1e-12 < r.error["DLS"]
        else:
            assert 0 < r.lam_adaptive <= SWEEP_LAMBDA and r.error["adaptive"] <= r.error["DLS"] + 1e-15
    assert rows[0].error["DLS"] == pytest.approx(0.243e-3, abs=1e-6)
    table = format_strategy_table(rows)
    assert "error adaptive" in table and len(table.splitlines()) == 3 + len(rows)


def test_adaptive_inputs_are_checked():
    with pytest.raises(ValueError, match="sigma_min"):
        adaptive_damping(-0.1, 0.04, 0.02)
    with pytest.raises(TypeError, match="sigma_min"):
        adaptive_damping("0.1", 0.04, 0.02)
    with pytest.raises(ValueError, match="threshold"):
        adaptive_damping(0.01, 0.0, 0.02)
    with pytest.raises(ValueError, match="lam_max"):
        adaptive_damping(0.01, 0.04, -0.02)
    with pytest.raises(ValueError, match="lam_max"):
        adaptive_dls_step(np.eye(2), [1.0, 0.0], 0.04, 0.0)
    with pytest.raises(ValueError, match="lam "):
        switched_step(np.eye(2), [1.0, 0.0], 0.04, 0.0)
    with pytest.raises(ValueError, match="dx"):
        adaptive_dls_step(np.eye(2), [1.0, 0.0, 0.0], 0.04, 0.02)
    with pytest.raises(ValueError, match="threshold"):
        switched_step(np.eye(2), [1.0, 0.0], math.nan, 0.02)


# --- the demos ------------------------------------------------------------------------------------------


# --- the benchmark --------------------------------------------------------------------------------------


def test_benchmark_runs(repo):
    out = subprocess.run([sys.executable, str(repo / "benchmarks" / "singularity_sweep.py"), "--n", "3"],
                         check=True, capture_output=True, text=True, timeout=300).stdout
    assert out.count("µs per step") == 2 and out.count("ms per move") == 3
    for size in ("2x3", "3x3", "3x6", "6x6"):
        assert size in out
    assert "compute_uv=False saves a factor" in out
