"""
``usdlightcut STAGE``: the command line, a thin layer over :func:`usdlightcut.convert`.

Exit codes: 0 success, 1 internal error, 2 bad input (one line on stderr;
nothing is written), 5 with ``--strict`` when ``-n auto`` misses its
tolerance (the best rig is written); ``check``: 3 stale or missing; ``diff``: 1 beyond
tolerance, 4 internal error; ``evaluate``: as the conversion. ``USDLIGHTCUT_DEBUG=1`` adds the traceback of an internal error.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
import traceback

from usdlightcut.budget import DEFAULT_TOLERANCE
from usdlightcut.convert import DEFAULT_N, convert
from usdlightcut.errors import EXIT_BAD_INPUT, EXIT_INTERNAL, EXIT_OK, BadInputError
from usdlightcut.progress import Progress
from usdlightcut.texture import BAD_TEXEL_POLICIES
from usdlightcut.methods import DEFAULT_METHOD, METHODS
from usdlightcut.profiles import DEFAULT_PROFILE, PROFILES
from usdlightcut.version import __version__
from usdlightcut.writers.maxscript import DEFAULT_RADIUS
from usdlightcut.writers.preview import DEFAULT_WIDTH

__all__ = ["main", "build_parser"]

#: ``usdlightcut STAGE --strict``: the rig was written, but misses its tolerance.
EXIT_TOLERANCE_MISSED = 5

#: ``usdlightcut diff``: the rigs differ beyond tolerance; a bug there.
EXIT_DIFFERENT = 1
EXIT_DIFF_INTERNAL = 4


def _positive_int(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a whole number") from None
    if value < 1:
        raise argparse.ArgumentTypeError(f"must be at least 1, got {value}")
    return value


def _light_count(text: str) -> int | str:
    return "auto" if text.strip().lower() == "auto" else _positive_int(text)


def _tolerance(text: str) -> float:
    from usdlightcut.budget import parse_tolerance

    try:
        return parse_tolerance(text)
    except ValueError as error:
        raise argparse.ArgumentTypeError(str(error)) from None


def _counts(text: str) -> list[int]:
    try:
        values = [int(part) for part in text.split(",") if part.strip()]
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a list of whole numbers like 16,64,256") from None
    if not values or min(values) < 1:
        raise argparse.ArgumentTypeError(f"needs region counts >= 1, got {text!r}")
    return values


def _effects(text: str) -> tuple[str, ...]:
    from usdlightcut.evaluate import EFFECTS

    if text == "scene":  # a bare --report: the effects the scene uses
        return text
    names = tuple(part.strip() for part in text.split(",") if part.strip())
    unknown = [name for name in names if name not in EFFECTS]
    if not names or unknown:
        raise argparse.ArgumentTypeError(f"effects are some of {','.join(EFFECTS)}, got {text!r}")
    return names


def _json(report: dict) -> str:
    """Strict JSON: a non-finite number (an empty effect) becomes null."""
    def clean(value):
        if isinstance(value, float) and not math.isfinite(value):
            return None
        if isinstance(value, dict):
            return {key: clean(item) for key, item in value.items()}
        if isinstance(value, (list, tuple)):
            return [clean(item) for item in value]
        return value

    return json.dumps(clean(report), indent=2, sort_keys=True, allow_nan=False)


def _percent(value: float) -> str:
    return f"{100.0 * value:.3f}%"


def _evaluation_summary(report: dict) -> str:
    """The evaluator's report as lines of text."""
    lines = [f"energy {report['energy']:.9f} of the dome's"]

    def errors(label: str, error: dict) -> str:
        rgb = "/".join(f"{100.0 * e:.3f}" for e in error["relRMSrgb"])
        return f"{label:<16} relRMS {_percent(error['relRMS']):>8}  max {_percent(error['maxRel']):>8}  RGB {rgb} %"

    if "diffuse" in report:
        lines.append(errors("diffuse", report["diffuse"]))
    for alpha, error in report.get("glossy", {}).items():
        lines.append(errors(f"glossy GGX a={alpha}", error))
    if "shadow" in report:
        lines.append(errors("shadow (sphere)", report["shadow"]))
    if "renderCost" in report:
        cost = report["renderCost"]
        lines.append(
            f"render cost      {cost['lights']} lights vs {cost['domeSamplesForEqualDiffuseError']:.4g} "
            "importance-sampled dome samples per shading point for the same diffuse error"
        )
    aggregation = report.get("aggregation", {})
    if aggregation:
        parts = [f"{effect} {_percent(value['quarterBlocksChange'])}" for effect, value in aggregation.items()]
        lines.append("evaluator's own error, at most (change with a quarter of the blocks): " + ", ".join(parts))
    return "\n".join(lines)


def _float(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a number") from None
    if value != value or value in (float("inf"), float("-inf")):
        raise argparse.ArgumentTypeError(f"{text!r} is not a finite number")
    return value


def _positive_float(text: str) -> float:
    value = _float(text)
    if value <= 0:
        raise argparse.ArgumentTypeError(f"must be positive, got {text}")
    return value


def _non_negative_float(text: str) -> float:
    value = _float(text)
    if value < 0:
        raise argparse.ArgumentTypeError(f"must be >= 0, got {text}")
    return value


def _angle(text: str) -> float:
    value = _float(text)
    if not 0.0 <= value <= 180.0:
        raise argparse.ArgumentTypeError(f"must be between 0 and 180 degrees, got {text}")
    return value


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(
        prog="usdlightcut",
        description="Replace a USD DomeLight by DistantLights cut from its HDR "
        "environment (median cut), in a new layer. Also: `usdlightcut check STAGE [RIG]` "
        "(is the rig up to date?) and `usdlightcut diff OLD NEW` (same lighting?).",
    )
    parser.add_argument("stage", help="USD stage with a DomeLight (usda, usdc, usdz)")
    parser.add_argument("-n", type=_light_count, default="auto", metavar="N",
                        help="number of lights, or auto (default): the smallest N whose rig meets --tolerance "
                        f"on the effects the scene uses (N={DEFAULT_N} is a common fixed choice)")
    parser.add_argument("--tolerance", type=_tolerance, metavar="TOL",
                        help=f"with -n auto: the largest relRMS error on each effect simulated, as 2%% or 0.02 "
                        f"(default {100 * DEFAULT_TOLERANCE:g}%%)")
    parser.add_argument("--max-n", type=_positive_int, metavar="N",
                        help="with -n auto: the largest N tried (default 1024, at most 4096)")
    parser.add_argument("--strict", action="store_true",
                        help=f"with -n auto: exit {EXIT_TOLERANCE_MISSED} when no N up to --max-n meets the "
                        "tolerance (the best rig is still written)")
    parser.add_argument("-o", "--output", metavar="OUT",
                        help="rig layer to write (default: STAGE with .lightcut.usda)")
    parser.add_argument("--dome", metavar="PATH", help="prim path of the dome, if the stage has several")
    parser.add_argument("--angle", type=_angle, metavar="DEG",
                        help="inputs:angle of every light in degrees (default: from each region's spread)")
    parser.add_argument("--dome-mode", choices=("replace", "hybrid", "add", "deactivate"),
                        help="what the rig does to the dome: replace (its lighting off, still "
                        "visible), hybrid (it keeps specular, the lights take diffuse and shadows), "
                        "add (untouched: light counted twice), deactivate (active = false); default: "
                        "hybrid where a near-mirror or smooth glossy surface is lit, else replace")
    parser.add_argument("--keep-dome", action="store_true",
                        help="leave the dome lighting (default: the rig turns its diffuse and specular off)")
    parser.add_argument("--sublayer", nargs="?", const=True, default=False, metavar="WRAPPER",
                        help="also write a stage that sublayers the rig over STAGE "
                        "(default name: STAGE with .lit.usda)")
    parser.add_argument("--maxscript", metavar="OUT.ms", help="also write the rig as a 3ds Max script")
    parser.add_argument("--radius", type=_positive_float, metavar="R",
                        help=f"MaxScript: distance of the lights from the origin (default {DEFAULT_RADIUS:g} units)")
    parser.add_argument("--multiplier", type=_non_negative_float, default=1.0, metavar="M",
                        help="MaxScript: factor on every light's multiplier (E/pi) (default 1)")
    parser.add_argument("--write-json", metavar="OUT.json", help="also write the rig as JSON (schemas/rig.schema.json)")
    parser.add_argument("--preview", metavar="OUT.png", help="also write a picture of the cut (needs Pillow)")
    parser.add_argument("--preview-width", type=_positive_int, default=DEFAULT_WIDTH, metavar="W",
                        help=f"largest width of the preview (default {DEFAULT_WIDTH})")
    parser.add_argument("--steps", action="store_true",
                        help="with --preview, also OUT_iterK.png: the regions after K = 2, 4, 6, 8 rounds of splitting")
    parser.add_argument("--variants", type=_counts, metavar="N,N,…",
                        help="also author these N as a variant set 'lightcutLOD' (plus a 'dome' variant)")
    parser.add_argument("--time", type=_float, metavar="T",
                        help="read the dome at this time code (default: the stage's start time, "
                        "else the earliest sample); animated emission becomes animated lights")
    parser.add_argument("--colorspace", metavar="NAME",
                        help="the texture's colour space (lin_rec709, ACEScg, lin_rec2020, lin_p3d65, …), "
                        "instead of its colorSpace metadata or EXR chromaticities")
    parser.add_argument("--bad-texels", choices=BAD_TEXEL_POLICIES, default="zero",
                        help="NaN, +-inf and negative texels: set to 0 (default, with a warning), "
                        "clamp (+inf to the largest finite value), or refuse (error)")
    parser.add_argument("--method", choices=list(METHODS), default=DEFAULT_METHOD,
                        help=f"how the lights are made (default {DEFAULT_METHOD}; "
                        "debevec2005 is the plain median cut)")
    parser.add_argument("--profile", choices=list(PROFILES), default=DEFAULT_PROFILE,
                        help="author the lights for this renderer's reading of UsdLux: usd (default, the spec) "
                        "or blender (its importer reads sun energy = 4 x intensity, angle x 2, and drops the "
                        "dome's exposure)")
    parser.add_argument("--force", action="store_true",
                        help="replace output files that usdlightcut did not write")
    parser.add_argument("--report", nargs="?", const="scene", type=_effects, metavar="EFFECTS",
                        help="then measure the rig against the dome with the full evaluator: energy and the "
                        "effects the scene uses (glossy at its roughnesses), or those given: diffuse, glossy "
                        "(at GGX alpha 0.2, 0.5, 0.8), shadow (e.g. --report diffuse,glossy,shadow)")
    parser.add_argument("--json", action="store_true", help="print a JSON report on stdout")
    parser.add_argument("-q", "--quiet", action="store_true", help="print nothing on success")
    parser.add_argument("--version", action="version", version=f"usdlightcut {__version__}")
    return parser


def _summary(report: dict) -> str:
    timings = report["timings"]
    steps = ", ".join(f"{name} {seconds * 1000:.0f} ms" for name, seconds in timings.items())
    lines = [
        f"{report['dome']} -> {report['lights']} DistantLights ({report['regions']} regions, "
        f"N={report['n']}, {report['method']}) in {report['output']}",
        f"texture {report['texture'] or '(none: constant dome)'} "
        f"{report['textureSize'][0]}x{report['textureSize'][1]} latlong ({report['textureChannels']}"
        + ("" if report["layout"] == "latlong" else f"; resampled from {report['layout']}, {report['layoutReason']}")
        + "), "
        f"energy captured {report['energyCaptured']:.9f}",
        f"time: {steps}; total {sum(timings.values()) * 1000:.0f} ms",
    ]
    if report.get("scene"):
        scene = report["scene"]
        lines.append(f"the scene uses: {', '.join(scene['effects'])} ({scene['surfaces']} lit surfaces"
                     + (f", seen by {', '.join(scene['cameras'])})" if scene["cameras"] else ", no camera)"))
    plan = report.get("plan")
    if plan:
        lines.append(f"dome mode {plan['domeMode']}: {plan['reason']}")
        lines.append(f"the lights carry {', '.join(plan['lightsCarry']) or 'nothing the scene shows'}"
                     + (f"; the dome keeps {', '.join(plan['domeCarries'])}" if plan["domeCarries"] else ""))
    budget = report.get("budget")
    if budget:
        errors = ", ".join(f"{effect} {_percent(error)}" for effect, error in budget["errors"].items())
        tried = " ".join(str(step["n"]) for step in budget["steps"])
        lines.append(
            f"N={budget['n']} {'meets' if budget['met'] else 'is the best of the ladder, and misses'} the "
            f"tolerance {100 * budget['tolerance']:g}%" + (f": {errors}" if errors else " (nothing to simulate)")
            + f" (tried N = {tried})"
        )
    if report["wrapper"]:
        lines.append(f"wrapper stage {report['wrapper']}")
    if report["otherOutputs"]:
        lines.append("also wrote " + ", ".join(report["otherOutputs"]))
    return "\n".join(lines)


def _warnings(report: dict) -> list[str]:
    warnings = list(report["warnings"])
    bad = report["badTexels"]
    if bad.get("any"):
        kinds = ", ".join(f"{bad[kind]} {kind}" for kind in ("nan", "posinf", "neginf", "negative") if bad.get(kind))
        rule = "set to 0" if report["badTexelPolicy"] == "zero" else "clamped (+inf to the largest finite value, the rest to 0)"
        warnings.append(f"{bad['any']} bad texel(s) ({kinds}) {rule}; see --bad-texels")
    return warnings


class _Parser(argparse.ArgumentParser):
    """Usage errors as one line, like every other bad input (exit 2)."""

    def error(self, message: str):
        self.exit(EXIT_BAD_INPUT, f"{self.prog}: error: {message} (see --help)\n")


def _rig_arguments(parser: argparse.ArgumentParser, stage_help: str) -> None:
    """STAGE, [RIG] and --dome: how ``check``, ``evaluate`` and ``render-check`` name a rig and its dome."""
    parser.add_argument("stage", help=stage_help)
    parser.add_argument("rig", nargs="?", help="the rig layer (default: STAGE with .lightcut.usda)")
    parser.add_argument("--dome", metavar="PATH", help="prim path of the dome")


def _check_parser() -> argparse.ArgumentParser:
    parser = _Parser(
        prog="usdlightcut check",
        description="Is the rig up to date with the dome? Exit 0 up to date, 3 stale (or missing), 2 bad input.",
    )
    _rig_arguments(parser, "the source stage")
    parser.add_argument("-n", type=_light_count, metavar="N", help="also require this N (or auto)")
    parser.add_argument("--tolerance", type=_tolerance, metavar="TOL", help="also require an automatic N at this tolerance")
    parser.add_argument("--method", choices=list(METHODS), help="also require this method")
    parser.add_argument("--angle", type=_angle, metavar="DEG", help="also require this fixed angle")
    parser.add_argument("--keep-dome", action="store_true", default=None,
                        help="also require a rig that leaves the dome lighting (--dome-mode add)")
    parser.add_argument("--dome-mode", choices=("replace", "hybrid", "add", "deactivate"),
                        help="also require this dome mode")
    parser.add_argument("--profile", choices=list(PROFILES), help="also require this renderer profile")
    parser.add_argument("--json", action="store_true", help="print a JSON report on stdout")
    return parser


def _diff_parser() -> argparse.ArgumentParser:
    from usdlightcut.diff import DEFAULT_ATOL_DEG, DEFAULT_RTOL

    parser = _Parser(
        prog="usdlightcut diff",
        description="Do two rig layers mean the same lighting? Exit 0 within tolerance, 1 beyond, 2 bad input.",
    )
    parser.add_argument("old", help="rig layer")
    parser.add_argument("new", help="rig layer")
    parser.add_argument("--rtol", type=_non_negative_float, default=DEFAULT_RTOL,
                        help=f"relative tolerance on E, colour, energy and irradiance (default {DEFAULT_RTOL:g})")
    parser.add_argument("--atol-deg", type=_non_negative_float, default=DEFAULT_ATOL_DEG,
                        help=f"tolerance on directions in degrees (default {DEFAULT_ATOL_DEG:g})")
    parser.add_argument("--json", action="store_true", help="print a JSON report on stdout")
    return parser


def _guarded(work, internal: int = EXIT_INTERNAL) -> int:
    """Run ``work()`` with the command line's error handling; ``internal``: the exit code of a bug."""
    try:
        return work()
    except BadInputError as error:
        print(f"usdlightcut: error: {error}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except KeyboardInterrupt:
        return 130
    except Exception as error:  # noqa: BLE001 - the one place that turns bugs into exit 1
        if os.environ.get("USDLIGHTCUT_DEBUG"):
            traceback.print_exc()
        message = " ".join(str(error).split()) or "no message"
        print(f"usdlightcut: internal error: {type(error).__name__}: {message}", file=sys.stderr)
        return internal


def _check(argv: list[str]) -> int:
    from usdlightcut.pipeline import EXIT_STALE, check_rig

    arguments = _check_parser().parse_args(argv)

    def work() -> int:
        result = check_rig(arguments.stage, arguments.rig, dome=arguments.dome, n=arguments.n,
                           method=arguments.method, angle=arguments.angle, keep_dome=arguments.keep_dome,
                           dome_mode=arguments.dome_mode, tolerance=arguments.tolerance,
                           profile=arguments.profile)
        if arguments.json:
            _print(json.dumps({"rig": result.rig_path, "dome": result.dome_path, "upToDate": result.up_to_date,
                               "reasons": result.reasons}, indent=2, sort_keys=True))
        elif result.up_to_date:
            _print(f"up to date: {result.rig_path}")
        else:
            _print(f"stale: {result.rig_path}: " + "; ".join(result.reasons))
        return EXIT_OK if result.up_to_date else EXIT_STALE

    return _guarded(work)


def _diff(argv: list[str]) -> int:
    from usdlightcut.diff import diff_rigs, read_rig

    arguments = _diff_parser().parse_args(argv)

    def work() -> int:
        result = diff_rigs(read_rig(arguments.old), read_rig(arguments.new),
                           rtol=arguments.rtol, atol_deg=arguments.atol_deg)
        _print(json.dumps(result.report(), indent=2, sort_keys=True) if arguments.json else result.summary())
        return EXIT_OK if result.within_tolerance else EXIT_DIFFERENT

    # 1 means "different" here, as for diff(1): a bug must not read as an answer.
    return _guarded(work, internal=EXIT_DIFF_INTERNAL)


def _print(text: str) -> None:
    """Print on stdout; a reader that went away (``| head``) is not an error."""
    try:
        print(text)
        sys.stdout.flush()
    except BrokenPipeError:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())


def _convert(argv: list[str]) -> int:
    arguments = build_parser().parse_args(argv)

    def work() -> int:
        conversion = convert(
            arguments.stage,
            n=arguments.n,
            tolerance=arguments.tolerance,
            max_n=arguments.max_n,
            output=arguments.output,
            dome=arguments.dome,
            angle=arguments.angle,
            keep_dome=arguments.keep_dome,
            dome_mode=arguments.dome_mode,
            sublayer=arguments.sublayer,
            method=arguments.method,
            force=arguments.force,
            maxscript=arguments.maxscript,
            radius=arguments.radius,
            multiplier=arguments.multiplier,
            json_path=arguments.write_json,
            preview=arguments.preview,
            preview_width=arguments.preview_width,
            steps=arguments.steps,
            bad_texels=arguments.bad_texels,
            variants=arguments.variants,
            colorspace=arguments.colorspace,
            time=arguments.time,
            profile=arguments.profile,
            progress=Progress(enabled=False if arguments.quiet or arguments.json else None),
        )
        report = conversion.report()
        if arguments.report:
            from time import perf_counter

            from usdlightcut.pipeline import evaluate_rig

            start = perf_counter()
            plan = conversion.plan
            scene = arguments.report == "scene"
            report["evaluation"] = evaluate_rig(
                arguments.stage, conversion.output_path, dome=conversion.dome_path,
                effects=plan.effects if scene else arguments.report,
                glossy_alpha=(plan.glossy_alpha or None) if scene else None, profile=arguments.profile,
                bad_texels=arguments.bad_texels, colorspace=arguments.colorspace, time=arguments.time,
            )
            report["timings"]["evaluation"] = round(perf_counter() - start, 6)
        if not arguments.quiet:
            for warning in _warnings(report):
                print(f"usdlightcut: warning: {warning}", file=sys.stderr)
        if arguments.json:
            _print(_json(report))
        elif not arguments.quiet:
            _print(_summary(report))
            if arguments.report:
                _print(_evaluation_summary(report["evaluation"]))
        if arguments.strict and report["budget"] and not report["budget"]["met"]:
            return EXIT_TOLERANCE_MISSED
        return EXIT_OK

    return _guarded(work)


def _evaluate_parser() -> argparse.ArgumentParser:
    parser = _Parser(
        prog="usdlightcut evaluate",
        description="Measure a rig layer (any rig of DistantLights beside the dome) against the dome: "
        "diffuse, glossy and shadow error, energy and render cost. Exit 0, or 2 bad input.",
    )
    _rig_arguments(parser, "the source stage with the dome")
    parser.add_argument("--effects", type=_effects, default=None, metavar="EFFECTS",
                        help="comma-separated: diffuse,glossy,shadow (default all)")
    parser.add_argument("--time", type=_float, metavar="T", help="read the dome at time code T, as the rig was made")
    parser.add_argument("--colorspace", metavar="NAME", help="the texture's colour space, as the rig was made")
    parser.add_argument("--bad-texels", choices=BAD_TEXEL_POLICIES, default="zero",
                        help="NaN, inf and negative texels, as the rig was made (default zero)")
    parser.add_argument("--profile", choices=list(PROFILES), default=DEFAULT_PROFILE,
                        help="read the rig and the dome as this renderer does (default usd, the spec)")
    parser.add_argument("--json", action="store_true", help="print a JSON report on stdout")
    return parser


def _evaluate(argv: list[str]) -> int:
    from usdlightcut.pipeline import evaluate_rig

    arguments = _evaluate_parser().parse_args(argv)

    def work() -> int:
        report = evaluate_rig(arguments.stage, arguments.rig, dome=arguments.dome, effects=arguments.effects,
                              time=arguments.time, colorspace=arguments.colorspace, bad_texels=arguments.bad_texels,
                              profile=arguments.profile)
        _print(_json(report) if arguments.json else _evaluation_summary(report))
        return EXIT_OK

    return _guarded(work)


def _render_check_parser() -> argparse.ArgumentParser:
    parser = _Parser(
        prog="usdlightcut render-check",
        description="Render the stage lit by its dome and lit by the rig with Mitsuba 3 (the render extra) "
        "and compare the images. Exit 0, or 2 bad input (Mitsuba missing included).",
    )
    _rig_arguments(parser, "the source stage with the dome and some geometry")
    parser.add_argument("--resolution", type=_positive_int, default=64, metavar="PX", help="image size (default 64)")
    parser.add_argument("--spp", type=_positive_int, default=2048, metavar="S",
                        help="samples per pixel of each image (default 2048)")
    parser.add_argument("--profile", choices=list(PROFILES), default=DEFAULT_PROFILE,
                        help="read the rig and the dome as this renderer does (default usd)")
    parser.add_argument("--image", metavar="OUT.png", help="also write dome | rig | difference x 10 (needs Pillow)")
    parser.add_argument("--force", action="store_true", help="replace an --image that usdlightcut did not write")
    parser.add_argument("--json", action="store_true", help="print a JSON report on stdout")
    return parser


def _render_summary(report: dict) -> str:
    lines = [
        f"{report['resolution']}x{report['resolution']} px, {report['spp']} spp each; {report['lights']} lights "
        f"({report['emitters']} directional emitters), {report['pixels']} pixels of geometry",
        f"rig vs dome: relRMSE {_percent(report['relRMSE'])} (noise floor {_percent(report['noiseFloor'])}, "
        f"without it {_percent(report['relRMSEWithoutNoise'])}), mean ratio {report['meanRatio']:.4f}",
    ]
    ground = report.get("ground")
    if ground:
        lines.append(f"ground alone: relRMSE {_percent(ground['relRMSE'])} (noise floor {_percent(ground['noiseFloor'])}, "
                     f"without it {_percent(ground['relRMSEWithoutNoise'])})")
    if report.get("evaluatorAtGroundPixels") is not None:
        lines.append(f"our evaluator's shadow case at those ground points: {_percent(report['evaluatorAtGroundPixels'])}")
    if report.get("skipped"):
        lines.append("not drawn: " + ", ".join(report["skipped"]))
    seconds = ", ".join(f"{key} {value:.1f} s" for key, value in report["seconds"].items())
    lines.append(f"time: {seconds}")
    return "\n".join(lines)


def _render_check(argv: list[str]) -> int:
    from usdlightcut.render_check import render_check

    arguments = _render_check_parser().parse_args(argv)

    def work() -> int:
        report = render_check(arguments.stage, arguments.rig, dome=arguments.dome, resolution=arguments.resolution,
                              spp=arguments.spp, profile=arguments.profile, images=arguments.image,
                              force=arguments.force)
        _print(_json(report) if arguments.json else _render_summary(report))
        return EXIT_OK

    return _guarded(work)


#: ``usdlightcut COMMAND …``; anything else is a stage to convert.
SUBCOMMANDS = {"check": _check, "diff": _diff, "evaluate": _evaluate, "render-check": _render_check}


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else list(argv)
    if argv and argv[0] in SUBCOMMANDS:
        return SUBCOMMANDS[argv[0]](argv[1:])
    return _convert(argv)
