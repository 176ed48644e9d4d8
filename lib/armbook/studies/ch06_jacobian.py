"""Chapter 6's studies: which column belongs to which joint, and how to pick a finite-difference step.

The concept (the Jacobian, from MuJoCo and by finite differences) is :mod:`armbook.jacobian`;
this module holds what the chapter measures with it: the dof order of a model
(:func:`dof_columns`, and :func:`load_with_body_first` to show that it follows the XML), the
error of a finite difference against the step ε (:func:`fd_error_sweep`, :func:`optimal_step`),
and where a curve first crosses a level (:func:`first_crossing`).
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from collections.abc import Callable, Sequence

import mujoco
import numpy as np

from armbook._checks import finite_vector, positive_number
from armbook.errors import InputValueError, UnknownNameError
from armbook.jacobian import numeric_jacobian
from armbook.models import check_model, model_path

#: Machine epsilon of float64 (the spacing of floats near 1): 2.2e-16.
MACHINE_EPS = float(np.finfo(float).eps)


def dof_columns(model: mujoco.MjModel) -> list[tuple[int, str, str]]:
    """(dof address, joint name, joint type) for every dof of the model, in dof order.

    A free joint owns 6 dofs (3 translations, then 3 rotations), a ball 3, a hinge or slide 1.
    """
    check_model(model)
    kinds = {0: "free", 1: "ball", 2: "slide", 3: "hinge"}
    rows = []
    for dof in range(model.nv):
        j = int(model.dof_jntid[dof])
        name = mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_JOINT, j) or f"<joint {j}>"
        rows.append((dof, name, kinds[int(model.jnt_type[j])]))
    return rows


def load_with_body_first(model_name: str, body: str) -> tuple[mujoco.MjModel, mujoco.MjData]:
    """Load ``models/<model_name>.xml`` with the top-level body ``body`` moved first in <worldbody>.

    MuJoCo numbers bodies, joints and dofs in the order the XML lists them, depth first. The
    edit changes nothing but that order: the same bodies, joints and geometry, so every pose
    is the same, only the dof addresses move. (Comments are dropped; the file has no
    external assets, so it compiles from the edited string.) Returns (model, data) after
    mj_forward.
    """
    root = ET.parse(model_path(model_name)).getroot()
    worldbody = root.find("worldbody")
    tops = [] if worldbody is None else worldbody.findall("body")
    moved = [b for b in tops if b.get("name") == body]
    if not moved:
        known = [b.get("name") for b in tops]
        raise UnknownNameError(f"{model_name} has no top-level body named {body!r}; its top-level bodies are: "
                               f"{', '.join(str(k) for k in known) or '(none)'}")
    if moved[0] is not tops[0]:
        worldbody.remove(moved[0])
        worldbody.insert(list(worldbody).index(tops[0]), moved[0])
    model = mujoco.MjModel.from_xml_string(ET.tostring(root, encoding="unicode"))
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    return model, data


def fd_error_sweep(f: Callable[[np.ndarray], np.ndarray], q, J_true, eps_values: Sequence[float],
                   method: str = "forward") -> np.ndarray:
    """Largest entry-wise error max|J_fd(ε) - J_true| for each step ε in ``eps_values``."""
    J_true = np.asarray(J_true, float)
    return np.array([np.abs(numeric_jacobian(f, q, eps, method).reshape(J_true.shape) - J_true).max()
                     for eps in eps_values])


def optimal_step(method: str = "forward", u: float = MACHINE_EPS) -> float:
    """The textbook best step for unit-sized f and derivatives: √u (forward), ∛u (central).

    Forward: error ≈ ε/2 |f''| + 2u|f|/ε, smallest at ε ~ √u ≈ 1.5e-8;
    central: error ≈ ε²/6 |f'''| + u|f|/ε, smallest at ε ~ ∛u ≈ 6e-6.
    """
    if method not in ("forward", "central"):
        raise InputValueError(f"method must be 'forward' or 'central', got {method!r}")
    return math.sqrt(u) if method == "forward" else u ** (1.0 / 3.0)


def first_crossing(x, y, level: float) -> float:
    """The first x at which y reaches ``level``, interpolated on log-log axes (nan if never).

    ``x`` must be increasing and positive, ``y`` positive.
    """
    x, y = finite_vector("x", x), finite_vector("y", y)
    if x.shape != y.shape:
        raise InputValueError(f"x and y must have the same length, got {x.size} and {y.size}")
    if np.any(x <= 0) or np.any(np.diff(x) <= 0) or np.any(y <= 0):
        raise InputValueError("x must be positive and increasing, and y positive (log-log axes)")
    level = positive_number("level", level)
    above = np.flatnonzero(y >= level)
    if above.size == 0:
        return math.nan
    i = int(above[0])
    if i == 0:
        return float(x[0])
    lx, ly = np.log(x[i - 1: i + 1]), np.log(y[i - 1: i + 1])
    t = (math.log(level) - ly[0]) / (ly[1] - ly[0])
    return float(math.exp(lx[0] + t * (lx[1] - lx[0])))
