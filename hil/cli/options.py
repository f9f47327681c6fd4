"""The command line's conventions, in one place every subcommand goes through.

- :data:`CANONICAL`: the one spelling of the options several subcommands share
  (``--out DIR``, ``--no-plots``, ``--quiet``, ``--vessel``, ``--decision-latency``),
  and :data:`DEPRECATED`: the old spellings, accepted but hidden from ``--help``,
  each warning once per run (on the subcommands of :data:`DEPRECATED_ON` only, for
  a spelling only those ever had);
- :func:`apply_conventions`: run on every (sub)command parser by
  :func:`hil.cli.app.build_parser` once the subcommands are registered: a
  folder ``--out`` without a metavar gets ``DIR``, every deprecated spelling of
  an option the parser has is added as its hidden alias;
- :func:`unknown_option_message`, :func:`invalid_choice_message`: the "did you
  mean" of an unknown option or name (argparse prefix matching is off:
  ``allow_abbrev=False`` on every parser, see :class:`hil.cli.app.LookoutParser`).

A new subcommand needs nothing of its own to follow these: it registers its
options under the canonical names; old names go in :data:`DEPRECATED`.
"""
from __future__ import annotations

import argparse
import re
import sys

from vessel_model.config import did_you_mean

__all__ = ["CANONICAL", "DEPRECATED", "DEPRECATED_ON", "apply_conventions", "deprecated_alias",
           "unknown_option_message", "invalid_choice_message", "warned"]

#: The shared options, their one spelling and what they mean everywhere.
CANONICAL = {
    "--out": "the output folder (metavar DIR), or the output file where a command writes one file",
    "--no-plots": "writes no figure, PNG or GIF",
    "--quiet": "no progress bar, no summary on stdout",
    "--vessel": "a vessel parameter file in YAML; default milliAmpere1",
    "--decision-latency": "the selector's decision latency in simulated time [s]",
}

#: Old spelling -> canonical spelling (hidden aliases; each warns once).
DEPRECATED = {
    "--no-plot": "--no-plots",
    "--no-frames": "--no-plots",
    "--latency": "--decision-latency",      # demo's name for what evaluate called --decision-latency
    "--params": "--vessel",                 # fmu build's name for capability's vessel parameter file
}

#: Old spellings that only ever existed on some subcommands: the alias is added there only.
DEPRECATED_ON = {
    "--latency": {"demo"},
    "--params": {"fmu build"},
}

#: The deprecated spellings used in this process (each warned about once).
warned: set = set()


class _DeprecatedAlias(argparse.Action):
    """An old spelling: does what the canonical option's action does, after one warning."""

    def __init__(self, option_strings, dest, target: argparse.Action, canonical: str, **kw):
        kw.pop("nargs", None)
        # the canonical option's value conversion, choices and metavar: the old spelling takes the same values
        super().__init__(option_strings, dest, nargs=target.nargs, type=target.type, choices=target.choices,
                         metavar=target.metavar, help=argparse.SUPPRESS, **kw)
        self.target = target
        self.canonical = canonical

    def __call__(self, parser, namespace, values, option_string=None):
        if option_string not in warned:
            warned.add(option_string)
            meaning = CANONICAL.get(self.canonical)
            print(f"{parser.prog}: warning: {option_string} is deprecated, use {self.canonical}"
                  + (f" ({meaning})" if meaning else ""), file=sys.stderr)
        self.target(parser, namespace, values, self.canonical)


def deprecated_alias(parser: argparse.ArgumentParser, old: str, canonical: str) -> None:
    """Accept ``old`` on ``parser`` as a hidden, warning alias of its option ``canonical``."""
    target = parser._option_string_actions[canonical]
    parser._add_action(_DeprecatedAlias([old], target.dest, target=target, canonical=canonical))


def apply_conventions(parser: argparse.ArgumentParser, command: str = "") -> None:
    """Bring one parser (of the subcommand ``command``, e.g. ``"fmu build"``) to the conventions.

    See the module docstring; an alias of :data:`DEPRECATED_ON` is added on its subcommands only.
    """
    for action in parser._actions:
        if "--out" in action.option_strings and action.metavar is None:
            action.metavar = "DIR"
    for old, canonical in DEPRECATED.items():
        if old in DEPRECATED_ON and command not in DEPRECATED_ON[old]:
            continue
        if canonical in parser._option_string_actions and old not in parser._option_string_actions:
            deprecated_alias(parser, old, canonical)


def _options_of(parser: argparse.ArgumentParser, with_hidden: bool = False) -> list:
    return [s for a in parser._actions for s in a.option_strings
            if s.startswith("--") and (with_hidden or a.help is not argparse.SUPPRESS)]


def unknown_option_message(parser: argparse.ArgumentParser, args) -> str:
    """``unrecognized arguments: ...`` with the closest option of ``parser`` for each unknown ``--x``."""
    hints = []
    for a in args:
        head = a.split("=", 1)[0]
        if head.startswith("--"):
            hint = did_you_mean(head, _options_of(parser))
            if hint:
                hints.append(f"{head}: did you mean {hint[len(' (did you mean '):-2]}?")
    return "unrecognized arguments: " + " ".join(args) + (f" ({'; '.join(hints)})" if hints else "")


_CHOICE = re.compile(r"invalid choice: '(?P<word>[^']*)' \(choose from (?P<choices>.*)\)$")


def invalid_choice_message(message: str) -> str:
    """argparse's ``invalid choice`` message with the closest choice (other messages unchanged)."""
    m = _CHOICE.search(message)
    if not m:
        return message
    choices = re.findall(r"'([^']*)'", m.group("choices"))
    return message + did_you_mean(m.group("word"), choices)
