"""The lookout: camera, water segmentation, candidate maneuvers, selection and anomaly monitoring."""
from .camera import DEFAULT_CAMERA, Camera, body_to_world, mount_rotation, world_to_body

__all__ = ["Camera", "DEFAULT_CAMERA", "body_to_world", "world_to_body", "mount_rotation"]
from .candidate_set import STATION_KEEPING_ID, Candidate, CandidateSet  # noqa: E402

__all__ += ["Candidate", "CandidateSet", "STATION_KEEPING_ID"]
