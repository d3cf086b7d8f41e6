"""
The shadow effect: a sphere's shadow on the ground
==================================================

-   :func:`ground_points`: the canonical occluder case, ground points
    around a unit sphere resting on the ground.
-   :func:`environment_shadow`, :func:`lights_shadow`: the ground's
    irradiance under the dome and under the lights, with exact ray–sphere
    visibility.
-   :class:`ShadowTruth`: the dome's, against which rigs are measured.

Both sides are point sources (:mod:`usdlightcut.evaluation.directions`);
the ground normal is the world's up.

This module knows nothing of USD.
"""

from __future__ import annotations

import math

import numpy as np

from usdlightcut.core.geometry import tangent_frame, unit
from usdlightcut.core.irradiance import block_size
from usdlightcut.evaluation.directions import CONE_SAMPLES, dome_points, light_points
from usdlightcut.evaluation.effect import Dome, RigLighting
from usdlightcut.evaluation.metric import irradiance_error

__all__ = ["SHADOW_DISTANCES", "SHADOW_AZIMUTHS", "SHADOW_CELLS", "ground_points", "environment_shadow",
           "lights_shadow", "ShadowTruth"]

#: Distances from the sphere's contact point of the ground points, in radii.
SHADOW_DISTANCES = (0.1, 0.25, 0.5, 0.75, 1.0, 1.5, 2.0, 3.0)
#: Ground points at each distance.
SHADOW_AZIMUTHS = 12
#: Blocks of the texture for the shadow truth (a shadow's edge needs them fine).
SHADOW_CELLS = 1 << 19


def ground_points(up: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """
    The canonical occluder case: ``(points, centre)`` — ground points
    (plane through the origin, normal ``up``) at :data:`SHADOW_DISTANCES`
    from the contact point of a unit sphere of centre ``up``.

    Examples
    --------
    >>> points, centre = ground_points(np.array([0.0, 0.0, 2.0]))
    >>> points.shape, centre.tolist(), bool(np.allclose(points[:, 2], 0))
    ((96, 3), [0.0, 0.0, 1.0], True)
    """
    up = unit(up)
    frame = tangent_frame(up)
    azimuth = 2.0 * math.pi * (np.arange(SHADOW_AZIMUTHS) + 0.5) / SHADOW_AZIMUTHS
    rho, phi = np.meshgrid(np.array(SHADOW_DISTANCES), azimuth, indexing="ij")
    local = np.stack([rho * np.cos(phi), rho * np.sin(phi), np.zeros_like(rho)], -1).reshape(-1, 3)
    return local @ frame.T, up.copy()


def _shadowed_irradiance(points, up, centre, directions, energies) -> np.ndarray:
    """``Σ_j E_j max(0, up·l_j) V(p, l_j)`` with V = 0 where the ray meets the unit sphere."""
    cosine = np.maximum(directions @ up, 0.0)
    result = np.zeros((len(points), 3))
    for index, point in enumerate(points):
        to_centre = centre - point
        along = directions @ to_centre
        blocked = (along > 0.0) & (to_centre @ to_centre - along * along < 1.0)
        result[index] = (cosine * ~blocked) @ energies
    return result


def environment_shadow(rgb, points, up, centre, *, scale, rotation, luminance_weights, cells=SHADOW_CELLS, sums=None):
    """Ground irradiance under the dome with the sphere's shadow (RGB per point)."""
    return _shadowed_irradiance(points, up, centre, *dome_points(rgb, scale, rotation, luminance_weights, cells, sums))


def lights_shadow(lights, points, up, centre, *, samples=CONE_SAMPLES):
    """Ground irradiance under the lights (uniform cones) with the sphere's shadow."""
    return _shadowed_irradiance(points, up, centre, *light_points(lights, samples))


class ShadowTruth:
    """
    The ground's irradiance under the dome at :func:`ground_points` of
    :attr:`Dome.up`, from about ``fraction ×`` :data:`SHADOW_CELLS` blocks,
    checked against a quarter of them.
    """

    cells = SHADOW_CELLS

    def __init__(self, dome: Dome, fraction: float):
        height, width = dome.rgb.shape[:2]
        self.weights = dome.luminance_weights
        self.up = unit(dome.up)
        self.points, self.centre = ground_points(self.up)
        cells = int(SHADOW_CELLS * fraction)
        self.irradiance = environment_shadow(dome.rgb, self.points, self.up, self.centre, cells=cells,
                                             **dome.options)
        coarse = environment_shadow(dome.rgb, self.points, self.up, self.centre, cells=cells // 4, **dome.options)
        self.aggregation = {"quarterBlocksChange": irradiance_error(self.irradiance, coarse)["relRMS"],
                            "texelsPerBlock": block_size(height, width, cells)}

    def measure(self, rig: RigLighting, report: dict) -> dict:
        """``shadow``: the lights plus the dome's diffuse share, against the truth."""
        lit = lights_shadow(rig.lights, self.points, self.up, self.centre)
        approximation = lit + rig.dome_diffuse * self.irradiance
        return {"shadow": irradiance_error(self.irradiance, approximation, self.weights)}
