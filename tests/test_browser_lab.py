"""Every live control of every chapter, in real JupyterLab with its default settings.

JupyterLab is started by ``./book lab`` (the reader's defaults; only the news pop-up and autosave are off). For each chapter: run all cells,
then move every slider of every demo several times, one key press at a time, and click every
button (:func:`lab.check_chapter`). Each step must show the new value on the slider, bring a
new frame into at least one picture of the demo, and, where the demo's readout quotes the
control's value, the readout must quote the new one. Any error in a cell, in the Log Console
or in the page fails the chapter.

The figures (controls moved, steps checked, slider-to-picture latency) are written to
``build/lab-report-default.json``.
"""

from __future__ import annotations

import json

import pytest
from armbook.export import book_notebooks
from browser import CHROMIUM_ARGS, require_browser
from lab import REPO, check_chapter, jupyterlab

SETTINGS_NAME = "default"
CHAPTERS = [p.name for p in book_notebooks()]
REPORT: dict[str, dict] = {}


@pytest.fixture(scope="module")
def lab_url():
    require_browser()
    build = REPO / "build"
    build.mkdir(exist_ok=True)
    with jupyterlab(None, log_path=build / f"lab-test-{SETTINGS_NAME}.log") as url:
        yield url
    (build / f"lab-report-{SETTINGS_NAME}.json").write_text(json.dumps(REPORT, indent=1))


@pytest.fixture(scope="module")
def browser():
    executable = require_browser()
    from playwright.sync_api import sync_playwright

    with sync_playwright() as p:
        chromium = p.chromium.launch(executable_path=executable, args=CHROMIUM_ARGS)
        yield chromium
        chromium.close()


@pytest.mark.parametrize("chapter", CHAPTERS)
def test_every_control_of_every_demo_updates_every_step(lab_url, browser, chapter):
    REPORT[chapter] = check_chapter(browser, lab_url, SETTINGS_NAME, chapter)
