"""
Which rigs composed on a stage are stale: :func:`stage_rig_errors`
==================================================================

Every prim with the ``LightcutRigAPI`` schema is compared with the dome
beside it — texture bytes, dome inputs, tool version — as the stage
validator ``usdlightcut:RigUpToDate`` (:mod:`usdlightcut.pipeline.validation`)
reports it.
"""

from __future__ import annotations

from usdlightcut.errors import BadInputError
from usdlightcut.pipeline.provenance import differences, provenance_now
from usdlightcut.usd.dome import read_dome
from usdlightcut.usd.layer import rig_scope_path
from usdlightcut.usd.schema import RIG_API

__all__ = ["stage_rig_errors"]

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
