"""
Writing output files safely
===========================

-   :func:`write_atomic`: a file appears whole or not at all (temporary file
    in the same directory, then ``os.replace``).
-   :func:`save_layer`, :func:`save_text`, :func:`save_bytes`: the outputs,
    atomically.
-   :func:`check_output`: before anything is written, refuse a path with the
    wrong extension, in a missing folder, or holding a file usdlightcut did
    not write (unless forced).
"""

from __future__ import annotations

import json
import os
import tempfile
from typing import Callable

from pxr import Sdf, Tf

from usdlightcut.errors import BadInputError
from usdlightcut.markers import JSON_FORMAT, LAYER_KEY, MAXSCRIPT_HEADER, PNG_SOFTWARE

__all__ = [
    "write_atomic",
    "save_layer",
    "save_text",
    "save_bytes",
    "check_output",
    "EXTENSIONS",
    "LAYER_EXTENSIONS",
]

LAYER_EXTENSIONS = (".usda", ".usdc", ".usd")

#: Accepted extensions of each kind of output.
EXTENSIONS = {
    "layer": LAYER_EXTENSIONS,
    "maxscript": (".ms",),
    "json": (".json",),
    "png": (".png",),
}



def write_atomic(path: str, write: Callable[[str], None]) -> None:
    """
    Call ``write(temporary_path)`` and move the result onto ``path``.

    The temporary file lives beside ``path`` (same file system, so the
    rename is atomic) and keeps its extension (USD picks formats by it). On
    any failure it is removed and ``path`` is untouched.
    """
    directory = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(directory):
        raise BadInputError(f"output directory {directory!r} does not exist")
    base, extension = os.path.splitext(os.path.basename(path))
    try:
        handle, temporary = tempfile.mkstemp(prefix=f".{base}.", suffix=f".tmp{extension}", dir=directory)
    except OSError as error:
        raise BadInputError(f"cannot write to {directory!r}: {error.strerror}") from None
    os.close(handle)
    try:
        write(temporary)
        # mkstemp makes the file private; give it the usual permissions.
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(temporary, 0o666 & ~umask)
        os.replace(temporary, path)
    except BaseException:
        if os.path.exists(temporary):
            os.unlink(temporary)
        raise


def _check_extension(path: str, kind: str) -> str:
    extension = os.path.splitext(path)[1].lower()
    if extension not in EXTENSIONS[kind]:
        raise BadInputError(
            f"output {path!r}: extension must be one of {', '.join(EXTENSIONS[kind])}"
        )
    return extension


def save_layer(layer: Sdf.Layer, path: str) -> None:
    """
    Save ``layer`` at ``path`` atomically; the extension picks the format
    (``.usda`` text, ``.usdc`` or ``.usd`` crate).
    """
    extension = _check_extension(path, "layer")

    def write(temporary: str) -> None:
        if extension == ".usda":
            with open(temporary, "w", encoding="utf-8", newline="\n") as stream:
                stream.write(layer.ExportToString())
            return
        try:
            ok = layer.Export(temporary, args={"format": "usdc"})
        except Tf.ErrorException as error:
            raise OSError(f"cannot write {path!r}: {error}") from None
        if not ok:
            raise OSError(f"cannot write {path!r}")

    write_atomic(path, write)


def save_bytes(data: bytes, path: str) -> None:
    """Write ``data`` at ``path`` atomically."""

    def write(temporary: str) -> None:
        with open(temporary, "wb") as stream:
            stream.write(data)

    write_atomic(path, write)


def save_text(text: str, path: str) -> None:
    """Write ``text`` (UTF-8, ``\\n`` line ends) at ``path`` atomically."""
    save_bytes(text.encode("utf-8"), path)


def _written_by_us(path: str, kind: str) -> bool:
    try:
        if kind == "layer":
            layer = Sdf.Layer.OpenAsAnonymous(path)
            return layer is not None and LAYER_KEY in dict(layer.customLayerData)
        if kind == "maxscript":
            with open(path, "r", encoding="utf-8", errors="replace") as stream:
                return stream.readline().startswith(MAXSCRIPT_HEADER)
        if kind == "json":
            with open(path, "r", encoding="utf-8") as stream:
                data = json.load(stream)
            return isinstance(data, dict) and data.get("format") == JSON_FORMAT
        if kind == "png":
            from PIL import Image

            with Image.open(path) as image:
                return image.info.get("Software") == PNG_SOFTWARE
    except (Tf.ErrorException, OSError, ValueError, ImportError):
        return False
    return False


def check_output(path: str, kind: str = "layer", *, force: bool = False) -> None:
    """
    Raise unless ``path`` can be written: an extension of ``kind``, an
    existing folder, and either no file yet, one usdlightcut wrote, or
    ``force``.
    """
    if os.path.isdir(path):
        raise BadInputError(f"output {path!r} is a directory")
    _check_extension(path, kind)
    directory = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(directory):
        raise BadInputError(f"output directory {directory!r} does not exist")
    if not os.path.exists(path) or force:
        return
    if not _written_by_us(path, kind):
        raise BadInputError(
            f"output {path!r} exists and was not written by usdlightcut; "
            "use --force to replace it"
        )
