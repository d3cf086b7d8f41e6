"""
GGX microfacet reflection — Walter et al. (2007)
================================================

-   :func:`ggx_reflectance`: ``f(l, v)·max(0, n·l)`` of the GGX microfacet
    BRDF with height-correlated Smith masking-shadowing and Fresnel 1.
-   :func:`smith_lambda`: the Smith Λ of the GGX distribution.

The BRDF of a rough surface made of mirror microfacets (Walter et al.
2007, eq. 20) is ``f = F·G₂·D(h) / (4 |n·l| |n·v|)`` with the half vector
``h = (l + v)/|l + v|`` and the GGX distribution of microfacet normals
(eq. 33, for ``m = h``)::

    D(h) = α² / (π · ((n·h)²(α² − 1) + 1)²)

The masking-shadowing term is Smith's height-correlated one (Heitz 2014,
eq. 99), ``G₂(v, l) = 1 / (1 + Λ(v) + Λ(l))``, with the Λ of GGX (eq. 72)
``Λ(θ) = (−1 + √(1 + α² tan²θ)) / 2``. Fresnel is 1: the evaluator grades
the lighting, not a material, so the BRDF reflects all it can. Multiplied
by the cosine ``n·l`` of the light, the factor that is summed over the
dome's and the lights' point sources is ``D·G₂ / (4 n·v)``.

This module knows nothing of USD.

References
----------
-   Walter, B., Marschner, S. R., Li, H., Torrance, K. E. (2007).
    Microfacet models for refraction through rough surfaces. Eurographics
    Symposium on Rendering.
-   Heitz, E. (2014). Understanding the masking-shadowing function in
    microfacet-based BRDFs. Journal of Computer Graphics Techniques 3(2).
"""

from __future__ import annotations

import math

import numpy as np

__all__ = ["ggx_reflectance", "smith_lambda"]


def smith_lambda(cos_theta: np.ndarray, alpha: float) -> np.ndarray:
    """
    Λ of the GGX distribution, ``(−1 + √(1 + α² tan²θ)) / 2`` (Heitz 2014,
    eq. 72), for directions at ``cos θ`` from the normal.

    Examples
    --------
    >>> float(smith_lambda(np.array(1.0), 0.5))  # along the normal nothing is masked
    0.0
    """
    cos2 = np.clip(cos_theta * cos_theta, 1e-12, 1.0)
    return 0.5 * (-1.0 + np.sqrt(1.0 + alpha * alpha * (1.0 - cos2) / cos2))


def ggx_reflectance(normal: np.ndarray, view: np.ndarray, light: np.ndarray, alpha: float) -> np.ndarray:
    """
    ``f(l, v)·max(0, n·l)`` of the GGX microfacet BRDF of roughness
    ``alpha`` with Fresnel 1 and height-correlated Smith masking-shadowing:
    ``D(h)·G₂(v, l) / (4·(n·v))`` where n·l > 0 and n·v > 0, else 0.

    Broadcasts over leading axes of ``normal``, ``view`` and ``light``
    (unit vectors).

    Examples
    --------
    Mirror configuration at normal incidence: D(n) = 1/(π α²), G₂ = 1:

    >>> n = np.array([0.0, 0.0, 1.0])
    >>> round(float(ggx_reflectance(n, n, n, 0.5)), 9) == round(1 / (4 * np.pi * 0.25), 9)
    True
    """
    cos_v = np.sum(normal * view, axis=-1)
    cos_l = np.sum(normal * light, axis=-1)
    half = view + light
    half_length = np.linalg.norm(half, axis=-1)
    cos_h = np.sum(normal * half, axis=-1) / np.where(half_length > 0, half_length, 1.0)
    a2 = alpha * alpha
    denominator = cos_h * cos_h * (a2 - 1.0) + 1.0
    distribution = a2 / (math.pi * denominator * denominator)
    masking = 1.0 / (1.0 + smith_lambda(cos_v, alpha) + smith_lambda(cos_l, alpha))
    value = distribution * masking / (4.0 * np.where(cos_v > 0, cos_v, 1.0))
    return np.where((cos_l > 0) & (cos_v > 0) & (half_length > 0), value, 0.0)
