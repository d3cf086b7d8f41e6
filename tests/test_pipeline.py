"""Pipeline: the provenance schema, stale checks, the publishing hook, Pyblish, diff, LOD variants."""

import json
import multiprocessing
import os
import shutil
import subprocess
import sys

import numpy as np
import pytest
from filelock import FileLock
from pxr import Sdf, Usd, UsdGeom, UsdLux

from usdlightcut import BadInputError, check_rig, convert, publish
from usdlightcut.pipeline.diff import diff_rigs, read_rig, read_rigs
from usdlightcut.usd.schema import LIGHT_API, RIG_API, is_registered, schema_directory

from conftest import SAMPLES, make_dome_stage, write_rgb_exr


@pytest.fixture(scope="module")
def converted_courtyard(tmp_path_factory):
    """The courtyard sample converted once for this module: a folder with its rig of N = 64 and outputs."""
    folder = tmp_path_factory.mktemp("template") / "courtyard"
    shutil.copytree(os.path.join(SAMPLES, "courtyard"), folder)
    convert(str(folder / "stage.usda"), n=64, force=True, maxscript=str(folder / "stage.lightcut.ms"),
            json_path=str(folder / "stage.lightcut.json"))
    return folder


@pytest.fixture
def courtyard(tmp_path, converted_courtyard):
    """
    A copy of the courtyard sample, with a rig of N = 64 (the golden one's N is automatic): a copy of
    the module's one conversion (the outputs hold no path of their folder: the same bytes anywhere).
    """
    folder = tmp_path / "courtyard"
    shutil.copytree(converted_courtyard, folder)
    return str(folder / "stage.usda")


def state(path):
    return os.stat(path).st_mtime_ns, open(path, "rb").read()


def composed(source, rig):
    root = Sdf.Layer.CreateAnonymous(".usda")
    root.subLayerPaths.append(rig)
    root.subLayerPaths.append(source)
    return Usd.Stage.Open(root)


class TestSchema:
    def test_registry_knows_both_schemas(self):
        assert is_registered()
        registry = Usd.SchemaRegistry()
        rig = registry.FindAppliedAPIPrimDefinition(RIG_API)
        light = registry.FindAppliedAPIPrimDefinition(LIGHT_API)
        assert "lightcut:textureHash" in rig.GetPropertyNames()
        assert set(light.GetPropertyNames()) == {"lightcut:region", "lightcut:energyFraction"}

    def test_fallbacks_are_documented_values(self):
        stage = Usd.Stage.CreateInMemory()
        prim = stage.DefinePrim("/Rig", "Scope")
        prim.ApplyAPI(RIG_API)
        assert prim.GetAttribute("lightcut:method").Get() == "debevec2005"
        assert prim.GetAttribute("lightcut:domeMode").Get() == "replace"
        assert prim.GetAttribute("lightcut:colorSpace").Get() == "lin_rec709"
        assert prim.GetAttribute("lightcut:n").Get() == 0
        light = stage.DefinePrim("/Rig/L", "DistantLight")
        light.ApplyAPI(LIGHT_API)
        assert tuple(light.GetAttribute("lightcut:region").Get()) == (0, 0, 0, 0)

    def test_rig_prims_have_the_api_and_provenance(self, courtyard):
        stage = composed(courtyard, courtyard.replace("stage.usda", "stage.lightcut.usda"))
        scope = stage.GetPrimAtPath("/World/Env/Sky_lightcut")
        assert scope.HasAPI(RIG_API)
        assert scope.GetAttribute("lightcut:sourceDome").Get() == "/World/Env/Sky"
        assert scope.GetAttribute("lightcut:n").Get() == 64
        assert len(scope.GetAttribute("lightcut:textureHash").Get()) == 64
        fractions = 0.0
        for light in scope.GetChildren():
            assert light.HasAPI(LIGHT_API)
            r0, r1, c0, c1 = light.GetAttribute("lightcut:region").Get()
            assert 0 <= r0 < r1 <= 512 and 0 <= c0 < c1 <= 1024
            fractions += light.GetAttribute("lightcut:energyFraction").Get()
        assert fractions == pytest.approx(1.0, abs=1e-7)

    def test_layer_reads_the_same_without_the_schema(self, courtyard):
        # A fresh process that never registers the schema still sees the values.
        rig = courtyard.replace("stage.usda", "stage.lightcut.usda")
        code = (
            "from pxr import Usd, Sdf\n"
            f"layer = Sdf.Layer.FindOrOpen({rig!r})\n"
            "stage = Usd.Stage.Open(layer)\n"
            "prim = stage.GetPrimAtPath('/World/Env/Sky_lightcut')\n"
            "print(prim.GetAttribute('lightcut:n').Get(), list(prim.GetAppliedSchemas()))\n"
        )
        process = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
        assert process.returncode == 0, process.stderr
        value, applied = process.stdout.split(maxsplit=1)
        assert value == "64"
        assert applied.strip() == "[]"  # the premise: that process knows no LightcutRigAPI

    def test_schema_ships_in_the_wheel_folder(self):
        assert os.path.isfile(os.path.join(schema_directory(), "generatedSchema.usda"))


class TestCheck:
    def test_fresh_then_stale_after_the_texture_changes(self, cli, courtyard):
        assert check_rig(courtyard).up_to_date
        assert cli("check", courtyard).returncode == 0
        texture = os.path.join(os.path.dirname(courtyard), "courtyard.exr")
        with open(texture, "r+b") as stream:  # one byte of the pixels changes
            stream.seek(-100, os.SEEK_END)
            byte = stream.read(1)
            stream.seek(-100, os.SEEK_END)
            stream.write(bytes([byte[0] ^ 1]))
        result = check_rig(courtyard)
        assert not result.up_to_date and "texture content changed" in result.reasons[0]
        process = cli("check", courtyard)
        assert process.returncode == 3 and "texture content changed" in process.stdout

    def test_parameters_dome_inputs_and_version(self, courtyard, monkeypatch):
        assert "n changed: 64 -> 16" in check_rig(courtyard, n=16).reasons
        assert check_rig(courtyard, n=64, method="irradiance-fit").up_to_date
        stage = Usd.Stage.Open(courtyard)
        stage.GetPrimAtPath("/World/Env/Sky").GetAttribute("inputs:intensity").Set(2.0)
        stage.Save()
        assert any("dome inputs changed" in r for r in check_rig(courtyard).reasons)
        monkeypatch.setattr("usdlightcut.pipeline.provenance.__version__", "0.2.0")
        assert any("now 0.2.0" in r for r in check_rig(courtyard).reasons)
        monkeypatch.setattr("usdlightcut.pipeline.provenance.__version__", "0.1.7")  # a patch release: same output
        assert not any("now 0.1.7" in r for r in check_rig(courtyard).reasons)

    def test_missing_rig_is_stale_and_bad_input_is_2(self, cli, courtyard, tmp_path):
        assert cli("check", courtyard, tmp_path / "none.usda").returncode == 3
        assert cli("check", tmp_path / "absent.usda").returncode == 2
        foreign = tmp_path / "foreign.usda"
        foreign.write_text("#usda 1.0\n")
        process = cli("check", courtyard, foreign)
        assert process.returncode == 2 and "not a usdlightcut rig" in process.stderr

    def test_several_domes_use_the_rigs_own(self, cli, courtyard):
        stage = Usd.Stage.Open(courtyard)
        UsdLux.DomeLight.Define(stage, "/World/Fill")
        stage.Save()
        assert check_rig(courtyard).dome_path == "/World/Env/Sky"
        assert check_rig(courtyard, keep_dome=True).reasons == ["domeMode changed: 'replace' -> 'add'"]
        assert cli("check", courtyard, "--keep-dome").returncode == 3

    def test_json(self, cli, courtyard):
        report = json.loads(cli("check", courtyard, "--json", "-n", 8).stdout)
        assert report["upToDate"] is False and report["reasons"] == ["n changed: 64 -> 8"]

    def test_usd_validation_validator(self, courtyard):
        from pxr import UsdValidation

        validator = UsdValidation.ValidationRegistry().GetOrLoadValidatorByName("usdlightcut:RigUpToDate")
        assert validator is not None
        rig = courtyard.replace("stage.usda", "stage.lightcut.usda")
        assert validator.Validate(composed(courtyard, rig)) == []
        stage = Usd.Stage.Open(courtyard)
        UsdGeom.Xformable(stage.GetPrimAtPath("/World/Env/Sky")).AddRotateYOp().Set(10.0)
        stage.Save()
        errors = validator.Validate(composed(courtyard, rig))
        assert len(errors) == 1 and "dome inputs changed" in errors[0].GetMessage()
        context = UsdValidation.ValidationContext(keywords=["usdlightcut"])
        assert len(context.Validate(composed(courtyard, rig))) == 1

    def test_validator_on_a_referenced_asset_under_a_transform(self, courtyard, tmp_path):
        from pxr import UsdValidation

        wrapper = convert(courtyard, n=64, sublayer=True, force=True).wrapper_path  # the fixture's N: the same rig
        shot = Usd.Stage.CreateNew(str(tmp_path / "shot.usda"))
        asset = UsdGeom.Xform.Define(shot, "/Shot/Asset")
        asset.AddRotateYOp().Set(40.0)
        asset.GetPrim().GetReferences().AddReference(os.path.relpath(wrapper, tmp_path))
        shot.GetRootLayer().Save()
        validator = UsdValidation.ValidationRegistry().GetOrLoadValidatorByName("usdlightcut:RigUpToDate")
        assert shot.GetPrimAtPath("/Shot/Asset/Env/Sky_lightcut")
        assert validator.Validate(shot) == []
        texture = os.path.join(os.path.dirname(courtyard), "courtyard.exr")
        write_rgb_exr(texture, np.ones((8, 16, 3), np.float32))
        shot = Usd.Stage.Open(str(tmp_path / "shot.usda"))
        (error,) = validator.Validate(shot)
        assert "texture content changed" in error.GetMessage()


def _publish_in_process(stage, queue, options):
    queue.put(publish(stage, **options).action)


class TestPublish:
    def test_second_publish_writes_nothing_and_a_change_regenerates(self, cli, courtyard, monkeypatch):
        rig = courtyard.replace("stage.usda", "stage.lightcut.usda")
        os.remove(rig)
        # N = 64, the fixture's (publishing an automatic rig is test_budget.py's TestProvenance; here it is the
        # idempotence, which an automatic N would only make slower to show).
        first = publish(courtyard, n=64)
        assert first.action == "created" and first.wrote
        before = state(rig), os.stat(rig).st_ino, sorted(os.listdir(os.path.dirname(rig)))
        # A second publish must not even try to convert: count the calls of
        # the very name publish converts with.
        publishing = sys.modules["usdlightcut.pipeline.publishing"]
        conversions = []
        real_convert = publishing.convert
        monkeypatch.setattr(publishing, "convert", lambda *a, **k: conversions.append(a) or real_convert(*a, **k))
        second = publish(courtyard)
        assert second.action == "unchanged" and not second.wrote and conversions == []
        assert (state(rig), os.stat(rig).st_ino, sorted(os.listdir(os.path.dirname(rig)))) == before
        texture = os.path.join(os.path.dirname(courtyard), "courtyard.exr")
        write_rgb_exr(texture, np.random.default_rng(0).gamma(0.5, size=(64, 128, 3)).astype(np.float32))
        assert cli("check", courtyard).returncode == 3
        third = publish(courtyard)
        assert third.action == "regenerated" and "texture content changed" in third.reasons[0]
        assert len(conversions) == 1  # the spy sees the conversions publish makes
        assert check_rig(courtyard).up_to_date

    def test_keeps_the_rigs_parameters(self, courtyard):
        rig = courtyard.replace("stage.usda", "stage.lightcut.usda")
        convert(courtyard, n=12, angle=2.0, force=True)
        stage = Usd.Stage.Open(courtyard)
        stage.GetPrimAtPath("/World/Env/Sky").GetAttribute("inputs:intensity").Set(3.0)
        stage.Save()
        assert publish(courtyard).action == "regenerated"
        meta = dict(Sdf.Layer.OpenAsAnonymous(rig).customLayerData)["usdlightcut"]
        assert meta["n"] == 12 and meta["angleRule"] == "fixed 2"

    def test_keeps_variants_and_dome_mode_and_returns_to_spread(self, courtyard):
        rig = courtyard.replace("stage.usda", "stage.lightcut.usda")
        convert(courtyard, n=16, keep_dome=True, variants=[4, 16], angle=3.5, force=True)
        texture = os.path.join(os.path.dirname(courtyard), "courtyard.exr")
        write_rgb_exr(texture, np.random.default_rng(1).gamma(0.5, size=(32, 64, 3)).astype(np.float32))
        assert publish(courtyard).action == "regenerated"
        meta = dict(Sdf.Layer.OpenAsAnonymous(rig).customLayerData)["usdlightcut"]
        assert (meta["variants"], meta["domeMode"], meta["angleRule"]) == ("4,16", "add", "fixed 3.5")
        assert publish(courtyard, angle="spread").action == "regenerated"
        assert dict(Sdf.Layer.OpenAsAnonymous(rig).customLayerData)["usdlightcut"]["angleRule"] == "spread"
        assert check_rig(courtyard, angle="spread", keep_dome=True, variants=[4, 16]).up_to_date

    def test_missing_extra_output_is_written_and_output_is_refused(self, courtyard, tmp_path):
        script = str(tmp_path / "rig.ms")
        assert publish(courtyard, maxscript=script).action == "regenerated"
        assert os.path.exists(script)
        assert publish(courtyard, maxscript=script).action == "unchanged"
        with pytest.raises(TypeError, match="rig_path"):
            publish(courtyard, output=str(tmp_path / "x.usda"))
        with pytest.raises(BadInputError, match="does not exist"):
            publish(courtyard, str(tmp_path / "missing" / "rig.usda"))

    def test_two_publishers_at_once_convert_once(self, courtyard):
        os.remove(courtyard.replace("stage.usda", "stage.lightcut.usda"))
        context = multiprocessing.get_context("spawn")
        queue = context.Queue()
        # N = 16: the lock is the point, not how N is chosen (each publisher converts what it is asked).
        workers = [context.Process(target=_publish_in_process, args=(courtyard, queue, {"n": 16})) for _ in range(2)]
        for worker in workers:
            worker.start()
        for worker in workers:
            worker.join(120)
        actions = sorted(queue.get(timeout=5) for _ in workers)
        assert actions == ["created", "unchanged"]
        assert check_rig(courtyard).up_to_date

    def test_a_publisher_waits_for_the_lock_then_gives_up_in_one_line(self, courtyard):
        rig = courtyard.replace("stage.usda", "stage.lightcut.usda")
        os.remove(rig)
        folder, name = os.path.split(rig)
        with FileLock(os.path.join(folder, f".{name}.lock")):  # another publisher, converting
            with pytest.raises(BadInputError, match=r"another publisher has been writing .* for over 0\.2 s"):
                publish(courtyard, lock_timeout=0.2)
        assert not os.path.exists(rig)
        # released: the next one converts (N = 16: the lock is the point, not how N is chosen)
        assert publish(courtyard, n=16, lock_timeout=0.2).action == "created"


class TestPyblish:
    @pytest.fixture
    def pyblish_context(self, courtyard, pyblish_publish):
        pyblish, plugins = pyblish_publish(courtyard, {"n": 64})  # the fixture's N: its rig is up to date
        return pyblish, plugins, courtyard

    @staticmethod
    def errors(context):
        return [result["error"] for result in context.data["results"] if result["error"]]

    def test_validator_fails_a_stale_rig_and_its_action_repairs(self, pyblish_context):
        pyblish, plugins, stage = pyblish_context
        pyblish.api.register_plugin(plugins.ValidateLightcutRig)
        assert self.errors(pyblish.util.publish()) == []
        os.remove(stage.replace("stage.usda", "stage.lightcut.usda"))
        context = pyblish.util.publish()
        (error,) = self.errors(context)
        assert "stale" in str(error) and "no rig" in str(error)
        plugins.RegenerateLightcutRig().process(context, plugins.ValidateLightcutRig)
        assert self.errors(pyblish.util.publish()) == []

    @pytest.mark.parametrize("options", [{"profile": "blender"}, {"tolerance": "1%"}])
    def test_class_19_the_validator_reads_the_profile_and_tolerance_of_the_publish(self, pyblish_context, options):
        # Issue 16, class 19: a rig that `check` calls stale for these options fails validation too.
        pyblish, plugins, stage = pyblish_context
        assert not check_rig(stage, **options).up_to_date

        class Options(pyblish.api.InstancePlugin):
            order = pyblish.api.CollectorOrder + 0.1

            def process(self, instance):
                instance.data["lightcutOptions"] = dict(options)

        pyblish.api.register_plugin(Options)
        pyblish.api.register_plugin(plugins.ValidateLightcutRig)
        (error,) = self.errors(pyblish.util.publish())
        assert "stale" in str(error)

    def test_extractor_writes_when_needed_only(self, pyblish_context):
        pyblish, plugins, stage = pyblish_context
        plugins.register()
        rig = stage.replace("stage.usda", "stage.lightcut.usda")
        context = pyblish.util.publish()
        assert self.errors(context) == []
        assert context[0].data["lightcutResult"].action == "unchanged"
        os.remove(rig)
        pyblish.api.deregister_plugin(plugins.ValidateLightcutRig)  # extraction only
        context = pyblish.util.publish()
        assert self.errors(context) == [] and context[0].data["lightcutResult"].action == "created"
        assert check_rig(stage).up_to_date


class TestDiff:
    def test_rigs_read_together_are_each_read_alone_and_fail_in_order(self, courtyard, tmp_path):
        rig = courtyard.replace("stage.usda", "stage.lightcut.usda")
        other = os.path.join(SAMPLES, "sunset", "stage.lightcut.usda")
        together = read_rigs(rig, other, rig)
        for lights, alone in zip(together, (read_rig(rig), read_rig(other), read_rig(rig))):
            assert [(l.name, l.direction.tolist(), l.illuminance.tolist(), l.angle) for l in lights] == \
                [(l.name, l.direction.tolist(), l.illuminance.tolist(), l.angle) for l in alone]
        missing, plain = str(tmp_path / "missing.usda"), str(tmp_path / "plain.usda")
        Usd.Stage.CreateNew(plain).Save()
        # The first bad layer's error, as reading them one after the other gives.
        with pytest.raises(BadInputError, match="cannot open rig layer .*missing"):
            read_rigs(rig, missing, plain)
        with pytest.raises(BadInputError, match="plain.usda.* is not a usdlightcut rig"):
            read_rigs(plain, missing)

    def test_against_itself_is_clean(self, cli, courtyard):
        rig = courtyard.replace("stage.usda", "stage.lightcut.usda")
        process = cli("diff", rig, rig)
        assert process.returncode == 0 and "same lighting" in process.stdout

    def test_a_rotated_dome_reads_as_its_rotation(self, cli, courtyard, tmp_path):
        rotated = str(tmp_path / "rotated.usda")
        source = Usd.Stage.Open(courtyard)  # kept alive: its layer is exported
        source.GetRootLayer().Export(rotated)
        shutil.copy(os.path.join(os.path.dirname(courtyard), "courtyard.exr"), tmp_path / "courtyard.exr")
        stage = Usd.Stage.Open(rotated)
        UsdGeom.Xformable(stage.GetPrimAtPath("/World/Env/Sky")).AddRotateYOp().Set(37.5)
        stage.Save()
        new_rig = convert(rotated, n=64).output_path
        result = diff_rigs(read_rig(courtyard.replace("stage.usda", "stage.lightcut.usda")), read_rig(new_rig))
        assert not result.within_tolerance
        assert result.rotation_angle == pytest.approx(37.5, abs=0.01)
        np.testing.assert_allclose(np.abs(result.rotation_axis), [0, 1, 0], atol=1e-4)
        assert abs(result.energy_change) < 1e-6
        process = cli("diff", courtyard.replace("stage.usda", "stage.lightcut.usda"), new_rig, "--json")
        assert process.returncode == 1
        assert json.loads(process.stdout)["rotation"]["angleDeg"] == pytest.approx(37.5, abs=0.01)

    def test_lights_that_trade_names_are_the_same_lighting(self, cli, courtyard, tmp_path):
        rig = courtyard.replace("stage.usda", "stage.lightcut.usda")
        original = open(rig).read()
        text = original.replace('"light_000"', '"TMP"').replace('"light_001"', '"light_000"').replace('"TMP"', '"light_001"')
        assert text != original
        swapped = tmp_path / "swapped.usda"
        swapped.write_text(text)
        assert cli("diff", rig, swapped).returncode == 0
        pairs = {(p["old"], p["new"]) for p in diff_rigs(read_rig(rig), read_rig(str(swapped))).pairs}
        assert {("light_000", "light_001"), ("light_001", "light_000")} <= pairs  # matched by direction

    def test_angle_changes_count(self, courtyard, tmp_path):
        # The median cut's directions do not depend on the angle (the fit's do).
        rig = convert(courtyard, n=64, method="debevec2005", output=str(tmp_path / "plain.usda")).output_path
        wide = convert(courtyard, n=64, method="debevec2005", angle=20.0, output=str(tmp_path / "wide.usda")).output_path
        result = diff_rigs(read_rig(rig), read_rig(wide))
        assert not result.within_tolerance
        # The golden rig's angles are at most 7.245° (the spread limit); all are 20° now.
        changes = [p["angleChange"] for p in result.pairs]
        assert len(changes) == 64 and not result.only_old and not result.only_new
        assert min(changes) >= 20.0 - 7.2451 - 1e-4 and max(changes) <= 20.0
        assert all(p["directionChange"] < 1e-6 for p in result.pairs)

    def test_not_a_rig_is_bad_input(self, cli, courtyard, tmp_path):
        empty = tmp_path / "empty.usda"
        empty.write_text("#usda 1.0\n")
        process = cli("diff", empty, empty)
        assert process.returncode == 2 and "not a usdlightcut rig" in process.stderr
        assert cli("diff", courtyard, courtyard).returncode == 2

    def test_energy_and_count_changes(self, cli, courtyard, tmp_path):
        # One more median-cut region: 64 lights stay as they were, one is new.
        rig = convert(courtyard, n=64, method="debevec2005", output=str(tmp_path / "n64.usda")).output_path
        other = convert(courtyard, n=65, method="debevec2005", output=str(tmp_path / "n65.usda")).output_path
        result = diff_rigs(read_rig(rig), read_rig(other))
        assert result.only_new == ["light_064"] and not result.within_tolerance
        assert abs(result.energy_change) < 1e-6  # the same dome, cut once more
        assert cli("diff", rig, tmp_path / "missing.usda").returncode == 2

    def test_tolerances(self, cli, courtyard, tmp_path):
        rig = courtyard.replace("stage.usda", "stage.lightcut.usda")
        brighter = tmp_path / "brighter.usda"
        text = open(rig).read().replace("bool inputs:normalize = 1", "float inputs:exposure = 0.001\n                bool inputs:normalize = 1")
        brighter.write_text(text)
        assert cli("diff", rig, brighter).returncode == 1
        assert cli("diff", rig, brighter, "--rtol", "1e-3").returncode == 0

    @staticmethod
    def edited(rig, tmp_path, old, new, name="edited.usda"):
        """The rig with its first ``old`` replaced by ``new``: one light's inputs changed."""
        text = open(rig).read()
        assert old in text
        path = tmp_path / name
        path.write_text(text.replace(old, new, 1))
        return str(path)

    def test_a_light_that_is_not_normalized_reads_as_radiance(self, cli, courtyard, tmp_path):
        # normalize off: intensity is the disc's radiance, E⊥ = intensity · π sin²(angle / 2).
        rig = courtyard.replace("stage.usda", "stage.lightcut.usda")
        radiance = self.edited(rig, tmp_path, "bool inputs:normalize = 1", "bool inputs:normalize = 0")
        result = diff_rigs(read_rig(rig), read_rig(radiance))
        assert not result.within_tolerance and len(result.pairs) == 64
        (changed,) = [p for p in result.pairs if p["illuminanceChange"] > 1e-6]
        angle = next(l.angle for l in read_rig(rig) if l.name == changed["old"])
        assert changed["illuminanceChange"] == pytest.approx(1 - np.pi * np.sin(np.radians(angle) / 2) ** 2, rel=1e-6)
        assert cli("diff", rig, radiance).returncode == 1

    def test_colour_temperature_and_visibility_count(self, cli, courtyard, tmp_path):
        rig = courtyard.replace("stage.usda", "stage.lightcut.usda")
        warm = self.edited(rig, tmp_path, "bool inputs:normalize = 1",
                           "bool inputs:enableColorTemperature = 1\n float inputs:colorTemperature = 3000\n"
                           " bool inputs:normalize = 1", "warm.usda")
        result = diff_rigs(read_rig(rig), read_rig(warm))
        assert not result.within_tolerance and len(result.pairs) == 64
        assert max(p["colorChange"] for p in result.pairs) > 0.1  # 3000 K is orange
        assert cli("diff", rig, warm).returncode == 1
        hidden = self.edited(rig, tmp_path, "bool inputs:normalize = 1",
                             'bool inputs:normalize = 1\n token visibility = "invisible"', "hidden.usda")
        result = diff_rigs(read_rig(rig), read_rig(hidden))
        assert len(result.only_old) == 1 and not result.only_new and len(result.pairs) == 63
        assert result.energy_change < 0


class TestVariants:
    def test_lod_variants_and_the_dome_variant(self, courtyard, tmp_path):
        out = str(tmp_path / "lod.usda")
        convert(courtyard, n=64, output=out, variants=[16, 64, 256])
        stage = composed(courtyard, out)
        variant_set = stage.GetPrimAtPath("/World/Env").GetVariantSets().GetVariantSet("lightcutLOD")
        assert sorted(variant_set.GetVariantNames()) == ["dome", "n16", "n256", "n64"]
        assert variant_set.GetVariantSelection() == "n64"  # the -n one by default
        for name, count, diffuse in (("n16", 16, 0.0), ("n256", 256, 0.0), ("dome", 0, 1.0)):
            variant_set.SetVariantSelection(name)
            lights = [p for p in stage.Traverse() if p.GetTypeName() == "DistantLight"]
            assert len(lights) == count
            assert stage.GetPrimAtPath("/World/Env/Sky").GetAttribute("inputs:diffuse").Get() == diffuse
        def carried(emitted):
            # Σ E⊥, or what the normalised cones emit: E⊥·2/(1 + cos θ), θ = angle/2.
            return sum(p.GetAttribute("inputs:intensity").Get() * np.array(p.GetAttribute("inputs:color").Get())
                       * (2.0 / (1.0 + np.cos(np.radians(p.GetAttribute("inputs:angle").Get()) / 2.0)) if emitted else 1.0)
                       for p in stage.Traverse() if p.GetTypeName() == "DistantLight")

        variant_set.SetVariantSelection("n256")
        total = carried(False)  # the hard rule (more than 16 lights): Σ E⊥ is the dome's energy
        variant_set.SetVariantSelection("n16")
        total16 = carried(True)  # the soft rule: what its cones emit is
        np.testing.assert_allclose(total, total16, rtol=1e-6)  # every LOD carries the dome's energy

    def test_variants_refused_when_the_stage_sets_the_dome_itself(self, courtyard, tmp_path):
        stage = Usd.Stage.Open(courtyard)
        stage.GetPrimAtPath("/World/Env/Sky").GetAttribute("inputs:diffuse").Set(1.0)
        stage.Save()
        with pytest.raises(BadInputError, match="inputs:diffuse.*beats any variant"):
            convert(courtyard, output=str(tmp_path / "lod.usda"), variants=[4, 8])
        convert(courtyard, n=16, output=str(tmp_path / "plain.usda"))  # a plain rig still overrides it
        stage = composed(courtyard, str(tmp_path / "plain.usda"))
        assert stage.GetPrimAtPath("/World/Env/Sky").GetAttribute("inputs:diffuse").Get() == 0.0

    def test_variants_need_a_parent(self, tmp_path):
        write_rgb_exr(tmp_path / "sky.exr", np.ones((8, 16, 3), np.float32))
        path = make_dome_stage(tmp_path, "./sky.exr", dome_path="/Sky")
        with pytest.raises(BadInputError, match="parent prim"):
            convert(path, variants=[4, 8])

    def test_cli(self, cli, courtyard, tmp_path):
        out = tmp_path / "lod.usda"
        assert cli(courtyard, "-n", 16, "-o", out, "--variants", "8,32").returncode == 0  # the option, not the budget
        assert 'variantSet "lightcutLOD"' in out.read_text()
        assert cli(courtyard, "-o", out, "--variants", "8,x").returncode == 2


class TestVariantsAndDomeModes:
    def test_add_mode_needs_no_override_so_local_opinions_are_fine(self, courtyard, tmp_path):
        stage = Usd.Stage.Open(courtyard)
        stage.GetPrimAtPath("/World/Env/Sky").GetAttribute("inputs:diffuse").Set(1.0)
        stage.Save()
        out = str(tmp_path / "lod.usda")
        n = convert(courtyard, n=16, output=out, variants=[4, 8], dome_mode="add").n  # -n with the listed levels
        specs = []
        Sdf.Layer.FindOrOpen(out).Traverse(Sdf.Path.absoluteRootPath, specs.append)
        assert not [path for path in specs if path.IsPrimPath() and path.name == "Sky"]  # no opinion on the dome
        stage = composed(courtyard, out)
        variant_set = stage.GetPrimAtPath("/World/Env").GetVariantSets().GetVariantSet("lightcutLOD")
        for name, count in (("n4", 4), ("n8", 8), (f"n{n}", n), ("dome", 0)):
            variant_set.SetVariantSelection(name)
            assert len([p for p in stage.Traverse() if p.IsA(UsdLux.DistantLight)]) == count
            assert stage.GetPrimAtPath("/World/Env/Sky").GetAttribute("inputs:diffuse").Get() == 1.0

    def test_deactivate_refused_when_the_stage_authors_active(self, courtyard, tmp_path):
        stage = Usd.Stage.Open(courtyard)
        stage.GetPrimAtPath("/World/Env/Sky").SetActive(True)
        stage.Save()
        with pytest.raises(BadInputError, match="active"):
            convert(courtyard, output=str(tmp_path / "lod.usda"), variants=[4, 8], dome_mode="deactivate")
