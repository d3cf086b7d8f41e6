"""
The USD-free core of a conversion: a latlong map → regions → lights
===================================================================

-   :func:`energy_table`: the summed-area table of luminance × solid angle
    that every sampling method cuts.
-   :func:`cut_environment`: a method's regions, their lights and (by
    default) the irradiance fit, in one call.
-   :func:`angle_rule`: how a rig's ``inputs:angle`` is set, as recorded.
-   :func:`in_texture_texels`: a cut of a reduced map
    (:mod:`usdlightcut.core.projection.reduction`) with its regions in the
    texture's texels.

This module knows nothing of USD.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from time import perf_counter

import numpy as np
from threadpoolctl import threadpool_limits

from usdlightcut.core.colour import BT709_LUMINANCE
from usdlightcut.core.background import Background
from usdlightcut.core.fit import MIN_TEXELS_PER_LIGHT, refit_environment
from usdlightcut.core.fit_targets import prepare_fit_targets
from usdlightcut.core.glossy_keeping import glossy_kept_lights
from usdlightcut.core.lights import SOFT_SHADOW_MAX_N, emitted_energy, lights_from_regions
from usdlightcut.core.methods import DEFAULT_METHOD, method_named
from usdlightcut.core.projection.latlong import row_solid_angles
from usdlightcut.core.projection.reduction import texture_region
from usdlightcut.core.rig import DistantLight, Region, rotated
from usdlightcut.core.sampling import SummedAreaTable, luminance_energy, sample_regions
from usdlightcut.errors import BadInputError

__all__ = ["CutResult", "cut_environment", "energy_table", "checked_map", "angle_rule", "in_texture_texels",
           "ANGLE_RULE", "DEFAULT_N"]

#: A common fixed N (``-n 64``): about 0.1 % diffuse error on real HDRIs.
DEFAULT_N = 64

#: Rule that sets ``inputs:angle`` unless ``--angle`` is given.
ANGLE_RULE = "spread"


def angle_rule(angle: float | None) -> str:
    """
    How a rig's ``inputs:angle`` is set, as recorded: ``spread`` or ``fixed <degrees>``.

    Examples
    --------
    >>> angle_rule(None), angle_rule(0.53)
    ('spread', 'fixed 0.53')
    """
    return ANGLE_RULE if angle is None else f"fixed {float(angle):.10g}"


@dataclass
class CutResult:
    """The USD-free part of a conversion."""

    lights: list[DistantLight]
    regions: list[Region]
    total_energy: float  # luminance ∫ Y dω of the environment
    timings: dict[str, float] = field(default_factory=dict)
    luminance_weights: np.ndarray = field(default_factory=lambda: BT709_LUMINANCE.copy())

    @property
    def energy_captured(self) -> float:
        """
        What the lights emit as a renderer reads them (``normalize = true``
        cones, :func:`usdlightcut.core.lights.emitted_energy`), in luminance,
        over the environment's ∫ Y dω: 1 for the soft rule, up to 1.001 for
        the hard rule's cones (E⊥ = W, :data:`usdlightcut.core.lights.EMISSION_TOLERANCE`).
        """
        if self.total_energy <= 0:
            return 1.0 if not self.lights else float("nan")
        captured = sum(float(emitted_energy(light) @ self.luminance_weights) for light in self.lights)
        return captured / self.total_energy


def in_texture_texels(result: CutResult, factor: int) -> CutResult:
    """
    ``result``, cut from the map reduced by ``factor``
    (:func:`usdlightcut.core.projection.reduction.reduced_latlong`), with its
    regions and its lights' regions in the texture's texels: the same
    rectangles, ``factor`` times larger (``result`` itself for 1).

    >>> light = DistantLight(np.array([0.0, 1.0, 0.0]), np.ones(3), 0.5, Region(0, 1, 2, 4), 1.0)
    >>> in_texture_texels(CutResult([light], [Region(0, 1, 2, 4)], 1.0), 2).lights[0].region
    Region(row0=0, row1=2, col0=4, col1=8)
    """
    if factor == 1:
        return result
    return replace(result, regions=[texture_region(region, factor) for region in result.regions],
                   lights=[replace(light, region=texture_region(light.region, factor)) for light in result.lights])


def _fitted_lights(rgb, n, table, lights, regions, scale, luminance_weights, memo, *, angle, keep_glossy, soft,
                   kept_soft):
    """
    The fitted lights and their regions: the irradiance fit of the cut's
    ``lights`` (of the soft rule if ``soft``), or with ``keep_glossy`` the
    glossy-keeping one (its own regions, the soft rule if ``kept_soft``); a
    light the fit gave no energy would cost render time and add nothing, so
    it is left out.
    """
    if keep_glossy:
        lights, regions, _ = glossy_kept_lights(rgb, n, table=table, scale=scale, luminance_weights=luminance_weights,
                                                alphas=keep_glossy, memo=memo, angle=angle,
                                                median=(regions, lights, soft), soft=kept_soft)
    else:
        lights = refit_environment(rgb, lights, scale=scale, luminance_weights=luminance_weights, targets=memo,
                                   soft=soft)
    return [light for light in lights if np.any(light.illuminance > 0)], regions


def _checked_count_and_angle(n: int, angle: float | None) -> None:
    if n < 1:
        raise BadInputError(f"-n must be at least 1, got {n}")
    if angle is not None and not (0.0 <= angle <= 180.0):
        raise BadInputError(f"--angle must be between 0 and 180 degrees, got {angle}")


def _checked_scale(scale) -> np.ndarray:
    scale = np.ones(3) if scale is None else np.asarray(scale, np.float64)
    if np.any(scale < 0) or not np.all(np.isfinite(scale)):
        raise BadInputError(
            f"the dome's intensity·2^exposure·color is {scale.tolist()}; it must be finite and >= 0"
        )
    return scale


def energy_table(
    rgb: np.ndarray, scale: np.ndarray | None = None, luminance_weights: np.ndarray = BT709_LUMINANCE
) -> SummedAreaTable:
    """
    Summed-area table of luminance × solid angle of a latlong map, the
    input of every sampling method; the map is checked
    (:func:`checked_map`).
    """
    checked_map(rgb)
    height, width = rgb.shape[:2]
    weights = np.asarray(luminance_weights, np.float64) * _checked_scale(scale)
    return luminance_energy(rgb, weights, row_solid_angles(height, width))


def checked_map(rgb: np.ndarray) -> None:
    """
    Refuse what is no latlong radiance map: not ``(H, W, 3)``, empty, or with
    a NaN, infinite or negative texel (the command line repairs those by
    ``--bad-texels`` when it reads a texture; the API refuses them).

    Examples
    --------
    >>> checked_map(np.full((2, 4, 3), np.nan))
    Traceback (most recent call last):
    ...
    usdlightcut.errors.BadInputError: the map has 8 NaN, infinite or negative texels; repair them first (radiance is finite and >= 0)
    """
    if np.ndim(rgb) != 3 or np.shape(rgb)[2] != 3 or not np.size(rgb):
        raise BadInputError(f"a latlong map is an (H, W, 3) array of H, W >= 1, got shape {np.shape(rgb)}")
    if not np.issubdtype(np.asarray(rgb).dtype, np.floating):
        raise BadInputError(f"a latlong map holds floats (linear radiance), got {np.asarray(rgb).dtype}")
    # Two passes, no temporaries: a NaN or −inf makes the minimum fail, +inf the maximum.
    if not (np.min(rgb) >= 0 and np.max(rgb) < np.inf):
        bad = int(np.count_nonzero(~(np.isfinite(rgb) & (rgb >= 0)).all(axis=-1)))
        raise BadInputError(f"the map has {bad} NaN, infinite or negative texels; repair them first "
                            "(radiance is finite and >= 0)")


def _fitted(rgb: np.ndarray, n: int) -> bool:
    """Whether a refitting method fits ``n`` lights to this map (:func:`usdlightcut.core.fit.refit_environment`)."""
    return rgb.shape[0] * rgb.shape[1] >= MIN_TEXELS_PER_LIGHT * n


def _targets_beside(rgb: np.ndarray, n: int, refit: bool, fit_targets: dict | None, scale, luminance_weights,
                    keep_glossy: tuple[float, ...] = ()):
    """
    The fit's targets (and the dome's glossy on its samples, for
    ``keep_glossy``) depend on the map alone: for a map the fit will fit,
    made in a :class:`~usdlightcut.core.background.Background` beside the
    table, the cut and the statistics, into ``fit_targets`` (a new dict if
    None). Returns that dict and the work to wait for (None: nothing made).
    """
    if not refit or not _fitted(rgb, n):
        return fit_targets, None
    fit_targets = {} if fit_targets is None else fit_targets
    return fit_targets, Background(prepare_fit_targets, rgb, n, fit_targets, scale=scale,
                                   luminance_weights=luminance_weights, keep_glossy=keep_glossy)


# One BLAS thread for the whole cut, the fit's targets made beside it included: a
# thread's own limit, set and restored around its products, would otherwise
# restore the default under the other thread's (OpenBLAS's count is global).
@threadpool_limits.wrap(limits=1, user_api="blas")
def cut_environment(
    rgb: np.ndarray,
    n: int,
    *,
    scale: np.ndarray | None = None,
    rotation: np.ndarray | None = None,
    method: str = DEFAULT_METHOD,
    angle: float | None = None,
    table: SummedAreaTable | None = None,
    luminance_weights: np.ndarray = BT709_LUMINANCE,
    regions: list[Region] | None = None,
    fit_targets: dict | None = None,
    soft: bool | None = None,
    keep_glossy: tuple[float, ...] = (),
) -> CutResult:
    """
    Cut a latlong environment into ``n`` regions and make their lights.

    Parameters
    ----------
    rgb, n
        ``(H, W, 3)`` linear texture (Rec.709 primaries); the number of regions.
    scale, rotation
        RGB factor from texture values to radiance; dome-to-world rotation of the lights' directions.
    method
        A name of :data:`usdlightcut.core.methods.METHODS`.
    angle
        Fixed ``inputs:angle`` (degrees) instead of the spread rule.
    table
        The map's :func:`energy_table` with the same ``scale``, if built.
    luminance_weights
        Of the texture's colour space (:mod:`usdlightcut.core.colour`).
    regions
        The method's regions for ``n`` if already cut (:func:`usdlightcut.core.sampling.refinable_sampler`).
    fit_targets
        What the cut (region statistics) and the fit (targets) keep across calls, keyed by map, scale, weights.
    soft
        The soft or hard rule (:mod:`usdlightcut.core.lights`); None: soft for ``n`` ≤ ``SOFT_SHADOW_MAX_N``
        (at every N when glossy is kept).
    keep_glossy
        GGX α at which a refitting method's lights reflect no worse than the plain cuts' (lights that carry
        specular light: :mod:`usdlightcut.core.glossy_keeping`).

    Examples
    --------
    >>> result = cut_environment(np.ones((32, 64, 3), np.float32), 8)
    >>> len(result.lights), round(result.energy_captured, 12)
    (8, 1.0)
    """
    _checked_count_and_angle(n, angle)
    scale, timings = _checked_scale(scale), {}
    spec = method_named(method)
    keep_glossy = tuple(keep_glossy) if spec.refit and _fitted(rgb, n) else ()
    kept_soft, soft = (True, n <= SOFT_SHADOW_MAX_N) if soft is None else (bool(soft), bool(soft))
    fit_targets, prepared = _targets_beside(rgb, n, spec.refit, fit_targets, scale, luminance_weights, keep_glossy)
    start = perf_counter()
    sat = energy_table(rgb, scale, luminance_weights) if table is None else table
    total_energy = sat.total  # a table made when first read is made here, in its own step's time
    timings["energy table"] = perf_counter() - start
    start = perf_counter()
    regions = sample_regions(sat, n, spec.sampler) if regions is None else regions
    timings["cut"] = perf_counter() - start
    start = perf_counter()
    lights = lights_from_regions(rgb, regions, scale=scale, luminance_weights=luminance_weights, angle=angle,
                                 memo=fit_targets, soft=soft)
    timings["region statistics"] = perf_counter() - start
    if spec.refit:
        start = perf_counter()
        if prepared is not None:
            prepared.result()
        lights, regions = _fitted_lights(rgb, n, sat, lights, regions, scale, luminance_weights, fit_targets,
                                         angle=angle, keep_glossy=keep_glossy, soft=soft, kept_soft=kept_soft)
        timings["irradiance fit"] = perf_counter() - start
    if rotation is not None:
        lights = [rotated(light, rotation) for light in lights]
    return CutResult(lights=lights, regions=regions, total_energy=total_energy, timings=timings,
                     luminance_weights=np.asarray(luminance_weights, np.float64))
