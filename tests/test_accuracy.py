"""
The evaluator against closed forms, and the irradiance fit against the
plain median cut.

Closed forms used (derived here, not taken from the package):

-   Constant dome of radiance L: irradiance πL for every normal.
-   Ground point at distance D from the centre of a unit sphere resting on
    the ground: the sphere hides a cap of half-angle σ, sin σ = 1/D, whose
    axis makes cos θ = 1/D with the ground normal; as cos θ = sin σ the cap
    lies wholly above the horizon, touching it, and hides πL sin²σ cos θ.
    So E = πL (1 − 1/D³).
-   GGX (Fresnel 1, height-correlated Smith) seen along the normal, v = n,
    under a constant dome: l ↔ h with dl = 4 (v·h) dh, l above the horizon
    ⇔ θh < 45°, Λ(v) = 0, so L_o / L = 2π ∫₀^{π/4} D(θ) cos θ sin θ /
    (1 + Λ(2θ)) dθ — a 1-D integral, done by Gauss–Legendre quadrature.
"""

from __future__ import annotations

import json
import math
import os
import subprocess
import sys

import numpy as np
import pytest

from conftest import (REFEREE, SAMPLES, emitted, reference_direction, reference_solid_angles, sun_sky_map,
                      write_rgb_exr)
from usdlightcut import cut_environment
from usdlightcut.core.effects import EFFECTS
from usdlightcut.evaluation import (
    TRUTHS,
    DomeReference,
    environment_glossy,
    environment_irradiance,
    environment_shadow,
    ground_points,
    irradiance_error,
    lights_irradiance,
    sphere_normals,
)
from usdlightcut.core.irradiance import cap_irradiance
from usdlightcut.core.lights import SOFT_SHADOW_MAX_N
from usdlightcut.core.rig import DistantLight, Region
from usdlightcut.core.colour import BT709_LUMINANCE

UNIT = dict(scale=np.ones(3), rotation=np.eye(3), luminance_weights=BT709_LUMINANCE)


def point_sources(height=64, width=128, texels=((10, 20), (30, 77), (50, 100), (5, 3), (40, 64))):
    """A black map with a few lit texels, and the lights that are exactly it."""
    rgb = np.zeros((height, width, 3), np.float32)
    dw = reference_solid_angles(height, width)
    lights = []
    for k, (j, i) in enumerate(texels):
        colour = np.array([1.0 + k, 2.0, 0.5 + 0.25 * k], np.float32) * 100.0
        rgb[j, i] = colour
        lights.append(DistantLight(reference_direction(i, j, height, width), colour.astype(float) * dw[j], 0.0,
                                   Region(j, j + 1, i, i + 1), 0.0))
    return rgb, lights


class TestEvaluatorClosedForms:
    def test_exact_distant_sources_have_no_error_in_any_effect(self):
        rgb, lights = point_sources()
        report = DomeReference(rgb, **UNIT).evaluate(lights)
        assert report["energy"] == pytest.approx(1.0, abs=1e-13)  # measured 1.8e-15
        # float32 products in the diffuse truth: rounding, not error (measured 3.2e-8, 3.9e-8 in a channel)
        assert report["diffuse"]["relRMS"] < 1e-7 and max(report["diffuse"]["relRMSrgb"]) < 1e-7
        for error in report["glossy"].values():  # float64 sums: measured 5e-15 at most
            assert error["relRMS"] < 1e-13
        assert report["shadow"]["relRMS"] < 1e-13  # measured 4e-16

    def test_a_wrong_rig_is_seen_as_wrong(self):
        rgb, lights = point_sources()
        moved = [DistantLight(-light.direction, light.illuminance, 0.0, light.region, 0.0) for light in lights]
        report = DomeReference(rgb, **UNIT).evaluate(moved)
        assert report["energy"] == pytest.approx(1.0, abs=1e-13)
        # Measured: diffuse 0.98, shadow 0.60, glossy 0.95 to 1.39.
        assert report["diffuse"]["relRMS"] > 0.9 and report["shadow"]["relRMS"] > 0.55
        assert min(error["relRMS"] for error in report["glossy"].values()) > 0.9

    def test_constant_dome_diffuse_is_pi_L(self):
        normals = sphere_normals(300)
        irradiance, _ = environment_irradiance(np.full((128, 256, 3), 2.0, np.float32), normals, block=2)
        # Measured: 1.8e-4 at most (blocks of 2×2 texels crossing a normal's horizon).
        np.testing.assert_allclose(irradiance, 2.0 * math.pi, rtol=2e-4)

    def test_constant_dome_shadow_of_a_resting_sphere(self):
        radiance = 1.5
        up = np.array([0.0, 1.0, 0.0])
        points, centre = ground_points(up)
        got = environment_shadow(np.full((256, 512, 3), radiance, np.float32), points, up, centre, **UNIT)
        distance = np.linalg.norm(points - centre, axis=1)
        expected = math.pi * radiance * (1.0 - 1.0 / distance**3)
        # Measured: 1.9e-3 at most (the sphere's rim crossing blocks of 2×2 texels).
        np.testing.assert_allclose(got[:, 1], expected, rtol=2.2e-3)

    @pytest.mark.parametrize("alpha", [0.2, 0.5, 0.8])
    def test_constant_dome_glossy_seen_along_the_normal(self, alpha):
        nodes, weights = np.polynomial.legendre.leggauss(400)
        theta = (nodes + 1.0) * math.pi / 8.0  # [0, π/4]
        a2 = alpha * alpha
        distribution = a2 / (math.pi * (np.cos(theta) ** 2 * (a2 - 1.0) + 1.0) ** 2)
        tan_l = np.tan(2.0 * theta)
        smith = 0.5 * (-1.0 + np.sqrt(1.0 + a2 * tan_l**2))
        integrand = distribution * np.cos(theta) * np.sin(theta) / (1.0 + smith)
        albedo = 2.0 * math.pi * (math.pi / 8.0) * (weights @ integrand)
        normals = sphere_normals(12)
        got = environment_glossy(np.full((256, 512, 3), 3.0, np.float32), normals, normals, alpha, **UNIT)
        # Measured: 1.1e-5 at most (α = 0.2; blocks as points at their centroid).
        np.testing.assert_allclose(got, 3.0 * albedo, rtol=2e-5)
        assert 0.3 < albedo < 1.0  # masking and the horizon lose light, nothing gains

    def test_cap_kernel_matches_sampling_across_the_horizon(self):
        rng = np.random.default_rng(1)
        sigma = math.radians(5.0)
        cos_t = 1.0 - (1.0 - math.cos(sigma)) * rng.random(400_000)
        sin_t, phi = np.sqrt(1.0 - cos_t**2), 2.0 * math.pi * rng.random(400_000)
        directions = np.stack([sin_t * np.cos(phi), sin_t * np.sin(phi), cos_t], 1)
        for c in (-0.08, -0.03, 0.0, 0.04, 0.3):
            normal = np.array([math.sqrt(1 - c * c), 0.0, c])
            samples = np.maximum(directions @ normal, 0) * 2.0 / (1.0 + math.cos(sigma))
            # Within 4 standard errors of the Monte Carlo mean (measured: within 1.3).
            standard_error = samples.std() / math.sqrt(len(samples))
            assert cap_irradiance(np.array([c]), np.array([sigma]))[0] == pytest.approx(samples.mean(),
                                                                                         abs=4 * standard_error)

    def test_render_cost_of_a_constant_dome(self):
        report = DomeReference(np.ones((64, 128, 3), np.float32), effects=("diffuse",), **UNIT).evaluate(
            [DistantLight(np.array([0.0, 1.0, 0.0]), np.full(3, 4 * math.pi), 0.0, Region(0, 1, 0, 1), 1.0)]
        )
        # One sample's relative variance is 5/3 (see dome_samples_for_error).
        error = report["diffuse"]["relRMS"]
        samples = report["renderCost"]["domeSamplesForEqualDiffuseError"]
        assert samples == pytest.approx(5.0 / 3.0 / error**2, rel=1e-6)  # measured 1.2e-7

    def test_effects_not_asked_for_are_not_computed(self, monkeypatch):
        from usdlightcut.evaluation import glossy, shadow

        def refuse(*args, **kwargs):
            raise AssertionError("not asked for")

        for module, name in ((glossy, "environment_glossy"), (glossy, "lights_glossy"),
                             (shadow, "environment_shadow"), (shadow, "lights_shadow")):
            monkeypatch.setattr(module, name, refuse)
        rgb, lights = point_sources()
        report = DomeReference(rgb, effects=("diffuse",), **UNIT).evaluate(lights)
        assert set(report) == {"energy", "diffuse", "renderCost", "aggregation"}

    def test_the_table_of_effects_is_every_effect_in_order(self):
        assert tuple(TRUTHS) == EFFECTS
        rgb, lights = point_sources()
        report = DomeReference(rgb, **UNIT).evaluate(lights)
        assert list(report) == ["energy", "diffuse", "renderCost", "glossy", "shadow", "aggregation"]
        assert list(report["aggregation"]) == list(EFFECTS)


def sun_and_sky(height=128, width=256):
    """Sky 1, ground 0.25, a 3°-radius sun of 2000 at 40° elevation."""
    v = (np.arange(height) + 0.5) / height
    rgb = np.where(v < 0.5, 1.0, 0.25)[:, None, None] * np.ones((height, width, 3))
    sun = np.array([math.cos(math.radians(40)) * math.sin(1.0), math.sin(math.radians(40)),
                    -math.cos(math.radians(40)) * math.cos(1.0)])
    d = np.array([[reference_direction(i, j, height, width) for i in range(width)] for j in range(height)])
    rgb[d @ sun > math.cos(math.radians(3.0))] = 2000.0
    return rgb.astype(np.float32)


class TestIrradianceFit:
    @pytest.fixture(scope="class")
    @classmethod
    def sky(cls):
        return sun_and_sky()

    # Measured: the fit is 10.8, 12.5 and 4.5 times closer than the median cut.
    @pytest.mark.parametrize("n, gain", [(4, 9.5), (16, 11.0), (64, 4.0)])
    def test_beats_the_median_cut_and_keeps_energy(self, sky, n, gain):
        normals = sphere_normals(800)
        truth, _ = environment_irradiance(sky, normals)
        fitted = cut_environment(sky, n)
        plain = cut_environment(sky, n, method="debevec2005")
        fit_error = irradiance_error(truth, lights_irradiance(fitted.lights, normals))["relRMS"]
        plain_error = irradiance_error(truth, lights_irradiance(plain.lights, normals))["relRMS"]
        assert fit_error < plain_error / gain
        # Energy kept: Σ E⊥ by the hard rule (N > 16), what the cones emit by the soft one.
        carried = (lambda lights: np.sum([light.illuminance for light in lights], axis=0)) if n > SOFT_SHADOW_MAX_N \
            else emitted
        total, expected = carried(fitted.lights), carried(plain.lights)
        np.testing.assert_allclose(total, expected, rtol=1e-12)
        assert fitted.regions == plain.regions and "irradiance fit" in fitted.timings

    def test_rotation_turns_the_fitted_rig_exactly(self, sky):
        angle = 0.7
        rotation = np.array([[math.cos(angle), 0, math.sin(angle)], [0, 1, 0], [-math.sin(angle), 0, math.cos(angle)]])
        local = cut_environment(sky, 16).lights
        world = cut_environment(sky, 16, rotation=rotation).lights
        assert len(local) == len(world) == 16
        for a, b in zip(local, world, strict=True):
            np.testing.assert_allclose(rotation @ a.direction, b.direction, atol=1e-12)
            np.testing.assert_allclose(a.illuminance, b.illuminance, rtol=1e-12)

    def test_a_lone_sun_stays_where_it_is(self):
        height, width = 64, 128
        rgb = np.full((height, width, 3), 0.01, np.float32)
        rgb[20, 37] = 5.0e5
        lights = cut_environment(rgb, 8).lights
        brightest = max(lights, key=lambda light: light.illuminance[1])
        error = math.degrees(math.acos(min(1.0, brightest.direction @ reference_direction(37, 20, height, width))))
        assert error < 1e-3 * 180.0 / height  # a thousandth of a texel (measured: 3e-4)

    def test_same_input_same_lights(self, sky):
        a, b = cut_environment(sky, 32).lights, cut_environment(sky.copy(), 32).lights
        assert len(a) == len(b) == 32
        for x, y in zip(a, b, strict=True):
            assert np.array_equal(x.direction, y.direction) and np.array_equal(x.illuminance, y.illuminance)


@pytest.fixture
def sample_copy_of(tmp_path):
    """``sample_copy_of(name)``: the stage of a copy of that sample folder."""
    import shutil

    def copy(name: str) -> str:
        shutil.copytree(os.path.join(SAMPLES, name), tmp_path / name)
        return str(tmp_path / name / "stage.usda")

    return copy


@pytest.fixture
def small_sun_sky(tmp_path):
    """
    The sun_sky sample's stage over a 32×64 sun and sky of its own: where the command line is under test,
    not the rig's accuracy on the sample. The glossy truth costs about its map's height (14 s of CPU on the
    sample's 256 rows, 2 s on 32).
    """
    import shutil

    shutil.copytree(os.path.join(SAMPLES, "sun_sky"), tmp_path / "small")
    write_rgb_exr(tmp_path / "small" / "sun_sky.exr", sun_sky_map(32, 64)[0])
    return str(tmp_path / "small" / "stage.usda")


class TestCommandLine:
    def test_evaluate_prints_every_effect(self, cli, sample_copy_of, small_sun_sky):
        stage = sample_copy_of("sun_sky")
        assert cli(stage, "-n", 64, "-q", "--force").returncode == 0
        process = cli("evaluate", stage, "--effects", "diffuse", "--json")
        assert process.returncode == 0, process.stderr
        report = json.loads(process.stdout)
        # The energy as the cones emit it: 64 lights (the hard rule, E⊥ = W) emit up to 0.1 % more than Σ E⊥
        # (measured 1 + 7.5e-5: a sun's small cone and the sky's of at most 7.245°); diffuse 0.064 %.
        assert 1.0 - 1e-7 < report["energy"] < 1.001 and report["diffuse"]["relRMS"] < 0.0007
        assert report["renderCost"]["lights"] == 64 and "glossy" not in report
        text = cli("evaluate", stage, "--effects", "diffuse")
        assert text.returncode == 0 and "diffuse" in text.stdout and "glossy" not in text.stdout
        # Without --effects, every effect, glossy at its three roughnesses (on a small map: see small_sun_sky).
        assert cli(small_sun_sky, "-n", 64, "-q", "--force").returncode == 0
        process = cli("evaluate", small_sun_sky, "--json")
        assert process.returncode == 0, process.stderr
        report = json.loads(process.stdout)
        assert {"energy", "diffuse", "renderCost", "glossy", "shadow"} <= set(report)
        assert set(report["glossy"]) == {"0.2", "0.5", "0.8"} and report["renderCost"]["lights"] == 64
        # Distant lights miss a sharper lobe's reflection of the sun more: measured glossy 8.3 %, 1.5 % and
        # 0.65 % at α = 0.2, 0.5, 0.8, diffuse 0.49 %.
        glossy = [report["glossy"][alpha]["relRMS"] for alpha in ("0.2", "0.5", "0.8")]
        assert glossy[0] > glossy[1] > glossy[2] > report["diffuse"]["relRMS"]
        assert report["diffuse"]["relRMS"] < 0.0055

    def test_evaluate_bad_input(self, cli, tmp_path):
        stage = os.path.join(SAMPLES, "sun_sky", "stage.usda")
        missing = cli("evaluate", stage, tmp_path / "none.usda")
        assert missing.returncode == 2 and missing.stderr.count("\n") == 1 and "Traceback" not in missing.stderr
        assert cli("evaluate", stage, "--effects", "sparkle").returncode == 2

    def test_report_after_converting_and_what_the_dome_modes_do(self, cli, small_sun_sky):
        # The dome modes' identities hold on any map (a small one: see small_sun_sky); the accuracy of the
        # sample's 64-light rig is test_evaluate_prints_every_effect's.
        stage = small_sun_sky
        reports = {}
        for mode, effects in (("replace", "diffuse"), ("hybrid", "diffuse,glossy"), ("add", "diffuse")):
            out = stage.replace("stage.usda", f"{mode}.usda")
            process = cli(stage, "-n", 64, "--dome-mode", mode, "-o", out, "--report-effects", effects, "--json")
            assert process.returncode == 0, process.stderr
            reports[mode] = json.loads(process.stdout)["evaluation"]
        assert reports["replace"]["diffuse"]["relRMS"] < 0.0055 and "glossy" not in reports["replace"]  # 0.49 %
        # Hybrid: the dome keeps its specular, the lights have none.
        assert all(error["relRMS"] < 1e-12 for error in reports["hybrid"]["glossy"].values())
        assert reports["hybrid"]["diffuse"]["relRMS"] == pytest.approx(reports["replace"]["diffuse"]["relRMS"], rel=1e-6)
        # Add: the dome's light counted twice. The error is then the lights themselves, whose RMS differs
        # from the dome's by at most their own error (the triangle inequality); measured 1 + 7.1e-4.
        assert reports["add"]["diffuse"]["relRMS"] == pytest.approx(1.0, abs=reports["replace"]["diffuse"]["relRMS"])
        # (-n 8: what --report-effects measures does not depend on how N is chosen)
        text = cli(stage, "-n", 8, "-o", stage.replace("stage.usda", "t.usda"), "--report-effects", "shadow")
        assert text.returncode == 0 and "shadow (sphere)" in text.stdout and "glossy GGX" not in text.stdout
        # A bare --report measures the effects the scene uses: a sphere on a ground, no materials.
        scene = json.loads(cli(stage, "-n", 8, "-o", stage.replace("stage.usda", "s.usda"), "--report", "--json").stdout)
        assert {"diffuse", "shadow"} <= set(scene["evaluation"]) and "glossy" not in scene["evaluation"]


@pytest.mark.skipif(not os.path.exists(REFEREE), reason="the shared referee (../shared/tools/check_rig.py) is not beside this checkout")
@pytest.mark.parametrize("name", ["courtyard", "studio", "sunset"])
def test_our_evaluator_agrees_with_the_referee(name, golden_referee):
    from usdlightcut.pipeline import evaluate_rig

    folder = os.path.join(SAMPLES, name)
    stage, rig = os.path.join(folder, "stage.usda"), os.path.join(folder, "stage.lightcut.usda")
    referee = golden_referee(name)  # the referee's --json on the committed rig, run once a session (conftest.py)
    ours = evaluate_rig(stage, rig, effects=("diffuse",))
    # Ours is certified to its bound β (a tenth of the error it reports): the true error is within β·(1 + r) of
    # it. The referee has its own blocks and normals (other normals: a sampling spread of a few percent of
    # the error); measured: studio 0.0352 % against the referee's 0.0343 % (2.6 %).
    bound = ours["aggregation"]["diffuse"]["bound"]
    assert bound <= 0.1 * ours["diffuse"]["relRMS"] + 1e-12
    assert abs(ours["diffuse"]["relRMS"] - referee["relRMS"]) <= bound * (1 + referee["relRMS"]) + 0.03 * referee["relRMS"]
    # Energy: the referee's Σ E⊥, ours what the cones emit, E⊥·2/(1 + cos θ): at these N (> 16: E⊥ = W, cones
    # of at most 7.245°) between 1 and 1.001 times the referee's.
    assert referee["energy"] - 1e-10 <= ours["energy"] <= referee["energy"] * 1.001
    # The committed rigs (-n auto: 96, 192 and 128 lights) measure 0.094 %, 0.034 % and 0.096 %.
    assert referee["relRMS"] <= 0.0012 and ours["diffuse"]["relRMS"] <= 0.0012


class TestReadingRigsLikeARenderer:
    """`evaluate` reads any rig: the same light authored another way must measure the same."""

    def test_exposure_normalize_and_multipliers_are_read(self, sample_copy_of):
        from pxr import Sdf
        from usdlightcut.pipeline import evaluate_rig

        stage = sample_copy_of("sun_sky")
        golden = evaluate_rig(stage, effects=("diffuse",))["diffuse"]["relRMS"]

        def same_light_other_units(spec):
            intensity = spec.attributes["inputs:intensity"].default
            angle = math.radians(spec.attributes["inputs:angle"].default)
            # normalize off: intensity is radiance, E⊥ = L·π·sin²(angle/2); and exposure 1 halves it.
            spec.attributes["inputs:normalize"].default = False
            spec.attributes["inputs:intensity"].default = intensity / (math.pi * math.sin(angle / 2) ** 2) / 2.0
            Sdf.AttributeSpec(spec, "inputs:exposure", Sdf.ValueTypeNames.Float).default = 1.0

        rig = stage.replace("stage.usda", "stage.lightcut.usda")
        layer = Sdf.Layer.FindOrOpen(rig)
        brightest = [spec for spec in _walk(layer.pseudoRoot) if spec.typeName == "DistantLight"][0]
        same_light_other_units(brightest)
        layer.Save()
        # Measured: the same to 9e-8 (the new intensity rounded to float32).
        assert evaluate_rig(stage, effects=("diffuse",))["diffuse"]["relRMS"] == pytest.approx(golden, rel=1e-6)
        # A diffuse multiplier of 0 on the first light is seen (it carries a few % of the light): measured 128
        # times the rig's own error (the 8-light rig; 326 times on the former 4-light one).
        Sdf.AttributeSpec(brightest, "inputs:diffuse", Sdf.ValueTypeNames.Float).default = 0.0
        layer.Save()
        assert evaluate_rig(stage, effects=("diffuse",))["diffuse"]["relRMS"] > 100 * golden

    def test_a_light_that_is_not_a_light_is_bad_input(self, cli, sample_copy_of):
        from pxr import Sdf

        stage = sample_copy_of("sun_sky")
        rig = stage.replace("stage.usda", "stage.lightcut.usda")
        layer = Sdf.Layer.FindOrOpen(rig)
        light = [spec for spec in _walk(layer.pseudoRoot) if spec.typeName == "DistantLight"][0]
        light.attributes["inputs:intensity"].default = float("nan")
        layer.Save()
        process = cli("evaluate", stage)
        assert process.returncode == 2 and process.stderr.count("\n") == 1 and "not a finite" in process.stderr
        garbage = stage.replace("stage.usda", "garbage.usda")
        open(garbage, "w").write("#usda 1.0\n( this is not usda\n")
        process = cli("evaluate", stage, garbage)
        assert process.returncode == 2 and "cannot open rig layer" in process.stderr.splitlines()[-1]
        assert "Traceback" not in process.stderr


def _walk(spec):
    for child in spec.nameChildren:
        yield child
        yield from _walk(child)


@pytest.mark.skipif(not os.path.exists(REFEREE), reason="the shared referee (../shared/tools/check_rig.py) is not beside this checkout")
@pytest.mark.parametrize("variant", ["rotated", "z-up", "exposure and temperature"])
def test_dome_input_variants_pass_the_referee(tmp_path, variant):
    """
    Issue #3's bar is energy within 1e-6 and relRMS ≤ 1.5 % at N = 64; held to what we measure: energy
    within 1.5e-8 (float32 intensities), relRMS 0.158 %, 0.158 % and 0.108 % at N = 64.
    """
    import shutil

    from pxr import Sdf, Usd, UsdGeom, UsdLux
    from usdlightcut import convert

    shutil.copy(os.path.join(SAMPLES, "sunset", "sunset.exr"), tmp_path)
    stage = Usd.Stage.CreateNew(str(tmp_path / "stage.usda"))
    UsdGeom.SetStageUpAxis(stage, "Z" if variant == "z-up" else "Y")
    UsdGeom.Xform.Define(stage, "/World")
    parent = UsdGeom.Xform.Define(stage, "/World/Env")
    dome = UsdLux.DomeLight.Define(stage, "/World/Env/Sky")
    dome.CreateTextureFileAttr(Sdf.AssetPath("./sunset.exr"))
    dome.CreateTextureFormatAttr("latlong")
    if variant == "rotated":
        parent.AddRotateXOp().Set(-20.0)
        dome.AddRotateYOp().Set(57.0)
    elif variant == "z-up":
        dome.AddRotateXOp().Set(90.0)
    else:
        dome.CreateExposureAttr(1.5)
        dome.CreateEnableColorTemperatureAttr(True)
        dome.CreateColorTemperatureAttr(4300.0)
    stage.Save()
    # N = 64 as issue #3 asks (-n auto may choose 16 or fewer, whose soft cones read below 1 on the referee's Σ E⊥).
    rig = convert(str(tmp_path / "stage.usda"), n=64).output_path
    process = subprocess.run([sys.executable, REFEREE, str(tmp_path / "stage.usda"), rig, "--json"],
                             capture_output=True, text=True)
    referee = json.loads(process.stdout.splitlines()[0])
    assert abs(referee["energy"] - 1.0) < 1e-7 and referee["relRMS"] <= 0.0017
