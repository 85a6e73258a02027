"""Error bars: bootstrap over time blocks, spread over seeds, inverse-variance combination; the
measured numbers themselves (Measured)."""
import dataclasses
import math
from typing import NamedTuple

import numpy as np


class Estimate(NamedTuple):
    """A value and its standard error."""

    value: float
    err: float


@dataclasses.dataclass(frozen=True)
class Measured:
    """A measured number and its standard error: value nan where it could not be measured, err
    nan where no error can be given (one seed). Read by name (m.value, m.err); it unpacks as
    (value, err) for the helpers that take both (pm(*m), equal(*a, *b)), and JSON writers
    (measure.clean) write it as [value, err], as the tuples it replaces."""

    value: float = math.nan
    err: float = math.nan

    def __iter__(self):
        return iter((self.value, self.err))

    @property
    def measured(self):
        return math.isfinite(self.value)


class BootstrapEstimate(NamedTuple):
    """Statistic of the full sum, bootstrap standard deviation, replicas with a finite value."""

    value: float
    err: float
    n_finite: int


def block_bootstrap(block_counts, statistic, n_boot=200, seed=0):
    """Bootstrap over time blocks: block_counts (B, ...) are counts per block; each replica
    draws B blocks with replacement (numpy default_rng(seed)), sums them and applies
    `statistic` (summed counts -> float). Returns statistic(sum of all blocks), the standard
    deviation (ddof = 1) over the replicas with a finite value (nan if fewer than 2) and their
    number; a replica whose statistic raises ValueError counts as not finite."""
    blocks = np.asarray(block_counts, dtype=float)
    if blocks.ndim < 1 or blocks.shape[0] < 2:
        raise ValueError(f"need at least 2 blocks on the first axis, got shape {blocks.shape}")
    if n_boot < 2:
        raise ValueError(f"n_boot must be at least 2, got {n_boot}")
    value = float(statistic(blocks.sum(axis=0)))
    rng = np.random.default_rng(seed)
    replicas = []
    for _ in range(n_boot):
        pick = rng.integers(0, blocks.shape[0], size=blocks.shape[0])
        try:
            replicas.append(float(statistic(blocks[pick].sum(axis=0))))
        except ValueError:
            replicas.append(np.nan)
    finite = np.array(replicas)[np.isfinite(replicas)]
    err = float(np.std(finite, ddof=1)) if finite.size >= 2 else np.nan
    return BootstrapEstimate(value, err, int(finite.size))


def seed_spread(values):
    """Mean over independent seeds and its standard error std(ddof = 1) / sqrt(m); nan error
    for a single value."""
    v = np.asarray(values, dtype=float).ravel()
    if v.size == 0:
        raise ValueError("no values")
    if not np.all(np.isfinite(v)):
        raise ValueError("values must be finite")
    err = float(np.std(v, ddof=1) / np.sqrt(v.size)) if v.size > 1 else np.nan
    return Estimate(float(v.mean()), err)


def combine(value_err_pairs):
    """Inverse-variance weighted mean sum(v_i / s_i^2) / sum(1 / s_i^2) and its error
    1 / sqrt(sum(1 / s_i^2)); every s_i must be finite and positive."""
    pairs = np.asarray(value_err_pairs, dtype=float)
    if pairs.ndim != 2 or pairs.shape[1] != 2 or pairs.shape[0] == 0:
        raise ValueError(f"expected (value, err) pairs, got shape {pairs.shape}")
    v, s = pairs[:, 0], pairs[:, 1]
    if not np.all(np.isfinite(pairs)) or np.any(s <= 0):
        raise ValueError("values must be finite and errors finite and positive")
    w = 1 / s**2
    return Estimate(float(np.dot(w, v) / w.sum()), float(1 / np.sqrt(w.sum())))
