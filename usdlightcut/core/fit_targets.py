"""
The targets of the irradiance fit, by rig size
==============================================

-   :func:`fit_target_size`: how many normals and blocks the target of a
    fit of N lights has (:func:`usdlightcut.core.fit.refit_environment`).
-   :func:`prepare_fit_targets`: that target made ahead, into the dict the
    fit is given: it depends on the map alone, so a cut can make it beside
    its regions (:func:`usdlightcut.core.cut.cut_environment`).

This module knows nothing of USD.
"""

from __future__ import annotations

import numpy as np

from usdlightcut.core.irradiance import FIT_NORMALS, TARGET_CELLS, DomeTargets

__all__ = ["fit_target_size", "prepare_fit_targets"]


def fit_target_size(count: int) -> tuple[int, int]:
    """
    ``(normals, cells)`` of the target a fit of ``count`` lights is made
    against. Measured on the samples: beyond 64 lights the fit needs more
    normals than unknowns by a wider margin (2048 for up to 256 lights, else
    it fits the normals rather than the sphere) and a finer target (its own
    error must stay below the rig's: 256 blocks per light).
    """
    if count <= 64:
        return FIT_NORMALS, TARGET_CELLS
    return max(2 * FIT_NORMALS, 4 * count), 256 * count


def prepare_fit_targets(rgb: np.ndarray, count: int, targets: dict, *, scale: np.ndarray,
                        luminance_weights: np.ndarray) -> None:
    """
    Make, into ``targets`` (the dict :func:`usdlightcut.core.fit.refit_environment` is given),
    the target a fit of about ``count`` lights will read: it depends on the
    map alone, so it can be made before the regions are cut (beside them).
    """
    DomeTargets.shared(targets, rgb, scale, luminance_weights).target(*fit_target_size(count))
