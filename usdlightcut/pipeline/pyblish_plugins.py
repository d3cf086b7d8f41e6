"""
Pyblish plug-ins for publishing assets with their usdlightcut rig
=================================================================

Needs ``pyblish-base`` (``pip install "usdlightcut[pyblish]"``).

An instance of family ``usdlightcut`` (or any family listed in
:data:`FAMILIES`) carries ``instance.data["stagePath"]``, optionally
``"lightcutRig"`` (the rig's path; default ``<stage>.lightcut.usda``) and
``"lightcutOptions"`` (keyword arguments of :func:`usdlightcut.publish`, e.g.
``{"n": 64}``).

The flow :func:`register` sets up (both plug-ins): a publish makes its own
rig, then validates it.

-   :class:`ExtractLightcutRig` (order :data:`EXTRACT_ORDER`, just before
    :data:`pyblish.api.ValidatorOrder`) writes the rig when it is stale or
    missing and touches nothing otherwise; it records the
    :class:`usdlightcut.PublishResult` in ``instance.data["lightcutResult"]``.
    It runs inside Pyblish's validation range (orders 0.5 to 1.5), so a rig
    that cannot be made (no dome, an unreadable texture) fails the publish
    as a validation does: nothing is extracted or integrated after it.
-   :class:`ValidateLightcutRig` (validation order) then checks the rig is
    up to date, saying why not.

Writing before validation is deliberate: the rig is derived from the stage
alone and :func:`usdlightcut.publish` is idempotent, so the worst a later
failed validation leaves behind is an up-to-date rig beside the stage. At
extraction order the rig would come too late for the validator (which
would stop every publish of a stale rig before it could be made).

A pipeline in which artists own their rigs registers the validator alone:
a stale or missing rig then fails the publish, and the validator's action
:class:`RegenerateLightcutRig` (*Regenerate usdlightcut rig*, in a Pyblish
GUI's menu of the failed validator) makes it; the next publish passes.
"""

from __future__ import annotations

import pyblish.api

from usdlightcut.pipeline.check import CHECK_PARAMETERS, check_rig
from usdlightcut.pipeline.publishing import publish

__all__ = [
    "ValidateLightcutRig",
    "ExtractLightcutRig",
    "RegenerateLightcutRig",
    "register",
    "deregister",
    "FAMILIES",
    "EXTRACT_ORDER",
]

FAMILIES = ["usdlightcut"]

#: The extractor's order: before the validator, still in the validation range.
EXTRACT_ORDER = pyblish.api.ValidatorOrder - 0.1


def _arguments(instance) -> tuple[str, str | None, dict]:
    try:
        stage = instance.data["stagePath"]
    except KeyError:
        raise KeyError(f"instance {instance} has no data['stagePath']") from None
    return stage, instance.data.get("lightcutRig"), dict(instance.data.get("lightcutOptions", {}))


class RegenerateLightcutRig(pyblish.api.Action):
    """Regenerate the rig of every instance whose rig failed validation."""

    label = "Regenerate usdlightcut rig"
    on = "failed"
    icon = "refresh"

    def process(self, context, plugin):
        for result in context.data.get("results", []):
            instance = result.get("instance")
            failed_plugin = getattr(result.get("plugin"), "__name__", None)
            if result.get("error") and instance is not None and failed_plugin == plugin.__name__:
                stage, rig, options = _arguments(instance)
                instance.data["lightcutResult"] = publish(stage, rig, **options)


class ValidateLightcutRig(pyblish.api.InstancePlugin):
    """The usdlightcut rig is up to date with the stage's DomeLight."""

    order = pyblish.api.ValidatorOrder
    families = FAMILIES
    label = "usdlightcut rig up to date"
    actions = [RegenerateLightcutRig]

    def process(self, instance):
        stage, rig, options = _arguments(instance)
        result = check_rig(stage, rig, **{k: v for k, v in options.items() if k in CHECK_PARAMETERS})
        if not result.up_to_date:
            raise ValueError(f"usdlightcut rig {result.rig_path} is stale: " + "; ".join(result.reasons))
        self.log.info("usdlightcut rig %s is up to date", result.rig_path)


class ExtractLightcutRig(pyblish.api.InstancePlugin):
    """Write the usdlightcut rig when it is stale or missing, before it is validated."""

    order = EXTRACT_ORDER
    families = FAMILIES
    label = "usdlightcut rig"

    def process(self, instance):
        stage, rig, options = _arguments(instance)
        result = publish(stage, rig, **options)
        instance.data["lightcutResult"] = result
        self.log.info("usdlightcut rig %s: %s", result.rig_path, result.action)


#: What :func:`register` registers: the rig made, then validated (the action comes with the validator).
PLUGINS = (ExtractLightcutRig, ValidateLightcutRig)


def register() -> None:
    """Register the extractor and the validator with Pyblish: a publish makes its own rig."""
    for plugin in PLUGINS:
        pyblish.api.register_plugin(plugin)


def deregister() -> None:
    """Deregister what :func:`register` registered."""
    for plugin in PLUGINS:
        pyblish.api.deregister_plugin(plugin)
