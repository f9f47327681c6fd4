"""Synthetic harbour scenes: scene files, a renderer through the lookout camera, and ground truth.

Public API::

    scene = load_scene("scenarios/scenes/fire_boat_starboard.yaml")
    frame = render_scene(scene, pose=[N, E, psi])     # SceneRender: image, water_mask, hazards, ...
    hazard_ground_truth(scene, pose)                  # world/body positions without rendering
"""
from .schema import (HAZARD_KINDS, PALETTE, GroundTruth, Hazard, HazardKind, SafeSide, Scene, load_scene,
                     parse_colour, scene_from_dict)
from .render import (SceneCamera, SceneRender, SceneRenderer, camera_world_position, hazard_ground_truth,
                     render_scene)
from .ground_truth import scene_json, write_render

__all__ = ["Scene", "Hazard", "HazardKind", "SafeSide", "GroundTruth", "HAZARD_KINDS", "PALETTE", "load_scene",
           "scene_from_dict", "parse_colour", "SceneRender", "SceneRenderer", "SceneCamera", "render_scene",
           "hazard_ground_truth", "camera_world_position", "scene_json", "write_render"]
