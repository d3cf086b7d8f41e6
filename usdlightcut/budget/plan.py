"""
Who carries what: the dome mode and the effects the lights must reproduce
=========================================================================

:func:`plan_effects` reads the effects a scene uses
(:class:`usdlightcut.usd.scene.SceneEffects`) and decides the dome mode and
the effects the lights must reproduce — the only ones simulated. See
:mod:`usdlightcut.budget` for the rules.

This module knows nothing of USD.
"""

from __future__ import annotations

from dataclasses import dataclass

from usdlightcut.core.effects import EFFECTS, NEAR_MIRROR, rounded_roughness
from usdlightcut.core.glossy_rows import GLOSSY_BAR_ALPHA

__all__ = ["HYBRID_ROUGHNESS", "Plan", "plan_effects"]

#: Glossy surfaces smoother than this go to the dome (hybrid mode).
HYBRID_ROUGHNESS = 0.7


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
    any_asset: bool = False  #: no lit geometry was seen: the rig is for any asset

    def kept_glossy(self, asked: bool = False) -> tuple[float, ...]:
        """
        GGX α at which the fitted lights must reflect no worse than the
        plain cuts' (:mod:`usdlightcut.core.glossy_keeping`): the scene's
        glossy lobes where the lights carry them; when ``asked``
        (``--keep-glossy``) for a rig without them, those of
        :data:`~usdlightcut.core.glossy_rows.GLOSSY_BAR_ALPHA`; none where
        the dome keeps the specular light.

        Examples
        --------
        >>> Plan("replace", "", ("diffuse", "glossy"), (0.8,)).kept_glossy()
        (0.64,)
        >>> Plan("replace", "", ("diffuse", "shadow"), any_asset=True).kept_glossy()
        ()
        >>> Plan("replace", "", ("diffuse", "shadow"), any_asset=True).kept_glossy(asked=True)
        (0.2, 0.5)
        >>> Plan("hybrid", "", ("diffuse",)).kept_glossy(asked=True)
        ()
        """
        if self.dome_mode in ("hybrid", "residual"):
            return ()
        if "glossy" in self.effects:
            return self.glossy_alpha
        return GLOSSY_BAR_ALPHA if asked else ()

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
    for ``scene``: a :class:`usdlightcut.usd.scene.SceneEffects`, or anything
    with its attributes (``surfaces``, ``diffuse``, ``glossy_roughness``,
    ``near_mirror``, ``shadows``, ``background``); None when the scene could
    not be read (then as a stage without geometry). ``multipliers``: the
    target renderer applies a dome's ``inputs:diffuse``/``inputs:specular``;
    if not (:mod:`usdlightcut.core.profiles`), the dome can only be deactivated.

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
                        plan.warnings, plan.any_asset)
    if scene is None or not scene.surfaces:
        what = "the scene could not be read" if scene is None else "no lit geometry (a lighting publish?)"
        mode = dome_mode or "replace"
        reason = (f"{what}: the rig is budgeted for any asset, diffuse and shadows"
                  if dome_mode is None else f"--dome-mode {dome_mode}")
        return Plan(mode, reason, ("diffuse", "shadow"), (),
                    ("diffuse", "shadows"), _dome_keeps(mode, background=False),
                    tuple(warnings) + _mode_warnings(mode, False), any_asset=True)
    # The threshold on the materials' own roughness, not the rounded one of the report.
    looks = [look for look in scene.surfaces if getattr(look, "kind", None) == "glossy"]
    raw = [look.roughness for look in looks] if looks else list(scene.glossy_roughness)
    smooth_found = sorted({r for r in raw if r < HYBRID_ROUGHNESS})
    smooth = sorted({rounded_roughness(r) for r in smooth_found})
    rough = sorted({rounded_roughness(r) for r in raw if r >= HYBRID_ROUGHNESS})
    if dome_mode is None:
        mode, reason = _automatic_mode(scene, smooth_found, smooth)
    else:
        mode, reason = dome_mode, f"--dome-mode {dome_mode}"
        if mode == "add":
            reason += ": the budget measures the lights alone; the dome's light is added to theirs"
    effects, carry, glossy = _lights_carry(scene, mode, dome_mode, rough, smooth, warnings)
    return Plan(mode, reason, effects, glossy, carry, _dome_keeps(mode, background=scene.background),
                tuple(warnings) + _mode_warnings(mode, scene.background))


def _automatic_mode(scene, smooth_found: list[float], smooth: list[float]) -> tuple[str, str]:
    """Hybrid where the scene has reflections distant lights cannot make, else replace; and why."""
    if scene.near_mirror or smooth_found:
        found = ([f"near-mirror (roughness < {NEAR_MIRROR:g})"] if scene.near_mirror else []) + (
            [f"glossy {','.join(f'{r:g}' for r in smooth)} (< {HYBRID_ROUGHNESS:g})"] if smooth_found else [])
        return "hybrid", (f"{', '.join(found)}: distant lights cannot make those reflections, so the dome keeps "
                          "the specular light")
    return "replace", ("nothing smoother than roughness " f"{HYBRID_ROUGHNESS:g}: the lights carry all of it"
                       if scene.glossy_roughness else "no glossy surface: the lights carry all of it")


def _lights_carry(scene, mode: str, dome_mode: str | None, rough: list[float], smooth: list[float],
                  warnings: list[str]) -> tuple[tuple[str, ...], tuple[str, ...], tuple[float, ...]]:
    """The effects simulated, what the lights carry in words, and the glossy roughnesses (warnings appended)."""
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
    return tuple(sorted(effects, key=EFFECTS.index)), tuple(carry), glossy


def _dome_keeps(mode: str, *, background: bool) -> tuple[str, ...]:
    kept = {"hybrid": ["specular"], "add": ["all its light (counted twice)"],
            "residual": ["all but the key lights' sources (diffuse, specular, their shadows)"]}.get(mode, [])
    if background and mode != "deactivate":
        kept.append("background")
    return tuple(kept)


def _mode_warnings(mode: str, background: bool) -> tuple[str, ...]:
    warnings = []
    if mode == "deactivate" and background:
        warnings.append("a camera sees the dome, and --dome-mode deactivate hides it: no background")
    return tuple(warnings)
