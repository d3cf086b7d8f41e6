"""
The ``--sublayer`` wrapper: a stage that sublayers the rig over its source
=========================================================================
"""

from __future__ import annotations

import os

from pxr import Sdf

from usdlightcut.paths import portable_path
from usdlightcut.usd.layer import set_metadata

__all__ = ["build_wrapper_layer"]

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
    start = os.path.dirname(os.path.abspath(wrapper_path))
    layer.subLayerPaths.append(portable_path(rig_path, start, anchored=True))
    layer.subLayerPaths.append(portable_path(source_path, start, anchored=True))
    root = source_layer.pseudoRoot
    for key in STAGE_METADATA:
        if root.HasInfo(key):
            layer.pseudoRoot.SetInfo(key, root.GetInfo(key))
    layer.documentation = "The source stage lit by its usdlightcut rig."
    set_metadata(layer, {"role": "wrapper"})
    return layer
