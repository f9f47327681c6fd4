"""``roc`` bad input: one line naming what is wrong, exit status 2, before anything is served."""
import socket
import subprocess
import sys

import pytest

from hil.cli import main
from roc_live_fixtures import ROC_COMMAND, ROOT


def _run(argv, capsys):
    rc = main(["roc", *argv])
    err = capsys.readouterr().err.strip().splitlines()
    return rc, err


@pytest.mark.parametrize("argv, says", [
    (["--speed", "0"], "--speed: expected a factor in (0, 20]"),
    (["--speed", "-2"], "--speed: expected a factor in (0, 20]"),
    (["--speed", "1000"], "--speed: expected a factor in (0, 20]"),
    (["--speed", "nan"], "--speed"),
    (["--speed", "inf"], "--speed: expected a factor in (0, 20]"),
    (["--port", "70000"], "--port: expected a port 0..65535"),
    (["--fps", "0.5"], "--fps: expected 1..30"),
    (["no_such_scenario"], "SCENARIO: 'no_such_scenario' is neither a file nor a shipped scenario name"),
    (["--host", "0.0.0.0"], "--host: 0.0.0.0 is not a loopback address: serving it needs --token"),
    (["--host", "127.0.0.1", "--token", "short"], "--token: expected at least 8"),
    (["--model", "m"], "--model: needs --vlm-url"),
    (["--selector", "coin-flip"], "--selector: unknown offline selector 'coin-flip'"),
    (["--replay", str(ROOT / "scenarios")], "no log.csv in the folder"),
    (["--replay", str(ROOT / "no" / "such" / "dir")], "expected a run folder"),
    (["--replay", str(ROOT / "scenarios"), "demo_harbour"], "--replay: plays a recorded run: SCENARIO does not apply"),
])
def test_bad_input_exits_2_with_one_line(argv, says, capsys):
    rc, err = _run(argv + ([] if "--port" in argv else ["--port", "0"]), capsys)
    assert rc == 2
    assert len(err) == 1, err
    assert err[0].startswith("semantic-lookout roc: error: ")
    assert says in err[0]


def test_busy_port_exits_2_naming_it(capsys):
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        s.listen(1)
        port = s.getsockname()[1]
        rc, err = _run(["--port", str(port)], capsys)
    assert rc == 2 and len(err) == 1
    assert f"--port: 127.0.0.1:{port} is busy" in err[0]


def test_record_folder_that_is_a_file_exits_2(tmp_path, capsys):
    f = tmp_path / "taken"
    f.write_text("x")
    rc, err = _run(["--record", str(f), "--port", "0"], capsys)
    assert rc == 2 and len(err) == 1 and "--record" in err[0] and "not a directory" in err[0]


def test_non_loopback_bind_without_token_exits_2_as_a_process():
    """The real process: status 2 and one line, nothing served."""
    r = subprocess.run(ROC_COMMAND + ["--host", "0.0.0.0", "--port", "0"], cwd=ROOT, capture_output=True,
                       text=True, timeout=60)
    assert r.returncode == 2
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and "needs --token" in lines[0]
    assert "roc: serving" not in r.stderr


@pytest.mark.parametrize("content, says", [
    ("", "log.csv has no rows"),
    ("t,north\n0.0,abc\n", "log.csv: expected numbers"),
    ("north,east\n1,2\n", "no time column 't'"),
])
def test_replay_of_a_broken_log_exits_2_naming_the_file(tmp_path, capsys, content, says):
    (tmp_path / "log.csv").write_text(content)
    rc, err = _run(["--replay", str(tmp_path), "--port", "0"], capsys)
    assert rc == 2 and len(err) == 1, err
    assert str(tmp_path / "log.csv") in err[0] and says in err[0]
