"""The exponent of a curved histogram as a function of where it is read: the running slope
alpha(x) with an error band from time blocks and seeds, the exponent over a fixed window, and a
test of whether one slope fits a whole decade.

Blocks: counts (B, n), the time blocks of every seed stacked; errors are the bootstrap standard
deviation over the blocks (analysis.errors.block_bootstrap), which keeps the correlations within
a block that the Poisson error (alpha - 1)/sqrt(n) ignores.
"""
import warnings
from typing import NamedTuple

import numpy as np

from .errors import block_bootstrap
from .fits import fit_power_law_binned
from .slopes import local_slope


class RunningAlpha(NamedTuple):
    """alpha(x) = -d ln N / d ln x at the window centres x, with its block-bootstrap error."""

    x: np.ndarray
    alpha: np.ndarray
    err: np.ndarray


class WindowAlpha(NamedTuple):
    """Binned MLE exponent on [lo, hi] (bin edges inside the asked window) and its error."""

    alpha: float
    err: float
    lo: float
    hi: float
    n: float


class KSTailAlpha(NamedTuple):
    """KS-chosen power-law tail of the summed blocks (fit: fits.PowerLawFit) with the bootstrap
    error over blocks when each replicate chooses its own lower cut-off; xmin_lo, xmin_hi: the
    16th and 84th percentiles of the replicates' cut-offs, n_finite the replicates that fitted."""

    fit: object
    err: float
    xmin_lo: float
    xmin_hi: float
    n_finite: int


class DecadeTest(NamedTuple):
    """One slope over [lo, 10 lo]? d = alpha(upper half decade) - alpha(lower half), its error;
    holds when |d| < 2 err."""

    lo: float
    alpha_lower: float
    alpha_upper: float
    d: float
    err: float
    holds: bool


def running_alpha(edges, blocks, window=5, n_boot=100, seed=0):
    """alpha(x) from the local slope over `window` bins (5 bins = a quarter decade at 20 per
    decade) of the summed blocks; err: bootstrap over blocks of the same local slope."""
    blocks = np.asarray(blocks, float)
    ls = local_slope(edges, blocks.sum(axis=0), window=window)
    rng = np.random.default_rng(seed)
    reps = np.array(
        [
            local_slope(
                edges, blocks[rng.integers(0, len(blocks), len(blocks))].sum(axis=0), window=window
            ).slope
            for _ in range(n_boot)
        ]
    )
    with warnings.catch_warnings(), np.errstate(invalid="ignore"):
        warnings.simplefilter("ignore", RuntimeWarning)
        err = np.nanstd(reps, axis=0, ddof=1)
    err = np.where(np.sum(np.isfinite(reps), axis=0) >= 2, err, np.nan)
    return RunningAlpha(ls.x, -ls.slope, err)


def window_alpha(edges, blocks, lo, hi, n_boot=100):
    """Binned MLE of N(x) ∝ x^-alpha truncated to the whole bins inside [lo, hi]; err: the larger
    of the fit's error and the block bootstrap."""
    blocks = np.asarray(blocks, float)
    e = np.asarray(edges, float)
    a = e[np.searchsorted(e, lo * (1 - 1e-9))]
    b = e[np.searchsorted(e, hi * (1 + 1e-9)) - 1]

    def alpha(c):
        return fit_power_law_binned(edges, c, xmin=a, xmax=b).alpha

    fit = fit_power_law_binned(edges, blocks.sum(axis=0), xmin=a, xmax=b)
    boot = block_bootstrap(blocks, alpha, n_boot=n_boot)
    err = max(fit.alpha_err, boot.err if np.isfinite(boot.err) else 0.0)
    return WindowAlpha(float(fit.alpha), float(err), float(a), float(b), float(fit.n_tail))


def decade_test(edges, blocks, lo, n_boot=100, seed=0):
    """Fits the half decades [lo, lo sqrt10] and [lo sqrt10, 10 lo] separately; the change
    d = alpha_upper - alpha_lower and its bootstrap error over blocks (both halves from the same
    replica, so their correlation is kept)."""
    blocks = np.asarray(blocks, float)
    mid, hi = lo * np.sqrt(10.0), lo * 10.0

    def change(c):
        lower = fit_power_law_binned(edges, c, xmin=lo, xmax=mid).alpha
        return fit_power_law_binned(edges, c, xmin=mid, xmax=hi).alpha - lower

    total = blocks.sum(axis=0)
    a_lo = fit_power_law_binned(edges, total, xmin=lo, xmax=mid).alpha
    a_hi = fit_power_law_binned(edges, total, xmin=mid, xmax=hi).alpha
    boot = block_bootstrap(blocks, change, n_boot=n_boot, seed=seed)
    d = a_hi - a_lo
    return DecadeTest(
        float(lo),
        float(a_lo),
        float(a_hi),
        float(d),
        float(boot.err),
        bool(np.isfinite(boot.err) and abs(d) < 2 * boot.err),
    )


def best_decade(edges, blocks, start, max_err=0.1, n_boot=50):
    """Scans the decades [e_k, 10 e_k] over the bin edges e_k >= start and returns the
    DecadeTest with the smallest |d| / err among those whose err <= max_err (a test that could see
    a change of the size of the published error bar), or None if none is that precise."""
    e = np.asarray(edges, float)
    best = None
    for lo in e[(e >= start) & (e * 10 <= e[-1])]:
        try:
            t = decade_test(edges, blocks, lo, n_boot=n_boot)
        except ValueError:
            break
        if not np.isfinite(t.err) or t.err > max_err:
            break
        if best is None or abs(t.d) / t.err < abs(best.d) / best.err:
            best = t
    return best


def ks_tail_alpha(edges, blocks, min_tail=200, n_boot=100, seed=0):
    """Binned MLE power law with the lower cut-off chosen by the KS distance (fits.
    fit_power_law_binned, xmin=None) on the summed blocks; its error is the block bootstrap in
    which every replicate re-selects its own cut-off (and upper end), so the error includes the
    uncertainty of the fit range, which a bootstrap at the full sample's range leaves out."""
    blocks = np.asarray(blocks, float)
    fit = fit_power_law_binned(edges, blocks.sum(axis=0), min_tail=min_tail)
    xmins = []

    def alpha(c):
        f = fit_power_law_binned(edges, c, min_tail=min_tail)
        xmins.append(f.xmin)
        return f.alpha

    boot = block_bootstrap(blocks, alpha, n_boot=n_boot, seed=seed)
    reps = np.array(xmins[1:]) if len(xmins) > 1 else np.array([fit.xmin])
    return KSTailAlpha(
        fit,
        float(boot.err),
        float(np.percentile(reps, 16)),
        float(np.percentile(reps, 84)),
        int(boot.n_finite),
    )
