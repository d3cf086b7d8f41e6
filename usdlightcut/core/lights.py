"""
From regions of the environment to distant lights
=================================================

-   :class:`DistantLight`: one light as plain data (no USD).
-   :func:`lights_from_regions`: the per-region statistics pass.
-   :func:`cone_half_angle`: the angle rule; :func:`facing_fraction`,
    :func:`emitted_energy`: a ``normalize = true`` cone's E⊥ and emission.

For a region R of a latlong map with radiance L(p) (texture × dome scale)
and texel solid angle Δω(p), energy ``W = Σ_{p∈R} L(p)·Δω(p)`` (RGB):

-   **Direction**: the energy-weighted mean of the texel directions,
    ``m = Σ Y(p)Δω(p)·d(p) / Σ Y(p)Δω(p)`` (Y = luminance), normalised:
    Debevec's energy centroid (the rectangle's centre is wrong for any
    non-uniform region).
-   **Spread.** A uniform cone of half-angle θ has mean ``1 − cos γ`` about its
    axis equal to ``(1 − cos θ)/2``; for the region this mean is
    ``(1 − |m|)`` between texel centres plus, per texel, the spread inside
    the texel, ``Δω/(4π)`` (the texel taken as the cone of equal solid
    angle). So ``cos θ = 1 − 2·[(1 − |m|) + Σ w Δω/(4π)]``, w the texels'
    energy weights: a sun of a few texels gets a small angle, a uniform
    region the cone of its own size. Hence ``(1 + cos θ)/2 = |M|/W``, M the first
    moment ``∫ L ω dω`` (the texels' spread included): the uniform cone of
    the region's energy and first moment. A ``normalize = true`` cone has
    radiance ``E⊥ / (π sin²θ)`` (UsdLux's sizeFactor; Cycles' too): it gives
    a surface facing it E⊥ and emits ``E⊥ · 2/(1 + cos θ)`` (:func:`emitted_energy`).
-   **Soft rule** (``soft``: rigs of at most :data:`SOFT_SHADOW_MAX_N` lights,
    wide regions): the angle is the spread's, no wider than the cap of the sky
    the light fills (:mod:`~usdlightcut.core.concentration`: a softbox amid dim
    walls stays sharp) nor than the hemisphere (:data:`SOFT_MAX_ANGLE`), and
    ``E⊥ = W·(1 + cos θ)/2`` (:func:`facing_fraction`; ``= |M|`` where the spread
    sets θ): the cone emits W, and a wide region of wide light casts the
    wide soft shadow it casts under the dome. Σ E⊥ is then less
    than the dome's ∫ L dω; what the lights emit is exactly it.
-   **Hard rule** (more lights: small regions, near points): ``E⊥ = W``, the
    angle the spread's capped where a cone emits :data:`EMISSION_TOLERANCE`
    (0.1 %) more than its E⊥, at :data:`MAX_SPREAD_ANGLE` ≈ 7.245° (measured
    on the shared HDRIs at N = 64: diffuse error 2–4 % with the bare spread
    and E⊥ = W, 0.8–1.9 % with the cap). The sun is far below it.
-   **Colour / intensity**: colour = E⊥ / max(E⊥), intensity = max(E⊥),
    exposure 0; every channel the luminance's θ. Empty regions make no light.

Cost: the regions' sums are :class:`~usdlightcut.core.region_statistics.RegionStatistics`'
(each rectangle summed once, across every N of a refined cut).
"""

from __future__ import annotations

import math
import numpy as np
from threadpoolctl import threadpool_limits

from usdlightcut.core.concentration import cap_half_angle
from usdlightcut.core.region_statistics import TABLE_BLOCKS, RegionStatistics
from usdlightcut.core.rig import DistantLight, Region

__all__ = ["DistantLight", "lights_from_regions", "RegionStatistics", "TABLE_BLOCKS", "cone_half_angle",
           "spread_angle_limit", "facing_fraction", "emitted_energy", "EMISSION_TOLERANCE", "MAX_SPREAD_ANGLE",
           "SOFT_MAX_ANGLE", "SOFT_SHADOW_MAX_N"]

#: Most lights of a rig that gets the soft rule: what Hydra Storm shades
#: (``_maxLightsUsed``, ``glf/simpleLightingContext.cpp``), where regions are
#: wide enough for their shadows' softness to show (issue 14).
SOFT_SHADOW_MAX_N = 16

#: How much more than its E⊥ a normalised cone light may emit.
EMISSION_TOLERANCE = 1e-3

#: Below this resultant length the centroid has no direction (e.g. a uniform
#: sphere as one region); +Y of the dome is used instead.
_NO_DIRECTION = 1e-12


def cone_half_angle(spread: float) -> float:
    """
    Half-angle (radians) of the uniform cone whose mean ``1 − cos γ`` about
    its axis is ``spread``.

    Examples
    --------
    >>> round(math.degrees(cone_half_angle(0.0)), 9)
    0.0
    >>> round(math.degrees(cone_half_angle(0.5)), 9)   # a hemisphere
    90.0
    """
    return math.acos(min(1.0, max(-1.0, 1.0 - 2.0 * spread)))


def spread_angle_limit(tolerance: float = EMISSION_TOLERANCE) -> float:
    """
    Widest ``inputs:angle`` (degrees) of a ``normalize = true`` cone whose
    emission ``E⊥ · 2/(1 + cos θ)`` exceeds E⊥ by at most ``tolerance``.

    Examples
    --------
    >>> round(spread_angle_limit(1e-3), 4)
    7.245
    """
    return 2.0 * math.degrees(math.acos(2.0 / (1.0 + tolerance) - 1.0))


#: Largest angle the hard spread rule authors, in degrees.
MAX_SPREAD_ANGLE = spread_angle_limit()
#: Largest angle the soft rule authors: the hemisphere.
SOFT_MAX_ANGLE = 180.0


def facing_fraction(angle):
    """
    E⊥ per unit of emitted energy ``∫ L dω`` of a ``normalize = true`` cone
    of ``inputs:angle`` ``angle`` (degrees, scalar or array): ``(1 + cos θ)/2``,
    θ = angle/2 (wider than the hemisphere taken as it, as renderers clamp).

    Examples
    --------
    >>> float(facing_fraction(0.0)), float(facing_fraction(120.0)), float(facing_fraction(180.0))
    (1.0, 0.75, 0.5)
    """
    theta = np.radians(np.clip(np.asarray(angle, np.float64), 0.0, SOFT_MAX_ANGLE)) / 2.0
    return (1.0 + np.cos(theta)) / 2.0


def emitted_energy(light: DistantLight) -> np.ndarray:
    """RGB ``∫ L dω`` a renderer reads a ``normalize = true`` light to emit: ``E⊥ · 2/(1 + cos θ)``."""
    return np.asarray(light.illuminance, np.float64) / facing_fraction(light.angle)


def lights_from_regions(
    rgb: np.ndarray,
    regions: list[Region],
    *,
    scale: np.ndarray,
    luminance_weights: np.ndarray,
    rotation: np.ndarray | None = None,
    angle: float | None = None,
    memo: dict | None = None,
    soft: bool = False,
) -> list[DistantLight]:
    """
    One light per region of energy, from the regions' sums over their
    texels (:class:`RegionStatistics`), by the hard or the ``soft`` rule.

    Parameters
    ----------
    rgb
        ``(H, W, 3)`` latlong texture, linear.
    regions
        A tiling of the texture, from :mod:`usdlightcut.core.sampling`.
    scale
        RGB factor from texture values to radiance (dome intensity ·
        2^exposure · colour).
    luminance_weights
        Luminance weights of the texture's RGB channels (BT.709 for
        Rec.709 data).
    rotation
        3×3 rotation from the dome frame to the world (None: identity).
    angle
        Fixed ``inputs:angle`` in degrees for every light, instead of the
        (limited) spread rule; with ``soft``, E⊥ is still
        :func:`facing_fraction` of the region's energy.
    memo
        A dict to keep the regions' statistics in across calls
        (:meth:`RegionStatistics.shared`, keyed by map, scale and weights),
        e.g. ``cut_environment(fit_targets=…)``'s; else new ones.
    soft
        The soft rule (rigs of at most :data:`SOFT_SHADOW_MAX_N` lights).

    Returns
    -------
    list of DistantLight
        In the order of ``regions``, zero-energy regions left out.

    Examples
    --------
    A constant dome (L = 2) as one region: a near-point of 4πL (hard), or
    the hemisphere of E⊥ 2πL, which emits 4πL (soft):

    >>> rgb, whole, y = np.full((16, 32, 3), 2.0, np.float32), [Region(0, 16, 0, 32)], np.full(3, 1 / 3)
    >>> [(round(float(l.illuminance[0]) / np.pi, 9), round(l.angle, 4)) for soft in (False, True)
    ...  for l in lights_from_regions(rgb, whole, scale=np.ones(3), luminance_weights=y, soft=soft)]
    [(8.0, 7.245), (4.0, 180.0)]
    """
    scale = np.asarray(scale, dtype=np.float64)
    rotation = np.eye(3) if rotation is None else np.asarray(rotation, np.float64)
    statistics = RegionStatistics.shared(memo, rgb, scale=scale, luminance_weights=luminance_weights)
    with threadpool_limits(limits=1, user_api="blas"):  # the same sums' order on every machine
        stats = [statistics(region) for region in regions]
    total = sum(s[1] for s in stats if s is not None)
    lights = []
    for region, stat in zip(regions, stats):
        if stat is None:
            continue
        illuminance, energy, mean, within_texel = stat
        length = float(np.linalg.norm(mean))
        direction = rotation @ (mean / length if length > _NO_DIRECTION else np.array([0.0, 1.0, 0.0]))
        direction /= np.linalg.norm(direction)
        half = cone_half_angle((1.0 - min(length, 1.0)) + within_texel)
        if soft:  # no wider than the sky its light fills: a softbox amid dim walls stays sharp
            half = min(half, cap_half_angle(statistics.filled_solid_angle(region)))
        light_angle = float(angle) if angle is not None else \
            min(SOFT_MAX_ANGLE if soft else MAX_SPREAD_ANGLE, 2.0 * math.degrees(half))
        # A new array: the statistics kept for the next N stay as they were.
        carried = illuminance * float(facing_fraction(light_angle)) if soft else illuminance.copy()
        lights.append(DistantLight(direction=direction, illuminance=carried, angle=light_angle,
                                   region=region, energy_fraction=energy / total))
    return lights
