"""Maps the rule was not designed on: the shared HDRIs turned about the pole by a non-grid fraction (the cuts'
regions all differ) and bench_cut's synthetic sun/sky/noisy ground. Main's default, both peers, the rule."""
import os, sys, time
from pathlib import Path
import numpy as np
import run_all as R
R.glossc.G.update(normals=256, margin=-0.05)
from run_all import fit, ORIG, cut_environment, energy_table, sample_regions, gf, BT709_LUMINANCE
from usdlightcut.texture import load_texture
sys.path.insert(0, str(Path(__file__).resolve().parents[2]))
from bench_cut import synthetic_map
TR = Path(os.environ.get("GLOSSY_HOLDOUT_TRUTHS", "/tmp/glossy8/truths")); TR.mkdir(parents=True, exist_ok=True)

def maps():
    for name, turn in (("courtyard", 0.37), ("studio", 0.23), ("sunset", 0.61)):
        rgb = load_texture(gf.MAPS[name]).rgb
        yield f"{name}-turn{turn}", np.ascontiguousarray(np.roll(rgb, int(turn * rgb.shape[1]) + 1, axis=1))
    yield "synthetic", synthetic_map(1024)

ns = tuple(int(x) for x in sys.argv[1].split(",")) if len(sys.argv) > 1 else (16, 64, 256)
only = sys.argv[2].split(",") if len(sys.argv) > 2 else None
met = cases = 0
for name, rgb in maps():
    if only and name not in only:
        continue
    truth = gf.reference(name, rgb, TR)
    kept = {}
    for n in ns:
        fit.refit_lights, fit._fit, fit._fit_weights = ORIG
        table = energy_table(rgb)
        main = truth.evaluate(cut_environment(rgb, n).lights)
        peers = [truth.evaluate(cut_environment(rgb, n, method="debevec2005").lights),
                 truth.evaluate(cut_environment(rgb, n, method="debevec2005", table=table,
                                                regions=sample_regions(table, n, "variance2009")).lights)]
        t = time.process_time()
        rule = truth.evaluate(R.make(rgb, n, kept))
        t = time.process_time() - t
        d, d0 = rule["diffuse"]["relRMS"], main["diffuse"]["relRMS"]
        ok = d <= 1.1 * d0
        cells = [f"{name:18} {n:4}", f"d {100*d:.3f} vs main {100*d0:.3f} ({d/d0:.2f}x)"]
        for a in gf.ALPHAS:
            g = rule["glossy"][f"{a:g}"]
            best = min(p["glossy"][f"{a:g}"]["relRMS"] for p in peers)
            m = (g["relRMS"] - best) / g["samplingError"]; ok &= m <= 1
            cells.append(f"g{a:g} {100*g['relRMS']:.2f} vs {100*best:.2f} ({m:+.1f}se) main {100*main['glossy'][f'{a:g}']['relRMS']:.2f}")
        met += ok; cases += 1
        print("  ".join(cells) + f"  {t:.1f}s  " + R.INFO["x"] + ("" if ok else "  FAIL"), flush=True)
print(f"=== holdout: met {met}/{cases}")
