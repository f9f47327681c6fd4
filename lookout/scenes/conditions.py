"""Weather and lighting of a scene: fog and night as degraded camera frames.

A scene file (or a scenario, over the scene it loads) may hold::

    weather:
      fog_visibility_m: 40        # meteorological visibility in fog [m], (0, 100000]; absent or null: clear
      fog_colour: [186, 190, 194] # optional, the colour the fog fades to (default a daylight grey)
    lighting: night               # day (default) | dusk | night

Both are turned into the renderer's own quantities when the scene is
loaded (:func:`apply_conditions`), so every frame of a foggy or night scene
is degraded the same way the perception would meet it:

- **fog** sets the haze to the fog's visibility and colour (the extinction
  ``1 - exp(-d / V)`` of every face, the water and the skyline), fills the
  sky with the fog colour, flattens the light (ambient 0.85: no sun
  shading) and weakens the water's mirror images (x 0.3); at 40 m the far
  quays vanish and the near field loses most of its contrast;
- **dusk** dims the light (brightness 0.45, the sun at 2 deg), warms and
  darkens the sky;
- **night** leaves almost no light (brightness 0.12, ambient 0.25, the sun
  below the horizon), a dark blue-black sky and water, dark haze (a night
  fog is dark, not white), and the camera's high-gain sensor noise
  (Gaussian, 1 sigma ``night_noise_std`` = 6 grey levels, seeded by the
  scene seed and the pose so a frame is reproducible). Emissive faces (the
  flames of a fire) keep their colour: a fire is what stays visible at
  night.

Values out of range, unknown keys and an unknown lighting raise a
:class:`~vessel_model.config.ConfigError` naming the file and the key.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Mapping

import numpy as np

from vessel_model.config import ConfigError, as_float, reject_unknown

from .colours import parse_colour

__all__ = ["Conditions", "LIGHTINGS", "conditions_from", "apply_conditions", "scene_with_conditions",
           "DEFAULT_FOG_COLOUR", "NIGHT_NOISE_STD", "frame_noise"]

#: The lighting keywords.
LIGHTINGS = ("day", "dusk", "night")
#: Fog colour by day (a light neutral grey) [r, g, b].
DEFAULT_FOG_COLOUR = (186.0, 190.0, 194.0)
#: Sensor noise of a night frame, 1 sigma in grey levels (0..255).
NIGHT_NOISE_STD = 6.0


@dataclass(frozen=True)
class Conditions:
    """Weather and lighting (module docstring).

    Attributes
    ----------
    fog_visibility_m : float or None
        Visibility in fog [m]; None: clear.
    fog_colour : tuple of float
        RGB the fog fades to (by day; at night it is darkened).
    lighting : str
        ``day``, ``dusk`` or ``night``.
    """

    fog_visibility_m: float | None = None
    fog_colour: tuple = DEFAULT_FOG_COLOUR
    lighting: str = "day"

    @property
    def fog(self) -> bool:
        return self.fog_visibility_m is not None

    @property
    def night(self) -> bool:
        return self.lighting == "night"

    @property
    def clear_day(self) -> bool:
        return not self.fog and self.lighting == "day"

    @property
    def noise_std(self) -> float:
        """Sensor noise of the frames (grey levels, 1 sigma): :data:`NIGHT_NOISE_STD` at night, else 0."""
        return NIGHT_NOISE_STD if self.night else 0.0

    def to_dict(self) -> dict:
        out = {"lighting": self.lighting}
        if self.fog:
            out["weather"] = {"fog_visibility_m": self.fog_visibility_m, "fog_colour": list(self.fog_colour)}
        return out


def conditions_from(data: Mapping, source=None, prefix: str = "", base: Conditions | None = None) -> Conditions:
    """The ``weather`` and ``lighting`` keys of ``data`` (other keys are the caller's), over ``base``.

    Raises
    ------
    ConfigError
        ``weather.fog_visibility_m`` not a number in (0, 100000], an unknown ``weather`` key, a bad
        ``weather.fog_colour``, ``lighting`` not one of :data:`LIGHTINGS`; naming the file and key.
    """
    base = base or Conditions()
    kw = {}
    if "weather" in data and data["weather"] is not None:
        w = data["weather"]
        if not isinstance(w, Mapping):
            raise ConfigError(source, f"{prefix}weather", f"expected a mapping {{fog_visibility_m, fog_colour}}, "
                                                          f"got {w!r}")
        reject_unknown(w, {"fog_visibility_m", "fog_colour"}, source, f"{prefix}weather.")
        if w.get("fog_visibility_m") is not None:
            key = f"{prefix}weather.fog_visibility_m"
            v = as_float(w["fog_visibility_m"], key, source)
            if not 0.0 < v <= 1e5:
                raise ConfigError(source, key, f"expected a visibility in (0, 100000] m, got {w['fog_visibility_m']!r}")
            kw["fog_visibility_m"] = v
        elif "fog_visibility_m" in w:
            kw["fog_visibility_m"] = None
        if "fog_colour" in w:
            kw["fog_colour"] = tuple(float(c) for c in parse_colour(w["fog_colour"], f"{prefix}weather.fog_colour",
                                                                     source))
    if "lighting" in data and data["lighting"] is not None:
        v = data["lighting"]
        if not isinstance(v, str) or v not in LIGHTINGS:
            raise ConfigError(source, f"{prefix}lighting", f"expected one of {', '.join(LIGHTINGS)}, got {v!r}")
        kw["lighting"] = v
    return replace(base, **kw)


def _mix(a, b, t: float) -> tuple:
    return tuple(float(x) * (1 - t) + float(y) * t for x, y in zip(a, b))


def _scale(a, k: float) -> tuple:
    return tuple(float(x) * k for x in a)


def apply_conditions(scene, conditions: Conditions):
    """A copy of ``scene`` rendered under ``conditions`` (fog and lighting folded into sky, light, haze, water).

    The conditions are applied to the scene's clear-day values (those of its file), so applying new
    conditions to a scene that already has some starts from the same clear day.
    """
    base = getattr(scene, "clear_day", None) or scene
    if conditions.clear_day:
        return replace(base, conditions=conditions, clear_day=None)
    sky, light, haze, water = base.sky, base.light, base.haze, base.water
    lt = conditions.lighting
    if lt == "dusk":
        sky = replace(sky, zenith=_scale(_mix(sky.zenith, (70, 60, 110), 0.5), 0.55),
                      horizon=_scale(_mix(sky.horizon, (240, 150, 90), 0.45), 0.6))
        light = replace(light, sun_elevation=math.radians(2.0), brightness=light.brightness * 0.45,
                        ambient=min(1.0, light.ambient * 0.8))
        water = replace(water, colour=_scale(water.colour, 0.6))
    elif lt == "night":
        sky = replace(sky, zenith=(5.0, 7.0, 14.0), horizon=(16.0, 19.0, 30.0))
        light = replace(light, sun_elevation=math.radians(-8.0), brightness=0.12, ambient=0.25)
        water = replace(water, colour=_scale(water.colour, 0.3), reflectivity=water.reflectivity * 0.5)
        haze = replace(haze, colour=(14.0, 16.0, 24.0))
    if conditions.fog:
        fog_col = conditions.fog_colour
        if lt == "night":
            fog_col = _scale(fog_col, 0.1)
        elif lt == "dusk":
            fog_col = _scale(fog_col, 0.5)
        vis = min(float(haze.visibility_m), float(conditions.fog_visibility_m))
        haze = replace(haze, colour=tuple(fog_col), visibility_m=vis)
        sky = replace(sky, zenith=_mix(sky.zenith, fog_col, 0.9), horizon=tuple(fog_col))
        light = replace(light, ambient=max(light.ambient, 0.85))
        water = replace(water, reflections=water.reflections * 0.3, ripple_amplitude=water.ripple_amplitude * 0.6)
    return replace(base, sky=sky, light=light, haze=haze, water=water, conditions=conditions, clear_day=base)


def scene_with_conditions(scene, data: Mapping | None, source=None, prefix: str = ""):
    """``scene`` under the ``weather`` / ``lighting`` keys of ``data`` (a scenario's), over the scene's own.

    ``data`` None or without either key returns ``scene`` itself, and the same scene under the same
    conditions is the same object every call (the renderers are cached per scene object).
    """
    if not data or not any(k in data for k in ("weather", "lighting")):
        return scene
    cond = conditions_from(data, source, prefix, base=scene.conditions)
    if cond == scene.conditions:
        return scene
    # the same scene under the same conditions is the same object (its renderer is prepared once)
    key = (id(scene), cond)
    hit = _WITH.get(key)
    if hit is not None and hit[0] is scene:
        return hit[1]
    out = apply_conditions(scene, cond)
    _WITH[key] = (scene, out)
    while len(_WITH) > 32:
        _WITH.pop(next(iter(_WITH)))
    return out


#: Scenes under conditions, by (id of the scene, conditions); the scene is kept so its id stays its own.
_WITH: dict = {}


def frame_noise(image: np.ndarray, std: float, seed: int, pose) -> None:
    """Add seeded Gaussian sensor noise (1 sigma ``std`` grey levels) to ``image`` (H, W, 3) uint8 in place.

    The generator is seeded by ``seed`` and the pose rounded to a millimetre / a milliradian, so the
    same pose gives the same frame.
    """
    key = [int(seed)] + [int(round(float(v) * 1000.0)) & 0xFFFFFFFF for v in pose]
    rng = np.random.default_rng(key)
    h, w = image.shape[:2]
    n = rng.standard_normal((h, w), dtype=np.float32) * np.float32(std)
    # luminance noise (the same on the three channels) plus a weaker chroma part, as a CMOS at high gain
    out = image.astype(np.float32)
    out += n[..., None]
    out += rng.standard_normal((h, w, 3), dtype=np.float32) * np.float32(0.35 * std)
    np.clip(out, 0, 255, out=out)
    image[...] = out.astype(np.uint8)
