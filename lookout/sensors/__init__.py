"""Simulated range sensors (2-D LiDAR, X-band radar) from the scene geometry, behind one interface.

Public API::

    suite = sensor_suite_config(scenario_yaml["sensors"], source=path)      # LidarConfig / RadarConfig
    lidar = SimulatedLidar(suite.lidar, obstacles_from_scene(scene), seed=1)
    scan = lidar.scan(t, pose)                                              # Scan: ranges per ray (inf, nan)
    write_scans("lidar.jsonl", scans); ReplaySensor("lidar.jsonl").scan(t)  # recorded data, same interface
"""
from .config import (LidarConfig, MountPose, RadarConfig, SensorSuiteConfig, config_to_dict, lidar_config,
                     radar_config, sensor_suite_config)
from .health import FrameHealth, frame_health, scan_health
from .raycast import RayCaster
from .scan import (RangeSensor, ReplaySensor, Scan, SensorKind, SimulatedLidar, SimulatedRadar, read_scans,
                   sensor_origin, write_scans)

__all__ = ["LidarConfig", "RadarConfig", "MountPose", "SensorSuiteConfig", "lidar_config", "radar_config",
           "sensor_suite_config", "config_to_dict", "RayCaster", "Scan", "SensorKind", "RangeSensor",
           "SimulatedLidar", "SimulatedRadar", "ReplaySensor", "write_scans", "read_scans", "sensor_origin",
           "FrameHealth", "frame_health", "scan_health"]
