"""Smoke run of benchmarks/compare.py (a few targets of everything) so that the comparison cannot rot.

One run of ``compare.py --smoke`` in a subprocess writes its markdown table to a temporary
file; the tests read that table. Nothing here asserts a time. A peer library's rows may say
"not installed" only when the library is missing and ARMBOOK_BENCH_PEERS is not "required"
(CI sets it, so there the peers must be installed and must produce numbers).
"""

from __future__ import annotations

import importlib.util
import os
import re
import subprocess
import sys

import pytest

PEERS = ("ikpy", "dm_control", "mink")
FULL, DEFAULT = "armbook iterative, α = 1", "armbook iterative, α = 0.5 (default)"
ARMBOOK_ROWS = [(FULL, "position"), (FULL, "pose"), (DEFAULT, "position"), (DEFAULT, "pose"), ("armbook analytic", "pose")]
IK_ROWS = ARMBOOK_ROWS + [(peer, mode) for peer in PEERS for mode in ("position", "pose")]
CHAPTERS = ["01 anatomy", "02 pose and frames", "03 forward kinematics", "04 workspace", "05 workspace (6-axis)",
            "06 Jacobian", "07 singularities", "08 inverse kinematics", "09 redundancy",
            "11 pick and place", "11 pick and place (re-plan)"]
NUMBER = r"\d+(?:,\d{3})*(?:\.\d+)?"


def peers_required() -> bool:
    return os.environ.get("ARMBOOK_BENCH_PEERS", "").strip().lower() == "required"


@pytest.fixture(scope="module")
def report(repo, tmp_path_factory):
    out = tmp_path_factory.mktemp("bench") / "results.md"
    run = subprocess.run([sys.executable, str(repo / "benchmarks" / "compare.py"), "--smoke", "--out", str(out)],
                         capture_output=True, text=True, timeout=240, cwd=repo)
    assert run.returncode == 0, f"compare.py --smoke failed:\n{run.stdout[-3000:]}\n{run.stderr[-3000:]}"
    text = out.read_text()
    assert text.strip() in run.stdout, "the table printed and the table written differ"
    return text


def section(text: str, title: str) -> str:
    """The lines from the heading ``title`` up to the next heading of the same or a higher level."""
    match = re.search(rf"^(#+) {re.escape(title)}\s*$", text, flags=re.M)
    assert match, f"no section {title!r} in the report"
    level = len(match.group(1))
    rest = text[match.end():]
    end = re.search(rf"^#{{1,{level}}} ", rest, flags=re.M)
    return rest[: end.start()] if end else rest


def rows(block: str, first: str, second: str | None = None) -> list[list[str]]:
    """Table rows of ``block`` whose first cells are ``first`` (and ``second``), split into cells."""
    found = []
    for line in block.splitlines():
        if not line.startswith("|"):
            continue
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if cells[0] == first and (second is None or (len(cells) > 1 and cells[1] == second)):
            found.append(cells)
    return found


def ik_blocks(text: str) -> tuple[str, str]:
    """(the reachable-targets table's section, the unreachable one's)."""
    ik = section(text, "Inverse kinematics")
    heading = lambda kind: re.search(rf"^### ([\d,]+ {kind} targets)$", ik, flags=re.M)  # noqa: E731
    assert heading("reachable") and heading("unreachable"), "missing IK tables"
    return section(ik, heading("reachable").group(1)), section(ik, heading("unreachable").group(1))


def test_report_has_machine_versions_and_date(report):
    head = section(report, "Machine and versions")
    assert "CPU: " in head and "logical cores" in head and "platform: " in head
    for dist in ("mujoco", "numpy", "armbook", "ikpy", "dm_control", "mink", "qpsolvers", "daqp"):
        assert re.search(rf"\b{dist} (\S+)", head), f"no version for {dist}"
    assert re.search(r"on \d{4}-\d\d-\d\d \d\d:\d\d UTC", report)


def test_every_ik_row_is_there_in_both_tables(report):
    reachable, unreachable = ik_blocks(report)
    for solver, mode in IK_ROWS:
        assert len(rows(reachable, solver, mode)) == 1, f"reachable table: no single row for {solver}, {mode}"
        assert len(rows(unreachable, solver, mode)) == 1, f"unreachable table: no single row for {solver}, {mode}"


def test_armbook_rows_have_numbers_and_honest_flags(report):
    reachable, unreachable = ik_blocks(report)
    for solver, mode in ARMBOOK_ROWS:
        cells = rows(reachable, solver, mode)[0]
        assert re.fullmatch(rf"{NUMBER} % \({NUMBER}/{NUMBER}\)", cells[2]), cells
        # armbook says "success" only when its own FK check passed: never refuted by MuJoCo's FK
        assert cells[4].startswith("0.0 % (0/"), f"{solver} {mode}: false successes {cells[4]}"
        assert re.fullmatch(NUMBER, cells[6]) and re.fullmatch(NUMBER, cells[7]), cells  # median, p95 ms
        bad = rows(unreachable, solver, mode)[0]
        assert bad[3].startswith("100.0 % ("), f"{solver} {mode} did not report every unreachable target: {bad[3]}"
        assert bad[4].startswith("0.0 % (0/"), bad


@pytest.mark.parametrize("peer", PEERS)
def test_peer_rows(report, peer):
    reachable, unreachable = ik_blocks(report)
    installed = importlib.util.find_spec(peer) is not None
    if not installed:
        if peers_required():
            pytest.fail(f"{peer} is not installed but ARMBOOK_BENCH_PEERS=required: pip install -e \".[bench]\"")
        for mode in ("position", "pose"):
            assert "not installed" in rows(reachable, peer, mode)[0][2]
        pytest.skip(f"{peer} is not installed (set ARMBOOK_BENCH_PEERS=required to make this a failure)")
    for mode in ("position", "pose"):
        cells = rows(reachable, peer, mode)[0]
        assert re.fullmatch(rf"{NUMBER} % \({NUMBER}/{NUMBER}\)", cells[2]), f"{peer} {mode}: {cells}"
        assert re.fullmatch(NUMBER, cells[6]) and re.fullmatch(NUMBER, cells[7]), cells
        assert rows(unreachable, peer, mode)[0][2] != "not installed"
    settings = section(report, "Settings")
    assert re.search(rf"^- {peer} \d", settings, flags=re.M), f"no settings footnote for {peer}"
    if peer == "ikpy":
        fk = section(report, "Forward kinematics")
        assert rows(fk, "Python loop over ikpy `Chain.forward_kinematics` (numpy backend)")[0][1] != "not installed"


def test_goals_are_measured_and_their_verdicts_follow_from_the_numbers(report):
    goals = section(report, "Goals, measured")
    verdict_of = {"yes": True, "**no**": False, "—": None}
    for mode in ("position", "pose"):
        part = []
        for peer in PEERS:
            found = rows(goals, f"{FULL} ({mode}): success rate at least as high as {peer}'s")
            assert len(found) == 1, (mode, peer, goals)
            part.append(found[0])
            rates = re.fullmatch(r"(\d+\.\d) % vs (\d+\.\d) % \(at α = 0\.5, the default: \d+\.\d %\)", found[0][1])
            assert rates, found[0]
            if rates:  # same number of targets for both, so equal rounded rates are equal rates
                assert verdict_of[found[0][2]] == (float(rates[1]) >= float(rates[2])), found[0]
        for peer in ("dm_control", "mink"):
            found = rows(goals, f"{FULL} ({mode}): faster per solve than {peer}")
            assert len(found) == 1, (mode, peer, goals)
            part.append(found[0])
            ms = re.match(r"median (\d+\.\d+) ms vs (\d+\.\d+) ms: .* \(at α = 0\.5, the default: \d+\.\d+ ms\)$",
                          found[0][1])
            assert ms, found[0]
            if ms and ms[1] != ms[2]:
                assert verdict_of[found[0][2]] == (float(ms[1]) < float(ms[2])), found[0]
        both = rows(goals, f"**{FULL} ({mode}): faster per solve than dm_control and mink at a success "
                           "rate at least as high as every peer's**")
        assert len(both) == 1, goals
        parts = [verdict_of[cells[2]] for cells in part]
        expected = False if False in parts else (None if None in parts else True)
        assert verdict_of[both[0][2]] == expected, (both, part)
    analytic = rows(goals, "armbook analytic at least 100x faster per pose than the fastest iterative peer")
    assert len(analytic) == 1, goals
    assert "armbook iterative" not in analytic[0][1], "the analytic goal is against the iterative peers only"
    ratio = re.search(r": (\d+(?:\.\d+)?)x \(", analytic[0][1])
    if ratio and float(ratio[1]) != 100.0:
        assert verdict_of[analytic[0][2]] == (float(ratio[1]) >= 100), analytic
    batched = rows(goals, "batched analytic IK: per pose at least 100x faster than the fastest iterative peer")
    assert len(batched) == 1, goals
    ratio = re.search(r": (\d+(?:\.\d+)?)x$", batched[0][1])
    solved_all = re.search(r"100\.0 % \((\d+)/\1\) solved", batched[0][1])
    if ratio and float(ratio[1]) != 100.0:
        assert verdict_of[batched[0][2]] == (float(ratio[1]) >= 100 and bool(solved_all)), batched
    sliders = rows(goals, "every slider update at most 15 ms median (kernel side)")
    assert len(sliders) == 1, goals
    counts = re.match(r"(\d+) of (\d+) demos", sliders[0][1])
    assert counts and verdict_of[sliders[0][2]] == (counts[1] == counts[2]), sliders
    book = rows(goals, "the whole book executes in at most 60 s")
    assert len(book) == 1 and (verdict_of[book[0][2]] is None) == ("every notebook" not in book[0][1]), book
    for mode in ("position", "pose"):
        found = rows(goals, f"batched iterative IK ({mode}): per target for N = 1,000 at least 10x faster than the "
                            "fastest peer's single solve, at a success rate at least as high as every peer's")
        assert len(found) == 1, goals
        m = re.fullmatch(r"(\d+\.\d) µs per target \((\d+) targets in one call, median of \d+; (\d+\.\d) % \(.+\) solved, "
                         r"(\d+) false successes; the single solve (\d+\.\d) %; best peer \S+ (\d+\.\d) %\) vs \S+ \d+ µs: "
                         r"(\d+\.\d)x", found[0][1])
        assert m, found[0]
        assert m[4] == "0", found[0]  # the batch says "success" only where its own FK check passed
        if float(m[7]) != 10.0 and float(m[3]) != float(m[6]):
            expected = float(m[7]) >= 10 and float(m[3]) >= float(m[6])
            assert verdict_of[found[0][2]] == expected, found[0]
    verdicts = re.findall(r"\| (yes|\*\*no\*\*|—) \|$", goals, flags=re.M)
    assert len(verdicts) == 18, goals


def test_the_report_measures_and_does_not_narrate(report):
    for removed in ("In words", "what-if", "What the profiles point at", "Two were found", "patched"):
        assert removed.lower() not in report.lower(), f"{removed!r} is back in the report"


def test_profiles_count_calls(report):
    block = section(report, "Where armbook's solve time goes (cProfile)")
    profiles = re.split(r"^\*\*", block, flags=re.M)[1:]
    assert len(profiles) == 3, block
    for text in profiles:
        n = int(re.search(r"\*\*, (\d+) calls under cProfile", text)[1])
        table = re.findall(r"^\| `.+` \(.+\) \| ([\d,]+) \| (\d+\.\d) \| [\d.]+ % \| [\d.]+ % \|$", text, flags=re.M)
        assert len(table) >= 2, text
        for calls, per_call in table:  # "calls per profiled call" is computed from the calls
            assert per_call == f"{int(calls.replace(',', '')) / n:.1f}", (calls, per_call, n)


def test_no_benchmark_patches_armbook(repo):
    patching = re.compile(r"\bsetattr\(|unittest\.mock|monkeypatch|^\s*armbook(\.\w+)+\s*=[^=]", flags=re.M)
    for path in sorted((repo / "benchmarks").glob("*.py")):
        assert not patching.search(path.read_text()), f"{path.name} patches something at run time"


def test_fk_rows_agree_with_mujoco(report):
    fk = section(report, "Forward kinematics")
    batched = rows(fk, "armbook `KinematicChain.fk_batch(Q)` (vectorised, positions)")
    loop = rows(fk, "Python loop over `mujoco.mj_kinematics` (write qpos, read site_xpos)")
    assert batched and loop
    assert float(batched[0][4]) < 1e-12, batched  # worst |Δp| against mj_kinematics (m)
    assert re.fullmatch(NUMBER, batched[0][2]) and re.fullmatch(NUMBER, loop[0][2])


def test_every_chapter_demo_was_moved(report):
    block = section(report, "Interaction: one slider move of each chapter's main demo")
    for chapter in CHAPTERS:
        found = rows(block, chapter)
        assert len(found) == 1, f"no row for chapter {chapter}"
        control, moves, median = found[0][2], found[0][3], found[0][4]
        assert control.startswith("`") and moves == "3" and re.fullmatch(NUMBER, median), found[0]


def test_book_row(report):
    block = section(report, "The book's execution time")
    index = rows(block, "00_index.ipynb")
    assert index and re.fullmatch(NUMBER, index[0][1]), block
    assert rows(block, "**sum**")
