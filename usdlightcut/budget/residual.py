"""
Key lights and a residual dome in the budget: their error, and when they are chosen
===================================================================================

-   :func:`residual_errors`: the error of keys + residual dome per simulated
    effect, against the same certified truth as a replace rig's.
-   :func:`residual_choice`: with ``-n auto`` and no ``--dome-mode``,
    whether the rig is keys + residual rather than replace (or hybrid), and
    why, from what the renderer profile says
    (:mod:`usdlightcut.core.profiles`).

**The error.** A renderer lighting with keys + residual adds the keys' light
to the residual dome's, and the residual dome is the dome less the sources'
excess E (``rgb − residual``). So the approximation is ``keys − excess +
dome``: the truth's own dome (share 1 of diffuse and specular, shadows
included) plus the keys, minus the excess as lights. The excess is lit as
:data:`EXCESS_REGIONS_PER_KEY` median-cut regions per key (exact energy;
a compact source in many small cones), so what is measured is the keys'
cone standing in for each source's true shape and size.

A renderer whose dome casts no shadow (``dome_lighting = "filtered"``,
Storm) lights the shadow case with the residual unoccluded: measured so.

**The choice** (in this order):

1.  No compact bright source: keys + residual has nothing to take out.
2.  The renderer path-traces the dome (``dome_lighting = "sampled"``) and
    the keys carry at least :data:`SAMPLED_KEY_SHARE` of the dome's light:
    a few lights cost less than many (issue 14 measured 64 lights 1.5–3×
    slower and 1.0–2.2× noisier than the dome in Cycles), and with most of
    the light in keys, the renderer spends its samples on the rest instead
    of finding the sources in a few texels. Measured in Mitsuba
    (``render-check --cost``, 128², 60 spp): keys carrying 94 % (sun_sky)
    render with 0.69× the dome's noise and 0.57× its error at equal time;
    keys carrying 2.3 % (sunset) and 14 % (courtyard) with 1.05× and 1.2×:
    no gain, so below the share the replace rig's search decides.
3.  The renderer caps its lights (``max_lights``, ``storm``: 16) and no
    replace rig within the cap meets the tolerance: keys + residual, if the
    keys and the dome fit under the cap and its largest error is smaller
    than the replace rig's (a dome that casts no shadow loses the contact
    shadows of all the light it keeps: measured on the samples, 70–87 % on
    the shadow case against 6–8 % for 16 lights, so Storm mostly keeps the
    replace rig there).
4.  Otherwise the replace (or hybrid) rig the search found.

This module knows nothing of USD.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from usdlightcut.budget.plan import Plan
from usdlightcut.budget.search import effect_errors, effect_sampling_errors
from usdlightcut.core.cut import cut_environment
from usdlightcut.core.profiles import Profile

__all__ = ["SAMPLED_KEY_SHARE", "EXCESS_REGIONS_PER_KEY", "difference_lights", "excess_lights", "residual_errors", "residual_wanted", "residual_choice"]

#: The share of the dome's light (luminance energy) the keys must carry for
#: a renderer that path-traces the dome to get keys + residual: most of it.
SAMPLED_KEY_SHARE = 0.5

#: Median-cut regions of the sources' excess per key, for the truth side of
#: :func:`residual_errors`: at 64, a 20° source is cut into cones of ~2.5°.
EXCESS_REGIONS_PER_KEY = 64


def difference_lights(rgb: np.ndarray, kept: np.ndarray, regions: int, *, scale, rotation,
                      luminance_weights) -> list:
    """
    What a dome showing ``kept`` lacks of one showing ``rgb`` (the same
    latlong grid and ``scale``), as lights to add to the second: ``rgb −
    kept`` cut into ``regions`` median-cut regions where it is positive
    (lights of negative E⊥) and where it is negative (positive E⊥), each
    with its exact energy, in the world frame.
    """
    difference = np.asarray(rgb, np.float32) - np.asarray(kept, np.float32)
    lights = []
    for part, sign in ((np.maximum(difference, 0.0), -1.0), (np.maximum(-difference, 0.0), 1.0)):
        if regions >= 1 and np.any(part > 0):
            # The hard rule at any count: E⊥ = each region's energy, as these lights stand for it.
            cut = cut_environment(part, regions, scale=scale, rotation=rotation, method="debevec2005",
                                  luminance_weights=luminance_weights, soft=False)
            lights += [replace(light, illuminance=sign * light.illuminance) for light in cut.lights]
    return lights


def excess_lights(rgb: np.ndarray, residual: np.ndarray, keys: int, *, scale, rotation, luminance_weights) -> list:
    """The sources' excess ``rgb − residual`` as lights of negative E⊥ (exact energy), in the world frame."""
    return difference_lights(rgb, residual, EXCESS_REGIONS_PER_KEY * keys, scale=scale, rotation=rotation,
                             luminance_weights=luminance_weights)


def residual_errors(reference, keys: list, excess: list, plan: Plan, *,
                    dome_shadows: bool = True) -> tuple[dict[str, float], dict[str, float]]:
    """
    relRMS per simulated effect of keys + residual dome, against ``reference``
    (:class:`usdlightcut.evaluation.DomeReference` of the whole dome), and
    the sampling errors of those the evaluator estimates
    (:func:`usdlightcut.budget.search.effect_sampling_errors`);
    ``excess``: :func:`excess_lights`; ``dome_shadows``: whether the
    renderer occludes the dome's light (a prefiltered dome does not: then
    the residual lights the shadow case unoccluded). No truth (nothing the
    lights carry is seen): no error.
    """
    if reference is None:
        return {}, {}
    report = reference.evaluate(list(keys) + list(excess), dome_diffuse=1.0, dome_specular=1.0,
                                dome_shadows=dome_shadows, dome_lights=len(excess))
    return effect_errors(report, plan), effect_sampling_errors(report, plan)


def residual_wanted(profile: Profile, keys: int, replace_budget: dict | None, share: float = 1.0) -> bool:
    """Whether keys + residual is worth measuring for ``profile`` (rules 1–3 before the errors are known)."""
    if keys < 1:
        return False
    if profile.dome_lighting == "sampled" and share >= SAMPLED_KEY_SHARE:
        return True
    cap = profile.max_lights
    return cap is not None and keys + 1 <= cap and replace_budget is not None and not replace_budget["met"]


def residual_choice(profile: Profile, keys: int, share: float, replace_budget: dict | None,
                    residual_worst: float | None = None) -> tuple[bool, str]:
    """
    Whether ``-n auto`` gives keys + residual dome (``keys`` found, carrying
    ``share`` of the dome's luminance energy; ``residual_worst``: its largest
    error bound, when measured) rather than the replace rig of
    ``replace_budget`` (the search's report; None when it was not run), and
    why, in words.

    Examples
    --------
    >>> from usdlightcut.core.profiles import PROFILES
    >>> residual_choice(PROFILES["blender"], 1, 0.9, None)[0], residual_choice(PROFILES["blender"], 1, 0.1, None)[0]
    (True, False)
    >>> residual_choice(PROFILES["usd"], 1, 0.4, {"met": True, "n": 48, "tolerance": 0.02, "bound": 0.01})[0]
    False
    >>> storm = PROFILES["storm"]
    >>> residual_choice(storm, 2, 0.4, {"met": False, "n": 16, "tolerance": 0.02, "bound": 0.06}, 0.01)
    (True, 'no rig of at most 16 lights meets 2% (16 lights: 6%): 2 key lights (40% of the light) and the residual dome, 3 lights: 1%')
    >>> residual_choice(storm, 2, 0.4, {"met": False, "n": 16, "tolerance": 0.02, "bound": 0.06}, 0.7)[0]
    False
    """
    if keys < 1:
        return False, "no compact bright source to give to key lights"
    carried = f"{keys} key light{'s' if keys > 1 else ''} ({100 * share:.3g}% of the light)"
    if profile.dome_lighting == "sampled" and share >= SAMPLED_KEY_SHARE:
        return True, (f"{profile.name} path-traces the dome: {carried} and the smooth residual dome render "
                      "cleaner at equal time than many lights")
    cap = profile.max_lights
    if not residual_wanted(profile, keys, replace_budget, share):
        if profile.dome_lighting == "sampled" and cap is None:
            return False, (f"{carried}: less than {100 * SAMPLED_KEY_SHARE:g}% of the light, too little for keys "
                           "+ residual to render cleaner than the dome")
        if cap is not None and keys + 1 > cap:
            return False, f"{carried} and the dome would be more than the {cap} lights the renderer shades"
        return False, ("a replace rig meets the tolerance" if replace_budget and replace_budget["met"]
                       else "the renderer is not known to sample a dome well")
    missed = (f"no rig of at most {cap} lights meets {100 * replace_budget['tolerance']:g}% "
              f"({replace_budget['n']} lights: {100 * replace_budget['bound']:.3g}%)")
    if residual_worst is None or residual_worst >= replace_budget["bound"]:
        worst = "" if residual_worst is None else f" ({100 * residual_worst:.3g}%)"
        return False, f"{missed}, and {carried} with the residual dome do worse{worst}"
    return True, f"{missed}: {carried} and the residual dome, {keys + 1} lights: {100 * residual_worst:.3g}%"
