"""Regression tests for the input defects an independent check of the library found (issue 15),
one test per defect, each failing on the code before its fix."""

from __future__ import annotations

import math
import subprocess
import sys
import time

import mujoco
import numpy as np
import pytest

from armbook import anatomy, ik, jacobian, joints, singularity, so3, troubleshooting, workspace
from armbook.base import MovableBase
from armbook.errors import ArmbookError, InputValueError, JointRangeError
from armbook.fk import KinematicChain
from armbook.frames import body_pose, joint_frames, site_pose
from armbook.ik_analytic import SphericalWristIK
from armbook.models import load, load_model
from armbook.planar import fk_2link
from armbook.self_motion import SelfMotion
from armbook.studies.ch05_workspace_6axis import collision_flags
from armbook.studies.ch06_jacobian import first_crossing
from armbook.studies.ch07_singularities import arm_plane_geometry, planar_sweep
from armbook.studies.ch08_inverse_kinematics import landing_study


@pytest.fixture(scope="module")
def arm6():
    """(model, data, chain) of the 6-axis arm."""
    pair = load("arm6")
    return (*pair, KinematicChain.from_model(pair[0], "end_effector"))


def test_1_data_of_another_model_is_refused(arm6):
    model, _, chain = arm6
    _, planar_data = load("planar_2link")
    calls = [lambda: jacobian.site_jacobian(model, planar_data, "end_effector"),
             lambda: site_pose(model, planar_data, "end_effector"),
             lambda: body_pose(model, planar_data, "link3"),
             lambda: joint_frames(model, planar_data, ["j1"]),
             lambda: MovableBase(load_model("arm6")).place(np.eye(4), planar_data),
             lambda: singularity.twist_jacobian(model, planar_data),
             lambda: jacobian.motion_plane(model, planar_data),
             lambda: anatomy.end_effector_dof(model, planar_data, "end_effector"),
             lambda: troubleshooting.naive_ik(model, planar_data, [0.3, 0, 0.5], site="end_effector", q0=np.zeros(6)),
             lambda: joints.set_q(model, planar_data, list(chain.joints), np.zeros(6)),
             lambda: joints.get_q(planar_data, list(chain.joints)),
             lambda: collision_flags(model, planar_data, chain, np.zeros((1, 6))),
             lambda: planar_sweep(load_model("planar_3link"), planar_data)]
    for call in calls:
        with pytest.raises(InputValueError, match="another model"):
            call()


def test_2_a_joint_named_twice_is_refused(arm6):
    with pytest.raises(InputValueError, match="more than once"):
        ik.IKSolver(arm6[0], joints=["j1", "j1", "j2", "j3", "j4", "j5"])


def shoulder_singular_poses(chain, n, seed):
    """FK of in-limit configurations whose wrist centre lies exactly on the J1 axis."""
    geometry = arm_plane_geometry(load_model("arm6"))
    rng, poses = np.random.default_rng(seed), []
    while len(poses) < n:
        q = rng.uniform(chain.lower, chain.upper)
        try:
            q[2] = geometry.j3_on_j1_axis(q[1], int(rng.integers(2)))
        except ValueError:
            continue
        if chain.lower[2] <= q[2] <= chain.upper[2]:
            poses.append(chain.fk(q))
    return poses


def test_3_at_the_shoulder_singularity_j1_is_chosen_to_keep_the_limits(arm6):
    chain = arm6[2]
    solver = SphericalWristIK(arm6[0])
    results = [solver.solve(T) for T in shoulder_singular_poses(chain, 150, 0)]
    assert all("shoulder singularity" in r.degenerate for r in results)
    assert all(r.valid for r in results), [r.reason for r in results if not r.valid][:2]
    chosen = [r for r in results if "chosen" in r.reason]
    assert chosen and all("J1 is free" in r.reason for r in chosen)  # the old solver found none for these


def test_4_a_solve_without_q0_starts_at_qpos0_not_at_the_previous_answer(arm6):
    model, _, chain = arm6
    solver = ik.IKSolver(model)
    target = chain.fk(np.array([0.5, -0.8, 1.0, 0.3, -0.6, 0.2]))[:3, 3]
    first = solver.solve(target)
    solver.solve(chain.fk(np.array([-1.5, 0.4, 0.2, -1.0, 1.2, 2.0]))[:3, 3])
    again = solver.solve(target)
    np.testing.assert_array_equal(first.q, again.q)


def test_5_and_6_rotations_refuse_bad_angles_and_non_rotations():
    for bad in (math.nan, math.inf, 1j, "0.3", None):
        with pytest.raises(ArmbookError, match="theta"):
            so3.rot_x(bad)
    with pytest.raises(InputValueError, match="rotation"):
        so3.so3_log(2 * np.eye(3))
    with pytest.raises(InputValueError, match="rotation"):
        so3.rotation_difference(2 * np.eye(3), np.eye(3))


def test_7_self_motion_refuses_a_scalar_hold_no_iterations_and_endless_paths():
    motion = SelfMotion(load_model("planar_3link"), "tip", plane="xz")
    q = np.array([0.4, -0.6, 0.3])
    with pytest.raises(InputValueError, match="p_hold"):
        motion.correct(q, 0.5)
    for bad in (0, -1):
        with pytest.raises(InputValueError, match="iterations"):
            motion.correct(q, motion.tip(q), iterations=bad)
    started = time.perf_counter()
    for kwargs in ({"h": 1e-300}, {"s_max": 1e300}):
        with pytest.raises(InputValueError, match="at most"):
            motion.path(q, [1.0, 0.0, 0.0], **kwargs)
    assert time.perf_counter() - started < 1.0


def test_8_an_id_of_minus_one_is_refused(arm6):
    model = arm6[0]
    for call in (anatomy.joint_kind, anatomy.geom_kind, anatomy.joint_text):
        with pytest.raises(InputValueError, match="out of range"):
            call(model, -1)


def test_9_tolerances_must_be_positive_and_finite(arm6):
    model, data, _ = arm6
    planar, planar_data = load("planar_3link")
    calls = [lambda t: anatomy.end_effector_dof(model, data, "end_effector", tol=t),
             lambda t: jacobian.task_rows(np.zeros((3, 3)), "xz", tol=t),
             lambda t: jacobian.motion_plane(planar, planar_data, tol=t),
             lambda t: landing_study(model, n=2, match_tol=t)]
    for call in calls:
        for bad in (math.nan, math.inf, -1.0, 0.0):
            with pytest.raises(InputValueError, match="tol"):
                call(bad)


def test_10_a_start_outside_the_limits_is_never_clipped_silently(arm6):
    model, _, chain = arm6
    data = mujoco.MjData(model)
    data.qpos[1] = 3.0  # j2's limit is 1.169 rad
    with pytest.raises(JointRangeError, match="data"):
        ik.solve_ik(model, data, chain.fk(np.zeros(6))[:3, 3])
    with pytest.raises(TypeError):
        chain.fk(np.zeros(6), clip=True)  # the option that threw the clipped names away is gone


def test_11_set_q_checks_its_model(arm6):
    _, data, chain = arm6
    for bad in (None, "abc", data):
        with pytest.raises(ArmbookError, match="model"):
            joints.set_q(bad, data, list(chain.joints), np.zeros(6))


def test_12_a_plain_install_outside_the_repository_loads_every_model(tmp_path, repo):
    target = tmp_path / "site"
    subprocess.run([sys.executable, "-m", "pip", "install", "--quiet", "--no-build-isolation", "--no-deps",
                    "--target", str(target), str(repo)], check=True, timeout=300, capture_output=True)
    assert (target / "armbook" / "models" / "arm6.xml").is_file()
    code = ("import armbook.models as m, pathlib; names = m.available_models(); [m.load(n) for n in names]; "
            "print(names, pathlib.Path(m.MODELS_DIR).is_relative_to(pathlib.Path(m.__file__).parent))")
    out = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, check=True, timeout=120, capture_output=True,
                         text=True, env={"PYTHONPATH": str(target), "MUJOCO_GL": "disable", "PATH": "/usr/bin:/bin"})
    assert out.stdout.strip() == "['arm6', 'planar_2link', 'planar_3link'] True"
    # the Chinese edition's catalogs ship too: feedback is Chinese outside the repository
    code = "from armbook.language import in_language, tr\nwith in_language('zh'): print(tr('right: {text}', text='x'))"
    out = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, check=True, timeout=120, capture_output=True,
                         text=True, env={"PYTHONPATH": str(target), "MUJOCO_GL": "disable", "PATH": "/usr/bin:/bin",
                                         "HOME": str(tmp_path)})
    assert out.stdout.strip() == "正确：x"


def test_13_the_smaller_defects(arm6):
    model, _, chain = arm6
    with pytest.raises(TypeError):
        fk_2link([0.1, 0.2])  # no default lengths: the book's two 2-link arms differ
    target = chain.fk(np.zeros(6))[:3, 3]
    ik.solve_ik(model, None, target, q0=np.zeros(6))
    assert ik._solver(model, "end_effector", None) is ik._solver(model, "end_effector", None)  # no new MjData per call
    for call in (lambda: singularity.dls_step(np.eye(3), [0.0, 0.0, 0.1], 1e300),
                 lambda: ik.solve_ik(model, None, target, q0=np.zeros(6), lam=1e300)):
        with pytest.raises(InputValueError, match="lam"):
            call()
    assert not hasattr(singularity, "dls_step_unchecked")
    with pytest.raises(InputValueError, match="same length"):
        first_crossing([1.0, 2.0], [1.0, 2.0, 3.0], 1.5)
    with pytest.raises(InputValueError, match="q_lower"):
        workspace.raster_2link(10, q_lower=(math.nan, 0.0))
    for bad in (0, -1, 1.5):
        with pytest.raises(InputValueError, match="turns"):
            workspace.raster_2link(10, turns=bad)
    space = SphericalWristIK(model).space
    with pytest.raises(InputValueError, match="finite"):
        space.within([math.nan] * 6)
    with pytest.raises(InputValueError, match="M"):
        SphericalWristIK.wrist_solutions(2 * np.eye(3))
