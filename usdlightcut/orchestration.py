"""
The conversion, end to end: stage → dome → texture → regions → lights → layer
=============================================================================

:func:`convert` is the one call behind the command line, the publishing hook
and the tests. It only orchestrates: the stage is read by
:mod:`usdlightcut.usd`, the texture by :mod:`usdlightcut.environment`, the
cut by :mod:`usdlightcut.core.cut`, N is chosen by :mod:`usdlightcut.budget`
and the files are written by :mod:`usdlightcut.outputs`.
"""

from __future__ import annotations

from dataclasses import dataclass
from time import perf_counter

from pxr import Tf
from threadpoolctl import threadpool_limits

from usdlightcut.budget import Plan, choose_n, plan_effects
from usdlightcut.core.animation import emission_animation
from usdlightcut.cache import ArrayCache, open_cache
from usdlightcut.cut_cache import DeferredTable, cached_cuts
from usdlightcut.core.cut import CutResult, cut_environment, energy_table, in_texture_texels
from usdlightcut.core.geometry import world_up
from usdlightcut.core.methods import method_named
from usdlightcut.conversion import Conversion
from usdlightcut.core.sampling import SummedAreaTable
from usdlightcut.environment import Environment, bad_texel_warning, load_environment
from usdlightcut.errors import BadInputError
from usdlightcut.options import ConvertOptions
from usdlightcut.outputs import RigRecord, check_outputs, checked_light_range, write_outputs
from usdlightcut.progress import Progress
from usdlightcut.residual_rig import consider_residual, considered, residual_rig
from usdlightcut.version import code_digest
from usdlightcut.usd.layer import rig_scope_path, source_stage_metadata
from usdlightcut.usd.scene import SceneEffects, analyse_scene
from usdlightcut.usd.dome import DomeSource, dome_inputs_hash, read_dome
from usdlightcut.usd.stage import local_active_opinion, local_opinions, open_stage
from usdlightcut.writers.preview import require_pillow

__all__ = ["convert", "Conversion"]

#: The dome inputs each dome mode overrides in the rig layer.
OVERRIDDEN = {"replace": ("inputs:diffuse", "inputs:specular"), "hybrid": ("inputs:diffuse",)}


@dataclass
class _Scene:
    """The stage as read for a conversion."""

    stage: object
    dome: DomeSource
    scene: SceneEffects | None
    plan: Plan
    warnings: list[str]


def _read_scene(stage_path: str, options: ConvertOptions, progress: Progress) -> _Scene:
    """Open the stage, read its dome, and plan what the lights carry from what the scene uses."""
    warnings: list[str] = []
    with progress.step("reading stage"):
        stage = open_stage(stage_path, warnings)
        dome = read_dome(stage, options.dome, options.time)
    scope = rig_scope_path(dome.path)
    if stage.GetPrimAtPath(scope):
        # Its lights would mix with the new ones wherever names differ.
        raise BadInputError(
            f"the stage already has {scope} (an earlier rig composed in?); convert the stage without it"
        )
    try:  # an odd material must not cost the conversion
        scene = analyse_scene(stage, dome.path)
    except (Tf.ErrorException, ValueError, TypeError) as error:
        scene = None
        warnings.append(f"scene analysis skipped: {' '.join(str(error).split())}")
    plan = plan_effects(scene, options.dome_mode, multipliers=options.renderer().dome_multipliers)
    warnings.extend(plan.warnings)
    if plan.dome_mode == "add":
        warnings.append(f"{dome.path} keeps lighting (--dome-mode add): its light is counted twice")
    if options.variants and plan.dome_mode != "add":
        opinions = local_opinions(stage, dome.path, OVERRIDDEN.get(plan.dome_mode, ()))
        if plan.dome_mode == "deactivate":
            opinions += local_active_opinion(stage, dome.path)
        if opinions:
            raise BadInputError(
                f"{dome.path} has {', '.join(opinions)} authored on the stage itself, which beats any "
                "variant: --variants could not switch the dome off; remove them or convert without --variants"
            )
    return _Scene(stage, dome, scene, plan, warnings)


def _cache_key(dome: DomeSource, environment: Environment, options: ConvertOptions) -> dict:
    """
    What a dome cache entry of this conversion is keyed by: the texture's
    bytes, every dome input, how the texture was read and repaired, the
    options that shape the cut and the fit, and the code itself.
    """
    return {"texture": environment.digest, "dome": dome_inputs_hash(dome), "badTexels": options.bad_texels,
            "layer": options.layer, "colorspace": options.colorspace, "method": options.method,
            "angle": options.angle, "profile": options.profile, "code": code_digest()}


def _environment(dome: DomeSource, options: ConvertOptions, warnings: list[str], timings: dict,
                 progress: Progress, cache: ArrayCache) -> tuple[Environment, SummedAreaTable]:
    """
    The dome's texture as latlong and its energy table, made when first read
    (a dark dome refused then): a run whose cuts all come from the dome cache
    (:mod:`usdlightcut.cut_cache`) hashes the texture's bytes and no more.
    """
    environment = load_environment(dome, bad_texels=options.bad_texels, colorspace=options.colorspace,
                                   layer=options.layer, progress=progress, cache=cache)
    timings.update(environment.timings)
    warnings.extend(bad_texel_warning(environment.texture.bad_texels, options.bad_texels))

    # The table's making checks the map (energy_table); a cut read from the cache was made from this
    # very map (its key holds the texture's bytes and the repair rule), checked then: no second pass.
    def made() -> SummedAreaTable:
        cut_map = environment.cut_map  # reduced when first needed: timed as its own step
        start = perf_counter()
        table = energy_table(cut_map, dome.radiance_scale, environment.color_space[1])
        timings["energy table"] = timings.get("energy table", 0.0) + perf_counter() - start
        return table

    def emits(table: SummedAreaTable) -> None:
        if not table.total > 0:
            raise BadInputError(
                f"{dome.path} emits no light: its texture is black (or all bad texels) "
                "or its intensity·2^exposure·color is 0"
            )

    # Made when a cut (or a preview) first needs it: not at all when every cut comes from the dome cache.
    return environment, DeferredTable(made, emits)


def _cut_maker(dome: DomeSource, environment: Environment, options: ConvertOptions, table: SummedAreaTable,
               cache: ArrayCache, plan: Plan):
    """The one cut of this dome at any N (budget, fixed N, LOD variants), kept in the dome cache: of the map the
    regions are cut from (``environment.cut_map``), each light at its region's exact centroid, regions in texels;
    its fitted lights no worse on glossy than the plain cuts' where the ``plan`` keeps glossy."""
    weights, keep_glossy = environment.color_space[1], _kept_glossy(options, plan)

    def cut(n: int, **hints) -> CutResult:
        scale, rotation = dome.radiance_scale, dome.rotation
        return environment.exact_centroids(cut_environment(
            environment.cut_map, n, scale=scale, rotation=rotation, method=options.method, angle=options.angle,
            table=table, luminance_weights=weights, keep_glossy=keep_glossy, **hints), weights, scale, rotation)

    cached = cached_cuts(cut, cache, _rig_key(dome, environment, options, plan), scale=dome.radiance_scale,
                         rotation=dome.rotation, luminance_weights=weights, size=(*environment.texture.shape, 3))
    return lambda n, **hints: in_texture_texels(cached(n, **hints), environment.cut_factor)


def _levels(options: ConvertOptions, n: int, result: CutResult, budget: dict | None, cut_at, warnings: list[str],
            timings: dict, progress: Progress) -> tuple[int, CutResult, dict[int, CutResult]]:
    """The ``--variants`` rigs (N → rig), and the N and rig the layer selects; none without ``--variants``."""
    if not options.variants:
        return n, result, {}
    start = perf_counter()
    with progress.step(f"levels of detail {', '.join(map(str, options.variants))}"):
        levels = {count: result if count == n else cut_at(count) for count in options.variants}
    n, result = _selected_level(levels, n, budget, warnings)
    timings["levels of detail"] = perf_counter() - start
    return n, result, levels


def _selected_level(levels: dict[int, CutResult], n: int, budget: dict | None,
                    warnings: list[str]) -> tuple[int, CutResult]:
    """
    The ``--variants`` level the layer selects (the levels are exactly those
    listed): N if listed; else, with ``-n auto``, the smallest listed at or
    above the budget's N (or the largest), with ``-n N`` the first listed.
    """
    if n in levels:
        return n, levels[n]
    if budget is None:
        selected = next(iter(levels))
        warnings.append(f"--variants: -n {n} is not a listed level; the first, n{selected}, is selected")
        return selected, levels[selected]
    above = [count for count in levels if count >= n]
    selected = min(above) if above else max(levels)
    why = "the smallest listed at or above" if above else "the largest listed, below"
    warnings.append(f"--variants: level n{selected} is selected, {why} the budget's N={n}")
    return selected, levels[selected]


def _missed_tolerance(budget: dict, plan: Plan, cap: int | None = None) -> str:
    """The warning when no N up to ``--max-n`` (or the renderer's cap of lights) meets the tolerance."""
    worst = ", ".join(f"{effect} {100 * error:.3g}%" for effect, error in budget["errors"].items())
    hint = "allow more (--tolerance, --max-n)"
    if cap is not None and budget["maxN"] >= cap:
        weighed = budget.get("domeModeChoice") or {}
        hint = (f"the renderer shades at most {cap} lights; " + (
            f"key lights + a residual dome did worse ({weighed['reason'].rsplit('(', 1)[-1]}"
            if "errors" in weighed else "--dome-mode residual gives the compact sources to key lights and the "
            "rest to the dome"))
    if plan.dome_mode != "hybrid" and any(effect.startswith("glossy") for effect in budget["errors"]):
        hint += " or give the dome the glossy light (--dome-mode hybrid)"
    return (f"no N up to {budget['maxN']} meets the tolerance {100 * budget['tolerance']:g}%: the best, "
            f"N={budget['n']}, has {worst}; {hint}")


def _budget_record(options: ConvertOptions, budget: dict | None, plan: Plan, dome_mode_rule: str) -> dict:
    """How N and the dome mode were chosen, as the rig records it (``check`` compares it)."""
    record = {"nRule": "fixed" if budget is None else "auto", "domeModeRule": dome_mode_rule}
    if budget is not None:
        record.update({"tolerance": float(options.tolerance), "maxN": int(options.max_n),
                       "toleranceMet": bool(budget["met"])})
    if budget is not None or dome_mode_rule == "auto":
        record["budget"] = plan.signature()
    if kept := _kept_glossy(options, plan):
        record["keptGlossy"] = ",".join(f"{alpha:g}" for alpha in kept)
    return record


def _rig_key(dome: DomeSource, environment: Environment, options: ConvertOptions, plan: Plan) -> dict:
    """:func:`_cache_key` and the kept glossy's α: the budget's choice's key (a kept rig meets it at another N)."""
    return {**_cache_key(dome, environment, options), "keepGlossy": list(_kept_glossy(options, plan))}


def _kept_glossy(options: ConvertOptions, plan: Plan) -> tuple[float, ...]:
    """The GGX α the fitted lights keep glossy at (none for a method without the fit)."""
    return plan.kept_glossy(options.keep_glossy) if method_named(options.method).refit else ()


# One BLAS thread for the whole conversion: the order of every sum, hence the
# fit's result and the layer's bytes, is then the same on a 2-core and a 64-core
# machine (OpenBLAS splits a product by its thread count, and the fit carries a
# last-bit difference into the 4th digit); on a busy machine threads only slow
# these small products down.
@threadpool_limits.wrap(limits=1, user_api="blas")
def convert(stage_path: str, options: ConvertOptions | None = None, *, progress: Progress | None = None,
            keep: dict | None = None, **keywords) -> Conversion:
    """
    Convert the dome light of ``stage_path`` into a DistantLight rig layer;
    what was done is returned as a :class:`Conversion`.

    Parameters
    ----------
    stage_path
        Any stage USD opens; it is never modified.
    options
        A :class:`usdlightcut.options.ConvertOptions`; or its fields as
        ``keywords`` (``n=64, output="rig.usda"``), which override it.
    progress
        Where long steps report (silent by default).
    keep
        A dict that gets the dome's texture as read (``"environment"``)
        and, with ``-n auto``, the budget's truth of it (``"reference"``),
        for a caller that measures the rig next (``--report``).

    Raises
    ------
    BadInputError
        For anything wrong with the input; nothing is written then.
    """
    unknown = sorted(set(keywords) - set(ConvertOptions.names()))
    if unknown:
        raise TypeError(f"convert() got unexpected keyword arguments: {', '.join(unknown)}")
    options = ConvertOptions(**{**({} if options is None else vars(options)), **keywords}).checked()
    progress = progress or Progress(enabled=False)
    outputs = check_outputs(stage_path, options.planned_outputs(stage_path), force=options.force)
    if options.preview:
        require_pillow()  # a missing Pillow is an input problem, said before any work

    timings: dict[str, float] = {}
    start = perf_counter()
    read = _read_scene(stage_path, options, progress)
    dome, plan, warnings = read.dome, read.plan, read.warnings
    dome_mode_rule = "auto" if options.dome_mode is None else "asked"
    options = ConvertOptions(**{**vars(options), "dome_mode": plan.dome_mode})
    timings["stage"] = perf_counter() - start

    cache = open_cache(options.cache)
    environment, table = _environment(dome, options, warnings, timings, progress, cache)
    if keep is not None:
        keep["environment"] = environment
    weights = environment.color_space[1]
    cut_at = _cut_maker(dome, environment, options, table, cache, plan)
    result, budget, residual, plan, options = _rig(stage_path, options, read, environment, table, cut_at,
                                                   dome_mode_rule, outputs, timings, progress, cache, keep)
    if budget is not None and not budget["met"]:
        warnings.append(_missed_tolerance(budget, plan, options.renderer().max_lights))
    if residual is not None and options.maxscript:
        warnings.append(f"the MaxScript holds the key lights only; give 3ds Max {options.residual_path(stage_path)} "
                        "as its environment map for the rest of the dome's light")
    n = len(result.lights) if residual is not None else options.n if budget is None else budget["n"]
    n, result, levels = _levels(options, n, result, budget, cut_at, warnings, timings, progress)
    timings.update({step: seconds for step, seconds in environment.timings.items() if step not in timings})
    for cut in (result, *levels.values()):
        checked_light_range(cut, dome)

    start = perf_counter()
    with progress.step("writing"):
        record = RigRecord(stage_path, dome, options, n, environment.digest, environment.color_space,
                           _budget_record(options, budget, read.plan, dome_mode_rule),
                           source_stage_metadata(read.stage.GetRootLayer()))
        animation = emission_animation(environment.texture.rgb, result.lights, dome, weights) \
            if dome.emission_animation else None
        write_outputs(record, read.stage, environment.texture, result, table, animation=animation, levels=levels,
                      residual=residual)
    timings["write"] = perf_counter() - start
    progress.done()
    return _conversion(stage_path, options, read, environment, n, result, plan, budget, residual, outputs,
                       timings, warnings)


def _conversion(stage_path: str, options: ConvertOptions, read: _Scene, environment: Environment, n: int,
                result: CutResult, plan: Plan, budget: dict | None, residual, outputs: list, timings: dict,
                warnings: list[str]) -> Conversion:
    """What :func:`convert` did, as it returns it."""
    texture, output, wrapper = environment.texture, options.output_path(stage_path), options.wrapper_path(stage_path)
    height, width = texture.shape
    return Conversion(
        stage_path=stage_path, dome_path=read.dome.path, texture_asset=read.dome.texture_asset,
        texture_size=(width, height), cut_size=(width // environment.cut_factor, height // environment.cut_factor),
        layout=environment.layout, layout_reason=environment.layout_reason, texture_channels=texture.channels,
        texture_layer=texture.layer,
        bad_texels=texture.bad_texels, bad_texel_policy=options.bad_texels, n=n, method=options.method,
        result=result, output_path=output, wrapper_path=wrapper, timings=timings, warnings=warnings,
        scene=read.scene, plan=plan, budget=budget,
        residual=None if residual is None else {**residual.report(), "texture": options.residual_path(stage_path)},
        extra_outputs=[path for path, _ in outputs if path not in (output, wrapper)],
    )


def _rig(stage_path: str, options: ConvertOptions, read: _Scene, environment: Environment, table, cut_at,
         dome_mode_rule: str, outputs: list, timings: dict, progress: Progress, cache: ArrayCache,
         keep: dict | None = None):
    """
    The rig: keys + residual dome when asked (or when ``-n auto`` weighs it
    and it wins, :mod:`usdlightcut.budget.residual`), else the cut of ``-n``
    or of the budget's N. Returns ``(result, budget, residual, plan,
    options)``, the plan and options those of the rig chosen; ``keep``
    gets the search's truth (``"reference"``).
    """
    dome, plan, residual = read.dome, read.plan, None
    weights = environment.color_space[1]
    if options.dome_mode == "residual":
        start = perf_counter()
        with progress.step("key lights and the residual dome"):
            residual = residual_rig(environment, dome, weights=weights, total_energy=table.total,
                                    count=options.keys, angle=options.angle)
        result, budget = residual.result, None
        timings["key lights"] = perf_counter() - start
    else:
        renderer = options.renderer()
        weigh = dome_mode_rule == "auto" and options.n == "auto" and considered(renderer)
        # A renderer that path-traces domes may take keys + residual: their rule first, the replace search if not.
        truth: dict = {}
        result, budget = (None, None) if weigh and renderer.dome_lighting == "sampled" else _cut(
            options, environment, dome, plan, cut_at, table, timings, progress, cache, truth)
        if weigh:
            start = perf_counter()
            residual_plan = plan_effects(read.scene, "residual", multipliers=renderer.dome_multipliers)
            if (residual_plan.effects, residual_plan.glossy_alpha) != (plan.effects, plan.glossy_alpha):
                truth = {}  # the search's truth is of other effects
            residual, chosen = consider_residual(
                environment, dome, residual_plan, profile=renderer, weights=weights, table=table,
                up=world_up(dome.up_axis), tolerance=options.tolerance, max_n=_largest_n(options),
                replace_budget=budget, cache=cache if cache.enabled else None,
                key=_cache_key(dome, environment, options), progress=progress, angle=options.angle, truth=truth)
            timings["key lights"] = perf_counter() - start
            if residual is not None:
                plan = Plan(**{**vars(residual_plan), "reason": chosen["domeModeChoice"]["reason"]})
                options = ConvertOptions(**{**vars(options), "dome_mode": "residual"})
                check_outputs(stage_path, options.planned_outputs(stage_path), force=options.force)
                outputs.append((options.residual_path(stage_path), "exr"))
                result, budget = residual.result, chosen
            elif budget is None:  # no key: the replace search after all
                result, budget = _cut(options, environment, dome, plan, cut_at, table, timings, progress, cache)
            if residual is None:
                budget = {**budget, "domeModeChoice": chosen}
        if keep is not None and truth.get("reference") is not None:
            keep["reference"] = truth["reference"]
    return result, budget, residual, plan, options


def _largest_n(options: ConvertOptions) -> int:
    """``--max-n``, within the lights the renderer shades."""
    cap = options.renderer().max_lights
    return options.max_n if cap is None else min(options.max_n, cap)


def _cut(options: ConvertOptions, environment: Environment, dome: DomeSource, plan: Plan, cut_at, table,
         timings: dict, progress: Progress, cache: ArrayCache, keep: dict | None = None) -> tuple[CutResult, dict | None]:
    """The rig of ``-n N``, or of the N the budget chooses (with its report)."""
    if options.n != "auto":
        with progress.step(f"cutting into {options.n} regions"):
            result = cut_at(options.n)
        timings.update({key: value for key, value in result.timings.items() if key != "energy table"})
        return result, None
    result, budget, budget_timings = choose_n(
        environment.texture, cut_at, plan, table=table, sampler=method_named(options.method).sampler,
        scale=dome.radiance_scale, rotation=dome.rotation, luminance_weights=environment.color_space[1],
        up=world_up(dome.up_axis), tolerance=options.tolerance, max_n=_largest_n(options), progress=progress,
        cache=cache if cache.enabled else None, key=_rig_key(dome, environment, options, plan), keep=keep,
    )
    timings.update(budget_timings)
    return result, budget
