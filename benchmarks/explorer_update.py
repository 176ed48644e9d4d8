"""Benchmark: one slider move of chapter 1's arm explorer, end to end.

    .venv/bin/python benchmarks/explorer_update.py [--n 200]

One "update" is what a reader's drag costs: the slider value goes through JointSliders (or
the gripper slider) into qpos, MuJoCo recomputes the kinematics, the 320x240 "iso" frame is
rendered with the wrist-axis overlay and JPEG-encoded into the Image widget, and the TCP
readout (position, quaternion, rotation matrix) is rewritten. The sliders are picked in
turn (j1..j6, gripper) and set to seeded random values. Prints the median in ms; the target
is a median of at most 15 ms. Nothing is asserted (the machines are shared and noisy).
"""

from __future__ import annotations

import statistics

import armbook  # noqa: F401  (chooses MUJOCO_GL before mujoco is imported)

from _timing import demo_slider_times_ms, machine_line, parse_n
from armbook.demos.anatomy import arm_explorer

TARGET_MS = 15.0


def main() -> None:
    n = parse_n(__doc__, 200, "slider moves to time")
    times = demo_slider_times_ms(arm_explorer, n)
    median = statistics.median(times)
    print(machine_line())
    print(f"arm explorer (arm6, camera iso, 320x240): {n} slider moves "
          "(slider -> qpos -> kinematics -> render -> JPEG -> readout)")
    print(f"median {median:.2f} ms, min {min(times):.2f} ms, max {max(times):.2f} ms")
    print(f"target: median <= {TARGET_MS:.0f} ms: {'met' if median <= TARGET_MS else 'NOT met'}")


if __name__ == "__main__":
    main()
