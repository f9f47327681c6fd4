"""``semantic-lookout candidates``: water mask, gated candidates and the numbered overlay of one frame."""
from __future__ import annotations

import os
import shutil
import sys
import tempfile
from pathlib import Path

import cv2
import numpy as np

from hil.examples import input_file
from vessel_model.config import ConfigError
from vessel_model.files import begin_output_dir, check_output_dir

__all__ = ["register", "run"]

DESCRIPTION = """\
From one calibrated forward frame: segment the water, gate straight maneuvers
from the bow anchor on water with a pixel clearance of at least --d-min, thin
them to --k by farthest-point thinning, and write

  DIR/overlay.png       the frame with the numbered candidates (id 0 = keep station)
  DIR/water_mask.png    the water mask used (255 = water)
  DIR/candidates.json   the candidates (ids 1..K, polylines in {b} and in pixels)

If the calibration has lens distortion, the image (and a --water-mask) is
undistorted first with OpenCV, keeping the camera matrix, and every pixel in
the outputs refers to the undistorted frame. An empty candidate list is a
valid answer (K = 0: keep station). Bad input exits with status 2 and writes
nothing.
"""


def register(subparsers) -> None:
    p = subparsers.add_parser("candidates", help="gated, numbered fallback maneuver candidates for one camera frame",
                              description=DESCRIPTION, formatter_class=_raw_formatter())
    p.add_argument("image", metavar="IMAGE", help="camera frame (PNG or JPEG)")
    p.add_argument("--camera", required=True, metavar="CAMERA", type=input_file("camera"),
                   help="calibration file (see docs/perception.md), or the name of a shipped one "
                        "(milliampere1_forward: the synthetic scenes' camera)")
    g = p.add_mutually_exclusive_group()
    g.add_argument("--water-mask", metavar="MASK.png", help="use this water mask (255 = water) instead of segmenting")
    g.add_argument("--segmenter", default="classical", metavar="{classical,onnx:PATH}",
                   help="water segmenter: 'classical' (default, no weights) or 'onnx:PATH' (an eWaSR ONNX export)")
    p.add_argument("--k", type=int, default=15,
                   help="number of candidates after thinning, 0..20 (default 15, as in the paper)")
    p.add_argument("--d-min", type=float, default=40.0, help="minimum clearance of every visible sample [px] (default 40)")
    p.add_argument("--out", required=True, metavar="DIR", help="output directory")
    p.set_defaults(func=run)


def _raw_formatter():
    import argparse

    return argparse.RawDescriptionHelpFormatter


def run(args) -> int:
    from hil.cli import UsageError
    from lookout.camera import Camera, undistort_image
    from lookout.candidate_set import MAX_CANDIDATES
    from lookout.candidates import generate_candidates
    from lookout.overlay import draw_overlay
    from lookout.segmentation import load_image_rgb, load_mask, make_segmenter

    if not 0 <= args.k <= MAX_CANDIDATES:
        raise UsageError(f"--k: expected an integer 0..{MAX_CANDIDATES} (the most candidates the overlay numbers "
                         f"legibly), got {args.k}")
    if not (args.d_min >= 0 and np.isfinite(args.d_min)):
        raise UsageError(f"--d-min must be a finite number >= 0 [px], got {args.d_min}")
    if args.d_min > 1000:
        raise UsageError(f"--d-min: expected at most 1000 px (the paper uses 40 px), got {args.d_min:g}")
    check_output_dir(args.out)
    camera = Camera.from_yaml(args.camera)
    image = load_image_rgb(args.image)
    w, h = camera.image_size
    if (image.shape[1], image.shape[0]) != (w, h):
        raise ConfigError(args.image, None, f"image is {image.shape[1]}x{image.shape[0]} px but the calibration "
                          f"{args.camera} is for {w}x{h} px; expected the same size")
    user_mask = load_mask(args.water_mask, (w, h)) if args.water_mask else None
    undistorted = not camera.rectified
    image, cam = undistort_image(image, camera)
    if user_mask is not None:
        mask, _ = undistort_image(user_mask.astype(np.uint8) * 255, camera, nearest=True)
        mask = mask > 127
        seg_name = f"mask-file:{args.water_mask}"
    else:
        segmenter = make_segmenter(args.segmenter, cam)  # the classical one uses the rectified camera
        seg_name = args.segmenter
        mask = segmenter.water_mask(image)
        no_water = getattr(segmenter, "last_reason", None)

    cset = generate_candidates(mask, cam, k=args.k, d_min_px=float(args.d_min))
    cset.params["segmenter"] = seg_name
    cset.params["undistorted"] = undistorted
    if user_mask is None and no_water:
        cset.params["no_water_reason"] = no_water
    overlay = draw_overlay(image, cset)
    _write_outputs(Path(args.out), overlay, mask, cset)
    if user_mask is None and no_water:
        print(f"segmenter {seg_name}: {no_water}; 0 candidates (keep station)", file=sys.stderr)
    print(f"{cset.K} candidate(s) written to {args.out} (segmenter: {seg_name}"
          f"{', image undistorted' if undistorted else ''}; 0 = keep station)")
    return 0


def _write_outputs(out: Path, overlay, mask, cset) -> None:
    """Write the three results all-or-nothing: into a temporary folder beside DIR, then renamed into DIR."""
    begin_output_dir(out, command="candidates")
    tmp = Path(tempfile.mkdtemp(prefix=".candidates-", dir=out))
    try:
        if not cv2.imwrite(str(tmp / "overlay.png"), cv2.cvtColor(overlay, cv2.COLOR_RGB2BGR)):
            raise ConfigError(out, None, "could not write overlay.png")
        if not cv2.imwrite(str(tmp / "water_mask.png"), mask.astype(np.uint8) * 255):
            raise ConfigError(out, None, "could not write water_mask.png")
        cset.to_json(tmp / "candidates.json")
        for name in ("water_mask.png", "overlay.png", "candidates.json"):
            os.replace(tmp / name, out / name)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
