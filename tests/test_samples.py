"""Layer-diff tests on the bundled samples, and the outside referee where it is available."""

import json
import os
import shutil
import subprocess
import sys

import pytest

from usdlightcut import convert
from usdlightcut.pipeline.diff import diff_rigs, read_rig

from conftest import REPO, SAMPLE_NAMES, SAMPLES

REFEREE = os.path.join(REPO, "..", "shared", "tools", "check_rig.py")
REAL_HDRIS = {"courtyard", "studio", "sunset"}


@pytest.fixture(params=SAMPLE_NAMES)
def sample_copy(request, tmp_path):
    """A copy of the samples (scenes share their textures), so that converting one writes nothing in the repo."""
    name = request.param
    shutil.copytree(SAMPLES, tmp_path / "samples")
    target = tmp_path / "samples" / name
    for extension in GOLDEN_EXTENSIONS:
        os.remove(target / f"stage.lightcut{extension}")
    return name, str(target / "stage.usda")


GOLDEN_EXTENSIONS = (".usda", ".ms", ".json")


def test_each_sample_reproduces_its_golden_files(sample_copy):
    name, stage = sample_copy
    base = os.path.join(os.path.dirname(stage), "stage.lightcut")
    for attempt in range(2):  # the second time over our own outputs
        convert(stage, maxscript=base + ".ms", json_path=base + ".json")
        for extension in GOLDEN_EXTENSIONS:
            golden = open(os.path.join(SAMPLES, name, "stage.lightcut" + extension), "rb").read()
            produced = open(base + extension, "rb").read()
            assert produced == golden, f"{name}: differs from samples/{name}/stage.lightcut{extension}"
    # The semantic diff agrees: the same lighting, within the default tolerances.
    golden_rig = read_rig(os.path.join(SAMPLES, name, "stage.lightcut.usda"))
    result = diff_rigs(golden_rig, read_rig(base + ".usda"))
    assert result.within_tolerance and result.rotation_angle < 1e-6, result.summary()


@pytest.mark.parametrize("name", SAMPLE_NAMES)
def test_golden_json_follows_the_schema(name):
    import jsonschema

    schema = json.load(open(os.path.join(REPO, "schemas", "rig.schema.json")))
    jsonschema.validate(json.load(open(os.path.join(SAMPLES, name, "stage.lightcut.json"))), schema)


def test_samples_have_their_notice():
    assert os.path.exists(os.path.join(SAMPLES, "LICENSE-HDRI.txt"))


@pytest.mark.skipif(not os.path.exists(REFEREE), reason="the shared referee (../shared/tools/check_rig.py) is not beside this checkout")
@pytest.mark.parametrize("name", SAMPLE_NAMES)
def test_outside_referee_on_golden_rigs(name):
    folder = os.path.join(SAMPLES, name)
    process = subprocess.run(
        [sys.executable, REFEREE, os.path.join(folder, "stage.usda"), os.path.join(folder, "stage.lightcut.usda"), "--json"],
        capture_output=True, text=True,
    )
    assert process.returncode == 0, process.stderr
    report = json.loads(process.stdout.splitlines()[0])
    rig = read_rig(os.path.join(folder, "stage.lightcut.usda"))
    assert report["lights"] == len(rig) > 1 and report["domes_left_lighting"] == 0
    assert abs(report["energy"] - 1.0) < 1e-6
    if name in REAL_HDRIS:
        assert report["relRMS"] <= 0.02
