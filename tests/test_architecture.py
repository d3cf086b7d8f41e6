"""
The layout promises: one room per job, imports only downward.

The rooms, bottom to top (a module imports only from rooms below its own,
or from its own room)::

    base           errors, version, diagnostics, progress, paths, markers, cache, lazy
    core           USD-free: projection, sampling, lights, fit, rig data, colour
    texture, usd, writers
    evaluation     the error of a rig (USD-free)
    budget         how many lights, which dome mode (USD-free)
    environment, options
    outputs, conversion   every file a conversion writes; what it did
    orchestration  the conversion in order (convert())
    pipeline       provenance, check, publish, validation, diff, pyblish
    render         the Mitsuba render check
    batching       a library of stages at once (batch, Dask, OpenJD)
    cli            the command line, on top

and ``usd`` knows only the rig's data of the core (``core.rig``,
``core.effects``): never how the lights are found.
"""

import ast
import os
import subprocess
import sys

import pytest

from conftest import REPO

PACKAGE = os.path.join(REPO, "usdlightcut")

RANKS = {
    **dict.fromkeys(("errors", "version", "diagnostics", "progress", "paths", "markers", "cache", "lazy"), 0),
    "core": 1,
    **dict.fromkeys(("texture", "usd", "writers"), 2),
    "evaluation": 3,
    "budget": 4,
    **dict.fromkeys(("environment", "options", "cut_cache"), 5),
    **dict.fromkeys(("outputs", "conversion", "residual_rig"), 6),
    "orchestration": 7,
    "pipeline": 8,
    "render": 9,
    "batching": 9,
    "cli": 10,
    **dict.fromkeys(("__init__", "__main__"), 11),
}

#: What of the core the USD side may know: the rig's data and the scene's vocabulary.
USD_MAY_IMPORT = ("usdlightcut.core.rig", "usdlightcut.core.effects")

#: USD-free rooms: the algorithm and its evaluation.
USD_FREE = ("core", "evaluation", "budget", "texture")


def package_modules():
    for folder, _, names in os.walk(PACKAGE):
        for name in sorted(names):
            if name.endswith(".py"):
                yield os.path.join(folder, name)


def module_name(path):
    relative = os.path.relpath(path, REPO)[:-3].replace(os.sep, ".")
    return relative[: -len(".__init__")] if relative.endswith(".__init__") else relative


def room(path):
    return os.path.relpath(path, PACKAGE).split(os.sep)[0].removesuffix(".py")


def imports(path, *, function_level=None):
    """Imported module names (``from a import b`` gives ``a.b`` and ``a``); module level, function level or both."""
    tree = ast.parse(open(path, encoding="utf-8").read())
    functions = [node for node in ast.walk(tree) if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef))]
    inside = {id(n) for f in functions for n in ast.walk(f) if n is not f}
    for node in ast.walk(tree):
        if function_level is not None and (id(node) in inside) != function_level:
            continue
        if isinstance(node, ast.Import):
            yield from (alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            yield node.module
            yield from (f"{node.module}.{alias.name}" for alias in node.names)


def ours(names):
    return sorted({name for name in names if name.split(".")[0] == "usdlightcut"})


MODULES = {module_name(path): path for path in package_modules()}


def resolved(names):
    """Our imported names that are modules (``from a import b`` where b is a function gives a)."""
    return sorted({name for name in ours(names) if name in MODULES})


@pytest.mark.parametrize("path", sorted(MODULES.values()), ids=lambda p: os.path.relpath(p, PACKAGE))
def test_every_import_goes_down(path):
    mine = room(path)
    assert mine in RANKS, f"{mine} is a room the layout does not name"
    wrong = [name for name in resolved(imports(path))
             if (other := name.split(".")[1]) != mine and RANKS[other] >= RANKS[mine]]
    assert not wrong


@pytest.mark.parametrize("path", sorted(MODULES.values()), ids=lambda p: os.path.relpath(p, PACKAGE))
def test_no_function_level_import_of_our_own(path):
    # A function-level import of our own modules hides a cycle or a layer broken.
    assert not ours(imports(path, function_level=True))


def test_no_import_cycles():
    graph = {name: resolved(imports(path, function_level=False)) for name, path in MODULES.items()}
    # A package imports its own submodules through its __init__; that is no cycle.
    graph = {name: [other for other in targets if other != name and not other.startswith(name + ".")]
             for name, targets in graph.items()}
    done, active = set(), []

    def visit(name):
        if name in active:
            raise AssertionError("import cycle: " + " → ".join(active[active.index(name):] + [name]))
        if name in done:
            return
        active.append(name)
        for other in graph[name]:
            visit(other)
        active.pop()
        done.add(name)

    for name in sorted(graph):
        visit(name)


@pytest.mark.parametrize("path", [p for p in MODULES.values() if room(p) in USD_FREE],
                         ids=lambda p: os.path.relpath(p, PACKAGE))
def test_the_algorithm_does_not_import_usd(path):
    assert not [name for name in imports(path) if name.split(".")[0] == "pxr"]


@pytest.mark.parametrize("path", [p for p in MODULES.values() if room(p) == "usd"],
                         ids=lambda p: os.path.relpath(p, PACKAGE))
def test_the_usd_side_knows_only_the_rigs_data(path):
    core = [name for name in resolved(imports(path)) if name.startswith("usdlightcut.core")]
    assert not [name for name in core if not name.startswith(USD_MAY_IMPORT)]


def test_the_algorithm_runs_without_usd():
    # With pxr unimportable, the package still imports and the cut still runs.
    code = (
        "import sys; sys.modules['pxr'] = None\n"
        "import numpy as np\n"
        "import usdlightcut.evaluation, usdlightcut.core.projection, usdlightcut.budget\n"
        "from usdlightcut import cut_environment\n"
        "result = cut_environment(np.ones((8, 16, 3), np.float32), 4)\n"
        "print(len(result.lights), round(result.energy_captured, 9))\n"
    )
    process = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=REPO)
    assert process.returncode == 0, process.stderr
    assert process.stdout.strip() == "4 1.0"


@pytest.mark.parametrize("path", sorted(MODULES.values()), ids=lambda p: os.path.relpath(p, PACKAGE))
def test_modules_and_functions_are_small(path):
    # A module over 400 lines says why in its docstring; no function is over 80 lines.
    source = open(path, encoding="utf-8").read()
    tree = ast.parse(source)
    lines = source.count("\n")
    if lines > 400:
        assert "over 400 lines" in (ast.get_docstring(tree) or ""), f"{lines} lines and no reason stated"
    long = [(node.name, node.end_lineno - node.lineno + 1) for node in ast.walk(tree)
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)) and node.end_lineno - node.lineno >= 80]
    assert not long
