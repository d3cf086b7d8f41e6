"""
GGX microfacet reflection — Walter et al. (2007), for the evaluator
===================================================================

The maths lives in the core, :mod:`usdlightcut.core.ggx_Walter2007` (its
docstring has the formulas and the references: Walter et al. 2007, Heitz
2014), so that the irradiance fit's glossy rows
(:mod:`usdlightcut.core.glossy_rows`) and the evaluator's glossy effect
(:mod:`usdlightcut.evaluation.glossy`) use the one BRDF; this module keeps
the evaluator's names importable from where they always were.

Examples
--------
>>> from usdlightcut.core import ggx_Walter2007 as core
>>> ggx_reflectance is core.ggx_reflectance, ggx_from_cosines is core.ggx_from_cosines
(True, True)
"""

from __future__ import annotations

from usdlightcut.core.ggx_Walter2007 import ggx_from_cosines, ggx_reflectance, smith_lambda

__all__ = ["ggx_reflectance", "ggx_from_cosines", "smith_lambda"]
