"""
What a rig records of its making, and reading it back
=====================================================

A rig layer records in ``customLayerData["usdlightcut"]`` what it was made
from and how (:func:`read_provenance`): the dome's path, the texture's path
and bytes (SHA-256), one hash of every other dome input the conversion
reads, the parameters asked for and the tool's version.

-   :func:`provenance_now`: what a rig made from a dome today would record.
-   :func:`requested`: the parameters a caller asks for, under the keys a
    rig records them by.
-   :func:`differences`: why a recorded provenance is not today's — each
    reason one line; none, the rig is up to date.

A rig made by another *major.minor* version is stale; a patch release is
not (patch releases do not change output).
"""

from __future__ import annotations

from pxr import Sdf, Tf

from usdlightcut.budget import normalised_tolerance
from usdlightcut.core.cut import ANGLE_RULE, angle_rule
from usdlightcut.environment import texture_hash
from usdlightcut.usd.dome import dome_inputs_hash
from usdlightcut.version import __version__

__all__ = ["RECORDED_DEFAULTS", "read_provenance", "provenance_now", "requested", "differences", "same_release"]

#: Recorded values of rigs from before a parameter was recorded.
RECORDED_DEFAULTS = {"variants": "", "badTexels": "zero", "domeMode": "replace", "angleRule": "spread",
                     "nRule": "fixed", "domeModeRule": "asked", "profile": "usd"}


def read_provenance(rig_path: str) -> dict | None:
    """The ``customLayerData["usdlightcut"]`` of a rig layer, or None if it is not ours."""
    try:
        layer = Sdf.Layer.OpenAsAnonymous(rig_path)
    except Tf.ErrorException:
        return None
    if layer is None:
        return None
    data = dict(layer.customLayerData).get("usdlightcut")
    return dict(data) if data is not None else None


def provenance_now(source) -> dict:
    """What a rig made from the dome ``source`` (:class:`usdlightcut.usd.dome.DomeSource`) today would record."""
    return {
        "sourceDome": source.path,
        "textureAsset": source.texture_asset,
        "textureHash": texture_hash(source),
        "domeHash": dome_inputs_hash(source),
    }


def requested(n=None, method=None, angle=None, dome_mode=None, variants=None, bad_texels=None, tolerance=None,
              profile=None) -> dict:
    """
    The parameters a caller asked for, as a rig records them; a parameter
    left None is not asked for and is left out.

    ``n="auto"`` (or a ``tolerance`` alone) asks for an automatic N, at the
    rig's own tolerance unless one is given; ``angle="spread"`` asks for the
    spread rule.

    Examples
    --------
    >>> requested(n=64, angle=2.0, variants=[4, 16, 4])
    {'n': 64, 'angleRule': 'fixed 2', 'variants': '4,16'}
    >>> requested(n="auto", angle="spread")
    {'nRule': 'auto', 'angleRule': 'spread'}
    """
    asked = {}
    if n == "auto" or (n is None and tolerance is not None):
        asked["nRule"] = "auto"
        if tolerance is not None:
            asked["tolerance"] = normalised_tolerance(tolerance)
    elif n is not None:
        asked["n"] = int(n)
    if method is not None:
        asked["method"] = method
    if angle is not None:
        asked["angleRule"] = angle_rule(None if angle == ANGLE_RULE else angle)
    if dome_mode is not None:
        asked["domeMode"] = dome_mode
    if variants is not None:
        asked["variants"] = ",".join(str(int(v)) for v in dict.fromkeys(variants))
    if bad_texels is not None:
        asked["badTexels"] = bad_texels
    if profile is not None:
        asked["profile"] = profile
    return asked


def same_release(version: str, other: str) -> bool:
    """
    Whether two versions make the same output: the same *major.minor*.

    Examples
    --------
    >>> same_release("0.1.7", "0.1.0"), same_release("0.2.0", "0.1.0")
    (True, False)
    """
    return version.split(".")[:2] == other.split(".")[:2]


def differences(recorded: dict, current: dict) -> list[str]:
    """
    Why the provenance ``recorded`` by a rig is not ``current``
    (:func:`provenance_now`, with the parameters asked for under
    ``"requested"``), one line per reason; none when the rig is up to date.
    """
    reasons = []
    if recorded.get("sourceDome") != current["sourceDome"]:
        reasons.append(f"the rig is for {recorded.get('sourceDome')}, not {current['sourceDome']}")
    if recorded.get("textureAsset") != current["textureAsset"]:
        reasons.append(f"texture path changed: {recorded.get('textureAsset')!r} -> {current['textureAsset']!r}")
    elif recorded.get("textureHash") != current["textureHash"]:
        reasons.append(
            f"texture content changed (sha256 {str(recorded.get('textureHash'))[:12]} -> {current['textureHash'][:12]})"
        )
    if recorded.get("domeHash") != current["domeHash"]:
        reasons.append("dome inputs changed (type, layout, intensity, exposure, color or transform)")
    for key, value in current.get("requested", {}).items():
        had = recorded.get(key, RECORDED_DEFAULTS.get(key))
        if had != value:
            reasons.append(f"{key} changed: {had!r} -> {value!r}")
    version = str(recorded.get("version", ""))
    if not same_release(version, __version__):
        reasons.append(f"made by usdlightcut {version or '?'}, now {__version__}")
    return reasons
