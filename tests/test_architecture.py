"""The layout promises: the algorithm is free of USD, the USD code free of the algorithm."""

import ast
import os
import subprocess
import sys

import pytest

from conftest import REPO

PACKAGE = os.path.join(REPO, "usdlightcut")
ALGORITHM = ["projection", "sampling", "lights.py", "refit.py", "methods.py", "rig.py", "evaluate.py", "budget.py",
             "profiles.py"]
#: The pipeline and the command line tie both sides together.
ORCHESTRATION = {"convert.py", "cli.py", "pipeline.py", "diff.py", "pyblish_plugins.py", "render_check.py",
                 "__init__.py", "__main__.py"}


def modules(entries):
    for entry in entries:
        path = os.path.join(PACKAGE, entry)
        if os.path.isdir(path):
            for name in sorted(os.listdir(path)):
                if name.endswith(".py"):
                    yield os.path.join(path, name)
        else:
            yield path


def imports(path):
    tree = ast.parse(open(path, encoding="utf-8").read())
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            yield from (alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom) and node.module:
            yield node.module


@pytest.mark.parametrize("path", list(modules(ALGORITHM)), ids=os.path.basename)
def test_algorithm_modules_do_not_import_usd(path):
    assert not [name for name in imports(path) if name.split(".")[0] == "pxr"]


def usd_modules():
    for folder, _, names in os.walk(PACKAGE):
        for name in sorted(names):
            path = os.path.join(folder, name)
            if name.endswith(".py") and name not in ORCHESTRATION:
                if any(i.split(".")[0] == "pxr" for i in imports(path)):
                    yield path


def test_the_usd_side_is_what_we_think():
    found = {os.path.relpath(p, PACKAGE) for p in usd_modules()}
    assert found == {
        "stage.py", "scene.py", "schema.py", os.path.join("writers", "usd_layer.py"), os.path.join("writers", "files.py")
    }


@pytest.mark.parametrize("path", list(usd_modules()), ids=os.path.basename)
def test_usd_modules_do_not_import_the_algorithm(path):
    forbidden = ("usdlightcut.sampling", "usdlightcut.lights", "usdlightcut.projection", "usdlightcut.evaluate",
                 "usdlightcut.refit", "usdlightcut.methods")
    assert not [name for name in imports(path) if name.startswith(forbidden)]


def test_the_algorithm_runs_without_usd():
    # With pxr unimportable, the package still imports and the cut still runs.
    code = (
        "import sys; sys.modules['pxr'] = None\n"
        "import numpy as np\n"
        "import usdlightcut.evaluate, usdlightcut.projection\n"
        "from usdlightcut import cut_environment\n"
        "result = cut_environment(np.ones((8, 16, 3), np.float32), 4)\n"
        "print(len(result.lights), round(result.energy_captured, 9))\n"
    )
    process = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=REPO)
    assert process.returncode == 0, process.stderr
    assert process.stdout.strip() == "4 1.0"
