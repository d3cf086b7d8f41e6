"""
The dome cache end to end: a warm run reads the truth and the choice back and writes the same bytes; two
processes sharing a cold cache both succeed and agree; a damaged entry is found out and computed again.
(The store itself: tests/test_cache.py.)
"""

from __future__ import annotations

import glob
import os
import subprocess
import sys

import numpy as np
import pytest
from pxr import Gf, Usd, UsdGeom

from conftest import make_dome_stage, sun_sky_map, write_rgb_exr
from usdlightcut import convert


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


def test_a_warm_run_reads_the_choice_back_and_writes_the_same_bytes(tmp_path, cold):
    stage = shaded_stage(tmp_path)
    first = convert(stage, output=str(tmp_path / "cold.usda"))
    assert first.budget["cache"] == "none" and {"diffuse", "shadow"} <= set(first.plan.effects)
    assert len(entries(cold, "truth")) == len(entries(cold, "choice")) == len(entries(cold, "energy-table")) == 1
    second = convert(stage, output=str(tmp_path / "warm.usda"))
    assert second.budget["cache"] == "choice" and "dome truth" not in second.timings
    uncached = convert(stage, output=str(tmp_path / "none.usda"), cache=False)
    assert uncached.budget["cache"] == "none"
    layers = [(tmp_path / name).read_bytes() for name in ("cold.usda", "warm.usda", "none.usda")]
    assert layers[0] == layers[1] == layers[2]
    assert second.budget["n"] == first.budget["n"] and second.budget["errors"] == first.budget["errors"]


def test_another_tolerance_reuses_the_truth_not_the_choice(tmp_path, cold):
    stage = shaded_stage(tmp_path)
    convert(stage, output=str(tmp_path / "a.usda"), tolerance=0.05)
    other = convert(stage, output=str(tmp_path / "b.usda"), tolerance=0.05, max_n=24)
    # The truth's accuracy is a tenth of the tolerance, the same here; the choice depends on max_n.
    assert other.budget["cache"] == "truth" and len(entries(cold, "choice")) == 2


@pytest.mark.parametrize("damage", ["truncated", "flipped"])
def test_a_damaged_entry_is_computed_again_never_trusted(tmp_path, cold, damage):
    stage = shaded_stage(tmp_path)
    convert(stage, output=str(tmp_path / "cold.usda"))
    for kind in ("choice", "truth", "energy-table"):
        (path,) = entries(cold, kind)
        data = bytearray(open(path, "rb").read())
        if damage == "truncated":
            data = data[: len(data) // 2]
        else:
            data[len(data) // 2] ^= 0x40
        open(path, "wb").write(bytes(data))
    again = convert(stage, output=str(tmp_path / "again.usda"))
    assert again.budget["cache"] == "none" and "dome truth" in again.timings
    assert (tmp_path / "again.usda").read_bytes() == (tmp_path / "cold.usda").read_bytes()
    # ... and the entries are whole again: the next run reads the choice.
    assert convert(stage, output=str(tmp_path / "third.usda")).budget["cache"] == "choice"


def test_two_processes_converting_the_same_dome_at_once_agree(tmp_path, cold):
    stage = shaded_stage(tmp_path)
    command = [sys.executable, "-m", "usdlightcut", stage, "-q", "-o"]
    processes = [subprocess.Popen(command + [str(tmp_path / f"rig{i}.usda")], stderr=subprocess.PIPE, text=True)
                 for i in range(2)]
    for process in processes:
        _, stderr = process.communicate(timeout=600)
        assert process.returncode == 0, stderr
    rigs = [(tmp_path / f"rig{i}.usda").read_bytes() for i in range(2)]
    reference = convert(stage, output=str(tmp_path / "alone.usda"), cache=False)
    assert rigs[0] == rigs[1] == (tmp_path / "alone.usda").read_bytes() and reference.n > 1
    assert len(entries(cold, "truth")) == 1 and len(entries(cold, "choice")) == 1


def test_no_cache_leaves_nothing_behind(tmp_path, cold):
    convert(shaded_stage(tmp_path), output=str(tmp_path / "rig.usda"), cache=False)
    assert not os.path.exists(cold) or not os.listdir(cold)


def test_the_cached_truth_is_the_computed_truth():
    # What DomeReference.saved gives back measures every rig exactly as the truth it was saved from.
    from usdlightcut.core.rig import DistantLight, Region
    from usdlightcut.evaluation import DomeReference

    rgb = sun_sky_map(64, 128)[0]
    options = dict(scale=np.ones(3), rotation=np.eye(3), effects=("diffuse", "glossy", "shadow"), accuracy=2e-3)
    computed = DomeReference(rgb, **options)
    restored = DomeReference(rgb, saved=computed.saved(), **options)
    light = DistantLight(np.array([0.3, 0.8, 0.52]) / np.linalg.norm([0.3, 0.8, 0.52]), np.full(3, 5.0), 1.0,
                         Region(0, 1, 0, 1), 1.0)
    assert restored.evaluate([light]) == computed.evaluate([light])
    with pytest.raises(ValueError, match="do not hold"):
        DomeReference(rgb, saved={"energy": np.ones(1)}, **options)
