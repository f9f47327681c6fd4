"""``semantic-lookout select``: choose a fallback maneuver for one candidate set.

::

    semantic-lookout select CANDIDATES_DIR (--vlm-url URL --model NAME | --selector NAME)
        [--votes N] [--prompt conservative|neutral|proactive] [--prompt-version N] [--timeout S]
        [--request-option KEY=VALUE ...] --out DECISION.json

``CANDIDATES_DIR`` is what ``semantic-lookout candidates`` wrote
(``candidates.json`` and ``overlay.png``). A server that is down or slow,
a reply that does not conform, an empty candidate set or a missing overlay
all give a written decision 0 with its ``fallback_reason`` and exit 0; only
unusable arguments exit 2.
"""
from __future__ import annotations

import json
import sys
from pathlib import Path

from hil.cli import UsageError
from hil.cli.vlm_options import add_request_option, request_options

OVERLAY_NAMES = ("overlay.png", "overlay.jpg", "overlay.jpeg")


def register(subparsers) -> None:
    p = subparsers.add_parser(
        "select", help="choose a fallback maneuver (VLM or offline selector) for a candidate set",
        description=(
            "Choose a fallback maneuver 0..K for the candidates in CANDIDATES_DIR (written by "
            "'semantic-lookout candidates'), with a vision-language model (--vlm-url, --model) or a named "
            "offline selector (--selector), and write DECISION.json. Id 0 is station keeping; any model "
            "failure gives 0 with a fallback_reason. The API key is read from SEMANTIC_LOOKOUT_API_KEY or "
            "OPENAI_API_KEY."))
    p.add_argument("candidates_dir", metavar="CANDIDATES_DIR", help="folder with candidates.json and overlay.png")
    p.add_argument("--vlm-url", metavar="URL", help="OpenAI-compatible base URL, e.g. http://127.0.0.1:8000/v1")
    p.add_argument("--model", metavar="NAME", help="model name (with --vlm-url)")
    p.add_argument("--selector", metavar="NAME",
                   help="offline selector: keep-station, keep-course, keep-starboard, forward, clearance, oracle")
    p.add_argument("--votes", type=int, default=1, metavar="N", help="calls per decision (FB-N); default 1")
    p.add_argument("--prompt", choices=["conservative", "neutral", "proactive"], default="conservative",
                   help="prompt variant (default conservative)")
    p.add_argument("--prompt-version", type=int, default=None, metavar="N",
                   help="prompt file version (default: the newest)")
    p.add_argument("--timeout", type=float, default=30.0, metavar="S", help="hard deadline per call [s]; default 30")
    p.add_argument("--seed", type=int, default=0, help="seed of the first call (call i gets seed + i)")
    p.add_argument("--structured-output", choices=["auto", "on", "off"], default="auto",
                   help="ask for JSON-schema output: auto (fall back to plain JSON if rejected), on, off")
    add_request_option(p)
    p.add_argument("--hazard-body-m", action="append", metavar="X,Y", default=[],
                   help="oracle only: a ground-truth hazard point in {b} at the alert pose [m]; repeatable")
    p.add_argument("--scene-json", metavar="FILE",
                   help="oracle only: a scene.json with ground-truth hazards (needs --pose unless it holds one)")
    p.add_argument("--pose", metavar="N,E,HEADING_DEG",
                   help="oracle only: vessel pose at the alert for --scene-json [m, m, deg]")
    p.add_argument("--out", required=True, metavar="DECISION.json", help="where to write the decision")
    p.set_defaults(func=run)


def _pair(text: str, flag: str, n: int = 2) -> list:
    try:
        values = [float(v) for v in str(text).split(",")]
    except ValueError:
        raise UsageError(f"{flag}: expected {n} comma-separated numbers, got {text!r}") from None
    if len(values) != n:
        raise UsageError(f"{flag}: expected {n} comma-separated numbers, got {text!r}")
    from vessel_model.limits import check_point, check_pose

    if n == 2:
        check_point(values[0], values[1], flag)
    else:
        check_pose(values[0], values[1], values[2], flag)
    return values


def _oracle_hazards(args) -> list:
    if args.pose and not args.scene_json:
        raise UsageError("--pose is for --scene-json (hazard world positions moved into {b} at that pose)")
    hazards = [_pair(h, "--hazard-body-m") for h in args.hazard_body_m]
    if args.scene_json:
        from lookout.selector.scene_hazards import hazards_from_scene

        pose = None
        if args.pose:
            n, e, hdg = _pair(args.pose, "--pose", 3)
            import math

            pose = [n, e, math.radians(hdg)]
        hazards += hazards_from_scene(args.scene_json, pose).tolist()
    if not hazards:
        raise UsageError("--selector oracle needs ground-truth hazards: --hazard-body-m X,Y or --scene-json FILE")
    return hazards


def _build_selector(args):
    from lookout.selector import get_selector
    from vessel_model.limits import MAX_VOTES, check_deadline

    if args.seed < 0:
        raise UsageError(f"--seed: expected an integer >= 0, got {args.seed}")
    if not 1 <= args.votes <= MAX_VOTES:
        raise UsageError(f"--votes: expected an integer 1..{MAX_VOTES}, got {args.votes}")
    check_deadline(args.timeout, "--timeout")
    if args.selector and (args.vlm_url or args.model):
        raise UsageError("give either --selector NAME or --vlm-url URL --model NAME, not both")
    options = request_options(args)
    if args.selector:
        name = args.selector
        if options or args.prompt_version is not None:
            raise UsageError("--request-option and --prompt-version are for a model (--vlm-url, --model); "
                             f"offline selector {name} sends no request")
        if name == "vlm" or name.startswith("vlm:"):
            raise UsageError("for a model use --vlm-url URL --model NAME")
        kw = {}
        if name == "oracle":
            kw["hazards_body_m"] = _oracle_hazards(args)
        elif args.hazard_body_m or args.scene_json or args.pose:
            raise UsageError("--hazard-body-m, --scene-json and --pose are for --selector oracle only")
        if args.votes != 1:
            print(f"semantic-lookout select: note: --votes ignored by offline selector {name}", file=sys.stderr)
        try:
            return get_selector(name, **kw)
        except (ValueError, TypeError) as exc:
            raise UsageError(f"--selector: {exc}") from None
    if not args.vlm_url or not args.model:
        raise UsageError("give --vlm-url URL and --model NAME (or --selector NAME)")
    if args.hazard_body_m or args.scene_json or args.pose:
        raise UsageError("--hazard-body-m, --scene-json and --pose are for --selector oracle only")
    try:
        return get_selector("vlm", base_url=args.vlm_url, model=args.model, votes=args.votes, prompt=args.prompt,
                            prompt_version=args.prompt_version, timeout_s=args.timeout, seed=args.seed,
                            structured_output=args.structured_output, request_options=options)
    except (ValueError, TypeError) as exc:
        raise UsageError(str(exc)) from None


def run(args) -> int:
    from lookout.candidate_set import CandidateSet
    from vessel_model.files import check_output_file

    check_output_file(args.out)
    folder = Path(args.candidates_dir)
    if not folder.is_dir():
        raise UsageError(f"{folder}: not a folder (expected what 'semantic-lookout candidates' wrote)")
    selector = _build_selector(args)
    candidates = CandidateSet.from_json(folder / "candidates.json")
    overlay = next((folder / n for n in OVERLAY_NAMES if (folder / n).is_file()), folder / OVERLAY_NAMES[0])
    decision = selector.select(candidates, overlay)
    decision.to_json(args.out)
    reason = decision.fallback_reason.value if decision.fallback_reason else None
    print(json.dumps({"choice_id": decision.choice_id, "selector": decision.selector, "votes": list(decision.votes),
                      "fallback_reason": reason, "request_options": decision.request_options, "out": str(args.out)}))
    if reason is not None and decision.calls and decision.calls[0].error:
        print(f"semantic-lookout select: station keeping ({reason}): {decision.calls[0].error}", file=sys.stderr)
    return 0
