"""Ground truth of a rendered frame as data and as files.

``scene.json`` (written by :func:`write_render` and the ``render-scene`` command)::

    {"scene": "fire_boat_starboard", "source": "scenarios/scenes/....yaml",
     "pose": [N, E, psi_deg], "image_size": [w, h], "synthetic": true,
     "hazards": [{"kind": "fire", "position": [N, E], "position_body": [x, y],
                  "visible": true, "pixel": [u, v] | null, "visible_px": 812,
                  "bbox": [u0, v0, u1, v1] | null}, ...],
     "ground_truth": {"safe_side": "port" | null, "avoid_radius_m": 25.0 | null, "notes": "..."},
     "water_fraction": 0.41}

``position`` is the hazard's world position [N, E] in metres (its point on the
water plane); ``position_body`` the same point in {b} at ``pose``.
"""
from __future__ import annotations

import json
import math
import os
import tempfile
from pathlib import Path

import cv2
import numpy as np

from vessel_model.files import FILE_MODE

from .render import SceneRender
from .schema import Scene

__all__ = ["scene_json", "write_render"]


def scene_json(scene: Scene, frame: SceneRender) -> dict:
    """The ``scene.json`` mapping for one rendered frame (see the module docstring)."""
    gt = scene.ground_truth
    return {
        "scene": scene.name,
        "source": scene.source,
        "description": scene.description,
        "synthetic": True,
        "pose": [float(frame.pose[0]), float(frame.pose[1]), math.degrees(float(frame.pose[2]))],
        "image_size": list(frame.camera.image_size),
        "hazards": [{"kind": h["kind"], "position": h["position_n"], "position_body": h["position_body"],
                     "visible": h["visible"], "pixel": h["pixel"], "visible_px": h["visible_px"], "bbox": h["bbox"]}
                    for h in frame.hazards],
        "ground_truth": {"safe_side": gt.safe_side.value if gt.safe_side is not None else None,
                         "avoid_radius_m": gt.avoid_radius_m, "notes": gt.notes},
        "water_fraction": float(frame.water_mask.mean()),
    }


def write_render(scene: Scene, frame: SceneRender, out_dir) -> dict:
    """Write ``image.png``, ``water_mask.png`` (255 = water), ``camera.yaml`` and ``scene.json``.

    All four files are written under temporary names first and renamed at the
    end, so a failure leaves no file that looks like a result.

    Returns
    -------
    dict
        Output name -> path.
    """
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    names = {"image": "image.png", "water_mask": "water_mask.png", "camera": "camera.yaml", "scene": "scene.json"}
    tmp = {}
    try:
        for key, name in names.items():
            fd, path = tempfile.mkstemp(prefix=f".{name}.", suffix=Path(name).suffix, dir=out)
            os.close(fd)
            tmp[key] = Path(path)
        if not cv2.imwrite(str(tmp["image"]), cv2.cvtColor(frame.image, cv2.COLOR_RGB2BGR)):
            raise OSError(f"could not write {tmp['image']}")
        if not cv2.imwrite(str(tmp["water_mask"]), frame.water_mask.astype(np.uint8) * 255):
            raise OSError(f"could not write {tmp['water_mask']}")
        frame.camera.to_yaml(tmp["camera"])
        tmp["scene"].write_text(json.dumps(scene_json(scene, frame), indent=2) + "\n")
        for key, name in names.items():
            os.chmod(tmp[key], FILE_MODE)  # mkstemp makes 0600 files
            os.replace(tmp[key], out / name)
    finally:
        for p in tmp.values():
            if p.exists():
                p.unlink()
    return {key: out / name for key, name in names.items()}
