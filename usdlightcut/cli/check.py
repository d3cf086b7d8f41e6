"""``usdlightcut check STAGE [RIG]``: is the rig up to date with the dome?"""

from __future__ import annotations

import argparse

from usdlightcut.cli.arguments import add_json_flag, add_rig_arguments, angle, finite_float, light_count, tolerance
from usdlightcut.cli.formatting import check_report, check_summary, json_text
from usdlightcut.cli.running import Command, print_out
from usdlightcut.core.effects import DOME_MODES
from usdlightcut.core.methods import METHODS
from usdlightcut.core.profiles import PROFILES
from usdlightcut.errors import EXIT_BAD_INPUT, EXIT_OK, EXIT_STALE
from usdlightcut.pipeline import check_rig

__all__ = ["COMMAND"]


def _add_arguments(parser: argparse.ArgumentParser) -> None:
    add_rig_arguments(parser, "the source stage")
    parser.add_argument("-n", type=light_count, metavar="N", help="also require this N (or auto)")
    parser.add_argument("--tolerance", type=tolerance, metavar="TOL", help="also require an automatic N at this tolerance")
    parser.add_argument("--method", choices=list(METHODS), help="also require this method")
    parser.add_argument("--angle", type=angle, metavar="DEG", help="also require this fixed angle")
    parser.add_argument("--keep-dome", action="store_true", default=None,
                        help="also require a rig that leaves the dome lighting (--dome-mode add)")
    parser.add_argument("--dome-mode", choices=DOME_MODES, help="also require this dome mode")
    parser.add_argument("--profile", choices=list(PROFILES), help="also require this renderer profile")
    parser.add_argument("--time", type=finite_float, metavar="T",
                        help="read the dome at time code T, as the conversion's --time (default: the stage's start)")
    add_json_flag(parser)


def _check(arguments: argparse.Namespace) -> int:
    result = check_rig(arguments.stage, arguments.rig, dome=arguments.dome, n=arguments.n,
                       method=arguments.method, angle=arguments.angle, keep_dome=arguments.keep_dome,
                       dome_mode=arguments.dome_mode, tolerance=arguments.tolerance, profile=arguments.profile,
                       time=arguments.time)
    print_out(json_text(check_report(result)) if arguments.json else check_summary(result))
    return EXIT_OK if result.up_to_date else EXIT_STALE


COMMAND = Command(
    name="check",
    summary="is the rig up to date with the dome?",
    description=f"Is the rig up to date with the dome? Exit {EXIT_OK} up to date, {EXIT_STALE} stale "
    f"(or missing), {EXIT_BAD_INPUT} bad input.",
    add_arguments=_add_arguments,
    work=_check,
)
