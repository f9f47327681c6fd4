"""Synthetic harbour scenes: scene files, a renderer through the lookout camera, and ground truth.

Public API::

    scene = load_scene("scenarios/scenes/fire_boat_starboard.yaml")
    frame = render_scene(scene, pose=[N, E, psi])     # SceneRender: image, water_mask, hazards, ...
    hazard_ground_truth(scene, pose)                  # world/body positions without rendering
    foggy = scene_with_conditions(scene, {"weather": {"fog_visibility_m": 40}, "lighting": "night"},
                                  source=scenario_path)  # the same scene in fog at night (ConfigError names keys)
    scene.conditions                                  # Conditions(fog_visibility_m, fog_colour, lighting)
"""
from .schema import (HAZARD_KINDS, PALETTE, GroundTruth, Hazard, HazardKind, SafeSide, Scene, load_scene,
                     parse_colour, scene_from_dict)
from .render import (SceneCamera, SceneRender, SceneRenderer, camera_world_position, hazard_ground_truth,
                     render_scene)
from .ground_truth import scene_json, write_render
from .conditions import LIGHTINGS, Conditions, apply_conditions, conditions_from, scene_with_conditions

__all__ = ["Scene", "Hazard", "HazardKind", "SafeSide", "GroundTruth", "HAZARD_KINDS", "PALETTE", "load_scene",
           "scene_from_dict", "parse_colour", "SceneRender", "SceneRenderer", "SceneCamera", "render_scene",
           "hazard_ground_truth", "camera_world_position", "scene_json", "write_render", "Conditions", "LIGHTINGS", "conditions_from", "apply_conditions",
           "scene_with_conditions"]
