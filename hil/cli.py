"""The ``semantic-lookout`` command.

Each subcommand lives in its own module under :mod:`hil.commands` and
exposes ``register(subparsers)``; this file only discovers and dispatches
them. A subcommand's handler returns an exit status. Errors in user input
(:class:`vessel_model.ConfigError` and other ``ValueError`` subclasses that
the command raises on purpose via :class:`UsageError`) exit with status 2 and
one clear message.
"""
from __future__ import annotations

import argparse
import importlib
import pkgutil
import sys

from vessel_model.config import ConfigError

__all__ = ["main", "build_parser", "UsageError"]


class UsageError(ValueError):
    """An argument or input file that cannot be used; exits with status 2."""


def build_parser() -> argparse.ArgumentParser:
    import hil.commands as commands

    parser = argparse.ArgumentParser(
        prog="semantic-lookout",
        description=(
            "Semantic Lookout: motion control, fallback maneuver selection and "
            "override verification for the milliAmpere1 autonomous ferry. "
            "Run 'semantic-lookout COMMAND --help' for the options of one command."
        ),
    )
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for info in sorted(pkgutil.iter_modules(commands.__path__), key=lambda m: m.name):
        if info.name.startswith("_"):
            continue
        module = importlib.import_module(f"hil.commands.{info.name}")
        module.register(sub)
    return parser


def main(argv=None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if not getattr(args, "func", None):
        parser.print_help()
        return 2
    try:
        return int(args.func(args) or 0)
    except (ConfigError, UsageError) as exc:
        print(f"semantic-lookout {args.command}: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f"semantic-lookout {args.command}: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
