"""Procedural street scenes of the synthetic benchmark (v2): what is where, as a pure function of a seed.

Frame: nuScenes LiDAR (x right, y forward, z up); the ego sits at the origin looking along +y.

Layouts vary so that what lies in one camera's sector cannot be guessed from the others:
``street`` (a straight road at a jittered heading), ``curve`` (the road is an arc of radius 25-150 m,
bending either way), ``junction`` (a second road crosses at 50-130°, or ends in a T, ahead of or
behind the ego), ``lot`` (the ego drives down an aisle of a parking lot between rows of parked cars)
and ``open`` (a road through open land). Each side of each road independently gets buildings,
a wall, a park, a parked row or nothing, so one-sided streets and empty verges are common; traffic
drives in both directions, ahead of *and* behind the ego; pedestrians, cyclists, cones, barriers,
trees and poles are scattered along the kerbs.

The ground is not one flat layer: per scene the road surface sits at a random height with a slope of
up to 6 % in a random direction (in the LiDAR frame, so the ego's own pitch/roll is included) and
gentle hills (two waves of 40-120 m, up to +-1.2 m, zero under the ego); sidewalks and grass verges
rise above it by a per-scene kerb height; grassy mounds and embankments stand on open land. The rig's pitch/roll jitter
is applied to the calibration by ``m2occ.model.data.synth`` (the cameras, not the ground, move).

Objects are boxes and ellipsoids with colours drawn from overlapping palettes (a red thing may be a
car, a bus, a building or a barrier), so a class is not decidable from colour alone.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from m2occ.model.network.config import CLASS_NAMES

C = {name: i for i, name in enumerate(CLASS_NAMES)}
GROUND_Z = -1.84  # nominal LiDAR height above the road in nuScenes
PC_RANGE = (-50.0, -50.0, -5.0, 50.0, 50.0, 3.0)
GRID = (200, 200, 16)
VOXEL = 0.5
LAYOUTS = ("street", "curve", "junction", "lot", "open")
LAYOUT_P = (0.3, 0.2, 0.3, 0.1, 0.1)
# Ground classes raised to kerb level (the rest sit at road level).
RAISED = (C["sidewalk"], C["terrain"])
OBJECT_CLASSES = tuple(range(1, 11))
# What lines each side of a road, drawn independently per side (so one-sided streets are common).
SIDE_KINDS = ("buildings", "wall", "park", "hedge", "parked", "open")
SIDE_P_STREET = (0.58, 0.08, 0.1, 0.1, 0.08, 0.06)
SIDE_P_OPEN = (0.08, 0.05, 0.3, 0.07, 0.1, 0.4)


@dataclass
class Prim:
    """A box (kind 0) or an ellipsoid (kind 1): centre, half sizes, yaw about z, class, colour, texture."""

    kind: int
    center: np.ndarray
    half: np.ndarray
    yaw: float
    label: int
    color: np.ndarray
    texture: int = 0  # 0 plain, 1 windows, 2 stripes, 3 noise
    tex_scale: float = 1.0

    def rotation(self) -> np.ndarray:
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


@dataclass
class Road:
    """A road: ``kind`` "line" (infinite), "ray" (a half-line starting at ``origin``) or "arc".

    line / ray: ``origin`` a point on it, ``angle`` its direction. arc: ``center``, ``radius``,
    ``angle`` = polar angle of the point nearest the ego, ``turn`` = +1 (counter-clockwise along
    increasing arc length) or -1; ``span`` limits the arc to +-span/radius radians around that point.
    """

    kind: str
    half: float
    walk: float  # sidewalk width on both sides (0: no sidewalk)
    origin: np.ndarray = field(default_factory=lambda: np.zeros(2))
    angle: float = math.pi / 2
    center: np.ndarray = field(default_factory=lambda: np.zeros(2))
    radius: float = 0.0
    turn: int = 1
    span: float = 120.0

    def coords(self, x: np.ndarray, y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(u, v): signed lateral offset (left of the direction of travel > 0) and arc length along the road."""
        if self.kind == "arc":
            dx, dy = x - self.center[0], y - self.center[1]
            r = np.hypot(dx, dy)
            phi = np.arctan2(dy, dx)
            dphi = np.mod(phi - self.angle + math.pi, 2 * math.pi) - math.pi
            v = self.turn * dphi * self.radius
            # Turning counter-clockwise (+1), the centre is on the left: inside the curve is left.
            u = self.turn * (self.radius - r)
            u = np.where(np.abs(dphi) * self.radius <= self.span, u, np.inf)
            return u, v
        c, s = math.cos(self.angle), math.sin(self.angle)
        dx, dy = x - self.origin[0], y - self.origin[1]
        v = dx * c + dy * s
        u = -dx * s + dy * c
        if self.kind == "ray":
            u = np.where(v >= 0, u, np.inf)
        return u, v

    def frame(self, v: float) -> tuple[float, float, float]:
        """World (x, y, heading) of the centreline at arc length ``v``."""
        if self.kind == "arc":
            phi = self.angle + self.turn * v / self.radius
            x = self.center[0] + self.radius * math.cos(phi)
            y = self.center[1] + self.radius * math.sin(phi)
            return x, y, phi + self.turn * math.pi / 2
        c, s = math.cos(self.angle), math.sin(self.angle)
        return self.origin[0] + v * c, self.origin[1] + v * s, self.angle

    def at(self, v: float, u: float) -> tuple[float, float, float]:
        """World (x, y, heading) at arc length ``v`` and lateral offset ``u`` (left > 0)."""
        x, y, h = self.frame(v)
        return x - u * math.sin(h), y + u * math.cos(h), h

    def v_range(self) -> tuple[float, float]:
        if self.kind == "ray":
            return 0.0, 75.0
        return -75.0, 75.0


@dataclass
class Lot:
    """An other_flat rectangle at road level (parking lot, plaza): centre, half sizes, yaw."""

    center: np.ndarray
    half: np.ndarray
    yaw: float

    def inside(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        dx, dy = x - self.center[0], y - self.center[1]
        return (np.abs(dx * c + dy * s) < self.half[0]) & (np.abs(-dx * s + dy * c) < self.half[1])


@dataclass
class Scene:
    seed: int
    layout: str
    roads: list[Road]
    lots: list[Lot]
    z0: float  # road height at the origin
    slope: tuple[float, float]  # dz/dx, dz/dy of the ground
    relief: np.ndarray  # [K, 4] rows (amplitude, kx, ky, phase) of gentle hills; zero under the ego
    kerb: float
    rig_tilt: tuple[float, float]  # (pitch, roll) of the rig in radians, applied to the calibration
    patch_phase: np.ndarray
    asphalt: np.ndarray
    walk_color: np.ndarray
    grass: np.ndarray
    flat_color: np.ndarray
    prims: list[Prim] = field(default_factory=list)

    # ---- ground ------------------------------------------------------------------------------
    def ground_class(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        """Ground class uint8 at points (x, y) (any shape)."""
        road = np.zeros(x.shape, bool)
        walk = np.zeros(x.shape, bool)
        for r in self.roads:
            u, _ = r.coords(x, y)
            au = np.abs(u)
            road |= au < r.half
            if r.walk > 0:
                walk |= au < r.half + r.walk
        p = self.patch_phase
        pattern = np.sin(x * p[0] + p[1]) + np.sin(y * p[2] + p[3]) > 0.6
        out = np.where(pattern, C["other_flat"], C["terrain"]).astype(np.uint8)
        for lot in self.lots:
            out[lot.inside(x, y)] = C["other_flat"]
        out[walk] = C["sidewalk"]
        out[road] = C["driveable_surface"]
        return out

    def base_height(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        """Road-level ground height at (x, y): the sloped plane plus the relief."""
        return self.z0 + self.slope[0] * x + self.slope[1] * y + self.relief_height(x, y)

    def relief_height(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        """Height of the hills above the sloped plane; 0 at the origin, |h| <= ``relief_bound``."""
        h = np.zeros(np.shape(x), dtype=np.result_type(x, np.float32))
        for amp, kx, ky, ph in self.relief.astype(h.dtype):
            h += amp * (np.cos(kx * x + ky * y + ph) - np.cos(ph))
        return h

    @property
    def relief_bound(self) -> float:
        return float(2 * np.abs(self.relief[:, 0]).sum())

    def ground_height(self, x: np.ndarray, y: np.ndarray, cls: np.ndarray) -> np.ndarray:
        raised = np.isin(cls, RAISED)
        return self.base_height(x, y) + np.where(raised, self.kerb, 0.0)

    def ground_color(self, x: np.ndarray, y: np.ndarray, cls: np.ndarray) -> np.ndarray:
        """[..., 3] in 0..1, with lane paint and value noise."""
        col = np.empty(x.shape + (3,))
        base = {
            C["driveable_surface"]: self.asphalt,
            C["sidewalk"]: self.walk_color,
            C["terrain"]: self.grass,
            C["other_flat"]: self.flat_color,
        }
        for k, rgb in base.items():
            col[cls == k] = rgb
        noise = 0.06 * (np.sin(x * 7.1 + y * 3.3) * np.sin(y * 5.7 - x * 2.1)) + 0.04 * np.sin(x * 23.0 + y * 19.0)
        col *= (1.0 + noise)[..., None]
        road = cls == C["driveable_surface"]
        paint = np.zeros(x.shape, bool)
        for r in self.roads:
            u, v = r.coords(x, y)
            if r.walk > 0:  # lane marks on streets, not in lot aisles
                centre = (np.abs(u) < 0.1) & (np.mod(v, 6.0) < 3.0)
                edge = np.abs(np.abs(u) - (r.half - 0.3)) < 0.08
                paint |= centre | edge
        col[road & paint] = np.array([0.85, 0.85, 0.8])
        for lot in self.lots:  # parking bay lines
            c, s = math.cos(lot.yaw), math.sin(lot.yaw)
            dx, dy = x - lot.center[0], y - lot.center[1]
            a = dx * c + dy * s
            bay = (np.mod(-dx * s + dy * c, 2.6) < 0.1) & lot.inside(x, y) & (cls == C["other_flat"])
            col[bay & (np.abs(np.abs(a) - 5.0) < 3.0)] = np.array([0.85, 0.85, 0.8])
        walk = cls == C["sidewalk"]
        joints = walk & ((np.mod(x, 1.2) < 0.06) | (np.mod(y, 1.2) < 0.06))
        col[joints] *= 0.75
        return col


# ---- primitives ----------------------------------------------------------------------------------
def _rgb(rng: np.random.Generator, lo: float = 0.05, hi: float = 0.95) -> np.ndarray:
    return rng.uniform(lo, hi, 3)


def _shared_palette(rng: np.random.Generator) -> np.ndarray:
    """Colours every 'painted' class draws from, so colour alone does not give the class away."""
    pal = [
        [0.8, 0.1, 0.1], [0.1, 0.2, 0.7], [0.9, 0.9, 0.9], [0.15, 0.15, 0.15], [0.9, 0.75, 0.1],
        [0.2, 0.55, 0.25], [0.55, 0.55, 0.6], [0.9, 0.45, 0.1], [0.45, 0.3, 0.2], [0.6, 0.8, 0.9],
    ]
    c = np.array(pal[rng.integers(len(pal))])
    return np.clip(c + rng.normal(0, 0.07, 3), 0.02, 0.98)


def _box(center, half, yaw, label, color, texture=0, tex_scale=1.0) -> Prim:
    return Prim(0, np.asarray(center, float), np.asarray(half, float), float(yaw), label, np.asarray(color), texture,
                tex_scale)


def _ell(center, half, yaw, label, color, texture=3) -> Prim:
    return Prim(1, np.asarray(center, float), np.asarray(half, float), float(yaw), label, np.asarray(color), texture)


class _Placer:
    """Rejects footprints that overlap already placed ones (circles in the ground plane)."""

    def __init__(self) -> None:
        self.items: list[tuple[float, float, float]] = [(0.0, 0.0, 2.6)]  # the ego vehicle

    def free(self, x: float, y: float, r: float) -> bool:
        return all((x - a) ** 2 + (y - b) ** 2 > (r + c) ** 2 for a, b, c in self.items)

    def add(self, x: float, y: float, r: float) -> None:
        self.items.append((x, y, r))

    def take(self, x: float, y: float, r: float) -> bool:
        if self.free(x, y, r):
            self.add(x, y, r)
            return True
        return False


VEHICLE_RADIUS = {"car": 2.5, "truck": 4.5, "bus": 6.0, "trailer": 5.5, "construction_vehicle": 4.0,
                  "motorcycle": 1.1, "bicycle": 1.0}


def _vehicle(kind: str, x: float, y: float, z0: float, yaw: float, rng: np.random.Generator) -> list[Prim]:
    """Primitives of one vehicle standing on the ground at height ``z0``; ``yaw`` = heading of its length."""
    col = _shared_palette(rng) if rng.random() < 0.7 else _rgb(rng)
    c, s = math.cos(yaw), math.sin(yaw)

    def at(forward: float, up: float) -> list[float]:
        return [x + forward * c, y + forward * s, z0 + up]

    out = []
    if kind == "car":
        length, width, height = rng.uniform(3.8, 5.0), rng.uniform(1.7, 2.0), rng.uniform(1.4, 1.75)
        out.append(_box(at(0, 0.25 + (height * 0.55) / 2), [length / 2, width / 2, height * 0.55 / 2 + 0.12], yaw,
                        C["car"], col, 2, 3.0))
        out.append(_box(at(-0.1 * length, 0.25 + height * 0.55 + height * 0.2), [length * 0.28, width * 0.45,
                        height * 0.2], yaw, C["car"], col * 0.6 + 0.15, 1, 2.0))
    elif kind == "truck":
        length, width, height = rng.uniform(6, 10), rng.uniform(2.3, 2.6), rng.uniform(2.8, 3.6)
        out.append(_box(at(length / 2 - 1.0, height * 0.4), [1.0, width / 2, height * 0.4], yaw, C["truck"], col, 1))
        out.append(_box(at(-1.0, 0.5 + height / 2), [length / 2 - 1.0, width / 2, height / 2], yaw, C["truck"],
                        _shared_palette(rng), 2, 1.0))
    elif kind == "bus":
        length, width, height = rng.uniform(10, 12.5), 2.55, rng.uniform(3.0, 3.4)
        out.append(_box(at(0, 0.3 + height / 2), [length / 2, width / 2, height / 2], yaw, C["bus"], col, 1, 1.5))
    elif kind == "trailer":
        length, width, height = rng.uniform(7, 12), 2.5, rng.uniform(2.6, 3.2)
        out.append(_box(at(0, 1.0 + height / 2), [length / 2, width / 2, height / 2], yaw, C["trailer"], col, 2, 0.7))
        out.append(_box(at(-length / 2 + 1.0, 0.5), [0.8, width / 2 - 0.1, 0.5], yaw, C["trailer"], col * 0.4))
    elif kind == "construction_vehicle":
        length, width = rng.uniform(5, 7), rng.uniform(2.5, 3.0)
        out.append(_box(at(0, 0.9), [length / 2, width / 2, 0.9], yaw, C["construction_vehicle"], col, 2, 0.5))
        out.append(_box(at(-0.5, 1.8 + 0.7), [1.0, 0.9, 0.7], yaw, C["construction_vehicle"], col * 0.8, 1))
        out.append(_box(at(length / 2 + 0.8, 1.8), [1.3, 0.25, 0.25], yaw, C["construction_vehicle"], col * 0.5))
    elif kind in ("motorcycle", "bicycle"):
        lab = C[kind]
        length = rng.uniform(1.9, 2.3) if kind == "motorcycle" else rng.uniform(1.6, 1.8)
        h = 0.6 if kind == "motorcycle" else 0.5
        out.append(_box(at(0, h), [length / 2, 0.3 if kind == "motorcycle" else 0.12, h], yaw, lab, col, 2, 4.0))
        if rng.random() < 0.8:  # rider, labelled as the vehicle as in nuScenes' cycle-with-rider boxes
            out.append(_box(at(-0.1, 2 * h + 0.35), [0.22, 0.25, 0.38], yaw, lab, _rgb(rng)))
            out.append(_ell(at(-0.05, 2 * h + 0.85), [0.13, 0.13, 0.15], yaw, lab, _rgb(rng, 0.2, 0.8), 0))
    return out


def _pedestrian(x: float, y: float, z0: float, rng: np.random.Generator) -> list[Prim]:
    height = rng.uniform(1.5, 1.95)
    yaw = rng.uniform(-math.pi, math.pi)
    body = _rgb(rng) if rng.random() < 0.5 else _shared_palette(rng)
    legs = _rgb(rng, 0.05, 0.5)
    return [
        _box([x, y, z0 + height * 0.24], [0.14, 0.2, height * 0.24], yaw, C["pedestrian"], legs),
        _box([x, y, z0 + height * 0.64], [0.16, 0.24, height * 0.17], yaw, C["pedestrian"], body, 2, 5.0),
        _ell([x, y, z0 + height * 0.9], [0.12, 0.12, 0.13], yaw, C["pedestrian"], _rgb(rng, 0.3, 0.9), 0),
    ]


def _leaf(rng: np.random.Generator) -> np.ndarray:
    return np.clip(np.array([0.15, 0.45, 0.12]) * rng.uniform(0.5, 1.5) + rng.normal(0, 0.05, 3), 0, 1)


def _tree(x: float, y: float, z0: float, rng: np.random.Generator) -> list[Prim]:
    leaf = _leaf(rng)
    if rng.random() < 0.6:
        h = rng.uniform(3, 6)
        r = rng.uniform(1.2, 2.6)
        return [_box([x, y, z0 + h / 2], [0.18, 0.18, h / 2], 0.0, C["vegetation"], np.array([0.35, 0.25, 0.15])),
                _ell([x, y, z0 + h + r * 0.6], [r, r, r * 0.9], 0.0, C["vegetation"], leaf)]
    r = rng.uniform(0.6, 1.5)
    return [_ell([x, y, z0 + r * 0.5], [r, r * rng.uniform(0.7, 1.4), r * 0.7], rng.uniform(0, 3), C["vegetation"], leaf)]


def _relief(rng: np.random.Generator) -> np.ndarray:
    """Two gentle waves of the terrain (wavelength 40-120 m); their total bound stays under 1.2 m, below
    the cameras (so no hill rises above the rig and a ray can only meet the ground going down)."""
    rows = []
    for _ in range(2):
        lam = rng.uniform(40.0, 120.0)
        ang = rng.uniform(-math.pi, math.pi)
        k = 2 * math.pi / lam
        rows.append((rng.uniform(0.0, 0.3), k * math.cos(ang), k * math.sin(ang), rng.uniform(-math.pi, math.pi)))
    return np.array(rows)


# ---- layouts -------------------------------------------------------------------------------------
def _roads(layout: str, rng: np.random.Generator) -> tuple[list[Road], list[Lot]]:
    """The road network of a layout; the main road passes under the ego (who drives in one of its lanes)."""
    heading = math.pi / 2 + rng.normal(0, 0.1)
    half = rng.uniform(3.5, 7.5)
    walk = rng.uniform(1.8, 4.5)
    if layout == "lot":
        half, walk = rng.uniform(2.8, 3.6), 0.0
    elif layout == "open":
        walk = rng.choice([0.0, rng.uniform(1.5, 2.5)])
    ego_u = rng.uniform(-(half - 1.6), half - 1.6) if half > 2.0 else 0.0  # ego's offset from the centreline
    # The centreline passes at lateral distance -ego_u from the origin.
    ox, oy = ego_u * math.sin(heading), -ego_u * math.cos(heading)
    lots: list[Lot] = []
    if layout == "curve":
        radius = rng.uniform(25.0, 150.0)
        turn = int(rng.choice([-1, 1]))
        # The centre lies on the inside (left for a counter-clockwise turn) of the centreline point.
        nx, ny = -math.sin(heading) * turn, math.cos(heading) * turn
        center = np.array([ox + nx * radius, oy + ny * radius])
        angle = math.atan2(oy - center[1], ox - center[0])
        main = Road("arc", half, walk, center=center, radius=radius, angle=angle, turn=turn,
                    span=min(110.0, 0.9 * math.pi * radius))
    else:
        main = Road("line", half, walk, origin=np.array([ox, oy]), angle=heading)
    roads = [main]
    if layout == "junction":
        v_j = rng.uniform(-35.0, 35.0)
        jx, jy, _ = main.frame(v_j)
        cross = heading + rng.choice([-1, 1]) * rng.uniform(math.radians(50), math.radians(130))
        kind = "ray" if rng.random() < 0.4 else "line"
        roads.append(Road(kind, rng.uniform(3.5, 7.0), rng.uniform(1.8, 4.0), origin=np.array([jx, jy]), angle=cross))
    if layout == "lot":
        # First axis lateral (pointing right of the heading), second along the aisle.
        lots.append(Lot(np.array([ox, oy]) + rng.uniform(-8, 8, 2), np.array([rng.uniform(18, 35), rng.uniform(30, 60)]),
                        heading - math.pi / 2))
        if rng.random() < 0.5:  # a street along one edge of the lot
            side = rng.choice([-1, 1])
            dist = lots[0].half[0] + rng.uniform(3, 8)
            roads.append(Road("line", rng.uniform(3.5, 6.0), rng.uniform(2.0, 4.0),
                              origin=np.array([ox - side * dist * math.sin(heading), oy + side * dist * math.cos(heading)]),
                              angle=heading))
    return roads, lots


class _Site:
    """A scene being filled: its roads, the placer that keeps objects apart, the random stream, the prims so far,
    and the three questions every placement asks (ground height, on a road or sidewalk, inside the grid)."""

    def __init__(self, scene: Scene, rng: np.random.Generator) -> None:
        self.scene = scene
        self.rng = rng
        self.placer = _Placer()
        self.prims: list[Prim] = []

    def ground_z(self, x: float, y: float) -> float:
        xa, ya = np.array([x]), np.array([y])
        return float(self.scene.ground_height(xa, ya, self.scene.ground_class(xa, ya))[0])

    def on_road_or_walk(self, x: float, y: float, margin: float = 0.0) -> bool:
        for r in self.scene.roads:
            u, _ = r.coords(np.array([x]), np.array([y]))
            if abs(u[0]) < r.half + r.walk + margin:
                return True
        return False

    @staticmethod
    def in_grid(x: float, y: float, pad: float = 8.0) -> bool:
        return abs(x) < 50 + pad and abs(y) < 50 + pad


def make_scene(seed: int) -> Scene:
    """A random street scene, a pure function of ``seed`` (every piece below draws from one random stream, in
    this order: the layout and ground, then per road its traffic, both sides, a work zone and crossings, then the
    parking lots)."""
    rng = np.random.default_rng(seed)
    layout = LAYOUTS[int(rng.choice(len(LAYOUTS), p=LAYOUT_P))]
    roads, lots = _roads(layout, rng)
    slope_mag = rng.uniform(0.0, 0.06)
    slope_dir = rng.uniform(-math.pi, math.pi)
    scene = Scene(
        seed=seed,
        layout=layout,
        roads=roads,
        lots=lots,
        z0=GROUND_Z + rng.uniform(-0.2, 0.2),
        slope=(slope_mag * math.cos(slope_dir), slope_mag * math.sin(slope_dir)),
        relief=_relief(rng),
        kerb=rng.uniform(0.08, 0.3),
        rig_tilt=(math.radians(rng.uniform(-1, 1)), math.radians(rng.uniform(-1, 1))),
        patch_phase=rng.uniform([0.05, 0, 0.05, 0], [0.3, 6.3, 0.3, 6.3]),
        asphalt=np.full(3, rng.uniform(0.22, 0.42)) + rng.normal(0, 0.02, 3),
        walk_color=np.clip(np.full(3, rng.uniform(0.45, 0.7)) + rng.normal(0, 0.04, 3), 0, 1),
        grass=np.clip(np.array([0.3, 0.5, 0.2]) * rng.uniform(0.6, 1.3) + rng.normal(0, 0.04, 3), 0, 1),
        flat_color=np.clip(np.full(3, rng.uniform(0.35, 0.6)) + rng.normal(0, 0.05, 3), 0, 1),
    )
    site = _Site(scene, rng)
    for ri, road in enumerate(roads):
        v_lo, v_hi = road.v_range()
        v_lo, v_hi = max(v_lo, -60.0), min(v_hi, 60.0)
        _traffic(site, road, v_lo, v_hi)
        for side in (-1, 1):
            _roadside(site, road, side, v_lo, v_hi)
        _work_zone(site, road, v_lo, v_hi)
        for _ in range(int(rng.integers(0, 3)) if ri == 0 else 0):  # pedestrians crossing the first road
            x, y, _ = road.at(rng.uniform(v_lo, v_hi), rng.uniform(-road.half, road.half))
            if site.in_grid(x, y) and site.placer.take(x, y, 0.45):
                site.prims += _pedestrian(x, y, site.ground_z(x, y), rng)
    for lot in lots:
        _parking_lot(site, lot)
    scene.prims = site.prims
    return scene


def _traffic(site: _Site, road: Road, v_lo: float, v_hi: float) -> None:
    """Traffic in both directions, ahead of and behind the ego (uniform along the road)."""
    rng = site.rng
    length = v_hi - v_lo
    density = rng.uniform(0.06, 0.25) if site.scene.layout != "lot" else rng.uniform(0.0, 0.05)
    kinds = ["car"] * 10 + ["truck"] * 2 + ["bus", "trailer", "construction_vehicle"] + ["motorcycle", "bicycle"] * 2
    for _ in range(int(rng.poisson(density * length * (road.half / 5.0)))):
        kind = kinds[rng.integers(len(kinds))]
        lane = int(rng.choice([-1, 1]))
        if kind in ("motorcycle", "bicycle"):
            u = lane * rng.uniform(road.half - 1.2, road.half - 0.5)
        else:
            u = lane * rng.uniform(1.2, max(1.3, road.half - 1.6))
        x, y, h = road.at(rng.uniform(v_lo, v_hi), u)
        if not site.in_grid(x, y) or not site.placer.take(x, y, VEHICLE_RADIUS[kind]):
            continue
        # Right-hand traffic: the lane right of the centreline (u < 0) drives along +v.
        yaw = h + (0.0 if lane < 0 else math.pi) + rng.normal(0, 0.05)
        site.prims += _vehicle(kind, x, y, site.ground_z(x, y), yaw, rng)


def _roadside(site: _Site, road: Road, side: int, v_lo: float, v_hi: float) -> None:
    """One side of a road: what lines it (parked cars, buildings, a wall, greenery), its kerbside furniture and
    sometimes a row of barriers."""
    rng = site.rng
    layout = site.scene.layout
    kind = rng.choice(SIDE_KINDS, p=SIDE_P_OPEN if layout in ("open", "lot") else SIDE_P_STREET)
    edge = road.half + road.walk
    if kind == "parked" or (rng.random() < 0.3 and layout != "open"):
        _parked_row(site, road, side, v_lo, v_hi)
    if kind == "buildings":
        _buildings(site, road, side, edge, v_lo, v_hi)
    elif kind == "wall":
        _wall(site, road, side, edge, v_lo, v_hi)
    elif kind in ("park", "open", "hedge"):
        _greenery(site, road, side, edge, str(kind), v_lo, v_hi)
    if road.walk > 0:
        _kerbside(site, road, side, v_lo, v_hi)
    if rng.random() < 0.2:
        v0 = rng.uniform(v_lo, v_hi - 15)
        u = side * (road.half + rng.uniform(-0.6, 0.2))
        for i in range(int(rng.integers(2, 7))):
            x, y, h = road.at(v0 + i * 2.6, u)
            if site.in_grid(x, y) and site.placer.take(x, y, 1.2):
                col = _shared_palette(rng) if rng.random() < 0.6 else np.array([0.9, 0.9, 0.9])
                site.prims.append(_box([x, y, site.ground_z(x, y) + 0.5], [1.25, 0.25, 0.5], h, C["barrier"], col, 2,
                                       2.0))


def _parked_row(site: _Site, road: Road, side: int, v_lo: float, v_hi: float) -> None:
    """A row of parked cars along the kerb over a stretch of the road."""
    rng = site.rng
    v0 = rng.uniform(v_lo, v_hi - 20)
    v = v0
    while v < min(v0 + rng.uniform(20, 80), v_hi):
        if rng.random() < 0.8:
            x, y, h = road.at(v, side * (road.half - 1.1))
            if site.in_grid(x, y) and site.placer.take(x, y, 2.3):
                site.prims += _vehicle("car", x, y, site.ground_z(x, y),
                                       h + rng.choice([0, math.pi]) + rng.normal(0, 0.03), rng)
        v += rng.uniform(5.2, 7.0)


def _buildings(site: _Site, road: Road, side: int, edge: float, v_lo: float, v_hi: float) -> None:
    rng = site.rng
    v = v_lo
    while v < v_hi:
        width = rng.uniform(6, 25) if road.kind != "arc" else rng.uniform(6, min(25.0, road.radius / 2))
        gap = rng.uniform(0, 6)
        depth = rng.uniform(6, 20)
        setback = rng.uniform(0.3, 5.0)
        x, y, h = road.at(v + width / 2, side * (edge + setback + depth / 2))
        corners_ok = site.in_grid(x, y, 15) and not any(
            site.on_road_or_walk(*road.at(v + width / 2 + dv, side * (edge + setback + dd))[:2], 0.3)
            for dv in (-width / 2, width / 2) for dd in (0.0, depth))
        if corners_ok and rng.random() < 0.9:
            col = _shared_palette(rng) if rng.random() < 0.5 else _rgb(rng, 0.3, 0.9)
            z = site.ground_z(x, y)
            hgt = rng.uniform(3.5, 25)
            site.prims.append(_box([x, y, z + hgt / 2 - 0.5], [width / 2, depth / 2, hgt / 2 + 0.5], h,
                                   C["manmade"], col, 1, rng.uniform(0.5, 1.2)))
        v += width + gap


def _wall(site: _Site, road: Road, side: int, edge: float, v_lo: float, v_hi: float) -> None:
    rng = site.rng
    v0 = rng.uniform(v_lo, 0)
    run = rng.uniform(20, 90)
    off = side * (edge + rng.uniform(0.3, 3.0))
    hw = rng.uniform(0.8, 2.5)
    col = _rgb(rng, 0.3, 0.8)
    for vv in np.arange(v0, min(v0 + run, v_hi), 4.0):
        x, y, h = road.at(vv + 2.0, off)
        if site.in_grid(x, y) and not site.on_road_or_walk(x, y, 0.1):
            site.prims.append(_box([x, y, site.ground_z(x, y) + hw / 2 - 0.2], [2.0, 0.15, hw / 2 + 0.2], h,
                                   C["manmade"], col, 2))


def _greenery(site: _Site, road: Road, side: int, edge: float, kind: str, v_lo: float, v_hi: float) -> None:
    """A park, open land or a hedge: trees, a tree line further out (open land), grassy mounds."""
    rng = site.rng
    if kind == "hedge":  # a continuous hedge along the outer edge of the sidewalk
        hh, hd = rng.uniform(0.8, 2.2), rng.uniform(0.4, 1.2)
        leaf = _leaf(rng)
        for vv in np.arange(rng.uniform(v_lo, v_lo + 20), v_hi, 3.0):
            x, y, h = road.at(vv + 1.5, side * (edge + hd / 2 + 0.1))
            if site.in_grid(x, y) and not site.on_road_or_walk(x, y, 0.05):
                site.prims.append(_box([x, y, site.ground_z(x, y) + hh / 2 - 0.1], [1.55, hd / 2, hh / 2 + 0.1], h,
                                       C["vegetation"], leaf, 3))
    n_trees = {"park": (6, 26), "open": (0, 6), "hedge": (0, 10)}[kind]
    for _ in range(int(rng.integers(*n_trees))):
        x, y, _ = road.at(rng.uniform(v_lo, v_hi), side * (edge + rng.uniform(0.8, 18.0)))
        if site.in_grid(x, y) and not site.on_road_or_walk(x, y, 0.5) and site.placer.take(x, y, 1.6):
            site.prims += _tree(x, y, site.ground_z(x, y), rng)
    if kind == "open" and rng.random() < 0.6:  # a tree line (forest edge) further out
        dist = edge + rng.uniform(8.0, 30.0)
        for vv in np.arange(v_lo, v_hi, rng.uniform(3.0, 6.0)):
            x, y, _ = road.at(vv, side * (dist + rng.uniform(-1.5, 1.5)))
            if site.in_grid(x, y) and not site.on_road_or_walk(x, y, 1.0) and site.placer.take(x, y, 1.2):
                site.prims += _tree(x, y, site.ground_z(x, y), rng)
    for _ in range(int(rng.integers(0, 4 if kind == "open" else 2))):  # grassy mounds / embankments
        rx, ry, rz = rng.uniform(3, 12), rng.uniform(3, 12), rng.uniform(1.0, 3.0)
        x, y, h = road.at(rng.uniform(v_lo, v_hi), side * (edge + max(rx, ry) + rng.uniform(0.5, 12.0)))
        if site.in_grid(x, y, 10) and not site.on_road_or_walk(x, y, max(rx, ry)):
            site.prims.append(_ell([x, y, site.ground_z(x, y) - 0.45 * rz], [rx, ry, rz], h, C["terrain"],
                                   np.clip(site.scene.grass * rng.uniform(0.85, 1.15), 0, 1)))


def _kerbside(site: _Site, road: Road, side: int, v_lo: float, v_hi: float) -> None:
    """Kerbside furniture on one side: trees, poles, pedestrians."""
    rng = site.rng
    for _ in range(int(rng.integers(0, 6))):
        x, y, _ = road.at(rng.uniform(v_lo, v_hi), side * (road.half + rng.uniform(0.5, road.walk - 0.3)))
        if site.in_grid(x, y) and site.placer.take(x, y, 1.4):
            site.prims += _tree(x, y, site.ground_z(x, y), rng)
    for _ in range(int(rng.integers(0, 5))):
        x, y, _ = road.at(rng.uniform(v_lo, v_hi), side * (road.half + 0.4))
        if site.in_grid(x, y) and site.placer.take(x, y, 0.3):
            hp = rng.uniform(3, 8)
            site.prims.append(_box([x, y, site.ground_z(x, y) + hp / 2], [0.1, 0.1, hp / 2], 0.0, C["manmade"],
                                   _rgb(rng, 0.2, 0.6)))
    for _ in range(int(rng.integers(0, 8))):
        x, y, _ = road.at(rng.uniform(v_lo, v_hi), side * (road.half + rng.uniform(0.4, road.walk - 0.2)))
        if site.in_grid(x, y) and site.placer.take(x, y, 0.45):
            site.prims += _pedestrian(x, y, site.ground_z(x, y), rng)


def _work_zone(site: _Site, road: Road, v_lo: float, v_hi: float) -> None:
    """Half of the roads: a work zone of cones on one edge."""
    rng = site.rng
    if rng.random() < 0.5:
        side = rng.choice([-1, 1])
        v0 = rng.uniform(v_lo, v_hi - 20)
        for i in range(int(rng.integers(3, 10))):
            x, y, _ = road.at(v0 + i * rng.uniform(1.5, 3.0), side * (road.half - rng.uniform(0.3, 1.5)))
            if site.in_grid(x, y) and site.placer.take(x, y, 0.3):
                col = np.array([1.0, 0.45, 0.05]) if rng.random() < 0.7 else _shared_palette(rng)
                hc = rng.uniform(0.3, 0.4)
                site.prims.append(_box([x, y, site.ground_z(x, y) + hc], [0.17, 0.17, hc], rng.uniform(0, 1),
                                       C["traffic_cone"], col, 2, 6.0))


def _parking_lot(site: _Site, lot: Lot) -> None:
    """Rows of parked cars facing each other across bays, on both sides of the aisle; a few pedestrians."""
    rng = site.rng
    c, s = math.cos(lot.yaw), math.sin(lot.yaw)
    fill = rng.uniform(0.4, 0.95)
    for a in (-6.0, 6.0, -11.5, 11.5, -17.5, 17.5):
        if abs(a) + 2.5 > lot.half[0]:
            continue
        for b in np.arange(-lot.half[1] + 1.3, lot.half[1] - 1.3, 2.6):
            if rng.random() > fill:
                continue
            x = lot.center[0] + a * c - b * s
            y = lot.center[1] + a * s + b * c
            if site.in_grid(x, y) and not site.on_road_or_walk(x, y, -0.5) and site.placer.take(x, y, 1.25):
                kind = "car" if rng.random() < 0.93 else str(rng.choice(["truck", "motorcycle"]))
                site.prims += _vehicle(kind, x, y, site.ground_z(x, y),
                                       lot.yaw + rng.choice([0, math.pi]) + rng.normal(0, 0.04), rng)
    for _ in range(int(rng.integers(1, 6))):
        x = lot.center[0] + rng.uniform(-lot.half[0], lot.half[0])
        y = lot.center[1] + rng.uniform(-lot.half[1], lot.half[1])
        if site.in_grid(x, y) and site.placer.take(x, y, 0.4):
            site.prims += _pedestrian(x, y, site.ground_z(x, y), rng)
