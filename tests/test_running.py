"""analysis.running on synthetic histograms: a pure power law (one slope everywhere) and a
curved distribution (lognormal: the local exponent ln(x / x0) / sigma^2 + 1 rises steadily)."""

import numpy as np

from figures.analysis.running import best_decade, decade_test, running_alpha, window_alpha

EDGES = 1e-8 * 10 ** (np.arange(241) / 20)


def blocks(samples, n_blocks=10):
    return np.array([np.histogram(s, EDGES)[0] for s in np.array_split(samples, n_blocks)])


def pareto_blocks(alpha=2.8, xmin=1e-3, n=400_000, seed=1):
    rng = np.random.default_rng(seed)
    return blocks(xmin * rng.random(n) ** (-1 / (alpha - 1)))


def test_power_law_has_one_slope():
    b = pareto_blocks()
    r = running_alpha(EDGES, b, n_boot=30)
    sel = (r.x > 2e-3) & (r.x < 2e-1)
    # every quarter-decade slope within 4 of its bootstrap errors (plus 0.02) of 2.8
    assert np.all(np.abs(r.alpha[sel] - 2.8) < 4 * r.err[sel] + 0.02)
    w = window_alpha(EDGES, b, 1e-2, 1e-1, n_boot=30)
    assert abs(w.alpha - 2.8) < 3 * w.err and (w.lo, w.hi) == (1e-2, 1e-1)
    assert decade_test(EDGES, b, 1e-2, n_boot=30).holds


def test_curved_distribution_fails_the_decade_test():
    rng = np.random.default_rng(2)
    b = blocks(1e-3 * np.exp(rng.standard_normal(400_000)))  # sigma = 1: slope rises 2.3/decade
    t = decade_test(EDGES, b, 1e-3, n_boot=30)
    assert not t.holds and t.d > 1.0
    best = best_decade(EDGES, b, 1e-3, n_boot=20)
    assert best is None or not best.holds


def test_ks_tail_bootstrap_reselects_the_cut_off():
    """A power law of exponent 2.5 above 1e-3 below a lognormal body: the KS-chosen fit returns
    2.5 within its error, and the bootstrap replicates choose their own cut-offs (a spread), the
    error not smaller than the bootstrap at the full sample's fixed range."""
    from figures.analysis.errors import block_bootstrap
    from figures.analysis.fits import fit_power_law_binned
    from figures.analysis.running import ks_tail_alpha

    rng = np.random.default_rng(7)
    g = 2 / np.sqrt(2 * np.pi)
    n, x0 = 200_000, 1e-3
    n_tail = int(round(n * g / (g + 1.5)))
    body = x0 * np.exp(rng.standard_normal(4 * n))
    body = body[body < x0][: n - n_tail]
    b = blocks(np.concatenate([body, x0 * rng.random(n_tail) ** (-1 / 1.5)])[rng.permutation(n)])
    r = ks_tail_alpha(EDGES, b, n_boot=30)
    assert abs(r.fit.alpha - 2.5) < 3 * max(r.err, r.fit.alpha_err)
    assert r.n_finite == 30 and r.xmin_lo <= r.fit.xmin <= r.xmin_hi * (1 + 1e-9)
    fixed = block_bootstrap(
        b,
        lambda c: fit_power_law_binned(EDGES, c, xmin=r.fit.xmin, xmax=r.fit.xmax).alpha,
        n_boot=30,
    )
    assert r.err >= 0.8 * fixed.err
