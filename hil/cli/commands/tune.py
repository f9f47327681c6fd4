"""``semantic-lookout tune dp``: linear analysis of the DP loop (margins, bandwidth, steps).

::

    semantic-lookout tune dp [--bandwidth RAD_S] [--damping ZETA] --out DIR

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
import sys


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
