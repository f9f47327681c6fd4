"""A real local HTTP server speaking the OpenAI chat-completions protocol, with scripted replies.

For tests and benchmarks of anything that talks to a VLM. It listens on
127.0.0.1 (a free port), answers ``POST .../chat/completions`` and records
every request.

Usage::

    from chat_server import ChatServer, Reply

    with ChatServer([Reply('{"see": ...}'), Reply(status=500), Reply("x", delay_s=2.0)]) as srv:
        selector = get_selector("vlm", base_url=srv.url, model="m")
        ...
        srv.requests[0].body["messages"]

A script is a list (the i-th request gets the i-th reply; the last one
repeats when the list runs out) or a function ``f(request, index) -> Reply |
str``. A plain string is shorthand for ``Reply(content=string)``.
``reject_structured_output=True`` makes the server answer 400 to any request
carrying ``response_format`` of type ``json_schema``, as servers without that
feature do. As a pytest fixture: ``from chat_server import chat_server``
gives a factory ``chat_server(script, **kw)`` whose servers stop after the test.
"""
from __future__ import annotations

import json
import socket
import threading
import time
from dataclasses import dataclass, field
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer

import pytest

__all__ = ["Reply", "RecordedRequest", "ChatServer", "chat_server", "refused_url", "selection_json"]


@dataclass(frozen=True)
class Reply:
    """One scripted answer.

    Attributes
    ----------
    content : str or None
        Message content (wrapped into a chat-completions body).
    status : int
        HTTP status; >= 400 sends ``{"error": {...}}`` (or ``body``).
    delay_s : float
        Sleep before answering [s].
    body : str or None
        Raw response body, sent as is (e.g. not JSON).
    """

    content: str | None = None
    status: int = 200
    delay_s: float = 0.0
    body: str | None = None


@dataclass
class RecordedRequest:
    """A request as received."""

    path: str
    headers: dict
    body: object
    index: int
    t_received: float = field(default_factory=time.perf_counter)

    @property
    def text_parts(self) -> list:
        out = []
        for m in self.body.get("messages", []):
            content = m.get("content")
            if isinstance(content, str):
                out.append(content)
            elif isinstance(content, list):
                out += [p.get("text", "") for p in content if p.get("type") == "text"]
        return out

    @property
    def image_urls(self) -> list:
        out = []
        for m in self.body.get("messages", []):
            content = m.get("content")
            if isinstance(content, list):
                out += [p["image_url"]["url"] for p in content if p.get("type") == "image_url"]
        return out


def selection_json(choice_id=1, confidence=0.8, see="open water ahead", implications="no immediate danger",
                   action="proceed slowly keeping clear", **extra) -> str:
    """A conforming selector reply as JSON text."""
    d = {"see": see, "implications": implications, "action": action, "choice_id": choice_id,
         "confidence": confidence}
    d.update(extra)
    return json.dumps(d)


def _completion_body(content: str, model: str) -> bytes:
    return json.dumps({"id": "chatcmpl-test", "object": "chat.completion", "created": int(time.time()),
                       "model": model,
                       "choices": [{"index": 0, "finish_reason": "stop",
                                    "message": {"role": "assistant", "content": content}}],
                       "usage": {"prompt_tokens": 1, "completion_tokens": 1, "total_tokens": 2}}).encode()


class ChatServer:
    """Threaded chat-completions server on 127.0.0.1 (context manager)."""

    def __init__(self, script=(), *, reject_structured_output: bool = False, host: str = "127.0.0.1"):
        if callable(script):
            self._script = script
        else:
            replies = list(script) or [Reply(content="{}")]
            self._script = lambda request, i: replies[min(i, len(replies) - 1)]
        self.reject_structured_output = bool(reject_structured_output)
        self.requests: list = []
        self._lock = threading.Lock()
        self._count = 0
        server = self

        class Handler(BaseHTTPRequestHandler):
            protocol_version = "HTTP/1.1"

            def log_message(self, *args):  # keep test output clean
                pass

            def _send(self, status, body: bytes, ctype="application/json"):
                try:
                    self.send_response(status)
                    self.send_header("Content-Type", ctype)
                    self.send_header("Content-Length", str(len(body)))
                    self.end_headers()
                    self.wfile.write(body)
                except (BrokenPipeError, ConnectionResetError):
                    pass  # the client gave up (deadline): nothing to do

            def do_POST(self):
                length = int(self.headers.get("Content-Length", 0))
                raw = self.rfile.read(length)
                try:
                    body = json.loads(raw)
                except ValueError:
                    body = raw.decode("utf-8", "replace")
                with server._lock:
                    index = server._count
                    server._count += 1
                    request = RecordedRequest(path=self.path, headers=dict(self.headers), body=body, index=index)
                    server.requests.append(request)
                if not self.path.rstrip("/").endswith("/chat/completions"):
                    self._send(404, b'{"error": {"message": "not found"}}')
                    return
                rf = body.get("response_format") if isinstance(body, dict) else None
                if server.reject_structured_output and isinstance(rf, dict) and rf.get("type") == "json_schema":
                    self._send(400, json.dumps({"error": {"message": "response_format json_schema is not supported",
                                                          "type": "invalid_request_error"}}).encode())
                    return
                reply = server._script(request, index)
                if isinstance(reply, str):
                    reply = Reply(content=reply)
                if reply.delay_s > 0:
                    time.sleep(reply.delay_s)
                if reply.body is not None:
                    self._send(reply.status, reply.body.encode(), "text/plain")
                elif reply.status >= 400:
                    self._send(reply.status, json.dumps({"error": {"message": f"scripted status {reply.status}"}}).encode())
                else:
                    model = body.get("model", "") if isinstance(body, dict) else ""
                    self._send(reply.status, _completion_body(reply.content or "", model))

        self._httpd = ThreadingHTTPServer((host, 0), Handler)
        self._httpd.daemon_threads = True
        self._thread = None

    @property
    def port(self) -> int:
        return self._httpd.server_address[1]

    @property
    def url(self) -> str:
        """Base URL to give a client (``.../v1``)."""
        return f"http://127.0.0.1:{self.port}/v1"

    def start(self) -> "ChatServer":
        self._thread = threading.Thread(target=self._httpd.serve_forever, kwargs={"poll_interval": 0.05},
                                        name="chat-server", daemon=True)
        self._thread.start()
        return self

    def stop(self) -> None:
        self._httpd.shutdown()
        self._httpd.server_close()
        if self._thread is not None:
            self._thread.join(timeout=5)

    def __enter__(self) -> "ChatServer":
        return self.start()

    def __exit__(self, *exc) -> None:
        self.stop()


def refused_url() -> str:
    """A base URL on 127.0.0.1 where nothing listens (connection refused)."""
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    return f"http://127.0.0.1:{port}/v1"


@pytest.fixture
def chat_server():
    """Factory fixture: ``chat_server(script, **kw)`` returns a started :class:`ChatServer`."""
    servers = []

    def make(script=(), **kw):
        srv = ChatServer(script, **kw).start()
        servers.append(srv)
        return srv

    yield make
    for srv in servers:
        srv.stop()
