"""Shadow (the evaluator's sphere on the ground) of main's default, variance2009 and the rule; and each rig's CPU s."""
import sys, time
import numpy as np
import run_all as R
from run_all import fit, ORIG, cut_environment, energy_table, sample_regions, gf, load
from usdlightcut.evaluation import DomeReference
R.glossc.G.update(normals=256, margin=-0.05)
for name in ("courtyard", "sunset", "softbox_studio"):
    rgb, _ = load(name)
    ref = DomeReference(rgb, **gf.FRAME, effects=("shadow",))
    table = energy_table(rgb)
    kept_main, kept_rule = {}, {}
    for n in (16, 64, 256):
        fit.refit_lights, fit._fit, fit._fit_weights = ORIG
        t = time.process_time(); main = cut_environment(rgb, n, fit_targets=kept_main).lights; tm = time.process_time() - t
        var = cut_environment(rgb, n, method="debevec2005", table=table, regions=sample_regions(table, n, "variance2009")).lights
        t = time.process_time(); rule = R.make(rgb, n, kept_rule); tr = time.process_time() - t
        s = lambda L: 100 * ref.evaluate(L)["shadow"]["relRMS"]
        print(f"{name} N={n}: shadow relRMS % main {s(main):.2f}, variance2009 {s(var):.2f}, rule {s(rule):.2f}; "
              f"CPU s main {tm:.2f}, rule {tr:.2f} ({tr / tm:.0f}x)", flush=True)
