"""
usdlightcut: a USD DomeLight's environment as a rig of DistantLights.

Reads a dome's HDR environment from a USD stage, cuts it into regions of
equal energy (Debevec's median cut), makes one DistantLight per region,
fits them to the dome's irradiance and authors them in a new,
non-destructive layer.

The data flow, one module each::

    stage      → texture → projection → sampling → lights → refit      → writers
    (USD read)   (EXR)     (latlong)    (median    (E⊥,     (irradiance   (USD layer)
                                         cut)       angle)   fit)

and :mod:`usdlightcut.evaluate` for the error of a rig. ``projection``,
``sampling``, ``lights``, ``refit`` and ``evaluate`` know nothing of USD;
``stage`` and ``writers`` know nothing of the cut.

Public API
----------
-   :func:`convert`: the whole conversion, as ``usdlightcut STAGE`` runs it.
-   :func:`cut_environment`: the USD-free core on a numpy texture.
-   :func:`check_rig` / :func:`publish`: is a rig up to date; the publishing
    hook's idempotent regeneration.
-   :func:`evaluate_rig`: a rig's error against its dome, effect by effect.
-   :class:`BadInputError`: every input problem, as one line.
"""

from usdlightcut.version import __version__


def _register_plugins() -> None:
    # The schema before anything can use the schema registry (see
    # usdlightcut.schema), and the UsdValidation validator.
    try:
        from usdlightcut.pipeline import register_validator
        from usdlightcut.schema import register

        register()
        register_validator()
    except (ImportError, FileNotFoundError):  # USD absent: the algorithm still works
        pass


_register_plugins()

from usdlightcut.budget import DEFAULT_TOLERANCE, plan_effects  # noqa: E402
from usdlightcut.convert import DEFAULT_N, Conversion, CutResult, convert, cut_environment  # noqa: E402
from usdlightcut.errors import BadInputError  # noqa: E402
from usdlightcut.pipeline import CheckResult, PublishResult, check_rig, evaluate_rig, publish  # noqa: E402
from usdlightcut.rig import DistantLight  # noqa: E402
from usdlightcut.methods import METHODS  # noqa: E402
from usdlightcut.sampling import SAMPLING_METHODS  # noqa: E402

__all__ = [
    "BadInputError",
    "CheckResult",
    "PublishResult",
    "check_rig",
    "evaluate_rig",
    "publish",
    "Conversion",
    "CutResult",
    "DEFAULT_N",
    "DEFAULT_TOLERANCE",
    "plan_effects",
    "DistantLight",
    "METHODS",
    "SAMPLING_METHODS",
    "__version__",
    "convert",
    "cut_environment",
]
