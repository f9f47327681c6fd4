"""Subcommands of ``semantic-lookout``: one module each, each with ``register(subparsers)``.

A module's ``register`` adds its parser with ``subparsers.add_parser(name, help=..., description=...)``
and sets ``func`` to a handler ``(args) -> int`` via ``parser.set_defaults(func=...)``.
"""
