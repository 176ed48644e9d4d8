"""The 6-axis workspace helpers: statistics with known answers, grids, voxels, holes, FK vs MuJoCo."""

import math

import mujoco
import numpy as np
import pytest

from armbook.fk import KinematicChain, fk_mujoco
from armbook.models import UnknownNameError, load
from armbook.studies.ch05_workspace_6axis import angle_to_radial_deg, body_origin_chain, body_point_from_site, collision_flags, reach_by_direction
from armbook.studies.ch05_workspace_6axis import ball_voxel_count
from armbook.workspace6 import density_grid, expected_in_limit_fraction, hole_report, occupancy, radial_distance, reach_statistics, sample_workspace, slice_mask, wrap_into_limits

RNG = np.random.default_rng(11)


@pytest.fixture(scope="module")
def arm6():
    model, data = load("arm6")
    return model, data, KinematicChain.from_model(model, "end_effector")


def sphere_points(n, radius, centre, rng):
    v = rng.normal(size=(n, 3))
    return centre + radius * v / np.linalg.norm(v, axis=1, keepdims=True)


# --- reach statistics -------------------------------------------------------------------------


def test_reach_statistics_on_two_spheres():
    centre = np.array([0.1, -0.2, 0.3])
    inner, outer = sphere_points(500, 0.2, centre, RNG), sphere_points(1500, 0.5, centre, RNG)
    stats = reach_statistics(np.vstack([inner, outer]), centre, radius=0.3, percentiles=(10, 50, 90))
    assert stats.n == 2000
    assert stats.r_min == pytest.approx(0.2, abs=1e-12) and stats.r_max == pytest.approx(0.5, abs=1e-12)
    assert stats.r_percentiles[10] == pytest.approx(0.2) and stats.r_percentiles[90] == pytest.approx(0.5)
    assert stats.r_percentiles[50] == pytest.approx(0.5)  # 75 % of the points are on the outer sphere
    assert stats.fraction_within == pytest.approx(0.25)
    assert stats.z_min == pytest.approx(centre[2] - 0.5, abs=5e-3) and stats.z_max <= centre[2] + 0.5 + 1e-12
    assert "2,000 points" in str(stats) and "within r <= 0.3000 m" in str(stats)


def test_reach_statistics_exact_values_and_boundary():
    p = np.array([[1.0, 0, 0], [0, 2.0, 0], [0, 0, 3.0], [0, 0, -4.0]])
    stats = reach_statistics(p, np.zeros(3), radius=3.0, percentiles=(0, 100))
    assert (stats.r_min, stats.r_max, stats.z_min, stats.z_max) == (1.0, 4.0, -4.0, 3.0)
    assert stats.r_percentiles == {0.0: 1.0, 100.0: 4.0}
    assert stats.fraction_within == 0.75  # r = 3 exactly counts as inside
    assert reach_statistics(p, np.zeros(3)).fraction_within is None
    np.testing.assert_allclose(radial_distance(p, [0, 0, 3.0]), [math.hypot(1, 3), math.hypot(2, 3), 0, 7])


def test_reach_by_direction_finds_the_farthest_point_per_direction():
    centre = np.array([0.0, 0.0, 1.0])
    p = centre + np.array([[0.3, 0, 0], [0.5, 0, 0], [0, 0.4, 0], [0, 0, -0.2], [0, 0, 0.7]])
    reach = reach_by_direction(p, centre, n_elevation=4, n_azimuth=8)
    assert reach.r_max.shape == reach.counts.shape == (4, 8) and reach.counts.sum() == len(p)
    # +x: azimuth 0 -> column 4; equator -> row 2 (sin el = 0 lies on the edge between rows 1 and 2)
    assert reach.r_max[2, 4] == pytest.approx(0.5) and reach.counts[2, 4] == 2
    assert reach.r_max[2, 6] == pytest.approx(0.4)  # +y: azimuth 90 deg
    assert reach.r_max[0].max() == pytest.approx(0.2) and reach.r_max[3].max() == pytest.approx(0.7)
    assert reach.r_max.sum() == pytest.approx(0.5 + 0.4 + 0.2 + 0.7)


# --- slices and grids -------------------------------------------------------------------------


def test_slice_mask_is_an_open_slab():
    p = np.array([[0, -0.03, 0], [0, -0.02, 0], [0, 0.0, 0], [0, 0.0199, 0], [0, 0.05, 0]])
    assert slice_mask(p, "y", 0.0, 0.02).tolist() == [False, False, True, True, False]
    assert slice_mask(p, 1, 0.05, 0.001).tolist() == [False, False, False, False, True]


def test_density_grid_equals_histogram2d_and_sums_to_the_points_inside():
    p = RNG.uniform(-1, 1, size=(20_000, 3))
    limits = ((-0.5, 0.7), (-0.9, 0.2))
    grid = density_grid(p, ("x", "z"), bins=(12, 7), range=limits)
    reference, a_edges, b_edges = np.histogram2d(p[:, 0], p[:, 2], bins=(12, 7), range=limits)
    np.testing.assert_array_equal(grid.counts, reference)
    np.testing.assert_allclose(grid.a_edges, a_edges)
    np.testing.assert_allclose(grid.b_edges, b_edges)
    inside = (p[:, 0] >= -0.5) & (p[:, 0] <= 0.7) & (p[:, 2] >= -0.9) & (p[:, 2] <= 0.2)
    assert grid.counts.sum() == inside.sum()
    assert grid.extent == (-0.5, 0.7, -0.9, 0.2)
    assert grid.cell_area == pytest.approx(0.1 * (1.1 / 7))
    # default range: every point is counted, also the ones on the upper edges
    assert density_grid(p, ("y", "x"), bins=5).counts.sum() == len(p)


def test_density_grid_puts_edge_points_in_the_last_cell():
    p = np.array([[0.0, 0, 0.0], [1.0, 0, 1.0], [0.5, 0, 0.25]])
    grid = density_grid(p, ("x", "z"), bins=2, range=((0, 1), (0, 1)))
    assert grid.counts.tolist() == [[1, 0], [1, 1]]


# --- voxels and holes -------------------------------------------------------------------------


def test_occupancy_counts_voxels_and_decodes_their_centres():
    p = np.array([[0.01, 0.01, 0.01], [0.015, 0.019, 0.001], [-0.01, 0.01, 0.01], [0.05, -0.05, 0.95]])
    occ = occupancy(p, 0.02)
    assert occ.n_cells == 3 and sorted(occ.counts.tolist()) == [1, 1, 2]
    assert occ.volume == pytest.approx(3 * 0.02**3)
    expected = {(0, 0, 0), (-1, 0, 0), (2, -3, 47)}
    assert {tuple(ijk) for ijk in occ.indices()} == expected
    np.testing.assert_allclose(sorted(occ.centres().tolist()),
                               sorted([[0.01, 0.01, 0.01], [-0.01, 0.01, 0.01], [0.05, -0.05, 0.95]]), atol=1e-12)
    shifted = occupancy(p, 0.02, origin=(0.012, 0, 0))  # another grid anchor splits the first two points
    assert {tuple(ijk) for ijk in shifted.indices()} == {(-1, 0, 0), (0, 0, 0), (-2, 0, 0), (1, -3, 47)}
    np.testing.assert_allclose(shifted.centres()[:, 0] % 0.02, 0.012 + 0.01 - 0.02, atol=1e-12)


def test_hole_report_on_a_constructed_case():
    v = 0.1
    cube = lambda i, j, k, n: np.tile([(i + 0.5) * v, (j + 0.5) * v, (k + 0.5) * v], (n, 1))  # noqa: E731
    unlimited = np.vstack([cube(0, 0, 0, 10), cube(1, 0, 0, 5), cube(2, 0, 0, 1), cube(0, 1, 0, 30)])
    limited = np.vstack([cube(0, 0, 0, 3), cube(5, 5, 5, 1)])  # (5, 5, 5): only with limits, i.e. noise
    occ_lim, occ_free = occupancy(limited, v), occupancy(unlimited, v)
    report = hole_report(occ_lim, occ_free, min_count=1)
    assert (report.n_unlimited, report.n_limited, report.n_considered) == (4, 2, 4)
    assert report.n_holes == 3 and report.n_unexpected == 1
    assert {tuple(ijk) for ijk in occ_free.indices(report.hole_codes)} == {(1, 0, 0), (2, 0, 0), (0, 1, 0)}
    assert report.volume_holes == pytest.approx(3 * v**3) and report.fraction_lost == pytest.approx(0.75)
    strict = hole_report(occ_lim, occ_free, min_count=6)  # only cubes hit >= 6 times without limits count
    assert strict.n_considered == 2 and strict.n_holes == 1
    assert {tuple(ijk) for ijk in occ_free.indices(strict.hole_codes)} == {(0, 1, 0)}
    assert "1 reached only with limits" in str(report)


def test_ball_voxel_count_small_cases():
    v = 1.0
    centre = (0.5, 0.5, 0.5)  # the middle of voxel (0, 0, 0)
    assert ball_voxel_count(centre, 0.4, v) == 1
    assert ball_voxel_count(centre, 0.6, v) == 7  # + the 6 face neighbours at 0.5
    assert ball_voxel_count(centre, 0.8, v) == 19  # + the 12 edge neighbours at 0.707
    assert ball_voxel_count(centre, 0.9, v) == 27  # + the 8 corner neighbours at 0.866
    # centred on a grid corner: per octant the voxels (i, j, k) >= 0 with i² + j² + k² < r²
    assert ball_voxel_count((0, 0, 0), 0.9, v) == 8
    assert ball_voxel_count((0, 0, 0), 1.5, v) == 8 * 7
    assert ball_voxel_count((0, 0, 0), 1.8, v) == 8 * 8
    # points inside a ball only enter voxels the ball touches, and dense points find nearly all of them
    p = np.array([0.3, -0.1, 0.2]) + RNG.uniform(-0.5, 0.5, size=(400_000, 3))
    p = p[np.linalg.norm(p - [0.3, -0.1, 0.2], axis=1) <= 0.5]
    n_touched = ball_voxel_count((0.3, -0.1, 0.2), 0.5, 0.1)
    assert 0.95 * n_touched <= occupancy(p, 0.1).n_cells <= n_touched


# --- sampling -----------------------------------------------------------------------------------


def test_wrap_into_limits():
    lower, upper = np.radians([-170, -155, -63, -190]), np.radians([170, 67, 193, 190])
    Q = np.radians([[175, 0, -100, 0], [-179, 60, 190, 185], [0, 66, -170, -185], [10, 100, 0, 0]])
    Q_wrapped, inside = wrap_into_limits(Q, lower, upper)
    assert inside.tolist() == [False, False, True, False]
    np.testing.assert_allclose(np.degrees(Q_wrapped[2]), [0, 66, 190, -185])  # -170 deg is +190 deg for J3
    np.testing.assert_allclose(np.cos(Q_wrapped), np.cos(Q), atol=1e-12)  # whole turns only
    np.testing.assert_allclose(np.sin(Q_wrapped), np.sin(Q), atol=1e-12)
    assert np.all(Q_wrapped >= lower) and np.all(Q_wrapped < lower + 2 * np.pi)
    many = RNG.uniform(-10, 10, size=(1000, 4))
    _, inside = wrap_into_limits(many[:, 3:], lower[3:], upper[3:])
    assert inside.all()  # J4's range of 380 deg holds every angle


def test_sample_workspace_subset_is_uniform_and_in_limits(arm6):
    _, _, chain = arm6
    sample = sample_workspace(chain, 60_000, seed=3)
    frac = sample.n_limited / sample.n
    expected = expected_in_limit_fraction(chain)
    assert abs(frac - expected) < 4 * math.sqrt(expected * (1 - expected) / sample.n)
    q = sample.q_limited
    assert np.all(q >= chain.lower) and np.all(q <= chain.upper)
    np.testing.assert_allclose(chain.fk_batch(q), sample.p_limited, atol=1e-12)  # wrapping keeps the pose
    again = sample_workspace(chain, 60_000, seed=3)
    np.testing.assert_array_equal(again.p_world, sample.p_world)


def test_batched_fk_equals_mj_kinematics_on_in_limit_samples(arm6):
    """The issue's test: 200 random rows of a 100k in-limit sample against MuJoCo, to 1e-12 m."""
    model, data, chain = arm6
    Q = chain.sample_q(100_000, np.random.default_rng(2024))
    p_world, R_world = chain.fk_batch(Q, with_rotation=True)
    assert p_world.shape == (100_000, 3)
    for k in np.random.default_rng(7).choice(len(Q), 200, replace=False):
        data.qpos[:6] = Q[k]
        mujoco.mj_kinematics(model, data)
        assert np.abs(data.site_xpos[model.site("end_effector").id] - p_world[k]).max() < 1e-12
        assert np.abs(data.site_xmat[model.site("end_effector").id].reshape(3, 3) - R_world[k]).max() < 1e-12


def test_wrist_centre_two_ways_equals_mujoco(arm6):
    model, data, chain = arm6
    Q = chain.sample_q(300, RNG)
    p_tool, R_tool = chain.fk_batch(Q, with_rotation=True)
    p_from_site = body_point_from_site(chain, p_tool, R_tool)
    p_from_chain = body_origin_chain(chain).fk_batch(Q)
    link4 = model.body("link4").id
    for k in range(0, 300, 15):
        fk_mujoco(model, data, chain, Q[k])
        assert np.abs(data.xpos[link4] - p_from_site[k]).max() < 1e-12
        assert np.abs(data.xpos[link4] - p_from_chain[k]).max() < 1e-12
    # a point fixed in link6: the tool site itself comes back
    np.testing.assert_allclose(body_point_from_site(chain, p_tool, R_tool, chain.p_body_site), p_tool, atol=1e-15)
    assert np.all(np.abs(np.linalg.norm(p_tool - p_from_site, axis=1) - 0.115) < 1e-12)


def test_angle_to_radial():
    p = np.array([[1.0, 0, 0], [0, 2.0, 0], [0, 0, 1.0]])
    d = np.array([[1.0, 0, 0], [0, -1.0, 0], [1.0, 0, 1.0]])
    np.testing.assert_allclose(angle_to_radial_deg(p, d, np.zeros(3)), [0.0, 180.0, 45.0])


def test_collision_flags_on_known_poses(arm6):
    model, data, chain = arm6
    Q = np.radians([[0, 0, 0, 0, 0, 0],      # zero pose: free (the block rests on the floor, ignored)
                    [0, -150, 0, 0, 0, 0],   # leaning forward into the floor and the pedestal
                    [0, -100, -60, 0, 0, 0]])  # folded onto the turret, above the floor
    flags = collision_flags(model, data, chain, Q)
    assert flags.floor.tolist() == [False, True, False]
    assert flags.self_contact.tolist() == [False, True, True]
    assert flags.free.tolist() == [True, False, False]
    assert collision_flags(model, data, chain, Q[:1], ignore_bodies=()).floor.tolist() == [True]  # the block


# --- bad input ----------------------------------------------------------------------------------


@pytest.mark.parametrize("p", [np.zeros((5, 2)), np.zeros(3), np.zeros((0, 3)), [[0, 0, np.nan]], [[0, np.inf, 0]]])
def test_bad_point_clouds(p):
    with pytest.raises(ValueError, match="p_world"):
        reach_statistics(p, np.zeros(3))
    with pytest.raises(ValueError, match="p_world"):
        occupancy(p, 0.02)
    with pytest.raises(ValueError, match="p_world"):
        density_grid(p)


def test_bad_arguments():
    p = RNG.uniform(-1, 1, size=(100, 3))
    with pytest.raises(ValueError, match="p_base"):
        reach_statistics(p, [0, 0])
    with pytest.raises(ValueError, match="radius"):
        reach_statistics(p, np.zeros(3), radius=-1)
    with pytest.raises(ValueError, match="percentiles"):
        reach_statistics(p, np.zeros(3), percentiles=(50, 101))
    with pytest.raises(ValueError, match="axis"):
        slice_mask(p, "w", 0.0, 0.1)
    with pytest.raises(ValueError, match="axis"):
        slice_mask(p, 3, 0.0, 0.1)
    with pytest.raises(ValueError, match="half_width"):
        slice_mask(p, "y", 0.0, 0.0)
    with pytest.raises(ValueError, match="value"):
        slice_mask(p, "y", np.nan, 0.1)
    with pytest.raises(ValueError, match="bins"):
        density_grid(p, bins=0)
    with pytest.raises(ValueError, match="bins"):
        density_grid(p, bins=(10, -1))
    with pytest.raises(ValueError, match="bins"):
        density_grid(p, bins=(10, 2.5))
    with pytest.raises(ValueError, match="two different axes"):
        density_grid(p, plane=("x", "x"))
    with pytest.raises(ValueError, match="plane"):
        density_grid(p, plane="xz")
    with pytest.raises(ValueError, match="min <= max"):
        density_grid(p, range=((1, 0), (0, 1)))
    with pytest.raises(ValueError, match="range"):
        density_grid(p, range=((0, np.nan), (0, 1)))
    with pytest.raises(ValueError, match="voxel"):
        occupancy(p, 0.0)
    with pytest.raises(ValueError, match="larger voxel"):
        occupancy(p * 1e4, 1e-3)
    with pytest.raises(ValueError, match="n_azimuth"):
        reach_by_direction(p, np.zeros(3), n_azimuth=0)


def test_bad_hole_report_and_sampling_input(arm6):
    _, _, chain = arm6
    p = RNG.uniform(-1, 1, size=(100, 3))
    a, b = occupancy(p, 0.1), occupancy(p, 0.2)
    with pytest.raises(ValueError, match="same grid"):
        hole_report(a, b)
    with pytest.raises(ValueError, match="same grid"):
        hole_report(a, occupancy(p, 0.1, origin=(0.05, 0, 0)))
    with pytest.raises(ValueError, match="min_count"):
        hole_report(a, a, min_count=0)
    with pytest.raises(TypeError, match="Occupancy"):
        hole_report(p, a)
    with pytest.raises(ValueError, match="n must be a whole number >= 1"):
        sample_workspace(chain, 0, seed=1)
    with pytest.raises(ValueError, match="n"):
        sample_workspace(chain, 10.5, seed=1)
    with pytest.raises(ValueError, match="upper"):
        wrap_into_limits(np.zeros((2, 2)), [0, 0], [1, -1])
    with pytest.raises(ValueError, match="finite"):
        wrap_into_limits([[np.nan, 0]], [0, 0], [1, 1])
    with pytest.raises(ValueError, match="shape"):
        wrap_into_limits(np.zeros((2, 3)), [0, 0], [1, 1])
    with pytest.raises(ValueError, match="R_world_site"):
        body_point_from_site(chain, p, np.zeros((99, 3, 3)))
    with pytest.raises(ValueError, match="d_world"):
        angle_to_radial_deg(p, p[:10], np.zeros(3))
    with pytest.raises(ValueError, match="undefined"):
        angle_to_radial_deg(np.zeros((1, 3)), np.ones((1, 3)), np.zeros(3))


def test_bad_collision_input(arm6):
    model, data, chain = arm6
    with pytest.raises(ValueError, match="shape"):
        collision_flags(model, data, chain, np.zeros((2, 5)))
    with pytest.raises(ValueError, match="finite"):
        collision_flags(model, data, chain, np.full((1, 6), np.nan))
    with pytest.raises(UnknownNameError):
        collision_flags(model, data, chain, np.zeros((1, 6)), ignore_bodies=("no_such_body",))


def test_sampling_a_chain_with_a_slide_is_refused():
    model, _ = load("arm6")
    # the finger is on a slide: a chain to a site on it would include one; build one by hand instead
    chain = KinematicChain.from_model(model, "end_effector")
    from dataclasses import replace

    from armbook.joints import Joint

    slide = Joint("finger_left", "slide", 0, 0, 0.0, 0.03, True)
    with pytest.raises(ValueError, match="hinges only"):
        sample_workspace(replace(chain, joints=chain.joints[:5] + (slide,)), 10, seed=1)


# --- the demo -----------------------------------------------------------------------------------


def test_compare_map_categories():
    from armbook.studies.ch05_workspace_6axis import BOTH, LOST, NEITHER, ONLY_LIMITED, UNSURE, compare_map
    from armbook.workspace6 import DensityGrid

    edges = np.linspace(0, 1, 3)
    lim = DensityGrid(np.array([[0, 4], [0, 0]]), edges, edges, ("x", "z"))
    free = DensityGrid(np.array([[0, 9], [9, 2]]), edges, edges, ("x", "z"))
    assert compare_map(lim, free, 5).tolist() == [[NEITHER, BOTH], [LOST, UNSURE]]
    assert compare_map(free, lim, 5).tolist() == [[NEITHER, BOTH], [ONLY_LIMITED, ONLY_LIMITED]]
