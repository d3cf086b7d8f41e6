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

__all__ = ["light_orientation", "orientation_direction", "quaternion_matrix", "power_of_two_scaled"]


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


def power_of_two_scaled(linear: np.ndarray) -> np.ndarray:
    """
    ``linear`` times the power of two that brings its largest entry into
    [1, 2): exact (no bit of any entry changes but the exponent), so every
    solve or decomposition of it is that of ``linear`` scaled exactly, and
    a parent scaled by 1e-170 or 1e250 leaves no product to under- or
    overflow. Directions do not depend on the scale.

    Examples
    --------
    >>> power_of_two_scaled(np.eye(3) * 3e250).diagonal().tolist()
    [1.0475261233949318, 1.0475261233949318, 1.0475261233949318]
    >>> bool(np.all(power_of_two_scaled(np.eye(3) * 0.75) == np.eye(3) * 1.5))
    True
    """
    largest = float(np.max(np.abs(linear)))
    if not largest > 0 or not math.isfinite(largest):
        return np.asarray(linear, np.float64)
    return np.ldexp(np.asarray(linear, np.float64), -math.frexp(largest)[1] + 1)
