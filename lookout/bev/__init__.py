"""Bird's-eye-view occupancy and metric gating: a world-frame log-odds grid fused from LiDAR, radar and
the camera, candidate maneuvers all around the vessel gated on it, the shield's track check, a BEV image.

Public API::

    bev = BevPerception(bev_config(perception_bev, sensors, path), hull, pose[:2], obstacles, seed=1)
    bev.step(t, dt, {"x": state, "image": img, "water_mask": mask, "camera": cam})   # fuse what is due
    result = generate_around(bev.grid, hull, pose, AroundParams())                   # gated, thinned, 1..K
    TrackGate(bev.grid, hull, margin_m=1.0).track_clear(poses)                       # the shield's check
    render_bev(bev.grid, pose, hull, result)                                         # the BEV image
    audit_against_truth(result, ContactModel(obstacles, hull))                       # vs the scene polygons
"""
from .around import (AroundParams, MetricCandidate, MetricCandidateSet, TruthAudit, around_params,
                     audit_against_truth, generate_around)
from .fusion import BevConfig, BevPerception, bev_config
from .gating import GateVerdict, TrackGate, densify_track, ground_truth_clearance, leg_track, turn_track, wrap_angle
from .grid import FREE, GRID_KEYS, LOGODDS_STEP, OCCUPIED, UNKNOWN, GridConfig, OccupancyGrid, grid_config
from .render import BEV_COLOURS, render_bev

__all__ = ["GridConfig", "grid_config", "OccupancyGrid", "FREE", "UNKNOWN", "OCCUPIED", "LOGODDS_STEP", "GRID_KEYS",
           "BevConfig", "bev_config", "BevPerception", "TrackGate", "GateVerdict", "densify_track", "leg_track",
           "turn_track", "ground_truth_clearance", "wrap_angle", "AroundParams", "around_params", "MetricCandidate",
           "MetricCandidateSet", "generate_around", "audit_against_truth", "TruthAudit", "render_bev",
           "BEV_COLOURS"]
