"""
Stage reading
=============

-   :func:`open_stage`: open any stage USD can open, errors as one line.
-   :func:`local_opinions`, :func:`local_active_opinion`: what the stage's
    own layers author on a prim (opinions that beat any variant).
-   :func:`read_texture_bytes`: the texture's bytes where it is not a plain
    file (inside a usdz package, or behind a custom asset resolver).

The dome itself is read by :mod:`usdlightcut.usd.dome`. This module knows
USD and nothing of the median cut.
"""

from __future__ import annotations

import os
import re
import sys

from pxr import Ar, Tf, Usd

from usdlightcut.diagnostics import captured_stderr
from usdlightcut.errors import BadInputError, require_file

__all__ = [
    "open_stage",
    "read_texture_bytes",
    "local_opinions",
    "local_active_opinion",
    "tf_error_summary",
]


def tf_error_summary(error: BaseException) -> str:
    """The most specific message of a ``Tf.ErrorException``, as one line."""
    messages = re.findall(r" : '(.*?)'\s*(?=\n|$)", str(error), flags=re.S)
    text = messages[0] if messages else str(error)
    return " ".join(text.split())


def _usd_warnings(lines: list[str]) -> list[str]:
    """USD's ``Warning: in F at line L of FILE -- message`` lines, as messages."""
    messages = []
    for line in lines:
        if line.startswith("Warning:"):
            text = line.split(" -- ", 1)[-1]
            # Drop the "(recomposing stage on stage @…@ <0x…>)" tail.
            text = re.sub(r"\s*\(recomposing stage.*$", "", text)
            messages.append(" ".join(text.split()))
    return messages


def open_stage(path: str, warnings: list[str] | None = None) -> Usd.Stage:
    """
    Open a stage (usda, usdc, usdz; sublayers and references composed).

    Parameters
    ----------
    path
        The stage's file.
    warnings
        If given, USD's composition warnings (a missing sublayer or
        reference …) are appended to it instead of going to stderr.

    Raises
    ------
    BadInputError
        The file is missing, a directory, or USD cannot open it.
    """
    require_file(path, "stage")
    printed: list[str] = []
    try:
        with captured_stderr(printed):
            stage = Usd.Stage.Open(path)
    except Tf.ErrorException as error:
        raise BadInputError(
            f"cannot open stage {path!r}: {tf_error_summary(error)}"
        ) from None
    finally:
        if warnings is not None:
            warnings.extend(_usd_warnings(printed))
        else:
            if sys.stderr is not None:  # closed (``2>&-``): nothing to tell
                sys.stderr.write("".join(line + "\n" for line in printed))
    if stage is None:
        raise BadInputError(f"cannot open stage {path!r}")
    return stage


def local_opinions(stage: Usd.Stage, path: str, names) -> list[str]:
    """
    The attributes among ``names`` of the prim at ``path`` that have a value
    authored in the stage's own layer stack (these beat any variant).
    """
    prim = stage.GetPrimAtPath(path)
    layers = {layer.identifier for layer in stage.GetLayerStack(includeSessionLayers=True)}
    found = []
    for name in names:
        attribute = prim.GetAttribute(name)
        if not attribute:
            continue
        for spec in attribute.GetPropertyStack(Usd.TimeCode.Default()):
            if spec.layer.identifier in layers and (
                spec.HasDefaultValue() or spec.layer.GetNumTimeSamplesForPath(spec.path)
            ):
                found.append(f"{name} (in {os.path.basename(spec.layer.realPath) or spec.layer.identifier})")
                break
    return found


def local_active_opinion(stage: Usd.Stage, path: str) -> list[str]:
    """``["active (in LAYER)"]`` if the stage's own layers author the prim's ``active``."""
    for layer in stage.GetLayerStack(includeSessionLayers=True):
        spec = layer.GetPrimAtPath(path)
        if spec is not None and spec.HasInfo("active"):
            return [f"active (in {os.path.basename(layer.realPath) or layer.identifier})"]
    return []


def read_texture_bytes(resolved_path: str) -> bytes:
    """
    Bytes of a resolved asset that is not a plain file (e.g.
    ``scene.usdz[sky.exr]``), read through the asset resolver.
    """
    asset = Ar.GetResolver().OpenAsset(Ar.ResolvedPath(resolved_path))
    if asset is None:
        raise BadInputError(f"cannot open texture asset {resolved_path!r}")
    return bytes(memoryview(asset.GetBuffer()))
