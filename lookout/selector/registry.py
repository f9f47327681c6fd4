"""One registry of selectors, used by the CLI, the demo and the evaluation.

``get_selector(name, **kw)``:

- ``"vlm"`` (with ``base_url=..., model=...``) or ``"vlm:MODEL"`` (with
  ``base_url=...``) -> :class:`~lookout.selector.vlm.VLMSelector`; further
  keywords: ``votes``, ``prompt``, ``prompt_version``, ``timeout_s``,
  ``seed``, ``structured_output``, ``temperature``, ``max_tokens``,
  ``image_format``, ``request_options``.
- an offline name (``keep-station``, ``keep-course``, ``keep-starboard``,
  ``forward``, ``clearance``, ``oracle``) -> its class; only the oracle takes
  keywords (``hazards_body_m``, ``horizon_s``, ``speed_m_s``).

An unknown name raises ``ValueError`` listing the names; an unknown keyword
raises ``TypeError("unrecognized keyword: ...")``.
"""
from __future__ import annotations

import inspect

from vessel_model.config import did_you_mean

from .offline import OFFLINE_SELECTORS
from .vlm import VLMSelector

__all__ = ["get_selector", "selector_names"]


def selector_names() -> list:
    """All names :func:`get_selector` accepts (``vlm`` stands for ``vlm:MODEL`` too)."""
    return ["vlm"] + list(OFFLINE_SELECTORS)


def _check_kwargs(cls, kw):
    allowed = set(inspect.signature(cls.__init__).parameters) - {"self"}
    for key in kw:
        if key not in allowed:
            raise TypeError(f"unrecognized keyword: {key} (for {getattr(cls, 'name', cls.__name__)}; "
                            f"accepted: {sorted(allowed) or 'none'})")


def get_selector(name: str, **kw):
    """Build a selector by name (see the module docstring)."""
    name = str(name)
    if name == "vlm" or name.startswith("vlm:"):
        if name.startswith("vlm:"):
            if "model" in kw:
                raise TypeError("give the model either in the name ('vlm:MODEL') or as model=, not both")
            kw["model"] = name[4:]
        _check_kwargs(VLMSelector, kw)
        if "base_url" not in kw or "model" not in kw:
            raise TypeError("the vlm selector needs base_url= and model=")
        return VLMSelector(**kw)
    if name not in OFFLINE_SELECTORS:
        raise ValueError(f"unknown selector {name!r}{did_you_mean(name, selector_names())}; expected one of "
                         f"{selector_names()} or 'vlm:MODEL'")
    cls = OFFLINE_SELECTORS[name]
    _check_kwargs(cls, kw)
    return cls(**kw)
