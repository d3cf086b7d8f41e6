"""
A store of named numpy arrays across runs: :class:`ArrayCache`
===============================================================

What a dome costs to prepare (its truths, its rigs) depends only on
the dome, so a re-run, ``check``, ``publish`` or another shot lit by the same
HDRI can read it back instead. This module knows nothing of domes: it keeps
named arrays under a *kind* (``"truth"``) and a *key*, a dict of JSON
values (the dome's hash, the parameters, and the release and algorithm that
computed them: below the package, the cache adds no version of it), in one
folder (:func:`cache_folder`). :func:`open_cache` is the cache a conversion
uses.

- An entry's file is named by the sha256 of its canonical key (sorted JSON
  of the kind, the key and :data:`FORMAT_VERSION`, :func:`key_text`). It is
  written to a temporary of its own in the same folder, then renamed over
  (``os.replace``, atomic on one file system): a reader opens a whole entry
  or none, and two writers of one entry both succeed, the last one's kept.
- Every entry carries a sha256 of its bytes, its key among them; a
  truncated, tampered, unreadable or misnamed entry is a miss (and
  removed), never an error: a conversion never fails because of its cache.
  Arrays are raw bytes of boolean and numeric dtypes, checked against the
  header; nothing is unpickled (a format of our own rather than ``.npz``:
  one checksum over one read, no zip to parse before it is verified).
- After a put, the least recently used entries (file mtime; a hit touches
  it) are removed until our files hold at most ``max_bytes``; a reader that
  loses its entry to an eviction gets a miss (POSIX keeps an open file's
  bytes; Windows refuses to remove it, and the next eviction tries again).
- A folder that cannot be created or written disables the cache
  (:attr:`ArrayCache.enabled` says so); so does ``ArrayCache(None)``.

The file format, integers little-endian: :data:`MAGIC`; the header's length
(8 bytes); the header, UTF-8 JSON ``{"format", "key", "arrays": [{"name",
"dtype", "shape", "offset", "nbytes"}]}`` padded with spaces so that the
payload starts 64-byte aligned; the payload, each array's C-order bytes at
its offset from the payload's start (64-byte aligned); the sha256 of
everything before it (32 bytes).

Examples
--------
>>> import tempfile
>>> folder = tempfile.TemporaryDirectory()
>>> cache = ArrayCache(folder.name)
>>> cache.put("table", {"dome": "abc"}, {"sums": np.arange(6.0).reshape(2, 3)})
True
>>> cache.get("table", {"dome": "abc"})["sums"]
array([[0., 1., 2.],
       [3., 4., 5.]])
>>> cache.get("table", {"dome": "other"}) is None
True
>>> ArrayCache(None).enabled, ArrayCache(None).get("table", {"dome": "abc"})
(False, None)
>>> folder.cleanup()
"""

from __future__ import annotations

import contextlib
import hashlib
import json
import math
import os
import re
import tempfile
import time
from collections.abc import Mapping

import numpy as np
import platformdirs

__all__ = ["ArrayCache", "cache_folder", "open_cache", "key_text", "CACHE_VARIABLE", "DEFAULT_MAX_BYTES",
           "FORMAT_VERSION", "MAGIC"]

#: The environment variable that moves the cache: a folder, or ``off``.
CACHE_VARIABLE = "USDLIGHTCUT_CACHE"

#: The folder's bound, for the truths and rigs of many domes.
DEFAULT_MAX_BYTES = 2 * 2**30

#: The layout of an entry and of its key; a new layout misses every old entry.
FORMAT_VERSION = 1

#: The first bytes of every entry.
MAGIC = b"usdlightcut-arrays\n"

#: The dtype kinds an entry holds: booleans and numbers, never objects.
_KINDS = "biufc"
_ALIGN = 64
_SUFFIX = ".arrays"
_DIGEST = 32
_NAME = re.compile(r"^[A-Za-z0-9_-]+$")
_ENTRY = re.compile(r"^[A-Za-z0-9_-]+\.[0-9a-f]{64}" + re.escape(_SUFFIX) + "$")
_TEMPORARY = re.compile(r"^\.[A-Za-z0-9_-]+\.[0-9a-f]{64}\..+\.tmp$")
#: A temporary older than this is a killed writer's: an entry takes seconds to write.
_STALE_SECONDS = 3600.0


def cache_folder(environ: Mapping[str, str] = os.environ) -> str | None:
    """
    The folder of the cache: ``USDLIGHTCUT_CACHE`` when set (``off`` turns
    the cache off: None; empty is unset), else the user's cache folder as
    :func:`platformdirs.user_cache_dir` knows it for this system
    (``$XDG_CACHE_HOME/usdlightcut``, by default ``~/.cache/usdlightcut``, on
    Linux; ``~/Library/Caches/usdlightcut`` on macOS;
    ``%LOCALAPPDATA%\\usdlightcut\\Cache`` on Windows).

    Examples
    --------
    >>> cache_folder({"USDLIGHTCUT_CACHE": "/scratch/lightcut"})
    '/scratch/lightcut'
    >>> cache_folder({"USDLIGHTCUT_CACHE": "off"}) is None
    True
    """
    value = environ.get(CACHE_VARIABLE, "").strip()
    if value.lower() == "off":
        return None
    if value:
        # Absolute now: a later chdir must not move the cache mid-run.
        return os.path.abspath(os.path.expanduser(value))
    return platformdirs.user_cache_dir("usdlightcut", appauthor=False)


def open_cache(enabled: bool = True, *, environ: Mapping[str, str] = os.environ,
               max_bytes: int = DEFAULT_MAX_BYTES) -> ArrayCache:
    """
    The cache a conversion uses: in :func:`cache_folder`, disabled when not
    ``enabled`` (``--no-cache``), when turned off or when the folder is unusable.

    Examples
    --------
    >>> open_cache(False).enabled, open_cache(environ={"USDLIGHTCUT_CACHE": "off"}).enabled
    (False, False)
    """
    return ArrayCache(cache_folder(environ) if enabled else None, max_bytes=max_bytes)


def key_text(kind: str, key: Mapping) -> str:
    """
    The canonical text of an entry's key: sorted JSON of the kind, the key
    and :data:`FORMAT_VERSION`; its sha256 names the entry's file.

    Raises
    ------
    ValueError
        ``kind`` is not a word of letters, digits, ``-`` and ``_``, or the
        key holds a NaN or infinity.
    TypeError
        The key holds a value JSON cannot write.

    Examples
    --------
    >>> key_text("truth", {"b": 1, "a": [0.5, "x"]}) == key_text("truth", {"a": (0.5, "x"), "b": 1})
    True
    """
    if not isinstance(kind, str) or not _NAME.match(kind):
        raise ValueError(f"a cache kind is a word of letters, digits, - and _, not {kind!r}")
    whole = {"kind": kind, "key": dict(key), "format": FORMAT_VERSION}
    return json.dumps(whole, sort_keys=True, separators=(",", ":"), ensure_ascii=True, allow_nan=False)


class ArrayCache:
    """
    Named arrays kept in ``folder`` across runs, at most ``max_bytes`` of them
    (:data:`DEFAULT_MAX_BYTES`); ``folder=None`` is a disabled cache (every
    get a miss, every put nothing). ``hits``, ``misses`` and ``rejected``
    (entries that failed their checks, also misses) count this object's
    lookups in its folder.

    Examples
    --------
    >>> import tempfile
    >>> folder = tempfile.TemporaryDirectory()
    >>> cache = ArrayCache(folder.name, max_bytes=2**20)
    >>> cache.put("truth", {"dome": "abc", "normals": 96}, {"E": np.ones((96, 3), np.float32)})
    True
    >>> found = cache.get("truth", {"dome": "abc", "normals": 96})
    >>> found["E"].dtype, found["E"].shape, (cache.hits, cache.misses)
    (dtype('float32'), (96, 3), (1, 0))
    >>> folder.cleanup()
    """

    def __init__(self, folder: str | None, *, max_bytes: int = DEFAULT_MAX_BYTES):
        if isinstance(max_bytes, bool) or not isinstance(max_bytes, int) or max_bytes < 0:
            raise ValueError(f"max_bytes must be a whole number of bytes >= 0, got {max_bytes!r}")
        self.max_bytes = max_bytes
        self.hits = self.misses = self.rejected = 0
        self.folder = folder if folder is not None and _usable(folder) else None

    def __repr__(self) -> str:
        return f"ArrayCache({self.folder!r}, max_bytes={self.max_bytes})"

    @property
    def enabled(self) -> bool:
        """Whether this cache reads and writes a folder."""
        return self.folder is not None

    def path(self, kind: str, key: Mapping) -> str | None:
        """The file of the entry ``(kind, key)``, or None when disabled."""
        return self._file(kind, key_text(kind, key))

    def _file(self, kind: str, text: str) -> str | None:
        # Called after key_text, even when disabled: --no-cache must not hide a bad key.
        if self.folder is None:
            return None
        return os.path.join(self.folder, f"{kind}.{hashlib.sha256(text.encode('ascii')).hexdigest()}{_SUFFIX}")

    def get(self, kind: str, key: Mapping) -> dict[str, np.ndarray] | None:
        """
        The arrays stored under ``(kind, key)`` (writable, on one buffer
        read once), or None: not stored, disabled, or an entry that fails
        its checks, which is then removed.

        Raises
        ------
        ValueError, TypeError
            A bad kind or key (:func:`key_text`): a bug of the caller's,
            not of the cache's folder.
        """
        text = key_text(kind, key)
        path = self._file(kind, text)
        if path is None:
            return None
        try:
            with open(path, "rb") as file:
                opened = os.fstat(file.fileno())
                arrays = _decoded(_read_all(file, opened.st_size), text)
        except OSError:  # absent, evicted meanwhile, unreadable: a miss
            self.misses += 1
            return None
        if arrays is None:
            self.misses += 1
            self.rejected += 1
            _remove_if_same(path, opened)  # closed first: Windows removes no open file
            return None
        self.hits += 1
        _touch(path)
        return arrays

    def put(self, kind: str, key: Mapping, arrays: Mapping[str, np.ndarray]) -> bool:
        """
        Store ``arrays`` under ``(kind, key)``, replacing any entry there,
        then evict down to ``max_bytes``. False when nothing was stored:
        disabled, an entry larger than the bound, or a write that failed
        (a full disk): never an error.

        Raises
        ------
        ValueError
            An array of objects, strings, dates or records (only booleans
            and numbers are stored).
        ValueError, TypeError
            A bad kind or key (:func:`key_text`).
        """
        text = key_text(kind, key)
        pieces = _encoded(text, arrays)
        path = self._file(kind, text)
        if path is None or sum(len(piece) for piece in pieces) + _DIGEST > self.max_bytes:
            return False
        handle, temporary = None, None
        try:
            # A temporary of this writer's own: concurrent writers never share one.
            stem = os.path.basename(path)[:-len(_SUFFIX)]
            handle, temporary = tempfile.mkstemp(dir=self.folder, prefix=f".{stem}.", suffix=".tmp")
            with os.fdopen(handle, "wb") as file:
                handle, digest = None, hashlib.sha256()
                for piece in pieces:  # hashed as written: one pass over the arrays
                    digest.update(piece)
                    file.write(piece)
                file.write(digest.digest())
            # mkstemp's 0o600 would hide the entry from the others of a shared USDLIGHTCUT_CACHE;
            # the default folder is private (0o700) anyway.
            os.chmod(temporary, 0o644)
            os.replace(temporary, path)
            temporary = None
        except OSError:
            return False
        finally:
            if handle is not None:
                os.close(handle)
            if temporary is not None:
                _remove(temporary)
        self.evict()
        return True

    def evict(self) -> None:
        """Remove the least recently used entries until at most ``max_bytes`` remain, and stale temporaries."""
        if self.folder is None:
            return
        entries, now = [], time.time()
        try:
            with os.scandir(self.folder) as found:
                for item in found:
                    try:
                        if _ENTRY.match(item.name):
                            stat = item.stat(follow_symlinks=False)
                            entries.append((stat.st_mtime_ns, item.name, stat.st_size))
                        elif _TEMPORARY.match(item.name) and now - item.stat().st_mtime > _STALE_SECONDS:
                            _remove(item.path)
                    except OSError:  # gone meanwhile
                        continue
        except OSError:
            return
        total = sum(size for _, _, size in entries)
        for _, name, size in sorted(entries):
            if total <= self.max_bytes:
                break
            # Another process may have removed it, or still read it (POSIX keeps its bytes).
            _remove(os.path.join(self.folder, name))
            total -= size


def _usable(folder: str) -> bool:
    """Whether ``folder`` exists (created, private, if need be) and this process can write in it."""
    try:
        os.makedirs(folder, mode=0o700, exist_ok=True)
    except OSError:  # a file in the way, no permission
        return False
    return os.path.isdir(folder) and os.access(folder, os.W_OK | os.X_OK)


def _encoded(text: str, arrays: Mapping[str, np.ndarray]) -> list:
    """The pieces of an entry's file before its checksum, in order: magic, length, header, payload."""
    described, payload, offset = [], [], 0
    for name, value in arrays.items():
        array = np.asarray(value, order="C")  # (ascontiguousarray would make a 0-d array 1-d)
        if not isinstance(name, str) or array.dtype.kind not in _KINDS or array.dtype.fields is not None:
            raise ValueError(f"a cache stores arrays of booleans and numbers by name, not {name!r}: {array.dtype}")
        padding = -offset % _ALIGN
        payload += [b"\0" * padding, memoryview(array.reshape(-1).view(np.uint8))] if array.size else [b"\0" * padding]
        offset += padding
        described.append({"name": name, "dtype": array.dtype.str, "shape": list(array.shape),
                          "offset": offset, "nbytes": array.nbytes})
        offset += array.nbytes
    header = json.dumps({"format": FORMAT_VERSION, "key": text, "arrays": described},
                        separators=(",", ":")).encode("utf-8")
    start = len(MAGIC) + 8 + len(header)
    header += b" " * (-start % _ALIGN)  # the payload starts aligned
    return [MAGIC, len(header).to_bytes(8, "little"), header, *payload]


def _read_all(file, size: int) -> bytearray:
    """The whole file in one mutable buffer: arrays on it are writable without a copy."""
    data = bytearray(size)
    view, done = memoryview(data), 0
    while done < len(data):
        count = file.readinto(view[done:])
        if not count:
            raise OSError("the entry shrank while it was read")
        done += count
    return data


def _decoded(data: bytearray, text: str) -> dict[str, np.ndarray] | None:
    """The arrays of an entry's bytes, or None if anything about them is wrong (never an exception)."""
    fixed = len(MAGIC) + 8
    if len(data) < fixed + _DIGEST or not data.startswith(MAGIC):
        return None
    view = memoryview(data)
    if hashlib.sha256(view[:-_DIGEST]).digest() != bytes(view[-_DIGEST:]):
        return None  # truncated, appended to, or a byte changed
    length = int.from_bytes(data[len(MAGIC):fixed], "little")
    start, end = fixed + length, len(data) - _DIGEST
    try:
        header = json.loads(bytes(view[fixed:start]).decode("utf-8"))
        if start > end or header["format"] != FORMAT_VERSION or header["key"] != text:
            return None  # another layout, or another key's file under this name
        arrays = {}
        for entry in header["arrays"]:
            dtype, shape = np.dtype(entry["dtype"]), tuple(int(n) for n in entry["shape"])
            offset, nbytes = start + int(entry["offset"]), int(entry["nbytes"])
            if (dtype.kind not in _KINDS or dtype.fields is not None or min(shape, default=0) < 0
                    or nbytes != math.prod(shape) * dtype.itemsize or not start <= offset <= offset + nbytes <= end):
                return None
            arrays[str(entry["name"])] = np.frombuffer(data, dtype, math.prod(shape), offset).reshape(shape)
        return arrays
    except (ValueError, TypeError, KeyError, AttributeError, OverflowError, RecursionError):
        return None


def _remove_if_same(path: str, opened: os.stat_result) -> None:
    """Remove the bad entry read, unless another writer's replaced it meanwhile."""
    with contextlib.suppress(OSError):
        now = os.stat(path)
        if (now.st_ino, now.st_dev, now.st_mtime_ns) == (opened.st_ino, opened.st_dev, opened.st_mtime_ns):
            os.remove(path)


def _remove(path: str) -> None:
    with contextlib.suppress(OSError):  # gone already, or held open (Windows): the next eviction tries again
        os.remove(path)


def _touch(path: str) -> None:
    """Mark an entry used: eviction goes by mtime (atime is often not kept)."""
    with contextlib.suppress(OSError):  # a read-only file still serves
        os.utime(path)
