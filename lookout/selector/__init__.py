"""Fallback maneuver selection: prompts, VLM client, strict parsing, voting, offline selectors, anchoring.

Public API::

    from lookout.selector import get_selector, Decision, freeze
    sel = get_selector("keep-course")                       # or "vlm", base_url=..., model=...
    decision = sel.select(candidate_set, overlay_rgb_or_png_path)
    plan = freeze(candidate_set, pose_at_alert)             # world-fixed polylines
    path = plan.path_for(decision.choice_id)                # (N, 2) in {n}, None for station keeping
"""
from .anchoring import FallbackPlan, freeze
from .client import ChatClient, ChatResult, ClientConfig, StructuredOutput, encode_image_data_url
from .decision import REASON_PRECEDENCE, CallRecord, Decision, FallbackReason
from .offline import OFFLINE_SELECTORS, OfflineSelector, Oracle
from .parsing import ParsedReply, parse_reply, selection_schema
from .prompts import Prompt, PromptVariant, load_prompt
from .registry import get_selector, selector_names
from .vlm import VLMSelector
from .voting import aggregate_calls, strict_majority

__all__ = ["FallbackPlan", "freeze", "ChatClient", "ChatResult", "ClientConfig", "StructuredOutput",
           "encode_image_data_url", "REASON_PRECEDENCE", "CallRecord", "Decision", "FallbackReason",
           "OFFLINE_SELECTORS", "OfflineSelector", "Oracle", "ParsedReply", "parse_reply", "selection_schema",
           "Prompt", "PromptVariant", "load_prompt", "get_selector", "selector_names", "VLMSelector",
           "aggregate_calls", "strict_majority"]
