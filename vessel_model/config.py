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
import typing
from pathlib import Path
from typing import Any, Mapping

import numpy as np

__all__ = [
    "ConfigError",
    "load_yaml",
    "from_mapping",
    "as_array",
    "as_float",
    "reject_unknown",
    "require",
]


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
        where = f"{self.source}: key '{key}'" if key else self.source
        super().__init__(f"{where}: {message}")


def load_yaml(path: str | Path) -> dict:
    """Read a YAML file that must hold a mapping at its top level."""
    import yaml

    path = Path(path)
    if not path.is_file():
        raise ConfigError(path, None, "file not found (expected a YAML file)")
    try:
        # the C loader when available: the pure-Python one costs ~0.3 s per scene file
        data = yaml.load(path.read_text(encoding="utf-8"), Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader))
    except yaml.YAMLError as exc:
        raise ConfigError(path, None, f"not valid YAML: {exc}") from None
    if data is None:
        data = {}
    if not isinstance(data, Mapping):
        raise ConfigError(path, None, f"expected a mapping at the top level, got {type(data).__name__}")
    return dict(data)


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
        raise ConfigError(source, name, f"expected a number, got {value!r}")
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
