"""
The budget takes no N inside the evaluator's noise (issue 19): a glossy
relRMS is an estimate from 1536 normal × view pairs, and the bound the
tolerance is compared with carries its stated sampling error.
"""

from __future__ import annotations

import numpy as np
import pytest

from usdlightcut.budget import Plan
from usdlightcut.budget.ladder import bracketed_n, error_bound, smallest_n
from usdlightcut.budget.search import effect_errors, effect_sampling_errors
from usdlightcut.core.cut import cut_environment
from usdlightcut.evaluation import DomeReference

LADDER = (1, 2, 4, 8, 16, 32)
#: A relRMS falling as 1/N, just under 5 % at N = 4.
ERRORS = {n: 0.196 / n for n in LADDER}


def measured(sampling: float):
    return lambda n: ({"glossy r=0.5": ERRORS[n]}, n, {"glossy r=0.5": sampling})


def test_the_bound_adds_the_sampling_error_to_the_effect_that_states_one():
    errors = {"diffuse": 0.010, "glossy r=0.5": 0.020}
    assert error_bound(errors, {}) == pytest.approx(0.020)
    assert error_bound(errors, {}, {"glossy r=0.5": 0.004}) == pytest.approx(0.024)
    # Diffuse states none: its error alone, however large the glossy one's noise.
    assert error_bound({"diffuse": 0.03}, {}, {"glossy r=0.5": 0.004}) == pytest.approx(0.03)


@pytest.mark.parametrize("search", [smallest_n, bracketed_n])
def test_an_n_whose_error_is_under_the_tolerance_only_within_its_noise_is_not_taken(search):
    # 4.9 % at N = 4 meets 5 % exactly measured; with a stated ±0.5 % it may be 5.4 %: N = 8 is the first sure one.
    assert search(measured(0.0), 0.05, LADDER)[0].n == 4
    chosen = search(measured(0.005), 0.05, LADDER)[0]
    assert chosen.n == 8 and chosen.sampling == {"glossy r=0.5": 0.005}
    assert chosen.bound == pytest.approx(ERRORS[8] + 0.005)


def test_the_evaluators_glossy_report_gives_its_sampling_error_to_the_budget():
    rgb = np.ones((32, 64, 3), np.float32)
    rgb[8:12, 20:24] = 40.0  # a bright patch: a rig of one light is visibly off in glossy
    reference = DomeReference(rgb, scale=np.ones(3), rotation=np.eye(3), luminance_weights=np.full(3, 1 / 3),
                              up=np.array([0.0, 1.0, 0.0]), effects=("glossy",), glossy_alpha=(0.25,))
    report = reference.evaluate(cut_environment(rgb, 1).lights)
    plan = Plan("replace", "", ("glossy",), glossy_roughness=(0.5,))  # α = r² = 0.25
    errors, sampling = effect_errors(report, plan), effect_sampling_errors(report, plan)
    assert set(errors) == set(sampling) == {"glossy r=0.5"}
    assert sampling["glossy r=0.5"] == report["glossy"]["0.25"]["samplingError"] > 0
    # The standard error of a relRMS of ~1536 pairs is a small part of it.
    assert sampling["glossy r=0.5"] < 0.2 * errors["glossy r=0.5"]
