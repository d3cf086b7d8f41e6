"""``usdlightcut diff OLD NEW``: do two rig layers mean the same lighting?"""

from __future__ import annotations

import argparse

from usdlightcut.cli.arguments import add_json_flag, non_negative_float
from usdlightcut.cli.formatting import json_text
from usdlightcut.cli.running import Command, print_out
from usdlightcut.errors import EXIT_BAD_INPUT, EXIT_DIFF_INTERNAL, EXIT_DIFFERENT, EXIT_OK
from usdlightcut.pipeline.diff import DEFAULT_ATOL_DEG, DEFAULT_RTOL, diff_rigs, read_rigs

__all__ = ["COMMAND"]


def _add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("old", help="rig layer")
    parser.add_argument("new", help="rig layer")
    parser.add_argument("--rtol", type=non_negative_float, default=DEFAULT_RTOL,
                        help=f"relative tolerance on E, colour, energy and irradiance (default {DEFAULT_RTOL:g})")
    parser.add_argument("--atol-deg", type=non_negative_float, default=DEFAULT_ATOL_DEG,
                        help=f"tolerance on directions in degrees (default {DEFAULT_ATOL_DEG:g})")
    add_json_flag(parser)


def _diff(arguments: argparse.Namespace) -> int:
    result = diff_rigs(*read_rigs(arguments.old, arguments.new), rtol=arguments.rtol, atol_deg=arguments.atol_deg)
    print_out(json_text(result.report()) if arguments.json else result.summary())
    return EXIT_OK if result.within_tolerance else EXIT_DIFFERENT


COMMAND = Command(
    name="diff",
    summary="do two rig layers mean the same lighting?",
    description=f"Do two rig layers mean the same lighting? Exit {EXIT_OK} within tolerance, "
    f"{EXIT_DIFFERENT} beyond, {EXIT_BAD_INPUT} bad input, {EXIT_DIFF_INTERNAL} internal error "
    f"({EXIT_DIFFERENT} already means different, as for diff(1)).",
    add_arguments=_add_arguments,
    work=_diff,
    # 1 means "different" here, as for diff(1): a bug must not read as an answer.
    internal=EXIT_DIFF_INTERNAL,
)
