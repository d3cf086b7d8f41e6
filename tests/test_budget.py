"""The error budget (#5): the effects a scene uses decide the dome mode, what is simulated, and N."""

from __future__ import annotations

import json
import os

import numpy as np
import pytest
from pxr import Sdf, Usd, UsdGeom, UsdLux, UsdShade

import usdlightcut.evaluation as evaluate
from usdlightcut import BadInputError, convert
from usdlightcut.budget import AUTO_LADDER, DEFAULT_TOLERANCE, plan_effects
from usdlightcut.pipeline import check_rig, evaluate_rig, publish, read_provenance
from usdlightcut.core.sampling import SummedAreaTable, median_cut_Debevec2005, refinable_sampler

from conftest import SAMPLE_NAMES, SAMPLES, write_rgb_exr

DOME = "/World/Sky"


def sun_and_sky(height=128, width=256) -> np.ndarray:
    """A blue sky, a grey ground and a sun 3° across, 2000× the sky: a map with a clear answer."""
    theta = (np.arange(height) + 0.5) / height * np.pi
    phi = (np.arange(width) + 0.5) / width * 2 * np.pi
    t, p = np.meshgrid(theta, phi, indexing="ij")
    d = np.stack([np.sin(p) * np.sin(t), np.cos(t), -np.cos(p) * np.sin(t)], -1)
    rgb = np.where(d[..., 1:2] > 0, np.array([0.3, 0.5, 1.0]), np.array([0.2, 0.2, 0.2]))
    sun = np.array([0.4, 0.7, 0.3]) / np.linalg.norm([0.4, 0.7, 0.3])
    rgb = rgb + (d @ sun > np.cos(np.radians(1.5)))[..., None] * np.array([2000.0, 1800.0, 1500.0])
    return rgb.astype(np.float32)


def scene_stage(folder, *, material=None, ground=False, camera=False, name="stage.usda") -> str:
    """A dome of :func:`sun_and_sky` over one sphere (``material``: UsdPreviewSurface inputs) and maybe a ground."""
    write_rgb_exr(os.path.join(str(folder), "sky.exr"), sun_and_sky())
    path = os.path.join(str(folder), name)
    stage = Usd.Stage.CreateNew(path)
    UsdGeom.Xform.Define(stage, "/World")
    UsdLux.DomeLight.Define(stage, DOME).CreateTextureFileAttr(Sdf.AssetPath("./sky.exr"))
    ball = UsdGeom.Sphere.Define(stage, "/World/Ball")
    if material is not None:
        look = UsdShade.Material.Define(stage, "/World/Looks/Look")
        shader = UsdShade.Shader.Define(stage, "/World/Looks/Look/Surface")
        shader.CreateIdAttr("UsdPreviewSurface")
        for key, value in material.items():
            shader.CreateInput(key, Sdf.ValueTypeNames.Float).Set(value)
        look.CreateSurfaceOutput().ConnectToSource(shader.ConnectableAPI(), "surface")
        UsdShade.MaterialBindingAPI.Apply(ball.GetPrim()).Bind(look)
    if ground:
        UsdGeom.Cube.Define(stage, "/World/Pedestal").AddTranslateOp().Set((0, -2, 0))
    if camera:
        UsdGeom.Camera.Define(stage, "/World/Camera")
    stage.GetRootLayer().Save()
    return path


CLAY = {"roughness": 1.0}
ROUGH_GLOSS = {"roughness": 0.75}
CHROME = {"roughness": 0.02, "metallic": 1.0}


class TestOnlyTheEffectsPresentAreSimulated:
    def test_a_matte_sphere_simulates_diffuse_alone_and_needs_fewer_lights_than_a_glossy_one(self, tmp_path,
                                                                                             monkeypatch):
        (tmp_path / "m").mkdir()
        matte = scene_stage(tmp_path / "m", material=CLAY)

        def never(*args, **kwargs):
            raise AssertionError("an effect the scene does not use was simulated")

        with monkeypatch.context() as patch:
            for module, name in ((evaluate.glossy, "environment_glossy"), (evaluate.glossy, "lights_glossy"),
                                 (evaluate.shadow, "environment_shadow"), (evaluate.shadow, "lights_shadow")):
                patch.setattr(module, name, never)
            conversion = convert(matte)
        assert conversion.plan.effects == ("diffuse",) and conversion.plan.dome_mode == "replace"
        assert list(conversion.budget["errors"]) == ["diffuse"]
        assert conversion.budget["met"] and conversion.budget["errors"]["diffuse"] <= DEFAULT_TOLERANCE
        report = conversion.report()
        assert report["budget"]["n"] == conversion.n == report["n"]

        (tmp_path / "g").mkdir()
        glossy = convert(scene_stage(tmp_path / "g", material=ROUGH_GLOSS))
        assert glossy.plan.effects == ("diffuse", "glossy") and glossy.plan.glossy_roughness == (0.75,)
        assert set(glossy.budget["errors"]) == {"diffuse", "glossy r=0.75"}
        assert glossy.n > conversion.n, (glossy.budget["steps"], conversion.budget["steps"])

    def test_the_glossy_effect_is_evaluated_at_the_materials_roughness(self, tmp_path, monkeypatch):
        seen = []
        original = evaluate.glossy.environment_glossy

        def spy(rgb, normals, views, alpha, **kwargs):
            seen.append(alpha)
            return original(rgb, normals, views, alpha, **kwargs)

        monkeypatch.setattr(evaluate.glossy, "environment_glossy", spy)
        # (no dome cache: the truth is computed here, not read back from another test's conversion)
        convert(scene_stage(tmp_path, material=ROUGH_GLOSS), n="auto", tolerance=0.2, cache=False)
        assert set(seen) == {0.5625}  # α = r² for r = 0.75

    def test_occluders_add_the_shadow_effect(self, tmp_path):
        conversion = convert(scene_stage(tmp_path, material=CLAY, ground=True), tolerance=0.05)
        assert conversion.plan.effects == ("diffuse", "shadow")
        assert set(conversion.budget["errors"]) == {"diffuse", "shadow"}

    def test_a_stage_without_geometry_is_budgeted_for_any_asset(self):
        plan = plan_effects(type("Scene", (), {"surfaces": []})())
        assert plan.effects == ("diffuse", "shadow") and plan.dome_mode == "replace"

    def test_nothing_to_simulate_gives_one_light(self, tmp_path):
        conversion = convert(scene_stage(tmp_path, material=CHROME))  # a lone chrome ball: the dome keeps it
        assert conversion.plan.dome_mode == "hybrid" and conversion.plan.effects == ()
        assert conversion.n == 1 and conversion.budget["errors"] == {} and conversion.budget["met"]


class TestDomeMode:
    def test_chrome_switches_to_hybrid_and_dome_mode_overrides_it(self, tmp_path):
        stage = scene_stage(tmp_path, material=CHROME, ground=True)
        hybrid = convert(stage, tolerance=0.05)
        assert hybrid.plan.dome_mode == "hybrid" and "near-mirror" in hybrid.plan.reason
        assert hybrid.plan.effects == ("diffuse", "shadow")  # the cube is unbound: diffuse grey
        layer = Sdf.Layer.FindOrOpen(hybrid.output_path)
        assert layer.GetAttributeAtPath(DOME + ".inputs:specular") is None  # the dome keeps specular
        assert layer.GetAttributeAtPath(DOME + ".inputs:diffuse").default == 0

        forced = convert(stage, output=str(tmp_path / "replace.usda"), dome_mode="replace", tolerance=0.05)
        assert forced.plan.dome_mode == "replace" and forced.plan.reason == "--dome-mode replace"
        assert any("near-mirror" in warning for warning in forced.warnings)
        layer = Sdf.Layer.FindOrOpen(forced.output_path)
        assert layer.GetAttributeAtPath(DOME + ".inputs:specular").default == 0

    def test_smooth_glossy_goes_to_the_dome_rough_glossy_stays_with_the_lights(self, tmp_path):
        (tmp_path / "a").mkdir()
        (tmp_path / "b").mkdir()
        smooth = convert(scene_stage(tmp_path / "a", material={"roughness": 0.4}), n=8)
        rough = convert(scene_stage(tmp_path / "b", material={"roughness": 0.8}), n=8)
        assert smooth.plan.dome_mode == "hybrid" and rough.plan.dome_mode == "replace"

    def test_the_command_line_says_which_part_carries_what(self, cli, tmp_path):
        stage = scene_stage(tmp_path, material=CHROME, ground=True, camera=True)
        process = cli(stage, "--tolerance", "5%")
        assert process.returncode == 0, process.stderr
        out = process.stdout
        assert "dome mode hybrid: near-mirror" in out
        assert "the lights carry diffuse, shadows; the dome keeps specular, background" in out
        assert "meets the tolerance 5%: diffuse" in out
        process = cli(stage, "--tolerance", "5%", "--dome-mode", "replace", "--json", "-o", tmp_path / "r.usda")
        report = json.loads(process.stdout)
        assert report["plan"]["domeMode"] == "replace" and report["plan"]["reason"] == "--dome-mode replace"


class TestAutomaticN:
    def test_monotone_in_the_tolerance_and_each_meets_it(self, tmp_path):
        stage = scene_stage(tmp_path, material=CLAY, ground=True)
        chosen = []
        for tolerance in (0.01, 0.02, 0.05, 0.1, 0.3):
            conversion = convert(stage, tolerance=tolerance, force=True)
            budget = conversion.budget
            assert budget["met"], budget
            margin = budget["evaluatorError"]
            assert all(error + margin[effect.split(" ")[0]] <= tolerance for effect, error in budget["errors"].items())
            chosen.append(conversion.n)
        assert chosen == sorted(chosen, reverse=True), chosen
        assert chosen[0] > chosen[-1]

    def test_the_chosen_rig_is_the_rig_of_that_n(self, tmp_path):
        stage = scene_stage(tmp_path, material=CLAY, ground=True)
        automatic = convert(stage, output=str(tmp_path / "auto.usda"), tolerance=0.02)
        fixed = convert(stage, output=str(tmp_path / "fixed.usda"), n=automatic.n)
        assert automatic.n in AUTO_LADDER and len(automatic.lights) == len(fixed.lights)
        for a, b in zip(automatic.lights, fixed.lights):
            assert np.array_equal(a.direction, b.direction) and np.array_equal(a.illuminance, b.illuminance)
        # The search brackets N: the chosen N meets the tolerance, the N below it on the ladder was tried
        # and misses it, and every N tried below the chosen one misses it too.
        steps = {step["n"]: step for step in automatic.budget["steps"]}
        margin = automatic.budget["evaluatorError"]

        def bound(step):
            return max(error + margin[effect.split(" ")[0]] * (1 + error) for effect, error in step["errors"].items())

        below = AUTO_LADDER[AUTO_LADDER.index(automatic.n) - 1]
        assert automatic.n in steps and bound(steps[automatic.n]) <= 0.02 and below in steps
        assert all(bound(step) > 0.02 for n, step in steps.items() if n < automatic.n)
        assert len(steps) < AUTO_LADDER.index(automatic.n) + 1, "bracketing tries fewer N than walking"

    def test_an_unreachable_tolerance_warns_and_keeps_the_best(self, tmp_path):
        conversion = convert(scene_stage(tmp_path, material=CLAY, ground=True), tolerance=1e-6, max_n=8)
        assert not conversion.budget["met"] and conversion.n <= 8
        assert any("no N up to 8 meets the tolerance" in warning for warning in conversion.warnings)

    def test_the_refined_cut_is_the_fresh_cut_at_every_n(self):
        rng = np.random.default_rng(5)
        sat = SummedAreaTable.from_energy(rng.gamma(0.3, size=(64, 128)))
        cut = refinable_sampler(sat)
        for n in AUTO_LADDER[:14]:
            assert cut.regions(n) == median_cut_Debevec2005(sat, n)
        with pytest.raises(ValueError, match="cannot go back"):
            cut.regions(3)

    @pytest.mark.parametrize("arguments, message", [
        (("-n", "16", "--tolerance", "2%"), "cannot go with -n 16"),
        (("--tolerance", "0"), "above 0 and below 100%"),
        (("--tolerance", "lots"), "a fraction like 0.02"),
        (("-n", "many"), "takes a whole number >= 1 or auto"),
    ])
    def test_bad_budget_options_are_one_line(self, cli, tmp_path, arguments, message):
        process = cli(scene_stage(tmp_path, material=CLAY), *arguments)
        assert process.returncode == 2 and message in process.stderr
        assert len(process.stderr.strip().splitlines()) == 1 and not (tmp_path / "stage.lightcut.usda").exists()


class TestProvenance:
    def test_an_automatic_rig_records_its_rule_and_goes_stale_when_the_scene_changes(self, tmp_path):
        stage = scene_stage(tmp_path, material=CLAY)
        conversion = convert(stage, tolerance=0.05)
        recorded = read_provenance(conversion.output_path)
        assert recorded["nRule"] == "auto" and recorded["tolerance"] == 0.05
        assert recorded["domeModeRule"] == "auto" and recorded["budget"] == "replace: diffuse"
        assert check_rig(stage).up_to_date
        assert check_rig(stage, n="auto", tolerance=0.05).up_to_date
        assert not check_rig(stage, n="auto", tolerance=0.02).up_to_date
        assert publish(stage).action == "unchanged"

        # The ball becomes chrome: the rig was budgeted for another scene.
        layer = Sdf.Layer.FindOrOpen(stage)
        layer.GetAttributeAtPath("/World/Looks/Look/Surface.inputs:roughness").default = 0.02
        layer.Save()
        result = check_rig(stage)
        assert not result.up_to_date and "the scene's effects changed" in result.reasons[0]
        again = publish(stage)
        assert again.action == "regenerated" and again.conversion.plan.dome_mode == "hybrid"
        assert read_provenance(stage.replace(".usda", ".lightcut.usda"))["tolerance"] == 0.05  # kept

    def test_a_fixed_rig_keeps_its_n_and_asked_mode(self, tmp_path):
        stage = scene_stage(tmp_path, material=CLAY)
        convert(stage, n=12, dome_mode="hybrid")
        recorded = read_provenance(stage.replace(".usda", ".lightcut.usda"))
        assert recorded["nRule"] == "fixed" and recorded["domeModeRule"] == "asked" and "budget" not in recorded
        layer = Sdf.Layer.FindOrOpen(stage)
        layer.GetAttributeAtPath("/World/Looks/Look/Surface.inputs:roughness").default = 0.02
        layer.Save()
        assert check_rig(stage).up_to_date  # nothing was chosen from the scene


class TestReviewFindings:
    def test_a_rough_metal_is_carried_as_diffuse(self, tmp_path):
        conversion = convert(scene_stage(tmp_path, material={"roughness": 0.95, "metallic": 1.0}), tolerance=0.05)
        assert conversion.plan.effects == ("diffuse",) and conversion.n > 1

    def test_the_threshold_reads_the_materials_own_roughness(self, tmp_path):
        (tmp_path / "a").mkdir()
        # 0.68 is reported as 0.7 (to 0.05) but is smoother than the threshold
        conversion = convert(scene_stage(tmp_path / "a", material={"roughness": 0.68}), n=4)
        assert conversion.plan.dome_mode == "hybrid"

    @pytest.mark.parametrize("options, message", [
        ({"n": None}, "-n must be a whole number"),
        ({"n": float("nan")}, "-n must be a whole number"),
        ({"n": 2.5}, "-n must be a whole number"),
        ({"n": True}, "-n must be a whole number"),
        ({"tolerance": [0.1]}, "--tolerance"),
        ({"tolerance": float("nan")}, "--tolerance"),
        ({"max_n": 2.7}, "--max-n must be a whole number"),
        ({"max_n": float("inf")}, "--max-n must be a whole number"),
        ({"max_n": 100000}, "--max-n must be at most 4096"),
        ({"n": 8, "max_n": 16}, "--max-n bounds an automatic N"),
    ])
    def test_bad_budget_values_in_the_api(self, tmp_path, options, message):
        stage = scene_stage(tmp_path, material=CLAY)
        with pytest.raises(BadInputError, match=message):
            convert(stage, **options)
        assert not os.path.exists(stage.replace(".usda", ".lightcut.usda"))

    def test_a_tolerance_in_percent_is_the_same_tolerance(self, tmp_path):
        stage = scene_stage(tmp_path, material=CLAY)
        convert(stage, tolerance="1.1%", n="auto")
        assert read_provenance(stage.replace(".usda", ".lightcut.usda"))["tolerance"] == 0.011
        assert check_rig(stage, n="auto", tolerance=0.011).up_to_date

    def test_publish_keeps_an_automatic_rigs_tolerance_and_max_n(self, tmp_path):
        stage = scene_stage(tmp_path, material=CLAY, ground=True)
        assert publish(stage, tolerance=0.05, max_n=12).action == "created"
        recorded = read_provenance(stage.replace(".usda", ".lightcut.usda"))
        assert recorded["maxN"] == 12 and recorded["tolerance"] == 0.05
        assert check_rig(stage, n="auto").up_to_date  # "auto" at the rig's own tolerance
        assert publish(stage, n="auto").action == "unchanged"
        assert publish(stage).action == "unchanged"

    def test_a_missed_tolerance_is_recorded_and_strict_fails(self, cli, tmp_path):
        stage = scene_stage(tmp_path, material=CLAY, ground=True)
        process = cli(stage, "--tolerance", "0.1%", "--max-n", "4", "--strict")
        assert process.returncode == 5 and "no N up to 4 meets the tolerance 0.1%" in process.stderr
        recorded = read_provenance(stage.replace(".usda", ".lightcut.usda"))
        assert recorded["toleranceMet"] is False and recorded["maxN"] == 4 and recorded["n"] <= 4
        assert cli(stage, "--tolerance", "50%", "--strict", "-q", "--force").returncode == 0

    def test_variants_with_an_automatic_n_hold_the_chosen_rig(self, tmp_path):
        stage = scene_stage(tmp_path, material=CLAY)
        conversion = convert(stage, tolerance=0.05, variants=[64])
        layer = Sdf.Layer.FindOrOpen(conversion.output_path)
        selections = dict(layer.GetPrimAtPath("/World").variantSelections)
        assert selections["lightcutLOD"] == f"n{conversion.n}"
        names = layer.GetPrimAtPath("/World").variantSets["lightcutLOD"].variants.keys()
        assert set(names) == {"n64", f"n{conversion.n}", "dome"}

    def test_add_mode_says_the_budget_is_of_the_lights_alone(self, tmp_path):
        conversion = convert(scene_stage(tmp_path, material=CLAY), dome_mode="add", tolerance=0.05)
        assert "the budget measures the lights alone" in conversion.plan.reason


#: The scenes with materials and cameras (the other samples are a sphere on a ground).
SCENES = ("turntable", "product_shot", "interior")


@pytest.mark.parametrize("name", SAMPLE_NAMES)
def test_every_golden_rig_meets_the_default_tolerance_on_the_evaluator(name):
    """The evaluator at full resolution, reading the committed layer as a renderer does."""
    stage = os.path.join(SAMPLES, name, "stage.usda")
    rig = os.path.join(SAMPLES, name, "stage.lightcut.usda")
    recorded = read_provenance(rig)
    assert recorded["nRule"] == "auto" and recorded["tolerance"] == DEFAULT_TOLERANCE and recorded["toleranceMet"]
    # What the scene asks for, written out here: a plan that dropped an effect would fail.
    expected = {
        "turntable": ("replace", ["diffuse", "shadow"], []),
        "product_shot": ("hybrid", ["diffuse", "shadow"], []),
        "interior": ("replace", ["diffuse", "glossy", "shadow"], [0.75 ** 2]),
    }.get(name, ("replace", ["diffuse", "shadow"], []))  # a sphere on a ground, no materials
    mode, names, glossy = expected
    assert recorded["domeMode"] == mode
    report = evaluate_rig(stage, rig, effects=names, glossy_alpha=glossy or None)
    errors = [report["diffuse"]["relRMS"], report["shadow"]["relRMS"]]
    errors += [error["relRMS"] for error in report.get("glossy", {}).values()]
    assert max(errors) <= DEFAULT_TOLERANCE, (name, errors)


@pytest.mark.slow
@pytest.mark.parametrize("name", SAMPLE_NAMES)
def test_automatic_n_is_monotone_in_the_tolerance_on_every_sample(name, tmp_path):
    stage = os.path.join(SAMPLES, name, "stage.usda")
    chosen = [convert(stage, output=str(tmp_path / f"{k}.usda"), tolerance=tolerance).n
              for k, tolerance in enumerate((0.01, 0.02, 0.05))]
    assert chosen == sorted(chosen, reverse=True), chosen


#: The bound (largest error plus the truth's margin) of the rig of each N on the samples, as
#: ``benchmarks/budget_samples.py``'s conversions measured them (December 2026): what the N search's
#: model of the error is tried on. Not monotone: courtyard meets 2 % at 96 and misses it at 128–256;
#: studio meets 5 % at 6 and misses it at 8–16.
SAMPLE_BOUNDS = {
    "courtyard": {1: 0.767, 2: 0.4219, 3: 0.2687, 4: 0.195, 6: 0.1754, 8: 0.106, 12: 0.0912, 16: 0.066, 24: 0.0484,
                  32: 0.0316, 48: 0.0307, 64: 0.0279, 96: 0.0199, 128: 0.0226, 192: 0.0244, 256: 0.0214, 384: 0.0098},
    "interior": {1: 1.0106, 2: 0.4753, 3: 0.2687, 4: 0.195, 6: 0.1754, 8: 0.106, 12: 0.0912, 16: 0.066, 24: 0.0555,
                 32: 0.0316, 48: 0.0307, 64: 0.0279, 96: 0.0199, 128: 0.0256, 192: 0.0288, 256: 0.0301, 384: 0.0098},
    "product_shot": {1: 0.9213, 2: 0.2852, 3: 0.1229, 4: 0.0977, 6: 0.0728, 8: 0.0628, 12: 0.0348, 16: 0.0229,
                     24: 0.0173, 32: 0.0098, 48: 0.009},
    "studio": {1: 1.0209, 2: 0.4071, 3: 0.1727, 4: 0.2045, 6: 0.0425, 8: 0.0536, 12: 0.0758, 16: 0.0591, 24: 0.0486,
               32: 0.0387, 48: 0.0437, 64: 0.0264, 96: 0.0244, 128: 0.0205, 192: 0.0124, 256: 0.0142, 384: 0.0081},
    "sun_sky": {1: 0.0609, 2: 0.0406, 3: 0.0404, 4: 0.0175, 6: 0.0135, 8: 0.02, 12: 0.0168},
    "sunset": {1: 0.9441, 2: 0.3841, 3: 0.2624, 4: 0.2787, 6: 0.1742, 8: 0.1602, 12: 0.093, 16: 0.0852, 24: 0.068,
               32: 0.0465, 48: 0.0299, 64: 0.0238, 96: 0.0207, 128: 0.0149, 192: 0.0104, 256: 0.007},
    "turntable": {1: 1.0208, 2: 0.4071, 3: 0.1727, 4: 0.2045, 6: 0.0425, 8: 0.0536, 12: 0.0758, 16: 0.0868,
                  24: 0.0491, 32: 0.0382, 48: 0.0446, 64: 0.0265, 96: 0.0245, 128: 0.0195, 192: 0.0128, 256: 0.0119},
}


def test_the_n_search_finds_the_walks_n_on_the_samples_error_curves_with_fewer_fits():
    from usdlightcut.budget.ladder import bracketed_n, smallest_n

    walked = searched = 0
    for name, bounds in SAMPLE_BOUNDS.items():
        ladder = tuple(bounds)
        chosen_n = []
        for tolerance in [0.02 + 0.0025 * k for k in range(25)]:  # 2 % to 8 %
            def measure(n):  # a rung the curve lacks is one the search should not have needed
                return {"diffuse": bounds[n]}, None
            walk, walk_steps, _ = smallest_n(measure, tolerance, ladder)
            chosen, steps, met = bracketed_n(measure, tolerance, ladder)
            assert met and chosen.n == walk.n, (name, tolerance, [step.n for step in steps])
            walked, searched = walked + len(walk_steps), searched + len(steps)
            chosen_n.append(chosen.n)
        assert chosen_n == sorted(chosen_n, reverse=True), (name, chosen_n)  # a looser tolerance, no more lights
    # Measured: 1372 fits walking from N = 1, 707 bracketed (the search before the jumps: 868).
    assert searched <= 0.55 * walked, (searched, walked)
