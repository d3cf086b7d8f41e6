"""
Issue 16, the texture classes: luminance/chroma EXRs (2), several layers or
parts (3), read-only planes repaired (11), deep EXRs (12) and our own bugs
that must not pass for bad input (20).
"""

import numpy as np
import OpenEXR
import pytest

from usdlightcut.errors import BadInputError
from usdlightcut.texture import exr, hygiene, load_texture

from conftest import reference_integral, write_exr, write_rgb_exr

REC709 = (0.64, 0.33, 0.30, 0.60, 0.15, 0.06, 0.3127, 0.3290)
ACESCG = (0.713, 0.293, 0.165, 0.830, 0.128, 0.044, 0.32168, 0.33767)
#: ACES2065-1 (AP0): its blue primary lies outside the spectral locus, Y's blue weight is negative.
ACES_AP0 = (0.7347, 0.2653, 0.0, 1.0, 0.0001, -0.0770, 0.32168, 0.33767)


# --- Luminance/chroma files, written from OpenEXR's formulas (ImfRgbaYca.h) ---

def y_weights(chromaticities):
    """The Y row of the RGB → XYZ matrix, signs kept, computed here with colour-science."""
    options = np.get_printoptions()
    try:
        import colour
    finally:
        np.set_printoptions(**options)  # importing colour-science sets numpy's legacy printing: keep doctests' own

    xy = np.asarray(chromaticities, np.float64).reshape(4, 2)
    return np.asarray(colour.normalised_primary_matrix(xy[:3], xy[3]))[1]


def subsampled(samples, shape):
    """
    A full-size array whose first (H/2 · W/2) values, in order, are the 2 × 2
    subsampled plane: how the OpenEXR binding writes a subsampled channel.
    """
    full = np.zeros(shape, samples.dtype)
    full.ravel()[: samples.size] = samples.ravel()
    return full


def write_yca(path, rgb, *, sampling=1, prefix="", chromaticities=None, dtype=np.float32, extra=None,
              chroma=("RY", "BY"), bad_luminance=None):
    """
    An EXR of ``rgb`` as luminance ``Y`` and chroma ``RY``, ``BY``
    (point-sampled when subsampled); ``bad_luminance`` = (row, column, value)
    overwrites one luminance texel.
    """
    yw = y_weights(REC709 if chromaticities is None else chromaticities)
    rgb = np.asarray(rgb, np.float64)
    y = rgb @ yw
    planes = {"RY": rgb[..., 0] / y - 1.0, "BY": rgb[..., 2] / y - 1.0}
    if bad_luminance is not None:
        row, column, value = bad_luminance
        y[row, column] = value
    channels = {prefix + "Y": OpenEXR.Channel(y.astype(dtype))}
    for name in chroma:
        plane = planes[name]
        if sampling == 2:
            channels[prefix + name] = OpenEXR.Channel(subsampled(plane[::2, ::2].astype(dtype), y.shape), 2, 2)
        else:
            channels[prefix + name] = OpenEXR.Channel(plane.astype(dtype))
    for name, plane in (extra or {}).items():
        channels[name] = OpenEXR.Channel(np.ascontiguousarray(plane, np.float32))
    header = {"compression": OpenEXR.ZIP_COMPRESSION, "type": OpenEXR.scanlineimage}
    if chromaticities is not None:
        header["chromaticities"] = tuple(float(c) for c in chromaticities)
    OpenEXR.File(header, channels).write(str(path))
    return str(path)


def smooth_sky(height=64, width=128):
    """
    A smooth, coloured latlong map (a sky over a warm ground): every channel
    well above 0, level at the map's edges (where OpenEXR's filter repeats
    the end samples), too little saturated for fixSaturation to act.
    """
    v, u = np.mgrid[0:height, 0:width] + 0.5
    theta, phi = np.pi * v / height, 2 * np.pi * u / width
    up = np.cos(theta)
    return np.stack([1.2 + 0.5 * up + 0.2 * np.cos(phi),
                     1.0 + 0.4 * up + 0.1 * np.cos(2 * phi),
                     1.2 + 0.6 * up + 0.2 * np.cos(2 * phi)], axis=-1) * (2.0 + up)[..., None]


def muted_noise(seed, height=16, width=32):
    """Random texels over a wide range, each too little saturated for OpenEXR's fixSaturation to act."""
    rng = np.random.default_rng(seed)
    brightness = np.exp(rng.uniform(-4, 4, (height, width, 1)))
    return rng.uniform(0.5, 1.5, (height, width, 3)) * brightness


class TestClass02LuminanceChroma:
    def test_class_02_luminance_chroma_exr_keeps_its_colour(self, tmp_path):
        rgb = muted_noise(0)
        texture = load_texture(write_yca(tmp_path / "yc.exr", rgb))
        assert texture.channels == "Y,RY,BY"
        np.testing.assert_allclose(texture.rgb, rgb, rtol=2e-6)
        # Luminance alone (beside another channel) stays grey: R = G = B = Y.
        y = texture.rgb[..., 1].copy()
        grey = load_texture(write_exr(tmp_path / "y.exr", {"Y": y, "Z": y}))
        assert grey.channels == "Y" and all(np.array_equal(grey.rgb[..., c], y) for c in range(3))

    def test_class_02_subsampled_chroma_keeps_its_colour_and_energy(self, tmp_path):
        rgb = smooth_sky()
        path = write_yca(tmp_path / "sub.exr", rgb, sampling=2)
        with OpenEXR.File(path) as file:  # the binding reads the subsampled plane back at its size
            ry = file.parts[0].channels["RY"]
            assert (ry.xSampling, ry.ySampling) == (2, 2) and ry.pixels.shape == (32, 64)
            np.testing.assert_allclose(ry.pixels, (rgb[..., 0] / (rgb @ y_weights(REC709)) - 1)[::2, ::2], rtol=1e-6)
        texture = load_texture(path)
        assert texture.channels == "Y,RY,BY"
        np.testing.assert_allclose(texture.rgb, rgb, rtol=1e-3, atol=1e-3)
        # The chroma filter interpolates between samples: ∫ L dω per channel is kept.
        np.testing.assert_allclose(reference_integral(texture.rgb), reference_integral(rgb), rtol=2e-4)

    def test_class_02_half_subsampled_chroma_as_openexr_writes_it(self, tmp_path):
        rgb = smooth_sky()
        texture = load_texture(write_yca(tmp_path / "half.exr", rgb, sampling=2, dtype=np.float16))
        np.testing.assert_allclose(texture.rgb, rgb, rtol=3e-3, atol=3e-3)
        np.testing.assert_allclose(reference_integral(texture.rgb), reference_integral(rgb), rtol=1e-3)

    @pytest.mark.parametrize("sampling", [1, 2])
    def test_class_02_layer_prefixed_luminance_chroma(self, tmp_path, sampling):
        rgb = smooth_sky()
        path = write_yca(tmp_path / "sky.exr", rgb, sampling=sampling, prefix="sky.",
                         extra={"Z": np.ones(rgb.shape[:2])})
        texture = load_texture(path)
        assert texture.channels == "sky.Y,sky.RY,sky.BY" and texture.layer == "sky"
        tolerance = 1e-3 if sampling == 2 else 2e-6  # the chroma filter's accuracy on a smooth map; float32
        np.testing.assert_allclose(texture.rgb, rgb, rtol=tolerance, atol=tolerance)

    @pytest.mark.parametrize("chromaticities", [ACESCG, ACES_AP0], ids=["ACEScg", "ACES2065-1"])
    def test_class_02_luminance_weights_come_from_the_header(self, tmp_path, chromaticities):
        rgb = muted_noise(1)
        path = write_yca(tmp_path / "aces.exr", rgb, chromaticities=chromaticities)
        texture = load_texture(path)
        np.testing.assert_allclose(texture.rgb, rgb, rtol=1e-5)
        assert texture.chromaticities == pytest.approx(chromaticities, abs=1e-6)
        # Decoded with Rec.709's weights the green would be wrong: the test sees the difference.
        yw709, yw = y_weights(REC709), y_weights(chromaticities)
        y = rgb @ yw
        green709 = (y - rgb[..., 0] * yw709[0] - rgb[..., 2] * yw709[2]) / yw709[1]
        assert np.abs(green709 / rgb[..., 1] - 1).max() > 0.01

    def test_class_02_from_bytes(self, tmp_path):
        rgb = smooth_sky()
        data = open(write_yca(tmp_path / "b.exr", rgb, sampling=2), "rb").read()
        texture = load_texture(data, name="b.exr")
        assert texture.channels == "Y,RY,BY"
        np.testing.assert_allclose(texture.rgb, rgb, rtol=1e-3, atol=1e-3)

    def test_class_02_with_other_channels_only_the_three_are_read(self, tmp_path):
        rgb = muted_noise(2)
        path = write_yca(tmp_path / "z.exr", rgb, extra={"Z": np.ones(rgb.shape[:2]), "A": np.ones(rgb.shape[:2])})
        texture = load_texture(path)
        assert texture.channels == "Y,RY,BY"
        np.testing.assert_allclose(texture.rgb, rgb, rtol=2e-6)

    def test_class_02_a_missing_chroma_channel_is_zero_as_openexr_fills_it(self, tmp_path):
        rgb = muted_noise(3)
        texture = load_texture(write_yca(tmp_path / "ry.exr", rgb, chroma=("RY",)))
        assert texture.channels == "Y,RY"
        y = rgb @ y_weights(REC709)
        np.testing.assert_allclose(texture.rgb[..., 0], rgb[..., 0], rtol=2e-6)
        np.testing.assert_allclose(texture.rgb[..., 2], y, rtol=2e-6)

    def test_class_02_a_subsampled_rgb_channel_is_bad_input(self, tmp_path):
        full = np.ones((8, 12), np.float32)
        channels = {"R": OpenEXR.Channel(full), "G": OpenEXR.Channel(full), "B": OpenEXR.Channel(full, 2, 2)}
        path = str(tmp_path / "sub_rgb.exr")
        OpenEXR.File({"compression": OpenEXR.ZIP_COMPRESSION, "type": OpenEXR.scanlineimage}, channels).write(path)
        with pytest.raises(BadInputError, match=r"sub_rgb\.exr.*subsampled"):
            load_texture(path)


# --- Several layers or parts ---

def layered(path, layers, *, extra=None):
    """A single-part EXR with one RGB layer per ``{prefix: value}`` ("" for unprefixed channels)."""
    channels = dict(extra or {})
    for prefix, value in layers.items():
        for c in "RGB":
            channels[f"{prefix}.{c}" if prefix else c] = np.full((4, 8), value, np.float32)
    return write_exr(path, channels)


def multipart(path, parts):
    """A multi-part EXR: ``[(part name, {channel: value})]``."""
    header = {"compression": OpenEXR.ZIP_COMPRESSION, "type": OpenEXR.scanlineimage}
    OpenEXR.File([OpenEXR.Part(dict(header), {c: np.full((4, 8), v, np.float32) for c, v in channels.items()}, name)
                  for name, channels in parts]).write(str(path))
    return str(path)


def rgb_of(value):
    return dict.fromkeys("RGB", value)


class TestClass03Layers:
    @pytest.mark.parametrize("layers, value, chosen", [
        ({"albedo": 1.0, "beauty": 2.0}, 2.0, "beauty"),
        ({"aaa": 1.0, "rgba": 3.0, "diffuse": 5.0}, 3.0, "rgba"),
        ({"beauty": 2.0, "rgba": 3.0}, 2.0, "beauty"),
        ({"albedo": 1.0, "": 4.0, "beauty": 2.0}, 4.0, None),
        ({"ViewLayer.Combined": 6.0, "ViewLayer.DiffCol": 1.0}, 6.0, "ViewLayer.Combined"),
        ({"diffuse": 5.0}, 5.0, "diffuse"),
    ])
    def test_class_03_several_rgb_layers_the_rule_chooses(self, tmp_path, layers, value, chosen):
        texture = load_texture(layered(tmp_path / "l.exr", layers))
        assert np.all(texture.rgb == value)
        assert texture.layer == chosen and texture.part is None

    def test_class_03_no_preferred_layer_is_refused_naming_them(self, tmp_path):
        path = layered(tmp_path / "passes.exr", {"albedo": 1.0, "diffuse": 2.0})
        with pytest.raises(BadInputError) as error:
            load_texture(path)
        message = str(error.value)
        assert "passes.exr" in message and "albedo" in message and "diffuse" in message
        assert "--layer NAME" in message and "\n" not in message

    def test_class_03_the_layer_is_chosen_by_name(self, tmp_path):
        path = layered(tmp_path / "passes.exr", {"albedo": 1.0, "diffuse": 2.0, "": 3.0})
        texture = load_texture(path, layer="albedo")
        assert np.all(texture.rgb == 1.0) and texture.layer == "albedo"
        assert texture.channels == "albedo.R,albedo.G,albedo.B"
        assert np.all(load_texture(path, layer="").rgb == 3.0)

    def test_class_03_a_layer_that_does_not_exist_lists_what_exists(self, tmp_path):
        path = layered(tmp_path / "passes.exr", {"albedo": 1.0, "diffuse": 2.0})
        with pytest.raises(BadInputError, match=r"passes\.exr.*'nope'.*albedo, diffuse"):
            load_texture(path, layer="nope")

    def test_class_03_a_luminance_chroma_layer_is_a_candidate_too(self, tmp_path):
        rgb = muted_noise(5, 4, 8)
        path = write_yca(tmp_path / "mixed.exr", rgb, prefix="sky.",
                         extra={f"albedo.{c}": np.ones((4, 8)) for c in "RGB"})
        with pytest.raises(BadInputError, match="albedo, sky.*--layer NAME"):
            load_texture(path)
        texture = load_texture(path, layer="sky")
        assert texture.channels == "sky.Y,sky.RY,sky.BY"
        np.testing.assert_allclose(texture.rgb, rgb, rtol=2e-6)

    def test_class_03_multi_part_the_rule_chooses_and_names_the_part(self, tmp_path):
        path = multipart(tmp_path / "mp.exr", [("albedo", rgb_of(1.0)), ("beauty", rgb_of(2.0)),
                                                ("depth", {"Z": 9.0})])
        texture = load_texture(path)
        assert np.all(texture.rgb == 2.0) and texture.layer == "beauty" and texture.part == 1

    def test_class_03_multi_part_without_a_preferred_part_is_refused(self, tmp_path):
        path = multipart(tmp_path / "stereo.exr", [("left", rgb_of(1.0)), ("right", rgb_of(2.0))])
        with pytest.raises(BadInputError, match=r"stereo\.exr.*left, right.*--layer NAME"):
            load_texture(path)
        texture = load_texture(path, layer="right")
        assert np.all(texture.rgb == 2.0) and texture.part == 1 and texture.layer == "right"

    def test_class_03_multi_part_layers_inside_parts(self, tmp_path):
        path = multipart(tmp_path / "mp.exr", [
            ("passes", {"albedo.R": 1.0, "albedo.G": 1.0, "albedo.B": 1.0}),
            ("main", {"beauty.R": 2.0, "beauty.G": 2.0, "beauty.B": 2.0, "Z": 0.0})])
        texture = load_texture(path)
        assert np.all(texture.rgb == 2.0) and texture.part == 1 and texture.layer == "main.beauty"
        assert np.all(load_texture(path, layer="albedo").rgb == 1.0)
        assert np.all(load_texture(path, layer="passes.albedo").rgb == 1.0)

    def test_class_03_from_bytes_the_same_rule(self, tmp_path):
        path = layered(tmp_path / "l.exr", {"albedo": 1.0, "beauty": 2.0})
        data = open(path, "rb").read()
        assert np.all(load_texture(data, name="l.exr").rgb == 2.0)
        assert np.all(load_texture(data, name="l.exr", layer="albedo").rgb == 1.0)
        with pytest.raises(BadInputError, match="--layer NAME"):
            load_texture(open(layered(tmp_path / "p.exr", {"a": 1.0, "b": 2.0}), "rb").read(), name="p.exr")

    def test_class_03_other_channels_of_the_main_layer_are_not_candidates(self, tmp_path):
        path = layered(tmp_path / "aov.exr", {"beauty": 2.0}, extra={"Z": np.zeros((4, 8), np.float32),
                                                                   "N.x": np.zeros((4, 8), np.float32)})
        texture = load_texture(path)
        assert np.all(texture.rgb == 2.0) and texture.layer == "beauty"


# --- Read-only planes repaired ---

def bad_luminance(kind):
    y = np.ones((6, 10), np.float32)
    y[2, 3] = {"nan": np.nan, "negative": -2.0, "posinf": np.inf}[kind]
    return y


class TestClass11ReadOnlyPlanes:
    @pytest.mark.parametrize("kind", ["nan", "negative", "posinf"])
    @pytest.mark.parametrize("extra", [{"Z": 0.5}, {"Z": 0.5, "A": 1.0}, {"N.x": 0.0, "N.y": 1.0}],
                             ids=["Z", "Z+A", "N"])
    def test_class_11_luminance_with_extra_channels_and_bad_texels(self, tmp_path, kind, extra):
        y = bad_luminance(kind)
        path = write_exr(tmp_path / "y.exr", {"Y": y, **{k: np.full_like(y, v) for k, v in extra.items()}})
        for source in (path, open(path, "rb").read()):
            for policy in ("zero", "clamp"):
                texture = load_texture(source, name="y.exr", bad_texels=policy)
                assert texture.bad_texels[kind] == 1 and texture.repaired_texels == 1
                assert np.all(np.isfinite(texture.rgb)) and texture.rgb.min() >= 0
                expected = 1.0 if kind == "posinf" and policy == "clamp" else 0.0
                assert np.all(texture.rgb[2, 3] == expected) and np.all(texture.rgb[0, 0] == 1.0)

    @pytest.mark.parametrize("kind", ["nan", "negative"])
    def test_class_11_every_decoding_path_repairs(self, tmp_path, kind):
        y = bad_luminance(kind)
        files = [write_exr(tmp_path / "l.exr", {"lum.Y": y, "lum.Z": y * 0}),  # a layer's luminance, decoded alone
                 write_exr(tmp_path / "y.exr", {"Y": y}),  # luminance, the whole part decoded
                 write_exr(tmp_path / "rgbz.exr", {"R": y, "G": y.copy(), "B": y.copy(), "Z": y * 0})]
        for path in files:
            for source in (path, open(path, "rb").read()):
                texture = load_texture(source, name=path)
                assert texture.repaired_texels == 1 and np.all(texture.rgb[2, 3] == 0.0), path

    @pytest.mark.parametrize("sampling", [1, 2])
    def test_class_11_luminance_chroma_with_a_bad_texel(self, tmp_path, sampling):
        rgb = smooth_sky(8, 16)
        path = write_yca(tmp_path / "yc.exr", rgb, sampling=sampling, extra={"Z": np.ones((8, 16))},
                         bad_luminance=(3, 5, np.nan))
        texture = load_texture(path)
        assert texture.bad_texels["nan"] == 1 and np.all(texture.rgb[3, 5] == 0.0)
        assert np.all(np.isfinite(texture.rgb))

    def test_class_11_a_read_only_plane_is_copied_only_when_repaired(self):
        clean = np.ones((4, 8, 1), np.float32)
        clean.flags.writeable = False
        repaired, counts = hygiene.repair_bad_texels(clean, "zero", "x.exr")
        assert repaired is clean and counts["any"] == 0
        bad = np.broadcast_to(np.float32(-1.0), (4, 8, 3))
        repaired, counts = hygiene.repair_bad_texels(bad, "zero", "x.exr")
        assert counts["any"] == 32 and repaired.flags.writeable and np.all(repaired == 0)
        assert np.all(bad == -1.0)


# --- Deep files ---

def deep_file(path, names, storage, *, parts_before=()):
    """A deep EXR: every second texel holds two samples of every channel in ``names``."""
    height, width = 4, 6
    channels = {}
    for name in names:
        samples = np.empty((height, width), dtype=object)
        for y, x in np.ndindex(height, width):
            samples[y, x] = np.array([0.5, 1.0], np.float32) if (x + y) % 2 == 0 else None
        channels[name] = samples
    header = {"compression": OpenEXR.ZIPS_COMPRESSION, "type": storage,
              "dataWindow": ((0, 0), (width - 1, height - 1))}
    if storage == OpenEXR.deeptile:
        header["tiles"] = OpenEXR.TileDescription()
    if parts_before:
        OpenEXR.File(list(parts_before) + [OpenEXR.Part(header, channels, "deep")]).write(str(path))
    else:
        OpenEXR.File(header, channels).write(str(path))
    return str(path)


DEEP_CHANNELS = [["R", "G", "B"], ["R", "G", "B", "A", "Z"], ["Y", "A"], ["Z"], ["beauty.R", "beauty.G", "beauty.B"]]


class TestClass12Deep:
    @pytest.mark.parametrize("storage", ["deepscanline", "deeptile"])
    @pytest.mark.parametrize("names", DEEP_CHANNELS, ids=lambda n: ",".join(n))
    def test_class_12_every_deep_exr_is_refused_in_one_line(self, tmp_path, storage, names):
        path = deep_file(tmp_path / "x.exr", names, getattr(OpenEXR, storage))
        expected = f"texture 'x.exr' is a deep EXR ({storage}): usdlightcut reads flat images only"
        for source in (path, open(path, "rb").read()):
            with pytest.raises(BadInputError) as error:
                load_texture(source, name="x.exr")
            assert str(error.value) == expected

    def test_class_12_refused_from_the_header_alone(self, tmp_path):
        path = deep_file(tmp_path / "x.exr", ["R", "G", "B"], OpenEXR.deepscanline)
        data = open(path, "rb").read()
        (tmp_path / "cut.exr").write_bytes(data[: _header_length(data)])  # no offsets, no pixels
        with pytest.raises(BadInputError, match=r"deep EXR \(deepscanline\)"):
            load_texture(str(tmp_path / "cut.exr"), name="cut.exr")

    def test_class_12_a_flat_part_beside_a_deep_part_is_read(self, tmp_path):
        flat = OpenEXR.Part({"compression": OpenEXR.ZIP_COMPRESSION, "type": OpenEXR.scanlineimage},
                            {c: np.full((4, 6), 2.0, np.float32) for c in "RGB"}, "beauty")
        path = deep_file(tmp_path / "mixed.exr", ["R", "G", "B", "A"], OpenEXR.deepscanline, parts_before=[flat])
        texture = load_texture(path)
        assert np.all(texture.rgb == 2.0) and texture.layer == "beauty" and texture.part == 0
        with pytest.raises(BadInputError, match=r"deep EXR \(deepscanline\)"):
            load_texture(path, layer="deep")


def _header_length(data):
    """Bytes of an EXR's magic, version and (single-part) header: attributes up to the empty name."""
    at = 8
    while data[at] != 0:
        name_end = data.index(b"\x00", at)
        type_end = data.index(b"\x00", name_end + 1)
        size = int.from_bytes(data[type_end + 1 : type_end + 5], "little")
        at = type_end + 5 + size
    return at + 1


# --- Our own bugs are not bad input ---

class TestClass20OurBugsAreNotBadInput:
    @pytest.mark.parametrize("bug", [ZeroDivisionError, IndexError, AttributeError, ValueError])
    def test_class_20_a_bug_in_our_decoding_propagates(self, tmp_path, monkeypatch, bug):
        path = write_rgb_exr(tmp_path / "ok.exr", np.ones((4, 8, 3), np.float32))

        def broken(*args, **kwargs):
            raise bug("a bug of ours")

        with monkeypatch.context() as patch:
            patch.setattr(exr, "_group_pixels", broken)
            for source in (path, open(path, "rb").read()):
                with pytest.raises(bug, match="a bug of ours"):
                    load_texture(source, name="ok.exr")
        # Only the channels asked for, decoded by OpenEXR's InputFile: the same.
        aov = write_exr(tmp_path / "aov.exr", {c: np.ones((4, 8), np.float32) for c in ("R", "G", "B", "Z")})
        with monkeypatch.context() as patch:
            patch.setattr(np, "frombuffer", broken)
            with pytest.raises(bug, match="a bug of ours"):
                load_texture(aov)
        # The library's own errors are still bad input.
        with monkeypatch.context() as patch:
            patch.setattr(OpenEXR, "File", lambda *a, **k: (_ for _ in ()).throw(RuntimeError("Unable to open")))
            for source in (path, open(path, "rb").read()):
                with pytest.raises(BadInputError, match=r"cannot read EXR texture 'ok\.exr': Unable to open"):
                    load_texture(source, name="ok.exr")
