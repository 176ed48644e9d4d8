"""Smoke runs of the benchmark scripts (a few iterations) so that they cannot rot.

Nothing here asserts a time: the figures are printed by the scripts themselves.
"""

import subprocess
import sys


def test_view_update_benchmark_runs(repo):
    out = subprocess.run([sys.executable, str(repo / "benchmarks" / "view_update.py"), "--n", "3"],
                         check=True, capture_output=True, text=True, timeout=300).stdout
    assert "planar_2link" in out and out.count("x\n") >= 2


def test_fk_batch_benchmark_runs(repo):
    out = subprocess.run([sys.executable, str(repo / "benchmarks" / "fk_batch.py"), "--n", "2000"],
                         check=True, capture_output=True, text=True, timeout=300).stdout
    assert "ratio loop / batched" in out
    worst = float(out.split("worst difference ")[1].split(" m")[0])
    assert worst < 1e-12


def test_batched_analytic_benchmark_runs(repo):
    out = subprocess.run([sys.executable, str(repo / "benchmarks" / "ik_analytic_batch.py"), "--n", "20"],
                         check=True, capture_output=True, text=True, timeout=300).stdout
    assert "20 of 20 with an in-limit solution" in out and "ratio to the batch" in out
