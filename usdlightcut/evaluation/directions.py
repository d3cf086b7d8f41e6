"""
The directions the evaluator integrates over
============================================

-   :func:`sphere_normals`: the normals (and glossy configurations) it
    looks from.
-   :func:`dome_points`: the dome as point sources, one per block at its
    energy centroid.
-   :func:`light_points`: the lights as point sources, each a uniform cone
    of :data:`CONE_SAMPLES` directions.

Where visibility or a BRDF varies across a source, both sides are summed
as points, ``Σ_j E_j f(ω_j)``: the dome's blocks are small (thousands of
them, the aggregation error reported), and a cone light is sampled finely
enough that its own extent is resolved.

This module knows nothing of USD.
"""

from __future__ import annotations

import math

import numpy as np

from usdlightcut.core.geometry import cone_directions
from usdlightcut.core.irradiance import block_size
from usdlightcut.core.projection.sphere import fibonacci_sphere
from usdlightcut.core.rig import DistantLight
from usdlightcut.evaluation.blocks import BlockSums, block_moments

__all__ = ["CONE_SAMPLES", "sphere_normals", "dome_points", "light_points"]

#: Directions per cone light where visibility or a BRDF varies across it
#: (:func:`usdlightcut.core.geometry.cone_directions`: 6 rings of 10).
CONE_SAMPLES = 64


def sphere_normals(count: int) -> np.ndarray:
    """
    ``count`` unit vectors on a Fibonacci spiral (equal-area, deterministic).

    Examples
    --------
    >>> n = sphere_normals(100)
    >>> n.shape, bool(np.allclose(np.linalg.norm(n, axis=1), 1))
    ((100, 3), True)
    """
    return fibonacci_sphere(count)


def dome_points(rgb: np.ndarray, scale: np.ndarray, rotation: np.ndarray, luminance_weights: np.ndarray,
                cells: int, sums: BlockSums | None = None) -> tuple[np.ndarray, np.ndarray]:
    """
    The dome as at most ``cells`` point sources: ``(directions, energies)``,
    the world direction of each block's luminance centroid ``(B, 3)`` and its
    RGB energy ``(B, 3)``; blocks without luminance are left out.
    """
    height, width = rgb.shape[:2]
    energy, moment = block_moments(rgb, scale, block_size(height, width, cells), sums)
    keep = energy @ luminance_weights > 0
    centroid = np.einsum("bck,c->bk", moment[keep], luminance_weights)
    length = np.linalg.norm(centroid, axis=1, keepdims=True)
    directions = centroid / np.where(length > 0, length, 1.0)
    return directions @ np.asarray(rotation, np.float64).T, energy[keep]


def light_points(lights: list[DistantLight], samples: int = CONE_SAMPLES) -> tuple[np.ndarray, np.ndarray]:
    """
    Every light as a uniform cone of its ``inputs:angle``: sample directions
    ``(S, 3)`` with RGB energies ``(S, 3)`` summing, on a surface facing the
    light, to its E⊥ (``normalize = true``).

    Examples
    --------
    >>> from usdlightcut.core.rig import Region
    >>> light = DistantLight(np.array([0.0, 1.0, 0.0]), np.full(3, 2.0), 4.0, Region(0, 1, 0, 1), 1.0)
    >>> directions, energies = light_points([light])
    >>> directions.shape, bool(np.allclose(energies.T @ directions[:, 1], 2.0))
    ((60, 3), True)
    """
    directions, energies = [], []
    for light in lights:
        cone, weights = cone_directions(light.direction, math.radians(light.angle) / 2.0, samples)
        directions.append(cone)
        energies.append(weights[:, None] * light.illuminance[None, :])
    if not directions:
        return np.zeros((0, 3)), np.zeros((0, 3))
    return np.concatenate(directions), np.concatenate(energies)
