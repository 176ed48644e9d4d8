"""Driving JupyterLab the way a reader does, for the browser tests and the latency benchmark.

:func:`jupyterlab` starts the server with ``./book lab`` and the reader's default settings (only
the news pop-up and autosave are switched off; ``overrides`` adds settings, e.g. subshells disabled).
:class:`LabPage` opens a chapter, runs all its cells, and moves every live control of every
demo one step at a time, waiting for the pictures to follow each step.
"""

from __future__ import annotations

import contextlib
import json
import os
import re
import signal
import socket
import statistics
import subprocess
import tempfile
import time
import urllib.request
from dataclasses import dataclass
from pathlib import Path

TOKEN = "armbook-test-token"
STEPS = 3  # steps per slider in the tests
REPO = Path(__file__).resolve().parents[1]

#: The JupyterLab setting that routes widget messages to a kernel subshell thread
#: (default ``"perCommTarget"`` in JupyterLab 4.6): ``"disabled"`` keeps them on the main thread.
SUBSHELLS_DISABLED = {"@jupyterlab/apputils-extension/kernels": {"commsOverSubshells": "disabled"}}


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@contextlib.contextmanager
def jupyterlab(overrides: dict[str, dict] | None = None, log_path: Path | None = None):
    """A JupyterLab server started by ``./book lab``; yields its base URL."""
    settings = Path(tempfile.mkdtemp(prefix="armbook-lab-settings-"))
    # The reader's defaults, except: no news pop-up, and no autosave, so that a test run never
    # writes its outputs into the repository's notebooks.
    wanted = {"@jupyterlab/apputils-extension/notification": {"fetchNews": "false"},
              "@jupyterlab/docmanager-extension/plugin": {"autosave": False}, **(overrides or {})}
    for plugin, values in wanted.items():
        target = settings / f"{plugin}.jupyterlab-settings"
        target.parent.mkdir(parents=True, exist_ok=True)
        target.write_text(json.dumps(values))
    port = free_port()
    env = {**os.environ, "JUPYTERLAB_SETTINGS_DIR": str(settings)}
    log = open(log_path, "w") if log_path else subprocess.DEVNULL
    proc = subprocess.Popen(
        [str(REPO / "book"), "lab", "--no-browser", f"--port={port}", "--ip=127.0.0.1",
         f"--IdentityProvider.token={TOKEN}", "--ServerApp.open_browser=False"],
        cwd=REPO, env=env, stdout=log, stderr=subprocess.STDOUT, start_new_session=True)
    url = f"http://127.0.0.1:{port}"
    try:
        deadline = time.time() + 120
        while True:
            try:
                urllib.request.urlopen(f"{url}/api/status?token={TOKEN}", timeout=2)
                break
            except OSError:
                if proc.poll() is not None:
                    raise RuntimeError(f"./book lab exited with code {proc.returncode}") from None
                if time.time() > deadline:
                    raise RuntimeError("JupyterLab did not start within 120 s") from None
                time.sleep(0.5)
        yield url
    finally:
        os.killpg(proc.pid, signal.SIGTERM)
        try:
            proc.wait(timeout=20)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)


def shut_down_kernels(url: str) -> None:
    """Stop every running kernel (one chapter's kernel must not slow down the next one)."""
    request = urllib.request.Request(f"{url}/api/sessions?token={TOKEN}")
    for session in json.load(urllib.request.urlopen(request, timeout=10)):
        delete = urllib.request.Request(f"{url}/api/sessions/{session['id']}?token={TOKEN}", method="DELETE")
        urllib.request.urlopen(delete, timeout=30)


# JavaScript run in the page. A demo is an output area that holds live controls; one step presses
# a key on a slider handle (or clicks a button) and waits, frame by frame, until the slider's
# readout shows the new value and at least one picture of the demo has a new frame (ipywidgets
# sends no frame when the new picture is byte for byte the old one, e.g. two IK solutions that
# differ by a half turn of a symmetric wrist: then the demo's readout must have changed).
_STEP_JS = """async (out, [kind, k, key, timeoutMs]) => {
    const state = () => ({
        images: Array.from(out.querySelectorAll('.widget-image')).map(img => img.src),
        readouts: Array.from(out.querySelectorAll('.widget-html-content')).map(e => e.innerText),
        markup: Array.from(out.querySelectorAll('.widget-html-content')).map(e => e.innerHTML),
        sliders: Array.from(out.querySelectorAll('.widget-slider .widget-readout')).map(e => e.innerText.trim()),
    });
    const before = state();
    let target, name;
    if (kind === 'slider') {
        const slider = out.querySelectorAll('.widget-slider')[k];
        name = slider.querySelector('.widget-label').innerText.trim();
        target = slider.querySelector('.noUi-handle');
        target.focus();
        target.dispatchEvent(new KeyboardEvent('keydown', {key, bubbles: true, cancelable: true}));
    } else {
        target = out.querySelectorAll('.widget-toggle-button, .widget-button')[k];
        name = target.innerText.trim();
        target.click();
    }
    const t0 = performance.now();
    const done = () => {  // the slider shows its new value, and a picture (or, for a picture
        const now = state();  // that is the same as before, the readout) has changed
        const moved = kind !== 'slider' || now.sliders[k] !== before.sliders[k];
        const shown = now.images.some((src, i) => src !== before.images[i]) ||
                      now.markup.some((html, i) => html !== before.markup[i]);  // a highlighted row, say
        return moved && shown;
    };
    while (!done() && performance.now() - t0 < timeoutMs) await new Promise(r => requestAnimationFrame(r));
    const seconds = (performance.now() - t0) / 1000;
    // Then wait until the demo is quiet (no picture or readout changes for 100 ms, at most 5 s):
    // a second picture or a readout may be written after the first picture.
    let last = JSON.stringify(state()), quietSince = performance.now();
    const t1 = performance.now();
    while (performance.now() - quietSince < 100 && performance.now() - t1 < 5000) {
        await new Promise(r => setTimeout(r, 25));
        const now = JSON.stringify(state());
        if (now !== last) { last = now; quietSince = performance.now(); }
    }
    return {name, seconds, before, after: state(), done: done()};
}"""


@dataclass
class Step:
    """One step of one control: what it showed before and after, and how long the picture took."""

    control: str
    before: str
    after: str
    seconds: float
    images_changed: int
    readout_before: str
    readout_after: str
    arrived: bool


class LabPage:
    """One chapter open in JupyterLab in a Playwright page."""

    def __init__(self, browser, url: str, notebook: str) -> None:
        self.page = browser.new_page(viewport={"width": 1400, "height": 1000})
        self.url, self.notebook = url, notebook
        self.console_errors: list[str] = []  # the browser console (JupyterLab logs some harmless ones)
        self.page_errors: list[str] = []  # uncaught exceptions in the page
        self.page.on("console", lambda m: self.console_errors.append(m.text) if m.type == "error" else None)
        self.page.on("pageerror", lambda e: self.page_errors.append(str(e)))

    def stored(self) -> tuple[int, int]:
        """(code cells, live widget outputs) of the stored notebook: what a finished Run All must show."""
        cells = json.loads((REPO / "notebooks" / self.notebook).read_text(encoding="utf-8"))["cells"]
        code = [c for c in cells if c["cell_type"] == "code"]
        widgets = sum("application/vnd.jupyter.widget-view+json" in o.get("data", {}) for c in code for o in c["outputs"])
        return len(code), widgets

    def run_all(self, timeout_s: float = 300) -> float:
        """Open the notebook, wait for the kernel, run all cells; returns the seconds it took.

        Done means: as many code cells as the stored notebook has, every one numbered (none waiting
        or running, "[*]"), and as many live widget outputs as the stored notebook holds. Counting
        against the stored notebook keeps a half-loaded page (no prompts yet, or the cells of a
        reloaded paired file not yet attached) from passing for a finished run.
        """
        page = self.page
        n_code, n_widgets = self.stored()
        page.goto(f"{self.url}/lab/tree/{self.notebook}?token={TOKEN}&reset")  # a fresh workspace: this tab only
        page.wait_for_selector(".jp-NotebookPanel .jp-Cell", timeout=120_000)
        page.wait_for_function("n => document.querySelectorAll('.jp-CodeCell .jp-InputArea-prompt').length === n",
                               arg=n_code, timeout=120_000)
        page.locator(".jp-StatusBar-TextItem", has_text="Idle").first.wait_for(timeout=120_000)
        # Clear the stored outputs first, so that every prompt shows "[ ]" until its cell has run.
        page.locator(".lm-MenuBar-item", has_text="Edit").first.click()
        page.locator(".lm-Menu-item:not(.lm-mod-disabled)", has_text="Clear Outputs of All Cells").first.click()
        page.wait_for_function("""() => !Array.from(document.querySelectorAll('.jp-CodeCell .jp-InputArea-prompt'))
                                         .some(e => /\\[\\d+\\]/.test(e.textContent))
                                       && document.querySelectorAll('.jp-CodeCell .jp-OutputArea-output').length === 0""",
                               timeout=30_000)
        t0 = time.perf_counter()
        page.locator(".lm-MenuBar-item", has_text="Run").first.click()
        page.locator(".lm-Menu-item:not(.lm-mod-disabled)", has_text="Run All Cells").first.click()
        page.wait_for_function(
            """([nCode, nWidgets]) => {
                 const p = Array.from(document.querySelectorAll('.jp-CodeCell .jp-InputArea-prompt'));
                 const w = document.querySelectorAll('.jp-OutputArea-output:has(> .jupyter-widgets)').length;
                 return p.length === nCode && p.every(e => /\\[\\d+\\]/.test(e.textContent)) && w >= nWidgets; }""",
            arg=[n_code, n_widgets], timeout=int(timeout_s * 1000), polling=250)
        return time.perf_counter() - t0

    def cell_errors(self) -> list[str]:
        """Text of every error or stderr output in the notebook's cells."""
        return self.page.evaluate("""() => Array.from(document.querySelectorAll(
            '.jp-OutputArea-output[data-mime-type="application/vnd.jupyter.stderr"], .jp-RenderedText[data-mime-type="application/vnd.jupyter.error"]'
        )).map(e => e.innerText.slice(0, 400))""")

    def log_console_count(self) -> int:
        """How many messages the Log Console holds (its status-bar badge), 0 when it is hidden."""
        item = self.page.locator(".jp-LogConsoleStatusItem")
        if item.count() == 0 or "lm-mod-hidden" in (item.first.get_attribute("class") or ""):
            return 0
        text = item.first.inner_text().strip()
        return int(text) if text.isdigit() else 1

    def log_console_text(self) -> str:
        """Open the Log Console and return what it shows."""
        self.page.locator(".jp-LogConsoleStatusItem").first.click()
        panel = self.page.locator(".jp-LogConsolePanel")
        panel.wait_for(timeout=10_000)
        self.page.wait_for_timeout(500)
        return panel.inner_text()[:3000]

    def demos(self):
        """The output areas that hold live controls (one per demo)."""
        return self.page.locator(".jp-OutputArea-output:has(.widget-slider, .widget-toggle-buttons)")

    def step(self, demo, kind: str, k: int, key: str = "ArrowRight", timeout_ms: int = 20_000) -> Step:
        """One step of control ``k`` (a slider: press ``key`` once; a button: click it)."""
        r = demo.evaluate(_STEP_JS, [kind, k, key, timeout_ms])
        before, after = r["before"], r["after"]
        images = sum(a != b for a, b in zip(after["images"], before["images"]))
        if kind == "slider":
            values = before["sliders"][k], after["sliders"][k]
        else:
            values = "", r["name"]
        return Step(r["name"], *values, r["seconds"], images, " | ".join(before["readouts"]),
                    " | ".join(after["readouts"]), r["done"])

    def readout(self, demo) -> str:
        """The text of the demo's readouts, as a person reads it."""
        return " | ".join(demo.evaluate(
            "out => Array.from(out.querySelectorAll('.widget-html-content')).map(e => e.innerText)"))

    def wait_for_readout(self, demo, value: str, timeout_s: float = 10.0) -> str:
        """Wait until the readout quotes ``value`` (a busy kernel may write it well after the
        picture); return the readout as it is then."""
        deadline = time.perf_counter() + timeout_s
        text = self.readout(demo)
        while not quotes(text, value) and time.perf_counter() < deadline:
            self.page.wait_for_timeout(50)
            text = self.readout(demo)
        return text

    def controls(self, demo) -> tuple[int, int]:
        """How many sliders and how many buttons (toggle options included) ``demo`` has."""
        return demo.evaluate("""out => [out.querySelectorAll('.widget-slider').length,
                                        out.querySelectorAll('.widget-toggle-button, .widget-button').length]""")

    def slider_position(self, demo, k: int) -> float:
        """Where slider ``k``'s handle is, from 0 (min) to 1 (max)."""
        return demo.evaluate("""(out, k) => {
            const h = out.querySelectorAll('.widget-slider')[k].querySelector('.noUi-handle');
            const lo = +h.getAttribute('aria-valuemin'), hi = +h.getAttribute('aria-valuemax'),
                  v = +h.getAttribute('aria-valuenow');
            return hi > lo ? (v - lo) / (hi - lo) : 0; }""", k)

    def close(self) -> None:
        self.page.close()


# --- the check of one chapter, shared by the tests of both settings -------------------------


def plain(text: str) -> str:
    return text.replace("\u2212", "-").replace("\u00a0", " ")


def quotes(readout: str, value: str) -> bool:
    """Whether ``readout`` contains the number ``value`` as it is written on the slider."""
    number = re.escape(plain(value).strip())
    return bool(number) and re.search(rf"(?<![\d.]){number}(?!\d|\.\d)", plain(readout)) is not None


def check_chapter(browser, url: str, settings: str, chapter: str, steps: int = STEPS) -> dict:
    """Run ``chapter``, then step every control of every demo; return the figures (controls,
    steps, latencies) for the report.

    Fails on an error in a cell, a step whose picture (or, for an identical picture, readout)
    does not follow within 20 s, a slider that shows the same value after a step, a readout
    that quoted the old value and does not quote the new one, a message in the Log Console,
    or an uncaught error in the page.
    """
    page = LabPage(browser, url, chapter)
    try:
        seconds = page.run_all()
        assert page.cell_errors() == [], f"{chapter}: errors in cells after Run All"
        demos = page.demos()
        report = {"run_all_s": round(seconds, 1), "demos": demos.count(), "controls": 0, "steps": 0, "latency_s": []}
        for d in range(demos.count()):
            demo = demos.nth(d)
            demo.scroll_into_view_if_needed()
            n_sliders, n_buttons = page.controls(demo)
            for k in range(n_sliders):
                key = "ArrowLeft" if page.slider_position(demo, k) > 0.7 else "ArrowRight"
                for _ in range(steps):
                    step = page.step(demo, "slider", k, key)
                    where = f"{chapter} [{settings}], demo {d}, slider {step.control!r}, {step.before} -> {step.after}"
                    assert step.arrived, f"{where}: the picture did not follow the slider within 20 s"
                    assert step.after != step.before, f"{where}: the slider shows the same value after a step"
                    if quotes(step.readout_before, step.before) and not quotes(step.readout_after, step.after):
                        readout = page.wait_for_readout(demo, step.after)
                        assert quotes(readout, step.after), \
                            f"{where}: after 10 s the readout still shows the old value: {readout[:200]!r}"
                    report["steps"] += 1
                    report["latency_s"].append(round(step.seconds, 4))
                report["controls"] += 1
            clicked = set()
            for _ in range(2):  # the second pass clicks the options that were selected in the first
                for k in range(n_buttons):
                    active = demo.locator(".widget-toggle-button, .widget-button").nth(k).get_attribute("class") or ""
                    if k in clicked or "mod-active" in active:
                        continue
                    step = page.step(demo, "button", k)
                    assert step.arrived, f"{chapter} [{settings}], demo {d}: clicking {step.after!r} changed no picture"
                    clicked.add(k)
                    report["steps"] += 1
                    report["latency_s"].append(round(step.seconds, 4))
            report["controls"] += len(clicked)
        n_log = page.log_console_count()
        assert n_log == 0, f"{chapter} [{settings}]: {n_log} messages in the Log Console:\n{page.log_console_text()}"
        assert page.page_errors == [], f"{chapter} [{settings}]: errors in the page: {page.page_errors[:5]}"
        if report["latency_s"]:
            report["median_latency_s"] = statistics.median(report["latency_s"])
        return report
    finally:
        page.close()
        shut_down_kernels(url)


def chapter_tests(overrides: dict[str, dict] | None, settings_name: str, also: tuple[str, ...] = ()):
    """The fixtures and the test of one JupyterLab run over every chapter, for a test module.

    Returns (lab_url fixture, browser fixture, test function); a module assigns them to module
    names so that pytest collects them. ``also`` adds notebooks (paths below ``notebooks/``, such
    as Chinese chapters) to the run. One module per setting lets the runs go side by side.
    """
    import pytest

    from browser import CHROMIUM_ARGS, require_browser

    from armbook.export import book_notebooks

    report: dict[str, dict] = {}

    @pytest.fixture(scope="module")
    def lab_url():
        require_browser()
        build = REPO / "build"
        build.mkdir(exist_ok=True)
        with jupyterlab(overrides, log_path=build / f"lab-test-{settings_name}.log") as url:
            yield url
        (build / f"lab-report-{settings_name}.json").write_text(json.dumps(report, indent=1))

    @pytest.fixture(scope="module")
    def browser():
        executable = require_browser()
        from playwright.sync_api import sync_playwright

        with sync_playwright() as p:
            chromium = p.chromium.launch(executable_path=executable, args=CHROMIUM_ARGS)
            yield chromium
            chromium.close()

    @pytest.mark.parametrize("chapter", [p.name for p in book_notebooks()] + list(also))
    def test_every_control_of_every_demo_updates_every_step(lab_url, browser, chapter):
        report[chapter] = check_chapter(browser, lab_url, settings_name, chapter)

    return lab_url, browser, test_every_control_of_every_demo_updates_every_step
