"""``semantic-lookout evaluate``: the paper's offline experiments over a scene dataset."""
from __future__ import annotations

import sys

from hil.cli import UsageError
from hil.cli.vlm_options import add_request_option, request_options

DESCRIPTION = """\
Evaluate fallback selectors on a dataset (one folder per scene: image.png,
camera.yaml, ratings.json, meta.json, optional candidates.json/overlay.png;
see docs/evaluation.md). Writes alignment.csv (Accept@1 / Best@1 with 95 %
Wilson intervals per method and category), risk_relief.csv, latency.csv,
awareness.csv (with a judge), consensus.json, skipped.json, plots and
report.md to --out. Models decide by FB-n majority (--votes). Every model
call is cached by request hash in OUT/cache/responses.jsonl (or --cache):
a rerun makes no call and an interrupted run continues where it stopped.
Scenes with bad input are skipped with a reason; a dataset without any
usable scene exits with status 2.
"""


def register(subparsers) -> None:
    p = subparsers.add_parser("evaluate", help="evaluate selectors against human consensus, a judge and hazard geometry",
                              description=DESCRIPTION)
    p.add_argument("dataset", metavar="DATASET", help="dataset folder (one sub-folder per scene)")
    p.add_argument("--methods", required=True,
                   help="comma-separated: keep-station,keep-course,keep-starboard,forward,clearance[,oracle]"
                        "[,vlm:MODEL...]; a model takes parameters after '@': vlm:MODEL@prompt=neutral,k=8 "
                        "(keys prompt, version, k, votes; '|' lists alternatives, one method each: "
                        "vlm:MODEL@prompt=conservative|neutral|proactive is a prompt-sensitivity study, "
                        "vlm:MODEL@k=3|5|8|15 a K ablation; quote the list in a shell)")
    p.add_argument("--vlm-url", help="OpenAI-compatible base URL for the vlm:MODEL methods (e.g. http://host:8000/v1)")
    p.add_argument("--judge-url", help="OpenAI-compatible base URL of the awareness judge")
    p.add_argument("--judge-model", help="judge model name")
    p.add_argument("--votes", type=int, default=3, help="n of FB-n for the models (default 3)")
    p.add_argument("--prompt", default="conservative", choices=["conservative", "neutral", "proactive"],
                   help="selector prompt variant of the models without prompt= (default conservative)")
    add_request_option(p)
    p.add_argument("--timeout", type=float, default=60.0, help="hard deadline per model call [s] (default 60)")
    p.add_argument("--judge-timeout", type=float, default=60.0, help="hard deadline per judge call [s] (default 60)")
    p.add_argument("--concurrency", type=int, default=4,
                   help="calls in flight per endpoint (default 4)")
    p.add_argument("--seed", type=int, default=0, help="seed of the first call of each decision (default 0)")
    p.add_argument("--structured-output", default="auto", choices=["auto", "on", "off"],
                   help="ask for JSON-schema output (auto: fall back when the server rejects it)")
    p.add_argument("--risk-categories", help="comma-separated categories for risk relief (default: every scene "
                                             "with hazard_body_m), e.g. fire as in the paper")
    p.add_argument("--cache", help="response cache file (default OUT/cache/responses.jsonl)")
    p.add_argument("--no-generate", action="store_true",
                   help="skip scenes without candidates.json instead of generating and freezing one")
    p.add_argument("--no-plots", action="store_true", help="do not write the PNG figures")
    p.add_argument("--closed-loop", action="store_true",
                   help="also run every method's choice through the full closed loop (plant, navigation, LOS/DP, "
                        "allocation) from each hazard scene's camera pose and write risk_relief_closed_loop.csv "
                        "and its plot (closed loop against the paper's kinematic relief)")
    p.add_argument("--initial-speed-kn", type=float, default=2.0, metavar="U0",
                   help="with --closed-loop: speed when the alert is raised [kn] (default 2, the nominal speed)")
    p.add_argument("--decision-latency", type=float, default=None, metavar="S",
                   help="with --closed-loop: decision latency in simulated time [s] (default: the supervisor's, 8)")
    p.add_argument("--out", required=True, help="output folder")
    p.set_defaults(func=run)


def run(args) -> int:
    from lookout.evaluation import EvalConfig, evaluate, parse_methods
    from lookout.evaluation.dataset import Category
    from lookout.selector.client import check_base_url
    from vessel_model.files import begin_output_dir, check_output_dir, check_output_file
    from vessel_model.limits import MAX_VOTES, check_deadline

    check_output_dir(args.out)
    for flag, url in (("--vlm-url", args.vlm_url), ("--judge-url", args.judge_url)):
        if url is not None:
            try:
                check_base_url(url)
            except ValueError as exc:
                raise UsageError(f"{flag}: {exc}") from None
    if args.seed < 0:
        raise UsageError(f"--seed: expected an integer >= 0, got {args.seed}")
    if not 1 <= args.votes <= MAX_VOTES:
        raise UsageError(f"--votes: expected an integer 1..{MAX_VOTES}, got {args.votes}")
    check_deadline(args.timeout, "--timeout")
    check_deadline(args.judge_timeout, "--judge-timeout")
    if not 1 <= args.concurrency <= 64:
        raise UsageError(f"--concurrency: expected an integer 1..64, got {args.concurrency}")
    if args.cache:
        check_output_file(args.cache, "--cache")
    try:
        methods = parse_methods(args.methods)
        options = request_options(args)
        risk_cats = None
        if args.risk_categories:
            risk_cats = tuple(c.strip() for c in args.risk_categories.split(",") if c.strip())
            valid = {c.value for c in Category}
            bad = [c for c in risk_cats if c not in valid]
            if bad:
                raise ValueError(f"--risk-categories: unknown {bad}; expected some of {sorted(valid)}")
        cfg = EvalConfig(methods=methods, vlm_url=args.vlm_url, judge_url=args.judge_url,
                         judge_model=args.judge_model, votes=args.votes, prompt=args.prompt,
                         timeout_s=args.timeout, judge_timeout_s=args.judge_timeout,
                         concurrency=args.concurrency, seed=args.seed, structured_output=args.structured_output,
                         risk_categories=risk_cats, request_options=options)
        if args.closed_loop:
            _check_closed_loop_args(args)
    except (ValueError, TypeError) as exc:
        raise UsageError(str(exc)) from None
    from pathlib import Path

    if not Path(args.dataset).is_dir():
        raise UsageError(f"{args.dataset}: not a folder (expected a dataset: one sub-folder per scene)")
    begin_output_dir(args.out, command="evaluate")
    res = evaluate(args.dataset, cfg, args.out, cache_path=args.cache, progress=True,
                   generate_missing=not args.no_generate, plots=not args.no_plots)
    o = res.outcome
    print(f"evaluated {len(res.scenes)} scenes ({len(res.skipped)} skipped) with {len(methods)} methods; "
          f"model calls made: {o.calls_made}, from cache: {o.cache_hits}; report: {res.files['report.md']}",
          file=sys.stderr)
    if args.closed_loop:
        from hil.fallback.closed_loop_eval import write_closed_loop
        files = write_closed_loop(res, args.out, initial_speed_kn=args.initial_speed_kn,
                                  latency_s=_closed_loop_latency(args), categories=risk_cats,
                                  plots=not args.no_plots, progress=True)
        print(f"closed-loop relief: {files['risk_relief_closed_loop.csv']}", file=sys.stderr)
    return 0


def _closed_loop_latency(args) -> float:
    from hil.supervisor import SupervisorConfig
    return float(SupervisorConfig().latency_s if args.decision_latency is None else args.decision_latency)


def _check_closed_loop_args(args) -> None:
    import math
    u0 = args.initial_speed_kn
    if not (u0 > 0.0 and math.isfinite(u0)):
        raise ValueError(f"--initial-speed-kn: expected a positive speed [kn], got {u0!r}")
    lat = _closed_loop_latency(args)
    if not (lat >= 0.0 and math.isfinite(lat)):
        raise ValueError(f"--decision-latency: expected a number >= 0 [s], got {lat!r}")
