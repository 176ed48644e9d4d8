"""Shared test set-up: headless rendering, and the repository's folders."""

from pathlib import Path

import pytest

import armbook  # noqa: F401  (chooses the GL backend before anything imports mujoco)

REPO = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="session")
def repo() -> Path:
    return REPO


#: The longest test files: each runs every chapter in JupyterLab (about 5 minutes). Started
#: first, they run side by side on their own workers while the other files fill in around them.
SLOWEST_FIRST = ("test_browser_lab.py", "test_browser_lab_subshells.py")


def pytest_collection_modifyitems(session, config, items):
    items.sort(key=lambda item: item.path.name not in SLOWEST_FIRST)  # stable: order kept otherwise
