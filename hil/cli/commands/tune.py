"""``semantic-lookout tune dp | study``: DP loop analysis, and tuning studies on closed-loop condition sets.

::

    semantic-lookout tune dp [--bandwidth RAD_S] [--damping ZETA] --out DIR
    semantic-lookout tune study STUDY.yaml --out DIR [--trials N] [--workers N | --scheduler ADDRESS]
                                [--resume | --fresh]

``tune study`` (docs/tuning.md): Optuna (TPE / CMA-ES / NSGA-II) over the
parameters of STUDY.yaml, every trial's condition set run as campaign cases
on a Dask cluster; writes trials.csv, best.yaml, report.md and the plots.

``tune dp``:

The hull is linearised about rest with CasADi, each body axis is closed with
the DP controller's PID gains (derived from M and D_L for the requested
closed-loop bandwidth; default: the shipped :class:`guidance.DPDesign`), and
python-control reports gain and phase margins, crossover, closed-loop
bandwidth and step-response figures. Writes ``DIR/dp_tuning.json``,
``DIR/dp_bode.png`` and ``DIR/dp_step.png`` (atomically).
"""
from __future__ import annotations

import dataclasses
import json
import os
import sys
from pathlib import Path

from hil.cli import UsageError
from hil.examples import input_file


def register(subparsers) -> None:
    p = subparsers.add_parser(
        "tune", help="tuning tools: DP loop margins, bandwidth and step responses (python-control)",
        description="Linearise the vessel model and analyse controller loops with python-control.")
    sub = p.add_subparsers(dest="tune_command", metavar="LOOP")
    d = sub.add_parser("dp", help="DP station-keeping loops per axis (surge, sway, yaw)",
                       description=("Per-axis DP loop: linearised plant with thruster lag, PID from pole "
                                    "placement on M and D_L; writes dp_tuning.json, dp_bode.png, dp_step.png."))
    d.add_argument("--bandwidth", type=float, default=None, metavar="RAD_S",
                   help="closed-loop bandwidth of every axis [rad/s], 0.02..0.333 (a decade below the "
                        "thruster lag; default: the shipped design)")
    d.add_argument("--damping", type=float, default=None, metavar="ZETA",
                   help="relative damping of every axis, 0.5..1.5 (default: the shipped design, 1.0)")
    d.add_argument("--out", required=True, metavar="DIR", help="output directory")
    d.set_defaults(func=run_dp)
    st = sub.add_parser(
        "study", help="optimise scenario settings (DP gains, LOS lookahead, allocation weights) over a condition "
                      "set with Optuna on Dask",
        description=("Tune the parameters named in STUDY.yaml (dotted scenario keys with bounds) against "
                     "objectives and constraints aggregated over a condition set (base scenarios x sampled "
                     "wind, current, seeds, lost thruster). Writes DIR/trials.csv, DIR/best.yaml, "
                     "DIR/report.md (best vs shipped on held-out conditions), DIR/convergence.png, "
                     "DIR/pareto.png (several objectives), DIR/importances.{json,png}. See docs/tuning.md."))
    st.add_argument("study", metavar="STUDY", type=input_file("study"),
                    help="study file, or the name of a shipped one (dp_gusts, allocation_weights)")
    st.add_argument("--out", required=True, type=Path, metavar="DIR", help="output folder (holds the study)")
    st.add_argument("--trials", type=int, default=None, metavar="N",
                    help="total finished trials the study should hold (default: the file's trials)")
    st.add_argument("--workers", type=int, default=None, metavar="N",
                    help="worker processes of the local Dask cluster (default: the CPU count); 1 runs the cases "
                         "in this process")
    st.add_argument("--scheduler", default=None, metavar="ADDRESS", help="a running Dask scheduler")
    g = st.add_mutually_exclusive_group()
    g.add_argument("--resume", action="store_true", help="continue the study stored in DIR")
    g.add_argument("--fresh", action="store_true", help="remove the study in DIR and start over")
    st.add_argument("--no-held-out", action="store_true", help="skip the held-out comparison")
    st.add_argument("--quiet", action="store_true", help="no progress bar")
    st.set_defaults(func=run_study)
    p.set_defaults(func=lambda args: (p.print_help(), 2)[1])


def _design(args, params):
    from guidance import DPDesign
    from vessel_model.limits import DP_DAMPING_RANGE, check_range, dp_bandwidth_range

    design = DPDesign()
    if args.bandwidth is not None:
        lo, hi = dp_bandwidth_range(params)
        check_range(args.bandwidth, "--bandwidth", lo, round(hi, 3), unit="rad/s (a decade below the thruster lag)")
        design = design.with_bandwidth(args.bandwidth)
    if args.damping is not None:
        check_range(args.damping, "--damping", *DP_DAMPING_RANGE)
        design = dataclasses.replace(
            design, **{ax: dataclasses.replace(getattr(design, ax), damping=args.damping)
                       for ax in ("surge", "sway", "yaw")})
    return design


def run_dp(args) -> int:
    import numpy as np

    from guidance.tuning import analyse_dp
    from vessel_model import milliampere
    from vessel_model.files import atomic_write_text, begin_output_dir, check_output_dir

    out = check_output_dir(args.out)
    params = milliampere()
    design = _design(args, params)
    reports, loops = analyse_dp(params, design)
    begin_output_dir(out, command="tune dp")
    result = {
        "vessel": params.name,
        "design": {ax: {"bandwidth_rad_s": getattr(design, ax).bandwidth_rad_s,
                        "damping": getattr(design, ax).damping,
                        "natural_frequency_rad_s": getattr(design, ax).omega_n,
                        "integral_ratio": getattr(design, ax).integral_ratio}
                   for ax in ("surge", "sway", "yaw")},
        "thrust_time_constant_s": params.thrusters.thrust_time_constant_s,
        "axes": [r.as_dict() for r in reports],
    }
    _plots(out, loops, np)
    atomic_write_text(out / "dp_tuning.json", json.dumps(result, indent=2, allow_nan=False) + "\n")
    for r in reports:
        print(f"{r.axis:5s}  Kp {r.kp:9.1f}  Ki {r.ki:8.2f}  Kd {r.kd:9.1f}  PM {r.phase_margin_deg:6.1f} deg  "
              f"GM {r.gain_margin_db:6.1f} dB  wc {r.crossover_rad_s:.3f} rad/s  "
              f"bw {r.bandwidth_rad_s:.3f} rad/s  overshoot {r.overshoot_percent:5.1f} %  "
              f"settling {r.settling_time_s:6.1f} s{'' if r.stable else '  UNSTABLE'}", file=sys.stdout)
    unstable = [r.axis for r in reports if not r.stable]
    if unstable:
        print(f"semantic-lookout tune dp: the closed loop is unstable on {', '.join(unstable)} "
              "(dp_tuning.json says stable: false)", file=sys.stderr)
        return 1
    return 0


def _plots(out, loops, np):
    from hil.views.plots import pyplot, save_figure

    plt = pyplot()

    def save(fig, name):
        save_figure(fig, out / name)
        plt.close(fig)

    fig, (am, ap) = plt.subplots(2, 1, figsize=(8, 7), sharex=True)
    for axis, lp in loops.items():
        w, mag, phase = lp["bode"]
        am.semilogx(w, 20 * np.log10(mag), label=axis)
        ap.semilogx(w, np.degrees(np.unwrap(phase)), label=axis)
    am.axhline(0, color="k", lw=0.8)
    ap.axhline(-180, color="k", lw=0.8)
    am.set_ylabel("|L(jw)| [dB]")
    ap.set_ylabel("arg L(jw) [deg]")
    ap.set_xlabel("w [rad/s]")
    am.set_title("DP loop transfer functions L = C P per axis")
    for a in (am, ap):
        a.grid(True, which="both", alpha=0.3)
        a.legend(fontsize=8)
    fig.tight_layout()
    save(fig, "dp_bode.png")

    fig, ax = plt.subplots(figsize=(8, 4.5))
    for axis, lp in loops.items():
        t, y = lp["step"]
        ax.plot(t, y, label=axis)
    ax.axhline(1.0, color="k", lw=0.8, ls="--")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("normalised response")
    ax.set_title("DP closed-loop step responses (set-point step, no reference model)")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    save(fig, "dp_step.png")


def run_study(args) -> int:
    from hil.studies.tuning import StudyError, load_study
    from hil.studies.tuning import run_study as run
    from vessel_model.files import check_output_dir

    if args.trials is not None and args.trials < 1:
        raise UsageError(f"--trials: expected an integer >= 1, got {args.trials}")
    if args.workers is not None and args.workers < 1:
        raise UsageError(f"--workers: expected an integer >= 1, got {args.workers}")
    if args.scheduler is not None and args.workers is not None:
        raise UsageError("--workers: only for the local cluster; with --scheduler the cluster has its own workers")
    check_output_dir(args.out)
    spec = load_study(args.study)
    workers = args.workers or (os.cpu_count() or 1)
    try:
        res = run(spec, args.out, trials=args.trials, workers=workers, scheduler=args.scheduler, resume=args.resume,
                  fresh=args.fresh, progress=not args.quiet, held_out=not args.no_held_out)
    except StudyError as exc:
        raise UsageError(str(exc)) from None
    c = res.counts
    line = (f"study {spec.name}: {c['complete'] + c['failed']} trials ({c['complete']} complete, {c['failed']} "
            f"failed, {c['feasible']} feasible; {res.ran} run now)")
    if res.best is None:
        closest = res.closest
        why = "no trial completed" if closest is None else (
            f"closest: trial {closest.number} (" + ", ".join(
                f"{con.label}: {v:.4g}" for con, v in zip(spec.constraints, closest.user_attrs.get("constraints", [])))
            + ")")
        print(f"semantic-lookout tune study: {spec.source}: no trial meets the constraints; {why}; see "
              f"{args.out / 'report.md'}", file=sys.stderr)
        return 2
    vals = ", ".join(f"{o.label} {v:.4g}" for o, v in zip(spec.objectives, res.best.values))
    print(f"{line}; best trial {res.best.number}: {vals} -> {args.out / 'best.yaml'}, {args.out / 'report.md'}",
          file=sys.stderr)
    return 0
