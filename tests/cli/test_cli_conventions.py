"""One command line: the conventions of :mod:`hil.cli.options` hold on every subcommand.

The tables are generated from the real parser, so a subcommand added later is
checked too: every long option's prefix is refused (no argparse abbreviation)
with a "did you mean" naming the option, the error names the subcommand's
help, every deprecated spelling warns once and does what the canonical one
does, and a folder ``--out`` shows ``DIR``.
"""
from __future__ import annotations

import argparse
import io
import sys

import pytest

from hil.cli import build_parser, main
from hil.cli.options import CANONICAL, DEPRECATED, warned

PARSER = build_parser()


def _commands(parser=PARSER, path=()):
    """(path, parser) of every subcommand that has options of its own (not only subcommands)."""
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            for name, child in action.choices.items():
                sub = any(isinstance(a, argparse._SubParsersAction) for a in child._actions)
                if not sub:
                    yield path + (name,), child
                yield from _commands(child, path + (name,))


COMMANDS = dict(_commands())


def _prefix_rows():
    rows = []
    for path, p in COMMANDS.items():
        options = {s for a in p._actions for s in a.option_strings}
        for a in p._actions:
            for s in a.option_strings:
                if not s.startswith("--") or len(s) < 7 or a.help is argparse.SUPPRESS:
                    continue
                prefix = s[:-2]
                if any(o.startswith(prefix) and o != s for o in options):
                    continue           # ambiguous prefix: no single suggestion to expect
                if prefix not in options:
                    rows.append((" ".join(path), prefix, s))
    return rows


PREFIX_ROWS = _prefix_rows()


def _error(argv, capsys) -> str:
    with pytest.raises(SystemExit) as e:
        PARSER.parse_args(argv)
    assert e.value.code == 2
    err = capsys.readouterr().err.strip()
    assert "\n" not in err and "Traceback" not in err
    return err


def test_the_tables_cover_the_command_line():
    assert len(COMMANDS) >= 15 and len(PREFIX_ROWS) >= 60
    assert {"demo", "simulate", "capability", "campaign", "fmu build", "tune dp"} <= {" ".join(k) for k in COMMANDS}


@pytest.mark.parametrize("command,prefix,option", PREFIX_ROWS)
def test_prefix_refused_with_did_you_mean(command, prefix, option, capsys):
    err = _error(command.split() + [prefix], capsys)
    assert f"unrecognized arguments: {prefix}" in err
    assert f"did you mean '{option}'?" in err
    assert f"(see 'semantic-lookout {command} --help')" in err


@pytest.mark.parametrize("argv,expect", [
    (["demoo"], "did you mean 'demo'?"),
    (["simulat", "dp_hold"], "did you mean 'simulate'?"),
    (["tune", "dpp"], "did you mean 'dp'?"),
    (["fmu", "biuld"], "did you mean 'build'?"),
    (["anomaly", "scroe"], "did you mean 'score'?"),
])
def test_unknown_subcommand_did_you_mean(argv, expect, capsys):
    err = _error(argv, capsys)
    assert "invalid choice" in err and expect in err
    assert "(see 'semantic-lookout" in err


DEPRECATED_ROWS = [(" ".join(path), old, new) for path, p in COMMANDS.items()
                   for old, new in DEPRECATED.items() if new in p._option_string_actions
                   and old in p._option_string_actions]


def test_deprecated_rows_exist():
    commands = {c for c, _, _ in DEPRECATED_ROWS}
    assert {"demo", "simulate", "capability", "evaluate", "fmu build"} <= commands
    # a spelling that only one subcommand ever had is an alias there only
    assert [c for c, o, _ in DEPRECATED_ROWS if o == "--latency"] == ["demo"]
    assert [c for c, o, _ in DEPRECATED_ROWS if o == "--params"] == ["fmu build"]


@pytest.mark.parametrize("command,old,new", DEPRECATED_ROWS)
def test_deprecated_alias_warns_once_and_acts_as_canonical(command, old, new, capsys):
    p = COMMANDS[tuple(command.split())]
    warned.discard(old)
    action = p._option_string_actions[new]
    alias = p._option_string_actions[old]
    assert (alias.dest, alias.nargs, alias.type, alias.choices) == (action.dest, action.nargs, action.type,
                                                                     action.choices)
    ns = argparse.Namespace(**{action.dest: action.default})
    value = [] if action.nargs == 0 else "7"
    alias(p, ns, value, old)
    alias(p, ns, value, old)
    assert getattr(ns, action.dest) == (True if action.nargs == 0 else "7")
    err = capsys.readouterr().err.strip().splitlines()
    assert err == [f"semantic-lookout {command}: warning: {old} is deprecated, use {new} ({CANONICAL[new]})"]
    # hidden from the help, the canonical spelling shown
    text = p.format_help()
    assert new in text and f"{old} " not in text.replace(f"({old}:", "")


def test_deprecated_alias_on_the_real_command_line(tmp_path, capsys):
    warned.clear()
    rc = main(["simulate", "dp_hold", "--out", str(tmp_path / "o"), "--no-plot", "--no-plot", "--quiet"])
    assert rc == 0
    err = capsys.readouterr().err
    assert err.count("--no-plot is deprecated, use --no-plots") == 1
    assert not list((tmp_path / "o").glob("*.png"))      # it did what --no-plots does


@pytest.mark.parametrize("argv,dest,value", [
    (["demo", "--latency", "5", "--out", "o"], "latency", "5"),
    (["fmu", "build", "--params", "v.yaml", "--out", "o"], "params", "v.yaml"),
])
def test_renamed_options_parse_through_the_old_spelling(argv, dest, value, capsys):
    """--latency and --params became --decision-latency and --vessel (the spellings other subcommands use)."""
    for old in ("--latency", "--params"):
        warned.discard(old)
    ns = PARSER.parse_args(argv)
    assert str(getattr(ns, dest)) == value
    assert "is deprecated, use --" in capsys.readouterr().err
    with pytest.raises(SystemExit):
        PARSER.parse_args(["evaluate", "x", "--latency", "5", "--out", "o"])    # never an evaluate option
    assert "did you mean '--decision-latency'?" in capsys.readouterr().err


@pytest.mark.parametrize("command", [" ".join(k) for k, p in COMMANDS.items() if "--out" in p._option_string_actions])
def test_out_metavar(command):
    p = COMMANDS[tuple(command.split())]
    action = p._option_string_actions["--out"]
    assert action.metavar is not None
    # a folder is DIR everywhere; a command writing one file names its kind (CACHE.npz, DECISION.json)
    assert action.metavar == "DIR" or "." in action.metavar


def test_one_spelling_per_shared_option():
    spellings = {s for p in COMMANDS.values() for a in p._actions if a.help is not argparse.SUPPRESS
                 for s in a.option_strings}
    assert not (spellings & set(DEPRECATED)), spellings & set(DEPRECATED)


@pytest.mark.parametrize("argv,expect", [
    (["demo", "--selector", "orcale"], "did you mean 'oracle'?"),
    (["demo", "--selector", "keep-staton"], "did you mean 'keep-station'?"),
])
def test_selector_name_did_you_mean(argv, expect, tmp_path, capsys):
    rc = main(argv + ["--out", str(tmp_path / "o")])
    assert rc == 2
    err = capsys.readouterr().err.strip()
    assert expect in err and "\n" not in err
    assert err.endswith("(see 'semantic-lookout demo --help')")
    assert not (tmp_path / "o").exists()


@pytest.mark.parametrize("argv,expect", [
    (["simulate", "dp_hld"], "did you mean 'dp_hold'?"),                               # shipped scenario
    (["cosim", "los_transt"], "did you mean 'los_transit'?"),
    (["fmu", "build", "--scenario", "los_transt"], "did you mean 'los_transit'?"),
    (["demo", "--scenario", "demo_harbor"], "did you mean 'demo_harbour'?"),
    (["render-scene", "harbour_demo_fir"], "did you mean 'harbour_demo_fire'?"),       # shipped scene
    (["campaign", "dp_gain_swep"], "did you mean 'dp_gain_sweep'?"),                  # shipped campaign
    (["candidates", "{img}", "--camera", "milliampere1_forwrd"], "did you mean 'milliampere1_forward'?"),
    (["select", "{dir}", "--selector", "clearence"], "did you mean 'clearance'?"),     # selector
    (["evaluate", "{dir}", "--methods", "oracle,forwad"], "did you mean 'forward'?"),  # method list
    (["cosim", "los_transit", "--engine", "libcosm"], "did you mean 'libcosim'?"),    # a choice
    (["capability", "--gust-spectrum", "harriss"], "did you mean 'harris'?"),
])
def test_names_did_you_mean_on_every_subcommand(argv, expect, tmp_path, capsys):
    (tmp_path / "img.png").write_bytes(b"")
    argv = [a.replace("{img}", str(tmp_path / "img.png")).replace("{dir}", str(tmp_path)) for a in argv]
    out = tmp_path / ("o.json" if argv[0] == "select" else "o")
    try:
        rc = main(argv + ["--out", str(out)])            # a check in the handler
    except SystemExit as e:                              # or argparse's
        rc = e.code
    assert rc == 2
    err = capsys.readouterr().err.strip()
    assert expect in err and "\n" not in err and "Traceback" not in err
    assert err.endswith(f"(see 'semantic-lookout {' '.join(argv[:2] if argv[0] == 'fmu' else argv[:1])} --help')")
    assert not out.exists()


def test_selector_registry_and_methods_did_you_mean():
    from lookout.evaluation import parse_methods
    from lookout.selector import get_selector

    with pytest.raises(ValueError, match="did you mean 'clearance'"):
        get_selector("clearence")
    with pytest.raises(ValueError, match="did you mean 'forward'"):
        parse_methods("forwad")


def test_override_timing_table_has_units_bounds_and_explains_stale_input(tmp_path, capsys):
    rc = main(["override-timing", "--no-transients", "--out", str(tmp_path / "o")])
    assert rc == 0
    captured = capsys.readouterr()
    lines = captured.err.splitlines()
    head = [i for i, line in enumerate(lines) if line.startswith("requirement")][0]
    assert lines[head].split() == ["requirement", "measured", "bound", "unit", "result"]
    rows = {line.split()[0]: line for line in lines[head + 2:] if line.split() and line.split()[-1] in ("PASS", "FAIL")}
    assert "3 +- 0.05  s" in rows["time_to_full_override_s"]
    assert "<= 0.333333  1/s" in rows["alpha_rate_limit"]
    note = [line for line in lines if line.startswith("note:")]
    assert len(note) == 1 and "loss-of-signal" in note[0] and "hands-off" in note[0]
    assert not [line for line in lines if line.startswith("t=")]     # no bare warning lines
    assert "wrote" in captured.out and "blend_profiles.png" in captured.out


class _Terminal(io.StringIO):
    """stderr as a terminal (progress bars are drawn on terminals only)."""

    def isatty(self):
        return True


def test_override_timing_shows_its_stages_on_a_terminal(tmp_path, monkeypatch):
    term = _Terminal()
    monkeypatch.setattr(sys, "stderr", term)
    rc = main(["override-timing", "--no-transients", "--out", str(tmp_path / "o")])
    assert rc == 0
    text = term.getvalue().replace("\r", "\n")
    for stage in ("joystick profiles through the blend", "blend_profiles.png",
                  "shared-control heading loop: poles and margins",
                  "shared_loop_margins.png", "timing.json"):
        assert f"override-timing: {stage}" in text, text[-800:]
    assert "(5/5 stages done" in text


@pytest.mark.parametrize("argv,option", [
    (["override-timing", "--rate", "1e6"], "--rate"),                    # a range check of vessel_model.limits
    (["tune", "dp", "--bandwidth", "5"], "--bandwidth"),
    (["capability", "--directions", "2"], "--directions"),               # a UsageError of the handler
    (["fmu", "build", "--n-sub", "101"], "--n-sub"),
])
def test_bad_option_value_names_the_help(argv, option, tmp_path, capsys):
    rc = main(argv + ["--out", str(tmp_path / "o")])
    assert rc == 2
    err = capsys.readouterr().err.strip()
    command = " ".join(argv[:2] if argv[0] in ("tune", "fmu") else argv[:1])
    assert err.startswith(f"semantic-lookout {command}: error: {option}: expected")
    assert err.endswith(f"(see 'semantic-lookout {command} --help')") and "\n" not in err


def test_bad_file_names_the_file_not_the_help(tmp_path, capsys):
    bad = tmp_path / "s.yaml"
    bad.write_text("just a string\n")
    assert main(["simulate", str(bad), "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err.strip()
    assert str(bad) in err and "--help" not in err
