"""
The glossy effect: radiance a GGX surface reflects towards a viewer
===================================================================

-   :func:`glossy_configurations`: the normals and views it is seen at.
-   :func:`environment_glossy`, :func:`lights_glossy`: the radiance the
    GGX BRDF (:mod:`usdlightcut.evaluation.ggx_Walter2007`; Fresnel 1, so
    that the error is the lighting's, not the material's) reflects under
    the dome and under the lights.
-   :class:`GlossyTruth`: the dome's at each roughness asked, against which
    rigs are measured.

Both sides are point sources (:mod:`usdlightcut.evaluation.directions`):
the dome's blocks at their energy centroid, the lights' cones sampled.

This module knows nothing of USD.
"""

from __future__ import annotations

import math

import numpy as np

from usdlightcut.core.geometry import tangent_frame, unit
from usdlightcut.core.irradiance import block_size
from usdlightcut.evaluation.directions import CONE_SAMPLES, dome_points, light_points, sphere_normals
from usdlightcut.evaluation.effect import Dome, RigLighting
from usdlightcut.evaluation.ggx_Walter2007 import ggx_reflectance
from usdlightcut.evaluation.metric import irradiance_error

__all__ = ["GLOSSY_ROUGHNESS", "VIEW_ANGLES", "GLOSSY_NORMALS", "GLOSSY_CELLS", "glossy_configurations",
           "environment_glossy", "lights_glossy", "GlossyTruth"]

#: GGX roughnesses α of the glossy effect.
GLOSSY_ROUGHNESS = (0.2, 0.5, 0.8)

#: Angles (degrees) between the normal and each view of the glossy effect.
VIEW_ANGLES = (0.0, 45.0, 75.0)

#: Normals the glossy effect is seen on (each at every view angle).
GLOSSY_NORMALS = 96
#: Blocks of the texture for the glossy truth.
GLOSSY_CELLS = 1 << 15

#: Point sources summed at a time (bounds the (configurations × sources) temporaries).
_CHUNK = 4096


def glossy_configurations(count: int = GLOSSY_NORMALS) -> tuple[np.ndarray, np.ndarray]:
    """
    ``(normals, views)``, each ``(count·len(VIEW_ANGLES), 3)``: every normal
    of a Fibonacci set with views tilted from it by :data:`VIEW_ANGLES`,
    towards a fixed tangent (azimuth varies with the normal).

    Examples
    --------
    >>> normals, views = glossy_configurations(4)
    >>> normals.shape, np.degrees(np.arccos(np.sum(normals * views, axis=1).clip(-1, 1))).round(6)[::4].tolist()
    ((12, 3), [0.0, 45.0, 75.0])
    """
    normals = sphere_normals(count)
    tangent = tangent_frame(unit(normals))[..., 0]
    views = [math.cos(angle) * normals + math.sin(angle) * tangent for angle in np.radians(VIEW_ANGLES)]
    return np.tile(normals, (len(VIEW_ANGLES), 1)), np.concatenate(views)


def _reflected(normals, views, directions, energies, alpha) -> np.ndarray:
    """``Σ_j E_j f(l_j, v) max(0, n·l_j)`` for point sources, per configuration, RGB."""
    result = np.zeros((len(normals), 3))
    for start in range(0, len(directions), _CHUNK):
        d = directions[start : start + _CHUNK]
        f = ggx_reflectance(normals[:, None, :], views[:, None, :], d[None, :, :], alpha)
        result += f @ energies[start : start + _CHUNK]
    return result


def environment_glossy(rgb, normals, views, alpha, *, scale, rotation, luminance_weights, cells=GLOSSY_CELLS,
                       sums=None):
    """Radiance reflected by the GGX BRDF of roughness ``alpha`` under the dome (RGB, per configuration)."""
    return _reflected(normals, views, *dome_points(rgb, scale, rotation, luminance_weights, cells, sums), alpha)


def lights_glossy(lights, normals, views, alpha, *, samples=CONE_SAMPLES):
    """Radiance reflected by the GGX BRDF under the lights, each a uniform cone."""
    return _reflected(normals, views, *light_points(lights, samples), alpha)


class GlossyTruth:
    """
    The dome's reflected radiance at every roughness of
    :attr:`Dome.glossy_alpha` over :func:`glossy_configurations`, from
    about ``fraction ×`` :data:`GLOSSY_CELLS` blocks, checked against a
    quarter of them (the worst roughness is reported).
    """

    cells = GLOSSY_CELLS
    certified = False

    def __init__(self, dome: Dome, fraction: float, saved: dict | None = None):
        height, width = dome.rgb.shape[:2]
        self.weights = dome.luminance_weights
        self.configurations = glossy_configurations()
        alphas = tuple(sorted({float(alpha) for alpha in dome.glossy_alpha}))
        if not alphas or min(alphas) <= 0 or max(alphas) > 1:
            raise ValueError(f"GGX roughness must be in (0, 1], got {dome.glossy_alpha}")
        if saved is not None:
            self.radiance = {alpha: saved[f"radiance {alpha!r}"] for alpha in alphas}
            self.aggregation = saved["aggregation"]
            return
        cells = int(GLOSSY_CELLS * fraction)
        self.radiance, worst = {}, 0.0
        for alpha in alphas:
            self.radiance[alpha] = environment_glossy(dome.rgb, *self.configurations, alpha, cells=cells,
                                                      **dome.options)
            coarse = environment_glossy(dome.rgb, *self.configurations, alpha, cells=cells // 4, **dome.options)
            worst = max(worst, irradiance_error(self.radiance[alpha], coarse)["relRMS"])
        self.aggregation = {"quarterBlocksChange": worst, "certified": False,
                            "texelsPerBlock": block_size(height, width, cells)}

    def saved(self) -> dict:
        """What :meth:`__init__` takes back as ``saved`` instead of computing the truth again."""
        return {**{f"radiance {alpha!r}": value for alpha, value in self.radiance.items()},
                "aggregation": self.aggregation}

    def measure(self, rig: RigLighting, report: dict) -> dict:
        """``glossy``: per roughness, the specular lights plus the dome's specular share, against the truth."""
        return {"glossy": {
            f"{alpha:g}": irradiance_error(
                truth, lights_glossy(rig.specular_lights, *self.configurations, alpha) + rig.dome_specular * truth,
                self.weights,
            )
            for alpha, truth in self.radiance.items()
        }}
