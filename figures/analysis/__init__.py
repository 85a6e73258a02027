"""Statistical analysis of the simulator's histograms: binning, power-law and exponential
fits, and error bars from time blocks and seeds."""
from .binning import centres, density, log_density, rebin, total
from .errors import BootstrapEstimate, Estimate, Measured, block_bootstrap, combine, seed_spread
from .fits import (
    Comparison,
    CutoffPowerLawFit,
    ExponentialFit,
    PowerLawFit,
    compare_exponential_power_law,
    fit_exponential_binned,
    fit_power_law_binned,
    fit_power_law_cutoff_binned,
    fit_power_law_samples,
)
from .slopes import LocalSlope, Plateau, local_slope, plateau

__all__ = [
    "centres",
    "density",
    "log_density",
    "rebin",
    "total",
    "BootstrapEstimate",
    "Estimate",
    "Measured",
    "block_bootstrap",
    "combine",
    "seed_spread",
    "Comparison",
    "CutoffPowerLawFit",
    "ExponentialFit",
    "LocalSlope",
    "Plateau",
    "PowerLawFit",
    "compare_exponential_power_law",
    "fit_exponential_binned",
    "fit_power_law_binned",
    "fit_power_law_cutoff_binned",
    "fit_power_law_samples",
    "local_slope",
    "plateau",
]
