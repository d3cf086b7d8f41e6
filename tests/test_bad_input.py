"""
The bad-input corpus: every case exits 2 with one line naming the problem,
no traceback, no partial file, and the inputs untouched.
"""

import hashlib
import os
import struct
import subprocess
import sys

import numpy as np
import pytest
from pxr import Gf, Sdf, Usd, UsdGeom, UsdLux

from conftest import make_dome_stage, write_exr, write_rgb_exr


def run(*args):
    """``usdlightcut ARGS`` in a process of its own (for the cases that could crash or hang the process)."""
    return subprocess.run([sys.executable, "-m", "usdlightcut", *map(str, args)], capture_output=True, text=True,
                          timeout=120)


def snapshot(folder):
    """Every file under ``folder`` with its hash."""
    found = {}
    for root, _, names in os.walk(folder):
        for name in names:
            path = os.path.join(root, name)
            if not os.path.isfile(path):  # a FIFO of the corpus: reading it would wait for ever
                found[os.path.relpath(path, folder)] = "not a regular file"
                continue
            found[os.path.relpath(path, folder)] = hashlib.sha256(open(path, "rb").read()).hexdigest()
    return found


def good_map(height=16, width=32):
    return np.random.default_rng(0).gamma(0.5, size=(height, width, 3)).astype(np.float32)


def zero_width_exr(path):
    """A valid 1×1 EXR whose data and display windows are then made empty."""
    write_rgb_exr(path, np.ones((1, 1, 3), np.float32))
    data = bytearray(open(path, "rb").read())
    for attribute in (b"dataWindow\0box2i\0", b"displayWindow\0box2i\0"):
        at = data.index(attribute) + len(attribute) + 4  # past the size field
        data[at : at + 16] = struct.pack("<iiii", 0, 0, -1, 0)  # xMax < xMin
    open(path, "wb").write(bytes(data))


# Each case: (id, setup(folder) -> argv after the program name, fragment of the one-line message)
def case_missing_texture(folder):
    return [make_dome_stage(folder, "./missing.exr")], "missing.exr"


def case_truncated_exr(folder):
    full = write_rgb_exr(os.path.join(folder, "full.exr"), good_map(64, 128))
    data = open(full, "rb").read()
    os.remove(full)
    open(os.path.join(folder, "sky.exr"), "wb").write(data[: len(data) // 2])
    return [make_dome_stage(folder, "./sky.exr")], "sky.exr"


def case_corrupt_exr(folder):
    open(os.path.join(folder, "sky.exr"), "wb").write(b"\x76\x2f\x31\x01" + os.urandom(400))
    return [make_dome_stage(folder, "./sky.exr")], "sky.exr"


def case_no_rgb_channels(folder):
    write_exr(os.path.join(folder, "depth.exr"), {"Z": np.ones((8, 16), np.float32)})
    return [make_dome_stage(folder, "./depth.exr")], "no RGB or Y channels"


def case_texture_is_a_directory(folder):
    os.mkdir(os.path.join(folder, "sky.exr"))
    return [make_dome_stage(folder, "./sky.exr")], "directory"


def _stage_with_layout(folder, texture_format: str) -> str:
    write_rgb_exr(os.path.join(folder, "sky.exr"), good_map())
    path = make_dome_stage(folder, "./sky.exr")
    stage = Usd.Stage.Open(path)
    UsdLux.DomeLight(stage.GetPrimAtPath("/World/Sky")).CreateTextureFormatAttr(texture_format)
    stage.Save()
    return path


def case_unsupported_layout(folder):
    return [_stage_with_layout(folder, "cubeMapHorizontalStrip")], "cubeMapHorizontalStrip"


def case_layout_that_does_not_fit(folder):
    return [_stage_with_layout(folder, "cubeMapVerticalCross")], "3 faces wide and 4 high"


def case_zero_size_image(folder):
    zero_width_exr(os.path.join(folder, "empty.exr"))
    return [make_dome_stage(folder, "./empty.exr")], "empty.exr"


def case_all_black(folder):
    write_rgb_exr(os.path.join(folder, "black.exr"), np.zeros((8, 16, 3), np.float32))
    return [make_dome_stage(folder, "./black.exr")], "emits no light"


def case_all_bad_texels(folder):
    write_rgb_exr(os.path.join(folder, "nan.exr"), np.full((8, 16, 3), np.nan, np.float32))
    return [make_dome_stage(folder, "./nan.exr")], "emits no light"


def case_bad_texels_refused(folder):
    rgb = good_map()
    rgb[3, 3, 1] = np.inf
    write_rgb_exr(os.path.join(folder, "sky.exr"), rgb)
    return [make_dome_stage(folder, "./sky.exr"), "--bad-texels", "error"], "1 posinf"


def case_zero_intensity(folder):
    write_rgb_exr(os.path.join(folder, "sky.exr"), good_map())
    return [make_dome_stage(folder, "./sky.exr", intensity=0.0)], "emits no light"


def case_output_directory_unwritable(folder):
    write_rgb_exr(os.path.join(folder, "sky.exr"), good_map())
    return [make_dome_stage(folder, "./sky.exr"), "-o", "/sys/rig.usda"], "cannot write '/sys/rig.usda'"


def case_output_under_a_file(folder):
    write_rgb_exr(os.path.join(folder, "sky.exr"), good_map())
    open(os.path.join(folder, "notes.txt"), "w").write("notes\n")
    return [make_dome_stage(folder, "./sky.exr"), "-o", os.path.join(folder, "notes.txt", "rig.usda")], "does not exist"


def case_foreign_output(folder):
    write_rgb_exr(os.path.join(folder, "sky.exr"), good_map())
    open(os.path.join(folder, "stage.lightcut.usda"), "w").write("#usda 1.0\n# hand-made\n")
    return [make_dome_stage(folder, "./sky.exr")], "--force"


def case_stage_fails_to_open(folder):
    path = os.path.join(folder, "broken.usda")
    open(path, "w").write("#usda 1.0\ndef Xform {{{ nope\n")
    return [path], "cannot open stage"


def case_stage_not_usd(folder):
    path = os.path.join(folder, "stage.usda")
    open(path, "wb").write(os.urandom(256))
    return [path], "cannot open stage"


def case_missing_stage(folder):
    return [os.path.join(folder, "absent.usda")], "does not exist"


def case_no_dome(folder):
    path = os.path.join(folder, "stage.usda")
    open(path, "w").write('#usda 1.0\ndef Xform "World" {}\n')
    return [path], "no DomeLight"


def case_two_domes(folder):
    return [make_dome_stage(folder, extra_domes=["/World/Fill"])], "2 domes"


def _edited(path, change):
    stage = Usd.Stage.Open(path)
    change(stage, stage.GetPrimAtPath("/World/Sky"))
    stage.Save()
    return path


# --- Issue 16's classes (the tests named after each are in test_reliability*.py) ---

def case_animated_texture_without_time(folder):
    for name in ("a", "b"):
        write_rgb_exr(os.path.join(folder, f"{name}.exr"), good_map())
    path = _edited(make_dome_stage(folder), lambda stage, dome: [
        UsdLux.DomeLight(dome).CreateTextureFileAttr().Set(Sdf.AssetPath(f"./{name}.exr"), time)
        for name, time in (("a", 1.0), ("b", 2.0))])
    return [path], "--time"


def case_light_below_a_float(folder):
    write_rgb_exr(os.path.join(folder, "sky.exr"), good_map())
    return [make_dome_stage(folder, "./sky.exr", exposure=-200.0)], "below a float"


def case_dome_inside_an_instance(folder):
    write_rgb_exr(os.path.join(folder, "sky.exr"), good_map())
    make_dome_stage(folder, "./sky.exr", name="asset.usda")
    path = os.path.join(folder, "shot.usda")
    stage = Usd.Stage.CreateNew(path)
    prim = stage.DefinePrim("/Asset")
    prim.GetReferences().AddReference("./asset.usda", "/World")
    prim.SetInstanceable(True)
    stage.Save()
    return [path, "--dome", "/Asset/Sky"], "instance"


def case_nan_colour_temperature(folder):
    write_rgb_exr(os.path.join(folder, "sky.exr"), good_map())
    path = _edited(make_dome_stage(folder, "./sky.exr"), lambda stage, dome: (
        UsdLux.LightAPI(dome).CreateEnableColorTemperatureAttr(True),
        UsdLux.LightAPI(dome).CreateColorTemperatureAttr(float("nan"))))
    return [path], "colorTemperature"


def case_nan_in_a_parents_matrix(folder):
    write_rgb_exr(os.path.join(folder, "sky.exr"), good_map())
    matrix = Gf.Matrix4d(1.0)
    matrix.SetRow(1, Gf.Vec4d(0.0, float("inf"), 0.0, 0.0))
    path = _edited(make_dome_stage(folder, "./sky.exr"), lambda stage, dome: UsdGeom.Xformable(
        stage.GetPrimAtPath("/World")).AddTransformOp().Set(matrix))
    return [path], "not finite"


def case_texture_is_a_fifo(folder):
    os.mkfifo(os.path.join(folder, "sky.exr"))
    return [make_dome_stage(folder, "./sky.exr")], "not a regular file"


def case_light_count_beyond_an_int(folder):
    write_rgb_exr(os.path.join(folder, "sky.exr"), good_map())
    return [make_dome_stage(folder, "./sky.exr"), "-n", "4294967296"], "at most"


def case_missing_sublayer_hides_the_dome(folder):
    path = os.path.join(folder, "shot.usda")
    stage = Usd.Stage.CreateNew(path)
    stage.GetRootLayer().subLayerPaths.append("./lighting.usda")
    stage.Save()
    return [path], "lighting.usda"


def case_a_thousand_domes(folder):
    return [make_dome_stage(folder, extra_domes=[f"/World/D{i}" for i in range(999)])], "and 995 more"


def case_ambiguous_exr_layers(folder):
    write_exr(os.path.join(folder, "sky.exr"), {f"{layer}.{c}": good_map()[..., 0] for layer in ("albedo", "diffuse")
                                                for c in "RGB"})
    return [make_dome_stage(folder, "./sky.exr")], "--layer"


def case_deep_exr(folder):
    import OpenEXR

    path = os.path.join(folder, "sky.exr")
    depth = np.empty((4, 8), dtype=object)  # one depth sample per pixel
    for index in np.ndindex(depth.shape):
        depth[index] = np.array([1.0], np.float32)
    header = {"type": OpenEXR.deepscanline, "compression": OpenEXR.ZIPS_COMPRESSION}
    try:
        OpenEXR.File(header, {"Z": OpenEXR.Channel(depth)}).write(path)
    except Exception:  # an older binding that cannot write deep data
        pytest.skip("this OpenEXR binding cannot write deep files")
    return [make_dome_stage(folder, "./sky.exr")], "deep EXR"


def sys_is_writable() -> bool:
    """Root passes os.access; only trying tells (it fails with EACCES even for root)."""
    import tempfile

    try:
        handle, path = tempfile.mkstemp(dir="/sys")
    except OSError:
        return False
    os.close(handle)
    os.remove(path)
    return True


CASES = [value for name, value in sorted(globals().items()) if name.startswith("case_")]

#: The cases run in a process of their own: a regression there would take the test run down with it
#: (usd-core's blackbody function crashes the process on NaN; reading a FIFO waits for ever).
#: The others run the command in this process (conftest's ``cli``: main(argv), output captured at the
#: file descriptors), which proves the same exit code, line and files.
IN_A_PROCESS = (case_nan_colour_temperature, case_texture_is_a_fifo)


@pytest.mark.parametrize("case", CASES, ids=lambda c: c.__name__[5:])
def test_bad_input_exits_2_with_one_line_and_writes_nothing(tmp_path, case, cli):
    argv, fragment = case(str(tmp_path))
    if case is case_output_directory_unwritable and sys_is_writable():
        pytest.skip("/sys takes new files here")
    before = snapshot(tmp_path)
    process = run(*argv) if case in IN_A_PROCESS else cli(*argv)
    assert process.returncode == 2, (process.returncode, process.stderr)
    lines = process.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("usdlightcut: error: "), process.stderr
    assert fragment in lines[0]
    assert "Traceback" not in process.stderr and process.stdout == ""
    assert snapshot(tmp_path) == before  # no partial output, inputs untouched


class TestValidEdgeInputs:
    def test_constant_dome_without_texture(self, cli, tmp_path):
        path = make_dome_stage(tmp_path, None, color=(1.0, 0.5, 0.25))
        process = cli(path, "-n", 16)
        assert process.returncode == 0, process.stderr
        assert open(tmp_path / "stage.lightcut.usda").read().count("def DistantLight") == 16

    def test_texture_path_with_spaces_and_unicode(self, cli, tmp_path):
        folder = tmp_path / "cour intérieure"
        folder.mkdir()
        write_rgb_exr(folder / "ciel d'été ☀.exr", good_map())
        path = make_dome_stage(folder, "./ciel d'été ☀.exr", name="scène.usda")
        process = cli(path, "-n", 4)
        assert process.returncode == 0, process.stderr
        text = open(folder / "scène.lightcut.usda", encoding="utf-8").read()
        assert "ciel d'été ☀.exr" in text and text.count("def DistantLight") == 4


def test_an_exr_header_with_a_name_that_is_not_utf8_is_bad_input(tmp_path):
    """Found by the slow fuzzer: one byte 0x80 inserted into a channel name."""
    import numpy as np
    from conftest import write_rgb_exr
    from usdlightcut import BadInputError
    from usdlightcut.texture import load_texture

    write_rgb_exr(tmp_path / "good.exr", np.ones((4, 8, 3), np.float32))
    data = bytearray((tmp_path / "good.exr").read_bytes())
    at = data.index(b"chlist\x00") + len("chlist\x00") + 4  # the first channel name
    data[at:at] = b"\x80"
    (tmp_path / "bad.exr").write_bytes(bytes(data))
    for source in (str(tmp_path / "bad.exr"), bytes(data)):
        with pytest.raises(BadInputError) as error:
            load_texture(source, name="bad.exr")
        assert "\n" not in str(error.value)
