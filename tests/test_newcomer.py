"""What tripped a newcomer (issue 20): the Pyblish flow, the plug-in path, USD's own validators, the licence."""

import json
import os
import shutil
import subprocess
import sys
import textwrap
import zipfile

import numpy as np
import pytest
from pxr import Usd, UsdValidation

from usdlightcut import check_rig, convert
from usdlightcut.pipeline.validation import VALIDATOR_NAME

from conftest import REPO, SAMPLE_NAMES, SAMPLES, make_dome_stage, write_rgb_exr


def sky_map(seed: int) -> np.ndarray:
    """A small, bright-topped environment; another seed is another texture."""
    rng = np.random.default_rng(seed)
    rgb = rng.uniform(0.1, 1.0, (16, 32, 3)).astype(np.float32)
    rgb[:4] *= 20.0
    return rgb


@pytest.fixture
def small_stage(tmp_path):
    """A stage whose dome has a 16×32 map: converting it takes a fraction of a second."""
    write_rgb_exr(tmp_path / "sky.exr", sky_map(1))
    return make_dome_stage(tmp_path, "./sky.exr")


# --- Item 2: a publish makes its own rig ---

class TestPyblishFlow:
    @pytest.fixture
    def pyblish_setup(self, small_stage, pyblish_publish):
        pyblish, plugins = pyblish_publish(small_stage, {"n": 4})
        return pyblish, plugins, small_stage

    @staticmethod
    def outcomes(context):
        """(plug-in name, error) of each plug-in that ran, in the order it ran."""
        return [(result["plugin"].__name__, result["error"]) for result in context.data["results"]]

    def test_a_publish_makes_a_missing_rig_then_the_next_converts_nothing(self, pyblish_setup):
        pyblish, plugins, stage = pyblish_setup
        plugins.register()
        rig = stage.replace("stage.usda", "stage.lightcut.usda")
        assert not os.path.exists(rig)

        context = pyblish.util.publish()
        outcomes = self.outcomes(context)
        assert [error for _, error in outcomes if error] == []
        ran = [name for name, _ in outcomes]
        # The rig is written first, then validated: the validator checks what the publish made.
        assert ran.index("ExtractLightcutRig") < ran.index("ValidateLightcutRig")
        assert context[0].data["lightcutResult"].action == "created"
        assert check_rig(stage, n=4).up_to_date

        written = os.stat(rig).st_mtime_ns, open(rig, "rb").read()
        context = pyblish.util.publish()
        assert [error for _, error in self.outcomes(context) if error] == []
        assert context[0].data["lightcutResult"].action == "unchanged"
        assert (os.stat(rig).st_mtime_ns, open(rig, "rb").read()) == written

    def test_bad_input_stops_the_publish_before_extraction(self, pyblish_setup, tmp_path):
        pyblish, plugins, stage = pyblish_setup
        plugins.register()

        class Extract(pyblish.api.InstancePlugin):
            order = pyblish.api.ExtractorOrder
            families = ["usdlightcut"]

            def process(self, instance):
                instance.data["extracted"] = True

        pyblish.api.register_plugin(Extract)
        os.remove(os.path.join(os.path.dirname(stage), "sky.exr"))
        context = pyblish.util.publish()
        failed = [(name, str(error)) for name, error in self.outcomes(context) if error]
        assert failed[0][0] == "ExtractLightcutRig" and "sky.exr@ not found" in failed[0][1]
        assert "extracted" not in context[0].data  # a failure before validation ends stops the publish

    def test_the_validator_alone_fails_a_missing_rig_and_its_action_makes_it(self, pyblish_setup):
        pyblish, plugins, stage = pyblish_setup
        pyblish.api.register_plugin(plugins.ValidateLightcutRig)
        context = pyblish.util.publish()
        (error,) = [error for _, error in self.outcomes(context) if error]
        assert "no rig" in str(error)
        # As a Pyblish GUI runs an action: by its id, on the plug-in that failed.
        result = pyblish.plugin.process(plugins.ValidateLightcutRig, context, None,
                                        action=plugins.RegenerateLightcutRig.id)
        assert result["error"] is None
        assert [error for _, error in self.outcomes(pyblish.util.publish()) if error] == []


# --- Item 3: outside tools find the schema and the validator ---

def test_plugin_path_prints_the_plugin_folder(cli):
    process = cli("plugin-path")  # the command in this process (conftest.py)
    assert process.returncode == 0, process.stderr
    (line,) = process.stdout.splitlines()
    assert os.path.isabs(line) and os.path.isfile(os.path.join(line, "plugInfo.json"))


OUTSIDE_TOOL = textwrap.dedent("""
    import json, sys
    from pxr import Sdf, Usd, UsdValidation

    stage_path, rig_path = sys.argv[1:]
    known = Usd.SchemaRegistry().FindAppliedAPIPrimDefinition("LightcutRigAPI") is not None
    registry = UsdValidation.ValidationRegistry()
    listed = [metadata.name for metadata in registry.GetAllValidatorMetadata()]
    imported_before = "usdlightcut" in sys.modules
    root = Sdf.Layer.CreateAnonymous(".usda")
    root.subLayerPaths.append(rig_path)
    root.subLayerPaths.append(stage_path)
    validator = registry.GetOrLoadValidatorByName("usdlightcut:RigUpToDate")
    errors = [(str(error.GetType()), error.GetMessage()) for error in validator.Validate(Usd.Stage.Open(root))]
    print(json.dumps({"known": known, "listed": listed, "imported_before": imported_before, "errors": errors}))
""")


def test_a_process_that_never_imports_usdlightcut_finds_the_schema_and_the_validator(small_stage, tmp_path, cli):
    rig = convert(small_stage, n=4).output_path
    write_rgb_exr(tmp_path / "sky.exr", sky_map(2))  # the texture changes: the rig is stale
    printed = cli("plugin-path")
    assert printed.returncode == 0, printed.stderr
    folder = printed.stdout.strip()
    environment = {**os.environ, "PXR_PLUGINPATH_NAME": folder}
    process = subprocess.run([sys.executable, "-c", OUTSIDE_TOOL, small_stage, rig], capture_output=True,
                             text=True, env=environment, cwd=str(tmp_path))
    assert process.returncode == 0, process.stderr
    found = json.loads(process.stdout.splitlines()[-1])
    assert found["known"], "LightcutRigAPI is unknown to Usd.SchemaRegistry"
    assert VALIDATOR_NAME in found["listed"]
    assert not found["imported_before"]  # only loading the validator imports usdlightcut, as USD does
    ((kind, message),) = found["errors"]
    assert kind.endswith("Error") and "stale rig" in message and "texture" in message


# --- Item 4: USD's own validators on every sample's rig and wrapper ---

def validation_errors(stage) -> tuple[dict, list[str]]:
    """
    The errors every validator registered in this process (usd-core's and
    ours) reports on ``stage``, by (validator, error, prim paths), and a line
    for everything reported, warnings included.
    """
    validators = UsdValidation.ValidationRegistry().GetOrLoadAllValidators()
    errors, lines = {}, []
    for error in UsdValidation.ValidationContext(validators).Validate(stage):
        validator = error.GetValidator().GetMetadata().name if error.GetValidator() else "?"
        line = f"{validator}: {error.GetName()} [{error.GetType()}] {error.GetMessage()}"
        lines.append(line)
        if error.GetType() == UsdValidation.ValidationErrorType.Error:
            sites = tuple(str(site.GetProperty().GetPath() if site.IsProperty() else site.GetPrim().GetPath())
                          for site in error.GetSites() if site.IsProperty() or site.IsPrim())
            errors[(validator, error.GetName(), sites)] = line
    return errors, lines


@pytest.mark.parametrize("name", SAMPLE_NAMES)
def test_every_sample_rig_and_wrapper_pass_usds_validators(name, tmp_path):
    loaded = {validator.GetMetadata().name for validator in UsdValidation.ValidationRegistry().GetOrLoadAllValidators()}
    assert {"usdValidation:StageMetadataChecker", "usdGeomValidators:StageMetadataChecker", VALIDATOR_NAME} <= loaded
    golden = os.path.join(SAMPLES, name, "stage.lightcut.usda")
    errors, reported = validation_errors(Usd.Stage.Open(golden))
    assert not errors, f"samples/{name}/stage.lightcut.usda alone: {reported}"

    shutil.copytree(SAMPLES, tmp_path / "samples")
    stage = str(tmp_path / "samples" / name / "stage.usda")
    conversion = convert(stage, n=8, sublayer=True, force=True)
    errors, reported = validation_errors(Usd.Stage.Open(conversion.output_path))
    assert not errors, f"{name}: the new rig alone: {reported}"
    # The wrapper adds no error to its source's: product_shot's MaterialX shaders are
    # unknown to a usd-core without MaterialX, lit or not.
    source_errors, _ = validation_errors(Usd.Stage.Open(stage))
    errors, reported = validation_errors(Usd.Stage.Open(conversion.wrapper_path))
    assert errors.keys() <= source_errors.keys(), f"{name}: the wrapper: {reported}"


# --- Item 5: the licence ---

def test_the_licence_is_in_the_repository_and_the_wheel(tmp_path):
    licence = open(os.path.join(REPO, "LICENSE")).read()
    assert "Apache License" in licence and "Version 2.0, January 2004" in licence
    # A copy of what the wheel is built from, so that the build writes nothing in the checkout.
    source = tmp_path / "source"
    source.mkdir()
    ignore = shutil.ignore_patterns("__pycache__", "*.pyc", "*.egg-info", "build")
    for entry in ("pyproject.toml", "README.md", "LICENSE"):
        shutil.copy(os.path.join(REPO, entry), source / entry)
    for folder in ("usdlightcut", "schemas"):
        shutil.copytree(os.path.join(REPO, folder), source / folder, ignore=ignore)
    # With the build backend the test extra installs (setuptools >= 77, as [build-system] asks): an isolated
    # build would install it afresh each run (~10 s); `pip install .` (README, CI) builds isolated anyway.
    subprocess.run([sys.executable, "-m", "pip", "wheel", str(source), "--no-deps", "--no-build-isolation", "-q",
                    "-w", str(tmp_path / "dist")], check=True, capture_output=True)
    (wheel,) = (tmp_path / "dist").glob("usdlightcut-*.whl")
    with zipfile.ZipFile(wheel) as archive:
        licences = [entry for entry in archive.namelist() if entry.endswith(".dist-info/licenses/LICENSE")]
        assert licences, archive.namelist()
        assert archive.read(licences[0]).decode() == licence
        metadata = archive.read(next(e for e in archive.namelist() if e.endswith(".dist-info/METADATA"))).decode()
    assert "License-File: LICENSE" in metadata


# --- Item 10: the Python API says what the command says, in the layer's order ---

class TestPythonApi:
    def test_item_10_conversion_lights_are_in_the_layers_order(self, small_stage):
        from pxr import Gf, UsdGeom, UsdLux

        conversion = convert(small_stage, n=8)
        stage = Usd.Stage.Open(small_stage)
        stage.GetRootLayer().subLayerPaths.insert(0, conversion.output_path)
        scope = stage.GetPrimAtPath("/World/Sky_lightcut")
        prims = sorted((p for p in scope.GetChildren() if p.IsA(UsdLux.DistantLight)), key=lambda p: p.GetName())
        assert [p.GetName() for p in prims] == [f"light_{i:03d}" for i in range(len(conversion.lights))]
        for prim, light in zip(prims, conversion.lights, strict=True):
            z = UsdGeom.Xformable(prim).ComputeLocalToWorldTransform(0).TransformDir(Gf.Vec3d(0, 0, 1))
            np.testing.assert_allclose(np.array(z), light.direction, atol=1e-6)
            intensity = UsdLux.LightAPI(prim).GetIntensityAttr().Get()
            assert intensity == pytest.approx(light.intensity, rel=1e-6)
        energies = [light.energy_fraction for light in conversion.lights]
        assert energies == sorted(energies, reverse=True)

    def test_item_10_the_report_warns_of_bad_texels_as_the_command_does(self, tmp_path, capsys):
        from usdlightcut.cli import main

        rgb = sky_map(2)
        rgb[3, 5, 1] = -0.001
        write_rgb_exr(tmp_path / "sky.exr", rgb)
        path = make_dome_stage(tmp_path, "./sky.exr")
        warnings = convert(path, n=4).report()["warnings"]
        assert any("1 bad texel(s) (1 negative) set to 0" in warning for warning in warnings)
        assert main([path, "-n", "4", "--force"]) == 0
        printed = [line for line in capsys.readouterr().err.splitlines() if "warning:" in line]
        assert printed == [f"usdlightcut: warning: {warning}" for warning in warnings]


# --- Item 11: --variants with an automatic N ---

class TestVariantsWithAutomaticN:
    def test_item_11_the_levels_are_those_listed_and_timed_apart(self, tmp_path):
        from pxr import Sdf

        shutil.copytree(os.path.join(SAMPLES), tmp_path / "samples")
        stage = str(tmp_path / "samples" / "sun_sky" / "stage.usda")
        # The budget's N: what the committed rig, the defaults' conversion, records (4 on this sample;
        # test_samples.py converts it and finds those bytes).
        golden = Sdf.Layer.FindOrOpen(os.path.join(SAMPLES, "sun_sky", "stage.lightcut.usda"))
        recorded = golden.customLayerData["usdlightcut"]
        assert recorded["nRule"] == "auto"
        budget_n = int(recorded["n"])
        listed = [budget_n // 2, budget_n * 2, budget_n * 4]
        conversion = convert(stage, output=str(tmp_path / "lod.usda"), variants=listed)
        layer = Sdf.Layer.FindOrOpen(str(tmp_path / "lod.usda"))
        parent = layer.GetPrimAtPath("/World/Env")  # the dome's parent holds the levels
        variant_set = parent.variantSets["lightcutLOD"]
        assert sorted(variant_set.variants.keys()) == sorted([f"n{count}" for count in listed] + ["dome"])
        # The budget's N (this conversion's own, the golden's) is not listed: the smallest listed above it
        # is selected, and said.
        assert conversion.budget["n"] == budget_n
        assert parent.variantSelections["lightcutLOD"] == f"n{budget_n * 2}" and conversion.n == budget_n * 2
        assert any(f"n{budget_n * 2} is selected" in warning for warning in conversion.warnings)
        assert "levels of detail" in conversion.timings  # the levels' cuts and fits, no longer under "write"
