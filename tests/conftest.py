"""Shared helpers: analytic environments, EXR files and small stages."""

from __future__ import annotations

import math
import os
import sys

import numpy as np
import OpenEXR
import pytest
from pxr import Gf, Sdf, Usd, UsdGeom, UsdLux

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SAMPLES = os.path.join(REPO, "samples")
SAMPLE_NAMES = ["courtyard", "studio", "sunset", "sun_sky", "softbox_studio", "turntable", "product_shot", "interior"]



@pytest.fixture(autouse=True, scope="session")
def private_dome_cache(tmp_path_factory):
    """
    The suite never reads or writes the user's dome cache; the processes it starts inherit this one. Under
    pytest-xdist the workers share it, as the tests of a serial run do (the cache is safe under concurrent
    processes: tests/test_cache.py), in the run's folder above each worker's own.
    """
    if os.environ.get("PYTEST_XDIST_WORKER"):
        folder = tmp_path_factory.getbasetemp().parent / "usdlightcut-cache"
        folder.mkdir(exist_ok=True)
    else:
        folder = tmp_path_factory.mktemp("usdlightcut-cache")
    previous = os.environ.get("USDLIGHTCUT_CACHE")
    os.environ["USDLIGHTCUT_CACHE"] = str(folder)
    yield folder
    if previous is None:
        os.environ.pop("USDLIGHTCUT_CACHE", None)
    else:
        os.environ["USDLIGHTCUT_CACHE"] = previous

# --- Reference formulas, written from the conventions (not from the package) ---

def reference_direction(i: int, j: int, height: int, width: int) -> np.ndarray:
    """OpenEXR latlong direction of texel (column i, row j)."""
    u, v = (i + 0.5) / width, (j + 0.5) / height
    return np.array([
        math.sin(2 * math.pi * u) * math.sin(math.pi * v),
        math.cos(math.pi * v),
        -math.cos(2 * math.pi * u) * math.sin(math.pi * v),
    ])


def reference_solid_angles(height: int, width: int) -> np.ndarray:
    """Δω(row j) = (2π/W)(cos(πj/H) − cos(π(j+1)/H))."""
    j = np.arange(height)
    return (2 * math.pi / width) * (np.cos(math.pi * j / height) - np.cos(math.pi * (j + 1) / height))


def reference_integral(rgb: np.ndarray, scale=(1.0, 1.0, 1.0)) -> np.ndarray:
    """∫ L dω of a latlong map, RGB, by direct summation in float64."""
    height, width = rgb.shape[:2]
    dw = reference_solid_angles(height, width)
    return (rgb.astype(np.float64) * dw[:, None, None]).sum(axis=(0, 1)) * np.asarray(scale)


def emitted(lights) -> np.ndarray:
    """
    RGB ∫ L dω of ``normalize = true`` cone lights as a renderer reads them:
    radiance E⊥/(π sin²θ) over the cone's 2π(1 − cos θ), i.e. E⊥·2/(1 + cos θ)
    (θ = angle/2, at most the hemisphere); a point light (θ = 0) emits E⊥.
    """
    return np.sum([np.asarray(light.illuminance, np.float64) * 2.0
                   / (1.0 + math.cos(math.radians(min(float(light.angle), 180.0)) / 2.0)) for light in lights]
                  + [np.zeros(3)], axis=0)


def random_rotation(seed: int) -> np.ndarray:
    q, r = np.linalg.qr(np.random.default_rng(seed).normal(size=(3, 3)))
    q = q * np.sign(np.diag(r))
    if np.linalg.det(q) < 0:
        q[:, 0] = -q[:, 0]
    return q


def sun_sky_map(height=128, width=256, sun=(0.3, 0.8, 0.52), radius_deg=3.0,
                sky=1.0, ground=0.25, sun_radiance=500.0, supersample=6):
    """
    Upper hemisphere of radiance ``sky``, lower of ``ground``, plus a sun disc,
    anti-aliased by supersampling. Returns (rgb, sun direction, sun ∫L dω).
    """
    s = supersample
    off = (np.arange(s) + 0.5) / s
    v = ((np.arange(height)[:, None] + off).reshape(-1)) / height
    u = ((np.arange(width)[:, None] + off).reshape(-1)) / width
    th, ph = np.pi * v[:, None], 2 * np.pi * u[None, :]
    d = np.stack(np.broadcast_arrays(np.sin(ph) * np.sin(th), np.cos(th), -np.cos(ph) * np.sin(th)), -1)
    sun = np.asarray(sun, float) / np.linalg.norm(sun)
    inside = (d @ sun) >= math.cos(math.radians(radius_deg))
    base = np.where(d[..., 1] >= 0, sky, ground)
    value = base + inside * (sun_radiance - sky)
    value = value.reshape(height, s, width, s).mean(axis=(1, 3))
    rgb = np.repeat(value[..., None], 3, axis=-1).astype(np.float32)
    sun_energy = sun_radiance * 2 * math.pi * (1 - math.cos(math.radians(radius_deg)))
    return rgb, sun, sun_energy


# --- Files ---

def write_exr(path, channels: dict, *, tiled=False, header_extra=None):
    header = {"compression": OpenEXR.ZIP_COMPRESSION,
              "type": OpenEXR.tiledimage if tiled else OpenEXR.scanlineimage}
    if tiled:
        tiles = OpenEXR.TileDescription()
        tiles.xSize, tiles.ySize = 16, 16
        header["tiles"] = tiles
    header.update(header_extra or {})
    OpenEXR.File(header, {k: np.ascontiguousarray(v) for k, v in channels.items()}).write(str(path))
    return str(path)


def write_rgb_exr(path, rgb, **kwargs):
    return write_exr(path, {"RGB": np.asarray(rgb, np.float32)}, **kwargs)


def make_dome_stage(folder, texture=None, *, name="stage.usda", dome_path="/World/Sky",
                    dome_type="DomeLight", rotate=None, intensity=None, exposure=None,
                    color=None, parent_rotate=None, extra_domes=()):
    """A stage with one dome (and optional others); returns its path."""
    path = os.path.join(str(folder), name)
    stage = Usd.Stage.CreateNew(path)
    UsdGeom.Xform.Define(stage, "/World")
    parent = Sdf.Path(dome_path).GetParentPath()
    if parent != Sdf.Path("/World") and parent != Sdf.Path.absoluteRootPath:
        UsdGeom.Xform.Define(stage, parent)
    if parent_rotate is not None:
        UsdGeom.Xformable(stage.GetPrimAtPath(parent)).AddRotateXYZOp().Set(Gf.Vec3f(*parent_rotate))
    cls = UsdLux.DomeLight_1 if dome_type == "DomeLight_1" else UsdLux.DomeLight
    dome = cls.Define(stage, dome_path)
    if texture is not None:
        dome.CreateTextureFileAttr(Sdf.AssetPath(texture))
    if rotate is not None:
        UsdGeom.Xformable(dome).AddRotateXYZOp().Set(Gf.Vec3f(*rotate))
    if intensity is not None:
        dome.CreateIntensityAttr(intensity)
    if exposure is not None:
        dome.CreateExposureAttr(exposure)
    if color is not None:
        dome.CreateColorAttr(Gf.Vec3f(*color))
    for other in extra_domes:
        UsdLux.DomeLight.Define(stage, other)
    stage.GetRootLayer().Save()
    return path


# --- The command line, in this process ---

@pytest.fixture
def cli(capfd):
    """
    ``cli(*args, cwd=None)``: ``usdlightcut ARGS`` run by :func:`usdlightcut.cli.main`
    in this process, as a :class:`subprocess.CompletedProcess` (``returncode``,
    ``stdout``, ``stderr``), so that a test written against a subprocess reads
    the same. As in the process the command is, ``sys.stdout`` and
    ``sys.stderr`` write to file descriptors 1 and 2 meanwhile (not to pytest's
    objects), and ``capfd`` captures those descriptors: what USD's C++ or a
    binding prints is where it would be in a subprocess. A usage error or
    ``--help`` (argparse's ``SystemExit``) is its exit code.

    What only a process shows (the installed console script, a crash of
    usd-core, a hang, signals, closed streams, a fresh interpreter) stays in
    the tests that run a subprocess.
    """
    import subprocess

    from usdlightcut.cli import main

    def run(*args, cwd=None):
        argv = [str(arg) for arg in args]
        capfd.readouterr()  # what the test printed before is not the command's
        before = os.getcwd(), sys.stdout, sys.stderr
        sys.stdout = open(1, "w", encoding="utf-8", closefd=False)
        sys.stderr = open(2, "w", encoding="utf-8", errors="backslashreplace", closefd=False)
        try:
            if cwd is not None:
                os.chdir(cwd)
            try:
                code = main(argv)
            except SystemExit as exit_:
                code = exit_.code
            if code is None:
                code = 0
            elif not isinstance(code, int):  # sys.exit("message"): the message on stderr, exit 1
                print(code, file=sys.stderr)
                code = 1
        finally:
            ours = sys.stdout, sys.stderr
            os.chdir(before[0])
            sys.stdout, sys.stderr = before[1], before[2]
            for stream in ours:
                stream.close()  # flushed; the descriptors stay open (closefd=False)
        captured = capfd.readouterr()
        return subprocess.CompletedProcess(["usdlightcut", *argv], code, captured.out, captured.err)

    return run


# --- The outside referee on the committed rigs ---

#: The shared referee, beside this checkout; the tests that run it are skipped without it.
REFEREE = os.path.join(REPO, "..", "shared", "tools", "check_rig.py")


def _referee_report(name: str, environment: dict | None = None) -> dict:
    """
    The referee's JSON report on ``samples/NAME``'s committed rig, in a process of its own (in the
    repository, with ``environment``: not whatever folder or variables a test running meanwhile has set).
    """
    import json
    import subprocess

    folder = os.path.join(SAMPLES, name)
    process = subprocess.run([sys.executable, REFEREE, os.path.join(folder, "stage.usda"),
                              os.path.join(folder, "stage.lightcut.usda"), "--json"], capture_output=True, text=True,
                             cwd=REPO, env=environment)
    assert process.returncode == 0, process.stderr
    return json.loads(process.stdout.splitlines()[0])


#: The referee's reports under way or done, by sample (see pytest_runtest_setup).
_REFEREE_RUNS: dict = {}
_REFEREE_POOL = None
#: The environment the referee runs in: as it is before any test or fixture has changed it.
_REFEREE_ENVIRONMENT: dict = {}
#: The test files whose referee reports have been started.
_REFEREE_FILES: set = set()


def pytest_collection_finish(session):
    _REFEREE_ENVIRONMENT.update(os.environ)


def pytest_runtest_setup(item):
    # The referee is a process of its own: when a test file starts, the reports its tests will read are
    # started, one process at a time in the order the tests need them, so that they run beside the file's
    # other tests (on another core where there is one) instead of each test waiting for its own. Per file,
    # not per session: under pytest-xdist each worker collects every test but runs only some files.
    global _REFEREE_POOL
    if item.path in _REFEREE_FILES or not os.path.exists(REFEREE):
        return
    _REFEREE_FILES.add(item.path)
    names = [other.callspec.params["name"] for other in item.session.items
             if other.path == item.path and "golden_referee" in getattr(other, "fixturenames", ())
             and "name" in getattr(getattr(other, "callspec", None), "params", {})]
    names = [name for name in dict.fromkeys(names) if name not in _REFEREE_RUNS]
    if not names:
        return
    if _REFEREE_POOL is None:
        from concurrent.futures import ThreadPoolExecutor

        _REFEREE_POOL = ThreadPoolExecutor(max_workers=1, thread_name_prefix="referee")
    for name in names:
        _REFEREE_RUNS[name] = _REFEREE_POOL.submit(_referee_report, name, dict(_REFEREE_ENVIRONMENT))


def pytest_sessionfinish(session):
    if _REFEREE_POOL is not None:
        _REFEREE_POOL.shutdown(wait=True, cancel_futures=True)


@pytest.fixture(scope="session")
def golden_referee():
    """
    ``golden_referee(name)``: the outside referee's JSON report on ``samples/NAME``'s
    committed rig, run once per sample for the whole session (in a process of its
    own, as it is meant to be run, started when the test file that reads it starts),
    whichever tests read it.
    """

    def report(name: str) -> dict:
        if name not in _REFEREE_RUNS:  # a name the collection did not see: run it now
            from concurrent.futures import Future

            _REFEREE_RUNS[name] = Future()
            _REFEREE_RUNS[name].set_result(_referee_report(name))
        return dict(_REFEREE_RUNS[name].result())

    return report


@pytest.fixture
def hot_texel_stage(tmp_path):
    """A 16×32 black map with one texel of radiance 100 at column 21, row 5."""
    rgb = np.zeros((16, 32, 3), np.float32)
    rgb[5, 21] = 100.0
    write_rgb_exr(tmp_path / "hot.exr", rgb)
    return make_dome_stage(tmp_path, "./hot.exr"), rgb, (21, 5)


@pytest.fixture
def pyblish_publish():
    """
    ``collect(stage, options=None)``: Pyblish with one collector making an
    instance of family ``usdlightcut`` for ``stage`` (with ``lightcutOptions``);
    returns ``(pyblish, usdlightcut.pipeline.pyblish_plugins)``. Every plug-in
    is deregistered afterwards.
    """
    pytest.importorskip("pyblish")
    import pyblish.api
    import pyblish.util  # noqa: F401 - publish() is used through the module

    from usdlightcut.pipeline import pyblish_plugins

    def collect(stage, options=None):
        class CollectStage(pyblish.api.ContextPlugin):
            order = pyblish.api.CollectorOrder

            def process(self, context):
                instance = context.create_instance(os.path.basename(os.path.dirname(stage)), family="usdlightcut")
                instance.data["stagePath"] = stage
                if options is not None:
                    instance.data["lightcutOptions"] = dict(options)

        pyblish.api.deregister_all_plugins()
        pyblish.api.register_plugin(CollectStage)
        return pyblish, pyblish_plugins

    yield collect
    pyblish.api.deregister_all_plugins()


# --- Test profiles ---
# `python -m pytest` (CI) runs every test but the `slow` ones, and the
# property tests with a small number of examples; `python -m pytest -m slow`
# runs the slow tests and the property tests with 1000 examples each.

from hypothesis import HealthCheck, settings  # noqa: E402

settings.register_profile("ci", max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
settings.register_profile(
    "slow", max_examples=1000, deadline=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large]
)


def _slow_run(config) -> bool:
    return (config.getoption("markexpr") or "").strip() == "slow"


def pytest_configure(config):
    settings.load_profile("slow" if _slow_run(config) else "ci")
    workers = int(os.environ.get("PYTEST_XDIST_WORKER_COUNT", "1"))
    if os.environ.get("PYTEST_XDIST_WORKER") and workers > 1:
        # pytest-xdist workers share the cores: each worker's BLAS gets its share of the threads, as the
        # spinning threads of several workers' BLAS on the same cores slow every worker down. (Conversions
        # run on one BLAS thread anyway; the processes the tests start are not limited.)
        from threadpoolctl import threadpool_limits

        threadpool_limits(max(1, (os.cpu_count() or 1) // workers), user_api="blas")


@pytest.hookimpl(tryfirst=True)
def pytest_collection_modifyitems(config, items):
    # Property tests belong to both runs: in the slow run they are selected too.
    if _slow_run(config):
        for item in items:
            if item.get_closest_marker("property"):
                item.add_marker(pytest.mark.slow)
