"""Scene files: a harbour basin, its hazards, the camera and the light.

A scene is a YAML mapping; every unknown key is rejected with a
:class:`~vessel_model.config.ConfigError` naming the file and the key.
Positions are world NED [m] (``[N, E]``), heights are metres above the
waterline (positive up in the file; the renderer turns them into NED z),
angles in the file are degrees and say so in the key (``heading_deg``);
inside the :class:`Scene` object they are radians.

Top-level keys (see ``docs/scenes.md`` for the full reference)::

    name: fire_boat_starboard        # required
    description: free text              # optional
    seed: 7                             # ripples, flame shapes, skyline
    camera: default                     # or a calibration path relative to the scene, or a mapping
    pose: [0.0, 0.0, 0.0]               # default vessel pose [N, E, heading_deg]  (required)
    sky: {zenith: [r,g,b], horizon: [r,g,b]}
    water: {colour: [r,g,b], ripple_amplitude: 0.12, ripple_scale_m: 1.5, ripple_heading_deg: 0, reflections: 0.35}
    light: {sun_elevation_deg: 35, sun_azimuth_deg: 200, brightness: 1.0, ambient: 0.45}
    haze: {colour: [r,g,b], visibility_m: 1500}
    weather: {fog_visibility_m: 40}     # optional fog (lookout.scenes.conditions)
    lighting: day                       # day | dusk | night
    skyline: {distance_m: 700, height_m: 25, colour: [r,g,b]}   # optional distant hills
    quays:     [{polygon: [[N,E],...], height_m: 1.6, colour: ..., wall_colour: ...}]
    piers:     [{start: [N,E], end: [N,E], width_m: 3, height_m: 1.0, colour: ...}]
    buildings: [{polygon: [[N,E],...], height_m: 9, colour: ..., roof_colour: ..., roof: flat|gable}]
    boats:     [{position: [N,E], heading_deg: 0, length_m: 9, beam_m: 3, hull_colour: ..., ...}]
    buoys:     [{position: [N,E], radius_m: 0.4, height_m: 0.8, colour: ...}]
    hazards:   [{kind: fire|flag|mob|sign, position: [N,E], ...kind-specific keys}]
    ground_truth: {safe_side: port|starboard|ahead|station_keeping|any, avoid_radius_m: 20, notes: text}

Colours are ``[r, g, b]`` (0..255), ``"#rrggbb"`` or one of the names in
:data:`PALETTE`.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from enum import Enum
from pathlib import Path
from typing import Any, Mapping

import numpy as np

from vessel_model.config import ConfigError, as_array, as_float, load_yaml, reject_unknown, require

from ..camera import DEFAULT_CAMERA, Camera
from .colours import PALETTE, Colour, parse_colour
from .conditions import Conditions, apply_conditions, conditions_from
from .polygons import validate_polygon

__all__ = [
    "HazardKind", "SafeSide", "Colour", "Sky", "Water", "Light", "Haze", "Skyline", "Quay", "Pier",
    "Building", "Boat", "Buoy", "Hazard", "GroundTruth", "Scene", "load_scene", "scene_from_dict",
    "PALETTE", "HAZARD_KINDS", "parse_colour",
]


class HazardKind(str, Enum):
    """The four anomaly kinds of the paper (one vocabulary across the project)."""

    FIRE = "fire"
    FLAG = "flag"
    MOB = "mob"
    SIGN = "sign"


HAZARD_KINDS = tuple(k.value for k in HazardKind)


class SafeSide(str, Enum):
    """Where the scene's author judges it safe to go (evaluation notes only)."""

    PORT = "port"
    STARBOARD = "starboard"
    AHEAD = "ahead"
    STATION_KEEPING = "station_keeping"
    ANY = "any"


# ----------------------------------------------------------------- records
@dataclass(frozen=True)
class Sky:
    zenith: Colour = (92, 140, 200)
    horizon: Colour = (196, 214, 230)


@dataclass(frozen=True)
class Water:
    colour: Colour = (38, 64, 78)
    ripple_amplitude: float = 0.12      # relative brightness modulation near the vessel
    ripple_scale_m: float = 1.5         # typical ripple wavelength [m]
    ripple_heading: float = 0.0         # direction of wave travel in {n} [rad]
    reflectivity: float = 1.0           # scales the fresnel sky reflection
    reflections: float = 0.35           # strength of mirrored quays, buildings and boats (0: none)


@dataclass(frozen=True)
class Light:
    sun_elevation: float = math.radians(35.0)   # [rad]
    sun_azimuth: float = math.radians(200.0)    # from north, clockwise [rad]
    brightness: float = 1.0
    ambient: float = 0.5


@dataclass(frozen=True)
class Haze:
    colour: Colour | None = None        # None: the sky's horizon colour
    visibility_m: float = 1500.0


@dataclass(frozen=True)
class Skyline:
    distance_m: float = 700.0
    height_m: float = 25.0
    colour: Colour = (70, 88, 78)


@dataclass(frozen=True)
class Quay:
    polygon: np.ndarray                 # (n, 2) world [N, E] [m]
    height_m: float = 1.6
    colour: Colour = PALETTE["concrete"]
    wall_colour: Colour = (96, 94, 90)


@dataclass(frozen=True)
class Pier:
    start: np.ndarray                   # (2,) world [m]
    end: np.ndarray                     # (2,)
    width_m: float = 3.0
    height_m: float = 1.0
    colour: Colour = PALETTE["wood"]


@dataclass(frozen=True)
class Building:
    polygon: np.ndarray
    height_m: float = 8.0
    colour: Colour = (170, 60, 45)
    roof_colour: Colour = (60, 60, 64)
    roof: str = "flat"                  # flat | gable
    roof_height_m: float = 3.0


@dataclass(frozen=True)
class Boat:
    position: np.ndarray                # (2,) world [m]
    heading: float = 0.0                # [rad]
    length_m: float = 9.0
    beam_m: float = 3.0
    freeboard_m: float = 0.9
    hull_colour: Colour = PALETTE["white"]
    deck_colour: Colour = (200, 196, 186)
    cabin_colour: Colour = (225, 225, 220)
    cabin_height_m: float = 1.3
    mast_m: float = 0.0                 # 0: motor boat, > 0: sailing boat mast height above deck


@dataclass(frozen=True)
class Buoy:
    position: np.ndarray
    radius_m: float = 0.4
    height_m: float = 0.8
    colour: Colour = PALETTE["orange"]


@dataclass(frozen=True)
class Hazard:
    """One anomaly in the scene.

    Attributes
    ----------
    kind : HazardKind
    position : ndarray, shape (2,)
        World [N, E] of the hazard's base [m]; its ground-truth point on the water plane.
    size_m : float
        fire: flame height; flag: flag height; mob: head-to-waterline height; sign: board width.
    elevation_m : float
        Height of the base above the waterline [m] (fire on a quay or deck, sign on a quay).
    facing : float or None
        Flag: the direction the fly points (wind) in {n}; sign: the direction the board faces.
        None: chosen so that the default pose sees it broadside.
    colour : colour
        flag: buoy colour; mob: lifejacket; sign: board colour; fire: smoke colour.
    text : str
        Sign text (``\\n`` for line breaks).
    arms_up : bool
        mob: arms raised and waving.
    smoke_height_m : float
        fire: height of the smoke plume above the flames [m].
    post_height_m : float
        sign: height of the board's lower edge above its base [m].
    """

    kind: HazardKind
    position: np.ndarray
    size_m: float
    elevation_m: float = 0.0
    facing: float | None = None
    colour: Colour = (0, 0, 0)
    text: str = ""
    arms_up: bool = True
    smoke_height_m: float = 14.0
    post_height_m: float = 1.5


@dataclass(frozen=True)
class GroundTruth:
    safe_side: SafeSide | None = None
    avoid_radius_m: float | None = None
    notes: str = ""


@dataclass(frozen=True, eq=False)
class Scene:
    """A loaded scene (immutable; compared and hashed by identity so renderers can cache it).

    ``pose`` is the default vessel pose [N, E, psi] with psi in radians. ``conditions`` are the weather
    and lighting (:mod:`lookout.scenes.conditions`), already folded into ``sky``, ``light``, ``haze`` and
    ``water``; ``clear_day`` keeps the values of the file without them.
    """

    name: str
    pose: np.ndarray
    camera: Camera = DEFAULT_CAMERA
    description: str = ""
    seed: int = 0
    sky: Sky = field(default_factory=Sky)
    water: Water = field(default_factory=Water)
    light: Light = field(default_factory=Light)
    haze: Haze = field(default_factory=Haze)
    skyline: Skyline | None = None
    quays: tuple = ()
    piers: tuple = ()
    buildings: tuple = ()
    boats: tuple = ()
    buoys: tuple = ()
    hazards: tuple = ()
    ground_truth: GroundTruth = field(default_factory=GroundTruth)
    source: str = "<memory>"
    conditions: Conditions = field(default_factory=Conditions)
    clear_day: "Scene | None" = None        # the scene before its conditions (None: they are a clear day)

    def hazard_positions(self) -> np.ndarray:
        """World positions (n_hazards, 2) [m] of the hazards, in file order."""
        if not self.hazards:
            return np.zeros((0, 2))
        return np.array([h.position for h in self.hazards], dtype=float)


# ----------------------------------------------------------------- parsing
_HAZARD_DEFAULTS = {
    # kind: (size_m, colour, smoke / post defaults)
    "fire": {"size_m": 3.0, "colour": (60, 58, 58)},
    "flag": {"size_m": 0.7, "colour": PALETTE["blue"]},
    "mob": {"size_m": 0.45, "colour": PALETTE["orange"]},
    "sign": {"size_m": 3.0, "colour": PALETTE["white"]},
}
_HAZARD_KEYS = {
    "fire": {"kind", "position", "size_m", "elevation_m", "colour", "smoke_height_m"},
    "flag": {"kind", "position", "size_m", "facing_deg", "colour"},
    "mob": {"kind", "position", "size_m", "colour", "arms_up"},
    "sign": {"kind", "position", "size_m", "elevation_m", "facing_deg", "colour", "text", "post_height_m"},
}


class _Ctx:
    def __init__(self, source):
        self.source = source

    def err(self, key, msg):
        return ConfigError(self.source, key, msg)

    def mapping(self, value, key, allowed):
        if not isinstance(value, Mapping):
            raise self.err(key, f"expected a mapping, got {value!r}")
        reject_unknown(value, allowed, self.source, f"{key}.")
        return value

    def list_of_maps(self, data, key):
        value = data.get(key, [])
        if value is None:
            return []
        if not isinstance(value, list):
            raise self.err(key, f"expected a list of mappings, got {value!r}")
        return value

    def num(self, m, key, prefix, default=None, **kw):
        if key not in m:
            if default is None:
                raise self.err(f"{prefix}{key}", "missing required field")
            return float(default)
        return as_float(m[key], f"{prefix}{key}", self.source, **kw)

    def point(self, m, key, prefix, required=True):
        if key not in m:
            if required:
                raise self.err(f"{prefix}{key}", "missing required field (expected [N, E] in metres)")
            return None
        return as_array(m[key], f"{prefix}{key}", (2,), self.source)

    def polygon(self, m, key, prefix):
        poly = as_array(require(m, key, self.source, prefix), f"{prefix}{key}", (None, 2), self.source)
        # finite, >= 3 points, non-zero area, not self-intersecting: a crossing outline has no inside for
        # the renderer, the contact model or the sensors
        return validate_polygon(poly, self.source, f"{prefix}{key}")

    def colour(self, m, key, prefix, default):
        if key not in m:
            return tuple(float(c) for c in default)
        return parse_colour(m[key], f"{prefix}{key}", self.source)

    def angle(self, m, key, prefix, default_deg=None):
        if key not in m:
            return None if default_deg is None else math.radians(default_deg)
        return math.radians(as_float(m[key], f"{prefix}{key}", self.source))

    def text(self, m, key, prefix, default=""):
        v = m.get(key, default)
        if not isinstance(v, str):
            raise self.err(f"{prefix}{key}", f"expected a string, got {v!r}")
        return v

    def boolean(self, m, key, prefix, default):
        v = m.get(key, default)
        if not isinstance(v, bool):
            raise self.err(f"{prefix}{key}", f"expected true or false, got {v!r}")
        return v


_TOP_KEYS = {"name", "description", "seed", "camera", "pose", "sky", "water", "light", "haze", "skyline",
             "quays", "piers", "buildings", "boats", "buoys", "hazards", "ground_truth", "weather", "lighting"}


def load_scene(path) -> Scene:
    """Load and check a scene file.

    Parameters
    ----------
    path : str or Path
        The YAML scene file. A camera calibration path inside it is relative to the file.

    Raises
    ------
    ConfigError
        Naming the file, the key and what was expected.
    """
    path = Path(path)
    try:
        st = path.stat()
        key = (str(path.resolve()), str(path), st.st_mtime_ns, st.st_size)
    except OSError:
        key = None                          # load_yaml names the file and the problem
    scene = _LOADED.get(key) if key is not None else None
    if scene is None:
        scene = scene_from_dict(load_yaml(path), source=str(path), base_dir=path.parent)
        if key is not None:
            # Scenes are frozen: the cases of a campaign on one worker share the file's Scene, and
            # with it its prepared renderer (lookout.scenes.render keeps one per Scene object)
            _LOADED[key] = scene
            while len(_LOADED) > _LOADED_MAX:
                _LOADED.pop(next(iter(_LOADED)))
    return scene


#: Scenes loaded from files, by (resolved path, path as given, mtime, size); a changed file is read again.
_LOADED: dict = {}
_LOADED_MAX = 32


def scene_from_dict(data: Mapping[str, Any], source: str = "<memory>", base_dir=None) -> Scene:
    """Build a :class:`Scene` from a mapping (the parsed YAML); see :func:`load_scene`."""
    c = _Ctx(source)
    if not isinstance(data, Mapping):
        raise c.err(None, f"expected a mapping at the top level, got {type(data).__name__}")
    reject_unknown(data, _TOP_KEYS, source)
    name = c.text(data, "name", "", default=None) if "name" in data else None
    if not name:
        raise c.err("name", "missing required field (expected a non-empty string)")
    seed = data.get("seed", 0)
    if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
        raise c.err("seed", f"expected a non-negative integer, got {seed!r}")

    pose_raw = as_array(require(data, "pose", source), "pose", (3,), source)
    pose = np.array([pose_raw[0], pose_raw[1], math.radians(pose_raw[2])])

    camera = _parse_camera(data.get("camera", "default"), c, base_dir)

    sky = Sky()
    if "sky" in data:
        m = c.mapping(data["sky"], "sky", {"zenith", "horizon"})
        sky = Sky(zenith=c.colour(m, "zenith", "sky.", sky.zenith), horizon=c.colour(m, "horizon", "sky.", sky.horizon))
    water = Water()
    if "water" in data:
        m = c.mapping(data["water"], "water", {"colour", "ripple_amplitude", "ripple_scale_m", "ripple_heading_deg",
                                               "reflectivity", "reflections"})
        water = Water(colour=c.colour(m, "colour", "water.", water.colour),
                      ripple_amplitude=c.num(m, "ripple_amplitude", "water.", water.ripple_amplitude, min_value=0, max_value=1),
                      ripple_scale_m=c.num(m, "ripple_scale_m", "water.", water.ripple_scale_m, positive=True),
                      ripple_heading=c.angle(m, "ripple_heading_deg", "water.", 0.0),
                      reflectivity=c.num(m, "reflectivity", "water.", water.reflectivity, min_value=0, max_value=2),
                      reflections=c.num(m, "reflections", "water.", water.reflections, min_value=0, max_value=1))
    light = Light()
    if "light" in data:
        m = c.mapping(data["light"], "light", {"sun_elevation_deg", "sun_azimuth_deg", "brightness", "ambient"})
        el = c.num(m, "sun_elevation_deg", "light.", math.degrees(light.sun_elevation), min_value=-10, max_value=90)
        light = Light(sun_elevation=math.radians(el),
                      sun_azimuth=c.angle(m, "sun_azimuth_deg", "light.", math.degrees(light.sun_azimuth)),
                      brightness=c.num(m, "brightness", "light.", light.brightness, positive=True, max_value=3),
                      ambient=c.num(m, "ambient", "light.", light.ambient, min_value=0, max_value=1))
    haze = Haze()
    if "haze" in data:
        m = c.mapping(data["haze"], "haze", {"colour", "visibility_m"})
        haze = Haze(colour=c.colour(m, "colour", "haze.", sky.horizon) if "colour" in m else None,
                    visibility_m=c.num(m, "visibility_m", "haze.", haze.visibility_m, positive=True))
    skyline = None
    if data.get("skyline") is not None:
        m = c.mapping(data["skyline"], "skyline", {"distance_m", "height_m", "colour"})
        d = Skyline()
        skyline = Skyline(distance_m=c.num(m, "distance_m", "skyline.", d.distance_m, positive=True),
                          height_m=c.num(m, "height_m", "skyline.", d.height_m, positive=True),
                          colour=c.colour(m, "colour", "skyline.", d.colour))

    quays = []
    for i, m in enumerate(c.list_of_maps(data, "quays")):
        p = f"quays[{i}]."
        m = c.mapping(m, p[:-1], {"polygon", "height_m", "colour", "wall_colour"})
        d = Quay(polygon=np.zeros((3, 2)))
        quays.append(Quay(polygon=c.polygon(m, "polygon", p), height_m=c.num(m, "height_m", p, d.height_m, positive=True),
                          colour=c.colour(m, "colour", p, d.colour), wall_colour=c.colour(m, "wall_colour", p, d.wall_colour)))
    piers = []
    for i, m in enumerate(c.list_of_maps(data, "piers")):
        p = f"piers[{i}]."
        m = c.mapping(m, p[:-1], {"start", "end", "width_m", "height_m", "colour"})
        d = Pier(start=np.zeros(2), end=np.zeros(2))
        start, end = c.point(m, "start", p), c.point(m, "end", p)
        if np.linalg.norm(end - start) < 0.5:
            raise c.err(f"{p}end", "expected a pier at least 0.5 m long (start and end coincide)")
        piers.append(Pier(start=start, end=end, width_m=c.num(m, "width_m", p, d.width_m, positive=True),
                          height_m=c.num(m, "height_m", p, d.height_m, positive=True),
                          colour=c.colour(m, "colour", p, d.colour)))
    buildings = []
    for i, m in enumerate(c.list_of_maps(data, "buildings")):
        p = f"buildings[{i}]."
        m = c.mapping(m, p[:-1], {"polygon", "height_m", "colour", "roof_colour", "roof", "roof_height_m"})
        d = Building(polygon=np.zeros((3, 2)))
        roof = c.text(m, "roof", p, "flat")
        if roof not in ("flat", "gable"):
            raise c.err(f"{p}roof", f"expected 'flat' or 'gable', got {roof!r}")
        poly = c.polygon(m, "polygon", p)
        if roof == "gable" and len(poly) != 4:
            raise c.err(f"{p}polygon", "a gable roof needs a 4-corner (rectangular) footprint")
        buildings.append(Building(polygon=poly, height_m=c.num(m, "height_m", p, d.height_m, positive=True),
                                  colour=c.colour(m, "colour", p, d.colour),
                                  roof_colour=c.colour(m, "roof_colour", p, d.roof_colour), roof=roof,
                                  roof_height_m=c.num(m, "roof_height_m", p, d.roof_height_m, min_value=0)))
    boats = []
    for i, m in enumerate(c.list_of_maps(data, "boats")):
        p = f"boats[{i}]."
        m = c.mapping(m, p[:-1], {"position", "heading_deg", "length_m", "beam_m", "freeboard_m", "hull_colour",
                                  "deck_colour", "cabin_colour", "cabin_height_m", "mast_m"})
        d = Boat(position=np.zeros(2))
        boats.append(Boat(position=c.point(m, "position", p), heading=c.angle(m, "heading_deg", p, 0.0),
                          length_m=c.num(m, "length_m", p, d.length_m, positive=True),
                          beam_m=c.num(m, "beam_m", p, d.beam_m, positive=True),
                          freeboard_m=c.num(m, "freeboard_m", p, d.freeboard_m, positive=True),
                          hull_colour=c.colour(m, "hull_colour", p, d.hull_colour),
                          deck_colour=c.colour(m, "deck_colour", p, d.deck_colour),
                          cabin_colour=c.colour(m, "cabin_colour", p, d.cabin_colour),
                          cabin_height_m=c.num(m, "cabin_height_m", p, d.cabin_height_m, min_value=0),
                          mast_m=c.num(m, "mast_m", p, d.mast_m, min_value=0)))
    buoys = []
    for i, m in enumerate(c.list_of_maps(data, "buoys")):
        p = f"buoys[{i}]."
        m = c.mapping(m, p[:-1], {"position", "radius_m", "height_m", "colour"})
        d = Buoy(position=np.zeros(2))
        buoys.append(Buoy(position=c.point(m, "position", p), radius_m=c.num(m, "radius_m", p, d.radius_m, positive=True),
                          height_m=c.num(m, "height_m", p, d.height_m, positive=True),
                          colour=c.colour(m, "colour", p, d.colour)))
    hazards = []
    for i, m in enumerate(c.list_of_maps(data, "hazards")):
        hazards.append(_parse_hazard(m, f"hazards[{i}]", c, pose))

    gt = GroundTruth()
    if data.get("ground_truth") is not None:
        m = c.mapping(data["ground_truth"], "ground_truth", {"safe_side", "avoid_radius_m", "notes"})
        side = m.get("safe_side")
        if side is not None:
            try:
                side = SafeSide(side)
            except ValueError:
                raise c.err("ground_truth.safe_side",
                            f"expected one of {[s.value for s in SafeSide]}, got {side!r}") from None
        avoid = m.get("avoid_radius_m")
        avoid = None if avoid is None else as_float(avoid, "ground_truth.avoid_radius_m", source, positive=True)
        gt = GroundTruth(safe_side=side, avoid_radius_m=avoid, notes=c.text(m, "notes", "ground_truth."))

    description = c.text(data, "description", "", "")
    scene = Scene(name=name, pose=pose, camera=camera, description=description, seed=seed, sky=sky, water=water,
                 light=light, haze=haze, skyline=skyline, quays=tuple(quays), piers=tuple(piers),
                 buildings=tuple(buildings), boats=tuple(boats), buoys=tuple(buoys), hazards=tuple(hazards),
                 ground_truth=gt, source=source)
    conditions = conditions_from(data, source)
    return scene if conditions.clear_day else apply_conditions(scene, conditions)


def _parse_camera(value, c: _Ctx, base_dir) -> Camera:
    if value is None or value == "default":
        return DEFAULT_CAMERA
    if isinstance(value, str):
        path = Path(value)
        if not path.is_absolute() and base_dir is not None:
            path = Path(base_dir) / path
        if not path.is_file():
            raise c.err("camera", f"calibration file {str(path)!r} not found (expected 'default', a path relative "
                                  "to the scene file, or an inline calibration mapping)")
        return Camera.from_yaml(path)
    if isinstance(value, Mapping):
        return Camera.from_dict(dict(value), source=f"{c.source} (camera)")
    raise c.err("camera", f"expected 'default', a calibration file path or a mapping, got {value!r}")


def _parse_hazard(m, key, c: _Ctx, pose) -> Hazard:
    if not isinstance(m, Mapping):
        raise c.err(key, f"expected a mapping, got {m!r}")
    kind = m.get("kind")
    if kind not in _HAZARD_KEYS:
        raise c.err(f"{key}.kind", f"expected one of {list(HAZARD_KINDS)}, got {kind!r}")
    reject_unknown(m, _HAZARD_KEYS[kind], c.source, f"{key}.")
    p = f"{key}."
    dflt = _HAZARD_DEFAULTS[kind]
    pos = c.point(m, "position", p)
    facing = c.angle(m, "facing_deg", p)
    if facing is None and kind in ("flag", "sign"):
        # broadside to the default pose: a sign faces the vessel; a flag flies across the line of sight
        bearing = math.atan2(pose[1] - pos[1], pose[0] - pos[0])
        facing = bearing if kind == "sign" else bearing + math.pi / 2
    text = c.text(m, "text", p, "KEEP OUT" if kind == "sign" else "")
    return Hazard(kind=HazardKind(kind), position=pos,
                  size_m=c.num(m, "size_m", p, dflt["size_m"], positive=True),
                  elevation_m=c.num(m, "elevation_m", p, 0.0, min_value=0.0),
                  facing=facing, colour=c.colour(m, "colour", p, dflt["colour"]), text=text,
                  arms_up=c.boolean(m, "arms_up", p, True),
                  smoke_height_m=c.num(m, "smoke_height_m", p, 14.0, min_value=0.0),
                  post_height_m=c.num(m, "post_height_m", p, 1.5, min_value=0.0))
