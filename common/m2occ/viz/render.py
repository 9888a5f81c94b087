"""Pictures of occupancy grids in the paper's class colours (docs/architecture.md ("Class colours")): BEV, 3D view,
comparison strip.

numpy + Pillow only, so the SDK (``m2occ predict --render``) draws them as ``m2occ render`` does.

* ``bev(labels)``: top-down view, x to the right and y (forward) up, each column coloured by its
  highest occupied voxel and darkened with depth below the top of the grid.
* ``perspective(labels)``: voxels splatted from a camera above and behind the ego, with a z-buffer
  and height shading.
* ``strip(...)``: the camera images (missing ones greyed out and crossed), then one BEV per grid
  (GT, baseline, M²-Occ ...), each with a caption.
All functions return uint8 RGB arrays; ``save_png`` writes them.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
from PIL import Image, ImageDraw

from m2occ.proto.vocab import CLASS_COLORS, CLASS_NAMES

_PALETTE = np.array(CLASS_COLORS, dtype=np.float32)
_BG = np.array([255, 255, 255], dtype=np.float32)


def bev(labels: np.ndarray, scale: int = 2) -> np.ndarray:
    """labels uint8 [X, Y, Z] (255 = ignored, drawn as empty) -> RGB [Y*scale, X*scale, 3]."""
    lab = np.where(labels >= len(CLASS_COLORS), 0, labels)
    x, y, z = lab.shape
    occ = lab > 0
    top = np.where(occ.any(2), z - 1 - np.argmax(occ[:, :, ::-1], axis=2), -1)  # [X, Y]
    cls = np.take_along_axis(lab, np.clip(top, 0, z - 1)[..., None], 2)[..., 0]
    col = _PALETTE[cls] * (0.55 + 0.45 * (np.clip(top, 0, z - 1) / max(z - 1, 1)))[..., None]
    col[top < 0] = _BG
    img = np.transpose(col, (1, 0, 2))[::-1]  # rows = y (forward up), cols = x
    # ego marker
    img = img.copy()
    cy, cx = y // 2, x // 2
    img[cy - 1:cy + 2, cx - 1:cx + 1] = (0, 0, 0)
    out = np.repeat(np.repeat(img, scale, 0), scale, 1)
    return out.clip(0, 255).astype(np.uint8)


def perspective(labels: np.ndarray, size: tuple[int, int] = (480, 640), elevation_deg: float = 35.0) -> np.ndarray:
    """labels [X, Y, Z] -> RGB [H, W, 3]: a view from above and behind the ego, looking forward."""
    h, w = size
    lab = np.where(labels >= len(CLASS_COLORS), 0, labels)
    idx = np.argwhere(lab > 0).astype(np.float32)
    img = np.full((h, w, 3), 255, dtype=np.uint8)
    if len(idx) == 0:
        return img
    cls = lab[lab > 0]
    gx, gy, gz = lab.shape
    # voxel coordinates centred on the ego, in voxels
    p = idx - np.array([gx / 2, gy / 2, 0], dtype=np.float32)
    e = np.radians(elevation_deg)
    dist = gy * 0.9
    cam = np.array([0.0, -dist * np.cos(e), dist * np.sin(e)], dtype=np.float32)
    fwd = -cam / np.linalg.norm(cam)
    right = np.array([1.0, 0.0, 0.0], dtype=np.float32)
    up = np.cross(right, fwd)
    rel = p - cam
    zc = rel @ fwd
    xc = rel @ right
    yc = rel @ up
    f = w * 0.9
    u = (w / 2 + f * xc / zc).astype(int)
    v = (h / 2 - f * yc / zc).astype(int)
    shade = 0.5 + 0.5 * (idx[:, 2] / max(gz - 1, 1))
    colors = (_PALETTE[cls] * shade[:, None]).clip(0, 255).astype(np.uint8)
    order = np.argsort(-zc)  # far first, near last: near voxels overwrite
    r = max(1, int(f / np.median(zc) * 0.6))
    for du in range(-r, r + 1):
        for dv in range(-r, r + 1):
            uu, vv = u[order] + du, v[order] + dv
            ok = (uu >= 0) & (uu < w) & (vv >= 0) & (vv < h)
            img[vv[ok], uu[ok]] = colors[order][ok]
    return img


def _caption(img: np.ndarray, text: str) -> np.ndarray:
    pil = Image.fromarray(img)
    bar = Image.new("RGB", (pil.width, 18), (255, 255, 255))
    ImageDraw.Draw(bar).text((4, 3), text, fill=(0, 0, 0))
    out = Image.new("RGB", (pil.width, pil.height + 18), (255, 255, 255))
    out.paste(bar, (0, 0))
    out.paste(pil, (0, 18))
    return np.asarray(out)


def hstack(imgs: list[np.ndarray], pad: int = 6) -> np.ndarray:
    hmax = max(i.shape[0] for i in imgs)
    cols = []
    for i in imgs:
        canvas = np.full((hmax, i.shape[1], 3), 255, dtype=np.uint8)
        canvas[: i.shape[0]] = i
        cols += [canvas, np.full((hmax, pad, 3), 255, dtype=np.uint8)]
    return np.concatenate(cols[:-1], 1)


def camera_mosaic(images: dict[str, np.ndarray], missing: set[str], height: int = 96) -> np.ndarray:
    """Camera images in two rows (front row FL, F, FR; back row BL, B, BR), missing ones greyed and crossed."""
    layout = [["CAM_FRONT_LEFT", "CAM_FRONT", "CAM_FRONT_RIGHT"], ["CAM_BACK_LEFT", "CAM_BACK", "CAM_BACK_RIGHT"]]
    rows = []
    for names in layout:
        tiles = []
        for n in names:
            im = Image.fromarray(images[n]) if n in images else Image.new("RGB", (160, 90), (200, 200, 200))
            im = im.resize((int(im.width * height / im.height), height))
            arr = np.asarray(im).copy()
            if n in missing:
                gray = arr.mean(2, keepdims=True)
                arr = (gray * 0.3 + 150).astype(np.uint8).repeat(3, 2)
                d = ImageDraw.Draw(pil := Image.fromarray(arr))
                d.line([(0, 0), (pil.width, pil.height)], fill=(200, 0, 0), width=3)
                d.line([(0, pil.height), (pil.width, 0)], fill=(200, 0, 0), width=3)
                d.text((4, 4), f"{n} missing", fill=(120, 0, 0))
                arr = np.asarray(pil)
            tiles.append(arr)
        rows.append(np.concatenate(tiles, 1))
    return np.concatenate(rows, 0)


def strip(images: dict[str, np.ndarray], missing: set[str], grids: list[tuple[str, np.ndarray]]) -> np.ndarray:
    """Cameras (missing greyed out) + one captioned BEV per (caption, labels) grid, side by side."""
    cams = camera_mosaic(images, missing, height=120)
    panels = [_caption(cams, "cameras")]
    for name, g in grids:
        scale = max(1, 240 // g.shape[1])
        panels.append(_caption(bev(g, scale), name))
    return hstack(panels)


def legend(width: int = 900) -> np.ndarray:
    img = Image.new("RGB", (width, 40), (255, 255, 255))
    d = ImageDraw.Draw(img)
    x, y = 4, 4
    for i, name in enumerate(CLASS_NAMES[1:], start=1):
        tw = 8 + 6 * len(name)
        if x + 14 + tw > width:
            x, y = 4, y + 18
        d.rectangle([x, y, x + 12, y + 12], fill=tuple(CLASS_COLORS[i]), outline=(0, 0, 0))
        d.text((x + 16, y + 1), name, fill=(0, 0, 0))
        x += 20 + tw
    return np.asarray(img)


def overview(labels: np.ndarray) -> np.ndarray:
    """BEV and 3D view of one grid side by side (what ``m2occ render`` and ``m2occ predict --render`` draw)."""
    return hstack([bev(labels, max(1, 480 // labels.shape[1])), perspective(labels)])


def save_png(img: np.ndarray, path: str | Path) -> None:
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    Image.fromarray(img).save(path)
