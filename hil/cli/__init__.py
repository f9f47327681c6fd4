"""The CLI layer: the ``semantic-lookout`` command (also ``python -m hil``).

- :mod:`hil.cli.app`: the parser, subcommand discovery and the one error
  boundary (exit 2 for unusable input, 1 for a failed run, 130 interrupted);
- :mod:`hil.cli.commands`: one module per subcommand, each with
  ``register(subparsers)``;
- :mod:`hil.cli.vlm_options`: the VLM options several subcommands share.

The top layer: it may import every layer of ``hil``, and nothing imports it.
A subcommand's module imports its stack inside the handler, so that
``--help`` and the discovery of every subcommand stay fast.
"""
from hil.cli.app import LookoutParser, UsageError, build_parser, main

__all__ = ["main", "build_parser", "UsageError", "LookoutParser"]
