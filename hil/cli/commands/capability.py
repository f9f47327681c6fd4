"""``semantic-lookout capability``: DP capability plot (DNV-ST-0111 style), intact and per lost thruster.

::

    semantic-lookout capability [--vessel YAML] [--level 1|3] [--directions N]
        [--current-m-s C] [--failure none|each] [--utilisation U]
        [--radius-m R] [--heading-band-deg H] [--duration-s T] [--gust-spectrum S]
        [--gust-seed K] [--no-wind-feedforward] [--workers N] --out DIR

Level 1: per direction, the largest mean wind (with the co-linear current)
the thrusters balance within the utilisation limit (one convex problem per
direction, :mod:`allocation.capability`). Level 3: per direction, the
largest mean wind for which closed-loop DP with gusts (the real allocator
and controller) stays within the radius and heading band
(:mod:`hil.studies.capability.level3`); Level 3 also writes the Level 1 rows and
their ratio. Writes ``DIR/capability.csv``, ``DIR/capability.json`` and
``DIR/capability.png``; docs/capability.md explains them.
"""
from __future__ import annotations

import math
import sys
import time
from pathlib import Path


def register(subparsers) -> None:
    p = subparsers.add_parser(
        "capability", help="DP capability plot: the strongest wind held per direction, intact and per lost thruster",
        description=("DP capability analysis in the style of DNV-ST-0111. Level 1 (static): for each wind "
                     "direction the largest mean wind for which wind + co-linear current are balanced by the "
                     "thrusters within a thrust-utilisation limit (solved as one convex maximisation per "
                     "direction). Level 3 (time domain): closed-loop DP runs with gusts, the real allocator and "
                     "controller, searched for the largest wind that keeps the position within a radius and "
                     "the heading within a band (Level 1 is computed too, with the ratio). Directions are "
                     "where the wind comes from relative to the bow, clockwise (0 ahead, 90 starboard). "
                     "Outputs: capability.csv, capability.json, capability.png in DIR. See docs/capability.md."))
    p.add_argument("--vessel", metavar="YAML", default=None,
                   help="vessel parameter file with a 'wind' section (default: milliAmpere1)")
    p.add_argument("--level", type=int, choices=(1, 3), default=1, help="1: static balance (default); 3: time domain")
    p.add_argument("--directions", type=int, default=36, metavar="N",
                   help="number of equally spaced wind directions, >= 4 (default 36: every 10 deg)")
    p.add_argument("--current-m-s", type=float, default=0.0, metavar="C",
                   help="current speed co-linear with the wind [m/s], >= 0 (default 0)")
    p.add_argument("--failure", choices=("none", "each"), default="none",
                   help="none: intact only (default); each: also every single thruster lost (thrust 0)")
    p.add_argument("--utilisation", type=float, default=None, metavar="U",
                   help="Level 1 thrust-utilisation limit, share of thrust_max_n in (0, 1] (default 0.8)")
    p.add_argument("--radius-m", type=float, default=None, metavar="R",
                   help="Level 3 position limit: largest distance from the set-point [m] (default 5)")
    p.add_argument("--heading-band-deg", type=float, default=None, metavar="H",
                   help="Level 3 heading limit: largest |heading error| [deg] (default 3)")
    p.add_argument("--duration-s", type=float, default=None, metavar="T",
                   help="Level 3 simulated time per run [s], including the wind ramp (default 300)")
    p.add_argument("--gust-spectrum", default=None, choices=("norsok", "harris", "davenport"),
                   help="Level 3 gust spectrum (default norsok)")
    p.add_argument("--gust-seed", type=int, default=None, metavar="K", help="Level 3 gust seed (default 1)")
    p.add_argument("--no-wind-feedforward", action="store_true",
                   help="Level 3: DP without the wind feed-forward (default: with it)")
    p.add_argument("--workers", type=int, default=None, metavar="N",
                   help="Level 3: worker processes of the local Dask cluster (default: the CPU count; 1 runs "
                        "in this process)")
    p.add_argument("--scheduler", default=None, metavar="ADDRESS",
                   help="Level 3: run the cases on a running Dask scheduler (tcp://HOST:PORT) instead")
    p.add_argument("--no-plot", action="store_true", help="skip capability.png")
    p.add_argument("--out", required=True, metavar="DIR", help="output directory (created if missing)")
    p.set_defaults(func=run)


def _params(args):
    from vessel_model.config import ConfigError
    from vessel_model.params import load_params, milliampere

    params = milliampere() if args.vessel is None else load_params(args.vessel)
    if params.wind is None:
        raise ConfigError(params.source, "wind", "missing section; expected frontal_area_m2, lateral_area_m2, "
                          "length_overall_m (and the wind coefficients) for a capability analysis")
    return params


def _check(args):
    from hil.cli import UsageError

    if not 4 <= args.directions <= 360:
        raise UsageError(f"--directions: expected an integer 4..360 (every degree at most), got {args.directions}")
    if not (math.isfinite(args.current_m_s) and args.current_m_s >= 0):
        raise UsageError(f"--current-m-s: expected a current speed >= 0 m/s, got {args.current_m_s}")
    if args.utilisation is not None and not (0.0 < args.utilisation <= 1.0):
        raise UsageError(f"--utilisation: expected a share in (0, 1], got {args.utilisation}")
    for name in ("radius_m", "heading_band_deg", "duration_s"):
        v = getattr(args, name)
        if v is not None and not (math.isfinite(v) and v > 0):
            raise UsageError(f"--{name.replace('_', '-')}: expected a positive number, got {v}")
    if args.gust_seed is not None and args.gust_seed < 0:
        raise UsageError(f"--gust-seed: expected an integer >= 0, got {args.gust_seed}")
    if args.workers is not None and args.workers < 1:
        raise UsageError(f"--workers: expected an integer >= 1, got {args.workers}")
    if args.level == 1:
        for name in ("radius_m", "heading_band_deg", "duration_s", "gust_spectrum", "gust_seed", "workers",
                     "scheduler"):
            if getattr(args, name) is not None:
                raise UsageError(f"--{name.replace('_', '-')}: only used with --level 3")
        if args.no_wind_feedforward:
            raise UsageError("--no-wind-feedforward: only used with --level 3")
    from vessel_model.files import check_output_dir
    check_output_dir(args.out)


def run(args) -> int:
    from allocation.capability import DEFAULT_UTILISATION
    from hil.cli import UsageError
    from hil.studies.capability.level1 import directions_deg, level1_rows
    from hil.studies.capability.report import write_outputs
    from vessel_model.files import begin_output_dir

    _check(args)
    params = _params(args)
    from vessel_model import KNOT
    from vessel_model.limits import max_speed_m_s

    u_max = max_speed_m_s(params)       # the valid current range of vessel_model.limits
    if args.current_m_s > u_max:
        raise UsageError(f"--current-m-s: expected a current <= {u_max:.2f} m/s ({u_max / KNOT:.1f} kn), the surge "
                         f"speed the thrusters can hold against; got {args.current_m_s:g}")
    util = DEFAULT_UTILISATION if args.utilisation is None else args.utilisation
    begin_output_dir(args.out, command="capability")   # INCOMPLETE.json until the outputs are written
    dirs = directions_deg(args.directions)
    t0 = time.perf_counter()
    rows = level1_rows(params, dirs, args.current_m_s, args.failure, util)
    t_l1 = time.perf_counter() - t0
    settings = {"level": args.level, "directions": args.directions, "current_m_s": args.current_m_s,
                "failure": args.failure, "utilisation": util,
                "direction_convention": "where wind and current come from, relative to the bow, clockwise "
                                        "(0 ahead, 90 starboard)",
                "wind_speed": "mean wind speed [m/s] at the coefficients' reference (10 m)"}
    meta = {"vessel": params.name, "vessel_file": params.source, "settings": settings,
            "wind_model": params.wind.as_dict(),
            "level1": {"method": "max V^2 s.t. B_ext u + V^2 a + c = 0, |u_i| <= utilisation * thrust_max_n "
                                 "(convex, IPOPT via CasADi)",
                       "utilisation_limit": util, "thrust_max_n": params.thrusters.thrust_max_n,
                       "wall_s": round(t_l1, 4)}}
    if args.level == 3:
        from hil.studies.capability.level3 import Level3Settings, level3_rows

        try:
            s3 = Level3Settings.from_args(args)
        except ValueError as exc:
            raise UsageError(f"--duration-s: {exc}") from None
        t1 = time.perf_counter()
        rows3 = level3_rows(params, dirs, args.failure, s3, vessel_file=args.vessel, workers=args.workers,
                            scheduler=args.scheduler, level1_rows=rows, progress=True,
                            out_dir=Path(args.out) / "level3")
        settings.update(s3.as_dict())
        meta["level3"] = {"settings": s3.as_dict(), "wall_s": round(time.perf_counter() - t1, 2),
                          "engine": rows3.engine, "closed_loop_runs": rows3.runs,
                          "cases_cpu_s": round(rows3.cpu_s, 2), "campaign": rows3.campaign,
                          "method": "per direction: bracket from the Level 1 limit at full thrust, then bisection "
                                    "to tol_m_s; a run holds when the true position stays within radius_m and "
                                    "the heading within heading_band_deg for the whole run"}
        rows = rows + list(rows3)
    write_outputs(args.out, rows, meta, plot=not args.no_plot, title=f"{params.name}: DP capability")
    worst = [r for r in rows if r["level"] == args.level]
    lo = min(worst, key=lambda r: r["max_wind_m_s"])
    print(f"semantic-lookout capability: level {args.level}, {len(dirs)} directions, "
          f"{len({r['condition'] for r in rows})} condition(s); lowest limit {lo['max_wind_m_s']:.2f} m/s "
          f"({lo['condition']}, {lo['direction_deg']:g} deg); wrote {Path(args.out) / 'capability.csv'}",
          file=sys.stderr)
    return 0
