"""Range sensors: ray casts against analytic distances, LiDAR and radar models, configs, replay, health."""
import math

import numpy as np
import pytest

from lookout.geometry import Obstacle, ObstacleKind, ObstacleMap
from lookout.sensors import (LidarConfig, MountPose, RadarConfig, RayCaster, ReplaySensor, SimulatedLidar,
                             SimulatedRadar, config_to_dict, frame_health, lidar_config, radar_config,
                             read_scans, scan_health, sensor_suite_config, write_scans)
from vessel_model.config import ConfigError


def box(n0, n1, e0, e1):
    return np.array([[n0, e0], [n1, e0], [n1, e1], [n0, e1]], float)


WALL = Obstacle("quays[0]", ObstacleKind.QUAY, box(10.0, 14.0, -200.0, 200.0))      # face N = 10
BUOY = Obstacle("buoys[0]", ObstacleKind.BUOY, centre=np.array([0.0, 20.0]), radius_m=2.0)


def test_ray_cast_against_a_wall_is_the_secant_distance():
    caster = RayCaster(ObstacleMap.build([WALL]))
    n = 360
    r, hit = caster.cast([0.0, 0.0], 0.0, 2 * math.pi / n, n, 500.0)
    a = np.arange(n) * 2 * math.pi / n
    towards = np.cos(a) > 10.0 / 500.0 + 1e-9          # rays that reach N = 10 within the range
    # the wall spans E in [-200, 200]: a ray at angle a hits N = 10 at E = 10 tan a
    inside = towards & (np.abs(10.0 * np.tan(a)) < 200.0)
    np.testing.assert_allclose(r[inside], 10.0 / np.cos(a[inside]), rtol=1e-9)
    assert np.all(hit[inside] == 0)
    assert np.all(np.isinf(r[np.cos(a) < 0]))                # rays heading south see nothing


def test_ray_cast_against_a_circle_is_the_near_intersection():
    caster = RayCaster(ObstacleMap.build([BUOY]))
    n = 3600
    r, hit = caster.cast([0.0, 0.0], 0.0, 2 * math.pi / n, n, 100.0)
    a = np.arange(n) * 2 * math.pi / n
    # ray (cos a, sin a) against the circle |p - (0, 20)| = 2: t = 20 sin a - sqrt(4 - (20 cos a)^2)
    q2 = 4.0 - (20.0 * np.cos(a)) ** 2
    hits = (q2 > 0) & (np.sin(a) > 0)
    np.testing.assert_allclose(r[hits], 20 * np.sin(a[hits]) - np.sqrt(q2[hits]), atol=1e-9)
    assert np.all(hit[hits] == 0) and np.all(np.isinf(r[~hits]))
    assert r[900] == pytest.approx(18.0)                       # due east: 20 - 2


def test_nearest_surface_wins_and_an_origin_on_land_sees_nothing():
    caster = RayCaster(ObstacleMap.build([WALL, Obstacle("boats[0]", ObstacleKind.BOAT, box(4.0, 6.0, -1.0, 1.0))]))
    r, hit = caster.cast([0.0, 0.0], 0.0, 0.01, 1, 100.0)       # straight north
    assert r[0] == pytest.approx(4.0) and hit[0] == 1
    r, _ = caster.cast([12.0, 0.0], 0.0, 0.1, 10, 100.0)
    assert np.all(r == 0.0)


def test_lidar_noise_dropout_and_seed():
    om = ObstacleMap.build([WALL])
    cfg = LidarConfig(noise_std_m=0.05, dropout_prob=0.2)
    a = SimulatedLidar(cfg, om, seed=3).scan(0.0, [0.0, 0.0, 0.0])
    b = SimulatedLidar(cfg, om, seed=3).scan(0.0, [0.0, 0.0, 0.0])
    np.testing.assert_array_equal(a.ranges_m, b.ranges_m)      # seeded: the same scans
    assert a.n == 900 and a.full_circle
    assert 0.14 < np.isnan(a.ranges_m).mean() < 0.26            # dropout 20 %
    ahead = np.isfinite(a.ranges_m[:20])
    err = a.ranges_m[:20][ahead] - 10.0 / np.cos(a.angles_rad[:20][ahead])
    assert 0.01 < err.std() < 0.12 and abs(err.mean()) < 0.05   # noise 5 cm
    assert scan_health(a, 0.5)[0]
    bad = SimulatedLidar(LidarConfig(dropout_prob=0.9), om, seed=1).scan(0.0, [0.0, 0.0, 0.0])
    ok, why = scan_health(bad, 0.5)
    assert not ok and why.startswith("lidar:") and "valid rays" in why


def test_lidar_mount_pose_moves_the_origin_and_turns_the_fan():
    om = ObstacleMap.build([WALL])
    cfg = LidarConfig(noise_std_m=0.0, dropout_prob=0.0, fov=math.radians(90), resolution=math.radians(1.0),
                      mount=MountPose(x_m=2.0, y_m=0.0, yaw=math.radians(90)))
    s = SimulatedLidar(cfg, om).scan(0.0, [0.0, 0.0, -math.pi / 2])   # heading west, the sensor looks north
    np.testing.assert_allclose(s.origin_n, [0.0, -2.0], atol=1e-12)
    mid = s.n // 2
    assert s.angles_rad[mid] == pytest.approx(0.0 + 0.5 * cfg.resolution, abs=1e-9)
    assert s.ranges_m[mid] == pytest.approx(10.0 / math.cos(s.angles_rad[mid]))


def test_radar_bins_blind_zone_and_clutter():
    om = ObstacleMap.build([WALL])
    clean = RadarConfig(clutter_prob=0.0, bearing_noise_std=0.0, range_bin_m=1.5, min_range_m=5.0)
    s = SimulatedRadar(clean, om).scan(0.0, [0.0, 0.0, 0.0])
    assert s.n == 360
    assert s.ranges_m[0] == pytest.approx(6 * 1.5 + 0.75)       # 10 m lies in bin [9, 10.5): its centre
    assert len(s.echo_ray) == np.isfinite(s.ranges_m).sum()
    near = RadarConfig(clutter_prob=0.0, bearing_noise_std=0.0, min_range_m=12.0)
    blind = SimulatedRadar(near, om).scan(0.0, [0.0, 0.0, 0.0])
    assert np.isnan(blind.ranges_m[0])                           # the wall is inside the blind zone
    heavy = SimulatedRadar(RadarConfig(clutter_prob=0.3, clutter_range_m=40.0), om, seed=2).scan(0.0, [0.0, 0.0, 0.0])
    assert len(heavy.echo_ray) > 3 * heavy.n
    ok, why = scan_health(heavy)
    assert not ok and "clutter" in why
    light = SimulatedRadar(RadarConfig(), om, seed=2).scan(0.0, [0.0, 0.0, 0.0])
    assert scan_health(light)[0]


@pytest.mark.parametrize("section, key, value, expect", [
    ("lidar", "max_range_m", -5, "sensors.lidar.max_range_m"),
    ("lidar", "resolution_deg", 0, "sensors.lidar.resolution_deg"),
    ("lidar", "fov_deg", 400, "sensors.lidar.fov_deg"),
    ("lidar", "dropout_prob", 1.5, "sensors.lidar.dropout_prob"),
    ("lidar", "noise_std_m", "a lot", "sensors.lidar.noise_std_m"),
    ("lidar", "min_range_m", 200, "sensors.lidar.min_range_m"),
    ("lidar", "colour", 1, "sensors.lidar.colour"),
    ("radar", "bearing_resolution_deg", 0, "sensors.radar.bearing_resolution_deg"),
    ("radar", "range_bin_m", -1, "sensors.radar.range_bin_m"),
    ("radar", "min_range_m", -1, "sensors.radar.min_range_m"),
    ("radar", "clutter_prob", 2, "sensors.radar.clutter_prob"),
])
def test_bad_sensor_configs_name_the_file_and_key(section, key, value, expect):
    with pytest.raises(ConfigError) as e:
        sensor_suite_config({section: {key: value}}, "vessel.yaml")
    assert e.value.source == "vessel.yaml" and e.value.key == expect
    assert "vessel.yaml" in str(e.value) and expect in str(e.value)


def test_bad_mount_and_sections():
    with pytest.raises(ConfigError, match="sensors.lidar.mount.yaw_deg"):
        lidar_config({"mount": {"yaw_deg": 270}}, "s.yaml")
    with pytest.raises(ConfigError, match="sensors.radar"):
        radar_config([1, 2], "s.yaml")
    with pytest.raises(ConfigError, match="sensors.sonar"):
        sensor_suite_config({"sonar": {}}, "s.yaml")


def test_config_defaults_round_trip_and_disabling():
    suite = sensor_suite_config({"lidar": {"fov_deg": 270, "mount": {"x_m": 1.5}}, "radar": {"enabled": False},
                                 "gnss_rate_hz": 5.0}, "s.yaml", extra_keys=("gnss_rate_hz",))
    assert suite.radar is None and suite.lidar.fov == pytest.approx(math.radians(270))
    d = config_to_dict(suite.lidar)
    assert lidar_config(d) == suite.lidar
    assert sensor_suite_config(None).lidar == LidarConfig()


def test_replay_returns_the_recorded_scans(tmp_path):
    om = ObstacleMap.build([WALL, BUOY])
    lidar = SimulatedLidar(LidarConfig(), om, seed=4)
    scans = [lidar.scan(0.1 * k, [0.0, 0.5 * k, 0.1 * k]) for k in range(3)]
    path = tmp_path / "lidar.jsonl"
    write_scans(path, scans, lidar.config)
    back = read_scans(path)
    np.testing.assert_allclose(np.nan_to_num(back[2].ranges_m, posinf=-1), np.nan_to_num(scans[2].ranges_m, posinf=-1),
                               atol=1e-4)
    replay = ReplaySensor(path)
    assert replay.kind.value == "lidar" and replay.rate_hz == pytest.approx(10.0)
    assert replay.scan(0.15, None).t_s == pytest.approx(0.1)
    with pytest.raises(LookupError):
        replay.scan(-1.0)
    path.write_text('{"sensor_log": 1}\n{"kind": "sonar"}\n')
    with pytest.raises(ConfigError, match="scans"):
        read_scans(path)


def test_frame_health_black_dark_fog_and_a_good_frame():
    rng = np.random.default_rng(0)
    good = np.clip(rng.normal(110, 40, (240, 320, 3)), 0, 255).astype(np.uint8)
    assert frame_health(good).usable
    assert frame_health(np.zeros((240, 320, 3), np.uint8)).reason == "black"
    assert frame_health((good * 0.15).astype(np.uint8)).reason == "dark"
    flat = np.full((240, 320, 3), 150, np.uint8)
    flat[:120] = 190
    assert frame_health(flat).reason == "low_contrast"
    # a smooth vertical gradient (water fading into fog): contrast but no edges
    ramp = np.repeat(np.linspace(60, 200, 240)[:, None], 320, axis=1)
    fog = np.repeat(ramp[..., None], 3, axis=2).astype(np.uint8)
    h = frame_health(fog)
    assert h.reason == "fogged" and h.edge_ratio < 0.04
