"""
The stage validator ``usdlightcut:RigUpToDate``
===============================================

The check of :func:`usdlightcut.pipeline.check_rig`, as a
``pxr.UsdValidation`` stage validator: every rig composed on a stage (a
prim with the ``LightcutRigAPI`` schema) is compared with the dome beside
it — texture bytes, dome inputs, tool version. :func:`register_validator`
registers it (``import usdlightcut`` does, where USD has UsdValidation).

The validator is declared in the package's ``plugInfo.json`` (a Python USD
plug-in named ``usdlightcut``, see :mod:`usdlightcut.usd.schema`): a tool
that never imports usdlightcut but has the plug-in folder on
``PXR_PLUGINPATH_NAME`` lists it in the validation registry, and loading it
there makes USD import :mod:`usdlightcut`, whose import registers this
implementation. A process whose validation registry was made before the
declaration was registered (a host that used UsdValidation before importing
usdlightcut, without the variable) gets the same validator registered with
its metadata, read from the same ``plugInfo.json``.
"""

from __future__ import annotations

from usdlightcut.errors import BadInputError
from usdlightcut.pipeline.provenance import differences, provenance_now
from usdlightcut.usd.dome import read_dome
from usdlightcut.usd.layer import rig_scope_path
from usdlightcut.usd.schema import RIG_API, declared_validator

__all__ = ["VALIDATOR_NAME", "register_validator", "stage_rig_errors"]

VALIDATOR_NAME = "usdlightcut:RigUpToDate"

#: The rig scope's attributes that hold its provenance (``lightcut:<key>``).
_PROVENANCE_ATTRIBUTES = ("sourceDome", "textureAsset", "textureHash", "domeHash", "toolVersion")


def _is_rig(prim) -> bool:
    # The metadata, not HasAPI: it holds even where the schema is not registered.
    applied = prim.GetMetadata("apiSchemas")
    return applied is not None and RIG_API in applied.GetAddedOrExplicitItems()


def stage_rig_errors(stage) -> list[tuple[str, str]]:
    """(prim path, message) for every composed rig whose dome changed since it was made."""
    problems = []
    for prim in stage.Traverse():
        if not _is_rig(prim):
            continue
        recorded = {key: prim.GetAttribute(f"lightcut:{key}").Get() for key in _PROVENANCE_ATTRIBUTES}
        # The dome is the scope's sibling: the recorded absolute path moves
        # when the lit asset is referenced somewhere else.
        sibling = prim.GetPath().GetParentPath().AppendChild(prim.GetName().rsplit("_", 1)[0])
        if rig_scope_path(str(sibling)) == prim.GetPath():  # the scope is named after its dome
            recorded["sourceDome"] = str(sibling)
        try:
            current = provenance_now(read_dome(stage, recorded["sourceDome"]))
        except BadInputError as error:
            problems.append((str(prim.GetPath()), str(error)))
            continue
        recorded["version"] = recorded.pop("toolVersion")
        reasons = differences(recorded, current)
        if reasons:
            problems.append((str(prim.GetPath()), "stale rig: " + "; ".join(reasons)))
    return problems


_registered = False


def register_validator() -> bool:
    """
    Register the stage validator :data:`VALIDATOR_NAME` with
    ``pxr.UsdValidation`` (once per process); False where this USD has no
    UsdValidation.
    """
    global _registered
    if _registered:
        return True
    try:
        from pxr import Sdf, UsdValidation
    except ImportError:  # pragma: no cover - older USD
        return False
    registry = UsdValidation.ValidationRegistry()
    if registry.HasValidator(VALIDATOR_NAME):
        _registered = True
        return True

    def validate(stage, time_range=None):
        return [
            UsdValidation.ValidationError(
                "StaleRig",
                UsdValidation.ValidationErrorType.Error,
                [UsdValidation.ValidationErrorSite(stage, Sdf.Path(path))],
                message,
            )
            for path, message in stage_rig_errors(stage)
        ]

    if registry.GetValidatorMetadata(VALIDATOR_NAME) is not None:
        # Declared by our plugInfo.json: the registry has its metadata and wants only its task
        # (this runs inside USD's loading of the plug-in, or after an ordinary import).
        registry.RegisterPluginStageValidator(VALIDATOR_NAME, validate)
    else:
        # The registry was made before our plug-in was registered: it never reads it now.
        declared = declared_validator(VALIDATOR_NAME)
        metadata = UsdValidation.ValidatorMetadata(
            name=VALIDATOR_NAME,
            doc=declared["doc"],
            keywords=declared["keywords"],
            schemaTypes=[],
            isTimeDependent=False,
            isSuite=False,
        )
        registry.RegisterStageValidator(metadata, validate)
    _registered = True
    return True
