"""``usdlightcut render-check STAGE [RIG]``: render the stage by its dome and by the rig, and compare."""

from __future__ import annotations

import argparse

from usdlightcut.cli.arguments import add_json_flag, add_rig_arguments, positive_int
from usdlightcut.cli.formatting import render_summary
from usdlightcut.cli.running import report_command
from usdlightcut.core.profiles import DEFAULT_PROFILE, PROFILES
from usdlightcut.errors import EXIT_BAD_INPUT, EXIT_OK
from usdlightcut.render import render_check

__all__ = ["COMMAND"]


def _add_arguments(parser: argparse.ArgumentParser) -> None:
    add_rig_arguments(parser, "the source stage with the dome and some geometry")
    parser.add_argument("--resolution", type=positive_int, default=64, metavar="PX", help="image size (default 64)")
    parser.add_argument("--spp", type=positive_int, default=2048, metavar="S",
                        help="samples per pixel of each image (default 2048)")
    parser.add_argument("--profile", choices=list(PROFILES), default=DEFAULT_PROFILE,
                        help="read the rig and the dome as this renderer does (default usd)")
    parser.add_argument("--image", metavar="OUT.png", help="also write dome | rig | difference x 10 (needs Pillow)")
    parser.add_argument("--force", action="store_true", help="replace an --image that usdlightcut did not write")
    add_json_flag(parser)


def _render_check(arguments: argparse.Namespace) -> dict:
    return render_check(arguments.stage, arguments.rig, dome=arguments.dome, resolution=arguments.resolution,
                        spp=arguments.spp, profile=arguments.profile, images=arguments.image, force=arguments.force)


COMMAND = report_command(
    _render_check, render_summary,
    name="render-check",
    summary="render by the dome and by the rig (Mitsuba 3), compare",
    description="Render the stage lit by its dome and lit by the rig with Mitsuba 3 (the render extra) "
    f"and compare the images. Exit {EXIT_OK}, or {EXIT_BAD_INPUT} bad input (Mitsuba missing included).",
    add_arguments=_add_arguments,
)
