"""Slider-to-picture latency as the reader feels it: real JupyterLab (default settings) in Chromium.

For a MuJoCo view (chapter 1's arm explorer, slider j1) and a plot-driven demo (chapter 4's
annulus explorer, slider x), press the slider's arrow key once and time until the new frame
is in the page, 20 times each, one step at a time; print the median and the spread, with the
machine's load while it ran.

    .venv/bin/python benchmarks/lab_latency.py [--moves 20]
"""

from __future__ import annotations

import argparse
import os
import shutil
import statistics
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))

from browser import CHROMIUM_ARGS, chromium_path  # noqa: E402
from lab import LabPage, jupyterlab, shut_down_kernels  # noqa: E402

CASES = [  # (what, notebook, demo index, slider label)
    ("MuJoCo view (ch. 1 arm explorer, j1)", "01_anatomy.ipynb", 0, "j1 [deg]"),
    ("plot-driven demo (ch. 4 annulus explorer, x)", "04_workspace.ipynb", 0, "x [m]"),
]


def slider_index(page: LabPage, demo, label: str) -> int:
    labels = demo.evaluate("out => Array.from(out.querySelectorAll('.widget-slider .widget-label'))"
                           ".map(e => e.innerText.trim())")
    if label not in labels:
        raise SystemExit(f"no slider {label!r} in the demo; it has {labels}")
    return labels.index(label)


def measure(browser, url: str, notebook: str, demo_index: int, label: str, moves: int) -> list[float]:
    page = LabPage(browser, url, notebook)
    try:
        page.run_all()
        demo = page.demos().nth(demo_index)
        demo.scroll_into_view_if_needed()
        k = slider_index(page, demo, label)
        key = "ArrowLeft" if page.slider_position(demo, k) > 0.5 else "ArrowRight"
        page.step(demo, "slider", k, key)  # warm-up: the first move also fills caches
        seconds = []
        for _ in range(moves):
            step = page.step(demo, "slider", k, key)
            if not step.arrived:
                raise SystemExit(f"{notebook}: the picture did not follow slider {label!r}")
            seconds.append(step.seconds)
        if page.log_console_count():
            raise SystemExit(f"{notebook}: the Log Console has messages:\n{page.log_console_text()}")
        return seconds
    finally:
        page.close()
        shut_down_kernels(url)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--moves", type=int, default=20, help="slider steps per demo (default 20)")
    args = parser.parse_args(argv)
    if args.moves < 1:
        parser.error("--moves must be at least 1")
    executable = chromium_path()
    if executable is None:
        raise SystemExit("Chromium is needed: sudo apt-get install chromium")
    from playwright.sync_api import sync_playwright

    load_before = os.getloadavg()
    rows = []
    with jupyterlab() as url, sync_playwright() as p:
        browser = p.chromium.launch(executable_path=executable, args=CHROMIUM_ARGS)
        for what, notebook, demo_index, label in CASES:
            s = measure(browser, url, notebook, demo_index, label, args.moves)
            rows.append((what, statistics.median(s), min(s), max(s)))
        browser.close()
    load_after = os.getloadavg()
    print(f"slider-to-picture latency in JupyterLab (default settings), {args.moves} single steps each, "
          f"headless Chromium {shutil.which('chromium') or executable}")
    print(f"machine load (1-min average) before {load_before[0]:.2f}, after {load_after[0]:.2f}; "
          f"{os.cpu_count()} cores")
    print("| demo | median | min | max |\n|---|---|---|---|")
    for what, median, lo, hi in rows:
        print(f"| {what} | {1e3 * median:.0f} ms | {1e3 * lo:.0f} ms | {1e3 * hi:.0f} ms |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
