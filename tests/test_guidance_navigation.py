"""Simulated sensors and the Kalman filter (filterpy) on a known trajectory."""
import math

import numpy as np
import pytest

from guidance.navigation import NavigationFilter, SensorConfig, SensorSuite
from vessel_model import wrap_angle


def truth(t):
    """A vessel at 1 m/s on a slow starboard turn through north (heading wraps past +-pi)."""
    r = 0.02
    psi = wrap_angle(2.0 + r * t)
    # Body velocity [1, 0, r]; integrate the circle analytically.
    R = 1.0 / r
    n = R * (math.sin(2.0 + r * t) - math.sin(2.0))
    e = -R * (math.cos(2.0 + r * t) - math.cos(2.0))
    return np.array([n, e, psi, 1.0, 0.0, r])


def run(config, seconds=120.0, dt=0.05, seed=3):
    sensors = SensorSuite(config, seed=seed)
    kf = NavigationFilter(config)
    rows = []
    for k in range(int(seconds / dt)):
        t = k * dt
        x = truth(t)
        meas = sensors.step(t, dt, {"x": x})
        est = kf.step(t, dt, meas)
        rows.append((t, x, est, meas))
    return rows


def test_sensor_rates_and_noise_free_default():
    cfg = SensorConfig()
    assert cfg.gnss_noise_std_m == 0.0 and cfg.compass_noise_std_deg == 0.0
    rows = run(cfg, seconds=10.0)
    n_gnss = sum(m["gnss"] is not None for *_, m in rows)
    n_comp = sum(m["compass"] is not None for *_, m in rows)
    assert n_gnss == 50 and n_comp == 100            # 5 Hz and 10 Hz over 10 s
    for _, x, _, m in rows:
        if m["gnss"] is not None:
            np.testing.assert_allclose(m["gnss"], x[:2], atol=1e-12)


def test_sensors_are_seeded():
    cfg = SensorConfig(gnss_noise_std_m=0.5, compass_noise_std_deg=1.0)
    a = [m["gnss"] for *_, m in run(cfg, seconds=2.0, seed=5) if m["gnss"] is not None]
    b = [m["gnss"] for *_, m in run(cfg, seconds=2.0, seed=5) if m["gnss"] is not None]
    c = [m["gnss"] for *_, m in run(cfg, seconds=2.0, seed=6) if m["gnss"] is not None]
    np.testing.assert_array_equal(np.array(a), np.array(b))
    assert not np.allclose(np.array(a), np.array(c))


def test_kalman_filter_converges_with_noisy_sensors():
    sig_p, sig_psi = 0.5, 2.0
    cfg = SensorConfig(gnss_rate_hz=5.0, gnss_noise_std_m=sig_p, compass_rate_hz=10.0,
                       compass_noise_std_deg=sig_psi)
    rows = run(cfg, seconds=150.0)
    late = [r for r in rows if r[0] > 30.0]
    ep = np.array([np.hypot(*(e["eta"][:2] - x[:2])) for _, x, e, _ in late])
    epsi = np.array([wrap_angle(e["eta"][2] - x[2]) for _, x, e, _ in late])
    eu = np.array([e["nu"][0] - x[3] for _, x, e, _ in late])
    ev = np.array([e["nu"][1] - x[4] for _, x, e, _ in late])
    er = np.array([e["nu"][2] - x[5] for _, x, e, _ in late])
    # The estimate is better than one raw fix (per-axis std sig_p -> horizontal RMS sig_p * sqrt 2).
    assert np.sqrt(np.mean(ep ** 2)) < 0.5 * sig_p * math.sqrt(2)
    assert np.degrees(np.sqrt(np.mean(epsi ** 2))) < 0.5 * sig_psi
    assert np.sqrt(np.mean(eu ** 2)) < 0.15 and np.sqrt(np.mean(ev ** 2)) < 0.15
    assert np.degrees(np.sqrt(np.mean(er ** 2))) < 0.5
    # Heading wraps through +-pi on this trajectory without upsetting the filter.
    assert any(x[2] < -3.0 for _, x, _, _ in late) and any(x[2] > 3.0 for _, x, _, _ in late)
    assert np.all(np.isfinite(ep))


def test_noise_free_filter_tracks_truth():
    rows = run(SensorConfig(), seconds=60.0)
    _, x, e, _ = rows[-1]
    np.testing.assert_allclose(e["eta"][:2], x[:2], atol=0.02)
    assert abs(wrap_angle(e["eta"][2] - x[2])) < math.radians(0.2)
    np.testing.assert_allclose(e["nu"], x[3:], atol=0.02)


def test_sensor_config_rejects_bad_values():
    from vessel_model import ConfigError
    with pytest.raises(ConfigError):
        SensorConfig(gnss_rate_hz=0.0)
    with pytest.raises(ConfigError):
        SensorConfig(compass_noise_std_deg=-1.0)
