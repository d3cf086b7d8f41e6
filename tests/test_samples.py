"""Layer-diff tests on the bundled samples, and the outside referee where it is available."""

import json
import math
import os
import shutil

import numpy as np
import pytest

from usdlightcut import convert
from usdlightcut.pipeline.diff import diff_rigs, read_rig
from usdlightcut.pipeline.provenance import read_provenance

from conftest import REFEREE, REPO, SAMPLE_NAMES, SAMPLES

BT709 = np.array([0.2126, 0.7152, 0.0722])

REAL_HDRIS = {"courtyard", "studio", "sunset"}


GOLDEN_EXTENSIONS = (".usda", ".ms", ".json")


def fresh_copy(folder, name):
    """A copy of the samples in ``folder`` (scenes share their textures), without ``name``'s golden outputs."""
    shutil.copytree(SAMPLES, folder / "samples")
    target = folder / "samples" / name
    for extension in GOLDEN_EXTENSIONS:
        os.remove(target / f"stage.lightcut{extension}")
    return str(target / "stage.usda")


def convert_like_the_goldens(stage):
    """The conversion the goldens are made by: the defaults, with the MaxScript and the JSON; the outputs' base."""
    base = os.path.join(os.path.dirname(stage), "stage.lightcut")
    convert(stage, maxscript=base + ".ms", json_path=base + ".json")
    return base


@pytest.fixture(scope="module")
def conversions(tmp_path_factory):
    """``conversions(name)``: the base of ``name``'s outputs, the sample converted once, in a copy, for the module."""
    bases = {}

    def converted(name):
        if name not in bases:
            bases[name] = convert_like_the_goldens(fresh_copy(tmp_path_factory.mktemp(name), name))
        return bases[name]

    return converted


@pytest.fixture(scope="module", params=SAMPLE_NAMES)
def converted_sample(request, conversions):
    """(name, base of its outputs): each sample converted once, in a copy, for every test of its outputs."""
    return request.param, conversions(request.param)


def golden(name, extension):
    return open(os.path.join(SAMPLES, name, "stage.lightcut" + extension), "rb").read()


@pytest.mark.parametrize("extension", GOLDEN_EXTENSIONS)
def test_each_sample_reproduces_its_golden_files(converted_sample, extension):
    name, base = converted_sample
    produced = open(base + extension, "rb").read()
    assert produced == golden(name, extension), f"{name}: differs from samples/{name}/stage.lightcut{extension}"


def test_the_semantic_diff_agrees_with_each_golden_rig(converted_sample):
    # The semantic diff agrees: the same lighting, within the default tolerances.
    name, base = converted_sample
    golden_rig = read_rig(os.path.join(SAMPLES, name, "stage.lightcut.usda"))
    result = diff_rigs(golden_rig, read_rig(base + ".usda"))
    assert result.within_tolerance and result.rotation_angle < 1e-6, result.summary()


def test_a_second_conversion_over_its_own_outputs_reproduces_the_goldens(conversions):
    # Converting again where our own outputs already are (they are replaced, and never read as input)
    # gives the same bytes. One sample, the quickest, is enough for this: the outputs' presence
    # does not depend on the map (and test_convert.py's test_twice_gives_identical_bytes has it too).
    # The first conversion is the module's (its outputs are the goldens, or the golden test says so).
    name = "sun_sky"
    first = conversions(name)
    assert all(os.path.exists(first + extension) for extension in GOLDEN_EXTENSIONS)
    base = convert_like_the_goldens(os.path.join(os.path.dirname(first), "stage.usda"))
    for extension in GOLDEN_EXTENSIONS:
        assert open(base + extension, "rb").read() == golden(name, extension), f"{name}{extension}"


@pytest.mark.parametrize("name", SAMPLE_NAMES)
def test_golden_json_follows_the_schema(name):
    import jsonschema

    schema = json.load(open(os.path.join(REPO, "schemas", "rig.schema.json")))
    jsonschema.validate(json.load(open(os.path.join(SAMPLES, name, "stage.lightcut.json"))), schema)


def test_samples_have_their_notice():
    assert os.path.exists(os.path.join(SAMPLES, "LICENSE-HDRI.txt"))


@pytest.mark.skipif(not os.path.exists(REFEREE), reason="the shared referee (../shared/tools/check_rig.py) is not beside this checkout")
@pytest.mark.parametrize("name", SAMPLE_NAMES)
def test_outside_referee_on_golden_rigs(name, golden_referee):
    folder = os.path.join(SAMPLES, name)
    report = golden_referee(name)  # the referee's --json on the committed stage and rig (conftest.py)
    rig = read_rig(os.path.join(folder, "stage.lightcut.usda"))
    assert report["lights"] == len(rig) > 1 and report["domes_left_lighting"] == 0
    # The referee reads Σ E⊥ / ∫ L dω (luminance). A normalize = true cone of half-angle θ emits E⊥·2/(1 + cos θ):
    # the rig's lights emit the dome's energy, so the referee's energy times (what they emit / Σ E⊥) is 1 —
    # for rigs of more than 16 lights (E⊥ = W, cones ≤ 7.245°) to the float32 rounding of the layer and ≤ 0.1 %
    # of excess, for the soft rule's wide cones (≤ 16 lights, or any N where the lights keep glossy) exactly,
    # its Σ E⊥ then less than 1 by design.
    luminance = [float(np.asarray(light.illuminance) @ BT709) for light in rig]
    emission = [y * 2.0 / (1.0 + math.cos(math.radians(light.angle) / 2.0)) for y, light in zip(luminance, rig)]
    recorded = read_provenance(os.path.join(folder, "stage.lightcut.usda"))
    if len(rig) > 16 and "keptGlossy" not in recorded:
        assert abs(report["energy"] - 1.0) < 1e-6
    else:
        assert abs(report["energy"] * sum(emission) / sum(luminance) - 1.0) < 1e-6 and report["energy"] < 1.0
    if name in REAL_HDRIS:
        assert report["relRMS"] <= 0.02
