"""Blitted plots (FigureView.set_moving): every picture a slider makes is, pixel for pixel, the
full drawing of the same figure.

Each demo is driven like a reader would drive it; after every move the canvas holds the blitted
picture, which is compared with a full redraw of the figure. A full redraw throws the kept
background away, so each comparison follows a second, uncompared move: the one that is compared
starts from the kept background (the path a real drag takes), not from a fresh one.
"""

from __future__ import annotations

import numpy as np
from armbook.plots import FigureView
from matplotlib.patches import Circle


def assert_blit_is_full_draw(view: FigureView, where: str) -> None:
    blitted = np.asarray(view.canvas.buffer_rgba()).copy()
    view.render(full=True)
    full = np.asarray(view.canvas.buffer_rgba())
    differ = int((blitted != full).any(axis=-1).sum())
    assert differ == 0, f"{where}: {differ} pixels of the blitted picture differ from the full drawing"


def drive(demo, view: FigureView, moves: list[tuple[str, float]], extra: dict | None = None) -> None:
    """Make each move twice over (an uncompared move, then the compared one) and compare."""
    for name, value in moves:
        control = demo.controls[name]
        control.value = 0.5 * (control.value + value)  # the uncompared move, halfway
        control.value = value
        assert_blit_is_full_draw(view, f"{name} = {value}")
        for other, v in (extra or {}).items():  # a change of the figure's static part
            demo.controls[other].value = v


def test_blitting_redraws_only_the_moving_artists_and_matches_a_full_draw():
    view = FigureView(figsize=(3.0, 3.0))
    ax = view.ax
    ax.set_xlim(0, 1)
    ax.set_ylim(0, 1)
    ax.plot([0, 1], [0.5, 0.5], label="fixed")
    (dot,) = ax.plot([], [], "o", ms=9, label="dot")
    title = ax.set_title("")
    ax.legend(loc="lower left")  # drawn over the dot when the dot comes near it
    view.set_moving(dot, title)
    assert dot.get_animated() and title.get_animated()
    for x, y in [(0.5, 0.5), (0.1, 0.1), (0.12, 0.08), (0.9, 0.95), (1.0, 0.0), (0.0, 1.0), (0.5, 0.52)]:
        dot.set_data([x], [y])
        title.set_text(f"({x:.2f}, {y:.2f})")
        view.refresh()
        assert_blit_is_full_draw(view, f"dot at ({x}, {y})")
    (arm,) = ax.plot([], [], "-o", lw=3, ms=5)  # a moving polyline too, and random places
    view.set_moving(arm, dot, title)
    rng = np.random.default_rng(11)
    for k in range(40):
        arm.set_data(*rng.uniform(-0.1, 1.1, (2, 3)))
        dot.set_data(*rng.uniform(-0.05, 1.05, (2, 1)))
        view.refresh()
        if k % 2:  # every other picture starts from the kept background
            assert_blit_is_full_draw(view, f"random move {k}")
    png = bytes(view.image.value)
    assert png.startswith(b"\x89PNG")
    ax.add_patch(Circle((0.5, 0.5), 0.3, alpha=0.3))  # a change outside the moving artists
    dot.set_data([0.3], [0.3])
    view.refresh(static="with a circle")
    assert_blit_is_full_draw(view, "after a new static part")


def test_annulus_explorer():
    from armbook.demos.workspace import annulus_explorer

    demo = annulus_explorer(0.3, 0.25, point=(0.4, 0.2))
    moves = [("x", -0.6), ("z", -0.55), ("x", -0.7), ("z", 0.9), ("x", 0.95), ("z", -0.95), ("x", 0.05)]
    drive(demo, demo.plot.view, moves)
    drive(demo, demo.plot.view, [("L1", 0.45), ("L2", 0.1), ("x", -0.5)], extra={"z": -0.6})


def test_sweep_explorer():
    from armbook.demos.singularity import sweep_explorer

    demo = sweep_explorer(eps=0.01)
    drive(demo, demo.curves.view, [("eps", 1e-4), ("eps", 0.3), ("eps", 1.0), ("lam", 0.05), ("eps", 0.002)])


def test_follow_target():
    from armbook.demos.ik import follow_target

    demo = follow_target(start=(-0.35, 0.15, 0.30))
    drive(demo, demo.plot.view, [("x", 0.3), ("z", 0.9), ("y", -0.8), ("x", -0.1)])
    demo.view.close()


def test_self_motion_explorer():
    from armbook.demos.redundancy import self_motion_explorer

    demo = self_motion_explorer()
    s = demo.controls["s"]
    drive(demo, demo.plot.view, [("s", v) for v in np.linspace(s.min, s.max, 6)])
    demo.view.close()


def test_slice_explorer():
    from armbook.demos.workspace6 import slice_explorer
    from armbook.fk import KinematicChain
    from armbook.models import load
    from armbook.workspace6 import sample_workspace

    chain = KinematicChain.from_model(load("arm6")[0], "end_effector")
    sample = sample_workspace(chain, 40_000, seed=8)
    demo = slice_explorer(sample.p_limited, sample.q_limited, sample.p_world, np.array([0.0, 0.0, 0.32]), 0.6566)
    view = demo.explorer.view
    drive(demo, view, [("slice", 0.3), ("slice", -0.4), ("slice", 0.95)])
    demo.controls["plane"].value = "xy"
    demo.controls["arm"].value = "with limits"
    drive(demo, view, [("slice", 0.6), ("slice", 0.1)])


def test_pick_place_time_cursor():
    from armbook.demos.pick_place import pick_place_panel

    demo = pick_place_panel()
    t = demo.controls["t"]
    drive(demo, demo.panel.plots.view, [("t", round(v, 1)) for v in np.linspace(0.0, t.max, 5)])
    demo.view.close()
