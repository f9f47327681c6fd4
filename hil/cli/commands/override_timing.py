"""``semantic-lookout override-timing``: verify the override blend's timing and transients."""
from __future__ import annotations

import math
import sys
from pathlib import Path

from hil.cli import UsageError
from hil.examples import input_file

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
    p.add_argument("--scenario", type=input_file("scenario"), default=None, metavar="FILE",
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
    with _StaleInputs() as stale:
        report = _run_all(args, cfg, out)
    _print_table(report["requirements"])
    stale.explain()
    print(f"override-timing: {'all requirements pass' if report['all_pass'] else 'REQUIREMENTS FAIL'}; "
          f"wrote {out / 'timing.json'}, {', '.join(str(out / p) for p in report['plots'])}")
    return 0 if report["all_pass"] else 1


def _stages(n: int):
    """A bar over the stages of the run on stderr (a terminal only, as the closed loop's): ``next(name)``."""
    from tqdm import tqdm

    bar = tqdm(total=n, desc="override-timing", unit="stage", file=sys.stderr, disable=not sys.stderr.isatty(),
               leave=False, bar_format="{desc} ({n}/{total} stages done, {elapsed})")
    started = []

    def step(name: str) -> None:
        if started:
            bar.update(1)
        started.append(name)
        bar.set_description_str(f"override-timing: {name}")
        if bar.n == n:
            bar.close()
    return step


def _run_all(args, cfg, out) -> dict:
    from hil.studies import timing

    stage = _stages(5 if args.no_transients else 7)
    stage("joystick profiles through the blend")
    runs = timing.run_profiles(cfg, args.rate, seed=args.seed)
    report = timing.timing_report(runs, cfg, args.rate)
    stage("blend_profiles.png")
    timing.plot_profiles(runs, cfg, out / "blend_profiles.png")
    from hil.hmi import DockingOperator

    stage("shared-control heading loop: poles and margins")
    fs = cfg.full_scale()
    analyses = {
        "proportional steerer": timing.shared_heading_analysis(
            reaction_delay_s=args.reaction_delay, full_scale=fs),
        "proportional + yaw-rate damping": timing.shared_heading_analysis(
            reaction_delay_s=args.reaction_delay, full_scale=fs,
            human_rate_gain=DockingOperator.yaw_rate_gain * float(fs[2])),
    }
    stage("shared_loop_margins.png")
    timing.plot_linear(analyses, out / "shared_loop_margins.png")
    report["linear_analysis"] = analyses
    report["plots"] = ["blend_profiles.png", "shared_loop_margins.png"]
    if not args.no_transients:
        stage("closed-loop transients, transients_los.png, handback.png")
        tr = timing.transient_runs(cfg, args.rate, out, seed=args.seed)
        stage("hand-back requirements")
        report["transients"] = tr
        report["plots"] += tr.get("plots", [])
        report["handback"] = {key: {name: r["handback"] for name, r in runs.items()}
                              for key, runs in tr["runs"].items()}
        report["requirements"].update(timing.handback_requirements(tr))
        report["all_pass"] = all(bool(r["pass"]) for r in report["requirements"].values())
    stage("timing.json")
    timing.write_json_atomic(out / "timing.json", report)
    stage("done")
    return report


#: Unit of each requirement's value (the table's third column); "-" for a share or a yes/no.
UNITS = {"human_weight_first_active_sample": "-", "time_to_full_override_s": "s",
         "phase_out_starts_after_release_s": "s", "time_to_autonomy_after_release_s": "s",
         "loss_of_signal_reverts": "-", "largest_tau_d_step": "N, N.m", "first_touch_tau_d_step": "N, N.m",
         "alpha_rate_limit": "1/s", "handback_heading_excursion_deg": "deg",
         "handback_cross_track_overshoot_m": "m", "handback_settling_time_s": "s"}


def _fmt(v) -> str:
    if isinstance(v, bool):
        return "yes" if v else "no"
    if isinstance(v, (int, float)):
        return f"{v:.4g}"
    return str(v)


def _bound(r: dict) -> str:
    """The requirement's bound as the table shows it: ``3 +- 0.05``, ``<= 5``, ``yes``, ``~ 177.3``."""
    e = r.get("expected")
    if isinstance(e, bool):
        return _fmt(e)
    if isinstance(e, (int, float)):
        return f"{e:.4g} +- {r['tolerance']:.3g}" if "tolerance" in r else f"~ {e:.4g}"
    text = str(e)
    head = text.split(" (")[0].split(" after ")[0]
    return head.replace(" deg", "").replace(" m", "").replace(" s", "")


def _print_table(req: dict) -> None:
    """One row per requirement: name, measured value, bound, unit, PASS/FAIL (on stderr)."""
    rows = [("requirement", "measured", "bound", "unit", "result")]
    rows += [(name, _fmt(r["value"]), _bound(r), UNITS.get(name, ""), "PASS" if r["pass"] else "FAIL")
             for name, r in req.items()]
    widths = [max(len(row[i]) for row in rows) for i in range(5)]
    for i, row in enumerate(rows):
        print("  ".join(c.ljust(w) if j in (0, 3) else c.rjust(w) for j, (c, w) in enumerate(zip(row, widths)))
              .rstrip(), file=sys.stderr)
        if i == 0:
            print("  ".join("-" * w for w in widths), file=sys.stderr)
    print("(tau_d steps: the largest change of the blended wrench command in one control period; the hand-back "
          "rows hold in every closed-loop joystick profile; timing.json has the details)", file=sys.stderr)


class _StaleInputs:
    """Collect the gate's "joystick input stale/silent: counted as hands-off" warnings of the run.

    The loss-of-signal profiles stop the joystick on purpose, so those lines are expected; instead of a
    bare warning per episode, :meth:`explain` prints one line saying what they are.
    """

    def __enter__(self):
        import logging

        self.logger = logging.getLogger("hil.hmi")
        self.records = []
        outer = self

        class _Keep(logging.Handler):
            def emit(self, record):
                outer.records.append(record)

        self.handler = _Keep(level=logging.WARNING)
        self.propagate = self.logger.propagate
        self.logger.addHandler(self.handler)
        self.logger.propagate = False
        return self

    def __exit__(self, *exc):
        self.logger.removeHandler(self.handler)
        self.logger.propagate = self.propagate
        return False

    def explain(self) -> None:
        hands_off = [r for r in self.records if "counted as hands-off" in r.getMessage()]
        other = [r for r in self.records if r not in hands_off]
        if hands_off:
            times = ", ".join(r.getMessage().split(":")[0].replace("t=", "").replace(" s", "") for r in hands_off[:6])
            more = ", ..." if len(hands_off) > 6 else ""
            n = len(hands_off)
            print(f"note: {n} time{'s' if n != 1 else ''} (at t = {times}{more} s of their profiles) the joystick "
                  "went quiet on purpose (the loss-of-signal profiles stop sending; a sample older than the "
                  "joystick timeout is stale) and the blend counted it as hands-off, as required: see "
                  "loss_of_signal_reverts above", file=sys.stderr)
        for r in other:
            print(f"warning: {r.getMessage()}", file=sys.stderr)
