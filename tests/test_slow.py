"""
Heavy tests, run with ``python -m pytest -m slow``: precision on a 16K map
with a sun, and fuzzing of the texture loader and the command line.
"""

import math
import os

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from usdlightcut import BadInputError, cut_environment
from usdlightcut.cli import main
from usdlightcut.orchestration import energy_table
from usdlightcut.core.rig import Region
from usdlightcut.core.colour import BT709_LUMINANCE
from usdlightcut.core.sampling import sample_regions
from usdlightcut.texture import Texture, load_texture

from conftest import make_dome_stage, reference_solid_angles, write_rgb_exr

pytestmark = pytest.mark.slow


def sun_and_sky_16k(height=8192, width=16384, sun_radius_deg=0.25, sun=1.0e6, sky=1.0):
    """Luminance plane: sky of 1 everywhere, a 0.5° sun of 1e6 near the horizon."""
    y = np.full((height, width), sky, np.float32)
    theta_c, phi_c = math.radians(80.0), math.radians(130.0)
    rows = np.arange(height)
    theta = math.pi * (rows + 0.5) / height
    near = np.abs(theta - theta_c) < math.radians(1.0)
    for j in rows[near]:
        phi = 2 * math.pi * (np.arange(width) + 0.5) / width
        cosine = math.cos(theta[j]) * math.cos(theta_c) + math.sin(theta[j]) * math.sin(theta_c) * np.cos(phi - phi_c)
        y[j, cosine >= math.cos(math.radians(sun_radius_deg))] = sun
    return y


def test_16k_summed_area_sums_are_exact_to_1e9():
    # Why it holds: the table is float64; a rectangle costs four look-ups of
    # sums no larger than the total E, so its absolute error is a few ulps of
    # E (~1e-15 E). Every region the cut makes holds about E/N >= 1e-4 E, and
    # even a single sky texel here holds ~1e-9 E: relative errors stay far
    # below 1e-9.
    plane = sun_and_sky_16k()
    height, width = plane.shape
    rgb = np.broadcast_to(plane[..., None], plane.shape + (3,))
    sat = energy_table(rgb)
    w = BT709_LUMINANCE
    dw = reference_solid_angles(height, width)

    def exact(region):
        y = plane[region.row0:region.row1, region.col0:region.col1].astype(np.float64)
        e = ((y * w[0]) + y * w[1]) + y * w[2]  # the table's own per-texel arithmetic
        e *= dw[region.row0:region.row1, None]
        return math.fsum(e.ravel())

    regions = sample_regions(sat, 1024)
    rng = np.random.default_rng(0)
    for _ in range(64):  # small rectangles anywhere, including single texels
        r0, c0 = int(rng.integers(0, height - 4)), int(rng.integers(0, width - 4))
        regions.append(Region(r0, r0 + int(rng.integers(1, 4)), c0, c0 + int(rng.integers(1, 4))))
    for region in regions:
        reference = exact(region)
        assert sat.sum(region) == pytest.approx(reference, rel=1e-9), region
    # The lights' E⊥ (a separate float64 pass) agree as well.
    result = cut_environment(rgb, 256, table=sat)
    total = math.fsum(light.illuminance[0] for light in result.lights)
    assert total == pytest.approx(math.fsum((plane.astype(np.float64).sum(axis=1) * dw)), rel=1e-9)


@pytest.fixture(scope="module")
def valid_exr_bytes(tmp_path_factory):
    folder = tmp_path_factory.mktemp("fuzz")
    rgb = np.random.default_rng(0).gamma(0.5, size=(16, 32, 3)).astype(np.float32)
    tiled = write_rgb_exr(folder / "tiled.exr", rgb, tiled=True)
    plain = write_rgb_exr(folder / "plain.exr", rgb)
    return [open(plain, "rb").read(), open(tiled, "rb").read()]


@settings(max_examples=400, deadline=None, suppress_health_check=list(HealthCheck))
@given(data=st.data())
def test_fuzz_texture_loader(valid_exr_bytes, tmp_path_factory, data):
    """Mutated EXR files load or fail with BadInputError; nothing else escapes."""
    source = bytearray(data.draw(st.sampled_from(valid_exr_bytes)))
    for _ in range(data.draw(st.integers(1, 8))):
        action = data.draw(st.sampled_from(["flip", "truncate", "insert", "zero"]))
        at = data.draw(st.integers(0, max(0, len(source) - 1)))
        if action == "flip":
            source[at] ^= 1 << data.draw(st.integers(0, 7))
        elif action == "truncate":
            del source[at:]
        elif action == "insert":
            source[at:at] = data.draw(st.binary(min_size=1, max_size=16))
        else:
            source[at:at + 8] = bytes(8)
        if not source:
            break
    path = tmp_path_factory.mktemp("case") / "fuzz.exr"
    path.write_bytes(bytes(source))
    for loaded in (lambda: load_texture(str(path)), lambda: load_texture(bytes(source), name="fuzz.exr")):
        try:
            texture = loaded()
        except BadInputError as error:
            assert "\n" not in str(error)
            continue
        assert isinstance(texture, Texture)
        assert np.all(np.isfinite(texture.rgb)) and np.all(texture.rgb >= 0)


OPTIONS = ["-n", "-o", "--dome", "--angle", "--keep-dome", "--sublayer", "--wrapper", "--report", "--report-effects", "--method", "--force", "--json", "-q",
           "--maxscript", "--radius", "--multiplier", "--write-json", "--preview", "--preview-width", "--steps",
           "--bad-texels", "--bogus", "-h"]
VALUES = ["0", "1", "7", "-3", "1e9", "nan", "inf", "abc", "", "/World/Sky", "/Nope", "zero", "clamp", "error",
          "debevec2005", "180", "180.5", "é☀", "diffuse", "glossy,shadow"]


@settings(max_examples=300, deadline=None, suppress_health_check=list(HealthCheck))
@given(data=st.data())
def test_fuzz_command_line(tmp_path_factory, data, capsys):
    """Any argument list exits 0 or 2, with no traceback."""
    folder = tmp_path_factory.mktemp("cli")
    write_rgb_exr(folder / "sky.exr", np.ones((8, 16, 3), np.float32))
    stage = make_dome_stage(folder, "./sky.exr")
    outputs = {"-o": ".usda", "--wrapper": ".usda", "--maxscript": ".ms", "--write-json": ".json", "--preview": ".png"}
    argv = [stage]
    for _ in range(data.draw(st.integers(0, 6))):
        option = data.draw(st.sampled_from(OPTIONS))
        argv.append(option)
        if option in outputs:
            argv.append(str(folder / (data.draw(st.sampled_from(["a", "b", "sky", "stage"])) + data.draw(
                st.sampled_from([outputs[option], ".txt", ""])))))
        elif data.draw(st.booleans()):
            argv.append(data.draw(st.sampled_from(VALUES)))
    try:
        code = main(argv)
    except SystemExit as exit_:  # argparse: --help (0) or a usage error (2)
        code = exit_.code
    captured = capsys.readouterr()
    assert code in (0, 2), (argv, captured.err)
    assert "Traceback" not in captured.err
    if code == 2:
        assert len(captured.err.strip().splitlines()) == 1, (argv, captured.err)
    assert os.path.exists(stage)
