"""``semantic-lookout roc``: the live ROC page (watch and take over the running vessel from a browser).

``semantic-lookout roc SCENARIO [--host 127.0.0.1] [--port 8765] [--speed 1.0]
[--selector NAME | --vlm-url URL --model NAME] [--record DIR]`` serves the
live page of the demo scenario; ``semantic-lookout roc --replay RUN_DIR``
serves a recorded run. The parts are in :mod:`hil.views.roc_live`; this
module holds the options, their checks and the wiring. Every unusable input
is one line naming the option and exit status 2 (:class:`UsageError`, or the
:class:`vessel_model.ConfigError` of a file or socket): a busy port, an
unknown scenario, ``--speed`` outside (0, 20], a replay folder without
``log.csv``, a non-loopback ``--host`` without ``--token``.
"""
from __future__ import annotations

import dataclasses
import math
import sys
from pathlib import Path

from hil.cli import UsageError
from hil.cli.commands.demo import offline_selector, with_decision_latency
from hil.views.roc_live.protocol import MAX_SPEED

__all__ = ["HELP", "DESCRIPTION", "register", "add_arguments", "run", "check_args", "MAX_FPS"]

HELP = "live ROC page: watch the running vessel, raise an alert and take over from a browser (or replay a run)"
DESCRIPTION = (
    "Run the demo's HMI closed loop paced to wall time (x --speed; pause and single step from the page) and serve "
    "the remote operations centre page at http://HOST:PORT/: the live camera with the numbered candidates, the "
    "map (voyage plan, candidates, chosen path, track, hazards), the mode and authority banner, the selector's "
    "rationale and its latency counting down, the alarm list, an alert button and take-over by keyboard "
    "(arrows/WASD surge and sway, Q/E yaw), pointer, touch or gamepad once the viewer holds the helm. The "
    "scenario's scripted operator is off unless --scripted-operator. --replay RUN_DIR plays a recorded run (roc "
    "--record) or a demo output folder with a time slider. Loopback only unless --token is given.")
#: Most camera frames per second a server renders.
MAX_FPS = 30.0
DEFAULT_SCENARIO = "demo_harbour"


def register(subparsers) -> None:
    p = subparsers.add_parser("roc", help=HELP, description=DESCRIPTION)
    add_arguments(p)
    p.set_defaults(func=run)


def add_arguments(p) -> None:
    """The options of ``roc`` on the argparse parser ``p``."""
    p.add_argument("scenario", nargs="?", default=None, metavar="SCENARIO",
                   help=f"demo scenario file, or the name of a shipped one (default {DEFAULT_SCENARIO})")
    p.add_argument("--host", default="127.0.0.1",
                   help="address to listen on (default 127.0.0.1; a non-loopback address needs --token)")
    p.add_argument("--port", type=int, default=8765, help="port (default 8765; 0 = any free port, printed)")
    p.add_argument("--token", default=None,
                   help="shared secret every viewer must present (?token=... in the page's address); required "
                        "for a non-loopback --host")
    p.add_argument("--speed", type=float, default=1.0,
                   help=f"simulated seconds per wall second, in (0, {MAX_SPEED:g}] (default 1)")
    p.add_argument("--fps", type=float, default=8.0, help=f"camera frames per second, 1..{MAX_FPS:g} (default 8)")
    p.add_argument("--selector", default=None, metavar="NAME",
                   help="offline selector: oracle (the scenario's default), keep-station, keep-course, "
                        "keep-starboard, forward, clearance")
    p.add_argument("--vlm-url", default=None, metavar="URL",
                   help="OpenAI-compatible chat-completions base URL; selects the VLM selector")
    p.add_argument("--model", default=None, help="model name for --vlm-url")
    p.add_argument("--votes", type=int, default=1, help="FB-n votes of the VLM selector (default 1)")
    p.add_argument("--decision-latency", dest="latency", default=None, metavar="S|measured",
                   help="decision latency in simulated time [s], or 'measured' (default: the scenario's; "
                        "'measured' with --vlm-url)")
    p.add_argument("--scripted-operator", action="store_true",
                   help="keep the scenario's scripted operator (it commands while nobody at the page does)")
    p.add_argument("--no-scripted-alert", action="store_true",
                   help="no alert from the scenario: only the page's alert button raises one")
    p.add_argument("--duration", type=float, default=None, metavar="S",
                   help="run length [s] instead of the scenario's duration_s")
    p.add_argument("--record", type=Path, default=None, metavar="DIR",
                   help="write what demo writes plus every operator input and every frame sent into DIR")
    p.add_argument("--replay", type=Path, default=None, metavar="RUN_DIR",
                   help="play a recorded run (roc --record) or a demo output folder with a time slider")
    p.add_argument("--exit-at-end", action="store_true",
                   help="stop the server once the run has ended and its outputs are written")


def _scenario_path(value):
    from hil.examples import resolve

    try:
        return resolve(value or DEFAULT_SCENARIO, "scenario")
    except ValueError as exc:  # UnknownExample
        raise UsageError(f"SCENARIO: {exc}") from None


def check_args(args) -> None:
    """The checks that need no file (UsageError naming the option)."""
    from hil.views.roc_live.server import is_loopback

    sp = args.speed
    if not (math.isfinite(sp) and 0.0 < sp <= MAX_SPEED):
        raise UsageError(f"--speed: expected a factor in (0, {MAX_SPEED:g}] (simulated seconds per wall "
                                           f"second), got {sp:g}")
    if not (math.isfinite(args.fps) and 1.0 <= args.fps <= MAX_FPS):
        raise UsageError(f"--fps: expected 1..{MAX_FPS:g} frames per second, got {args.fps:g}")
    if args.token is not None and (len(args.token) < 8 or not args.token.isprintable() or " " in args.token):
        raise UsageError("--token: expected at least 8 printable characters without spaces")
    if not is_loopback(args.host) and args.token is None:
        raise UsageError(f"--host: {args.host} is not a loopback address: serving it needs --token "
                                          "(every viewer must then present it)")
    if args.replay is not None:
        for opt, given in (("SCENARIO", args.scenario), ("--record", args.record), ("--selector", args.selector),
                           ("--vlm-url", args.vlm_url)):
            if given is not None:
                raise UsageError(f"--replay: plays a recorded run: {opt} does not apply")
    if args.duration is not None and not (math.isfinite(args.duration) and args.duration > 0):
        raise UsageError(f"--duration: expected a positive number of seconds, got {args.duration:g}")
    if args.model and not args.vlm_url:
        raise UsageError("--model: needs --vlm-url")
    if args.vlm_url and not args.model:
        raise UsageError("--vlm-url: needs --model")
    if args.vlm_url and args.selector:
        raise UsageError("--selector: an offline selector or --vlm-url, not both")


def _setup(args):
    """The demo setup with the command's selector, latency and duration."""
    from hil.loop import SelectorConfig, check_decision_in_run, load_demo

    path = _scenario_path(args.scenario)
    setup = load_demo(path)
    sel = setup.selector
    if args.vlm_url:
        try:
            sel = SelectorConfig(name="vlm", vlm_url=args.vlm_url, model=args.model, votes=args.votes,
                                    timeout_s=sel.timeout_s, request_options=dict(sel.request_options))
        except ValueError as exc:
            raise UsageError(f"--vlm-url: {exc}") from None
    elif args.selector:
        sel = offline_selector(args.selector, sel)
    sup = with_decision_latency(setup.supervisor, args.latency, bool(args.vlm_url))
    scenario = setup.scenario
    if args.duration is not None:
        scenario = dataclasses.replace(scenario, duration_s=float(args.duration))
    setup = dataclasses.replace(setup, selector=sel, supervisor=sup, scenario=scenario)
    if not args.no_scripted_alert:
        check_decision_in_run(setup)
    return setup


def run(args) -> int:
    """Serve the page until Ctrl-C (or the end of the run with ``--exit-at-end``); returns the exit status."""
    check_args(args)                          # before the stack is imported: a bad option fails at once
    import logging

    from hil.views.roc_live.camera import CameraStreamer
    from hil.views.roc_live.hub import Hub
    from hil.views.roc_live.recorder import Recorder
    from hil.views.roc_live.replay import ReplaySource
    from hil.views.roc_live.server import bind, build_app, serve
    from hil.views.roc_live.session import LiveSession
    from vessel_model.files import check_output_dir

    logging.basicConfig(level=logging.WARNING, format="roc: %(message)s")
    if args.replay is not None:
        source = ReplaySource(args.replay)
        sock = bind(args.host, args.port)
        hub = Hub(source, token=args.token)
        app = build_app(hub, source, token=args.token)
        _announce(sock, args, f"replay of {source.dir} ({len(source.frames)} frames, "
                              f"{float(source.t[-1]):.1f} s)")
        serve(app, sock)
        return 0

    setup = _setup(args)
    if args.record is not None:
        check_output_dir(args.record, flag="--record")
    sock = bind(args.host, args.port)          # a busy port fails here, before any thread starts
    session = LiveSession(setup, speed=args.speed, scripted_operator=args.scripted_operator,
                          scripted_alert=not args.no_scripted_alert)
    recorder = Recorder(args.record) if args.record is not None else None
    hub = Hub(session, token=args.token, recorder=recorder)
    camera = CameraStreamer(session, fps=args.fps, process=True)
    session.sink = hub
    camera.sink = hub
    if recorder is not None:
        recorder.begin()
        session.on_finish.append(lambda s: recorder.finish(s, hub, camera))

    def stop():
        camera.stop()
        session.stop(timeout=120.0)            # the loop thread may be writing the --record outputs
        if recorder is not None:
            recorder.finish(session, hub, camera)
        if hasattr(session.operator, "close"):
            session.operator.close()

    app = build_app(hub, session, camera, token=args.token, on_startup=(session.start, camera.start),
                    on_shutdown=(stop,))
    _announce(sock, args, f"{setup.scenario.name} at x{args.speed:g}, selector "
                          f"{session.selector_label()['name']}" + (f", recording to {args.record}" if recorder else ""))
    exit_when = None
    if args.exit_at_end:
        def exit_when():
            return session.finished and (recorder is None or recorder.done)
    serve(app, sock, exit_when=exit_when)
    if session.error:
        print(f"roc: the run stopped: {session.error}", file=sys.stderr)
        return 1
    return 0


def _announce(sock, args, what: str) -> None:
    host, port = sock.getsockname()[:2]
    shown = f"[{host}]" if ":" in host else host
    token = f"?token={args.token}" if args.token else ""
    print(f"roc: serving http://{shown}:{port}/{token} ({what}); Ctrl-C stops", file=sys.stderr, flush=True)

