"""
The ``--sublayer`` wrapper: a stage that sublayers the rig over its source
=========================================================================

Its sublayers are paths relative to the wrapper, so that the three files
move together. Spaces, ``@``, ``[``, ``]``, ``#``, quotes and non-ASCII
letters in the names need nothing (Sdf quotes an asset path with ``@@@``
where it holds ``@``; a package path needs a final ``]``, which a layer's
name ending in its extension never has). A ``\\`` is a legal character of a
POSIX file name, but USD reads one in the wrapper's own path as a folder
separator when it anchors the sublayers: the paths are then made relative
to the folder USD sees (``../a\\b.usda`` from ``a\\b.lit.usda``), and checked
with USD's resolver to lead to the right files. A control character (tab,
newline) cannot be in an asset path at all: refused, with one line.
"""

from __future__ import annotations

import os

from pxr import Ar, Sdf

from usdlightcut.errors import BadInputError
from usdlightcut.paths import portable_path
from usdlightcut.usd.layer import set_metadata

__all__ = ["build_wrapper_layer", "sublayer_path"]

#: Stage metadata a wrapper stage copies from the source's root layer, so
#: that composing through it changes nothing but the lighting.
STAGE_METADATA = (
    "defaultPrim",
    "upAxis",
    "metersPerUnit",
    "startTimeCode",
    "endTimeCode",
    "timeCodesPerSecond",
    "framesPerSecond",
)


def build_wrapper_layer(
    source_layer: Sdf.Layer, source_path: str, rig_path: str, wrapper_path: str
) -> Sdf.Layer:
    """
    A root layer that sublayers the rig over the source stage, both by paths
    relative to the wrapper, with the source's stage metadata copied.
    """
    extension = os.path.splitext(wrapper_path)[1].lstrip(".") or "usda"
    layer = Sdf.Layer.CreateAnonymous(f"wrapper.{extension}")
    layer.subLayerPaths.append(sublayer_path(rig_path, wrapper_path))
    layer.subLayerPaths.append(sublayer_path(source_path, wrapper_path))
    root = source_layer.pseudoRoot
    for key in STAGE_METADATA:
        if root.HasInfo(key):
            layer.pseudoRoot.SetInfo(key, root.GetInfo(key))
    layer.documentation = "The source stage lit by its usdlightcut rig."
    set_metadata(layer, {"role": "wrapper"})
    return layer


def _same_file(one: str, other: str) -> bool:
    return os.path.normcase(os.path.normpath(one)) == os.path.normcase(os.path.normpath(other))


def sublayer_path(path: str, wrapper_path: str) -> str:
    """
    ``path`` as a sublayer of the layer at ``wrapper_path``: relative to it,
    with forward slashes, as USD finds it from there.

    Raises
    ------
    BadInputError
        When no relative asset path leads USD from the wrapper to ``path``
        (a control character on the way, a ``\\`` it reads otherwise).
    """
    wanted, anchor = os.path.abspath(path), os.path.abspath(wrapper_path)
    folders = [os.path.dirname(anchor)]
    if "\\" in anchor and os.sep == "/":
        # The folder USD anchors at: the wrapper's path with each "\\" read as a separator.
        folders.append(os.path.dirname(anchor.replace("\\", "/")))
    resolver = Ar.GetResolver()
    for folder in folders:
        relative = portable_path(wanted, folder, anchored=True)
        control = next((character for character in relative if ord(character) < 32 or ord(character) == 127), None)
        if control is not None:
            raise BadInputError(f"--sublayer: the wrapper cannot name {path!r}: it holds the control character "
                                f"{control!r}, which no USD asset path can; rename it or write no wrapper")
        if len(folders) == 1:
            # Nothing USD reads specially: the plain relative path, unverified, so that a studio's
            # own resolver (which may name files otherwise) is not second-guessed.
            return relative
        if _same_file(resolver.CreateIdentifier(relative, Ar.ResolvedPath(anchor)), wanted):
            return relative
    raise BadInputError(f"--sublayer: USD cannot find {path!r} from the wrapper {wrapper_path!r} by a relative path "
                        "(it reads a '\\' in the wrapper's path as a separator); rename them or write no wrapper")
