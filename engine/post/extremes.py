"""Most probable maxima (MPM) of a storm from Rayleigh, Gumbel and Weibull models.

Every estimate is an :class:`ExtremeEstimate` carrying the method's name and its fitted
parameters next to the number, so a report can say how the MPM was found.

Methods
-------
- ``rayleigh``: narrow-band Gaussian response, ``MPM = mean + std sqrt(2 ln N)``, ``N = T/Tz``
  (Ochi's result as OrcaFlex documents it [1]; ``N <= 1`` gives the mean).
- ``gumbel_moments`` / ``gumbel_mle``: a Gumbel (type I largest) distribution
  ``F(x) = exp(-exp(-(x - mu)/beta))`` fitted to one maximum per seed, each of duration T, by the
  method of moments (``beta = s sqrt(6)/pi``, ``mu = mean - gamma_E beta``) or by maximum
  likelihood (``scipy.stats.gumbel_r.fit``). The MPM of a T-duration maximum is the mode of its
  distribution, the location ``mu`` (the 1/e = 36.8 % quantile) [2]; for a storm of k T it is
  ``mu + beta ln k`` (the maximum of k independent T-maxima is Gumbel with the same beta).
  Confidence interval on the MPM: asymptotic normal (MLE: inverse Fisher information,
  ``var(mu) = (1 + 6 (1 - gamma_E)^2 / pi^2) beta^2 / n = 1.1087 beta^2/n``; moments: delta
  method with the Gumbel skewness 1.1395 and excess kurtosis 2.4, ``var(mu) = 1.1678
  beta^2/n``) or a nonparametric bootstrap of the maxima.
- ``weibull_peaks``: peaks over a threshold, declustered, pooled over seeds; a Weibull
  (``scipy.stats.weibull_min``) fitted to the excesses over the threshold, 2-parameter (location
  fixed at 0) or 3-parameter; with ``N = rate * T`` peaks expected in the storm, the MPM is the
  characteristic largest value ``u + F^-1(1 - 1/N)`` (the mode of the largest of N peaks for
  large N) [3].

References
----------
.. [1] Orcina, OrcaFlex help, "Extreme value statistics theory" (Rayleigh: MPM = mu + sigma
   (2 ln n)^1/2, n = T/Tz; Weibull and GPD fitted to declustered peaks over a threshold).
   https://www.orcina.com/webhelp/OrcaFlex/Content/html/Extremevaluestatisticstheory.htm
.. [2] Gumbel, E.J. (1958) Statistics of Extremes, Columbia University Press (mode = location;
   moments: mean mu + 0.5772 beta, variance pi^2 beta^2 / 6). DNV-OS-E301 asks for the MPM of
   the 3-hour maximum tension (references brief C3, [M]).
.. [3] Ochi, M.K. (1998) Ocean Waves: The Stochastic Approach, Cambridge University Press,
   ch. 9 (extreme values; characteristic largest value 1 - F(x) = 1/N).
.. [4] Coles, S. (2001) An Introduction to Statistical Modeling of Extreme Values, Springer,
   sec. 2.6 (asymptotic normality of the MLE, observed information), sec. 4 (threshold models,
   declustering).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from numpy.typing import ArrayLike, NDArray

from engine.errors import ConvergenceError, EngineInputError

FloatArray = NDArray[np.float64]

EULER_GAMMA = float(np.euler_gamma)
# Asymptotic variances of the location estimate, in units of beta^2 / n (see module docstring).
_VAR_LOC_MLE = 1.0 + 6.0 * (1.0 - EULER_GAMMA) ** 2 / np.pi**2
_VAR_SCALE_MLE = 6.0 / np.pi**2
_GUMBEL_SKEW = 12.0 * np.sqrt(6.0) * 1.2020569031595942 / np.pi**3
_GUMBEL_EXCESS_KURT = 2.4


def _mom_loc_variance() -> float:
    """var(mu_mom) n / beta^2 by the delta method on (sample mean, sample std)."""
    var_x = np.pi**2 / 6.0  # in beta^2
    c = EULER_GAMMA * np.sqrt(6.0) / np.pi
    var_m = var_x
    var_s = (_GUMBEL_EXCESS_KURT + 2.0) * var_x / 4.0
    cov_ms = _GUMBEL_SKEW * var_x / 2.0
    return float(var_m + c**2 * var_s - 2.0 * c * cov_ms)


_VAR_LOC_MOM = _mom_loc_variance()


@dataclass(frozen=True)
class ExtremeEstimate:
    """An extreme-value estimate with the method and the parameters it came from.

    Attributes
    ----------
    method : str
        ``'rayleigh'``, ``'gumbel_moments'``, ``'gumbel_mle'`` or ``'weibull_peaks'``.
    value : ndarray
        The MPM, record units, one per channel.
    parameters : dict of str to ndarray
        The fitted or input parameters (named in each function's docstring).
    ci_low, ci_high : ndarray or None
        Confidence interval on ``value`` where the method gives one.
    confidence : float or None
        Its level (e.g. 0.90).
    notes : str
        How the number was obtained (duration, CI method, threshold rule).
    """

    method: str
    value: FloatArray
    parameters: dict[str, FloatArray] = field(default_factory=dict)
    ci_low: FloatArray | None = None
    ci_high: FloatArray | None = None
    confidence: float | None = None
    notes: str = ""


def _positive(name: str, value: float) -> float:
    if not (np.isfinite(value) and value > 0):
        raise EngineInputError(f"{name} must be finite and > 0, got {value!r}")
    return float(value)


def rayleigh_mpm(
    mean: ArrayLike, std: ArrayLike, tz_s: ArrayLike, duration_s: float
) -> ExtremeEstimate:
    """Narrow-band Gaussian MPM, ``mean + std sqrt(2 ln N)`` with ``N = duration / Tz``.

    Parameters
    ----------
    mean, std : array_like
        Mean and standard deviation of the response, record units (broadcast together).
    tz_s : array_like
        Mean zero up-crossing period, s (e.g. :attr:`RecordStatistics.tz_s`).
    duration_s : float
        Storm duration, s (e.g. 10800 for 3 hours).

    Returns
    -------
    ExtremeEstimate
        ``method='rayleigh'``, parameters ``mean``, ``std``, ``tz_s``, ``n_cycles``.
    """
    dur = _positive("duration_s", duration_s)
    mu, sd, tz = np.broadcast_arrays(
        np.asarray(mean, float), np.asarray(std, float), np.asarray(tz_s, float)
    )
    if np.any(sd < 0) or np.any(tz <= 0):
        raise EngineInputError("std must be >= 0 and tz_s > 0 (s) for the Rayleigh MPM")
    n = dur / tz
    value = mu + sd * np.sqrt(2.0 * np.log(np.maximum(n, 1.0)))
    return ExtremeEstimate(
        method="rayleigh",
        value=value,
        parameters={"mean": mu, "std": sd, "tz_s": tz, "n_cycles": n},
        notes=f"narrow-band Gaussian, N = {dur:g} s / Tz",
    )


def _maxima_rows(maxima: ArrayLike, axis: int) -> tuple[FloatArray, tuple[int, ...]]:
    m = np.asarray(maxima, dtype=float)
    if m.ndim == 0:
        raise EngineInputError("maxima must have a seed axis; got a scalar")
    if not -m.ndim <= axis < m.ndim:
        raise EngineInputError(f"axis {axis} is out of range for maxima of shape {m.shape}")
    m = np.moveaxis(m, axis, -1)
    if m.shape[-1] < 3:
        raise EngineInputError(
            f"a Gumbel fit needs at least 3 maxima (seeds) along axis {axis}, got {m.shape[-1]}"
        )
    if not np.all(np.isfinite(m)):
        raise EngineInputError("maxima must be finite")
    return m.reshape(-1, m.shape[-1]), m.shape[:-1]


def gumbel_moments_fit(maxima: FloatArray) -> tuple[FloatArray, FloatArray]:
    """Method-of-moments Gumbel location and scale of each row of ``maxima`` (rows, n).

    ``beta = s sqrt(6) / pi`` with the sample std ``s`` (ddof = 1), ``mu = mean - gamma_E beta``.
    """
    s = maxima.std(axis=-1, ddof=1)
    beta = s * np.sqrt(6.0) / np.pi
    return maxima.mean(axis=-1) - EULER_GAMMA * beta, beta


def gumbel_mle_vectorised(
    maxima: FloatArray, *, tol: float = 1e-12, max_iter: int = 100
) -> tuple[FloatArray, FloatArray]:
    """Gumbel maximum-likelihood location and scale of each row of ``maxima`` (..., n).

    Newton iterations on the profile equation for beta,
    ``beta = mean(x) - sum(x e^{-x/beta}) / sum(e^{-x/beta})``, then
    ``mu = -beta ln(mean(e^{-x/beta}))`` (Coles 2001 sec. 3.3.2 likelihood); started from the
    moments estimate. Used for bootstrap replicas, where a per-replica ``scipy.stats`` fit
    would be too slow; it agrees with ``scipy.stats.gumbel_r.fit`` (tested).
    """
    x = np.asarray(maxima, dtype=float)
    centre = x.mean(axis=-1, keepdims=True)
    z = x - centre  # shift for conditioning; the scale equation is shift-invariant
    beta = np.maximum(z.std(axis=-1) * np.sqrt(6.0) / np.pi, 1e-300)
    xbar = 0.0
    for _ in range(max_iter):
        b = beta[..., None]
        e = np.exp(-(z - z.max(axis=-1, keepdims=True)) / b)
        s0 = e.sum(axis=-1)
        s1 = (z * e).sum(axis=-1)
        s2 = (z * z * e).sum(axis=-1)
        g = beta - xbar + s1 / s0
        # d/dbeta of s1/s0 = (s2 s0 - s1^2) / (s0^2 beta^2)
        dg = 1.0 + (s2 * s0 - s1 * s1) / (s0 * s0 * beta * beta)
        step = g / dg
        beta = np.where(beta - step > 0, beta - step, 0.5 * beta)
        if np.all(np.abs(step) <= tol * np.maximum(beta, 1e-300)):
            break
    else:
        raise ConvergenceError(f"Gumbel MLE did not converge in {max_iter} Newton iterations")
    zmax = z.max(axis=-1)
    mu = zmax - beta * np.log(np.mean(np.exp(-(z - zmax[..., None]) / beta[..., None]), axis=-1))
    return mu + centre[..., 0], beta


def gumbel_mpm(
    maxima: ArrayLike,
    *,
    axis: int = 0,
    method: str = "mle",
    duration_ratio: float = 1.0,
    confidence: float = 0.90,
    ci: str = "asymptotic",
    n_bootstrap: int = 1000,
    rng: np.random.Generator | None = None,
) -> ExtremeEstimate:
    """MPM from a Gumbel fit to per-seed maxima, with a confidence interval.

    Parameters
    ----------
    maxima : array_like, shape (..., n_seeds, ...)
        One maximum per seed along ``axis``, each the maximum of a record of duration T
        (e.g. :attr:`RecordStatistics.max` of shape (n_seeds, n_channels)); at least 3.
    axis : int, optional
        Seed axis (default 0).
    method : {'mle', 'moments'}
        Maximum likelihood (``scipy.stats.gumbel_r.fit``) or the method of moments.
    duration_ratio : float, optional
        Storm duration / T (default 1: the MPM of a T-duration maximum, the location).
    confidence : float, optional
        Level of the interval, in (0, 1).
    ci : {'asymptotic', 'bootstrap'}
        Normal interval from the asymptotic variance, or the percentile interval of
        ``n_bootstrap`` nonparametric resamples of the maxima (needs ``rng``).
    n_bootstrap : int, optional
    rng : numpy.random.Generator, optional
        Source of the bootstrap resamples.

    Returns
    -------
    ExtremeEstimate
        ``method='gumbel_mle'`` or ``'gumbel_moments'``; parameters ``location``, ``scale``,
        ``n_maxima``, ``duration_ratio``; ``value = location + scale ln(duration_ratio)``.
    """
    from scipy import stats as sp_stats  # lazy: scipy.stats takes ~1 s to import

    rows, shape = _maxima_rows(maxima, axis)
    k = _positive("duration_ratio", duration_ratio)
    if not 0.0 < confidence < 1.0:
        raise EngineInputError(f"confidence must be in (0, 1), got {confidence!r}")
    if method == "mle":
        fits = [sp_stats.gumbel_r.fit(r) for r in rows]
        loc = np.array([f[0] for f in fits])
        scale = np.array([f[1] for f in fits])
        var_loc = _VAR_LOC_MLE
    elif method == "moments":
        loc, scale = gumbel_moments_fit(rows)
        var_loc = _VAR_LOC_MOM
    else:
        raise EngineInputError(f"method must be 'mle' or 'moments', got {method!r}")
    n = rows.shape[-1]
    value = loc + scale * np.log(k)
    if ci == "asymptotic":
        # var(mu + beta ln k) with the MLE covariance; cov(mu, beta) = 6 (1 - gamma)/pi^2 b^2/n
        lnk = np.log(k)
        if method == "mle":
            cov = 6.0 * (1.0 - EULER_GAMMA) / np.pi**2
            var = var_loc + 2.0 * lnk * cov + lnk**2 * _VAR_SCALE_MLE
        else:
            var = var_loc + lnk**2 * 1.1  # var(beta_mom) = 1.1 beta^2 / n; cov omitted
        z = sp_stats.norm.ppf(0.5 + confidence / 2.0)
        half = z * scale * np.sqrt(var / n)
        lo, hi = value - half, value + half
        ci_note = f"asymptotic normal {confidence:.0%} interval"
    elif ci == "bootstrap":
        if rng is None:
            raise EngineInputError("ci='bootstrap' needs rng (a numpy.random.Generator)")
        if n_bootstrap < 50:
            raise EngineInputError(f"n_bootstrap must be >= 50, got {n_bootstrap}")
        idx = rng.integers(0, n, size=(n_bootstrap, n))
        samples = rows[:, idx]  # (rows, n_bootstrap, n)
        fit = gumbel_mle_vectorised if method == "mle" else gumbel_moments_fit
        b_loc, b_scale = fit(samples)
        b_val = b_loc + b_scale * np.log(k)
        q = (1.0 - confidence) / 2.0
        lo, hi = np.quantile(b_val, [q, 1.0 - q], axis=-1)
        ci_note = f"nonparametric bootstrap ({n_bootstrap} resamples) {confidence:.0%} interval"
    else:
        raise EngineInputError(f"ci must be 'asymptotic' or 'bootstrap', got {ci!r}")
    return ExtremeEstimate(
        method=f"gumbel_{method}",
        value=value.reshape(shape),
        parameters={
            "location": loc.reshape(shape),
            "scale": scale.reshape(shape),
            "n_maxima": np.full(shape, float(n)),
            "duration_ratio": np.full(shape, k),
        },
        ci_low=np.asarray(lo).reshape(shape),
        ci_high=np.asarray(hi).reshape(shape),
        confidence=float(confidence),
        notes=f"Gumbel fit to {n} per-seed maxima; MPM = mode = location + scale ln({k:g}); "
        + ci_note,
    )


def declustered_peaks(
    record: FloatArray, dt: float, threshold: float, decluster_s: float
) -> FloatArray:
    """Cluster maxima of one record above ``threshold``.

    A cluster is a run of samples above the threshold; clusters that start less than
    ``decluster_s`` after the previous cluster ended are merged into it; the largest sample of
    each cluster is its peak (Coles 2001 sec. 5.3.2, runs declustering).
    """
    above = record > threshold
    if not above.any():
        return np.empty(0)
    edges = np.diff(above.astype(np.int8), prepend=0, append=0)
    starts = np.flatnonzero(edges == 1)
    ends = np.flatnonzero(edges == -1)  # exclusive
    # From one run's start to the next run's start only the run itself is above the threshold.
    run_max = np.maximum.reduceat(record, starts)
    gap_s = (starts[1:] - ends[:-1]) * dt
    new_cluster = np.concatenate(([True], gap_s >= decluster_s))
    return np.maximum.reduceat(run_max, np.flatnonzero(new_cluster))


def weibull_peaks_mpm(
    x: ArrayLike,
    dt: float,
    *,
    duration_s: float,
    threshold_std: float = 1.0,
    decluster_s: float | None = None,
    parameters: int = 2,
) -> ExtremeEstimate:
    """MPM from a Weibull fit to declustered peaks over a threshold, pooled over seeds.

    Parameters
    ----------
    x : array_like, shape (n_seeds, ..., n_samples)
        Records: seeds first, time last, channels between (any number of axes, or none).
    dt : float
        Sample interval, s.
    duration_s : float
        Storm duration, s, for the expected number of peaks ``N = rate * duration``.
    threshold_std : float, optional
        Threshold ``u = mean + threshold_std * std`` of the pooled record (default 1.0).
    decluster_s : float, optional
        Runs above u separated by less than this are one cluster (default: the pooled mean
        zero up-crossing period, so about one peak per cycle).
    parameters : {2, 3}
        2: Weibull of the excesses over u with location fixed at 0; 3: location fitted too.

    Returns
    -------
    ExtremeEstimate
        ``method='weibull_peaks'``; parameters ``threshold``, ``shape``, ``scale``,
        ``location``, ``n_peaks``, ``peak_rate_per_s``, ``n_expected``.
    """
    from scipy import stats as sp_stats  # lazy: scipy.stats takes ~1 s to import

    xa = np.asarray(x, dtype=float)
    if xa.ndim < 2:
        raise EngineInputError(f"x must be (n_seeds, ..., n_samples), got shape {xa.shape}")
    if not np.all(np.isfinite(xa)):
        raise EngineInputError("x must be finite for the Weibull peak analysis")
    _positive("dt", dt)
    dur = _positive("duration_s", duration_s)
    if parameters not in (2, 3):
        raise EngineInputError(f"parameters must be 2 or 3, got {parameters!r}")
    n_seeds, n = xa.shape[0], xa.shape[-1]
    mid = xa.shape[1:-1]
    rec = np.moveaxis(xa, 0, -2).reshape(-1, n_seeds, n)
    out = {k: np.empty(rec.shape[0]) for k in ("value", "u", "c", "scale", "loc", "np", "rate")}
    from engine.post.statistics import record_statistics  # cycle period for the default

    for i, ch in enumerate(rec):
        mean, std = ch.mean(), ch.std()
        u = mean + threshold_std * std
        if decluster_s is None:
            tz = float(np.nanmean(record_statistics(ch, dt).tz_s))
            gap = tz if np.isfinite(tz) else 0.0
        else:
            gap = float(decluster_s)
        peaks = np.concatenate([declustered_peaks(r, dt, u, gap) for r in ch])
        exc = peaks - u
        if exc.size < 10:
            raise EngineInputError(
                f"only {exc.size} declustered peaks above the threshold in channel {i}; lower "
                "threshold_std or give longer records (need >= 10)"
            )
        if parameters == 2:
            c, loc, scale = sp_stats.weibull_min.fit(exc, floc=0.0)
        else:
            c, loc, scale = sp_stats.weibull_min.fit(exc)
        rate = exc.size / (n_seeds * n * dt)
        n_exp = rate * dur
        p = 1.0 - 1.0 / max(n_exp, 1.0 + 1e-12)
        out["value"][i] = u + sp_stats.weibull_min.ppf(p, c, loc=loc, scale=scale)
        out["u"][i], out["c"][i], out["scale"][i], out["loc"][i] = u, c, scale, loc
        out["np"][i], out["rate"][i] = exc.size, rate
    rs = {k: v.reshape(mid) for k, v in out.items()}
    return ExtremeEstimate(
        method="weibull_peaks",
        value=rs["value"],
        parameters={
            "threshold": rs["u"],
            "shape": rs["c"],
            "scale": rs["scale"],
            "location": rs["loc"],
            "n_peaks": rs["np"],
            "peak_rate_per_s": rs["rate"],
            "n_expected": rs["rate"] * dur,
        },
        notes=(
            f"{parameters}-parameter Weibull of excesses over mean + {threshold_std:g} std, "
            "runs declustered, pooled over seeds; MPM = u + F^-1(1 - 1/N), "
            f"N = rate x {dur:g} s"
        ),
    )
