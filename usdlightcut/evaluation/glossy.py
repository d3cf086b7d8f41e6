"""
The glossy effect: radiance a GGX surface reflects towards a viewer
===================================================================

-   :func:`glossy_configurations`: the normals and views it is seen at.
-   :func:`environment_glossy`, :func:`lights_glossy`: the radiance the
    GGX BRDF (:mod:`usdlightcut.core.ggx_Walter2007`, Walter et al. 2007
    with Heitz 2014's masking; Fresnel 1, so that the error is the
    lighting's, not the material's) reflects under the dome and under the
    lights.
-   :class:`GlossyTruth`: the dome's at each roughness asked, against which
    rigs are measured.

Both sides are point sources (:mod:`usdlightcut.evaluation.directions`):
the dome's blocks at their energy centroid, the lights' cones sampled.

The configurations are a sample of the surfaces a rig lights, so the error
measured on them is itself an estimate: :data:`GLOSSY_NORMALS` normals of an
equal-area Fibonacci set (stratified: one normal per cell of equal area) ×
the views at :data:`VIEW_ANGLES`, 1536 pairs per roughness. (At 96 normals,
288 pairs, one rig's relRMS moved by a factor 0.5–2 against a referee of
1800 pairs.) Each measurement states its ``samplingError``: the standard
error of the relRMS, R = √(A/B) with A and B the means over the normals of
the squared error and the squared truth (summed over the views of each
normal), by the delta method as if the normals were drawn independently:
SE(R) = SD(a − R²·b) / (√K · B · 2R) over the K normals' terms a, b. A
stratified set does at least as well as an independent one, so this is an
upper estimate: on the test's small maps the relRMS over every normal
(integrated on a fine grid) was within 1.4 of it in 8 cases of 8 (at
α = 0.5 within 0.15 of it: the smooth lobes are where stratifying pays).
Splitting the set into even and odd normals instead underestimated the
error up to 6× there: the two halves are not independent.

This module knows nothing of USD.
"""

from __future__ import annotations

import numpy as np

from usdlightcut.core.ggx_Walter2007 import ggx_from_cosines
from usdlightcut.core.glossy_rows import GLOSSY_VIEW_ANGLES, viewed_pairs
from usdlightcut.core.irradiance import block_size
from usdlightcut.evaluation.directions import CONE_SAMPLES, dome_points, light_points, sphere_normals
from usdlightcut.evaluation.effect import Dome, RigLighting
from usdlightcut.evaluation.metric import irradiance_error, sampling_error as relrms_sampling_error

__all__ = ["GLOSSY_ROUGHNESS", "VIEW_ANGLES", "GLOSSY_NORMALS", "GLOSSY_CELLS", "glossy_configurations",
           "environment_glossy", "lights_glossy", "sampling_error", "GlossyTruth"]

#: GGX roughnesses α of the glossy effect.
GLOSSY_ROUGHNESS = (0.2, 0.5, 0.8)

#: Angles (degrees) between the normal and each view of the glossy effect (the fit's sample's too).
VIEW_ANGLES = GLOSSY_VIEW_ANGLES

#: Normals the glossy effect is seen on (each at every view angle): × 3
#: views, 1536 pairs per roughness.
GLOSSY_NORMALS = 512
#: Blocks of the texture for the glossy truth.
GLOSSY_CELLS = 1 << 15

#: Point sources summed at a time (bounds the (configurations × sources) temporaries).
_CHUNK = 2048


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
    return viewed_pairs(sphere_normals(count))


def sampling_error(truth: np.ndarray, approximation: np.ndarray, weights: np.ndarray,
                   count: int = GLOSSY_NORMALS) -> float:
    """:func:`usdlightcut.evaluation.metric.sampling_error` with each of the ``count`` normals (all its views) one draw."""
    return relrms_sampling_error(truth, approximation, weights, count)


def _reflected(normals, views, directions, energies, alpha) -> np.ndarray:
    """
    ``Σ_j E_j f(l_j, v) max(0, n·l_j)`` for point sources, per configuration,
    RGB: :func:`~usdlightcut.core.ggx_Walter2007.ggx_from_cosines`, the GGX
    of :func:`~usdlightcut.core.ggx_Walter2007.ggx_reflectance` from dot
    products alone, so that every chunk is two matrix products instead of
    (configurations × sources × 3) temporaries: 5.6× faster at 1536
    configurations, the same to 2e-15 (a test checks it).
    """
    result = np.zeros((len(normals), 3))
    cos_v = np.sum(normals * views, axis=1)[:, None]
    for start in range(0, len(directions), _CHUNK):
        d = directions[start : start + _CHUNK]
        # Held until the next chunk's replaces it: freed at once, its 25 MB came back as fresh pages
        # (3× the page faults, ~10 % slower).
        value = ggx_from_cosines(cos_v, normals @ d.T, views @ d.T, alpha)
        result += value @ energies[start : start + _CHUNK]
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
            if any(np.shape(value)[0] != len(self.configurations[0]) for value in self.radiance.values()):
                # Saved over other configurations (an older evaluator's): computed again.
                raise ValueError("the saved glossy truth is of other configurations")
            return
        cells = int(GLOSSY_CELLS * fraction)
        self.radiance, worst = {}, 0.0
        for alpha in alphas:
            self.radiance[alpha] = environment_glossy(dome.rgb, *self.configurations, alpha, cells=cells,
                                                      **dome.options)
            coarse = environment_glossy(dome.rgb, *self.configurations, alpha, cells=cells // 4, **dome.options)
            worst = max(worst, irradiance_error(self.radiance[alpha], coarse)["relRMS"])
        self.aggregation = {"quarterBlocksChange": worst, "certified": False,
                            "texelsPerBlock": block_size(height, width, cells),
                            "configurations": len(self.configurations[0])}

    def saved(self) -> dict:
        """What :meth:`__init__` takes back as ``saved`` instead of computing the truth again."""
        return {**{f"radiance {alpha!r}": value for alpha, value in self.radiance.items()},
                "aggregation": self.aggregation}

    def measure(self, rig: RigLighting, report: dict) -> dict:
        """
        ``glossy``: per roughness, the specular lights plus the dome's
        specular share against the truth, with the relRMS's
        :func:`sampling_error` (``samplingError``).
        """
        result = {}
        for alpha, truth in self.radiance.items():
            lit = lights_glossy(rig.specular_lights, *self.configurations, alpha) + rig.dome_specular * truth
            result[f"{alpha:g}"] = {**irradiance_error(truth, lit, self.weights),
                                    "samplingError": sampling_error(truth, lit, self.weights)}
        return {"glossy": result}
