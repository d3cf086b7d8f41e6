"""
Which dome: the stage's domes, and the one a conversion reads
=============================================================

-   :func:`find_domes`: the active DomeLight and DomeLight_1 prims.
-   :func:`pick_dome`: the one asked for (``--dome``), or the only one;
    refused, in one line, when there is none (with what USD could not
    compose, which may hide it), several, or one inside an instance.
"""

from __future__ import annotations

from pxr import Sdf, Usd, UsdLux

from usdlightcut.errors import BadInputError

__all__ = ["find_domes", "pick_dome", "is_dome", "LISTED_DOMES"]


def is_dome(prim: Usd.Prim) -> bool:
    return prim.IsA(UsdLux.DomeLight) or prim.IsA(UsdLux.DomeLight_1)


def find_domes(stage: Usd.Stage) -> list[str]:
    """Paths of the active dome lights of ``stage``, in traversal order."""
    return [str(prim.GetPath()) for prim in stage.Traverse() if is_dome(prim)]


#: Domes a message lists before it says how many more there are.
LISTED_DOMES = 5


def _listing(domes: list[str]) -> str:
    """A few of ``domes``, and how many more: one line however many there are."""
    if not domes:
        return "none"
    shown = ", ".join(domes[:LISTED_DOMES])
    return shown if len(domes) <= LISTED_DOMES else f"{shown} and {len(domes) - LISTED_DOMES} more"


def _composition_failure(stage: Usd.Stage) -> str:
    """What USD could not compose (a missing or unparsable sublayer or reference), as a clause, or ""."""
    errors = [" ".join(str(error).split()) for error in stage.GetCompositionErrors()]
    if not errors:
        return ""
    more = f" (and {len(errors) - 1} more)" if len(errors) > 1 else ""
    return f"; its composition failed, which may hide it: {errors[0]}{more}"


def pick_dome(stage: Usd.Stage, dome_path: str | None) -> Usd.Prim:
    domes = find_domes(stage)
    if dome_path is not None:
        prim = stage.GetPrimAtPath(dome_path) if Sdf.Path.IsValidPathString(dome_path) else None
        if not prim or not is_dome(prim) or not prim.IsActive():
            raise BadInputError(
                f"--dome {dome_path} is not a DomeLight on this stage (domes: {_listing(domes)})"
                + _composition_failure(stage)
            )
    elif not domes:
        raise BadInputError("the stage has no DomeLight or DomeLight_1 prim" + _composition_failure(stage))
    elif len(domes) > 1:
        raise BadInputError(f"the stage has {len(domes)} domes, pick one with --dome: {_listing(domes)}")
    else:
        prim = stage.GetPrimAtPath(domes[0])
    if prim.IsInstanceProxy() or prim.IsInPrototype():
        # A layer's opinions on an instance proxy are ignored: the rig would never compose.
        raise BadInputError(
            f"{prim.GetPath()} is inside an instance (of {prim.GetPrimInPrototype().GetPath()}): no layer can "
            "override it, so its rig would never compose; make the instance editable (instanceable = false)"
        )
    return prim
