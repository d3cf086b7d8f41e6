"""
Diagnostics of the C++ libraries underneath.

OpenEXR reports a corrupt chunk on file descriptor 2 (its core library) or
1 (its Python binding: "Warning: Exception raised reading pixel data …") and
still returns a partly empty file; USD prints composition warnings on 2. Our
users must get one line from us, not the libraries' own, so the calls that
may print are wrapped in :func:`captured_stderr` and what they said is
turned into our messages.
"""

from __future__ import annotations

import contextlib
import os
import sys
import tempfile

__all__ = ["captured_stderr"]


def _flush() -> None:
    """Flush Python's stdout and stderr, unless they are closed (``usdlightcut … >&-`` makes them None)."""
    for stream in (sys.stdout, sys.stderr):
        if stream is not None:
            stream.flush()


@contextlib.contextmanager
def captured_stderr(lines: list[str], descriptors: tuple[int, ...] = (2,)):
    """
    Append to ``lines`` whatever is written meanwhile to the file
    ``descriptors`` (stderr by default; ``(1, 2)`` for stdout too).
    """
    _flush()
    saved = []
    try:
        with tempfile.TemporaryFile() as sink:
            for descriptor in descriptors:
                try:
                    saved.append((descriptor, os.dup(descriptor)))
                except OSError:  # not open: nothing to capture there
                    continue
                os.dup2(sink.fileno(), descriptor)
            try:
                yield
            finally:
                _flush()
                for descriptor, copy in saved:
                    os.dup2(copy, descriptor)
                    os.close(copy)
                saved.clear()
                sink.seek(0)
                lines.extend(sink.read().decode("utf-8", "replace").splitlines())
    finally:
        for descriptor, copy in saved:  # only if setting up failed half-way
            os.dup2(copy, descriptor)
            os.close(copy)
