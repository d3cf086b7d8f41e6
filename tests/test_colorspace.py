"""Luminance weights from the texture's colour space."""

import numpy as np
import pytest
from pxr import Sdf, Usd, UsdLux

from usdlightcut import BadInputError, convert
from usdlightcut.core.colour import luminance_weights, luminance_weights_from_chromaticities, resolve_color_space

from conftest import make_dome_stage, reference_integral, write_rgb_exr

ACESCG_CHROMATICITIES = (0.713, 0.293, 0.165, 0.830, 0.128, 0.044, 0.32168, 0.33767)


def saturated_map():
    """Red on the left half, blue on the right: the weights decide the first cut."""
    rgb = np.zeros((32, 64, 3), np.float32)
    rgb[:, :32, 0] = 1.0
    rgb[:, 32:, 2] = 3.2
    return rgb


def stage_with(tmp_path, rgb, *, color_space=None, header=None, name="sky"):
    write_rgb_exr(tmp_path / f"{name}.exr", rgb, header_extra=header)
    path = make_dome_stage(tmp_path, f"./{name}.exr", name=f"{name}.usda")
    if color_space:
        stage = Usd.Stage.Open(path)
        UsdLux.DomeLight(stage.GetPrimAtPath("/World/Sky")).GetTextureFileAttr().SetColorSpace(color_space)
        stage.Save()
    return path


def test_colour_science_leaves_no_mocks_behind():
    import sys
    from unittest import mock

    luminance_weights("ACEScg")
    assert not [name for name, module in sys.modules.items() if isinstance(module, mock.Mock)]


class TestWeights:
    def test_known_spaces_sum_to_one_and_differ(self):
        rec709, acescg, rec2020 = (luminance_weights(n) for n in ("lin_rec709", "ACEScg", "lin_rec2020"))
        for weights in (rec709, acescg, rec2020):
            assert weights.sum() == pytest.approx(1.0)
        assert not np.allclose(rec709, acescg, atol=1e-3)
        np.testing.assert_allclose(acescg, [0.2722287, 0.6740818, 0.0536895], atol=1e-6)

    def test_chromaticities_give_the_same_weights_as_the_name(self):
        np.testing.assert_allclose(luminance_weights_from_chromaticities(ACESCG_CHROMATICITIES),
                                   luminance_weights("ACEScg"), atol=2e-4)

    def test_a_negative_weight_counts_by_its_magnitude_and_unknown_names_are_refused(self):
        # ACES2065-1: Y = 0.3439664 R + 0.7281661 G − 0.0721325 B (SMPTE ST 2065-1).
        y = np.array([0.3439664, 0.7281661, 0.0721325])
        np.testing.assert_allclose(luminance_weights("ACES2065-1"), y / y.sum(), atol=1e-6)
        with pytest.raises(BadInputError, match="unknown colour space"):
            luminance_weights("rec709-ish")

    def test_a_pure_blue_dome_under_aces2065_keeps_its_blue(self):
        from usdlightcut import cut_environment

        rgb = np.zeros((16, 32, 3), np.float32)
        rgb[..., 2] = 1.0
        rgb[3:5, 7:9] = 20.0
        for method in ("irradiance-fit", "debevec2005"):
            lights = cut_environment(rgb, 8, luminance_weights=luminance_weights("ACES2065-1"), method=method).lights
            np.testing.assert_allclose(np.sum([l.illuminance for l in lights], axis=0), reference_integral(rgb),
                                       rtol=1e-9)

    def test_order_of_precedence(self):
        assert resolve_color_space("ACEScg", "lin_rec2020", ACESCG_CHROMATICITIES)[2] == "--colorspace"
        assert resolve_color_space(None, "lin_rec2020", ACESCG_CHROMATICITIES)[0] == "lin_rec2020"
        assert resolve_color_space(None, None, ACESCG_CHROMATICITIES)[0] == "EXR chromaticities"
        rec709 = (0.64, 0.33, 0.30, 0.60, 0.15, 0.06, 0.3127, 0.3290)
        assert resolve_color_space(None, None, rec709)[0] == "lin_rec709"


class TestConversion:
    def test_acescg_changes_a_saturated_cut_and_not_a_grey_one(self, tmp_path):
        rgb = saturated_map()
        plain = convert(stage_with(tmp_path, rgb, name="a"), n=2)
        aces = convert(stage_with(tmp_path, rgb, color_space="ACEScg", name="b"), n=2)
        # Red weighs 0.2126 vs 0.2722, blue 0.0722 vs 0.0537: the balance moves.
        assert sorted(l.region for l in plain.lights) != sorted(l.region for l in aces.lights)
        for result in (plain, aces):  # the energy is the same RGB either way
            np.testing.assert_allclose(np.sum([l.illuminance for l in result.lights], axis=0),
                                       reference_integral(rgb), rtol=1e-9)
        grey = np.repeat(np.random.default_rng(0).gamma(0.5, size=(32, 64, 1)), 3, axis=-1).astype(np.float32)
        g709 = convert(stage_with(tmp_path, grey, name="c"), n=16).lights
        gaces = convert(stage_with(tmp_path, grey, color_space="ACEScg", name="d"), n=16).lights
        assert sorted(l.region for l in g709) == sorted(l.region for l in gaces)
        for a, b in zip(sorted(g709, key=lambda l: l.region), sorted(gaces, key=lambda l: l.region)):
            np.testing.assert_allclose(a.direction, b.direction, atol=1e-6)

    def test_header_override_metadata_and_report(self, tmp_path):
        path = stage_with(tmp_path, saturated_map(), header={"chromaticities": ACESCG_CHROMATICITIES})
        result = convert(path, n=2)
        meta = dict(Sdf.Layer.OpenAsAnonymous(result.output_path).customLayerData)["usdlightcut"]
        assert (meta["colorSpace"], meta["colorSpaceSource"]) == ("EXR chromaticities", "EXR chromaticities")
        layer = Sdf.Layer.OpenAsAnonymous(result.output_path)
        unlabelled = layer.GetAttributeAtPath("/World/Sky_lightcut/light_000.inputs:color")
        assert not unlabelled.HasInfo("colorSpace")  # no Gf.ColorSpace name for bare chromaticities
        result = convert(path, n=2, colorspace="ACEScg")
        layer = Sdf.Layer.OpenAsAnonymous(result.output_path)
        color = layer.GetAttributeAtPath("/World/Sky_lightcut/light_000.inputs:color")
        assert color.GetInfo("colorSpace") == "lin_ap1_scene"  # the Gf.ColorSpace name
        result = convert(path, n=2, colorspace="ACES2065-1")
        layer = Sdf.Layer.OpenAsAnonymous(result.output_path)
        assert layer.GetAttributeAtPath("/World/Sky_lightcut/light_000.inputs:color").GetInfo("colorSpace") == "lin_ap0_scene"
        total = np.sum([light.illuminance for light in result.lights], axis=0)
        np.testing.assert_allclose(total, reference_integral(saturated_map()), rtol=1e-9)  # every channel kept
