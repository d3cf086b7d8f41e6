"""
The stage validator ``usdlightcut:RigUpToDate``
===============================================

The check of :func:`usdlightcut.pipeline.check_rig`, as a
``pxr.UsdValidation`` stage validator: every rig composed on a stage (a
prim with the ``LightcutRigAPI`` schema) is compared with the dome beside
it — texture bytes, dome inputs, tool version
(:func:`usdlightcut.pipeline.stale_rigs.stage_rig_errors`). :func:`register_validator`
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

import usdlightcut.pipeline as pipeline
from usdlightcut.lazy import lazy_attributes
from usdlightcut.usd.schema import declared_validator

__all__ = ["VALIDATOR_NAME", "register_validator", "stage_rig_errors"]

# stage_rig_errors, still importable from here, imported when first asked for (not on registering).
__getattr__, __dir__ = lazy_attributes(__name__, {"stage_rig_errors": "usdlightcut.pipeline.stale_rigs"})

VALIDATOR_NAME = "usdlightcut:RigUpToDate"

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
            # The check itself (usdlightcut.pipeline.stale_rigs) imported when first run, not on registering.
            for path, message in pipeline.stage_rig_errors(stage)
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
