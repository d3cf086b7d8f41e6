"""
The sums of a region's texels: :class:`RegionStatistics`
=========================================================

What :func:`usdlightcut.core.lights.lights_from_regions` needs of a region R
of a latlong map (radiance L = texture × the dome's scale, texel solid
angle Δω, luminance Y): its RGB energy ``W = Σ L·Δω``, its luminance
energy ``Σ Y·Δω``, the energy-weighted mean direction ``Σ Y·Δω·d / Σ Y·Δω``,
the spread inside its texels, and for the soft rule the solid angle its
light fills, ``(Σ Y·Δω)² / Σ Y²·Δω``
(:func:`usdlightcut.core.concentration.filled_solid_angle`).

Cost. Every statistic is a sum over the region's rows of a row factor
(Δω, sin θ, cos θ) times the row's ``Σ T·[1, sin φ, cos φ]`` (T the texels'
RGB) or ``Σ Y²``, in float64, each rectangle summed once (a refined cut
asks for the same ones at every N). A region a quarter of the map wide or
more reads whole blocks of columns from tables made once, band by band as
first needed (:data:`TABLE_BLOCKS` per row; the ``Σ Y²`` table only if the
soft rule asks), and its two edge strips from the texels. The same numbers
as a per-texel sum, to rounding (1e-16 relative; 1e-10 for the angle of a
sun, whose ``1 − |m|`` cancels).

This module knows nothing of USD.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from threadpoolctl import threadpool_limits

from usdlightcut.core.concentration import row_luminance_sums
from usdlightcut.core.projection.latlong import column_azimuths, row_polar_centres, row_solid_angles
from usdlightcut.core.rig import Region

__all__ = ["RegionStatistics", "TABLE_BLOCKS", "MIN_BLOCK_COLUMNS", "MIN_TABLE_BLOCKS"]

#: Blocks per row of :class:`RegionStatistics`' table (of at least
#: :data:`MIN_BLOCK_COLUMNS` columns each): its float64 row sums take 18 KB
#: per row, 150 MB (9 % of the float32 map) at 16384×8192, and a region
#: reads only its edge columns, less than two blocks per row, from the texels.
TABLE_BLOCKS = 256
MIN_BLOCK_COLUMNS = 16

#: Regions narrower than this many whole blocks (a quarter of the map) are
#: summed from their texels (the table saves them little). Measured at
#: 4096×2048: N = 16 0.12 s (a per-region pass 0.13), N = 256 0.13 (0.15),
#: the ladder 1…48 with a memo 0.24 s (1.4).
MIN_TABLE_BLOCKS = 64


@dataclass(frozen=True)
class _RowFactors:
    """What every region's pass needs of the map's rows and columns."""

    scale: np.ndarray  # RGB factor to radiance
    weights: np.ndarray  # luminance weights × scale
    solid_angle: np.ndarray  # per row
    sin_theta: np.ndarray  # per row
    cos_theta: np.ndarray  # per row
    # Per column [1, sin φ, cos φ]: one product per row and channel gives
    # Σ_i T, Σ_i T·sin φ_i, Σ_i T·cos φ_i — the RGB sums and, through the
    # luminance weights, the centroid's x and z.
    azimuth_basis: np.ndarray

    @classmethod
    def of(cls, height: int, width: int, scale: np.ndarray, luminance_weights: np.ndarray) -> "_RowFactors":
        theta = row_polar_centres(height)
        phi = column_azimuths(width)
        return cls(scale, np.asarray(luminance_weights, dtype=np.float64) * scale, row_solid_angles(height, width),
                   np.sin(theta), np.cos(theta), np.stack([np.ones(width), np.sin(phi), np.cos(phi)], axis=1))


class RegionStatistics:
    """
    ``statistics(region)``: ``(energy W RGB, luminance energy, energy-weighted
    mean direction, spread within the texels)`` of a region of one map at
    one scale, or None if it holds no energy; each rectangle is summed once.
    Each row is summed once over :data:`TABLE_BLOCKS` blocks of columns (the
    first time a wide region covers it); a wide region reads its whole blocks
    from that table and its edge columns from the texels, a narrow one its texels.

    Examples
    --------
    Two halves carry what the whole does:

    >>> rgb = np.random.default_rng(0).random((8, 200, 3)).astype(np.float32)
    >>> statistics = RegionStatistics(rgb, scale=np.ones(3), luminance_weights=np.full(3, 1 / 3))
    >>> whole, left, right = (statistics(r) for r in (Region(0, 8, 0, 200), Region(0, 8, 0, 77), Region(0, 8, 77, 200)))
    >>> bool(np.allclose(whole[0], left[0] + right[0], rtol=1e-14, atol=0))
    True
    """

    def __init__(self, rgb: np.ndarray, *, scale: np.ndarray, luminance_weights: np.ndarray):
        height, width = rgb.shape[:2]
        self.rgb = rgb
        self.rows = _RowFactors.of(height, width, np.asarray(scale, np.float64), luminance_weights)
        self.block = max(MIN_BLOCK_COLUMNS, width // TABLE_BLOCKS)
        start = column_azimuths(width)[:: self.block][: width // self.block]  # each block's first φ
        self._block_sin, self._block_cos = np.sin(start), np.cos(start)
        self._table = _BandedTable(height, (9, width // self.block), width,
                                   lambda rows: _block_rows(rgb[rows], self.block))
        self._squares = _BandedTable(height, (width // self.block,), width,
                                     lambda rows: _block_squares(rgb[rows], self.rows.weights, self.block))
        self._known: dict[Region, tuple | None] = {}
        self._filled: dict[Region, float] = {}

    @classmethod
    def shared(cls, memo: dict | None, rgb: np.ndarray, *, scale: np.ndarray,
               luminance_weights: np.ndarray) -> "RegionStatistics":
        """
        The statistics of ``rgb`` at ``scale`` kept in ``memo`` (made and
        kept there the first time), or new ones if ``memo`` is None.
        """
        scale = np.asarray(scale, np.float64)
        weights = np.asarray(luminance_weights, np.float64)
        if memo is None:
            return cls(rgb, scale=scale, luminance_weights=weights)
        # The entry holds the map, so its id cannot be another map's while the entry lives.
        key = ("region statistics", id(rgb), rgb.shape, rgb.dtype.str, scale.tobytes(), weights.tobytes())
        if key not in memo:
            memo[key] = cls(rgb, scale=scale, luminance_weights=weights)
        return memo[key]

    def __call__(self, region: Region) -> tuple | None:
        region = Region(*region)
        if region not in self._known:
            self._known[region] = _statistics(self.row_sums(region), region.row0, region.row1, self.rows)
        return self._known[region]

    def row_sums(self, region: Region) -> np.ndarray:
        """``Σ_columns T·[1, sin φ, cos φ]`` of each row of ``region``: ``(rows, 3 channels, 3)``."""
        r0, r1, c0, c1 = region
        block, whole = self.block, self._columns(c0, c1)
        if whole is None:  # a narrow region: its texels cost less than the table
            return _texel_row_sums(self.rgb, region, self.rows.azimuth_basis)
        first, last = whole
        part = self._table.rows(r0, r1)[:, :, first:last].reshape(r1 - r0, 3, 3, last - first)
        sin0, cos0 = self._block_sin[first:last], self._block_cos[first:last]
        sines = part[:, :, 1] @ sin0 + part[:, :, 2] @ cos0  # Σ T sin(φ₀ + δ)
        cosines = part[:, :, 1] @ cos0 - part[:, :, 2] @ sin0  # Σ T cos(φ₀ + δ)
        sums = np.stack([part[:, :, 0].sum(axis=-1), sines, cosines], axis=-1)
        for edge in (Region(r0, r1, c0, first * block), Region(r0, r1, last * block, c1)):
            if edge.width > 0:
                sums += _texel_row_sums(self.rgb, edge, self.rows.azimuth_basis)
        return sums


    def _columns(self, c0: int, c1: int) -> tuple[int, int] | None:
        """The whole table blocks ``first:last`` of columns ``c0:c1``, or None for a region summed from its texels."""
        block, width = self.block, self.rgb.shape[1]
        first, last = -(-c0 // block), min(c1, width - width % block) // block
        return None if last - first < MIN_TABLE_BLOCKS else (first, last)

    def filled_solid_angle(self, region: Region) -> float:
        """
        ``(Σ Y·Δω)² / Σ Y²·Δω`` of ``region``
        (:func:`usdlightcut.core.concentration.filled_solid_angle`, from
        the tables), 0 for a region of no light.
        """
        region = Region(*region)
        if region not in self._filled:
            r0, r1, c0, c1 = region
            weights, whole = self.rows.weights, self._columns(c0, c1)
            if whole is None:
                squares = row_luminance_sums(self.rgb[r0:r1, c0:c1], weights)[1]
            else:
                first, last = whole
                squares = self._squares.rows(r0, r1)[:, first:last].sum(axis=1)
                for a, b in ((c0, first * self.block), (last * self.block, c1)):
                    if b > a:
                        squares += row_luminance_sums(self.rgb[r0:r1, a:b], weights)[1]
            statistics = self(region)
            square = float(self.rows.solid_angle[r0:r1] @ squares)
            energy = 0.0 if statistics is None else statistics[1]
            self._filled[region] = energy * energy / square if square > 0.0 and energy > 0.0 else 0.0
        return self._filled[region]


class _BandedTable:
    """Per-row sums of a map, ``(height, *shape)`` float64, made a band of rows at a time as first read, each once."""

    def __init__(self, height: int, shape: tuple[int, ...], width: int, make):
        self.height, self.shape, self.make = height, shape, make
        self.band = max(1, (1 << 17) // width)  # rows made at a time
        self.made = np.zeros(-(-height // self.band), bool)
        self.values: np.ndarray | None = None

    def rows(self, r0: int, r1: int) -> np.ndarray:
        """Rows ``r0:r1``, their bands made once each, always the same way."""
        if self.values is None:
            self.values = np.empty((self.height, *self.shape))
        band = self.band
        missing = np.flatnonzero(~self.made[r0 // band : -(-r1 // band)]) + r0 // band
        if missing.size:
            with threadpool_limits(limits=1, user_api="blas"):  # threads only slow these thin products down
                for index in missing:
                    rows = slice(index * band, min(self.height, (index + 1) * band))
                    self.values[rows] = self.make(rows)
            self.made[missing] = True
        return self.values[r0:r1]


def _block_squares(rgb: np.ndarray, weights: np.ndarray, block: int) -> np.ndarray:
    """Per row of ``rgb`` (a band), ``Σ Y²`` over each whole block of ``block`` columns: ``(rows, W // block)``."""
    blocks = rgb.shape[1] // block
    luminance = (rgb[:, : blocks * block] @ weights).reshape(len(rgb), blocks, block)
    return np.einsum("ijk,ijk->ij", luminance, luminance)

def _texel_row_sums(rgb: np.ndarray, region: Region, basis: np.ndarray) -> np.ndarray:
    """:meth:`RegionStatistics.row_sums` from the texels themselves, ``basis`` per column ``[1, sin φ, cos φ]``."""
    r0, r1, c0, c1 = region
    return _strip_sums(rgb[r0:r1, c0:c1], basis[c0:c1])[:, 0]


def _strip_sums(texels: np.ndarray, basis: np.ndarray) -> np.ndarray:
    """
    ``Σ_b T·basis_b`` over consecutive strips of ``len(basis)`` columns of
    ``texels`` ``(h, strips · len(basis), 3)``: ``(h, strips, 3 channels, 3)``,
    in float64 (a float32 texel converts exactly).
    """
    height, width = texels.shape[:2]
    columns = len(basis)
    strips = width // columns
    sums = np.empty((height, strips, 3, 3))
    step = max(1, (1 << 15) // width)  # 768 KB of float64 at a time: the product finds it in cache
    for row in range(0, height, step):
        part = texels[row : row + step].reshape(-1, strips, columns, 3).transpose(0, 1, 3, 2)
        chunk = np.ascontiguousarray(part, dtype=np.float64).reshape(-1, columns)
        sums[row : row + step] = (chunk @ basis).reshape(-1, strips, 3, 3)
    return sums


def _block_rows(rgb: np.ndarray, block: int) -> np.ndarray:
    """
    Per row of ``rgb`` (a band of rows), ``Σ T·[1, cos δ, sin δ]`` over each
    whole block of ``block`` columns, δ the azimuth from the block's first
    column: ``(rows, 3 channels · 3, W // block)``, float64, blocks last (a
    region reads them along contiguous memory). The same offsets δ serve
    every block, so one matrix product makes them all;
    :meth:`RegionStatistics.row_sums` turns them to ``[1, sin φ, cos φ]``
    with ``sin(φ₀ + δ) = sin φ₀ cos δ + cos φ₀ sin δ``.
    """
    width = rgb.shape[1]
    blocks = width // block
    delta = (2.0 * math.pi / width) * np.arange(block)
    local = np.stack([np.ones(block), np.cos(delta), np.sin(delta)], axis=1)
    sums = _strip_sums(rgb[:, : blocks * block], local)
    return sums.reshape(len(sums), blocks, 9).transpose(0, 2, 1)


def _statistics(sums: np.ndarray, r0: int, r1: int, rows: _RowFactors) -> tuple | None:
    """The statistics of a region from its :meth:`RegionStatistics.row_sums` (rows ``r0:r1``)."""
    dw = rows.solid_angle[r0:r1]
    illuminance = rows.scale * (dw @ sums[:, :, 0])
    row_y = sums[:, :, 0] @ rows.weights
    energy = float(dw @ row_y)
    if energy <= 0.0:
        return None
    x = (sums[:, :, 1] @ rows.weights) * rows.sin_theta[r0:r1]
    z = -(sums[:, :, 2] @ rows.weights) * rows.sin_theta[r0:r1]
    y = row_y * rows.cos_theta[r0:r1]
    mean = np.array([dw @ x, dw @ y, dw @ z]) / energy
    within_texel = float((dw * row_y) @ dw) / (4.0 * math.pi * energy)
    return illuminance, energy, mean, within_texel
