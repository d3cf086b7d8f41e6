"""
From regions of the environment to distant lights
=================================================

-   :class:`DistantLight`: one light as plain data (no USD).
-   :func:`lights_from_regions`: the per-region statistics pass.
-   :func:`cone_half_angle`: the angle rule.

For a region R of a latlong map with radiance L(p) (texture × dome scale)
and texel solid angle Δω(p):

-   **Illuminance** ``E⊥ = Σ_{p∈R} L(p)·Δω(p)`` (RGB). A UsdLux DistantLight
    with ``inputs:normalize = true`` delivers exactly E⊥ to a surface facing
    it, so the lights carry the dome's energy ∫ L dω with nothing lost.
-   **Direction**: the energy-weighted mean of the texel directions,
    ``m = Σ Y(p)Δω(p)·d(p) / Σ Y(p)Δω(p)`` (Y = luminance), normalised.
    Debevec places the light at the region's energy centroid; the geometric
    centre of the rectangle is wrong for any non-uniform region.
-   **Angle** (``inputs:angle``, the cone's angular diameter): the uniform
    cone with the region's angular spread, limited so that the light does
    not emit more than the region.

    *Spread.* A uniform cone of half-angle θ has mean ``1 − cos γ`` about its
    axis equal to ``(1 − cos θ)/2``; for the region this mean is
    ``(1 − |m|)`` between texel centres plus, per texel, the spread inside
    the texel, ``Δω/(4π)`` (the texel taken as the cone of equal solid
    angle). So ``cos θ = 1 − 2·[(1 − |m|) + Σ w Δω/(4π)]``, w the texels'
    energy weights: a sun of a few texels inside a dim region gets a small
    angle, a uniform region the cone of its own size.

    *Limit.* With ``normalize = true`` a cone of half-angle θ keeps E⊥ on
    its axis, so its radiance is ``E⊥ / (π sin²θ)`` and it emits
    ``∫ L dω = E⊥ · 2 / (1 + cos θ)``: more than E⊥, the region's energy.
    Wide cones therefore brighten every surface (measured on the shared
    HDRIs at N = 64: diffuse irradiance error 2–4 % with the bare spread,
    0.8–1.9 % with the limit). The angle is capped where that excess
    reaches :data:`EMISSION_TOLERANCE` (0.1 %), i.e. at
    :data:`MAX_SPREAD_ANGLE` ≈ 7.245°; the sun and other compact sources are
    far below it.
-   **Colour / intensity**: colour = E⊥ / max(E⊥) (max channel 1), intensity =
    max(E⊥), exposure 0.

Zero-energy regions make no light: they would cost render time and add
nothing.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from usdlightcut.core.projection.latlong import (
    column_azimuths,
    row_polar_centres,
    row_solid_angles,
)
from usdlightcut.core.rig import DistantLight, Region

__all__ = [
    "DistantLight",
    "lights_from_regions",
    "cone_half_angle",
    "spread_angle_limit",
    "EMISSION_TOLERANCE",
    "MAX_SPREAD_ANGLE",
]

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


#: Largest angle the spread rule authors, in degrees.
MAX_SPREAD_ANGLE = spread_angle_limit()


def lights_from_regions(
    rgb: np.ndarray,
    regions: list[Region],
    *,
    scale: np.ndarray,
    luminance_weights: np.ndarray,
    rotation: np.ndarray | None = None,
    angle: float | None = None,
) -> list[DistantLight]:
    """
    One light per region of energy, by a single pass over the texels.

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
        3×3 rotation from the dome frame to the world; identity if None.
    angle
        Fixed ``inputs:angle`` in degrees for every light, instead of the
        (limited) spread rule.

    Returns
    -------
    list of DistantLight
        In the order of ``regions``, zero-energy regions left out.

    Examples
    --------
    A dome of constant radiance L = 2 as one region carries 4πL:

    >>> rgb = np.full((16, 32, 3), 2.0, np.float32)
    >>> (light,) = lights_from_regions(rgb, [Region(0, 16, 0, 32)],
    ...     scale=np.ones(3), luminance_weights=np.array([0.2126, 0.7152, 0.0722]))
    >>> bool(np.allclose(light.illuminance, 8 * np.pi)), round(light.angle, 4)
    (True, 7.245)
    """
    height, width = rgb.shape[:2]
    scale = np.asarray(scale, dtype=np.float64)
    rotation = np.eye(3) if rotation is None else np.asarray(rotation, np.float64)
    rows = _RowFactors.of(height, width, scale, luminance_weights)
    stats = [_region_statistics(rgb, region, rows) for region in regions]
    total = sum(s[1] for s in stats if s is not None)
    lights = []
    for region, stat in zip(regions, stats):
        if stat is None:
            continue
        illuminance, energy, mean, within_texel = stat
        length = float(np.linalg.norm(mean))
        local = mean / length if length > _NO_DIRECTION else np.array([0.0, 1.0, 0.0])
        direction = rotation @ local
        direction /= np.linalg.norm(direction)
        if angle is None:
            spread = (1.0 - min(length, 1.0)) + within_texel
            light_angle = min(MAX_SPREAD_ANGLE, 2.0 * math.degrees(cone_half_angle(spread)))
        else:
            light_angle = float(angle)
        lights.append(
            DistantLight(
                direction=direction,
                illuminance=illuminance,
                angle=light_angle,
                region=region,
                energy_fraction=energy / total,
            )
        )
    return lights


@dataclass(frozen=True)
class _RowFactors:
    """What every region's pass needs of the map's rows and columns."""

    scale: np.ndarray  # RGB factor to radiance
    weights: np.ndarray  # luminance weights × scale
    solid_angle: np.ndarray  # per row
    sin_theta: np.ndarray  # per row
    cos_theta: np.ndarray  # per row
    # Per column [1, sin φ, cos φ]: one product per row and channel gives
    # Σ_i T, Σ_i T·sin φ_i, Σ_i T·cos φ_i — the RGB sums and, through the
    # luminance weights, the centroid's x and z.
    azimuth_basis: np.ndarray

    @classmethod
    def of(cls, height: int, width: int, scale: np.ndarray, luminance_weights: np.ndarray) -> "_RowFactors":
        theta = row_polar_centres(height)
        phi = column_azimuths(width)
        return cls(scale, np.asarray(luminance_weights, dtype=np.float64) * scale, row_solid_angles(height, width),
                   np.sin(theta), np.cos(theta), np.stack([np.ones(width), np.sin(phi), np.cos(phi)], axis=1))


def _region_statistics(rgb: np.ndarray, region: Region, rows: _RowFactors):
    """
    ``(E⊥ RGB, luminance energy, energy-weighted mean direction, spread
    within the texels)`` of one region, or None if it holds no energy.
    """
    r0, r1, c0, c1 = region
    basis = rows.azimuth_basis[c0:c1]
    # Row blocks of about a million texels bound the float64 temporaries.
    step = max(1, (1 << 20) // (c1 - c0))
    sums = np.concatenate(
        [
            np.matmul(rgb[start : min(r1, start + step), c0:c1].transpose(0, 2, 1), basis)
            for start in range(r0, r1, step)
        ]
    )  # (h, 3 channels, 3)
    dw = rows.solid_angle[r0:r1]
    illuminance = rows.scale * (dw @ sums[:, :, 0])
    row_y = sums[:, :, 0] @ rows.weights
    energy = float(dw @ row_y)
    if energy <= 0.0:
        return None
    x = (sums[:, :, 1] @ rows.weights) * rows.sin_theta[r0:r1]
    z = -(sums[:, :, 2] @ rows.weights) * rows.sin_theta[r0:r1]
    y = row_y * rows.cos_theta[r0:r1]
    mean = np.array([dw @ x, dw @ y, dw @ z]) / energy
    within_texel = float((dw * row_y) @ dw) / (4.0 * math.pi * energy)
    return illuminance, energy, mean, within_texel
