"""EXR loading: pixel types, channel layouts, tiling, bad files."""

import hashlib
import sys
from types import SimpleNamespace

import numpy as np
import OpenEXR
import pytest

from usdlightcut.environment import HASH_CHUNK, load_environment
from usdlightcut.errors import BadInputError
from usdlightcut.texture import constant_texture, exr, load_texture

from conftest import write_exr, write_rgb_exr


@pytest.fixture
def planes():
    rng = np.random.default_rng(0)
    return [rng.random((6, 12)).astype(np.float32) * k for k in (1.0, 2.0, 3.0)]


class TestLayouts:
    def test_float_rgb_interleaved_is_not_copied(self, tmp_path, planes):
        path = write_rgb_exr(tmp_path / "a.exr", np.stack(planes, -1))
        texture = load_texture(path)
        assert texture.rgb.dtype == np.float32 and texture.channels == "R,G,B"
        np.testing.assert_array_equal(texture.rgb, np.stack(planes, -1))

    def test_half(self, tmp_path, planes):
        path = write_exr(tmp_path / "h.exr", {c: p.astype(np.float16) for c, p in zip("RGB", planes)})
        texture = load_texture(path)
        assert texture.rgb.dtype == np.float32
        np.testing.assert_allclose(texture.rgb, np.stack(planes, -1), rtol=1e-3)

    @pytest.mark.parametrize("height", [1, 7, 1031])
    def test_half_converted_in_bands_is_the_plain_cast_bit_for_bit(self, monkeypatch, height):
        # Every half value (NaN payloads, infinities, subnormals, both zeros), over bands of odd sizes.
        monkeypatch.setattr(exr, "_CONVERSION_VALUES", 3 * 128)
        monkeypatch.setattr(exr, "_cores", lambda: 3)
        values = np.resize(np.arange(1 << 16, dtype=np.uint16), (height, 128, 3)).view(np.float16)
        converted = exr.as_float32(values)
        assert converted.dtype == np.float32
        assert np.array_equal(converted.view(np.uint32), values.astype(np.float32).view(np.uint32))

    def test_rgba_drops_alpha(self, tmp_path, planes):
        path = write_exr(tmp_path / "a.exr", {"R": planes[0], "G": planes[1], "B": planes[2], "A": planes[0] * 0})
        np.testing.assert_array_equal(load_texture(path).rgb, np.stack(planes, -1))

    def test_single_luminance_channel(self, tmp_path, planes):
        path = write_exr(tmp_path / "y.exr", {"Y": planes[1]})
        texture = load_texture(path)
        assert texture.rgb.shape == (6, 12, 3) and texture.channels == "Y"
        for c in range(3):
            np.testing.assert_array_equal(texture.rgb[..., c], planes[1])

    def test_layer_prefixed_channels(self, tmp_path, planes):
        path = write_exr(tmp_path / "l.exr", {"beauty.R": planes[0], "beauty.G": planes[1], "beauty.B": planes[2], "Z": planes[0]})
        texture = load_texture(path)
        assert texture.channels == "beauty.R,beauty.G,beauty.B"
        np.testing.assert_array_equal(texture.rgb, np.stack(planes, -1))

    def test_tiled(self, tmp_path):
        rgb = np.random.default_rng(1).random((40, 80, 3)).astype(np.float32)
        path = write_rgb_exr(tmp_path / "t.exr", rgb, tiled=True)
        np.testing.assert_array_equal(load_texture(path).rgb, rgb)

    def test_envmap_header_hint(self, tmp_path, planes):
        path = write_rgb_exr(tmp_path / "e.exr", np.stack(planes, -1), header_extra={"envmap": OpenEXR.ENVMAP_LATLONG})
        assert load_texture(path).envmap == "latlong"

    def test_data_window_is_placed_in_the_display_window(self, tmp_path):
        data = np.full((16, 64, 3), 2.0, np.float32)  # rows 8..23 of a 64×32 display
        header = {"dataWindow": (np.array([0, 8], np.int32), np.array([63, 23], np.int32)),
                  "displayWindow": (np.array([0, 0], np.int32), np.array([63, 31], np.int32))}
        path = write_rgb_exr(tmp_path / "dw.exr", data, header_extra=header)
        texture = load_texture(path)
        assert texture.shape == (32, 64)
        assert np.all(texture.rgb[8:24] == 2.0) and np.all(texture.rgb[:8] == 0) and np.all(texture.rgb[24:] == 0)

    def test_half_data_window_is_placed_as_float32(self, tmp_path):
        data = np.full((16, 64), 0.75, np.float16)  # rows 8..23 of a 64×32 display; 0.75 is exact in half
        header = {"dataWindow": (np.array([0, 8], np.int32), np.array([63, 23], np.int32)),
                  "displayWindow": (np.array([0, 0], np.int32), np.array([63, 31], np.int32))}
        path = write_exr(tmp_path / "hw.exr", {c: data for c in "RGB"}, header_extra=header)
        texture = load_texture(path)
        assert texture.rgb.dtype == np.float32 and texture.pixel_type == "half" and texture.shape == (32, 64)
        assert np.all(texture.rgb[8:24] == 0.75) and not texture.rgb[:8].any() and not texture.rgb[24:].any()

    def test_only_the_needed_channels_are_decoded(self, tmp_path, planes, monkeypatch):
        extra = {f"pass{i}.{c}": planes[0] for i in range(4) for c in "XYZ"}
        path = write_exr(tmp_path / "aov.exr", {"R": planes[0], "G": planes[1], "B": planes[2], "A": planes[0], **extra})
        requested = []
        real = OpenEXR.InputFile

        class Spy:
            def __init__(self, filename):
                self.file = real(filename)

            def channels(self, names, *args):
                requested.append(list(names))
                return self.file.channels(names, *args)

            def close(self):
                self.file.close()

        monkeypatch.setattr(OpenEXR, "InputFile", Spy)
        texture = load_texture(path)
        assert requested == [["R", "G", "B"]]
        np.testing.assert_array_equal(texture.rgb, np.stack(planes, -1))

    def test_rgb_in_a_later_part(self, tmp_path, planes):
        def header():
            return {"compression": OpenEXR.ZIP_COMPRESSION, "type": OpenEXR.scanlineimage}

        parts = [OpenEXR.Part(header(), {"Z": planes[0]}, "depth"),
                 OpenEXR.Part(header(), {"R": planes[0], "G": planes[1], "B": planes[2]}, "beauty")]
        path = str(tmp_path / "multi.exr")
        OpenEXR.File(parts).write(path)
        np.testing.assert_array_equal(load_texture(path).rgb, np.stack(planes, -1))

    def test_from_bytes(self, tmp_path, planes):
        path = write_rgb_exr(tmp_path / "b.exr", np.stack(planes, -1))
        with open(path, "rb") as stream:
            texture = load_texture(stream.read(), name="b.exr")
        np.testing.assert_array_equal(texture.rgb, np.stack(planes, -1))

    def test_constant(self):
        texture = constant_texture()
        assert texture.rgb.shape[-1] == 3 and float(texture.rgb.min()) == float(texture.rgb.max()) == 1.0


class TestRepair:
    def test_nan_and_negative_become_zero_and_are_counted(self, tmp_path):
        rgb = np.ones((4, 8, 3), np.float32)
        rgb[0, 0, 1] = np.nan
        rgb[1, 2] = -5.0
        texture = load_texture(write_rgb_exr(tmp_path / "n.exr", rgb))
        assert texture.repaired_texels == 2
        assert texture.rgb[0, 0, 1] == 0.0 and np.all(texture.rgb[1, 2] == 0.0)
        assert texture.rgb[0, 0, 0] == 1.0

    @pytest.fixture
    def bad_map(self, tmp_path):
        rgb = np.ones((6, 8, 3), np.float32)
        rgb[0, 0, 0] = np.nan
        rgb[1, 1] = (np.inf, 1.0, np.nan)  # one texel, two kinds
        rgb[2, 2, 2] = -np.inf
        rgb[3, 3, 1] = -0.5
        rgb[4, 4, 0] = 7.0  # the largest finite red
        return write_rgb_exr(tmp_path / "bad.exr", rgb)

    def test_counts_per_kind(self, bad_map):
        texture = load_texture(bad_map)
        assert texture.bad_texels == {"nan": 2, "posinf": 1, "neginf": 1, "negative": 1, "any": 4}
        assert texture.repaired_texels == 4

    def test_zero_policy(self, bad_map):
        rgb = load_texture(bad_map, bad_texels="zero").rgb
        assert np.all(np.isfinite(rgb)) and rgb.min() == 0.0
        assert rgb[1, 1, 0] == 0.0 and rgb[1, 1, 1] == 1.0

    def test_clamp_policy(self, bad_map):
        rgb = load_texture(bad_map, bad_texels="clamp").rgb
        assert rgb[1, 1, 0] == 7.0  # +inf → the channel's finite maximum
        assert rgb[0, 0, 0] == 0.0 and rgb[2, 2, 2] == 0.0 and rgb[3, 3, 1] == 0.0

    def test_clamp_without_infinities(self, tmp_path):
        rgb = np.ones((4, 8, 3), np.float32)
        rgb[1, 1, 1], rgb[2, 2, 0] = np.nan, -3.0
        texture = load_texture(write_rgb_exr(tmp_path / "c.exr", rgb), bad_texels="clamp")
        assert texture.rgb[1, 1, 1] == 0.0 and texture.rgb[2, 2, 0] == 0.0 and texture.repaired_texels == 2

    def test_error_policy_names_the_kinds(self, bad_map):
        with pytest.raises(BadInputError, match=r"bad texels \(2 nan, 1 posinf, 1 neginf, 1 negative\)"):
            load_texture(bad_map, bad_texels="error")

    def test_unknown_policy(self, bad_map):
        with pytest.raises(BadInputError, match="zero, clamp, error"):
            load_texture(bad_map, bad_texels="ignore")

    def test_negative_zero_is_clean_and_a_bad_texel_in_a_later_block_is_found(self, tmp_path):
        # 4096 wide: a block of the check is 16 rows; -0.0 is no negative radiance.
        rgb = np.ones((40, 4096, 3), np.float32)
        rgb[3, 5] = -0.0
        rgb[37, 4000, 2] = np.nan
        texture = load_texture(write_rgb_exr(tmp_path / "z.exr", rgb))
        assert texture.bad_texels == {"nan": 1, "posinf": 0, "neginf": 0, "negative": 0, "any": 1}
        assert texture.rgb[37, 4000, 2] == 0.0 and np.signbit(texture.rgb[3, 5]).all()

    def test_clean_map_counts_nothing(self, tmp_path):
        texture = load_texture(write_rgb_exr(tmp_path / "ok.exr", np.ones((4, 8, 3), np.float32)), bad_texels="error")
        assert texture.repaired_texels == 0


class TestBadFiles:
    def test_missing(self, tmp_path):
        with pytest.raises(BadInputError, match="does not exist"):
            load_texture(str(tmp_path / "nope.exr"))

    def test_directory(self, tmp_path):
        with pytest.raises(BadInputError, match="directory"):
            load_texture(str(tmp_path))

    def test_garbage(self, tmp_path):
        path = tmp_path / "g.exr"
        path.write_bytes(b"not an exr at all" * 10)
        with pytest.raises(BadInputError, match="cannot read EXR"):
            load_texture(str(path))

    def test_truncated(self, tmp_path):
        full = write_rgb_exr(tmp_path / "f.exr", np.random.default_rng(0).random((64, 128, 3)).astype(np.float32))
        data = open(full, "rb").read()
        cut = tmp_path / "cut.exr"
        cut.write_bytes(data[: len(data) // 3])
        with pytest.raises(BadInputError):
            load_texture(str(cut))

    def test_no_rgb_channels(self, tmp_path, planes):
        path = write_exr(tmp_path / "z.exr", {"Z": planes[0], "N.x": planes[1]})
        with pytest.raises(BadInputError, match="no RGB or Y channels.*Z"):
            load_texture(path)

    def test_radiance_hdr_through_openimageio(self, tmp_path):
        oiio = pytest.importorskip("OpenImageIO")
        rgb = np.random.default_rng(3).gamma(1.0, size=(8, 16, 3)).astype(np.float32)
        path = str(tmp_path / "sky.hdr")
        output = oiio.ImageOutput.create(path)
        output.open(path, oiio.ImageSpec(16, 8, 3, "float"))
        output.write_image(rgb)
        output.close()
        texture = load_texture(path)
        assert texture.rgb.shape == (8, 16, 3) and texture.channels == "R,G,B"
        # RGBE: 8-bit mantissas under one shared exponent per texel.
        assert np.all(np.abs(texture.rgb - rgb) <= 0.01 * rgb.max(axis=-1, keepdims=True))

    def test_corrupt_hdr(self, tmp_path):
        pytest.importorskip("OpenImageIO")
        path = tmp_path / "sky.hdr"
        path.write_bytes(b"#?RADIANCE\n")
        with pytest.raises(BadInputError, match="sky.hdr"):
            load_texture(str(path))

    def test_without_openimageio_the_extra_is_named(self, tmp_path, monkeypatch):
        path = tmp_path / "sky.hdr"
        path.write_bytes(b"#?RADIANCE\n")
        monkeypatch.setitem(sys.modules, "OpenImageIO", None)
        with pytest.raises(BadInputError, match=r"usdlightcut\[oiio\]"):
            load_texture(str(path))


class TestDecodingThreads:
    def test_the_pixels_are_the_files_and_the_pool_is_left_as_it_was(self, tmp_path, monkeypatch):
        # 512 rows of ZIP: 32 chunks, decoded by OpenEXR's pool sized to the cores, then the pool
        # as the caller had it (here: none).
        rgb = np.random.default_rng(5).random((512, 64, 3)).astype(np.float32)
        path = write_rgb_exr(tmp_path / "zip.exr", rgb)
        sizes = []
        monkeypatch.setattr(exr, "_cores", lambda: 2)
        set_count = OpenEXR.set_global_thread_count
        monkeypatch.setattr(OpenEXR, "set_global_thread_count", lambda n: (sizes.append(n), set_count(n)))
        previous = OpenEXR.global_thread_count()
        set_count(0)
        try:
            np.testing.assert_array_equal(load_texture(path).rgb, rgb)
            assert sizes == [2, 0] and OpenEXR.global_thread_count() == 0
        finally:
            set_count(previous)


def dome_of(path):
    """What :func:`load_environment` reads of a dome whose texture is ``path``."""
    return SimpleNamespace(texture_asset="./" + str(path).rsplit("/", 1)[-1], texture_path=str(path),
                           texture_format="automatic", texture_color_space="")


class TestEnvironmentHash:
    def test_the_digest_is_the_files_sha256(self, tmp_path):
        # Random floats hardly compress: a file of several hash chunks, hashed while it decodes.
        rgb = np.random.default_rng(6).random((384, 768, 3)).astype(np.float32)
        path = write_rgb_exr(tmp_path / "sky.exr", rgb)
        data = open(path, "rb").read()
        assert len(data) > 2 * HASH_CHUNK
        environment = load_environment(dome_of(path))
        assert environment.digest == hashlib.sha256(data).hexdigest()
        np.testing.assert_array_equal(environment.texture.rgb, rgb)

    def test_a_missing_texture_is_one_error(self, tmp_path):
        with pytest.raises(BadInputError, match="does not exist"):
            load_environment(dome_of(tmp_path / "gone.exr"))

    def test_a_truncated_texture_is_bad_input(self, tmp_path):
        full = write_rgb_exr(tmp_path / "f.exr", np.random.default_rng(0).random((64, 128, 3)).astype(np.float32))
        cut = tmp_path / "cut.exr"
        cut.write_bytes(open(full, "rb").read()[:3000])
        with pytest.raises(BadInputError, match="cut.exr"):
            load_environment(dome_of(cut))
