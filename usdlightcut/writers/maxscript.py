"""
The rig as a 3ds Max MaxScript
===============================

-   :func:`usd_to_max` / :func:`max_to_usd`: the axis conversion and its
    inverse.
-   :func:`max_multiplier`: the units mapping.
-   :func:`rig_maxscript`: the script's text (deterministic).

What the script builds, and why:

-   One **target directional light** (``TargetDirectionallight``) per light,
    at ``radius`` scene units from the origin in the direction of the
    source, its target (a ``Targetobject``) at the origin. A target light's
    direction *is* its position: readable in the UI, re-aimable by moving
    the target, and unaffected by unit setup. ``overShoot`` is on, so the
    light reaches the whole scene; its hotspot is ``radius`` (falloff 2 %
    more) because Max casts a directional light's shadows only inside its
    falloff cylinder: shadows fall within ``radius`` of the origin, so make
    ``--radius`` larger than the scene.
-   **Colour** ``rgb`` = the normalised colour (max channel 1) × 255.
-   **Multiplier** = E⊥ (max channel) / π × ``--multiplier``. In the
    Scanline renderer a standard light of colour c and multiplier m shades
    a diffuse surface of albedo ρ to ρ·c·m·cos θ; a physically lit surface
    leaves with radiance ρ·E⊥·cos θ / π. With 1/π the rendered values are
    in the dome texture's units (lux/nits if the texture is in nits);
    ``--multiplier`` is for a scene exposure of one's own. Physical
    renderers (Arthur, V-Ray) convert Max standard lights in their own ways.
-   **Shadows**: the light object's ``castShadows`` on (``baseObject``: the
    node's property of that name is only its render flag), a
    ``raytraceShadow`` generator. Max
    standard directional lights have no angular size: each light's
    ``inputs:angle`` and E⊥ are kept as user properties
    (``usdlightcut_angle``, ``usdlightcut_illuminance``).
-   **Re-running replaces the rig**: every node is put on the layer
    ``usdlightcut <dome path>`` (e.g. ``usdlightcut /World/Env/Sky``); the
    script first deletes whatever that layer holds (skipping targets
    already deleted with their lights). It runs inside one undo record.
-   **Numbers**: 7 significant digits, as in the layer and the JSON, with
    a decimal point before any exponent (``1.0e-05``), as MaxScript's
    grammar asks.

**Axes.** USD stages are right-handed, Y-up or Z-up; 3ds Max is
right-handed Z-up with −Y toward the front view. A Y-up stage maps by +90°
about X: ``(x, y, z) → (x, −z, y)`` (USD +Y up → Max +Z, USD +Z toward the
viewer → Max −Y). A Z-up stage maps as it is.
"""

from __future__ import annotations

import math
from typing import Iterable, Mapping

import numpy as np

from usdlightcut.core.rig import DistantLight, named_lights, rounded
from usdlightcut.markers import MAXSCRIPT_HEADER

__all__ = [
    "usd_to_max",
    "max_to_usd",
    "max_multiplier",
    "rig_maxscript",
    "DEFAULT_RADIUS",
    "HEADER",
]

#: Distance of the lights from the origin, in Max scene units.
DEFAULT_RADIUS = 1000.0

HEADER = MAXSCRIPT_HEADER

_Y_UP_TO_MAX = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])


def _axes(up_axis: str) -> np.ndarray:
    if up_axis == "Y":
        return _Y_UP_TO_MAX
    if up_axis == "Z":
        return np.eye(3)
    raise ValueError(f"upAxis must be 'Y' or 'Z', got {up_axis!r}")


def usd_to_max(vector: np.ndarray, up_axis: str) -> np.ndarray:
    """
    A USD world vector in 3ds Max's frame.

    Examples
    --------
    >>> usd_to_max(np.array([0.0, 1.0, 0.0]), "Y").tolist()  # up is up
    [0.0, 0.0, 1.0]
    >>> usd_to_max(np.array([0.0, 0.0, 1.0]), "Y").tolist()  # toward the viewer
    [0.0, -1.0, 0.0]
    """
    return _axes(up_axis) @ np.asarray(vector, np.float64)


def max_to_usd(vector: np.ndarray, up_axis: str) -> np.ndarray:
    """The inverse of :func:`usd_to_max`."""
    return _axes(up_axis).T @ np.asarray(vector, np.float64)


def max_multiplier(illuminance: float, scale: float = 1.0) -> float:
    """
    A standard light's multiplier for E⊥ (lux): E⊥ / π × ``scale``.

    Examples
    --------
    >>> round(max_multiplier(math.pi), 12)
    1.0
    """
    return illuminance / math.pi * scale


def _number(value: float, digits: int = 7) -> str:
    """
    A MaxScript float literal with ``digits`` significant digits; an exponent
    always follows a decimal point, as the grammar requires.

    Examples
    --------
    >>> _number(0.0000123456789), _number(2.5e7), _number(-0.0), _number(255.0)
    ('1.234568e-05', '2.5e+07', '0', '255')
    >>> _number(1e-5)
    '1.0e-05'
    """
    text = f"{value:.{digits}g}"
    if "e" in text:
        mantissa, exponent = text.split("e")
        if "." not in mantissa:
            mantissa += ".0"
        return f"{mantissa}e{exponent}"
    return "0" if text in ("-0", "0") else text


def _point(vector) -> str:
    return "[" + ",".join(_number(float(c)) for c in vector) + "]"


def layer_name(dome_path: str) -> str:
    """``/World/Env/Sky`` → ``usdlightcut /World/Env/Sky``: one layer per dome, never shared."""
    return "usdlightcut " + dome_path


def node_prefix(dome_path: str) -> str:
    """``/World/Env/Sky`` → ``usdlightcut_Sky``: readable node names (the layer keeps rigs apart)."""
    return "usdlightcut_" + dome_path.rsplit("/", 1)[-1]


def rig_maxscript(
    lights: Iterable[DistantLight],
    *,
    metadata: Mapping[str, object],
    up_axis: str,
    radius: float = DEFAULT_RADIUS,
    multiplier: float = 1.0,
) -> str:
    """
    The MaxScript that builds the rig in 3ds Max.

    Parameters
    ----------
    lights
        The rig's lights (USD world frame).
    metadata
        Provenance: at least ``sourceDome`` and ``version``.
    up_axis
        The stage's up axis.
    radius
        Distance of each light from the origin, scene units.
    multiplier
        Extra factor on every light's multiplier.
    """
    dome = str(metadata["sourceDome"])
    layer = layer_name(dome)
    prefix = node_prefix(dome)
    named = named_lights(lights)
    lines = [
        f"{HEADER} {metadata.get('version', '')}: DistantLight rig of <{dome}> ({len(named)} lights)",
        f"-- texture: {metadata.get('textureAsset') or '(none)'}; N = {metadata.get('n', len(named))}; "
        f"method {metadata.get('method', '')}",
        f"-- axes: USD {up_axis}-up -> 3ds Max Z-up "
        + ("(x, y, z) -> (x, -z, y)" if up_axis == "Y" else "(unchanged)")
        + f"; lights {_number(radius)} units from the origin, aimed at it",
        f"-- multiplier = illuminance / pi x {_number(multiplier)} (Scanline standard lights); "
        "running again replaces the rig",
        "(",
        "    fn usdlightcutLight rigLayer lightName p c m beam angle illuminance = (",
        '        local t = Targetobject name:(lightName + ".Target") pos:[0,0,0]',
        "        local l = TargetDirectionallight name:lightName pos:p target:t rgb:c multiplier:m overShoot:true \\",
        "            hotspot:beam falloff:(beam * 1.02)",
        "        -- The light's own shadows (the node's castShadows is only its render flag).",
        "        l.baseObject.castShadows = true",
        "        l.shadowGenerator = raytraceShadow()",
        '        setUserProp l "usdlightcut_angle" angle',
        '        setUserProp l "usdlightcut_illuminance" illuminance',
        "        rigLayer.addNode l",
        "        rigLayer.addNode t",
        "        l",
        "    )",
        '    undo "usdlightcut rig" on (',
        f'        local rigLayer = LayerManager.getLayerFromName "{layer}"',
        f'        if rigLayer == undefined then rigLayer = LayerManager.newLayerFromName "{layer}"',
        "        else (",
        "            local old",
        "            rigLayer.nodes &old",
        "            -- Deleting a target light deletes its target: skip nodes already gone.",
        "            for n in old where isValidNode n do delete n",
        "        )",
    ]
    for name, light in named:
        values = rounded(light)
        position = usd_to_max(np.asarray(values["direction"]), up_axis) * radius
        color = "(color " + " ".join(_number(255.0 * c) for c in values["color"]) + ")"
        illuminance = " ".join(_number(c) for c in values["illuminance"])
        lines.append(
            f'        usdlightcutLight rigLayer "{prefix}_{name}" {_point(position)} {color} '
            f'{_number(max_multiplier(values["intensity"], multiplier))} {_number(radius)} '
            f'"{_number(values["angle"])}" "{illuminance}"'
        )
    lines += ["    )", ")", ""]
    return "\n".join(lines)
