"""``usdlightcut plugin-path``: the folder to add to ``PXR_PLUGINPATH_NAME``."""

from __future__ import annotations

import argparse

from usdlightcut.cli.running import Command, print_out
from usdlightcut.errors import EXIT_OK
from usdlightcut.usd.schema import PLUGIN_PATH_VARIABLE, schema_directory

__all__ = ["COMMAND"]


def _add_arguments(parser: argparse.ArgumentParser) -> None:
    """No arguments: the folder is where this installation keeps it."""


def _plugin_path(arguments: argparse.Namespace) -> int:
    print_out(schema_directory())
    return EXIT_OK


COMMAND = Command(
    name="plugin-path",
    summary=f"print the folder to add to {PLUGIN_PATH_VARIABLE}",
    description=f"Print the folder of usdlightcut's USD plug-ins (its plugInfo.json), one line, to add to "
    f"{PLUGIN_PATH_VARIABLE}: a USD tool that never imports usdlightcut then knows the LightcutRigAPI schema and "
    f"lists the validator usdlightcut:RigUpToDate, e.g. "
    f"export {PLUGIN_PATH_VARIABLE}=\"$(usdlightcut plugin-path)"
    f"${{{PLUGIN_PATH_VARIABLE}:+:${PLUGIN_PATH_VARIABLE}}}\"",
    add_arguments=_add_arguments,
    work=_plugin_path,
)
