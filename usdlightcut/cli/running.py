"""
How a command runs: every failure as one line and an exit code, output on a stdout that may close
=================================================================================================

Each command module describes itself as one :class:`Command`; the package
(:func:`usdlightcut.cli.build_parser`) makes it a subparser and runs its work
:func:`guarded`.
"""

from __future__ import annotations

import argparse
import os
import signal
import sys
import traceback
from dataclasses import dataclass
from typing import Callable

from usdlightcut.cli.formatting import json_text
from usdlightcut.errors import EXIT_BAD_INPUT, EXIT_INTERNAL, EXIT_OK, BadInputError

__all__ = ["Command", "guarded", "print_out", "report_command"]


@dataclass(frozen=True)
class Command:
    """One command of ``usdlightcut``: its name, its line in ``usdlightcut --help``, its arguments, its work."""

    name: str
    summary: str
    description: str
    add_arguments: Callable[[argparse.ArgumentParser], None]
    work: Callable[[argparse.Namespace], int]  #: the exit code, or an exception that :func:`guarded` reports
    internal: int = EXIT_INTERNAL  #: the exit code of a bug
    prog: str | None = None  #: as its usage and errors name it; default ``usdlightcut NAME``

    def run(self, arguments: argparse.Namespace) -> int:
        return guarded(lambda: self.work(arguments), self.internal)


def report_command(measure: Callable[[argparse.Namespace], dict], text: Callable[[dict], str], **command) -> Command:
    """
    A :class:`Command` whose work is a report: ``measure(arguments)``, printed as
    ``text(report)`` or, with ``--json``, as JSON; made at all, it is a success.
    """
    def work(arguments: argparse.Namespace) -> int:
        report = measure(arguments)
        print_out(json_text(report) if arguments.json else text(report))
        return EXIT_OK

    return Command(work=work, **command)


def guarded(work: Callable[[], int], internal: int = EXIT_INTERNAL) -> int:
    """Run ``work()`` with the command line's error handling; ``internal``: the exit code of a bug."""
    try:
        return work()
    except BadInputError as error:
        print(f"usdlightcut: error: {error}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except KeyboardInterrupt:
        return 128 + signal.SIGINT  # what a shell reports for a process stopped by Ctrl-C
    except Exception as error:  # noqa: BLE001 - the one place that turns bugs into exit 1
        if os.environ.get("USDLIGHTCUT_DEBUG"):
            traceback.print_exc()
        message = " ".join(str(error).split()) or "no message"
        print(f"usdlightcut: internal error: {type(error).__name__}: {message}", file=sys.stderr)
        return internal


def print_out(text: str) -> None:
    """Print on stdout; a reader that went away (``| head``) or a closed stdout (``>&-``) is not an error."""
    if sys.stdout is None:
        return
    try:
        print(text)
        sys.stdout.flush()
    except BrokenPipeError:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
