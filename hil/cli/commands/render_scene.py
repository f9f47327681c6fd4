"""``semantic-lookout render-scene``: render a synthetic harbour scene with its ground truth."""
from __future__ import annotations

import math
from pathlib import Path

from hil.cli import UsageError
from hil.examples import input_file

__all__ = ["register", "parse_pose"]


def parse_pose(text: str):
    """``"N,E,PSI_DEG"`` -> [N, E, psi] [m, m, rad]."""
    parts = [p.strip() for p in str(text).split(",")]
    if len(parts) != 3:
        raise UsageError(f"--pose: expected N,E,PSI_DEG (three comma-separated numbers), got {text!r}")
    try:
        vals = [float(p) for p in parts]
    except ValueError:
        raise UsageError(f"--pose: expected N,E,PSI_DEG (three numbers), got {text!r}") from None
    if not all(math.isfinite(v) for v in vals):
        raise UsageError(f"--pose: expected finite numbers, got {text!r}")
    from vessel_model.limits import check_pose

    check_pose(vals[0], vals[1], vals[2], "--pose")
    return [vals[0], vals[1], math.radians(vals[2])]


def register(subparsers) -> None:
    p = subparsers.add_parser(
        "render-scene",
        help="render a synthetic harbour scene (image, water mask, camera, hazards)",
        description=(
            "Render SCENE.yaml through the lookout camera model from the scene's default vessel pose or "
            "--pose, and write image.png, water_mask.png (255 = water), camera.yaml (the calibration used) "
            "and scene.json (hazards: kind and world position [N, E] in m; the pose) into --out."
        ),
    )
    p.add_argument("scene", type=input_file("scene"),
                   help="scene file (YAML, see docs/scenes.md), or the name of a shipped one (fire_boat_ahead, ...; "
                        "'semantic-lookout examples --kind scene' lists them)")
    p.add_argument("--pose", default=None, metavar="N,E,PSI_DEG",
                   help="vessel pose: north [m], east [m], heading [deg] (default: the scene's pose)")
    p.add_argument("--out", required=True, metavar="DIR", help="output directory (created if missing)")
    p.set_defaults(func=_run)


def _run(args) -> int:
    from lookout.scenes import load_scene, render_scene, write_render

    pose = parse_pose(args.pose) if args.pose is not None else None
    from vessel_model.files import begin_output_dir, check_output_dir

    out = check_output_dir(Path(args.out))
    scene = load_scene(args.scene)
    frame = render_scene(scene, pose)
    begin_output_dir(out, command="render-scene")
    try:
        paths = write_render(scene, frame, out)
    except OSError as exc:
        raise UsageError(f"--out: cannot write the outputs into {out}: {exc}") from None
    n_vis = sum(1 for h in frame.hazards if h["visible"])
    print(f"rendered {scene.name} at pose [{frame.pose[0]:.1f}, {frame.pose[1]:.1f}, "
          f"{math.degrees(frame.pose[2]):.1f} deg]: {len(frame.hazards)} hazard(s), {n_vis} visible; "
          f"wrote {', '.join(p.name for p in paths.values())} to {out}")
    return 0
