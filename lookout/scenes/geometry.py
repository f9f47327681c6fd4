"""World-frame geometry of a scene: the static faces the renderer projects.

Everything here is in world NED {n} [m] with z down (heights above the
waterline are negative z). A scene becomes a list of :class:`SceneObject`
records, each with a drawing layer, a 2-D footprint for depth sorting and its
faces (planar polygons with a colour, an optional outward normal for
back-face culling and shading, and an optional texture). Billboards that must
face the camera (flames, smoke, the person in the water) are built per frame
by :func:`billboard_faces` from the camera's world position.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import cv2
import numpy as np

from .schema import Hazard, HazardKind, Scene

__all__ = ["Face", "Blob", "SceneObject", "build_objects", "billboard_faces", "Layer", "pier_outline", "boat_outline",
           "hazard_carrier", "flag_buoy_radius_m", "mob_radius_m"]


class Layer:
    """Drawing layers, back to front; within a layer, objects are drawn far to near."""

    SKYLINE = 0
    LAND_TOP = 1
    LAND = 2      # quay walls, buildings, hazards standing on land
    WATER = 3     # piers, boats, buoys, hazards on the water


@dataclass
class Face:
    """A planar polygon in {n}.

    Attributes
    ----------
    verts : ndarray, shape (n, 3)
        Vertices in {n} [m] (z down).
    colour : ndarray, shape (3,)
        Base RGB (0..255) before shading and haze.
    normal : ndarray, shape (3,) or None
        Outward unit normal in {n}; with ``cull`` the face is drawn only when the
        camera is on its outer side. None: unshaded (emissive or billboard).
    cull : bool
        Back-face culling on/off.
    texture : ndarray (h, w, 3) uint8 or None
        Image mapped onto a 4-vertex face (vertex order: top-left, top-right,
        bottom-right, bottom-left of the texture).
    emissive : bool
        Not shaded and little haze (flames).
    """

    verts: np.ndarray
    colour: np.ndarray
    normal: np.ndarray | None = None
    cull: bool = True
    texture: np.ndarray | None = None
    emissive: bool = False


@dataclass
class Blob:
    """A semi-transparent smoke puff: a sphere of ``radius`` [m] at ``centre`` in {n}."""

    centre: np.ndarray
    radius: float
    colour: np.ndarray
    alpha: float


@dataclass
class SceneObject:
    """One drawable thing: its layer, footprint (m, 2) in {n} for sorting, and its faces."""

    kind: str
    layer: int
    footprint: np.ndarray
    faces: list = field(default_factory=list)
    hazard_index: int | None = None
    sort_bias: float = 0.0
    occludes_water: bool = True
    group: int | None = None      # objects of one group are ordered by distance only (quay walls: -1)
    # hazards only
    hazard: Hazard | None = None
    elevation: float = 0.0        # base height above the waterline [m]
    rng_seed: int = 0             # flame and smoke shapes
    extent: tuple = (0.0, 0.0)    # (horizontal radius, top above the waterline) [m] for screen boxes


# ------------------------------------------------------------------ helpers
def _ccw(poly):
    """The polygon (n, 2) in (N, E) ordered with positive signed area."""
    a = np.sum(poly[:, 0] * np.roll(poly[:, 1], -1) - np.roll(poly[:, 0], -1) * poly[:, 1])
    return poly if a > 0 else poly[::-1].copy()


def _outward(p0, p1):
    """Outward horizontal normal of edge p0->p1 of a positively oriented polygon."""
    d = p1 - p0
    n = np.array([d[1], -d[0], 0.0])
    return n / (np.linalg.norm(n) + 1e-12)


def _wall(p0, p1, z_bottom, z_top, colour, normal=None, cull=True):
    v = np.array([[p0[0], p0[1], z_top], [p1[0], p1[1], z_top], [p1[0], p1[1], z_bottom], [p0[0], p0[1], z_bottom]])
    return Face(v, np.asarray(colour, float), normal if normal is not None else _outward(p0, p1), cull)


def _flat(poly, z, colour, up=True, cull=True):
    v = np.column_stack([poly, np.full(len(poly), z)])
    n = np.array([0.0, 0.0, -1.0 if up else 1.0])
    return Face(v, np.asarray(colour, float), n, cull)


def _prism(poly, z_bottom, z_top, side_colour, top_colour):
    """Faces of a vertical prism over the footprint ``poly`` (n, 2); z down, z_top < z_bottom."""
    poly = _ccw(np.asarray(poly, float))
    faces = [_wall(poly[i], poly[(i + 1) % len(poly)], z_bottom, z_top, side_colour) for i in range(len(poly))]
    faces.append(_flat(poly, z_top, top_colour))
    return faces


def _rect(centre, heading, length, width):
    """Corners (4, 2) of a rectangle centred at ``centre`` with its length along ``heading``."""
    c, s = math.cos(heading), math.sin(heading)
    ax, ay = np.array([c, s]), np.array([-s, c])
    hl, hw = length / 2, width / 2
    return np.array([centre + hl * ax + hw * ay, centre + hl * ax - hw * ay,
                     centre - hl * ax - hw * ay, centre - hl * ax + hw * ay])


def _circle(centre, r, n=12):
    a = np.linspace(0, 2 * np.pi, n, endpoint=False)
    return np.column_stack([centre[0] + r * np.cos(a), centre[1] + r * np.sin(a)])


def _inside(poly, pt):
    return cv2.pointPolygonTest(np.asarray(poly, np.float32).reshape(-1, 1, 2), (float(pt[0]), float(pt[1])), False) >= 0


def _split_segment(p0, p1, max_len):
    n = max(1, int(math.ceil(np.linalg.norm(p1 - p0) / max_len)))
    t = np.linspace(0, 1, n + 1)
    return [(p0 + (p1 - p0) * t[i], p0 + (p1 - p0) * t[i + 1]) for i in range(n)]


def shade(colour, normal, light, two_sided=False):
    """Lambert shading of an RGB colour for a face normal in {n} under the scene's sun."""
    sun = np.array([math.cos(light.sun_elevation) * math.cos(light.sun_azimuth),
                    math.cos(light.sun_elevation) * math.sin(light.sun_azimuth),
                    -math.sin(light.sun_elevation)])
    if normal is None:
        k = light.ambient + (1 - light.ambient) * 0.55
    else:
        cos = float(np.dot(normal, sun))
        k = light.ambient + (1 - light.ambient) * (abs(cos) if two_sided else max(0.0, cos))
    return np.clip(np.asarray(colour, float) * k * light.brightness, 0, 255)


# ------------------------------------------------------------- text texture
def sign_texture(text: str, board_colour) -> np.ndarray:
    """RGB texture (h, w, 3) of a keep-out sign: red border, red warning band, dark text."""
    w, h = 480, 240
    tex = np.empty((h, w, 3), np.uint8)
    tex[:] = np.asarray(board_colour, np.uint8)
    red = (200, 20, 20)
    cv2.rectangle(tex, (0, 0), (w - 1, h - 1), red, 18)
    cv2.rectangle(tex, (9, 9), (w - 10, 70), red, -1)
    _centred(tex, "DANGER", (w // 2, 40), 1.5, (255, 255, 255), 4)
    lines = [ln for ln in text.upper().split("\n") if ln.strip()] or ["KEEP OUT"]
    avail = h - 95
    step = avail / len(lines)
    for i, ln in enumerate(lines):
        scale = 1.9 if len(lines) == 1 else 1.4
        (tw, th), _ = cv2.getTextSize(ln, cv2.FONT_HERSHEY_DUPLEX, scale, 5)
        scale *= min(1.0, (w - 50) / max(tw, 1))
        _centred(tex, ln, (w // 2, int(80 + step * (i + 0.5))), scale, (20, 20, 20), 5)
    return tex


def _centred(img, text, centre, scale, colour, thick):
    (tw, th), _ = cv2.getTextSize(text, cv2.FONT_HERSHEY_DUPLEX, scale, thick)
    cv2.putText(img, text, (int(centre[0] - tw / 2), int(centre[1] + th / 2)), cv2.FONT_HERSHEY_DUPLEX, scale,
                colour, thick, cv2.LINE_AA)


# ------------------------------------------------------------ outlines
def pier_outline(p) -> np.ndarray:
    """Footprint (4, 2) of a pier in {n} [m], positively oriented (the rectangle the renderer draws)."""
    d = p.end - p.start
    L = float(np.linalg.norm(d))
    heading = math.atan2(d[1], d[0])
    return _ccw(_rect((p.start + p.end) / 2, heading, L, p.width_m))


def boat_outline(b) -> np.ndarray:
    """Waterline outline (7, 2) of a moored boat in {n} [m]: a pointed bow and a transom (as drawn)."""
    L, B = b.length_m, b.beam_m
    c, s = math.cos(b.heading), math.sin(b.heading)
    R = np.array([[c, -s], [s, c]])
    local = np.array([[L / 2, 0.0], [L * 0.28, B / 2], [-L * 0.42, B / 2 * 0.96], [-L / 2, B / 2 * 0.85],
                      [-L / 2, -B / 2 * 0.85], [-L * 0.42, -B / 2 * 0.96], [L * 0.28, -B / 2]])
    return local @ R.T + b.position


def flag_buoy_radius_m(h: Hazard) -> float:
    """Radius [m] of the buoy that carries a diver-down flag (fixed by the drawing, not by ``size_m``)."""
    return _FLAG_BUOY_RADIUS_M


def mob_radius_m(h: Hazard) -> float:
    """Radius [m] of the person in the water's footprint: the ring of foam drawn around them."""
    return 0.55 * h.size_m / 0.45


def hazard_carrier(scene: Scene, h: Hazard):
    """What a hazard stands on: ``("boats", i)``, ``("piers", i)``, ``("quays", i)`` or None (the water).

    Boats and piers first (a deck over the water), then quays, as the renderer places fires and signs.
    """
    pos = np.asarray(h.position, float)
    for i, b in enumerate(scene.boats):
        if _inside(boat_outline(b), pos):
            return "boats", i
    for i, p in enumerate(scene.piers):
        if _inside(pier_outline(p), pos):
            return "piers", i
    for i, q in enumerate(scene.quays):
        if _inside(q.polygon, pos):
            return "quays", i
    return None


_FLAG_BUOY_RADIUS_M = 0.38


# ------------------------------------------------------------------ builders
def build_objects(scene: Scene) -> list[SceneObject]:
    """All objects of ``scene`` with their static faces (world NED)."""
    rng = np.random.default_rng(scene.seed + 1009)
    light = scene.light
    objs: list[SceneObject] = []

    if scene.skyline is not None:
        objs.extend(_skyline(scene, rng))

    for q in scene.quays:
        poly = _ccw(q.polygon)
        top = _flat(poly, -q.height_m, q.colour)
        objs.append(SceneObject("quay", Layer.LAND_TOP, poly, [top]))
        for i in range(len(poly)):
            p0, p1 = poly[i], poly[(i + 1) % len(poly)]
            # segments only for distance haze; walls are never ordered against each other (group -1)
            for a, b in _split_segment(p0, p1, 40.0):
                face = _wall(a, b, 0.0, -q.height_m, q.wall_colour, _outward(p0, p1))
                objs.append(SceneObject("quay_wall", Layer.LAND, np.array([a, b]), [face], group=-1))
                # dark fender strip / tide line at the waterline
                strip = _wall(a, b, 0.0, -min(0.35, q.height_m * 0.3), np.asarray(q.wall_colour) * 0.45,
                              _outward(p0, p1))
                strip.verts[:, :2] += _outward(p0, p1)[:2] * 0.02
                face_list = objs[-1].faces
                face_list.append(strip)

    for b in scene.buildings:
        objs.append(_building(b))

    pier_objs = []
    for p in scene.piers:
        side = np.asarray(p.colour) * 0.7
        rect = pier_outline(p)
        faces = [_wall(rect[i], rect[(i + 1) % 4], 0.0, -p.height_m, side) for i in range(4)]
        faces.append(_flat(rect, -p.height_m, p.colour))
        objs.append(SceneObject("pier", Layer.WATER, rect, faces))
        pier_objs.append((p.height_m, objs[-1]))

    boat_objs = []
    for b in scene.boats:
        o = _boat(b)
        objs.append(o)
        boat_objs.append((b.freeboard_m, o))

    for b in scene.buoys:
        faces = _prism(_circle(b.position, b.radius_m, 10), 0.0, -b.height_m, b.colour, np.asarray(b.colour) * 1.1)
        objs.append(SceneObject("buoy", Layer.WATER, _circle(b.position, b.radius_m, 6), faces))

    for i, h in enumerate(scene.hazards):
        objs.append(_hazard(scene, i, h, boat_objs + pier_objs, rng))

    # shade static faces once (they do not depend on the pose)
    for o in objs:
        for f in o.faces:
            if not f.emissive:
                f.colour = shade(f.colour, f.normal, light, two_sided=not f.cull)
    return objs


def _skyline(scene: Scene, rng) -> list[SceneObject]:
    """Two rings of distant hills around the basin: a far, higher, paler ridge and the given one."""
    sk = scene.skyline
    pts = [q.polygon for q in scene.quays] + [scene.pose[None, :2]]
    centre = np.concatenate(pts).mean(axis=0)
    haze = np.asarray(scene.haze.colour if scene.haze.colour is not None else scene.sky.horizon, float)
    n = 96
    az = np.linspace(0, 2 * np.pi, n + 1)
    objs = []
    for dist_k, height_k, pale in ((1.8, 1.5, 0.45), (1.0, 1.0, 0.0)):
        # smooth random hill profile: a few low harmonics with seeded phases
        prof = np.zeros(n + 1)
        for k, amp in ((1, 0.35), (2, 0.25), (3, 0.2), (5, 0.12), (9, 0.08), (17, 0.05), (31, 0.025)):
            prof += amp * np.cos(k * az + rng.uniform(0, 2 * np.pi))
        heights = sk.height_m * height_k * np.clip(0.55 + prof, 0.15, 1.3)
        R = sk.distance_m * dist_k
        ring = np.column_stack([centre[0] + R * np.cos(az), centre[1] + R * np.sin(az)])
        base = np.asarray(sk.colour, float) * (1 - pale) + haze * pale
        per = 8     # one strip polygon (its top follows the profile) per 8 segments (30 deg)
        for i0 in range(0, n, per):
            idx = np.arange(i0, i0 + per + 1)
            top = np.column_stack([ring[idx], -heights[idx]])
            bottom = np.column_stack([ring[idx[::-1]], np.full(len(idx), 5.0)])
            col = base * (0.94 + 0.12 * rng.random())
            objs.append(SceneObject("skyline", Layer.SKYLINE, ring[[i0, i0 + per]],
                                    [Face(np.vstack([top, bottom]), col, None, False)]))
    return objs


def _building(b) -> SceneObject:
    poly = _ccw(b.polygon)
    h = b.height_m
    faces = []
    for i in range(len(poly)):
        faces.append(_wall(poly[i], poly[(i + 1) % len(poly)], 0.0, -h, b.colour))
    if b.roof == "flat" or b.roof_height_m <= 0:
        faces.append(_flat(poly, -h, b.roof_colour))
    else:
        # ridge along the longer pair of edges
        e = [np.linalg.norm(poly[(i + 1) % 4] - poly[i]) for i in range(4)]
        s = 0 if e[0] + e[2] >= e[1] + e[3] else 1
        a0, a1, b0, b1 = poly[s], poly[(s + 1) % 4], poly[(s + 2) % 4], poly[(s + 3) % 4]
        r0, r1 = (b1 + a0) / 2, (a1 + b0) / 2   # ridge ends over the short edges
        zt, zr = -h, -h - b.roof_height_m
        for quad in ((a0, a1, r1, r0), (b0, b1, r0, r1)):
            v = np.array([[quad[0][0], quad[0][1], zt], [quad[1][0], quad[1][1], zt],
                          [quad[2][0], quad[2][1], zr], [quad[3][0], quad[3][1], zr]])
            n = np.cross(v[1] - v[0], v[3] - v[0])
            n = n / np.linalg.norm(n)
            if n[2] > 0:   # roof normals point up (-z in NED)
                n = -n
            faces.append(Face(v, np.asarray(b.roof_colour, float), n, True))
        for p, q, r in ((a1, b0, r1), (b1, a0, r0)):   # gable triangles
            v = np.array([[p[0], p[1], zt], [q[0], q[1], zt], [r[0], r[1], zr]])
            faces.append(Face(v, np.asarray(b.colour, float), _outward(p, q), True))
    # windows: one dark ribbon per floor on every wall (slightly proud of the wall)
    for i in range(len(poly)):
        p0, p1 = poly[i], poly[(i + 1) % len(poly)]
        L = np.linalg.norm(p1 - p0)
        if L < 4.0:
            continue
        n = _outward(p0, p1)
        a = p0 + (p1 - p0) * (1.5 / L) + n[:2] * 0.03
        c = p1 - (p1 - p0) * (1.5 / L) + n[:2] * 0.03
        for floor in range(max(1, int(h // 3.2))):
            z0 = -(1.1 + floor * 3.2)
            z1 = z0 - 1.2
            if z1 < -h + 0.4:
                break
            faces.append(_wall(a, c, z0, z1, (52, 60, 72), n))
    return SceneObject("building", Layer.LAND, poly, faces)


def _boat(b) -> SceneObject:
    L, B = b.length_m, b.beam_m
    c, s = math.cos(b.heading), math.sin(b.heading)
    R = np.array([[c, -s], [s, c]])
    hull = boat_outline(b)
    fb = b.freeboard_m
    faces = _prism(hull, 0.0, -fb, b.hull_colour, b.deck_colour)
    # a coloured sheer stripe below the gunwale
    hull_ccw = _ccw(hull)
    for i in range(len(hull_ccw)):
        p0, p1 = hull_ccw[i], hull_ccw[(i + 1) % len(hull_ccw)]
        n = _outward(p0, p1)
        f = _wall(p0 + n[:2] * 0.02, p1 + n[:2] * 0.02, -fb * 0.25, -fb * 0.05,
                  np.asarray(b.hull_colour) * 0.35 + np.array([0, 20, 60]) * 0.3, n)
        faces.append(f)
    if b.cabin_height_m > 0:
        cab = _rect(b.position + R @ np.array([-0.08 * L, 0.0]), b.heading, 0.36 * L, 0.72 * B)
        faces += _prism(cab, -fb, -fb - b.cabin_height_m, b.cabin_colour, np.asarray(b.cabin_colour) * 0.95)
        cab_ccw = _ccw(cab)
        for i in range(4):   # window band
            p0, p1 = cab_ccw[i], cab_ccw[(i + 1) % 4]
            n = _outward(p0, p1)
            a = p0 + (p1 - p0) * 0.1 + n[:2] * 0.02
            e = p0 + (p1 - p0) * 0.9 + n[:2] * 0.02
            zt = -fb - b.cabin_height_m * 0.85
            faces.append(_wall(a, e, -fb - b.cabin_height_m * 0.4, zt, (40, 50, 62), n))
    if b.mast_m > 0:
        mp = b.position + R @ np.array([0.12 * L, 0.0])
        faces += _prism(_rect(mp, b.heading, 0.14, 0.14), -fb, -fb - b.mast_m, (215, 215, 215), (215, 215, 215))
    return SceneObject("boat", Layer.WATER, hull, faces)


def _hazard(scene: Scene, idx: int, h: Hazard, carriers, rng) -> SceneObject:
    """A hazard object; fires and signs standing on a boat, pier or quay take its deck height."""
    pos = np.asarray(h.position, float)
    on_quay = next((q for q in scene.quays if _inside(q.polygon, pos)), None)
    on_boat = next(((hgt, o) for hgt, o in carriers if _inside(o.footprint, pos)), None)
    elev = h.elevation_m
    if h.kind in (HazardKind.FIRE, HazardKind.SIGN) and elev == 0.0:
        if on_boat is not None:
            elev = on_boat[0]
        elif on_quay is not None:
            elev = on_quay.height_m
    layer = Layer.LAND if on_quay is not None else Layer.WATER
    footprint = _circle(pos, 0.3, 6)
    bias = 0.0
    if on_boat is not None:
        footprint = on_boat[1].footprint
        bias = -0.05        # draw right after the boat it stands on
    obj = SceneObject(f"hazard:{h.kind.value}", layer, footprint, [], hazard_index=idx, sort_bias=bias)
    obj.elevation = elev
    obj.hazard = h
    obj.rng_seed = int(scene.seed * 7919 + idx * 104729) % (2 ** 31)
    # conservative extent for screen boxes: (horizontal radius, top above the waterline) [m]
    if h.kind is HazardKind.FIRE:
        obj.extent = (h.size_m + 0.9 * h.smoke_height_m, elev + h.size_m + 1.5 * h.smoke_height_m)
    elif h.kind is HazardKind.MOB:
        obj.extent = (1.0 * h.size_m / 0.45, 1.2 * h.size_m / 0.45)
    elif h.kind is HazardKind.FLAG:
        obj.extent = (1.6 * h.size_m + 0.5, 1.2 + h.size_m)
    else:
        obj.extent = (h.size_m, elev + h.post_height_m + 0.6 * h.size_m)
    if h.kind is HazardKind.FLAG:
        obj.faces = _flag_faces(h)
    elif h.kind is HazardKind.SIGN:
        obj.faces = _sign_faces(h, elev)
    elif h.kind is HazardKind.MOB:
        ring = _circle(pos, mob_radius_m(h), 14)
        obj.faces = [Face(np.column_stack([ring, np.full(len(ring), -0.01)]), np.array([205.0, 215, 220]),
                          np.array([0.0, 0, -1]), True)]
    # fire: billboards only (billboard_faces)
    return obj


def _flag_faces(h: Hazard) -> list[Face]:
    pos = np.asarray(h.position, float)
    r_buoy, h_buoy = _FLAG_BUOY_RADIUS_M, 0.55
    faces = _prism(_circle(pos, r_buoy, 12), 0.0, -h_buoy, h.colour, np.asarray(h.colour) * 1.05)
    # white band around the buoy
    ring = _ccw(_circle(pos, r_buoy + 0.01, 12))
    for i in range(len(ring)):
        p0, p1 = ring[i], ring[(i + 1) % len(ring)]
        faces.append(_wall(p0, p1, -h_buoy * 0.45, -h_buoy * 0.7, (235, 235, 235)))
    pole_top = h_buoy + 0.55 + h.size_m
    faces += _prism(_rect(pos, 0.0, 0.06, 0.06), -h_buoy, -pole_top, (60, 60, 60), (60, 60, 60))
    # the flag: an alpha flag (white hoist, blue swallow-tailed fly), double-sided
    fh = h.size_m
    fw = 1.5 * fh
    d = np.array([math.cos(h.facing), math.sin(h.facing)])
    top, bot = -pole_top + 0.02, -pole_top + 0.02 + fh

    def q(t, z):
        p = pos + d * t
        return [p[0], p[1], z]

    normal = np.array([-d[1], d[0], 0.0])
    white = Face(np.array([q(0.03, top), q(fw / 2, top), q(fw / 2, bot), q(0.03, bot)]),
                 np.array([245.0, 245, 245]), normal, False)
    blue = Face(np.array([q(fw / 2, top), q(fw, top), q(fw * 0.72, (top + bot) / 2), q(fw, bot), q(fw / 2, bot)]),
                np.array(list(map(float, (20, 55, 175)))), normal, False)
    return faces + [white, blue]


def _sign_faces(h: Hazard, elev: float) -> list[Face]:
    pos = np.asarray(h.position, float)
    w = h.size_m
    bh = 0.5 * w
    facing = np.array([math.cos(h.facing), math.sin(h.facing)])
    across = np.array([-facing[1], facing[0]])
    z0 = -elev
    zb = z0 - h.post_height_m            # board lower edge
    zt = zb - bh
    faces = []
    for sgn in (-0.35, 0.35):
        pp = pos + across * sgn * w
        faces += _prism(_rect(pp, h.facing, 0.12, 0.12), z0, zt + 0.1, (90, 90, 95), (90, 90, 95))
    c = pos + facing * 0.1
    tl, tr = c - across * w / 2, c + across * w / 2   # seen from the front, +across is to the viewer's left
    # front: viewer looks along -facing; the viewer's right is -across
    fl, fr = c + across * w / 2, c - across * w / 2
    front = Face(np.array([[fl[0], fl[1], zt], [fr[0], fr[1], zt], [fr[0], fr[1], zb], [fl[0], fl[1], zb]]),
                 np.asarray(h.colour, float), np.array([facing[0], facing[1], 0.0]), True,
                 texture=sign_texture(h.text, h.colour))
    back = Face(np.array([[tl[0], tl[1], zt], [tr[0], tr[1], zt], [tr[0], tr[1], zb], [tl[0], tl[1], zb]]) -
                np.array([facing[0], facing[1], 0.0]) * 0.05,
                np.array([120.0, 120, 125]), np.array([-facing[0], -facing[1], 0.0]), True)
    return faces + [back, front]


# ---------------------------------------------------------------- billboards
def _flame_outline(rng, width, height, n_tongues):
    """Flame polygon (k, 2) in billboard coords (across [m], up [m])."""
    xs = np.linspace(-width / 2, width / 2, 2 * n_tongues + 1)
    pts = [(-width / 2, 0.0)]
    for i in range(1, len(xs) - 1):
        if i % 2 == 1:   # tongue tip
            centre = 1 - abs(xs[i]) / (width / 2)
            tip = height * (0.45 + 0.55 * centre) * rng.uniform(0.75, 1.1)
            pts.append((xs[i] + rng.uniform(-0.1, 0.1) * width / n_tongues, tip))
        else:            # notch between tongues
            pts.append((xs[i], height * rng.uniform(0.2, 0.45) * (1 - abs(xs[i]) / width)))
    pts.append((width / 2, 0.0))
    return np.array(pts)


def billboard_faces(obj: SceneObject, cam_n: np.ndarray, light) -> tuple[list, list]:
    """Per-frame camera-facing faces and smoke blobs of a hazard object.

    Parameters
    ----------
    obj : SceneObject
        A hazard object (``obj.hazard`` set).
    cam_n : ndarray, shape (3,)
        The camera position in {n} [m].

    Returns
    -------
    faces : list of Face
    blobs : list of Blob
    """
    h = obj.hazard
    pos = np.asarray(h.position, float)
    if h.kind not in (HazardKind.FIRE, HazardKind.MOB):
        return [], []
    look = pos - cam_n[:2]
    dist = float(np.linalg.norm(look)) + 1e-9
    right = np.array([-look[1], look[0]]) / dist      # viewer's right, horizontal
    toward = -look / dist                             # from the hazard to the camera
    z0 = -obj.elevation
    rng = np.random.default_rng(obj.rng_seed)

    def bb(pts2, offset=0.0):
        p = pos[None, :] + pts2[:, :1] * right[None, :] + toward[None, :] * offset
        return np.column_stack([p, z0 - pts2[:, 1]])

    faces, blobs = [], []
    if h.kind is HazardKind.FIRE:
        H = h.size_m
        W = 0.8 * H
        dark = np.array([140.0, 40, 20])
        faces.append(Face(bb(np.array([[-W * 0.55, 0], [W * 0.55, 0], [W * 0.5, 0.12 * H], [-W * 0.5, 0.12 * H]]), 0.0),
                          dark * 0.5, None, False, emissive=True))
        for scale, colour, off in ((1.0, (205, 55, 15), 0.02), (0.72, (245, 130, 20), 0.04),
                                   (0.45, (255, 205, 70), 0.06), (0.22, (255, 245, 190), 0.08)):
            outline = _flame_outline(rng, W * scale * 1.05, H * scale, 5 if scale > 0.5 else 3)
            faces.append(Face(bb(outline, off), np.array(colour, float), None, False, emissive=True))
        # smoke: puffs rising and drifting downwind, growing and fading with height
        drift = np.array([math.cos(scene_wind(h)), math.sin(scene_wind(h))])
        n = 22
        for k in range(n):
            t = (k + 0.5) / n
            hgt = H * 0.75 + t * h.smoke_height_m
            c = pos + drift * (t ** 1.4) * h.smoke_height_m * 0.9 + right * rng.uniform(-0.5, 0.5) * H * (0.3 + t)
            r = (0.3 * H + t * 0.4 * h.smoke_height_m) * rng.uniform(0.8, 1.15)
            col = np.asarray(h.colour, float) * (0.75 + 0.75 * t) * light.brightness
            blobs.append(Blob(np.array([c[0], c[1], z0 - hgt]), r, np.clip(col, 0, 255), 0.8 * (1 - 0.55 * t)))
    else:  # MOB: head, shoulders in a lifejacket, raised arms
        k = h.size_m / 0.45
        skin = shade((222, 178, 150), None, light)
        jacket = shade(h.colour, None, light)
        sleeve = shade((45, 48, 70), None, light)
        if h.arms_up:
            for sgn in (-1, 1):
                arm = np.array([[sgn * 0.16, 0.12], [sgn * 0.26, 0.10], [sgn * 0.44, 0.78], [sgn * 0.35, 0.80]]) * k
                faces.append(Face(bb(arm, 0.01), sleeve, None, False))
                hand = np.column_stack([sgn * 0.40 + 0.06 * np.cos(np.linspace(0, 2 * np.pi, 8)),
                                        0.84 + 0.06 * np.sin(np.linspace(0, 2 * np.pi, 8))]) * k
                faces.append(Face(bb(hand, 0.02), skin, None, False))
        a = np.linspace(0, np.pi, 12)
        dome = np.column_stack([0.27 * np.cos(a), 0.2 * np.sin(a)]) * k
        faces.append(Face(bb(dome, 0.03), jacket, None, False))
        collar = np.column_stack([0.11 * np.cos(a), 0.07 * np.sin(a) + 0.17]) * k
        faces.append(Face(bb(collar, 0.04), jacket * 0.8, None, False))
        c = np.linspace(0, 2 * np.pi, 14)
        head = np.column_stack([0.1 * np.cos(c), 0.12 * np.sin(c) + 0.32]) * k
        faces.append(Face(bb(head, 0.05), skin, None, False))
        hair = np.column_stack([0.105 * np.cos(a), 0.09 * np.sin(a) + 0.35]) * k
        faces.append(Face(bb(hair, 0.06), shade((60, 40, 25), None, light), None, False))
    return faces, blobs


def scene_wind(h: Hazard) -> float:
    """Direction [rad] the smoke drifts (seeded by the hazard position, fixed per scene)."""
    return float((h.position[0] * 0.37 + h.position[1] * 0.11) % (2 * np.pi))
