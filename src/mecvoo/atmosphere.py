"""The standard atmosphere: U.S. Standard Atmosphere 1976 (= ISA) below 86 km, and the textbook
tropospheric model as a closed form.

:func:`isa` evaluates the 1976 standard [1]_ from a geometric height ``h`` (or a geopotential
height with ``geopotential=True``) between -5 km and 86 km geometric: the 1976 tables start at
-5 km, and above 86 km the standard is a different (diffusive, species-by-species) model.
Python floats take a scalar path on :mod:`math` (about a microsecond a call); numpy arrays of
any shape are evaluated without a Python loop over the points.

The 1976 document states that it is identical with the ICAO Standard Atmosphere (1964) up to
32 km and with the ISO standard (1973) up to 50 km. ICAO Doc 7488/3 (1993) [2]_, which goes to
80 km with the same layers, takes ``M = 28.964420 kg/kmol`` (``R = 287.05287 J/(kg K)``) where
the 1976 standard has ``M0 = 28.9644`` (``R*/M0 = 287.05307``): its pressures are lower by
``7e-7 ln(p0/p)``, i.e. up to 8e-6 (relative) at 80 km, and it has no M/M0 term.

:func:`troposphere` is the single-layer closed form of textbooks, written once against
:func:`mecvoo._backend.namespace` so that the same formula gives sympy expressions, Python
floats and numpy arrays.

The model (1976 standard, Part 1 [1]_)
--------------------------------------
* Geopotential height ``H = r0 h / (r0 + h)`` with ``r0 = 6356766 m``; gravity
  ``g(h) = g0 (r0 / (r0 + h))**2``, ``g0 = 9.80665 m/s^2``.
* Molecular-scale temperature ``T_M = T_M,b + L_b (H - H_b)`` in seven layers (Table 4):

  =====  ============  ==========  =============
  b      H_b [m']      L_b [K/km]  T_M,b [K]
  =====  ============  ==========  =============
  0      0             -6.5        288.15
  1      11 000        0.0         216.65
  2      20 000        1.0         216.65
  3      32 000        2.8         228.65
  4      47 000        0.0         270.65
  5      51 000        -2.8        270.65
  6      71 000        -2.0        214.65
  =====  ============  ==========  =============

  Layer 0 is extended down to -5 km (as the 1976 tables are); layer 6 ends at
  ``H = 84 852 m'`` (``h = 86 km``).
* Pressure from the hydrostatic equation, with ``G = g0 M0 / R*``::

      P = P_b (T_M,b / T_M) ** (G / L_b)           (L_b != 0)
      P = P_b exp(-G (H - H_b) / T_M,b)            (L_b == 0)

  starting from ``P_0 = 101325 Pa``. The layer base pressures ``P_b`` are computed here from
  these formulas at import (not copied from the rounded Table 4); see :data:`LAYERS`.
* Density ``rho = P M0 / (R* T_M)``, speed of sound ``a = sqrt(gamma R* T_M / M0)``, dynamic
  viscosity by Sutherland's law ``mu = beta T**1.5 / (T + S)`` and kinematic viscosity
  ``nu = mu / rho``,
  with ``R* = 8.31432 J/(mol K)``, ``M0 = 28.9644e-3 kg/mol``, ``gamma = 1.4``,
  ``beta = 1.458e-6 kg/(m s K^0.5)``, ``S = 110.4 K``.
* Kinetic temperature ``T = T_M M / M0``. ``M / M0 = 1`` below 80 km geometric; from
  80 km to 86 km it falls to 0.999579 following Table 8, linearly interpolated in ``h`` between
  its 0.5 km entries (:data:`MOLECULAR_WEIGHT_RATIO`). :func:`isa` reports this kinetic
  temperature, as the 1976 tables do (186.87 K at 86 km, where ``T_M = 186.946 K``), and uses it
  in Sutherland's law; pressure, density and speed of sound depend on ``T_M`` only, so the
  ratio changes nothing else. Implementations that report ``T_M`` throughout differ from the
  tables by up to 0.042 % in temperature (0.08 K) above 80 km.

References
----------
.. [1] *U.S. Standard Atmosphere, 1976*, NOAA-S/T 76-1562 (NASA-TM-X-74335), U.S. Government
   Printing Office, Washington, D.C., 1976. Part 1 (equations and constants), Table 4 (layers),
   Table 8 (M/M0 from 80 to 86 km), Part 4 Table I (geometric altitude, SI units).
.. [2] ISO 2533:1975, *Standard Atmosphere*; ICAO Doc 7488/3, *Manual of the ICAO Standard
   Atmosphere* (1993).
"""

from __future__ import annotations

import math as _math
import warnings
from bisect import bisect_right
from fractions import Fraction
from typing import Any, NamedTuple

import mpmath
import numpy as np
import sympy as sp
from sympy.matrices import MatrixBase

from mecvoo._backend import FLAG, LENGTH, REAL, accepts, namespace
from mecvoo.errors import ValidityWarning
from mecvoo.units import g0 as _G0

__all__ = [
    "EARTH_RADIUS",
    "GAMMA",
    "LAYERS",
    "M0",
    "MOLECULAR_WEIGHT_RATIO",
    "R_AIR",
    "R_STAR",
    "SUTHERLAND_BETA",
    "SUTHERLAND_S",
    "TROPOPAUSE",
    "AtmosphereState",
    "Layer",
    "TroposphereState",
    "geometric_height",
    "geopotential_height",
    "isa",
    "isa_expressions",
    "troposphere",
]

# --- constants of the 1976 standard (Part 1) ----------------------------------------------

R_STAR = 8.31432  #: universal gas constant R* as adopted in 1976 [J/(mol K)]
M0 = 28.9644e-3  #: sea-level mean molar mass of air M0 [kg/mol]
R_AIR = R_STAR / M0  #: specific gas constant of air R*/M0 = 287.05307... [J/(kg K)]
EARTH_RADIUS = 6356766  #: r0, the radius used for geopotential height [m] (an exact integer)
GAMMA = 1.4  #: ratio of specific heats
SUTHERLAND_BETA = 1.458e-6  #: Sutherland's constant beta [kg/(m s K^0.5)]
SUTHERLAND_S = 110.4  #: Sutherland's constant S [K]

_P0 = 101325.0  # sea-level pressure [Pa]
_GMR = _G0 * M0 / R_STAR  # hydrostatic constant G = g0 M0 / R* = 0.0341632 K/m


class Layer(NamedTuple):
    """One layer of the 1976 standard below 86 km (SI units; heights are geopotential)."""

    base_geopotential_height: float  #: H_b [m]
    base_temperature: float  #: molecular-scale temperature T_M,b at the base [K]
    base_pressure: float  #: P_b [Pa], computed from the hydrostatic formulas
    lapse_rate: float  #: L_b = dT_M/dH [K/m]


def _layers() -> tuple[Layer, ...]:
    # Table 4 of the 1976 standard: base heights [km'] and lapse rates [K/km'] as decimals. The
    # base temperatures are summed exactly; the base pressures follow from the hydrostatic
    # formulas (module docstring) layer by layer, in 30-digit arithmetic so that the chain of
    # seven layers adds no round-off; each is rounded to a float once.
    bases = [Fraction(km) for km in ("0", "11", "20", "32", "47", "51", "71")]
    lapses = [Fraction(rate) for rate in ("-6.5", "0", "1", "2.8", "0", "-2.8", "-2")]
    temperatures = [Fraction("288.15")]
    for b in range(6):
        temperatures.append(temperatures[b] + lapses[b] * (bases[b + 1] - bases[b]))
    pressures = [_P0]
    with mpmath.workdps(30):

        def exact(value: Fraction) -> mpmath.mpf:
            return mpmath.mpf(value.numerator) / value.denominator

        hydrostatic = exact(Fraction("9.80665") * Fraction("28.9644e-3") / Fraction("8.31432"))
        pressure = mpmath.mpf(_P0)
        for b in range(6):
            thickness = 1000 * (bases[b + 1] - bases[b])  # [m']
            if lapses[b] == 0:
                pressure *= mpmath.exp(-hydrostatic * exact(thickness / temperatures[b]))
            else:
                ratio = exact(temperatures[b] / temperatures[b + 1])
                pressure *= ratio ** (hydrostatic / exact(lapses[b] / 1000))
            pressures.append(float(pressure))
    return tuple(
        Layer(float(1000 * bases[b]), float(temperatures[b]), pressures[b], float(lapses[b] / 1000))
        for b in range(7)
    )


#: The seven layers (Table 4 of the 1976 standard), base pressures from the hydrostatic formulas:
#: 101325, 22632.06, 5474.889, 868.0187, 110.9063, 66.93887, 3.956420 Pa.
LAYERS = _layers()

_TABLE_8 = (
    1.0, 0.999996, 0.999989, 0.999971, 0.999941, 0.999909, 0.999870,
    0.999829, 0.999786, 0.999741, 0.999694, 0.999641, 0.999579,
)  # fmt: skip
#: Table 8 of the 1976 standard: (geometric height [m], M/M0) every 0.5 km from 80 to 86 km.
MOLECULAR_WEIGHT_RATIO = tuple((80000.0 + 500.0 * k, ratio) for k, ratio in enumerate(_TABLE_8))

_H_MIN_GEOMETRIC = -5000.0
_H_MAX_GEOMETRIC = 86000.0
_R0 = float(EARTH_RADIUS)
_H_MIN_GEOPOTENTIAL = _R0 * _H_MIN_GEOMETRIC / (_R0 + _H_MIN_GEOMETRIC)  # -5003.936 m'
_H_MAX_GEOPOTENTIAL = _R0 * _H_MAX_GEOMETRIC / (_R0 + _H_MAX_GEOMETRIC)  # 84852.046 m'
_Z_RATIO_START = MOLECULAR_WEIGHT_RATIO[0][0]

# per-layer constants, one formula for every layer (:func:`_isa_state`):
# P = P_b exp(c_b log(T_M,b / T_M) + k_b (H - H_b)) with c_b = G / L_b, k_b = 0 (L_b != 0) or
# c_b = 0, k_b = -G / T_M,b (L_b == 0)
_LAYER_ROWS = tuple(
    (
        lay.base_geopotential_height,
        lay.base_temperature,
        lay.base_pressure,
        lay.lapse_rate,
        _GMR / lay.lapse_rate if lay.lapse_rate else 0.0,
        0.0 if lay.lapse_rate else -_GMR / lay.base_temperature,
    )
    for lay in LAYERS
)
_LAYER_COLUMNS = tuple(np.array(column) for column in zip(*_LAYER_ROWS, strict=True))
_BASES = tuple(row[0] for row in _LAYER_ROWS)
_RATIO_M = tuple(m for _, m in MOLECULAR_WEIGHT_RATIO)


# --- results ------------------------------------------------------------------------------------

_UNITS = {
    "temperature": ("K", "T", r"\mathrm{K}"),
    "pressure": ("Pa", "p", r"\mathrm{Pa}"),
    "density": ("kg/m^3", r"\rho", r"\mathrm{kg/m^3}"),
    "speed_of_sound": ("m/s", "a", r"\mathrm{m/s}"),
    "viscosity": ("Pa s", r"\mu", r"\mathrm{Pa\,s}"),
    "kinematic_viscosity": ("m^2/s", r"\nu", r"\mathrm{m^2/s}"),
    "geometric_height": ("m", "h", r"\mathrm{m}"),
    "geopotential_height": ("m", "H", r"\mathrm{m'}"),
}


def _format_value(value: Any) -> str:
    if isinstance(value, (float, int, np.floating)) and not isinstance(value, bool):
        return f"{float(value):.6g}"
    if isinstance(value, np.ndarray):
        return np.array2string(value, precision=6, threshold=8, separator=", ")
    return str(value)


def _latex_number(value: float) -> str:
    mantissa, _, exponent = f"{value:.6g}".partition("e")
    return rf"{mantissa}\times 10^{{{int(exponent)}}}" if exponent else mantissa


def _describe_state(state: NamedTuple) -> str:
    lines = [f"{type(state).__name__}("]
    for name, value in zip(state._fields, state, strict=True):
        unit = _UNITS[name][0]
        text = _format_value(value).replace("\n", "\n" + " " * (len(name) + 5))
        lines.append(f"    {name}={text} {unit},")
    lines.append(")")
    return "\n".join(lines)


def _latex_state(state: NamedTuple) -> str | None:
    values = tuple(state)
    if not all(isinstance(v, (float, int, np.floating)) for v in values):
        return None  # arrays and expressions: IPython falls back to repr
    rows = [
        rf"{_UNITS[name][1]} & {_latex_number(float(value))} & {_UNITS[name][2]}"
        for name, value in zip(state._fields, values, strict=True)
    ]
    return r"$\begin{array}{lrl}" + r" \\ ".join(rows) + r"\end{array}$"


class AtmosphereState(NamedTuple):
    """The state of the U.S. Standard Atmosphere 1976 at a height (all SI).

    Each field is a Python float for a float height, or an array of the height's shape.
    """

    temperature: Any  #: kinetic temperature T [K]
    pressure: Any  #: static pressure p [Pa]
    density: Any  #: density rho [kg/m^3]
    speed_of_sound: Any  #: speed of sound a [m/s]
    viscosity: Any  #: dynamic viscosity mu [Pa s]
    kinematic_viscosity: Any  #: kinematic viscosity nu = mu / rho [m^2/s]
    geometric_height: Any  #: geometric height h [m]
    geopotential_height: Any  #: geopotential height H [m']

    def __repr__(self) -> str:
        return _describe_state(self)

    def _repr_latex_(self) -> str | None:
        return _latex_state(self)


class TroposphereState(NamedTuple):
    """Temperature [K], pressure [Pa] and density [kg/m^3] of :func:`troposphere`."""

    temperature: Any
    pressure: Any
    density: Any

    def __repr__(self) -> str:
        if any(isinstance(v, (sp.Basic, MatrixBase)) for v in self):
            fields = ", ".join(f"{n}={v}" for n, v in zip(self._fields, self, strict=True))
            return f"TroposphereState({fields})"
        return _describe_state(self)

    def _repr_latex_(self) -> str | None:
        if any(isinstance(v, sp.Basic) for v in self):
            pairs = zip(self._fields, self, strict=True)
            rows = [rf"{_UNITS[n][1]} &= {sp.latex(v)}" for n, v in pairs]
            return r"$\begin{aligned}" + r" \\ ".join(rows) + r"\end{aligned}$"
        return _latex_state(self)


# --- heights ----------------------------------------------------------------------------------


@accepts(h=LENGTH, r0=LENGTH)
def geopotential_height(h: Any, r0: Any = EARTH_RADIUS) -> float | np.ndarray | sp.Expr:
    """Geopotential height ``H = r0 h / (r0 + h)`` [m'] of the geometric height ``h`` [m].

    As in the 1976 standard, with ``r0 = 6356766 m``; floats, arrays and sympy expressions
    (exact for sympy: ``r0`` is an integer).

    Parameters
    ----------
    h : float, array or sympy expression
        Geometric height above mean sea level [m].
    r0 : float or sympy expression
        Earth radius of the 1976 standard [m], 6356766 by default.

    Returns
    -------
    float, numpy.ndarray or sympy expression
        The geopotential height ``H`` [m'].

    Examples
    --------
    >>> round(geopotential_height(86000.0), 3)
    84852.046
    """
    return r0 * h / (r0 + h)


@accepts(H=LENGTH, r0=LENGTH)
def geometric_height(H: Any, r0: Any = EARTH_RADIUS) -> float | np.ndarray | sp.Expr:
    """Geometric height ``h = r0 H / (r0 - H)`` [m] of the geopotential height ``H`` [m'].

    The inverse of :func:`geopotential_height`.

    Parameters
    ----------
    H : float, array or sympy expression
        Geopotential height [m'].
    r0 : float or sympy expression
        Earth radius of the 1976 standard [m], 6356766 by default.

    Returns
    -------
    float, numpy.ndarray or sympy expression
        The geometric height ``h`` [m].

    Examples
    --------
    >>> round(geometric_height(84852.0), 3)
    85999.953
    """
    return r0 * H / (r0 - H)


# --- U.S. Standard Atmosphere 1976 ------------------------------------------------------------


def _range_error(value: Any, geopotential: bool, where: str = "") -> ValueError:
    if geopotential:
        bounds = (
            f"geopotential height must be in [{_H_MIN_GEOPOTENTIAL:.3f}, "
            f"{_H_MAX_GEOPOTENTIAL:.3f}] m' (geometric -5000 to 86000 m)"
        )
    else:
        bounds = "geometric height must be in [-5000, 86000] m"
    low = _H_MIN_GEOPOTENTIAL if geopotential else _H_MIN_GEOMETRIC
    side = "below the lower" if value < low else "above the upper"
    return ValueError(
        f"h = {value!r} m{where} is {side} bound of the U.S. Standard Atmosphere 1976 "
        f"(tables from -5 km to 86 km geometric): {bounds}"
    )


def _layer_index(H, ns):
    """Index of the layer of each geopotential height (below the first base: layer 0)."""
    if ns.name == "math":
        return max(bisect_right(_BASES, H) - 1, 0)
    layer = np.greater_equal(H, _BASES[1]).astype(np.intp)  # NaN compares False: layer 0
    for base in _BASES[2:]:
        layer += H >= base
    return layer


def _take(values: tuple, index, ns):
    """``values[index]`` for an index or an array of indices."""
    return values[index] if ns.name == "math" else np.take(values, index)


def _isa_state(h, geopotential: bool, ns) -> AtmosphereState:
    """The 1976 standard at heights already range-checked: one formula for floats and arrays."""
    r0 = _R0
    if geopotential:
        H, z = h, r0 * h / (r0 - h)
    else:
        z, H = h, r0 * h / (r0 + h)
    layer = _layer_index(H, ns)
    if ns.name == "math":
        base, t_base, p_base, lapse, power, isothermal = _LAYER_ROWS[layer]
    else:
        base, t_base, p_base, lapse, power, isothermal = (c.take(layer) for c in _LAYER_COLUMNS)
    dH = H - base
    t_molecular = t_base + lapse * dH
    p = p_base * ns.exp(power * ns.log(t_base / t_molecular) + isothermal * dH)
    t = t_molecular
    upper = z > _Z_RATIO_START
    if ns.any_true(upper):  # kinetic temperature T = T_M M/M0, Table 8 interpolated linearly
        u = ns.where(upper, (z - _Z_RATIO_START) / 500.0, 0.0)
        k = ns.floor(u)
        k = min(int(k), 11) if ns.name == "math" else np.minimum(k.astype(np.intp), 11)
        low, high = _take(_RATIO_M, k, ns), _take(_RATIO_M, k + 1, ns)
        t = ns.where(upper, t_molecular * (low + (u - k) * (high - low)), t_molecular)
    rho = p / (R_AIR * t_molecular)
    mu = SUTHERLAND_BETA * t * ns.sqrt(t) / (t + SUTHERLAND_S)
    return AtmosphereState(t, p, rho, ns.sqrt(GAMMA * R_AIR * t_molecular), mu, mu / rho, z, H)


def _check_isa_range(h, geopotential: bool) -> None:
    low, high = (
        (_H_MIN_GEOPOTENTIAL, _H_MAX_GEOPOTENTIAL)
        if geopotential
        else (_H_MIN_GEOMETRIC, _H_MAX_GEOMETRIC)
    )
    if type(h) is float:
        if h < low or h > high:
            raise _range_error(h, geopotential)
        return
    outside = (h < low) | (h > high)  # False for NaN
    if outside.any():
        first = int(np.argmax(outside.ravel()))
        index = tuple(int(i) for i in np.unravel_index(first, h.shape))
        where = f" (first offending value, at index {index})" if h.ndim else ""
        raise _range_error(h.ravel()[first].item(), geopotential, where)


@accepts(
    h=LENGTH,
    geopotential=FLAG,
    symbolic="is numeric (seven layers and a table); for a symbolic model use troposphere()",
)
def isa(h: Any, geopotential: bool = False) -> AtmosphereState:
    """U.S. Standard Atmosphere 1976 (= ISA) at the geometric height ``h`` [m].

    Parameters
    ----------
    h : float or array_like
        Geometric height above mean sea level [m], from -5000 to 86000 m (the range of the 1976
        tables below 86 km). Any array shape; NaN gives NaN in every field (no warning).
    geopotential : bool
        If True, ``h`` is a geopotential height ``H`` [m'], from -5003.936 to 84852.046 m' (the
        same range: ``H = r0 h / (r0 + h)``, ``r0 = 6356766 m``).

    Returns
    -------
    AtmosphereState
        ``temperature`` T [K] (kinetic), ``pressure`` [Pa], ``density`` [kg/m^3],
        ``speed_of_sound`` [m/s], ``viscosity`` (dynamic, Sutherland) [Pa s],
        ``kinematic_viscosity`` [m^2/s], ``geometric_height`` [m] and ``geopotential_height``
        [m']. Python floats for a Python float or int; otherwise numpy arrays of the shape of
        ``h`` (0-d inputs give numpy scalars). float32 heights give float32 results, computed in
        float64 and rounded once (relative error below 6e-8); every other dtype gives float64.

    Raises
    ------
    ValueError
        If a height is outside the range (for an array, the first offending value and its
        index are named). ``inf`` is outside; NaN is not checked.
    TypeError
        For sympy expressions (the layered model has no useful closed form: use
        :func:`troposphere`), booleans or non-numeric input.

    Notes
    -----
    The formulas, constants and layers are those of the module docstring (1976 standard,
    Part 1 and Tables 4 and 8). Temperature is the kinetic temperature ``T = T_M M/M0``; it
    departs from the molecular-scale temperature ``T_M`` above 80 km only.

    Examples
    --------
    >>> s = isa(0.0)
    >>> s.temperature, s.pressure, round(s.density, 6), round(s.speed_of_sound, 3)
    (288.15, 101325.0, 1.224999, 340.294)
    >>> round(isa(11000.0).pressure, 2)
    22699.96
    >>> round(isa(11000.0, geopotential=True).pressure, 2)
    22632.06
    >>> isa([0.0, 86000.0]).temperature.round(3)
    array([288.15 , 186.867])
    """
    if not hasattr(h, "dtype"):
        _check_isa_range(h, geopotential)
        return _isa_state(h, geopotential, namespace(h))
    heights = np.asarray(h)
    x = heights.astype(np.float64, copy=False)  # float32 is computed in float64, rounded once
    _check_isa_range(x, geopotential)
    state = _isa_state(x, geopotential, namespace(x))
    out = np.float32 if heights.dtype == np.float32 else np.float64
    return AtmosphereState(*(np.asarray(field, dtype=out)[()] for field in state))


@accepts(h=REAL)
def isa_expressions(h: Any) -> AtmosphereState:
    """The 1976 standard atmosphere as sympy expressions of the geometric height ``h`` [m].

    The same layers and formulas as :func:`isa` (module docstring), written as ``Piecewise``
    expressions over the geopotential height ``H = r0 h / (r0 + h)``, for equations of motion
    that carry the atmosphere into compiled code (``lambdify``): compiled as mecvoo's models
    compile them, they equal :func:`isa` within 2e-14 (relative; sympy regroups the sums)
    below 80 km (above, the temperature is the molecular-scale one: the M/M0 correction of
    Table 8 is not included). sympy's own ``lambdify`` prints the constants with 15 digits and
    loses more: the pressure's exponents up to 34 turn them into 2.4e-13.
    No range check: below -5 km and above 86 km the extreme layers are extended.

    Parameters
    ----------
    h : sympy expression (or number)
        Geometric height above mean sea level [m].

    Returns
    -------
    AtmosphereState
        Sympy expressions of the temperature [K], pressure [Pa], density [kg/m^3], speed of
        sound [m/s], viscosity [Pa s], kinematic viscosity [m^2/s], geometric height [m] and
        geopotential height [m'].
    """
    r0 = sp.Integer(EARTH_RADIUS)
    H = r0 * h / (r0 + h)
    temperatures, pressures = [], []
    for index, (base, t_base, p_base, lapse, power, isothermal) in enumerate(_LAYER_ROWS):
        t_molecular = t_base + lapse * (H - base)
        pressure = p_base * sp.exp(power * sp.log(t_base / t_molecular) + isothermal * (H - base))
        upper = _BASES[index + 1] if index + 1 < len(_BASES) else None
        condition = H < upper if upper is not None else True
        temperatures.append((t_molecular, condition))
        pressures.append((pressure, condition))
    t = sp.Piecewise(*temperatures)
    p = sp.Piecewise(*pressures)
    rho = p / (R_AIR * t)
    mu = SUTHERLAND_BETA * t * sp.sqrt(t) / (t + SUTHERLAND_S)
    return AtmosphereState(t, p, rho, sp.sqrt(GAMMA * R_AIR * t), mu, mu / rho, h, H)


# --- the textbook troposphere, closed form --------------------------------------------------


def _power(ns, base: Any, exponent: Any):
    """``base ** exponent`` for a positive base; NaN (no warning, no complex) where it is not."""
    if ns.symbolic:
        return base**exponent
    if ns.name == "math":
        return base**exponent if base > 0 else _math.nan
    return np.power(np.where(np.greater(base, 0), base, np.nan), exponent)


#: The tropopause of the standard atmosphere [m']: the top of the one-layer troposphere model.
TROPOPAUSE = 11000.0


@accepts(H=LENGTH, T0=REAL, rho0=REAL, lapse_rate=REAL, g0=REAL, R=REAL, p0=REAL)
def troposphere(
    H: Any,
    T0: Any = 288.15,
    rho0: Any = 1.225,
    lapse_rate: Any = -0.0065,
    g0: Any = _G0,
    R: Any = 287.05287,
    p0: Any = 101325.0,
) -> TroposphereState:
    """The one-layer tropospheric model with a constant lapse rate, in closed form.

    With ``A0 = lapse_rate`` (negative in the troposphere) and the geopotential height ``H``::

        T   = T0 + A0 H
        p   = p0   (1 + A0 H / T0) ** (-g0 / (A0 R))
        rho = rho0 (1 + A0 H / T0) ** (-(1 + g0 / (A0 R)))

    the solution of ``dp/dH = -rho g0`` with ``p = rho R T`` (e.g. J. D. Anderson,
    *Introduction to Flight*, chapter 3). The defaults are the sea-level values and gas
    constant of ICAO Doc 7488/3 and ISO 2533: ``R = 287.05287 J/(kg K)`` is ``R*/M`` with
    ICAO's ``M = 28.964420 kg/kmol``. Every parameter may be a sympy expression, a number or a
    numpy array (arrays broadcast); sympy input gives exact expressions.

    Against :func:`isa` (``geopotential=True``) from -5 km to 11 km: temperature is the same
    formula; pressure and density differ by up to 1.1e-6 (relative) because the 1976 standard
    has ``M0 = 28.9644 kg/kmol``, i.e. ``R = R*/M0 = 287.05307`` (:data:`R_AIR`), so its
    exponent is 7e-7 smaller; with ``R=R_AIR`` and ``rho0=p0 / (R_AIR * T0)`` they agree to
    round-off (a few 1e-15). Numerically, where ``1 + A0 H / T0 <= 0`` (above ``T0 / -A0 = 44.3 km``
    with the defaults) pressure and density are NaN. Numeric heights above the tropopause
    (:data:`TROPOPAUSE`, 11 km') give a :class:`~mecvoo.errors.ValidityWarning`, and a
    temperature at or below 0 K is NaN.

    Parameters
    ----------
    H : float, array or sympy expression
        Geopotential height [m'].
    T0 : float, array or sympy expression
        Temperature at ``H = 0`` [K].
    rho0 : float, array or sympy expression
        Density at ``H = 0`` [kg/m^3].
    lapse_rate : float, array or sympy expression
        Temperature gradient ``A0 = dT/dH`` [K/m], nonzero (-0.0065 in the ISA troposphere).
    g0 : float, array or sympy expression
        Gravity of the geopotential [m/s^2].
    R : float, array or sympy expression
        Specific gas constant of air [J/(kg K)].
    p0 : float, array or sympy expression
        Pressure at ``H = 0`` [Pa].

    Returns
    -------
    TroposphereState
        ``temperature`` [K], ``pressure`` [Pa] and ``density`` [kg/m^3]: sympy expressions,
        floats or arrays of the broadcast shape.

    Raises
    ------
    ValueError
        For a numeric ``lapse_rate`` of zero (the isothermal layer is exponential: see
        :func:`isa`).

    Examples
    --------
    >>> H, T0, rho0, A0, g, R = sp.symbols("H T_0 rho_0 A_0 g_0 R")
    >>> troposphere(H, T0, rho0, A0, g, R).density
    rho_0*(A_0*H/T_0 + 1)**(-1 - g_0/(A_0*R))
    >>> round(troposphere(5000.0).pressure, 1)
    54019.9
    """
    ns = namespace(H, T0, rho0, lapse_rate, g0, R, p0)
    if ns.name == "math":
        zero_lapse = lapse_rate == 0
    else:
        zero_lapse = not ns.symbolic and bool(np.any(np.equal(lapse_rate, 0)))
    if zero_lapse:
        raise ValueError(
            "lapse_rate must be nonzero (K/m; -0.0065 in the ISA troposphere), got "
            f"{lapse_rate!r}: an isothermal layer is exponential, see isa()"
        )
    A0 = lapse_rate
    base = 1 + A0 * H / T0
    temperature = T0 + A0 * H
    if not ns.symbolic:
        above = np.greater(H, TROPOPAUSE)
        if np.any(above):
            warnings.warn(
                f"H: troposphere() is the one-layer model of the troposphere, which ends at the "
                f"tropopause (H = {TROPOPAUSE:g} m'); got H up to {np.max(H):g} m' (use isa() "
                "above it). Temperatures at or below 0 K are NaN.",
                ValidityWarning,
                stacklevel=3,
            )
        temperature = _positive_or_nan(ns, temperature)
    return TroposphereState(
        temperature,
        p0 * _power(ns, base, -g0 / (A0 * R)),
        rho0 * _power(ns, base, -(1 + g0 / (A0 * R))),
    )


def _positive_or_nan(ns, value: Any):
    if ns.name == "math":
        return value if value > 0 else _math.nan
    return np.where(np.greater(value, 0), value, np.nan)
