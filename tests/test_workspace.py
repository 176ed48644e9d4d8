"""The 2-link workspace, FK and closed-form IK: properties over many random points."""

import math

import mujoco
import numpy as np
import pytest

from armbook.fk import KinematicChain
from armbook.models import UnknownNameError, load_model
from armbook.planar import fk_2link, ik_2link, planar_chain_points
from armbook.workspace import annulus_radii, is_reachable_2link, quick_distance_test, raster_2link, reach_bound, reach_report

RNG = np.random.default_rng(20261213)


def test_radii():
    r_min, r_max = annulus_radii(0.3, 0.25)
    assert math.isclose(r_min, 0.05) and math.isclose(r_max, 0.55)
    assert annulus_radii(0.25, 0.3) == annulus_radii(0.3, 0.25)


@pytest.mark.parametrize("L", [0.0, -0.1, math.nan, math.inf])
def test_bad_link_lengths(L):
    with pytest.raises(ValueError, match="L1"):
        annulus_radii(L, 0.25)
    with pytest.raises(ValueError, match="L2"):
        reach_report((0.1, 0.1), 0.3, L)


def test_non_numeric_length():
    with pytest.raises(TypeError, match="L1"):
        annulus_radii("long", 0.25)


@pytest.mark.parametrize("p", [(math.nan, 0.0), (0.1,), (0.1, 0.2, 0.3), [[0.1, 0.2]]])
def test_bad_points(p):
    with pytest.raises(ValueError, match="p"):
        reach_report(p, 0.3, 0.25)


def test_chapter_examples():
    expected = {(0.4, 0.2): True, (0.6, 0.0): False, (0.1, 0.05): True, (0.0, 0.0): False}
    for p, ok in expected.items():
        assert is_reachable_2link(p, 0.3, 0.25) is ok
    assert "too far" in reach_report((0.6, 0.0), 0.3, 0.25).reason
    assert "too close" in reach_report((0.0, 0.0), 0.3, 0.25).reason


def test_every_fk_tip_is_in_the_annulus():
    for _ in range(2000):
        L1, L2 = RNG.uniform(0.05, 1.0, 2)
        q = RNG.uniform(-math.pi, math.pi, 2)
        assert is_reachable_2link(fk_2link(q, L1, L2), L1, L2)


def test_ik_solutions_reproduce_the_target_by_fk():
    for _ in range(2000):
        L1, L2 = RNG.uniform(0.05, 1.0, 2)
        r = RNG.uniform(abs(L1 - L2), L1 + L2)
        phi = RNG.uniform(-math.pi, math.pi)
        target = r * np.array([math.sin(phi), math.cos(phi)])
        result = ik_2link(target, L1, L2)
        assert result.reachable and len(result.solutions) == 2
        for q in result.solutions.values():
            assert np.linalg.norm(fk_2link(q, L1, L2) - target) < 1e-9
            assert np.all(np.abs(q) <= math.pi + 1e-12)
        qa, qb = result.solutions.values()
        assert qa[1] >= 0 >= qb[1]


def test_ik_unreachable_is_an_honest_failure():
    for target in [(0.6, 0.0), (0.0, 0.01), (-2.0, 3.0)]:
        result = ik_2link(target, 0.3, 0.25)
        assert not result.reachable and result.solutions == {}
        assert "m" in result.reason
    with pytest.raises(ValueError):
        ik_2link((math.nan, 0.1), 0.3, 0.25)


def test_boundary_points_count_as_reachable():
    tip = fk_2link([0.7, 0.0], 0.3, 0.25)  # fully stretched
    assert is_reachable_2link(tip, 0.3, 0.25)
    (qa, qb) = ik_2link(tip, 0.3, 0.25).solutions.values()
    np.testing.assert_allclose(qa, qb, atol=1e-6)


def test_fk_formula_and_chain_points():
    q = np.radians([45.0, -30.0])
    np.testing.assert_allclose(fk_2link(q, 0.3, 0.3), [0.3 * math.sin(q[0]) + 0.3 * math.sin(q.sum()),
                                                        0.3 * math.cos(q[0]) + 0.3 * math.cos(q.sum())])
    pts = planar_chain_points([0.1, 0.2, 0.3], [0.3, 0.3, 0.3])
    assert pts.shape == (4, 2)
    np.testing.assert_allclose(np.linalg.norm(np.diff(pts, axis=0), axis=1), 0.3)
    with pytest.raises(ValueError, match="q must have shape"):
        planar_chain_points([0.1, 0.2], [0.3, 0.3, 0.3])


def test_quick_distance_test_only_proves_unreachability():
    assert quick_distance_test((0.6, 0.0), (0, 0), [0.3, 0.25]).certainly_unreachable
    inside_hole = quick_distance_test((0.02, 0.0), (0, 0), [0.3, 0.25])
    assert not inside_hole.certainly_unreachable and "not ruled out" in str(inside_hole)
    assert not is_reachable_2link((0.02, 0.0), 0.3, 0.25)
    # 3-D targets and an offset base work the same way
    assert quick_distance_test((1.0, 1.0, 1.0), (1.0, 1.0, 0.0), [0.5, 0.6]).distance == 1.0


def test_quick_distance_test_bad_input():
    with pytest.raises(ValueError, match="p_base"):
        quick_distance_test((0.1, 0.2), (0.0, 0.0, 0.0), [0.3])
    with pytest.raises(ValueError, match="link length 2"):
        quick_distance_test((0.1, 0.2), (0.0, 0.0), [0.3, -0.1])
    with pytest.raises(ValueError, match="p_target"):
        quick_distance_test((math.nan, 0.2), (0.0, 0.0), [0.3])


def test_raster_covers_the_joint_box():
    path = raster_2link(500)
    assert path.shape == (500, 2)
    assert path[:, 0].min() == pytest.approx(-math.pi) and path[:, 0].max() == pytest.approx(math.pi, abs=0.05)
    assert path[0, 1] == pytest.approx(-math.pi) and path[-1, 1] == pytest.approx(math.pi)
    with pytest.raises(ValueError):
        raster_2link(1)


# --- the reach bound of any arm -----------------------------------------------------------------


def test_reach_bound_reads_the_shoulder_and_the_lengths_from_the_model():
    model = load_model("arm6")
    bound = reach_bound(model, "end_effector")
    assert bound.joint == "j2"  # J2 lies on the J1 axis: the last anchor that stays put
    np.testing.assert_allclose(bound.p_world, [0.0, 0.0, 0.32], atol=1e-12)
    np.testing.assert_allclose(bound.lengths, [0.26, math.hypot(0.28, 0.03), 0.115], atol=1e-12)  # arm6.xml's offsets
    assert bound.radius == pytest.approx(sum(bound.lengths))
    planar = reach_bound(load_model("planar_3link"), "tip")
    assert planar.joint == "j1"
    np.testing.assert_allclose(planar.lengths, [0.3, 0.3, 0.3], atol=1e-12)


def test_reach_bound_holds_over_random_configurations_and_is_nearly_reached():
    model = load_model("arm6")
    bound = reach_bound(model, "end_effector")
    chain = KinematicChain.from_model(model, "end_effector")
    r = np.linalg.norm(chain.fk_batch(chain.sample_q(5000, np.random.default_rng(5))) - bound.p_world, axis=1)
    assert r.max() <= bound.radius + 1e-12
    assert r.max() > 0.9 * bound.radius


def test_reach_bound_quick_test_and_distance():
    bound = reach_bound(load_model("arm6"))
    far = bound.p_world + np.array([bound.radius + 0.01, 0.0, 0.0])
    assert bound.distance(far) == pytest.approx(bound.radius + 0.01)
    assert bound.quick_test(far).certainly_unreachable
    assert not bound.quick_test(bound.p_world + 0.1).certainly_unreachable


def test_reach_bound_counts_a_slide_travel_and_refuses_bad_input():
    slider = mujoco.MjModel.from_xml_string("""
        <mujoco><worldbody><body><joint name="rail" type="slide" axis="1 0 0" range="-0.2 1"/>
        <geom size="0.1"/><body pos="0 0 0.5"><joint name="j" axis="0 1 0"/><geom size="0.1"/>
        <site name="tip" pos="0 0 0.3"/></body></body></worldbody></mujoco>""")
    bound = reach_bound(slider, "tip")
    assert bound.joint == "rail" and sorted(bound.lengths) == pytest.approx([0.3, 0.5, 1.0])
    with pytest.raises(UnknownNameError):
        reach_bound(load_model("arm6"), "no_such_site")
    with pytest.raises(TypeError, match="MjModel"):
        reach_bound("arm6")


def test_annulus_radii_chain_generalises_the_two_link_ring():
    from armbook.workspace import annulus_radii, annulus_radii_chain

    assert annulus_radii_chain([0.3, 0.25]) == pytest.approx(annulus_radii(0.3, 0.25))
    assert annulus_radii_chain([0.3, 0.45, 0.1]) == pytest.approx((0.05, 0.85))
    assert annulus_radii_chain([0.2, 0.2, 0.2]) == pytest.approx((0.0, 0.6))  # no link beats the others: no hole
    rng = np.random.default_rng(3)
    r = np.linalg.norm([planar_chain_points(q, [0.5, 0.2, 0.15])[-1] for q in rng.uniform(-np.pi, np.pi, (3000, 3))], axis=1)
    assert 0.15 - 1e-12 <= r.min() < 0.16 and 0.84 < r.max() <= 0.85 + 1e-12


@pytest.mark.parametrize("bad,err", [([0.3, -0.1], ValueError), ("0.3", TypeError), ([], ValueError), (0.3, ValueError)])
def test_annulus_radii_chain_rejects_bad_lengths(bad, err):
    from armbook.errors import ArmbookError
    from armbook.workspace import annulus_radii_chain

    with pytest.raises(err) as info:
        annulus_radii_chain(bad)
    assert isinstance(info.value, ArmbookError) and "lengths" in str(info.value)
