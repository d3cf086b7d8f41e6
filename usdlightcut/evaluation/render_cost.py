"""
The render cost: dome samples for the rig's diffuse error
=========================================================

-   :func:`dome_samples_for_error`: how many importance-sampled dome
    samples per shading point give the same diffuse error as the rig.
-   :class:`RenderCostTruth`: the dome's two sampling moments, measured
    beside the diffuse effect.

**Derivation.** A renderer samples the dome with density p(ω) = Y(ω)/W,
``W = ∫ Y dω``; one sample estimates the luminance irradiance as
``Ê = W·max(0, n·ω)``, unbiased, with variance
``σ²(n) = W·∫ Y max(0, n·ω)² dω − E(n)²``. With S samples the mean squared
error is σ²/S, so over the normals the relRMS is ``√(mean σ² / S) /
√(mean E²)``; equal to ``error`` when ``S = mean σ² / (error² · mean E²)``.
This models the renderer's light sampling alone; cosine-weighted BRDF
sampling, combined by MIS, can do better where the dome is bright and
smooth (on a constant dome it has no variance at all), so S is an upper
estimate of the dome's cost.

This module knows nothing of USD.
"""

from __future__ import annotations

import math

import numpy as np

from usdlightcut.evaluation.cells import GRID_CELLS
from usdlightcut.evaluation.diffuse import DIFFUSE_NORMALS
from usdlightcut.evaluation.directions import dome_points, sphere_normals
from usdlightcut.evaluation.effect import Dome, RigLighting

__all__ = ["RENDER_COST_CELLS", "dome_samples_for_error", "RenderCostTruth"]

#: Blocks for the variance of dome sampling (a ratio, not a small error):
#: the certified truths' grid, so that no other pass over the texels is made.
RENDER_COST_CELLS = GRID_CELLS


def _sampling_moments(rgb, normals, *, scale, rotation, luminance_weights, cells=RENDER_COST_CELLS, sums=None):
    """Per normal: E(n) and W·∫ Y max(0, n·ω)² dω, the two moments of the dome estimator."""
    directions, energies = dome_points(rgb, scale, rotation, luminance_weights, cells, sums)
    luminance = energies @ luminance_weights
    cosine = np.maximum(normals @ directions.T, 0.0)
    return cosine @ luminance, float(luminance.sum()) * ((cosine * cosine) @ luminance)


def _samples_for(moments, error: float) -> float:
    """``S = mean σ² / (error² · mean E²)`` from the moments ``(E, W·∫ Y max(0, n·ω)² dω)``."""
    mean, second = moments
    variance = np.maximum(second - mean**2, 0.0)
    if error <= 0:
        return math.inf
    return float(np.mean(variance) / (error * error * np.mean(mean**2)))


def dome_samples_for_error(rgb, error, *, scale, rotation, luminance_weights, normals=None):
    """
    Dome samples per shading point that importance-sampled dome lighting
    needs for a diffuse relRMS of ``error`` (the rig's); see the derivation
    above.

    Examples
    --------
    A constant dome of radiance 1: W = 4π, E = π and W·∫ max(0, cos)² dω =
    4π·2π/3, so one sample's relative variance is (8π²/3 − π²)/π² = 5/3 and
    a 1% error takes 5/3·10⁴ samples:

    >>> round(dome_samples_for_error(np.ones((64, 128, 3)), 0.01, scale=np.ones(3),
    ...       rotation=np.eye(3), luminance_weights=np.full(3, 1 / 3)) / 1e4, 2)
    1.67
    """
    normals = sphere_normals(DIFFUSE_NORMALS) if normals is None else normals
    return _samples_for(_sampling_moments(rgb, normals, scale=scale, rotation=rotation,
                                          luminance_weights=luminance_weights, cells=RENDER_COST_CELLS), error)


class RenderCostTruth:
    """
    The dome estimator's moments on the diffuse effect's normals, from
    :data:`RENDER_COST_CELLS` blocks whatever the fraction asked (a ratio
    of variances needs no fine blocks).
    """

    cells = RENDER_COST_CELLS
    certified = False
    aggregation = None
    shared = True  #: the same at any block fraction: another reference's of the same dome is this one

    def __init__(self, dome: Dome, fraction: float, saved: dict | None = None):
        if saved is not None:
            self.moments = (saved["mean"], saved["second"])
            return
        self.moments = _sampling_moments(dome.rgb, sphere_normals(DIFFUSE_NORMALS), cells=RENDER_COST_CELLS,
                                         **dome.options)

    def saved(self) -> dict:
        """What :meth:`__init__` takes back as ``saved`` instead of computing the moments again."""
        return {"mean": self.moments[0], "second": self.moments[1]}

    def measure(self, rig: RigLighting, report: dict) -> dict:
        """``renderCost``: the lights, and the dome samples for the diffuse error just measured."""
        return {"renderCost": {
            "lights": len(rig.lights) - rig.dome_lights,  # the dome's own share is no light of the rig
            "domeSamplesForEqualDiffuseError": _samples_for(self.moments, report["diffuse"]["relRMS"]),
        }}
