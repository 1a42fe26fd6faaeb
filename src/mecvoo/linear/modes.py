"""The modes of a linear flight model, labelled from their eigenvectors.

:func:`modes` finds the eigenvalues and eigenvectors of ``A`` and names each mode from what
moves in it, not from the order of the eigenvalues: every eigenvector is turned into the
amplitudes of a few physical quantities (relative airspeed ``dV/V``, angle of attack, sideslip,
pitch, bank and heading in stability axes, height and position scaled by ``g/V^2``; a rate over
``|lambda|`` stands for an attitude the model does not have). Then

* longitudinal (speed, angle of attack, pitch dominate) or lateral (sideslip, bank, heading);
* longitudinal: the oscillation in which the angle of attack moves more than the relative speed
  is the **short period**, the one in which the speed moves more is the **phugoid**; real roots
  of the same character pair up into an overdamped mode of that name; one oscillation with one
  real root of each character left over is the **third oscillation** (an aft centre of gravity:
  Etkin & Reid, *Dynamics of Flight*, 3rd ed., 1996, chapter 6, on reduced pitch stiffness),
  and the real roots are ``"short_period_real"`` and ``"phugoid_real"``; a height-dominated root,
  or beside an oscillating short period and phugoid a real root that moves the height, is
  ``"altitude"`` (the height mode of the density gradient);
* lateral: of two oscillations the one with more sideslip is the **dutch roll** and the other the
  coupled **roll_spiral** oscillation; of the real roots the one with the larger share of heading
  is the **spiral**, the other the **roll** subsidence; a pure heading root is ``"heading"``,
  pure position roots ``"x_position"``, ``"y_position"``.

Each :class:`Mode` gives its eigenvalue(s), natural frequency, damping ratio, period,
time to half or double amplitude, time constant (real modes) and eigenvector, normalised with
``theta = 1`` (longitudinal) or ``phi = 1`` (lateral) at zero phase, the normalisation of the
eigenvector tables of Etkin & Reid's chapter 6 as we recall it (not checked against the page);
the largest component where that state is absent.
"""

from __future__ import annotations

import math
from collections.abc import Iterator, Mapping
from dataclasses import dataclass
from functools import lru_cache
from operator import itemgetter
from typing import Any

import numpy as np

from mecvoo._backend import accepts
from mecvoo.linear import states as _states
from mecvoo.linear._arguments import NUMERIC_MODEL
from mecvoo.linear.states import Reference

__all__ = ["Mode", "Modes", "modes"]

#: quantities measured in each eigenvector: name, variable, axes, scale kind
_PROBES = (
    ("speed", "V", "body"),
    ("alpha", "alpha", "body"),
    ("beta", "beta", "body"),
    ("pitch", "theta", "body"),
    ("roll", "phi", "stability"),
    ("yaw", "psi", "stability"),
    ("q", "q", "body"),
    ("p", "p", "stability"),
    ("r", "r", "stability"),
    ("altitude", "h", "body"),
    ("x", "x", "body"),
    ("y", "y", "body"),
)
_MEASURES = ("speed", "alpha", "beta", "pitch", "roll", "yaw", "altitude", "x", "y")
_ATTITUDE_FROM_RATE = {"pitch": "q", "roll": "p", "yaw": "r"}
_NEEDS_REFERENCE = {"u", "v", "w", "V", "x", "y", "z", "h", "x_n", "y_n", "z_n"}
_PURE = 1e-8  # a component this small relative to the mode's largest is "not moving"


def _probe_matrix(model) -> tuple[np.ndarray, np.ndarray]:
    """Rows mapping the model's states to the measured quantities, and which of them are
    rates standing for attitudes (to be divided by ``|lambda|``)."""
    reference = model.reference
    if reference is None:
        needing = [s for s in model.states if s in _NEEDS_REFERENCE]
        if needing:
            raise ValueError(
                f"labelling modes with the states {needing} needs the model's reference "
                "condition (LinearModel(..., reference=Reference(V, alpha0, theta0)))"
            )
        reference = Reference(1.0)
    if reference.symbolic:
        raise TypeError("modes need a numeric model: give the symbols values with subs()")
    unknown = [s for s in model.states if s not in _states.VARIABLES]
    if unknown:
        raise ValueError(f"cannot label modes of states {unknown} (unknown variables)")
    tables = _states._tables(reference)
    rows = np.concatenate((tables["body"][0], tables["stability"][0]))[_PROBE_TABLE_ROWS]
    selection = _body_columns(model.states, model.axes)
    if selection is not None:  # the body states themselves, in some order
        columns, unused = selection
        probes = rows[:, columns]
        available = ~rows[:, unused].any(axis=1) if unused else _ALL_PROBES
    else:
        old = _states.state_rows(model.states, model.axes, reference)
        used = old.any(axis=0)
        if used.sum() == len(model.states):  # every named form: a square change of variables
            probes = rows[:, used] @ np.linalg.inv(old[:, used])
            available = ~rows[:, ~used].any(axis=1)
        else:
            solution, *_ = np.linalg.lstsq(old.T, rows.T, rcond=None)
            probes = solution.T
            error = np.abs(probes @ old - rows).max(axis=1)
            available = error <= 1e-9 * np.maximum(np.abs(rows).max(axis=1), 1e-300)
    # one row per measure; a rate stands for a missing attitude (flagged: divide by |lambda|)
    if available is _ALL_PROBES:
        over_lambda = _NO_RATES
        measure_rows = probes[_MEASURE_DIRECT]
    else:
        direct = available[_MEASURE_DIRECT]
        over_lambda = ~direct & _MEASURE_HAS_RATE & available[_MEASURE_RATE]
        measure_rows = probes[np.where(over_lambda, _MEASURE_RATE, _MEASURE_DIRECT)]
        measure_rows[~direct & ~over_lambda] = 0.0  # neither the quantity nor its rate
    V = float(reference.V)  # speed as dV/V, lengths as g x / V^2 (none of them is a rate)
    scales = {"speed": 1 / V, **dict.fromkeys(_LENGTHS, float(reference.g) / (V * V))}
    measure_rows *= np.array([scales.get(m, 1.0) for m in _MEASURES])[:, None]
    return measure_rows, over_lambda


_PROBE_ORDER = sorted(range(len(_PROBES)), key=lambda i: _PROBES[i][2] != "body")
_PROBE_BODY = [_PROBES[i][1] for i in _PROBE_ORDER if _PROBES[i][2] == "body"]
_PROBE_STABILITY = [_PROBES[i][1] for i in _PROBE_ORDER if _PROBES[i][2] == "stability"]
_ROW_OF = {_PROBES[i][0]: k for k, i in enumerate(_PROBE_ORDER)}  # probe name -> row
_LENGTHS = ("altitude", "x", "y")
_ALL_PROBES = np.ones(len(_PROBES), dtype=bool)
_NO_RATES = np.zeros(len(_MEASURES), dtype=bool)
_ALL_PROBES.flags.writeable = _NO_RATES.flags.writeable = False
_MEASURE_DIRECT = np.array([_ROW_OF[name] for name in _MEASURES])
_MEASURE_HAS_RATE = np.array([name in _ATTITUDE_FROM_RATE for name in _MEASURES])
_MEASURE_RATE = np.array([_ROW_OF[_ATTITUDE_FROM_RATE.get(name, name)] for name in _MEASURES])
#: rows of the body table, then of the stability table below it, in probe order
_PROBE_TABLE_ROWS = np.array([_states._ROW_INDEX[name] for name in _PROBE_BODY]
                             + [len(_states._ROW_NAMES) + _states._ROW_INDEX[name]
                                for name in _PROBE_STABILITY])  # fmt: skip


@lru_cache(maxsize=64)
def _body_columns(states: tuple[str, ...], axes: str) -> tuple[tuple[int, ...], list[int]] | None:
    """The body-state column of each state and the unused columns when the states are
    body-axis rigid-body states (their rows are unit rows whatever the reference), else
    None."""
    if axes != "body" or not all(name in _BODY_COLUMN for name in states):
        return None
    columns = tuple(_BODY_COLUMN[name] for name in states)
    return columns, [j for j in range(12) if j not in columns]


#: the rigid-body states (and their aliases x_n, y_n, z_n) by their column of the tables
_BODY_COLUMN = {name: row for name, row in _states._ROW_INDEX.items() if row < 12}


@dataclass(frozen=True)
class Mode:
    """One mode: its eigenvalue(s) and eigenvector; times in seconds, frequencies in rad/s."""

    name: str
    eigenvalues: tuple[complex, ...]  #: one of a complex pair (positive imaginary part), or reals
    vector: np.ndarray  #: eigenvector over the model's states (of the first eigenvalue)
    states: tuple[str, ...]
    group: str  #: "longitudinal" or "lateral"

    @property
    def oscillatory(self) -> bool:
        return len(self.eigenvalues) == 1 and self.eigenvalues[0].imag > 0

    @property
    def sigma(self) -> float:
        """Real part of the (slowest) eigenvalue [1/s]."""
        return max(e.real for e in self.eigenvalues)

    @property
    def wn(self) -> float:
        """Natural frequency ``|lambda|``; for a pair of real roots ``sqrt(l1 l2)`` (NaN if
        their product is negative); for one real root ``|lambda|``."""
        if len(self.eigenvalues) == 2:
            product = self.eigenvalues[0].real * self.eigenvalues[1].real
            return math.sqrt(product) if product > 0 else math.nan
        return abs(self.eigenvalues[0])

    @property
    def zeta(self) -> float:
        """Damping ratio ``-Re(lambda)/|lambda|``; ``-(l1 + l2)/(2 wn)`` for a pair of reals."""
        if len(self.eigenvalues) == 2:
            total = self.eigenvalues[0].real + self.eigenvalues[1].real
            return -total / (2 * self.wn) if self.wn > 0 else math.nan
        if self.oscillatory:
            return -self.eigenvalues[0].real / abs(self.eigenvalues[0])
        return math.nan

    @property
    def damped_frequency(self) -> float:
        """``Im(lambda)`` [rad/s] (0 for real modes)."""
        return self.eigenvalues[0].imag if self.oscillatory else 0.0

    @property
    def period(self) -> float:
        """``2 pi / Im(lambda)`` [s]; NaN for real modes."""
        return 2 * math.pi / self.eigenvalues[0].imag if self.oscillatory else math.nan

    @property
    def time_to_half(self) -> float:
        """``ln 2 / (-sigma)`` [s] for a stable mode (the slowest root); NaN otherwise."""
        return math.log(2) / -self.sigma if self.sigma < 0 else math.nan

    @property
    def time_to_double(self) -> float:
        """``ln 2 / sigma`` [s] for an unstable mode; NaN otherwise."""
        return math.log(2) / self.sigma if self.sigma > 0 else math.nan

    @property
    def time_constant(self) -> float:
        """``-1/lambda`` [s] of a single real root (negative: divergent); NaN otherwise."""
        if len(self.eigenvalues) == 1 and not self.oscillatory:
            value = self.eigenvalues[0].real
            return -1 / value if value != 0 else math.inf
        return math.nan

    @property
    def stable(self) -> bool:
        return self.sigma < 0

    @property
    def magnitude(self) -> dict[str, float]:
        """``|x_i|`` of the normalised eigenvector, by state."""
        return dict(zip(self.states, np.abs(self.vector).tolist(), strict=True))

    @property
    def phase(self) -> dict[str, float]:
        """Phase of each component [rad], relative to the reference state."""
        return dict(zip(self.states, np.angle(self.vector).tolist(), strict=True))

    def summary(self) -> str:
        roots = ", ".join(_complex(e) for e in self.eigenvalues)
        text = f"{self.name:<18} {roots:<26}"
        if self.oscillatory or len(self.eigenvalues) == 2:
            text += f" wn {self.wn:.4g} rad/s, zeta {self.zeta:.4g}"
            if self.oscillatory:
                text += f", period {self.period:.4g} s"
        else:
            text += f" time constant {self.time_constant:.4g} s"
        if self.stable:
            text += f", half amplitude in {self.time_to_half:.4g} s"
        elif self.sigma > 0:
            text += f", doubles in {self.time_to_double:.4g} s"
        return text


def _complex(value: complex) -> str:
    if value.imag > 0:
        return f"{value.real:.4g} ± {value.imag:.4g}j"
    return f"{value.real:.4g}"


class Modes(Mapping):
    """The labelled modes of a model, by name (``modes["phugoid"]``), in eigenvalue order."""

    def __init__(self, found: list[Mode]):
        self._modes = {mode.name: mode for mode in found}

    def __getitem__(self, name: str) -> Mode:
        try:
            return self._modes[name]
        except KeyError:
            raise KeyError(f"no mode {name!r}; this model has {', '.join(self._modes)}") from None

    def __iter__(self) -> Iterator[str]:
        return iter(self._modes)

    def __len__(self) -> int:
        return len(self._modes)

    def __repr__(self) -> str:
        return "\n".join(mode.summary() for mode in self._modes.values())

    def _repr_latex_(self) -> str:
        rows = []
        for mode in self._modes.values():
            roots = ",\\ ".join(
                _complex(e).replace("±", r"\pm").replace("j", r"\,i") for e in mode.eigenvalues
            )
            wn = f"{mode.wn:.4g}" if not math.isnan(mode.wn) else "-"
            zeta = f"{mode.zeta:.4g}" if not math.isnan(mode.zeta) else "-"
            period = f"{mode.period:.4g}" if mode.oscillatory else "-"
            tau = f"{mode.time_constant:.4g}" if not math.isnan(mode.time_constant) else "-"
            name = mode.name.replace("_", r"\ ")
            rows.append(rf"\text{{{name}}} & {roots} & {wn} & {zeta} & {period} & {tau}")
        header = (
            r"\text{mode} & \lambda & \omega_n\ [\mathrm{rad/s}] & \zeta & T\ [\mathrm{s}]"
            r" & \tau\ [\mathrm{s}]"
        )
        body = r"\\ ".join([header, r"\hline " + rows[0], *rows[1:]]) if rows else header
        return rf"$\begin{{array}}{{lrrrrr}}{body}\end{{array}}$"


def _normalised(block: np.ndarray, eigenvalues: list[complex], groups: list[str],
                states: tuple[str, ...]) -> np.ndarray:  # fmt: skip
    """The columns of ``block`` (one eigenvector per mode; the real part for a real
    eigenvalue) scaled so that ``theta`` (longitudinal) or ``phi`` (lateral) is 1, else
    ``q``/``p``, else ``alpha``/``beta``, else the largest component; as rows."""
    block = np.where([e.imag == 0 for e in eigenvalues], block.real, block)
    divisors = []
    for column, sizes, group in zip(block.T.tolist(), np.abs(block).T.tolist(), groups,
                                    strict=True):  # fmt: skip
        largest = max(sizes)
        divisor = column[sizes.index(largest)]
        for k in _normalising(states, group):
            if sizes[k] > 1e-6 * largest:
                divisor = column[k]
                break
        divisors.append(divisor)
    return (block / np.array(divisors)).T.copy()


@lru_cache(maxsize=64)
def _normalising(states: tuple[str, ...], group: str) -> tuple[int, ...]:
    """The indices of the normalising states of a group present in ``states``, in order of
    preference."""
    choices = ("theta", "q", "alpha") if group == "longitudinal" else ("phi", "p", "beta")
    return tuple(states.index(name) for name in choices if name in states)


def _eig(matrix: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``numpy.linalg.eig`` of a finite real matrix through LAPACK's ``dgeev`` directly
    (scipy's wrapper costs a third of numpy's on a 10 x 10 matrix): the same eigenvalues and
    unit eigenvectors, complex pairs as conjugate columns (positive imaginary part first).

    ``dgeev`` returns a pair ``a +- ib`` as the real columns ``a, b``; the complex
    eigenvectors are ``vr T``, with ``T`` the identity but for ``(1, i; 1, -i)`` on each pair.
    """
    global _dgeev
    if _dgeev is None:
        from scipy.linalg.lapack import dgeev as _dgeev
    n = len(matrix)
    if n == 0:
        return np.zeros(0, dtype=complex), np.zeros((0, 0), dtype=complex)
    wr, wi, _, vr, info = _dgeev(matrix, compute_vl=0)
    if info != 0:
        raise np.linalg.LinAlgError(f"the eigenvalues did not converge (LAPACK dgeev info {info})")
    values = wr.astype(complex)
    values.imag = wi
    combine = np.zeros((n, n), dtype=complex)
    combine.ravel()[:: n + 1] = 1.0
    for j, imaginary in enumerate(wi.tolist()):
        if imaginary > 0:
            combine[j + 1, j], combine[j, j + 1], combine[j + 1, j + 1] = 1j, 1.0, -1j
    return values, vr @ combine


_dgeev = None


def _eigen(A: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Eigenvalues and eigenvectors (not of unit length), with pure integrators (states
    nothing depends on: heading, position, height without a density gradient) split off
    exactly: each is ``lambda = 0`` with its own unit vector, and the other eigenvectors are
    completed by ``x_integrator = A21 x / lambda``."""
    used = A.any(axis=0)
    integrators = (~used).nonzero()[0]
    if not len(integrators):
        return _eig(A)
    others = used.nonzero()[0]
    n, k = len(A), len(others)
    inner_values, inner_vectors = _eig(A[others[:, None], others])
    values = np.zeros(n, dtype=complex)
    values[:k] = inner_values
    ordered = np.zeros((n, n), dtype=complex)  # rows: the other states, then the integrators
    ordered[:k, :k] = inner_vectors
    np.divide(A[integrators[:, None], others] @ inner_vectors, inner_values, out=ordered[k:, :k],
              where=inner_values != 0)  # fmt: skip
    ordered.ravel()[k * (n + 1) :: n + 1] = 1.0  # the integrators' unit vectors
    vectors = np.empty_like(ordered)
    vectors[np.concatenate((others, integrators))] = ordered
    return values, vectors


@accepts(model=NUMERIC_MODEL)
def modes(model: Any) -> Modes:
    """The modes of a numeric :class:`~mecvoo.linear.LinearModel`, labelled by eigenvector.

    Works on longitudinal, lateral and combined models in any state form and axes. See the
    module documentation for the rules; a model without a reference condition can be
    labelled only if its states are angles and rates.

    Parameters
    ----------
    model : LinearModel
        A numeric linear model (no free symbols).

    Returns
    -------
    Modes
        The modes by name (``"short_period"``, ``"phugoid"``, ``"roll"``, ``"spiral"``,
        ``"dutch_roll"`` ...): eigenvalues [1/s], natural frequency [rad/s], damping ratio
        [dimensionless] and eigenvector of each.
    """
    A = np.asarray(model.numeric()[0], dtype=float)
    measure_matrix, over_lambda = model._probe
    values, vectors = _eigen(A)
    listed = values.tolist()
    scale = max(max(map(abs, listed)), 1e-12) if listed else 1.0
    chosen, eigenvalues = [], []
    for k, value in enumerate(listed):  # one entry per complex pair, reals made real
        if value.imag > 1e-10 * scale:
            chosen.append(k)
            eigenvalues.append(value)
        elif abs(value.imag) <= 1e-10 * scale:
            chosen.append(k)
            eigenvalues.append(complex(value.real, 0.0))
    unit_vectors = vectors[:, chosen]
    columns = np.abs(measure_matrix @ unit_vectors).T.tolist()  # the measures of each mode
    if over_lambda is not _NO_RATES:
        for i in over_lambda.nonzero()[0].tolist():  # a rate standing for a missing attitude
            for column, e in zip(columns, eigenvalues, strict=True):
                column[i] = column[i] / abs(e) if e != 0 else (math.inf if column[i] else 0.0)
    labelled = _label([e.imag > 0 for e in eigenvalues], columns)
    by_name: dict[str, list[int]] = {}
    for j, (name, _) in labelled.items():
        by_name.setdefault(name, []).append(j)
    for members in by_name.values():
        members.sort(key=lambda j: -eigenvalues[j].real)
    heads = [members[0] for members in by_name.values()]
    groups = [labelled[j][1] for j in heads]
    vectors = _normalised(unit_vectors[:, heads], [eigenvalues[j] for j in heads], groups,
                          model.states)  # fmt: skip
    found = [Mode(name, tuple(eigenvalues[j] for j in members), vector, model.states, group)
             for (name, members), vector, group in zip(by_name.items(), vectors, groups,
                                                       strict=True)]  # fmt: skip
    found.sort(key=lambda mode: -max(map(abs, mode.eigenvalues)))
    return Modes(found)


_M = {name: i for i, name in enumerate(_MEASURES)}
_PURE_MODES = {
    _M["x"]: ("x_position", "longitudinal"),
    _M["y"]: ("y_position", "lateral"),
    _M["yaw"]: ("heading", "lateral"),
    _M["altitude"]: ("altitude", "longitudinal"),
}
_LON_MEASURES = [_M[k] for k in ("speed", "alpha", "pitch", "altitude", "x")]
_LAT_MEASURES = [_M[k] for k in ("beta", "roll", "yaw", "y")]
_LON_OF, _LAT_OF = itemgetter(*_LON_MEASURES), itemgetter(*_LAT_MEASURES)


def _share(a: float, b: float) -> float:
    return a / (a + b) if a + b > 0 and math.isfinite(a + b) else 0.5


def _label(oscillatory: list[bool], columns: list[list[float]]) -> dict[int, tuple[str, str]]:
    """Names for each eigenvalue (one per complex pair): ``{j: (name, group)}``.

    ``columns[j]`` holds the measures of :data:`_MEASURES` for eigenvalue ``j``.
    """
    out: dict[int, tuple[str, str]] = {}
    speed, alpha, pitch, beta = _M["speed"], _M["alpha"], _M["pitch"], _M["beta"]
    roll, yaw, altitude = _M["roll"], _M["yaw"], _M["altitude"]
    shares = {"speed": {}, "beta": {}, "yaw": {}}
    heights = {}  # whether the height moves in the mode
    lon_osc, lon_real, lat_osc, lat_real = [], [], [], []
    for j, m in enumerate(columns):
        second, largest = sorted(m)[-2:]
        dominant = m.index(largest)
        if largest == 0:
            out[j] = (f"mode_{j}", "longitudinal")
        elif dominant in _PURE_MODES and second <= _PURE * largest:
            out[j] = _PURE_MODES[dominant]
        elif max(_LON_OF(m)) >= max(_LAT_OF(m)):
            if not oscillatory[j] and m[altitude] >= 3 * max(m[speed], m[alpha], m[pitch]):
                out[j] = ("altitude", "longitudinal")
            else:
                shares["speed"][j] = _share(m[speed], m[alpha])
                heights[j] = m[altitude] > _PURE * largest
                (lon_osc if oscillatory[j] else lon_real).append(j)
        else:
            shares["beta"][j] = _share(m[beta], m[roll])
            shares["yaw"][j] = _share(m[yaw], m[roll])
            (lat_osc if oscillatory[j] else lat_real).append(j)
    _label_longitudinal(lon_osc, lon_real, shares["speed"], heights, out)
    _label_lateral(lat_osc, lat_real, shares["beta"], shares["yaw"], out)
    return _unique(out)


def _label_longitudinal(oscillations, reals, speed_share, heights, out) -> None:
    group = "longitudinal"
    share = speed_share.__getitem__
    oscillations = sorted(oscillations, key=share)
    if len(oscillations) >= 2:
        # the short period and the phugoid oscillate: a real root that moves the height is the
        # height mode of the density gradient, whatever its share of speed (the ratio of its
        # g h / V^2 to its dV/V is 2 g / (V^2 |rho_H|), below 1 for a fast aircraft)
        for j in [j for j in reals if heights[j]]:
            out[j] = ("altitude", group)
            reals.remove(j)
    alpha_reals = sorted((j for j in reals if share(j) < 0.5), key=share)
    speed_reals = sorted((j for j in reals if share(j) >= 0.5), key=share)
    taken = set()
    if len(oscillations) >= 2:
        out[oscillations[0]] = ("short_period", group)
        out[oscillations[-1]] = ("phugoid", group)
        for j in oscillations[1:-1]:
            out[j] = ("third_oscillation", group)
        taken = {"short_period", "phugoid"}
    elif len(oscillations) == 1:
        j = oscillations[0]
        if len(alpha_reals) >= 2 and len(speed_reals) < 2:
            name = "phugoid"
        elif len(speed_reals) >= 2 and len(alpha_reals) < 2:
            name = "short_period"
        elif not reals:
            name = "short_period" if share(j) < 0.5 else "phugoid"
        else:
            name = "third_oscillation"
        out[j] = (name, group)
        taken = {name}
    for members, name in ((alpha_reals, "short_period"), (speed_reals, "phugoid")):
        if len(members) == 2 and name not in taken:
            for j in members:
                out[j] = (name, group)
        else:
            for j in members:
                out[j] = (f"{name}_real", group)


def _label_lateral(oscillations, reals, beta_shares, yaw_shares, out) -> None:
    group = "lateral"
    beta_share, yaw_share = beta_shares.__getitem__, yaw_shares.__getitem__
    oscillations = sorted(oscillations, key=beta_share, reverse=True)
    dutch_pair = False
    if len(oscillations) >= 2:
        out[oscillations[0]] = ("dutch_roll", group)
        out[oscillations[-1]] = ("roll_spiral", group)
        for j in oscillations[1:-1]:
            out[j] = ("lateral_oscillation", group)
    elif len(oscillations) == 1:
        j = oscillations[0]
        if len(reals) == 2 and all(beta_share(k) > beta_share(j) for k in reals):
            out[j] = ("roll_spiral", group)
            dutch_pair = True
        else:
            out[j] = ("dutch_roll", group)
    if dutch_pair:
        for j in reals:
            out[j] = ("dutch_roll", group)
        return
    if not oscillations and len(reals) == 4:  # an overdamped dutch roll: the two sideslip roots
        by_beta = sorted(reals, key=beta_share)
        for j in by_beta[2:]:
            out[j] = ("dutch_roll", group)
        reals = by_beta[:2]
    reals = sorted(reals, key=yaw_share)
    if len(reals) >= 2:
        out[reals[0]] = ("roll", group)
        out[reals[-1]] = ("spiral", group)
        for j in reals[1:-1]:
            out[j] = ("lateral_real", group)
    elif len(reals) == 1:
        out[reals[0]] = ("spiral" if yaw_share(reals[0]) >= 0.5 else "roll", group)


def _unique(out: dict[int, tuple[str, str]]) -> dict[int, tuple[str, str]]:
    """Names that label single units more than once get a numeric suffix (pairs of reals with
    the same name are one mode and keep it)."""
    pair_names = {"short_period", "phugoid", "dutch_roll"}
    counts: dict[str, int] = {}
    for name, _ in out.values():
        counts[name] = counts.get(name, 0) + 1
    seen: dict[str, int] = {}
    result = {}
    for j in sorted(out):
        name, group = out[j]
        if counts[name] > 1 and not (name in pair_names and counts[name] == 2):
            seen[name] = seen.get(name, 0) + 1
            name = f"{name}_{seen[name]}"
        result[j] = (name, group)
    return result
