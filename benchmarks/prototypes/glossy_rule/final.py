"""The final rule's runs: issue 19's 25 cases, then the held-out maps (as in holdout.py)."""
import sys
sys.argv = ["x"]
import run_all as R
R.glossc.G.update(normals=256, margin=-0.05)
R.run(R.make, ns=(16, 32, 64, 128, 256), label="final rule, 25 cases", extra=lambda: R.INFO["x"])
