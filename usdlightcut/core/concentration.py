"""
How much of the sky a region's light fills
==========================================

A region of a cut can hold a compact bright source (a softbox, a window)
amid a wide dim remainder (walls, floor). Its first moment then describes
a wide cone, although almost all of its light comes from a small one: the
shadow it casts under the dome is the source's, sharp, not a wide soft one.
The measure of how much sky the light fills is the participation ratio
of its energy::

    Ω_filled = (Σ Y·Δω)² / Σ Y²·Δω

(Y the texels' luminance, Δω their solid angles): exactly the solid angle
of a region of uniform radiance, whatever its shape; that of the source
alone when a source outshines the rest (a source of radiance ``k``
times the rest's over a fraction ``f`` of the region fills about
``Ω·(k f + 1 − f)² / (k² f + 1 − f)``, → ``Ω f`` as ``k`` grows).

-   :func:`filled_solid_angle`: Ω_filled of one rectangle of a latlong map.
-   :func:`cap_half_angle`: the half-angle of the spherical cap of a solid
    angle, ``cos θ = 1 − Ω/(2π)`` (its inverse: ``Ω = 2π(1 − cos θ)``).

Examples
--------
A uniform map fills the whole sphere, and its cap is the sphere's:

>>> rgb = np.ones((32, 64, 3), np.float32)
>>> from usdlightcut.core.projection.latlong import row_solid_angles
>>> omega = filled_solid_angle(rgb, (0, 32, 0, 64), np.full(3, 1 / 3), row_solid_angles(32, 64))
>>> round(omega / (4 * math.pi), 12), round(math.degrees(cap_half_angle(omega)), 6)
(1.0, 180.0)
"""

from __future__ import annotations

import math

import numpy as np

__all__ = ["filled_solid_angle", "row_luminance_sums", "cap_half_angle"]

#: Texels of a band summed at a time (float64 luminance: 8 MiB).
_BAND_TEXELS = 1 << 20


def filled_solid_angle(rgb: np.ndarray, region, weights: np.ndarray, solid_angles: np.ndarray) -> float:
    """
    ``(Σ Y·Δω)² / Σ Y²·Δω`` over ``region`` ``(row0, row1, col0, col1)``
    of ``rgb`` ``(H, W, 3)``, ``Y = rgb · weights`` (luminance weights ×
    the dome's scale), ``solid_angles`` per row; 0 for a region of no light.
    One pass over its texels, in bands, in float64.
    """
    row0, row1, col0, col1 = region
    sums, squares = row_luminance_sums(rgb[row0:row1, col0:col1], weights)
    energy, square = float(solid_angles[row0:row1] @ sums), float(solid_angles[row0:row1] @ squares)
    return energy * energy / square if square > 0.0 else 0.0


def row_luminance_sums(texels: np.ndarray, weights: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """
    Per row of ``texels`` ``(h, w, 3)``, ``(Σ Y, Σ Y²)`` with ``Y = texels ·
    weights``, in float64, a band of rows at a time (the luminance of a
    band, not of the whole rectangle, in memory).

    >>> sums, squares = row_luminance_sums(np.full((2, 3, 3), 2.0), np.full(3, 0.5))
    >>> sums.tolist(), squares.tolist()
    ([9.0, 9.0], [27.0, 27.0])
    """
    height, width = texels.shape[:2]
    weights = np.asarray(weights, np.float64)
    sums, squares = np.empty(height), np.empty(height)
    band = max(1, _BAND_TEXELS // max(1, width))
    for row in range(0, height, band):
        luminance = texels[row : row + band] @ weights
        sums[row : row + band] = luminance.sum(axis=1)
        squares[row : row + band] = np.einsum("ij,ij->i", luminance, luminance)
    return sums, squares


def cap_half_angle(solid_angle: float) -> float:
    """
    Half-angle (radians) of the spherical cap of ``solid_angle`` steradians.

    >>> round(math.degrees(cap_half_angle(2 * math.pi)), 9)   # a hemisphere
    90.0
    """
    return math.acos(min(1.0, max(-1.0, 1.0 - solid_angle / (2.0 * math.pi))))
