"""A small OpenAI-compatible chat-completions client with a hard per-call deadline.

Requests go to ``{base_url}/chat/completions`` (a ``base_url`` that already
ends in ``/chat/completions`` is used as given) through ``httpx``. The API
key is read from the first set environment variable of
``SEMANTIC_LOOKOUT_API_KEY``, ``OPENAI_API_KEY`` and sent only as the
``Authorization: Bearer`` header; it is never logged, printed or stored in a
record.

Deadline: every call (including the structured-output fallback below) runs
under ``asyncio.wait_for(timeout_s)``; when the deadline passes the request
is cancelled and the call is reported as ``timeout``. Nothing is retried past
the deadline.

Structured output: with ``structured_output="auto"`` (default) a request
carries ``response_format = {"type": "json_schema", ...}``. If the server
answers such a request with HTTP 400, 404, 415, 422 or 501 (how servers
without that feature reject it), the same call is sent once more without
``response_format`` (plain JSON, as the prompt asks) inside the same
deadline; when that plain request is answered, the client stops asking
that server for schemas.
``"on"`` never falls back; ``"off"`` never asks.

Request options: ``ClientConfig.request_options`` are provider fields added
to every request body as given (reasoning effort, thinking budgets,
temperature, ``chat_template_kwargs``, ...). They cannot replace what the
client itself relies on: :data:`RESERVED_REQUEST_FIELDS` (the model, the
messages, the structured-output schema, the per-call seed and streaming)
are rejected with a ``ValueError``, and so is a field also set through
``temperature`` or ``max_tokens``. :func:`parse_request_options` reads them
from ``KEY=VALUE`` strings (the CLI's ``--request-option``).

Failures never raise: every call returns a :class:`ChatResult` whose
``reason`` says what went wrong (``timeout``, ``http_error`` for refused
connections, HTTP errors and reply bodies that are not chat-completions JSON).
"""
from __future__ import annotations

import asyncio
import base64
import json
import os
import threading
import time
from dataclasses import dataclass, field
from enum import Enum
from pathlib import Path

import numpy as np

from .decision import FallbackReason

__all__ = ["StructuredOutput", "ClientConfig", "ChatResult", "ChatClient", "encode_image_data_url",
           "run_coroutine", "API_KEY_ENV_VARS", "RESERVED_REQUEST_FIELDS", "parse_request_options",
           "check_request_options", "MAX_REPLY_BYTES", "check_base_url"]

API_KEY_ENV_VARS = ("SEMANTIC_LOOKOUT_API_KEY", "OPENAI_API_KEY")

#: Largest reply body read from a server [bytes]; a longer one is an invalid reply (the selector
#: keeps station). A conforming selection reply is well under 10 kB; 2 MiB leaves room for
#: verbose servers and reasoning traces without letting a runaway reply fill the memory.
MAX_REPLY_BYTES = 2 * 1024 * 1024

#: Request-body fields the client sets itself and a request option may not replace, with the reason.
RESERVED_REQUEST_FIELDS = {
    "model": "the model is --model / the method name",
    "messages": "the prompt and the image are the selector's",
    "response_format": "the JSON schema is set by --structured-output",
    "seed": "call i of a decision is sent with seed + i (--seed)",
    "stream": "the reply is read as one JSON body, not a stream",
}


def check_request_options(options, source: str = "request option") -> dict:
    """A validated copy of ``options`` (a mapping of request-body field -> JSON value).

    Raises
    ------
    ValueError
        A key that is not a non-empty string, a key of
        :data:`RESERVED_REQUEST_FIELDS`, or a value JSON cannot encode; the
        message names the key.
    """
    if options is None:
        return {}
    if not isinstance(options, dict):
        raise ValueError(f"{source}: expected a mapping of request-body fields, got {type(options).__name__}")
    out = {}
    for key, value in options.items():
        if not isinstance(key, str) or not key.strip():
            raise ValueError(f"{source}: expected a field name, got {key!r}")
        if key in RESERVED_REQUEST_FIELDS:
            raise ValueError(f"{source} {key!r}: the selector sets this field itself and it cannot be "
                             f"overridden ({RESERVED_REQUEST_FIELDS[key]}); reserved: "
                             f"{', '.join(RESERVED_REQUEST_FIELDS)}")
        try:
            json.dumps(value, allow_nan=False)
        except (TypeError, ValueError) as exc:
            raise ValueError(f"{source} {key!r}: value is not JSON ({exc})") from None
        out[key] = value
    return out


def parse_request_options(items, flag: str = "--request-option") -> dict:
    """``{key: value}`` from ``KEY=VALUE`` strings; a value is JSON where it parses, else a string.

    ``reasoning_effort=high`` -> ``"high"``; ``temperature=0.2`` -> ``0.2``;
    ``thinking={"type": "enabled", "budget_tokens": 2048}`` -> an object;
    ``x="7"`` -> the string ``"7"``.

    Raises
    ------
    ValueError
        An item without ``=`` or with an empty key, a key given twice, or a
        reserved key (see :func:`check_request_options`); the message names
        ``flag`` and the item.
    """
    out = {}
    for item in items or ():
        text = str(item)
        key, sep, raw = text.partition("=")
        key = key.strip()
        if not sep:
            raise ValueError(f"{flag} {text!r}: expected KEY=VALUE (e.g. reasoning_effort=high)")
        if not key:
            raise ValueError(f"{flag} {text!r}: expected a field name before '='")
        if key in out:
            raise ValueError(f"{flag} {key!r} given twice")
        try:
            value = json.loads(raw)
        except ValueError:
            value = raw
        out[key] = value
    return check_request_options(out, flag)
_REJECTS_RESPONSE_FORMAT = frozenset({400, 404, 415, 422, 501})


class StructuredOutput(str, Enum):
    """Whether to ask the server for JSON-schema constrained output."""

    AUTO = "auto"
    ON = "on"
    OFF = "off"


@dataclass(frozen=True)
class ClientConfig:
    """Connection and sampling settings.

    Attributes
    ----------
    base_url : str
        e.g. ``http://127.0.0.1:8000/v1``.
    model : str
        Model name sent in every request.
    timeout_s : float
        Hard deadline of one call [s].
    structured_output : StructuredOutput
        See the module docstring.
    temperature : float or None
        Sent only when set (some reasoning models accept no other value than their default).
    max_tokens : int or None
        Reply length cap; sent only when set.
    api_key_env : tuple of str
        Environment variables searched for the API key, in order.
    request_options : dict
        Provider fields added to every request body (module docstring).
    """

    base_url: str
    model: str
    timeout_s: float = 30.0
    structured_output: StructuredOutput = StructuredOutput.AUTO
    temperature: float | None = None
    max_tokens: int | None = None
    api_key_env: tuple = API_KEY_ENV_VARS
    request_options: dict = field(default_factory=dict)

    def __post_init__(self):
        check_base_url(self.base_url)
        if not str(self.model).strip():
            raise ValueError("model: expected a model name")
        if not (float(self.timeout_s) > 0.0):
            raise ValueError(f"timeout_s: expected a positive deadline [s], got {self.timeout_s!r}")
        object.__setattr__(self, "structured_output", StructuredOutput(self.structured_output))
        opts = check_request_options(self.request_options)
        for name in ("temperature", "max_tokens"):
            if name in opts and getattr(self, name) is not None:
                raise ValueError(f"request option {name!r}: also given as the {name} setting; give it once")
        object.__setattr__(self, "request_options", opts)

    @property
    def endpoint(self) -> str:
        url = str(self.base_url).rstrip("/")
        return url if url.endswith("/chat/completions") else f"{url}/chat/completions"


def check_base_url(url) -> str:
    """``url`` if it is a usable http(s) base URL; else ``ValueError`` saying what is wrong.

    Checks the scheme (http or https), that a host is given, the port (1..65535) and that
    the URL holds no spaces, so a typo is one clear message before any call.
    """
    from urllib.parse import urlsplit

    text = str(url)
    want = "expected an http:// or https:// URL such as http://127.0.0.1:8000/v1"
    if any(c.isspace() for c in text):
        raise ValueError(f"base_url: {want}; got {text!r} (it contains white space)")
    try:
        parts = urlsplit(text)
        port = parts.port
    except ValueError as exc:
        raise ValueError(f"base_url: {want}; got {text!r} ({exc})") from None
    if parts.scheme not in ("http", "https"):
        raise ValueError(f"base_url: {want}; got {text!r}")
    if not parts.hostname:
        raise ValueError(f"base_url: {want}; got {text!r} (no host)")
    if port is not None and not 1 <= port <= 65535:
        raise ValueError(f"base_url: {want}; got {text!r} (port {port} is not in 1..65535)")
    return text


@dataclass(frozen=True)
class ChatResult:
    """Outcome of one chat call (never an exception).

    Attributes
    ----------
    content : str or None
        Message content of the first choice.
    latency_s : float
        Wall time, fallback attempt included [s].
    reason : FallbackReason or None
        ``timeout`` or ``http_error`` when no usable reply arrived.
    error : str or None
    status : int or None
        HTTP status of the last response.
    structured_output : bool or None
        Whether the answered request carried a JSON schema.
    seed : int or None
    """

    content: str | None
    latency_s: float
    reason: FallbackReason | None = None
    error: str | None = None
    status: int | None = None
    structured_output: bool | None = None
    seed: int | None = None


def encode_image_data_url(image, image_format: str = "png") -> str:
    """A ``data:image/...;base64,`` URL of an image.

    Parameters
    ----------
    image : str, Path, bytes or ndarray (H, W, 3) uint8 RGB
        A PNG/JPEG file or its bytes (sent as they are), or an RGB array
        (encoded as ``image_format``).
    image_format : {"png", "jpeg"}
        Encoding for arrays.
    """
    if isinstance(image, (str, Path)):
        image = Path(image).read_bytes()
    if isinstance(image, (bytes, bytearray)):
        from ..images import check_image_bytes

        data = bytes(image)
        mime = f"image/{check_image_bytes(data)}"    # a truncated or damaged file is never sent
    else:
        import cv2

        arr = np.asarray(image)
        if arr.ndim != 3 or arr.shape[2] != 3 or arr.dtype != np.uint8:
            raise ValueError(f"image: expected an RGB uint8 array (H, W, 3), got {arr.dtype} {arr.shape}")
        fmt = str(image_format).lower()
        if fmt not in ("png", "jpeg", "jpg"):
            raise ValueError(f"image_format: expected 'png' or 'jpeg', got {image_format!r}")
        ok, buf = cv2.imencode(".png" if fmt == "png" else ".jpg", arr[:, :, ::-1])
        if not ok:
            raise ValueError("image could not be encoded")
        data, mime = buf.tobytes(), "image/png" if fmt == "png" else "image/jpeg"
    return f"data:{mime};base64,{base64.b64encode(data).decode('ascii')}"


def run_coroutine(coro):
    """Run ``coro`` to completion from synchronous code, also when an event loop is running."""
    try:
        asyncio.get_running_loop()
    except RuntimeError:
        return asyncio.run(coro)
    box = {}

    def runner():
        try:
            box["value"] = asyncio.run(coro)
        except BaseException as exc:  # re-raised in the caller's thread
            box["error"] = exc

    thread = threading.Thread(target=runner, name="lookout-chat", daemon=True)
    thread.start()
    thread.join()
    if "error" in box:
        raise box["error"]
    return box["value"]


_SSL_CONTEXT = []


def _verify_for(url: str):
    """TLS verification setting for ``url``: one certificate context per process for https.

    Building a verifying context costs about 0.1 s; it is made once, and not
    at all for plain-http servers (local model servers).
    """
    if not str(url).startswith("https://"):
        return False
    if not _SSL_CONTEXT:
        import ssl

        try:
            import certifi

            _SSL_CONTEXT.append(ssl.create_default_context(cafile=certifi.where()))
        except ImportError:  # pragma: no cover - httpx depends on certifi
            _SSL_CONTEXT.append(ssl.create_default_context())
    return _SSL_CONTEXT[0]


def _encode_body(body: dict, messages_json: str | None) -> bytes:
    """JSON bytes of a request; ``messages_json`` (the serialised messages) is spliced in when given."""
    if messages_json is None:
        return json.dumps(body).encode("utf-8")
    rest = json.dumps({k: v for k, v in body.items() if k != "messages"})
    sep = ", " if rest != "{}" else ""
    return ('{"messages": ' + messages_json + sep + rest[1:]).encode("utf-8")


@dataclass(frozen=True)
class _Status:
    status_code: int


def _content_of(body) -> tuple:
    """(content, error) from a chat-completions response body."""
    try:
        message = body["choices"][0]["message"]
    except (KeyError, IndexError, TypeError):
        return None, "response has no choices[0].message"
    content = message.get("content") if isinstance(message, dict) else None
    if isinstance(content, list):  # content parts
        content = "".join(p.get("text", "") for p in content if isinstance(p, dict))
    if content is None:
        refusal = message.get("refusal") if isinstance(message, dict) else None
        return None, f"message has no content{f' (refusal: {refusal})' if refusal else ''}"
    return str(content), None


@dataclass
class ChatClient:
    """Chat-completions calls for one server and model (safe to share between threads)."""

    config: ClientConfig
    _structured_supported: bool | None = field(default=None, init=False, repr=False)

    def _headers(self) -> dict:
        headers = {"Content-Type": "application/json"}
        for var in self.config.api_key_env:
            key = os.environ.get(var)
            if key:
                headers["Authorization"] = f"Bearer {key}"
                break
        return headers

    def _body(self, messages, seed, schema, schema_name) -> dict:
        body = {"model": self.config.model, "messages": messages}
        if seed is not None:
            body["seed"] = int(seed)
        if self.config.temperature is not None:
            body["temperature"] = float(self.config.temperature)
        if self.config.max_tokens is not None:
            body["max_tokens"] = int(self.config.max_tokens)
        body.update(self.config.request_options)   # reserved fields were rejected in ClientConfig
        if schema is not None:
            body["response_format"] = {"type": "json_schema",
                                       "json_schema": {"name": schema_name, "strict": True,
                                                       "schema": schema}}
        return body

    def _want_schema(self, schema) -> bool:
        if schema is None or self.config.structured_output is StructuredOutput.OFF:
            return False
        if self.config.structured_output is StructuredOutput.ON:
            return True
        return self._structured_supported is not False

    async def _attempt(self, http, messages, seed, schema, schema_name, remaining, messages_json=None):
        import httpx

        body = self._body(messages, seed, schema, schema_name)
        try:
            # streamed, so that a reply over MAX_REPLY_BYTES is cut off instead of read into memory
            async with http.stream("POST", self.config.endpoint, content=_encode_body(body, messages_json),
                                   headers=self._headers(), timeout=httpx.Timeout(max(remaining, 1e-3))) as response:
                raw = bytearray()
                async for chunk in response.aiter_bytes():
                    raw += chunk
                    if len(raw) > MAX_REPLY_BYTES:
                        return (None, FallbackReason.INVALID_JSON,
                                f"reply larger than {MAX_REPLY_BYTES // 1024} KiB: not read further",
                                response.status_code)
                status = response.status_code
        except httpx.TimeoutException as exc:
            return None, FallbackReason.TIMEOUT, f"timed out ({type(exc).__name__})", None
        except (httpx.HTTPError, httpx.InvalidURL, OSError, ValueError) as exc:
            return None, FallbackReason.HTTP_ERROR, f"{type(exc).__name__}: {' '.join(str(exc).split())}", None
        if status >= 400:
            text = bytes(raw[:300]).decode("utf-8", "replace").replace("\n", " ")
            return None, FallbackReason.HTTP_ERROR, f"HTTP {status}: {text}", status
        try:
            payload = json.loads(bytes(raw).decode("utf-8"))
        except (ValueError, RecursionError):
            return None, FallbackReason.HTTP_ERROR, "response body is not JSON", status
        response = _Status(status)
        content, err = _content_of(payload)
        if err is not None:
            # the server answered but without a message: the reply itself is unusable
            return None, FallbackReason.INVALID_JSON, err, response.status_code
        return content, None, None, response.status_code

    async def _call(self, http, messages, seed, schema, schema_name, t0, messages_json):
        use_schema = self._want_schema(schema)
        remaining = self.config.timeout_s - (time.perf_counter() - t0)
        content, reason, error, status = await self._attempt(
            http, messages, seed, schema if use_schema else None, schema_name, remaining, messages_json)
        if (use_schema and reason is FallbackReason.HTTP_ERROR and status in _REJECTS_RESPONSE_FORMAT
                and self.config.structured_output is StructuredOutput.AUTO):
            remaining = self.config.timeout_s - (time.perf_counter() - t0)
            first_error = error
            content, reason, error, status = await self._attempt(
                http, messages, seed, None, schema_name, remaining, messages_json)
            use_schema = False
            if reason is not FallbackReason.HTTP_ERROR:
                # plain JSON got through where the schema did not: stop asking this server for schemas
                self._structured_supported = False
            if error is not None:
                error = f"{error} (after the structured-output request failed: {first_error})"
        elif use_schema and reason is None:
            self._structured_supported = True
        return content, reason, error, status, use_schema

    async def acomplete(self, messages, *, seed: int | None = None, schema: dict | None = None,
                        schema_name: str = "reply", http=None, messages_json: str | None = None) -> ChatResult:
        """One chat call under the hard deadline.

        Parameters
        ----------
        messages : list of dict
            Chat messages (OpenAI format).
        seed : int, optional
            Sampling seed sent with the request.
        schema : dict, optional
            JSON schema for structured output.
        http : httpx.AsyncClient, optional
            Shared connection pool (one is made when omitted).
        messages_json : str, optional
            ``json.dumps(messages)``, when the caller has it already (one
            serialisation of the image for all calls of a decision).
        """
        import httpx

        t0 = time.perf_counter()
        own = http is None
        if own:
            http = httpx.AsyncClient(trust_env=False, verify=_verify_for(self.config.endpoint))
        try:
            content, reason, error, status, used = await asyncio.wait_for(
                self._call(http, messages, seed, schema, schema_name, t0, messages_json),
                timeout=self.config.timeout_s)
        except asyncio.TimeoutError:
            content, reason, status, used = None, FallbackReason.TIMEOUT, None, None
            error = f"no reply within the {self.config.timeout_s:g} s deadline"
        except Exception as exc:  # noqa: BLE001 - a call never raises: any failure is a reason
            content, reason, status, used = None, FallbackReason.HTTP_ERROR, None, None
            error = f"{type(exc).__name__}: {' '.join(str(exc).split())[:300]}"
        finally:
            if own:
                try:
                    await http.aclose()
                except Exception:  # noqa: BLE001 - closing a failed pool must not raise either
                    pass
        return ChatResult(content=content, latency_s=time.perf_counter() - t0, reason=reason, error=error,
                          status=status, structured_output=used, seed=seed)

    async def acomplete_many(self, requests) -> list:
        """Issue several calls concurrently; ``requests`` = iterable of keyword dicts for :meth:`acomplete`."""
        import httpx

        requests = [dict(r) for r in requests]
        encoded = {}
        for r in requests:   # serialise each distinct message list (and its image) once
            key = id(r["messages"])
            if key not in encoded:
                encoded[key] = json.dumps(r["messages"])
            r.setdefault("messages_json", encoded[key])
        limits = httpx.Limits(max_connections=max(len(requests), 1))
        async with httpx.AsyncClient(trust_env=False, limits=limits,
                                     verify=_verify_for(self.config.endpoint)) as http:
            return list(await asyncio.gather(*(self.acomplete(http=http, **r) for r in requests)))

    def complete(self, messages, **kw) -> ChatResult:
        """Synchronous :meth:`acomplete`."""
        return run_coroutine(self.acomplete(messages, **kw))

    def complete_many(self, requests) -> list:
        """Synchronous :meth:`acomplete_many`."""
        return run_coroutine(self.acomplete_many(requests))


def user_message(text: str, image_data_url: str | None = None, *more_image_urls: str) -> list:
    """A one-message chat: the prompt text and, when given, the image (then any further images, in order)."""
    parts = [{"type": "text", "text": text}]
    for url in (image_data_url, *more_image_urls):
        if url is not None:
            parts.append({"type": "image_url", "image_url": {"url": url}})
    return [{"role": "user", "content": parts}]


__all__.append("user_message")
