"""
GGX microfacet reflection — Walter et al. (2007)
================================================

-   :func:`ggx_reflectance`: ``f(l, v)·max(0, n·l)`` of the GGX microfacet
    BRDF with height-correlated Smith masking-shadowing and Fresnel 1.
-   :func:`ggx_from_cosines`: the same from the three dot products n·v,
    n·l and v·l alone (what the evaluator's sums and the fit's glossy rows
    are made of), with its derivatives with respect to n·l and v·l.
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

It lives in the core (not the evaluator, which re-exports it from
:mod:`usdlightcut.evaluation.ggx_Walter2007`) because the irradiance fit
matches glossy rows too (:mod:`usdlightcut.core.glossy_rows`) and the core
imports nothing above it.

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

__all__ = ["ggx_reflectance", "ggx_from_cosines", "smith_lambda"]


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


def ggx_from_cosines(cos_v: np.ndarray, cos_l: np.ndarray, v_dot_l: np.ndarray, alpha, *, slope: bool = False):
    """
    :func:`ggx_reflectance` from dot products alone: ``D·G₂ / (4 n·v)`` with
    ``n·h = (n·v + n·l)/|v + l|`` and ``|v + l|² = 2 + 2 v·l`` (unit
    vectors), 0 where n·l ≤ 0, n·v ≤ 0 or ``v + l = 0``.

    Broadcasts ``cos_v`` (n·v), ``cos_l`` (n·l) and ``v_dot_l`` (v·l), so
    that a sum over many sources is matrix products of directions and one
    pass of this (float32 inputs stay float32). ``alpha``: a roughness, or
    a sequence of them, then a list of the results, one per roughness, the
    parts that do not depend on it computed once (the same numbers as one
    call each; 2 roughnesses cost 1.5 of one).

    With ``slope = True`` each result is ``(value, ∂/∂ n·l, ∂/∂ v·l)``, the
    partial derivatives with n·v held, exact: n·l enters through n·h
    (``∂n·h/∂n·l = 1/|v + l|``) and Λ(l) of G₂, v·l through |v + l| alone
    (``∂n·h/∂v·l = −n·h/|v + l|²``), with
    ``∂D/∂n·h = −4(α² − 1)·n·h·D / ((n·h)²(α² − 1) + 1)`` and
    ``∂G₂/∂Λ = −G₂²``. Where the value is 0 so are they (at n·l = 0⁺ the
    value meets 0 with a kink: its slope from above is not taken).

    Examples
    --------
    The mirror configuration at normal incidence, D(n) = 1/(π α²):

    >>> bool(np.isclose(ggx_from_cosines(1.0, 1.0, 1.0, 0.5), 1 / (4 * np.pi * 0.25)))
    True

    The slopes are the partial derivatives (a central difference agrees):

    >>> value, by_cos_l, by_v_dot_l = ggx_from_cosines(0.8, 0.6, 0.3, 0.5, slope=True)
    >>> step = 1e-6
    >>> ahead, behind = ggx_from_cosines(0.8, 0.6 + step, 0.3, 0.5), ggx_from_cosines(0.8, 0.6 - step, 0.3, 0.5)
    >>> bool(np.isclose(by_cos_l, (ahead - behind) / (2 * step), rtol=1e-7))
    True
    >>> together = ggx_from_cosines(0.8, 0.6, 0.3, (0.5, 0.2))
    >>> [float(v) for v in together] == [float(ggx_from_cosines(0.8, 0.6, 0.3, a)) for a in (0.5, 0.2)]
    True
    """
    several = np.ndim(alpha) > 0
    alphas = [float(a) for a in np.atleast_1d(alpha)]
    shape = np.broadcast_shapes(np.shape(cos_v), np.shape(cos_l), np.shape(v_dot_l))
    if shape == ():  # the in-place arithmetic needs arrays
        arrays = (np.reshape(x, 1) for x in (cos_v, cos_l, v_dot_l))
        results = [tuple(np.reshape(x, ()) for x in r) if slope else np.reshape(r, ())
                   for r in ggx_from_cosines(*arrays, alphas, slope=slope)]
    else:
        cosines = _Cosines(cos_v, cos_l, v_dot_l, shape, slope)
        results = [cosines.ggx(a, slope) for a in alphas]
    return results if several else results[0]


class _Cosines:
    """
    What :func:`ggx_from_cosines` computes once for every roughness.

    In place and without masked writes (11 ns an entry where arithmetic
    takes 1–2): the operations, and so the bits, of the plain formulas
    (the evaluator's sums are the same to the last bit as before), 1.2×
    faster than them with their temporaries (one core, 1536 × 2048 and
    768 × 85 entries: 127 against 155 ms, 1.5 against 1.9 ms).
    """

    def __init__(self, cos_v, cos_l, v_dot_l, shape, slope):
        dtype = np.result_type(cos_v, cos_l, v_dot_l, 1.0)
        length = np.multiply(2.0, v_dot_l, out=np.empty(shape, dtype))
        length += 2.0
        np.maximum(length, 0.0, out=length)
        np.sqrt(length, out=length)  # |v + l|
        self.inside = np.greater(length, 0.0, out=np.empty(shape, bool))
        self.inside &= cos_l > 0.0
        self.inside &= cos_v > 0.0
        # Where v + l = 0 the value is 0; any length that keeps (n·h)² finite will do. A nonzero one is
        # ≥ 1.4e-8 (float32: 3.4e-4), far above this floor: those are untouched.
        np.maximum(length, 4.0 / math.sqrt(np.finfo(dtype).max), out=length)
        cos_h = np.add(cos_v, cos_l, out=np.empty(shape, dtype))
        cos_h /= length
        # Without slopes only (n·h)² is kept, in length's place: fewer live arrays, fewer fresh pages.
        self.cos_h2 = np.multiply(cos_h, cos_h, out=np.empty(shape, dtype) if slope else length)
        self.cos_v, self.four_cos_v = cos_v, 4.0 * np.where(cos_v > 0, cos_v, 1.0)
        self.cos2 = np.multiply(cos_l, cos_l, out=np.empty(shape, dtype))  # cos²θ_l clipped as in smith_lambda
        np.clip(self.cos2, 1e-12, 1.0, out=self.cos2)
        self.sin2 = np.subtract(1.0, self.cos2)
        if slope:
            self.cos_h, self.by_length = cos_h, 1.0 / length
            self.v_dot_l_to_cos_h = -cos_h * self.by_length * self.by_length  # ∂n·h/∂v·l
            # Λ'(c) = −α² c / (2 cos⁴θ √(1 + α² tan²θ)): all but α² and the root.
            self.lambda_slope = np.divide(cos_l, self.cos2 * self.cos2, out=np.empty(shape, dtype))

    def ggx(self, alpha: float, slope: bool):
        """The value (and with ``slope`` its two partial derivatives) at roughness ``alpha``."""
        a2 = alpha * alpha
        denominator = self.cos_h2 * (a2 - 1.0)
        denominator += 1.0
        value = math.pi * denominator
        with np.errstate(over="ignore"):  # only where v = −l (the floored |v + l|): D = α²/∞ = 0, outside anyway
            value *= denominator
        np.divide(a2, value, out=value)  # D
        root = self.sin2 * a2  # √(1 + α² tan²θ_l): smith_lambda's operations
        root /= self.cos2
        root += 1.0
        np.sqrt(root, out=root)
        masking = np.subtract(root, 1.0, out=np.empty_like(root) if slope else root)
        masking *= 0.5
        masking = np.add(1.0 + smith_lambda(self.cos_v, alpha), masking, out=masking)  # 1/G₂
        if not slope:
            masking *= self.four_cos_v
            value /= masking
            value *= self.inside  # finite everywhere, so × 0 is the 0 of outside
            return value
        value /= masking * self.four_cos_v
        value *= self.inside
        by_cos_h = value * self.cos_h
        by_cos_h *= -4.0 * (a2 - 1.0)
        by_cos_h /= denominator
        through_lambda = np.divide(self.lambda_slope, root, out=root)
        through_lambda *= value
        through_lambda /= masking
        through_lambda *= -0.5 * a2  # value · Λ'(n·l) / (1 + Λ(v) + Λ(l))
        by_cos_l = by_cos_h * self.by_length
        by_cos_l -= through_lambda
        by_cos_h *= self.v_dot_l_to_cos_h
        return value, by_cos_l, by_cos_h
