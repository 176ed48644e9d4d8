"""The reader's language: English (the source) or Simplified Chinese.

    from armbook.language import set_language
    set_language("zh")      # the first cell of every Chinese notebook

Everything a reader sees that the book's code writes (a checker's feedback, a demo's labels
and captions, a figure's title and axis labels) goes through :func:`tr`:

    tr("the tip is {r:.3f} m from the shoulder", r=0.412)

The English text is the message's key (its *msgid*, in gettext's words); the Chinese text lives in
gettext catalogs, ``lib/armbook/locale/zh_CN/LC_MESSAGES/<module>.po``, one per module, which
``./book translate update`` extracts from the code. Placeholders (``{r:.3f}``) are filled in after
the lookup, so a translation may move them but keeps their names and formats. A message with
no translation yet, or one marked fuzzy (its English changed since it was translated), is shown in
English: a reader never sees a stale translation.

:func:`N_` marks a message that is stored first (a label in a table at import time) and
translated later, where it is shown, by ``tr(label)``.
"""

from __future__ import annotations

import ast
import re
import unicodedata
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

from armbook._checks import whole_number
from armbook.errors import InputTypeError, InputValueError

#: The languages the book is written in; English is the source.
LANGUAGES = ("en", "zh")
#: Where the code's catalogs live (one ``.po`` per module).
LOCALE_DIR = Path(__file__).resolve().parent / "locale" / "zh_CN" / "LC_MESSAGES"
#: Fonts with Chinese glyphs for matplotlib, after its own DejaVu Sans (which has none): Noto
#: (Debian's fonts-noto-cjk), then what Windows and macOS ship.
CJK_FONTS = ("Noto Sans CJK SC", "Source Han Sans SC", "Microsoft YaHei", "SimHei", "PingFang SC",
             "Heiti SC", "WenQuanYi Micro Hei")

_state = {"language": "en"}
_catalog: dict[str, str] | None = None


def language() -> str:
    """The language the book's code writes in now: ``"en"`` or ``"zh"``."""
    return _state["language"]


def set_language(code: str) -> None:
    """Write checker feedback, labels, captions and figure text in ``code`` (``"en"`` or ``"zh"``).

    For Chinese, matplotlib also gets a font with Chinese glyphs after its default one (the first
    of :data:`CJK_FONTS` that is installed; :func:`cjk_font` names it). Without any of them
    installed it raises, rather than draw boxes for every character.
    """
    if not isinstance(code, str):
        raise InputTypeError(f"code must be a language code, one of {LANGUAGES}, got {code!r}")
    if code not in LANGUAGES:
        raise InputValueError(f"code must be one of {LANGUAGES} (English, Simplified Chinese), got {code!r}")
    if code == "zh":
        _state["font"] = _use_cjk_font()
    _state["language"] = code


@contextmanager
def in_language(code: str) -> Iterator[None]:
    """``with in_language("zh"): ...`` writes in ``code`` inside the block, and restores the language after."""
    before = language()
    set_language(code)
    try:
        yield
    finally:
        set_language(before)


def cjk_font() -> str:
    """The font :func:`set_language` gave matplotlib for Chinese glyphs ("" before set_language("zh"))."""
    return _state.get("font", "")


def _use_cjk_font() -> str:
    """Put the first installed font of :data:`CJK_FONTS` behind matplotlib's default sans-serif font."""
    import matplotlib
    from matplotlib import font_manager

    installed = {f.name for f in font_manager.fontManager.ttflist}
    found = [name for name in CJK_FONTS if name in installed]
    if not found:
        raise RuntimeError("no font with Chinese glyphs is installed for matplotlib; install one of "
                           f"{', '.join(CJK_FONTS)} (on Debian or Ubuntu: apt-get install fonts-noto-cjk)")
    families = [f for f in matplotlib.rcParams["font.sans-serif"] if f not in CJK_FONTS]
    matplotlib.rcParams["font.sans-serif"] = families[:1] + [found[0]] + families[1:]
    # matplotlib falls back glyph by glyph only along font.family's list (font.sans-serif gives
    # it one font): the default sans-serif font first, then the CJK one for what it lacks
    matplotlib.rcParams["font.family"] = ["sans-serif", found[0]]
    matplotlib.rcParams["axes.unicode_minus"] = False  # the CJK fonts' minus sign, not U+2212 they may lack
    return found[0]


def N_(message: str) -> str:
    """Mark ``message`` for translation without translating it now; :func:`tr` translates it where shown."""
    return message


def tr(message: str, /, **values) -> str:
    """``message`` in the reader's language, with ``values`` formatted into its placeholders.

    ``tr("r = {r:.3f} m", r=0.5)`` is ``"r = 0.500 m"`` in English. The lookup uses the message
    as written, before formatting; braces that are not placeholders are doubled (``{{``), as in
    :meth:`str.format`, whether or not values are given.
    """
    if not isinstance(message, str):
        raise InputTypeError(f"message must be a string, got {message!r}")
    text = message
    if _state["language"] == "zh":
        text = _zh_catalog().get(message) or message
    return text.format(**values)


def translated(text: str) -> str:
    """``text`` in the reader's language where a catalog holds it (a label marked with :func:`N_`,
    passed in by a notebook cell), else ``text`` as it is (also when it is not a string: a label
    left out, ``None``). Unlike :func:`tr` nothing is formatted: the text may come from a reader's
    cell, braces and all."""
    if not isinstance(text, str) or _state["language"] != "zh":
        return text
    return _zh_catalog().get(text) or text


def text_width(text: str) -> int:
    """How many columns ``text`` takes in a monospace font: a wide (CJK) character takes two."""
    if not isinstance(text, str):
        raise InputTypeError(f"text must be a string, got {text!r}")
    return sum(2 if unicodedata.east_asian_width(c) in "WF" else 1 for c in text)


def pad(text: str, width: int, align: str = "<") -> str:
    """``text`` filled with spaces to ``width`` monospace columns, left (``"<"``) or right (``">"``)
    aligned: ``f"{text:<{width}}"`` for text with Chinese characters in it."""
    if align not in ("<", ">"):
        raise InputValueError(f"align must be '<' (left) or '>' (right), got {align!r}")
    width = whole_number("width", width, minimum=0)
    fill = " " * max(0, width - text_width(text))
    return fill + text if align == ">" else text + fill


def _zh_catalog() -> dict[str, str]:
    """Every translated, non-fuzzy message of the code's catalogs, read once."""
    global _catalog
    if _catalog is None:
        _catalog = {}
        for path in sorted(LOCALE_DIR.glob("*.po")):
            for entry in read_po(path.read_text(encoding="utf-8")):
                if entry.msgstr and not entry.fuzzy and not entry.obsolete:
                    _catalog[entry.msgid] = entry.msgstr
    return _catalog


class PoEntry:
    """One message of a ``.po`` file: its English ``msgid``, the translation ``msgstr`` ("" if none yet)."""

    __slots__ = ("msgid", "msgstr", "fuzzy", "obsolete")

    def __init__(self, msgid: str, msgstr: str, fuzzy: bool, obsolete: bool) -> None:
        self.msgid, self.msgstr, self.fuzzy, self.obsolete = msgid, msgstr, fuzzy, obsolete


def read_po(text: str) -> list[PoEntry]:
    """The entries of a gettext ``.po`` file's text (the header entry, msgid "", left out).

    Enough of the format for the catalogs that Babel writes: entries separated by blank lines,
    ``#,`` flags (fuzzy), obsolete ``#~`` entries, strings continued over several quoted lines;
    comments and previous msgids (``#|``) are skipped.
    """
    entries = []
    for block in re.split(r"\n\s*\n", text):
        fields, flags, obsolete, key = {}, set(), False, None
        for raw in block.splitlines():
            line = raw.strip()
            if line.startswith("#~"):
                obsolete, line = True, line[2:].strip()
                if line.startswith("|"):
                    continue
            if line.startswith("#,"):
                flags |= {f.strip() for f in line[2:].split(",")}
            elif not line or line.startswith("#"):
                continue
            elif match := re.match(r'^(msgctxt|msgid|msgstr)\s+(".*")$', line):
                key = match.group(1)
                fields[key] = ast.literal_eval(match.group(2))
            elif line.startswith('"') and key is not None:
                fields[key] += ast.literal_eval(line)
            else:
                raise InputValueError(f"not a line of a .po file: {raw!r}")
        if fields.get("msgid"):
            entries.append(PoEntry(fields["msgid"], fields.get("msgstr", ""), "fuzzy" in flags, obsolete))
    return entries
