"""``semantic-lookout examples``: list the shipped scenarios, scenes, campaigns and cameras, or copy them out."""
from __future__ import annotations

import shutil
from pathlib import Path

from hil.cli import UsageError

__all__ = ["register"]

DESCRIPTION = """\
List the example files shipped with the package, one line each: kind, name
and what it is. Every command that reads such a file takes its name instead of
a path (`semantic-lookout simulate dp_hold --out d`, `render-scene
fire_boat_ahead --out d`); a path to an existing file always wins over a
name (--verbose says so when both exist). --copy DIR writes them out, in
their layout (scenes/, campaigns/, cameras/ beside the scenarios) so that the
references between them still hold, for editing.
"""


def register(subparsers) -> None:
    from hil.examples import KINDS

    p = subparsers.add_parser("examples", help="list the shipped example scenarios, scenes, campaigns, cameras; "
                                               "--copy DIR writes them out", description=DESCRIPTION)
    p.add_argument("--kind", action="append", choices=list(KINDS), metavar="KIND",
                   help=f"only this kind ({', '.join(KINDS)}); repeatable")
    p.add_argument("--paths", action="store_true", help="also print where each file is")
    p.add_argument("--copy", type=Path, metavar="DIR", help="write the examples into DIR (created if missing)")
    p.add_argument("--force", action="store_true", help="with --copy: overwrite files in DIR that differ")
    p.set_defaults(func=_run)


def _run(args) -> int:
    from hil.examples import KINDS, copy_examples, examples_root, list_examples

    if args.force and args.copy is None:
        raise UsageError("--force is for --copy")
    kinds = args.kind or list(KINDS)
    if args.copy is not None:
        try:
            written = copy_examples(args.copy, force=args.force, kinds=kinds)
        except (FileExistsError, NotADirectoryError) as exc:
            raise UsageError(f"--copy: {exc}") from None
        except OSError as exc:
            raise UsageError(f"--copy: cannot write into {args.copy}: {exc}") from None
        total = len(list_examples(kinds))
        print(f"wrote {len(written)} of {total} example files to {args.copy}"
              + (f" ({total - len(written)} already there and identical)" if len(written) < total else ""))
        return 0
    items = list_examples(kinds)
    width = max((len(e.name) for e in items), default=0)
    cols = shutil.get_terminal_size((120, 24)).columns
    for e in items:
        head = f"{e.kind:<8} {e.name:<{width}}  "
        text = str(e.path) if args.paths else e.description
        room = max(cols - len(head), 20)
        if not args.paths and len(text) > room:
            first = text.split(". ")[0].rstrip(".") + "."
            text = first if len(first) <= room else text[:room - 3].rstrip() + "..."
        print(head + text)
    print(f"{len(items)} examples in {examples_root()}; pass a NAME where a command takes a file "
          f"(see 'semantic-lookout examples --help')")
    return 0
