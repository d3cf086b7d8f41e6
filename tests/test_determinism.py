"""
The same inputs give the same layer bytes on any machine's thread count.

OpenBLAS splits a matrix product by its thread count, so the order of the
sums, hence their last bits, follows the cores; the fit carries such a
difference into the 4th significant digit of a light. A conversion runs
on one BLAS thread (``usdlightcut.convert``), so the layer must not
depend on ``OPENBLAS_NUM_THREADS`` (what a Dask worker, a farm node or a
laptop sets differently).
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys

import numpy as np
import pytest

import usdlightcut.core.cut as cut_module
import usdlightcut.evaluation.reference as reference_module
from conftest import SAMPLES, sun_sky_map
from usdlightcut.core.cut import cut_environment
from usdlightcut.evaluation import DomeReference


@pytest.mark.parametrize("sample", ["sun_sky"])
def test_the_layer_does_not_depend_on_the_blas_thread_count(tmp_path, sample):
    shutil.copytree(os.path.join(SAMPLES, sample), tmp_path / sample)
    stage = tmp_path / sample / "stage.usda"
    layers = []
    for threads in ("1", "3"):
        output = tmp_path / f"rig_{threads}.usda"
        environment = dict(os.environ, OPENBLAS_NUM_THREADS=threads, OMP_NUM_THREADS=threads)
        subprocess.run([sys.executable, "-m", "usdlightcut", str(stage), "-o", str(output), "-n", "64",
                        "--no-cache", "-q"], check=True, env=environment, cwd=tmp_path)
        layers.append(output.read_bytes())
    assert layers[0] == layers[1]


def test_work_beside_the_main_thread_gives_what_it_gives_alone(monkeypatch):
    # The evaluator's effects, and the cut's fit targets, are made in threads beside the main one
    # (usdlightcut.core.background): their numbers must be those of one after the other.
    rgb = sun_sky_map(64, 128)[0]
    options = dict(scale=np.ones(3), rotation=np.eye(3), up=np.array([0.0, 1.0, 0.0]),
                   effects=("diffuse", "glossy", "shadow"), glossy_alpha=(0.25,))

    def measured():
        lights = cut_environment(rgb, 24).lights
        report = DomeReference(rgb, **options).evaluate(lights)
        return lights, json.dumps(report, sort_keys=True, default=float)

    beside = measured()

    class Alone:  # what Background gives, made in the caller's thread
        def __init__(self, function, *arguments, **keywords):
            self.value = function(*arguments, **keywords)

        def result(self):
            return self.value, 0.0

    monkeypatch.setattr(reference_module, "each_beside", lambda function, items: [function(i) for i in items])
    monkeypatch.setattr(cut_module, "Background", Alone)
    alone = measured()
    assert beside[1] == alone[1]
    for a, b in zip(beside[0], alone[0], strict=True):
        assert a.direction.tobytes() == b.direction.tobytes() and a.illuminance.tobytes() == b.illuminance.tobytes()
