"""
The render check's picture: dome-lit | rig-lit | difference
===========================================================

:func:`write_images`: the two renders and ten times their difference side
by side, at one exposure (the dome-lit mean luminance of the compared
pixels at 0.5), sRGB-encoded, as a PNG tagged as ours.
"""

from __future__ import annotations

import numpy as np

from usdlightcut.core.colour import BT709_LUMINANCE, encode_srgb
from usdlightcut.writers.files import save_bytes
from usdlightcut.writers.preview import preview_png, require_pillow

__all__ = ["side_by_side", "write_images", "DIFFERENCE_GAIN"]

#: The difference image is this many times the difference.
DIFFERENCE_GAIN = 10.0


def side_by_side(dome: np.ndarray, rig: np.ndarray, mask: np.ndarray) -> np.ndarray:
    """
    The picture in [0, 1], sRGB: dome-lit, a 2-pixel white gap, rig-lit, a
    gap, ``|rig − dome| ×`` :data:`DIFFERENCE_GAIN`.

    Examples
    --------
    >>> dome = np.ones((2, 2, 3)); rig = dome * 1.05
    >>> picture = side_by_side(dome, rig, np.ones((2, 2), bool))
    >>> picture.shape, round(float(picture[0, 0, 0]), 4), round(float(picture[0, -1, 0]), 4)
    ((2, 10, 3), 0.7354, 0.5371)
    """
    exposure = 0.5 / max(float(np.mean(dome[mask] @ BT709_LUMINANCE)), 1e-12)
    difference = np.abs(rig - dome) * DIFFERENCE_GAIN
    gap = np.ones((dome.shape[0], 2, 3))
    return np.concatenate([encode_srgb(dome * exposure), gap, encode_srgb(rig * exposure), gap,
                           encode_srgb(difference * exposure)], axis=1)


def write_images(path: str, dome: np.ndarray, rig: np.ndarray, mask: np.ndarray) -> None:
    """:func:`side_by_side` as an 8-bit PNG at ``path`` (needs Pillow)."""
    image_module = require_pillow()[0]
    picture = side_by_side(dome, rig, mask)
    save_bytes(preview_png(image_module.fromarray((picture * 255.0 + 0.5).astype(np.uint8), "RGB")), path)
