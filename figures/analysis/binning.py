"""Histograms on given bin edges: validation, centres, densities, merging.

A histogram is `edges` (n + 1 strictly increasing values) and `counts` (n non-negative values,
or an array (..., n) such as counts per time block), optionally with the underflow and overflow
counts of the values below edges[0] and above edges[-1]. The simulator's logarithmic bins have
edges e_k = lo 10^(k / per_decade).
"""
import numpy as np


def as_edges(edges, positive=False):
    """Edges as a float array; ValueError unless 1-D, at least 2, finite, strictly increasing
    (and > 0 when `positive`, as logarithmic bins need)."""
    e = np.asarray(edges, dtype=float)
    if e.ndim != 1 or e.size < 2:
        raise ValueError(f"edges must be a 1-D array of at least 2 values, got shape {e.shape}")
    if not np.all(np.isfinite(e)):
        raise ValueError("edges must be finite")
    if not np.all(np.diff(e) > 0):
        raise ValueError("edges must be strictly increasing")
    if positive and e[0] <= 0:
        raise ValueError(f"logarithmic edges must be positive, got edges[0] = {e[0]}")
    return e


def as_counts(counts, n_bins):
    """Counts as a float array (..., n_bins); ValueError if empty, misshapen, non-finite or
    negative."""
    c = np.asarray(counts, dtype=float)
    if c.size == 0:
        raise ValueError("counts are empty")
    if c.ndim == 0 or c.shape[-1] != n_bins:
        raise ValueError(
            f"counts must have {n_bins} bins on the last axis (one per pair of "
            f"edges), got shape {c.shape}"
        )
    if not np.all(np.isfinite(c)):
        raise ValueError("counts must be finite")
    if np.any(c < 0):
        raise ValueError("counts must be non-negative")
    return c


def centres(edges):
    """Geometric centres sqrt(e_k e_{k+1}) of logarithmic bins."""
    e = as_edges(edges, positive=True)
    return np.sqrt(e[:-1] * e[1:])


def total(counts, underflow=0, overflow=0):
    """N = sum_k c_k + underflow + overflow, summed over the last (bin) axis of counts."""
    return np.sum(np.asarray(counts, dtype=float), axis=-1) + underflow + overflow


def density(edges, counts):
    """Probability density c_k / (w_k N) with widths w_k = e_{k+1} - e_k and N = sum of all the
    counts passed, so that sum_k density_k w_k = 1."""
    e = as_edges(edges)
    c = as_counts(counts, e.size - 1)
    n = c.sum()
    if n <= 0:
        raise ValueError("counts are all zero")
    return c / (np.diff(e) * n)


def log_density(edges, counts, underflow=0, overflow=0):
    """(centres, density, stderr) of a histogram on logarithmic bins (1-D counts).

    density_k = c_k / (w_k N) with N = total(counts, underflow, overflow), so that
    sum_k density_k w_k + (underflow + overflow) / N = 1; stderr_k = sqrt(c_k) / (w_k N) (Poisson).
    """
    e = as_edges(edges, positive=True)
    c = as_counts(counts, e.size - 1)
    if c.ndim != 1:
        raise ValueError(f"log_density takes 1-D counts, got shape {c.shape}")
    if underflow < 0 or overflow < 0:
        raise ValueError("underflow and overflow must be non-negative")
    n = total(c, underflow, overflow)
    if n <= 0:
        raise ValueError("counts, underflow and overflow are all zero")
    scale = np.diff(e) * n
    return centres(e), c / scale, np.sqrt(c) / scale


def rebin(edges, counts, factor):
    """(edges, counts) with each run of `factor` consecutive bins merged into one; when n is not
    a multiple of factor the last merged bin holds the remaining n mod factor bins. Totals are
    preserved along the last axis."""
    e = as_edges(edges)
    c = as_counts(counts, e.size - 1)
    if int(factor) != factor or factor < 1:
        raise ValueError(f"factor must be a positive integer, got {factor}")
    starts = np.arange(0, c.shape[-1], int(factor))
    return np.append(e[starts], e[-1]), np.add.reduceat(c, starts, axis=-1)
