"""
``usdlightcut [convert] STAGE``: the conversion, the default command
====================================================================

The arguments become one :class:`usdlightcut.options.ConvertOptions` (every
field has the argument of its name, ``--wrapper`` folded into ``sublayer``,
``--no-cache`` setting ``cache``),
then :func:`usdlightcut.convert` runs and, with ``--report``, the
evaluator measures what it wrote.
"""

from __future__ import annotations

import argparse
import sys
from dataclasses import fields
from time import perf_counter

from usdlightcut.budget import DEFAULT_MAX_N, DEFAULT_TOLERANCE, MAX_AUTO_N
from usdlightcut.cache import open_cache
from usdlightcut.cli.arguments import (
    add_cache_flag,
    angle,
    counts,
    effects,
    finite_float,
    light_count,
    non_negative_float,
    positive_float,
    positive_int,
    tolerance,
)
from usdlightcut.cli.formatting import conversion_summary, conversion_warnings, evaluation_summary, json_text
from usdlightcut.cli.running import Command, print_out
from usdlightcut.orchestration import Conversion, convert
from usdlightcut.core.cut import DEFAULT_N
from usdlightcut.core.effects import DOME_MODES
from usdlightcut.core.methods import DEFAULT_METHOD, METHODS
from usdlightcut.core.profiles import DEFAULT_PROFILE, PROFILES
from usdlightcut.errors import EXIT_OK, EXIT_TOLERANCE_MISSED
from usdlightcut.evaluation import GLOSSY_ROUGHNESS
from usdlightcut.options import ConvertOptions
from usdlightcut.pipeline import evaluate_rig
from usdlightcut.progress import Progress
from usdlightcut.texture import BAD_TEXEL_POLICIES, PREFERRED_LAYERS
from usdlightcut.version import __version__
from usdlightcut.writers.maxscript import DEFAULT_RADIUS
from usdlightcut.writers.preview import DEFAULT_WIDTH

__all__ = ["COMMAND", "conversion_options"]


def _add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("stage", help="USD stage with a DomeLight (usda, usdc, usdz)")
    _add_light_arguments(parser.add_argument_group("the lights"))
    _add_rig_arguments(parser.add_argument_group("the rig layer"))
    _add_input_arguments(parser.add_argument_group("reading the dome"))
    _add_other_outputs(parser.add_argument_group("other outputs"))
    _add_reporting(parser.add_argument_group("what it prints"))


def _add_light_arguments(group) -> None:
    group.add_argument("-n", type=light_count, default="auto", metavar="N",
                       help="number of lights, or auto (default): the smallest N whose rig meets --tolerance "
                       f"on the effects the scene uses (N={DEFAULT_N} is a common fixed choice)")
    group.add_argument("--tolerance", type=tolerance, metavar="TOL",
                       help="with -n auto: the largest relRMS error on each effect simulated, as 2%% or 0.02 "
                       f"(default {100 * DEFAULT_TOLERANCE:g}%%)")
    group.add_argument("--max-n", type=positive_int, metavar="N",
                       help=f"with -n auto: the largest N tried (default {DEFAULT_MAX_N}, at most {MAX_AUTO_N})")
    group.add_argument("--strict", action="store_true",
                       help=f"with -n auto: exit {EXIT_TOLERANCE_MISSED} when no N up to --max-n meets the "
                       "tolerance (the best rig is still written)")
    group.add_argument("--method", choices=list(METHODS), default=DEFAULT_METHOD,
                       help=f"how the lights are made (default {DEFAULT_METHOD}; "
                       "debevec2005 is the plain median cut)")
    group.add_argument("--keep-glossy", action="store_true",
                       help="fit the lights no worse on glossy than the plain cuts even where the scene's lights "
                       "carry no glossy (a bare dome: GGX roughness 0.2 and 0.5); done by default where they do. "
                       "Wide regions then get wide cones at every N (see docs/accuracy.md#glossy)")


def _add_rig_arguments(group) -> None:
    group.add_argument("-o", "--output", metavar="OUT", help="rig layer to write (default: STAGE with .lightcut.usda)")
    group.add_argument("--angle", type=angle, metavar="DEG",
                       help="inputs:angle of every light in degrees (default: from each region's spread)")
    group.add_argument("--dome-mode", choices=DOME_MODES,
                       help="what the rig does to the dome: replace (its lighting off, still "
                       "visible), hybrid (it keeps specular, the lights take diffuse and shadows), "
                       "add (untouched: light counted twice), deactivate (active = false), residual (key "
                       "lights for the compact bright sources, the dome keeps the rest as a residual "
                       "texture); default: chosen by the budget (see docs/keys.md)")
    group.add_argument("--keys", type=positive_int, metavar="K",
                       help="with --dome-mode residual: the K brightest compact sources become key lights "
                       "(default: each that carries a meaningful share of the light, see docs/keys.md)")
    group.add_argument("--residual-texture", metavar="OUT.exr",
                       help="with --dome-mode residual: the residual dome's EXR (default: the rig layer's "
                       "name with .residual.exr)")
    group.add_argument("--keep-dome", action="store_true",
                       help="the same as --dome-mode add: the dome keeps all its lighting, "
                       "so the scene gets it twice (the dome's and the lights')")
    group.add_argument("--sublayer", action="store_true",
                       help="also write a wrapper stage that sublayers the rig over STAGE (STAGE with .lit.usda)")
    group.add_argument("--wrapper", metavar="PATH",
                       help="the wrapper stage to write (implies --sublayer)")
    group.add_argument("--variants", type=counts, metavar="N,N,…",
                       help="also author these N as a variant set 'lightcutLOD' (plus a 'dome' variant)")
    group.add_argument("--profile", choices=list(PROFILES), default=DEFAULT_PROFILE,
                       help="author the lights for this renderer's reading of UsdLux: usd (default, the spec), "
                       "blender (its importer reads sun energy = 4 x intensity, angle x 2, and drops the "
                       "dome's exposure) or storm (the spec, at most 16 lights)")
    group.add_argument("--force", action="store_true", help="replace output files that usdlightcut did not write")


def _add_input_arguments(group) -> None:
    group.add_argument("--dome", metavar="PATH", help="prim path of the dome, if the stage has several")
    group.add_argument("--time", type=finite_float, metavar="T",
                       help="read the dome at this time code (default: the stage's start time, "
                       "else the earliest sample); animated emission becomes animated lights")
    group.add_argument("--colorspace", metavar="NAME",
                       help="the texture's colour space (lin_rec709, ACEScg, lin_rec2020, lin_p3d65, …), "
                       "instead of its colorSpace metadata or EXR chromaticities")
    group.add_argument("--bad-texels", choices=BAD_TEXEL_POLICIES, default="zero",
                       help="NaN, +-inf and negative texels: set to 0 (default, with a warning), "
                       "clamp (+inf to the largest finite value), or refuse (error)")
    group.add_argument("--layer", metavar="NAME",
                       help="the EXR layer (or part) to read when the texture has several, e.g. beauty "
                       f"(default: the only one, else the unprefixed RGB, else {', '.join(PREFERRED_LAYERS)})")
    add_cache_flag(group)


def _add_other_outputs(group) -> None:
    group.add_argument("--maxscript", metavar="OUT.ms", help="also write the rig as a 3ds Max script")
    group.add_argument("--radius", type=positive_float, metavar="R",
                       help=f"MaxScript: distance of the lights from the origin (default {DEFAULT_RADIUS:g} units)")
    group.add_argument("--multiplier", type=non_negative_float, default=1.0, metavar="M",
                       help="MaxScript: factor on every light's multiplier (E/pi) (default 1)")
    group.add_argument("--write-json", dest="json_path", metavar="OUT.json",
                       help="also write the rig as JSON (schemas/rig.schema.json)")
    group.add_argument("--preview", metavar="OUT.png", help="also write a picture of the cut (needs Pillow)")
    group.add_argument("--preview-width", type=positive_int, default=DEFAULT_WIDTH, metavar="W",
                       help=f"largest width of the preview (default {DEFAULT_WIDTH})")
    group.add_argument("--steps", action="store_true",
                       help="with --preview, also OUT_iterK.png: the regions after K = 2, 4, 6, 8 rounds of splitting")


def _add_reporting(group) -> None:
    alphas = ", ".join(f"{alpha:g}" for alpha in GLOSSY_ROUGHNESS)
    group.add_argument("--report", action="store_true",
                       help="then measure the rig against the dome with the full evaluator: energy, render cost "
                       "and the effects the scene uses (glossy at its roughnesses)")
    group.add_argument("--report-effects", type=effects, metavar="EFFECTS",
                       help="measure these effects instead (implies --report), some of diffuse,glossy,shadow "
                       f"(glossy at GGX alpha {alphas}), e.g. --report-effects diffuse,shadow")
    group.add_argument("--json", action="store_true", help="print a JSON report on stdout")
    group.add_argument("-q", "--quiet", action="store_true", help="print nothing on success")
    group.add_argument("--version", action="version", version=f"usdlightcut {__version__}")


def conversion_options(arguments: argparse.Namespace) -> ConvertOptions:
    """The parsed arguments as the conversion's options."""
    values = {field.name: getattr(arguments, field.name) for field in fields(ConvertOptions)}
    values["sublayer"] = arguments.wrapper or arguments.sublayer  # a path, or True for the default one
    return ConvertOptions(**values)


def _convert(arguments: argparse.Namespace) -> int:
    options = conversion_options(arguments)
    progress = Progress(enabled=False if arguments.quiet or arguments.json else None)
    evaluated = arguments.report or arguments.report_effects is not None
    # The texture read and the budget's truth, measured against next rather than read and made again.
    kept = {} if evaluated else None
    conversion = convert(arguments.stage, options, progress=progress, keep=kept)
    report = conversion.report()
    if evaluated:
        start = perf_counter()
        report["evaluation"] = _evaluation(arguments.stage, conversion, options, arguments.report_effects,
                                           kept.get("environment"), kept.get("reference"))
        report["timings"]["evaluation"] = round(perf_counter() - start, 6)
    if not arguments.quiet:
        for warning in conversion_warnings(report):
            print(f"usdlightcut: warning: {warning}", file=sys.stderr)
    if arguments.json:
        print_out(json_text(report))
    elif not arguments.quiet:
        print_out(conversion_summary(report))
        if evaluated:
            print_out(evaluation_summary(report["evaluation"]))
    if arguments.strict and report["budget"] and not report["budget"]["met"]:
        return EXIT_TOLERANCE_MISSED
    return EXIT_OK


def _evaluation(stage: str, conversion: Conversion, options: ConvertOptions, effects: tuple[str, ...] | None,
                environment, reference=None) -> dict:
    """The evaluator's report on the rig just written: of ``effects``, else of those the scene uses."""
    plan = conversion.plan
    cache = open_cache(options.cache)  # the truths a report reached: a warm report is a lookup
    return evaluate_rig(
        stage, conversion.output_path, dome=conversion.dome_path,
        effects=effects or plan.effects, glossy_alpha=None if effects else (plan.glossy_alpha or None),
        # the dome read as the conversion read it
        profile=options.profile, bad_texels=options.bad_texels, colorspace=options.colorspace, time=options.time,
        layer=options.layer, environment=environment, reference=reference,
        cache=cache if cache.enabled else None,
    )


COMMAND = Command(
    name="convert",
    summary="the default: cut the dome into lights, in a new layer",
    description="Replace a USD DomeLight by DistantLights cut from its HDR environment (median cut), "
    "in a new layer. `usdlightcut convert STAGE ...` is the same as `usdlightcut STAGE ...`.",
    add_arguments=_add_arguments,
    work=_convert,
    # The bare command's name: `usdlightcut STAGE` is this command, and its errors read as they always have.
    prog="usdlightcut",
)
