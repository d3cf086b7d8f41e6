"""
The targets of the irradiance fit, by rig size
==============================================

-   :func:`fit_target_size`: how many normals and blocks the target of a
    fit of N lights has (:func:`usdlightcut.core.fit.refit_environment`).
-   :func:`prepare_fit_targets`: that target made ahead, into the dict the
    fit is given: it depends on the map alone, so a cut can make it beside
    its regions (:func:`usdlightcut.core.cut.cut_environment`).
-   :func:`dome_glossy_sample`: the dome's glossy on the glossy-keeping
    fit's samples (:mod:`usdlightcut.core.glossy_keeping`), made once a dome.

This module knows nothing of USD.
"""

from __future__ import annotations

import numpy as np

from usdlightcut.core.glossy_rows import GLOSSY_SAMPLE_NORMALS, GlossySample, dome_glossy
from usdlightcut.core.irradiance import FIT_NORMALS, TARGET_CELLS, DomeTargets
from usdlightcut.core.lights import SOFT_SHADOW_MAX_N

__all__ = ["fit_target_size", "prepare_fit_targets", "dome_glossy_sample", "CHECK_SAMPLE_NORMALS"]

#: Normals of the glossy-keeping fit's separate check sample at N ≤ 16 (its own sample:
#: :data:`~usdlightcut.core.glossy_rows.GLOSSY_SAMPLE_NORMALS`).
CHECK_SAMPLE_NORMALS = 300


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
                        luminance_weights: np.ndarray, keep_glossy: tuple[float, ...] = ()) -> None:
    """
    Make, into ``targets`` (the dict :func:`usdlightcut.core.fit.refit_environment` is given),
    the target a fit of about ``count`` lights will read, and for
    ``keep_glossy`` the dome's glossy on the samples it reads: they depend on
    the map alone, so they can be made before the regions are cut (beside them).
    """
    DomeTargets.shared(targets, rgb, scale, luminance_weights).target(*fit_target_size(count))
    if keep_glossy:
        dome_glossy_sample(targets, rgb, scale, luminance_weights, keep_glossy)
        if count <= SOFT_SHADOW_MAX_N:
            dome_glossy_sample(targets, rgb, scale, luminance_weights, keep_glossy, CHECK_SAMPLE_NORMALS)


def dome_glossy_sample(memo: dict | None, rgb, scale, luminance_weights, alphas, normals: int = GLOSSY_SAMPLE_NORMALS):
    """``(sample, dome luminance, dome RGB)`` of the fit's glossy sample of ``normals`` normals, kept in ``memo``."""
    alphas = tuple(float(alpha) for alpha in alphas)
    key = ("dome glossy", id(rgb), rgb.shape, np.asarray(scale, np.float64).tobytes(),
           np.asarray(luminance_weights, np.float64).tobytes(), alphas, normals)
    if memo is not None and key in memo:
        return memo[key][1:]
    sample = GlossySample.of(normals, alphas)
    rgb_values = dome_glossy(rgb, scale, luminance_weights, sample, colour=True)
    made = (sample, rgb_values @ np.asarray(luminance_weights, np.float64), rgb_values)
    if memo is not None:
        memo[key] = (rgb, *made)  # the map held: while the entry lives, no other map has its id
    return made
