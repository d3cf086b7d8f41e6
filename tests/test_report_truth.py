"""
``--report`` takes up the budget's truth (``DomeReference(reuse=…)``): the numbers are those of a fresh
evaluation, digit for digit, the bound it states holds against the texel sum computed by brute force, and the
budget's truth it started from is left as it was.
"""

from __future__ import annotations

import json
import os
import threading
import time

import numpy as np
import pytest

from conftest import SAMPLES, sun_sky_map
from test_certified_truth import brute_irradiance, brute_shadow, maps, relative_rms
from usdlightcut.core.cut import cut_environment, energy_table
from usdlightcut.cut_cache import DeferredTable
from usdlightcut.evaluation import DomeReference, REPORT_SHARE

UNIT = dict(scale=np.ones(3), rotation=np.eye(3), up=np.array([0.0, 1.0, 0.0]))
EFFECTS = ("diffuse", "shadow")


def budget_like(rgb, **dome):
    """A truth as the budget makes it: certified to a tenth of a 2 % tolerance, never tightened."""
    return DomeReference(rgb, **{**UNIT, **dome}, effects=EFFECTS, accuracy=2e-3, tighten=None)


@pytest.mark.parametrize("name, rgb", list(maps()), ids=[name for name, _ in maps()])
@pytest.mark.parametrize("n", [4, 64])
def test_a_report_on_the_budgets_truth_is_a_fresh_reports_digit_for_digit(name, rgb, n):
    lights = cut_environment(rgb, n, scale=UNIT["scale"], rotation=UNIT["rotation"]).lights
    budget = budget_like(rgb)
    reused = DomeReference(rgb, **UNIT, effects=EFFECTS, reuse=budget)
    assert reused.sums is budget.sums  # taken up, not made again
    fresh = DomeReference(rgb, **UNIT, effects=EFFECTS)
    assert json.dumps(reused.evaluate(lights), sort_keys=True) == json.dumps(fresh.evaluate(lights), sort_keys=True)


@pytest.mark.parametrize("name, rgb", list(maps()), ids=[name for name, _ in maps()])
def test_the_bound_a_report_on_the_budgets_truth_states_holds_against_brute_force(name, rgb):
    lights = cut_environment(rgb, 64, scale=UNIT["scale"], rotation=UNIT["rotation"]).lights
    reference = DomeReference(rgb, **UNIT, effects=EFFECTS, reuse=budget_like(rgb))
    report = reference.evaluate(lights)
    diffuse, shadow = reference.truths["diffuse"][0], reference.truths["shadow"][0]
    for effect, truth, exact in (("diffuse", diffuse, brute_irradiance(rgb, diffuse.normals)),
                                 ("shadow", shadow, brute_shadow(rgb, UNIT["up"]))):
        bound = report["aggregation"][effect]["bound"]
        # Tightened to a tenth of the error it reports (the finest bound aside), and true.
        assert bound <= max(REPORT_SHARE * report[effect]["relRMS"], 1e-5), (effect, bound)
        # Float32 products in the dense diffuse sums add ~1e-7 on top of what the bound covers.
        assert relative_rms(truth.irradiance, exact) <= bound + 1e-6, effect


def test_the_budgets_truth_is_left_as_it_was_by_a_report_that_takes_it_up():
    rgb = next(maps())[1]
    budget = budget_like(rgb)
    before = {effect: (truths[0].irradiance.copy(), dict(truths[0].aggregation))
              for effect, truths in budget.truths.items()}
    lights = cut_environment(rgb, 16, scale=UNIT["scale"], rotation=UNIT["rotation"]).lights
    report = DomeReference(rgb, **UNIT, effects=EFFECTS, reuse=budget).evaluate(lights)
    assert report["aggregation"]["diffuse"]["bound"] < before["diffuse"][1]["bound"]  # the report refined further
    for effect, (irradiance, aggregation) in before.items():
        assert np.array_equal(budget.truths[effect][0].irradiance, irradiance)
        assert budget.truths[effect][0].aggregation == aggregation


def test_a_truth_of_another_dome_is_not_taken_up():
    rgb = next(maps())[1]
    lights = cut_environment(rgb, 16, scale=UNIT["scale"], rotation=UNIT["rotation"]).lights
    for other in (budget_like(rgb, scale=np.full(3, 2.0)), budget_like(rgb.copy()),
                  budget_like(rgb, up=np.array([0.0, 0.0, 1.0]))):
        reference = DomeReference(rgb, **UNIT, effects=EFFECTS, reuse=other)
        assert reference.sums is not other.sums
        fresh = DomeReference(rgb, **UNIT, effects=EFFECTS)
        assert json.dumps(reference.evaluate(lights)) == json.dumps(fresh.evaluate(lights))


def test_the_rounds_of_a_refinement_are_the_same_whatever_was_asked_before():
    # A truth taken up at a looser bound than the one it was made to reads the round a fresh truth stops at.
    rgb = next(maps())[1]
    made = DomeReference(rgb, **UNIT, effects=("diffuse",), accuracy=5e-4, tighten=None).truths["diffuse"][0]
    for accuracy in (1e-2, 2e-3, 5e-4, 2e-4):
        fresh = DomeReference(rgb, **UNIT, effects=("diffuse",), accuracy=accuracy).truths["diffuse"][0]
        adopted = made.adopted(accuracy)
        assert np.array_equal(adopted.irradiance, fresh.irradiance)
        assert adopted.aggregation == fresh.aggregation and adopted.aggregation["bound"] <= accuracy


def test_convert_report_on_the_budgets_truth_is_what_evaluate_says(tmp_path):
    from usdlightcut.cli.convert import _evaluation
    from usdlightcut.options import ConvertOptions
    from usdlightcut.orchestration import convert
    from usdlightcut.pipeline import evaluate_rig

    stage = os.path.join(SAMPLES, "product_shot", "stage.usda")
    options = ConvertOptions(output=str(tmp_path / "rig.usda"), cache=False)
    kept = {}
    conversion = convert(stage, options, keep=kept)
    budget = kept["reference"].truths["diffuse"][0]
    rounds = len(budget._refinement.history)
    report = _evaluation(stage, conversion, options, None, kept["environment"], kept["reference"])
    assert len(budget._refinement.history) > rounds  # the report went on from the budget's rounds
    fresh = evaluate_rig(stage, conversion.output_path, effects=conversion.plan.effects)
    assert json.dumps(report, sort_keys=True) == json.dumps(fresh, sort_keys=True)


def test_a_warm_report_is_a_lookup_with_the_same_numbers(tmp_path, monkeypatch):
    from usdlightcut.cache import ArrayCache
    from usdlightcut.evaluation import refinement
    from usdlightcut.pipeline import evaluate_rig
    from usdlightcut.pipeline.evaluate import REPORT_TRUTH

    stage = os.path.join(SAMPLES, "product_shot", "stage.usda")
    rig = os.path.join(SAMPLES, "product_shot", "stage.lightcut.usda")
    cache = ArrayCache(str(tmp_path / "cache"))
    cold = evaluate_rig(stage, rig, effects=EFFECTS, cache=cache)
    assert json.dumps(cold, sort_keys=True) == json.dumps(evaluate_rig(stage, rig, effects=EFFECTS), sort_keys=True)

    def not_again(*arguments, **keywords):
        raise AssertionError("a truth refined again, not looked up")

    with monkeypatch.context() as patch:
        patch.setattr(refinement.Refinement, "__init__", not_again)
        warm = evaluate_rig(stage, rig, effects=EFFECTS, cache=cache)
        # Another rig (here: another effect measured) is not the entry's: its truths are made.
        with pytest.raises(AssertionError, match="refined again"):
            evaluate_rig(stage, rig, effects=("diffuse",), cache=cache)
    assert json.dumps(warm, sort_keys=True) == json.dumps(cold, sort_keys=True)
    # An entry that does not hold the truths asked is recomputed, not trusted.
    entries = [entry for entry in (tmp_path / "cache").rglob(f"{REPORT_TRUTH}.*") if entry.is_file()]
    assert len(entries) == 1  # the first report's (the diffuse one failed before it was made)
    for entry in entries:
        entry.write_bytes(entry.read_bytes()[: entry.stat().st_size // 2])
    assert json.dumps(evaluate_rig(stage, rig, effects=EFFECTS, cache=cache), sort_keys=True) == \
        json.dumps(cold, sort_keys=True)


def test_a_kept_entry_the_truths_refuse_is_replaced_by_the_truths_made(tmp_path, monkeypatch):
    from usdlightcut.cache import ArrayCache
    from usdlightcut.evaluation import refinement
    from usdlightcut.pipeline import evaluate as evaluation

    stage = os.path.join(SAMPLES, "product_shot", "stage.usda")
    rig = os.path.join(SAMPLES, "product_shot", "stage.lightcut.usda")
    cache, keys, made_key = ArrayCache(str(tmp_path / "cache")), [], evaluation._truth_key
    monkeypatch.setattr(evaluation, "_truth_key", lambda *arguments: keys.append(made_key(*arguments)) or keys[-1])
    cold = evaluation.evaluate_rig(stage, rig, effects=EFFECTS, cache=cache)
    # A well-formed entry that holds no truths (e.g. another version's layout): read back, refused.
    assert cache.put(evaluation.REPORT_TRUTH, keys[-1], {"energy": np.array([1.0])})
    again = evaluation.evaluate_rig(stage, rig, effects=EFFECTS, cache=cache)

    def not_again(*arguments, **keywords):
        raise AssertionError("a truth refined again, not looked up")

    with monkeypatch.context() as patch:  # the refused entry was replaced: the next report is a lookup
        patch.setattr(refinement.Refinement, "__init__", not_again)
        warm = evaluation.evaluate_rig(stage, rig, effects=EFFECTS, cache=cache)
    assert json.dumps(cold, sort_keys=True) == json.dumps(again, sort_keys=True) == json.dumps(warm, sort_keys=True)


def test_the_same_bytes_read_as_another_layout_are_another_truth(tmp_path):
    # A square map is an angular map or a mirrored ball by inputs:texture:format: other latlong maps, other truths.
    from pxr import Usd, UsdLux

    from conftest import make_dome_stage, write_rgb_exr
    from usdlightcut import convert
    from usdlightcut.cache import ArrayCache
    from usdlightcut.pipeline import evaluate_rig

    texture = write_rgb_exr(tmp_path / "square.exr", np.random.default_rng(3).gamma(0.5, size=(64, 64, 3)).astype(
        np.float32))
    stages = {}
    for layout in ("angular", "mirroredBall"):
        stages[layout] = make_dome_stage(tmp_path, "square.exr", name=f"{layout}.usda")
        stage = Usd.Stage.Open(stages[layout])
        UsdLux.DomeLight(stage.GetPrimAtPath("/World/Sky")).CreateTextureFormatAttr(layout)
        stage.GetRootLayer().Save()
    rig = str(tmp_path / "rig.usda")
    convert(stages["angular"], n=8, output=rig, cache=False)
    cache = ArrayCache(str(tmp_path / "cache"))
    for layout, stage in stages.items():
        kept = evaluate_rig(stage, rig, effects=EFFECTS, cache=cache)
        assert json.dumps(kept, sort_keys=True) == json.dumps(evaluate_rig(stage, rig, effects=EFFECTS),
                                                              sort_keys=True), layout


def test_a_budget_with_a_coarser_glossy_truth_still_gives_its_certified_ones():
    # The budget's glossy truth has a quarter of the blocks (not the report's), its finest block sums the same.
    rgb = sun_sky_map(32, 64, radius_deg=4.0)[0]
    everything = ("diffuse", "glossy", "shadow")
    budget = DomeReference(rgb, **UNIT, effects=everything, accuracy=2e-3, tighten=None, blocks={"glossy": 0.25},
                           glossy_alpha=(0.3,))
    lights = cut_environment(rgb, 16, scale=UNIT["scale"], rotation=UNIT["rotation"]).lights
    reused = DomeReference(rgb, **UNIT, effects=everything, glossy_alpha=(0.3,), reuse=budget)
    assert reused.sums is budget.sums and reused.truths["glossy"][0] is not budget.truths["glossy"][0]
    fresh = DomeReference(rgb, **UNIT, effects=everything, glossy_alpha=(0.3,))
    assert json.dumps(reused.evaluate(lights), sort_keys=True) == json.dumps(fresh.evaluate(lights), sort_keys=True)


def test_a_truth_given_its_energy_as_a_function_reads_it_only_to_measure_a_rig():
    # The budget starts its truth before the energy table is made: the function is called when a rig is measured.
    rgb = sun_sky_map(64, 128, radius_deg=2.0)[0]
    table = energy_table(rgb)
    asked = []

    def energy():
        asked.append(True)
        return table.total

    lazy = DomeReference(rgb, **UNIT, effects=EFFECTS, energy=energy)
    assert not asked
    given = DomeReference(rgb, **UNIT, effects=EFFECTS, energy=table.total)
    lights = cut_environment(rgb, 16, scale=UNIT["scale"], rotation=UNIT["rotation"]).lights
    assert json.dumps(lazy.evaluate(lights), sort_keys=True) == json.dumps(given.evaluate(lights), sort_keys=True)
    assert asked == [True]  # once
    # The table's total is ∫ Y dω: a constant dome of L = 1 gives 4π.
    assert DomeReference(np.ones((32, 64, 3), np.float32), **UNIT, effects=EFFECTS,
                         energy=lambda: energy_table(np.ones((32, 64, 3), np.float32)).total).energy \
        == pytest.approx(4 * np.pi, rel=1e-12)


def test_a_deferred_table_read_from_two_threads_at_once_is_made_once():
    made = []
    gate = threading.Barrier(2)

    def make():
        made.append(threading.get_ident())
        time.sleep(0.05)  # long enough for the other reader to arrive meanwhile
        return energy_table(np.ones((8, 16, 3), np.float32))

    table = DeferredTable(make)
    totals = []

    def read():
        gate.wait()
        totals.append(table.total)

    readers = [threading.Thread(target=read) for _ in range(2)]
    for reader in readers:
        reader.start()
    for reader in readers:
        reader.join()
    assert len(made) == 1 and totals[0] == totals[1] == pytest.approx(4 * np.pi, rel=1e-12)
