"""The sieve reflects the fraction p of the grains that reach it, in every committed long run
(paper/data/): the reflected fraction f = hits / (hits + sieve_transmitted) of the bottom face,
with standard score z = (f - p) / sqrt(p (1 - p) / n) over the n arrivals of the measured time.

Many runs are checked at once, so the bound on each |z| allows for their number: at a
family-wise level of 1% (Bonferroni), |z| < Phi^-1(1 - 0.005 / n_runs) (3.45 for 18 runs); and
the runs together must not lean: |sum z| / sqrt(n_runs) < 3. docs/model.md ("The sieve and
re-entry") records the replicate runs that showed the committed lean (mean z = -0.5) to be
chance.
"""
import glob
import math
import os
import tomllib

import h5py
import pytest
from scipy.stats import norm

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FILES = sorted(glob.glob(os.path.join(ROOT, "paper", "data", "*.h5")))
LEVEL = 0.01


def score(path):
    """(p, arrivals, reflected fraction, z) of one run's sieve."""
    with h5py.File(path, "r") as f:
        scene = tomllib.loads(f.attrs.get("scene", f["run"].attrs.get("scene", "")))
        b = f["faces/bottom"].attrs
        hits, through = int(b["hits"]), int(b["sieve_transmitted"])
    p = float(scene["walls"]["bottom"]["p"])
    n = hits + through
    frac = hits / n
    return p, n, frac, (frac - p) / math.sqrt(p * (1 - p) / n)


def test_there_are_committed_sieve_runs():
    assert len(FILES) >= 10


@pytest.mark.parametrize("path", FILES, ids=[os.path.basename(f) for f in FILES])
def test_reflected_fraction_is_p(path):
    p, n, frac, z = score(path)
    bound = norm.ppf(1 - LEVEL / 2 / len(FILES))
    assert n > 1000, f"{n} arrivals"
    assert abs(z) < bound, f"p = {p}: reflected {frac:.5f} of {n}, z = {z:.2f} (bound {bound:.2f})"


def test_runs_together_do_not_lean():
    zs = [score(f)[3] for f in FILES]
    combined = sum(zs) / math.sqrt(len(zs))
    assert abs(combined) < 3.0, f"combined z = {combined:.2f} over {len(zs)} runs"
