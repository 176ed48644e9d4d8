"""The workspace of a 6-axis arm, measured by sampling: reach, slices and voxels.

There is no closed form like the 2-link annulus, so the workspace is mapped by drawing many
joint configurations q, computing the tool position p_world = FK(q) for each (batched, see
:mod:`armbook.fk_batch`) and looking at the cloud of points:

* :func:`reach_statistics`: distances r = |p_world - p_base| (m), heights, and how many
  points lie within a given sphere (the quick distance test's);
* :func:`slice_mask`, :func:`density_grid` and :func:`slab_grid`: a thin slab of the cloud and
  its 2-D histogram;
* :func:`occupancy` and :func:`hole_report`: the cloud as voxels, and the voxels that the arm
  without joint limits reaches but the real arm never does.

Comparing two clouds is only fair when both are sampled equally densely in joint space.
:func:`sample_workspace` therefore draws one set of configurations with every hinge uniform
over a full turn and marks the ones that fall inside the joint ranges
(:func:`wrap_into_limits`): the in-limit points are then a subset of the no-limit points,
drawn with the same density. All lengths are in metres, angles in radians.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from armbook._checks import (
    finite_matrix,
    finite_number,
    finite_vector,
    instance,
    point_cloud,
    positive_length,
    whole_number,
)
from armbook.errors import InputTypeError, InputValueError
from armbook.fk import KinematicChain
from armbook.language import tr

_AXES = {"x": 0, "y": 1, "z": 2}

#: Voxel indices must lie in [-2**20, 2**20) on each axis so that three fit in one int64 code.
_INDEX_OFFSET = 1 << 20
_INDEX_SPAN = 1 << 21

#: Distances this close (m) to a sphere's radius count as inside it (round-off in FK).
RADIUS_TOL = 1e-9


def _axis(axis) -> int:
    """An axis given as "x"/"y"/"z" or 0/1/2, as its index."""
    if isinstance(axis, str) and axis.lower() in _AXES:
        return _AXES[axis.lower()]
    if isinstance(axis, (int, np.integer)) and not isinstance(axis, bool) and 0 <= int(axis) <= 2:
        return int(axis)
    raise InputValueError(f"axis must be 'x', 'y', 'z' or 0, 1, 2, got {axis!r}")


# --- sampling ---------------------------------------------------------------------------------


def wrap_into_limits(Q, lower, upper) -> tuple[np.ndarray, np.ndarray]:
    """Shift every hinge angle by whole turns into [lower, lower + 2π); say which rows fit the ranges.

    q' = lower + ((q - lower) mod 2π) is the same physical angle as q. A row is inside the
    limits when q'_i <= upper_i for every joint i (a joint whose range spans a full turn or
    more accepts every angle). Returns (Q_wrapped (N, n), inside (N,) bool). Angles in rad.
    """
    Q = finite_matrix("Q", Q, "configurations x joints")
    n = Q.shape[1]
    lower, upper = finite_vector("lower", lower, n, f"Q's {n} columns"), finite_vector("upper", upper, n, f"Q's {n} columns")
    if np.any(upper < lower):
        raise InputValueError(f"every upper limit must be >= its lower limit, got lower {lower} and upper {upper}")
    Q_wrapped = lower + np.mod(Q - lower, 2 * np.pi)
    inside = np.all(Q_wrapped <= upper, axis=1)
    return Q_wrapped, inside


@dataclass(frozen=True)
class WorkspaceSample:
    """Configurations drawn over full turns, their tool positions, and which obey the limits.

    ``q``: (N, n) joint angles in rad, already shifted into each joint's range where they fit
    (:func:`wrap_into_limits`); ``p_world``: (N, 3) tool positions in m; ``in_limits``: (N,) bool.
    """

    q: np.ndarray
    p_world: np.ndarray
    in_limits: np.ndarray
    seed: int

    @property
    def n(self) -> int:
        return int(self.q.shape[0])

    @property
    def n_limited(self) -> int:
        return int(self.in_limits.sum())

    @property
    def q_limited(self) -> np.ndarray:
        """The in-limit configurations, (M, n) rad: every value inside its joint's range."""
        return self.q[self.in_limits]

    @property
    def p_limited(self) -> np.ndarray:
        """Tool positions of the in-limit configurations, (M, 3) m."""
        return self.p_world[self.in_limits]


def sample_workspace(chain: KinematicChain, n: int, seed: int) -> WorkspaceSample:
    """Draw ``n`` configurations with every hinge uniform in [-π, π), FK them, mark the in-limit ones.

    The in-limit rows are uniform over the joint-range box and are sampled exactly as densely
    (per radian of every joint) as the no-limit rows, so the two point clouds can be compared
    cell by cell. Expect a fraction Π_i min(1, (upper_i - lower_i) / 2π) of rows in limits.
    """
    n = whole_number("n", n)
    instance("chain", chain, KinematicChain, " (KinematicChain.from_model)")
    seed = whole_number("seed", seed, 0)
    if any(j.kind != "hinge" for j in chain.joints):
        raise InputValueError("sample_workspace needs a chain of hinges only; "
                         f"got {', '.join(f'{j.name} ({j.kind})' for j in chain.joints)}")
    rng = np.random.default_rng(seed)
    Q = chain.sample_q(n, rng, limits=False)
    p_world = chain.fk_batch(Q, check_limits=False)
    Q_wrapped, inside = wrap_into_limits(Q, chain.lower, chain.upper)
    return WorkspaceSample(Q_wrapped, p_world, inside, int(seed))


def expected_in_limit_fraction(chain: KinematicChain) -> float:
    """Π_i min(1, (upper_i - lower_i) / 2π): the share of uniform full-turn draws inside the ranges."""
    spans = np.minimum(1.0, (chain.upper - chain.lower) / (2 * np.pi))
    return float(np.prod(spans))



# --- reach ------------------------------------------------------------------------------------


@dataclass(frozen=True)
class ReachStats:
    """Distances r = |p - p_base| (m) of a point cloud, its height range, and a sphere test."""

    n: int
    r_min: float
    r_max: float
    r_percentiles: dict[float, float]
    z_min: float
    z_max: float
    radius: float | None = None
    fraction_within: float | None = None

    def __str__(self) -> str:
        pct = ", ".join(f"p{k:g} {v:.3f}" for k, v in self.r_percentiles.items())
        values = dict(n=self.n, r_min=self.r_min, r_max=self.r_max, pct=pct, z_min=self.z_min, z_max=self.z_max)
        if self.radius is None:
            return tr("{n:,} points: r in [{r_min:.4f}, {r_max:.4f}] m ({pct}); z in [{z_min:.3f}, {z_max:.3f}] m",
                      **values)
        return tr("{n:,} points: r in [{r_min:.4f}, {r_max:.4f}] m ({pct}); z in [{z_min:.3f}, {z_max:.3f}] m; "
                  "{fraction:.6f} within r <= {radius:.4f} m", fraction=self.fraction_within, radius=self.radius,
                  **values)


def radial_distance(p_world, p_base) -> np.ndarray:
    """r_k = |p_k - p_base| in m for an (N, 3) cloud and one base point, shape (N,)."""
    p_world = point_cloud("p_world", p_world)
    p_base = finite_vector("p_base", p_base, 3)
    return np.linalg.norm(p_world - p_base, axis=1)


def reach_statistics(p_world, p_base, radius: float | None = None,
                     percentiles: Sequence[float] = (1, 50, 99)) -> ReachStats:
    """Smallest, largest and percentile distance from ``p_base``, the z range, and a sphere test.

    With ``radius`` (m, e.g. the sum of the link lengths) also the fraction of points with
    r <= radius: the quick distance test says it must be 1 for any configuration.
    """
    r = radial_distance(p_world, p_base)
    p_world = np.asarray(p_world, dtype=float)
    pct = [float(v) for v in np.atleast_1d(percentiles)]
    if any(not 0 <= v <= 100 for v in pct):
        raise InputValueError(f"percentiles must lie in [0, 100], got {pct}")
    values = np.percentile(r, pct) if pct else []
    within = None
    if radius is not None:
        radius = positive_length("radius", radius)
        within = float(np.mean(r <= radius + RADIUS_TOL))
    return ReachStats(int(r.size), float(r.min()), float(r.max()), dict(zip(pct, map(float, values))),
                      float(p_world[:, 2].min()), float(p_world[:, 2].max()), radius, within)


# --- slices and 2-D densities -----------------------------------------------------------------


def slice_mask(p_world, axis, value: float, half_width: float) -> np.ndarray:
    """Which points lie in the slab |p[axis] - value| < half_width (m): a bool array of shape (N,)."""
    p_world = point_cloud("p_world", p_world)
    value = finite_number("value", value, "m")
    half_width = positive_length("half_width", half_width)
    return np.abs(p_world[:, _axis(axis)] - value) < half_width


@dataclass(frozen=True)
class DensityGrid:
    """A 2-D histogram of points projected on a plane: counts[i, j] for cell (a_i, b_j).

    ``plane`` names the two axes (a, b); ``edges`` are their bin edges in m.
    """

    counts: np.ndarray
    a_edges: np.ndarray
    b_edges: np.ndarray
    plane: tuple[str, str]

    @property
    def cell_area(self) -> float:
        """Area of one cell in m²."""
        return float((self.a_edges[1] - self.a_edges[0]) * (self.b_edges[1] - self.b_edges[0]))

    @property
    def extent(self) -> tuple[float, float, float, float]:
        """(a_min, a_max, b_min, b_max): for ``imshow(counts.T, origin="lower", extent=...)``."""
        return (float(self.a_edges[0]), float(self.a_edges[-1]), float(self.b_edges[0]), float(self.b_edges[-1]))


def density_grid(p_world, plane: Sequence[str] = ("x", "z"), bins=72, range=None) -> DensityGrid:
    """Count the points in each cell of a grid on ``plane`` (a pair of axis names).

    ``bins``: cells per axis (one int or a pair, each > 0); ``range``: ((a_min, a_max),
    (b_min, b_max)) in m, default the points' own extent. As in ``numpy.histogram2d`` a point
    on the upper edge goes into the last cell and points outside the range are not counted,
    so counts.sum() is the number of points inside the range.
    """
    if range is not None and np.shape(p_world)[:1] == (0,):  # an empty slab: all counts 0
        p_world = np.empty((0, 3))
    else:
        p_world = point_cloud("p_world", p_world)
    if isinstance(plane, str) or len(plane) != 2:
        raise InputValueError(f"plane must be a pair of axis names such as ('x', 'z'), got {plane!r}")
    a, b = _axis(plane[0]), _axis(plane[1])
    if a == b:
        raise InputValueError(f"plane needs two different axes, got {plane!r}")
    if isinstance(bins, (int, np.integer)) and not isinstance(bins, bool):
        nb = (bins, bins)
    elif isinstance(bins, (tuple, list)):
        nb = tuple(bins)
    else:
        raise InputValueError(f"bins must be an int or a pair of ints, got {bins!r}")
    if len(nb) != 2:
        raise InputValueError(f"bins must be an int or a pair of ints, got {bins!r}")
    nb = tuple(whole_number("bins", v) for v in nb)
    if range is None:
        range = [(p_world[:, k].min(), p_world[:, k].max()) for k in (a, b)]
    limits = np.asarray(range, dtype=float)
    if limits.shape != (2, 2) or not np.all(np.isfinite(limits)):
        raise InputValueError(f"range must be ((a_min, a_max), (b_min, b_max)) of finite numbers, got {range!r}")
    limits = limits.copy()
    for k in (0, 1):
        if limits[k, 1] < limits[k, 0]:
            raise InputValueError(f"range for axis {plane[k]!r} must have min <= max, got {tuple(limits[k])}")
        if limits[k, 1] == limits[k, 0]:  # as histogram2d: widen an empty range by 0.5 on each side
            limits[k] += (-0.5, 0.5)
    edges = [np.linspace(limits[k, 0], limits[k, 1], nb[k] + 1) for k in (0, 1)]
    index = []
    keep = np.ones(p_world.shape[0], dtype=bool)
    for k, axis in enumerate((a, b)):
        v = p_world[:, axis]
        keep &= (v >= limits[k, 0]) & (v <= limits[k, 1])
        i = np.floor((v - limits[k, 0]) / (limits[k, 1] - limits[k, 0]) * nb[k]).astype(np.int64)
        index.append(np.clip(i, 0, nb[k] - 1))
    flat = index[0][keep] * nb[1] + index[1][keep]
    counts = np.bincount(flat, minlength=nb[0] * nb[1]).reshape(nb)
    names = ("x", "y", "z")
    return DensityGrid(counts, edges[0], edges[1], (names[a], names[b]))

def slab_grid(p_world, plane: Sequence[str], value: float, half_width: float, bins=72, range=None) -> DensityGrid:
    """:func:`density_grid` of the points in the slab |p[normal] - value| < half_width across ``plane``."""
    normal = ({"x", "y", "z"} - set(plane)).pop()
    p_world = point_cloud("p_world", p_world)
    inside = slice_mask(p_world, normal, value, half_width)
    return density_grid(p_world[inside], plane, bins, range)


def probability_density(grid: DensityGrid, n_total: int, half_width: float) -> np.ndarray:
    """counts / (n_total · cell area · slab thickness): the tool position's probability density in 1/m³."""
    instance("grid", grid, DensityGrid, " (from density_grid or slab_grid)")
    return grid.counts / (whole_number("n_total", n_total) * grid.cell_area * 2 * positive_length("half_width", half_width))


# --- voxels and holes -------------------------------------------------------------------------


@dataclass(frozen=True)
class Occupancy:
    """Which cubic voxels (edge ``voxel`` m, grid anchored at ``origin``) hold points, and how many.

    ``codes`` are the sorted voxel indices (i, j, k) = floor((p - origin) / voxel) packed in
    one int64 each; ``counts`` the points per occupied voxel.
    """

    voxel: float
    origin: np.ndarray
    codes: np.ndarray
    counts: np.ndarray

    @property
    def n_cells(self) -> int:
        return int(self.codes.size)

    @property
    def volume(self) -> float:
        """Occupied volume n_cells · voxel³ in m³ (an estimate: see the chapter for its biases)."""
        return self.n_cells * self.voxel**3

    def indices(self, codes=None) -> np.ndarray:
        """Voxel indices (i, j, k), shape (M, 3), of ``codes`` (default: every occupied voxel)."""
        codes = self.codes if codes is None else np.asarray(codes, dtype=np.int64)
        ijk = np.stack([codes % _INDEX_SPAN, (codes // _INDEX_SPAN) % _INDEX_SPAN, codes // _INDEX_SPAN**2], axis=1)
        return ijk - _INDEX_OFFSET

    def centres(self, codes=None) -> np.ndarray:
        """Voxel centres in m, shape (M, 3)."""
        return self.origin + (self.indices(codes) + 0.5) * self.voxel


def occupancy(p_world, voxel: float, origin=(0.0, 0.0, 0.0)) -> Occupancy:
    """Bin an (N, 3) cloud into cubes of edge ``voxel`` (m) anchored at ``origin`` and count per cube."""
    p_world = point_cloud("p_world", p_world)
    voxel = positive_length("voxel", voxel)
    origin = finite_vector("origin", origin, 3)
    ijk = np.floor((p_world - origin) / voxel)
    if np.abs(ijk).max() >= _INDEX_OFFSET:
        raise InputValueError(f"the points span more than {_INDEX_OFFSET} voxels of {voxel} m from the origin; use a larger voxel")
    ijk = ijk.astype(np.int64) + _INDEX_OFFSET
    codes = ijk[:, 0] + _INDEX_SPAN * ijk[:, 1] + _INDEX_SPAN**2 * ijk[:, 2]
    codes, counts = np.unique(codes, return_counts=True)
    return Occupancy(voxel, origin, codes, counts)


@dataclass(frozen=True)
class HoleReport:
    """Voxels the arm without limits reaches (at least ``min_count`` times) that the real arm never does.

    ``n_considered``: no-limit voxels with >= min_count samples; ``n_holes``: those of them the
    limited cloud never enters; ``n_unexpected``: limited voxels that the no-limit cloud never
    enters at all (impossible in truth, since limits only remove configurations: a non-zero
    value measures sampling noise). Volumes in m³; ``hole_codes`` locate the holes.
    """

    voxel: float
    min_count: int
    n_limited: int
    n_unlimited: int
    n_considered: int
    n_holes: int
    n_unexpected: int
    hole_codes: np.ndarray

    @property
    def volume_holes(self) -> float:
        return self.n_holes * self.voxel**3

    @property
    def fraction_lost(self) -> float:
        """n_holes / n_considered: the share of the (well-sampled) no-limit workspace lost to the limits."""
        return self.n_holes / self.n_considered if self.n_considered else 0.0

    def __str__(self) -> str:
        return tr("{cm:g} cm voxels: {n_unlimited} reached without limits, {n_limited} with; "
                  "of the {n_considered} reached >= {min_count} times without limits, {n_holes} "
                  "({fraction:.2%}, {volume:.4f} m³) are never reached with limits; "
                  "{n_unexpected} reached only with limits (sampling noise)",
                  cm=self.voxel * 100, n_unlimited=self.n_unlimited, n_limited=self.n_limited,
                  n_considered=self.n_considered, min_count=self.min_count, n_holes=self.n_holes,
                  fraction=self.fraction_lost, volume=self.volume_holes, n_unexpected=self.n_unexpected)


def hole_report(limited: Occupancy, unlimited: Occupancy, min_count: int = 1) -> HoleReport:
    """Compare two occupancies on the same voxel grid: the holes the joint limits cause.

    A voxel is a hole when the no-limit cloud enters it at least ``min_count`` times and the
    limited cloud never does. Raising ``min_count`` ignores sparsely sampled voxels (near
    the outer boundary), where "never reached" may only mean "no sample happened to land".
    """
    for name, occ in (("limited", limited), ("unlimited", unlimited)):
        if not isinstance(occ, Occupancy):
            raise InputTypeError(f"{name} must be an Occupancy (from occupancy()), got {type(occ).__name__}")
    if limited.voxel != unlimited.voxel or not np.array_equal(limited.origin, unlimited.origin):
        raise InputValueError(f"both occupancies need the same grid; got voxels {limited.voxel} and {unlimited.voxel} m, "
                         f"origins {limited.origin} and {unlimited.origin}")
    min_count = whole_number("min_count", min_count)
    considered = unlimited.codes[unlimited.counts >= min_count]
    holes = considered[~np.isin(considered, limited.codes, assume_unique=True)]
    unexpected = int((~np.isin(limited.codes, unlimited.codes, assume_unique=True)).sum())
    return HoleReport(limited.voxel, min_count, limited.n_cells, unlimited.n_cells, int(considered.size),
                      int(holes.size), unexpected, holes)
