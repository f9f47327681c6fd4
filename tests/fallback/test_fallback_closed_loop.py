"""Closed-loop relief: the analytic check, the demo's figures and `evaluate --closed-loop`."""
from __future__ import annotations

import json
import math

import numpy as np
import pytest

from hil.fallback.execute import relief_from_track, run_fallback
from lookout.candidate_set import Candidate, CandidateSet
from lookout.risk import separation_change


def _set_from(anchor, endpoints, n=24) -> CandidateSet:
    a = np.asarray(anchor, dtype=float)
    cands = []
    for i, e in enumerate(endpoints, start=1):
        p = np.asarray(e, dtype=float)
        poly = a + np.linspace(0.0, 1.0, n)[:, None] * (p - a)
        cands.append(Candidate(id=i, endpoint_body_m=p, endpoint_px=np.zeros(2), polyline_body_m=poly,
                               polyline_px=np.zeros((n, 2)), min_clearance_px=60.0))
    return CandidateSet(candidates=tuple(cands), image_size=(160, 90))


@pytest.mark.parametrize("hazard", [(12.0, 6.0), (20.0, -15.0)])
def test_kinematic_point_mass_reproduces_the_paper_formula(hazard):
    """Plant replaced by a point mass at constant speed, candidates anchored at the body origin, no latency:
    the closed-loop measurement is the paper's Delta d_H (analytic: straight line, stop at the endpoint)."""
    ends = [(20.0 * math.cos(b), 20.0 * math.sin(b)) for b in np.radians([-30.0, 0.0, 25.0])]
    cset = _set_from((0.0, 0.0), ends)
    for cid in (0, 1, 2, 3):
        run = run_fallback(cset, cid, hazard, plant="kinematic", latency_s=0.0, initial_speed_m_s=1.0)
        anchor = np.zeros(2)
        end = anchor if cid == 0 else np.asarray(ends[cid - 1])
        want = separation_change(anchor, end, np.asarray(hazard), np.array([10.0, 30.0, 60.0]), 0.5144)
        got = np.array([run.relief_m[h] for h in (10.0, 30.0, 60.0)])
        np.testing.assert_allclose(got, want, atol=2e-3)  # one 0.05 s step at 1 kn is 0.026 m; speeds agree
    assert run.complete


def test_relief_is_null_after_the_operator_takes_over():
    t = np.arange(0.0, 70.0, 0.5)
    d = 20.0 + 0.1 * t
    r = relief_from_track(t, d, (10.0, 30.0, 60.0), t_end_s=44.0)
    assert r[10.0] == pytest.approx(1.0) and r[30.0] == pytest.approx(3.0)
    assert math.isnan(r[60.0])


def test_closed_loop_from_2_kn_brakes_before_it_moves():
    """The full loop: station keeping from 2 kn overshoots the alert pose, then the DP pulls back; a
    straight-ahead fallback costs standoff on a hazard ahead that the kinematic score does not see."""
    cset = _set_from((4.0, 0.0), [(24.0, 0.0)])
    hz = (30.0, 8.0)
    sk = run_fallback(cset, 0, hz, latency_s=8.0)
    assert sk.complete
    xb = sk.track_body()
    assert 1.0 < xb[:, 0].max() < 4.0                       # brakes within a few metres
    assert sk.relief_m[10.0] < 0.0 and sk.relief_m[60.0] > sk.relief_m[10.0]
    ev = [e["event"] for e in sk.events]
    assert ev[:3] == ["alert", "decision", "fallback_started"]


@pytest.fixture(scope="module")
def late_demo(tmp_path_factory):
    from hil.loop import load_demo
    from hil.studies.demo import run_demo
    out = tmp_path_factory.mktemp("late")
    setup = load_demo("scenarios/demo_harbour_late_operator.yaml")
    return run_demo(setup, out, progress=False, frames=False), out


def test_late_operator_demo_reports_both_reliefs(late_demo):
    s, out = late_demo
    assert s["complete"]
    cl, kin = s["relief_closed_loop_m"], s["relief_kinematic_m"]
    assert set(cl) == set(kin) == {"10", "30", "60"}
    assert all(v is not None for v in cl.values())           # the operator comes 80 s after the alert
    # the measured relief is the distance history of the log
    import csv
    rows = list(csv.DictReader(open(out / "log.csv")))
    t = np.array([float(r["t"]) for r in rows])
    p = np.array([[float(r["north"]), float(r["east"])] for r in rows])
    d = np.hypot(p[:, 0] - 165.0, p[:, 1] - 42.0)
    k0 = int(round(48.0 / 0.05))
    k30 = int(round(78.0 / 0.05))
    assert cl["30"] == pytest.approx(d[k30] - d[k0], abs=1e-6)
    summary = json.loads((out / "summary.json").read_text())
    assert summary["relief_closed_loop_m"] == cl


def test_evaluate_closed_loop_writes_rows_and_skips_scenes_without_hazard(tmp_path):
    from evaluation_fixtures import write_scene

    from hil.cli import main
    ds = tmp_path / "ds"
    write_scene(ds, "fire_a", hazard=(24.0, 10.0))
    write_scene(ds, "flag_b", category="flag", hazard=None)
    out = tmp_path / "out"
    rc = main(["evaluate", str(ds), "--methods", "keep-station,keep-course", "--closed-loop", "--no-plots",
               "--initial-speed-kn", "1.5", "--out", str(out)])
    assert rc == 0
    import csv
    rows = list(csv.DictReader(open(out / "risk_relief_closed_loop.csv")))
    assert [r["scene"] for r in rows] == ["fire_a"] * 6
    assert list(rows[0]) == ["scene", "category", "method", "horizon_s", "delta_d_kinematic_m",
                             "delta_d_closed_loop_m", "min_distance_m"]
    ks = [r for r in rows if r["method"] == "keep-station"]
    assert all(float(r["delta_d_kinematic_m"]) == 0.0 for r in ks)
    assert all(float(r["delta_d_closed_loop_m"]) != 0.0 for r in ks)   # braking from 1.5 kn moves the vessel
    sk = json.loads((out / "skipped.json").read_text())
    assert {"scene": "flag_b", "stage": "closed_loop"}.items() <= next(s for s in sk if s["scene"] == "flag_b").items()
    assert "mean gap" in (out / "report.md").read_text()


def test_evaluate_closed_loop_bad_speed_exits_2(tmp_path, capsys):
    from evaluation_fixtures import write_scene

    from hil.cli import main
    write_scene(tmp_path / "ds", "fire_a")
    rc = main(["evaluate", str(tmp_path / "ds"), "--methods", "keep-station", "--closed-loop",
               "--initial-speed-kn", "0", "--out", str(tmp_path / "o")])
    assert rc == 2
    assert "--initial-speed-kn" in capsys.readouterr().err
