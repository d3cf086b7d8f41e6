import sys
from exp import *
from usdlightcut import cut_environment
from usdlightcut.core.cut import energy_table
from usdlightcut.core.sampling import sample_regions
import glossc as gcm
from usdlightcut.core.colour import BT709_LUMINANCE
gcm.G["peer"] = True
gcm.install()
def make(rgb, n, kept):
    gcm.set_dome(rgb)
    table = energy_table(rgb)
    regions = sample_regions(table, n, "variance2009")
    if gcm.G.get("peer"):
        L = cut_environment(rgb, n, method="debevec2005", table=table, regions=regions).lights
        gcm.G["bar"] = gcm.glossy_errors(np.array([l.direction for l in L]), np.radians([l.angle for l in L]) / 2,
                                         np.array([l.illuminance for l in L]) @ BT709_LUMINANCE)
    return cut_environment(rgb, n, table=table, regions=sample_regions(table, n, "variance2009"), fit_targets=kept, soft=True).lights
names = sys.argv[1].split(",") if sys.argv[1] else None
ns = tuple(int(x) for x in sys.argv[2].split(",")) if len(sys.argv) > 2 else (16, 32, 64, 128, 256)
gcm.G["ratio"] = float(sys.argv[3]) if len(sys.argv) > 3 else 0.3
if len(sys.argv) > 4: gcm.G.update(cells=int(sys.argv[4]), samples=int(sys.argv[5]), normals=int(sys.argv[6]))
run(make, names=names, ns=ns, label=f"glossy-constrained prior ratio {gcm.G['ratio']}", extra=lambda: gcm.G["log"][-1])
