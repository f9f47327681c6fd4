"""Prompt texts as versioned data files.

Each prompt is a UTF-8 text file ``prompts/<name>.v<version>.txt`` beside
this module; the placeholder ``{K}`` stands for the number of numbered
candidates and is the only substitution made (plain text replacement, so the
JSON example in a prompt needs no escaping). The SHA-256 of the file's bytes
(the template, before substitution) identifies the prompt in every decision
record. A new wording is a new file with a higher version; old files stay so
that old decisions remain traceable.
"""
from __future__ import annotations

import hashlib
import re
from dataclasses import dataclass
from enum import Enum
from pathlib import Path

__all__ = ["PromptVariant", "Prompt", "load_prompt", "PROMPT_DIR", "list_prompts"]

PROMPT_DIR = Path(__file__).resolve().parent / "prompts"
_FILE_RE = re.compile(r"^(?P<name>[a-z_]+)\.v(?P<version>\d+)\.txt$")


class PromptVariant(str, Enum):
    """The selector prompt variants (conservative is the default)."""

    CONSERVATIVE = "conservative"
    NEUTRAL = "neutral"
    PROACTIVE = "proactive"


@dataclass(frozen=True)
class Prompt:
    """One prompt template.

    Attributes
    ----------
    name : str
        ``conservative``, ``neutral``, ``proactive`` or ``caption``.
    version : int
        The ``vN`` of the file name.
    template : str
        File text; ``{K}`` is replaced by :meth:`render`.
    sha256 : str
        Hex SHA-256 of the file bytes.
    path : str
        Where it was read from.
    """

    name: str
    version: int
    template: str
    sha256: str
    path: str

    @property
    def id(self) -> str:
        return f"{self.name}.v{self.version}"

    def render(self, K: int | None = None) -> str:
        """The prompt text with ``{K}`` replaced by the candidate count."""
        if "{K}" in self.template:
            if K is None:
                raise ValueError(f"prompt {self.id} needs the candidate count K")
            return self.template.replace("{K}", str(int(K)))
        return self.template


def list_prompts(directory: Path | None = None) -> dict:
    """``{name: [versions, ascending]}`` of the prompt files in ``directory``."""
    out: dict = {}
    for path in sorted(Path(directory or PROMPT_DIR).glob("*.txt")):
        m = _FILE_RE.match(path.name)
        if m:
            out.setdefault(m["name"], []).append(int(m["version"]))
    return {k: sorted(v) for k, v in out.items()}


def load_prompt(name: str | PromptVariant = PromptVariant.CONSERVATIVE, version: int | None = None,
                directory: Path | None = None) -> Prompt:
    """Read a prompt file; the highest version unless ``version`` is given.

    Raises
    ------
    ValueError
        For an unknown name or version (the message lists what exists).
    """
    name = name.value if isinstance(name, PromptVariant) else str(name)
    directory = Path(directory or PROMPT_DIR)
    available = list_prompts(directory)
    if name not in available:
        raise ValueError(f"unknown prompt {name!r}; expected one of {sorted(available)} (in {directory})")
    if version is None:
        version = available[name][-1]
    elif int(version) not in available[name]:
        raise ValueError(f"prompt {name!r} has no version {version}; available: {available[name]}")
    path = directory / f"{name}.v{int(version)}.txt"
    data = path.read_bytes()
    return Prompt(name=name, version=int(version), template=data.decode("utf-8"),
                  sha256=hashlib.sha256(data).hexdigest(), path=str(path))
