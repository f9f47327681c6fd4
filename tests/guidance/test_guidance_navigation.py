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


def _filterpy_reference(config, rows_meas, dt):
    """The six-state filter written with filterpy's ``KalmanFilter`` (what NavigationFilter implements per axis)."""
    from filterpy.common import Q_discrete_white_noise
    from filterpy.kalman import KalmanFilter

    from guidance.navigation import P0_DIAG, FilterConfig
    fc = FilterConfig()
    sp = max(config.gnss_noise_std_m, fc.gnss_std_floor_m)
    spsi = math.radians(max(config.compass_noise_std_deg, fc.compass_std_floor_deg))
    kf = KalmanFilter(dim_x=6, dim_z=3)
    kf.P = np.diag(P0_DIAG)
    H = np.zeros((3, 6))
    H[0, 0] = H[1, 1] = H[2, 2] = 1.0
    R = np.diag([sp * sp, sp * sp, spsi * spsi])
    out, t_f, init_p, init_psi = [], None, False, False
    for t, meas in rows_meas:
        z, zpsi = meas["gnss"], meas["compass"]
        if z is not None or zpsi is not None:
            if t_f is not None and t > t_f:
                h = t - t_f
                kf.F = np.eye(6)
                kf.F[0, 3] = kf.F[1, 4] = kf.F[2, 5] = h
                Q = np.zeros((6, 6))
                for i, var in ((0, fc.accel_std_m_s2 ** 2), (1, fc.accel_std_m_s2 ** 2), (2, fc.yaw_accel_std_rad_s2 ** 2)):
                    Q[np.ix_([i, i + 3], [i, i + 3])] = Q_discrete_white_noise(2, h, var)
                kf.Q = Q
                kf.predict()
            t_f = t
            if z is not None and not init_p:
                kf.x[0, 0], kf.x[1, 0] = z
                kf.P[0, 0] = kf.P[1, 1] = sp * sp
                init_p, z = True, None
            if zpsi is not None and not init_psi:
                kf.x[2, 0] = zpsi
                kf.P[2, 2] = spsi * spsi
                init_psi, zpsi = True, None
            rows = [i for i, m in ((0, z), (1, z), (2, zpsi)) if m is not None]
            if rows:
                zz = []
                if z is not None:
                    zz += [z[0], z[1]]
                if zpsi is not None:
                    zz.append(kf.x[2, 0] + wrap_angle(zpsi - kf.x[2, 0]))
                kf.update(np.array(zz).reshape(-1, 1), R=R[np.ix_(rows, rows)], H=H[rows])
            kf.x[2, 0] = wrap_angle(kf.x[2, 0])
        out.append((kf.x[:, 0].copy(), kf.P.copy(), t_f))
    return out


@pytest.mark.parametrize("cfg", [SensorConfig(gnss_noise_std_m=0.5, compass_noise_std_deg=2.0),
                                 SensorConfig(gnss_rate_hz=1.0, compass_rate_hz=3.0, gnss_noise_std_m=1.0),
                                 SensorConfig()])
def test_per_axis_filter_equals_the_six_state_filterpy_filter(cfg):
    """The per-axis float filter is the six-state filterpy filter (same F, Q, H, R, Joseph update)."""
    dt = 0.05
    rows = run(cfg, seconds=90.0, dt=dt, seed=11)
    ref = _filterpy_reference(cfg, [(t, m) for t, _, _, m in rows], dt)
    kf = NavigationFilter(cfg)
    worst = 0.0
    for (t, _, _, meas), (x_ref, P_ref, _) in zip(rows, ref):
        kf.step(t, dt, meas)
        if meas["gnss"] is None and meas["compass"] is None:
            continue
        x = np.array(kf.x + kf.v)
        dx = x - x_ref
        dx[2] = wrap_angle(dx[2])
        worst = max(worst, float(np.abs(dx).max()))
        np.testing.assert_allclose(kf.covariance(), P_ref, rtol=1e-9, atol=1e-12)
    assert worst < 1e-9
    assert ref[-1][2] is not None          # the reference fused (the comparison is not vacuous)
