"""Image decoding for inference: strict JPEG/PNG checks, decoded at (near) the model's input size, in parallel.

A 1600x900 JPEG for a 288x160 network input does not need its full-size decode: libjpeg can produce the
image directly at 1/2, 1/4 or 1/8 of its size by DCT scaling, several times faster than decoding it
whole and resizing. JPEGs decode with libjpeg-turbo through simplejpeg, straight into an RGB array
(measured ~10-20 % faster than Pillow's ``draft``, identical pixels); Pillow decodes PNGs, and any JPEG
simplejpeg will not take cleanly (CMYK, a libjpeg warning such as a truncated stream) is decoded by
Pillow as before, which refuses corrupt data. We use the largest such scale that (a) divides both image sides
exactly, so the reduced image covers exactly the native frame and the calibration needs no correction
at all, and (b) still leaves at least the network's input size, so the final (antialiased) resize only
shrinks. Other images (PNG, sides not divisible) are decoded whole. Every image is then resized to the
network input here, in the decoding thread, and the whole frame's images decode in parallel (Pillow
releases the GIL while decoding), off the event loop.

Checks, each naming the camera's field: empty data, not JPEG/PNG, 0 pixels, more than ``max_pixels``
(decided from the header, before any pixel is decoded), decompression bombs, truncated or corrupt data.
"""

from __future__ import annotations

import io
import warnings
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass

import numpy as np
from PIL import Image

from m2occ.model.errors import InputError

try:
    import simplejpeg
except ImportError:  # an optional speed-up: Pillow decodes JPEGs too
    simplejpeg = None

DCT_SCALES = (8, 4, 2)


@dataclass
class Decoded:
    image: Image.Image  # RGB at the requested output size
    native_size: tuple[int, int]  # (width, height) of the encoded image
    dct_scale: int  # 1 = decoded whole


def dct_scale(native: tuple[int, int], target: tuple[int, int]) -> int:
    """The JPEG DCT reduction (8, 4, 2 or 1) for a ``native`` (w, h) image shown at ``target`` (w, h)."""
    w, h = native
    tw, th = target
    for s in DCT_SCALES:
        if w % s == 0 and h % s == 0 and w // s >= tw and h // s >= th:
            return s
    return 1


# The size an image is decoded to: fixed (w, h), a function of its native (w, h), or None (native).
Size = tuple[int, int] | Callable[[int, int], tuple[int, int]] | None


def decode_image(data: bytes, field: str, max_pixels: int, size: Size = None, fast: bool = True) -> Decoded:
    """JPEG/PNG bytes -> RGB image resized to ``size`` (w, h) (None = native size; a function: of the native size),
    or ``InputError`` naming ``field``.

    ``fast`` allows the DCT-scaled decode (JPEG only).
    """
    if not data:
        raise InputError(field, "image is empty")
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("error", Image.DecompressionBombWarning)
            im = Image.open(io.BytesIO(data))
            if im.format not in ("JPEG", "PNG"):
                raise InputError(field, f"must be JPEG or PNG, got {im.format or 'unknown'}")
            native = im.size
            w, h = native
            if w == 0 or h == 0:
                raise InputError(field, "image has 0 pixels")
            if w * h > max_pixels:
                raise InputError(field, f"image of {w}x{h} pixels is over the limit of {max_pixels}")
            if callable(size):  # the model's fit of this image's own size (ModelConfig.fit_size)
                size = size(w, h)
            scale = dct_scale(native, size) if fast and size is not None and im.format == "JPEG" else 1
            try:
                turbo = _turbo_decode(data, native, scale) if im.format == "JPEG" else None
            except ValueError:  # Pillow decides: it reads what libjpeg can, and refuses what is corrupt
                turbo = None
            if turbo is not None:
                rgb = Image.fromarray(turbo)
            else:
                if scale > 1:
                    im.draft("RGB", (w // scale, h // scale))
                    if im.size != (w // scale, h // scale):  # the decoder chose otherwise: decode whole
                        im = Image.open(io.BytesIO(data))
                        scale = 1
                im.load()  # decodes the whole (possibly reduced) image: truncated data fails here
                rgb = im.convert("RGB")
    except InputError:
        raise
    except (Image.DecompressionBombWarning, Image.DecompressionBombError) as exc:
        raise InputError(field, f"decompression bomb refused ({exc})") from exc
    except (OSError, ValueError, SyntaxError) as exc:
        raise InputError(field, f"not a decodable JPEG or PNG image ({exc})") from exc
    if size is not None and rgb.size != size:
        rgb = rgb.resize(size, Image.BILINEAR)
    return Decoded(rgb, native, scale)


def _turbo_decode(data: bytes, native: tuple[int, int], scale: int) -> np.ndarray | None:
    """RGB uint8 [h, w, 3] of a JPEG at 1/``scale`` with simplejpeg, or None (not installed, or another size).

    Raises ``ValueError`` for data libjpeg-turbo cannot decode cleanly (strict mode: warnings are errors)."""
    if simplejpeg is None:
        return None
    w, h = native[0] // scale, native[1] // scale
    # libjpeg-turbo picks the smallest M/8 scale that gives at least this size: exactly 1/scale here
    arr = simplejpeg.decode_jpeg(data, colorspace="RGB", fastdct=False, fastupsample=False, min_width=w,
                                 min_height=h, strict=True)
    return arr if arr.shape[:2] == (h, w) else None


def decode_all(pool: ThreadPoolExecutor, jobs: list[tuple[bytes, str]], max_pixels: int,
               size: Size, fast: bool = True) -> list[Decoded]:
    """Decode ``jobs`` (data, field) in parallel on ``pool``; the first error (in camera order) is raised."""
    futures = [pool.submit(decode_image, data, field, max_pixels, size, fast) for data, field in jobs]
    return [f.result() for f in futures]
