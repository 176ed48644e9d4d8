"""The markdown report of benchmarks/compare.py: every table from the numbers of one run.

The sentences here say what was measured and how; every result, ratio and yes/no is
computed from the run's numbers.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

import peers
from fk_demos_book import NO_DEMO, FKRow, SliderRow
from ik_bench import (ARMBOOK_DEFAULT, ARMBOOK_FULL, BATCH_RUNS, BLOCK, IK_ROWS, LIMIT_SLACK, MAX_ITER, SITE, TOL, TOL_ROT, BatchOutcome,
                      IterativeBatchOutcome, Outcome, Profile, Targets)

#: The peers every success goal compares against, and the ones the speed goal names.
PEERS = tuple(peers.PEERS)
SPEED_PEERS = ("dm_control", "mink")
#: The analytic solver's goal: at least this many times faster than the fastest iterative peer.
ANALYTIC_FACTOR = 100
#: The batched iterative solver's goal: per target at least this many times faster than the fastest peer's single solve.
BATCH_FACTOR = 10


@dataclass
class Run:
    """Everything one run of compare.py measured, and how it was called."""

    command: str
    date: str
    seconds: float
    load_before: tuple[float, float, float]
    load_after: tuple[float, float, float]
    machine: list[str]
    targets: Targets
    reach: dict
    unreach: dict
    settings: dict
    profiles: list[Profile]
    fk_rows: list[FKRow]
    moves: int
    slider_rows: list[SliderRow]
    book_rows: list[tuple[str, float, str]]
    book_what: str
    batch: BatchOutcome | None = None
    batch_iterative: dict[str, IterativeBatchOutcome] | None = None


def fmt_pct(k: int, n: int) -> str:
    return f"{100 * k / n:.1f} % ({k:,}/{n:,})" if n else "—"


def _why_not(o) -> str:
    return o if isinstance(o, str) else "not run"


def _missing(**outcomes) -> str:
    """"name: why not" for each of ``outcomes`` that is not an Outcome."""
    return "; ".join(f"{name}: {_why_not(o)}" for name, o in outcomes.items() if not isinstance(o, Outcome))


# --- IK ---------------------------------------------------------------------------------------


def ik_table(outcomes: dict, reachable: bool) -> list[str]:
    if reachable:
        head = ["| solver | mode | success (FK + limits) | says success | false successes | reaches but breaks a limit "
                "| median ms/solve | p95 ms/solve | median iterations |",
                "|---|---|---|---|---|---|---|---|---|"]
    else:
        head = ["| solver | mode | targets | reported as failure | false successes | median ms/solve | p95 ms/solve |",
                "|---|---|---|---|---|---|---|"]
    rows = []
    for solver, mode in IK_ROWS:
        o = outcomes.get((solver, mode))
        if not isinstance(o, Outcome):
            cells = [_why_not(o)] * (7 if reachable else 5)
            rows.append(f"| {solver} | {mode} | " + " | ".join(cells) + " |")
            continue
        med, p95 = o.ms()
        false = fmt_pct(o.false_success, o.n) if o.has_flag else "no flag"
        if reachable:
            says = fmt_pct(o.claimed, o.n) if o.has_flag else "no flag"
            outside = fmt_pct(o.reach_outside, o.n)
            if o.reach_outside:
                outside += f"; {o.wrap_fixable:,} fixable by whole turns"
            iters = str(int(np.median(o.iterations))) if o.iterations else "—"
            rows.append(f"| {solver} | {mode} | {fmt_pct(o.success, o.n)} | {says} | {false} | "
                        f"{outside} | {med:.3f} | {p95:.3f} | {iters} |")
        else:
            failed = fmt_pct(o.n - o.claimed, o.n) if o.has_flag else "0 % (no flag: never reports a failure)"
            rows.append(f"| {solver} | {mode} | {o.n:,} | {failed} | {false} | {med:.3f} | {p95:.3f} |")
    return head + rows


def _success(mine: Outcome, theirs: Outcome, peer: str) -> tuple[str, bool]:
    return f"{100 * mine.rate:.1f} % vs {100 * theirs.rate:.1f} %", mine.rate >= theirs.rate


def _speed(mine: Outcome, theirs: Outcome, peer: str) -> tuple[str, bool]:
    a, b = mine.ms()[0], theirs.ms()[0]
    return f"median {a:.3f} ms vs {b:.3f} ms: {peer} / armbook = {b / a:.2f}", a < b


def goal_rows(reach: dict) -> list[tuple[str, str, bool | None]]:
    """(goal, what was measured, met: True / False / None when a solver it needs did not run).

    Goal 1 is measured with ARMBOOK_FULL (α = 1 with max_step); each speed row also gives the
    time at the library default (ARMBOOK_DEFAULT), for reference.
    """
    rows = []
    for mode in ("position", "pose"):
        mine = reach.get((ARMBOOK_FULL, mode))
        default = reach.get((ARMBOOK_DEFAULT, mode))
        part = []
        for names, compare, goal in ((PEERS, _success, "success rate at least as high as {}'s"),
                                      (SPEED_PEERS, _speed, "faster per solve than {}")):
            for peer in names:
                theirs = reach.get((peer, mode))
                label = f"{ARMBOOK_FULL} ({mode}): " + goal.format(peer)
                if isinstance(mine, Outcome) and isinstance(theirs, Outcome):
                    measured, met = compare(mine, theirs, peer)
                    if isinstance(default, Outcome):
                        measured += (f" (at α = 0.5, the default: {100 * default.rate:.1f} %)" if compare is _success else
                                     f" (at α = 0.5, the default: {default.ms()[0]:.3f} ms)")
                    part.append((label, measured, met))
                else:
                    part.append((label, _missing(armbook=mine, **{peer: theirs}), None))
        verdicts = [met for _, _, met in part]
        both = False if False in verdicts else (None if None in verdicts else True)
        rows += part
        rows.append((f"**{ARMBOOK_FULL} ({mode}): faster per solve than {' and '.join(SPEED_PEERS)} at a success "
                     "rate at least as high as every peer's**", f"all {len(part)} rows above", both))

    analytic = reach.get(("armbook analytic", "pose"))
    iterative = {p: reach[(p, "pose")] for p in PEERS if isinstance(reach.get((p, "pose")), Outcome)}
    goal = f"armbook analytic at least {ANALYTIC_FACTOR}x faster per pose than the fastest iterative peer"
    if isinstance(analytic, Outcome) and iterative:
        a = analytic.ms()[0]
        fastest = min(iterative, key=lambda p: iterative[p].ms()[0])
        f = iterative[fastest].ms()[0]
        each = ", ".join(f"{p} {iterative[p].ms()[0] / a:.1f}x" for p in iterative)
        rows.append((goal, f"analytic {a:.3f} ms vs the fastest iterative peer (pose mode), {fastest}, {f:.3f} ms: "
                           f"{f / a:.1f}x ({each})", f / a >= ANALYTIC_FACTOR))
    else:
        why = [_missing(analytic=analytic), "" if iterative else "no iterative peer ran in pose mode"]
        rows.append((goal, "; ".join(w for w in why if w), None))
    return rows


def batch_iterative_rows(run: Run) -> list[tuple[str, str, bool | None]]:
    """Goal 2, per mode: the batched iterative solver's time per target against the fastest peer's single
    solve (median), at a success rate (judged as the single solves) at least as high as every peer's."""
    rows = []
    for mode in ("position", "pose"):
        goal = (f"batched iterative IK ({mode}): per target for N = 1,000 at least {BATCH_FACTOR}x faster than the "
                "fastest peer's single solve, at a success rate at least as high as every peer's")
        batch = (run.batch_iterative or {}).get(mode)
        peers_run = {p: run.reach[(p, mode)] for p in PEERS if isinstance(run.reach.get((p, mode)), Outcome)}
        if batch is None or not peers_run:
            rows.append((goal, "not run" if batch is None else f"no peer ran in {mode} mode", None))
            continue
        fastest = min(peers_run, key=lambda p: peers_run[p].ms()[0])
        f_us = 1e3 * peers_run[fastest].ms()[0]
        ratio = f_us / batch.us_per_target
        best_peer = max(peers_run, key=lambda p: peers_run[p].rate)
        single = run.reach.get((ARMBOOK_FULL, mode))
        same = f"; the single solve {100 * single.rate:.1f} %" if isinstance(single, Outcome) else ""
        rows.append((goal, f"{batch.us_per_target:.1f} µs per target ({batch.n:,} targets in one call, median of "
                           f"{batch.runs}; {fmt_pct(batch.success, batch.n)} solved, {batch.false_success} false "
                           f"successes{same}; best peer {best_peer} {100 * peers_run[best_peer].rate:.1f} %) vs "
                           f"{fastest} {f_us:.0f} µs: {ratio:.1f}x",
                     ratio >= BATCH_FACTOR and batch.rate >= peers_run[best_peer].rate and batch.false_success == 0))
    return rows


#: Goal 4 (kernel side: the slider's observers, kinematics, render and encode) and goal 5.
SLIDER_MS, BOOK_SECONDS = 15.0, 60.0


def more_goal_rows(run: Run) -> list[tuple[str, str, bool | None]]:
    """Goals 2 to 5: batched iterative IK, batched analytic IK, slider updates, the book's execution time."""
    iterative = {p: run.reach[(p, "pose")] for p in PEERS if isinstance(run.reach.get((p, "pose")), Outcome)}
    rows = batch_iterative_rows(run)
    goal = f"batched analytic IK: per pose at least {ANALYTIC_FACTOR}x faster than the fastest iterative peer"
    if run.batch is not None and iterative:
        fastest = min(iterative, key=lambda p: iterative[p].ms()[0])
        f_us = 1e3 * iterative[fastest].ms()[0]
        ratio = f_us / run.batch.us_per_target
        rows.append((goal, f"{run.batch.us_per_target:.1f} µs per pose ({run.batch.n:,} poses in one call, median of "
                           f"{BATCH_RUNS} calls, {fmt_pct(run.batch.success, run.batch.n)} solved) vs {fastest} {f_us:.0f} µs: {ratio:.1f}x",
                     ratio >= ANALYTIC_FACTOR and run.batch.success == run.batch.n))
    else:
        rows.append((goal, "not run" if run.batch is None else "no iterative peer ran in pose mode", None))
    timed = [r for r in run.slider_rows if not r.note and r.goal]
    if timed:
        worst = max(timed, key=lambda r: r.median)
        fast = sum(r.median <= SLIDER_MS for r in timed)
        rows.append((f"every slider update at most {SLIDER_MS:g} ms median (kernel side)",
                     f"{fast} of {len(timed)} demos; the slowest, {worst.chapter}, {worst.median:.1f} ms",
                     fast == len(timed)))
    whole = bool(run.book_rows) and run.book_what == "every notebook"
    total = sum(s for _, s, _ in run.book_rows)
    rows.append((f"the whole book executes in at most {BOOK_SECONDS:g} s", f"{total:.1f} s ({run.book_what})"
                 if run.book_rows else run.book_what, (total <= BOOK_SECONDS) if whole else None))
    return rows


def goals(run: Run) -> tuple[list[str], list[str]]:
    """The goals as a markdown table, and as one-line verdicts for the terminal."""
    mark = {True: "yes", False: "**no**", None: "—"}
    word = {True: "met", False: "NOT met", None: "not measured"}
    rows = goal_rows(run.reach) + more_goal_rows(run)
    lines = ["| goal | measured | met? |", "|---|---|---|"]
    lines += [f"| {goal} | {measured} | {mark[met]} |" for goal, measured, met in rows]
    return lines, [f"{goal.strip('*')}: {measured} -> {word[met]}" for goal, measured, met in rows]


# --- profiles ---------------------------------------------------------------------------------


def profile_table(p: Profile, entries: list) -> list[str]:
    """Entries of profile ``p``: calls, calls per profiled call, own and cumulative share of the profiled time."""
    return ["| function | calls | calls per profiled call | own time | cumulative |", "|---|---|---|---|---|",
            *[f"| `{e.func}` ({e.where}) | {e.calls:,} | {e.calls / p.calls:.1f} | {100 * e.own / p.total:.1f} % "
              f"| {100 * e.cumulative / p.total:.1f} % |" for e in entries]]


def profile_lines(profiles: list[Profile]) -> list[str]:
    if not profiles:
        return ["Not run (--profile 0).", ""]
    lines = []
    for p in profiles:
        lines += [f"**{p.title}**, {p.calls} calls under cProfile: {1e3 * p.total / p.calls:.3f} ms per call "
                  "(cProfile's own overhead included). Shares are of the whole profiled time.", "",
                  f"The {len(p.by_own)} functions with the most own time:", "", *profile_table(p, p.by_own), "",
                  f"armbook's {len(p.armbook)} functions with the most cumulative time:", "", *profile_table(p, p.armbook), ""]
    return lines


# --- the rest ---------------------------------------------------------------------------------


def fk_lines(fk_rows: list[FKRow]) -> list[str]:
    lines = ["| method | configurations | ns per configuration | vs batched | worst \\|Δp\\| (m) |", "|---|---|---|---|---|"]
    batched = fk_rows[0].ns_per_config
    for r in fk_rows:
        if r.note:
            lines.append(f"| {r.method} | {r.note} | {r.note} | {r.note} | {r.note} |")
            continue
        worst = "reference" if r.worst == 0.0 and "mj_kinematics" in r.method else f"{r.worst:.1e}"
        lines.append(f"| {r.method} | {r.n:,} | {r.ns_per_config:,.0f} | {r.ns_per_config / batched:.1f}x | {worst} |")
    return lines


def slider_lines(slider_rows: list[SliderRow]) -> list[str]:
    lines = ["| chapter | demo (lib/armbook/demos) | control moved | moves | median ms | p95 ms |", "|---|---|---|---|---|---|"]
    for r in slider_rows:
        if r.note:
            lines.append(f"| {r.chapter} | {r.builder} | `{r.control}` | {r.note} | — | — |")
        else:
            lines.append(f"| {r.chapter} | {r.builder} | `{r.control}` | {r.n} | {r.median:.2f} | {r.p95:.2f} |")
    lines += [f"| {chapter} | no live demo ({why}) | — | — | — | — |" for chapter, why in NO_DEMO]
    return lines


def book_lines(book_rows: list[tuple[str, float, str]], book_what: str) -> list[str]:
    if not book_rows:
        return [book_what + "."]
    return ["| notebook | seconds |", "|---|---|",
            *[f"| {name} | {sec:.1f}{' (' + note + ')' if note else ''} |" for name, sec, note in book_rows],
            f"| **sum** | **{sum(s for _, s, _ in book_rows):.1f}** |"]


def render(run: Run) -> str:
    """The whole report."""
    b, a = run.load_before, run.load_after
    n_reach, n_unreach = len(run.targets.reachable), len(run.targets.unreachable_position)
    L = [f"# armbook against its peers: one run of `{run.command}`", "",
         f"Written by `benchmarks/compare.py` on {run.date}; the whole run took {run.seconds:.0f} s. "
         "All figures below come from this one run, on one machine, in one process (the book execution in kernels "
         "it started). Times are wall-clock (`time.perf_counter`) around one call; ms = milliseconds.", "",
         "## Machine and versions", "", *[f"- {m}" for m in run.machine],
         f"- load average (1, 5, 15 min) at the start {b[0]:.2f}, {b[1]:.2f}, {b[2]:.2f}; "
         f"at the end {a[0]:.2f}, {a[1]:.2f}, {a[2]:.2f}",
         "- versions: " + ", ".join(f"{d} {peers.version(d)}" for d in peers.VERSIONED), "",
         "## Goals, measured", "",
         f"The goals: armbook's iterative IK faster per solve than {' and '.join(SPEED_PEERS)} at a success rate at "
         f"least as high as every peer's ({', '.join(PEERS)}), in each mode; the analytic solver at least "
         f"{ANALYTIC_FACTOR}x faster than the fastest iterative peer; batched iterative IK {BATCH_FACTOR}x faster per "
         f"target than the fastest peer's single solve; batched analytic IK {ANALYTIC_FACTOR}x faster per pose than the fastest "
         f"iterative peer; every slider update at most {SLIDER_MS:g} ms; the book in at most {BOOK_SECONDS:g} s. Each "
         "row compares numbers from the tables below (success: FK + limits; time: median ms per solve); \"met?\" is "
         "computed from them, \"—\" where something it needs did not run. The iterative goal is measured with the "
         f"full step α = 1 and the joint-speed cap max_step (`{ARMBOOK_FULL}`), the setting chapter 8's deep dive "
         f"recommends; the library default α = 0.5 (`{ARMBOOK_DEFAULT}`) is given beside it and in the tables. The "
         "batched iterative solver (`armbook.ik_batch.solve_batch`) gets all reachable targets in one call, with the "
         f"settings of `{ARMBOOK_FULL}`; its answers are judged as the single solves' are.", "",
         *goals(run)[0], "",
         "## Inverse kinematics", "",
         f"One model, `models/arm6.xml` (site `{SITE}`, the six arm joints j1..j6; the gripper slides and the block "
         f"stay put). Every solver starts every solve from the same q0 = 0 (the model's qpos0, the home pose), gets "
         f"the same iteration cap ({MAX_ITER}) and the same tolerances where it takes them, and is judged the same "
         f"way (judging is not timed): MuJoCo's `mj_kinematics` recomputes the site pose from the returned q; "
         f"**success** = position error < {TOL:g} m (and, in pose mode, orientation error angle < {TOL_ROT:g} rad) "
         f"**and** every joint inside its range (slack {LIMIT_SLACK:g} rad). **Says success**: the solver's own flag; "
         f"**false success**: the flag says success, the judge does not. The solvers take turns in blocks of {BLOCK} "
         "targets (each solver solves a whole block, after one untimed warm-up solve of its first target, before the "
         "next solver starts on it; the order rotated per block), so that each solver runs warm as in a loop of its "
         "own while load from other processes falls on all of them alike.", "",
         "Targets:", "", *[f"- {d}" for d in run.targets.description], "",
         f"### {n_reach:,} reachable targets", "", *ik_table(run.reach, True), "",
         f"### {n_unreach:,} unreachable targets", "",
         "\"Reported as failure\": the solver's flag says it failed (for the analytic solver: it lists no "
         "solution within the limits). A solver that reached one of these targets would have stopped this run "
         "with an error.", "",
         *ik_table(run.unreach, False), "",
         "### Settings", "",
         *[f"- {run.settings[s]}" for s in (ARMBOOK_FULL, ARMBOOK_DEFAULT, "armbook analytic", *PEERS)], "",
         "## Where armbook's solve time goes (cProfile)", "",
         *profile_lines(run.profiles),
         "## Forward kinematics", "",
         "Same seeded in-limit configurations for every method; ns per configuration (total / count). "
         "\"worst |Δp|\": the largest difference from mj_kinematics' site position on the configurations both did.", "",
         *fk_lines(run.fk_rows), "",
         "## Interaction: one slider move of each chapter's main demo", "",
         f"Each demo is built by its builder (as the notebook does), given 3 untimed moves, then {run.moves} timed "
         "moves of the listed control to seeded random values across its range (log-uniform for a log slider). A "
         "move is setting the control's value, which runs its observers in the kernel (kinematics, render, plots, "
         "readouts), not the browser's repaint. A \"(re-plan)\" row times a control that plans and simulates a "
         "whole task on each move by design (at most 5 moves); it is listed, not held to the slider goal.", "",
         *slider_lines(run.slider_rows), "",
         "## The book's execution time", "",
         f"Measured: {run.book_what}; each notebook executed top to bottom in a fresh python3 kernel by nbconvert's "
         "`ExecutePreprocessor` (timeout 900 s per notebook, from the notebooks folder, as "
         "`lib/armbook/authoring.py` does) and NOT written back. Kernel start-up is included.", "",
         *book_lines(run.book_rows, run.book_what), ""]
    return "\n".join(L)
