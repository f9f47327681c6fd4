"""Shipped examples: every one loads, names resolve by one rule, ``examples`` lists and copies, ``--version``."""
from __future__ import annotations

import importlib.util
import re
import shutil
from pathlib import Path

import pytest
import yaml

from hil import examples
from hil.cli import build_parser, main
from hil.examples import UnknownExample, example_path, examples_root, resolve

ROOT = Path(__file__).resolve().parents[2]


def run_cli(argv) -> int:
    """``main(argv)``; argparse's own errors (SystemExit) become their exit status."""
    try:
        return main([str(a) for a in argv])
    except SystemExit as exc:
        return int(exc.code or 0)


def test_root_is_the_repository_folder_in_a_clone():
    assert examples_root() == ROOT / "scenarios"
    assert examples.folder("scene") == ROOT / "scenarios" / "scenes"
    assert set(examples.names("scenario")) >= {"dp_hold", "los_transit", "demo_harbour"}
    assert "fire_boat_ahead" in examples.names("scene")
    assert examples.names("camera") == ["milliampere1_forward"]


def test_every_shipped_example_loads():
    from hil.studies.campaign.runners import get_runner
    from hil.studies.campaign.spec import load_campaign
    from hil.loop import load_demo
    from hil.loop.scenario import Scenario
    from lookout.camera import DEFAULT_CAMERA, Camera
    from lookout.scenes import load_scene

    items = examples.list_examples()
    campaigns = [load_campaign(e.path) for e in items if e.kind == "campaign"]
    campaign_bases = {Path(c.base_file): c for c in campaigns if c.base_file}
    assert len(items) == len({(e.kind, e.name) for e in items}) >= 28
    assert {e.kind for e in items} == set(examples.KINDS)
    for e in items:
        assert e.description, f"{e.path}: no description for 'examples' to show"
        if e.kind == "scenario":
            data = yaml.safe_load(e.path.read_text())
            if e.path in campaign_bases:                 # a study's own case format: its runner checks it
                spec = campaign_bases[e.path]
                get_runner(spec.runner, spec.source).validate(spec.base, str(e.path), spec.options)
            elif "scene" in data:
                load_demo(e.path)
            else:
                Scenario.from_yaml(e.path)
        elif e.kind == "scene":
            assert load_scene(e.path).name == e.name
        elif e.kind == "camera":
            cam = Camera.from_yaml(e.path)
            assert cam.image_size == DEFAULT_CAMERA.image_size
            assert cam.K == pytest.approx(DEFAULT_CAMERA.K) and cam.R_cb == pytest.approx(DEFAULT_CAMERA.R_cb)
            assert cam.r_cb == pytest.approx(DEFAULT_CAMERA.r_cb)
        elif e.kind == "study":
            from hil.studies.tuning import load_study

            study = load_study(e.path)
            assert study.name == e.name and Path(study.source) == e.path
        else:
            assert e.kind == "campaign"
            assert any(c.name == e.name and Path(c.source) == e.path for c in campaigns)


def test_resolution_rule(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    shipped = examples_root() / "dp_hold.yaml"
    with examples.collect_notes() as notes:
        assert resolve("dp_hold", "scenario") == shipped
        assert resolve("dp_hold.yaml", "scenario") == shipped
    assert len(notes) == 2 and all("shipped scenario" in n for n in notes)
    assert resolve("fire_boat_ahead", "scene") == examples_root() / "scenes" / "fire_boat_ahead.yaml"
    # a path always wins, and the note says so
    Path("dp_hold").write_text("name: mine\n")
    with examples.collect_notes() as notes:
        assert resolve("dp_hold", "scenario") == Path("dp_hold")
    assert len(notes) == 1 and "a path always wins" in notes[0] and str(shipped) in notes[0]
    # a local dp_hold.yaml does not capture the bare name, but the note points at it
    Path("dp_hold").unlink()
    Path("dp_hold.yaml").write_text("name: mine\n")
    with examples.collect_notes() as notes:
        assert resolve("dp_hold", "scenario") == shipped
        assert resolve("dp_hold.yaml", "scenario") == Path("dp_hold.yaml")
    assert "dp_hold.yaml" in notes[0] and "give the file name" in notes[0]
    # unknown bare names list the shipped ones, with a suggestion
    with pytest.raises(UnknownExample) as err:
        resolve("dp_hol", "scenario")
    msg = str(err.value)
    assert "did you mean 'dp_hold'" in msg and all(n in msg for n in examples.names("scenario"))
    with pytest.raises(UnknownExample, match="shipped scene name"):
        resolve("dp_hold", "scene")
    with pytest.raises(UnknownExample):
        resolve("nothing.yaml", "camera")
    # values with a folder part or another suffix are left to the loader
    assert resolve("sub/missing.yaml", "scenario") == Path("sub/missing.yaml")
    assert resolve("image.png", "camera") == Path("image.png")
    # relative to a referencing file's folder
    assert resolve("dp_hold.yaml", "scenario", base=tmp_path) == tmp_path / "dp_hold.yaml"
    with pytest.raises(ValueError, match="unknown example kind"):
        resolve("dp_hold", "vessel")


def test_every_input_argument_takes_a_name():
    parser = build_parser()
    root = examples_root()
    cases = [
        (["simulate", "dp_hold", "--out", "o"], "scenario", root / "dp_hold.yaml"),
        (["cosim", "los_transit", "--out", "o"], "scenario", root / "los_transit.yaml"),
        (["demo", "--out", "o"], "scenario", root / "demo_harbour.yaml"),   # the default
        (["demo", "--scenario", "demo_harbour_monitor", "--out", "o"], "scenario",
         root / "demo_harbour_monitor.yaml"),
        (["fmu", "build", "--scenario", "dp_hold", "--out", "o"], "scenario", root / "dp_hold.yaml"),
        (["render-scene", "fire_boat_ahead", "--out", "o"], "scene", root / "scenes" / "fire_boat_ahead.yaml"),
        (["candidates", "img.png", "--camera", "milliampere1_forward", "--out", "o"], "camera",
         root / "cameras" / "milliampere1_forward.yaml"),
        (["campaign", "dp_current_sweep", "--out", "o"], "campaign", root / "campaigns" / "dp_current_sweep.yaml"),
    ]
    for argv, dest, want in cases:
        args = parser.parse_args(argv)
        assert Path(getattr(args, dest)) == want, argv
    from hil.fmi.fmu.control import DEFAULT_SCENARIO
    assert DEFAULT_SCENARIO == root / "los_transit.yaml"


def test_unknown_name_exits_2_listing_the_shipped_ones(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    assert run_cli(["simulate", "dp_hol", "--out", "o"]) == 2
    err = capsys.readouterr().err
    assert "'dp_hol' is neither a file nor a shipped scenario name" in err
    assert all(n in err for n in examples.names("scenario")) and not Path("o").exists()
    assert run_cli(["render-scene", "fire_boat", "--out", "o"]) == 2
    assert "fire_boat_ahead" in capsys.readouterr().err


def test_local_file_wins_and_verbose_says_so(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    data = yaml.safe_load(example_path("scenario", "dp_hold").read_text())
    data["duration_s"] = 1.0
    Path("dp_hold").write_text(yaml.safe_dump(data))
    assert run_cli(["simulate", "dp_hold", "--out", "a", "--quiet", "--no-plots"]) == 0
    assert "always wins" not in capsys.readouterr().err          # quiet without --verbose
    assert run_cli(["simulate", "dp_hold", "--out", "b", "--quiet", "--no-plots", "--verbose"]) == 0
    err = capsys.readouterr().err
    assert "using the file dp_hold" in err and "a path always wins" in err
    import json
    summary = json.loads(Path("b/summary.json").read_text())
    assert summary["duration_s"] == pytest.approx(1.0)           # the local file ran, not the shipped 180 s


def test_examples_lists_one_line_each(capsys):
    assert run_cli(["examples"]) == 0
    lines = capsys.readouterr().out.splitlines()
    items = examples.list_examples()
    assert len(lines) == len(items) + 1
    for line, e in zip(lines, items):
        assert line.split()[:2] == [e.kind, e.name] and len(line.split()) > 2
    assert str(examples_root()) in lines[-1]
    assert run_cli(["examples", "--kind", "camera", "--paths"]) == 0
    out = capsys.readouterr().out.splitlines()
    assert out[0].split() == ["camera", "milliampere1_forward", str(examples_root() / "cameras" /
                                                                      "milliampere1_forward.yaml")]


def test_examples_copy_writes_the_tree_and_keeps_edits(tmp_path, capsys):
    from hil.loop import load_demo

    dest = tmp_path / "mine"
    assert run_cli(["examples", "--copy", dest]) == 0
    copied = sorted(p.relative_to(dest) for p in dest.rglob("*.yaml"))
    assert copied == sorted(e.path.relative_to(examples_root()) for e in examples.list_examples())
    assert load_demo(dest / "demo_harbour.yaml").scene.name == "harbour_demo_fire"   # relative references hold
    capsys.readouterr()
    assert run_cli(["examples", "--copy", dest]) == 0
    assert "wrote 0 of" in capsys.readouterr().out                                  # identical files stay
    edited = dest / "dp_hold.yaml"
    edited.write_text(edited.read_text() + "# my edit\n")
    assert run_cli(["examples", "--copy", dest]) == 2
    assert "dp_hold.yaml" in capsys.readouterr().err and edited.read_text().endswith("# my edit\n")
    assert run_cli(["examples", "--copy", dest, "--force"]) == 0
    assert edited.read_text() == example_path("scenario", "dp_hold").read_text()
    (tmp_path / "file").write_text("x")
    assert run_cli(["examples", "--copy", tmp_path / "file"]) == 2


def test_version_names_the_engines(capsys):
    assert run_cli(["--version"]) == 0
    out = capsys.readouterr().out
    from importlib import metadata
    assert out.startswith(f"semantic-lookout {metadata.version('semantic-lookout')} (Python ")
    for lib in ("casadi", "fmpy", "libcosimpy", "opencv", "onnxruntime"):
        assert re.search(rf"\b{lib} \d", out) or (lib == "libcosimpy" and "libcosimpy not installed" in out), out
    assert metadata.version("casadi") in out and metadata.version("fmpy") in out


def test_libcosim_missing_says_how_to_install(tmp_path, monkeypatch, capsys):
    from hil.fmi.cosim import osp

    real = importlib.util.find_spec
    monkeypatch.setattr(importlib.util, "find_spec", lambda name, *a: None if name == "libcosimpy" else real(name, *a))
    assert "pip install 'semantic-lookout[osp]'" in osp.libcosim_unavailable_reason()
    assert not osp.libcosim_available()
    assert run_cli(["cosim", "dp_hold", "--engine", "libcosim", "--out", tmp_path / "c"]) == 2
    assert "semantic-lookout[osp]" in capsys.readouterr().err


def test_readme_states_the_tested_pythons():
    from test_packaging_wheel import claimed_versions

    claimed = claimed_versions()
    assert claimed[0] == (3, 10) and len(claimed) >= 2
    text = (ROOT / "pyproject.toml").read_text()
    assert f'requires-python = ">={claimed[0][0]}.{claimed[0][1]}"' in text
    setup = (ROOT / "README.md").read_text().split("## Set-up", 1)[1].split("\n## ", 1)[0]
    lo, hi = claimed[0], claimed[-1]
    assert f"{lo[0]}.{lo[1]}" in setup and f"{hi[0]}.{hi[1]}" in setup, "README Set-up must state the tested Pythons"
    assert "semantic-lookout[osp]" in setup


def test_campaign_base_takes_a_scenario_name(tmp_path):
    from hil.studies.campaign.spec import load_campaign
    from vessel_model.config import ConfigError

    f = tmp_path / "mine.yaml"
    f.write_text("name: mine\nbase: dp_hold\nrunner: simulate\nsampling: grid\nvary:\n  seed: [1, 2]\n"
                 "metrics: [dp_position_error_rms_m]\n")
    spec = load_campaign(f)
    assert Path(spec.base_file) == example_path("scenario", "dp_hold")
    f.write_text(f.read_text().replace("base: dp_hold", "base: dp_hol"))
    with pytest.raises(ConfigError, match="dp_hold"):
        load_campaign(f)
