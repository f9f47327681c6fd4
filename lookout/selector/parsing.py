"""Strict reading of a selector reply.

The reply must be one JSON object with exactly five fields::

    {"see": str, "implications": str, "action": str,
     "choice_id": int in 0..K, "confidence": number in [0, 1]}

Recovery rule (the only one): when the stripped text is not itself a JSON
object, the substring from its first ``{`` to its last ``}`` is parsed
instead; this accepts an object inside a Markdown code fence or after a
sentence of preamble, and nothing else. Anything that still does not give a
conforming object is invalid, and an invalid reply votes 0:

- not JSON, not an object, a missing or extra field, a wrong type (a
  ``choice_id`` that is not a JSON integer, booleans included; a text field
  that is not a string) -> ``invalid_json``;
- a ``choice_id`` < 0 or > K, or a ``confidence`` outside [0, 1] ->
  ``out_of_range``. An out-of-range id is never clipped onto a candidate.

Word limits (15 words per text field) are checked and reported as
warnings; they never invalidate a reply.
"""
from __future__ import annotations

import json
import math
from dataclasses import dataclass

from .decision import FallbackReason

__all__ = ["ParsedReply", "parse_reply", "recover_json_object", "SELECTION_FIELDS", "TEXT_FIELDS",
           "WORD_LIMIT", "selection_schema"]

TEXT_FIELDS = ("see", "implications", "action")
SELECTION_FIELDS = TEXT_FIELDS + ("choice_id", "confidence")
WORD_LIMIT = 15


@dataclass(frozen=True)
class ParsedReply:
    """The result of :func:`parse_reply`.

    Attributes
    ----------
    valid : bool
    choice_id : int
        The vote: the model's id when valid, else 0.
    fields : dict or None
        The JSON object as read (None when no object could be read).
    reason : FallbackReason or None
    error : str or None
    warnings : tuple of str
    recovered : bool
        True when the recovery rule was needed.
    """

    valid: bool
    choice_id: int
    fields: dict | None
    reason: FallbackReason | None = None
    error: str | None = None
    warnings: tuple = ()
    recovered: bool = False


def selection_schema(K: int) -> dict:
    """JSON schema of a reply for ``K`` candidates (sent as structured-output request)."""
    text = {"type": "string"}
    return {"type": "object",
            "properties": {"see": text, "implications": text, "action": text,
                           "choice_id": {"type": "integer", "minimum": 0, "maximum": int(K)},
                           "confidence": {"type": "number", "minimum": 0, "maximum": 1}},
            "required": list(SELECTION_FIELDS), "additionalProperties": False}


def recover_json_object(text: str):
    """Parse ``text`` as a JSON object, using the one recovery rule if needed.

    Returns
    -------
    (object or None, recovered: bool, error: str or None)
    """
    stripped = text.strip()
    try:
        obj = json.loads(stripped)
        if isinstance(obj, dict):
            return obj, False, None
        return None, False, f"reply is JSON but not an object ({type(obj).__name__})"
    except (json.JSONDecodeError, ValueError):
        pass
    start, end = stripped.find("{"), stripped.rfind("}")
    if start < 0 or end <= start:
        return None, False, "reply is not JSON and holds no {...} object"
    try:
        obj = json.loads(stripped[start:end + 1])
    except (json.JSONDecodeError, ValueError) as exc:
        return None, False, f"reply is not JSON (also not between its first '{{' and last '}}'): {exc}"
    if not isinstance(obj, dict):
        return None, False, "recovered JSON is not an object"
    return obj, True, None


def _invalid(fields, reason, error, warnings=(), recovered=False) -> ParsedReply:
    return ParsedReply(valid=False, choice_id=0, fields=fields, reason=reason, error=error,
                       warnings=tuple(warnings), recovered=recovered)


def parse_reply(text: str | None, K: int) -> ParsedReply:
    """Check a selector reply against the strict schema for ``K`` candidates.

    Parameters
    ----------
    text : str or None
        The model's message content.
    K : int
        Number of candidates; valid ids are 0..K.

    Returns
    -------
    ParsedReply
    """
    if text is None or not str(text).strip():
        return _invalid(None, FallbackReason.INVALID_JSON, "empty reply")
    obj, recovered, err = recover_json_object(str(text))
    if obj is None:
        return _invalid(None, FallbackReason.INVALID_JSON, err)
    warnings = ["JSON recovered from surrounding text"] if recovered else []
    missing = [k for k in SELECTION_FIELDS if k not in obj]
    if missing:
        return _invalid(obj, FallbackReason.INVALID_JSON, f"missing field(s) {missing}", warnings, recovered)
    extra = sorted(set(obj) - set(SELECTION_FIELDS))
    if extra:
        return _invalid(obj, FallbackReason.INVALID_JSON, f"unexpected field(s) {extra}", warnings, recovered)
    for key in TEXT_FIELDS:
        if not isinstance(obj[key], str):
            return _invalid(obj, FallbackReason.INVALID_JSON,
                            f"'{key}' must be a string, got {type(obj[key]).__name__}", warnings, recovered)
        n_words = len(obj[key].split())
        if n_words > WORD_LIMIT:
            warnings.append(f"'{key}' has {n_words} words (limit {WORD_LIMIT})")
    cid = obj["choice_id"]
    if isinstance(cid, bool) or not isinstance(cid, int):
        return _invalid(obj, FallbackReason.INVALID_JSON,
                        f"'choice_id' must be an integer, got {cid!r}", warnings, recovered)
    if cid < 0 or cid > int(K):
        return _invalid(obj, FallbackReason.OUT_OF_RANGE,
                        f"'choice_id' {cid} outside 0..{int(K)}", warnings, recovered)
    conf = obj["confidence"]
    if isinstance(conf, bool) or not isinstance(conf, (int, float)):
        return _invalid(obj, FallbackReason.INVALID_JSON,
                        f"'confidence' must be a number, got {conf!r}", warnings, recovered)
    if not math.isfinite(conf) or conf < 0.0 or conf > 1.0:
        return _invalid(obj, FallbackReason.OUT_OF_RANGE,
                        f"'confidence' {conf!r} outside [0, 1]", warnings, recovered)
    return ParsedReply(valid=True, choice_id=int(cid), fields=obj, warnings=tuple(warnings),
                       recovered=recovered)
