"""Adapters that run the peer IK libraries on armbook's 6-axis arm, for benchmarks/compare.py.

Each adapter is built once for one MuJoCo model and one site and then solves many targets
through one method, ``solve(T_world_target, mode) -> Answer``, with ``mode`` "position"
(only ``T[:3, 3]`` matters) or "pose" (position and orientation). Every adapter starts every
solve from the same joint vector ``q0`` and stops at the same iteration cap where the library
has one; :attr:`settings` is a sentence for the results table's footnotes.

The peers, all optional (``pip install -e ".[bench]"``):

* ikpy: an :class:`ikpy.chain.Chain` built from the *compiled MuJoCo model* (body offsets,
  body rotations, joint axes and ranges, the site offset) with ikpy's URDF-free link API, and
  checked against ``mj_kinematics`` when it is built. ikpy minimises the residual with SciPy's
  bounded least squares (joint limits as bounds) and returns no success flag.
* dm_control: ``dm_control.utils.inverse_kinematics.qpos_from_site_pose`` on a
  ``dm_control.mujoco.Physics`` loaded from the same XML file. It takes no joint limits.
* mink: a :class:`mink.Configuration`, a :class:`mink.FrameTask` on the site, a
  :class:`mink.ConfigurationLimit`, and ``mink.solve_ik`` (QP solver daqp) iterated with a
  fixed ``dt`` until the task error is below the tolerances or the iteration cap.

Nothing here judges success: compare.py recomputes every answer's site pose with MuJoCo and
checks the joint limits itself.
"""

from __future__ import annotations

import importlib.metadata
import importlib.util
import logging
import math
from dataclasses import dataclass

import armbook  # noqa: F401  (chooses MUJOCO_GL before mujoco is imported)
import mujoco
import numpy as np

from armbook.fk import KinematicChain

#: The peers compare.py knows, in table order, with the import name that says "installed".
PEERS = {"ikpy": "ikpy", "dm_control": "dm_control", "mink": "mink"}
#: Distribution names whose versions the results table lists.
VERSIONED = ("mujoco", "numpy", "scipy", "armbook", "ikpy", "dm_control", "mink", "qpsolvers", "daqp")


def installed(peer: str) -> bool:
    """Is the peer library importable here (without importing it)?"""
    return importlib.util.find_spec(PEERS[peer]) is not None


def version(dist: str) -> str:
    """The installed version of a distribution, or "not installed"."""
    for name in (dist, dist.replace("_", "-")):
        try:
            return importlib.metadata.version(name)
        except importlib.metadata.PackageNotFoundError:
            continue
    return "not installed"


@dataclass
class Answer:
    """What a solver returned: the arm's joint values (rad, in the model's joint order), whether
    the solver *says* it succeeded (None: it has no such flag), and its iteration count."""

    q: np.ndarray
    claimed: bool | None
    iterations: int | None = None


def quat_of(R: np.ndarray) -> np.ndarray:
    """Unit quaternion (w, x, y, z) of a rotation matrix (MuJoCo's convention)."""
    quat = np.empty(4)
    mujoco.mju_mat2Quat(quat, np.ascontiguousarray(R, dtype=float).ravel())
    return quat


# --- ikpy -------------------------------------------------------------------------------------


def rpy_of(R: np.ndarray) -> np.ndarray:
    """(roll, pitch, yaw) with R = Rz(yaw) Ry(pitch) Rx(roll), the URDF convention ikpy uses (rad)."""
    pitch = math.asin(max(-1.0, min(1.0, -R[2, 0])))
    if abs(R[2, 0]) > 1 - 1e-12:  # gimbal lock: put everything into yaw
        return np.array([0.0, pitch, math.atan2(-R[0, 1], R[1, 1])])
    return np.array([math.atan2(R[2, 1], R[2, 2]), pitch, math.atan2(R[1, 0], R[0, 0])])


def ikpy_chain_from_model(model: mujoco.MjModel, site: str):
    """An ikpy Chain with the geometry of the MuJoCo chain from the world to ``site``.

    One ikpy link per MuJoCo body on the path (fixed for a body without a joint, revolute or
    prismatic for one with a hinge or slide; joint anchors must sit at the body origin), then a
    fixed link for the site offset. Returns (chain, index of each active link in the chain).
    """
    from ikpy.chain import Chain
    from ikpy.link import OriginLink, URDFLink

    kc = KinematicChain.from_model(model, site)
    links, active = [OriginLink()], [False]
    bounds = iter(zip(kc.lower, kc.upper))
    for link in kc.links:
        common = dict(name=link.body, origin_translation=link.p_parent_body.copy(),
                      origin_orientation=rpy_of(link.R_parent_body))
        if link.joint is None:
            links.append(URDFLink(**common, joint_type="fixed"))
            active.append(False)
            continue
        if np.any(np.abs(link.anchor) > 1e-12) or abs(link.q_ref) > 1e-12:
            raise ValueError(f"joint {link.joint}: ikpy links need the joint at the body origin and qpos0 = 0")
        lo, hi = next(bounds)
        if link.kind == "hinge":
            links.append(URDFLink(**common, rotation=link.axis.copy(), bounds=(lo, hi), joint_type="revolute"))
        else:
            links.append(URDFLink(**common, translation=link.axis.copy(), bounds=(lo, hi), joint_type="prismatic"))
        active.append(True)
    links.append(URDFLink(name=site, origin_translation=kc.p_body_site.copy(),
                          origin_orientation=rpy_of(kc.R_body_site), joint_type="fixed"))
    active.append(False)
    chain = Chain(links, active_links_mask=active, name=f"{site} (from MuJoCo)")
    return chain, np.flatnonzero(active)


class IkpyPeer:
    """ikpy's ``inverse_kinematics_frame`` on a chain read from the MuJoCo model."""

    name = "ikpy"

    def __init__(self, model: mujoco.MjModel, site: str, q0: np.ndarray, max_iter: int) -> None:
        self.chain, self.active = ikpy_chain_from_model(model, site)
        self.full0 = np.zeros(len(self.chain.links))
        self.full0[self.active] = q0
        self.max_iter = max_iter
        self.settings = (f"ikpy {version('ikpy')}: `Chain.inverse_kinematics_frame` (SciPy `least_squares`, "
                         f"method trf, joint ranges as bounds, finite-difference Jacobian), start q0, "
                         f"`optimizer_budget={max_iter}` (SciPy's `max_nfev`: function evaluations, the "
                         "Jacobian's not counted), `tol` left at SciPy's default (ftol = xtol = 1e-8: ikpy "
                         "has no absolute position or angle tolerance); pose mode `orientation_mode=\"all\"` "
                         "(residual: position error and the 9 rotation-matrix entries). ikpy returns no "
                         "success flag.")
        self._check_geometry(model, site)

    def _check_geometry(self, model: mujoco.MjModel, site: str) -> None:
        """The chain's FK must equal MuJoCo's at a few seeded configurations (1e-9 m, 1e-9)."""
        kc = KinematicChain.from_model(model, site)
        data = mujoco.MjData(model)
        adr = [j.qpos_adr for j in kc.joints]
        sid = model.site(site).id
        for q in kc.sample_q(5, np.random.default_rng(123)):
            data.qpos[adr] = q
            mujoco.mj_kinematics(model, data)
            T = self.fk(q)
            if (np.abs(T[:3, 3] - data.site_xpos[sid]).max() > 1e-9
                    or np.abs(T[:3, :3] - data.site_xmat[sid].reshape(3, 3)).max() > 1e-9):
                raise RuntimeError("the ikpy chain built from the MuJoCo model disagrees with mj_kinematics")

    def fk(self, q: np.ndarray) -> np.ndarray:
        """T_world_site (4x4) by ikpy's forward_kinematics for the arm's joint values q."""
        full = self.full0.copy()
        full[self.active] = q
        return self.chain.forward_kinematics(full)

    def solve(self, T: np.ndarray, mode: str) -> Answer:
        orientation = "all" if mode == "pose" else None
        target = T if mode == "pose" else _position_only(T)
        full = self.chain.inverse_kinematics_frame(target, initial_position=self.full0, orientation_mode=orientation,
                                                   optimizer_budget=self.max_iter)
        return Answer(np.asarray(full, dtype=float)[self.active], None)


def _position_only(T: np.ndarray) -> np.ndarray:
    out = np.eye(4)
    out[:3, 3] = T[:3, 3]
    return out


# --- dm_control -------------------------------------------------------------------------------


class DmControlPeer:
    """dm_control's ``qpos_from_site_pose`` on a Physics loaded from the same XML file."""

    name = "dm_control"

    def __init__(self, xml_path: str, site: str, joint_names: list[str], q0: np.ndarray, tol: float,
                 tol_rot: float, max_iter: int) -> None:
        from absl import logging as absl_logging
        from dm_control import mujoco as dm_mujoco
        from dm_control.utils import inverse_kinematics

        absl_logging.set_verbosity(absl_logging.ERROR)  # it warns on every failed solve
        self._ik = inverse_kinematics.qpos_from_site_pose
        self.physics = dm_mujoco.Physics.from_xml_path(xml_path)
        self.site, self.joint_names = site, list(joint_names)
        self.adr = np.array([self.physics.model.jnt_qposadr[self.physics.model.name2id(j, "joint")] for j in joint_names])
        self.qpos0 = self.physics.model.qpos0.copy()
        self.qpos0[self.adr] = q0
        self.tol, self.max_iter = tol, max_iter
        #: dm_control stops on err_norm = |e_pos| + rot_weight |e_rot| < tol; with rot_weight =
        #: tol / tol_rot that implies |e_pos| < tol and |e_rot| < tol_rot (rot_weight only enters
        #: the stopping and progress tests, not the step).
        self.rot_weight = tol / tol_rot
        self.settings = (f"dm_control {version('dm_control')}: `qpos_from_site_pose(physics, \"{site}\", target_pos, "
                         f"target_quat (pose mode only), joint_names=j1..j6, tol={tol:g}, "
                         f"rot_weight={self.rot_weight:g}, max_steps={max_iter}, inplace=True)`, other settings "
                         "at their defaults (regularisation 3e-2 while err_norm > 0.1, max_update_norm 2, "
                         "progress_thresh 20); qpos reset to q0 before each solve. err_norm < tol with this "
                         "rot_weight implies position error < tol and angle error < tol_rot. `qpos_from_site_pose` "
                         "takes no joint limits.")

    def solve(self, T: np.ndarray, mode: str) -> Answer:
        self.physics.data.qpos[:] = self.qpos0
        quat = quat_of(T[:3, :3]) if mode == "pose" else None
        result = self._ik(self.physics, self.site, target_pos=T[:3, 3], target_quat=quat, joint_names=self.joint_names,
                          tol=self.tol, rot_weight=self.rot_weight, max_steps=self.max_iter, inplace=True)
        return Answer(np.array(result.qpos[self.adr]), bool(result.success), int(result.steps))


# --- mink -------------------------------------------------------------------------------------


class MinkPeer:
    """mink: FrameTask + ConfigurationLimit, ``solve_ik`` with daqp, integrated until converged."""

    name = "mink"
    DT = 0.01
    DAMPING = 1e-3

    def __init__(self, model: mujoco.MjModel, site: str, joint_adr: np.ndarray, q0: np.ndarray, tol: float,
                 tol_rot: float, max_iter: int) -> None:
        import mink

        logging.getLogger("mink").setLevel(logging.ERROR)
        self.mink = mink
        self.configuration = mink.Configuration(model)
        self.limits = [mink.ConfigurationLimit(model)]
        self.tasks = {
            "position": mink.FrameTask(site, "site", position_cost=1.0, orientation_cost=0.0),
            "pose": mink.FrameTask(site, "site", position_cost=1.0, orientation_cost=1.0),
        }
        self.adr = np.asarray(joint_adr)
        self.qpos0 = model.qpos0.copy()
        self.qpos0[self.adr] = q0
        self.tol, self.tol_rot, self.max_iter = tol, tol_rot, max_iter
        self.settings = (f"mink {version('mink')} with qpsolvers {version('qpsolvers')} / daqp {version('daqp')}: "
                         f"`Configuration(model)` set to q0, `FrameTask(\"{site}\", \"site\", position_cost=1, "
                         "orientation_cost=1 (pose) or 0 (position))`, `ConfigurationLimit(model)` (gain 0.95), "
                         f"then up to {max_iter} times `v = solve_ik(configuration, [task], dt={self.DT}, "
                         f"solver=\"daqp\", damping={self.DAMPING:g}, limits=...)` and "
                         "`configuration.integrate_inplace(v, dt)`, stopping when the task error (the body twist "
                         f"of the SE(3) difference) has |translation| < {tol:g} (and |rotation| < {tol_rot:g} in "
                         "pose mode); `NoSolutionFound` counts as a failure.")

    def solve(self, T: np.ndarray, mode: str) -> Answer:
        mink, conf = self.mink, self.configuration
        task = self.tasks[mode]
        conf.update(self.qpos0)
        task.set_target(mink.SE3.from_matrix(T))
        pose = mode == "pose"
        claimed, k = False, 0
        for k in range(self.max_iter + 1):
            err = task.compute_error(conf)
            if np.linalg.norm(err[:3]) < self.tol and (not pose or np.linalg.norm(err[3:]) < self.tol_rot):
                claimed = True
                break
            if k == self.max_iter:
                break
            try:
                v = mink.solve_ik(conf, [task], self.DT, "daqp", damping=self.DAMPING, limits=self.limits)
            except mink.NoSolutionFound:
                break
            conf.integrate_inplace(v, self.DT)
        return Answer(conf.q[self.adr].copy(), claimed, k)
