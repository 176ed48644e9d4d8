"""The live-view bundle (lib/armbook/static/armbook-live.js) is what web/ builds, byte for byte.

Readers and ``./book test`` need no node: the bundle is committed. This test rebuilds it from
``web/package-lock.json`` (``npm ci``, then ``node build.mjs``) in a temporary copy of ``web/``
and fails when the committed file differs. Without node and npm it skips, except where
``ARMBOOK_BUNDLE_CHECK=required`` (set by ``.ci/run``), which makes a skip a failure.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
from pathlib import Path

import pytest
from armbook.live import BUNDLE, STATIC_DIR

WEB = Path(__file__).resolve().parents[1] / "web"
COMMITTED = STATIC_DIR / BUNDLE


def test_npm_side_is_pinned_and_the_bundle_names_its_inputs():
    package = json.loads((WEB / "package.json").read_text())
    lock = json.loads((WEB / "package-lock.json").read_text())
    for section in ("dependencies", "devDependencies"):
        for name, version in package[section].items():
            assert version[0].isdigit(), f"{name} must be pinned to an exact version, not {version!r}"
            assert lock["packages"][f"node_modules/{name}"]["version"] == version
    head = COMMITTED.read_bytes()[:300].decode()
    for name in ("@mujoco/mujoco", "three", "esbuild"):
        assert f"{name} {lock['packages'][f'node_modules/{name}']['version']}" in head, \
            f"the committed bundle was not built from the locked {name}: rebuild it (cd web && npm ci && node build.mjs)"


def test_the_committed_bundle_is_rebuilt_byte_for_byte(tmp_path):
    node, npm = shutil.which("node"), shutil.which("npm")
    if not (node and npm):
        message = "node and npm are needed to rebuild the live-view bundle (https://nodejs.org, or apt-get install nodejs npm)"
        if os.environ.get("ARMBOOK_BUNDLE_CHECK") == "required":
            pytest.fail(message + " (ARMBOOK_BUNDLE_CHECK=required)")
        pytest.skip(message)
    work = tmp_path / "web"
    shutil.copytree(WEB, work, ignore=shutil.ignore_patterns("node_modules", "build"))
    subprocess.run([npm, "ci", "--no-audit", "--no-fund", "--loglevel=error"], cwd=work, check=True, timeout=600)
    out = tmp_path / "armbook-live.js"
    subprocess.run([node, "build.mjs", str(out)], cwd=work, check=True, timeout=600)
    assert out.read_bytes() == COMMITTED.read_bytes(), (
        "lib/armbook/static/armbook-live.js does not match web/ (package-lock.json, src/, build.mjs): "
        "rebuild it with `cd web && npm ci && node build.mjs` and commit it")
