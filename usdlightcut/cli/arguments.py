"""
What every command's arguments share: the parser, the value types, the rig's naming
===================================================================================

Each type turns one word of the command line into a value, or raises
:class:`argparse.ArgumentTypeError` with a message that says what it takes;
:class:`Parser` makes every usage error one line and exit 2, like any other
bad input.

Examples
--------
>>> light_count("auto"), light_count("64"), counts("16,64")
('auto', 64, (16, 64))
>>> effects("diffuse, shadow")
('diffuse', 'shadow')
"""

from __future__ import annotations

import argparse
import math

from usdlightcut.budget import parse_tolerance
from usdlightcut.cache import CACHE_VARIABLE
from usdlightcut.core.effects import EFFECTS
from usdlightcut.errors import EXIT_BAD_INPUT

__all__ = [
    "Parser",
    "add_cache_flag",
    "add_json_flag",
    "add_rig_arguments",
    "angle",
    "counts",
    "effects",
    "finite_float",
    "light_count",
    "non_negative_float",
    "positive_float",
    "positive_int",
    "tolerance",
]


class Parser(argparse.ArgumentParser):
    """Usage errors as one line, like every other bad input (exit 2)."""

    def error(self, message: str):
        self.exit(EXIT_BAD_INPUT, f"{self.prog}: error: {message} (see --help)\n")


def positive_int(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a whole number") from None
    if value < 1:
        raise argparse.ArgumentTypeError(f"must be at least 1, got {value}")
    return value


def light_count(text: str) -> int | str:
    """``-n``: a number of lights, or ``auto``."""
    if text.strip().lower() == "auto":
        return "auto"
    try:
        return positive_int(text)
    except argparse.ArgumentTypeError:
        raise argparse.ArgumentTypeError(f"takes a whole number >= 1 or auto, got {text!r}") from None


def tolerance(text: str) -> float:
    """``--tolerance``: ``2%`` or ``0.02``."""
    try:
        return parse_tolerance(text)
    except ValueError as error:
        raise argparse.ArgumentTypeError(str(error)) from None


def counts(text: str) -> tuple[int, ...]:
    """``--variants``: region counts like ``16,64,256``."""
    try:
        values = tuple(int(part) for part in text.split(",") if part.strip())
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a list of whole numbers like 16,64,256") from None
    if not values or min(values) < 1:
        raise argparse.ArgumentTypeError(f"needs region counts >= 1, got {text!r}")
    return values


def effects(text: str) -> tuple[str, ...]:
    """Some of the evaluator's effects, comma-separated."""
    names = tuple(part.strip() for part in text.split(",") if part.strip())
    unknown = [name for name in names if name not in EFFECTS]
    if not names or unknown:
        raise argparse.ArgumentTypeError(f"effects are some of {','.join(EFFECTS)}, got {text!r}")
    return names


def finite_float(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a number") from None
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"{text!r} is not a finite number")
    return value


def positive_float(text: str) -> float:
    value = finite_float(text)
    if value <= 0:
        raise argparse.ArgumentTypeError(f"must be positive, got {text}")
    return value


def non_negative_float(text: str) -> float:
    value = finite_float(text)
    if value < 0:
        raise argparse.ArgumentTypeError(f"must be >= 0, got {text}")
    return value


def angle(text: str) -> float:
    """A light's ``inputs:angle`` in degrees."""
    value = finite_float(text)
    if not 0.0 <= value <= 180.0:
        raise argparse.ArgumentTypeError(f"must be between 0 and 180 degrees, got {text}")
    return value


def add_rig_arguments(parser: argparse.ArgumentParser, stage_help: str) -> None:
    """STAGE, [RIG] and --dome: how ``check``, ``evaluate`` and ``render-check`` name a rig and its dome."""
    parser.add_argument("stage", help=stage_help)
    parser.add_argument("rig", nargs="?", help="the rig layer (default: STAGE with .lightcut.usda)")
    parser.add_argument("--dome", metavar="PATH", help="prim path of the dome")


def add_json_flag(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--json", action="store_true", help="print a JSON report on stdout")


def add_cache_flag(parser) -> None:
    """``--no-cache``: the dome's truths, choice of N and rigs computed anew, the cache neither read nor written."""
    parser.add_argument("--no-cache", dest="cache", action="store_false",
                        help="compute the dome's truths, the choice of N and the rigs anew instead of reusing them from the "
                        f"cache (the user's cache folder, e.g. ~/.cache/usdlightcut; {CACHE_VARIABLE}=DIR moves "
                        f"it, {CACHE_VARIABLE}=off turns it off)")
