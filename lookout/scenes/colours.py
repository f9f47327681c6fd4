"""Scene colours: the named palette and the parser of a colour key (``[r, g, b]``, ``"#rrggbb"`` or a name)."""
from __future__ import annotations

import numpy as np

from vessel_model.config import ConfigError, as_array

__all__ = ["PALETTE", "Colour", "parse_colour"]

PALETTE = {
    "white": (240, 240, 236), "black": (25, 25, 28), "grey": (128, 128, 128), "gray": (128, 128, 128),
    "dark_grey": (70, 72, 76), "light_grey": (190, 190, 186), "red": (196, 36, 32), "dark_red": (120, 28, 26),
    "orange": (245, 120, 20), "yellow": (240, 200, 30), "green": (40, 120, 60), "dark_green": (40, 70, 45),
    "blue": (30, 70, 170), "navy": (25, 35, 80), "light_blue": (120, 170, 220), "brown": (110, 75, 45),
    "beige": (205, 190, 160), "ochre": (200, 150, 60), "teal": (30, 110, 120), "concrete": (150, 148, 140),
    "asphalt": (85, 86, 88), "wood": (140, 105, 70), "rust": (150, 70, 40), "alpha_blue": (20, 60, 170),
}

Colour = tuple  # (r, g, b) floats 0..255


def parse_colour(value, key="colour", source=None) -> Colour:
    """An RGB colour from ``[r, g, b]`` (0..255), ``"#rrggbb"`` or a :data:`PALETTE` name."""
    if isinstance(value, str):
        s = value.strip().lower()
        if s in PALETTE:
            return tuple(float(c) for c in PALETTE[s])
        if s.startswith("#") and len(s) == 7:
            try:
                return tuple(float(int(s[i:i + 2], 16)) for i in (1, 3, 5))
            except ValueError:
                pass
        raise ConfigError(source, key, f"unknown colour {value!r}; expected [r, g, b], '#rrggbb' or one of {sorted(PALETTE)}")
    arr = as_array(value, key, (3,), source)
    if np.any(arr < 0) or np.any(arr > 255):
        raise ConfigError(source, key, f"expected colour components in 0..255, got {value!r}")
    return tuple(float(c) for c in arr)
