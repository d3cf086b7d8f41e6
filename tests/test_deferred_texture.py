"""
A warm run hashes the texture and decodes it only if something reads its pixels
(usdlightcut.environment, DeferredTexture): the same layer and report as a cold run; new bytes under the
same file state, a damaged entry, and every output that needs the pixels decode it as before.
"""

from __future__ import annotations

import glob
import os

import numpy as np
import OpenEXR
import pytest

from conftest import make_dome_stage, sun_sky_map, write_rgb_exr
from usdlightcut import BadInputError, convert
from usdlightcut import environment as environment_module
from usdlightcut.texture import DeferredTexture


@pytest.fixture
def counted_decodes(monkeypatch):
    """How many times a conversion decodes the dome's texture (usdlightcut.environment's one way to it)."""
    calls = []
    decode = environment_module._load_dome_texture

    def counting(*arguments, **keywords):
        calls.append(arguments[0].texture_path)
        return decode(*arguments, **keywords)

    monkeypatch.setattr(environment_module, "_load_dome_texture", counting)
    return calls


@pytest.fixture
def cache(tmp_path, monkeypatch):
    folder = tmp_path / "cache"
    monkeypatch.setenv("USDLIGHTCUT_CACHE", str(folder))
    return folder


def sky_stage(folder, rgb=None) -> str:
    write_rgb_exr(os.path.join(folder, "sky.exr"), sun_sky_map(64, 128)[0] if rgb is None else rgb)
    return make_dome_stage(folder, "./sky.exr")


def report_without_timings(conversion) -> dict:
    report = conversion.report()
    return {key: value for key, value in report.items() if key not in ("timings", "output", "budget")}


def test_a_warm_run_writes_the_same_layer_without_decoding(tmp_path, cache, counted_decodes):
    stage = sky_stage(tmp_path)
    cold = convert(stage, output=str(tmp_path / "cold.usda"))
    assert len(counted_decodes) == 1 and glob.glob(str(cache / "texture-facts.*"))
    warm = convert(stage, output=str(tmp_path / "warm.usda"))
    assert len(counted_decodes) == 1, "the warm run decoded the texture"
    assert warm.budget["cache"] == "choice" and "texture" in warm.timings
    assert (tmp_path / "cold.usda").read_bytes() == (tmp_path / "warm.usda").read_bytes()
    assert report_without_timings(warm) == report_without_timings(cold)
    # A fixed N cut by the cold run is read back too; one it never cut needs the pixels, decoded then.
    convert(stage, n=8, output=str(tmp_path / "eight.usda"))
    decodes = len(counted_decodes)
    convert(stage, n=8, output=str(tmp_path / "eight_again.usda"))
    assert len(counted_decodes) == decodes
    assert 7 not in {step["n"] for step in cold.budget["steps"]}
    convert(stage, n=7, output=str(tmp_path / "seven.usda"))
    assert len(counted_decodes) == decodes + 1
    assert (tmp_path / "seven.usda").read_bytes() == _uncached(stage, tmp_path, n=7)


def _uncached(stage, folder, **options) -> bytes:
    path = folder / "uncached.usda"
    convert(stage, output=str(path), cache=False, force=True, **options)
    return path.read_bytes()


def test_new_bytes_under_the_same_file_state_are_decoded(tmp_path, cache, counted_decodes, monkeypatch):
    stage = sky_stage(tmp_path)
    convert(stage, n=8, output=str(tmp_path / "old.usda"))
    # Another sky written over the file, and its state (size, times, inode) made to look the same: only the
    # hash of its bytes can tell, and it does.
    real_state = environment_module._file_state
    remembered = real_state(type("Dome", (), {"texture_asset": "./sky.exr",
                                               "texture_path": str(tmp_path / "sky.exr")})())
    write_rgb_exr(str(tmp_path / "sky.exr"), sun_sky_map(64, 128, sun=(-0.5, 0.4, 0.3))[0])
    monkeypatch.setattr(environment_module, "_file_state", lambda dome: remembered)
    decodes = len(counted_decodes)
    convert(stage, n=8, output=str(tmp_path / "new.usda"))
    assert len(counted_decodes) == decodes + 1
    assert (tmp_path / "new.usda").read_bytes() != (tmp_path / "old.usda").read_bytes()
    assert (tmp_path / "new.usda").read_bytes() == _uncached(stage, tmp_path, n=8)


def test_a_damaged_facts_entry_is_decoded_again(tmp_path, cache, counted_decodes):
    stage = sky_stage(tmp_path)
    convert(stage, n=8, output=str(tmp_path / "first.usda"))
    for path in glob.glob(str(cache / "texture-facts.*")):
        data = bytearray(open(path, "rb").read())
        data[len(data) // 2] ^= 0x40
        open(path, "wb").write(bytes(data))
    convert(stage, n=8, output=str(tmp_path / "second.usda"))
    assert len(counted_decodes) == 2
    assert (tmp_path / "first.usda").read_bytes() == (tmp_path / "second.usda").read_bytes()


def test_the_bad_texels_of_a_decode_are_said_again_by_a_warm_run(tmp_path, cache, counted_decodes):
    rgb = sun_sky_map(64, 128)[0]
    rgb[3, 5] = np.nan
    rgb[10, 20, 1] = -1.0
    stage = sky_stage(tmp_path, rgb)
    cold = convert(stage, n=8, output=str(tmp_path / "cold.usda"))
    warm = convert(stage, n=8, output=str(tmp_path / "warm.usda"))
    assert len(counted_decodes) == 1
    assert any("2 bad texel(s)" in warning for warning in cold.warnings)
    assert warm.warnings == cold.warnings and warm.bad_texels == cold.bad_texels
    # Another repair rule is another reading of the file: decoded, and refused where the rule says so.
    with pytest.raises(BadInputError, match="bad texel|NaN"):
        convert(stage, n=8, output=str(tmp_path / "refused.usda"), bad_texels="error")
    assert len(counted_decodes) == 2


def test_outputs_that_need_the_pixels_decode_them(tmp_path, cache, counted_decodes):
    pytest.importorskip("PIL")
    stage = sky_stage(tmp_path)
    convert(stage, n=8, output=str(tmp_path / "rig.usda"))
    convert(stage, n=8, output=str(tmp_path / "rig.usda"), preview=str(tmp_path / "warm.png"), force=True)
    assert len(counted_decodes) == 2
    convert(stage, n=8, output=str(tmp_path / "rig.usda"), preview=str(tmp_path / "cold.png"), force=True,
            cache=False)
    assert (tmp_path / "warm.png").read_bytes() == (tmp_path / "cold.png").read_bytes()


def test_a_square_map_is_resampled_when_its_pixels_are_first_read(tmp_path, cache, counted_decodes):
    # 1:1 is an angular map (automatic layout): the deferred decode resamples it to latlong as a cold run does.
    rng = np.random.default_rng(7)
    stage = sky_stage(tmp_path, rng.random((64, 64, 3)).astype(np.float32) + 0.1)
    cold = convert(stage, n=4, output=str(tmp_path / "four.usda"))
    assert cold.layout == "angular"
    convert(stage, n=6, output=str(tmp_path / "six.usda"))
    assert len(counted_decodes) == 2
    assert (tmp_path / "six.usda").read_bytes() == _uncached(stage, tmp_path, n=6)


def test_deferred_pixels_of_another_size_are_refused():
    texture = DeferredTexture((4, 8), lambda: np.zeros((4, 6, 3), np.float32), channels="R,G,B")
    assert texture.shape == (4, 8) and not texture.decoded
    with pytest.raises(BadInputError, match="decoded as 6x4, not the 8x4"):
        texture.rgb


def test_report_measures_against_the_texture_the_conversion_read(tmp_path, cache, counted_decodes, capsys):
    from usdlightcut.cli import main
    from usdlightcut.pipeline import evaluate_rig

    stage = sky_stage(tmp_path)
    assert main([stage, "-n", "8", "-o", str(tmp_path / "rig.usda"), "--report", "--json", "--no-cache"]) == 0
    assert len(counted_decodes) == 1  # the conversion's decode, measured against as well
    import json

    reported = json.loads(capsys.readouterr().out)["evaluation"]
    measured = evaluate_rig(stage, str(tmp_path / "rig.usda"), effects=("diffuse",))
    assert len(counted_decodes) == 2
    assert reported["diffuse"] == measured["diffuse"] and reported["energy"] == measured["energy"]


def test_bytes_changed_before_the_deferred_decode_are_refused(tmp_path, cache, monkeypatch):
    # The file rewritten in place after the warm run hashed it, its size and modification time put back:
    # the deferred decode (a cut the cache lacks) must not take these pixels for the bytes remembered.
    raw = {"header_extra": {"compression": OpenEXR.NO_COMPRESSION}}  # the same size for other pixels
    texture, other = str(tmp_path / "sky.exr"), str(tmp_path / "other.exr")
    write_rgb_exr(texture, sun_sky_map(64, 128)[0], **raw)
    write_rgb_exr(other, sun_sky_map(64, 128, sun=(-0.5, 0.4, 0.3))[0], **raw)
    assert os.path.getsize(other) == os.path.getsize(texture)
    stage = make_dome_stage(tmp_path, "./sky.exr")
    convert(stage, n=8, output=str(tmp_path / "first.usda"))
    decode = environment_module._load_dome_texture

    def rewritten_first(dome, *arguments):
        status = os.stat(texture)
        with open(texture, "r+b") as target, open(other, "rb") as source:
            target.write(source.read())
        os.utime(texture, ns=(status.st_atime_ns, status.st_mtime_ns))
        return decode(dome, *arguments)

    monkeypatch.setattr(environment_module, "_load_dome_texture", rewritten_first)
    with pytest.raises(BadInputError, match="changed while it was being read"):
        convert(stage, n=7, output=str(tmp_path / "second.usda"))
    assert not (tmp_path / "second.usda").exists()
    monkeypatch.setattr(environment_module, "_load_dome_texture", decode)
    # Run again, the new bytes are read as new (and the rig is theirs, not a cut of the old ones cached).
    convert(stage, n=7, output=str(tmp_path / "third.usda"))
    assert (tmp_path / "third.usda").read_bytes() == _uncached(stage, tmp_path, n=7)


@pytest.mark.parametrize("profile, sun, residual", [("storm", 500.0, False), ("blender", 500.0, False),
                                                   ("blender", 20000.0, True)])
def test_a_renderer_profiles_weighing_is_read_back_by_a_warm_run(tmp_path, cache, counted_decodes, profile, sun,
                                                                  residual):
    # -n auto weighs keys + residual for these profiles: a weighing that kept the replace rig is cached, so a
    # warm run extracts no keys and decodes nothing; one that chose keys + residual makes its residual again.
    stage = sky_stage(tmp_path, sun_sky_map(64, 128, sun_radiance=sun)[0])
    rig = tmp_path / "rig.usda"  # one name: a residual rig names its texture after it
    cold = convert(stage, profile=profile, output=str(rig))
    assert (cold.residual is not None) == residual
    written = {path.name: path.read_bytes() for path in tmp_path.iterdir() if path.is_file()}
    warm = convert(stage, profile=profile, output=str(rig), force=True)
    assert {path.name: path.read_bytes() for path in tmp_path.iterdir() if path.is_file()} == written
    assert report_without_timings(warm) == report_without_timings(cold)
    assert len(counted_decodes) == (2 if residual else 1)
    assert bool(glob.glob(str(cache / "residual-declined.*"))) == (not residual)
