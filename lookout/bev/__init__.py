"""Bird's-eye-view occupancy and metric gating: a world-frame log-odds grid fused from LiDAR, radar and
the camera, candidate maneuvers all around the vessel gated on it, the shield's track check, a BEV image.

Public API::

    cfg = bev_config(scenario["perception"].get("bev"), scenario.get("sensors"), path,
                     sensor_extra_keys=("gnss_rate_hz", ...))           # BevConfig (ConfigError names the key)
    bev = BevPerception(cfg, hull, pose[:2], obstacles, seed=1)         # or sensors=[ReplaySensor(...), ...]
    out = bev.step(t, dt, {"x": state, "image": img, "water_mask": mask, "camera": cam})
    out["trust"]                                   # SensorTrust: trusted / degraded sensors, station_keeping_only
    out["events"]                                  # sensor_degraded / sensor_recovered (with the reason)
    result = generate_around(bev.grid, hull, pose, AroundParams())      # MetricCandidateSet, ids 1..K
    result = generate_around(bev.grid, hull, pose, params, predictor=track_predictor)   # dynamics-aware
    result.clearances()                            # {id: BEV clearance [m]}
    cs = result.to_candidate_set(camera)           # CandidateSet for the selectors / camera overlay
    gate = TrackGate(bev.grid, hull, margin_m=1.0)
    gate.track_clear(poses)                        # the shield's check of a predicted track (T, 3)
    gate.check(poses)                              # GateVerdict with the first blocked sample
    gate.check(turn_track(pose, dpsi))             # a turn-to-look primitive
    gate_predicted(gate, pose, predicted_tracks)   # dynamics-aware tracks (lookout.candidates.PredictedTracks)
    render_bev(bev.grid, pose, hull, result)       # the BEV image with the same numbers (RGB uint8)
    audit_against_truth(result, ContactModel(obstacles, hull))          # TruthAudit vs the scene polygons
"""
from .around import (CLEARANCE_CAP_M, OFF_IMAGE_PX, POOL_FACTOR, AroundParams, MetricCandidate, MetricCandidateSet,
                     PredictedVerdicts, TruthAudit, around_params, audit_against_truth, gate_predicted,
                     generate_around, predicted_poses)
from .fusion import BevConfig, BevPerception, SensorTrust, bev_config
from .gating import (GateVerdict, TrackGate, densify_track, ground_truth_clearance, leg_track, resample_track,
                     turn_track, wrap_angle)
from .grid import FREE, GRID_KEYS, LOGODDS_STEP, OCCUPIED, UNKNOWN, GridConfig, OccupancyGrid, grid_config
from .render import BEV_COLOURS, render_bev

__all__ = ["GridConfig", "grid_config", "OccupancyGrid", "FREE", "UNKNOWN", "OCCUPIED", "LOGODDS_STEP", "GRID_KEYS",
           "BevConfig", "bev_config", "BevPerception", "SensorTrust", "TrackGate", "GateVerdict", "densify_track",
           "resample_track", "leg_track", "turn_track", "ground_truth_clearance", "wrap_angle", "AroundParams",
           "around_params", "MetricCandidate", "MetricCandidateSet", "generate_around", "audit_against_truth",
           "TruthAudit", "gate_predicted", "PredictedVerdicts", "predicted_poses", "OFF_IMAGE_PX", "POOL_FACTOR",
           "CLEARANCE_CAP_M", "render_bev", "BEV_COLOURS"]
