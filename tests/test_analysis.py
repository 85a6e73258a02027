"""The statistical analysis module (figures/analysis) on synthetic data with known answers.

Samples are drawn with fixed seeds from pure, truncated and exponentially cut-off power laws,
from exponentials and from a lognormal body joined to a power-law tail, and binned on the
simulator's logarithmic edges (20 per decade from 1e-8 to 1e4). Each test states its tolerance.
"""

import numpy as np
import pytest


from figures.analysis import (
    block_bootstrap,
    centres,
    combine,
    compare_exponential_power_law,
    density,
    fit_exponential_binned,
    fit_power_law_binned,
    fit_power_law_cutoff_binned,
    fit_power_law_samples,
    local_slope,
    log_density,
    plateau,
    rebin,
    seed_spread,
    total,
)

EDGES = 1e-8 * 10 ** (np.arange(241) / 20)
XMIN = 1e-3
N = 100_000


def pareto(rng, alpha, xmin, n):
    """p(x) ∝ x^-alpha on [xmin, inf): x = xmin U^(-1/(alpha-1))."""
    return xmin * rng.random(n) ** (-1 / (alpha - 1))


def truncated_pareto(rng, alpha, xmin, xmax, n):
    """p(x) ∝ x^-alpha on [xmin, xmax): inverse CDF."""
    q = 1 - (xmax / xmin) ** (1 - alpha)
    return xmin * (1 - q * rng.random(n)) ** (1 / (1 - alpha))


def cutoff_pareto(rng, alpha, xc, xmin, n):
    """p(x) ∝ x^-alpha exp(-x/xc) on [xmin, inf): pareto samples kept with exp(-(x-xmin)/xc)."""
    kept = []
    while sum(k.size for k in kept) < n:
        x = pareto(rng, alpha, xmin, n)
        kept.append(x[rng.random(n) < np.exp(-(x - xmin) / xc)])
    return np.concatenate(kept)[:n]


def lognormal_body_power_tail(rng, alpha, x0, n):
    """Lognormal (median x0, sigma 1) below x0 joined continuously to x^-alpha above x0.

    Continuity of the density at x0 fixes the tail fraction q: (1 - q) phi(x0) / Phi(x0) =
    q (alpha - 1) / x0 with phi(x0) / Phi(x0) = 2 / (x0 sqrt(2 pi))."""
    g = 2 / np.sqrt(2 * np.pi)
    n_tail = int(round(n * g / (g + alpha - 1)))
    body = np.empty(0)
    while body.size < n - n_tail:
        b = x0 * np.exp(rng.standard_normal(n))
        body = np.concatenate([body, b[b < x0]])
    return np.concatenate([body[: n - n_tail], pareto(rng, alpha, x0, n_tail)])


def hist(x, edges=EDGES):
    """Counts of the samples x in the bins."""
    return np.histogram(x, edges)[0]


def expected_power_law_counts(alpha, xmin, n, edges=EDGES):
    """n P_k for p(x) ∝ x^-alpha on [xmin, inf): P_k = s_k - s_k+1, s_k = (e_k / xmin)^(1 - alpha)
    (s_k = 1 below xmin)."""
    s = np.clip(edges / xmin, 1, None) ** (1 - alpha)
    return n * (s[:-1] - s[1:])


# Binning.


def test_centres_are_geometric():
    expected = 1e-8 * 10 ** ((np.arange(240) + 0.5) / 20)
    np.testing.assert_allclose(centres(EDGES), expected, rtol=1e-12)


def test_density_integrates_to_one():
    c = np.random.default_rng(0).poisson(50, EDGES.size - 1)
    w = np.diff(EDGES)
    assert abs(np.sum(density(EDGES, c) * w) - 1) < 1e-12
    x, d, err = log_density(EDGES, c, underflow=123, overflow=45)
    n = c.sum() + 168
    assert abs(np.sum(d * w) + 168 / n - 1) < 1e-12
    np.testing.assert_allclose(err, np.sqrt(c) / (w * n), rtol=1e-12)
    np.testing.assert_allclose(x, centres(EDGES), rtol=1e-12)


def test_rebin_preserves_totals():
    blocks = np.random.default_rng(1).poisson(3, (10, EDGES.size - 1))
    e, c = rebin(EDGES, blocks, 7)
    assert c.shape == (10, 35)
    np.testing.assert_array_equal(c.sum(axis=1), blocks.sum(axis=1))
    np.testing.assert_array_equal(total(c, 5, 6), blocks.sum(axis=1) + 11)
    np.testing.assert_array_equal(e, np.append(EDGES[::7], EDGES[-1]))
    np.testing.assert_array_equal(c[:, -1], blocks[:, -2:].sum(axis=1))


# Power law from raw samples.


@pytest.mark.parametrize("alpha", [1.5, 2.85, 4.0])
def test_samples_recover_alpha(alpha):
    """alpha within 3 standard errors and within 0.03, with xmin known."""
    x = pareto(np.random.default_rng([10, round(100 * alpha)]), alpha, XMIN, N)
    f = fit_power_law_samples(x, xmin=XMIN)
    assert abs(f.alpha - alpha) < 3 * f.alpha_err
    assert abs(f.alpha - alpha) < 0.03
    assert f.n_tail == N


@pytest.mark.parametrize("alpha", [1.5, 2.85, 4.0])
def test_alpha_err_matches_spread_over_repeats(alpha):
    """Over 20 samples of 1e5, the spread of alpha agrees with the mean alpha_err within a
    factor 1.5, for the sample MLE and for the binned MLE on the simulator's bins."""
    rng = np.random.default_rng([20, round(100 * alpha)])
    raw, binned = [], []
    for _ in range(20):
        x = pareto(rng, alpha, XMIN, N)
        raw.append(fit_power_law_samples(x, xmin=XMIN))
        binned.append(fit_power_law_binned(EDGES, hist(x), xmin=XMIN))
    for fits in (raw, binned):
        ratio = np.std([f.alpha for f in fits], ddof=1) / np.mean([f.alpha_err for f in fits])
        assert 1 / 1.5 < ratio < 1.5


@pytest.mark.parametrize("alpha", [1.5, 2.85, 4.0])
def test_binned_recovers_alpha(alpha):
    """Binned MLE on 20 bins per decade: alpha within 3 standard errors and within 0.03; its
    error within 5% of the sample MLE's (binning loses little information); and the two
    estimates on the same samples within 3 standard errors of their difference,
    sqrt(alpha_err^2 - raw alpha_err^2) (Hausman: the sample MLE is efficient)."""
    x = pareto(np.random.default_rng([30, round(100 * alpha)]), alpha, XMIN, N)
    f = fit_power_law_binned(EDGES, hist(x), xmin=XMIN)
    raw = fit_power_law_samples(x, xmin=XMIN)
    assert abs(f.alpha - alpha) < 3 * f.alpha_err
    assert abs(f.alpha - alpha) < 0.03
    assert abs(f.alpha_err / raw.alpha_err - 1) < 0.05
    assert abs(f.alpha - raw.alpha) < 3 * np.sqrt(f.alpha_err**2 - raw.alpha_err**2)
    assert f.xmin == pytest.approx(XMIN, rel=1e-9)


def test_xmin_scan_finds_start_of_tail():
    """Lognormal body below x0 = 1e-2, x^-2.85 above: the KS scan puts xmin within a factor 3
    of x0 and alpha within 0.05 of 2.85, from samples and from bins."""
    alpha, x0 = 2.85, 1e-2
    x = lognormal_body_power_tail(np.random.default_rng(40), alpha, x0, N)
    for f in (fit_power_law_samples(x), fit_power_law_binned(EDGES, hist(x))):
        assert x0 / 3 < f.xmin < 3 * x0
        assert abs(f.alpha - alpha) < 0.05
        assert f.n_tail >= 50


def test_truncation_matters():
    """x^-1.5 on [1e-3, 1e-1): the truncated fits (samples with xmax, bins with the default
    xmax) recover alpha within 3 standard errors; the untruncated estimator is biased by more
    than 0.1 (its expectation is 1 + 1/<ln(x/xmin)> = 1.672)."""
    alpha, xmax = 1.5, 1e-1
    x = truncated_pareto(np.random.default_rng(50), alpha, XMIN, xmax, N)
    trunc = fit_power_law_samples(x, xmin=XMIN, xmax=xmax)
    binned = fit_power_law_binned(EDGES, hist(x), xmin=XMIN)
    untrunc = fit_power_law_samples(x, xmin=XMIN)
    assert abs(trunc.alpha - alpha) < 3 * trunc.alpha_err
    assert abs(binned.alpha - alpha) < 3 * binned.alpha_err
    assert binned.xmax == pytest.approx(xmax, rel=1e-9)
    assert untrunc.alpha - alpha > 0.1
    assert untrunc.alpha - alpha > 10 * trunc.alpha_err


@pytest.mark.parametrize("alpha, xc", [(1.5, 1.0), (2.85, 0.03)])
def test_cutoff_fit_recovers_alpha_and_xc(alpha, xc):
    """x^-alpha exp(-x/xc) from xmin = 1e-3: alpha and xc within 3 standard errors."""
    x = cutoff_pareto(np.random.default_rng([60, round(100 * alpha)]), alpha, xc, XMIN, N)
    f = fit_power_law_cutoff_binned(EDGES, hist(x), XMIN)
    assert abs(f.alpha - alpha) < 3 * f.alpha_err
    assert abs(f.xc - xc) < 3 * f.xc_err


def test_cutoff_fit_on_pure_power_law():
    """Without a cut-off in the data, 1/xc is consistent with 0 within 3 standard errors, and
    alpha agrees with the pure power-law fit (the nested model) within 3 standard errors of
    the difference, sqrt(alpha_err^2 - pure alpha_err^2) (Hausman)."""
    x = pareto(np.random.default_rng(70), 2.85, XMIN, N)
    f = fit_power_law_cutoff_binned(EDGES, hist(x), XMIN)
    pure = fit_power_law_binned(EDGES, hist(x), xmin=XMIN)
    assert abs(1 / f.xc) < 3 * f.xc_err / f.xc**2
    assert abs(f.alpha - pure.alpha) < 3 * np.sqrt(f.alpha_err**2 - pure.alpha_err**2)


# Exponentials and the likelihood-ratio test.


@pytest.mark.parametrize("edges", [EDGES, np.linspace(0, 40, 401)], ids=["log", "linear"])
def test_exponential_recovers_scale(edges):
    """exp(-x/2): scale within 3 standard errors, on log and on linear bins; the error within
    5% of the sample MLE's, scale / sqrt(n)."""
    x = np.random.default_rng(80).exponential(2.0, N)
    f = fit_exponential_binned(edges, hist(x, edges))
    assert abs(f.scale - 2.0) < 3 * f.scale_err
    assert abs(f.scale_err / (f.scale / np.sqrt(N)) - 1) < 0.05
    assert f.n == N


def test_comparison_prefers_exponential_for_exponential_data():
    x = np.random.default_rng(90).exponential(1.0, N)
    r = compare_exponential_power_law(EDGES, hist(x), 0.1)
    assert r.preferred == "exponential" and r.R > 0 and r.p < 0.01


def test_comparison_prefers_power_law_for_power_law_data():
    x = pareto(np.random.default_rng(91), 2.85, XMIN, N)
    r = compare_exponential_power_law(EDGES, hist(x), XMIN)
    assert r.preferred == "power law" and r.R < 0 and r.p < 0.01


# Plateau and running exponent.


def test_plateau_flat_only_with_true_exponent():
    """x^-2.85 compensated over [1e-3, 1e-1]: flat with 2.85; with 2.85 -+ 0.3 not flat, the
    slope within 3 standard errors of -+0.3."""
    c = hist(pareto(np.random.default_rng(100), 2.85, XMIN, N))
    assert plateau(EDGES, c, 2.85, XMIN, 1e-1).flat
    for shift in (-0.3, 0.3):
        p = plateau(EDGES, c, 2.85 + shift, XMIN, 1e-1)
        assert not p.flat
        assert abs(p.slope - shift) < 3 * p.slope_err


def test_local_slope_of_exact_power_law():
    """Noise-free counts of x^-2.85: d ln density / d ln x = -2.85 to 1e-9 in every window
    inside the tail; nan where a window holds fewer than 3 non-empty bins."""
    s = local_slope(EDGES, expected_power_law_counts(2.85, XMIN, N), window=5)
    inside = s.x > 3 * XMIN
    np.testing.assert_allclose(s.slope[inside], -2.85, atol=1e-9)
    assert np.all(np.isnan(s.slope[s.x < XMIN / 2]))
    with pytest.raises(ValueError, match="odd integer"):
        local_slope(EDGES, expected_power_law_counts(2.85, XMIN, N), window=4)


# Error bars.


def block_counts(seed, alpha=2.85, blocks=10, per_block=10_000):
    """Independent Poisson counts per block around the expected counts of x^-alpha."""
    rng = np.random.default_rng(seed)
    return rng.poisson(expected_power_law_counts(alpha, XMIN, per_block), (blocks, EDGES.size - 1))


def fitted_alpha(c):
    """The statistic bootstrapped: alpha of the binned fit from xmin = 1e-3."""
    return fit_power_law_binned(EDGES, c, xmin=XMIN).alpha


def test_block_bootstrap_matches_fit_error():
    """10 independent Poisson blocks: the bootstrap std of alpha is within a factor 2 of the
    fit's alpha_err, every replica is finite, and the value is the fit of the summed blocks."""
    b = block_counts(110)
    fit = fit_power_law_binned(EDGES, b.sum(axis=0), xmin=XMIN)
    value, err, n_finite = block_bootstrap(b, fitted_alpha, n_boot=200, seed=0)
    assert value == fit.alpha
    assert 0.5 < err / fit.alpha_err < 2
    assert n_finite == 200


def test_block_bootstrap_is_deterministic():
    b = block_counts(111)
    first = block_bootstrap(b, fitted_alpha, n_boot=50, seed=3)
    assert block_bootstrap(b, fitted_alpha, n_boot=50, seed=3) == first
    assert block_bootstrap(b, fitted_alpha, n_boot=50, seed=4).err != first.err


def test_block_bootstrap_counts_failed_replicas():
    """A statistic that raises ValueError on some replicas: those are not counted as finite."""
    b = np.zeros((4, 3))
    b[0, 0] = 1

    def first_bin(c):
        if c[0] == 0:
            raise ValueError("empty")
        return c[0]

    r = block_bootstrap(b, first_bin, n_boot=400, seed=0)
    assert r.value == 1
    assert 0 < r.n_finite < 400
    assert abs(r.n_finite / 400 - (1 - 0.75**4)) < 0.1


def test_seed_spread():
    mean, err = seed_spread([2.7, 2.8, 2.9, 3.0])
    assert mean == pytest.approx(2.85, abs=1e-12)
    assert err == pytest.approx(np.std([2.7, 2.8, 2.9, 3.0], ddof=1) / 2, rel=1e-12)
    assert np.isnan(seed_spread([2.8]).err)


def test_combine():
    mean, err = combine([(1.0, 1.0), (4.0, 2.0)])
    assert mean == pytest.approx((1 + 4 / 4) / (1 + 1 / 4), rel=1e-12)
    assert err == pytest.approx(1 / np.sqrt(1.25), rel=1e-12)


# Invalid input.


def fits_on(edges, counts):
    return [
        lambda: fit_power_law_binned(edges, counts, xmin=XMIN),
        lambda: fit_power_law_cutoff_binned(edges, counts, XMIN),
        lambda: fit_exponential_binned(edges, counts, xmin=XMIN),
        lambda: compare_exponential_power_law(edges, counts, XMIN),
        lambda: plateau(edges, counts, 2.0, XMIN, 1e-1),
        lambda: density(edges, counts),
    ]


@pytest.mark.parametrize(
    "counts, message",
    [
        (np.zeros(EDGES.size - 1), "all zero"),
        (np.array([]), "empty"),
        (-np.ones(EDGES.size - 1), "non-negative"),
    ],
    ids=["zero", "empty", "negative"],
)
def test_bad_counts_raise(counts, message):
    for call in fits_on(EDGES, counts):
        with pytest.raises(ValueError, match=message):
            call()


def test_edges_not_increasing_raise():
    bad = EDGES.copy()
    bad[100], bad[101] = bad[101], bad[100]
    for call in fits_on(bad, np.ones(EDGES.size - 1)):
        with pytest.raises(ValueError, match="strictly increasing"):
            call()


def test_xmin_above_data_raises():
    c = hist(pareto(np.random.default_rng(120), 2.85, XMIN, 1000))
    c[EDGES[1:] > 1] = 0
    for call in (
        lambda: fit_power_law_binned(EDGES, c, xmin=10.0),
        lambda: fit_power_law_cutoff_binned(EDGES, c, 10.0),
        lambda: fit_exponential_binned(EDGES, c, xmin=10.0),
        lambda: compare_exponential_power_law(EDGES, c, 10.0),
    ):
        with pytest.raises(ValueError, match="above every non-empty bin"):
            call()


def test_bad_samples_raise():
    with pytest.raises(ValueError, match="no samples"):
        fit_power_law_samples(np.array([]))
    with pytest.raises(ValueError, match="positive"):
        fit_power_law_samples(np.array([1.0, -2.0, 3.0]))
    with pytest.raises(ValueError, match="no samples in"):
        fit_power_law_samples(np.array([1.0, 2.0, 3.0]), xmin=5.0)
    with pytest.raises(ValueError, match="min_tail"):
        fit_power_law_samples(np.array([1.0, 2.0, 3.0]))


# The impulse cut-off rule (published.IMPULSE_CUTOFF_RULE, figures/checks_collisions.tail_start).

IMPULSE_EDGES = 1e-8 * 10 ** (np.arange(201) / 20)


def body_then_exponential(rng, j0, scale, n):
    """Density ∝ J^2 on [0, j0) joined continuously to ∝ exp(-(J - j0)/scale) above j0."""
    n_body = rng.binomial(n, j0 / 3 / (j0 / 3 + scale))
    return np.concatenate(
        [j0 * rng.random(n_body) ** (1 / 3), j0 + rng.exponential(scale, n - n_body)]
    )


@pytest.mark.parametrize("j0", [0.3, 0.5, 1.0])
def test_tail_start_finds_the_start_of_the_exponential(j0):
    from figures import checks_collisions as cc

    c = hist(body_then_exponential(np.random.default_rng(3), j0, 0.2, 200_000), IMPULSE_EDGES)
    (k, ex, _), _, how = cc.tail_start(IMPULSE_EDGES, c)
    # the first edge at or above j0 (20 per decade), and the tail's scale within 3 errors
    first = IMPULSE_EDGES[np.searchsorted(IMPULSE_EDGES, j0 * (1 - 1e-9))]
    assert how == "ks_test" and IMPULSE_EDGES[k] == pytest.approx(first)
    assert abs(ex.scale - 0.2) < 3 * ex.scale_err


def test_tail_start_of_a_pure_exponential_is_its_lowest_edge():
    from figures import checks_collisions as cc

    c = hist(np.random.default_rng(4).exponential(0.2, 100_000), IMPULSE_EDGES)
    (k, ex, _), mode, how = cc.tail_start(IMPULSE_EDGES, c)
    assert how == "ks_test" and c[k:].sum() / c.sum() > 0.999
    assert abs(ex.scale - 0.2) < 3 * ex.scale_err


def test_window_fit_without_blocks_gives_the_asymptotic_error():
    from figures import checks_collisions as cc

    rng = np.random.default_rng(5)
    x = pareto(rng, 2.5, 1e-3, 200_000)
    w1 = cc.window_or_fit(EDGES, hist(x), (1e-2, 1e-1))
    wb = cc.window_or_fit(EDGES, np.array([hist(s) for s in np.array_split(x, 10)]), (1e-2, 1e-1))
    assert w1["err_from"] == "asymptotic" and wb["err_from"] == "blocks"
    for w in (w1, wb):
        assert abs(w["alpha"] - 2.5) < 3 * w["alpha_err"] and (w["lo"], w["hi"]) == (1e-2, 1e-1)


def test_whole_distribution_judgement():
    """checks_collisions.judge_whole: an exponential sample is judged exponential with its
    scale; a power law of exponent 2.5 above 1e-3 is judged a power law with alpha = 2.5."""
    from figures import checks_collisions as cc

    rng = np.random.default_rng(6)
    ex = cc.judge_whole(EDGES, hist(rng.exponential(0.04, 100_000)))
    assert ex["preferred"] == "exponential" and abs(ex["scale"] - 0.04) < 3 * ex["scale_err"]
    pl = cc.judge_whole(EDGES, hist(pareto(rng, 2.5, 1e-3, 100_000)))
    assert pl["preferred"] == "power law"
    assert abs(pl["alpha_whole"] - 2.5) < 3 * pl["alpha_whole_err"] + 0.02


def test_sweep_slopes_of_a_two_thirds_law():
    """checks_profiles.sweep_slopes: points on dv = 0.3 |v_y|^(2/3) with 1% noise and their
    errors: the all-points slope is 2/3 within its error, each neighbour slope within 3 of its
    errors, and the range spanned is that of the points."""
    from figures import checks_profiles as cp

    rng = np.random.default_rng(8)
    vy = np.array([0.26, 0.5, 0.9, 1.3, 1.7, 2.1])
    err = 0.01 * 0.3 * vy ** (2 / 3)
    dv = 0.3 * vy ** (2 / 3) + err * rng.standard_normal(vy.size)
    r = cp.sweep_slopes(vy[::-1], dv[::-1], err[::-1])
    assert r["weighted"] and r["points"] == 6
    assert (r["vy_min"], r["vy_max"]) == pytest.approx((0.26, 2.1))
    assert abs(r["slope"] - 2 / 3) < 3 * r["slope_err"]
    nb, nb_err = np.array(r["neighbour_slopes"]), np.array(r["neighbour_slope_errs"])
    assert nb.size == 5 and np.all(np.abs(nb - 2 / 3) < 3 * nb_err)
    u = cp.sweep_slopes(vy, dv)
    assert not u["weighted"] and abs(u["slope"] - 2 / 3) < 3 * u["slope_err"] + 1e-3


def test_measured_is_read_by_name_and_written_as_a_pair():
    from figures.analysis import Measured
    from figures.measure import clean

    m = Measured(2.81, 0.06)
    value, err = m
    assert (m.value, m.err) == (value, err) == (2.81, 0.06) and m.measured
    assert not Measured().measured
    with pytest.raises(TypeError):
        m[0]  # noqa: B018 -- by name, not by index
    assert clean({"a": m, "b": Measured(1.0)}) == {"a": [2.81, 0.06], "b": [1.0, None]}
