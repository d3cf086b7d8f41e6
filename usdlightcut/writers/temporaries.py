"""
The temporary files of an output transaction: their names, and the stale ones
=============================================================================

Every output is first written to a temporary file beside its target,
recognisably named::

    .<name>.usdlightcut-<pid>-<host>-<random>.tmp<extension>

``<name>`` is the target's name without its extension, shortened so that the
whole fits the file system's limit on a name (``PC_NAME_MAX``, 255 bytes
where it cannot be asked); ``<pid>`` is the writing process, ``<host>`` 8
hex digits of its host name's hash, ``<random>`` 8 random hex digits; the
extension stays last because USD picks a layer's format by it. When USD
exports a crate layer it writes its own sibling of our temporary (the
temporary's name with the extension replaced by ``.XXXXXX``), which matches
the same pattern.

A run that was killed (SIGKILL, a power cut) leaves its temporaries behind.
:func:`remove_stale_temporaries` removes, from a folder about to receive
outputs, the temporaries of this pattern that are stale:

-   older than :data:`STALE_AGE` (one hour): a transaction holds its
    temporaries only while it writes its outputs, seconds even for a 16K map
    (every content is built before the first temporary is written), so an
    hour-old one belongs to a process that is dead or hung, whichever host;
-   or written on this host by a process that is no longer alive. The host
    is in the name because a folder on a network file system is shared by
    hosts whose pids mean nothing here: another host's fresh temporary is
    left alone. A pid reused by an unrelated process only delays the removal
    until the temporary is an hour old.

The temporaries of this process's open transactions are never stale.
"""

from __future__ import annotations

import hashlib
import os
import platform
import re
import secrets
import threading
import time

from usdlightcut.errors import BadInputError

__all__ = ["STALE_AGE", "name_limit", "checked_name", "temporary_name", "is_temporary",
           "remove_stale_temporaries", "held", "released"]

#: Seconds after which any temporary of ours is stale.
STALE_AGE = 3600.0

#: Where the name can be asked no limit (or the answer is nonsense), the
#: common one: ext4, XFS, APFS, NTFS.
DEFAULT_NAME_MAX = 255

#: 8 hex digits of this host's name: whose pids a temporary's pid is.
#: (platform.node(): the host name as socket.gethostname() gives it, without importing the socket module.)
HOST_TAG = hashlib.sha1(platform.node().encode("utf-8", "surrogateescape")).hexdigest()[:8]

_TEMPORARY = re.compile(
    r"\.(?s:.*)\.usdlightcut-(?P<pid>[0-9]+)-(?P<host>[0-9a-f]{8})-(?P<random>[0-9a-f]{8})\.tmp(\.[^./]*)?"
)

#: ``pid-host-random`` of the temporaries this process's open transactions hold.
_held: set[str] = set()
_held_lock = threading.Lock()


def name_limit(directory: str) -> int:
    """The longest file name (in bytes) ``directory``'s file system takes."""
    try:
        limit = os.pathconf(directory, "PC_NAME_MAX")
    except (OSError, ValueError, AttributeError):  # AttributeError: no pathconf (Windows)
        return DEFAULT_NAME_MAX
    return limit if isinstance(limit, int) and limit > 0 else DEFAULT_NAME_MAX


def _name_bytes(name: str, path: str) -> int:
    try:
        return len(os.fsencode(name))
    except UnicodeEncodeError:
        raise BadInputError(f"output {path!r}: the file system cannot encode its name") from None


def checked_name(path: str) -> int:
    """The name limit of ``path``'s folder, or BadInputError naming ``path`` when its name is longer."""
    limit = name_limit(os.path.dirname(os.path.abspath(path)))
    length = _name_bytes(os.path.basename(path), path)
    if length > limit:
        raise BadInputError(f"output {path!r}: file name too long ({length} bytes; the file system allows {limit})")
    return limit


def temporary_name(path: str, limit: int, reserve: int = 0) -> tuple[str, str]:
    """
    A fresh temporary's name for the target ``path`` within ``limit`` bytes
    less ``reserve`` (room a writer needs for siblings of its own), and its
    tag ``pid-host-random``.
    """
    stem, extension = os.path.splitext(os.path.basename(path))
    tag = f"{os.getpid()}-{HOST_TAG}-{secrets.token_hex(4)}"
    suffix = f".usdlightcut-{tag}.tmp{extension}"
    room = limit - reserve - _name_bytes("." + suffix, path)
    if room < 0:
        raise BadInputError(f"output {path!r}: file name too long (its extension leaves no room for a temporary)")
    while _name_bytes(stem, path) > room:  # by characters: a multi-byte one is never cut in half
        stem = stem[:-1]
    return f".{stem}{suffix}", tag


def is_temporary(name: str) -> bool:
    """Whether ``name`` is one of our temporaries (or USD's sibling of one)."""
    return _TEMPORARY.fullmatch(name) is not None


def held(tag: str) -> None:
    """The temporary ``tag`` belongs to an open transaction of this process: never stale."""
    with _held_lock:
        _held.add(tag)


def released(tag: str) -> None:
    """The temporary ``tag`` is gone (renamed or removed)."""
    with _held_lock:
        _held.discard(tag)


def _alive(pid: int) -> bool:
    """Whether process ``pid`` of this host runs; where it cannot be asked safely, yes."""
    if os.name == "nt":  # os.kill would terminate it: only the age decides there
        return True
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except OSError:  # PermissionError: alive, another user's
        return True
    return True


def _stale(match: re.Match, entry: os.DirEntry, now: float) -> bool:
    tag = f"{match['pid']}-{match['host']}-{match['random']}"
    with _held_lock:
        if tag in _held:
            return False
    try:
        if now - entry.stat(follow_symlinks=False).st_mtime > STALE_AGE:
            return True
    except OSError:  # already gone
        return False
    if match["host"] != HOST_TAG:
        return False
    pid = int(match["pid"])
    # This process's own, not held: left by one of its earlier transactions.
    return pid == os.getpid() or not _alive(pid)


def remove_stale_temporaries(directory: str) -> list[str]:
    """
    Remove the stale temporaries of ours in ``directory`` (see the module's
    rule); the paths removed. What cannot be listed or removed (another run
    removed it first, no permission) is left without complaint: a leftover
    never costs a conversion.
    """
    removed = []
    now = time.time()
    try:
        entries = os.scandir(directory)
    except OSError:
        return removed
    with entries:
        for entry in entries:
            match = _TEMPORARY.fullmatch(entry.name)
            if match is None or not entry.is_file(follow_symlinks=False) or not _stale(match, entry, now):
                continue
            try:
                os.unlink(entry.path)
            except OSError:
                continue
            removed.append(entry.path)
    return removed
