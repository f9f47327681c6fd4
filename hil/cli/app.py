"""The ``semantic-lookout`` command.

Each subcommand lives in its own module under :mod:`hil.cli.commands` and
exposes ``register(subparsers)``; this file only discovers and dispatches
them. A subcommand's handler returns an exit status.

:func:`main` is the one error boundary of every subcommand:

- an unusable input (:class:`vessel_model.ConfigError`, :class:`UsageError`, an
  argument argparse rejects, a file that cannot be read or written) prints one line
  naming the file or option and what was expected, and exits with status 2;
- any other exception prints one line (what failed, the input the command was
  working on, "re-run with --debug for the traceback") and exits with status 1;
  ``--debug`` (anywhere on the command line) prints the traceback instead;
- Ctrl-C prints ``interrupted`` and exits with status 130.

Output folders opened with :func:`vessel_model.files.begin_output_dir` carry
``INCOMPLETE.json`` (``"complete": false`` and the reason) unless the command
finished; a folder the run created and left empty is removed.
"""
from __future__ import annotations

import argparse
import importlib
import os
import pkgutil
import platform
import sys
from pathlib import Path

from vessel_model.config import ConfigError, UsageError

__all__ = ["main", "build_parser", "UsageError", "LookoutParser"]

PROG = "semantic-lookout"


class LookoutParser(argparse.ArgumentParser):
    """An argument parser whose errors are one line (the usage is one ``--help`` away)."""

    def error(self, message):  # noqa: D401 - argparse API
        self.exit(2, f"{self.prog}: error: {message} (see '{self.prog} --help')\n")


#: Distributions that ``--version`` reports beside the package (label, distribution names to try).
_VERSIONED = (("casadi", ("casadi",)), ("fmpy", ("fmpy",)), ("libcosimpy", ("libcosimpy",)),
              ("opencv", ("opencv-python-headless", "opencv-python", "opencv-contrib-python-headless",
                          "opencv-contrib-python")),
              ("onnxruntime", ("onnxruntime", "onnxruntime-gpu")))


def version_text() -> str:
    """The package version, the Python running it and the versions of its main engines."""
    from importlib import metadata

    def dist_version(*dists):
        for d in dists:
            try:
                return metadata.version(d)
            except metadata.PackageNotFoundError:
                continue
        return None

    own = dist_version("semantic-lookout") or "(not installed: run from a source tree)"
    parts = []
    for label, dists in _VERSIONED:
        v = dist_version(*dists)
        if v is None and label == "libcosimpy":
            parts.append("libcosimpy not installed (pip install 'semantic-lookout[osp]')")
        else:
            parts.append(f"{label} {v or 'not installed'}")
    return (f"semantic-lookout {own} (Python {platform.python_version()})\n" + ", ".join(parts))


class _VersionAction(argparse.Action):
    def __init__(self, option_strings, dest=argparse.SUPPRESS, default=argparse.SUPPRESS, help=None):
        super().__init__(option_strings, dest=dest, default=default, nargs=0, help=help)

    def __call__(self, parser, namespace, values, option_string=None):
        print(version_text())
        parser.exit(0)


def _subparsers(parser):
    """``parser`` and every (nested) subcommand parser under it."""
    yield parser
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            for child in action.choices.values():
                yield from _subparsers(child)


def build_parser() -> argparse.ArgumentParser:
    import hil.cli.commands as commands

    parser = LookoutParser(
        prog=PROG,
        description=(
            "Semantic Lookout: motion control, fallback maneuver selection and "
            "override verification for the milliAmpere1 autonomous ferry. "
            "Run 'semantic-lookout COMMAND --help' for the options of one command."
        ),
        epilog=("Exit status: 0 done, 1 the run failed or stopped early (partial outputs are marked "
                "\"complete\": false), 2 unusable input (one line names the file or option), 130 interrupted. "
                "--debug (anywhere) prints the traceback of an unexpected error."),
    )
    parser.add_argument("--debug", action="store_true",
                        help="print the Python traceback of an unexpected error (also accepted after COMMAND)")
    parser.add_argument("--version", action=_VersionAction,
                        help="print the package version and those of casadi, fmpy, libcosimpy, opencv, onnxruntime")
    parser.add_argument("--verbose", "-v", action="store_true",
                        help="say more (e.g. which file a name resolved to); also accepted after COMMAND")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=LookoutParser)
    for info in sorted(pkgutil.iter_modules(commands.__path__), key=lambda m: m.name):
        if info.name.startswith("_"):
            continue
        module = importlib.import_module(f"hil.cli.commands.{info.name}")
        module.register(sub)
    for p in _subparsers(parser):
        if p is not parser and "--verbose" not in p._option_string_actions:
            flags = ["--verbose"] + ([] if "-v" in p._option_string_actions else ["-v"])
            p.add_argument(*flags, action="store_true", default=argparse.SUPPRESS,
                           help="say more (e.g. which file a name resolved to)")
    return parser


def _one_line(text) -> str:
    return " ".join(str(text).split())


def _inputs(args) -> list:
    """The input files and folders on the command line (for the message of an unexpected error)."""
    found = []
    for name, value in vars(args).items():
        if name in ("func", "out", "command", "debug") or isinstance(value, bool):
            continue
        for v in value if isinstance(value, (list, tuple)) else [value]:
            if isinstance(v, (str, Path)) and str(v) and len(str(v)) < 300:
                try:
                    if Path(v).exists():
                        found.append(str(v))
                except (OSError, ValueError):
                    pass
    return found


def _command_name(args) -> str:
    parts = [PROG, getattr(args, "command", None) or ""]
    for name in ("tune_command", "anomaly_command", "fmu_command"):
        if getattr(args, name, None):
            parts.append(getattr(args, name))
    return " ".join(p for p in parts if p)


def _os_error_message(exc: OSError) -> str:
    what = exc.strerror or exc.__class__.__name__
    if exc.filename is not None:
        return f"{exc.filename}: {what}"
    return _one_line(exc)


def main(argv=None) -> int:
    from vessel_model.files import end_outputs

    as_program = argv is None
    argv = list(sys.argv[1:] if argv is None else argv)
    # --debug is accepted anywhere before a lone "--"
    cut = argv.index("--") if "--" in argv else len(argv)
    debug = "--debug" in argv[:cut] or bool(os.environ.get("SEMANTIC_LOOKOUT_DEBUG"))
    argv = [a for i, a in enumerate(argv) if not (i < cut and a == "--debug")]
    from hil.examples import collect_notes

    parser = build_parser()
    with collect_notes() as notes:       # the resolver's notes; shown with --verbose, known only after parsing
        args = parser.parse_args(argv)
    if args.verbose:
        for note in notes:
            print(f"{PROG}: {note}", file=sys.stderr)
    if not getattr(args, "func", None):
        parser.print_help()
        return 2
    name = _command_name(args)
    if as_program:
        from vessel_model import interrupt
        interrupt.install()   # Ctrl-C recorded, so the long loops stop even where a C extension ate it
    try:
        status = int(args.func(args) or 0)
    except (ConfigError, UsageError) as exc:
        end_outputs(f"error: {_one_line(exc)}", remove_if_empty=True)
        print(f"{name}: error: {_one_line(exc)}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        import signal

        signal.signal(signal.SIGINT, signal.SIG_IGN)   # a second Ctrl-C must not cut the clean-up short
        left = end_outputs("interrupted", remove_if_empty=True)
        where = f"; partial results in {', '.join(map(str, left))} (INCOMPLETE.json)" if left else ""
        print(f"{name}: interrupted{where}", file=sys.stderr)
        if as_program:
            # An interrupt that passed through an import inside a C extension leaves CPython's
            # "unhandled KeyboardInterrupt" flag set, and the interpreter would then end itself by
            # SIGINT (status -2) although the interrupt was handled: end here with 130.
            sys.stdout.flush()
            sys.stderr.flush()
            os._exit(130)
        return 130
    except OSError as exc:
        if debug:
            import traceback
            traceback.print_exc()
        end_outputs(f"error: {_os_error_message(exc)}", remove_if_empty=True)
        print(f"{name}: error: {_os_error_message(exc)}", file=sys.stderr)
        return 2
    except Exception as exc:  # noqa: BLE001 - the one boundary: no traceback for a user
        if debug:
            import traceback
            traceback.print_exc()
        left = end_outputs(f"failed: {exc.__class__.__name__}: {_one_line(exc)}", remove_if_empty=True)
        inputs = _inputs(args)
        if inputs:
            on = f" while working on {', '.join(inputs)}"
        else:
            import shlex
            on = f" while running '{PROG} {shlex.join(argv)[:200]}'"
        kept = f"; partial results in {', '.join(map(str, left))} (INCOMPLETE.json)" if left else ""
        msg = _one_line(exc)[:300] or "(no message)"
        tip = "" if debug else "; re-run with --debug for the traceback"
        print(f"{name}: unexpected error{on}: {exc.__class__.__name__}: {msg}{kept}{tip}", file=sys.stderr)
        return 1
    end_outputs(None)
    return status


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
