"""
The fit's convex part: weights on the simplex
=============================================

-   :func:`fit_weights`: ``argmin ‖kernel·w − wanted‖²`` over
    ``{w ≥ 0, Σ w = total}`` per channel, the directions held, so that every
    channel keeps its emitted energy exactly.
-   :func:`project_to_simplex`: the Euclidean projection it steps through.

This module knows nothing of USD.
"""

from __future__ import annotations

import math

import numpy as np

__all__ = ["fit_weights", "project_to_simplex", "WEIGHT_ITERATIONS"]

#: Accelerated projected-gradient steps of the (convex) weight fit.
WEIGHT_ITERATIONS = 150


def project_to_simplex(values: np.ndarray, totals: np.ndarray) -> np.ndarray:
    """
    Nearest point of ``{w ≥ 0, Σ w = total}`` to each column of ``values``
    (Duchi et al. 2008, fig. 1); a column of total 0 is 0.
    """
    if not np.all(np.isfinite(values)):
        return np.full_like(values, np.nan)  # :func:`usdlightcut.core.fit.refit_lights` then keeps the median cut's lights
    ordered = -np.sort(-values, axis=0)
    excess = np.cumsum(ordered, axis=0) - totals
    # ordered_j > excess_j / j holds for j = 1 … ρ and no further (ρ ≥ 1: a column of total 0 projects to 0).
    rho = np.maximum(np.count_nonzero(ordered * np.arange(1, len(values) + 1)[:, None] > excess, axis=0), 1)
    projected = np.maximum(values - excess[rho - 1, np.arange(values.shape[1])] / rho, 0.0)
    return projected if np.all(totals > 0) else np.where(totals > 0, projected, 0.0)


def fit_weights(kernel: np.ndarray, wanted: np.ndarray, totals: np.ndarray, start: np.ndarray) -> np.ndarray:
    """
    ``argmin ‖kernel·w − wanted‖²`` over ``w ≥ 0, Σ w = totals`` for each column
    (channel), convex: accelerated projected gradient (FISTA, Beck & Teboulle
    2009) from ``start``, through the Gram matrix (O(N²) an iteration).
    """
    if kernel.shape[1] == 1:
        return np.where(totals > 0, totals, 0.0)[None, :]
    gram, moment = kernel.T @ kernel, kernel.T @ wanted
    # Lipschitz constant of the gradient: ‖kernel‖₂² = ‖gram‖₂, by power iteration.
    vector = np.full(len(gram), 1.0 / math.sqrt(len(gram)))
    for _ in range(30):
        image = gram @ vector
        norm = float(np.linalg.norm(image))
        if norm == 0.0:
            return project_to_simplex(start, totals)
        vector = image / norm
    step = 1.0 / (1.01 * norm)
    w = project_to_simplex(start, totals)
    momentum_point, t = w.copy(), 1.0
    for _ in range(WEIGHT_ITERATIONS):
        following = project_to_simplex(momentum_point - step * (gram @ momentum_point - moment), totals)
        t_next = 0.5 * (1.0 + math.sqrt(1.0 + 4.0 * t * t))
        momentum_point = following + ((t - 1.0) / t_next) * (following - w)
        w, t = following, t_next
    return w
