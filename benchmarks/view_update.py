"""Benchmark: one slider update of a MuJoCo view, CPU-friendly scene vs MuJoCo's defaults.

    .venv/bin/python benchmarks/view_update.py [--n 200]

A "slider update" is what happens when a reader drags a joint slider: the slider value is
written to qpos, kinematics are recomputed, a 320x240 frame is rendered and JPEG-encoded
into the Image widget. Both variants are measured in this one run and printed as a ratio;
nothing is asserted about absolute times (the machines are shared and noisy).

The "MuJoCo defaults" variant restores what the book's models switch off: 4x multisampling,
a 4096 shadow map, shadow-casting lights, and the renderer's shadow and reflection flags.
"""

from __future__ import annotations

import statistics

import armbook  # noqa: F401  (chooses MUJOCO_GL before mujoco is imported)
import mujoco

from _timing import cycle_slider_times_ms, machine_line, parse_n
from armbook.models import load
from armbook.sliders import JointSliders
from armbook.view import MujocoView

TARGET_MS = 15.0


def with_default_visuals(model: mujoco.MjModel) -> mujoco.MjModel:
    """Put back MuJoCo's default, GPU-minded visual settings on a model."""
    model.vis.quality.offsamples = 4
    model.vis.quality.shadowsize = 4096
    model.light_castshadow[:] = 1
    return model


def median_slider_update_ms(model_name: str, camera: str, cpu_friendly: bool, n: int, seed: int = 0) -> float:
    """Median time in ms of ``n`` slider moves driving a view of ``model_name``."""
    model, data = load(model_name)
    if not cpu_friendly:
        with_default_visuals(model)
    view = MujocoView(model, data, camera=camera, cpu_friendly=cpu_friendly)
    if not cpu_friendly:
        view.renderer.scene.flags[mujoco.mjtRndFlag.mjRND_SHADOW] = 1
        view.renderer.scene.flags[mujoco.mjtRndFlag.mjRND_REFLECTION] = 1
    panel = JointSliders(model, data, view=view)
    times = cycle_slider_times_ms(list(panel.sliders.values()), n, seed)  # after 5 warm-up moves
    view.close()
    return statistics.median(times)


def main() -> None:
    n = parse_n(__doc__, 200, "slider moves per variant")
    print(machine_line())
    print(f"median of {n} slider updates (set qpos, kinematics, render 320x240, JPEG encode):")
    print(f"{'model':<14}{'cpu-friendly':>14}{'mujoco defaults':>18}{'ratio':>9}")
    over = []
    for model_name, camera in available_views():
        fast = median_slider_update_ms(model_name, camera, True, n)
        slow = median_slider_update_ms(model_name, camera, False, n)
        print(f"{model_name:<14}{fast:>11.2f} ms{slow:>15.2f} ms{slow / fast:>8.1f}x")
        if fast > TARGET_MS:
            over.append(model_name)
    print(f"target: cpu-friendly median <= {TARGET_MS:.0f} ms: " + (f"NOT met ({', '.join(over)})" if over else "met"))


def available_views() -> list[tuple[str, str]]:
    """(model, camera) pairs that the chapters show."""
    views = [("planar_2link", "side"), ("planar_3link", "side")]
    if "arm6" in armbook.available_models():
        views.append(("arm6", "iso"))
    return views


if __name__ == "__main__":
    main()
