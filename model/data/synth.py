"""The synthetic benchmark ("synth"): procedural street scenes ray-cast through the real nuScenes rig.

A scene (deterministic from its seed) is a straight road along +y (the ego drives forward, LiDAR
frame x right, y forward, z up, ground at z = -1.84 m), optionally with a crossing road; lane marks
and zebra crossings on the asphalt; raised sidewalks (+0.15 m); other-flat (parking) and terrain
patches beyond; buildings and walls (manmade) set back from the kerb; trees and bushes (vegetation);
and the object classes: cars, trucks, buses, trailers, construction vehicles, motorcycles, bicycles
(with riders' bodies), pedestrians, traffic cones and barriers, each with plausible sizes, poses and
per-instance colour and texture drawn from overlapping palettes (a red thing may be a car, a bus, a
building or a barrier), so that a class is not decidable from colour alone.

Objects are boxes and ellipsoids. Rendering is exact ray casting per camera pixel: the ground is
intersected analytically (two heights: road level and kerb level), each primitive only for the
pixels inside its projected bounding box, with a z-buffer; shading is Lambertian from one sun plus
ambient, with procedural textures (asphalt noise, lane paint, windows, stripes) and a sky gradient.
Labels are voxelised into the 17 classes on SurroundOcc's 200x200x16 grid (0.5 m over
[-50,-50,-5, 50,50,3]): a voxel takes the class of the primitive containing its centre (thin
objects always claim at least the voxel of their centre), the ground the voxel holding the surface.

Output is the SurroundOcc layout, so ``model.data.nuscenes`` reads it like real data:
``DIR/samples/<CAM>/<token>.jpg``, ``DIR/occ/<token>.npy`` ((N,4) int16 x,y,z,label of the
occupied voxels; label 0 would mean noise and is never written) and ``DIR/infos_<split>.pkl``
(BEVFormer-style ``{"infos": [...], "metadata": ...}``, cams with ``data_path``, ``cam_intrinsic``,
``sensor2lidar_rotation``, ``sensor2lidar_translation``, plus ``occ_path``).
"""

from __future__ import annotations

import hashlib
import math
import os
import pickle
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path

import numpy as np
from PIL import Image

from model.config import CLASS_NAMES
from model.rig import Rig

C = {name: i for i, name in enumerate(CLASS_NAMES)}
GROUND_Z = -1.84  # LiDAR height above the road in nuScenes
KERB = 0.15
PC_RANGE = (-50.0, -50.0, -5.0, 50.0, 50.0, 3.0)
GRID = (200, 200, 16)
VOXEL = 0.5
SUN = np.array([0.35, 0.25, 0.9]) / np.linalg.norm([0.35, 0.25, 0.9])
SPLIT_SEED = {"train": 1_000_003, "val": 2_000_003, "test": 3_000_017}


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
class Scene:
    seed: int
    road_x: float  # lateral offset of the road centre
    road_angle: float  # small heading of the road (rad)
    road_half: float
    walk: float  # sidewalk width
    cross_y: float | None  # y of a crossing road, if any
    cross_half: float
    patch_phase: np.ndarray  # terrain / other_flat pattern
    asphalt: np.ndarray
    walk_color: np.ndarray
    grass: np.ndarray
    flat_color: np.ndarray
    prims: list[Prim] = field(default_factory=list)

    # ---- ground ------------------------------------------------------------------------------
    def road_coords(self, x: np.ndarray, y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Coordinates across (u) and along (v) the main road."""
        c, s = math.cos(self.road_angle), math.sin(self.road_angle)
        dx = x - self.road_x
        return dx * c - y * s, dx * s + y * c

    def ground_class(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        u, v = self.road_coords(x, y)
        au = np.abs(u)
        road = au < self.road_half
        walk = (au >= self.road_half) & (au < self.road_half + self.walk)
        if self.cross_y is not None:
            dv = np.abs(v - self.cross_y)
            road |= dv < self.cross_half
            walk = (walk | ((dv >= self.cross_half) & (dv < self.cross_half + self.walk))) & ~road
        p = self.patch_phase
        pattern = np.sin(x * p[0] + p[1]) + np.sin(y * p[2] + p[3]) > 0.3
        out = np.where(pattern, C["other_flat"], C["terrain"]).astype(np.uint8)
        out[walk] = C["sidewalk"]
        out[road] = C["driveable_surface"]
        return out

    def ground_height(self, cls: np.ndarray) -> np.ndarray:
        return np.where(cls == C["sidewalk"], GROUND_Z + KERB, GROUND_Z)

    def ground_color(self, x: np.ndarray, y: np.ndarray, cls: np.ndarray) -> np.ndarray:
        """[..., 3] in 0..1, with lane paint, zebra crossings and value noise."""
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
        u, v = self.road_coords(x, y)
        road = cls == C["driveable_surface"]
        centre = (np.abs(u) < 0.1) & (np.mod(v, 6.0) < 3.0)
        edge = np.abs(np.abs(u) - (self.road_half - 0.3)) < 0.08
        paint = road & (centre | edge)
        if self.cross_y is not None:
            dv = v - self.cross_y
            zebra = (np.abs(np.abs(dv) - self.cross_half - 1.5) < 1.2) & (np.mod(u, 1.0) < 0.5) & (
                np.abs(u) < self.road_half
            )
            paint |= road & zebra
        col[paint] = np.array([0.85, 0.85, 0.8])
        # grass/terrain tufts and paving joints
        walk = cls == C["sidewalk"]
        joints = walk & ((np.mod(u, 1.2) < 0.06) | (np.mod(v, 1.2) < 0.06))
        col[joints] *= 0.75
        return col


# ---- scene generation ----------------------------------------------------------------------------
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


class _Placer:
    """Rejects footprints that overlap already placed ones (circles in the ground plane)."""

    def __init__(self) -> None:
        self.items: list[tuple[float, float, float]] = [(0.0, 0.0, 2.6)]  # the ego vehicle

    def free(self, x: float, y: float, r: float) -> bool:
        return all((x - a) ** 2 + (y - b) ** 2 > (r + c) ** 2 for a, b, c in self.items)

    def add(self, x: float, y: float, r: float) -> None:
        self.items.append((x, y, r))


def _box(center, half, yaw, label, color, texture=0, tex_scale=1.0) -> Prim:
    return Prim(0, np.asarray(center, float), np.asarray(half, float), float(yaw), label, np.asarray(color), texture,
                tex_scale)


def _ell(center, half, yaw, label, color, texture=3) -> Prim:
    return Prim(1, np.asarray(center, float), np.asarray(half, float), float(yaw), label, np.asarray(color), texture)


def _vehicle(kind: str, x: float, y: float, yaw: float, rng: np.random.Generator) -> list[Prim]:
    col = _shared_palette(rng) if rng.random() < 0.7 else _rgb(rng)
    z0 = GROUND_Z
    c, s = math.cos(yaw), math.sin(yaw)

    def at(forward: float, up: float) -> list[float]:
        # ``yaw`` is the heading of the vehicle's length axis (local x).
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
        cargo = _shared_palette(rng)
        out.append(_box(at(-1.0, 0.5 + height / 2), [length / 2 - 1.0, width / 2, height / 2], yaw, C["truck"], cargo,
                        2, 1.0))
    elif kind == "bus":
        length, width, height = rng.uniform(10, 12.5), 2.55, rng.uniform(3.0, 3.4)
        out.append(_box(at(0, 0.3 + height / 2), [length / 2, width / 2, height / 2], yaw, C["bus"], col, 1, 1.5))
    elif kind == "trailer":
        length, width, height = rng.uniform(7, 12), 2.5, rng.uniform(2.6, 3.2)
        out.append(_box(at(0, 1.0 + height / 2), [length / 2, width / 2, height / 2], yaw, C["trailer"], col, 2, 0.7))
        out.append(_box(at(-length / 2 + 1.0, 0.5), [0.8, width / 2 - 0.1, 0.5], yaw, C["trailer"], col * 0.4))
    elif kind == "construction_vehicle":
        length, width, height = rng.uniform(5, 7), rng.uniform(2.5, 3.0), rng.uniform(2.6, 3.2)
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


def _pedestrian(x: float, y: float, rng: np.random.Generator) -> list[Prim]:
    height = rng.uniform(1.5, 1.95)
    yaw = rng.uniform(-math.pi, math.pi)
    body = _rgb(rng) if rng.random() < 0.5 else _shared_palette(rng)
    legs = _rgb(rng, 0.05, 0.5)
    z0 = GROUND_Z + KERB
    return [
        _box([x, y, z0 + height * 0.24], [0.14, 0.2, height * 0.24], yaw, C["pedestrian"], legs),
        _box([x, y, z0 + height * 0.64], [0.16, 0.24, height * 0.17], yaw, C["pedestrian"], body, 2, 5.0),
        _ell([x, y, z0 + height * 0.9], [0.12, 0.12, 0.13], yaw, C["pedestrian"], _rgb(rng, 0.3, 0.9), 0),
    ]


def make_scene(seed: int) -> Scene:
    """A random street scene, a pure function of ``seed``."""
    rng = np.random.default_rng(seed)
    road_half = rng.uniform(3.5, 7.5)
    walk = rng.uniform(2.0, 4.5)
    scene = Scene(
        seed=seed,
        road_x=rng.uniform(-1.5, 1.5),
        road_angle=rng.normal(0, 0.08),
        road_half=road_half,
        walk=walk,
        cross_y=float(rng.uniform(-35, 35)) if rng.random() < 0.45 else None,
        cross_half=rng.uniform(3.5, 6.0),
        patch_phase=rng.uniform([0.05, 0, 0.05, 0], [0.3, 6.3, 0.3, 6.3]),
        asphalt=np.full(3, rng.uniform(0.22, 0.42)) + rng.normal(0, 0.02, 3),
        walk_color=np.clip(np.full(3, rng.uniform(0.45, 0.7)) + rng.normal(0, 0.04, 3), 0, 1),
        grass=np.clip(np.array([0.3, 0.5, 0.2]) * rng.uniform(0.6, 1.3) + rng.normal(0, 0.04, 3), 0, 1),
        flat_color=np.clip(np.full(3, rng.uniform(0.35, 0.6)) + rng.normal(0, 0.05, 3), 0, 1),
    )
    c, s = math.cos(scene.road_angle), math.sin(scene.road_angle)

    def world(u: float, v: float) -> tuple[float, float]:
        # inverse of road_coords
        return scene.road_x + u * c + v * s, -u * s + v * c

    heading = math.pi / 2 - scene.road_angle  # world yaw of the road's +v direction
    placer = _Placer()
    prims: list[Prim] = []

    def in_cross(v: float, margin: float = 0.0) -> bool:
        return scene.cross_y is not None and abs(v - scene.cross_y) < scene.cross_half + walk + margin

    # Vehicles in lanes (both directions) and parked at the kerb.
    kinds = ["car"] * 10 + ["truck"] * 2 + ["bus", "trailer", "construction_vehicle"] + ["motorcycle", "bicycle"] * 2
    for _ in range(int(rng.integers(8, 20))):
        kind = kinds[rng.integers(len(kinds))]
        lane = rng.choice([-1, 1])
        if kind in ("motorcycle", "bicycle"):
            u = lane * rng.uniform(road_half - 1.2, road_half - 0.5)
        elif rng.random() < 0.3:
            u = lane * (road_half - 1.1)  # parked
        else:
            u = lane * rng.uniform(1.2, max(1.3, road_half - 1.6))
        v = rng.uniform(-48, 48)
        x, y = world(u, v)
        r = {"car": 2.4, "truck": 4.5, "bus": 6.0, "trailer": 5.5, "construction_vehicle": 4.0}.get(kind, 1.1)
        if not placer.free(x, y, r):
            continue
        placer.add(x, y, r)
        yaw = heading + (0 if lane > 0 else math.pi) + rng.normal(0, 0.05)
        prims += _vehicle(kind, x, y, yaw, rng)
    # Vehicles on the crossing road.
    if scene.cross_y is not None:
        for _ in range(int(rng.integers(0, 4))):
            u = rng.uniform(-45, 45)
            if abs(u) < road_half + 2:
                continue
            v = scene.cross_y + rng.choice([-1, 1]) * rng.uniform(1.0, scene.cross_half - 1.2)
            x, y = world(u, v)
            if placer.free(x, y, 2.4):
                placer.add(x, y, 2.4)
                prims += _vehicle("car", x, y, heading + math.pi / 2 + rng.choice([0, math.pi]), rng)
    # Pedestrians on the sidewalks, some crossing.
    for _ in range(int(rng.integers(3, 14))):
        side = rng.choice([-1, 1])
        u = side * (road_half + rng.uniform(0.4, walk - 0.3))
        v = rng.uniform(-45, 45)
        if rng.random() < 0.15:
            u = rng.uniform(-road_half, road_half)
        x, y = world(u, v)
        if placer.free(x, y, 0.4):
            placer.add(x, y, 0.4)
            peds = _pedestrian(x, y, rng)
            if abs(u) < road_half:
                for p in peds:
                    p.center[2] -= KERB
            prims += peds
    # Traffic cones and barriers along a work zone at the road edge.
    if rng.random() < 0.7:
        side = rng.choice([-1, 1])
        v0 = rng.uniform(-40, 30)
        for i in range(int(rng.integers(3, 9))):
            u, v = side * (road_half - rng.uniform(0.3, 1.5)), v0 + i * rng.uniform(1.5, 3.0)
            x, y = world(u, v)
            if placer.free(x, y, 0.3):
                placer.add(x, y, 0.3)
                col = np.array([1.0, 0.45, 0.05]) if rng.random() < 0.7 else _shared_palette(rng)
                h = rng.uniform(0.3, 0.4)
                prims.append(_box([x, y, GROUND_Z + h], [0.17, 0.17, h], rng.uniform(0, 1), C["traffic_cone"], col, 2,
                                  6.0))
    for _ in range(int(rng.integers(0, 3))):
        side = rng.choice([-1, 1])
        v0 = rng.uniform(-45, 35)
        u = side * (road_half + rng.uniform(-0.6, 0.2))
        for i in range(int(rng.integers(2, 6))):
            x, y = world(u, v0 + i * 2.6)
            if placer.free(x, y, 1.0):
                placer.add(x, y, 1.0)
                col = _shared_palette(rng) if rng.random() < 0.6 else np.array([0.9, 0.9, 0.9])
                prims.append(_box([x, y, GROUND_Z + 0.5], [1.25, 0.25, 0.5], heading, C["barrier"], col, 2, 2.0))
    # Trees and bushes between the sidewalk and the buildings.
    for _ in range(int(rng.integers(4, 16))):
        side = rng.choice([-1, 1])
        u = side * (road_half + walk + rng.uniform(0.5, 5.0))
        v = rng.uniform(-48, 48)
        x, y = world(u, v)
        if in_cross(v) or not placer.free(x, y, 1.5):
            continue
        placer.add(x, y, 1.5)
        leaf = np.clip(np.array([0.15, 0.45, 0.12]) * rng.uniform(0.5, 1.5) + rng.normal(0, 0.05, 3), 0, 1)
        if rng.random() < 0.6:
            h = rng.uniform(3, 6)
            r = rng.uniform(1.2, 2.6)
            prims.append(_box([x, y, GROUND_Z + h / 2], [0.18, 0.18, h / 2], 0.0, C["vegetation"],
                              np.array([0.35, 0.25, 0.15])))
            prims.append(_ell([x, y, GROUND_Z + h + r * 0.6], [r, r, r * 0.9], 0.0, C["vegetation"], leaf))
        else:
            r = rng.uniform(0.6, 1.5)
            prims.append(_ell([x, y, GROUND_Z + r * 0.5], [r, r * rng.uniform(0.7, 1.4), r * 0.7], rng.uniform(0, 3),
                              C["vegetation"], leaf))
    # Buildings and walls (manmade) set back from the kerb, plus poles.
    for side in (-1, 1):
        v = -60.0
        while v < 60.0:
            width = rng.uniform(8, 25)
            gap = rng.uniform(0, 8)
            vc = v + width / 2
            if not in_cross(vc, width / 2) and rng.random() < 0.85:
                depth = rng.uniform(8, 20)
                setback = rng.uniform(3.0, 12.0)
                u = side * (road_half + walk + setback + depth / 2)
                x, y = world(u, vc)
                h = rng.uniform(4, 22)
                col = _shared_palette(rng) if rng.random() < 0.5 else _rgb(rng, 0.3, 0.9)
                prims.append(_box([x, y, GROUND_Z + h / 2], [depth / 2, width / 2, h / 2], heading - math.pi / 2,
                                  C["manmade"], col, 1, rng.uniform(0.5, 1.2)))
            elif rng.random() < 0.5:
                u = side * (road_half + walk + rng.uniform(0.3, 2.0))
                x, y = world(u, vc)
                prims.append(_box([x, y, GROUND_Z + 0.9], [0.15, width / 2, 0.9], heading - math.pi / 2,
                                  C["manmade"], _rgb(rng, 0.3, 0.8), 2, 1.0))
            v += width + gap
    for _ in range(int(rng.integers(2, 8))):
        side = rng.choice([-1, 1])
        u, v = side * (road_half + 0.5), rng.uniform(-48, 48)
        x, y = world(u, v)
        if placer.free(x, y, 0.3):
            placer.add(x, y, 0.3)
            h = rng.uniform(3, 7)
            prims.append(_box([x, y, GROUND_Z + KERB + h / 2], [0.1, 0.1, h / 2], 0.0, C["manmade"], _rgb(rng, 0.2, 0.6)))
    scene.prims = prims
    return scene


# ---- rendering -----------------------------------------------------------------------------------
@lru_cache(maxsize=8)
def _camera_rays(key: tuple) -> list[tuple[np.ndarray, np.ndarray]]:
    """Per camera: origin [3] and unit ray directions [H, W, 3] in the LiDAR frame."""
    rig_cams, width, height = key
    out = []
    for k_flat, t_flat, w0, h0 in rig_cams:
        k = np.array(k_flat).reshape(3, 3).copy()
        t = np.array(t_flat).reshape(4, 4)
        k[0] *= width / w0
        k[1] *= height / h0
        us, vs = np.meshgrid(np.arange(width) + 0.5, np.arange(height) + 0.5)
        pix = np.stack([us, vs, np.ones_like(us)], -1)
        dirs = pix @ np.linalg.inv(k).T @ t[:3, :3].T
        dirs /= np.linalg.norm(dirs, axis=-1, keepdims=True)
        # float32 halves the memory traffic of the per-primitive ray tests (the renderer's hot loop)
        out.append((t[:3, 3].copy(), dirs.astype(np.float32)))
    return out


def _rig_key(rig: Rig, width: int, height: int) -> tuple:
    cams = tuple(
        (tuple(c.intrinsics.flatten()), tuple(c.sensor2lidar.flatten()), c.width, c.height) for c in rig.cameras
    )
    return (cams, width, height)


def scaled_intrinsics(rig: Rig, width: int, height: int) -> list[np.ndarray]:
    out = []
    for c in rig.cameras:
        k = c.intrinsics.copy()
        k[0] *= width / c.width
        k[1] *= height / c.height
        out.append(k)
    return out


def _texture(prim: Prim, local: np.ndarray, normal_axis: np.ndarray) -> np.ndarray:
    """Brightness multiplier [M] from the hit points in the primitive's local frame [M, 3]."""
    s = prim.tex_scale
    if prim.texture == 1:  # windows on the sides, darker glass
        gx = np.mod(local[:, 0] * s + local[:, 1] * s, 3.0) < 1.6
        gz = np.mod(local[:, 2] * s, 3.2) < 1.7
        win = gx & gz & (normal_axis != 2)
        return np.where(win, 0.45, 1.0)
    if prim.texture == 2:  # horizontal stripes
        return np.where(np.mod(local[:, 2] * s * 2.0, 1.0) < 0.25, 0.7, 1.0)
    if prim.texture == 3:  # leafy noise
        return 0.8 + 0.2 * np.sin(local[:, 0] * 9.0) * np.sin(local[:, 1] * 11.0 + local[:, 2] * 7.0)
    return np.ones(len(local))


def _intersect(prim: Prim, origin: np.ndarray, dirs: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Ray hits with one primitive. dirs [M, 3] -> t [M] (inf = miss), normal [M, 3] (world), face axis [M]."""
    rot = prim.rotation().astype(np.float32)
    o = (rot.T @ (origin - prim.center)).astype(np.float32)
    d = dirs @ rot  # = (rot.T @ d.T).T
    half = prim.half.astype(np.float32)
    if prim.kind == 0:
        with np.errstate(divide="ignore", invalid="ignore"):
            inv = 1.0 / d
            t1 = (-half - o) * inv
            t2 = (half - o) * inv
        tlo = np.minimum(t1, t2)
        thi = np.maximum(t1, t2)
        axis = np.argmax(tlo, axis=1)
        tmin = np.take_along_axis(tlo, axis[:, None], 1)[:, 0]
        tmax = thi.min(axis=1)
        hit = (tmax >= tmin) & (tmin > 0.05)
        t = np.where(hit, tmin, np.inf)
        n_local = np.zeros_like(d)
        sign = -np.sign(np.take_along_axis(d, axis[:, None], 1)[:, 0])
        n_local[np.arange(len(d)), axis] = sign
    else:
        os_ = o / half
        ds = d / half
        a = (ds * ds).sum(1)
        b = 2 * (ds @ os_)
        cc = os_ @ os_ - 1.0
        disc = b * b - 4 * a * cc
        with np.errstate(invalid="ignore"):
            t = (-b - np.sqrt(disc)) / (2 * a)
        hit = (disc >= 0) & (t > 0.05)
        t = np.where(hit, t, np.inf)
        p = os_ + np.where(hit, t, 0)[:, None] * ds
        n_local = p / half
        n_local /= np.linalg.norm(n_local, axis=1, keepdims=True) + 1e-9
        axis = np.full(len(d), 3)
    return t, n_local @ rot.T, axis


def _project_bbox(prim: Prim, lidar2cam: np.ndarray, k: np.ndarray, width: int, height: int) -> tuple | None:
    """Pixel bounding box (u0, u1, v0, v1) of the primitive in a camera, or None when it is not visible."""
    corners = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]) * prim.half
    world = corners @ prim.rotation().T + prim.center
    cam = world @ lidar2cam[:3, :3].T + lidar2cam[:3, 3]
    z = cam[:, 2]
    if (z <= 0.1).all():
        return None
    if (z <= 0.1).any():
        return (0, width, 0, height)  # straddles the image plane: test every pixel
    uv = cam @ k.T
    u = uv[:, 0] / uv[:, 2]
    v = uv[:, 1] / uv[:, 2]
    u0, u1 = int(max(math.floor(u.min()), 0)), int(min(math.ceil(u.max()) + 1, width))
    v0, v1 = int(max(math.floor(v.min()), 0)), int(min(math.ceil(v.max()) + 1, height))
    if u0 >= u1 or v0 >= v1:
        return None
    return (u0, u1, v0, v1)


def render(scene: Scene, rig: Rig, width: int, height: int) -> tuple[list[np.ndarray], list[np.ndarray], list]:
    """Ray-cast every camera. Returns per camera: RGB uint8 [H, W, 3], label uint8 [H, W], depth float32 [H, W].

    Label 255 = sky. Depth is the ray length (m) to the first surface.
    """
    rays = _camera_rays(_rig_key(rig, width, height))
    ks = scaled_intrinsics(rig, width, height)
    images, labels, depths = [], [], []
    for cam, (origin, dirs), k in zip(rig.cameras, rays, ks, strict=True):
        flat = dirs.reshape(-1, 3)
        # Ground: road level first, then the kerb level where the road-level point is a sidewalk.
        with np.errstate(divide="ignore", invalid="ignore"):
            t = (GROUND_Z - origin[2]) / flat[:, 2]
        t = np.where((flat[:, 2] < -1e-4) & (t > 0), t, np.inf)
        p = origin + np.where(np.isfinite(t), t, 0)[:, None] * flat
        cls = scene.ground_class(p[:, 0], p[:, 1])
        with np.errstate(divide="ignore", invalid="ignore"):
            t_k = (GROUND_Z + KERB - origin[2]) / flat[:, 2]
        p_k = origin + np.where(np.isfinite(t_k) & (t_k > 0), t_k, 0)[:, None] * flat
        cls_k = scene.ground_class(p_k[:, 0], p_k[:, 1])
        use_k = np.isfinite(t) & (cls_k == C["sidewalk"]) & (t_k > 0)
        t = np.where(use_k, t_k, t)
        p = np.where(use_k[:, None], p_k, p)
        cls = np.where(use_k, cls_k, cls)
        far = t > 200
        t[far] = np.inf
        depth = t.reshape(height, width)
        label = np.where(np.isfinite(t), cls, 255).astype(np.uint8).reshape(height, width)
        color = scene.ground_color(p[:, 0], p[:, 1], cls).reshape(height, width, 3)
        shade = np.full((height, width), 0.4 + 0.6 * SUN[2])
        # sky
        elev = flat[:, 2].reshape(height, width)
        sky = np.stack([0.55 + 0.3 * elev, 0.7 + 0.2 * elev, 0.95 * np.ones_like(elev)], -1)
        color = np.where(np.isfinite(depth)[..., None], color, sky)
        shade = np.where(np.isfinite(depth), shade, 1.0)
        lidar2cam = cam.lidar2cam
        for prim in scene.prims:
            box = _project_bbox(prim, lidar2cam, k, width, height)
            if box is None:
                continue
            u0, u1, v0, v1 = box
            sub = dirs[v0:v1, u0:u1].reshape(-1, 3)
            th, normal, axis = _intersect(prim, origin, sub)
            cur = depth[v0:v1, u0:u1].reshape(-1)
            closer = th < cur
            if not closer.any():
                continue
            idx = np.nonzero(closer)[0]
            vv, uu = np.divmod(idx, u1 - u0)
            vv += v0
            uu += u0
            hit_pts = origin + th[idx, None] * sub[idx]
            local = (hit_pts - prim.center) @ prim.rotation()
            depth[vv, uu] = th[idx]
            label[vv, uu] = prim.label
            color[vv, uu] = prim.color * _texture(prim, local, axis[idx])[:, None]
            shade[vv, uu] = 0.35 + 0.65 * np.clip(normal[idx] @ SUN, 0, 1)
        # Distance haze and a little sensor noise.
        haze = np.where(np.isfinite(depth), np.clip(depth / 160.0, 0, 0.6), 0)[..., None]
        rgb = (color * shade[..., None]) * (1 - haze) + np.array([0.7, 0.75, 0.8]) * haze
        noise_rng = np.random.default_rng(scene.seed * 7 + len(images))
        rgb = rgb + noise_rng.normal(0, 0.012, rgb.shape)
        images.append((np.clip(rgb, 0, 1) * 255).astype(np.uint8))
        labels.append(label)
        depths.append(depth.astype(np.float32))
    return images, labels, depths


# ---- labels --------------------------------------------------------------------------------------
def voxelize(scene: Scene) -> np.ndarray:
    """Dense labels uint8 [200, 200, 16] on SurroundOcc's grid (0 = empty)."""
    grid = np.zeros(GRID, dtype=np.uint8)
    xs = PC_RANGE[0] + (np.arange(GRID[0]) + 0.5) * VOXEL
    ys = PC_RANGE[1] + (np.arange(GRID[1]) + 0.5) * VOXEL
    gx, gy = np.meshgrid(xs, ys, indexing="ij")
    cls = scene.ground_class(gx, gy)
    z = scene.ground_height(cls)
    zi = np.floor((z - PC_RANGE[2]) / VOXEL).astype(int)
    ii, jj = np.meshgrid(np.arange(GRID[0]), np.arange(GRID[1]), indexing="ij")
    grid[ii, jj, zi] = cls
    zs = PC_RANGE[2] + (np.arange(GRID[2]) + 0.5) * VOXEL
    for prim in scene.prims:
        r = np.abs(prim.rotation()[:2, :2]) @ prim.half[:2]
        lo = np.floor((prim.center - np.array([r[0], r[1], prim.half[2]]) - PC_RANGE[:3]) / VOXEL).astype(int)
        hi = np.floor((prim.center + np.array([r[0], r[1], prim.half[2]]) - PC_RANGE[:3]) / VOXEL).astype(int) + 1
        lo = np.maximum(lo, 0)
        hi = np.minimum(hi, GRID)
        if (lo >= hi).any():
            continue
        px, py, pz = np.meshgrid(xs[lo[0]:hi[0]], ys[lo[1]:hi[1]], zs[lo[2]:hi[2]], indexing="ij")
        pts = np.stack([px, py, pz], -1).reshape(-1, 3)
        local = (pts - prim.center) @ prim.rotation()
        if prim.kind == 0:
            inside = (np.abs(local) <= prim.half).all(1)
        else:
            inside = ((local / prim.half) ** 2).sum(1) <= 1.0
        block = grid[lo[0]:hi[0], lo[1]:hi[1], lo[2]:hi[2]].reshape(-1)
        block[inside] = prim.label
        grid[lo[0]:hi[0], lo[1]:hi[1], lo[2]:hi[2]] = block.reshape(hi - lo)
        ci = np.floor((prim.center - PC_RANGE[:3]) / VOXEL).astype(int)
        if (ci >= 0).all() and (ci < GRID).all():
            grid[tuple(ci)] = prim.label
    return grid


def dense_to_points(grid: np.ndarray) -> np.ndarray:
    """(N, 4) int16 [x, y, z, label] of the non-empty voxels (SurroundOcc's label file layout)."""
    idx = np.argwhere(grid > 0)
    return np.concatenate([idx, grid[grid > 0][:, None]], 1).astype(np.int16)


# ---- dataset writing -----------------------------------------------------------------------------
def sample_seed(split: str, index: int, base_seed: int = 0) -> int:
    return SPLIT_SEED[split] * 1000 + index + base_seed * 7919


def token_for(seed: int) -> str:
    return hashlib.sha1(f"synth-{seed}".encode()).hexdigest()[:32]


def generate_sample(seed: int, out: Path, rig: Rig, width: int, height: int) -> dict:
    """Render and voxelise one scene into ``out``; returns its info dict (SurroundOcc layout)."""
    scene = make_scene(seed)
    images, _, _ = render(scene, rig, width, height)
    token = token_for(seed)
    ks = scaled_intrinsics(rig, width, height)
    cams = {}
    for cam, img, k in zip(rig.cameras, images, ks, strict=True):
        rel = f"samples/{cam.name}/{token}.jpg"
        (out / "samples" / cam.name).mkdir(parents=True, exist_ok=True)
        _atomic_save_jpeg(img, out / rel)
        cams[cam.name] = {
            "data_path": rel,
            "type": cam.name,
            "cam_intrinsic": k,
            "sensor2lidar_rotation": cam.sensor2lidar[:3, :3].copy(),
            "sensor2lidar_translation": cam.sensor2lidar[:3, 3].copy(),
            "width": width,
            "height": height,
        }
    occ_rel = f"occ/{token}.npy"
    (out / "occ").mkdir(parents=True, exist_ok=True)
    tmp = out / f"occ/{token}.tmp.npy"
    np.save(tmp, dense_to_points(voxelize(scene)))
    os.replace(tmp, out / occ_rel)
    return {"token": token, "seed": seed, "cams": cams, "occ_path": occ_rel, "scene_token": f"synth-{seed}"}


def _atomic_save_jpeg(img: np.ndarray, path: Path) -> None:
    tmp = path.with_name(path.name + ".tmp")
    Image.fromarray(img).save(tmp, format="JPEG", quality=92)
    os.replace(tmp, path)


def _worker(args: tuple) -> dict:
    seed, out, width, height = args
    return generate_sample(seed, Path(out), Rig.nuscenes(), width, height)


def generate(
    out: str | Path, n: int, split: str, width: int = 320, height: int = 180, workers: int = 2, base_seed: int = 0,
    progress: bool = True,
) -> Path:
    """Generate ``n`` scenes of ``split`` into ``out`` (resuming: scenes already listed are kept).

    Returns the info pkl path. Deterministic: scene i of a split always has the same seed.
    """
    from multiprocessing import get_context

    from tqdm import tqdm

    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    info_path = out / f"infos_{split}.pkl"
    seeds = [sample_seed(split, i, base_seed) for i in range(n)]
    jobs = [(s, str(out), width, height) for s in seeds]
    infos: list[dict] = []
    bar = tqdm(total=n, desc=f"synth {split}", unit="scene", disable=not progress)
    if workers <= 1:
        for j in jobs:
            infos.append(_worker(j))
            bar.update()
    else:
        with get_context("fork").Pool(workers) as pool:
            for info in pool.imap(_worker, jobs, chunksize=4):
                infos.append(info)
                bar.update()
    bar.close()
    meta = {"generator": "m2occ-synth", "version": 1, "split": split, "n": n, "width": width, "height": height,
            "base_seed": base_seed, "pc_range": PC_RANGE, "grid": GRID}
    tmp = info_path.with_name(info_path.name + ".tmp")
    with open(tmp, "wb") as f:
        pickle.dump({"infos": infos, "metadata": meta}, f, protocol=4)
    os.replace(tmp, info_path)
    return info_path
