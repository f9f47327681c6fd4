"""Tuning tools: linearisation, python-control models, DP loop margins; the tune command."""
import json

import numpy as np
import pytest

from guidance import DPDesign
from guidance.tuning import analyse_dp, hull_statespace, linearize_hull
from hil.cli import main
from vessel_model import Vessel, milliampere


@pytest.fixture(scope="module")
def params():
    return milliampere()


def test_linearisation_matches_finite_differences(params):
    vessel = Vessel(params)
    x0 = np.array([1.0, 2.0, 0.4, 0.8, 0.1, 0.05])
    tau0 = np.array([150.0, 10.0, 20.0])
    A, B = linearize_hull(vessel, x0, tau0)
    h = 1e-6
    for i in range(6):
        dx = np.zeros(6)
        dx[i] = h
        fd = (vessel.derivatives(x0 + dx, tau0) - vessel.derivatives(x0 - dx, tau0)) / (2 * h)
        np.testing.assert_allclose(A[:, i], fd, rtol=1e-5, atol=1e-7)
    np.testing.assert_allclose(B[3:], np.linalg.inv(params.M), rtol=1e-9)


def test_statespace_at_rest(params):
    ss = hull_statespace(params)
    assert ss.nstates == 6 and ss.ninputs == 3 and ss.noutputs == 3
    # Three integrators (positions) and three damped velocity modes.
    poles = np.sort(np.real(ss.poles()))
    assert np.sum(np.abs(poles) < 1e-9) == 3 and np.all(poles <= 1e-9)


def test_dp_loops_are_stable_with_margins(params):
    reports, loops = analyse_dp(params)
    assert [r.axis for r in reports] == ["surge", "sway", "yaw"]
    for r in reports:
        assert r.stable
        assert r.phase_margin_deg > 40.0 and r.gain_margin_db > 10.0
        assert 0.5 * 0.15 < r.bandwidth_rad_s < 3 * 0.2
    # A faster design has a higher bandwidth and a smaller phase margin.
    fast, _ = analyse_dp(params, DPDesign().with_bandwidth(0.3))
    assert fast[0].bandwidth_rad_s > reports[0].bandwidth_rad_s
    assert fast[0].phase_margin_deg < reports[0].phase_margin_deg


def test_tune_dp_command_writes_json_and_plots(tmp_path):
    out = tmp_path / "tune"
    assert main(["tune", "dp", "--bandwidth", "0.2", "--out", str(out)]) == 0
    data = json.loads((out / "dp_tuning.json").read_text())
    assert data["design"]["surge"]["bandwidth_rad_s"] == 0.2
    assert {a["axis"] for a in data["axes"]} == {"surge", "sway", "yaw"}
    for a in data["axes"]:
        assert a["kp"] > 0 and a["phase_margin_deg"] > 0
    assert (out / "dp_bode.png").stat().st_size > 1000
    assert (out / "dp_step.png").stat().st_size > 1000
