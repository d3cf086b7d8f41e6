"""
The irradiance fit that keeps glossy: the weakest term that does
================================================================

-   :func:`glossy_kept_lights`: the default method's lights when the rig's
    lights carry specular light (issue 19): fitted to the dome's irradiance,
    but never worse on glossy than the plain cuts' lights.
-   :func:`glossy_errors`: a rig's glossy relRMS against the dome on a sample.

Why. The fit moves light for diffuse irradiance, which does not see where
within a few degrees light comes from; a GGX lobe does. Left free, the fit
was worse on glossy than the median cut in 12 of 35 map × N cases, and the
variance cut (Viriyothai & Debevec 2009) is better than both. So the
default's glossy is held to a bar: the plain cuts' own (``debevec2005`` and
``variance2009``, as they ship), at GGX α of :data:`~usdlightcut.core.glossy_rows.GLOSSY_BAR_ALPHA`
or the scene's, on a sample of normal × view pairs of the fit's own
(:class:`~usdlightcut.core.glossy_rows.GlossySample`, never the evaluator's).
It is the discrepancy principle with the contract's own bar instead of a
noise level: the weakest term that meets it.

-   **N > 16:** the variance cut's regions, the soft rule's cones, and a
    Tikhonov prior toward each light's own cut light
    (:class:`~usdlightcut.core.fit_terms.Prior`) of strength λ: λ = 0 (the
    plain fit) if its lights meet 0.95 × the bar at every α; else λ from
    0.01 by ×10 until met, then three bisections in log λ, the smallest met;
    none up to 100: the cut's lights.
-   **N ≤ 16:** the prior cannot (no λ met the courtyard at N = 16); the
    fit's objective gets glossy rows against the dome
    (:class:`~usdlightcut.core.fit_terms.GlossyRows`) of strength κ, the
    first of :data:`KAPPAS` (by bisection, the choice flipping once) whose
    lights meet the bar on a *separate* check sample (the rows' own would be
    fitted, not measured); on both cuts' regions, the one that meets it with
    the smaller diffuse residual at the fit normals; none meets it on either:
    the plain cut that does (the better at every α), if one does.

Measured (``benchmarks/glossy_fit.py``; the prototype's 25 map × N cases and
12 held-out ones in ``benchmarks/results/glossy_fit_experiments.md``): see
docs/accuracy.md.

This module knows nothing of USD.
"""

from __future__ import annotations

import math

import numpy as np

from usdlightcut.core.fit import refit_lights
from usdlightcut.core.fit_targets import CHECK_SAMPLE_NORMALS, dome_glossy_sample, fit_target_size
from usdlightcut.core.fit_terms import GlossyGoal
from usdlightcut.core.glossy_rows import GlossySample, lights_glossy
from usdlightcut.core.irradiance import DomeTargets, cap_irradiance
from usdlightcut.core.lights import SOFT_SHADOW_MAX_N, lights_from_regions
from usdlightcut.core.rig import DistantLight, Region
from usdlightcut.core.sampling import sample_regions

__all__ = ["glossy_kept_lights", "glossy_errors", "KAPPAS", "PRIOR_MARGIN"]

#: The glossy rows' strengths tried at N ≤ 16, in order (decades and their halves).
KAPPAS = (0.0, 0.001, 0.003, 0.01, 0.03, 0.1, 0.3)

#: N > 16: the plain fit must meet (1 − this) × the bar (the prior's λ is chosen on the fit's own sample;
#: a 384-normal sample had put one case of 25 at +1 SE without it).
PRIOR_MARGIN = 0.05

#: The prior's strengths: the first tried, the factor between brackets, the last.
_FIRST_PRIOR, _PRIOR_FACTOR, _LAST_PRIOR, _BISECTIONS = 0.01, 10.0, 100.0, 3


def glossy_errors(lights: list[DistantLight], sample: GlossySample, dome: np.ndarray,
                  luminance_weights) -> np.ndarray:
    """relRMS of the lights' glossy (luminance) against ``dome``'s on ``sample``, per roughness."""
    if not lights:
        return np.ones(len(sample.alphas))
    directions = np.array([light.direction for light in lights], np.float64)
    half_angles = np.radians([light.angle for light in lights]) / 2.0
    eperp = np.array([light.illuminance for light in lights], np.float64) @ luminance_weights
    values = lights_glossy(directions, half_angles, eperp, sample)
    pairs = len(sample.normals)
    errors = []
    for index in range(len(sample.alphas)):
        part = slice(index * pairs, (index + 1) * pairs)
        norm = float(np.linalg.norm(dome[part]))
        errors.append(float(np.linalg.norm(values[part] - dome[part])) / norm if norm > 0 else 0.0)
    return np.array(errors)


def _diffuse_residual(lights: list[DistantLight], target, luminance_weights) -> float:
    """The lights' relative luminance irradiance residual at the fit normals."""
    directions = np.array([light.direction for light in lights], np.float64)
    half_angles = np.radians([light.angle for light in lights]) / 2.0
    model = cap_irradiance(target.normals @ directions.T, half_angles) @ (
        np.array([light.illuminance for light in lights], np.float64) @ luminance_weights)
    wanted = target.irradiance @ luminance_weights
    return float(np.linalg.norm(model - wanted) / np.linalg.norm(wanted))


def glossy_kept_lights(rgb, n: int, *, table, scale, luminance_weights, alphas, memo: dict, angle=None,
                       median=None, soft: bool = True) -> tuple[list[DistantLight], list[Region], str]:
    """
    The fitted lights of ``n`` regions whose glossy (GGX ``alphas``) is no
    worse than the plain cuts' (see the module's rules), their regions, and
    how they were found, in words. ``memo``: the fit's targets and the
    dome's glossy, kept across N; ``median``: the median cut's regions, their
    lights and whether those are of the soft rule, if already made.
    """
    luminance_weights = np.asarray(luminance_weights, np.float64)
    shipped = n <= SOFT_SHADOW_MAX_N  # the peers' rule as they ship
    made = {} if median is None else {("debevec2005", bool(median[2])): tuple(median[:2])}

    def cut(sampler: str, rule_soft: bool):
        if (sampler, rule_soft) not in made:
            regions = made[(sampler, not rule_soft)][0] if (sampler, not rule_soft) in made else (
                sample_regions(table, n, sampler))
            made[sampler, rule_soft] = (regions, lights_from_regions(
                rgb, regions, scale=scale, luminance_weights=luminance_weights, angle=angle, memo=memo,
                soft=rule_soft))
        return made[sampler, rule_soft]

    peers = [cut("variance2009", shipped)[1], cut("debevec2005", shipped)[1]]
    target = DomeTargets.shared(memo, rgb, scale, luminance_weights).target(*fit_target_size(n))
    if n <= SOFT_SHADOW_MAX_N:
        return _rows_rule(cut, peers, target, rgb, scale, luminance_weights, alphas, memo, soft)
    regions, start = cut("variance2009", soft)
    lights, how = _prior_rule(start, peers, target, rgb, scale, luminance_weights, alphas, memo, soft)
    return lights, regions, how


def _meets(errors: np.ndarray, bar: np.ndarray) -> bool:
    return bool(np.all(errors <= bar))


def _prior_rule(start, peers, target, rgb, scale, weights, alphas, memo, soft):
    """N > 16: the prior's weakest strength whose lights meet (1 − margin) × the bar on the fit's sample."""
    sample, dome, _ = dome_glossy_sample(memo, rgb, scale, weights, alphas)
    bar = np.min([glossy_errors(peer, sample, dome, weights) for peer in peers], axis=0) * (1.0 - PRIOR_MARGIN)
    tried = {}

    def met(strength: float) -> bool:
        lights = refit_lights(start, target, soft=soft, prior=strength)
        tried[strength] = (lights, _meets(glossy_errors(lights, sample, dome, weights), bar))
        return tried[strength][1]

    if met(0.0):
        return tried[0.0][0], "the plain fit on the variance cut's regions meets the glossy bar"
    low, strength = 0.0, _FIRST_PRIOR
    while not met(strength):
        low, strength = strength, strength * _PRIOR_FACTOR
        if strength > _LAST_PRIOR:
            return start, "no prior up to 100 meets the glossy bar: the variance cut's lights"
    high = strength
    for _ in range(_BISECTIONS):
        middle = math.sqrt(max(low, high / (_PRIOR_FACTOR * _PRIOR_FACTOR)) * high)
        if met(middle):
            high = middle
        else:
            low = middle
    return tried[high][0], f"a prior toward the variance cut's lights, λ = {high:.3g} ({len(tried)} fits)"


def _rows_rule(cut, peers, target, rgb, scale, weights, alphas, memo, soft):
    """N ≤ 16: glossy rows of the weakest κ meeting the bar on the check sample, on both cuts' regions."""
    sample, dome, dome_rgb = dome_glossy_sample(memo, rgb, scale, weights, alphas)
    check, check_dome, _ = dome_glossy_sample(memo, rgb, scale, weights, alphas, CHECK_SAMPLE_NORMALS)
    bar = np.min([glossy_errors(peer, check, check_dome, weights) for peer in peers], axis=0)
    best = None
    for sampler in ("variance2009", "debevec2005"):
        regions, start = cut(sampler, soft)
        tried = {}

        def met(index: int) -> bool:
            goal = GlossyGoal(sample, dome, dome_rgb, KAPPAS[index]) if KAPPAS[index] > 0 else None
            lights = refit_lights(start, target, soft=soft, glossy=goal)
            tried[index] = (lights, _meets(glossy_errors(lights, check, check_dome, weights), bar))
            return tried[index][1]

        if met(0):
            chosen = 0
        elif best is not None and not best[0] and best[1] <= _diffuse_residual(tried[0][0], target, weights):
            # Rows only add to a fit's residual: these regions' rig would not beat the one found.
            break
        else:
            chosen = _first_met(met, tried, 1, len(KAPPAS) - 1)
        lights, ok = tried[chosen]
        candidate = (not ok, _diffuse_residual(lights, target, weights), sampler, KAPPAS[chosen], lights, regions)
        if best is None or candidate[:2] < best[:2]:
            best = candidate
    failed, _, sampler, kappa, lights, regions = best
    cut_name = "variance cut's" if sampler == "variance2009" else "median cut's"
    if failed:
        # No κ met: a plain cut best at every α meets the bar by its definition (at N ≤ 16 it ships soft too).
        for name, plain in (("variance cut's", "variance2009"), ("median cut's", "debevec2005")):
            plain_regions, plain_lights = cut(plain, soft)
            if _meets(glossy_errors(plain_lights, check, check_dome, weights), bar):
                return plain_lights, plain_regions, f"no κ meets the glossy bar: the {name} lights"
    how = f"glossy rows κ = {kappa:g} on the {cut_name} regions"
    return lights, regions, how + (" (no κ meets the glossy bar: the closest)" if failed else " meet the glossy bar")


def _first_met(met, tried: dict, low: int, high: int) -> int:
    """The first index in ``low … high`` that ``met`` (each call kept in ``tried``), by bisection; ``high`` if none."""
    while low < high:
        middle = (low + high) // 2
        if met(middle):
            high = middle
        else:
            low = middle + 1
    if high not in tried:
        met(high)
    return high
