"""Checked exercises and write-it-yourself checks, one module per chapter in reading order.

Exercises are numbered by chapter (Exercise 4.1 is the first exercise of chapter 4); the four
exercises of the source chapter keep its wording and say which of its exercises they are. Every
checker recomputes the answer with the book's own helpers, so a wrong answer gets the number it
should have matched and the likely mistake, not just "wrong".

A *write-it-yourself* cell holds an algorithm as a reader would write it; :func:`compare_with`
runs it next to the library's version on many inputs and says whether they agree to 1e-12, or
where they first differ.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from armbook._checks import callable_, positive_number, whole_number
from armbook.errors import InputValueError
from armbook.language import tr


@dataclass
class Feedback:
    """The verdict on an answer: one line per item, and whether all of it is right."""

    lines: list[str]
    all_correct: bool

    def __str__(self) -> str:
        head = tr("All correct.") if self.all_correct else tr("Not quite; see the lines marked WRONG.")
        return "\n".join([head, *self.lines])

    def _repr_pretty_(self, printer, cycle) -> None:
        printer.text(str(self))

    def __bool__(self) -> bool:
        return self.all_correct


def mark(right: bool, text: str) -> str:
    """One line of feedback: ``"  right: text"`` or ``"  WRONG: text"``, the marker in the reader's language.

    A checker decides with booleans and only then writes words: never test a line's text
    (it is Chinese in the Chinese edition).
    """
    return "  " + (tr("right: {text}", text=text) if right else tr("WRONG: {text}", text=text))


def _as_array(value) -> np.ndarray | None:
    """``value`` as a float array, or None when it is not numeric (a string, None, an object)."""
    try:
        array = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        return None
    return array


def compare_with(mine: Callable, reference: Callable, cases: Sequence[tuple], what: str,
                 describe: Callable[[tuple], str] = repr, tol: float = 1e-12,
                 shown: int = 3) -> Feedback:
    """Run ``mine(*args)`` and ``reference(*args)`` for every ``args`` in ``cases`` and compare.

    They agree on a case when the results have the same shape and differ by at most ``tol`` in
    every entry (absolute). ``what`` names the quantity ("the tip position (m)"); ``describe``
    turns a case into words for the report. The feedback states the number of cases and the
    largest difference, or, for the first ``shown`` cases that disagree, both results and the
    entry where they differ most. An exception in ``mine`` is reported as such, with its case.
    """
    callable_("mine", mine)
    callable_("reference", reference)
    tol = positive_number("tol", tol)
    shown = whole_number("shown", shown)
    cases = list(cases)
    if not cases:
        raise InputValueError("cases must hold at least one case")
    worst, bad = 0.0, []
    for args in cases:
        expected = np.asarray(reference(*args), dtype=float)
        try:
            got = mine(*args)
        except Exception as error:  # noqa: BLE001 (the reader's code: any error is reported, not raised)
            bad.append(mark(False, tr("for {case} your function raised {error_type}: {error}", case=describe(args),
                                      error_type=type(error).__name__, error=error)))
            continue
        got_array = _as_array(got)
        if got_array is None:
            bad.append(mark(False, tr("for {case} your function returned {kind} {value}, not numbers",
                                      case=describe(args), kind=type(got).__name__, value=f"{got!r:.60}")))
            continue
        if got_array.shape != expected.shape:
            bad.append(mark(False, tr("for {case} your result has shape {shape}; {what} has shape {expected}",
                                      case=describe(args), shape=got_array.shape, what=what,
                                      expected=expected.shape)))
            continue
        if not np.all(np.isfinite(got_array)):
            bad.append(mark(False, tr("for {case} your result holds NaN or inf: {values}", case=describe(args),
                                      values=np.array2string(got_array, precision=4))))
            continue
        diff = np.abs(got_array - expected)
        largest = float(diff.max()) if diff.size else 0.0
        worst = max(worst, largest)
        if largest > tol:
            at = np.unravel_index(int(diff.argmax()), diff.shape) if diff.ndim else ()
            yours = np.array2string(got_array, precision=6, suppress_small=True)
            library = np.array2string(expected, precision=6, suppress_small=True)
            if at:
                text = tr("for {case} yours differs by {largest:.3g} (largest at index {index}):\n"
                          "    yours:   {yours}\n    library: {library}", case=describe(args), largest=largest,
                          index=tuple(int(i) for i in at), yours=yours, library=library)
            else:
                text = tr("for {case} yours differs by {largest:.3g}:\n"
                          "    yours:   {yours}\n    library: {library}", case=describe(args), largest=largest,
                          yours=yours, library=library)
            bad.append(mark(False, text))
    if not bad:
        return Feedback([mark(True, tr("{what} agrees with the library on all {n} cases; "
                                       "largest difference {worst:.1e} (allowed {tol:g}).",
                                       what=what, n=len(cases), worst=worst, tol=tol))], True)
    lines = bad[:shown]
    if len(bad) > shown:
        lines.append("  " + tr("... and {more} more of the {n} cases differ.", more=len(bad) - shown, n=len(cases)))
    else:
        lines.append("  " + tr("{bad} of the {n} cases differ.", bad=len(bad), n=len(cases)))
    return Feedback(lines, False)


def is_close(given: float, truth: float, rtol: float) -> bool:
    """Whether ``given`` is within the relative tolerance ``rtol`` of ``truth`` (both finite)."""
    return math.isfinite(given) and abs(given - truth) <= rtol * abs(truth)
