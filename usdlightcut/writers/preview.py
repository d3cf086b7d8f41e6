"""
Preview pictures of the cut
===========================

-   :func:`tonemap`: linear radiance → 8-bit sRGB, the documented operator.
-   :func:`preview_image`: the environment with the region borders and a
    marker per light.
-   :func:`preview_png`: as PNG bytes (written by
    :func:`usdlightcut.writers.files.save_bytes`, atomically).
-   :func:`require_pillow`: Pillow, or the error that names its extra.

**Operator.** Radiance is box-filtered down to the preview size (energy
preserving), then scaled so that the log-average luminance of the non-black
pixels maps to 0.18 (Reinhard et al. 2002's key value; black pixels are left
out rather than offset by a δ), compressed by Reinhard's global curve on
luminance ``L/(1 + L)`` applied to R, G and B alike (the hue is kept until a
channel clips at 1, as a saturated bright blue does), and encoded with the
sRGB transfer function (IEC 61966-2-1,
:func:`usdlightcut.core.colour.encode_srgb`). Pillow draws and writes the
image.

**Size.** The texture's size, down to at most ``width`` (default 1024)
columns with the aspect kept.

**Marks.** Region borders in yellow; each light a red disc with a white
rim at its energy centroid, its *area* proportional to its energy (the
brightest light's radius is 0.6 % of the width, at least 2 pixels).

References
----------
-   Reinhard, E., Stark, M., Shirley, P., Ferwerda, J. (2002). Photographic
    tone reproduction for digital images. SIGGRAPH.
-   IEC 61966-2-1:1999, sRGB.
"""

from __future__ import annotations

import io
import math
from typing import Iterable

import numpy as np

from usdlightcut.errors import BadInputError
from usdlightcut.core.projection.latlong import direction_to_uv
from usdlightcut.core.rig import DistantLight, Region
from usdlightcut.core.colour import BT709_LUMINANCE, encode_srgb
from usdlightcut.markers import PNG_SOFTWARE

__all__ = ["tonemap", "preview_image", "preview_png", "preview_size", "require_pillow", "DEFAULT_WIDTH", "SOFTWARE"]

DEFAULT_WIDTH = 1024
SOFTWARE = PNG_SOFTWARE

BORDER = (255, 214, 0)
MARKER = (230, 30, 30)
RIM = (255, 255, 255)


def require_pillow():
    """Pillow's ``(Image, ImageDraw, PngImagePlugin)``, or a BadInputError naming the extra to install."""
    try:
        from PIL import Image, ImageDraw, PngImagePlugin
    except ImportError:
        raise BadInputError(
            "--preview needs Pillow: pip install 'usdlightcut[preview]'"
        ) from None
    return Image, ImageDraw, PngImagePlugin


def preview_size(texture_size: tuple[int, int], width: int = DEFAULT_WIDTH) -> tuple[int, int]:
    """
    ``(width, height)`` of the preview of a ``(W, H)`` texture.

    Examples
    --------
    >>> preview_size((4096, 2048)), preview_size((512, 256))
    ((1024, 512), (512, 256))
    """
    w, h = texture_size
    if w <= width:
        return w, h
    return width, max(1, round(h * width / w))


def _box_filter(rgb: np.ndarray, size: tuple[int, int]) -> np.ndarray:
    """Mean of the texels under each preview pixel (exact box weights)."""
    h, w = rgb.shape[:2]
    out_w, out_h = size
    if (out_w, out_h) == (w, h):
        return np.asarray(rgb, np.float64)
    # Fractional box weights along each axis: rows then columns.
    def weights(n_in: int, n_out: int) -> np.ndarray:
        edges = np.arange(n_out + 1) * n_in / n_out
        m = np.zeros((n_out, n_in))
        for i in range(n_out):
            a, b = edges[i], edges[i + 1]
            lo, hi = int(math.floor(a)), min(n_in, int(math.ceil(b)))
            for k in range(lo, hi):
                m[i, k] = min(b, k + 1) - max(a, k)
        return m / m.sum(axis=1, keepdims=True)

    rows, cols = weights(h, out_h), weights(w, out_w)
    out = np.zeros((out_h, out_w, 3))
    step = max(1, (1 << 20) // w)  # float64 copies of a few MiB at a time
    for start in range(0, h, step):
        stop = min(h, start + step)
        for c in range(3):
            out[..., c] += rows[:, start:stop] @ (np.asarray(rgb[start:stop, :, c], np.float64) @ cols.T)
    return out


def tonemap(radiance: np.ndarray) -> np.ndarray:
    """
    Linear RGB → 8-bit sRGB by the documented operator.

    Examples
    --------
    >>> tonemap(np.full((1, 1, 3), 5.0))[0, 0].tolist()  # the key 0.18 → 0.18/1.18 → sRGB
    [109, 109, 109]
    """
    radiance = np.maximum(np.asarray(radiance, np.float64), 0.0)
    luminance = radiance @ BT709_LUMINANCE
    positive = luminance[luminance > 0]
    if positive.size == 0:
        return np.zeros(radiance.shape, np.uint8)
    log_average = math.exp(float(np.mean(np.log(positive))))
    key = 0.18 / log_average
    # Reinhard's L/(1 + L) on the scaled luminance, applied to RGB alike.
    display = radiance * (key / (1.0 + key * luminance))[..., None]
    return np.round(encode_srgb(display) * 255.0).astype(np.uint8)


def preview_image(
    rgb: np.ndarray,
    regions: Iterable[Region],
    lights: Iterable[DistantLight],
    *,
    rotation: np.ndarray | None = None,
    width: int = DEFAULT_WIDTH,
):
    """
    The preview as a Pillow image.

    Parameters
    ----------
    rgb
        ``(H, W, 3)`` latlong texture, linear.
    regions
        The regions of the cut (their borders are drawn).
    lights
        The lights (world frame); ``rotation`` (dome to world) takes them
        back to the texture's frame.
    width
        Largest width of the picture.
    """
    Image, ImageDraw, _ = require_pillow()
    height_in, width_in = rgb.shape[:2]
    size = preview_size((width_in, height_in), width)
    picture = Image.fromarray(tonemap(_box_filter(rgb, size)), "RGB")
    draw = ImageDraw.Draw(picture)
    sx, sy = size[0] / width_in, size[1] / height_in
    for r in regions:
        x0, y0 = r.col0 * sx, r.row0 * sy
        x1, y1 = r.col1 * sx - 1, r.row1 * sy - 1
        draw.rectangle([x0, y0, max(x0, x1), max(y0, y1)], outline=BORDER)
    lights = list(lights)
    if lights:
        back = np.eye(3) if rotation is None else np.asarray(rotation, np.float64).T
        largest = max(light.energy_fraction for light in lights)
        for light in sorted(lights, key=lambda l: -l.energy_fraction):
            u, v = direction_to_uv(back @ light.direction)
            x, y = float(u) * size[0], float(v) * size[1]
            radius = max(2.0, 0.006 * size[0] * math.sqrt(light.energy_fraction / largest))
            draw.ellipse([x - radius, y - radius, x + radius, y + radius], fill=MARKER, outline=RIM)
    return picture


def preview_png(picture) -> bytes:
    """The picture as PNG bytes, tagged as ours (no time stamp: deterministic)."""
    _, _, PngImagePlugin = require_pillow()
    info = PngImagePlugin.PngInfo()
    info.add_text("Software", SOFTWARE)
    stream = io.BytesIO()
    picture.save(stream, format="PNG", pnginfo=info)
    return stream.getvalue()
