"""Where the arm stands: its base frame T_world_base, moved at run time, and marker sites.

:func:`root_body` finds the arm's root body (the child of the world on the path to the tool
site), :class:`MovableBase` places it anywhere without recompiling the model, and
:func:`load_with_sites` adds marker sites whose poses MuJoCo then computes itself.
Positions in m.
"""

from __future__ import annotations

from collections.abc import Mapping

import mujoco
import numpy as np

from armbook._checks import finite_vector
from armbook.errors import InputValueError, UnknownNameError
from armbook.frames import check_transform, make_transform
from armbook.models import check_data, check_model, model_path, names, site_id
from armbook.so3 import mat_to_quat, normalize_quat, quat_to_mat


def root_body(model: mujoco.MjModel, site: str = "end_effector") -> int:
    """Id of the arm's root body: on the path from the world to ``site``, the body whose parent is the world."""
    check_model(model)
    b = int(model.site_bodyid[site_id(model, site)])
    if b == 0:
        raise InputValueError(f"site {site!r} is fixed to the world itself; it belongs to no arm")
    while int(model.body_parentid[b]) != 0:
        b = int(model.body_parentid[b])
    return b


class MovableBase:
    """Put the arm's root body at any pose T_world_base at run time.

    In the MJCF file the root body (``base`` in arm6) is welded to the world at a fixed
    offset: ``model.body_pos``/``model.body_quat`` of that body, relative to its parent, the
    world. Writing those two fields and running ``mj_kinematics`` carries the whole arm
    along rigidly; nothing is recompiled, and the joint values q are untouched. The base
    frame is the root body's frame, so after :meth:`place` (and ``mj_kinematics``) MuJoCo's
    ``data.xpos``/``data.xmat`` of that body equal :attr:`T_world_base`.

    If the root body carries joints itself (the planar models' first link does), the base
    frame is the *mounting* frame: where that body sits with its own joints at zero. A root
    body on a free joint is rejected, since MuJoCo then takes its pose from ``qpos``.

    The model is changed in place: use a model of your own, and :meth:`reset` to put the
    base back where the file has it.
    """

    def __init__(self, model: mujoco.MjModel, site: str = "end_effector") -> None:
        self.model = model
        self.body = root_body(model, site)
        self.name = names(model, "body")[self.body]
        first, count = int(model.body_jntadr[self.body]), int(model.body_jntnum[self.body])
        if any(int(model.jnt_type[j]) == int(mujoco.mjtJoint.mjJNT_FREE) for j in range(first, first + count)):
            raise InputValueError(f"the root body {self.name!r} has a free joint: its pose is in qpos, "
                             "so move it there instead of through body_pos/body_quat")
        self.T_home = self.T_world_base

    @property
    def T_world_base(self) -> np.ndarray:
        """The base pose the model holds now (4x4, m), read from body_pos/body_quat."""
        quat = normalize_quat(self.model.body_quat[self.body])
        return make_transform(quat_to_mat(quat), self.model.body_pos[self.body])

    def place(self, T_world_base, data: mujoco.MjData | None = None) -> None:
        """Move the base to ``T_world_base``; with ``data``, also recompute its kinematics."""
        T = check_transform(T_world_base, "T_world_base")
        if data is not None:
            check_data(self.model, data)
        self.model.body_pos[self.body] = T[:3, 3]
        self.model.body_quat[self.body] = mat_to_quat(T[:3, :3])
        if data is not None:
            mujoco.mj_kinematics(self.model, data)

    def reset(self, data: mujoco.MjData | None = None) -> None:
        """Put the base back at the pose the MJCF file gives it."""
        self.place(self.T_home, data)


def load_with_sites(name: str, sites: Mapping[str, tuple[str, object]]) -> tuple[mujoco.MjModel, mujoco.MjData]:
    """Load ``models/<name>.xml`` with extra marker sites, so that MuJoCo itself computes their poses.

    ``sites`` maps a new site name to (body name, position in that body's frame, m). The
    sites are added through ``mujoco.MjSpec`` at load time (the file is not changed), in the
    hidden site group 5 so that they are not drawn. Returns (model, data) after mj_forward.
    """
    spec = mujoco.MjSpec.from_file(str(model_path(name)))
    for site_name, (body_name, pos) in sites.items():
        body = spec.body(body_name) if isinstance(body_name, str) else None
        if body is None:
            raise UnknownNameError(f"the model has no body named {body_name!r}; its bodies are: "
                                   f"{', '.join(b.name for b in spec.bodies if b.name)}")
        if not isinstance(site_name, str) or not site_name or spec.site(site_name) is not None:
            raise InputValueError(f"site name {site_name!r} must be a new, non-empty name")
        body.add_site(name=site_name, pos=finite_vector(f"position of site {site_name!r}", pos, 3), group=5)
    model = spec.compile()
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    return model, data
