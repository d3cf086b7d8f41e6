"""
The dome's texels summed into blocks, once for every truth
==========================================================

-   :class:`BlockSums`: a map's block sums at any block size, each computed
    once, the coarser ones from the finer.
-   :func:`block_moments`: a map's RGB energy and vector irradiance per
    block, in radiance.

This module knows nothing of USD.
"""

from __future__ import annotations

import threading

import numpy as np

from usdlightcut.core.projection.latlong import block_sums, coarser_block_sums, row_solid_angles

__all__ = ["BlockSums", "block_moments"]


class BlockSums:
    """
    The :func:`usdlightcut.core.projection.block_sums` of one map at any block
    size, each computed once, and a coarser one from a finer one
    (:func:`usdlightcut.core.projection.coarser_block_sums`) instead of another
    pass over the texels: the truths of every effect, and their quarter-block
    checks, share one pass at the finest block.

    Examples
    --------
    >>> sums = BlockSums(np.ones((16, 32, 3), np.float32))
    >>> energy, moment = sums(2)
    >>> coarse, _ = sums(8)  # four times coarser, from the blocks of 2
    >>> energy.shape, coarse.shape, bool(np.isclose(coarse.sum(), energy.sum()))
    ((128, 3), (8, 3), True)
    """

    def __init__(self, rgb: np.ndarray):
        self.rgb = rgb
        self._sums: dict[int, tuple] = {}
        # Truths of several effects may ask at once (DomeReference). Every block side is a power of two
        # (usdlightcut.core.irradiance.block_size), so a coarser level is the same halvings of the finest
        # whichever levels between were made first: what a truth reads does not depend on the others'.
        self._lock = threading.Lock()

    @property
    def finest(self) -> int | None:
        """The smallest block side computed so far (None before any)."""
        with self._lock:
            return min(self._sums, default=None)

    def __call__(self, block: int) -> tuple[np.ndarray, np.ndarray]:
        """``(energy, moment)`` of the blocks of side ``block``, shapes ``(B, 3)`` and ``(B, 3, 3)``."""
        with self._lock:
            return self._made(block)

    def _made(self, block: int) -> tuple[np.ndarray, np.ndarray]:
        if block not in self._sums:
            # A finer block whose side divides this one by a power of two: sum 2×2 groups of it.
            finer = [b for b in self._sums if b < block and block % b == 0 and (block // b) & (block // b - 1) == 0]
            if finer:
                b = max(finer)
                energy, moment, rows, columns = self._sums[b]
                while b < block:
                    energy, moment, rows, columns = coarser_block_sums(energy, moment, rows, columns)
                    b *= 2
            else:
                height, width = self.rgb.shape[:2]
                energy, moment = block_sums(self.rgb, row_solid_angles(height, width), block, batched=True)
                rows, columns = -(-height // block), -(-width // block)
            self._sums[block] = (energy, moment, rows, columns)
        return self._sums[block][:2]


def block_moments(rgb: np.ndarray, scale: np.ndarray, block: int,
                  sums: BlockSums | None = None) -> tuple[np.ndarray, np.ndarray]:
    """
    RGB energy ``Σ L Δω`` ``(B, 3)`` and per-channel vector irradiance
    ``Σ L Δω d`` ``(B, 3, 3)`` of the ``block × block`` blocks of ``rgb``,
    with radiance ``L = scale · rgb``; from ``sums`` when the map has them.
    """
    energy, moment = (sums or BlockSums(rgb))(block)
    return energy * scale, moment * scale[None, :, None]
