"""Scene objects as world-frame obstacles: polygons and circles the hull must not touch and the sensors see.

Every object a scene file places on or beside the water becomes one
:class:`Obstacle` in {n} ([N, E] [m]):

============ ========== ====================================================
kind         land       outline
============ ========== ====================================================
``quay``     yes        the quay polygon (land: touching it is a grounding)
``building`` yes        the building footprint (on land)
``pier``     no         the deck rectangle (start -> end, ``width_m``)
``boat``     no         the waterline outline the renderer draws (7 points);
                        ``hazard`` names a fire or sign it carries
``buoy``     no         a circle of ``radius_m``
``hazard``   no         a hazard standing in the water: a flag's buoy, the
                        person in the water (the foam ring), or a fire or
                        sign not carried by a boat, pier or quay (a circle
                        of half its size)
============ ========== ====================================================

Hazards carried by a boat, pier or quay add nothing (the carrier is the
obstacle; its ``hazard`` field says what burns on it). The skyline (distant
hills) is not an obstacle. Polygons are checked when the map is built
(finite, at least 3 points, non-zero area, not self-intersecting); a bad one
raises a :class:`~vessel_model.config.ConfigError` naming the scene file and
the key (``quays[2].polygon``).

:class:`ObstacleMap` keeps the edges of all polygons in flat arrays (start,
vector, outward normal, owner) and the circles as centres and radii, with a
bounding box per obstacle, for the vectorised clearance and ray casts.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from enum import Enum

import numpy as np

from vessel_model.config import ConfigError, as_array, as_float

from ..scenes.geometry import boat_outline, flag_buoy_radius_m, hazard_carrier, mob_radius_m, pier_outline
from ..scenes.schema import HazardKind, Scene
from .shapes import ccw, is_convex, validate_polygon

__all__ = ["ObstacleKind", "Obstacle", "ObstacleMap", "obstacles_from_scene", "LAND_KINDS"]


class ObstacleKind(str, Enum):
    """What an obstacle is (one vocabulary for events, sensors and reports)."""

    QUAY = "quay"
    BUILDING = "building"
    PIER = "pier"
    BOAT = "boat"
    BUOY = "buoy"
    HAZARD = "hazard"


#: Kinds that are land: touching them is a grounding, not a contact.
LAND_KINDS = frozenset({ObstacleKind.QUAY, ObstacleKind.BUILDING})


@dataclass(frozen=True)
class Obstacle:
    """One obstacle in {n}.

    Attributes
    ----------
    name : str
        Where it comes from in the scene file, e.g. ``boats[10]`` or ``hazards[0]``.
    kind : ObstacleKind
    polygon : ndarray, shape (n, 2), or None
        Positively oriented outline [N, E] [m]; None for a circle.
    centre : ndarray, shape (2,), or None
        Circle centre [N, E] [m]; None for a polygon.
    radius_m : float
        Circle radius [m] (0 for a polygon).
    hazard : str
        The hazard it carries or is (``"fire"``, ``"mob"``, ...), empty otherwise.
    convex : bool
        The polygon is convex (circles are).
    """

    name: str
    kind: ObstacleKind
    polygon: np.ndarray | None = None
    centre: np.ndarray | None = None
    radius_m: float = 0.0
    hazard: str = ""
    convex: bool = True

    @property
    def land(self) -> bool:
        """Touching it is a grounding."""
        return self.kind in LAND_KINDS

    @property
    def is_circle(self) -> bool:
        return self.polygon is None

    @property
    def label(self) -> str:
        """Short human label: ``boat (fire)``, ``quay``."""
        return f"{self.kind.value} ({self.hazard})" if self.hazard and self.kind is not ObstacleKind.HAZARD \
            else (self.hazard or self.kind.value)

    def bbox(self) -> np.ndarray:
        """[N_min, E_min, N_max, E_max] [m]."""
        if self.is_circle:
            r = self.radius_m
            return np.array([self.centre[0] - r, self.centre[1] - r, self.centre[0] + r, self.centre[1] + r])
        return np.concatenate([self.polygon.min(axis=0), self.polygon.max(axis=0)])


@dataclass(frozen=True, eq=False)
class ObstacleMap:
    """All obstacles of a scene with flat edge and circle arrays (built once, read every step).

    Attributes
    ----------
    obstacles : tuple of Obstacle
        Polygons first (in ``poly_index`` order), then circles.
    edge_a, edge_d : ndarray, shape (E, 2)
        Start and vector (end - start) of every polygon edge [m].
    edge_normal : ndarray, shape (E, 2)
        Outward unit normal of every edge.
    edge_owner : ndarray, shape (E,), int
        Index into ``obstacles`` of the edge's polygon.
    edge_starts : ndarray, shape (P,), int
        First edge of each polygon (edges are stored polygon by polygon).
    poly_index : ndarray, shape (P,), int
        Index into ``obstacles`` of each polygon.
    circle_centre : ndarray, shape (C, 2); circle_radius : ndarray, shape (C,)
    circle_index : ndarray, shape (C,), int
        Index into ``obstacles`` of each circle.
    bboxes : ndarray, shape (len(obstacles), 4)
        [N_min, E_min, N_max, E_max] of each obstacle [m].
    source : str
        The scene file (for messages).
    """

    obstacles: tuple
    edge_a: np.ndarray
    edge_d: np.ndarray
    edge_normal: np.ndarray
    edge_owner: np.ndarray
    edge_starts: np.ndarray
    poly_index: np.ndarray
    circle_centre: np.ndarray
    circle_radius: np.ndarray
    circle_index: np.ndarray
    bboxes: np.ndarray
    source: str = "<memory>"
    _by_name: dict = field(default_factory=dict, repr=False)

    @classmethod
    def build(cls, obstacles, source: str = "<memory>") -> "ObstacleMap":
        """Check and pack obstacles (polygons are validated and oriented; circles need a positive radius)."""
        polys, circles = [], []
        for o in obstacles:
            if not isinstance(o, Obstacle):
                raise ConfigError(source, None, f"expected Obstacle records, got {type(o).__name__}")
            if o.is_circle:
                c = as_array(o.centre, f"{o.name}.position", (2,), source)
                r = as_float(o.radius_m, f"{o.name}.radius_m", source, positive=True)
                circles.append(Obstacle(o.name, o.kind, None, c, r, o.hazard, True))
            else:
                p = ccw(validate_polygon(o.polygon, source, f"{o.name}.polygon"))
                polys.append(Obstacle(o.name, o.kind, p, None, 0.0, o.hazard, is_convex(p)))
        obs = tuple(polys + circles)
        a, d, owner, starts = [], [], [], []
        k = 0
        for i, o in enumerate(polys):
            p = o.polygon
            starts.append(k)
            a.append(p)
            d.append(np.roll(p, -1, axis=0) - p)
            owner.append(np.full(len(p), i))
            k += len(p)
        edge_a = np.concatenate(a) if a else np.zeros((0, 2))
        edge_d = np.concatenate(d) if d else np.zeros((0, 2))
        length = np.maximum(np.hypot(edge_d[:, 0], edge_d[:, 1]), 1e-300)
        # positive orientation: the interior is left of each edge, the outward normal (d_E, -d_N) / |d|
        normal = np.column_stack([edge_d[:, 1], -edge_d[:, 0]]) / length[:, None]
        n_p = len(polys)
        return cls(obstacles=obs, edge_a=edge_a, edge_d=edge_d, edge_normal=normal,
                   edge_owner=np.concatenate(owner).astype(np.intp) if owner else np.zeros(0, np.intp),
                   edge_starts=np.array(starts, dtype=np.intp), poly_index=np.arange(n_p, dtype=np.intp),
                   circle_centre=np.array([o.centre for o in circles]).reshape(-1, 2),
                   circle_radius=np.array([o.radius_m for o in circles], dtype=float),
                   circle_index=np.arange(n_p, n_p + len(circles), dtype=np.intp),
                   bboxes=np.array([o.bbox() for o in obs]).reshape(-1, 4), source=source,
                   _by_name={o.name: i for i, o in enumerate(obs)})

    def __len__(self) -> int:
        return len(self.obstacles)

    def index(self, name: str) -> int:
        """Index of the obstacle called ``name`` (``KeyError`` otherwise)."""
        return self._by_name[name]

    def __getitem__(self, i: int) -> Obstacle:
        return self.obstacles[i]


def obstacles_from_scene(scene: Scene) -> ObstacleMap:
    """Every obstacle of a scene (table in the module docstring), checked.

    Raises
    ------
    ConfigError
        A self-intersecting, degenerate or non-finite polygon, naming the scene file and key.
    """
    carried: dict = {}
    loose = []
    for i, h in enumerate(scene.hazards):
        where = hazard_carrier(scene, h)
        if where is None:
            loose.append((i, h))
        else:
            carried.setdefault(where, h.kind.value)
    obs = []
    for i, q in enumerate(scene.quays):
        obs.append(Obstacle(f"quays[{i}]", ObstacleKind.QUAY, q.polygon, hazard=carried.get(("quays", i), "")))
    for i, b in enumerate(scene.buildings):
        obs.append(Obstacle(f"buildings[{i}]", ObstacleKind.BUILDING, b.polygon))
    for i, p in enumerate(scene.piers):
        obs.append(Obstacle(f"piers[{i}]", ObstacleKind.PIER, pier_outline(p), hazard=carried.get(("piers", i), "")))
    for i, b in enumerate(scene.boats):
        obs.append(Obstacle(f"boats[{i}]", ObstacleKind.BOAT, boat_outline(b), hazard=carried.get(("boats", i), "")))
    for i, b in enumerate(scene.buoys):
        obs.append(Obstacle(f"buoys[{i}]", ObstacleKind.BUOY, centre=np.asarray(b.position, float),
                            radius_m=float(b.radius_m)))
    for i, h in loose:
        if h.kind is HazardKind.FLAG:
            r = flag_buoy_radius_m(h)
        elif h.kind is HazardKind.MOB:
            r = mob_radius_m(h)
        else:   # a fire or a sign standing in the water: half its size around its base
            r = 0.5 * h.size_m
        obs.append(Obstacle(f"hazards[{i}]", ObstacleKind.HAZARD, centre=np.asarray(h.position, float), radius_m=r,
                            hazard=h.kind.value))
    return ObstacleMap.build(obs, source=scene.source)
