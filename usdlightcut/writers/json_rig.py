"""
The rig as JSON, for engines that do not read USD
=================================================

-   :func:`rig_document`: the rig as a JSON-ready dictionary.
-   :func:`rig_json`: its text (sorted keys, two-space indent, final newline:
    byte-identical for the same rig).

The document follows ``schemas/rig.schema.json`` (``format`` =
``"usdlightcut.rig"``, ``formatVersion`` = 1). Directions are unit vectors in
the stage's world frame (its ``upAxis`` is recorded), pointing from the
scene toward the light; ``illuminance`` is E⊥ in lux (RGB) on a surface
facing the light; ``color`` × ``intensity`` = ``illuminance``; ``angle`` is
the angular diameter in degrees; ``region`` gives the latlong texels
``[row0, row1) × [col0, col1)`` of the source texture the light stands for.
Lights come in the order and with the names of the USD layer.
"""

from __future__ import annotations

import json
from typing import Iterable, Mapping

from usdlightcut.core.rig import DistantLight, named_lights, rounded, significant
from usdlightcut.markers import JSON_FORMAT

__all__ = ["FORMAT", "FORMAT_VERSION", "rig_document", "rig_json"]

FORMAT = JSON_FORMAT
FORMAT_VERSION = 1


def rig_document(
    lights: Iterable[DistantLight],
    *,
    metadata: Mapping[str, object],
    up_axis: str,
    texture_size: tuple[int, int],
) -> dict:
    """
    The rig as plain data.

    Parameters
    ----------
    lights
        The rig's lights (world frame).
    metadata
        The provenance recorded in the USD layer (version, source dome …).
    up_axis
        The stage's up axis, ``"Y"`` or ``"Z"``.
    texture_size
        ``(width, height)`` of the latlong grid the regions index.
    """
    entries = []
    for name, light in named_lights(lights):
        values = rounded(light)
        region = light.region
        entries.append(
            {
                "name": name,
                "direction": values["direction"],
                "illuminance": values["illuminance"],
                "color": values["color"],
                "intensity": values["intensity"],
                "angle": values["angle"],
                "region": {
                    "row0": int(region.row0),
                    "row1": int(region.row1),
                    "col0": int(region.col0),
                    "col1": int(region.col1),
                },
                "energyFraction": significant(light.energy_fraction, 9),
            }
        )
    return {
        "format": FORMAT,
        "formatVersion": FORMAT_VERSION,
        "source": dict(sorted(metadata.items())),
        "frame": {"upAxis": up_axis, "handedness": "right"},
        "textureSize": {"width": int(texture_size[0]), "height": int(texture_size[1])},
        "lights": entries,
    }


def rig_json(lights: Iterable[DistantLight], **kwargs) -> str:
    """:func:`rig_document` as deterministic JSON text."""
    return json.dumps(rig_document(lights, **kwargs), indent=2, sort_keys=True, ensure_ascii=False) + "\n"
