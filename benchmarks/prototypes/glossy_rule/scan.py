"""Per case, a fixed-λ scan: where is the acceptance met, and what do the residual ratios read there?"""
import sys, math
from exp import *
from usdlightcut import cut_environment
from usdlightcut.core.cut import energy_table
from usdlightcut.core.sampling import sample_regions
import usdlightcut.core.fit as fit
import mz
LAMS = [float(x) for x in sys.argv[1].split(",")]
ratio = float(sys.argv[2])
names = sys.argv[3].split(",") if len(sys.argv) > 3 and sys.argv[3] else list(BASE)
ns = tuple(int(x) for x in sys.argv[4].split(",")) if len(sys.argv) > 4 else (16, 32, 64, 128, 256)
CUR = {}
def _fit(normals, wanted, total, directions, start, cones, horizon):
    d0 = directions.copy(); w0 = total * start / start.sum()
    centers = np.column_stack([d0, w0])
    rc = mz.resid(normals, wanted, d0, w0, cones, horizon)
    if "free" not in CUR:
        CUR["free"] = mz._lm(normals, wanted, total, d0, w0, centers, cones, horizon, 0.0, 20)
        CUR["r0"] = mz.resid(normals, wanted, *CUR["free"], cones, horizon)
    sol = mz._lm(normals, wanted, total, d0.copy(), w0.copy(), centers, cones, horizon, CUR["lam"], 20)
    r = mz.resid(normals, wanted, *sol, cones, horizon)
    wn = np.linalg.norm(wanted)
    CUR["info"] = f"r/r0 {r/CUR['r0']:.2f} r/rc {r/rc:.3f} rc/|E| {rc/wn:.2e} r0/|E| {CUR['r0']/wn:.2e}"
    return sol
fit._fit = _fit
mz.S["ratio"] = ratio
for name in names:
    rgb, truth = load(name)
    table = energy_table(rgb)
    for n in ns:
        CUR.clear()
        regions = sample_regions(table, n, "variance2009")
        for lam in LAMS:
            CUR["lam"] = lam
            mz.S["ratio"] = ratio
            def make(rgb, n_, kept):
                return cut_environment(rgb, n, table=table, regions=regions, soft=True).lights
            rep = truth.evaluate(make(rgb, n, None))
            b = BASE[name]; d = rep["diffuse"]["relRMS"]
            ok = d <= 1.1 * b[f"default {n}"]["diffuse"]
            cells = [f"{name[:6]:6} {n:4} lam {lam:<6g}", f"d {100*d:.3f} ({d / b[f'default {n}']['diffuse']:.2f}x)"]
            for a in gf.ALPHAS:
                g = rep["glossy"][f"{a:g}"]
                best = min(b[f"debevec2005 {n}"][f"glossy {a:g}"], b[f"variance2009 {n}"][f"glossy {a:g}"])
                m = (g["relRMS"] - best) / g["samplingError"]; ok &= m <= 1
                cells.append(f"g{a:g} {m:+.1f}se")
            cells.append(CUR["info"])
            print("  ".join(cells) + ("  ok" if ok else "  --"), flush=True)
