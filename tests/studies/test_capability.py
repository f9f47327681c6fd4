"""Level 1 DP capability: an independent LP, symmetry, the allocator at the limit, the command's outputs and bad input."""
from __future__ import annotations

import csv
import json
import math

import numpy as np
import pytest
from scipy.optimize import linprog

from allocation import AzimuthAllocator
from allocation.capability import StaticCapability, environment_terms, failure_radii
from hil.cli import main
from vessel_model import milliampere


@pytest.fixture(scope="module")
def params():
    return milliampere()


def lp_limit(params, a, c, radii, sides: int, inner: bool) -> float:
    """max V^2 with each thrust disk replaced by a regular polygon (outer: circumscribed; inner: inscribed),
    written from scratch here: variables [s, fx_1, fy_1, ...], HiGHS."""
    pos = params.thrusters.positions
    n = len(pos)
    A_eq = np.zeros((3, 1 + 2 * n))
    A_eq[:, 0] = a
    for i, (x, y) in enumerate(pos):
        A_eq[:, 1 + 2 * i] = [1.0, 0.0, -y]         # fx: surge, and yaw through -y
        A_eq[:, 2 + 2 * i] = [0.0, 1.0, x]          # fy: sway, and yaw through +x
    phi = 2 * np.pi * np.arange(sides) / sides
    rows, rhs = [], []
    for i in range(n):
        for p in phi:
            r = np.zeros(1 + 2 * n)
            r[1 + 2 * i], r[2 + 2 * i] = math.cos(p), math.sin(p)
            rows.append(r)
            rhs.append(radii[i] * (math.cos(math.pi / sides) if inner else 1.0))
    res = linprog(np.r_[-1.0, np.zeros(2 * n)], A_ub=np.array(rows), b_ub=rhs, A_eq=A_eq, b_eq=-c,
                  bounds=[(0, None)] + [(None, None)] * (2 * n), method="highs")
    assert res.status == 0
    return math.sqrt(res.x[0])


@pytest.mark.parametrize("condition", ["intact", "thruster_1_lost", "thruster_3_lost"])
def test_level1_matches_an_independent_polygon_lp_within_1_percent(params, condition):
    deg = np.arange(0.0, 360.0, 30.0)
    sc = StaticCapability(params, utilisation=0.8)
    res = sc.sweep(np.radians(deg), current_m_s=0.3, condition=condition)
    a, c = environment_terms(params, np.radians(deg), 0.3)
    r = failure_radii(params, condition, 0.8)
    for i, d in enumerate(deg):
        outer = lp_limit(params, a[i], c[i], r, 48, inner=False)
        inner = lp_limit(params, a[i], c[i], r, 48, inner=True)
        v = res[i].max_wind_m_s
        assert inner <= v * (1 + 1e-9) and v <= outer * (1 + 1e-9), d   # the exact disk lies between
        assert v == pytest.approx(outer, rel=0.01) and v == pytest.approx(inner, rel=0.01)


def test_port_and_starboard_winds_give_the_same_limit(params):
    sc = StaticCapability(params)
    deg = np.arange(10.0, 180.0, 10.0)
    stbd = sc.sweep(np.radians(deg), 0.25, "intact")
    port = sc.sweep(np.radians(360.0 - deg), 0.25, "intact")
    for s, p in zip(stbd, port):
        assert p.max_wind_m_s == pytest.approx(s.max_wind_m_s, rel=0.02)
    # a lost fore-starboard thruster in a starboard wind = a lost fore-port one in the mirror wind
    s1 = sc.sweep(np.radians(deg), 0.0, "thruster_1_lost")
    p2 = sc.sweep(np.radians(360.0 - deg), 0.0, "thruster_2_lost")
    for s, p in zip(s1, p2):
        assert p.max_wind_m_s == pytest.approx(s.max_wind_m_s, rel=0.02)


def _run_allocator(params, tau_d, steps):
    alloc = AzimuthAllocator(params, 0.05)
    feasible = []
    for _ in range(steps):
        feasible.append(alloc.allocate(tau_d).feasible)
    return feasible


@pytest.mark.parametrize("deg", [0.0, 50.0, 90.0, 130.0])
def test_wrench_at_the_limit_is_feasible_for_the_allocator_and_at_1_05x_not(params, deg):
    sc = StaticCapability(params, utilisation=1.0)          # the allocator's own bound, thrust_max_n
    th = math.radians(deg)
    res = sc.sweep([th], 0.2, "intact")[0]
    a, c = environment_terms(params, [th], 0.2)
    at_limit = _run_allocator(params, -res.env, 300)
    # once the azimuths have turned in (rate limit), the limit wrench is met and stays met
    assert all(at_limit[-50:]), f"{deg} deg: allocator misses the limit wrench"
    over = -((1.05 * res.max_wind_m_s) ** 2 * a[0] + c[0])
    assert not any(_run_allocator(params, over, 300)), f"{deg} deg: 1.05 x the limit wind is met"


def test_current_alone_beyond_capacity_is_a_zero_limit(params):
    sc = StaticCapability(params, utilisation=0.1)
    res = sc.sweep([math.pi / 2], current_m_s=1.5)[0]
    assert res.max_wind_m_s == 0.0 and res.limiting == "current"


def test_command_writes_the_columns_and_marks_the_worst_failure(tmp_path, params):
    out = tmp_path / "cap"
    assert main(["capability", "--directions", "8", "--failure", "each", "--current-m-s", "0.2",
                 "--out", str(out)]) == 0
    with open(out / "capability.csv") as fh:
        rows = list(csv.reader(fh))
    assert rows[0] == ["condition", "level", "direction_deg", "max_wind_m_s", "env_x_n", "env_y_n",
                       "env_n_nm", "limiting"]
    assert len(rows) == 1 + 5 * 8
    assert {r[0] for r in rows[1:]} == {"intact"} | {f"thruster_{i}_lost" for i in range(1, 5)}
    doc = json.loads((out / "capability.json").read_text())
    worst = doc["worst_single_failure"]["level_1"]
    lows = doc["minimum_max_wind_m_s"]["level_1"]
    assert lows[worst] == min(v for k, v in lows.items() if k != "intact") < lows["intact"]
    assert doc["settings"]["utilisation"] == 0.8 and doc["wind_model"]["lateral_area_m2"] == 8.6
    assert (out / "capability.png").stat().st_size > 10_000
    # the env wrench at the limit is the wind at that speed plus the current
    r = rows[3]
    a, c = environment_terms(params, [math.radians(float(r[2]))], 0.2)
    np.testing.assert_allclose([float(x) for x in r[4:7]], float(r[3]) ** 2 * a[0] + c[0], rtol=1e-3, atol=0.01)


@pytest.mark.parametrize("argv, needle", [
    (["--directions", "3"], "--directions"),
    (["--current-m-s", "-0.1"], "--current-m-s"),
    (["--utilisation", "1.5"], "--utilisation"),
    (["--radius-m", "4"], "--radius-m: only used with --level 3"),
])
def test_bad_input_exits_2_naming_the_option(tmp_path, capsys, argv, needle):
    assert main(["capability", *argv, "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err
    assert needle in err and err.count("\n") == 1
    assert not (tmp_path / "o").exists()


def test_unknown_failure_mode_exits_2(tmp_path, capsys):
    with pytest.raises(SystemExit) as exc:
        main(["capability", "--failure", "two", "--out", str(tmp_path / "o")])
    assert exc.value.code == 2 and "--failure" in capsys.readouterr().err


def test_vessel_file_without_wind_areas_exits_2_naming_the_key(tmp_path, capsys):
    import yaml

    from vessel_model.params import DEFAULT_PARAMS_FILE
    data = yaml.safe_load(DEFAULT_PARAMS_FILE.read_text())
    del data["wind"]
    p = tmp_path / "v.yaml"
    p.write_text(yaml.safe_dump(data))
    assert main(["capability", "--vessel", str(p), "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err
    assert f"{p}: key 'wind'" in err and "frontal_area_m2" in err
    assert not (tmp_path / "o").exists()
