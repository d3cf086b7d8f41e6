"""
usdlightcut: a USD DomeLight's environment as a rig of DistantLights.

Reads a dome's HDR environment from a USD stage, cuts it into regions of
equal energy (Debevec's median cut), makes one DistantLight per region,
fits them to the dome's irradiance and authors them in a new,
non-destructive layer.

The data flow, one room each::

    usd.stage  → texture → core.projection → core.sampling → core.lights → core.fit   → usd.layer, writers
    (USD read)   (EXR)     (latlong, Δω)     (median cut)    (E⊥, angle)   (irradiance)  (rig layer, MaxScript …)

with :mod:`usdlightcut.evaluation` for the error of a rig,
:mod:`usdlightcut.budget` for how many lights, :mod:`usdlightcut.pipeline`
for check, publish and diff, :mod:`usdlightcut.render` for the render check
and :mod:`usdlightcut.cli` on top. :mod:`usdlightcut.orchestration` only
orchestrates. ``core``, ``evaluation`` and ``budget`` know nothing of USD;
``usd`` knows nothing of how the lights are found (see docs/architecture.md).

Public API
----------
-   :func:`convert`: the whole conversion, as ``usdlightcut STAGE`` runs it,
    with its options as keywords or a :class:`ConvertOptions`.
-   :func:`cut_environment`: the USD-free core on a numpy texture.
-   :func:`check_rig` / :func:`publish`: is a rig up to date; the publishing
    hook's idempotent regeneration.
-   :func:`evaluate_rig`: a rig's error against its dome, effect by effect.
-   :func:`batch`: many stages at once, in worker processes or on a Dask
    cluster (``usdlightcut batch``).
-   :class:`BadInputError`: every input problem, as one line.
"""

from usdlightcut.errors import BadInputError
from usdlightcut.lazy import lazy_attributes
from usdlightcut.version import __version__

try:
    import pxr
except ImportError:  # USD absent: the algorithm still works
    pxr = None

if pxr is not None:
    # The schema before anything can use the schema registry (see usdlightcut.usd.schema).
    from usdlightcut.usd.schema import register as _register_schema

    _register_schema()

    # USD's validation framework imports this package to find the validator: registered on import.
    from usdlightcut.pipeline.validation import register_validator as _register_validator

    _register_validator()

#: Every other public name and its module: imported when first asked for, so a
#: command imports what it runs and no more (``usdlightcut diff`` no cut, no fit).
_USD_FREE = {
    "DEFAULT_TOLERANCE": ".budget", "plan_effects": ".budget",
    "DEFAULT_N": ".core.cut", "CutResult": ".core.cut", "cut_environment": ".core.cut",
    "METHODS": ".core.methods", "DistantLight": ".core.rig", "SAMPLING_METHODS": ".core.sampling",
    "ConvertOptions": ".options",
}
_WITH_USD = {
    "Conversion": ".orchestration", "convert": ".orchestration",
    "CheckResult": ".pipeline", "PublishResult": ".pipeline",
    "check_rig": ".pipeline", "evaluate_rig": ".pipeline", "publish": ".pipeline",
    "batch": ".batching",
}

__all__ = ["BadInputError", "__version__", *_USD_FREE, *(_WITH_USD if pxr is not None else ())]

__getattr__, __dir__ = lazy_attributes(__name__, {**_USD_FREE, **(_WITH_USD if pxr is not None else {})})
