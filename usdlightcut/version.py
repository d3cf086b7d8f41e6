"""
The package version, recorded in every layer usdlightcut writes, and the
digest of its code, which every cache entry is keyed by.
"""

from __future__ import annotations

import functools
import hashlib
import os

__all__ = ["__version__", "code_digest"]

__version__ = "0.1.0"


@functools.lru_cache(maxsize=1)
def code_digest() -> str:
    """
    SHA-256 of the package's own Python files (names and bytes, in sorted
    order): a cache entry made by other code, even an edited checkout of the
    same version, is never read back.

    Examples
    --------
    >>> len(code_digest()), code_digest() == code_digest()
    (64, True)
    """
    root = os.path.dirname(os.path.abspath(__file__))
    digest = hashlib.sha256(__version__.encode())
    for folder, folders, files in os.walk(root):
        folders[:] = sorted(name for name in folders if name != "__pycache__")
        for name in sorted(files):
            if name.endswith(".py"):
                path = os.path.join(folder, name)
                digest.update(os.path.relpath(path, root).replace(os.sep, "/").encode() + b"\0")
                with open(path, "rb") as file:
                    digest.update(file.read() + b"\0")
    return digest.hexdigest()
