"""The CLI layer: the ``semantic-lookout`` command (also ``python -m hil``).

- :mod:`hil.cli.app`: the parser, subcommand discovery and the one error
  boundary (exit 2 for unusable input, 1 for a failed run, 130 interrupted);
- :mod:`hil.cli.commands`: one module per subcommand, each with
  ``register(subparsers)``;
- :mod:`hil.cli.options`: the conventions every subcommand's parser goes
  through (one spelling per shared option, deprecated aliases, "did you mean");
- :mod:`hil.cli.vlm_options`: the VLM options several subcommands share.

The top layer: it may import every layer of ``hil``, and nothing imports it.
A subcommand's module imports its stack inside the handler, so that
``--help`` and the discovery of every subcommand stay fast.
"""
import os
import sys

from hil.cli.startup import interrupted_at_start_up, watch_start_up

__all__ = ["main", "build_parser", "UsageError", "LookoutParser"]


def _interrupted(argv) -> int:
    import signal

    signal.signal(signal.SIGINT, signal.SIG_IGN)
    print("semantic-lookout: interrupted", file=sys.stderr)
    if argv is None:
        sys.stderr.flush()
        os._exit(130)
    return 130


def main(argv=None) -> int:
    """The ``semantic-lookout`` console entry: :func:`hil.cli.app.main`, imported here so that a Ctrl-C
    during the start-up imports (numpy, CasADi, ...) ends in one line and status 130, not a traceback."""
    if argv is None:
        watch_start_up()
    try:
        from hil.cli import app  # deferred: the import itself is what a Ctrl-C at start-up interrupts
    except KeyboardInterrupt:
        return _interrupted(argv)
    if interrupted_at_start_up():
        return _interrupted(argv)
    return app.main(argv)


def __getattr__(name):
    # the rest of the public names, loaded on first use (the console entry above must not import them)
    if name in ("build_parser", "UsageError", "LookoutParser"):
        from hil.cli import app  # deferred: see main
        return getattr(app, name)
    raise AttributeError(f"module 'hil.cli' has no attribute {name!r}")
