"""Errors that the command line reports as one line and a documented exit code."""

from __future__ import annotations

import os

__all__ = ["BadInputError", "require_file", "EXIT_OK", "EXIT_INTERNAL", "EXIT_BAD_INPUT", "EXIT_STALE",
           "EXIT_TOLERANCE_MISSED", "EXIT_DIFFERENT", "EXIT_DIFF_INTERNAL"]

#: Exit codes of the ``usdlightcut`` commands, all of them here.
EXIT_OK = 0
EXIT_INTERNAL = 1  #: a bug of ours (one line; USDLIGHTCUT_DEBUG=1 adds the traceback)
EXIT_BAD_INPUT = 2  #: the input cannot be converted; one line names the problem
EXIT_STALE = 3  #: ``check``: the rig is missing or out of date
EXIT_TOLERANCE_MISSED = 5  #: ``--strict``: no N up to ``--max-n`` meets the tolerance
EXIT_DIFFERENT = 1  #: ``diff``: the rigs differ beyond the tolerances
EXIT_DIFF_INTERNAL = 4  #: ``diff``: an internal error (1 already means "different")


class BadInputError(Exception):
    """
    The user's input cannot be converted: a missing or unreadable file, a
    stage without a dome, an unsupported texture. The message is one line
    that names the problem and the file or prim it concerns.
    """


def require_file(path: str, what: str, name: str | None = None) -> None:
    """
    Raise unless ``path`` is a readable file; ``what`` says what it is
    ("stage", "texture") and ``name`` how to call it (default: ``path``).
    """
    name = path if name is None else name
    if os.path.isdir(path):
        raise BadInputError(f"{what} {name!r} is a directory, not a file")
    if os.path.exists(path) and not os.path.isfile(path):
        # Read, a FIFO or a device never ends: refuse it before anything opens it.
        raise BadInputError(f"{what} {name!r} is not a regular file (a FIFO, device or socket)")
    if not os.path.isfile(path):
        raise BadInputError(f"{what} file {name!r} does not exist")
    if not os.access(path, os.R_OK):
        raise BadInputError(f"{what} file {name!r} is not readable")
