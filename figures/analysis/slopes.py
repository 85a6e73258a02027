"""The shape of a histogram in logarithmic coordinates: the flatness of a compensated power law
(plateau check) and the running exponent d ln density / d ln x (local slope)."""
from dataclasses import dataclass

import numpy as np

from .binning import centres
from .fits import _bin_range, _histogram, _log_mass


@dataclass(frozen=True)
class Plateau:
    """Slope of ln(compensated density) against ln x, its standard error, and flatness."""

    slope: float
    slope_err: float
    flat: bool
    n_bins: int


@dataclass(frozen=True)
class LocalSlope:
    """d ln density / d ln x at the centres x of sliding windows, with standard errors."""

    x: np.ndarray
    slope: np.ndarray
    slope_err: np.ndarray


def _wls_slope(X, Y, w):
    """Slope m of Y = a + m X by least squares with weights w = 1 / sigma^2 along the last axis,
    and its standard error 1 / sqrt(sum w (X - <X>_w)^2). Points with w = 0 are ignored."""
    Y = np.where(w > 0, Y, 0.0)
    sw = w.sum(axis=-1)
    dx = X - ((w * X).sum(axis=-1) / sw)[..., None]
    sxx = (w * dx * dx).sum(axis=-1)
    return (w * dx * Y).sum(axis=-1) / sxx, 1 / np.sqrt(sxx)


def plateau(edges, counts, alpha, xmin, xmax):
    """Flatness of the compensated histogram over the bins in [xmin, xmax].

    compensated_k = density_k / <x^-alpha>_k, <x^-alpha>_k the bin mean of x^-alpha (∝ x_k^alpha
    density_k for equal log bins); slope of ln compensated_k against ln x_k (geometric centres)
    by weighted least squares, weights c_k (Poisson: sigma of ln c_k is 1/sqrt(c_k)), over the
    non-empty bins; flat = |slope| < 2 slope_err or |slope| < 0.05."""
    e, c = _histogram(edges, counts, positive=True)
    i0, i1 = _bin_range(e, c, xmin, xmax)
    eb, cb = e[i0 : i1 + 1], c[i0:i1]
    if np.count_nonzero(cb) < 3:
        raise ValueError("a plateau needs at least 3 non-empty bins in [xmin, xmax]")
    lu = np.diff(np.log(eb))
    ln_mean_power = (1 - alpha) * np.log(eb[:-1]) + _log_mass(alpha - 1, lu) - np.log(np.diff(eb))
    with np.errstate(divide="ignore"):
        y = np.log(cb / np.diff(eb)) - ln_mean_power
    slope, err = _wls_slope(np.log(centres(eb)), y, cb)
    return Plateau(
        float(slope), float(err), bool(abs(slope) < max(2 * err, 0.05)), int(np.count_nonzero(cb))
    )


def local_slope(edges, counts, window=5):
    """Running logarithmic derivative d ln density / d ln x (minus the local exponent).

    Weighted least-squares slope of ln(c_k / w_k) against ln x_k (weights c_k) over each run of
    `window` (odd, >= 3) consecutive bins, at the centre bin's geometric centre; nan where the
    window holds fewer than 3 non-empty bins."""
    e, c = _histogram(edges, counts, positive=True)
    if int(window) != window or window < 3 or window % 2 == 0 or window > c.size:
        raise ValueError(f"window must be an odd integer in [3, {c.size}], got {window}")
    window = int(window)
    x = centres(e)
    with np.errstate(divide="ignore"):
        y = np.log(c / np.diff(e))
    view = np.lib.stride_tricks.sliding_window_view
    w = view(c, window)
    with np.errstate(divide="ignore", invalid="ignore"):
        slope, err = _wls_slope(view(np.log(x), window), view(y, window), w)
    few = np.count_nonzero(w, axis=-1) < 3
    h = window // 2
    return LocalSlope(x[h : c.size - h], np.where(few, np.nan, slope), np.where(few, np.nan, err))
