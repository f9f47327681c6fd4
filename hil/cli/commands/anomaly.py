"""``semantic-lookout anomaly``: calibrate the fast anomaly monitor and score captions.

::

    semantic-lookout anomaly calibrate CAPTIONS.txt --out CACHE.npz [--alpha 0.95] [--embedder minilm]
                                       [--plot PNG [--anomalous FILE]]
    semantic-lookout anomaly score CACHE.npz (--caption TEXT | --captions FILE |
                                              --image IMG --vlm-url URL --model NAME)

``score`` prints one JSON line per caption:
``{"caption": ..., "score": s, "threshold": t, "anomalous": bool}``; the
embedding model loads once. With ``--image`` the caption comes from the VLM;
if the VLM gives none, the line has ``"caption": null``, ``"anomalous":
null`` and an ``"error"``, and the exit status is 1.
"""
from __future__ import annotations

import json
import sys

from hil.cli import UsageError
from hil.cli.vlm_options import add_request_option, request_options


def register(subparsers) -> None:
    p = subparsers.add_parser(
        "anomaly", help="fast anomaly monitor: calibrate a nominal caption cache, score captions",
        description=("The fast anomaly monitor: a one-sentence caption is embedded (all-MiniLM-L6-v2) and "
                     "scored as 1 - max cosine similarity to a nominal cache; it is anomalous above the "
                     "leave-one-out alpha-quantile threshold of the cache."))
    sub = p.add_subparsers(dest="anomaly_command", metavar="ACTION")

    c = sub.add_parser("calibrate", help="embed nominal captions and set the threshold",
                       description="Embed CAPTIONS.txt (one caption a line) and write the cache with its "
                                   "leave-one-out alpha-quantile threshold.")
    c.add_argument("captions", metavar="CAPTIONS.txt")
    c.add_argument("--out", required=True, metavar="CACHE.npz")
    c.add_argument("--alpha", type=float, default=0.95, help="quantile level of the threshold (default 0.95)")
    c.add_argument("--embedder", choices=["minilm", "hashing"], default="minilm",
                   help="text embedder (default minilm; hashing is a model-free test embedder)")
    c.add_argument("--plot", metavar="PNG", help="also draw the score histogram with the threshold")
    c.add_argument("--anomalous", metavar="FILE",
                   help="with --plot: anomalous captions (one a line) scored against the new cache and drawn too")
    c.set_defaults(func=run_calibrate)

    s = sub.add_parser("score", help="score captions against a cache (one JSON line each)",
                       description="Score one caption, a file of captions (one a line), or an image captioned "
                                   "by a VLM, against CACHE.npz.")
    s.add_argument("cache", metavar="CACHE.npz")
    g = s.add_mutually_exclusive_group()
    g.add_argument("--caption", metavar="TEXT")
    g.add_argument("--captions", metavar="FILE")
    g.add_argument("--image", metavar="IMG")
    s.add_argument("--vlm-url", metavar="URL", help="with --image: OpenAI-compatible base URL")
    s.add_argument("--model", metavar="NAME", help="with --image: model name")
    s.add_argument("--timeout", type=float, default=30.0, metavar="S", help="caption deadline [s] (default 30)")
    add_request_option(s)
    s.set_defaults(func=run_score)

    p.set_defaults(func=lambda args: (p.print_help(), 2)[1])


def run_calibrate(args) -> int:
    from lookout.anomaly import calibrate, get_embedder, read_captions
    from lookout.anomaly.embedder import EmbedderUnavailable
    from vessel_model.files import check_output_file

    if not 0.0 < args.alpha <= 1.0:
        raise UsageError(f"--alpha: expected 0 < alpha <= 1, got {args.alpha}")
    check_output_file(args.out, "--out", suffixes=(".npz",))
    if args.plot:
        check_output_file(args.plot, "--plot", suffixes=(".png",))
    captions = read_captions(args.captions)
    if len(captions) < 2:
        raise UsageError(f"{args.captions}: calibration needs at least 2 captions")
    try:
        embedder = get_embedder(args.embedder)
    except EmbedderUnavailable as exc:
        raise UsageError(str(exc)) from None
    if args.anomalous and not args.plot:
        raise UsageError("--anomalous is for --plot")
    anomalous = read_captions(args.anomalous) if args.anomalous else None
    cache = calibrate(captions, embedder, alpha=args.alpha)
    cache.save(args.out)
    summary = {"out": str(args.out), "captions": len(captions), "alpha": cache.alpha,
               "threshold": round(cache.threshold, 6), "embedder": cache.embedder_id}
    if args.plot:
        from lookout.anomaly import AnomalyMonitor
        from lookout.anomaly.plots import score_histogram

        scores = None
        if anomalous:
            scores = [r.score for r in AnomalyMonitor(cache, embedder).score_many(anomalous)]
            summary["anomalous_above_threshold"] = round(sum(s > cache.threshold for s in scores) / len(scores), 4)
        score_histogram(args.plot, cache.loo_scores, cache.threshold, scores, alpha=cache.alpha)
        summary["plot"] = str(args.plot)
    print(json.dumps(summary))
    return 0


def run_score(args) -> int:
    from lookout.anomaly import AnomalyMonitor, NominalCache, read_captions
    from lookout.anomaly.embedder import EmbedderUnavailable

    if not (args.caption is not None or args.captions or args.image):
        raise UsageError("give --caption TEXT, --captions FILE or --image IMG (with --vlm-url and --model)")
    if args.image and not (args.vlm_url and args.model):
        raise UsageError("--image needs --vlm-url URL and --model NAME")
    if (args.vlm_url or args.model) and not args.image:
        raise UsageError("--vlm-url and --model are for --image only")
    from vessel_model.limits import check_deadline

    check_deadline(args.timeout, "--timeout")
    if args.vlm_url:
        from lookout.selector.client import check_base_url
        try:
            check_base_url(args.vlm_url)
        except ValueError as exc:
            raise UsageError(f"--vlm-url: {exc}") from None
    options = request_options(args)
    if options and not args.image:
        raise UsageError("--request-option is for --image (the caption call to --vlm-url)")
    cache = NominalCache.load(args.cache)
    try:
        monitor = AnomalyMonitor(cache)
    except (EmbedderUnavailable, ValueError) as exc:
        raise UsageError(f"{args.cache}: {exc}") from None
    if args.image:
        from pathlib import Path

        from lookout.anomaly import Captioner

        if not Path(args.image).is_file():
            raise UsageError(f"{args.image}: image not found")
        try:
            captioner = Captioner(args.vlm_url, args.model, timeout_s=args.timeout, request_options=options)
        except ValueError as exc:
            raise UsageError(str(exc)) from None
        cap = captioner.caption(args.image)
        if cap.text is None:
            print(json.dumps({"caption": None, "score": None, "threshold": round(monitor.threshold, 6),
                              "anomalous": None, "error": cap.error, "request_options": options}))
            return 1
        captions = [cap.text]
    elif args.captions:
        captions = read_captions(args.captions)
    else:
        if not args.caption.strip():
            raise UsageError("--caption: empty caption")
        captions = [args.caption]
    for result in monitor.score_many(captions):
        row = result.to_dict()
        if args.image:
            row["request_options"] = options
        sys.stdout.write(json.dumps(row) + "\n")
    return 0
