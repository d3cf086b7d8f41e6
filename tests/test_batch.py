"""
``usdlightcut batch`` and :func:`usdlightcut.batching.batch`: a library of stages at once.

One module-scoped library of 20 stages (three samples, two of them lit by
one HDRI; 16 stages on four small generated HDRIs, twelve of them copies
under a rotated parent; one whose texture is missing; one whose rig is
already up to date), copied afresh for each test. The reference is the
single run: ``usdlightcut STAGE -n 4`` on each stage of another copy; every
way of running a batch must write the same rig bytes.
"""

from __future__ import annotations

import importlib.util
import json
import os
import shlex
import shutil
import signal
import subprocess
import sys
import time

import numpy as np
import pytest
from pxr import Sdf

import usdlightcut.cli.batch as batch_cli
from conftest import SAMPLES, make_dome_stage, sun_sky_map, write_rgb_exr
from usdlightcut.batching import BatchInterrupted, batch, find_stages
from usdlightcut.batching.records import StageRecord, report_text
from usdlightcut.cli import main
from usdlightcut.orchestration import convert
from usdlightcut.errors import BadInputError

#: The samples with small textures; product_shot is lit by softbox_studio's HDRI.
SAMPLE_STAGES = ("sun_sky", "softbox_studio", "product_shot")
BROKEN = "broken/stage.usda"
FRESH = "gen/shot00/stage.usda"  # its rig is made before any batch: already up to date
#: Fixed N and the plain median cut: the batch is under test, not the fit (a 64×32 map's fit takes ~1 s).
N = ["-n", "4", "--method", "debevec2005"]
FAST = {"n": 4, "method": "debevec2005"}

has_dask = importlib.util.find_spec("distributed") is not None
has_openjd = shutil.which("openjd", path=os.path.dirname(sys.executable) + os.pathsep + os.environ["PATH"])


def _make_library(root) -> None:
    for name in SAMPLE_STAGES:
        shutil.copytree(os.path.join(SAMPLES, name), os.path.join(root, "samples", name),
                        ignore=shutil.ignore_patterns("*.lightcut.*", "preview.png"))
    os.makedirs(os.path.join(root, "gen"))
    for k, sun in enumerate([(0.3, 0.8, 0.5), (-0.6, 0.5, 0.2), (0.1, 0.3, -0.9), (0.7, 0.2, 0.7)]):
        rgb = sun_sky_map(32, 64, sun=sun, radius_deg=6.0, sun_radiance=50.0 * (k + 1), supersample=2)[0]
        write_rgb_exr(os.path.join(root, "gen", f"sky{k}.exr"), rgb)
    for shot in range(16):
        folder = os.path.join(root, "gen", f"shot{shot:02d}")
        os.makedirs(folder)
        # Shots 0-3: one per HDRI; the rest copies under a rotated parent (shots 4 and 8 share sky0 and a rotation).
        rotate = None if shot < 4 else (0.0, 30.0 * (shot // 4), 0.0)
        make_dome_stage(folder, f"../sky{shot % 4}.exr", dome_path="/World/Env/Sky", parent_rotate=rotate)
    os.makedirs(os.path.join(root, "broken"))
    make_dome_stage(os.path.join(root, "broken"), "./missing.exr")
    convert(os.path.join(root, FRESH), **FAST)


@pytest.fixture(scope="module")
def library(tmp_path_factory):
    """The library's template (never converted in place), and the single runs' rigs: relative path -> bytes."""
    template = str(tmp_path_factory.mktemp("library"))
    _make_library(template)
    singles = str(tmp_path_factory.mktemp("singles"))
    shutil.copytree(template, singles, dirs_exist_ok=True)
    rigs = {}
    for stage in find_stages([singles]):
        relative = os.path.relpath(stage, singles)
        try:
            conversion = convert(stage, **FAST)
        except BadInputError:
            assert relative == os.path.normpath(BROKEN)
            continue
        rigs[os.path.relpath(conversion.output_path, singles)] = open(conversion.output_path, "rb").read()
    assert len(find_stages([template])) == 20 and len(rigs) == 19
    return template, rigs


@pytest.fixture
def copy(library, tmp_path):
    folder = str(tmp_path / "library")
    shutil.copytree(library[0], folder)
    return folder


def rigs_in(folder) -> dict:
    found = {}
    for root, _, names in os.walk(folder):
        for name in names:
            if name.endswith(".lightcut.usda"):
                path = os.path.join(root, name)
                found[os.path.relpath(path, folder)] = open(path, "rb").read()
    return found


def temporaries_in(folder) -> list:
    return [name for _, _, names in os.walk(folder) for name in names if ".usdlightcut-" in name]


def test_local_workers_write_the_single_runs_bytes_and_report_every_stage(cli, copy, library, tmp_path):
    report = tmp_path / "report.json"
    run = cli("batch", copy, *N, "-j", "2", "--report", report)
    assert run.returncode == 2, run.stderr  # the broken stage is bad input; the others are done
    assert run.stderr == ""  # no progress line: stderr is not a terminal
    assert rigs_in(copy) == library[1]
    stages = {os.path.relpath(row["stage"], copy): row for row in json.loads(report.read_text())["stages"]}
    assert len(stages) == 20
    broken = stages.pop(os.path.normpath(BROKEN))
    assert broken["status"] == "bad input" and "missing.exr" in broken["message"]
    assert stages.pop(os.path.normpath(FRESH))["status"] == "up to date"
    assert {row["status"] for row in stages.values()} == {"converted"}
    assert {row["n"] for row in stages.values()} == {4}
    # The median cut keeps every texel's energy: Σ light luminance / ∫ Y dω = 1 to float64 summation rounding.
    assert max(abs(row["energyCaptured"] - 1.0) for row in stages.values()) < 1e-12
    assert "20 stage(s): 18 converted, 1 up to date, 1 bad input" in run.stdout
    assert temporaries_in(copy) == []

    again = cli("batch", copy, *N, "-j", "2", "--json")
    records = json.loads(again.stdout)
    assert again.returncode == 2 and records["counts"] == {"up to date": 19, "bad input": 1}
    assert rigs_in(copy) == library[1]


def test_the_python_api_in_process_and_the_csv_report(cli, copy, library, tmp_path):
    records = batch([copy], jobs=1, glob="gen/*", **FAST)
    assert [os.path.relpath(r.stage, copy) for r in records] == [f"gen/shot{k:02d}/stage.usda" for k in range(16)]
    assert sum(r.status == "converted" for r in records) == 15
    expected = {path: data for path, data in library[1].items() if path.startswith("gen")}
    assert rigs_in(copy) == expected
    run = cli("batch", copy, *N, "-j", "1", "--check-only", "--report", tmp_path / "r.csv", "-q")
    assert run.returncode == 2 and run.stdout == ""  # the broken stage: bad input outranks stale
    lines = (tmp_path / "r.csv").read_text().splitlines()
    assert lines[0] == "stage,rig,dome,n,domeMode,energyCaptured,seconds,status,message"
    assert sum(",stale," in line for line in lines) == 3  # the three samples


@pytest.mark.skipif(not has_dask, reason='needs Dask distributed: pip install "usdlightcut[dask]"')
def test_a_dask_local_cluster_writes_the_same_bytes(copy, library):
    records = batch([copy], jobs=1, scheduler="local", **FAST)  # one worker process: the bytes, not the speed
    assert sorted(r.status for r in records).count("converted") == 18
    assert rigs_in(copy) == library[1]


@pytest.mark.skipif(not has_openjd, reason='needs openjd-cli: pip install "usdlightcut[farm]"')
def test_the_openjd_bundle_is_valid_and_openjd_run_writes_the_same_bytes(cli, copy, library, tmp_path):
    good = tmp_path / "good.txt"
    good.write_text("\n".join(s for s in find_stages([copy]) if not s.endswith(os.path.normpath(BROKEN))))
    bundle = tmp_path / "bundle"
    run = cli("batch", f"@{good}", *N, "--chunk-size", "10", "--openjd-bundle", bundle)
    assert run.returncode == 0, run.stderr
    assert sorted(os.listdir(bundle / "chunks")) == ["0.txt", "1.txt"]
    fresh_rig = os.path.normpath(FRESH.replace(".usda", ".lightcut.usda"))
    assert rigs_in(copy) == {fresh_rig: library[1][fresh_rig]}  # nothing converted
    environment = dict(os.environ, PATH=os.path.dirname(sys.executable) + os.pathsep + os.environ["PATH"])
    openjd = shutil.which("openjd", path=environment["PATH"])
    checked = subprocess.run([openjd, "check", str(bundle / "template.yaml")], capture_output=True, text=True,
                             env=environment)
    assert checked.returncode == 0, checked.stdout + checked.stderr
    ran = subprocess.run([openjd, "run", str(bundle / "template.yaml"), "--step", "Convert"], capture_output=True,
                         text=True, env=environment, timeout=300)
    assert ran.returncode == 0, ran.stdout[-3000:] + ran.stderr[-3000:]
    assert rigs_in(copy) == library[1]


def test_the_commands_file_runs_one_stage_per_line(cli, copy, library, tmp_path):
    commands = tmp_path / "commands.sh"
    assert cli("batch", copy, *N, "--commands", commands).returncode == 0
    lines = commands.read_text().splitlines()
    assert len(lines) == 20 and all(line.startswith("usdlightcut batch /") for line in lines)
    words = shlex.split(next(line for line in lines if "shot01" in line))
    assert words[3:] == ["-j", "1", *N]
    assert main(words[1:]) == 0
    produced = rigs_in(copy)
    assert len(produced) == 2 and all(library[1][path] == data for path, data in produced.items())


def test_one_internal_error_stops_nothing_and_exits_1(copy, monkeypatch, cli):
    real = batch_cli.batch.__globals__["convert_stage"].__globals__["publish"]

    def failing(stage, **options):
        if "shot07" in stage:
            raise RuntimeError("a bug")
        return real(stage, **options)

    monkeypatch.setattr("usdlightcut.batching.tasks.publish", failing)
    run = cli("batch", os.path.join(copy, "gen"), *N, "-j", "1")
    assert run.returncode == 1
    assert "RuntimeError: a bug" in run.stdout
    assert "16 stage(s): 14 converted, 1 up to date, 1 internal error" in run.stdout


def test_ctrl_c_leaves_a_partial_report_and_no_half_written_file(copy, cli, tmp_path, monkeypatch):
    def stop_after_two(record, seen=[]):
        seen.append(record)
        if len(seen) == 2:
            raise KeyboardInterrupt

    with pytest.raises(BatchInterrupted) as stopped:
        batch([os.path.join(copy, "gen")], jobs=1, on_record=stop_after_two, **FAST)
    statuses = [record.status for record in stopped.value.records]
    assert len(statuses) == 16 and statuses.count("interrupted") == 14
    assert temporaries_in(copy) == []

    def interrupted(paths, **keywords):
        raise BatchInterrupted([StageRecord("a.usda", status="converted", n=4), StageRecord("b.usda")])

    monkeypatch.setattr(batch_cli, "batch", interrupted)
    run = cli("batch", copy, "--report", tmp_path / "partial.json")
    assert run.returncode == 130
    assert len(json.loads((tmp_path / "partial.json").read_text())["stages"]) == 2


@pytest.mark.parametrize("arguments, message", [
    ([], "no stage to run on"),
    (["@{empty}"], "no stage to run on"),
    (["{library}/nowhere"], "does not exist"),
    (["{library}", "-j", "0"], "must be at least 1, got 0"),
    (["{library}", "--report", "{library}/no/such/folder/r.csv"], "does not exist"),
    (["{library}", "--report", "{library}"], "the report is a .csv or .json file"),
    (["{library}", "-o", "rig.usda"], "unrecognized arguments"),
    pytest.param(["{library}", "--scheduler", "tcp://127.0.0.1:9", "--scheduler-timeout", "1"],
                 "cannot reach the Dask scheduler", marks=pytest.mark.skipif(not has_dask, reason="needs Dask")),
])
def test_bad_runs_exit_2_with_one_line_and_convert_nothing(cli, copy, tmp_path, arguments, message):
    empty = tmp_path / "empty.txt"
    empty.write_text("# nothing yet\n")
    before = rigs_in(copy)
    run = cli("batch", *(a.format(library=copy, empty=empty) for a in arguments))
    assert run.returncode == 2
    assert run.stderr.count("\n") == 1 and message in run.stderr and run.stdout == ""
    assert rigs_in(copy) == before


def test_options_naming_one_file_are_refused_by_the_api(copy):
    with pytest.raises(BadInputError, match="names one file"):
        batch([copy], jobs=1, maxscript="rig.ms")
    with pytest.raises(BadInputError, match="-n must be"):
        batch([copy], jobs=1, n=0)
    assert np.all([name.endswith("stage.lightcut.usda") for name in rigs_in(copy)])


def test_two_stages_of_one_rig_path_the_second_is_bad_input(tmp_path):
    texture = write_rgb_exr(tmp_path / "sky.exr", np.ones((8, 16, 3), np.float32))
    stage = make_dome_stage(tmp_path, texture, name="a.usda")
    Sdf.Layer.FindOrOpen(stage).Export(str(tmp_path / "a.usdc"))
    records = batch([tmp_path], jobs=1, **FAST)
    assert [(os.path.basename(r.stage), r.status) for r in records] == [("a.usda", "converted"), ("a.usdc", "bad input")]
    assert "is also the rig of" in records[1].message


def test_ctrl_c_at_a_terminal_stops_the_workers_and_writes_the_partial_report(copy, tmp_path):
    # The fit (~1 s a stage here) keeps the run going long enough to be stopped in the middle.
    report = tmp_path / "partial.json"
    command = [sys.executable, "-m", "usdlightcut", "batch", copy, "-n", "4", "-j", "2", "--report", str(report)]
    # As a shell at a terminal starts it: its own process group, Ctrl-C not ignored, sent to the whole group.
    process = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                               start_new_session=True, preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    deadline = time.monotonic() + 120
    while len(rigs_in(copy)) < 3 and time.monotonic() < deadline and process.poll() is None:
        time.sleep(0.05)
    os.killpg(process.pid, signal.SIGINT)
    stopped = time.monotonic()
    out, err = process.communicate(timeout=60)
    assert process.returncode == 130 and "Traceback" not in err, err
    assert time.monotonic() - stopped < 10  # the running fits stop; the queued stages never start
    statuses = [row["status"] for row in json.loads(report.read_text())["stages"]]
    assert len(statuses) == 20 and "interrupted" in statuses and "converted" in statuses
    assert temporaries_in(copy) == []
    for path in rigs_in(copy):  # every rig there is whole
        assert "usdlightcut" in Sdf.Layer.OpenAsAnonymous(os.path.join(copy, path)).customLayerData


def test_the_csv_report_has_one_column_per_effect_measured():
    records = [StageRecord("a.usda", status="converted", n=12, errors={"diffuse": 0.004, "shadow": 0.018}),
               StageRecord("b.usda", status="converted", n=64, errors={"diffuse": 0.001})]
    lines = report_text(records, "csv").splitlines()
    assert lines[0].split(",")[5:7] == ["error:diffuse", "error:shadow"]
    assert lines[1].split(",")[5:7] == ["0.004", "0.018"] and lines[2].split(",")[5:7] == ["0.001", ""]
