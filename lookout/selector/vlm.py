"""The VLM fallback selector: FB-1 (one call) or FB-n (n concurrent calls, strict majority).

Each call sends the rendered prompt (stating K) and the numbered overlay as
an image data URL, with seed ``seed + i`` for call i, so the n calls of one
decision are distinct and a rerun is repeatable. Any call that times out,
fails or returns a non-conforming reply votes 0 (see
:mod:`lookout.selector.parsing`); the votes are combined by
:func:`lookout.selector.voting.aggregate_calls`.

Inputs that leave nothing to ask about give 0 without calling the model:
K = 0 (``no_candidates``), and an overlay that is missing or unreadable
(also ``no_candidates``: the candidates cannot be shown; every call record
says ``overlay missing``). The ``bev`` prompt sends two images, the overlay
and the BEV map with the same numbers (``bev=`` of :meth:`VLMSelector.select`);
without a readable map it gives 0 the same way (``bev image missing``).
"""
from __future__ import annotations

import math
import time
from pathlib import Path

from lookout.candidate_set import CandidateSet

from .client import ChatClient, ClientConfig, StructuredOutput, encode_image_data_url, run_coroutine, user_message
from .decision import CallRecord, Decision, FallbackReason
from .parsing import parse_reply, selection_schema
from .prompts import PromptVariant, load_prompt
from .voting import aggregate_calls

__all__ = ["VLMSelector"]


class VLMSelector:
    """Select a fallback maneuver by asking a vision-language model.

    Parameters
    ----------
    base_url : str
        OpenAI-compatible server, e.g. ``http://127.0.0.1:8000/v1``.
    model : str
        Model name.
    votes : int
        n: 1 for FB-1 (run time), 3 for FB-3 (evaluation).
    prompt : str or PromptVariant
        ``conservative`` (default), ``neutral``, ``proactive``, or ``bev`` (two images: the overlay and
        the BEV map).
    prompt_version : int, optional
        Prompt file version; the newest when omitted.
    timeout_s : float
        Hard deadline of each call [s].
    seed : int
        Seed of the first call; call i gets ``seed + i``.
    structured_output : {"auto", "on", "off"}
    temperature : float, optional
    max_tokens : int, optional
    image_format : {"png", "jpeg"}
        Encoding when the overlay is given as an array.
    request_options : dict, optional
        Provider fields added to every request body (reasoning effort,
        thinking budget, temperature, ...), recorded in the decision; the
        fields the selector sets itself are refused
        (:data:`lookout.selector.client.RESERVED_REQUEST_FIELDS`).
    """

    def __init__(self, base_url: str, model: str, *, votes: int = 1,
                 prompt: str | PromptVariant = PromptVariant.CONSERVATIVE, prompt_version: int | None = None,
                 timeout_s: float = 30.0, seed: int = 0, structured_output: str = "auto",
                 temperature: float | None = None, max_tokens: int | None = None,
                 image_format: str = "png", request_options: dict | None = None):
        if isinstance(votes, bool) or int(votes) != votes or int(votes) < 1:
            raise ValueError(f"votes: expected an integer >= 1, got {votes!r}")
        variant = PromptVariant(prompt.value if isinstance(prompt, PromptVariant) else str(prompt))
        self.votes = int(votes)
        self.prompt = load_prompt(variant, prompt_version)
        self.seed = int(seed)
        self.image_format = str(image_format)
        self.client = ChatClient(ClientConfig(base_url=base_url, model=model, timeout_s=float(timeout_s),
                                              structured_output=StructuredOutput(structured_output),
                                              temperature=temperature, max_tokens=max_tokens,
                                              request_options=dict(request_options or {})))

    @property
    def name(self) -> str:
        return f"vlm:{self.client.config.model}"

    def _station(self, t0, reason, error, votes=None) -> Decision:
        n = self.votes if votes is None else votes
        calls = tuple(CallRecord(raw="", valid=False, choice_id=0, latency_s=0.0, error=error, reason=reason)
                      for _ in range(n))
        return Decision(choice_id=0, selector=self.name, votes=tuple(0 for _ in calls), fallback_reason=reason,
                        latency_s=time.perf_counter() - t0, prompt_sha256=self.prompt.sha256, calls=calls,
                        **self._provenance())

    def _provenance(self) -> dict:
        """The decision fields that say how the model was asked."""
        return {"prompt_id": self.prompt.id, "request_options": dict(self.client.config.request_options)}

    @property
    def needs_bev(self) -> bool:
        """The prompt asks about two images: the overlay and the BEV map."""
        return self.prompt.name == PromptVariant.BEV.value

    async def aselect(self, candidates: CandidateSet, overlay=None, bev=None) -> Decision:
        """Asynchronous :meth:`select`."""
        t0 = time.perf_counter()
        K = candidates.K
        if K == 0:
            return Decision(choice_id=0, selector=self.name, votes=(), fallback_reason=FallbackReason.NO_CANDIDATES,
                            latency_s=time.perf_counter() - t0, prompt_sha256=self.prompt.sha256, calls=(),
                            **self._provenance())
        if overlay is None or (isinstance(overlay, (str, Path)) and not Path(overlay).is_file()):
            return self._station(t0, FallbackReason.NO_CANDIDATES,
                                 f"overlay missing: {overlay}; no call made")
        try:
            url = encode_image_data_url(overlay, self.image_format)
        except (OSError, ValueError) as exc:
            return self._station(t0, FallbackReason.NO_CANDIDATES, f"overlay unreadable: {exc}; no call made")
        more = ()
        if self.needs_bev:
            if bev is None or (isinstance(bev, (str, Path)) and not Path(bev).is_file()):
                return self._station(t0, FallbackReason.NO_CANDIDATES, f"bev image missing: {bev}; no call made")
            try:
                more = (encode_image_data_url(bev, self.image_format),)
            except (OSError, ValueError) as exc:
                return self._station(t0, FallbackReason.NO_CANDIDATES, f"bev image unreadable: {exc}; no call made")
        turns = [(c.id, math.degrees(c.heading_change_rad)) for c in candidates if c.is_turn]
        messages = user_message(self.prompt.render(K, n_paths=K - len(turns), turns=turns), url, *more)
        schema = selection_schema(K)
        results = await self.client.acomplete_many(
            {"messages": messages, "seed": self.seed + i, "schema": schema, "schema_name": "fallback_choice"}
            for i in range(self.votes))
        calls = tuple(self.call_record(r, K) for r in results)
        choice, reason, text_call = aggregate_calls(calls)
        fields = text_call.parsed if text_call is not None else {}
        return Decision(choice_id=choice, selector=self.name, votes=tuple(c.choice_id for c in calls),
                        fallback_reason=reason, see=fields.get("see"), implications=fields.get("implications"),
                        action=fields.get("action"), confidence=fields.get("confidence"),
                        latency_s=time.perf_counter() - t0, prompt_sha256=self.prompt.sha256, calls=calls,
                        **self._provenance())

    @staticmethod
    def call_record(result, K) -> CallRecord:
        """The :class:`CallRecord` (vote, reason, parsed fields) of one :class:`ChatResult` for K candidates."""
        if result.reason is not None:
            return CallRecord(raw=result.content or "", valid=False, choice_id=0, latency_s=result.latency_s,
                              error=result.error, reason=result.reason, seed=result.seed,
                              structured_output=result.structured_output)
        parsed = parse_reply(result.content, K)
        return CallRecord(raw=result.content or "", valid=parsed.valid, choice_id=parsed.choice_id,
                          latency_s=result.latency_s, error=parsed.error, reason=parsed.reason, seed=result.seed,
                          parsed=parsed.fields, warnings=parsed.warnings,
                          structured_output=result.structured_output)

    _record = call_record  # older name, kept for callers

    def select(self, candidates: CandidateSet, overlay=None, bev=None) -> Decision:
        """Choose 0..K for one overlay.

        Parameters
        ----------
        candidates : CandidateSet
            The gated, thinned candidates (K = ``candidates.K``).
        overlay : str, Path, bytes or ndarray (H, W, 3) uint8 RGB
            The numbered overlay image.
        bev : str, Path, bytes or ndarray (H, W, 3) uint8 RGB, optional
            The BEV map with the same numbers; sent with the ``bev`` prompt only (ignored otherwise).

        Returns
        -------
        Decision
            Never raises for server or reply problems: those give 0 with a reason.
        """
        return run_coroutine(self.aselect(candidates, overlay, bev))
