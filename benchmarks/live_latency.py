"""The live views of the HTML book in headless Chromium, opened from disk with the network off:
load-to-live time and slider-to-pixels latency.

For each case (a page and one of its live demos), open the page ``--loads`` times in a fresh
browser context and time from navigation start to "every live view ready" (MuJoCo compiled,
the model loaded, the first frame drawn); then move one slider ``--moves`` times, one step
each, and time from the input event to the new pixels in the canvas (``gl.readPixels`` waits
for the GPU, here SwiftShader on the CPU) and to the next animation frame. Prints medians and
the spread, the bundle's size and the machine's load.

    .venv/bin/python benchmarks/live_latency.py [--moves 50] [--loads 5] [--out DIR]
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))

from browser import CHROMIUM_ARGS, chromium_path  # noqa: E402

CASES = [  # (what, demo function, slider)
    ("joint slider, MuJoCo FK view (ch. 1 arm explorer, j2)", "arm_explorer", "j2"),
    ("joint slider with σ / manipulability readout (ch. 6, j3)", "arm6_jacobian_demo", "j3"),
    ("target slider, DLS IK in the browser (ch. 8, x)", "follow_target", "x"),
]

MOVES_JS = """async ([k, name, moves]) => {
  const root = document.querySelectorAll('.armbook-live')[k];
  const input = root.querySelector(`input[data-name="${name}"]`);
  const canvas = root.querySelector('canvas');
  const gl = canvas.getContext('webgl2') || canvas.getContext('webgl');
  const px = new Uint8Array(4);
  const lo = Number(input.min), hi = Number(input.max), step = Number(input.step);
  let v = Number(input.value);
  const pixels = [], frames = [];
  for (let i = 0; i < moves; i++) {
    v = v + step * 4 > hi ? lo : v + step * 4;
    const t0 = performance.now();
    input.value = v; input.dispatchEvent(new Event('input'));
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
    pixels.push(performance.now() - t0);
    await new Promise(r => requestAnimationFrame(() => { frames.push(performance.now() - t0); r(); }));
  }
  return {pixels, frames, update: armbookLive.demos[k].lastUpdateMs};
}"""


def spread(xs: list[float]) -> str:
    xs = sorted(xs)
    return f"median {statistics.median(xs):.2f} ms (min {xs[0]:.2f}, p90 {xs[int(0.9 * (len(xs) - 1))]:.2f})"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--moves", type=int, default=50)
    parser.add_argument("--loads", type=int, default=5)
    parser.add_argument("--out", type=Path, default=None, help="an exported book to use (default: build one)")
    args = parser.parse_args(argv)
    executable = chromium_path()
    if executable is None:
        raise SystemExit("Chromium not found (sudo apt-get install chromium)")
    from playwright.sync_api import sync_playwright

    from armbook.export import build_book
    from armbook.live import BUNDLE

    sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
    from test_live_html import page_of

    tmp = tempfile.TemporaryDirectory(prefix="armbook-live-bench-")
    book = args.out or Path(tmp.name)
    if args.out is None:
        build_book(book)
    print(f"bundle {(book / '_static' / BUNDLE).stat().st_size / 1e6:.2f} MB (once per book, in _static); "
          f"book {sum(p.stat().st_size for p in book.rglob('*') if p.is_file()) / 1e6:.1f} MB in all")
    load_before = os.getloadavg()
    with sync_playwright() as p:
        browser = p.chromium.launch(executable_path=executable, args=CHROMIUM_ARGS)
        for what, demo, slider in CASES:
            url = (book / page_of(demo)).as_uri()
            live_ms, version = [], ""
            for _ in range(args.loads):
                context = browser.new_context(offline=True)
                page = context.new_page()
                page.goto(url)
                page.wait_for_function("() => Array.from(document.querySelectorAll('.armbook-live'))"
                                       ".every(r => r.dataset.state !== 'pending')", timeout=60_000)
                live_ms.append(page.evaluate("armbookLive.liveMs"))
                version = page.evaluate("armbookLive.version")
                context.close()
            context = browser.new_context(offline=True)
            page = context.new_page()
            page.goto(url)
            page.wait_for_function("() => Array.from(document.querySelectorAll('.armbook-live'))"
                                   ".every(r => r.dataset.state !== 'pending')", timeout=60_000)
            k = page.evaluate(f"armbookLive.demos.findIndex(d => d && d.spec.sliders.some(s => s.name === '{slider}'))")
            page.evaluate(MOVES_JS, [k, slider, 5])  # warm-up
            result = page.evaluate(MOVES_JS, [k, slider, args.moves])
            context.close()
            print(f"\n{what}  [{page_of(demo)}, MuJoCo {version} WebAssembly]")
            print(f"  load to live ({args.loads} loads): {spread(live_ms)}")
            print(f"  slider to pixels ({args.moves} moves): {spread(result['pixels'])}")
            print(f"  slider to the next animation frame: {spread(result['frames'])}")
        browser.close()
    load_after = os.getloadavg()
    print(f"\nmachine load (1-min average) before {load_before[0]:.2f}, after {load_after[0]:.2f}, "
          f"{os.cpu_count()} CPUs; Chromium headless, --disable-gpu (WebGL by SwiftShader on the CPU)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
