"""
Irradiance from blocks of the dome and from cone lights
=======================================================

The maths that the irradiance fit (:mod:`usdlightcut.core.fit`) and the
evaluator that grades it (:mod:`usdlightcut.evaluation`) share, so that
neither imports the other:

-   :func:`block_size`: the side of the texel blocks a map is summed into.
-   :func:`moment_irradiance`: the dome's irradiance from the blocks'
    vector irradiance, ``E(n) = Σ_b max(0, n·M_b)``.
-   :func:`cap_irradiance`: the irradiance of a ``normalize = true`` cone
    light (a uniform spherical cap), in closed form.

This module knows nothing of USD.

References
----------
-   Snyder, J. (1996). Area light sources for real-time graphics.
    Microsoft Research MSR-TR-96-11.
-   Lagarde, S., de Rousiers, C. (2014). Moving Frostbite to PBR.
"""

from __future__ import annotations

import math

import numpy as np

__all__ = ["block_size", "moment_irradiance", "cap_irradiance"]


def block_size(height: int, width: int, cells: int) -> int:
    """
    Smallest power-of-two block side giving at most ``cells`` blocks.

    Examples
    --------
    >>> block_size(1024, 2048, 1 << 13), block_size(64, 128, 1 << 17)
    (16, 1)
    """
    block = 1
    while (height // block) * (width // block) > cells and block < height:
        block *= 2
    return block


def moment_irradiance(normals: np.ndarray, moments: np.ndarray, *, single: bool = False) -> np.ndarray:
    """
    ``E(n) = Σ_b max(0, n·M_b)`` per channel for blocks of vector
    irradiance ``moments`` ``(B, 3 channels, 3)``, shape ``(K, 3)``.

    Exact for every block wholly above or below the horizon of n.
    ``single``: float32 products (scaled to at most 1 first, so that a dome
    of exposure 200 cannot overflow), summed in float64.

    Examples
    --------
    >>> m = np.zeros((2, 3, 3)); m[0, :, 1] = 2.0; m[1, :, 1] = -1.0  # +Y and −Y
    >>> moment_irradiance(np.array([[0.0, 1.0, 0.0], [0.0, -1.0, 0.0]]), m)[:, 0].tolist()
    [2.0, 1.0]
    """
    peak = 1.0
    if single:
        peak = float(np.abs(moments).max()) if moments.size else 0.0
        peak = peak if peak > 0 else 1.0
    dtype = np.float32 if single else np.float64
    # Channel-major moments: one product per chunk of normals.
    by_channel = np.ascontiguousarray((moments / peak).transpose(2, 1, 0).reshape(3, -1)).astype(dtype)
    normals = np.asarray(normals, np.float64).astype(dtype)
    irradiance = np.empty((len(normals), 3))
    for start in range(0, len(normals), 64):  # 64 normals at a time stay in cache
        projected = normals[start : start + 64] @ by_channel
        np.maximum(projected, 0.0, out=projected)
        irradiance[start : start + 64] = projected.reshape(len(projected), 3, -1).sum(axis=2, dtype=np.float64)
    return irradiance * peak


def _across_horizon(c: np.ndarray, s2: np.ndarray) -> np.ndarray:
    """
    Normalised cap irradiance where the cap crosses the horizon
    (``|c| < sin σ``, ``s2 = sin²σ``): Snyder's form factor of a sphere,
    ``[(c·acos y − x·r)·sin²σ + atan(r/x)] / (π sin²σ)`` with
    ``x = √(1/sin²σ − 1)``, ``y = −x·c/√(1 − c²)`` and
    ``r = √(1 − c²)·√(1 − y²)``.
    """
    sin_theta = np.sqrt(1.0 - c * c)
    x = np.sqrt(1.0 / s2 - 1.0)
    y = np.clip(-x * c / sin_theta, -1.0, 1.0)
    root = sin_theta * np.sqrt(1.0 - y * y)
    return ((c * np.arccos(y) - x * root) * s2 + np.arctan(root / x)) / (math.pi * s2)


def cap_irradiance(
    cosine: np.ndarray, half_angle: np.ndarray, *, slope: bool = False
) -> np.ndarray | tuple[np.ndarray, np.ndarray]:
    """
    Irradiance on a surface from a uniform spherical cap of angular radius
    σ whose axis makes ``cos θ = cosine`` with the normal, normalised to 1
    for a facing surface (``inputs:normalize = true``).

    Wholly above the horizon (cos θ ≥ sin σ) it is cos θ; wholly below
    (cos θ ≤ −sin σ), 0; across the horizon, the closed form of the
    form factor of a sphere (Snyder 1996, as given by Lagarde & de
    Rousiers 2014, eq. 18) divided by the facing value π sin²σ.

    With ``slope = True`` the derivative with respect to ``cosine`` comes
    too: 1 above, 0 below, a central difference of the closed form across
    (where it is smooth).

    Examples
    --------
    >>> cap_irradiance(np.array([1.0, 0.5, -0.5]), np.zeros(3)).tolist()
    [1.0, 0.5, 0.0]
    >>> round(float(cap_irradiance(np.array([0.0]), np.array([0.1]))[0]), 6)  # edge-on
    0.021249
    """
    cosine = np.asarray(cosine, np.float64)
    # A cap of 90° or more (inputs:angle ≥ 180°) is taken as the hemisphere,
    # just under it so that the closed form stays finite.
    half_angle = np.clip(np.asarray(half_angle, np.float64), 0.0, math.pi / 2 - 1e-6)
    sin_sigma = np.broadcast_to(np.sin(half_angle), cosine.shape)
    value = np.maximum(cosine, 0.0)
    across = np.abs(cosine) < sin_sigma
    derivative = (cosine > 0.0).astype(np.float64) if slope else None
    if np.any(across):
        c = cosine[across]
        s2 = sin_sigma[across] ** 2
        value[across] = _across_horizon(c, s2)
        if slope:
            step = 1e-7
            derivative[across] = (
                _across_horizon(np.minimum(c + step, 1.0 - 1e-12), s2)
                - _across_horizon(np.maximum(c - step, -1.0 + 1e-12), s2)
            ) / (2.0 * step)
    return (value, derivative) if slope else value
