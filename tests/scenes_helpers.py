"""Shared fixtures for the synthetic-scene tests (lookout.scenes)."""
from __future__ import annotations

from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
SCENE_DIR = REPO / "scenarios" / "scenes"


def scene_files():
    return sorted(SCENE_DIR.glob("*.yaml"))


def wall_scene(n_wall=50.0, height=1.6, hazards=(), extra=None):
    """A minimal scene: open water up to a straight quay wall across the view at N = ``n_wall``."""
    data = {
        "name": "wall_test",
        "seed": 5,
        "pose": [0.0, 0.0, 0.0],
        "quays": [{"polygon": [[n_wall, -3000.0], [n_wall + 3000.0, -3000.0], [n_wall + 3000.0, 3000.0], [n_wall, 3000.0]],
                   "height_m": height}],
        "hazards": list(hazards),
    }
    if extra:
        data.update(extra)
    return data


def transitions(column: np.ndarray) -> np.ndarray:
    """Rows where a boolean column changes value."""
    return np.nonzero(np.diff(column.astype(np.int8)) != 0)[0]
