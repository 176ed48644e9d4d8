"""Every live control of every chapter, in real JupyterLab with its widget messages kept on the kernel's main thread.

JupyterLab is started by ``./book lab`` with ``commsOverSubshells`` set to ``"disabled"``, as
VS Code and Notebook 7 behave; otherwise the run is :mod:`test_browser_lab`'s. The figures go
to ``build/lab-report-subshells-disabled.json``.
"""

from lab import SUBSHELLS_DISABLED, chapter_tests

lab_url, browser, test_every_control_of_every_demo_updates_every_step = chapter_tests(SUBSHELLS_DISABLED,
                                                                                       "subshells-disabled")
