"""Digests of every shipped scene rendered from several poses, to check that a renderer change is bit-identical.

Run from a checkout (its own code runs)::

    .venv/bin/python benchmarks/check_render_identical.py BEFORE.json           # before the change
    .venv/bin/python benchmarks/check_render_identical.py AFTER.json            # after it
    .venv/bin/python benchmarks/check_render_identical.py --diff BEFORE.json AFTER.json

For every scene file in ``scenarios/scenes`` and five poses (the scene's pose, moved 6 m ahead and
turned 25 deg to port, moved 12 m ahead and turned 40 deg to starboard, turned 180 deg, and moved
3 m abeam), the SHA-1 of the image, the water mask, the sky mask and the hazard records. The first
form writes them and prints one JSON line (frames, digest of all); ``--diff`` prints the frames
that differ (exit 1) or ``identical`` (exit 0).
"""
from __future__ import annotations

import argparse
import hashlib
import json
import math
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
OFFSETS = ((0.0, 0.0, 0.0), (6.0, 0.0, -25.0), (12.0, 0.0, 40.0), (0.0, 0.0, 180.0), (0.0, 3.0, 0.0))


def _sha(a) -> str:
    return hashlib.sha1(np.ascontiguousarray(a).tobytes()).hexdigest()


def collect(scene_dir: Path) -> dict:
    sys.path.insert(0, str(ROOT))
    from lookout.scenes import load_scene, render_scene

    out = {}
    for path in sorted(scene_dir.glob("*.yaml")):
        scene = load_scene(path)
        n0, e0, psi0 = scene.pose
        for k, (ahead, abeam, dpsi_deg) in enumerate(OFFSETS):
            c, s = math.cos(psi0), math.sin(psi0)
            pose = [n0 + c * ahead - s * abeam, e0 + s * ahead + c * abeam, psi0 + math.radians(dpsi_deg)]
            fr = render_scene(scene, pose)
            out[f"{path.stem}#{k}"] = {"image": _sha(fr.image), "water_mask": _sha(fr.water_mask),
                                       "sky_mask": _sha(fr.sky_mask),
                                       "hazards": hashlib.sha1(json.dumps(fr.hazards, sort_keys=True)
                                                               .encode()).hexdigest()}
    return out


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("out", nargs="?", type=Path, help="where to write the digests (JSON)")
    ap.add_argument("--diff", nargs=2, type=Path, metavar=("A", "B"), help="compare two such files")
    ap.add_argument("--scenes", type=Path, default=ROOT / "scenarios" / "scenes", help="folder of scene files")
    args = ap.parse_args()
    if args.diff:
        a, b = (json.loads(p.read_text()) for p in args.diff)
        bad = sorted(k for k in set(a) | set(b) if a.get(k) != b.get(k))
        print(json.dumps({"identical": not bad, "frames": len(a), "frames_that_differ": bad}))
        return 1 if bad else 0
    if args.out is None:
        ap.error("give OUT.json (or --diff A B)")
    out = collect(args.scenes)
    args.out.write_text(json.dumps(out, indent=1, sort_keys=True))
    print(json.dumps({"frames": len(out),
                      "sha1": hashlib.sha1(json.dumps(out, sort_keys=True).encode()).hexdigest()}))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
