import sys
from exp import *
from usdlightcut import cut_environment
from usdlightcut.core.cut import energy_table
from usdlightcut.core.sampling import sample_regions
import glossc as g
from usdlightcut.core.colour import BT709_LUMINANCE as BT709
from usdlightcut.core.lights import facing_fraction
for cells in (1 << 13, 1 << 15):
  for nn in (256, 512):
    g.G.update(cells=cells, normals=nn); g.DOME.clear()
    for name in ("sunset", "courtyard"):
        rgb, truth = load(name)
        g.set_dome(rgb)
        table = energy_table(rgb)
        for n in (16, 32):
            L = cut_environment(rgb, n, method="debevec2005", table=table, regions=sample_regions(table, n, "variance2009")).lights
            d = np.array([l.direction for l in L]); h = np.radians([l.angle for l in L]) / 2
            e = np.array([l.illuminance for l in L]) @ BT709
            rep = truth.evaluate(L)
            print(cells, nn, name, n, g.glossy_errors(d, h, e).round(4), [round(rep["glossy"][f"{a:g}"]["relRMS"], 4) for a in (0.2, 0.5)])
