"""Options shared by the subcommands that call a chat-completions server (select, demo, evaluate, anomaly)."""
from __future__ import annotations

from hil.cli import UsageError

REQUEST_OPTION_HELP = (
    "provider field added to every request body, KEY=VALUE (repeatable); VALUE is JSON where it parses, else a "
    "string: reasoning_effort=low, temperature=0.2, 'thinking={\"type\": \"enabled\", \"budget_tokens\": 1024}', "
    "'chat_template_kwargs={\"enable_thinking\": false}'. Recorded in the output; model, messages, "
    "response_format, seed and stream cannot be set this way")


def add_request_option(parser) -> None:
    """Add ``--request-option KEY=VALUE`` (repeatable) to ``parser``."""
    parser.add_argument("--request-option", action="append", default=[], metavar="KEY=VALUE",
                        dest="request_option", help=REQUEST_OPTION_HELP)


def request_options(args) -> dict:
    """The parsed ``--request-option`` items of ``args``; a bad item is a :class:`UsageError` (exit 2)."""
    from lookout.selector.client import parse_request_options

    try:
        return parse_request_options(getattr(args, "request_option", None) or ())
    except ValueError as exc:
        raise UsageError(str(exc)) from None
