"""``usdlightcut evaluate STAGE [RIG]``: measure any rig of DistantLights against the dome."""

from __future__ import annotations

import argparse

from usdlightcut.cli.arguments import add_json_flag, add_rig_arguments, effects, finite_float
from usdlightcut.cli.formatting import evaluation_summary
from usdlightcut.cli.running import report_command
from usdlightcut.core.profiles import DEFAULT_PROFILE, PROFILES
from usdlightcut.errors import EXIT_BAD_INPUT, EXIT_OK
from usdlightcut.pipeline import evaluate_rig
from usdlightcut.texture import BAD_TEXEL_POLICIES

__all__ = ["COMMAND"]


def _add_arguments(parser: argparse.ArgumentParser) -> None:
    add_rig_arguments(parser, "the source stage with the dome")
    parser.add_argument("--effects", type=effects, metavar="EFFECTS",
                        help="comma-separated: diffuse,glossy,shadow (default all)")
    parser.add_argument("--time", type=finite_float, metavar="T", help="read the dome at time code T, as the rig was made")
    parser.add_argument("--colorspace", metavar="NAME", help="the texture's colour space, as the rig was made")
    parser.add_argument("--bad-texels", choices=BAD_TEXEL_POLICIES, default="zero",
                        help="NaN, inf and negative texels, as the rig was made (default zero)")
    parser.add_argument("--layer", metavar="NAME", help="the EXR layer (or part) to read, as the rig was made")
    parser.add_argument("--profile", choices=list(PROFILES), default=DEFAULT_PROFILE,
                        help="read the rig and the dome as this renderer does (default usd, the spec)")
    add_json_flag(parser)


def _evaluate(arguments: argparse.Namespace) -> dict:
    return evaluate_rig(arguments.stage, arguments.rig, dome=arguments.dome, effects=arguments.effects,
                        time=arguments.time, colorspace=arguments.colorspace, bad_texels=arguments.bad_texels,
                        profile=arguments.profile, layer=arguments.layer)


COMMAND = report_command(
    _evaluate, evaluation_summary,
    name="evaluate",
    summary="measure a rig against the dome, effect by effect",
    description="Measure a rig layer (any rig of DistantLights beside the dome) against the dome: "
    f"diffuse, glossy and shadow error, energy and render cost. Exit {EXIT_OK}, or {EXIT_BAD_INPUT} bad input.",
    add_arguments=_add_arguments,
)
