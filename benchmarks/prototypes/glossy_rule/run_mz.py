import sys
from exp import *
from usdlightcut import cut_environment
from usdlightcut.core.cut import energy_table
from usdlightcut.core.sampling import sample_regions
import mz
mz.install()
def make_soft(rgb, n, kept):
    table = energy_table(rgb)
    return cut_environment(rgb, n, table=table, regions=sample_regions(table, n, "variance2009"), fit_targets=kept, soft=True).lights
def extra():
    n, lam, r0, ratio, k = mz.S["log"][-1]
    return f"lam {lam:.3g} r/r0 {ratio:.3f} lms {k}"
names = sys.argv[2].split(",") if len(sys.argv) > 2 and sys.argv[2] else None
ns = tuple(int(x) for x in sys.argv[3].split(",")) if len(sys.argv) > 3 else (16, 32, 64, 128, 256)
for spec in sys.argv[1].split(";"):
    eps, ratio = map(float, spec.split(","))
    mz.S.update(eps=eps, ratio=ratio)
    run(make_soft, names=names, ns=ns, label=f"morozov eps={eps} ratio={ratio}", extra=extra)
