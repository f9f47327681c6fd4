"""The lookout: camera, water segmentation, candidate maneuvers, selection and anomaly monitoring."""
from .camera import DEFAULT_CAMERA, Camera, body_to_world, mount_rotation, undistort_image, world_to_body

__all__ = ["Camera", "DEFAULT_CAMERA", "body_to_world", "world_to_body", "mount_rotation", "undistort_image"]
from .candidate_set import STATION_KEEPING_ID, Candidate, CandidateSet  # noqa: E402

__all__ += ["Candidate", "CandidateSet", "STATION_KEEPING_ID"]
from .candidates import CandidateParams, farthest_point_thinning, generate_candidates  # noqa: E402
from .clearance import water_clearance  # noqa: E402
from .overlay import draw_choice, draw_overlay, encode_png  # noqa: E402
from .segmentation import (  # noqa: E402
    ClassicalSegmenter, MaskFileSegmenter, OnnxSegmenter, Segmenter, make_segmenter,
)

__all__ += ["CandidateParams", "generate_candidates", "farthest_point_thinning", "water_clearance",
            "draw_overlay", "draw_choice", "encode_png",
            "Segmenter", "ClassicalSegmenter", "OnnxSegmenter", "MaskFileSegmenter", "make_segmenter"]
from .scenes import load_scene, render_scene  # noqa: E402

__all__ += ["render_scene", "load_scene"]
