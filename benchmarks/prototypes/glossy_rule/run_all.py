"""The rule, all 25 cases: the weakest glossy term that keeps the fitted lights' glossy error, on a sample of the
fit's own (independent of the evaluator's), no worse than the peer cut's (variance2009 as it ships).
N <= 16: glossy rows against the dome (G2, sampled cones), κ the smallest of a ladder meeting it;
N > 16: a Tikhonov prior toward the cut (d:w = 1:0.3), λ the smallest (bracket ×10 from 0.01, 3 bisections)."""
import sys, time
import numpy as np
import glossc                      # first: it keeps the original weight fit
import usdlightcut.core.fit as fit
ORIG = (fit.refit_lights, fit._fit, fit._fit_weights)
from exp import *
from usdlightcut import cut_environment
from usdlightcut.core.cut import energy_table
from usdlightcut.core.sampling import sample_regions
from usdlightcut.evaluation.glossy import environment_glossy
from usdlightcut.core.colour import BT709_LUMINANCE
import gloss
from usdlightcut.core.irradiance import DomeTargets, cap_irradiance
from usdlightcut.core.fit_targets import fit_target_size
SAMPLERS = ("variance2009", "debevec2005")
gloss.install()
G2 = (fit.refit_lights, fit._fit)
orig_setup = gloss.setup
def setup(normals, wanted, directions, start):
    ext = orig_setup(normals, wanted, directions, start)
    C = len(gloss.ST["configs"][0])
    g = gloss.ST["dome"]
    parts = [g[i*C:(i+1)*C] * gloss.ST["mu"][a] for i, a in enumerate(gloss.S["alphas"])]
    gloss.ST["dome_rows"] = np.concatenate(parts)
    return np.concatenate([wanted, gloss.ST["dome_rows"] @ BT709_LUMINANCE])
gloss.setup = setup
def g2_weights(kernel, wanted, totals, start):
    if "mu" not in gloss.ST:
        return gloss._orig_weights(kernel, wanted, totals, start)
    g = gloss.ggx(gloss.ST["final"])
    return gloss._orig_weights(np.vstack([kernel, g.T]), np.vstack([wanted, gloss.ST["dome_rows"]]), totals, start)
CHECK = int(sys.argv[2]) if len(sys.argv) > 2 and __name__ == "__main__" else 300
glossc.G.update(cells=1 << 15, normals=int(sys.argv[3]) if len(sys.argv) > 3 and __name__ == "__main__" else 256, peer=True)
CHECKER = dict(glossc.G); CHECKER["normals"] = CHECK
KAPPAS = (0.0, 0.001, 0.003, 0.01, 0.03, 0.1, 0.3)
DOME, INFO = {}, {}

def errors_on(sample, L):
    saved = dict(glossc.G)
    glossc.G.update(sample)
    try:
        return glossc.glossy_errors(np.array([l.direction for l in L]), np.radians([l.angle for l in L]) / 2,
                                    np.array([l.illuminance for l in L]) @ BT709_LUMINANCE)
    finally:
        glossc.G.clear(); glossc.G.update(saved)

def make(rgb, n, kept):
    key = id(rgb)
    if key not in DOME:
        nrm, vw = gloss.configs(gloss.S["normals"])
        rows = np.concatenate([environment_glossy(rgb, nrm, vw, a, scale=np.ones(3), rotation=np.eye(3),
                               luminance_weights=BT709_LUMINANCE, cells=1 << 15) for a in gloss.S["alphas"]])
        glossc.set_dome(rgb); fitdome = glossc.G["dome"]
        saved = dict(glossc.G); glossc.G.update(normals=CHECK); glossc.DOME.pop(key, None); glossc.set_dome(rgb)
        checkdome = glossc.G["dome"]; glossc.DOME.pop(key, None); glossc.G.clear(); glossc.G.update(saved)
        DOME[key] = (rows, fitdome, checkdome)
    rows, fitdome, checkdome = DOME[key]
    table = energy_table(rgb)
    regions = sample_regions(table, n, "variance2009")
    peer = cut_environment(rgb, n, method="debevec2005", table=table, regions=regions).lights
    if n <= 16:
        CHECKER["dome"] = checkdome
        median_peer = cut_environment(rgb, n, method="debevec2005", table=table).lights
        bar = np.minimum(errors_on(CHECKER, peer), errors_on(CHECKER, median_peer))
        fit.refit_lights, fit._fit, fit._fit_weights = G2[0], G2[1], g2_weights
        gloss.ST["dome"] = rows
        target = DomeTargets.shared(kept, rgb, np.ones(3), BT709_LUMINANCE).target(*fit_target_size(n))
        wanted = target.irradiance @ BT709_LUMINANCE
        best = None
        for sampler in SAMPLERS:
            regs = sample_regions(table, n, sampler)
            for k in KAPPAS:
                gloss.S["kappa"] = k; gloss.ST.pop("mu", None)
                L = cut_environment(rgb, n, table=table, regions=regs, fit_targets=kept, soft=True).lights
                e = errors_on(CHECKER, L)
                if np.all(e <= bar):
                    break
            d = np.array([l.direction for l in L]); h = np.radians([l.angle for l in L]) / 2
            model = cap_irradiance(target.normals @ d.T, h) @ (np.array([l.illuminance for l in L]) @ BT709_LUMINANCE)
            r = float(np.linalg.norm(model - wanted) / np.linalg.norm(wanted))
            ok = bool(np.all(e <= bar))
            cand = (not ok, r, sampler, k, e, L)
            if best is None or cand[:2] < best[:2]:
                best = cand
        _, r, sampler, k, e, L = best
        INFO["x"] = f"G2 {sampler} kappa {k} r {r:.2e} check {e.round(4).tolist()} bar {bar.round(4).tolist()}"
    else:
        glossc.G["dome"] = fitdome
        glossc.G["bar"] = glossc.glossy_errors(np.array([l.direction for l in peer]), np.radians([l.angle for l in peer]) / 2,
                                              np.array([l.illuminance for l in peer]) @ BT709_LUMINANCE)
        fit.refit_lights, fit._fit, fit._fit_weights = glossc.refit_lights, ORIG[1], ORIG[2]
        L = cut_environment(rgb, n, table=table, regions=regions, fit_targets=kept, soft=True).lights
        INFO["x"] = "prior " + glossc.G["log"][-1]
    return L

if __name__ == "__main__":
  names = sys.argv[1].split(",") if len(sys.argv) > 1 and sys.argv[1] else None
  run(make, names=names, label=f"rule: check {CHECK} normals, fit sample {glossc.G['normals']}", extra=lambda: INFO["x"])
