"""
The provenance schema: ``LightcutRigAPI`` and ``LightcutLightAPI``
==================================================================

A codeless applied API schema (``schemas/usdLightcut/``: the hand-written
``schema.usda``, the matching ``generatedSchema.usda`` and a resource
``plugInfo.json``), shipped in the wheel and registered by
:func:`register` when :mod:`usdlightcut` is imported.

USD reads plug-ins once: the schema must be registered before the schema
registry is first used in the process (defining any typed prim uses it);
registered later, it is silently missing. A host that has used USD before
importing usdlightcut should put :func:`schema_directory` on
``PXR_PLUGINPATH_NAME`` before it starts. The rig layers do not depend on
it: they are authored through Sdf and read the same with or without it.
"""

from __future__ import annotations

import os

__all__ = ["RIG_API", "LIGHT_API", "schema_directory", "register", "is_registered"]

RIG_API = "LightcutRigAPI"
LIGHT_API = "LightcutLightAPI"


def schema_directory() -> str:
    """The folder with ``plugInfo.json``: in the installed wheel, or in a checkout."""
    package = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    for candidate in (
        os.path.join(package, "_schemas", "usdLightcut"),  # installed
        os.path.join(package, os.pardir, "schemas", "usdLightcut"),  # source checkout
    ):
        if os.path.isfile(os.path.join(candidate, "plugInfo.json")):
            return os.path.normpath(candidate)
    raise FileNotFoundError("usdlightcut's schema (schemas/usdLightcut/plugInfo.json) is missing")


def register() -> bool:
    """Register the schema plug-in; True if the registry knows it afterwards."""
    from pxr import Plug

    Plug.Registry().RegisterPlugins(schema_directory())
    return is_registered()


def is_registered() -> bool:
    from pxr import Usd

    return Usd.SchemaRegistry().FindAppliedAPIPrimDefinition(RIG_API) is not None
