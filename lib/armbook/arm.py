"""The arm's state: the one place where joint values q enter MuJoCo.

An :class:`ArmState` is a model, an ``MjData`` and the chain of joints from the world to a
site (the tool), in the spirit of mink's ``Configuration``:

    arm = ArmState.load("arm6")          # the chain j1..j6 to the site "end_effector"
    arm.update(q)                        # check q, write qpos, mj_kinematics + mj_comPos
    arm.site_transform()                 # T_world_site (4x4, m)
    J_pos, J_rot = arm.site_jacobian()   # (3, n) each, one column per joint of the chain

``update`` checks q (length, NaN, range) and then makes the two MuJoCo calls after which the
poses (``mj_kinematics``) and the Jacobians (``mj_comPos``) are valid, so nothing can read a
stale pose. The joints' limits and addresses are arrays here, read once from the model. Named
poses come from the model's ``<keyframe>`` (:meth:`keyframe_q`). Units: rad for hinges, m for
slides and positions.
"""

from __future__ import annotations

import mujoco
import numpy as np

from armbook._checks import finite_vector
from armbook.errors import InputValueError
from armbook.frames import Pose, make_transform
from armbook.jacobian import jac_site_columns
from armbook.joints import Joint, check_q, joint_limits, path_joints, scalar_joints
from armbook.models import check_data, check_model, load_model, name_to_id, site_id

#: The tool site of every arm in models/.
TOOL_SITE = "end_effector"


class ArmState:
    """A model, its data, and the chain of joints that moves ``site``.

    ``joints``: names of the joints that make the chain, default every hinge and slide on the
    path from the world to ``site``. ``site=None``: no tool site (a slider panel's joints,
    say); then ``joints`` defaults to every hinge and slide of the model, and the site methods
    need a site name. ``data``: the ``MjData`` to work in, default a new one of this object's
    own (so that a solver never disturbs the caller's state).
    """

    def __init__(self, model: mujoco.MjModel, site: str | None = TOOL_SITE, joints: list[str] | None = None,
                 data: mujoco.MjData | None = None) -> None:
        self.model = check_model(model)
        self.site = site
        self.site_id = None if site is None else site_id(model, site)
        if joints is not None:
            self.joints: list[Joint] = scalar_joints(model, joints)
        else:
            self.joints = scalar_joints(model) if site is None else path_joints(model, site)
        if not self.joints:
            raise InputValueError(f"no joint moves site {site!r}: it has no hinge or slide on its path from the world")
        self.data = mujoco.MjData(model) if data is None else check_data(model, data)
        self.names = tuple(j.name for j in self.joints)
        self.lower, self.upper = joint_limits(self.joints)
        self.limited = np.array([j.limited for j in self.joints])
        self.qpos_adr = np.array([j.qpos_adr for j in self.joints])
        self.dof_adr = np.array([j.dof_adr for j in self.joints])
        self.joint_ids = np.array([name_to_id(model, "joint", j.name) for j in self.joints])
        #: Where the chain's values sit in qpos: a slice when the addresses are consecutive (a faster write).
        self._qpos_index = (slice(int(self.qpos_adr[0]), int(self.qpos_adr[-1]) + 1)
                            if np.all(np.diff(self.qpos_adr) == 1) else self.qpos_adr)
        #: A solver's scratch, kept across solves: mj_jacSite writes [J_pos; J_rot] of every dof here.
        self.jac_all = np.zeros((6, model.nv))

    @classmethod
    def load(cls, model_name: str, site: str = TOOL_SITE, joints: list[str] | None = None,
             keyframe: str | None = None) -> "ArmState":
        """The arm of ``models/<model_name>.xml``, at the named keyframe if one is given (else qpos0)."""
        arm = cls(load_model(model_name), site, joints)
        if keyframe is None:
            arm.update(arm.q)
        else:
            arm.go_to_keyframe(keyframe)
        return arm

    def with_data(self, data: mujoco.MjData) -> "ArmState":
        """The same chain working in another ``MjData`` of the same model (e.g. a view's)."""
        other = object.__new__(ArmState)
        other.__dict__.update(self.__dict__)
        other.data = check_data(self.model, data)
        return other

    @property
    def n(self) -> int:
        """Number of joints in the chain."""
        return len(self.joints)

    @property
    def q(self) -> np.ndarray:
        """The chain's joint values as ``data.qpos`` holds them now (a copy)."""
        return self.data.qpos[self.qpos_adr].copy()

    # --- where q enters MuJoCo -------------------------------------------------------------

    def update(self, q, *, clip: bool = False) -> list[str]:
        """Check q (see :func:`armbook.joints.check_q`), write it into qpos, recompute poses and Jacobians.

        Returns the names of the joints that ``clip=True`` moved onto a limit (empty otherwise).
        """
        q, clipped = check_q(self.joints, q, clip=clip)
        self.update_unchecked(q)
        return clipped

    def update_unchecked(self, q: np.ndarray) -> None:
        """:meth:`update` for a solver's inner loop, whose q is already a valid float array of length n."""
        self.data.qpos[self._qpos_index] = q
        mujoco.mj_kinematics(self.model, self.data)
        mujoco.mj_comPos(self.model, self.data)

    def keyframe_q(self, name: str) -> np.ndarray:
        """The chain's joint values in the model's keyframe ``name`` (rad / m)."""
        key = name_to_id(self.model, "keyframe", name)
        return self.model.key_qpos[key][self.qpos_adr].copy()

    def go_to_keyframe(self, name: str) -> None:
        """Put the whole model (every joint, also the fingers and the block) at keyframe ``name``."""
        key = name_to_id(self.model, "keyframe", name)
        mujoco.mj_resetDataKeyframe(self.model, self.data, key)
        self.update(self.q)

    def set_free_joint(self, name: str, p_world, quat) -> None:
        """Put the body of free joint ``name`` (the block) at ``p_world`` (m) with orientation ``quat``
        (unit, w x y z), zero its velocity, and recompute the poses."""
        joint = name_to_id(self.model, "joint", name)
        if self.model.jnt_type[joint] != mujoco.mjtJoint.mjJNT_FREE:
            raise InputValueError(f"joint {name!r} is not a free joint")
        p_world = finite_vector("p_world", p_world, 3)
        quat = finite_vector("quat", quat, 4)
        if np.abs(quat).max() > 2.0 or abs(float(np.sqrt(quat @ quat)) - 1.0) > 1e-9:
            raise InputValueError(f"quat must be a unit quaternion (w, x, y, z), got {quat}")
        adr, dof = self.model.jnt_qposadr[joint], self.model.jnt_dofadr[joint]
        self.data.qpos[adr:adr + 7] = np.concatenate([p_world, quat])
        self.data.qvel[dof:dof + 6] = 0.0
        self.recompute()

    def recompute(self) -> None:
        """Poses and Jacobians for ``data.qpos`` as it is now (after ``mj_step``, whose poses are
        those from the start of the step)."""
        mujoco.mj_kinematics(self.model, self.data)
        mujoco.mj_comPos(self.model, self.data)

    def load_qpos(self, qpos) -> None:
        """Write a whole recorded qpos (every joint of the model: arm, fingers, block) and recompute
        the poses, e.g. to show one frame of a simulation again."""
        qpos = finite_vector("qpos", qpos, self.model.nq, "the model's qpos entries")
        self.data.qpos[:] = qpos
        self.recompute()

    # --- what MuJoCo computed (valid after update) ---------------------------------------------

    def _site(self, site: str | None) -> int:
        if site is None and self.site_id is None:
            raise InputValueError("this ArmState has no tool site: name the site")
        return self.site_id if site is None else site_id(self.model, site)

    def site_position(self, site: str | None = None) -> np.ndarray:
        """p_world of ``site`` (default the chain's site), m."""
        return self.data.site_xpos[self._site(site)].copy()

    def site_rotation(self, site: str | None = None) -> np.ndarray:
        """R_world_site (3x3) of ``site``."""
        return self.data.site_xmat[self._site(site)].reshape(3, 3).copy()

    def site_pose(self, site: str | None = None) -> Pose:
        """The site's world pose as a :class:`armbook.frames.Pose`."""
        return Pose(self.site_position(site), self.site_rotation(site))

    def site_transform(self, site: str | None = None) -> np.ndarray:
        """T_world_site (4x4, m)."""
        return make_transform(self.site_rotation(site), self.site_position(site))

    def site_jacobian(self, site: str | None = None) -> tuple[np.ndarray, np.ndarray]:
        """(J_pos, J_rot) of ``site``, (3, n) each, one column per joint of the chain (m/rad, rad/rad)."""
        return jac_site_columns(self.model, self.data, self._site(site), self.dof_adr)

    def twist_jacobian(self, site: str | None = None) -> np.ndarray:
        """[J_pos; J_rot] of ``site`` as one (6, n) matrix: mj_jacSite writes both halves of one buffer."""
        J = np.zeros((6, self.model.nv))
        mujoco.mj_jacSite(self.model, self.data, J[:3], J[3:], self._site(site))
        return J[:, self.dof_adr]

    def jacobian_into(self, out: np.ndarray) -> np.ndarray:
        """The chain's site Jacobian written into ``out`` without allocating, for a solver's inner loop:
        (3, n) gives J_pos, (6, n) gives [J_pos; J_rot] (the values of :meth:`site_jacobian` /
        :meth:`twist_jacobian`). mj_jacSite writes into :attr:`jac_all`, kept by this object."""
        rows = self.jac_all if out.shape[0] == 6 else self.jac_all[:3]
        mujoco.mj_jacSite(self.model, self.data, rows[:3], rows[3:] if out.shape[0] == 6 else None, self.site_id)
        np.take(rows, self.dof_adr, axis=1, out=out)
        return out

    def joint_anchors(self) -> np.ndarray:
        """World positions (n, 3) of the points the chain's joint axes pass through (m)."""
        return self.data.xanchor[self.joint_ids].copy()

    def joint_axes(self) -> np.ndarray:
        """World directions (n, 3) of the chain's joint axes (unit vectors)."""
        return self.data.xaxis[self.joint_ids].copy()
