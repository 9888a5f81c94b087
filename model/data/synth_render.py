"""Ray casting of synthetic scenes: camera images, and the voxel labels with their camera visibility mask.

Rendering is exact per camera pixel: the ground (a sloped, gently rolling road-level surface and a
kerb-level one for sidewalks and verges) is intersected by bracketing and bisection, each primitive only for the pixels inside its
projected bounding box, with a z-buffer; shading is Lambertian from one sun plus ambient, with
procedural textures (asphalt noise, lane paint, windows, stripes), a sky gradient, haze and noise.

Labels (``label_grid``) follow SurroundOcc and Occ3D at once, from the rays of all cameras of the rig
(whichever will later be dropped):
* **occupied** = a voxel holding a surface point that a camera ray hits (the point is pushed 2 cm
  into the surface, so a hit on a face lands in the voxel behind that face). This is SurroundOcc's
  label (surfaces that LiDAR sweeps hit, densified) restricted to what the cameras observe: the
  inside of a building or a car is never a label. A voxel hit by pixels of several classes takes
  the majority class.
* **free (0)** = a voxel that some camera ray crosses before it reaches its surface (sampled every
  ``FREE_STEP`` m along every ``free_stride``-th pixel's ray in both image directions; at the 320x180
  default that is ~0.35 m between rays at 50 m, finer than a voxel).
* **255 (not observed)** = everything else: behind surfaces, under the ego, above the grid's top.
  This is Occ3D's ``mask_camera``: unseen space is not scored, so it cannot be "free for free".
Hits win over free: a voxel crossed by one ray and hit by another is occupied.
"""

from __future__ import annotations

import math

import numpy as np

from m2occ.model.data.synth_scene import GRID, PC_RANGE, RAISED, VOXEL, Prim, Scene
from m2occ.model.network.rig import Rig

SUN = np.array([0.35, 0.25, 0.9]) / np.linalg.norm([0.35, 0.25, 0.9])
FREE_STEP = 0.25  # m between free-space samples along a ray (half a voxel)
FREE_MARGIN = 0.05  # m before its surface where a ray's free samples stop
HIT_PUSH = 0.02  # m a hit point is pushed into its surface before voxelising
MAX_DEPTH = 200.0
NEAR = 25.0  # m within which every other free-space ray suffices (rays are dense near the camera)


def camera_rays(rig: Rig, width: int, height: int) -> list[tuple[np.ndarray, np.ndarray]]:
    """Per camera: origin [3] and unit ray directions [H, W, 3] (float32) in the LiDAR frame."""
    out = []
    for cam in rig.cameras:
        k = cam.intrinsics.copy()
        k[0] *= width / cam.width
        k[1] *= height / cam.height
        us, vs = np.meshgrid(np.arange(width) + 0.5, np.arange(height) + 0.5)
        pix = np.stack([us, vs, np.ones_like(us)], -1)
        dirs = pix @ np.linalg.inv(k).T @ cam.sensor2lidar[:3, :3].T
        dirs /= np.linalg.norm(dirs, axis=-1, keepdims=True)
        # float32 halves the memory traffic of the per-primitive ray tests (the renderer's hot loop)
        out.append((cam.sensor2lidar[:3, 3].copy(), dirs.astype(np.float32)))
    return out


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


def _ground_hit(scene: Scene, origin: np.ndarray, dirs: np.ndarray, offset: float, samples: int = 8) -> np.ndarray:
    """Ray length [M] to the ground surface ``base_height + offset`` (inf where it is not hit in front).

    The surface is the sloped plane plus the bounded relief, so the first crossing lies where the ray
    is within ``relief_bound`` of the plane: that interval is sampled and the first sign change refined
    by bisection (the relief's wavelength, >= 40 m, is far longer than the sample spacing on all but
    the most grazing rays).
    """
    gx, gy = scene.slope
    num = scene.z0 + offset + gx * origin[0] + gy * origin[1] - origin[2]  # < 0: the plane is below the camera
    den = dirs[:, 2] - gx * dirs[:, 0] - gy * dirs[:, 1]
    out = np.full(len(dirs), np.inf)
    bound = scene.relief_bound
    down = den < -1e-5
    with np.errstate(divide="ignore", invalid="ignore"):
        t_lo = np.where(down, (num + bound) / den, np.inf)
        t_hi = np.where(down, (num - bound) / den, np.inf)
    cand = np.nonzero(down & (t_lo < MAX_DEPTH))[0]
    if cand.size == 0:
        return out
    if bound == 0:
        out[cand] = t_lo[cand]
        return out
    d = dirs[cand]
    lo, hi = np.maximum(t_lo[cand], 0.0), np.minimum(t_hi[cand], MAX_DEPTH)

    def f(t: np.ndarray) -> np.ndarray:  # ray height above the surface (>0 before the hit)
        p = origin + d * t[:, None]
        return p[..., 2] - (scene.base_height(p[..., 0], p[..., 1]) + offset)

    ts = lo[:, None] + (hi - lo)[:, None] * np.linspace(0.0, 1.0, samples)[None, :]
    # Bracketing needs no precision: float32 halves its cost; the refinement below runs in float64.
    p32 = origin.astype(np.float32) + d.astype(np.float32)[:, None, :] * ts.astype(np.float32)[..., None]
    below = p32[..., 2] - (scene.base_height(p32[..., 0], p32[..., 1]) + offset) <= 0
    first = np.argmax(below, axis=1)
    found = below[np.arange(len(cand)), first]
    a = ts[np.arange(len(cand)), np.maximum(first - 1, 0)]
    b = ts[np.arange(len(cand)), first]
    fa, fb = f(a), f(b)
    for _ in range(4):
        m = 0.5 * (a + b)
        fm = f(m)
        below = fm <= 0
        b, fb = np.where(below, m, b), np.where(below, fm, fb)
        a, fa = np.where(below, a, m), np.where(below, fa, fm)
    # The surface is smooth on the remaining bracket: one linear (false-position) step lands within cm.
    with np.errstate(divide="ignore", invalid="ignore"):
        b = np.where(fa - fb > 1e-9, a + (b - a) * fa / (fa - fb), b)
    out[cand[found]] = b[found]
    return out


def render(
    scene: Scene, rig: Rig, width: int, height: int, rays: list[tuple[np.ndarray, np.ndarray]] | None = None
) -> tuple[list[np.ndarray], list[np.ndarray], list[np.ndarray]]:
    """Ray-cast every camera. Returns per camera: RGB uint8 [H, W, 3], label uint8 [H, W], depth float32 [H, W].

    Label 255 = sky. Depth is the ray length (m) to the first surface, inf for sky.
    """
    rays = rays if rays is not None else camera_rays(rig, width, height)
    ks = scaled_intrinsics(rig, width, height)
    images, labels, depths = [], [], []
    for cam, (origin, dirs), k in zip(rig.cameras, rays, ks, strict=True):
        flat = dirs.reshape(-1, 3).astype(np.float64)
        # Ground: road level first, then the kerb level where the kerb-level point is a raised class.
        t = _ground_hit(scene, origin, flat, 0.0)
        p = origin + np.where(np.isfinite(t), t, 0)[:, None] * flat
        cls = scene.ground_class(p[:, 0], p[:, 1])
        t_k = _ground_hit(scene, origin, flat, scene.kerb)
        p_k = origin + np.where(np.isfinite(t_k), t_k, 0)[:, None] * flat
        cls_k = scene.ground_class(p_k[:, 0], p_k[:, 1])
        use_k = np.isfinite(t_k) & np.isin(cls_k, RAISED)
        t = np.where(use_k, t_k, t)
        p = np.where(use_k[:, None], p_k, p)
        cls = np.where(use_k, cls_k, cls)
        t[t > MAX_DEPTH] = np.inf
        depth = t.reshape(height, width)
        label = np.where(np.isfinite(t), cls, 255).astype(np.uint8).reshape(height, width)
        color = scene.ground_color(p[:, 0], p[:, 1], cls).reshape(height, width, 3)
        shade = np.full((height, width), 0.4 + 0.6 * SUN[2])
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
        haze = np.where(np.isfinite(depth), np.clip(depth / 160.0, 0, 0.6), 0)[..., None]
        rgb = (color * shade[..., None]) * (1 - haze) + np.array([0.7, 0.75, 0.8]) * haze
        noise_rng = np.random.default_rng(scene.seed * 7 + len(images))
        rgb = rgb + noise_rng.normal(0, 0.012, rgb.shape)
        images.append((np.clip(rgb, 0, 1) * 255).astype(np.uint8))
        labels.append(label)
        depths.append(depth.astype(np.float32))
    return images, labels, depths


# ---- labels and visibility ---------------------------------------------------------------------------
_LO = np.array(PC_RANGE[:3])
_HI = np.array(PC_RANGE[3:])
_GRID = np.array(GRID)


def _voxel_index(points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Flat C-order voxel index [M] of points [M, 3] and whether each lies inside the grid."""
    ijk = np.floor((points - _LO) / VOXEL).astype(np.int64)
    inside = ((ijk >= 0) & (ijk < _GRID)).all(1)
    ijk = np.clip(ijk, 0, _GRID - 1)
    return (ijk[:, 0] * GRID[1] + ijk[:, 1]) * GRID[2] + ijk[:, 2], inside


def _exit_length(origin: np.ndarray, dirs: np.ndarray) -> np.ndarray:
    """Ray length [M] at which rays from ``origin`` (inside the grid box) leave it."""
    with np.errstate(divide="ignore", invalid="ignore"):
        t_hi = (_HI - origin) / dirs
        t_lo = (_LO - origin) / dirs
    t = np.where(dirs > 0, t_hi, np.where(dirs < 0, t_lo, np.inf))
    return t.min(1)


def _free_samples(origin: np.ndarray, dirs: np.ndarray, t_from: float, t_end: np.ndarray) -> np.ndarray:
    """Flat voxel indices of points every FREE_STEP m along rays [M, 3] for t in [t_from, t_end[M]] (inside the grid)."""
    first = math.ceil(t_from / FREE_STEP)
    n = np.floor(t_end / FREE_STEP).astype(np.int64) - first + 1  # samples k*FREE_STEP, k = first .. t_end/FREE_STEP
    n = np.clip(n, 0, None)
    total = int(n.sum())
    if total == 0:
        return np.zeros(0, np.int64)
    ray = np.repeat(np.arange(len(n), dtype=np.int32), n)
    k = np.arange(total, dtype=np.int32) - np.repeat((np.cumsum(n) - n).astype(np.int32), n) + first
    # In voxel units from the grid corner; float32 keeps the memory traffic down (errors << a voxel).
    o = ((origin - _LO) / VOXEL).astype(np.float32)
    step = (dirs * (FREE_STEP / VOXEL)).astype(np.float32)
    kf = k.astype(np.float32)
    ijk = [np.clip((o[a] + step[ray, a] * kf).astype(np.int32), 0, GRID[a] - 1) for a in range(3)]
    return (ijk[0] * GRID[1] + ijk[1]) * GRID[2] + ijk[2]


def label_grid(
    rays: list[tuple[np.ndarray, np.ndarray]],
    depths: list[np.ndarray],
    pixel_labels: list[np.ndarray],
    free_stride: int = 2,
) -> tuple[np.ndarray, np.ndarray]:
    """Labels uint8 [200, 200, 16] (0 free, 1..16 class, 255 not observed) and the hit cameras bitmask.

    rays: per camera (origin [3], dirs [H, W, 3]); depths / pixel_labels: per camera [H, W] from ``render``.
    The bitmask (uint8, bit c = camera c of the rig order) tells which cameras hit each occupied voxel.
    """
    n_vox = GRID[0] * GRID[1] * GRID[2]
    observed = np.zeros(n_vox, bool)
    hit_keys = []
    cam_bits = np.zeros(n_vox, np.uint8)
    for c, ((origin, dirs), depth, plab) in enumerate(zip(rays, depths, pixel_labels, strict=True)):
        # Hits: every pixel whose surface point lies in the grid.
        d = dirs.reshape(-1, 3).astype(np.float64)
        t = depth.reshape(-1).astype(np.float64)
        lab = plab.reshape(-1)
        ok = np.isfinite(t) & (lab != 255)
        pts = origin + d[ok] * (t[ok] + HIT_PUSH)[:, None]
        flat, inside = _voxel_index(pts)
        flat, lab_in = flat[inside], lab[ok][inside]
        hit_keys.append(flat * 32 + lab_in)
        cam_bits[np.unique(flat)] |= np.uint8(1 << c)
        # Free space: samples along a subset of the rays, up to just before their surface or the grid's edge.
        # Near the camera rays are dense, so every (2 * free_stride)-th ray suffices up to NEAR m.
        exit_all = _exit_length(origin, dirs.reshape(-1, 3)).reshape(dirs.shape[:2])
        end_all = np.minimum(np.where(np.isfinite(depth), depth - FREE_MARGIN, np.inf), exit_all - 1e-3)
        for stride, t_from, t_to in ((2 * free_stride, 0.0, NEAR), (free_stride, NEAR, np.inf)):
            sub_d = dirs[::stride, ::stride].reshape(-1, 3)
            t_end = np.minimum(end_all[::stride, ::stride].reshape(-1), t_to)
            observed[_free_samples(origin, sub_d, t_from, t_end)] = True
    labels = np.where(observed, 0, 255).astype(np.uint8)
    keys = np.concatenate(hit_keys)
    if keys.size:
        uniq, counts = np.unique(keys, return_counts=True)
        vox, cls = uniq // 32, uniq % 32
        # Majority class per voxel: sort by (voxel, count) and keep the last entry of each voxel.
        order = np.lexsort((counts, vox))
        vox, cls = vox[order], cls[order]
        last = np.r_[vox[1:] != vox[:-1], True]
        labels[vox[last]] = cls[last].astype(np.uint8)
    return labels.reshape(GRID), cam_bits.reshape(GRID)
