"""armbook.physics: the grasp settings, a run that only mj_step moves, the recording, and the
ArmState methods the run uses (set_free_joint, load_qpos)."""

from __future__ import annotations

import math

import mujoco
import numpy as np
import pytest
from test_pick_place import random_task

from armbook import physics
from armbook.arm import ArmState
from armbook.errors import ArmbookError
from armbook.models import load_model, name_to_id
from armbook.motion_plan import PickPlacePlanner
from armbook.physics import GRASP_SETTINGS, RECORD_RATE, SETTLE_AFTER, Simulation, apply_grasp_settings, hold_interval


@pytest.fixture(scope="module")
def arm():
    return ArmState.load("arm6", keyframe="home")


@pytest.fixture(scope="module")
def plan(arm):
    plan = PickPlacePlanner(arm).plan(random_task(3), arm.q)
    assert plan.ok, plan.message
    return plan


@pytest.fixture(scope="module")
def run(plan, arm):
    """One run, with every mj_step watched: the block's qpos must be where the last step left it."""
    sim = Simulation.load()
    block = sim.model.joint("block_free")
    adr = slice(block.qposadr[0], block.qposadr[0] + 7)
    real_step = mujoco.mj_step
    watch = {"steps": 0, "after": None, "by_hand": []}

    def watched_step(model, data, *args):
        if model is sim.model and data is sim.data:
            if watch["after"] is not None and not np.array_equal(data.qpos[adr], watch["after"]):
                watch["by_hand"].append((data.time, data.qpos[adr].copy(), watch["after"]))
            real_step(model, data, *args)
            watch["steps"] += 1
            watch["after"] = data.qpos[adr].copy()
        else:
            real_step(model, data, *args)

    mp = pytest.MonkeyPatch()
    mp.setattr(physics.mujoco, "mj_step", watched_step)
    try:
        result = sim.run(plan, arm.q)
    finally:
        mp.undo()
    return sim, result, watch


def test_apply_grasp_settings_sets_what_it_says():
    model, fresh = load_model("arm6"), load_model("arm6")
    returned = apply_grasp_settings(model)
    assert returned == GRASP_SETTINGS and returned is not GRASP_SETTINGS
    assert model.opt.cone == mujoco.mjtCone.mjCONE_ELLIPTIC and GRASP_SETTINGS["cone"] == "elliptic"
    assert model.opt.impratio == GRASP_SETTINGS["impratio"] == 10.0
    named = [name_to_id(model, "geom", g) for g in GRASP_SETTINGS["geoms"]]
    for g in named:
        np.testing.assert_array_equal(model.geom_solref[g], GRASP_SETTINGS["solref"])
    others = [g for g in range(model.ngeom) if g not in named]
    np.testing.assert_array_equal(model.geom_solref[others], fresh.geom_solref[others])  # nothing else changed
    np.testing.assert_array_equal(model.geom_friction, fresh.geom_friction)
    assert model.opt.timestep == fresh.opt.timestep == 0.002
    returned["impratio"] = 1.0
    assert GRASP_SETTINGS["impratio"] == 10.0  # the module's settings are not handed out to be changed


def test_a_simulation_has_the_grasp_settings():
    sim = Simulation.load()
    assert sim.model.opt.cone == mujoco.mjtCone.mjCONE_ELLIPTIC and sim.model.opt.impratio == 10.0
    assert sim.settings == GRASP_SETTINGS


@pytest.mark.parametrize("bad", [None, "arm6", mujoco.MjData(load_model("arm6"))])
def test_apply_grasp_settings_refuses_what_is_not_a_model(bad):
    with pytest.raises(ArmbookError, match="model"):
        apply_grasp_settings(bad)


def test_only_mj_step_moves_the_block(run, plan):
    sim, result, watch = run
    assert result.ok, result.message
    assert not watch["by_hand"], f"the block's qpos was written between steps at t = {watch['by_hand'][0][0]:.3f} s"
    dt = sim.model.opt.timestep
    assert watch["steps"] == round((plan.duration + SETTLE_AFTER) / dt)
    assert sim.data.time == pytest.approx(watch["steps"] * dt)


def test_the_recording_is_continuous(run, plan):
    sim, result, _ = run
    dt_frame = np.diff(result.t)
    np.testing.assert_allclose(dt_frame[:-1], 1.0 / RECORD_RATE, atol=1e-9)
    assert 0 < dt_frame[-1] <= 1.0 / RECORD_RATE + 1e-9
    block_step = np.linalg.norm(np.diff(result.p_block, axis=0), axis=1)
    tcp_step = np.linalg.norm(np.diff(result.p_tcp, axis=0), axis=1)
    assert block_step.max() <= 0.02, block_step.max()  # at most 2 cm per 20 ms frame: 1 m/s
    # while held, the block moves with the TCP: never more than the TCP moved plus the slip allowance
    held_from, held_to = hold_interval(plan)
    held = (result.t[1:] >= held_from) & (result.t[:-1] <= held_to)
    assert np.all(block_step[held] <= tcp_step[held] + physics.SLIP_LIMIT)
    # before the fingers start to close, nothing touches it: it stays where the task put it
    close = next(s for s in plan.segments if s.name == "close")
    before = result.t <= close.t[0]
    assert np.linalg.norm(result.p_block[before] - plan.task.block_centre, axis=1).max() < 1e-3
    # after the settling time it is at rest
    assert block_step[-5:].max() < 1e-4


def test_the_recorded_qpos_reproduces_the_recorded_poses(run, arm):
    """ArmState.load_qpos on each recorded qpos: MuJoCo's FK gives back the recorded TCP and block."""
    sim, result, _ = run
    state = ArmState(load_model("arm6"))
    block = state.model.body("block").id
    for k in range(0, len(result.t), 37):
        state.load_qpos(result.qpos[k])
        np.testing.assert_allclose(state.site_position(), result.p_tcp[k], atol=1e-9)
        np.testing.assert_allclose(state.data.xpos[block], result.p_block[k], atol=1e-9)


def test_set_free_joint_places_the_block(arm):
    state = ArmState(load_model("arm6"))
    state.data.qvel[:] = 1.0
    yaw = 0.7
    quat = [math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2)]
    state.set_free_joint("block_free", [-0.3, 0.2, 0.05], quat)
    body = state.model.body("block").id
    np.testing.assert_allclose(state.data.xpos[body], [-0.3, 0.2, 0.05], atol=1e-15)
    np.testing.assert_allclose(state.data.xquat[body], quat, atol=1e-15)
    R = state.data.xmat[body].reshape(3, 3)
    np.testing.assert_allclose(R[:, 0], [math.cos(yaw), math.sin(yaw), 0], atol=1e-12)
    dof = state.model.joint("block_free").dofadr[0]
    np.testing.assert_array_equal(state.data.qvel[dof:dof + 6], 0.0)
    np.testing.assert_array_equal(state.data.qvel[:dof], 1.0)  # the arm's velocities are left alone


SET_FREE_BAD = [
    ("j1", [0.0, 0.0, 0.02], [1.0, 0, 0, 0], "free joint"),  # a hinge, not a free joint
    ("finger_left", [0.0, 0.0, 0.02], [1.0, 0, 0, 0], "free joint"),
    ("no_such_joint", [0.0, 0.0, 0.02], [1.0, 0, 0, 0], "no_such_joint"),
    (3, [0.0, 0.0, 0.02], [1.0, 0, 0, 0], "name"),
    ("block_free", [0.0, 0.02], [1.0, 0, 0, 0], "p_world"),
    ("block_free", [0.0, math.nan, 0.02], [1.0, 0, 0, 0], "p_world"),
    ("block_free", "abc", [1.0, 0, 0, 0], "p_world"),
    ("block_free", [0.0, 0.0, 0.02], [1.0, 0, 0, 0.1], "quat"),  # not unit
    ("block_free", [0.0, 0.0, 0.02], [0.0, 0, 0, 0], "quat"),
    ("block_free", [0.0, 0.0, 0.02], [1.0, 0, 0], "quat"),
    ("block_free", [0.0, 0.0, 0.02], [math.nan, 0, 0, 0], "quat"),
]


@pytest.mark.parametrize("name, p, quat, word", SET_FREE_BAD)
def test_set_free_joint_refuses_bad_input(name, p, quat, word):
    state = ArmState(load_model("arm6"))
    before = state.data.qpos.copy()
    with pytest.raises(ArmbookError) as err:
        state.set_free_joint(name, p, quat)
    assert word in str(err.value), str(err.value)
    np.testing.assert_array_equal(state.data.qpos, before)  # nothing written


@pytest.mark.parametrize("qpos", [np.zeros(14), np.zeros(16), np.full(15, math.nan), "abc", np.zeros((3, 5)),
                                  np.zeros(15, dtype=complex)])
def test_load_qpos_refuses_bad_input(qpos):
    state = ArmState(load_model("arm6"))
    before = state.data.qpos.copy()
    with pytest.raises(ArmbookError) as err:
        state.load_qpos(qpos)
    assert "qpos" in str(err.value), str(err.value)
    np.testing.assert_array_equal(state.data.qpos, before)


def test_run_refuses_what_is_not_a_plan():
    with pytest.raises(ArmbookError, match="plan"):
        Simulation.load().run("a plan")


@pytest.mark.filterwarnings("error::RuntimeWarning")
def test_set_free_joint_refuses_a_huge_quaternion_without_a_numpy_warning():
    """The contract's rule: a clear error, not an overflow warning from inside numpy first."""
    state = ArmState(load_model("arm6"))
    with pytest.raises(ArmbookError, match="quat"):
        state.set_free_joint("block_free", [0.0, 0.0, 0.02], [1e200, 0.0, 0.0, 0.0])


def test_a_run_is_repeatable(plan, arm, run):
    """The same plan on the same Simulation again: reset really resets, the outcome is the same to the bit."""
    sim, first, _ = run
    again = sim.run(plan, arm.q)
    np.testing.assert_array_equal(again.p_block, first.p_block)
    np.testing.assert_array_equal(again.qpos, first.qpos)
    assert again.message == first.message
