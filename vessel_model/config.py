"""Typed, frozen configuration loaded from YAML with strict checking.

Every configuration object in the project (vessel parameters, scenarios,
camera calibrations, scenes) is a frozen dataclass built by
:func:`from_mapping`; unknown keys are rejected and every error names the file,
the key and what was expected. The helpers :func:`as_array` and
:func:`as_float` normalise values at the boundary (as python-control's
``_ssmatrix`` does) so that cores receive clean float arrays.
"""
from __future__ import annotations

import dataclasses
import math
import re
import typing
from pathlib import Path
from typing import Any, Mapping

import numpy as np

__all__ = ["UsageError", 
    "ConfigError",
    "as_int",
    "read_text",
    "parse_yaml",
    "load_yaml",
    "parse_json",
    "load_json",
    "check_finite",
    "from_mapping",
    "as_array",
    "as_float",
    "reject_unknown",
    "require",
    "did_you_mean",
]


def did_you_mean(word, choices) -> str:
    """``" (did you mean 'x'?)"`` for the closest of ``choices`` to ``word``, or ``""`` when none is close.

    Options are compared without their leading dashes (``--quiett`` is not close to ``--out``).
    """
    import difflib

    bare = {str(c).lstrip("-"): str(c) for c in choices}
    close = difflib.get_close_matches(str(word).lstrip("-"), list(bare), n=1, cutoff=0.6)
    return f" (did you mean {bare[close[0]]!r}?)" if close else ""


class UsageError(ValueError):
    """An argument or input that cannot be used (no file and key to name); command-line tools exit with status 2."""


class ConfigError(ValueError):
    """A configuration or input file is wrong.

    The message always names the file (``source``), the key and what was
    expected, e.g. ``scenarios/x.yaml: key 'waypoints[2]': expected ...``.
    Command-line tools turn this into exit status 2.
    """

    def __init__(self, source: Any, key: str | None, message: str):
        self.source = str(source) if source is not None else "<input>"
        self.key = key
        self.detail = message
        if source is None and key and key.startswith("-"):
            where = key                  # a command-line option: "--rate: expected ..."
        elif source is None and not key:
            where = None
        else:
            where = f"{self.source}: key '{key}'" if key else self.source
        if where is None:
            super().__init__(message)
            return
        super().__init__(f"{where}: {message}")


def _where(source) -> str:
    return str(source) if source is not None else "<input>"


def read_text(path: str | Path, what: str = "a text file", source=None) -> str:
    """The UTF-8 text of ``path``, or a :class:`ConfigError` naming the file.

    Parameters
    ----------
    path : str or Path
        File to read.
    what : str
        What the file should be, for the messages ("a YAML file", "candidates.json ...").
    source : str, optional
        Name used in messages instead of ``path`` (the user's file when ``path`` is a copy).
    """
    path = Path(path)
    name = source if source is not None else path
    if not path.exists():
        raise ConfigError(name, None, f"file not found (expected {what})")
    if not path.is_file():
        raise ConfigError(name, None, f"not a file (expected {what})")
    try:
        raw = path.read_bytes()
    except OSError as exc:
        raise ConfigError(name, None, f"cannot be read: {exc.strerror or exc}") from None
    try:
        return raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise ConfigError(name, None, f"not UTF-8 text (undecodable byte at offset {exc.start}); "
                                      f"expected {what}") from None


def check_finite(data, source=None, prefix: str = "") -> None:
    """Raise :class:`ConfigError` naming the first NaN or infinite number in nested ``data``.

    ``data`` is what a YAML or JSON parser returned (dicts, lists, scalars); the key in
    the message is its path, e.g. ``candidates[3].endpoint_body_m`` (the field; trailing list indices are dropped as in :func:`as_array`).
    """
    stack = [(prefix, data)]
    seen = set()
    while stack:
        key, value = stack.pop()
        if isinstance(value, float):
            if not math.isfinite(value):
                # name the field, as as_array does: 'pose', not 'pose[1]' (the value says which)
                field = re.sub(r"(\[\d+\])+$", "", key) or key
                raise ConfigError(source, field or None, f"expected a finite number, got {value!r}")
        elif isinstance(value, (dict, list, tuple)):
            if id(value) in seen:           # YAML anchors may share (or nest) one object
                continue
            seen.add(id(value))
            items = value.items() if isinstance(value, dict) else enumerate(value)
            for k, v in reversed(list(items)):
                sub = f"{key}[{k}]" if not isinstance(value, dict) else (f"{key}.{k}" if key else str(k))
                stack.append((sub, v))


def _strict_yaml_loader():
    import yaml

    base = getattr(yaml, "CSafeLoader", yaml.SafeLoader)   # libyaml when present: ~0.3 s less per scene

    class StrictLoader(base):
        """Safe loader that rejects a key given twice in one mapping (YAML says keys are unique)."""

        def construct_mapping(self, node, deep=False):
            if isinstance(node, yaml.MappingNode):
                seen = {}
                for key_node, _ in node.value:
                    if key_node.tag == "tag:yaml.org,2002:merge":
                        continue
                    key = self.construct_object(key_node, deep=True)
                    try:
                        hash(key)
                    except TypeError:
                        continue                     # the base class reports unhashable keys
                    if key in seen:
                        raise yaml.constructor.ConstructorError(
                            None, None, f"duplicate key {key!r} (first on line {seen[key] + 1})",
                            key_node.start_mark)
                    seen[key] = key_node.start_mark.line
            return super().construct_mapping(node, deep=deep)

    StrictLoader.add_constructor("tag:yaml.org,2002:map", StrictLoader.construct_yaml_map)
    return StrictLoader


_YAML_LOADER = None


def parse_yaml(text: str, source=None):
    """Parse YAML text strictly: no duplicate keys, no NaN or infinite numbers.

    Returns whatever the document holds (``None`` for an empty one).
    """
    global _YAML_LOADER
    import yaml

    if _YAML_LOADER is None:
        _YAML_LOADER = _strict_yaml_loader()
    try:
        data = yaml.load(text, Loader=_YAML_LOADER)
    except yaml.YAMLError as exc:
        msg = " ".join(str(exc).split()).replace('in "<unicode string>", ', "at ")
        raise ConfigError(source, None, f"not valid YAML: {msg}") from None
    except RecursionError:
        raise ConfigError(source, None, "not valid YAML: nested too deeply") from None
    check_finite(data, source)
    return data


def load_yaml(path: str | Path, source=None) -> dict:
    """Read a YAML file that must hold a mapping at its top level (strictly, see :func:`parse_yaml`)."""
    name = source if source is not None else Path(path)
    data = parse_yaml(read_text(path, "a YAML file", source=name), name)
    if data is None:
        data = {}
    if not isinstance(data, Mapping):
        raise ConfigError(name, None, f"expected a mapping at the top level, got {type(data).__name__}")
    return dict(data)


def parse_json(text: str, source=None):
    """Parse JSON text strictly: no duplicate keys, no NaN, Infinity or numbers too large for a float."""
    import json

    def pairs(items):
        out = {}
        for k, v in items:
            if k in out:
                raise ConfigError(source, k, "duplicate key")
            out[k] = v
        return out

    try:
        data = json.loads(text, object_pairs_hook=pairs)
    except json.JSONDecodeError as exc:
        raise ConfigError(source, None, f"not valid JSON: {exc}") from None
    except RecursionError:
        raise ConfigError(source, None, "not valid JSON: nested too deeply") from None
    check_finite(data, source)
    return data


def load_json(path: str | Path, what: str = "a JSON file", source=None):
    """Read and strictly parse a JSON file (see :func:`parse_json`); errors name ``source`` or ``path``."""
    name = source if source is not None else Path(path)
    return parse_json(read_text(path, what, source=name), name)


def reject_unknown(data: Mapping, allowed, source=None, prefix: str = "") -> None:
    """Raise :class:`ConfigError` for the first key of ``data`` not in ``allowed``."""
    allowed = set(allowed)
    for key in data:
        if key not in allowed:
            raise ConfigError(
                source, f"{prefix}{key}",
                f"unknown key; expected one of {sorted(allowed)}",
            )


def require(data: Mapping, key: str, source=None, prefix: str = ""):
    """Return ``data[key]`` or raise a :class:`ConfigError` naming the missing key."""
    if key not in data:
        raise ConfigError(source, f"{prefix}{key}", "missing required field")
    return data[key]


def as_float(value, name: str, source=None, *, min_value=None, max_value=None,
             positive: bool = False, allow_none: bool = False):
    """Convert ``value`` to a finite float or raise a :class:`ConfigError`."""
    if value is None and allow_none:
        return None
    if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
        hint = ""
        if isinstance(value, str):
            try:
                float(value)
                hint = " (a string: YAML reads 1e7 or 1.0e7 as text; write 1.0e+7)"
            except ValueError:
                pass
        raise ConfigError(source, name, f"expected a number, got {value!r}{hint}")
    out = float(value)
    if not math.isfinite(out):
        raise ConfigError(source, name, f"expected a finite number, got {value!r}")
    if positive and out <= 0.0:
        raise ConfigError(source, name, f"expected a positive number, got {value!r}")
    if min_value is not None and out < min_value:
        raise ConfigError(source, name, f"expected a number >= {min_value}, got {value!r}")
    if max_value is not None and out > max_value:
        raise ConfigError(source, name, f"expected a number <= {max_value}, got {value!r}")
    return out


def as_int(value, name: str, source=None, *, min_value: int = 0) -> int:
    """``value`` if it is an integer (not a bool) >= ``min_value``, else a :class:`ConfigError`
    ``expected an integer >= min_value``."""
    if isinstance(value, bool) or not isinstance(value, int) or value < min_value:
        raise ConfigError(source, name, f"expected an integer >= {min_value}, got {value!r}")
    return value


def as_array(value, name: str, shape=None, source=None) -> np.ndarray:
    """Return a finite float copy of ``value`` with the given shape.

    ``shape`` may contain ``None`` for a free dimension, e.g. ``(None, 2)``.
    """
    try:
        arr = np.array(value, dtype=float)
    except (TypeError, ValueError):
        raise ConfigError(source, name, f"expected numbers, got {value!r}") from None
    if shape is not None:
        if arr.ndim != len(shape) or any(s is not None and s != a for s, a in zip(shape, arr.shape)):
            want = "x".join("N" if s is None else str(s) for s in shape)
            raise ConfigError(
                source, name,
                f"has the wrong shape; expected {want} instead of {'x'.join(map(str, arr.shape)) or 'scalar'}",
            )
    if not np.all(np.isfinite(arr)):
        raise ConfigError(source, name, "expected finite numbers (found NaN or inf)")
    return arr


def _convert(value, hint, name, source):
    origin = typing.get_origin(hint)
    if dataclasses.is_dataclass(hint):
        if not isinstance(value, Mapping):
            raise ConfigError(source, name, f"expected a mapping, got {value!r}")
        return from_mapping(hint, value, source=source, prefix=f"{name}.")
    if hint is float:
        return as_float(value, name, source)
    if hint is int:
        if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
            raise ConfigError(source, name, f"expected an integer, got {value!r}")
        return int(value)
    if hint is bool:
        if not isinstance(value, bool):
            raise ConfigError(source, name, f"expected true or false, got {value!r}")
        return value
    if hint is str:
        if not isinstance(value, str):
            raise ConfigError(source, name, f"expected a string, got {value!r}")
        return value
    if origin is typing.Union:
        args = [a for a in typing.get_args(hint) if a is not type(None)]
        if value is None:
            return None
        return _convert(value, args[0], name, source)
    if origin is tuple:
        args = typing.get_args(hint)
        if not isinstance(value, (list, tuple)):
            raise ConfigError(source, name, f"expected a list, got {value!r}")
        if len(args) == 2 and args[1] is Ellipsis:
            return tuple(_convert(v, args[0], f"{name}[{i}]", source) for i, v in enumerate(value))
        if len(value) != len(args):
            raise ConfigError(source, name, f"expected a list of {len(args)} items, got {len(value)}")
        return tuple(_convert(v, a, f"{name}[{i}]", source) for i, (v, a) in enumerate(zip(value, args)))
    return value


def from_mapping(cls, data: Mapping, source=None, prefix: str = ""):
    """Build the frozen dataclass ``cls`` from ``data``.

    Unknown keys are rejected, fields without a default are required, and
    values are converted according to the field's annotation (float, int,
    bool, str, nested dataclasses, ``tuple[float, ...]``, Optional).
    """
    if not isinstance(data, Mapping):
        raise ConfigError(source, prefix.rstrip(".") or None, f"expected a mapping, got {data!r}")
    hints = typing.get_type_hints(cls)
    fields = {f.name: f for f in dataclasses.fields(cls) if f.init}
    reject_unknown(data, fields, source, prefix)
    kwargs = {}
    for fname, field in fields.items():
        if fname not in data:
            if field.default is dataclasses.MISSING and field.default_factory is dataclasses.MISSING:
                raise ConfigError(source, f"{prefix}{fname}", "missing required field")
            continue
        kwargs[fname] = _convert(data[fname], hints[fname], f"{prefix}{fname}", source)
    try:
        return cls(**kwargs)
    except ConfigError:
        raise
    except (TypeError, ValueError) as exc:
        raise ConfigError(source, prefix.rstrip(".") or None, str(exc)) from None
