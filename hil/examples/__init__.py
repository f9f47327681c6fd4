"""The example files shipped with the package, and the one rule that turns a name into one.

The examples are the repository's ``scenarios/`` folder: closed-loop
scenarios at its top, synthetic harbour scenes in ``scenes/``, campaign files
in ``campaigns/`` and camera calibrations in ``cameras/``. A wheel carries the
same tree as ``hil/example_files/`` (``setup.py`` maps the folder into the
package), so relative references between the files (a demo scenario's
``scene: scenes/...``, a campaign's ``base: ../dp_hold.yaml``) hold in both
places. The folder is found by path, not through ``importlib.resources``: an
editable install does not make the mapped data package importable.

Every command that reads one of these files takes a path or the name of a
shipped file of that kind (``simulate dp_hold``, ``render-scene
fire_boat_ahead``), through :func:`input_file` as its argparse ``type``, and
library code takes the same through :func:`resolve`. The rule:

1. a value that names an existing file (or folder) is that path, as given: a
   path always wins; when the value is also a shipped name, ``--verbose``
   says that the local file was used;
2. otherwise a bare name (no folder part; ``dp_hold`` or ``dp_hold.yaml``) of
   a shipped example of that kind is the shipped file;
3. otherwise a bare name (without a suffix or with ``.yaml``) is an error
   (:class:`UnknownExample`, exit 2) that lists the shipped names; any other
   value (a folder part, another suffix) is returned unchanged, and the
   command's loader reports the missing file as it always did.
"""
from __future__ import annotations

import argparse
import contextlib
import difflib
import filecmp
import logging
import shutil
from dataclasses import dataclass
from pathlib import Path

__all__ = ["KINDS", "Example", "UnknownExample", "examples_root", "folder", "names", "list_examples",
           "example_path", "resolve", "input_file", "copy_examples", "collect_notes"]

#: Kind -> sub-folder of the examples root and the commands that read that kind.
KINDS = {
    "scenario": ("", "simulate NAME, cosim NAME, demo --scenario NAME, fmu build --scenario NAME, a campaign's base"),
    "scene": ("scenes", "render-scene NAME, make-dataset (all of them)"),
    "campaign": ("campaigns", "campaign NAME"),
    "camera": ("cameras", "candidates IMAGE --camera NAME"),
}

#: Suffixes of example files.
SUFFIXES = (".yaml", ".yml")

INSTALLED_DIR = "example_files"   # under hil/ in an installed package
SOURCE_DIR = "scenarios"          # at the top of the repository

_log = logging.getLogger(__name__)
_notes: list | None = None


class UnknownExample(ValueError):
    """A bare name that is neither a file nor a shipped example of the kind asked for."""


@dataclass(frozen=True)
class Example:
    """One shipped example file."""

    kind: str
    name: str
    path: Path
    description: str


def examples_root() -> Path:
    """The folder of the shipped examples: ``hil/example_files`` when installed, else ``scenarios/`` of the clone.

    Raises
    ------
    FileNotFoundError
        When neither exists (an installation without its package data).
    """
    here = Path(__file__).resolve().parents[1]  # the hil package (hil/examples/__init__.py)
    for root in (here / INSTALLED_DIR, here.parent / SOURCE_DIR):
        if root.is_dir():
            return root
    raise FileNotFoundError(f"the shipped examples are missing: neither {here / INSTALLED_DIR} nor "
                            f"{here.parent / SOURCE_DIR} exists (reinstall semantic-lookout)")


def _check_kind(kind: str) -> None:
    if kind not in KINDS:
        raise ValueError(f"unknown example kind {kind!r}; expected one of {list(KINDS)}")


def folder(kind: str) -> Path:
    """The folder holding the shipped examples of ``kind`` (it may not exist for a kind without examples)."""
    _check_kind(kind)
    sub = KINDS[kind][0]
    root = examples_root()
    return root / sub if sub else root


def _files(kind: str) -> list:
    d = folder(kind)
    if not d.is_dir():
        return []
    return sorted((p for p in d.iterdir() if p.is_file() and p.suffix in SUFFIXES and not p.name.startswith(".")),
                  key=lambda p: p.stem)


def names(kind: str) -> list:
    """Names (file stems) of the shipped examples of ``kind``, sorted."""
    return [p.stem for p in _files(kind)]


def _description(path: Path) -> str:
    """The file's ``description`` field, else its first comment line, else ''."""
    import yaml

    text = path.read_text(encoding="utf-8")
    try:
        data = yaml.load(text, Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader))   # libyaml when present
    except yaml.YAMLError:
        data = None
    if isinstance(data, dict):
        for key in ("description", "name"):
            value = data.get(key)
            if isinstance(value, str) and value.strip() and (key == "description" or value != path.stem):
                return " ".join(value.split())
    for line in text.splitlines():
        if line.startswith("#") and line.strip("# ").strip():
            return line.strip("# ").strip()
    return ""


def list_examples(kinds=None) -> list:
    """Every shipped example (of ``kinds``, default all) as :class:`Example`, by kind then name."""
    out = []
    for kind in kinds or KINDS:
        _check_kind(kind)
        out.extend(Example(kind, p.stem, p, _description(p)) for p in _files(kind))
    return out


def _bare_name(value: str) -> str | None:
    """``value`` as an example name when it has no folder part (``dp_hold``, ``dp_hold.yaml``), else None."""
    p = Path(value)
    if not value or len(p.parts) != 1 or value in (".", ".."):
        return None
    return p.stem if p.suffix in SUFFIXES else value


def example_path(kind: str, name: str) -> Path:
    """The shipped file of ``kind`` called ``name`` (with or without ``.yaml``).

    Raises
    ------
    UnknownExample
        When there is no such shipped example; the message lists the shipped names.
    """
    _check_kind(kind)
    stem = _bare_name(name) or name
    for p in _files(kind):
        if p.stem == stem:
            return p
    shipped = names(kind)
    close = difflib.get_close_matches(stem, shipped, n=1)
    hint = f"; did you mean {close[0]!r}?" if close else "."
    listing = ", ".join(shipped) if shipped else "none"
    raise UnknownExample(f"{name!r} is neither a file nor a shipped {kind} name{hint} "
                         f"Shipped {kind}s: {listing} ('semantic-lookout examples' lists them)")


def _note(message: str) -> None:
    if _notes is not None:
        _notes.append(message)
    else:
        _log.info(message)


@contextlib.contextmanager
def collect_notes():
    """Collect the resolver's notes (instead of logging them) while argv is parsed; yields the list.

    The CLI prints them when ``--verbose`` is given, which it only knows
    after parsing.
    """
    global _notes
    previous, _notes = _notes, []
    try:
        yield _notes
    finally:
        _notes = previous


def resolve(value, kind: str, base=None) -> Path:
    """A path or a shipped name -> the path to read (rule in the module docstring).

    Parameters
    ----------
    value : str or Path
        What the user gave.
    kind : str
        One of :data:`KINDS`.
    base : path, optional
        Folder that a relative path is relative to (a file that references
        another one); default the current folder.

    Raises
    ------
    UnknownExample
        For a bare name that is neither a file nor a shipped example.
    """
    _check_kind(kind)
    text = str(value)
    given = Path(text)
    path = given if base is None or given.is_absolute() else Path(base) / given
    name = _bare_name(text)
    shipped = None
    if name is not None:
        with contextlib.suppress(UnknownExample):
            shipped = example_path(kind, name)
    if path.exists():
        if shipped is not None and path.resolve() != shipped.resolve():
            _note(f"{text}: using the file {path}, not the shipped {kind} {name!r} ({shipped}); "
                  f"a path always wins over a name")
        return path
    if shipped is not None:
        local = path.with_name(path.name + SUFFIXES[0]) if not given.suffix else None
        if local is not None and local.is_file():
            _note(f"{text}: the shipped {kind} {shipped}, not {local} (give the file name to use that one)")
        else:
            _note(f"{text}: the shipped {kind} {shipped}")
        return shipped
    if name is not None and given.suffix in ("",) + SUFFIXES:
        example_path(kind, text)   # raises with the listing
    return path


class input_file:
    """argparse ``type``: a path, or the name of a shipped example of ``kind`` (see :func:`resolve`).

    >>> p.add_argument("scenario", type=input_file("scenario"))
    """

    def __init__(self, kind: str):
        _check_kind(kind)
        self.kind = kind
        self.__name__ = f"{kind} file"   # argparse names the type in its messages

    def __call__(self, value: str) -> Path:
        try:
            return resolve(value, self.kind)
        except UnknownExample as exc:
            raise argparse.ArgumentTypeError(str(exc)) from None


def copy_examples(dest, force: bool = False, kinds=None) -> list:
    """Write the shipped examples (of ``kinds``, default all) into ``dest``, keeping their layout.

    The layout is kept so that references between the files still hold.
    Files that already exist in ``dest`` with other contents are not
    touched unless ``force``.

    Returns
    -------
    list of Path
        The files written (existing identical files are not rewritten nor listed).

    Raises
    ------
    FileExistsError
        When files differ and ``force`` is false; nothing is written then.
    """
    root = examples_root()
    dest = Path(dest)
    if dest.exists() and not dest.is_dir():
        raise NotADirectoryError(f"{dest}: exists and is not a folder")
    pairs = []
    for ex in list_examples(kinds):
        pairs.append((ex.path, dest / ex.path.relative_to(root)))
    clash = [d for s, d in pairs if d.exists() and not (d.is_file() and filecmp.cmp(s, d, shallow=False))]
    if clash and not force:
        shown = ", ".join(str(d) for d in clash[:5]) + (f" and {len(clash) - 5} more" if len(clash) > 5 else "")
        raise FileExistsError(f"{len(clash)} file(s) in {dest} differ from the shipped ones: {shown} "
                              f"(--force overwrites them)")
    written = []
    for src, dst in pairs:
        if dst.is_file() and filecmp.cmp(src, dst, shallow=False):
            continue
        dst.parent.mkdir(parents=True, exist_ok=True)
        tmp = dst.with_name(dst.name + ".part")
        shutil.copyfile(src, tmp)
        tmp.replace(dst)
        written.append(dst)
    return written
