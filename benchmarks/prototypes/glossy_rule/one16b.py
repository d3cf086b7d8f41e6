import sys
import numpy as np
import run_all as R
import holdout_maps as H
from run_all import fit, ORIG, cut_environment, energy_table, sample_regions, gf
name = sys.argv[1]
rgb = dict(H.maps())[name]
truth = gf.reference(name, rgb, H.TR)
table = energy_table(rgb)
regions = sample_regions(table, 16, sys.argv[2])
peer = cut_environment(rgb, 16, method="debevec2005", table=table, regions=sample_regions(table, 16, "variance2009")).lights
R.make(rgb, 16, {})   # sets domes
rows, fitdome, checkdome = list(R.DOME.values())[0]
R.CHECKER["dome"] = checkdome
bar = np.minimum(R.errors_on(R.CHECKER, peer), R.errors_on(R.CHECKER, cut_environment(rgb, 16, method="debevec2005").lights))
fit.refit_lights, fit._fit, fit._fit_weights = R.G2[0], R.G2[1], R.g2_weights
R.gloss.ST["dome"] = rows
for k in (0.0, 0.001, 0.002, 0.003, 0.005, 0.01, 0.03):
    R.gloss.S["kappa"] = k; R.gloss.ST.pop("mu", None)
    L = cut_environment(rgb, 16, table=table, regions=regions, soft=True).lights
    rep = truth.evaluate(L)
    print(k, round(100*rep["diffuse"]["relRMS"], 3), [round(100*rep["glossy"][f"{a:g}"]["relRMS"], 2) for a in (0.2, 0.5)],
          "check", R.errors_on(R.CHECKER, L).round(4).tolist(), "bar", bar.round(4).tolist(), flush=True)
fit.refit_lights, fit._fit, fit._fit_weights = ORIG
for s in (True,):
    L = cut_environment(rgb, 16, table=table, regions=regions, soft=True).lights
    rep = truth.evaluate(L); print("plain fit var regions", round(100*rep["diffuse"]["relRMS"], 3), [round(100*rep["glossy"][f"{a:g}"]["relRMS"], 2) for a in (0.2, 0.5)])
