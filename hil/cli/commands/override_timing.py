"""``semantic-lookout override-timing``: verify the override blend's timing and transients."""
from __future__ import annotations

import math
import sys
from pathlib import Path

from hil.cli import UsageError

HELP = "verify the override blend timing (phase-in, hold, phase-out, loss of signal) and its transients"


def register(subparsers) -> None:
    p = subparsers.add_parser(
        "override-timing", help=HELP,
        description=(
            "Drive the override blend with joystick profiles (single touch, hold, release, re-touch during "
            "phase-out, flicker at the threshold, loss of signal), measure its timing against the schedule "
            "(50 % at once, 100 % after T, phase-out T after release, autonomy 2T after release), run the "
            "vessel under LOS at 1 kn and at 2 kn while the blend switches (one closed-loop run per joystick "
            "profile and speed) and "
            "measure the transient after the hand-back (heading excursion <= 5 deg, cross-track overshoot "
            "<= 0.3 m, settling into |e| < 0.1 m within 30 s), and analyse the shared-control heading loop "
            "for alpha in [0, 1] with python-control. Writes timing.json and PNG plots to --out; exit 1 if "
            "a requirement fails."))
    p.add_argument("--transition-time", type=float, default=None, metavar="T",
                   help="transition time T [s], 0.1..60 (default: the blend default, 3 s)")
    p.add_argument("--rate", type=float, default=20.0, metavar="HZ", help="control rate [Hz], 1..200 (default 20)")
    p.add_argument("--threshold", type=float, default=None,
                   help="joystick threshold tau_h_min as a stick deflection in (0, 1) (default 0.05)")
    p.add_argument("--timeout", type=float, default=None, metavar="S",
                   help="joystick timeout [s], 0.01..5, after which a silent input is hands-off (default 0.5)")
    p.add_argument("--reaction-delay", type=float, default=0.4, metavar="S",
                   help="operator reaction delay in the linear analysis [s], 0..5 (default 0.4)")
    p.add_argument("--no-transients", action="store_true",
                   help="skip the closed-loop LOS transient runs and the hand-back figures "
                        "(blend and linear analysis only)")
    p.add_argument("--seed", type=int, default=0, help="seed of the flicker profiles (default 0)")
    p.add_argument("--scenario", type=Path, default=None, metavar="FILE",
                   help="rerun one case of an override-timing campaign alone: its cases/<id>/scenario.yaml "
                        "(rate_hz, seed, blend, operator); writes the case's summary.json (the same as the "
                        "campaign's, bit for bit) and timing.json; the tuning options above do not apply")
    p.add_argument("--out", required=True, type=Path, help="output directory")
    p.set_defaults(func=run)


def _config(args):
    from hil.hmi import BlendConfig

    kw = {}
    if args.transition_time is not None:
        kw["transition_time_s"] = args.transition_time
    if args.threshold is not None:
        kw["threshold"] = args.threshold
    if args.timeout is not None:
        kw["joystick_timeout_s"] = args.timeout
    try:
        return BlendConfig(**kw)
    except ValueError as exc:
        raise UsageError(str(exc)) from None


_TUNING = (("transition_time", "--transition-time", None), ("threshold", "--threshold", None),
           ("timeout", "--timeout", None), ("reaction_delay", "--reaction-delay", 0.4), ("seed", "--seed", 0),
           ("rate", "--rate", 20.0), ("no_transients", "--no-transients", False))


def _run_case(args) -> int:
    """``--scenario FILE``: the campaign runner's checks of one case, with its summary.json."""
    from hil.studies.campaign.runners import timing_case
    from hil.studies.timing import write_json_atomic
    from vessel_model.config import load_yaml
    from vessel_model.files import begin_output_dir

    given = [flag for attr, flag, default in _TUNING if getattr(args, attr) != default]
    if given:
        raise UsageError(f"--scenario takes the case's settings from {args.scenario}; drop {', '.join(given)}")
    data = load_yaml(args.scenario)
    timing_case(data, args.scenario)            # bad input: one error naming the file and key, nothing written
    out = begin_output_dir(args.out, command="override-timing")
    summary = timing_case(data, args.scenario, out)
    write_json_atomic(out / "summary.json", summary)
    print(f"override-timing: {'all requirements pass' if summary['all_pass'] else 'REQUIREMENTS FAIL'}; "
          f"wrote {out / 'summary.json'}, {out / 'timing.json'}")
    return 0 if summary["all_pass"] else 1


def run(args) -> int:
    from hil.studies import timing
    from vessel_model import limits
    from vessel_model.files import begin_output_dir, check_output_dir

    check_output_dir(args.out)
    if args.scenario is not None:
        return _run_case(args)
    limits.check_range(args.rate, "--rate", *limits.RATE_RANGE_HZ, unit="Hz")
    if args.transition_time is not None:
        limits.check_range(args.transition_time, "--transition-time", *limits.TRANSITION_TIME_RANGE_S, unit="s")
    if args.timeout is not None:
        limits.check_range(args.timeout, "--timeout", *limits.JOYSTICK_TIMEOUT_RANGE_S, unit="s")
    limits.check_range(args.reaction_delay, "--reaction-delay", *limits.REACTION_DELAY_RANGE_S, unit="s")
    if args.seed < 0:
        raise UsageError(f"--seed: expected an integer >= 0, got {args.seed}")
    cfg = _config(args)
    if args.rate * cfg.transition_time_s < 2.0:
        raise UsageError(f"--rate {args.rate:g} Hz is too slow for T = {cfg.transition_time_s:g} s: "
                         "expected at least two control periods per transition")
    if not (math.isfinite(args.reaction_delay) and args.reaction_delay >= 0):
        raise UsageError(f"--reaction-delay: expected a number >= 0 [s], got {args.reaction_delay}")
    out = begin_output_dir(args.out, command="override-timing")
    runs = timing.run_profiles(cfg, args.rate, seed=args.seed)
    report = timing.timing_report(runs, cfg, args.rate)
    timing.plot_profiles(runs, cfg, out / "blend_profiles.png")
    from hil.hmi import DockingOperator

    fs = cfg.full_scale()
    analyses = {
        "proportional steerer": timing.shared_heading_analysis(
            reaction_delay_s=args.reaction_delay, full_scale=fs),
        "proportional + yaw-rate damping": timing.shared_heading_analysis(
            reaction_delay_s=args.reaction_delay, full_scale=fs,
            human_rate_gain=DockingOperator.yaw_rate_gain * float(fs[2])),
    }
    timing.plot_linear(analyses, out / "shared_loop_margins.png")
    report["linear_analysis"] = analyses
    report["plots"] = ["blend_profiles.png", "shared_loop_margins.png"]
    if not args.no_transients:
        tr = timing.transient_runs(cfg, args.rate, out, seed=args.seed)
        report["transients"] = tr
        report["plots"] += tr.get("plots", [])
        report["handback"] = {key: {name: r["handback"] for name, r in runs.items()}
                              for key, runs in tr["runs"].items()}
        report["requirements"].update(timing.handback_requirements(tr))
        report["all_pass"] = all(bool(r["pass"]) for r in report["requirements"].values())
    timing.write_json_atomic(out / "timing.json", report)
    req = report["requirements"]
    width = max(len(k) for k in req)
    for name, r in req.items():
        print(f"{name:<{width}}  {'PASS' if r['pass'] else 'FAIL'}  {r['value']}", file=sys.stderr)
    print(f"override-timing: {'all requirements pass' if report['all_pass'] else 'REQUIREMENTS FAIL'}; "
          f"wrote {out / 'timing.json'}")
    return 0 if report["all_pass"] else 1
