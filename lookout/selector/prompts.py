"""Prompt texts as versioned data files.

Each prompt is a UTF-8 text file ``prompts/<name>.v<version>.txt`` beside
this module; the placeholder ``{K}`` stands for the number of numbered
candidates (the highest id). From version 3 on, ``{PATHS}`` stands for the
sentence that numbers the escape paths (ids 1..N) and ``{TURNS}`` for the one
that says which ids after them are turn-to-look primitives (empty when the
set has none). These are the only substitutions made (plain text
replacement, so the JSON example in a prompt needs no escaping). The SHA-256 of the file's bytes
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

__all__ = ["PromptVariant", "Prompt", "load_prompt", "PROMPT_DIR", "list_prompts", "paths_sentence",
           "turns_sentence"]

PROMPT_DIR = Path(__file__).resolve().parent / "prompts"
_FILE_RE = re.compile(r"^(?P<name>[a-z_]+)\.v(?P<version>\d+)\.txt$")


class PromptVariant(str, Enum):
    """The selector prompt variants (conservative is the default).

    ``bev`` is the conservative prompt for two images: the camera overlay and the BEV map
    (:func:`lookout.bev.render_bev`) with the same numbers, for candidates gated all around the vessel.
    """

    CONSERVATIVE = "conservative"
    NEUTRAL = "neutral"
    PROACTIVE = "proactive"
    BEV = "bev"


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

    def render(self, K: int | None = None, *, n_paths: int | None = None, turns=()) -> str:
        """The prompt text with its placeholders replaced.

        Parameters
        ----------
        K : int
            The candidate count (the highest id), ``{K}``.
        n_paths : int, optional
            Escape paths among them (ids 1..n_paths), ``{PATHS}``; default all K.
        turns : sequence of (id, heading change [deg]), optional
            The turn-to-look primitives (ids after the paths; + to starboard), ``{TURNS}``.
        """
        text = self.template
        needs_k = any(p in text for p in ("{K}", "{PATHS}", "{TURNS}"))
        if needs_k and K is None:
            raise ValueError(f"prompt {self.id} needs the candidate count K")
        if "{PATHS}" in text:
            text = text.replace("{PATHS}", paths_sentence(int(K) if n_paths is None else int(n_paths)))
        if "{TURNS}" in text:
            text = text.replace("{TURNS}", turns_sentence(turns))
        if "{K}" in text:
            text = text.replace("{K}", str(int(K)))
        return text


def paths_sentence(n_paths: int) -> str:
    """The ``{PATHS}`` sentence: which ids are escape paths (1..n_paths)."""
    if n_paths <= 0:
        return "No escape path is drawn."
    if n_paths == 1:
        return "A numbered circle marks the end of one possible escape path, drawn from the bow: id 1."
    return (f"Numbered circles mark the ends of {n_paths} possible escape paths, drawn from the bow: "
            f"ids 1 to {n_paths}.")


def turns_sentence(turns) -> str:
    """The ``{TURNS}`` sentence (with a leading space; empty without turns): the turn-to-look ids, each with its side
    and angle."""
    turns = [(int(i), float(d)) for i, d in turns]
    if not turns:
        return ""
    ids = [i for i, _ in turns]
    each = ", ".join(f"{i}: {abs(d):g} degrees to {'starboard' if d > 0 else 'port'}" for i, d in turns)
    if len(turns) == 1:
        head = f" Id {ids[0]} is not a path but a turn on the spot, drawn as a numbered arc at the bottom of the picture"
    else:
        head = (f" Ids {min(ids)} to {max(ids)} are not paths but turns on the spot, drawn as numbered arcs at the "
                "bottom of the picture")
    return (f"{head}: the ferry stays where it is and turns its bow to look at water this view does not show "
            f"({each}).")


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
