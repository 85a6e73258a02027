"""Measurements from the collision-time and impulse histograms (Figs. 4 and 5).

Power laws N(tau) ∝ tau^-alpha are fitted by binned maximum likelihood with the lower cut-off
chosen by the Kolmogorov-Smirnov distance (analysis.fits); the error bar is the larger of the
fit's asymptotic error and the bootstrap over time blocks and seeds, each replicate choosing its
own KS cut-off (analysis.running.ks_tail_alpha).
"""
import math

import numpy as np

from figures import checks_profiles as cp
from figures import runs
from figures.analysis import binning, fits, running, slopes

CT = runs.CT


def block_stack(d, run, region, name):
    """Counts of one histogram per (seed, time block): array (seeds * B, n)."""
    out = []
    for p in runs.seed_files(d, run):
        found = runs.dataset(p, f"{CT}/{region}/{name}")
        if found is not None:
            out.append(found[0].astype(float))
    return np.concatenate(out) if out else None


def region_near(d, run, y_target):
    """Name of the collision-time region whose centre is nearest the height y_target."""
    regions = runs.subgroups(runs.seed_files(d, run)[0], CT)
    centre = {k: float(np.mean(a["y"])) for k, a in regions.items()}
    return min(regions, key=lambda k: abs(centre[k] - y_target))


def middle_region(d, run, span):
    """The collision-time region nearest the middle of a height span (y0, y1)."""
    return region_near(d, run, 0.5 * (span[0] + span[1]))


# The regions every reading of the glass and of the fluid layer uses (measure.py, the claims,
# flux.py, seeds.py, the accuracy study): the one home of the rule.
def glass_region(d, run, prof=None):
    """(profile, region): the collision-time region nearest the middle of the glass
    (checks_profiles.glass_y); region None when the run has no glass, (None, None) when it has
    no file. `prof`: the run's profile (cp.profile), when already read."""
    prof = cp.profile(d, run) if prof is None else prof
    if prof is None:
        return None, None
    y = cp.glass_y(prof)
    return prof, (middle_region(d, run, y) if math.isfinite(y[0]) else None)


def fluid_region(d, run, prof=None):
    """(profile, region): the collision-time region nearest the middle of the fluid layer
    (checks_profiles.fluid_layer); region None without a fluid layer, (None, None) without a
    file."""
    prof = cp.profile(d, run) if prof is None else prof
    if prof is None:
        return None, None
    _, span = cp.fluid_layer(prof)
    return prof, (middle_region(d, run, span) if math.isfinite(span[0]) else None)


def fit_dict(fit, **extra):
    return dict(
        alpha=fit.alpha,
        alpha_err=fit.alpha_err,
        xmin=fit.xmin,
        xmax=fit.xmax,
        ks=fit.ks,
        n_tail=fit.n_tail,
        n_total=fit.n_total,
        **extra,
    )


def power_law(edges, blocks, min_tail=200):
    """KS-chosen binned power-law fit of the summed blocks, with the block-bootstrap error and the
    plateau check of the compensated histogram; None when the counts do not allow a fit."""
    total = blocks.sum(axis=0)
    try:
        ks = running.ks_tail_alpha(edges, blocks, min_tail=min_tail, n_boot=100)
    except ValueError:
        return None
    fit, boot = ks.fit, ks
    flat = slopes.plateau(edges, total, fit.alpha, fit.xmin, fit.xmax)
    # cross-check: weighted least squares of ln density against ln tau over the same bins
    sel = (edges[:-1] >= fit.xmin * (1 - 1e-9)) & (edges[1:] <= fit.xmax * (1 + 1e-9)) & (total > 0)
    wls = -np.polyfit(
        np.log(binning.centres(edges)[sel]),
        np.log(total[sel] / np.diff(edges)[sel]),
        1,
        w=np.sqrt(total[sel]),
    )[0]
    err = max(fit.alpha_err, boot.err if np.isfinite(boot.err) else 0.0)
    return dict(
        fit_dict(fit),
        alpha_err=err,
        alpha_err_fit=fit.alpha_err,
        alpha_err_bootstrap=boot.err,
        xmin_boot_16=ks.xmin_lo,
        xmin_boot_84=ks.xmin_hi,
        plateau_slope=flat.slope,
        plateau_slope_err=flat.slope_err,
        flat=bool(flat.flat),
        alpha_wls=float(wls),
    )


def slope_crossing(edges, counts, slope, window=5):
    """Largest tau at which the local slope d ln N / d ln tau (sliding window) first falls
    through -slope from above; NaN if it never does."""
    ls = slopes.local_slope(edges, counts, window=window)
    s, x = ls.slope, ls.x
    k = np.where(
        np.isfinite(s[:-1])
        & np.isfinite(s[1:])
        & (s[:-1] > -slope)
        & (s[1:] <= -slope)
        & (x[:-1] > x[np.nanargmax(counts[: len(x)])])
    )[0]
    return float(x[k[0] + 1]) if len(k) else float("nan")


def tau_power_law(d, run, region):
    edges = runs.edges(d, run, "tau_log_edges")
    blocks = block_stack(d, run, region, "tau_log_counts")
    if edges is None or blocks is None:
        return None
    fit = power_law(edges, blocks)
    if fit is None:
        return None
    total = blocks.sum(axis=0)
    return dict(
        fit,
        region=region,
        tau_slope_285=slope_crossing(edges, total, 2.85),
        decades=float(np.log10(fit["xmax"] / fit["xmin"])),
    )


def exponential_ks(edges, c, k):
    """(ExponentialFit, KS distance of the binned CDFs) of the exponential fitted to the counts
    above the bin edge k."""
    ex = fits.fit_exponential_binned(edges, c, xmin=edges[k])
    cdf_data = np.cumsum(c[k:]) / c[k:].sum()
    hi = np.minimum(edges[k + 1 :], ex.xmax)
    cdf_fit = (1 - np.exp(-(hi - edges[k]) / ex.scale)) / (
        1 - np.exp(-(ex.xmax - edges[k]) / ex.scale)
    )
    return ex, float(np.max(np.abs(cdf_data - cdf_fit)))


def exponential_tail(edges, c, start=0, min_tail=200):
    """Exponential fit of the counts above the bin edge k >= start whose KS distance (binned
    CDFs) is smallest: (k, ExponentialFit, KS) or None with fewer than min_tail counts."""
    best = None
    for k in range(start, len(c)):
        if c[k:].sum() < min_tail:
            break
        ex, ks = exponential_ks(edges, c, k)
        if best is None or ks < best[2]:
            best = (k, ex, ks)
    return best


KS_CRITICAL = 1.36  # sqrt(n) D at the 5% level (asymptotic Kolmogorov distribution)


def tail_start(edges, c, min_tail=200, critical=KS_CRITICAL):
    """published.IMPULSE_CUTOFF_RULE on a histogram: the lowest bin edge k at or above the mode of
    the density from which the exponential fitted to all larger values passes the KS test,
    sqrt(n_above) D < critical; if no edge passes, the edge of smallest D. Returns
    ((k, ExponentialFit, D), mode index, how: "ks_test" or "ks_min"), or (None, mode, None) with
    fewer than min_tail counts above the mode."""
    c = np.asarray(c, float)
    e = np.asarray(edges, float)
    mode = int(np.argmax(c / np.diff(e)))
    for k in range(mode, len(c)):
        n = c[k:].sum()
        if n < min_tail:
            break
        ex, ks = exponential_ks(e, c, k)
        if np.sqrt(n) * ks < critical:
            return (k, ex, ks), mode, "ks_test"
    best = exponential_tail(e, c, start=mode, min_tail=min_tail)
    return best, mode, None if best is None else "ks_min"


def judge_whole(edges, c):
    """Exponential against power law over a whole histogram: both fitted from the lowest
    non-empty bin to the highest, Vuong's R, z, p and the preferred law, the exponential's scale
    and the power law's exponent."""
    c = np.asarray(c, float)
    lo = float(edges[np.flatnonzero(c)[0]])
    whole = fits.fit_exponential_binned(edges, c, xmin=lo)
    pl = fits.fit_power_law_binned(edges, c, xmin=lo)
    cmp = fits.compare_exponential_power_law(edges, c, lo)
    return dict(
        xmin=lo,
        xmax=float(whole.xmax),
        scale=whole.scale,
        scale_err=whole.scale_err,
        n=whole.n,
        n_total=float(c.sum()),
        R=cmp.R,
        z=cmp.z,
        p=cmp.p,
        preferred=cmp.preferred,
        alpha_whole=pl.alpha,
        alpha_whole_err=pl.alpha_err,
        mean_tau=mean_tau(edges, c[None, :]),
    )


def fluid_exponential(d, run, region):
    """N(tau) in the fluid region, judged whole: the exponential and the power law fitted to every
    interval of the region (from the lowest non-empty bin) and Vuong's test between them (R > 0:
    exponential preferred); the KS-chosen exponential tail and the test over it kept beside."""
    edges = runs.edges(d, run, "tau_log_edges")
    c = runs.counts(d, run, region, "tau_log_counts")
    if edges is None or c is None or c.sum() < 200:
        return None
    out = dict(judge_whole(edges, c), region=region)
    tail = exponential_tail(edges, c)
    if tail is not None:
        k, ex, ks = tail
        ct = fits.compare_exponential_power_law(edges, c, edges[k])
        out.update(
            tail_xmin=float(edges[k]),
            tail_xmax=float(ex.xmax),
            tail_scale=ex.scale,
            tail_scale_err=ex.scale_err,
            tail_n=ex.n,
            tail_ks=ks,
            tail_R=ct.R,
            tail_p=ct.p,
            tail_preferred=ct.preferred,
        )
    return out


def impulse_tail(d, run, region, min_tail=200):
    """Exponential tail of P(|J|) (pair collisions): its lower end J_c by tail_start (published
    IMPULSE_CUTOFF_RULE), Vuong's test of exponential against power law above J_c."""
    edges = runs.edges(d, run, "impulse_edges")
    c = runs.counts(d, run, region, "impulse_counts")
    if edges is None or c is None or c.sum() < min_tail:
        return None
    tail, mode, how = tail_start(edges, c, min_tail)
    if tail is None:
        return None
    k, ex, ks = tail
    cmp = fits.compare_exponential_power_law(edges, c, edges[k])
    return dict(
        region=region,
        jc=float(edges[k]),
        scale=ex.scale,
        scale_err=ex.scale_err,
        ks=ks,
        n=ex.n,
        R=cmp.R,
        p=cmp.p,
        preferred=cmp.preferred,
        mode=float(np.sqrt(edges[mode] * edges[mode + 1])),
        fraction_above=float(ex.n / c.sum()),
        rule=how,
        ks_sqrt_n=float(np.sqrt(ex.n) * ks),
    )


def impulse_upturn(d, run, region, mode):
    """Low-|J| side: P(|J|) ∝ |J|^-beta below a tenth of the mode (beta > 0: an upturn)."""
    edges = runs.edges(d, run, "impulse_edges")
    c = runs.counts(d, run, region, "impulse_counts")
    sel = (edges[1:] <= 0.1 * mode) & (c > 0)
    if sel.sum() < 5:
        return None
    x = np.sqrt(edges[:-1] * edges[1:])[sel]
    dens = c[sel] / np.diff(edges)[sel]
    slope, cov = np.polyfit(np.log(x), np.log(dens), 1, w=np.sqrt(c[sel]), cov=True)
    return dict(
        beta=float(-slope[0]),
        beta_err=float(np.sqrt(cov[0, 0])),
        xmax=float(0.1 * mode),
        n=float(c[sel].sum()),
    )


def stored_cutoff(d, run, jc):
    """(index, value) of the observer's stored impulse cut-off nearest J_c in log |J|, or None
    when the run stores none (published.IMPULSE_CUTOFF_RULE: both readings use this one)."""
    cut = runs.edges(d, run, "cutoffs")
    if cut is None or len(cut) == 0:
        return None
    c = int(np.argmin(np.abs(np.log(np.asarray(cut, float) / jc))))
    return c, float(cut[c])


def window_or_fit(edges, counts, window):
    """alpha over the whole bins of `window` (published.TAU_WINDOW): with counts per block
    (B >= 2, n) the block-bootstrap error of running.window_alpha; with 1-D counts (a table summed
    over blocks) the fit's asymptotic error only. Returns a dict, err_from says which."""
    counts = np.asarray(counts, float)
    if counts.ndim == 2 and counts.shape[0] >= 2:
        w = running.window_alpha(edges, counts, *window)
        return dict(
            alpha=w.alpha,
            alpha_err=w.err,
            lo=w.lo,
            hi=w.hi,
            n=w.n,
            err_from="blocks",
            blocks=int(counts.shape[0]),
        )
    c = counts.reshape(-1, counts.shape[-1]).sum(axis=0)
    e = np.asarray(edges, float)
    a = e[np.searchsorted(e, window[0] * (1 - 1e-9))]
    b = e[np.searchsorted(e, window[1] * (1 + 1e-9)) - 1]
    fit = fits.fit_power_law_binned(edges, c, xmin=a, xmax=b)
    return dict(
        alpha=float(fit.alpha),
        alpha_err=float(fit.alpha_err),
        lo=float(a),
        hi=float(b),
        n=float(fit.n_tail),
        err_from="asymptotic",
        blocks=1,
    )


def cutoff_reading_a(d, run, region, jc, window):
    """Reading A: tau since the previous collision for the collisions with |J| >= J_c (the
    tau-marginal of the (tau, |J|) table over the |J| bins from the first edge >= J_c), fitted over
    the tau window; the KS-chosen tail beside it. Errors from time blocks when the files keep the
    table per block (B, n_tau, n_J), else asymptotic only (reduce.py sums it over blocks)."""
    edges = runs.edges(d, run, "tau_log_edges")
    j_edges = runs.edges(d, run, "impulse_edges")
    if edges is None or j_edges is None:
        return None
    k = int(np.searchsorted(j_edges, jc * (1 - 1e-9)))
    per_seed, blocked = [], True
    for p in runs.seed_files(d, run):
        found = runs.dataset(p, f"{CT}/{region}/tau_impulse_counts")
        if found is None:
            continue
        a = found[0].astype(float)
        blocked &= a.ndim == 3 and not found[1].get("summed_over_blocks", 0)
        per_seed.append(a[..., k:].sum(axis=-1))
    if not per_seed:
        return None
    stack = (
        np.concatenate(per_seed)
        if blocked
        else np.sum([s.reshape(-1, s.shape[-1]).sum(axis=0) for s in per_seed], axis=0)
    )
    total = stack.sum(axis=0) if stack.ndim == 2 else stack
    if total.sum() < 200:
        return None
    try:
        w = window_or_fit(edges, stack, window)
        ks = fits.fit_power_law_binned(edges, total, min_tail=200)
    except ValueError:
        return None
    return dict(
        w,
        jc=float(j_edges[k]),
        region=region,
        reading="A",
        n_above=float(total.sum()),
        mean_tau=float(np.sum(total * binning.centres(edges)) / total.sum()),
        alpha_ks=float(ks.alpha),
        alpha_ks_err=float(ks.alpha_err),
        xmin_ks=float(ks.xmin),
        xmax_ks=float(ks.xmax),
        n_tail_ks=float(ks.n_tail),
        err_note=(
            "block bootstrap"
            if w["err_from"] == "blocks"
            else "asymptotic only: the (tau, |J|) table is summed over time blocks"
        ),
    )


def cutoff_reading_b(d, run, region, c, window):
    """Reading B: intervals between a grain's consecutive collisions with |J| > J_c (weaker ones
    never seen), stored by the observer per cut-off (index c of /cutoffs); alpha over the tau
    window with block errors, and the KS-chosen tail beside it."""
    cut = runs.edges(d, run, "cutoffs")
    edges = runs.edges(d, run, "tau_log_edges")
    if cut is None or edges is None:
        return None
    stack = []
    for p in runs.seed_files(d, run):
        found = runs.dataset(p, f"{CT}/{region}/cutoff_tau_counts")
        if found is not None:
            stack.append(np.atleast_2d(found[0][c].astype(float)))
    if not stack or sum(s.sum() for s in stack) < 200:
        return None
    stack = np.concatenate(stack)
    try:
        w = window_or_fit(edges, stack, window)
    except ValueError:
        return None
    ks = power_law(edges, stack)
    extra = (
        {}
        if ks is None
        else dict(
            alpha_ks=ks["alpha"],
            alpha_ks_err=ks["alpha_err"],
            xmin_ks=ks["xmin"],
            xmax_ks=ks["xmax"],
        )
    )
    return dict(
        w,
        jc=float(cut[c]),
        region=region,
        reading="B",
        n_total=float(stack.sum()),
        mean_tau=mean_tau(edges, stack),
        **extra,
    )


def tau_blocks(d, run, region):
    """(edges, counts per seed and time block) of N(tau) in a region; (None, None) if absent."""
    return runs.edges(d, run, "tau_log_edges"), block_stack(d, run, region, "tau_log_counts")


def mean_tau(edges, blocks):
    """<tau> of the histogram (bin centres)."""
    c = blocks.sum(axis=0)
    return float(np.sum(c * binning.centres(edges)) / c.sum())


def tau_running(d, run, region):
    """alpha(tau), the running slope over a quarter decade, with its block-bootstrap band."""
    e, b = tau_blocks(d, run, region)
    if b is None:
        return None
    r = running.running_alpha(e, b)
    ok = np.isfinite(r.alpha)
    return dict(
        tau=r.x[ok].tolist(),
        alpha=r.alpha[ok].tolist(),
        err=r.err[ok].tolist(),
        mean_tau=mean_tau(e, b),
    )


def tau_window(d, run, region, window):
    """The paper's reading (published.TAU_WINDOW): alpha over a fixed tau window, the
    decade test there, and, for comparison, alpha over [3, 30] <tau>; None without counts."""
    e, b = tau_blocks(d, run, region)
    if b is None or b.sum() < 200:
        return None
    try:
        w = running.window_alpha(e, b, *window)
        t = running.decade_test(e, b, w.lo)
        m = mean_tau(e, b)
        rel = running.window_alpha(e, b, 3 * m, 30 * m)
    except ValueError:
        return None
    return dict(
        alpha=w.alpha,
        alpha_err=w.err,
        lo=w.lo,
        hi=w.hi,
        n=w.n,
        mean_tau=m,
        slope_change=t.d,
        slope_change_err=t.err,
        alpha_relative_window=rel.alpha,
        alpha_relative_window_err=rel.err,
    )


def tau_decade(d, run, region):
    """Power law over at least one decade: the best decade above <tau> (running.best_decade)."""
    e, b = tau_blocks(d, run, region)
    if b is None or b.sum() < 200:
        return None
    t = running.best_decade(e, b, mean_tau(e, b))
    if t is None:
        return dict(found=False)
    return dict(
        found=True,
        holds=t.holds,
        lo=t.lo,
        hi=10 * t.lo,
        d=t.d,
        d_err=t.err,
        alpha_lower=t.alpha_lower,
        alpha_upper=t.alpha_upper,
    )
