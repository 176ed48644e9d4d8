"""Chapter 5's studies: where the outer boundary is dented, the wrist centre's cloud, the tool's
direction, and collisions, all over a sampled workspace (:mod:`armbook.workspace6`).

* :func:`reach_by_direction`: the farthest sample in each direction from a centre;
* :func:`ball_voxel_count`: how many voxels a perfectly sampled ball would fill (the yardstick
  for the voxel counts);
* :func:`body_point_from_site`, :func:`body_origin_chain`: points fixed to the tool's body
  (arm6's wrist centre) for many configurations;
* :func:`angle_to_radial_deg`: which way the tool points relative to the shoulder;
* :func:`collision_flags`: MuJoCo's collision detection per configuration;
* :func:`compare_map`: which of two clouds (with and without limits) reaches each cell of a slice.

Lengths in m, angles in rad unless a name says ``_deg``.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence
from dataclasses import dataclass

import mujoco
import numpy as np

from armbook._checks import (
    finite_vector,
    float_array,
    point_cloud,
    positive_length,
    whole_number,
)
from armbook.arm import ArmState
from armbook.errors import InputTypeError, InputValueError
from armbook.fk import KinematicChain
from armbook.models import body_id, check_data
from armbook.workspace6 import DensityGrid

#: Categories of a :func:`compare_map` cell.
NEITHER, BOTH, LOST, UNSURE, ONLY_LIMITED = range(5)


@dataclass(frozen=True)
class DirectionReach:
    """Largest sampled distance r_max (m) per direction cell around a centre, and sample counts.

    Cells are equal in solid angle: rows split sin(elevation) in [-1, 1] evenly, columns split
    the azimuth atan2(dy, dx) in [-π, π) evenly. ``r_max`` is 0 where a cell has no sample.
    """

    r_max: np.ndarray  # (n_elevation, n_azimuth)
    counts: np.ndarray  # (n_elevation, n_azimuth)

    @property
    def sin_elevation_edges(self) -> np.ndarray:
        return np.linspace(-1.0, 1.0, self.r_max.shape[0] + 1)

    @property
    def azimuth_edges(self) -> np.ndarray:
        return np.linspace(-np.pi, np.pi, self.r_max.shape[1] + 1)


def reach_by_direction(p_world, centre, n_elevation: int = 18, n_azimuth: int = 36) -> DirectionReach:
    """The farthest point of the cloud in each of n_elevation x n_azimuth equal-area directions."""
    n_elevation, n_azimuth = whole_number("n_elevation", n_elevation), whole_number("n_azimuth", n_azimuth)
    d = point_cloud("p_world", p_world) - finite_vector("centre", centre, 3)
    r = np.linalg.norm(d, axis=1)
    safe = np.where(r > 0, r, 1.0)
    i = np.clip(((d[:, 2] / safe + 1) / 2 * n_elevation).astype(np.int64), 0, n_elevation - 1)
    j = np.clip(((np.arctan2(d[:, 1], d[:, 0]) + np.pi) / (2 * np.pi) * n_azimuth).astype(np.int64), 0, n_azimuth - 1)
    cell = i * n_azimuth + j
    r_max = np.zeros(n_elevation * n_azimuth)
    np.maximum.at(r_max, cell, r)
    counts = np.bincount(cell, minlength=n_elevation * n_azimuth)
    return DirectionReach(r_max.reshape(n_elevation, n_azimuth), counts.reshape(n_elevation, n_azimuth))


def ball_voxel_count(centre, radius: float, voxel: float, origin=(0.0, 0.0, 0.0)) -> int:
    """How many voxels of the grid a solid ball (centre, radius in m) touches: the exact answer
    :func:`occupancy` would give for a perfectly sampled ball."""
    centre = finite_vector("centre", centre, 3)
    radius, voxel = positive_length("radius", radius), positive_length("voxel", voxel)
    origin = finite_vector("origin", origin, 3)
    lo = np.floor((centre - radius - origin) / voxel).astype(int)
    hi = np.floor((centre + radius - origin) / voxel).astype(int)
    axes = [origin[k] + voxel * np.arange(lo[k], hi[k] + 1) for k in range(3)]
    # per axis, the distance from the centre to the nearest point of each voxel's interval
    gaps = [np.maximum(0.0, np.maximum(a - centre[k], centre[k] - (a + voxel))) for k, a in enumerate(axes)]
    d2 = gaps[0][:, None, None] ** 2 + gaps[1][None, :, None] ** 2 + gaps[2][None, None, :] ** 2
    return int((d2 < radius**2).sum())


# --- points fixed to the tool's body, orientation ---------------------------------------------


def body_point_from_site(chain: KinematicChain, p_world_site, R_world_site, p_body_point=(0.0, 0.0, 0.0)) -> np.ndarray:
    """World positions (N, 3) of a point fixed in the site's body, from the site's poses.

    p_world_point = p_world_site + R_world_site · R_body_siteᵀ · (p_body_point - p_body_site).
    With the default p_body_point = 0 it is the body's origin: for arm6's ``end_effector``
    (on link6) that is the wrist centre, where J4, J5 and J6 meet.
    """
    p_world_site = point_cloud("p_world_site", p_world_site)
    R_world_site = np.asarray(R_world_site, dtype=float)
    if R_world_site.shape != (p_world_site.shape[0], 3, 3):
        raise InputValueError(f"R_world_site must have shape ({p_world_site.shape[0]}, 3, 3), got {R_world_site.shape}")
    if not np.all(np.isfinite(R_world_site)):
        raise InputValueError("R_world_site must be finite; it contains NaN or inf")
    p_body_point = finite_vector("p_body_point", p_body_point, 3)
    p_site_point = chain.R_body_site.T @ (p_body_point - chain.p_body_site)
    return p_world_site + R_world_site @ p_site_point


def body_origin_chain(chain: KinematicChain) -> KinematicChain:
    """The same chain, ending at the origin of the site's body instead of at the site.

    Its :meth:`~armbook.fk.KinematicChain.fk_batch` gives that origin's position for many
    configurations without computing rotations (for arm6's ``end_effector``: the wrist
    centre). The result names no real site, so :func:`armbook.fk.fk_mujoco` does not apply.
    """
    if not isinstance(chain, KinematicChain):
        raise InputTypeError(f"chain must be a KinematicChain, got {type(chain).__name__}")
    return dataclasses.replace(chain, site=f"origin of body {chain.links[-1].body}",
                               p_body_site=np.zeros(3), R_body_site=np.eye(3))


def angle_to_radial_deg(p_world, d_world, centre) -> np.ndarray:
    """Angle (deg) between each direction d_k and the outward radial direction (p_k - centre)/|p_k - centre|.

    0 deg: the tool points straight away from the centre; 180 deg: straight back at it.
    """
    p_world = point_cloud("p_world", p_world)
    d_world = point_cloud("d_world", d_world)
    if d_world.shape != p_world.shape:
        raise InputValueError(f"d_world must have the shape of p_world {p_world.shape}, got {d_world.shape}")
    radial = p_world - finite_vector("centre", centre, 3)
    norms = np.linalg.norm(radial, axis=1) * np.linalg.norm(d_world, axis=1)
    if np.any(norms == 0):
        raise InputValueError("a point sits exactly on the centre or a direction is zero: the angle is undefined")
    cos = np.einsum("ij,ij->i", radial, d_world) / norms
    return np.degrees(np.arccos(np.clip(cos, -1.0, 1.0)))


# --- collisions ---------------------------------------------------------------------------------


@dataclass(frozen=True)
class CollisionFlags:
    """Per configuration: does the arm touch the floor, and does it touch itself (or its pedestal)?"""

    floor: np.ndarray
    self_contact: np.ndarray

    @property
    def free(self) -> np.ndarray:
        """Configurations with neither kind of contact."""
        return ~(self.floor | self.self_contact)


def collision_flags(model: mujoco.MjModel, data: mujoco.MjData, chain: KinematicChain, Q,
                    ignore_bodies: Sequence[str] = ("block",)) -> CollisionFlags:
    """Run MuJoCo's collision detection at each configuration of the chain's joints.

    For each row of Q (rad) the joints are set in ``data`` (overwriting its state), then
    ``mj_kinematics`` and ``mj_collision`` run. A contact between a world geom (the floor) and
    an arm body sets ``floor``; one between two arm bodies (the pedestal counts as arm) sets
    ``self_contact``. Bodies in ``ignore_bodies`` (the loose block) are left out. MuJoCo
    already skips parent-child pairs and the model's <exclude> pairs.
    """
    check_data(model, data)
    Q = float_array("Q", Q)
    if Q.ndim != 2 or Q.shape[1] != chain.n:
        raise InputValueError(f"Q must have shape (N, {chain.n}), got shape {Q.shape}")
    if not np.all(np.isfinite(Q)):
        raise InputValueError("Q must be finite; it contains NaN or inf")
    ignored = {body_id(model, name) for name in ignore_bodies}
    arm = ArmState(model, chain.site, [j.name for j in chain.joints], data)
    geom_body = model.geom_bodyid
    floor = np.zeros(Q.shape[0], dtype=bool)
    self_contact = np.zeros(Q.shape[0], dtype=bool)
    for k, q in enumerate(Q):
        arm.update_unchecked(q)
        mujoco.mj_collision(model, data)
        if not data.ncon:
            continue
        contacts = data.contact  # the bodies of both geoms of every contact, read as arrays, not contact by contact
        for b1, b2 in zip(geom_body[contacts.geom1].tolist(), geom_body[contacts.geom2].tolist()):
            if b1 in ignored or b2 in ignored:
                continue
            if b1 == 0 or b2 == 0:
                floor[k] = True
            else:
                self_contact[k] = True
    return CollisionFlags(floor, self_contact)


# --- two clouds, cell by cell -----------------------------------------------------------------


def compare_map(limited: DensityGrid, unlimited: DensityGrid, min_count: int) -> np.ndarray:
    """Per cell one of NEITHER, BOTH, LOST, UNSURE, ONLY_LIMITED: which of two clouds reach it.

    LOST: at least ``min_count`` samples without limits and none with; UNSURE: some samples
    without limits, fewer than ``min_count``, and none with (too few to tell).
    """
    if limited.counts.shape != unlimited.counts.shape:
        raise InputValueError(f"the grids differ in shape: {limited.counts.shape} and {unlimited.counts.shape}")
    a, b = limited.counts > 0, unlimited.counts > 0
    out = np.full(limited.counts.shape, NEITHER)
    out[a & b] = BOTH
    out[~a & b] = UNSURE
    out[~a & (unlimited.counts >= whole_number("min_count", min_count))] = LOST
    out[a & ~b] = ONLY_LIMITED
    return out
