"""Markdown tables from the runs' logs."""
import re, sys
FULL = {"courty": "courtyard", "studio": "studio", "sunset": "sunset", "sun_sk": "sun_sky", "softbo": "softbox_studio"}
def term(rest):
    m = re.search(r"G2 (?:(\S+) )?kappa (\S+)", rest)
    if m:
        return f"glossy rows κ = {m.group(2)}, {m.group(1) or 'variance2009'} regions"
    m = re.search(r"prior lam (\S+) fits (\d+)", rest)
    return f"prior λ = {m.group(1)} ({m.group(2)} fit{'s' if m.group(2) != '1' else ''})"
def main25(path):
    print("| map | N | diffuse % (× main's) | glossy α=0.2 % vs min of cuts (margin) | glossy α=0.5 % vs min (margin) | term chosen | met |")
    print("|---|---|---|---|---|---|---|")
    for line in open(path):
        m = re.match(r"(\w+)\s+(\d+)\s+d ([0-9.]+) \(([0-9.]+)x\)\s+g0.2 ([0-9.]+) vs ([0-9.]+) \(([-+0-9.]+)se\)\s+g0.5 ([0-9.]+) vs ([0-9.]+) \(([-+0-9.]+)se\)\s+(.*)", line)
        if not m:
            continue
        g = m.groups()
        ok = "no" if "FAIL" in line else "yes"
        print(f"| {FULL[g[0]]} | {g[1]} | {g[2]} ({g[3]}×) | {g[4]} vs {g[5]} ({g[6].replace('-', '−')} SE) | {g[7]} vs {g[8]} ({g[9].replace('-', '−')} SE) | {term(g[10])} | {ok} |")
def holdout(path):
    print("| map | N | diffuse % vs main's (×) | glossy α=0.2 % vs min of cuts (margin); main's | glossy α=0.5 % vs min (margin); main's | term chosen | CPU s | met |")
    print("|---|---|---|---|---|---|---|---|")
    for line in open(path):
        m = re.match(r"(\S+)\s+(\d+)\s+d ([0-9.]+) vs main ([0-9.]+) \(([0-9.]+)x\)\s+g0.2 ([0-9.]+) vs ([0-9.]+) \(([-+0-9.]+)se\) main ([0-9.]+)\s+g0.5 ([0-9.]+) vs ([0-9.]+) \(([-+0-9.]+)se\) main ([0-9.]+)\s+([0-9.]+)s\s+(.*)", line)
        if not m:
            continue
        g = m.groups()
        ok = "no" if "FAIL" in line else "yes"
        print(f"| {g[0]} | {g[1]} | {g[2]} vs {g[3]} ({g[4]}×) | {g[5]} vs {g[6]} ({g[7].replace('-', '−')} SE); {g[8]} | {g[9]} vs {g[10]} ({g[11].replace('-', '−')} SE); {g[12]} | {term(g[14])} | {g[13]} | {ok} |")
{"25": main25, "holdout": holdout}[sys.argv[1]](sys.argv[2])
