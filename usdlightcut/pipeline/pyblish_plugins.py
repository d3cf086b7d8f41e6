"""
Pyblish plug-ins for publishing assets with their usdlightcut rig
=================================================================

Needs ``pyblish-base`` (``pip install "usdlightcut[pyblish]"``).

An instance of family ``usdlightcut`` (or any family listed in
:data:`FAMILIES`) carries ``instance.data["stagePath"]``, optionally
``"lightcutRig"`` (the rig's path; default ``<stage>.lightcut.usda``) and
``"lightcutOptions"`` (keyword arguments of :func:`usdlightcut.publish`, e.g.
``{"n": 64}``).

-   :class:`ValidateLightcutRig` (validation order) fails the publish when
    the rig is stale or missing, saying why; its action
    :class:`RegenerateLightcutRig` regenerates it from the validator's
    context menu (or from code).
-   :class:`ExtractLightcutRig` (extraction order) writes the rig when it is
    stale or missing and touches nothing otherwise; it records the
    :class:`usdlightcut.PublishResult` in ``instance.data["lightcutResult"]``.

A pipeline that wants rigs made during publishing registers the extractor
(and, after it, the validator's check is what integration relies on); one
that wants artists to have fresh rigs before publishing registers the
validator. :func:`register` registers all three.
"""

from __future__ import annotations

import pyblish.api

from usdlightcut.pipeline.check import CHECK_PARAMETERS, check_rig
from usdlightcut.pipeline.publishing import publish

__all__ = ["ValidateLightcutRig", "ExtractLightcutRig", "RegenerateLightcutRig", "register", "deregister", "FAMILIES"]

FAMILIES = ["usdlightcut"]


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
    """Write the usdlightcut rig when it is stale or missing."""

    order = pyblish.api.ExtractorOrder
    families = FAMILIES
    label = "usdlightcut rig"

    def process(self, instance):
        stage, rig, options = _arguments(instance)
        result = publish(stage, rig, **options)
        instance.data["lightcutResult"] = result
        self.log.info("usdlightcut rig %s: %s", result.rig_path, result.action)


PLUGINS = (ValidateLightcutRig, ExtractLightcutRig)


def register() -> None:
    """Register the plug-ins with Pyblish."""
    for plugin in PLUGINS:
        pyblish.api.register_plugin(plugin)


def deregister() -> None:
    for plugin in PLUGINS:
        pyblish.api.deregister_plugin(plugin)
