"""
The error budget: what the lights must carry, and the smallest N that carries it
================================================================================

-   :func:`plan_effects`: from the effects a scene uses
    (:class:`usdlightcut.usd.scene.SceneEffects`), the dome mode and the effects
    the lights must reproduce — the only ones simulated.
-   :func:`smallest_n`: the first N of :data:`AUTO_LADDER` whose rig meets
    the tolerance on those effects.
-   :func:`effect_errors`: one number per effect from an evaluator report.

**Who carries what.** Distant lights reproduce diffuse light and shadows
well and a rough specular lobe fairly; they cannot make a sharp reflection
of the environment. So (the dome mode, unless ``--dome-mode`` says
otherwise):

-   a near-mirror surface (roughness < ``usdlightcut.core.effects.NEAR_MIRROR``) or a glossy one
    rougher than that but below :data:`HYBRID_ROUGHNESS` → **hybrid**: the
    dome keeps all specular light, the lights take diffuse and shadows;
-   otherwise → **replace**: the lights carry everything, glossy included,
    simulated at the scene's roughnesses.

A camera that sees the dome (the ``background`` effect) changes nothing:
replace and hybrid leave the dome visible to cameras, only ``deactivate``
hides it (a warning then). A stage without lit geometry (a lighting
publish) is budgeted for any asset: diffuse and shadows.

**Roughness.** UsdPreviewSurface and MaterialX take a perceptual roughness
r; their GGX lobe has α = r², which the glossy effect is evaluated at.
:data:`HYBRID_ROUGHNESS` = 0.7 (α = 0.49) is measured: at α ≤ 0.36 the
glossy relRMS of a 256-light fitted rig is still 1.5–3.8 % on the sample
HDRIs (at α = 0.25: 2–6 %), against 0.03–0.08 % for diffuse; see the
README's table.

**The search.** The error of a rig falls with N about as a power law,
but not strictly, so a bisection could pass over a good N. The search
(:func:`usdlightcut.budget.ladder.bracketed_n`) tries N = 4 and 6, then
jumps to where a power law fitted to the N tried meets the tolerance (the
slope held so that it undershoots), and walks down the rungs it skipped:
the chosen N meets the tolerance and the rung below it, tried, does not; on
the samples it is the N of a walk from N = 1 (:func:`smallest_n`), with
about half the fits. A looser tolerance has given a smaller or equal N on
every sample (tested: measured, not proven, once the search jumps). The caller refines one cut
(:func:`usdlightcut.core.sampling.refinable_sampler`), so each step splits a few
more regions instead of cutting from scratch, and the dome's truth is
computed once.

This module knows nothing of USD.
"""

from usdlightcut.lazy import lazy_attributes

#: Each public name and its module here: imported when first asked for, so that
#: what needs only the tolerance's parser (the command line) imports no search.
__getattr__, __dir__ = lazy_attributes(__name__, {
    "HYBRID_ROUGHNESS": ".plan", "Plan": ".plan", "plan_effects": ".plan",
    "AUTO_LADDER": ".search", "DEFAULT_MAX_N": ".search", "MAX_AUTO_N": ".search", "Step": ".search",
    "choose_n": ".search", "effect_errors": ".search", "smallest_n": ".search",
    "DEFAULT_TOLERANCE": ".tolerance", "normalised_tolerance": ".tolerance", "parse_tolerance": ".tolerance",
})

__all__ = [
    "AUTO_LADDER",
    "DEFAULT_MAX_N",
    "DEFAULT_TOLERANCE",
    "HYBRID_ROUGHNESS",
    "MAX_AUTO_N",
    "Plan",
    "Step",
    "choose_n",
    "effect_errors",
    "normalised_tolerance",
    "parse_tolerance",
    "plan_effects",
    "smallest_n",
]
