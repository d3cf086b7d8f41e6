"""
The command line: ``usdlightcut [COMMAND] …``, a thin layer over the package
============================================================================

One module per command (:mod:`~usdlightcut.cli.convert`, :mod:`~usdlightcut.cli.check`,
:mod:`~usdlightcut.cli.diff`, :mod:`~usdlightcut.cli.evaluate`,
:mod:`~usdlightcut.cli.render_check`), each with its parser and its ``run``;
the shared argument types in :mod:`~usdlightcut.cli.arguments`, the text and
JSON they print in :mod:`~usdlightcut.cli.formatting`, the error handling in
:mod:`~usdlightcut.cli.running`. The conversion is the default command:
``usdlightcut STAGE`` is ``usdlightcut convert STAGE``.

Exit codes (:mod:`usdlightcut.errors`): 0 success, 1 internal error, 2 bad
input (one line on stderr; nothing is written), 5 with ``--strict`` when
``-n auto`` misses its tolerance (the best rig is written); ``check``: 3
stale or missing; ``diff``: 1 beyond tolerance, 4 internal error;
``evaluate`` and ``render-check``: as the conversion. ``USDLIGHTCUT_DEBUG=1``
adds the traceback of an internal error.
"""

from __future__ import annotations

import argparse
import sys

from usdlightcut.cli import check, convert, diff, evaluate, plugin_path, render_check
from usdlightcut.cli.arguments import Parser
from usdlightcut.errors import (
    EXIT_BAD_INPUT,
    EXIT_DIFF_INTERNAL,
    EXIT_DIFFERENT,
    EXIT_INTERNAL,
    EXIT_OK,
    EXIT_STALE,
    EXIT_TOLERANCE_MISSED,
)
from usdlightcut.version import __version__

__all__ = ["main", "build_parser"]

#: The commands, as ``usdlightcut --help`` lists them; the first is the default.
COMMANDS = (convert.COMMAND, check.COMMAND, diff.COMMAND, evaluate.COMMAND, render_check.COMMAND, plugin_path.COMMAND)

#: What ``usdlightcut`` itself takes before a command; any other first word starts a conversion.
OWN_OPTIONS = ("-h", "--help", "--version")


def build_parser() -> argparse.ArgumentParser:
    """The parser of ``usdlightcut COMMAND …``; each command's parser is its subparser."""
    parser = Parser(
        prog="usdlightcut",
        usage=f"%(prog)s [{COMMANDS[0].name}] STAGE [options]\n"
        f"       %(prog)s {{{','.join(command.name for command in COMMANDS[1:])}}} ...",
        description="Replace a USD DomeLight by DistantLights cut from its HDR environment, in a new layer. "
        "Each command has its own --help (usdlightcut convert --help: the conversion's options).",
        epilog=f"Exit codes: {EXIT_OK} success, {EXIT_BAD_INPUT} bad input (one line on stderr), {EXIT_INTERNAL} "
        f"internal error (USDLIGHTCUT_DEBUG=1 adds the traceback); {EXIT_TOLERANCE_MISSED} with --strict when "
        f"-n auto misses its tolerance; check: {EXIT_STALE} stale or missing; diff: {EXIT_DIFFERENT} different, "
        f"{EXIT_DIFF_INTERNAL} internal error.",
    )
    parser.add_argument("--version", action="version", version=f"usdlightcut {__version__}")
    # prog: the commands' own usage lines start "usdlightcut check", not with the two-line usage above.
    commands = parser.add_subparsers(title="commands", prog="usdlightcut")
    for command in COMMANDS:
        subparser = commands.add_parser(command.name, prog=command.prog, help=command.summary,
                                        description=command.description)
        command.add_arguments(subparser)
        subparser.set_defaults(command=command, parser=subparser)
    return parser


def _with_command(argv: list[str]) -> list[str]:
    """``usdlightcut STAGE …`` is ``usdlightcut convert STAGE …``."""
    names = {command.name for command in COMMANDS}
    if argv and (argv[0] in names or argv[0] in OWN_OPTIONS):
        return argv
    return [COMMANDS[0].name, *argv]


def main(argv: list[str] | None = None) -> int:
    """Run ``usdlightcut`` on ``argv`` (default: ``sys.argv[1:]``); the exit code. ``--help`` and usage errors exit."""
    argv = sys.argv[1:] if argv is None else list(argv)
    arguments, unknown = build_parser().parse_known_args(_with_command(argv))
    if unknown:  # said by the command's own parser, whose --help lists what it takes
        arguments.parser.error(f"unrecognized arguments: {' '.join(unknown)}")
    return arguments.command.run(arguments)
