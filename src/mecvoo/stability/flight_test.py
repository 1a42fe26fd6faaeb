"""The stick-fixed neutral point from flight-test trim data (Etkin & Reid, ch. 2; Nelson, ch. 2).

Numeric only: a least-squares fit of measured elevator trim lines, or of trim slopes read off a
figure, against the CG positions at which they were flown.
"""

from __future__ import annotations

import math as _math
from typing import Any, NamedTuple

import numpy as np

from mecvoo._aero import CHORD, MAC_FRACTION, STATION
from mecvoo._backend import FLAG, Optional, Real, accepts, finite_array

__all__ = ["NeutralPointFit", "neutral_point_from_trim"]


class NeutralPointFit(NamedTuple):
    """Stick-fixed neutral point from trim data at several CG positions (see
    :func:`neutral_point_from_trim`)."""

    h_n: float  #: the neutral point, fraction of the MAC
    std_error: float  #: its standard error (delta method on the regression covariance)
    h: np.ndarray  #: the distinct CG positions, ascending [fraction of the MAC]
    slopes: np.ndarray  #: d delta_trim / d C_L at each CG [rad]
    slope_std_errors: np.ndarray  #: their standard errors (NaN for slopes given directly)
    intercepts: np.ndarray  #: delta at C_L = 0: one common value, or one per CG (none given)
    slope_line: np.ndarray  #: (c0, c1) of slope = c0 + c1 h (h_n = -c0 / c1)
    slope_line_covariance: np.ndarray  #: 2x2 covariance of (c0, c1)
    residual_std: float  #: standard deviation of the residuals [rad]
    dof: int  #: degrees of freedom of the regression
    linearity_chi2: float  #: chi^2 of the slopes about their line (K - 2 degrees of freedom)
    x_n: float | None  #: the neutral point's station [m], when the CG was given as stations


SAMPLES = Optional(Real("an array of trimmed lift coefficients", example=0.5))
ANGLES = Optional(Real("an array of elevator angles in radians", example=-0.02))
SLOPES = Optional(Real("an array of trim slopes d delta_trim / d C_L in radians", example=-0.05))


@accepts(
    CL=SAMPLES,
    delta_trim=ANGLES,
    h_cg=Optional(MAC_FRACTION),
    x_cg=Optional(STATION),
    x_mac_le=Optional(STATION),
    c=Optional(CHORD),
    slopes=SLOPES,
    common_intercept=FLAG,
    symbolic="is numeric (a least-squares fit): give numbers",
)
def neutral_point_from_trim(
    CL: Any = None,
    delta_trim: Any = None,
    h_cg: Any = None,
    *,
    x_cg: Any = None,
    x_mac_le: Any = None,
    c: Any = None,
    slopes: Any = None,
    common_intercept: bool = True,
) -> NeutralPointFit:
    """Stick-fixed neutral point from flight-test trim data (Etkin & Reid, ch. 2; Nelson, ch. 2).

    The trim curves ``delta_trim(C_L)`` measured at several CG positions ``h_k`` are straight
    lines ``delta = a_k + b_k C_L`` whose slopes ``b_k = d delta_trim / d C_L`` are
    proportional to the static margin (:func:`~mecvoo.stability.elevator_trim_gradient`):
    ``b = c0 + c1 h`` vanishes at ``h_n = -c0 / c1``.

    From samples (``CL``, ``delta_trim``), two least-squares steps:

    1. the lines, by one regression over all samples; with ``common_intercept=True`` (default)
       they share one intercept, as they do exactly in the linear model (at ``C_L = 0`` the
       moment is a couple, so the trim there does not depend on the CG). The residual variance
       ``s^2`` (``N - K - 1`` degrees of freedom) scales the covariance of the slopes;
    2. the slopes against ``h`` by generalised least squares with that covariance, and
       ``h_n = -c0 / c1`` with the standard error of the delta method,
       ``var(h_n) = (var(c0) + 2 h_n cov(c0, c1) + h_n^2 var(c1)) / c1^2``.

    From ``slopes`` read off a figure (one per CG), only the second step, by ordinary least
    squares (the standard error from the scatter about the line needs three CG positions or
    more). The CG positions are fractions of the MAC (``h_cg``) or stations in metres
    (``x_cg``, with the MAC's leading edge ``x_mac_le`` and length ``c``; the result then
    gives the neutral point's station ``x_n`` too).

    Parameters
    ----------
    CL : 1-d array, optional
        Trimmed lift coefficient of each sample [-].
    delta_trim : 1-d array, optional
        Elevator angle of each sample [rad].
    h_cg : 1-d array, optional
        CG of each sample (or of each slope) [fraction of the MAC]. Samples with equal CG form
        one trim line; at least two CG positions, and two distinct ``C_L`` at each, are needed.
    x_cg : 1-d array, optional, keyword only
        The CG positions as stations [m] (aft), instead of ``h_cg``.
    x_mac_le : float, optional, keyword only
        Station of the MAC's leading edge [m], with ``x_cg``.
    c : float, optional, keyword only
        Mean aerodynamic chord [m], with ``x_cg``.
    slopes : 1-d array, optional, keyword only
        Trim slopes ``d delta_trim / d C_L`` [rad], one per CG, instead of samples.
    common_intercept : bool, keyword only
        Share the intercept between lines (default) or fit one per CG (samples only).

    Returns
    -------
    NeutralPointFit

    Examples
    --------
    >>> CL = [0.3, 0.6, 0.9] * 2
    >>> h = [0.20] * 3 + [0.30] * 3
    >>> delta = [-0.02 - 0.5 * (0.45 - hk) * cl for cl, hk in zip(CL, h)]
    >>> round(neutral_point_from_trim(CL, delta, h).h_n, 12)
    0.45
    >>> fit = neutral_point_from_trim(x_cg=[2.40, 2.55], x_mac_le=2.1, c=1.5,
    ...                               slopes=[-0.125, -0.075])
    >>> round(fit.h_n, 12), round(fit.x_n, 12)
    (0.45, 2.775)
    """
    positions, where = _cg_positions(h_cg, x_cg, x_mac_le, c)
    if slopes is not None:
        if CL is not None or delta_trim is not None:
            raise ValueError("slopes must be given instead of CL and delta_trim, not with them")
        fit = _from_slopes(_vector(slopes, "slopes"), positions, where)
    else:
        if CL is None or delta_trim is None:
            raise ValueError(
                "CL and delta_trim must be given (the trim samples), or slopes (one per CG)"
            )
        fit = _from_samples(
            _vector(CL, "CL"),
            _vector(delta_trim, "delta_trim"),
            positions,
            where,
            common_intercept,
        )
    if x_cg is None:
        return fit
    return fit._replace(x_n=float(x_mac_le + fit.h_n * c))


def _vector(values: Any, name: str) -> np.ndarray:
    return finite_array(values, name, "a 1-d array of numbers", (None,))


def _cg_positions(h_cg, x_cg, x_mac_le, c) -> tuple[np.ndarray, str]:
    if (h_cg is None) == (x_cg is None):
        raise ValueError(
            "h_cg (fractions of the MAC) or x_cg (stations) must be given, one of them"
        )
    if h_cg is not None:
        if x_mac_le is not None or c is not None:
            raise ValueError("x_mac_le and c go with x_cg (stations), not with h_cg")
        return _vector(h_cg, "h_cg"), "h_cg"
    if x_mac_le is None or c is None:
        raise ValueError("x_mac_le and c must be given with x_cg, to turn stations into h")
    fractions = (_vector(x_cg, "x_cg") - float(x_mac_le)) / float(c)
    MAC_FRACTION.normalise(fractions, "x_cg (as a fraction of the MAC)")
    return fractions, "x_cg"


def _line(h: np.ndarray, slopes: np.ndarray, weights: np.ndarray):
    """Weighted least squares ``slope = c0 + c1 h``: (c0, c1), their unscaled covariance and
    the misfit of the slopes."""
    H = np.column_stack([np.ones(len(h)), h])
    M = H.T @ weights @ H
    line = np.linalg.solve(M, H.T @ weights @ slopes)
    if line[1] == 0:
        raise ValueError("the trim slopes do not change with the CG: no neutral point can be found")
    return line, np.linalg.inv(M), slopes - H @ line


def _neutral(line: np.ndarray, covariance: np.ndarray) -> tuple[float, float]:
    """``h_n = -c0 / c1`` and its standard error by the delta method."""
    c0, c1 = line
    h_n = -c0 / c1
    gradient = np.array([-1.0, -h_n]) / c1
    return float(h_n), _sqrt(float(gradient @ covariance @ gradient))


def _from_slopes(slopes: np.ndarray, positions: np.ndarray, where: str) -> NeutralPointFit:
    if slopes.shape != positions.shape:
        raise ValueError(
            f"slopes and {where} must have one value per CG, got {slopes.size} and {positions.size}"
        )
    order = np.argsort(positions)
    h, slopes = positions[order], slopes[order]
    if np.unique(h).size != h.size or h.size < 2:
        raise ValueError(f"{where} must hold at least 2 distinct CG positions, one per slope")
    dof = h.size - 2
    line, unscaled, misfit = _line(h, slopes, np.eye(h.size))
    s2 = float(misfit @ misfit) / dof if dof > 0 else _math.nan
    covariance = s2 * unscaled
    h_n, std_error = _neutral(line, covariance)
    return NeutralPointFit(
        h_n,
        std_error,
        h,
        slopes,
        np.full(h.size, _math.nan),
        np.empty(0),
        line,
        covariance,
        _sqrt(s2),
        dof,
        _math.nan,
        None,
    )


def _from_samples(CL, delta, positions, where, common_intercept) -> NeutralPointFit:
    if delta.shape != CL.shape or positions.shape != CL.shape:
        raise ValueError(
            f"CL, delta_trim and {where} must be 1-d arrays of one length, got lengths "
            f"{CL.size}, {delta.size} and {positions.size}"
        )
    h, group = np.unique(positions, return_inverse=True)
    K, N = len(h), len(CL)
    if K < 2:
        raise ValueError(
            f"{where} must take at least 2 distinct CG positions to extrapolate to the neutral "
            f"point, got {K}: {h.tolist()}"
        )
    for k in range(K):
        if np.unique(CL[group == k]).size < 2:
            raise ValueError(
                f"CL must take at least 2 distinct values at each CG, got "
                f"{np.unique(CL[group == k]).tolist()} at h = {h[k]!r}"
            )
    rows = np.arange(N)
    if common_intercept:
        X = np.zeros((N, 1 + K))
        X[:, 0] = 1.0
        X[rows, 1 + group] = CL
        slope_columns = np.arange(1, 1 + K)
    else:
        X = np.zeros((N, 2 * K))
        X[rows, group] = 1.0
        X[rows, K + group] = CL
        slope_columns = np.arange(K, 2 * K)
    coef, *_ = np.linalg.lstsq(X, delta, rcond=None)
    dof = N - X.shape[1]
    residual = delta - X @ coef
    s2 = float(residual @ residual) / dof if dof > 0 else _math.nan
    unscaled = np.linalg.inv(X.T @ X)
    slopes = coef[slope_columns]
    V = unscaled[np.ix_(slope_columns, slope_columns)]
    W = np.linalg.inv(V)
    line, unscaled_line, misfit = _line(h, slopes, W)
    covariance = s2 * unscaled_line
    h_n, std_error = _neutral(line, covariance)
    chi2 = float(misfit @ W @ misfit) / s2 if s2 > 0 else _math.nan
    intercepts = coef[:1] if common_intercept else coef[:K]
    return NeutralPointFit(
        h_n,
        std_error,
        h,
        slopes,
        np.sqrt(s2 * np.diag(V)),
        intercepts,
        line,
        covariance,
        _sqrt(s2),
        dof,
        chi2,
        None,
    )


def _sqrt(value: float) -> float:
    return _math.sqrt(value) if value >= 0 else _math.nan
