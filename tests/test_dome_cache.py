"""
The dome cache end to end: a warm run reads the truth and the choice back and writes the same bytes; two
processes sharing a cold cache both succeed and agree; a damaged entry is found out and computed again.
(The store itself: tests/test_cache.py.)
"""

from __future__ import annotations

import glob
import os
import shutil
import subprocess
import sys
from dataclasses import dataclass

import numpy as np
import pytest
from pxr import Gf, Usd, UsdGeom

from conftest import make_dome_stage, sun_sky_map, write_rgb_exr
from usdlightcut import convert
from usdlightcut.cut_cache import FROM_CACHE


def shaded_stage(folder) -> str:
    """A sun-and-sky dome over a unit sphere resting on a ground: the budget simulates diffuse and shadow."""
    write_rgb_exr(os.path.join(folder, "sky.exr"), sun_sky_map(128, 256)[0])
    path = make_dome_stage(folder, "./sky.exr")
    stage = Usd.Stage.Open(path)
    UsdGeom.SetStageUpAxis(stage, UsdGeom.Tokens.y)
    UsdGeom.Sphere.Define(stage, "/World/Ball").AddTranslateOp().Set(Gf.Vec3d(0, 1, 0))
    ground = UsdGeom.Mesh.Define(stage, "/World/Ground")
    ground.CreatePointsAttr([(-5, 0, 5), (5, 0, 5), (5, 0, -5), (-5, 0, -5)])
    ground.CreateFaceVertexCountsAttr([4])
    ground.CreateFaceVertexIndicesAttr([0, 1, 2, 3])
    stage.Save()
    return path


def entries(folder, kind: str) -> list[str]:
    return sorted(glob.glob(os.path.join(str(folder), f"{kind}.*.arrays")))


@pytest.fixture
def cold(tmp_path, monkeypatch):
    """An empty cache of this test's own."""
    folder = tmp_path / "cache"
    monkeypatch.setenv("USDLIGHTCUT_CACHE", str(folder))
    return folder


@dataclass
class ColdRun:
    """The shaded stage converted once into an empty cache and once with ``cache=False``, for the whole module."""

    stage: str
    result: object  #: the cold run's Conversion
    cache: str  #: the cache folder as the cold run left it (tests read copies)
    rig: bytes  #: the cold run's layer
    uncached: object  #: the Conversion of the run with cache=False
    uncached_rig: bytes  #: its layer
    uncached_cache: str  #: the cache folder the run with cache=False was pointed at


@pytest.fixture(scope="module")
def cold_run(tmp_path_factory):
    folder = tmp_path_factory.mktemp("dome_cache")
    stage = shaded_stage(folder)
    with pytest.MonkeyPatch.context() as patch:
        patch.setenv("USDLIGHTCUT_CACHE", str(folder / "filled"))
        result = convert(stage, output=str(folder / "cold.usda"))
        patch.setenv("USDLIGHTCUT_CACHE", str(folder / "untouched"))
        uncached = convert(stage, output=str(folder / "none.usda"), cache=False)
    return ColdRun(stage, result, str(folder / "filled"), (folder / "cold.usda").read_bytes(), uncached,
                   (folder / "none.usda").read_bytes(), str(folder / "untouched"))


@pytest.fixture
def stage(tmp_path, cold_run) -> str:
    """The cold run's stage and texture copied into this test's folder: its layers are written beside it there,
    so a rig names the same stage and texture as the cold run's (it records them relative to itself)."""
    for name in ("stage.usda", "sky.exr"):
        shutil.copyfile(os.path.join(os.path.dirname(cold_run.stage), name), tmp_path / name)
    return str(tmp_path / "stage.usda")


@pytest.fixture
def warm(tmp_path, monkeypatch, cold_run):
    """A copy of the cache the cold run filled, this test's own."""
    folder = tmp_path / "cache"
    shutil.copytree(cold_run.cache, folder)
    monkeypatch.setenv("USDLIGHTCUT_CACHE", str(folder))
    return folder


def test_a_warm_run_reads_the_choice_back_and_writes_the_same_bytes(tmp_path, stage, cold_run, warm):
    first = cold_run.result
    assert first.budget["cache"] == "none" and {"diffuse", "shadow"} <= set(first.plan.effects)
    filled = cold_run.cache
    assert len(entries(filled, "truth")) == len(entries(filled, "choice")) == 1
    # One cut per N the search tried, each kept; no energy table (a warm run needs none).
    assert len(entries(filled, "cut")) == len({step["n"] for step in first.budget["steps"]}) >= 2
    assert not entries(filled, "energy-table")
    second = convert(stage, output=str(tmp_path / "warm.usda"))
    assert second.budget["cache"] == "choice" and "dome truth" not in second.timings
    # The chosen cut read back: no table made, nothing cut or fitted.
    assert not {"energy table", "cut", "region statistics", "irradiance fit"} & set(second.timings)
    assert cold_run.uncached.budget["cache"] == "none"
    assert cold_run.rig == (tmp_path / "warm.usda").read_bytes() == cold_run.uncached_rig
    assert second.budget["n"] == first.budget["n"] and second.budget["errors"] == first.budget["errors"]


def test_a_fixed_n_is_read_back_from_the_cut_it_kept(tmp_path, stage, cold):
    first = convert(stage, n=8, output=str(tmp_path / "first.usda"))
    assert {"energy table", "cut", "irradiance fit"} <= set(first.timings) and len(entries(cold, "cut")) == 1
    second = convert(stage, n=8, output=str(tmp_path / "second.usda"))
    assert FROM_CACHE in second.timings and not {"energy table", "cut", "irradiance fit"} & set(second.timings)
    assert (tmp_path / "first.usda").read_bytes() == (tmp_path / "second.usda").read_bytes()
    # Another N is a miss: cut (its table made again), and kept beside the first.
    third = convert(stage, n=12, output=str(tmp_path / "third.usda"))
    assert "energy table" in third.timings and len(entries(cold, "cut")) == 2


def test_another_ceiling_on_n_reuses_the_truth_not_the_choice(tmp_path, stage, cold_run, warm):
    other = convert(stage, output=str(tmp_path / "b.usda"), max_n=24)
    # The truth's key is the dome and its accuracy (a tenth of the tolerance, the same here); the choice's has max_n.
    assert other.budget["cache"] == "truth" and other.n <= 24 and len(entries(warm, "choice")) == 2


@pytest.mark.parametrize("damage", ["truncated", "flipped"])
def test_a_damaged_entry_is_computed_again_never_trusted(tmp_path, stage, cold_run, warm, damage):
    for kind in ("choice", "truth", "cut"):
        for path in entries(warm, kind):
            data = bytearray(open(path, "rb").read())
            if damage == "truncated":
                data = data[: len(data) // 2]
            else:
                data[len(data) // 2] ^= 0x40
            open(path, "wb").write(bytes(data))
    again = convert(stage, output=str(tmp_path / "again.usda"))
    assert again.budget["cache"] == "none" and "dome truth" in again.timings
    assert (tmp_path / "again.usda").read_bytes() == cold_run.rig
    # ... and the entries are whole again: the next run reads the choice.
    assert convert(stage, output=str(tmp_path / "third.usda")).budget["cache"] == "choice"


def test_two_processes_converting_the_same_dome_at_once_agree(tmp_path, stage, cold_run, cold):
    command = [sys.executable, "-m", "usdlightcut", stage, "-q", "-o"]
    processes = [subprocess.Popen(command + [str(tmp_path / f"rig{i}.usda")], stderr=subprocess.PIPE, text=True)
                 for i in range(2)]
    for process in processes:
        _, stderr = process.communicate(timeout=600)
        assert process.returncode == 0, stderr
    rigs = [(tmp_path / f"rig{i}.usda").read_bytes() for i in range(2)]
    assert rigs[0] == rigs[1] == cold_run.uncached_rig and cold_run.result.n > 1
    assert len(entries(cold, "truth")) == 1 and len(entries(cold, "choice")) == 1


def test_no_cache_leaves_nothing_behind(cold_run):
    assert not os.path.exists(cold_run.uncached_cache) or not os.listdir(cold_run.uncached_cache)


def test_the_cached_truth_is_the_computed_truth():
    # What DomeReference.saved gives back measures every rig exactly as the truth it was saved from.
    from usdlightcut.core.rig import DistantLight, Region
    from usdlightcut.evaluation import DomeReference

    rgb = sun_sky_map(64, 128)[0]
    # The glossy truth sums every block for every lobe: a tenth of its blocks is saved and restored the same
    # way at a sixth of the time; the diffuse and shadow truths keep their refined cells.
    options = dict(scale=np.ones(3), rotation=np.eye(3), effects=("diffuse", "glossy", "shadow"), accuracy=2e-3,
                   blocks={"glossy": 0.1})
    computed = DomeReference(rgb, **options)
    restored = DomeReference(rgb, saved=computed.saved(), **options)
    light = DistantLight(np.array([0.3, 0.8, 0.52]) / np.linalg.norm([0.3, 0.8, 0.52]), np.full(3, 5.0), 1.0,
                         Region(0, 1, 0, 1), 1.0)
    assert restored.evaluate([light]) == computed.evaluate([light])
    with pytest.raises(ValueError, match="do not hold"):
        DomeReference(rgb, saved={"energy": np.ones(1)}, **options)
