"""
The USD plug-ins: the provenance schema and the validator's declaration
=======================================================================

``schemas/usdLightcut/plugInfo.json`` (shipped in the wheel) declares two
USD plug-ins:

-   ``usdLightcut``, a resource plug-in: the codeless applied API schemas
    ``LightcutRigAPI`` and ``LightcutLightAPI`` (the hand-written
    ``schema.usda``, the matching ``generatedSchema.usda``);
-   ``usdlightcut``, a Python plug-in: it declares the ``pxr.UsdValidation``
    validator ``usdlightcut:RigUpToDate``; when a tool loads the validator,
    USD imports the module of that name (this package), whose import
    registers the validator's implementation
    (:func:`usdlightcut.pipeline.validation.register_validator`).

Importing :mod:`usdlightcut` registers the folder (:func:`register`). USD
reads plug-ins once, though: the schema must be registered before the
schema registry is first used in the process (defining any typed prim uses
it), the validator's declaration before the validation registry is; later,
the schema is silently missing. So a tool that never imports usdlightcut,
or a host that used USD first, puts :func:`schema_directory` (what
``usdlightcut plugin-path`` prints) on :data:`PLUGIN_PATH_VARIABLE` before
it starts. The rig layers do not depend on it: they are authored through
Sdf and read the same with or without it.
"""

from __future__ import annotations

import json
import os

__all__ = [
    "RIG_API",
    "LIGHT_API",
    "PLUGIN_PATH_VARIABLE",
    "schema_directory",
    "declared_validator",
    "register",
    "is_registered",
]

RIG_API = "LightcutRigAPI"
LIGHT_API = "LightcutLightAPI"

#: The environment variable with which USD finds plug-ins (folders, ``os.pathsep``-separated).
PLUGIN_PATH_VARIABLE = "PXR_PLUGINPATH_NAME"


def schema_directory() -> str:
    """
    The folder with ``plugInfo.json``, the one to put on ``PXR_PLUGINPATH_NAME``:
    in the installed wheel, or in a checkout.
    """
    package = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    for candidate in (
        os.path.join(package, "_schemas", "usdLightcut"),  # installed
        os.path.join(package, os.pardir, "schemas", "usdLightcut"),  # source checkout
    ):
        if os.path.isfile(os.path.join(candidate, "plugInfo.json")):
            return os.path.normpath(candidate)
    raise FileNotFoundError("usdlightcut's schema (schemas/usdLightcut/plugInfo.json) is missing")


def declared_validator(name: str) -> dict:
    """
    What ``plugInfo.json`` declares of the validator ``name``
    (``"<plug-in>:<validator>"``): its ``doc`` and ``keywords``, the single
    source of them for a process that registers the validator without the
    declaration (see :mod:`usdlightcut.pipeline.validation`).
    """
    plugin, validator = name.split(":", 1)
    with open(os.path.join(schema_directory(), "plugInfo.json"), encoding="utf-8") as file:
        plugins = json.load(file)["Plugins"]
    (declared,) = [entry["Info"]["Validators"][validator] for entry in plugins if entry["Name"] == plugin]
    return declared


def register() -> bool:
    """Register the schema plug-in; True if the registry knows it afterwards."""
    from pxr import Plug

    Plug.Registry().RegisterPlugins(schema_directory())
    return is_registered()


def is_registered() -> bool:
    from pxr import Usd

    return Usd.SchemaRegistry().FindAppliedAPIPrimDefinition(RIG_API) is not None
