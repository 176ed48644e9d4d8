"""Joints as the book uses them: what each one is, its range, and setting q safely.

A hinge's variable is an angle in radians (the sliders show degrees), a slide's is a
distance in metres. :func:`check_q` checks a joint vector: its length, NaN, and values
outside a joint's range, which it refuses or, only when the caller asks for it, clips and
names. :class:`armbook.arm.ArmState` is where the library writes a checked q into MuJoCo;
:func:`set_q` does the same for a notebook's own ``MjData``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import mujoco
import numpy as np

from armbook._checks import float_array, instance, whole_number
from armbook.errors import InputTypeError, InputValueError, JointRangeError
from armbook.models import check_data, check_id, check_model, joint_id, names, site_id

_TYPE_NAMES = {
    int(mujoco.mjtJoint.mjJNT_HINGE): "hinge",
    int(mujoco.mjtJoint.mjJNT_SLIDE): "slide",
    int(mujoco.mjtJoint.mjJNT_BALL): "ball",
    int(mujoco.mjtJoint.mjJNT_FREE): "free",
}


@dataclass(frozen=True)
class Joint:
    """One scalar joint (hinge or slide) of a model.

    ``lower``/``upper`` are in the joint's own unit (rad for a hinge, m for a slide);
    an unlimited hinge gets [-pi, pi] for display purposes, with ``limited=False``.
    """

    name: str
    kind: str  # "hinge" or "slide"
    qpos_adr: int
    dof_adr: int
    lower: float
    upper: float
    limited: bool

    @property
    def unit(self) -> str:
        """Unit of the joint variable in the model: "rad" or "m"."""
        return "rad" if self.kind == "hinge" else "m"



def scalar_joints(model: mujoco.MjModel, joint_names: list[str] | None = None) -> list[Joint]:
    """The hinge and slide joints of ``model`` (all of them, or those named, in that order).

    Free and ball joints are skipped when no names are given; naming one is an error, since
    it has no single scalar value to put on a slider.
    """
    check_model(model)
    if joint_names is None:
        scalar = (int(mujoco.mjtJoint.mjJNT_HINGE), int(mujoco.mjtJoint.mjJNT_SLIDE))
        ids = [i for i in range(model.njnt) if int(model.jnt_type[i]) in scalar]
    else:
        joint_names = names_list("joint_names", joint_names)
        repeated = sorted({n for n in joint_names if joint_names.count(n) > 1})
        if repeated:  # two values for one joint: the last would silently win
            raise InputValueError(f"joint_names names {', '.join(map(repr, repeated))} more than once; "
                             "each joint may appear once")
        ids = [joint_id(model, n) for n in joint_names]
    return [joint_by_id(model, i) for i in ids]


def joint_limits(joints: list[Joint]) -> tuple[np.ndarray, np.ndarray]:
    """(lower, upper): the joints' ranges as two arrays (rad / m)."""
    return np.array([j.lower for j in joints]), np.array([j.upper for j in joints])


def path_bodies(model: mujoco.MjModel, site: str) -> list[int]:
    """Ids of the bodies on the path from the world to ``site``'s body, base first (the world excluded)."""
    sid = site_id(model, site)
    body = int(model.site_bodyid[sid])
    path = []
    while body != 0:
        path.append(body)
        body = int(model.body_parentid[body])
    return path[::-1]


def path_joints(model: mujoco.MjModel, site: str) -> list[Joint]:
    """The hinge and slide joints on the path from the world to ``site``, base first: the arm's chain."""
    ids = [j for b in path_bodies(model, site)
           for j in range(int(model.body_jntadr[b]), int(model.body_jntadr[b]) + int(model.body_jntnum[b]))]
    return [joint_by_id(model, j) for j in ids]


def sample_q(joints: list[Joint], n: int, rng: np.random.Generator, *, limits: bool = True) -> np.ndarray:
    """``n`` joint vectors drawn uniformly within the joints' ranges, shape (n, len(joints)).

    With ``limits=False`` every hinge is drawn from [-π, π) instead (the arm without limits).
    """
    joints = check_joints(joints)
    n = whole_number("n", n)
    instance("rng", rng, np.random.Generator, " (np.random.default_rng(seed))")
    lower, upper = joint_limits(joints)
    if not limits:
        hinge = np.array([j.kind == "hinge" for j in joints])
        lower[hinge], upper[hinge] = -math.pi, math.pi
    return rng.uniform(lower, upper, size=(int(n), len(joints)))


def joint_by_id(model: mujoco.MjModel, i: int) -> Joint:
    """The :class:`Joint` with id ``i``; ValueError for a free or ball joint (no scalar value)."""
    i = check_id(model, "joint", i)
    kind = _TYPE_NAMES[int(model.jnt_type[i])]
    name = names(model, "joint")[i]
    if kind not in ("hinge", "slide"):
        raise InputValueError(f"joint {name!r} is a {kind} joint; only hinge and slide joints have one scalar value")
    limited = bool(model.jnt_limited[i])
    if limited:
        lower, upper = (float(v) for v in model.jnt_range[i])
    elif kind == "hinge":
        lower, upper = -math.pi, math.pi
    else:
        lower, upper = -1.0, 1.0
    return Joint(name, kind, int(model.jnt_qposadr[i]), int(model.jnt_dofadr[i]), lower, upper, limited)


def names_list(name: str, value) -> list[str]:
    """``value`` as a list of names, or InputTypeError unless it is a list (or tuple) of strings."""
    if isinstance(value, (str, bytes)) or not isinstance(value, (list, tuple)) or \
            not all(isinstance(v, str) for v in value):
        raise InputTypeError(f"{name} must be a list of names (strings), got {value!r}")
    return list(value)


def check_joints(joints, name: str = "joints") -> list[Joint]:
    """``joints`` as a list, or InputTypeError unless it is a sequence of :class:`Joint` (from scalar_joints)."""
    if isinstance(joints, (str, bytes)) or not hasattr(joints, "__iter__"):
        raise InputTypeError(f"{name} must be a list of Joint (from scalar_joints or path_joints), got {joints!r}")
    joints = list(joints)
    if not joints:
        raise InputValueError(f"{name} must hold at least one Joint, got an empty list")
    if not all(isinstance(j, Joint) for j in joints):
        raise InputTypeError(f"{name} must be a list of Joint (from scalar_joints or path_joints), "
                             f"got {[type(j).__name__ for j in joints][:3]}")
    return joints


def check_q(joints: list[Joint], q: np.ndarray | list[float], *, clip: bool = False,
            name: str = "q") -> tuple[np.ndarray, list[str]]:
    """Validate a joint vector against ``joints``; return (q, names of clipped joints).

    Raises ValueError for a wrong length or a non-finite entry, and JointRangeError for a
    value outside a limited joint's range unless ``clip=True``, in which case the value is
    moved to the nearest limit and the joint's name is reported in the returned list.
    ``name`` is the argument's name in the messages.
    """
    joints = check_joints(joints)
    q = float_array(name, q)
    if q.ndim != 1 or q.shape[0] != len(joints):
        raise InputValueError(f"{name}: expected {len(joints)} joint values ({', '.join(j.name for j in joints)}), "
                              f"got shape {q.shape}")
    bad = [j.name for j, v in zip(joints, q) if not np.isfinite(v)]
    if bad:
        raise InputValueError(f"{name}: joint values must be finite numbers; got NaN or inf for {', '.join(bad)}")
    lower, upper = joint_limits(joints)
    limited = np.array([j.limited for j in joints])
    outside = limited & ((q < lower) | (q > upper))
    if not outside.any():
        return q.copy(), []
    if not clip:
        details = "; ".join(
            f"{j.name} = {_fmt(j, v)} outside [{_fmt(j, j.lower)}, {_fmt(j, j.upper)}]"
            for j, v, o in zip(joints, q, outside) if o
        )
        raise JointRangeError(f"{name}: joint value out of range: {details} (pass clip=True to clip to the limits)")
    clipped = [j.name for j, o in zip(joints, outside) if o]
    return np.where(outside, np.clip(q, lower, upper), q), clipped


def set_q(model: mujoco.MjModel, data: mujoco.MjData, joints: list[Joint], q, *, clip: bool = False) -> list[str]:
    """Write the joint vector ``q`` into ``data.qpos`` (after :func:`check_q`) and return the clipped names.

    Only qpos changes; call ``mujoco.mj_kinematics`` (or ``mj_forward``) before reading positions.
    """
    check_data(model, data)
    q, clipped = check_q(joints, q, clip=clip)
    for j, v in zip(joints, q):
        data.qpos[j.qpos_adr] = v
    return clipped


def get_q(data: mujoco.MjData, joints: list[Joint]) -> np.ndarray:
    """The current values of ``joints`` read from ``data.qpos``."""
    if not isinstance(data, mujoco.MjData):
        raise InputTypeError(f"data must be a mujoco.MjData, got {type(data).__name__}")
    joints = check_joints(joints)
    if any(j.qpos_adr >= data.qpos.shape[0] for j in joints):
        raise InputValueError(f"data has {data.qpos.shape[0]} qpos entries, too few for these joints: it belongs to another model")
    return np.array([data.qpos[j.qpos_adr] for j in joints])


def _fmt(joint: Joint, value: float) -> str:
    if joint.kind == "hinge":
        return f"{math.degrees(value):.1f} deg"
    return f"{value:.4f} m"
