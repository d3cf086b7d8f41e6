"""
Issue #16, the outputs: nothing half-written (classes 12–16).

12: a failing write (a full disk …) is bad input naming the file; 13: a
failing later output leaves no output at all, and an earlier run's files as
they were; 14: SIGTERM cleans up, the next run removes what SIGKILL left;
15: names of 250–255 bytes are written, longer ones refused naming the file;
16: the ``--sublayer`` wrapper finds its sublayers whatever characters
their names hold.
"""

import errno
import os
import signal
import subprocess
import sys
import textwrap
import time

import numpy as np
import pytest
from pxr import Usd, UsdLux

from usdlightcut import BadInputError, convert
from usdlightcut.cli import main
from usdlightcut.writers import files, temporaries
from usdlightcut.writers.temporaries import HOST_TAG, is_temporary

from conftest import make_dome_stage, write_rgb_exr


def sky(folder, name="stage.usda", *, absolute_texture=False, size=(16, 32)):
    """A small random sky stage in ``folder``; its path."""
    folder = str(folder)
    os.makedirs(folder, exist_ok=True)
    texture = os.path.join(folder, "sky.exr")
    write_rgb_exr(texture, np.random.default_rng(0).gamma(0.5, size=(*size, 3)).astype(np.float32))
    return make_dome_stage(folder, texture if absolute_texture else "./sky.exr", name=name)


def leftovers(folder):
    """Our temporaries (and USD's siblings of them) in ``folder``."""
    return sorted(name for name in os.listdir(folder) if is_temporary(name))


def contents(folder):
    """Every file of ``folder`` and its bytes."""
    return {name: open(os.path.join(folder, name), "rb").read() for name in sorted(os.listdir(folder))}


ALL_OUTPUTS = dict(n=4, sublayer=True, maxscript="rig.ms", json_path="rig.json", preview="cut.png", steps=True)


def all_outputs(folder, **overrides):
    options = {**ALL_OUTPUTS, **overrides}
    for key in ("maxscript", "json_path", "preview"):
        options[key] = os.path.join(str(folder), options[key])
    return {"output": os.path.join(str(folder), "rig.usda"), **options}


def is_temporary_of(name, target):
    """Whether the file ``name`` is a temporary of ``target`` (``.<stem>.`` … ``<extension>``)."""
    stem, extension = os.path.splitext(os.path.basename(target))
    return name.startswith(f".{stem}.") and name.endswith(extension) and name != os.path.basename(target)


def fail_writing(monkeypatch, target, error=None):
    """Writing the temporary of ``target`` writes a little, then fails (a full disk by default)."""
    error = error or OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))
    real_open = open

    def failing_open(file, mode="r", *arguments, **keywords):
        stream = real_open(file, mode, *arguments, **keywords)
        if "w" in mode and is_temporary_of(os.path.basename(file), target):
            stream.write(b"half" if "b" in mode else "half")
            stream.close()
            raise error
        return stream

    monkeypatch.setattr(files, "open", failing_open, raising=False)


# --- class 13: nothing half-written ---

@pytest.mark.parametrize("failing", ["cut.png", "cut_iter6.png", "rig.ms", "rig.json", "stage.lit.usda", "rig.usda"])
def test_class_13_a_failing_later_output_leaves_nothing(tmp_path, monkeypatch, failing):
    pytest.importorskip("PIL")
    stage = sky(tmp_path)
    before = contents(tmp_path)
    fail_writing(monkeypatch, failing)
    with pytest.raises(BadInputError, match=rf"cannot write '[^']*{failing}': No space left on device$"):
        convert(stage, **all_outputs(tmp_path))
    assert contents(tmp_path) == before  # no output, no temporary


def test_class_13_an_earlier_rig_is_untouched_by_a_failed_run(tmp_path, monkeypatch):
    pytest.importorskip("PIL")
    stage = sky(tmp_path)
    convert(stage, **all_outputs(tmp_path, n=2))
    before = contents(tmp_path)
    assert "rig.usda" in before and "stage.lit.usda" in before
    fail_writing(monkeypatch, "cut_iter8.png")
    with pytest.raises(BadInputError, match="cut_iter8.png"):
        convert(stage, **all_outputs(tmp_path, n=8))
    assert contents(tmp_path) == before  # byte for byte, every file of the first run


def test_class_13_a_failing_preview_encoder_leaves_nothing(tmp_path, monkeypatch):
    pytest.importorskip("PIL")
    from usdlightcut import outputs

    stage = sky(tmp_path)
    before = contents(tmp_path)
    encode = outputs.preview_png
    calls = []

    def encoder_failing_at_the_third(picture):
        calls.append(1)
        if len(calls) == 3:
            raise OSError("encoder error -2 when writing image file")
        return encode(picture)

    monkeypatch.setattr(outputs, "preview_png", encoder_failing_at_the_third)
    with pytest.raises(OSError, match="encoder error"):
        convert(stage, **all_outputs(tmp_path))
    assert contents(tmp_path) == before


def test_class_13_an_interrupt_while_writing_leaves_nothing(tmp_path, monkeypatch):
    stage = sky(tmp_path)
    convert(stage, n=2, output=str(tmp_path / "rig.usda"), json_path=str(tmp_path / "rig.json"))
    before = contents(tmp_path)
    fail_writing(monkeypatch, "rig.json", KeyboardInterrupt())  # Ctrl-C as the JSON is written
    with pytest.raises(KeyboardInterrupt):
        convert(stage, n=4, output=str(tmp_path / "rig.usda"), json_path=str(tmp_path / "rig.json"))
    assert contents(tmp_path) == before


def test_class_13_a_failing_rename_says_what_was_replaced(tmp_path, monkeypatch):
    stage = sky(tmp_path)
    replace = os.replace
    renamed = []

    def second_fails(source, target):
        if renamed:
            raise OSError(errno.EIO, os.strerror(errno.EIO))
        renamed.append(target)
        replace(source, target)

    monkeypatch.setattr(files.os, "replace", second_fails)  # os.replace itself: no dome cache to write with it
    with pytest.raises(BadInputError, match=r"cannot write '.*rig.usda': Input/output error \(already replaced: '.*rig.json'\)"):
        convert(stage, n=4, output=str(tmp_path / "rig.usda"), json_path=str(tmp_path / "rig.json"), cache=False)
    assert leftovers(tmp_path) == []
    assert not (tmp_path / "rig.usda").exists()  # the rig is renamed last: its presence means all are in place


# --- class 12: a failing write is bad input ---

@pytest.mark.parametrize("code", [errno.ENOSPC, errno.EDQUOT, errno.EROFS, errno.EACCES, errno.EIO, errno.ENAMETOOLONG])
def test_class_12_a_failing_write_is_bad_input_naming_the_file(tmp_path, monkeypatch, code):
    stage = sky(tmp_path)

    class FullDisk:
        def __init__(self, *_, **__):
            pass

        def __enter__(self):
            return self

        def __exit__(self, *_):
            return False

        def write(self, _):
            raise OSError(code, os.strerror(code))

    monkeypatch.setattr(files, "open", FullDisk, raising=False)
    with pytest.raises(BadInputError) as caught:
        convert(stage, n=4, output=str(tmp_path / "rig.usda"))
    assert str(caught.value) == f"cannot write {str(tmp_path / 'rig.usda')!r}: {os.strerror(code)}"
    assert leftovers(tmp_path) == [] and not (tmp_path / "rig.usda").exists()


def test_class_12_a_full_disk_through_the_command_line_is_exit_2_and_one_line(tmp_path, monkeypatch, capsys):
    stage = sky(tmp_path)
    monkeypatch.chdir(tmp_path)
    fail_writing(monkeypatch, "rig.usda")
    assert main([stage, "-n", "4", "-o", "rig.usda"]) == 2
    error = capsys.readouterr().err
    assert error == "usdlightcut: error: cannot write 'rig.usda': No space left on device\n"
    assert leftovers(tmp_path) == [] and not (tmp_path / "rig.usda").exists()


@pytest.mark.skipif(not hasattr(signal, "SIGXFSZ"), reason="needs RLIMIT_FSIZE")
@pytest.mark.parametrize("rig", ["rig.usdc", "rig.usda"])
def test_class_12_a_real_write_failure_also_in_usds_crate_export(tmp_path, rig):
    # A file-size limit makes the kernel fail the writes for real (EFBIG), in Python's and in USD's.
    stage = sky(tmp_path)
    script = textwrap.dedent(f"""
        import resource, signal, sys
        from usdlightcut.cli import main
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
        resource.setrlimit(resource.RLIMIT_FSIZE, (600, resource.getrlimit(resource.RLIMIT_FSIZE)[1]))
        sys.exit(main([{stage!r}, "-n", "8", "-o", {rig!r}, "-q"]))
    """)
    process = subprocess.run([sys.executable, "-B", "-c", script], cwd=tmp_path, capture_output=True, text=True)
    assert process.returncode == 2, process.stderr
    assert process.stderr == f"usdlightcut: error: cannot write {rig!r}: File too large\n"
    assert leftovers(tmp_path) == [] and not (tmp_path / rig).exists()


# --- class 14: SIGTERM cleans up, SIGKILL's leftovers are removed next time ---

PAUSED_CONVERSION = textwrap.dedent("""
    import builtins, os, sys, time
    from usdlightcut.cli import main
    from usdlightcut.writers import files

    ready, pause_at, arguments = sys.argv[1], sys.argv[2], sys.argv[3:]
    stem, extension = os.path.splitext(pause_at)

    def paused_open(file, mode="r", *rest, **keywords):
        name = os.path.basename(str(file))
        if "w" in mode and name.startswith(f".{stem}.") and name.endswith(extension):
            # Inside the write phase, writing the temporary of `pause_at`: say so, and wait to be signalled.
            builtins.open(ready, "w").close()
            time.sleep(120)
        return builtins.open(file, mode, *rest, **keywords)

    files.open = paused_open
    sys.exit(main(arguments))
""")


def paused_conversion(folder, pause_at, *arguments):
    """A conversion in another process, stopped as it writes the temporary of ``pause_at``; the process."""
    ready = os.path.join(str(folder), "ready")
    process = subprocess.Popen([sys.executable, "-c", PAUSED_CONVERSION, ready, pause_at, *map(str, arguments)],
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 120
    while not os.path.exists(ready):
        assert process.poll() is None, process.communicate()
        assert time.monotonic() < deadline, "the conversion never reached its write phase"
        time.sleep(0.05)
    os.unlink(ready)
    return process


def test_class_14_sigterm_during_the_write_phase_leaves_no_temporary(tmp_path):
    stage = sky(tmp_path, size=(128, 256))
    rig, script = tmp_path / "rig.usda", tmp_path / "rig.json"
    convert(stage, n=2, output=str(rig), json_path=str(script))
    before = contents(tmp_path)
    process = paused_conversion(tmp_path, "rig.usda", stage, "-n", 16, "-o", rig, "--write-json", script,
                                "--sublayer", "-q")
    assert leftovers(tmp_path)  # in the write phase, for real
    process.send_signal(signal.SIGTERM)
    _, error = process.communicate(timeout=60)
    assert contents(tmp_path) == before  # no temporary, and the earlier rig and JSON as they were
    assert process.returncode == 128 + signal.SIGTERM, error
    assert "Traceback" not in error


def test_class_14_what_sigkill_leaves_the_next_run_removes(tmp_path):
    stage = sky(tmp_path)
    process = paused_conversion(tmp_path, "rig.usda", stage, "-n", 4, "-o", tmp_path / "rig.usda",
                                "--write-json", tmp_path / "rig.json", "-q")
    process.kill()
    process.communicate(timeout=60)
    left = leftovers(tmp_path)
    assert left and all(f".usdlightcut-{process.pid}-{HOST_TAG}-" in name for name in left)
    convert(stage, n=4, output=str(tmp_path / "rig.usda"))
    assert leftovers(tmp_path) == [] and (tmp_path / "rig.usda").exists()


def temporary(folder, name, pid, host=HOST_TAG, age=0.0):
    path = os.path.join(str(folder), f".{name}.usdlightcut-{pid}-{host}-0123abcd.tmp.usda")
    open(path, "w").write("#usda 1.0\n")
    if age:
        os.utime(path, (time.time() - age, time.time() - age))
    return os.path.basename(path)


def test_class_14_stale_temporaries_are_removed_and_live_ones_left(tmp_path):
    stage = sky(tmp_path)
    finished = subprocess.Popen([sys.executable, "-c", "pass"])
    finished.wait()
    alive = subprocess.Popen([sys.executable, "-c", "import time; time.sleep(60)"])
    try:
        dead = temporary(tmp_path, "rig", finished.pid)
        live = temporary(tmp_path, "rig", alive.pid)
        old_live = temporary(tmp_path, "other", alive.pid, age=2 * temporaries.STALE_AGE)
        foreign_host = temporary(tmp_path, "rig", finished.pid, host="ffffffff" if HOST_TAG != "ffffffff" else "fffffffe")
        ours_unheld = temporary(tmp_path, "rig", os.getpid())
        not_ours = ".rig.usdlightcut-notapid.tmp.usda"
        open(tmp_path / not_ours, "w").close()
        convert(stage, n=4, output=str(tmp_path / "rig.usda"))
        left = set(os.listdir(tmp_path))
        assert dead not in left and ours_unheld not in left and old_live not in left
        assert live in left and foreign_host in left and not_ours in left
    finally:
        alive.kill()
        alive.wait()


def test_class_14_the_sigterm_handler_is_ours_only_while_writing(tmp_path, monkeypatch):
    stage = sky(tmp_path)

    class Stop(Exception):
        pass

    def own_handler(signum, frame):
        raise Stop()

    seen = []
    real_open = open

    def terminated_while_writing(file, mode="r", *arguments, **keywords):
        if "w" in mode and is_temporary_of(os.path.basename(file), "rig.json"):
            seen.append(signal.getsignal(signal.SIGTERM))
            os.kill(os.getpid(), signal.SIGTERM)  # the program's own handler runs; its exception unwinds the block
            time.sleep(5)
        return real_open(file, mode, *arguments, **keywords)

    previous = signal.signal(signal.SIGTERM, own_handler)
    try:
        monkeypatch.setattr(files, "open", terminated_while_writing, raising=False)
        with pytest.raises(Stop):
            convert(stage, n=4, output=str(tmp_path / "rig.usda"), json_path=str(tmp_path / "rig.json"))
        assert signal.getsignal(signal.SIGTERM) is own_handler
    finally:
        signal.signal(signal.SIGTERM, previous)
    assert seen and seen[0] is not own_handler
    assert leftovers(tmp_path) == [] and not (tmp_path / "rig.json").exists() and not (tmp_path / "rig.usda").exists()


# --- class 15: long names ---

@pytest.mark.parametrize("length", range(250, 256))
@pytest.mark.parametrize("extension", [".usda", ".usdc", ".usd"])
def test_class_15_rig_names_of_250_to_255_bytes_are_written(tmp_path, length, extension):
    stage = sky(tmp_path)
    rig = tmp_path / ("r" * (length - len(extension)) + extension)
    convert(stage, n=4, output=str(rig))
    written = Usd.Stage.Open(str(rig))
    lights = [prim for prim in written.TraverseAll() if prim.IsA(UsdLux.DistantLight)]
    assert len(lights) == 4 and leftovers(tmp_path) == []


def test_class_15_other_outputs_of_255_bytes_and_multibyte_names(tmp_path):
    pytest.importorskip("PIL")
    stage = sky(tmp_path)
    long = {extension: str(tmp_path / ("x" * (255 - len(extension)) + extension)) for extension in (".ms", ".json", ".png")}
    multibyte = str(tmp_path / ("é" * 125 + ".usda"))  # 255 bytes in UTF-8
    convert(stage, n=4, output=multibyte, maxscript=long[".ms"], json_path=long[".json"], preview=long[".png"],
            sublayer=str(tmp_path / ("w" * 250 + ".usda")))
    assert all(os.path.exists(path) for path in (*long.values(), multibyte)) and leftovers(tmp_path) == []


@pytest.mark.parametrize("length", [256, 300])
def test_class_15_a_longer_name_is_one_line_naming_the_file(tmp_path, length, capsys):
    stage = sky(tmp_path)
    before = contents(tmp_path)
    name = "r" * (length - 5) + ".usda"
    with pytest.raises(BadInputError) as caught:
        convert(stage, n=4, output=str(tmp_path / name))
    message = str(caught.value)
    assert name in message and "file name too long" in message and "directory" not in message
    assert main([stage, "-n", "4", "-o", str(tmp_path / name)]) == 2
    error = capsys.readouterr().err
    assert len(error.splitlines()) == 1 and name in error and "Traceback" not in error
    assert contents(tmp_path) == before


def test_class_15_a_derived_name_too_long_is_refused_before_any_work(tmp_path):
    pytest.importorskip("PIL")
    stage = sky(tmp_path)
    preview = "p" * 250 + ".png"  # 254 bytes, fits; its --steps pictures (_iter2 …, 260) do not
    with pytest.raises(BadInputError, match=r"_iter2\.png': file name too long \(260 bytes"):
        convert(stage, n=4, output=str(tmp_path / "rig.usda"), preview=str(tmp_path / preview), steps=True)
    assert not (tmp_path / "rig.usda").exists()


# --- class 16: the wrapper finds its sublayers, whatever the names ---

def composes(wrapper, n):
    """The wrapper composes ``n`` lights of the rig and the source's dome, without a composition error."""
    stage = Usd.Stage.Open(wrapper)
    lights = [prim for prim in stage.Traverse() if prim.IsA(UsdLux.DistantLight)]
    dome = stage.GetPrimAtPath("/World/Sky")
    return len(lights) == n and dome.IsValid() and dome.IsA(UsdLux.DomeLight) and len(stage.GetLayerStack()) >= 4


@pytest.mark.parametrize("where", ["stage", "folder", "wrapper", "rig"])
def test_class_16_a_backslash_in_a_name_composes_through_the_wrapper(tmp_path, where):
    folder = tmp_path / ("fo\\lder" if where == "folder" else "plain")
    stage = sky(folder, "back\\slash.usda" if where == "stage" else "stage.usda", absolute_texture=True)
    options = {"n": 4, "sublayer": True}
    if where == "wrapper":
        options["sublayer"] = str(tmp_path / "w\\rap.usda")
    if where == "rig":
        options["output"] = str(folder / "r\\ig.usdc")
    result = convert(stage, **options)
    assert composes(result.wrapper_path, 4)


@pytest.mark.parametrize("name", ["at@sign", "triple@@@at", "br[1]", "close]", "open[", "sp ace", "ünïcødé", "日本",
                                  "hash#x", "quote'\"x", "dollar$x", "colon:x", "pct%20x", "semi;x", "br[x.usda]"])
def test_class_16_other_characters_special_to_asset_paths_compose(tmp_path, name):
    stage = sky(tmp_path, name + ".usda")
    result = convert(stage, n=4, sublayer=True, output=str(tmp_path / (name + ".rig.usda")))
    assert composes(result.wrapper_path, 4)


@pytest.mark.parametrize("name", ["t\tab", "new\nline", "bell\x07"])
def test_class_16_a_control_character_is_refused_before_any_work(tmp_path, name):
    stage = sky(tmp_path, name + ".usda", absolute_texture=True)
    before = contents(tmp_path)
    with pytest.raises(BadInputError, match=r"--sublayer: .* control character") as caught:
        convert(stage, n=4, sublayer=True)
    assert "\n" not in str(caught.value)
    assert contents(tmp_path) == before
