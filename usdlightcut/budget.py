"""
The error budget: what the lights must carry, and the smallest N that carries it
================================================================================

-   :func:`plan_effects`: from the effects a scene uses
    (:class:`usdlightcut.scene.SceneEffects`), the dome mode and the effects
    the lights must reproduce — the only ones simulated.
-   :func:`smallest_n`: the first N of :data:`AUTO_LADDER` whose rig meets
    the tolerance on those effects.
-   :func:`effect_errors`: one number per effect from an evaluator report.

**Who carries what.** Distant lights reproduce diffuse light and shadows
well and a rough specular lobe fairly; they cannot make a sharp reflection
of the environment. So (the dome mode, unless ``--dome-mode`` says
otherwise):

-   a near-mirror surface (roughness < ``scene.NEAR_MIRROR``) or a glossy one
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

**The search.** The error of a rig does not fall strictly with N, so a
bisection could pass over a good N; the ladder is walked upwards and the
first N that meets the tolerance is taken. Its N is therefore the smallest
of the ladder that meets the tolerance, and a looser tolerance can only
give a smaller or equal N (monotone). The caller refines one cut
(:func:`usdlightcut.sampling.refinable_sampler`), so each step splits a few
more regions instead of cutting from scratch, and the dome's truth is
computed once.

This module knows nothing of USD.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from time import perf_counter
from typing import Callable

__all__ = [
    "AUTO_LADDER",
    "DEFAULT_TOLERANCE",
    "HYBRID_ROUGHNESS",
    "Plan",
    "Step",
    "plan_effects",
    "effect_errors",
    "smallest_n",
    "parse_tolerance",
]

#: Default tolerance: relRMS of every simulated effect. About the smallest
#: luminance step one sees (a Weber fraction of 1–2 %).
DEFAULT_TOLERANCE = 0.02

#: Glossy surfaces smoother than this go to the dome (hybrid mode).
HYBRID_ROUGHNESS = 0.7

#: The N tried by ``-n auto``, in order: powers of two and the halves between.
AUTO_LADDER = (1, 2, 3, 4, 6, 8, 12, 16, 24, 32, 48, 64, 96, 128, 192, 256, 384, 512, 768, 1024,
               1536, 2048, 3072, 4096)

#: ``--max-n``: the default, and the most it may be (each N tried is fitted).
DEFAULT_MAX_N = 1024
MAX_AUTO_N = 4096

#: Roughness below which a specular lobe is a near-mirror (as in
#: :mod:`usdlightcut.scene`, restated here to stay free of USD).
NEAR_MIRROR = 0.1


def normalised_tolerance(value) -> float:
    """
    A tolerance as recorded and compared: a fraction in (0, 1) rounded to 9
    significant digits (so that ``1.1%`` and ``0.011`` are one tolerance);
    a string as :func:`parse_tolerance` reads it.

    Examples
    --------
    >>> normalised_tolerance("1.1%") == normalised_tolerance(0.011) == 0.011
    True
    """
    if isinstance(value, str):
        return parse_tolerance(value)
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not 0.0 < float(value) < 1.0:
        raise ValueError(f"the tolerance must be above 0 and below 100%, got {value!r}")
    return float(f"{float(value):.9g}")


def parse_tolerance(text: str) -> float:
    """
    ``"2%"`` or ``"0.02"`` as a fraction in (0, 1).

    Examples
    --------
    >>> parse_tolerance("2%"), parse_tolerance("0.005")
    (0.02, 0.005)
    >>> parse_tolerance("0")
    Traceback (most recent call last):
    ...
    ValueError: the tolerance must be above 0 and below 100%, got '0'
    """
    stripped = text.strip()
    try:
        value = float(stripped[:-1]) / 100.0 if stripped.endswith("%") else float(stripped)
    except ValueError:
        raise ValueError(f"the tolerance is a fraction like 0.02 or a percentage like 2%, got {text!r}") from None
    if not 0.0 < value < 1.0:  # NaN fails too
        raise ValueError(f"the tolerance must be above 0 and below 100%, got {text!r}")
    return float(f"{value:.9g}")


@dataclass(frozen=True)
class Plan:
    """What the rig does to the dome, and which effects its lights must reproduce."""

    dome_mode: str
    reason: str  #: why this dome mode
    effects: tuple[str, ...]  #: evaluator effects simulated: some of diffuse, glossy, shadow
    glossy_roughness: tuple[float, ...] = ()  #: the materials' roughness r of the glossy effect
    lights_carry: tuple[str, ...] = ()  #: what the lights carry, as words
    dome_carries: tuple[str, ...] = ()  #: what the dome keeps, as words
    warnings: tuple[str, ...] = ()

    @property
    def glossy_alpha(self) -> tuple[float, ...]:
        """GGX α = r² of the glossy roughnesses."""
        return tuple(round(r * r, 6) for r in self.glossy_roughness)

    def signature(self) -> str:
        """
        The plan in one line, recorded in a rig: a new scene that changes it
        makes an automatic rig stale.

        Examples
        --------
        >>> Plan("hybrid", "", ("diffuse", "shadow")).signature()
        'hybrid: diffuse, shadow'
        """
        names = [f"glossy {','.join(f'{r:g}' for r in self.glossy_roughness)}" if effect == "glossy" else effect
                 for effect in self.effects]
        return f"{self.dome_mode}: {', '.join(names) or 'nothing seen'}"


def plan_effects(scene, dome_mode: str | None = None, *, multipliers: bool = True) -> Plan:
    """
    The dome mode (``dome_mode`` if given) and the effects the lights carry
    for ``scene``: a :class:`usdlightcut.scene.SceneEffects`, or anything
    with its attributes (``surfaces``, ``diffuse``, ``glossy_roughness``,
    ``near_mirror``, ``shadows``, ``background``); None when the scene could
    not be read (then as a stage without geometry). ``multipliers``: the
    target renderer applies a dome's ``inputs:diffuse``/``inputs:specular``;
    if not (:mod:`usdlightcut.profiles`), the dome can only be deactivated.

    Examples
    --------
    >>> from types import SimpleNamespace as S
    >>> chrome = S(surfaces=[1], diffuse=False, glossy_roughness=(), near_mirror=True, shadows=False,
    ...            background=False)
    >>> plan = plan_effects(chrome)
    >>> plan.dome_mode, plan.effects
    ('hybrid', ())
    >>> plan_effects(None).effects
    ('diffuse', 'shadow')
    """
    warnings: list[str] = []
    if not multipliers:
        if dome_mode in ("replace", "hybrid"):
            warnings.append(f"--dome-mode {dome_mode}: this renderer ignores a dome's inputs:diffuse and "
                            "inputs:specular, so the dome keeps lighting beside the rig (deactivate turns it off)")
        elif dome_mode is None:
            plan = plan_effects(scene, "deactivate")
            return Plan("deactivate", "the renderer ignores a dome's inputs:diffuse and inputs:specular: only "
                        "deactivating it takes its light away (and its background; no hybrid mode there)",
                        plan.effects, plan.glossy_roughness, plan.lights_carry, plan.dome_carries,
                        plan.warnings)
    if scene is None or not scene.surfaces:
        what = "the scene could not be read" if scene is None else "no lit geometry (a lighting publish?)"
        mode = dome_mode or "replace"
        reason = (f"{what}: the rig is budgeted for any asset, diffuse and shadows"
                  if dome_mode is None else f"--dome-mode {dome_mode}")
        return Plan(mode, reason, ("diffuse", "shadow"), (),
                    ("diffuse", "shadows"), _dome_keeps(mode, background=False),
                    tuple(warnings) + _mode_warnings(mode, False))
    # The threshold on the materials' own roughness, not the rounded one of the report.
    looks = [look for look in scene.surfaces if getattr(look, "kind", None) == "glossy"]
    raw = [look.roughness for look in looks] if looks else list(scene.glossy_roughness)
    smooth_found = sorted({r for r in raw if r < HYBRID_ROUGHNESS})
    smooth = sorted({round(round(r / 0.05) * 0.05, 2) for r in smooth_found})
    rough = sorted({round(round(r / 0.05) * 0.05, 2) for r in raw if r >= HYBRID_ROUGHNESS})
    if dome_mode is None:
        if scene.near_mirror or smooth_found:
            mode = "hybrid"
            found = ([f"near-mirror (roughness < {NEAR_MIRROR:g})"] if scene.near_mirror else []) + (
                [f"glossy {','.join(f'{r:g}' for r in smooth)} (< {HYBRID_ROUGHNESS:g})"] if smooth_found else [])
            reason = (f"{', '.join(found)}: distant lights cannot make those reflections, so the dome keeps "
                      "the specular light")
        else:
            mode = "replace"
            reason = ("nothing smoother than roughness " f"{HYBRID_ROUGHNESS:g}: the lights carry all of it"
                      if scene.glossy_roughness else "no glossy surface: the lights carry all of it")
    else:
        mode, reason = dome_mode, f"--dome-mode {dome_mode}"
        if mode == "add":
            reason += ": the budget measures the lights alone; the dome's light is added to theirs"
    effects: list[str] = []
    carry: list[str] = []
    glossy: tuple[float, ...] = ()
    if scene.diffuse:
        effects.append("diffuse")
        carry.append("diffuse")
    if mode != "hybrid":
        # The lights light every specular lobe; the smooth ones too when asked for.
        glossy = tuple(sorted(set(rough) | ({r for r in smooth if r >= NEAR_MIRROR} if dome_mode else set())))
        if glossy:
            effects.append("glossy")
            carry.append("glossy " + ",".join(f"{r:g}" for r in glossy))
        if scene.near_mirror:
            warnings.append(f"near-mirror surfaces reflect {mode} mode's lights as points; not in the budget "
                            "(--dome-mode hybrid keeps their reflections)")
        elif smooth and dome_mode:
            warnings.append(f"glossy {','.join(f'{r:g}' for r in smooth)} below roughness {HYBRID_ROUGHNESS:g} "
                            "is budgeted on the lights; it may need many (hybrid mode gives it to the dome)")
    if scene.shadows:
        effects.append("shadow")
        carry.append("shadows")
    order = {"diffuse": 0, "glossy": 1, "shadow": 2}
    return Plan(mode, reason, tuple(sorted(effects, key=order.get)), glossy, tuple(carry),
                _dome_keeps(mode, background=scene.background),
                tuple(warnings) + _mode_warnings(mode, scene.background))


def _dome_keeps(mode: str, *, background: bool) -> tuple[str, ...]:
    kept = {"hybrid": ["specular"], "add": ["all its light (counted twice)"]}.get(mode, [])
    if background and mode != "deactivate":
        kept.append("background")
    return tuple(kept)


def _mode_warnings(mode: str, background: bool) -> tuple[str, ...]:
    warnings = []
    if mode == "deactivate" and background:
        warnings.append("a camera sees the dome, and --dome-mode deactivate hides it: no background")
    return tuple(warnings)


def effect_errors(report: dict, plan: Plan) -> dict[str, float]:
    """
    relRMS per simulated effect of an evaluator report
    (:meth:`usdlightcut.evaluate.DomeReference.evaluate`): ``diffuse``,
    ``glossy r=<roughness>`` for each roughness, ``shadow``.
    """
    errors = {}
    if "diffuse" in plan.effects:
        errors["diffuse"] = report["diffuse"]["relRMS"]
    if "glossy" in plan.effects:
        for roughness, alpha in zip(plan.glossy_roughness, plan.glossy_alpha):
            errors[f"glossy r={roughness:g}"] = report["glossy"][f"{alpha:g}"]["relRMS"]
    if "shadow" in plan.effects:
        errors["shadow"] = report["shadow"]["relRMS"]
    return errors


@dataclass
class Step:
    """
    One N tried: its errors per effect, the largest error plus the
    evaluator's own (``bound``, what the tolerance is compared with), and
    the seconds it took (cut, fit, evaluation).
    """

    n: int
    errors: dict[str, float]
    bound: float
    seconds: float
    result: object = field(default=None, repr=False)


def smallest_n(
    measure: Callable[[int], tuple[dict[str, float], object]],
    tolerance: float,
    ladder: tuple[int, ...] = AUTO_LADDER,
    *,
    margins: dict[str, float] | None = None,
    on_step: Callable[[Step], None] | None = None,
) -> tuple[Step, list[Step], bool]:
    """
    Walk ``ladder`` upwards; ``measure(n)`` gives the rig's errors per
    effect and the rig itself. Stops at the first N whose every error, plus
    the evaluator's own error on that effect (``margins``, by the effect's
    first word: ``diffuse``, ``glossy``, ``shadow``), is at most
    ``tolerance``: the rig meets it whatever the truth's aggregation left.

    Returns
    -------
    tuple
        ``(chosen, steps, met)``: the chosen step (when none meets the
        tolerance, ``met`` False, the one of the smallest bound), and every
        step tried.

    Examples
    --------
    >>> errors = {1: 0.3, 2: 0.08, 3: 0.09, 4: 0.01, 6: 0.004}
    >>> chosen, steps, met = smallest_n(lambda n: ({"diffuse": errors[n]}, None), 0.05, (1, 2, 3, 4, 6))
    >>> chosen.n, [step.n for step in steps], met
    (4, [1, 2, 3, 4], True)
    >>> smallest_n(lambda n: ({"diffuse": errors[n]}, None), 0.001, (1, 2, 3, 4, 6))[0].n
    6
    >>> smallest_n(lambda n: ({"diffuse": errors[n]}, None), 0.05, (1, 2, 3, 4, 6), margins={"diffuse": 0.045})[0].n
    6
    """
    margins = margins or {}
    steps: list[Step] = []
    for n in ladder:
        start = perf_counter()
        errors, result = measure(n)
        bound = max((error + margins.get(effect.split(" ")[0], 0.0) for effect, error in errors.items()), default=0.0)
        step = Step(n, errors, bound, perf_counter() - start, result)
        steps.append(step)
        if on_step:
            on_step(step)
        if step.bound <= tolerance:
            return step, steps, True
    best = min(steps, key=lambda step: (step.bound, step.n))
    return best, steps, False
