"""The irradiance fit that keeps glossy (issue 19): its terms, its rule, and what a conversion asks of it."""

import math

import numpy as np
import pytest

from usdlightcut.budget.plan import Plan, plan_effects
from usdlightcut.core.colour import BT709_LUMINANCE
from usdlightcut.core.cut import cut_environment, energy_table
from usdlightcut.core.fit import refit_lights
from usdlightcut.core.fit_targets import (
    CHECK_SAMPLE_NORMALS, dome_glossy_sample, fit_target_size,
)
from usdlightcut.core.fit_terms import FitTerms, GlossyGoal
from usdlightcut.core.geometry import tangent_frame
from usdlightcut.core.glossy_keeping import PRIOR_MARGIN, glossy_errors
from usdlightcut.core.glossy_rows import GLOSSY_BAR_ALPHA, GLOSSY_SAMPLE_NORMALS
from usdlightcut.core.irradiance import DomeTargets
from usdlightcut.core.lights import facing_fraction, lights_from_regions
from usdlightcut.core.projection.latlong import texel_directions
from usdlightcut.core.sampling import sample_regions
from usdlightcut.evaluation import DomeReference

ONES = np.ones(3)


def sun_and_sky(height=128, sun=(0.35, 0.55, 0.76), radius=0.06, spots=True):
    """A sky brightening towards the zenith, a small sun and (``spots``) two dimmer coloured lobes."""
    directions = texel_directions(height, 2 * height)
    rgb = 0.2 + 0.8 * np.clip(directions[..., 1:2], 0, 1) * np.array([0.6, 0.8, 1.0])
    sun = np.asarray(sun) / np.linalg.norm(sun)
    rgb = rgb + 400.0 * (directions @ sun > math.cos(radius))[..., None] * np.array([1.0, 0.9, 0.8])
    if spots:
        for axis, colour in (((-0.8, 0.3, 0.2), (0.2, 0.6, 1.0)), ((0.1, 0.2, -0.95), (1.0, 0.4, 0.1))):
            axis = np.asarray(axis) / np.linalg.norm(axis)
            rgb = rgb + 6.0 * np.exp((directions @ axis - 1.0) / 0.02)[..., None] * np.asarray(colour)
    return rgb.astype(np.float32)


@pytest.fixture(scope="module")
def sky():
    return sun_and_sky()


def _cut_lights(rgb, n, sampler="variance2009", soft=True, memo=None):
    table = energy_table(rgb)
    return lights_from_regions(rgb, sample_regions(table, n, sampler), scale=ONES, luminance_weights=BT709_LUMINANCE,
                               memo=memo, soft=soft)


def test_the_prior_at_great_strength_gives_back_the_cut_lights(sky):
    # λ → ∞: every row of the prior dominates, the fit keeps each light's own direction and weight.
    memo = {}
    start = _cut_lights(sky, 24, memo=memo)
    target = DomeTargets.shared(memo, sky, ONES, BT709_LUMINANCE).target(*fit_target_size(24))
    free = refit_lights(start, target, soft=True)
    held = refit_lights(start, target, soft=True, prior=1e4)
    moved = [math.acos(min(1.0, float(a.direction @ b.direction))) for a, b in zip(start, held)]
    assert max(moved) < 1e-4
    before = np.array([light.illuminance for light in start])
    after = np.array([light.illuminance for light in held])
    np.testing.assert_allclose(after, before, rtol=2e-4, atol=1e-6 * before.max())
    # … while the free fit does move them (else the test would prove nothing).
    assert max(math.acos(min(1.0, float(a.direction @ b.direction))) for a, b in zip(start, free)) > 1e-2
    # What the cones emit, per channel, is the cut's either way (the weights live on the simplex).
    facing = facing_fraction(np.array([light.angle for light in start]))
    np.testing.assert_allclose((after / facing[:, None]).sum(axis=0), (before / facing[:, None]).sum(axis=0),
                               rtol=1e-9)


def _parameters_cost(terms, directions, logits, total, frames, steps):
    """``terms.cost`` with the fit's parameters moved by ``steps`` (logits, first and second tangent offsets)."""
    count = len(directions)
    moved = directions + steps[count:2 * count, None] * frames[..., 0] + steps[2 * count:, None] * frames[..., 1]
    moved /= np.linalg.norm(moved, axis=1, keepdims=True)
    shifted = logits + steps[:count]
    weights = total * np.exp(shifted - shifted.max())
    return terms.cost(moved, weights / (np.exp(shifted - shifted.max()).sum()))


@pytest.mark.parametrize("which", ["prior", "glossy", "both"])
def test_the_terms_gauss_newton_gradient_is_half_the_cost_slope(sky, which):
    # The Levenberg–Marquardt step solves (JᵀJ + μD) δ = Jᵀr: Jᵀr must be −½ ∇cost, checked by central differences
    # of the terms' cost over the step's own parameters (logits, two tangent offsets per light).
    memo = {}
    start = _cut_lights(sky, 6, memo=memo)
    directions = np.array([light.direction for light in start])
    half_angles = np.radians([light.angle for light in start]) / 2
    facing = facing_fraction(np.array([light.angle for light in start]))
    luminance = (np.array([light.illuminance for light in start]) / facing[:, None]) @ BT709_LUMINANCE
    sample, dome, dome_rgb = dome_glossy_sample(memo, sky, ONES, BT709_LUMINANCE, GLOSSY_BAR_ALPHA, 64)
    target = DomeTargets.shared(memo, sky, ONES, BT709_LUMINANCE).target(*fit_target_size(6))
    goal = GlossyGoal(sample, dome * 1.05, dome_rgb * 1.05, 0.3) if which != "prior" else None
    # The prior measured from lights displaced from where they are now, so that its gradient is not zero.
    rng = np.random.default_rng(3)
    terms = FitTerms.of(0.05 if which != "glossy" else 0.0, goal, directions, luminance * rng.uniform(0.7, 1.3, 6),
                        half_angles, facing, target.irradiance @ BT709_LUMINANCE)
    if terms.prior is not None:
        terms = FitTerms(type(terms.prior)(terms.prior.directions + rng.normal(0, 0.02, (6, 3)),
                                           terms.prior.weights, terms.prior.direction_strength,
                                           terms.prior.weight_strength), terms.glossy)
    total = float(luminance.sum())
    logits = np.log(luminance)
    frames = tangent_frame(directions)
    normal_matrix, gradient = np.zeros((18, 18)), np.zeros(18)
    terms.add_to(normal_matrix, gradient, directions, luminance, frames, total)
    slope = np.empty(18)
    for index in range(18):
        step = np.zeros(18)
        step[index] = 1e-6
        slope[index] = (_parameters_cost(terms, directions, logits, total, frames, step)
                        - _parameters_cost(terms, directions, logits, total, frames, -step)) / 2e-6
    np.testing.assert_allclose(gradient, -0.5 * slope, rtol=2e-3, atol=2e-3 * np.abs(slope).max())
    assert np.all(np.linalg.eigvalsh(normal_matrix) > -1e-9 * np.abs(normal_matrix).max())


@pytest.mark.parametrize("n", [8, 32])
def test_a_kept_rig_meets_the_glossy_bar_it_was_held_to(sky, n):
    memo = {}
    result = cut_environment(sky, n, fit_targets=memo, keep_glossy=GLOSSY_BAR_ALPHA)
    normals = CHECK_SAMPLE_NORMALS if n <= 16 else GLOSSY_SAMPLE_NORMALS
    sample, dome, _ = dome_glossy_sample(memo, sky, ONES, BT709_LUMINANCE, GLOSSY_BAR_ALPHA, normals)
    table = energy_table(sky)
    peers = [cut_environment(sky, n, method="debevec2005", table=table).lights,
             cut_environment(sky, n, method="debevec2005", table=table,
                             regions=sample_regions(table, n, "variance2009")).lights]
    bar = np.min([glossy_errors(peer, sample, dome, BT709_LUMINANCE) for peer in peers], axis=0)
    mine = glossy_errors(result.lights, sample, dome, BT709_LUMINANCE)
    assert np.all(mine <= bar * (1.0 if n <= 16 else 1.0 - PRIOR_MARGIN) + 1e-12), (mine, bar)
    assert result.energy_captured == pytest.approx(1.0, abs=1e-9)


def test_kept_glossy_holds_against_the_evaluator_and_keeps_the_diffuse_lead():
    # The evaluator's own sample (512 normals × 3 views, not the fit's), its stated sampling error, and the
    # diffuse error certified: the kept default no worse on glossy than either plain cut, far better on diffuse —
    # where the plain fit misses the glossy bar (else this would prove nothing).
    sky = sun_and_sky(64, radius=0.1)
    reference = DomeReference(sky, scale=ONES, rotation=np.eye(3), luminance_weights=BT709_LUMINANCE,
                              up=np.array([0.0, 1.0, 0.0]), effects=("diffuse", "glossy"),
                              glossy_alpha=GLOSSY_BAR_ALPHA)
    table = energy_table(sky)
    n = 24
    kept = reference.evaluate(cut_environment(sky, n, keep_glossy=GLOSSY_BAR_ALPHA).lights)
    plain = reference.evaluate(cut_environment(sky, n).lights)
    median = reference.evaluate(cut_environment(sky, n, method="debevec2005", table=table).lights)
    variance = reference.evaluate(cut_environment(sky, n, method="debevec2005", table=table,
                                                  regions=sample_regions(table, n, "variance2009")).lights)
    missed = []
    for alpha in GLOSSY_BAR_ALPHA:
        mine, free = kept["glossy"][f"{alpha:g}"], plain["glossy"][f"{alpha:g}"]
        best = min(median["glossy"][f"{alpha:g}"]["relRMS"], variance["glossy"][f"{alpha:g}"]["relRMS"])
        assert mine["relRMS"] <= best + mine["samplingError"], alpha
        missed.append(free["relRMS"] > best + free["samplingError"])
    assert any(missed)
    assert kept["diffuse"]["relRMS"] < min(plain["diffuse"]["relRMS"], median["diffuse"]["relRMS"],
                                           variance["diffuse"]["relRMS"])


def test_which_plans_keep_glossy():
    from types import SimpleNamespace as S
    # A bare dome (a rig for any asset) keeps the standard reading, E⊥ = W above 16 lights, unless asked.
    bare = plan_effects(None)
    assert bare.any_asset and bare.kept_glossy() == () and bare.kept_glossy(asked=True) == GLOSSY_BAR_ALPHA
    matte = S(surfaces=[1], diffuse=True, glossy_roughness=(), near_mirror=False, shadows=True, background=False)
    assert plan_effects(matte).kept_glossy() == ()
    # Lights that carry a glossy lobe keep it, at its own α = r².
    rough = S(surfaces=[1], diffuse=True, glossy_roughness=(0.8,), near_mirror=False, shadows=True, background=False)
    assert plan_effects(rough).kept_glossy() == (0.64,)
    # The dome keeps smoother lobes (hybrid): the lights carry none.
    smooth = S(surfaces=[1], diffuse=True, glossy_roughness=(0.4,), near_mirror=False, shadows=True, background=False)
    assert plan_effects(smooth).dome_mode == "hybrid" and plan_effects(smooth).kept_glossy(asked=True) == ()
    assert plan_effects(smooth, "replace").kept_glossy() == (0.16,)
    assert Plan("residual", "", ("diffuse",), any_asset=True).kept_glossy(asked=True) == ()


def test_no_glossy_kept_is_the_plain_fit_to_the_byte(sky):
    plain = cut_environment(sky, 32)
    unkept = cut_environment(sky, 32, keep_glossy=())
    for a, b in zip(plain.lights, unkept.lights):
        assert a.direction.tobytes() == b.direction.tobytes() and a.illuminance.tobytes() == b.illuminance.tobytes()
    kept = cut_environment(sky, 32, keep_glossy=GLOSSY_BAR_ALPHA)
    assert [light.region for light in kept.lights] != [light.region for light in plain.lights]
