import sys
from exp import *
from usdlightcut import cut_environment
from usdlightcut.core.cut import energy_table
from usdlightcut.core.sampling import sample_regions
import wprior
wprior.install()
LAMS = [float(x) for x in sys.argv[1].split(",")]
wprior.W["ratio"] = float(sys.argv[2])
names = sys.argv[3].split(",") if sys.argv[3] else list(BASE)
ns = tuple(int(x) for x in sys.argv[4].split(","))
wprior.W["wfit"] = (sys.argv[5] == "1") if len(sys.argv) > 5 else True
for name in names:
    rgb, truth = load(name)
    table = energy_table(rgb)
    for n in ns:
        regions = sample_regions(table, n, "variance2009")
        for lam in LAMS:
            wprior.W["lam"] = lam
            rep = truth.evaluate(cut_environment(rgb, n, table=table, regions=regions, soft=True).lights)
            b = BASE[name]; d = rep["diffuse"]["relRMS"]
            ok = d <= 1.1 * b[f"default {n}"]["diffuse"]
            cells = [f"{name[:6]:6} {n:4} lam {lam:<6g}", f"d {100*d:.3f} ({d / b[f'default {n}']['diffuse']:.2f}x)"]
            for a in gf.ALPHAS:
                g = rep["glossy"][f"{a:g}"]
                best = min(b[f"debevec2005 {n}"][f"glossy {a:g}"], b[f"variance2009 {n}"][f"glossy {a:g}"])
                m = (g["relRMS"] - best) / g["samplingError"]; ok &= m <= 1
                cells.append(f"g{a:g} {100*g['relRMS']:.2f} {m:+.1f}se")
            cells.append(wprior.W["info"])
            print("  ".join(cells) + ("  ok" if ok else "  --"), flush=True)
