"""Every live control of every chapter, in real JupyterLab with its default settings.

JupyterLab is started by ``./book lab`` (the reader's defaults; only the news pop-up and
autosave are off). For each chapter: run all cells, then move every slider of every demo
several times, one key press at a time, and click every button (:func:`lab.check_chapter`).
Each step must show the new value on the slider, bring a new frame into at least one picture
of the demo, and, where the demo's readout quotes the control's value, the readout must quote
the new one. Any error in a cell, in the Log Console or in the page fails the chapter.

Two Chinese chapters run too (their controls and readouts are the English ones' in Chinese;
anatomy's sliders are labelled in degrees as "j1 [°]", the workspace's buttons in Chinese).

The figures (controls moved, steps checked, slider-to-picture latency) are written to
``build/lab-report-default.json``.
"""

from lab import chapter_tests

lab_url, browser, test_every_control_of_every_demo_updates_every_step = chapter_tests(None, "default",
                                                                                also=("zh/01_anatomy.ipynb", "zh/04_workspace.ipynb"))
