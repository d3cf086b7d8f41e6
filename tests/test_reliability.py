"""
Reliability, round 2 (issue 16): the dome, the API boundary and the command line.

Each test is named after the class of input it guards against; the texture
classes are in test_reliability_texture.py, the output classes in
test_reliability_outputs.py.
"""

from __future__ import annotations

import math
from types import SimpleNamespace
import os
import re
import stat
import subprocess
import sys

import numpy as np
import pytest
from pxr import Gf, Sdf, Usd, UsdGeom, UsdLux

from usdlightcut import BadInputError, check_rig, convert, cut_environment, evaluate_rig
from usdlightcut.cli import main

from conftest import emitted, make_dome_stage, reference_integral, write_rgb_exr


def one_line(capsys) -> str:
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "Traceback" not in err, err
    return err


def edit(path, change):
    stage = Usd.Stage.Open(path)
    change(stage)
    stage.Save()


@pytest.fixture
def two_skies(tmp_path):
    """Three maps of different light: ``a`` (bright red), ``b`` (dim blue), ``c`` (green)."""
    maps = {}
    for name, value in (("a", (8.0, 1.0, 1.0)), ("b", (0.5, 0.5, 2.0)), ("c", (1.0, 3.0, 1.0))):
        rgb = np.ones((8, 16, 3), np.float32) * np.float32(value)
        write_rgb_exr(tmp_path / f"{name}.exr", rgb)
        maps[name] = rgb
    return maps


class TestTimeSampledTexture:
    """Class 1: a time-sampled inputs:texture:file is read at the conversion's time, by USD's rule."""

    def stage(self, tmp_path, samples, default=None):
        path = make_dome_stage(tmp_path)

        def animate(stage):
            attribute = UsdLux.DomeLight(stage.GetPrimAtPath("/World/Sky")).CreateTextureFileAttr()
            if default is not None:
                attribute.Set(Sdf.AssetPath(default))
            for time, asset in samples:
                attribute.Set(Sdf.AssetPath(asset), time)

        edit(path, animate)
        return path

    def test_class_01_samples_beat_a_default_and_the_time_picks_the_sample(self, tmp_path, two_skies):
        path = self.stage(tmp_path, [(1.0, "./a.exr")], default="./c.exr")
        result = convert(path, n=2)
        # One sample beside a default: the sample holds at every time (USD's rule), the default is never read.
        assert result.texture_asset == "./a.exr"
        np.testing.assert_allclose(emitted(result.lights),  # the soft rule: what the cones emit
                                   reference_integral(two_skies["a"]), rtol=1e-9)

    def test_class_01_an_animated_texture_is_refused_without_a_time_and_read_at_the_time_given(
            self, tmp_path, two_skies, capsys):
        path = self.stage(tmp_path, [(1.0, "./a.exr"), (10.0, "./b.exr")])
        with pytest.raises(BadInputError, match=r"animated.*a\.exr.*b\.exr.*--time"):
            convert(path, n=2)
        result = convert(path, n=2, time=10.0)
        assert result.texture_asset == "./b.exr"
        np.testing.assert_allclose(emitted(result.lights),  # the soft rule: what the cones emit
                                   reference_integral(two_skies["b"]), rtol=1e-9)
        assert main([path, "-n", "2", "--force", "-q"]) == 2 and "--time" in one_line(capsys)

    def test_class_01_check_reads_the_texture_of_the_recorded_time(self, tmp_path, two_skies):
        path = self.stage(tmp_path, [(1.0, "./a.exr"), (10.0, "./b.exr")])
        rig = convert(path, n=2, time=10.0).output_path
        assert check_rig(path, rig, time=10.0).up_to_date
        write_rgb_exr(tmp_path / "b.exr", two_skies["c"])  # the texture read at t = 10 changes
        assert not check_rig(path, rig, time=10.0).up_to_date


class TestFaintLight:
    """Class 4: light below float32's range is refused as overflow is."""

    @pytest.mark.parametrize("exposure", [-160.0, -300.0, -1000.0])
    def test_class_04_lights_that_underflow_a_float_are_refused(self, tmp_path, exposure, capsys):
        write_rgb_exr(tmp_path / "sky.exr", np.ones((8, 16, 3), np.float32))
        path = make_dome_stage(tmp_path, "./sky.exr", exposure=exposure)
        with pytest.raises(BadInputError, match="below a float inputs:intensity|emits no light"):
            convert(path, n=4)
        assert not os.path.exists(tmp_path / "stage.lightcut.usda")
        assert main([path, "-n", "4"]) == 2
        one_line(capsys)

    def test_class_04_faint_but_representable_light_converts_exactly(self, tmp_path):
        write_rgb_exr(tmp_path / "sky.exr", np.ones((8, 16, 3), np.float32))
        path = make_dome_stage(tmp_path, "./sky.exr", exposure=-100.0)
        result = convert(path, n=4)
        np.testing.assert_allclose(emitted(result.lights), 4 * math.pi * 2.0**-100, rtol=1e-9)  # as the cones emit it
        assert all(light.intensity > 0 for light in result.lights)


class TestInstancedDome:
    """Class 5: a dome inside an instance cannot be overridden by a layer."""

    def test_class_05_a_dome_inside_an_instance_is_refused(self, tmp_path, capsys):
        write_rgb_exr(tmp_path / "sky.exr", np.ones((8, 16, 3), np.float32))
        asset = make_dome_stage(tmp_path, "./sky.exr", name="asset.usda")
        path = str(tmp_path / "shot.usda")
        stage = Usd.Stage.CreateNew(path)
        for name in ("A", "B"):
            prim = stage.DefinePrim(f"/{name}")
            prim.GetReferences().AddReference("./asset.usda", "/World")
            prim.SetInstanceable(True)
        stage.Save()
        with pytest.raises(BadInputError, match="instance"):
            convert(path, n=2, dome="/A/Sky")
        assert main([path, "-n", "2", "--dome", "/A/Sky"]) == 2 and "instance" in one_line(capsys)
        with pytest.raises(BadInputError, match="instance"):
            check_rig(path, dome="/A/Sky")
        assert asset


class TestExtremeTransforms:
    """Class 6 and 12: extreme, singular or non-finite transforms."""

    @pytest.mark.parametrize("scale", [1e-170, 1e-160, 1e200, 1e250])
    def test_class_06_an_extreme_uniform_scale_keeps_the_directions(self, tmp_path, scale):
        rgb = np.zeros((8, 16, 3), np.float32)
        rgb[2, 5] = 50.0
        write_rgb_exr(tmp_path / "sky.exr", rgb)
        plain = make_dome_stage(tmp_path, "./sky.exr", name="plain.usda", parent_rotate=(0, 40, 0))
        scaled = make_dome_stage(tmp_path, "./sky.exr", name="scaled.usda", parent_rotate=(0, 40, 0))
        edit(scaled, lambda stage: UsdGeom.Xformable(stage.GetPrimAtPath("/World")).AddScaleOp(
            UsdGeom.XformOp.PrecisionDouble).Set(Gf.Vec3d(scale, scale, scale)))
        expected = convert(plain, n=1, method="debevec2005").lights[0]
        result = convert(scaled, n=1, method="debevec2005")
        np.testing.assert_allclose(result.lights[0].direction, expected.direction, atol=1e-12)
        layer = Sdf.Layer.FindOrOpen(result.output_path)
        assert not re.search(r"\b(nan|inf)\b", layer.ExportToString(), re.I)
        # Composed, the light points where the dome's texel does.
        stage = Usd.Stage.Open(scaled)
        stage.GetRootLayer().subLayerPaths.insert(0, result.output_path)
        (prim,) = [p for p in stage.Traverse() if p.IsA(UsdLux.DistantLight)]
        z = UsdGeom.Xformable(prim).ComputeLocalToWorldTransform(0).TransformDir(Gf.Vec3d(0, 0, 1))
        z = np.array(z) / np.abs(np.array(z)).max()  # scaled by the parent's 1e±200: take its direction
        z /= np.linalg.norm(z)
        np.testing.assert_allclose(z, expected.direction, atol=1e-9)

    @pytest.mark.parametrize("value", [float("nan"), float("inf"), -float("inf")])
    @pytest.mark.parametrize("where", ["dome", "parent"])
    def test_class_12_a_non_finite_matrix_is_bad_input(self, tmp_path, value, where, capsys):
        write_rgb_exr(tmp_path / "sky.exr", np.ones((8, 16, 3), np.float32))
        path = make_dome_stage(tmp_path, "./sky.exr")
        target = "/World/Sky" if where == "dome" else "/World"
        matrix = Gf.Matrix4d(1.0)
        matrix.SetRow(0, Gf.Vec4d(1.0, value, 0.0, 0.0))
        edit(path, lambda stage: UsdGeom.Xformable(stage.GetPrimAtPath(target)).AddTransformOp().Set(matrix))
        with pytest.raises(BadInputError, match="not finite"):
            convert(path, n=2)
        assert main([path, "-n", "2"]) == 2 and "not finite" in one_line(capsys)


class TestEmissionInputs:
    """Class 9: every emission input is checked before any C++ call sees it."""

    @pytest.mark.parametrize("name, value", [
        ("inputs:colorTemperature", float("nan")), ("inputs:colorTemperature", float("inf")),
        ("inputs:intensity", float("nan")), ("inputs:exposure", float("nan")), ("inputs:exposure", float("inf")),
        ("inputs:diffuse", float("nan")), ("inputs:specular", float("inf")),
    ])
    def test_class_09_a_non_finite_emission_input_is_one_line(self, tmp_path, name, value, cli):
        write_rgb_exr(tmp_path / "sky.exr", np.ones((8, 16, 3), np.float32))
        path = make_dome_stage(tmp_path, "./sky.exr")

        def author(stage):
            prim = stage.GetPrimAtPath("/World/Sky")
            UsdLux.LightAPI(prim).CreateEnableColorTemperatureAttr(True)
            prim.GetAttribute(name).Set(value)

        edit(path, author)
        if name == "inputs:colorTemperature":
            # A subprocess: usd-core's blackbody function crashes the process on NaN.
            process = subprocess.run([sys.executable, "-m", "usdlightcut", path, "-n", "2"], capture_output=True,
                                     text=True, timeout=120)
        else:  # no blackbody of a non-finite temperature to crash on: the command in this process
            process = cli(path, "-n", "2")
        assert process.returncode == 2, process.stderr
        assert process.stderr.count("\n") == 1 and name.split(":")[1] in process.stderr


class TestNotAFile:
    """Class 10: a texture that is a FIFO or a device never hangs."""

    @pytest.mark.parametrize("kind", ["fifo", "device", "link to a device"])
    def test_class_10_a_texture_that_is_not_a_regular_file_is_refused(self, tmp_path, kind):
        texture = tmp_path / "sky.exr"
        if kind == "fifo":
            os.mkfifo(texture)
        elif kind == "device":
            texture = "/dev/zero"
        else:
            os.symlink("/dev/zero", texture)
        path = make_dome_stage(tmp_path, str(texture))
        for command in ([path, "-n", "2"], ["check", path]):
            process = subprocess.run([sys.executable, "-m", "usdlightcut", *command], capture_output=True,
                                     text=True, timeout=60)
            assert process.returncode == 2, process.stderr
            assert "not a regular file" in process.stderr and process.stderr.count("\n") == 1
        if kind == "fifo":
            assert stat.S_ISFIFO(os.stat(texture).st_mode)


class TestBadArguments:
    """Class 12: bad input reported as internal errors."""

    @pytest.mark.parametrize("n", ["4294967297", "2147483648", "99999999999999999999"])
    def test_class_12_a_light_count_beyond_a_usd_int_is_bad_input_before_any_work(self, tmp_path, n, capsys):
        write_rgb_exr(tmp_path / "sky.exr", np.ones((8, 16, 3), np.float32))
        path = make_dome_stage(tmp_path, "./sky.exr")
        assert main([path, "-n", n]) == 2 and "-n" in one_line(capsys)
        with pytest.raises(BadInputError, match="at most"):
            convert(path, n=int(n))


class TestCompositionErrors:
    """Class 17: what hid the dome is said."""

    @pytest.mark.parametrize("broken", ["missing sublayer", "unparsable sublayer", "missing reference",
                                        "unparsable reference"])
    def test_class_17_the_composition_error_that_hid_the_dome_is_reported(self, tmp_path, broken, capsys):
        write_rgb_exr(tmp_path / "sky.exr", np.ones((8, 16, 3), np.float32))
        make_dome_stage(tmp_path, "./sky.exr", name="sky.usda")
        if broken.startswith("unparsable"):
            (tmp_path / "sky.usda").write_text("#usda 1.0\ndef Xform \"World\" {\n  this is not usda\n")
        if broken.startswith("missing"):
            os.remove(tmp_path / "sky.usda")
        path = str(tmp_path / "shot.usda")
        stage = Usd.Stage.CreateNew(path)
        if broken.endswith("sublayer"):
            stage.GetRootLayer().subLayerPaths.append("./sky.usda")
        else:
            stage.DefinePrim("/World").GetReferences().AddReference("./sky.usda")
        stage.Save()
        with pytest.raises(BadInputError, match="sky.usda"):
            convert(path, n=2)
        assert main([path, "-n", "2"]) == 2
        err = one_line(capsys)
        assert "no DomeLight" in err and "sky.usda" in err


class TestManyDomes:
    """Class 18: a thousand domes make a short line."""

    def test_class_18_many_domes_list_a_few_and_say_how_many(self, tmp_path, capsys):
        path = make_dome_stage(tmp_path, extra_domes=[f"/World/Dome{i:04d}" for i in range(1000)])
        with pytest.raises(BadInputError) as error:
            convert(path, n=2)
        message = str(error.value)
        assert "1001 domes" in message and len(message) < 400 and "/World/Sky" in message
        assert main([path, "-n", "2"]) == 2
        assert len(one_line(capsys)) < 400


class TestZeroReference:
    """Class 7: an error against a dome that gives no light is undefined, never 0."""

    def test_class_07_evaluating_against_a_black_dome_is_refused(self, tmp_path, capsys):
        write_rgb_exr(tmp_path / "sky.exr", np.ones((8, 16, 3), np.float32))
        path = make_dome_stage(tmp_path, "./sky.exr")
        rig = convert(path, n=2).output_path
        edit(path, lambda stage: UsdLux.LightAPI(stage.GetPrimAtPath("/World/Sky")).CreateIntensityAttr(0.0))
        with pytest.raises(BadInputError, match="no light"):
            evaluate_rig(path, rig)
        assert main(["evaluate", path, rig]) == 2 and "no light" in one_line(capsys)

    def test_class_07_the_metric_of_a_zero_reference_is_nan(self):
        from usdlightcut.evaluation import irradiance_error

        error = irradiance_error(np.zeros((5, 3)), np.ones((5, 3)))
        assert math.isnan(error["relRMS"]) and error.get("undefined")


class TestApiBoundary:
    """Class 8: the public cut validates its input as the command line does."""

    @pytest.mark.parametrize("bad", ["nan", "inf", "negative", "shape", "empty"])
    def test_class_08_cut_environment_refuses_what_the_command_refuses(self, bad):
        rgb = np.ones((8, 16, 3), np.float32)
        if bad == "nan":
            rgb[2, 3, 1] = np.nan
        elif bad == "inf":
            rgb[2, 3, 0] = np.inf
        elif bad == "negative":
            rgb[2, 3, 2] = -1.0
        elif bad == "shape":
            rgb = np.ones((8, 16), np.float32)
        else:
            rgb = np.ones((0, 16, 3), np.float32)
        with pytest.raises(BadInputError):
            cut_environment(rgb, 4)


# --- The property: any emission, any transform, exit 0 with the right light or 2 with one line ---

from hypothesis import HealthCheck, given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

NASTY = [float("nan"), float("inf"), -float("inf")]
emission = st.fixed_dictionaries({
    "intensity": st.sampled_from(NASTY + [-1.0, 0.0, 1e-30, 1e-3, 1.0, 7.5, 1e30, 1e38]),
    "exposure": st.sampled_from(NASTY + [-200.0, -20.0, 0.0, 3.0, 100.0, 200.0]),
    "color": st.tuples(*[st.sampled_from(NASTY + [-1.0, 0.0, 1e-20, 0.5, 1.0, 10.0])] * 3),
    "temperature": st.one_of(st.none(), st.sampled_from(NASTY + [-5.0, 0.0, 1500.0, 6500.0, 1e9])),
})
transform = st.fixed_dictionaries({
    "scale": st.tuples(*[st.sampled_from(NASTY + [0.0, 1e-170, 1e-3, 1.0, 2.0, 1e200, 1e300])] * 3),
    "uniform": st.booleans(),
    "angle": st.sampled_from([0.0, 33.0, 90.0, 180.0]),
    "on": st.sampled_from(["dome", "parent"]),
})


@pytest.mark.property
@settings(max_examples=max(6, settings.default.max_examples // 6), deadline=None,
          suppress_health_check=list(HealthCheck))
@given(emission=emission, transform=transform)
def test_any_emission_and_transform_exits_0_with_the_right_light_or_2_with_one_line(
        tmp_path_factory, cli, emission, transform):
    folder = tmp_path_factory.mktemp("property")
    rgb = np.random.default_rng(4).gamma(0.7, size=(8, 16, 3)).astype(np.float32)
    write_rgb_exr(folder / "sky.exr", rgb)
    path = make_dome_stage(folder, "./sky.exr")
    scale = transform["scale"] if not transform["uniform"] else (transform["scale"][0],) * 3

    def author(stage):
        dome = stage.GetPrimAtPath("/World/Sky")
        light = UsdLux.LightAPI(dome)
        light.CreateIntensityAttr(emission["intensity"])
        light.CreateExposureAttr(emission["exposure"])
        light.CreateColorAttr(Gf.Vec3f(*emission["color"]))
        if emission["temperature"] is not None:
            light.CreateEnableColorTemperatureAttr(True)
            light.CreateColorTemperatureAttr(emission["temperature"])
        target = UsdGeom.Xformable(dome if transform["on"] == "dome" else stage.GetPrimAtPath("/World"))
        target.AddRotateYOp().Set(transform["angle"])
        target.AddScaleOp(UsdGeom.XformOp.PrecisionDouble).Set(Gf.Vec3d(*scale))

    edit(path, author)
    arguments = [path, "-n", "4", "-q", "--write-json", str(folder / "rig.json")]
    if emission["temperature"] is not None and not math.isfinite(emission["temperature"]):
        # A subprocess: usd-core's blackbody function crashes the process on a non-finite temperature.
        process = subprocess.run([sys.executable, "-m", "usdlightcut", *arguments], capture_output=True, text=True,
                                 timeout=120)
    else:  # nothing known to crash a process: the command in this one (conftest's cli), the same exit and lines
        process = cli(*arguments)
    assert process.returncode in (0, 2), (process.returncode, process.stderr)
    if process.returncode == 2:
        assert process.stderr.count("\n") == 1 and "Traceback" not in process.stderr, process.stderr
        assert not os.path.exists(folder / "stage.lightcut.usda")
        return
    import json

    lights = json.loads((folder / "rig.json").read_text())["lights"]
    # Four lights: the soft rule's cones, whose energy is what they emit (E⊥·2/(1 + cos θ)), not Σ E⊥.
    total = emitted([SimpleNamespace(illuminance=light["illuminance"], angle=light["angle"]) for light in lights])
    assert np.all(np.isfinite(total)) and all(np.all(np.isfinite(light["direction"])) for light in lights)
    factor = emission["intensity"] * 2.0 ** emission["exposure"] * np.array(emission["color"], np.float64)
    if emission["temperature"] is not None:
        factor = factor * np.array(UsdLux.BlackbodyTemperatureAsRgb(emission["temperature"]))
    expected = reference_integral(rgb) * factor
    # Every channel's energy, to the rounding of what a layer records (7 significant digits of E⊥).
    np.testing.assert_allclose(total, expected, rtol=1e-6, atol=1e-6 * float(np.max(expected)))


class TestLayersThroughTheConversion:
    """Class 3, end to end: the layer read is chosen by the rule or by --layer, and said."""

    def stage(self, tmp_path, layers):
        from conftest import write_exr

        channels = {f"{name}.{c}": np.full((8, 16), value[i], np.float32)
                    for name, value in layers.items() for i, c in enumerate("RGB")}
        write_exr(tmp_path / "passes.exr", channels)
        return make_dome_stage(tmp_path, "./passes.exr")

    def test_class_03_beauty_is_read_and_named_and_layer_picks_another(self, tmp_path, capsys):
        path = self.stage(tmp_path, {"albedo": (0.2, 0.2, 0.2), "beauty": (3.0, 2.0, 1.0)})
        result = convert(path, n=2)
        assert result.texture_layer == "beauty" and result.report()["textureLayer"] == "beauty"
        np.testing.assert_allclose(emitted(result.lights),  # the soft rule: what the cones emit
                                   4 * math.pi * np.array([3.0, 2.0, 1.0]), rtol=1e-6)
        albedo = convert(path, n=2, layer="albedo", force=True)
        np.testing.assert_allclose(emitted(albedo.lights), 4 * math.pi * 0.2 * np.ones(3), rtol=1e-6)
        assert main([path, "-n", "2", "--layer", "beauty"]) == 0
        assert "of layer beauty" in capsys.readouterr().out

    def test_class_03_an_ambiguous_choice_is_refused_naming_the_flag(self, tmp_path, capsys):
        path = self.stage(tmp_path, {"albedo": (0.2, 0.2, 0.2), "diffuse": (1.0, 1.0, 1.0)})
        assert main([path, "-n", "2"]) == 2
        assert "--layer" in one_line(capsys)
        assert not os.path.exists(tmp_path / "stage.lightcut.usda")


class TestClosedStreams:
    """Class 13 (messages): a closed stdout or stderr is no internal error."""

    @pytest.mark.parametrize("closed", [">&-", "2>&-", ">&- 2>&-"])
    def test_class_13_a_closed_stdout_or_stderr_still_converts_or_exits_2(self, tmp_path, closed):
        write_rgb_exr(tmp_path / "sky.exr", np.ones((8, 16, 3), np.float32))
        path = make_dome_stage(tmp_path, "./sky.exr")
        command = f'"{sys.executable}" -m usdlightcut "{path}" -n 2 {closed}'
        assert subprocess.run(["bash", "-c", command], timeout=120).returncode == 0
        assert os.path.exists(tmp_path / "stage.lightcut.usda")
        bad = f'"{sys.executable}" -m usdlightcut "{tmp_path / "none.usda"}" -n 2 {closed}'
        assert subprocess.run(["bash", "-c", bad], timeout=120).returncode == 2


def test_a_diff_whose_first_layer_is_bad_exits_2_while_the_second_is_still_parsed(tmp_path):
    # diff opens the second layer in a thread: a process that exited meanwhile aborted (SIGABRT, 9 runs in 10).
    plain, big = str(tmp_path / "plain.usda"), str(tmp_path / "big.usda")
    Sdf.Layer.CreateNew(plain).Save()
    layer = Sdf.Layer.CreateNew(big)
    layer.customLayerData = {"usdlightcut": {"version": "0"}}
    scope = Sdf.PrimSpec(layer, "Rig", Sdf.SpecifierDef, "Scope")
    for index in range(4000):  # ~0.1 s of parsing
        light = Sdf.PrimSpec(scope, f"light_{index:04d}", Sdf.SpecifierDef, "DistantLight")
        Sdf.AttributeSpec(light, "inputs:intensity", Sdf.ValueTypeNames.Float).default = 1.0 + index
    layer.Save()
    for _ in range(3):
        process = subprocess.run([sys.executable, "-m", "usdlightcut", "diff", plain, big], capture_output=True,
                                 text=True, timeout=120)
        assert process.returncode == 2, (process.returncode, process.stderr)
        assert process.stderr.count("\n") == 1 and "is not a usdlightcut rig" in process.stderr


def test_class_09_a_rig_light_with_a_nan_colour_temperature_is_one_line(tmp_path):
    # The same class on the reading side: evaluate and diff read rigs through usd-core's blackbody too.
    write_rgb_exr(tmp_path / "sky.exr", np.ones((8, 16, 3), np.float32))
    path = make_dome_stage(tmp_path, "./sky.exr")
    rig = convert(path, n=2).output_path
    layer = Sdf.Layer.FindOrOpen(rig)
    light = layer.GetPrimAtPath("/World/Sky_lightcut/light_000")
    for name, type_name, value in (("inputs:enableColorTemperature", Sdf.ValueTypeNames.Bool, True),
                                   ("inputs:colorTemperature", Sdf.ValueTypeNames.Float, float("nan"))):
        Sdf.AttributeSpec(light, name, type_name).default = value
    layer.Save()
    for command in (["evaluate", path, rig, "--effects", "diffuse"], ["diff", rig, rig]):
        process = subprocess.run([sys.executable, "-m", "usdlightcut", *command], capture_output=True, text=True,
                                 timeout=120)
        assert process.returncode == 2, (command, process.returncode, process.stderr)
        assert process.stderr.count("\n") == 1 and "colorTemperature" in process.stderr
