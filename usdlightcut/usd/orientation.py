"""
A light's orientation: the quaternion that turns +Z toward its source
=====================================================================

-   :func:`light_orientation`: direction → unit quaternion ``(w, x, y, z)``.
-   :func:`orientation_direction`: its inverse.
-   :func:`quaternion_matrix`: the rotation matrix of a unit quaternion.

A UsdLux DistantLight emits along its local −Z: ``xformOp:orient`` turns
its +Z toward the source.
"""

from __future__ import annotations

import math

import numpy as np

__all__ = ["light_orientation", "orientation_direction", "quaternion_matrix"]


def light_orientation(direction: np.ndarray) -> tuple[float, float, float, float]:
    """
    Unit quaternion ``(w, x, y, z)`` of the shortest rotation from +Z to
    ``direction``, with ``w >= 0``.

    Written in half-angle form so that directions near −Z keep full
    precision.

    Examples
    --------
    >>> [round(c, 12) + 0.0 for c in light_orientation(np.array([0.0, 0.0, 1.0]))]
    [1.0, 0.0, 0.0, 0.0]
    >>> [round(c, 12) + 0.0 for c in light_orientation(np.array([0.0, 0.0, -1.0]))]
    [0.0, 1.0, 0.0, 0.0]
    """
    dx, dy, dz = np.asarray(direction, np.float64) / np.linalg.norm(direction)
    s = math.hypot(dx, dy)
    if s < 1e-15:
        return (1.0, 0.0, 0.0, 0.0) if dz > 0 else (0.0, 1.0, 0.0, 0.0)
    half = 0.5 * math.atan2(s, dz)
    sin_half = math.sin(half)
    return (math.cos(half), -dy / s * sin_half, dx / s * sin_half, 0.0)


def orientation_direction(quaternion: tuple[float, float, float, float]) -> np.ndarray:
    """
    The direction +Z is turned to by ``quaternion`` ``(w, x, y, z)``: the
    inverse of :func:`light_orientation`.

    Examples
    --------
    >>> d = np.array([0.48, -0.6, 0.64])
    >>> bool(np.allclose(orientation_direction(light_orientation(d)), d))
    True
    """
    w, x, y, z = quaternion
    # Third column of the rotation matrix of a unit quaternion.
    return np.array(
        [2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y)]
    )


def quaternion_matrix(quaternion: tuple[float, float, float, float]) -> np.ndarray:
    """3×3 rotation matrix (column vectors) of a unit quaternion ``(w, x, y, z)``."""
    w, x, y, z = quaternion
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    )
