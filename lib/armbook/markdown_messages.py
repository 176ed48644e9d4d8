"""A Markdown cell as translatable messages: one per paragraph, heading, list item or table row.

:func:`markdown_units` cuts a cell's Markdown into units. A unit is a piece of text to translate
(``message`` is True) with the Markdown around it (``prefix``: a heading's ``## ``, a list
item's ``1. `` and its indent, a quote's ``> ``), or a piece kept as it is: display math
(``$$ ... $$``), table separator rows, and HTML tags on a line of their own without text. A
paragraph's lines are joined into one line, so a translator sees a sentence, not its wrapping.
Fenced blocks (an ASCII diagram, a code example) are one message each, kept line for line.

:func:`translate_markdown` puts the units back together with each message replaced by what
``lookup`` returns for it; with ``lookup`` the identity it gives the same Markdown document, its
paragraphs unwrapped.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import dataclass

_HEADING = re.compile(r"^(\s*#{1,6}\s+)(.*)$")
_ITEM = re.compile(r"^(\s*(?:[-*+]|\d+[.)])\s+)(.*)$")
_QUOTE = re.compile(r"^(\s*>\s?)(.*)$")
_TABLE_SEPARATOR = re.compile(r"^\s*\|?\s*:?-+:?\s*(\|\s*:?-+:?\s*)*\|?\s*$")
_TAGS_ONLY = re.compile(r"^\s*(<[^>]+>\s*)+$")


@dataclass(frozen=True)
class Unit:
    """A piece of a Markdown cell: ``text`` after ``prefix``; a ``message`` is translated."""

    prefix: str
    text: str
    message: bool
    block_end: bool = False  # a blank line follows this unit


def _blocks(source: str) -> list[list[str]]:
    """The cell's lines in blocks separated by blank lines; a fence or $$ block is one block."""
    blocks, current, fence = [], [], None
    for line in source.split("\n"):
        stripped = line.strip()
        if fence is not None:
            current.append(line)
            if (fence == "$$" and stripped.endswith("$$")) or (stripped.startswith(fence) and stripped.strip("`~") == ""):
                blocks.append(current)
                current, fence = [], None
            continue
        opener = re.match(r"^(`{3,}|~{3,})", stripped)
        if opener or (stripped.startswith("$$") and not (len(stripped) > 2 and stripped.endswith("$$"))):
            if current:
                blocks.append(current)
            current, fence = [line], opener.group(1) if opener else "$$"
            continue
        if not stripped:
            if current:
                blocks.append(current)
            current = []
            continue
        current.append(line)
    if current:
        blocks.append(current)
    return blocks


def _block_units(lines: list[str]) -> list[Unit]:
    first = lines[0].strip()
    if re.match(r"^(`{3,}|~{3,})", first):
        return [Unit("", "\n".join(lines), True)]
    if first.startswith("$$"):
        return [Unit("", "\n".join(lines), False)]
    units: list[Unit] = []
    prefix, parts = None, []

    def close() -> None:
        nonlocal prefix, parts
        if prefix is not None:
            units.append(Unit(prefix, " ".join(parts), True))
        prefix, parts = None, []

    for line in lines:
        stripped = line.strip()
        if stripped.startswith("$$") and stripped.endswith("$$") and len(stripped) > 4:
            close()
            units.append(Unit("", line, False))
        elif stripped.startswith("|"):
            close()
            separator = _TABLE_SEPARATOR.match(line) is not None
            units.append(Unit("", line, not separator))
        elif _TAGS_ONLY.match(line):
            close()
            units.append(Unit("", line, False))
        elif stripped.startswith("<") and re.match(r"^\s*<[a-z]", line) and stripped.endswith(">"):
            close()
            units.append(Unit("", line, True))  # an HTML line with text in it: <summary>Hint</summary>
        elif m := (_HEADING.match(line) or _ITEM.match(line)):
            close()
            prefix, parts = m.group(1), [m.group(2).strip()]
            if _HEADING.match(line):
                close()
        elif m := _QUOTE.match(line):  # a quote's lines join into one message, as a paragraph's do
            if prefix is None or not prefix.lstrip().startswith(">"):
                close()
                prefix, parts = m.group(1), []
            parts.append(m.group(2).strip())
        elif prefix is not None:
            parts.append(stripped)
        else:
            prefix, parts = re.match(r"^\s*", line).group(0), [stripped]
    close()
    return units


def markdown_units(source: str) -> list[Unit]:
    """The units of a Markdown cell, in order; the last unit of each block has ``block_end``."""
    units = []
    for block in _blocks(source):
        block_units = _block_units(block)
        block_units[-1] = Unit(block_units[-1].prefix, block_units[-1].text, block_units[-1].message, True)
        units += block_units
    return units


def markdown_messages(source: str) -> list[str]:
    """The messages of a Markdown cell (what a translator translates), in order."""
    return [u.text for u in markdown_units(source) if u.message and u.text.strip()]


def translate_markdown(source: str, lookup: Callable[[str], str]) -> str:
    """The cell's Markdown with every message replaced by ``lookup(message)``.

    A translation that runs over several lines keeps a list item's continuation lines
    indented under the item's text.
    """
    out = []
    for unit in markdown_units(source):
        text = lookup(unit.text) if unit.message and unit.text.strip() else unit.text
        indent = "\n" + " " * len(unit.prefix) if _ITEM.match(unit.prefix + "x") else "\n"
        out.append(unit.prefix + text.replace("\n", indent) + ("\n" if unit.block_end else ""))
    return "\n".join(out).rstrip("\n")
