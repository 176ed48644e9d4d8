"""Loading the book's MJCF models and looking up their named parts.

Every model lives in the top-level ``models/`` folder as ``<name>.xml``. MuJoCo's own
``mj_name2id`` returns -1 for a name it does not know, and ``data.site_xpos[-1]`` then
silently reads the *last* site. The lookups here raise :class:`UnknownNameError` instead,
and the message lists the names that do exist.
"""

from __future__ import annotations

import os
from pathlib import Path

import mujoco

#: Where the MJCF files live: ``$ARMBOOK_MODELS`` if set, else ``<repo>/models``.
MODELS_DIR = Path(os.environ.get("ARMBOOK_MODELS", Path(__file__).resolve().parents[2] / "models"))


class UnknownNameError(KeyError):
    """A model, body, joint or site name that does not exist. The message lists the options."""

    def __str__(self) -> str:  # KeyError would print the message with quotes around it
        return str(self.args[0])


def available_models() -> list[str]:
    """Names of the models in ``models/`` (file names without ``.xml``), sorted."""
    return sorted(p.stem for p in MODELS_DIR.glob("*.xml"))


def model_path(name: str) -> Path:
    """Path of the MJCF file for model ``name``; raises UnknownNameError if there is none."""
    valid = isinstance(name, str) and name and all(c.isalnum() or c in "_-" for c in name)
    path = MODELS_DIR / f"{name}.xml"
    if not valid or not path.is_file():
        raise UnknownNameError(
            f"no model named {name!r} in {MODELS_DIR}; available models: {', '.join(available_models()) or '(none)'}"
        )
    return path


def load_model(name: str) -> mujoco.MjModel:
    """Compile ``models/<name>.xml`` into an MjModel."""
    return mujoco.MjModel.from_xml_path(str(model_path(name)))


def load(name: str) -> tuple[mujoco.MjModel, mujoco.MjData]:
    """Load a model and a fresh MjData whose kinematics are already computed (mj_forward)."""
    model = load_model(name)
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    return model, data


def check_model(model, name: str = "model") -> mujoco.MjModel:
    """``model`` itself, or TypeError unless it is a compiled ``mujoco.MjModel``."""
    if not isinstance(model, mujoco.MjModel):
        hint = " (load(...) returns (model, data): unpack both)" if isinstance(model, tuple) else ""
        raise TypeError(f"{name} must be a mujoco.MjModel, got {type(model).__name__}{hint}")
    return model


def check_data(model: mujoco.MjModel, data, name: str = "data") -> mujoco.MjData:
    """``data`` itself, or an error unless it is an ``MjData`` made for ``model``.

    MuJoCo does not check this: given the data of another model it reads and writes past the
    arrays it expects, so a wrong pairing returns numbers that mean nothing (or overwrites
    memory). An MjData made from ``model``, or from a model with the same sizes (the same file
    loaded twice), passes.
    """
    check_model(model)
    if not isinstance(data, mujoco.MjData):
        raise TypeError(f"{name} must be a mujoco.MjData, got {type(data).__name__}")
    if data.model is model:
        return data
    sizes = ("nq", "nv", "nu", "nbody", "njnt", "nsite", "ngeom", "nmocap")
    other = data.model
    differ = [f"{k} {getattr(other, k)} vs {getattr(model, k)}" for k in sizes if getattr(other, k) != getattr(model, k)]
    if differ:
        raise ValueError(f"{name} belongs to another model ({', '.join(differ)}); make it with mujoco.MjData(model)")
    return data


_KIND_TO_OBJ = {
    "body": (mujoco.mjtObj.mjOBJ_BODY, "nbody"),
    "joint": (mujoco.mjtObj.mjOBJ_JOINT, "njnt"),
    "site": (mujoco.mjtObj.mjOBJ_SITE, "nsite"),
    "geom": (mujoco.mjtObj.mjOBJ_GEOM, "ngeom"),
    "camera": (mujoco.mjtObj.mjOBJ_CAMERA, "ncam"),
    "actuator": (mujoco.mjtObj.mjOBJ_ACTUATOR, "nu"),
    "keyframe": (mujoco.mjtObj.mjOBJ_KEY, "nkey"),
}


def names(model: mujoco.MjModel, kind: str) -> list[str]:
    """All names of one kind of object ("body", "joint", "site", ...) in id order."""
    check_model(model)
    obj, count = _lookup_kind(kind)
    return [mujoco.mj_id2name(model, obj, i) or f"<unnamed {kind} {i}>" for i in range(getattr(model, count))]


def name_to_id(model: mujoco.MjModel, kind: str, name: str) -> int:
    """Id of the object of ``kind`` called ``name``: ``mj_name2id`` that never returns -1."""
    check_model(model)
    obj, _ = _lookup_kind(kind)
    if not isinstance(name, str):
        raise TypeError(f"a {kind} name must be a string, got {type(name).__name__} {name!r}")
    i = mujoco.mj_name2id(model, obj, name)
    if i < 0:
        known = [n for n in names(model, kind) if not n.startswith("<unnamed")]
        raise UnknownNameError(f"the model has no {kind} named {name!r}; its {kind}s are: {', '.join(known) or '(none)'}")
    return i


def body_id(model: mujoco.MjModel, name: str) -> int:
    """Id of the body called ``name`` (UnknownNameError if absent)."""
    return name_to_id(model, "body", name)


def joint_id(model: mujoco.MjModel, name: str) -> int:
    """Id of the joint called ``name`` (UnknownNameError if absent)."""
    return name_to_id(model, "joint", name)


def site_id(model: mujoco.MjModel, name: str) -> int:
    """Id of the site called ``name`` (UnknownNameError if absent)."""
    return name_to_id(model, "site", name)


def _lookup_kind(kind: str) -> tuple[mujoco.mjtObj, str]:
    try:
        return _KIND_TO_OBJ[kind]
    except KeyError:
        raise ValueError(f"unknown object kind {kind!r}; use one of {', '.join(_KIND_TO_OBJ)}") from None
