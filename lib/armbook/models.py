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
import numpy as np

from armbook.errors import InputTypeError, InputValueError, UnknownNameError

def _models_dir() -> Path:
    """``$ARMBOOK_MODELS`` if set; else the repository's ``models/`` (a clone, or an editable
    install); else the copy shipped inside the installed package (``pip install .``)."""
    if os.environ.get("ARMBOOK_MODELS"):
        return Path(os.environ["ARMBOOK_MODELS"])
    here = Path(__file__).resolve().parent
    repo_models = here.parents[1] / "models"
    return repo_models if repo_models.is_dir() and (here.parents[1] / "lib").is_dir() else here / "models"


#: Where the MJCF files live (see :func:`_models_dir`).
MODELS_DIR = _models_dir()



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
        raise InputTypeError(f"{name} must be a mujoco.MjModel, got {type(model).__name__}{hint}")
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
        raise InputTypeError(f"{name} must be a mujoco.MjData, got {type(data).__name__}")
    if data.model is model:
        return data
    sizes = ("nq", "nv", "nu", "nbody", "njnt", "nsite", "ngeom", "nmocap")
    other = data.model
    differ = [f"{k} {getattr(other, k)} vs {getattr(model, k)}" for k in sizes if getattr(other, k) != getattr(model, k)]
    if differ:
        raise InputValueError(f"{name} belongs to another model ({', '.join(differ)}); make it with mujoco.MjData(model)")
    return data


def _plural(kind: str) -> str:
    """The plural of an object kind, for messages: "bodies", "joints", "sites"."""
    return kind[:-1] + "ies" if kind.endswith("y") else kind + "s"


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
        raise InputTypeError(f"a {kind} name must be a string, got {type(name).__name__} {name!r}")
    i = mujoco.mj_name2id(model, obj, name)
    if i < 0:
        known = [n for n in names(model, kind) if not n.startswith("<unnamed")]
        raise UnknownNameError(f"the model has no {kind} named {name!r}; its {_plural(kind)} are: {', '.join(known) or '(none)'}")
    return i


def check_id(model: mujoco.MjModel, kind: str, i) -> int:
    """``i`` as an int, or an error unless it is the id of an existing object of ``kind``.

    MuJoCo's arrays take -1 (and any negative number) as "from the end", so an id of -1, the
    "not found" of ``mj_name2id``, would silently describe the last object.
    """
    check_model(model)
    _, count = _lookup_kind(kind)
    n = getattr(model, count)
    if isinstance(i, bool) or not isinstance(i, (int, np.integer)):
        raise InputTypeError(f"a {kind} id must be a whole number, got {i!r}")
    if not 0 <= i < n:
        raise InputValueError(f"{kind} id {i} out of range: the model has {n} {_plural(kind)} (ids 0 to {n - 1})")
    return int(i)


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
    if not isinstance(kind, str) or kind not in _KIND_TO_OBJ:
        raise InputValueError(f"unknown object kind {kind!r}; use one of {', '.join(_KIND_TO_OBJ)}")
    return _KIND_TO_OBJ[kind]
