import sys
import numpy as np
from exp import *
from usdlightcut import cut_environment
from usdlightcut.core.cut import energy_table
from usdlightcut.core.sampling import sample_regions
from usdlightcut.evaluation.glossy import environment_glossy
from usdlightcut.core.colour import BT709_LUMINANCE
import gloss, glossc
gloss.install()
DOME = {}
orig_setup = gloss.setup
def setup(normals, wanted, directions, start):
    ext = orig_setup(normals, wanted, directions, start)
    C = len(gloss.ST["configs"][0])
    g = gloss.ST["dome"]
    parts = [g[i*C:(i+1)*C] * gloss.ST["mu"][a] for i, a in enumerate(gloss.S["alphas"])]
    gloss.ST["dome_rows"] = np.concatenate(parts)
    return np.concatenate([wanted, gloss.ST["dome_rows"] @ BT709_LUMINANCE])
gloss.setup = setup
def _fit_weights(kernel, wanted, totals, start):
    if "mu" not in gloss.ST:
        return gloss._orig_weights(kernel, wanted, totals, start)
    g = gloss.ggx(gloss.ST["final"])
    return gloss._orig_weights(np.vstack([kernel, g.T]), np.vstack([wanted, gloss.ST["dome_rows"]]), totals, start)
gloss.fit._fit_weights = _fit_weights
glossc.G.update(cells=1 << 15, normals=300)
KAPPAS = [float(x) for x in sys.argv[1].split(",")]
names = sys.argv[2].split(",") if sys.argv[2] else list(BASE)
ns = tuple(int(x) for x in sys.argv[3].split(","))
for name in names:
    rgb, truth = load(name)
    key = name
    if key not in DOME:
        nrm, vw = gloss.configs(gloss.S["normals"])
        DOME[key] = np.concatenate([environment_glossy(rgb, nrm, vw, a, scale=np.ones(3), rotation=np.eye(3),
                                   luminance_weights=BT709_LUMINANCE, cells=1 << 15) for a in gloss.S["alphas"]])
    gloss.ST["dome"] = DOME[key]
    glossc.set_dome(rgb)
    table = energy_table(rgb)
    for n in ns:
        regions = sample_regions(table, n, "variance2009")
        C = cut_environment(rgb, n, method="debevec2005", table=table, regions=regions).lights
        ge = lambda L: glossc.glossy_errors(np.array([l.direction for l in L]), np.radians([l.angle for l in L]) / 2,
                                            np.array([l.illuminance for l in L]) @ BT709_LUMINANCE).round(4).tolist()
        bar = ge(C)
        for k in KAPPAS:
            gloss.S["kappa"] = k
            gloss.ST.pop("mu", None)
            L = cut_environment(rgb, n, table=table, regions=regions, soft=True).lights
            rep = truth.evaluate(L)
            b = BASE[name]; d = rep["diffuse"]["relRMS"]
            ok = d <= 1.1 * b[f"default {n}"]["diffuse"]
            cells = [f"{name[:6]:6} {n:4} k {k:<6g}", f"d {100*d:.3f} ({d / b[f'default {n}']['diffuse']:.2f}x)"]
            for a in gf.ALPHAS:
                g = rep["glossy"][f"{a:g}"]
                best = min(b[f"debevec2005 {n}"][f"glossy {a:g}"], b[f"variance2009 {n}"][f"glossy {a:g}"])
                m = (g["relRMS"] - best) / g["samplingError"]; ok &= m <= 1
                cells.append(f"g{a:g} {100*g['relRMS']:.2f} {m:+.1f}se")
            cells.append(f"check {ge(L)} cut {bar}")
            print("  ".join(cells) + ("  ok" if ok else "  --"), flush=True)
