"""Experiment harness (round 1's exp.py): variants of the default's rig against the baseline's peers."""
import json, os, sys, time
from pathlib import Path
import numpy as np
BENCHMARKS = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(BENCHMARKS))
import glossy_fit as gf
from usdlightcut.texture import load_texture

BASE = json.loads((BENCHMARKS / "results/glossy_fit_before.json").read_text())
# The maps' truths (benchmarks/glossy_fit.py --truths), made on the first run.
TRUTHS = Path(os.environ.get("GLOSSY_TRUTHS", "/tmp/glossy/truths"))
_cache = {}

def load(name):
    if name not in _cache:
        rgb = load_texture(gf.MAPS[name]).rgb
        _cache[name] = (rgb, gf.reference(name, rgb, TRUTHS))
    return _cache[name]

def run(make, names=None, ns=(16, 32, 64, 128, 256), label="", extra=None):
    names = names or [n for n in gf.MAPS if n in BASE]
    met = cases = 0
    t_total = 0.0
    out = []
    for name in names:
        rgb, truth = load(name)
        kept = {}
        for n in ns:
            t = time.process_time()
            lights = make(rgb, n, kept)
            t_total += time.process_time() - t
            rep = truth.evaluate(lights)
            b = BASE[name]
            d = rep["diffuse"]["relRMS"]
            cells = [f"{name[:6]:6} {n:4}", f"d {100*d:.3f} ({d / b[f'default {n}']['diffuse']:.2f}x)"]
            ok = d <= 1.1 * b[f"default {n}"]["diffuse"]
            for a in gf.ALPHAS:
                g = rep["glossy"][f"{a:g}"]
                best = min(b[f"debevec2005 {n}"][f"glossy {a:g}"], b[f"variance2009 {n}"][f"glossy {a:g}"])
                margin = (g["relRMS"] - best) / g["samplingError"]
                ok &= margin <= 1
                cells.append(f"g{a:g} {100*g['relRMS']:.2f} vs {100*best:.2f} ({margin:+.1f}se)")
            if extra:
                cells.append(extra())
            met += ok; cases += 1
            out.append("  ".join(cells) + ("" if ok else "  FAIL"))
            print(out[-1], flush=True)
    print(f"=== {label}: met {met}/{cases}, make CPU {t_total:.1f} s", flush=True)
    return met
