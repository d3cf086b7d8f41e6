"""Maps the rule was not designed on: the shared HDRIs turned about the pole by a non-grid fraction (the cuts'
regions all differ) and bench_cut's synthetic sun/sky/noisy ground. Main's default, both peers, the rule."""
import os, sys, time
from pathlib import Path
import numpy as np
import run_all as R
from run_all import fit, ORIG, cut_environment, energy_table, sample_regions, gf, BT709_LUMINANCE
from usdlightcut.texture import load_texture
sys.path.insert(0, str(Path(__file__).resolve().parents[2]))
from bench_cut import synthetic_map
TR = Path(os.environ.get("GLOSSY_HOLDOUT_TRUTHS", "/tmp/glossy8/truths")); TR.mkdir(parents=True, exist_ok=True)

def maps():
    for name, turn in (("courtyard", 0.37), ("studio", 0.23), ("sunset", 0.61)):
        rgb = load_texture(gf.MAPS[name]).rgb
        yield f"{name}-turn{turn}", np.ascontiguousarray(np.roll(rgb, int(turn * rgb.shape[1]) + 1, axis=1))
    yield "synthetic", synthetic_map(1024)

