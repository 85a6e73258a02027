"""Maximum-likelihood fits of power laws and exponentials to samples and to binned counts.

Power law p(x) ∝ x^-alpha on [xmin, xmax): in v = ln(x / xmin) it is the exponential density
∝ e^(-b v) with b = alpha - 1 on [0, r], r = ln(xmax / xmin); the exponential p(x) ∝ e^(-x/scale)
is the same density with v = x - xmin, b = 1 / scale, r = xmax - xmin. Both fits therefore share
one estimator of the rate b of a truncated exponential, from samples (Clauset, Shalizi & Newman
2009) or from bins (Virkar & Clauset 2014). Binned fits use the bins whose edges lie in
[xmin, xmax]; a given xmin is moved up, a given xmax down, to the nearest bin edge.
"""
from dataclasses import dataclass

import numpy as np
from scipy import optimize, special

from .binning import as_counts, as_edges, centres

EDGE_RTOL = 1e-9
N_CANDIDATES = 100
SUB_WIDTH = 0.02
NEWTON_TOL = 1e-6
GAUSS_X, GAUSS_W = np.polynomial.legendre.leggauss(4)


@dataclass(frozen=True)
class PowerLawFit:
    """alpha +- alpha_err on [xmin, xmax); ks: Kolmogorov-Smirnov distance of the fit there;
    n_tail: samples or counts in [xmin, xmax); n_total: all samples or counts passed."""

    alpha: float
    alpha_err: float
    xmin: float
    xmax: float
    ks: float
    n_tail: float
    n_total: float


@dataclass(frozen=True)
class CutoffPowerLawFit:
    """p(x) ∝ x^-alpha exp(-x / xc) on [xmin, xmax]; loglik = sum_k c_k ln P_k. xc < 0 is a
    rising exponential factor (no cut-off in range)."""

    alpha: float
    alpha_err: float
    xc: float
    xc_err: float
    loglik: float
    xmin: float
    xmax: float
    n_tail: float


@dataclass(frozen=True)
class ExponentialFit:
    """p(x) ∝ exp(-x / scale) on [xmin, xmax]; loglik = sum_k c_k ln P_k; n counts in range."""

    scale: float
    scale_err: float
    loglik: float
    n: float
    xmin: float
    xmax: float


@dataclass(frozen=True)
class Comparison:
    """Vuong test: R = sum of log-likelihood differences (exponential - power law), z its
    normalised form, p the two-sided p-value, preferred the model favoured at p < 0.1."""

    R: float
    z: float
    p: float
    preferred: str


# Truncated exponential e^(-b v) on [0, d]: mass, mean, variance, stable for every real b.


def _log_exprel(z):
    """ln((e^z - 1) / z), with value 0 at z = 0."""
    z = np.asarray(z, dtype=float)
    big = z > 1
    with np.errstate(divide="ignore"):
        small = np.log(special.exprel(np.where(big, 0.0, z)))
        large = np.where(big, z, 1.0)
        large = large + np.log(-np.expm1(-large)) - np.log(large)
    return np.where(big, large, small)


def _log_mass(b, d):
    """ln ∫_0^d e^(-b v) dv = ln d + ln exprel(-b d)."""
    with np.errstate(divide="ignore"):
        return np.log(d) + _log_exprel(-b * np.asarray(d, dtype=float))


def _mean(b, d):
    """<v> = 1/b - d / (e^(b d) - 1); series d (1/2 - x/12 + x^3/720) for |x = b d| < 1e-2."""
    b = np.asarray(b, dtype=float)
    x = b * np.asarray(d, dtype=float)
    with np.errstate(over="ignore", divide="ignore", invalid="ignore"):
        exact = 1.0 / b - d / np.expm1(x)
    return np.where(np.abs(x) < 1e-2, d * (0.5 - x / 12 + x**3 / 720), exact)


def _var(b, d):
    """Var v = 1/b^2 - d^2 / (4 sinh^2(b d / 2)); series d^2 (1/12 - x^2/720 + x^4/30240)."""
    b = np.asarray(b, dtype=float)
    x = b * np.asarray(d, dtype=float)
    with np.errstate(over="ignore", divide="ignore", invalid="ignore"):
        exact = 1.0 / b**2 - (d / (2 * np.sinh(x / 2))) ** 2
    return np.where(np.abs(x) < 1e-2, d**2 * (1 / 12 - x**2 / 720 + x**4 / 30240), exact)


def _rate_samples(v, r):
    """MLE of b from samples v in [0, r] and the Fisher information n Var_b(v).

    r = inf: b = n / sum v. Finite r: root of <v>_b = mean(v); <v>_b falls from r to 0, and
    the root lies in [-1 / (r - mean), 1 / mean]."""
    n, m = v.size, v.mean()
    if m <= 0:
        raise ValueError("all samples equal xmin: the exponent is not finite")
    if np.isinf(r):
        b = 1.0 / m
        return b, n / b**2
    b = optimize.brentq(lambda b: _mean(b, r) - m, -1.0 / (r - m), 1.0 / m, xtol=1e-13)
    return b, n * _var(b, r)


def _cdf(b, v, r):
    """F(v) = ∫_0^v e^(-b s) ds / ∫_0^r e^(-b s) ds (r = inf allowed, b > 0 then)."""
    if np.isinf(r):
        return -np.expm1(-b * v)
    return np.exp(_log_mass(b, v) - _log_mass(b, r))


@dataclass(frozen=True)
class _RateFit:
    """Rate b, observed Fisher information, ln P_k per bin, KS distance of the binned CDF."""

    b: float
    info: float
    logp: np.ndarray
    ks: float


def _rate_binned(lo, width, c, r):
    """MLE of b from counts c_k in bins [lo_k, lo_k + width_k] of [0, r].

    ln P_k = -b lo_k + ln mass(b, width_k) - ln mass(b, r); the score
    n <v>_(b,r) - sum_k c_k (lo_k + <v>_(b,width_k)) falls with b (the log-likelihood is concave)
    and changes sign in [-1 / (r - mean upper edge), 1 / mean lower edge]. info is the observed
    Fisher information n Var_(b,r) - sum_k c_k Var_(b,width_k) (analytic second derivative)."""
    n = c.sum()
    lo_mean, hi_mean = np.dot(c, lo) / n, np.dot(c, lo + width) / n
    if lo_mean <= 0 or hi_mean >= r:
        raise ValueError("all counts are in one bin: the exponent is not finite")

    def score(b):
        return n * _mean(b, r) - np.dot(c, lo + _mean(b, width))

    b = optimize.brentq(score, -1.0 / (r - hi_mean), 1.0 / lo_mean, xtol=1e-13)
    info = n * _var(b, r) - np.dot(c, _var(b, width))
    logp = -b * lo + _log_mass(b, width) - _log_mass(b, r)
    ks = np.max(np.abs(np.cumsum(c) / n - _cdf(b, lo + width, r)))
    return _RateFit(float(b), float(info), logp, float(ks))


def _bin_range(e, c, xmin, xmax):
    """Edge indices (i0, i1) of [xmin, xmax]: xmin up and xmax down to an edge; defaults the
    lower edge of the first and the upper edge of the last non-empty bin."""
    nz = np.flatnonzero(c)
    if nz.size == 0:
        raise ValueError("counts are all zero")
    i0 = nz[0] if xmin is None else np.searchsorted(e, xmin - EDGE_RTOL * abs(xmin), "left")
    i1 = (
        nz[-1] + 1
        if xmax is None
        else np.searchsorted(e, xmax + EDGE_RTOL * abs(xmax), "right") - 1
    )
    if i0 > nz[-1]:
        raise ValueError(
            f"xmin = {xmin} is above every non-empty bin (the last one ends at " f"{e[nz[-1] + 1]})"
        )
    if i1 <= i0:
        raise ValueError(f"no whole bin between xmin = {xmin} and xmax = {xmax}")
    if c[i0:i1].sum() == 0:
        raise ValueError(f"no counts between xmin = {e[i0]} and xmax = {e[i1]}")
    return int(i0), int(i1)


def _histogram(edges, counts, positive):
    """Validated (edges, 1-D counts)."""
    e = as_edges(edges, positive=positive)
    c = as_counts(counts, e.size - 1)
    if c.ndim != 1:
        raise ValueError(f"binned fits take 1-D counts (sum the blocks first), got {c.shape}")
    return e, c


def _power_law_bins(e, c, i0, i1):
    """Rate fit of the power law on bins i0 .. i1 - 1 (v = ln(x / e[i0]))."""
    lv = np.log(e[i0 : i1 + 1] / e[i0])
    return _rate_binned(lv[:-1], np.diff(lv), c[i0:i1], lv[-1])


def fit_power_law_samples(x, xmin=None, xmax=None, min_tail=50):
    """Continuous MLE of p(x) ∝ x^-alpha on [xmin, xmax) (Clauset, Shalizi & Newman 2009).

    xmax = None: alpha = 1 + n / sum ln(x_i / xmin), alpha_err = (alpha - 1) / sqrt(n); finite
    xmax: the truncated likelihood is maximised by root finding, alpha_err = 1 / sqrt(n Var).
    xmin = None: xmin minimises the KS distance max |S(x) - F(x)| over the candidates (the
    sample values, or ~N_CANDIDATES log-spaced sample values) leaving >= min_tail samples."""
    xs = np.sort(np.asarray(x, dtype=float).ravel())
    if xs.size == 0:
        raise ValueError("no samples")
    if not np.all(np.isfinite(xs)) or xs[0] <= 0:
        raise ValueError("samples must be finite and positive")
    if xmax is not None and xmin is not None and xmax <= xmin:
        raise ValueError(f"xmax = {xmax} must exceed xmin = {xmin}")
    j = xs.size if xmax is None else int(np.searchsorted(xs, xmax, "left"))
    top = np.inf if xmax is None else float(xmax)
    lx, lmax = np.log(xs), np.log(top)

    def fit_at(i):
        v, r = lx[i:j] - lx[i], lmax - lx[i]
        b, info = _rate_samples(v, r)
        f = _cdf(b, v, r)
        k = np.arange(v.size)
        ks = max(np.max((k + 1) / v.size - f), np.max(f - k / v.size))
        return PowerLawFit(1 + b, 1 / np.sqrt(info), xs[i], top, ks, v.size, xs.size)

    if xmin is not None:
        i = int(np.searchsorted(xs, xmin, "left"))
        if i >= j:
            raise ValueError(f"no samples in [xmin, xmax) = [{xmin}, {xmax})")
        return fit_at(i)
    if j < min_tail:
        raise ValueError(f"{j} samples below xmax, fewer than min_tail = {min_tail}")
    cand = np.unique(xs[: j - min_tail + 1])
    if cand.size > N_CANDIDATES:
        grid = np.geomspace(cand[0], cand[-1], N_CANDIDATES)  # snapped to sample values
        cand = np.unique(xs[np.searchsorted(xs, grid * (1 - EDGE_RTOL), "left")])
    fits = [fit_at(int(np.searchsorted(xs, v, "left"))) for v in cand]
    return min(fits, key=lambda f: f.ks)


def fit_power_law_binned(edges, counts, xmin=None, xmax=None, min_tail=50, min_decades=1.0):
    """Binned MLE of p(x) ∝ x^-alpha on [xmin, xmax] (Virkar & Clauset 2014).

    P_k = ∫_bin x^-alpha dx / ∫_xmin^xmax x^-alpha dx; alpha maximises sum_k c_k ln P_k over the
    bins in [xmin, xmax]; alpha_err = 1 / sqrt(observed Fisher information), from the analytic
    second derivative of the log-likelihood. xmax defaults to the upper edge of the last
    non-empty bin. xmin = None: scan the edges with >= min_tail counts and >= min_decades
    decades up to xmax, and keep the one with the smallest KS distance between the binned
    empirical and fitted CDFs at the upper bin edges."""
    e, c = _histogram(edges, counts, positive=True)
    if xmin is not None:
        i0, i1 = _bin_range(e, c, xmin, xmax)
        cand = [i0]
    else:
        i0, i1 = _bin_range(e, c, None, xmax)
        tail = np.cumsum(c[i0:i1][::-1])[::-1]
        nonempty = np.cumsum((c[i0:i1] > 0)[::-1])[::-1]
        cand = [
            i0 + k
            for k in range(i1 - i0)
            if tail[k] >= min_tail
            and nonempty[k] >= 2
            and np.log10(e[i1] / e[i0 + k]) >= min_decades
        ]
        if not cand:
            raise ValueError(
                f"no xmin edge leaves >= {min_tail} counts in >= 2 bins and "
                f">= {min_decades} decades below xmax = {e[i1]}"
            )
    best, fit = None, None
    for i in cand:
        f = _power_law_bins(e, c, i, i1)
        if best is None or f.ks < fit.ks:
            best, fit = i, f
    return PowerLawFit(
        1 + fit.b, 1 / np.sqrt(fit.info), e[best], e[i1], fit.ks, c[best:i1].sum(), c.sum()
    )


def _quadrature(lu):
    """Gauss-Legendre nodes in u for bins with edges lu: each bin split into sub-intervals of
    width <= SUB_WIDTH, 4 nodes each. Returns (nodes, ln weights, first node index per bin)."""
    du = np.diff(lu)
    m = np.maximum(1, np.ceil(du / SUB_WIDTH).astype(int))
    sub_bin = np.repeat(np.arange(du.size), m)
    h = (du / m)[sub_bin]
    a = lu[sub_bin] + (np.arange(m.sum()) - np.repeat(np.cumsum(m) - m, m)) * h
    u = (a[:, None] + h[:, None] * (GAUSS_X + 1) / 2).ravel()
    lw = np.log((h[:, None] * GAUSS_W / 2).ravel())
    return u, lw, GAUSS_X.size * (np.cumsum(m) - m)


def fit_power_law_cutoff_binned(edges, counts, xmin, xmax=None):
    """Binned MLE of p(x) ∝ x^-alpha exp(-x / xc) on [xmin, xmax].

    P_k = ∫_bin / ∫_xmin^xmax of e^((1 - alpha) u - s t) du with u = ln(x / xmin), t = x / x_ref,
    s = x_ref / xc and x_ref the mean of the counts' bin centres; the integrals by Gauss-Legendre
    quadrature in u. An exponential family in (u, t): gradient sum_k c_k (<T> - <T>_k) and
    observed information I = n Cov(T) - sum_k c_k Cov_k(T), T = (u, t), both analytic; maximised by
    trust-region Newton, converged when I is positive definite and the Newton decrement
    grad I^-1 grad < NEWTON_TOL (the maximum is then well inside one standard error); errors
    from I^-1 (xc by the delta method)."""
    e, c = _histogram(edges, counts, positive=True)
    i0, i1 = _bin_range(e, c, xmin, xmax)
    cb = c[i0:i1]
    n = cb.sum()
    x_ref = np.dot(cb, centres(e[i0 : i1 + 1])) / n
    u, lw, starts = _quadrature(np.log(e[i0 : i1 + 1] / e[i0]))
    t = np.exp(u) * (e[i0] / x_ref)
    stat = np.stack([u, t], axis=1)
    node_bin = np.repeat(np.arange(i1 - i0), np.diff(np.append(starts, u.size)))

    def moments_all(f):
        """ln sum e^f over all nodes, and the mean and covariance of T with weights e^f."""
        top = f.max()
        p = np.exp(f - top)
        z = p.sum()
        mean = (p / z) @ stat
        d = stat - mean
        return top + np.log(z), mean, (d * (p / z)[:, None]).T @ d

    def moments_bins(f):
        """The same within each bin."""
        top = np.maximum.reduceat(f, starts)
        p = np.exp(f - top[node_bin])
        z = np.add.reduceat(p, starts)
        w = p / z[node_bin]
        mean = np.add.reduceat(w[:, None] * stat, starts, axis=0)
        d = stat - mean[node_bin]
        cov = np.add.reduceat(w[:, None, None] * d[:, :, None] * d[:, None, :], starts, axis=0)
        return top + np.log(z), mean, cov

    def evaluate(theta):
        alpha, s = theta
        f = lw + (1 - alpha) * u - s * t
        ln_all, mean_all, cov_all = moments_all(f)
        ln_bin, mean_bin, cov_bin = moments_bins(f)
        loglik = np.dot(cb, ln_bin) - n * ln_all
        grad = n * mean_all - cb @ mean_bin
        info = n * cov_all - np.tensordot(cb, cov_bin, axes=1)
        return loglik, grad, info

    start = (1 + _power_law_bins(e, c, i0, i1).b, 0.0)
    res = optimize.minimize(
        lambda th: tuple(-v / n for v in evaluate(th)[:2]),
        start,
        jac=True,
        hess=lambda th: evaluate(th)[2] / n,
        method="trust-exact",
        options={"gtol": 1e-12},
    )
    loglik, grad, info = evaluate(res.x)
    cov = np.linalg.inv(info)
    if not np.all(np.linalg.eigvalsh(info) > 0) or grad @ cov @ grad > NEWTON_TOL:
        raise ValueError(f"cut-off power-law fit did not converge: {res.message}")
    alpha, s = res.x
    s_err = np.sqrt(cov[1, 1])
    xc = x_ref / s if s != 0 else np.inf
    return CutoffPowerLawFit(
        float(alpha),
        float(np.sqrt(cov[0, 0])),
        float(xc),
        float(x_ref * s_err / s**2),
        float(loglik),
        e[i0],
        e[i1],
        n,
    )


def _exponential_bins(e, c, i0, i1):
    """Rate fit of the exponential on bins i0 .. i1 - 1 (v = x - e[i0])."""
    v = e[i0 : i1 + 1] - e[i0]
    return _rate_binned(v[:-1], np.diff(v), c[i0:i1], v[-1])


def fit_exponential_binned(edges, counts, xmin=None, xmax=None):
    """Binned MLE of p(x) ∝ exp(-x / scale) on [xmin, xmax], any bins (log or linear).

    P_k = ∫_bin e^(-x/scale) dx / ∫_xmin^xmax e^(-x/scale) dx; the rate 1/scale maximises
    sum_k c_k ln P_k; scale_err = scale^2 / sqrt(observed information of the rate). xmin and xmax
    default to the outer edges of the first and last non-empty bins."""
    e, c = _histogram(edges, counts, positive=False)
    i0, i1 = _bin_range(e, c, xmin, xmax)
    fit = _exponential_bins(e, c, i0, i1)
    scale = 1 / fit.b
    return ExponentialFit(
        scale,
        scale**2 / np.sqrt(fit.info),
        float(np.dot(c[i0:i1], fit.logp)),
        c[i0:i1].sum(),
        e[i0],
        e[i1],
    )


def compare_exponential_power_law(edges, counts, xmin, xmax=None):
    """Vuong's test between the fitted exponential and power law on the same bins [xmin, xmax].

    Per count in bin k, d_k = ln P_k(exponential) - ln P_k(power law); R = sum_k c_k d_k,
    z = R / (sqrt(n) sigma) with sigma^2 = sum_k c_k (d_k - R/n)^2 / n, p = erfc(|z| / sqrt 2);
    preferred = "exponential" (R > 0) or "power law" (R < 0) when p < 0.1, else "neither"."""
    e, c = _histogram(edges, counts, positive=True)
    i0, i1 = _bin_range(e, c, xmin, xmax)
    cb = c[i0:i1]
    d = _exponential_bins(e, c, i0, i1).logp - _power_law_bins(e, c, i0, i1).logp
    n = cb.sum()
    R = float(np.dot(cb, d))
    sigma = np.sqrt(np.dot(cb, (d - R / n) ** 2) / n)
    if sigma > 0:
        z = R / (np.sqrt(n) * sigma)
    else:
        z = np.sign(R) * np.inf if R != 0 else 0.0
    p = float(special.erfc(abs(z) / np.sqrt(2)))
    preferred = "neither" if p >= 0.1 else ("exponential" if R > 0 else "power law")
    return Comparison(R, float(z), p, preferred)
