"""
The pipeline: is a rig up to date, and publishing it only when it is not
=========================================================================

One module per job:

-   :mod:`~usdlightcut.pipeline.provenance`: what a rig records of its
    making (:func:`read_provenance`) and why that is not today's.
-   :mod:`~usdlightcut.pipeline.check`: :func:`check_rig`, a rig layer's
    provenance against the dome it stands for now (``usdlightcut check``,
    exit 0 fresh / 3 stale / 2 bad input).
-   :mod:`~usdlightcut.pipeline.publishing`: :func:`publish`, the publishing
    hook's call: regenerate the rig only when it is stale or missing;
    otherwise touch nothing, byte for byte. Two publishers at once are
    serialised by a lock beside the rig and the second one re-checks
    before converting.
-   :mod:`~usdlightcut.pipeline.validation`: the same check as the
    ``pxr.UsdValidation`` stage validator ``usdlightcut:RigUpToDate``
    (:func:`register_validator`).
-   :mod:`~usdlightcut.pipeline.compose` and
    :mod:`~usdlightcut.pipeline.evaluate`: any rig read over its stage as a
    renderer composes it (:func:`compose_rig`) and graded against its dome
    (:func:`evaluate_rig`).
-   :mod:`~usdlightcut.pipeline.diff`: do two rigs mean the same lighting
    (``usdlightcut diff``).
-   :mod:`~usdlightcut.pipeline.pyblish_plugins`: the Pyblish plug-ins
    (imported on demand: they need ``pyblish-base``).

What "up to date" means: the texture's bytes (SHA-256), every other dome
input the conversion reads (type, layout, intensity, exposure, colour,
rotation, parent transform, up axis — one hash), the parameters asked for
(N, method, angle rule, dome mode, renderer profile; a parameter not asked
for keeps the rig's), and the tool version: a rig made by another
*major.minor* version is stale, a patch release is not (patch releases do
not change output).
"""

from usdlightcut.errors import EXIT_STALE
from usdlightcut.lazy import lazy_attributes

#: Each public name and its module here: imported when first asked for, so
#: that ``import usdlightcut`` (which registers the validator) and a
#: conversion do not import check, publish, compose and evaluate.
__getattr__, __dir__ = lazy_attributes(__name__, {
    "CheckResult": ".check", "check_rig": ".check",
    "ComposedRig": ".compose", "compose_rig": ".compose",
    "evaluate_rig": ".evaluate",
    "read_provenance": ".provenance",
    "PublishResult": ".publishing", "publish": ".publishing",
    "VALIDATOR_NAME": ".validation", "register_validator": ".validation",
    "stage_rig_errors": ".stale_rigs",
})

__all__ = [
    "CheckResult",
    "ComposedRig",
    "PublishResult",
    "check_rig",
    "compose_rig",
    "evaluate_rig",
    "publish",
    "read_provenance",
    "register_validator",
    "stage_rig_errors",
    "EXIT_STALE",
    "VALIDATOR_NAME",
]
