"""
Bad texels: NaN, ±inf and negative values, counted and repaired by a policy
(see :mod:`usdlightcut.texture`).
"""

from __future__ import annotations

import numpy as np

from usdlightcut.errors import BadInputError

__all__ = ["BAD_TEXEL_POLICIES", "BAD_KINDS", "repair_bad_texels"]

#: What :func:`usdlightcut.texture.load_texture` does with NaN, ±inf and negative texels.
BAD_TEXEL_POLICIES = ("zero", "clamp", "error")

#: Texel kinds counted in :attr:`usdlightcut.texture.Texture.bad_texels`.
BAD_KINDS = ("nan", "posinf", "neginf", "negative")


def repair_bad_texels(pixels: np.ndarray, policy: str, name: str) -> dict[str, int]:
    """
    Count bad texels and repair them in place by ``policy``, a block of rows
    at a time (no full-size temporaries).
    """
    height, width = pixels.shape[:2]
    step = max(1, (1 << 20) // max(width, 1))
    counts = dict.fromkeys(BAD_KINDS, 0)
    counts["any"] = 0
    blocks = []
    for start in range(0, height, step):
        block = pixels[start : start + step]
        if np.isfinite(block).all() and not (block < 0).any():
            continue
        nan, posinf, neginf = np.isnan(block), np.isposinf(block), np.isneginf(block)
        negative = block < 0  # −inf included; counted apart below
        counts["nan"] += int(nan.any(axis=-1).sum())
        counts["posinf"] += int(posinf.any(axis=-1).sum())
        counts["neginf"] += int(neginf.any(axis=-1).sum())
        counts["negative"] += int((negative & ~neginf).any(axis=-1).sum())
        counts["any"] += int((nan | posinf | negative).any(axis=-1).sum())
        blocks.append((start, nan, posinf, negative))
    if not counts["any"]:
        return counts
    if policy == "error":
        found = ", ".join(f"{counts[k]} {k}" for k in BAD_KINDS if counts[k])
        raise BadInputError(f"texture {name!r} has bad texels ({found}); see --bad-texels")
    if policy == "clamp" and counts["posinf"]:
        finite_max = np.zeros(pixels.shape[-1], np.float32)
        for start in range(0, height, step):
            block = pixels[start : start + step]
            finite = np.where(np.isfinite(block), block, 0.0)
            finite_max = np.maximum(finite_max, finite.reshape(-1, pixels.shape[-1]).max(axis=0))
    for start, nan, posinf, negative in blocks:
        block = pixels[start : start + step]
        block[nan | negative] = 0.0
        if policy == "clamp" and counts["posinf"]:
            block[posinf] = np.broadcast_to(finite_max, block.shape)[posinf]
        else:
            block[posinf] = 0.0
    return counts
