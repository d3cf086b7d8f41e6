"""
Near-uniform point sets on the sphere
=====================================

-   :func:`fibonacci_sphere`: the Fibonacci spiral, equal-area and
    deterministic, for the normals the fit and the evaluator integrate over.
"""

from __future__ import annotations

import math

import numpy as np

__all__ = ["fibonacci_sphere"]


def fibonacci_sphere(count: int, phase: float = 0.0) -> np.ndarray:
    """
    ``count`` unit vectors on a Fibonacci spiral about +Y: point k at
    ``cos θ = 1 − 2(k + ½)/count`` and azimuth ``k·π(3 − √5) + phase``.

    Examples
    --------
    >>> n = fibonacci_sphere(100)
    >>> n.shape, bool(np.allclose(np.linalg.norm(n, axis=1), 1)), bool(abs(n.mean(axis=0)).max() < 0.01)
    ((100, 3), True, True)
    """
    index = np.arange(count) + 0.5
    cos_theta = 1.0 - 2.0 * index / count
    sin_theta = np.sqrt(1.0 - cos_theta**2)
    phi = math.pi * (3.0 - math.sqrt(5.0)) * index + phase
    return np.stack([sin_theta * np.cos(phi), cos_theta, sin_theta * np.sin(phi)], axis=-1)
