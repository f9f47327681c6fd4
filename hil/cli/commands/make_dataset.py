"""``semantic-lookout make-dataset``: a synthetic evaluation benchmark from the harbour scenes."""
from __future__ import annotations

import sys

from hil.cli import UsageError

DESCRIPTION = """\
Render scenes of the four hazard kinds (fire, flag, mob, sign) from the
shipped scene files with varied poses, hazard positions and texture seeds,
freeze their candidates and overlays, and write simulated rater sheets by
the documented rule standoff-30s.v1 (raters accept candidates whose 30 s
standoff from the hazard does not shrink, with seeded noise and slips; see
docs/evaluation.md). Every meta.json says "synthetic": true. The result is
a dataset for 'semantic-lookout evaluate'.
"""


def register(subparsers) -> None:
    p = subparsers.add_parser("make-dataset", help="render a synthetic evaluation dataset with simulated raters",
                              description=DESCRIPTION)
    p.add_argument("--out", required=True, help="dataset folder to write")
    p.add_argument("--per-category", type=int, default=10, help="scenes per hazard kind (default 10, as in the paper)")
    p.add_argument("--raters", type=int, default=11, help="simulated raters per scene (default 11)")
    p.add_argument("--seed", type=int, default=0, help="root seed (default 0)")
    p.add_argument("--scenes", help="folder of scene YAML files (default: the shipped scenes, scenarios/scenes)")
    p.set_defaults(func=run)


def run(args) -> int:
    from hil.examples import folder
    from lookout.evaluation.synthetic import make_dataset

    if args.per_category < 1:
        raise UsageError(f"--per-category: expected an integer >= 1, got {args.per_category}")
    if args.raters < 1:
        raise UsageError(f"--raters: expected an integer >= 1, got {args.raters}")
    if args.seed < 0:
        raise UsageError(f"--seed: expected an integer >= 0, got {args.seed}")
    from pathlib import Path

    from vessel_model.files import begin_output_dir, check_output_dir

    out = check_output_dir(args.out)
    if out.is_dir() and any(out.iterdir()) and not (out / "dataset.json").is_file():
        raise UsageError(f"--out {out}: a folder that is not empty and holds no dataset.json; expected a new or "
                         "empty folder, or a dataset written by make-dataset (to be rewritten)")
    if args.scenes is not None and not Path(args.scenes).is_dir():
        raise UsageError(f"--scenes {args.scenes}: not a folder (expected a folder of scene YAML files)")
    begin_output_dir(out, command="make-dataset")
    summary = make_dataset(args.out, per_category=args.per_category, seed=args.seed, n_raters=args.raters,
                           scene_dir=args.scenes or folder("scene"), progress=True)
    print(f"wrote {len(summary['scenes'])} synthetic scenes to {args.out}"
          + (f" ({len(summary['failed'])} could not be drawn, see dataset.json)" if summary["failed"] else ""),
          file=sys.stderr)
    return 0 if summary["scenes"] else 2
