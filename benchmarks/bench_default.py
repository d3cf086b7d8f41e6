"""
Issue 15's acceptance in one run: whole conversions against the floor of the same machine, same minute.

    python benchmarks/bench_default.py [--quick] [--16k] [--repeat 3] [--write-results]

Every time is a whole ``usdlightcut`` process (Python start, imports, the
conversion, the rig written), the median of ``--repeat`` runs, divided by
**the floor**: a process that does only what any conversion of that stage
must do, measured in the same run on the same stage and texture, each floor
run just before a run of the case (so that a burst of the host's load slows
both: this machine's speed has varied 2× within minutes):

    Python start + ``import numpy, OpenEXR`` + ``pxr.Usd.Stage.Open(stage)``
    + decoding the RGB channels of the stage's EXR (``OpenEXR.File``, in the
    file's own pixel type) + ``Sdf.Layer.CreateAnonymous().ExportToString()``
    written to a file.

The cases (targets from issue 15, printed beside each ratio):

1.  a 4096×2048 sun-and-sky map (float32, ZIP) lighting a sphere on a
    ground, ``-n 64``: ≤ 1.3× its floor;
2.  ``samples/product_shot`` (copied) lit by a 4096×2048 sun + sky + ground
    (half float, ZIP), the defaults (``-n auto``): ≤ 2×;
3.  the same with a warm dome cache (the folder a cold run of case 2
    filled): ≤ 1.2×;
4.  (``--16k`` only: minutes and ~4 GiB) a 16384×8192 map, the defaults:
    ≤ 1.5×, and the child's peak RSS (``os.wait4``) ≤ 3× the decoded float32
    image (16384·8192·3·4 bytes);
5.  case 2 with ``--report``: ≤ 3×;
6.  a 1024×512 EXR with ACEScg chromaticities against its Rec.709 twin (the
    same pixels), ``-n 64``: ≤ 1.5× the twin (a ratio of the two, no floor);
7.  ``usdlightcut diff`` of two 1024-light rigs (a 2048×1024 map converted
    with ``-n 1024 --method debevec2005``, and again with the dome turned
    0.5°): < 1 s, absolute.

For each case it also prints the tool's own step timings (``--json``'s
``timings``) of the median run, the part of the wall time no step accounts
for (start, imports, parsing), and for ``-n auto`` the N chosen and how many
N the budget tried. The maps are synthetic and seeded, written with the
stages to a temporary folder; every run gets an empty ``USDLIGHTCUT_CACHE``
of its own (cold), except case 3's. ``--quick`` (1024×512 in place of 4K,
one run each; well under a minute) is a smoke test of this script, not a
measurement. ``--write-results`` writes the table, the machine, the load
and the commit to ``benchmarks/results/bench_default.md``.

Bytecode: an installed package has its ``.pyc`` files (pip compiles them);
a source checkout run with ``PYTHONDONTWRITEBYTECODE=1`` (as this machine's
shells are) never gets them and compiles ~100 modules on every start, about
0.15–0.2 s. So the script first compiles the package's bytecode
(``compileall``, into the ignored ``__pycache__`` folders): the processes
measured start like an installed tool's, and the floor's libraries are
compiled already.

This machine is shared and noisy: the ratios, measured in one run, are the
result; the load average is printed beside each case so a reader can judge.
"""

from __future__ import annotations

import argparse
import compileall
import datetime
import json
import os
import platform
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass, field

import numpy as np
import OpenEXR
from pxr import Gf, Sdf, Usd, UsdGeom, UsdLux

# benchmarks/ is on the path of a script run from it
from bench_16k import write_map as write_16k_map
from bench_cut import synthetic_map
from bench_parts import ACESCG, REC709, write_stage as write_colour_stage

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
PRODUCT_SHOT = os.path.join(ROOT, "samples", "product_shot", "stage.usda")
RESULTS = os.path.join(HERE, "results", "bench_default.md")

FLOOR = """\
import sys
import numpy, OpenEXR
from pxr import Sdf, Usd
stage, texture, layer = sys.argv[1:]
Usd.Stage.Open(stage)
with OpenEXR.File(texture) as exr:
    pixels = exr.channels()["RGB"].pixels
with open(layer, "w") as out:
    out.write(Sdf.Layer.CreateAnonymous().ExportToString())
"""


# --- processes ---

@dataclass
class Run:
    seconds: float
    peak_rss: int  # bytes, of this child alone
    returncode: int
    stdout: str
    stderr: str

    def report(self) -> dict:
        return json.loads(self.stdout)


def run_process(command: list[str], cache: str) -> Run:
    """One child, timed from spawn to reaping; its own peak RSS from ``wait4`` (RUSAGE_CHILDREN is a max over all)."""
    env = dict(os.environ, USDLIGHTCUT_CACHE=cache)
    # Files, not pipes: wait4 reaps the child itself, and a large --json must not fill a pipe meanwhile.
    with tempfile.TemporaryFile() as out, tempfile.TemporaryFile() as err:
        start = time.perf_counter()
        process = subprocess.Popen(command, stdout=out, stderr=err, env=env)
        _, status, usage = os.wait4(process.pid, 0)
        seconds = time.perf_counter() - start
        process.returncode = os.waitstatus_to_exitcode(status)  # so Popen does not wait for it again
        out.seek(0)
        err.seek(0)
        return Run(seconds, usage.ru_maxrss * 1024, process.returncode,  # KiB on Linux
                   out.read().decode(), err.read().decode())


class Caches:
    """A fresh, empty USDLIGHTCUT_CACHE per cold run, all kept to see afterwards whether any was filled."""

    def __init__(self, folder: str):
        self.folder = folder
        self.made: list[str] = []

    def fresh(self) -> str:
        self.made.append(tempfile.mkdtemp(prefix="cache_", dir=self.folder))
        return self.made[-1]

    def filled(self) -> str | None:
        return next((path for path in self.made if any(os.scandir(path))), None)


def median_run(command: list[str], repeat: int, cache, success=(0,)) -> tuple[Run, list[Run]]:
    """
    The run of median wall time (its report is the one shown) and all runs;
    ``cache``: a folder, or a maker of a fresh one per run.
    """
    runs = []
    for _ in range(repeat):
        run = run_process(command, cache() if callable(cache) else cache)
        if run.returncode not in success:
            sys.exit(f"{' '.join(command)} failed ({run.returncode}):\n{run.stderr}")
        runs.append(run)
    return sorted(runs, key=lambda r: r.seconds)[len(runs) // 2], runs


def usdlightcut(*arguments: str) -> list[str]:
    return [sys.executable, "-m", "usdlightcut", *arguments]


def floor_command(stage: str, texture: str, folder: str) -> list[str]:
    """The floor's process for ``stage`` and its ``texture`` (see the module docstring)."""
    return [sys.executable, "-c", FLOOR, stage, texture, os.path.join(folder, "floor_layer.usda")]


# --- scenes ---

def write_exr(path: str, rgb: np.ndarray, **header) -> str:
    OpenEXR.File({"compression": OpenEXR.ZIP_COMPRESSION, "type": OpenEXR.scanlineimage, **header},
                 {"RGB": rgb}).write(path)
    return path


def write_dome_stage(path: str, texture: str, geometry: bool, turn_degrees: float = 0.0) -> str:
    """A dome lit by ``texture`` (next to the stage); with ``geometry``, a unit sphere resting on a ground."""
    stage = Usd.Stage.CreateNew(path)
    UsdGeom.SetStageUpAxis(stage, UsdGeom.Tokens.y)
    UsdGeom.Xform.Define(stage, "/World")
    if geometry:
        sphere = UsdGeom.Sphere.Define(stage, "/World/Ball")
        sphere.AddTranslateOp().Set(Gf.Vec3d(0, 1, 0))
        ground = UsdGeom.Mesh.Define(stage, "/World/Ground")
        ground.CreatePointsAttr([(-5, 0, 5), (5, 0, 5), (5, 0, -5), (-5, 0, -5)])
        ground.CreateFaceVertexCountsAttr([4])
        ground.CreateFaceVertexIndicesAttr([0, 1, 2, 3])
        ground.CreateExtentAttr([(-5, 0, -5), (5, 0, 5)])
    dome = UsdLux.DomeLight.Define(stage, "/World/Sky")
    dome.CreateTextureFileAttr(Sdf.AssetPath("./" + os.path.basename(texture)))
    dome.CreateTextureFormatAttr(UsdLux.Tokens.latlong)
    if turn_degrees:
        dome.AddRotateYOp().Set(turn_degrees)
    stage.Save()
    return path


def write_product_shot(folder: str, texture: str) -> str:
    """The product shot sample, copied, its dome's texture replaced by ``texture`` (next to the copy)."""
    path = os.path.join(folder, "product_shot.usda")
    shutil.copyfile(PRODUCT_SHOT, path)
    stage = Usd.Stage.Open(path)
    domes = [prim for prim in stage.Traverse() if prim.IsA(UsdLux.DomeLight)]
    assert len(domes) == 1, domes
    UsdLux.DomeLight(domes[0]).GetTextureFileAttr().Set(Sdf.AssetPath("./" + os.path.basename(texture)))
    stage.Save()
    return path


# --- cases ---

@dataclass
class Case:
    name: str
    target: str  # as printed, e.g. "<= 1.3x"
    limit: float | None  # None: absolute seconds (case 7) or not measured
    seconds: float | None = None
    floor: float | None = None
    ratio: float | None = None
    verdict: str = "n/a"
    note: str = ""
    load: float = 0.0  # 1-minute load average when the case started
    steps: list[tuple[str, float]] = field(default_factory=list)


def judge(case: Case, ratio: float) -> None:
    case.ratio = ratio
    case.verdict = "PASS" if ratio <= case.limit else "MISS"


def tool_steps(run: Run) -> list[tuple[str, float]]:
    """The tool's own timings, largest first, then what they do not cover."""
    timings = run.report()["timings"]
    steps = sorted(timings.items(), key=lambda item: -item[1])
    return steps + [("(no step: start, imports, parsing)", run.seconds - sum(timings.values()))]


def budget_note(run: Run) -> str:
    budget = run.report().get("budget")
    if not budget:
        return ""
    errors = ", ".join(f"{effect} {100 * error:.3g} %" for effect, error in budget["errors"].items())
    cached = {"choice": "; the choice from the dome cache", "truth": "; the truth from the dome cache"}.get(
        budget.get("cache"), "")
    # "dome truth" is what the conversion waited for it; it is computed beside the first rig.
    # (A choice read from the cache carries its cold run's numbers: no truth was computed.)
    computed = "truthSeconds" in budget and budget.get("cache") != "choice"
    beside = f"; the truth took {budget['truthSeconds']:.2f} s beside the first rig" if computed else ""
    return (f"N = {budget['n']}, {len(budget['steps'])} N tried "
            f"({' '.join(str(step['n']) for step in budget['steps'])}){cached}; {errors}{beside}")


def conversion_case(case: Case, stage: str, arguments: list[str], floor: list[str], repeat: int, cache) -> Run:
    """
    The case's conversion and its ``floor`` command run in turn, ``repeat``
    times each, the medians compared: a burst of the host's load then slows
    both, not one of them (this machine's speed varies by 2x within minutes).
    """
    case.load = os.getloadavg()[0]
    output = os.path.splitext(stage)[0] + ".rig.usda"
    floors, runs = [], []
    for _ in range(repeat):
        floors.append(run_process(floor, tempfile.gettempdir()).seconds)
        runs.append(median_run(usdlightcut(stage, "-o", output, "--json", "-q", *arguments), 1, cache)[0])
    run = sorted(runs, key=lambda r: r.seconds)[len(runs) // 2]
    case.seconds, case.floor, case.steps = run.seconds, statistics.median(floors), tool_steps(run)
    floor = case.floor
    case.note = budget_note(run)
    judge(case, run.seconds / floor)
    return run


def print_case(case: Case) -> None:
    def number(value, digits=2):
        return "—" if value is None else f"{value:.{digits}f}"

    print(f"{case.name:<44}{number(case.seconds):>9}{number(case.floor):>8}{number(case.ratio):>8}"
          f"  {case.target:<11}{case.verdict:<6}{case.load:>5.2f}")
    for step, seconds in case.steps:
        print(f"      {step:<38}{seconds:>9.2f} s")
    if case.note:
        print(f"      {case.note}")
    sys.stdout.flush()


def work_tree() -> str:
    """The commit, and the tracked files changed in the work tree (other engineers share it)."""
    commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=ROOT, capture_output=True, text=True)
    dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], cwd=ROOT,
                           capture_output=True, text=True).stdout
    changed = ", ".join(line[3:] for line in dirty.splitlines() if line.strip())
    return commit.stdout.strip() + (f" with uncommitted changes to {changed}" if changed else "")


def write_results(cases: list[Case], loads: tuple, trees: tuple, args, width: int) -> None:
    with open("/proc/cpuinfo") as cpuinfo:
        cpu = next((line.split(":", 1)[1].strip() for line in cpuinfo if line.startswith("model name")),
                   platform.processor())
    lines = [
        "# Issue 15: whole conversions against the floor (`benchmarks/bench_default.py`)",
        "",
        f"- date: {datetime.datetime.now().astimezone():%Y-%m-%d %H:%M %Z}",
        f"- commit: {trees[0]}" + ("" if trees[1] == trees[0] else f" at the start; {trees[1]} at the end"),
        f"- machine: {platform.platform()}, {cpu}, {os.cpu_count()} cores",
        f"- load average (1, 5, 15 min): {' '.join(f'{v:.2f}' for v in loads[0])} at the start, "
        f"{' '.join(f'{v:.2f}' for v in loads[1])} at the end",
        f"- command: `python benchmarks/bench_default.py {' '.join(sys.argv[1:])}` "
        f"(median of {args.repeat}, sky maps {width}×{width // 2})",
        "- floor: Python start + `import numpy, OpenEXR` + `Usd.Stage.Open(stage)` + decoding the EXR's RGB "
        "+ an empty layer exported to a file, per case",
        "",
        "| case | seconds | floor (s) | ratio | target | | load at start |",
        "| --- | --- | --- | --- | --- | --- | --- |",
    ]
    for case in cases:
        cells = [case.name, "—" if case.seconds is None else f"{case.seconds:.2f}",
                 "—" if case.floor is None else f"{case.floor:.2f}",
                 "—" if case.ratio is None else f"{case.ratio:.2f}", case.target.replace("<", "&lt;"),
                 case.verdict, f"{case.load:.2f}"]
        lines.append("| " + " | ".join(cells) + " |")
    lines += ["", "The tool's step timings (`--json` `timings`) of each case's median run, in seconds:", ""]
    for case in cases:
        if case.steps or case.note:
            parts = [", ".join(f"{step} {seconds:.2f}" for step, seconds in case.steps), case.note]
            lines.append(f"- {case.name}: " + ". ".join(part for part in parts if part))
    os.makedirs(os.path.dirname(RESULTS), exist_ok=True)
    with open(RESULTS, "w") as out:
        out.write("\n".join(lines) + "\n")
    print(f"wrote {os.path.relpath(RESULTS, ROOT)}")


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.strip().splitlines()[0])
    parser.add_argument("--repeat", type=int, help="runs per measurement, the median kept (default 3; --quick 1)")
    parser.add_argument("--quick", action="store_true",
                        help="a smoke test of this script: 1024×512 in place of 4K, one run each")
    parser.add_argument("--16k", dest="big", action="store_true", help="also case 4: 16384×8192 (minutes, ~4 GiB)")
    parser.add_argument("--write-results", action="store_true", help=f"write {os.path.relpath(RESULTS, ROOT)}")
    args = parser.parse_args(argv)
    args.repeat = args.repeat or (1 if args.quick else 3)
    width = 1024 if args.quick else 4096
    # Start as an installed tool does, from bytecode (see the module docstring).
    compileall.compile_dir(os.path.join(ROOT, "usdlightcut"), quiet=1)
    loads_at_start, tree_at_start = os.getloadavg(), work_tree()
    print(f"load average at start {' '.join(f'{v:.2f}' for v in loads_at_start)} ({os.cpu_count()} cores); "
          f"median of {args.repeat}; sky maps {width}x{width // 2}")
    print(f"{'case':<44}{'seconds':>9}{'floor':>8}{'ratio':>8}  {'target':<11}{'':<6}{'load':>5}")
    cases = []
    with tempfile.TemporaryDirectory(prefix="bench_default_") as folder:
        caches = Caches(folder)

        def new_case(*arguments) -> Case:
            cases.append(Case(*arguments))
            return cases[-1]

        # 1. Fixed N on a diffuse + shadow scene: the cut, the fit, the write, and nothing else.
        sky = write_exr(os.path.join(folder, "sky.exr"), synthetic_map(width))
        stage = write_dome_stage(os.path.join(folder, "sphere.usda"), sky, geometry=True)
        case = new_case(f"1. {width}x{width // 2} sun+sky, sphere, -n 64", "<= 1.3x", 1.3)
        conversion_case(case, stage, ["-n", "64"], floor_command(stage, sky, folder), args.repeat, caches.fresh)
        print_case(case)

        # 2. The defaults on the product shot: the budget's truths and its N search.
        sky_half = write_exr(os.path.join(folder, "sky_half.exr"), synthetic_map(width).astype(np.float16))
        product = write_product_shot(folder, sky_half)
        product_floor = floor_command(product, sky_half, folder)
        case = new_case(f"2. product shot, {width}x{width // 2} sky, default", "<= 2x", 2.0)
        made_before = len(caches.made)
        conversion_case(case, product, [], product_floor, args.repeat, caches.fresh)
        print_case(case)

        # 3. Warm: the cache the last cold run of case 2 filled (not another case's).
        case = new_case("3. the same, warm dome cache", "<= 1.2x", 1.2)
        warm = caches.made[-1] if len(caches.made) > made_before and any(os.scandir(caches.made[-1])) else None
        if warm:
            conversion_case(case, product, [], product_floor, args.repeat, warm)
        else:
            case.load, case.verdict = os.getloadavg()[0], "n/a (no dome cache yet)"
        print_case(case)

        # 4. 16K: time, and memory against the decoded image.
        if args.big and not args.quick:
            big_width = 16384
            big_sky = os.path.join(folder, "sky16k.exr")
            write_16k_map(big_sky, big_width)
            big_stage = write_dome_stage(os.path.join(folder, "sky16k.usda"), big_sky, geometry=False)
            case = new_case("4. 16384x8192, default", "<= 1.5x", 1.5)
            run = conversion_case(case, big_stage, [], floor_command(big_stage, big_sky, folder),
                                  args.repeat, caches.fresh)
            decoded = big_width * (big_width // 2) * 3 * 4
            memory = new_case("4. 16384x8192, peak RSS / float32 image", "<= 3x", 3.0)
            memory.load = case.load
            judge(memory, run.peak_rss / decoded)
            memory.note = f"peak RSS {run.peak_rss / 2**30:.2f} GiB, decoded float32 image {decoded / 2**30:.2f} GiB"
            print_case(case)
            print_case(memory)
        else:
            case = new_case("4. 16384x8192, default (and peak RSS <= 3x)", "<= 1.5x", 1.5)
            case.load, case.verdict = os.getloadavg()[0], "not run (--16k)"
            print_case(case)

        # 5. --report: the full evaluator after the conversion.
        case = new_case(f"5. product shot, {width}x{width // 2} sky, --report", "<= 3x", 3.0)
        conversion_case(case, product, ["--report"], product_floor, args.repeat, caches.fresh)
        print_case(case)

        # 6. A colour space from the EXR's chromaticities must cost a matrix, not an import.
        seconds = {}
        load = os.getloadavg()[0]
        for name, chromaticities in (("rec709", REC709), ("acescg", ACESCG)):
            colour_stage = write_colour_stage(folder, name, chromaticities)
            output = os.path.join(folder, f"{name}.rig.usda")
            run, _ = median_run(usdlightcut(colour_stage, "-o", output, "-n", "64", "--json", "-q"),
                                args.repeat, caches.fresh)
            seconds[name] = run
        case = new_case("6. 1024x512 ACEScg EXR / Rec.709 twin, -n 64", "<= 1.5x", 1.5)
        case.load, case.seconds, case.floor = load, seconds["acescg"].seconds, seconds["rec709"].seconds
        case.steps = tool_steps(seconds["acescg"])
        case.note = (f"the 'floor' column here is the Rec.709 twin's whole process; its texture step "
                     f"{seconds['rec709'].report()['timings']['texture']:.2f} s")
        judge(case, case.seconds / case.floor)
        print_case(case)

        # 7. diff of two 1024-light rigs: the same map, the dome turned 0.5°.
        map_2k = write_exr(os.path.join(folder, "sky2k.exr"), synthetic_map(1024 if args.quick else 2048))
        rigs = []
        for name, turn in (("old", 0.0), ("new", 0.5)):
            rig_stage = write_dome_stage(os.path.join(folder, f"diff_{name}.usda"), map_2k, False, turn)
            rigs.append(os.path.join(folder, f"diff_{name}.rig.usda"))
            median_run(usdlightcut(rig_stage, "-o", rigs[-1], "-n", "1024", "--method", "debevec2005", "-q"),
                       1, caches.fresh)
        case = new_case("7. diff of two 1024-light rigs (process)", "< 1 s", None)
        case.load = os.getloadavg()[0]
        # Exit 1 is "different", an answer: the rigs are turned 0.5° apart.
        run, _ = median_run(usdlightcut("diff", *rigs), args.repeat, caches.fresh, success=(0, 1))
        case.seconds = run.seconds
        case.verdict = "PASS" if run.seconds < 1.0 else "MISS"
        case.note = f"diff exit {run.returncode} ({'same' if run.returncode == 0 else 'different'}): " + (
            run.stdout.strip().splitlines() or [""])[0][:100]
        print_case(case)

    loads_at_end = os.getloadavg()
    print(f"load average at end {' '.join(f'{v:.2f}' for v in loads_at_end)}")
    if args.write_results:
        write_results(cases, (loads_at_start, loads_at_end), (tree_at_start, work_tree()), args, width)
    return 0


if __name__ == "__main__":
    sys.exit(main())
