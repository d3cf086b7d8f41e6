"""
The dome as cells of texels, refined where a truth's certified error needs it
=============================================================================

-   :class:`Cells`: rectangles of texels of a latlong map, each with its RGB
    energy ``Σ L Δω``, its vector irradiance ``Σ L Δω d``, its luminance, the
    direction of its angular centre and its angular radius (the largest angle
    from that centre to the centre of any of its texels).
-   :func:`grid_cells`: the map as a grid of equal blocks (one pass over the
    texels, :class:`usdlightcut.evaluation.BlockSums`).
-   :func:`quarters`: cells split into their four quarters, read from the
    block sums or summed from their own texels
    (:mod:`usdlightcut.evaluation.refinement` splits the ones a truth's
    bound blames most).

**Why a radius certifies.** Every texel of a cell lies within its radius δ
of the cell's centre c. A function of direction that is exact for a cell
wholly on one side of a boundary (a normal's horizon, a sphere's silhouette)
is then exact for every cell whose cap ``{ω : ∠(ω, c) ≤ δ}`` the boundary
misses, and a cell the boundary crosses errs by at most what lies within
that cap: a bound from geometry, not an estimate from halving the blocks.
The truth the bounds refer to is the texel sum ``Σ_t L_t Δω_t f(d_t)``, each
texel at its centre direction (the evaluator's definition of the dome).

Texel values are taken as non-negative (the texture's hygiene step makes them
so), which the energy bounds rely on.

This module knows nothing of USD.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from usdlightcut.core.projection.latlong import column_azimuths, row_polar_centres, row_solid_angles
from usdlightcut.evaluation.blocks import BlockSums

__all__ = ["GRID_CELLS", "PYRAMID_CELLS", "Cells", "grid_cells", "quarters", "horizon_range", "lit_above"]

#: Cells of the grid every certified truth starts from (one pass over the
#: texels); :class:`usdlightcut.evaluation.refinement.Refinement` splits them where the truth's bound needs it.
GRID_CELLS = 1 << 11

#: The finest blocks summed in the one pass over the texels (16 quarters of
#: a grid cell): quarters down to them are read from those sums, finer ones
#: summed from the cell's own texels.
PYRAMID_CELLS = GRID_CELLS << 4


def _direction(theta: np.ndarray, phi: np.ndarray) -> np.ndarray:
    """The latlong direction ``(sin θ sin φ, cos θ, −sin θ cos φ)`` of angles ``θ``, ``φ``."""
    theta, phi = np.broadcast_arrays(theta, phi)
    sin_theta = np.sin(theta)
    return np.stack([sin_theta * np.sin(phi), np.cos(theta), -sin_theta * np.cos(phi)], axis=-1)


def _geometry(height: int, width: int, bounds: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """
    Centre direction ``(B, 3)`` and angular radius ``(B,)`` of texel
    rectangles ``bounds`` ``(B, 4)`` = rows ``[r0, r1)``, columns ``[c0, c1)``.

    The angle from a point to a latlong rectangle's points is largest at a
    corner (along a parallel it grows with the azimuth difference, along a
    meridian it has one minimum), so the corners' texel centres give the
    radius.
    """
    theta, phi = row_polar_centres(height), column_azimuths(width)
    r0, r1, c0, c1 = (bounds[:, i] for i in range(4))
    top, bottom, left, right = theta[r0], theta[r1 - 1], phi[c0], phi[c1 - 1]
    centre = _direction(0.5 * (top + bottom), 0.5 * (left + right))
    radius = np.zeros(len(bounds))
    for corner_theta in (top, bottom):
        for corner_phi in (left, right):
            cosine = np.einsum("bk,bk->b", centre, _direction(corner_theta, corner_phi))
            radius = np.maximum(radius, np.arccos(np.clip(cosine, -1.0, 1.0)))
    # A few ulps of arccos rounding, so that a bound is never short of a texel.
    return centre, np.where(radius > 0, radius + 1e-9, 0.0)


def horizon_range(cosine: np.ndarray, radius: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """
    ``(a, b)``: the range of ``n·d`` over a cap of ``radius`` whose centre
    has ``cosine = n·c`` with a unit n: ``sin(e ∓ δ)``, ``e`` the centre's
    elevation above n's horizon, clamped at the poles.
    """
    elevation = np.arcsin(np.clip(cosine, -1.0, 1.0))
    return (np.sin(np.maximum(elevation - radius, -0.5 * np.pi)),
            np.sin(np.minimum(elevation + radius, 0.5 * np.pi)))


def lit_above(along: np.ndarray, energy: np.ndarray, low: np.ndarray, high: np.ndarray) -> np.ndarray:
    """
    The most a cell's texels can give on one side of a horizon,
    ``Σ_t E_t max(0, x_t)``, knowing only their energy ``E``, their moment
    along the normal ``X = Σ E_t x_t`` (``along``, per channel ``(P, 3)``)
    and the range ``[a, b]`` of ``x_t`` (``low``, ``high``, ``(P,)``, a < 0
    < b): the chord of the convex ``max(0, x)`` over ``[a, b]`` lies above
    it, so the sum is at most ``b (X − a E) / (b − a)``; and at most what
    lies in the thinner side, ``max(0, X) + E·min(−a, b)``. ``max(0, X)`` is
    the least (Jensen).

    >>> lit_above(np.array([[0.0]]), np.array([[1.0]]), np.array([-1.0]), np.array([1.0]))  # half below, half above
    array([[0.5]])
    """
    span = np.where(high > low, high - low, 1.0)[:, None]
    chord = high[:, None] * (along - low[:, None] * energy) / span
    floor = np.maximum(along, 0.0)
    return np.clip(chord, floor, floor + np.minimum(-low, high)[:, None] * energy)


@dataclass
class Cells:
    """Texel rectangles of one map, in radiance (the texture times ``scale``)."""

    bounds: np.ndarray  #: ``(B, 4)`` int: rows [r0, r1), columns [c0, c1)
    energy: np.ndarray  #: ``(B, 3)`` RGB ``Σ L Δω``
    moment: np.ndarray  #: ``(B, 3, 3)`` per channel ``Σ L Δω d``
    luminance: np.ndarray  #: ``(B,)`` ``Σ Y Δω``
    centre: np.ndarray  #: ``(B, 3)`` unit direction of the angular centre, dome frame
    radius: np.ndarray  #: ``(B,)`` largest angle from the centre to a texel centre, radians
    side: np.ndarray  #: ``(B,)`` int: the block side of its level (quarters split it at half of it)

    def __len__(self) -> int:
        return len(self.bounds)

    @property
    def texels(self) -> np.ndarray:
        """``(B,)`` texels per cell."""
        return (self.bounds[:, 1] - self.bounds[:, 0]) * (self.bounds[:, 3] - self.bounds[:, 2])

    def take(self, keep: np.ndarray) -> "Cells":
        """The cells selected by ``keep`` (a mask or indices)."""
        index = np.flatnonzero(keep) if np.asarray(keep).dtype == bool else keep
        return Cells(*(np.take(getattr(self, name), index, axis=0) for name in self.__dataclass_fields__))

    def joined(self, other: "Cells") -> "Cells":
        """These cells followed by ``other``'s."""
        return Cells(*(np.concatenate([getattr(self, name), getattr(other, name)])
                       for name in self.__dataclass_fields__))


def _lit(energy: np.ndarray, weights: np.ndarray) -> np.ndarray:
    """Cells with light: one without adds nothing and errs by nothing."""
    return energy @ np.abs(weights) > 0


def _cells_of(height: int, width: int, bounds, energy, moment, weights, side) -> Cells:
    keep = _lit(energy, weights)
    bounds, energy, moment, side = bounds[keep], energy[keep], moment[keep], np.broadcast_to(side, len(keep))[keep]
    centre, radius = _geometry(height, width, bounds)
    return Cells(bounds, energy, moment, energy @ np.abs(weights), centre, radius, np.array(side, np.int64))


def _level(sums: BlockSums, height: int, width: int, block: int, scale: np.ndarray):
    """Bounds, energy and moment (in radiance) of every block of side ``block``, from ``sums``."""
    energy, moment = sums(block)
    rows, columns = -(-height // block), -(-width // block)
    r, c = np.divmod(np.arange(rows * columns), columns)
    bounds = np.stack([r * block, np.minimum((r + 1) * block, height),
                       c * block, np.minimum((c + 1) * block, width)], axis=1)
    return bounds, energy * scale, moment * scale[None, :, None], columns


def grid_cells(rgb: np.ndarray, scale: np.ndarray, weights: np.ndarray, block: int,
               sums: BlockSums | None = None) -> Cells:
    """
    The cells of the ``block × block`` grid of ``rgb`` (edge blocks may be
    smaller) that hold light; radiance ``scale · rgb``, luminance ``weights``.

    Examples
    --------
    >>> cells = grid_cells(np.ones((16, 32, 3)), np.ones(3), np.full(3, 1 / 3), 4)
    >>> len(cells), bool(np.isclose(cells.luminance.sum(), 4 * np.pi)), bool(cells.radius.max() < np.pi / 4)
    (32, True, True)
    """
    height, width = rgb.shape[:2]
    bounds, energy, moment, _ = _level(sums or BlockSums(rgb), height, width, block, np.asarray(scale, np.float64))
    return _cells_of(height, width, bounds, energy, moment, weights, block)


def quarters(rgb: np.ndarray, scale: np.ndarray, weights: np.ndarray, cells: Cells,
              sums: BlockSums | None = None) -> tuple[Cells, np.ndarray]:
    """
    Each of ``cells`` split into its (up to) four quarters at half its side,
    and the index in ``cells`` of each quarter's cell: read from the block
    sums ``sums`` already holds when they are that fine, else summed from the
    cell's own texels.
    """
    finest = sums.finest if sums is not None else None
    from_sums = (cells.side // 2 >= finest) if finest else np.zeros(len(cells), bool)
    parts = []
    for chosen, split in ((from_sums, _quarters_from_sums), (~from_sums, _quarters_from_texels)):
        members = np.nonzero(chosen)[0]
        if len(members):
            quarters, parent = split(rgb, scale, weights, cells.take(members), sums)
            parts.append((quarters, members[parent]))
    if not parts:
        return cells.take(np.zeros(0, int)), np.zeros(0, int)
    quarters = parts[0][0] if len(parts) == 1 else parts[0][0].joined(parts[1][0])
    return quarters, np.concatenate([parent for _, parent in parts])


def _quarters_from_sums(rgb, scale, weights, cells: Cells, sums: BlockSums):
    """Quarters that are blocks of a level ``sums`` holds (or sums from its finest)."""
    height, width = rgb.shape[:2]
    bounds, energy, moment, parent, sides = [], [], [], [], []
    for side in sorted(set(cells.side.tolist())):
        members = np.nonzero(cells.side == side)[0]
        half = side // 2
        level_bounds, level_energy, level_moment, columns = _level(sums, height, width, half, scale)
        rows = -(-height // half)
        for dr in (0, 1):
            for dc in (0, 1):
                r = cells.bounds[members, 0] // half + dr
                c = cells.bounds[members, 2] // half + dc
                inside = (r < rows) & (c < columns) & (r * half < cells.bounds[members, 1]) & \
                    (c * half < cells.bounds[members, 3])
                index = r[inside] * columns + c[inside]
                bounds.append(level_bounds[index])
                energy.append(level_energy[index])
                moment.append(level_moment[index])
                parent.append(members[inside])
                sides.append(np.full(int(inside.sum()), half))
    keep = _lit(np.concatenate(energy), weights)
    quarters = _cells_of(height, width, np.concatenate(bounds), np.concatenate(energy), np.concatenate(moment),
                         weights, np.concatenate(sides))
    return quarters, np.concatenate(parent)[keep]


def _quarters_from_texels(rgb, scale, weights, cells: Cells, sums=None):
    """
    Quarters summed from the cells' own texels: cells of one shape at a
    time, their texels gathered at once.
    """
    height, width = rgb.shape[:2]
    solid_angle = row_solid_angles(height, width)
    theta, phi = row_polar_centres(height), column_azimuths(width)
    bounds, energy, moment, parent, sides = [], [], [], [], []
    extent = np.stack([cells.bounds[:, 1] - cells.bounds[:, 0], cells.bounds[:, 3] - cells.bounds[:, 2],
                       cells.side], axis=1)
    for h, w, side in sorted(set(map(tuple, extent.tolist()))):
        members = np.nonzero(np.all(extent == (h, w, side), axis=1))[0]
        group = cells.bounds[members]
        rows = group[:, 0, None] + np.arange(h)  # (G, h)
        columns = group[:, 2, None] + np.arange(w)  # (G, w)
        # Σ e·d with d = (sin θ sin φ, cos θ, −sin θ cos φ) is separable: each half of the columns reduced
        # with [1, sin φ, cos φ], then each half of the rows with Δω·[1, sin θ, cos θ]: two batched products.
        if height % h == 0 and width % w == 0 and not np.any(group[:, 0] % h) and not np.any(group[:, 2] % w):
            # Cells of a grid of their own size: whole texel rows of the map's blocks, not texel by texel.
            texels = rgb.reshape(height // h, h, width // w, w, -1)[group[:, 0] // h, :, group[:, 2] // w]
        else:
            texels = rgb[rows[:, :, None], columns[:, None, :]]  # (G, h, w, 3)
        hm, wm = min(max(side // 2, 1), h), min(max(side // 2, 1), w)
        column_basis = np.zeros((len(group), w, 6))
        row_basis = np.zeros((len(group), 6, h))
        for half, (start, stop) in enumerate(((0, wm), (wm, w))):
            angle = phi[columns[:, start:stop]]
            column_basis[:, start:stop, 3 * half:3 * half + 3] = np.stack([np.ones_like(angle), np.sin(angle),
                                                                            np.cos(angle)], axis=-1)
        for half, (start, stop) in enumerate(((0, hm), (hm, h))):
            angle = theta[rows[:, start:stop]]
            row_basis[:, 3 * half:3 * half + 3, start:stop] = np.stack([np.ones_like(angle), np.sin(angle),
                                                                         np.cos(angle)], axis=1)
        # In the texture's own float type across a row of the cell (as block_sums does), float64 after.
        dtype = texels.dtype if texels.dtype in (np.float32, np.float64) else np.float32
        reduced = np.matmul(texels.astype(dtype, copy=False).transpose(0, 1, 3, 2), column_basis.astype(dtype)[:, None])
        reduced = reduced.astype(np.float64) * solid_angle[rows][:, :, None, None]  # (G, h, 3, 6)
        summed = np.matmul(row_basis, reduced.reshape(len(group), h, 18)).reshape(len(group), 6, 3, 6)
        summed *= scale[None, None, :, None]
        for a, (a0, a1) in enumerate(((0, hm), (hm, h))):
            for b, (b0, b1) in enumerate(((0, wm), (wm, w))):
                if a1 <= a0 or b1 <= b0:
                    continue
                plain, sines, cosines = (summed[:, 3 * a + i, :, 3 * b:3 * b + 3] for i in range(3))
                bounds.append(np.stack([group[:, 0] + a0, group[:, 0] + a1, group[:, 2] + b0, group[:, 2] + b1], 1))
                parent.append(members)
                sides.append(np.full(len(members), max(side // 2, 1)))
                energy.append(plain[..., 0])
                moment.append(np.stack([sines[..., 1], cosines[..., 0], -sines[..., 2]], axis=-1))
    keep = _lit(np.concatenate(energy), weights)
    quarters = _cells_of(height, width, np.concatenate(bounds), np.concatenate(energy), np.concatenate(moment),
                         weights, np.concatenate(sides))
    return quarters, np.concatenate(parent)[keep]
