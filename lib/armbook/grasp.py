"""Where the tool must be to pick up a block and put it down: the key poses of a pick and place.

arm6's tool points along -x of its TCP frame, and its fingers close along ±y of that frame
(``models/arm6.xml``). A **top-down grasp** points the tool straight down and turns the
fingers to face two sides of the block:

    R_world_tcp(ψ) = [x | y | z],   x = (0, 0, 1)  (so the tool, -x, points down),
                                     y = (cos ψ, sin ψ, 0)  (the closing direction),
                                     z = x × y

with ψ the block's yaw (rad). A cube looks the same every quarter turn, so ψ, ψ ± π/2 and
ψ + π are the same grasp for the block; they are different tool rolls for the arm, and the
planner may take whichever its joints prefer (:func:`grasp_yaws`).

The TCP sits between the finger pads, half a pad length above their tips, so it grasps the
block ``GRASP_ABOVE_CENTRE`` above the block's centre: the tips then stop
``GRASP_ABOVE_CENTRE + block half height - pad half length`` above the table.

The key poses, in the order the task visits them (positions of the TCP, world frame, m):

    pre_grasp  = grasp + approach ẑ          (above the block, gripper open)
    grasp      = block centre + GRASP_ABOVE_CENTRE ẑ
    lift       = grasp + lift ẑ              (the block in the closed gripper)
    carry      = place + lift ẑ              (reached by the long joint-space move)
    pre_place  = place + approach ẑ
    place      = the place target's centre + GRASP_ABOVE_CENTRE ẑ   (open the gripper here)
    retreat    = place + approach ẑ          (gripper open, moving away)
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from armbook._checks import finite_number, positive_length
from armbook.errors import InputTypeError, InputValueError
from armbook.language import N_, tr
from armbook.frames import make_transform

#: The 4 cm cube of arm6.xml: half its edge (m); its centre rests this high on the table.
BLOCK_HALF = 0.02
#: How far above the block's centre the TCP grasps it (m): the pad tips end 5 mm above the table.
GRASP_ABOVE_CENTRE = 0.01
#: Default heights of the approach and of the lift above the grasp (m).
APPROACH = 0.08
LIFT = 0.12
#: The key poses in the order the task visits them.
KEY_POSES = ("pre_grasp", "grasp", "lift", "carry", "pre_place", "place", "retreat")
#: How the text names each key pose (translated where shown, by :func:`pose_label`).
KEY_POSE_LABELS = {"pre_grasp": N_("pre-grasp"), "grasp": N_("grasp"), "lift": N_("lift"), "carry": N_("carry"),
                   "pre_place": N_("pre-place"), "place": N_("place"), "retreat": N_("retreat")}


def pose_label(name: str) -> str:
    """The key pose ``name`` ("pre_grasp") as the text names it ("pre-grasp"), in the reader's language."""
    return tr(KEY_POSE_LABELS.get(name, name.replace("_", "-")))


def top_down_rotation(yaw: float) -> np.ndarray:
    """R_world_tcp of a top-down grasp whose fingers close along the horizontal direction at ``yaw`` (rad)."""
    yaw = finite_number("yaw", yaw, "rad")
    x = np.array([0.0, 0.0, 1.0])
    y = np.array([math.cos(yaw), math.sin(yaw), 0.0])
    return np.column_stack([x, y, np.cross(x, y)])


def grasp_yaws(block_yaw: float) -> np.ndarray:
    """The four finger directions that grip a cube at ``block_yaw``: ψ + k π/2, k = 0..3 (rad, in (-π, π])."""
    block_yaw = finite_number("block_yaw", block_yaw, "rad")
    yaws = [math.remainder(block_yaw + k * math.pi / 2, 2 * math.pi) for k in range(4)]  # in [-π, π]
    return np.array([y + 2 * math.pi if y <= -math.pi else y for y in yaws])


@dataclass(frozen=True)
class BlockTask:
    """Where the block is and where it must go: centres on the table (x, y in m) and yaws (rad).

    ``place_height`` is the height of the surface the block is put on (m, 0 = the table; a
    raised platform is higher).
    """

    block_xy: tuple[float, float]
    block_yaw: float
    place_xy: tuple[float, float]
    place_yaw: float = 0.0
    place_height: float = 0.0

    def __post_init__(self) -> None:
        for name in ("block_xy", "place_xy"):
            value = getattr(self, name)
            if isinstance(value, (str, bytes)) or np.ndim(value) != 1 or len(value) != 2:
                raise InputValueError(f"{name} must be two numbers (x, y) in m, got {value!r}")
            object.__setattr__(self, name, tuple(finite_number(f"{name}[{k}]", v, "m") for k, v in enumerate(value)))
        for name in ("block_yaw", "place_yaw"):
            object.__setattr__(self, name, finite_number(name, getattr(self, name), "rad"))
        height = finite_number("place_height", self.place_height, "m")
        if height < 0:
            raise InputValueError(f"place_height is the height of the surface the block goes on (m, >= 0), got {height}")
        object.__setattr__(self, "place_height", height)

    @property
    def block_centre(self) -> np.ndarray:
        """The block's centre at the start (world, m)."""
        return np.array([*self.block_xy, BLOCK_HALF])

    @property
    def place_centre(self) -> np.ndarray:
        """Where the block's centre must end (world, m)."""
        return np.array([*self.place_xy, self.place_height + BLOCK_HALF])


def key_poses(task: BlockTask, grasp_yaw: float, place_yaw: float, *, approach: float = APPROACH,
              lift: float = LIFT) -> dict[str, np.ndarray]:
    """The seven TCP poses T_world_tcp (4x4, m) of :data:`KEY_POSES` for ``task``.

    ``grasp_yaw`` is the finger direction at the block (one of :func:`grasp_yaws`),
    ``place_yaw`` the one at the place target (the block turns with the tool).
    """
    if not isinstance(task, BlockTask):
        raise InputTypeError(f"task must be a BlockTask, got {type(task).__name__}")
    approach, lift = positive_length("approach", approach), positive_length("lift", lift)
    grasp_yaw, place_yaw = finite_number("grasp_yaw", grasp_yaw, "rad"), finite_number("place_yaw", place_yaw, "rad")
    R_grasp, R_place = top_down_rotation(grasp_yaw), top_down_rotation(place_yaw)
    up = np.array([0.0, 0.0, 1.0])
    p_grasp = task.block_centre + GRASP_ABOVE_CENTRE * up
    p_place = task.place_centre + GRASP_ABOVE_CENTRE * up
    return {
        "pre_grasp": make_transform(R_grasp, p_grasp + approach * up),
        "grasp": make_transform(R_grasp, p_grasp),
        "lift": make_transform(R_grasp, p_grasp + lift * up),
        "carry": make_transform(R_place, p_place + lift * up),
        "pre_place": make_transform(R_place, p_place + approach * up),
        "place": make_transform(R_place, p_place),
        "retreat": make_transform(R_place, p_place + approach * up),
    }
