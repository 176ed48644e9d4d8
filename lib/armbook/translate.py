"""``./book translate``: keep the Chinese edition in step with the English one.

    ./book translate update [NN|module ...] [--prune]   merge the English messages into the catalogs
    ./book translate build  [NN ...]                    write notebooks/zh/ from the English and the catalogs
    ./book translate check  [NN|module ...]             list what is missing, stale or inconsistent

See :mod:`armbook.translation` for the workflow and :mod:`armbook.translation_checks` for the checks.
"""

from __future__ import annotations

import argparse
import sys

from armbook import translation
from armbook.translation_checks import check


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="./book translate", description=__doc__.split("\n\n")[0])
    parser.add_argument("action", choices=["update", "build", "check"])
    parser.add_argument("chapters", nargs="*", help="two-digit chapter numbers (default: all)")
    parser.add_argument("--prune", action="store_true", help="update: drop obsolete entries")
    args = parser.parse_args(argv)
    if args.action == "update":
        print("\n".join(translation.update(args.chapters, args.prune)))
    elif args.action == "build":
        print("\n".join(translation.build(args.chapters)))
    else:
        problems = check(args.chapters)
        print("\n".join(map(str, problems)) or "the Chinese edition is complete and in step")
        return 1 if problems else 0
    return 0


if __name__ == "__main__":
    sys.exit(main())
