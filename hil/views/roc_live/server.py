"""The ASGI application of the live ROC (Starlette) and the uvicorn server around it.

Routes:

=================  ============================================================
``/``              the page (``static/index.html``)
``/static/...``    its built assets (``static/``, package data; no CDN)
``/ws``            the websocket of :class:`hil.views.roc_live.hub.Hub`
``/api/status``    JSON: loop time, pacing, viewers, helm, drop counts, frames
``/api/events``    JSON: every event so far (live) or of the run (replay)
``/api/metrics``   JSON: key press -> loop latencies, camera render times
=================  ============================================================

With a token (``--token``), ``/ws`` and ``/api/*`` need ``?token=...`` (or
the header ``Authorization: Bearer ...``); the page carries the token of its
own address on to its websocket. A websocket whose ``Origin`` is another
host than the one it connects to is refused (a page of another site cannot
drive the vessel from the operator's browser).

:func:`bind` opens the listening socket before anything else starts, so a
busy port is one line and exit status 2, and :func:`is_loopback` is the test
behind "loopback by default, any other address only with a token".
"""
from __future__ import annotations

import asyncio
import contextlib
import ipaddress
import logging
import socket
import time
from pathlib import Path
from typing import Optional

from vessel_model.config import ConfigError

__all__ = ["STATIC_DIR", "build_app", "bind", "is_loopback", "serve"]

_log = logging.getLogger("hil.views.roc_live")

#: The built page (package data): ``index.html``, ``roc.js``, ``roc.css``, fonts.
STATIC_DIR = Path(__file__).resolve().parent / "static"

_CSP = ("default-src 'self'; img-src 'self' blob: data:; connect-src 'self' ws: wss:; "
        "style-src 'self' 'unsafe-inline'; font-src 'self' data:; script-src 'self'; object-src 'none'; "
        "base-uri 'none'; frame-ancestors 'none'")


def is_loopback(host: str) -> bool:
    """True when every address ``host`` names is a loopback address (127.0.0.0/8, ::1)."""
    h = host.strip("[]")
    try:
        return ipaddress.ip_address(h).is_loopback
    except ValueError:
        pass
    try:
        infos = socket.getaddrinfo(h, None)
    except socket.gaierror:
        return False
    addrs = {i[4][0] for i in infos}
    return bool(addrs) and all(ipaddress.ip_address(a.split("%")[0]).is_loopback for a in addrs)


def bind(host: str, port: int) -> socket.socket:
    """A listening TCP socket on ``host:port`` (port 0: any free one); ConfigError (exit 2) when it cannot be."""
    if not (isinstance(port, int) and 0 <= port <= 65535):
        raise ConfigError(None, "--port", f"expected a port 0..65535, got {port!r}")
    try:
        infos = socket.getaddrinfo(host.strip("[]"), port, type=socket.SOCK_STREAM, flags=socket.AI_PASSIVE)
    except socket.gaierror as exc:
        raise ConfigError(None, "--host", f"cannot resolve {host!r}: {exc.strerror}") from None
    family, stype, proto, _, addr = infos[0]
    sock = socket.socket(family, stype, proto)
    sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
    try:
        sock.bind(addr)
    except OSError as exc:
        sock.close()
        what = "is busy (another server listens there)" if exc.errno == 98 else f"cannot be used: {exc.strerror}"
        raise ConfigError(None, "--port", f"{host}:{port} {what}; expected a free port (or --port 0)") from None
    sock.listen(64)
    sock.set_inheritable(True)
    return sock


def build_app(hub, session, camera=None, token: Optional[str] = None, on_startup=(), on_shutdown=()):
    """The Starlette application (module docstring).

    Parameters
    ----------
    hub : Hub
    session : LiveSession or ReplaySource
    camera : CameraStreamer, optional
    token : str, optional
    on_startup, on_shutdown : sequence of callables
        Run in the lifespan (the loop, camera and recorder threads start and stop here).
    """
    from starlette.applications import Starlette
    from starlette.responses import FileResponse, JSONResponse, Response
    from starlette.routing import Mount, Route, WebSocketRoute
    from starlette.staticfiles import StaticFiles

    def authorised(request) -> bool:
        given = request.query_params.get("token")
        auth = request.headers.get("authorization", "")
        if given is None and auth.lower().startswith("bearer "):
            given = auth[7:].strip()
        return hub.token_ok(given)

    def secured(resp):
        resp.headers["Content-Security-Policy"] = _CSP
        resp.headers["X-Content-Type-Options"] = "nosniff"
        resp.headers["Cache-Control"] = "no-store"
        return resp

    async def index(request):
        page = STATIC_DIR / "index.html"
        if not page.is_file():
            return Response("the ROC page is not built (frontend/roc: npm ci && npm run build)", status_code=500)
        return secured(FileResponse(page, media_type="text/html"))

    def deny():
        return JSONResponse({"error": "token required"}, status_code=401)

    async def status(request):
        if not authorised(request):
            return deny()
        return JSONResponse(status_doc(hub, session, camera))

    async def events(request):
        if not authorised(request):
            return deny()
        from .session import jsonable
        evs = session.events if getattr(session, "is_replay", False) else session.all_events()
        return JSONResponse({"events": jsonable(evs)})

    async def metrics(request):
        if not authorised(request):
            return deny()
        lat = list(getattr(getattr(session, "joystick", None), "latencies", []))
        rs = list(camera.render_s) if camera is not None else []
        return JSONResponse({"key_to_loop": [{"seq": s, "tc": tc, "tr": tr, "t": t, "latency_ms": tr - tc}
                                             for s, tc, tr, t in lat],
                             "camera_render_s": rs[-500:]})

    @contextlib.asynccontextmanager
    async def lifespan(app):
        hub.loop = asyncio.get_running_loop()
        for fn in on_startup:
            fn()
        try:
            yield
        finally:
            for fn in on_shutdown:
                try:
                    fn()
                except Exception:  # noqa: BLE001 - every stop runs
                    _log.exception("live ROC: shutdown step failed")

    routes = [Route("/", index), Route("/api/status", status), Route("/api/events", events),
              Route("/api/metrics", metrics), WebSocketRoute("/ws", hub.serve)]
    if STATIC_DIR.is_dir():
        routes.append(Mount("/static", app=StaticFiles(directory=STATIC_DIR), name="static"))
    return Starlette(routes=routes, lifespan=lifespan)


def status_doc(hub, session, camera=None) -> dict:
    """The ``/api/status`` document."""
    from .session import jsonable

    doc = {"replay": bool(getattr(session, "is_replay", False)), "wall_time": time.time(), **hub.status()}
    if not doc["replay"]:
        st = session.last_state
        doc.update({"t": float(session.loop.t), "k": int(session.loop.k), "speed": session.speed,
                    "paused": session.paused, "finished": session.finished, "error": session.error,
                    "mode": st.get("mode"), "alpha": st.get("alpha"), "gate": session.arbiter.gate.status,
                    "pacing": jsonable(session.pacing), "n_steps": session.n_steps,
                    "perf_counter": time.perf_counter(), "stick": session.joystick.describe()})
        if camera is not None:
            doc["camera"] = {"fps_target": camera.fps, "frames": camera.seq}
    return doc


def serve(app, sock: socket.socket, log_level: str = "warning", exit_when=None) -> None:
    """Run uvicorn on the bound socket until Ctrl-C (or ``exit_when()`` turns true)."""
    import uvicorn

    config = uvicorn.Config(app, log_level=log_level, access_log=False, ws="websockets-sansio", ws_max_size=64 * 1024,
                            ws_ping_interval=10.0, ws_ping_timeout=10.0, lifespan="on",
                            timeout_graceful_shutdown=3)
    server = uvicorn.Server(config)
    if exit_when is not None:
        import threading

        def watch():
            while not server.should_exit:
                if exit_when():
                    server.should_exit = True
                    return
                time.sleep(0.2)

        threading.Thread(target=watch, name="roc-live-exit", daemon=True).start()
    server.run(sockets=[sock])
