"""The Jacobian: MuJoCo's analytic one against finite differences, column selection, helpers, demos."""

import math
import subprocess
import sys

import numpy as np
import pytest

import armbook  # noqa: F401  (GL backend before mujoco)
import mujoco

from armbook.fk import KinematicChain
from armbook.exercises.ch06_jacobian import exercise_6_1_q, exercise_6_1_reference
from armbook.jacobian import body_jacobian, ellipse_outline, force_ellipsoid, joint_torques, linearisation_error, manipulability, numeric_jacobian, numeric_pose_jacobian, site_jacobian, task_rows
from armbook.studies.ch06_jacobian import dof_columns, first_crossing, load_with_body_first, optimal_step
from armbook.so3 import rot_axis
from armbook.joints import scalar_joints, set_q
from armbook.models import UnknownNameError, load, site_id

RNG = np.random.default_rng(20261206)
ARMS = [("planar_3link", "tip"), ("arm6", "end_effector")]


@pytest.mark.parametrize("name, site", ARMS)
def test_site_jacobian_matches_central_differences_of_the_chain(name, site):
    """100 random in-limit q: J_pos vs central differences of chained-transform FK, J_rot vs the log map."""
    model, data = load(name)
    chain = KinematicChain.from_model(model, site)
    joints = list(chain.joints)
    margin = 1e-5  # keep q ± ε inside the ranges
    lower, upper = chain.lower + margin, chain.upper - margin
    worst_pos = worst_rot = 0.0
    for q in RNG.uniform(lower, upper, size=(100, chain.n)):
        set_q(model, data, joints, q)
        J_pos, J_rot = site_jacobian(model, data, site, joints)
        N_pos, N_rot = numeric_pose_jacobian(chain.fk, q, eps=1e-6, method="central")
        worst_pos = max(worst_pos, np.abs(J_pos - N_pos).max())
        worst_rot = max(worst_rot, np.abs(J_rot - N_rot).max())
    assert worst_pos < 1e-7 and worst_rot < 1e-7, (worst_pos, worst_rot)


def test_planar_arm_jacobian_has_a_zero_y_row_and_constant_rotation():
    model, data = load("planar_3link")
    for q in RNG.uniform(-1.0, 1.0, size=(20, 3)):
        set_q(model, data, list(KinematicChain.from_model(model, "tip").joints), q)
        J_pos, J_rot = site_jacobian(model, data, "tip")
        assert np.all(J_pos[1] == 0)
        assert np.allclose(J_rot, np.array([[0, 0, 0], [1, 1, 1], [0, 0, 0]]))
        assert manipulability(J_pos).sigma[-1] < 1e-15 < manipulability(task_rows(J_pos, "xz")).sigma[-1]


def test_site_jacobian_recomputes_a_changed_qpos():
    model, data = load("planar_3link")
    data.qpos[:3] = exercise_6_1_q()  # no mj_forward: the state is stale
    stale, _ = site_jacobian(model, data, "tip", recompute=False)
    fresh, _ = site_jacobian(model, data, "tip")
    reference = mujoco.MjData(model)
    reference.qpos[:] = data.qpos
    mujoco.mj_forward(model, reference)
    full = np.zeros((3, model.nv))
    mujoco.mj_jacSite(model, reference, full, None, site_id(model, "tip"))
    assert np.abs(stale - fresh).max() > 0.05
    assert np.array_equal(fresh, full)


def test_columns_are_picked_by_dof_address_not_by_position():
    """With the block defined before the arm, the arm's dofs start at 6: [:, :6] is the block."""
    model, data = load("arm6")
    moved, moved_data = load_with_body_first("arm6", "block")
    assert (model.nq, model.nv) == (moved.nq, moved.nv) == (15, 14)
    assert [r[1] for r in dof_columns(model)[:6]] == ["j1", "j2", "j3", "j4", "j5", "j6"]
    assert [r[1] for r in dof_columns(moved)[:6]] == ["block_free"] * 6
    arm = [f"j{k}" for k in range(1, 7)]
    q = RNG.uniform(-0.5, 0.5, 6)
    for m, d in ((model, data), (moved, moved_data)):
        set_q(m, d, scalar_joints(m, arm), q)
    J_a, R_a = site_jacobian(model, data, "end_effector", arm)
    J_b, R_b = site_jacobian(moved, moved_data, "end_effector", arm)
    assert np.allclose(J_a, J_b, atol=1e-12) and np.allclose(R_a, R_b, atol=1e-12)
    full = np.zeros((3, moved.nv))
    mujoco.mj_jacSite(moved, moved_data, full, None, site_id(moved, "end_effector"))
    assert np.abs(full[:, :6]).max() == 0.0  # the block's dofs do not move the arm's TCP
    assert np.allclose(full[:, 6:12], J_b, atol=1e-12)
    with pytest.raises(UnknownNameError, match="top-level bodies"):
        load_with_body_first("arm6", "link3")


def _analytic(x):
    return np.array([np.sin(x[0]) * np.exp(x[1]), x[0] ** 3 + np.cos(x[1])])


def _analytic_jacobian(x):
    return np.array([[np.cos(x[0]) * np.exp(x[1]), np.sin(x[0]) * np.exp(x[1])], [3 * x[0] ** 2, -np.sin(x[1])]])


@pytest.mark.parametrize("method, order", [("forward", 1), ("central", 2)])
def test_numeric_jacobian_convergence_order(method, order):
    x = np.array([0.7, -0.3])
    steps = np.array([1e-2, 1e-3])
    errors = [np.abs(numeric_jacobian(_analytic, x, h, method) - _analytic_jacobian(x)).max() for h in steps]
    slope = math.log(errors[0] / errors[1]) / math.log(steps[0] / steps[1])
    assert abs(slope - order) < 0.1, slope


@pytest.mark.parametrize("kwargs, message", [
    (dict(q=[np.nan, 0.0]), "q must be finite"),
    (dict(q=[0.1, 0.2], eps=0.0), "eps"),
    (dict(q=[0.1, 0.2], eps=-1e-6), "eps"),
    (dict(q=[0.1, 0.2], eps=np.inf), "eps"),
    (dict(q=[0.1, 0.2], method="backward"), "method"),
    (dict(q=[[0.1, 0.2]]), "shape"),
])
def test_numeric_jacobian_bad_input(kwargs, message):
    with pytest.raises(ValueError, match=message):
        numeric_jacobian(_analytic, **kwargs)
    with pytest.raises(ValueError, match=message):
        numeric_pose_jacobian(lambda q: np.eye(4), **kwargs)


def test_unknown_site_and_joint():
    model, data = load("planar_3link")
    with pytest.raises(UnknownNameError, match="tip"):
        site_jacobian(model, data, "tool")
    with pytest.raises(UnknownNameError, match="j1"):
        site_jacobian(model, data, "tip", ["j9"])


def test_manipulability_of_a_known_matrix():
    """J = R diag(3, 2) V: σ = (3, 2), w = 6 = √det(J Jᵀ), axes along R's columns."""
    R = rot_axis([0, 0, 1], 0.4)[:2, :2]
    V = np.linalg.qr(RNG.normal(size=(3, 3)))[0]
    J = R @ np.array([[3.0, 0, 0], [0, 2.0, 0]]) @ V
    m = manipulability(J)
    assert np.allclose(m.sigma, [3, 2]) and math.isclose(m.w, 6.0) and math.isclose(m.condition, 1.5)
    assert math.isclose(m.w, math.sqrt(np.linalg.det(J @ J.T)))
    assert np.allclose(np.abs(m.U.T @ R), np.eye(2), atol=1e-12)
    outline = ellipse_outline(J, n=200)
    inv = np.linalg.inv(J @ J.T)
    assert np.allclose(np.einsum("ni,ij,nj->n", outline, inv, outline), 1.0)  # xᵀ (J Jᵀ)⁻¹ x = 1
    assert np.isclose(np.linalg.norm(outline, axis=1).max(), 3.0, rtol=1e-3)
    singular = manipulability(np.array([[1.0, 2.0], [2.0, 4.0]]))
    assert singular.w < 1e-12 and singular.condition > 1e12
    assert manipulability(np.ones((6, 3))).w == 0.0  # more rows than columns: det(J Jᵀ) = 0


def test_helpers_bad_input():
    with pytest.raises(ValueError, match="NaN"):
        manipulability([[np.nan, 0.0]])
    with pytest.raises(ValueError, match=r"\(2, k\)"):
        ellipse_outline(np.eye(3))
    with pytest.raises(ValueError, match=r"\(3, n\)"):
        task_rows(np.eye(2), "xz")
    with pytest.raises(ValueError, match="plane"):
        task_rows(np.eye(3), plane="xw")
    assert np.array_equal(task_rows(np.array([[1.0, 2, 3], [0, 0, 0], [6, 7, 8]]), "xz"), [[1, 2, 3], [6, 7, 8]])
    with pytest.raises(ValueError, match="method"):
        optimal_step("sideways")


def test_optimal_steps():
    assert math.isclose(optimal_step("forward"), 1.49e-8, rel_tol=1e-2)
    assert math.isclose(optimal_step("central"), 6.06e-6, rel_tol=1e-2)


def test_linearisation_error_grows_linearly():
    model, _ = load("planar_3link")
    chain = KinematicChain.from_model(model, "tip")
    q = np.array(exercise_6_1_q())
    J = exercise_6_1_reference()
    norms = np.logspace(-4, -1, 7)
    err = linearisation_error(lambda x: chain.fk(x)[:3, 3], J, q, [1.0, -2.0, 0.5], norms)
    slope = np.polyfit(np.log(norms), np.log(err), 1)[0]
    assert abs(slope - 1) < 0.05
    assert math.isclose(first_crossing([1, 10, 100], [0.1, 1, 10], 0.5), 5.0, rel_tol=1e-12)
    assert math.isnan(first_crossing([1, 2], [0.1, 0.2], 1.0))


def test_statics_and_the_force_ellipsoid():
    """τ = Jᵀ F by virtual work, and the force ellipsoid's axes are u_i / σ_i (inf at a singularity)."""
    J = RNG.normal(size=(3, 5))
    F, dq = RNG.normal(size=3), RNG.normal(size=5)
    assert math.isclose(joint_torques(J, F) @ dq, F @ (J @ dq), rel_tol=1e-12)
    fe, m = force_ellipsoid(J), manipulability(J)
    assert np.allclose(fe.radii * m.sigma, 1.0) and np.allclose(fe.U, m.U)
    assert np.allclose(np.linalg.norm(J.T @ fe.axes, axis=0), 1.0)  # each semi-axis needs |τ| = 1
    assert force_ellipsoid(np.array([[1.0, 0.0], [0.0, 0.0]])).radii[-1] == math.inf
    with pytest.raises(ValueError, match="F must have shape"):
        joint_torques(J, [1.0, 2.0])


def test_body_jacobian_matches_a_site_frame_difference():
    model, data = load("arm6")
    chain = KinematicChain.from_model(model, "end_effector")
    q = RNG.uniform(chain.lower * 0.9, chain.upper * 0.9)
    set_q(model, data, list(chain.joints), q)
    J_pos, J_rot = site_jacobian(model, data, "end_effector", list(chain.joints))
    T0 = chain.fk(q)
    B_pos, B_rot = body_jacobian(J_pos, J_rot, T0[:3, :3])
    N_pos, N_rot = numeric_pose_jacobian(lambda x: np.linalg.inv(T0) @ chain.fk(x), q, 1e-6, "central")
    assert np.abs(B_pos - N_pos).max() < 1e-8 and np.abs(B_rot - N_rot).max() < 1e-8
    with pytest.raises(ValueError, match="R_world_site"):
        body_jacobian(J_pos, J_rot, 2 * np.eye(3))
    with pytest.raises(ValueError, match=r"\(3, n\)"):
        body_jacobian(J_pos[:2], J_rot, np.eye(3))


# --- the demos ------------------------------------------------------------------------------


def test_jacobian_benchmark_runs(repo):
    out = subprocess.run([sys.executable, str(repo / "benchmarks" / "jacobian_step.py"), "--n", "3"],
                         check=True, capture_output=True, text=True, timeout=300).stdout
    assert "planar_3link" in out and "arm6" in out and "slider" in out and "ratio" in out
