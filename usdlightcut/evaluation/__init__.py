"""
Evaluation: how far a rig's light is from the dome's, effect by effect
======================================================================

Truth is brute-force integration over the dome's latlong texture; the rig is
read as UsdLux lights are rendered: each DistantLight a uniform cone of its
``inputs:angle`` whose facing irradiance is E⊥ (``normalize = true``).
One module per job:

-   :mod:`~usdlightcut.evaluation.diffuse`: irradiance ``E(n) = ∫ L
    max(0, n·ω) dω`` over :data:`DIFFUSE_NORMALS` normals —
    :func:`environment_irradiance`, :func:`lights_irradiance`.
-   :mod:`~usdlightcut.evaluation.glossy`: radiance reflected towards a
    viewer by a GGX microfacet BRDF
    (:mod:`~usdlightcut.evaluation.ggx_Walter2007`: Walter et al. 2007;
    height-correlated Smith masking, Heitz 2014; Fresnel 1, so that the
    error is the lighting's, not the material's) at roughnesses
    :data:`GLOSSY_ROUGHNESS`, over normals and views at :data:`VIEW_ANGLES`
    from each normal — :func:`environment_glossy`, :func:`lights_glossy`.
-   :mod:`~usdlightcut.evaluation.shadow`: irradiance on the ground around a
    unit sphere resting on it (ground normal = the world's up), with exact
    ray–sphere visibility — :func:`environment_shadow`, :func:`lights_shadow`.
-   :mod:`~usdlightcut.evaluation.render_cost`: how many importance-sampled
    dome samples per shading point give the same diffuse error as the rig —
    :func:`dome_samples_for_error`.
-   :mod:`~usdlightcut.evaluation.metric`: the error, relRMS of luminance —
    :func:`irradiance_error`.
-   :mod:`~usdlightcut.evaluation.blocks` and
    :mod:`~usdlightcut.evaluation.directions`: the texels summed into blocks
    once for every truth (:class:`BlockSums`), both sides as point sources.
-   :mod:`~usdlightcut.evaluation.cells` and
    :mod:`~usdlightcut.evaluation.refinement`: the certified truths' cells
    (:class:`Cells`), refined where a truth's bound needs it
    (:class:`Refinement`, :class:`CertifiedTruth`).
-   :mod:`~usdlightcut.evaluation.reference`: :class:`DomeReference`, the
    truths of the effects asked (its table :data:`TRUTHS`), computed once
    and measured against any rig; :func:`evaluate_lights` in one call.

**Aggregation and its error.** The diffuse and shadow truths are
certified (:mod:`~usdlightcut.evaluation.cells`): the texture is summed into
cells, each with its vector irradiance ``M = Σ L Δω d`` and the cap of its
texels (centre and angular radius); a cell's term is exact for every point
whose boundary (a normal's horizon, the sphere's silhouette, the ground's
horizon) misses the cap, and errs by at most what the cap holds beyond it
otherwise; cells are split where that bound is largest until it meets the
accuracy asked (``bound`` in ``aggregation``, relative to the texel sum).
The glossy truth's blocks are points at their energy centroid, and it is
also computed with a quarter of the blocks (``quarterBlocksChange``, an
estimate: halving the block side leaves an error of change/(2ᵖ − 1), p the
order). Where the blocks are already single texels (small maps), the truth
is exact up to the texel's own extent and the change reads 0.

The evaluator shares the irradiance maths with the fit it grades
(:mod:`usdlightcut.core.irradiance`) but never imports the fit. This package
knows nothing of USD.
"""

from usdlightcut.core.effects import EFFECTS
from usdlightcut.evaluation.blocks import BlockSums
from usdlightcut.evaluation.cells import GRID_CELLS, Cells
from usdlightcut.evaluation.refinement import CertifiedTruth, Refinement
from usdlightcut.evaluation.diffuse import DIFFUSE_CELLS, DIFFUSE_NORMALS, environment_irradiance, lights_irradiance
from usdlightcut.evaluation.directions import CONE_SAMPLES, sphere_normals
from usdlightcut.evaluation.ggx_Walter2007 import ggx_reflectance
from usdlightcut.evaluation.glossy import (
    GLOSSY_CELLS,
    GLOSSY_NORMALS,
    GLOSSY_ROUGHNESS,
    VIEW_ANGLES,
    environment_glossy,
    glossy_configurations,
    lights_glossy,
)
from usdlightcut.evaluation.metric import irradiance_error
from usdlightcut.evaluation.reference import (
    FINEST_ACCURACY,
    REPORT_ACCURACY,
    REPORT_SHARE,
    TRUTHS,
    DomeReference,
    evaluate_lights,
)
from usdlightcut.evaluation.render_cost import RENDER_COST_CELLS, dome_samples_for_error
from usdlightcut.evaluation.shadow import (
    SHADOW_AZIMUTHS,
    SHADOW_CELLS,
    SHADOW_DISTANCES,
    environment_shadow,
    ground_points,
    lights_shadow,
)

__all__ = [
    "EFFECTS",
    "TRUTHS",
    "GLOSSY_ROUGHNESS",
    "VIEW_ANGLES",
    "DIFFUSE_NORMALS",
    "GLOSSY_NORMALS",
    "DIFFUSE_CELLS",
    "GLOSSY_CELLS",
    "SHADOW_CELLS",
    "RENDER_COST_CELLS",
    "CONE_SAMPLES",
    "SHADOW_DISTANCES",
    "SHADOW_AZIMUTHS",
    "sphere_normals",
    "environment_irradiance",
    "lights_irradiance",
    "irradiance_error",
    "ggx_reflectance",
    "glossy_configurations",
    "environment_glossy",
    "lights_glossy",
    "ground_points",
    "environment_shadow",
    "lights_shadow",
    "dome_samples_for_error",
    "DomeReference",
    "BlockSums",
    "GRID_CELLS",
    "Cells",
    "CertifiedTruth",
    "Refinement",
    "REPORT_ACCURACY",
    "REPORT_SHARE",
    "FINEST_ACCURACY",
    "evaluate_lights",
]
