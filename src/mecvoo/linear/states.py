"""State variables of linear flight models and the exact changes of variables between them.

Every perturbation variable a textbook uses is a linear function of the perturbations of the
12 rigid-body states in body axes, ``(u, v, w, p, q, r, phi, theta, psi, x, y, z)``, at the
reference condition. This module writes that function (one row of 12 coefficients per
variable) once, and derives from it the matrix that takes one set of state variables to
another: ``x_new = M x_old``, so that ``A_new = M A M^-1``, ``B_new = M B``, ``C_new = C M^-1``.

Variables (``axes`` is the set of body-fixed axes the components are taken in):

* ``u v w`` velocity, ``p q r`` angular velocity, ``phi theta psi`` Euler angles (zyx): in body
  axes, or in stability axes (body axes turned by ``-alpha0`` about y, so that x lies along
  the reference relative wind). For a reference with ``phi0 = 0`` the change is
  ``u_s = cos(a0) u + sin(a0) w``, ``w_s = -sin(a0) u + cos(a0) w``, the same for ``(p, r)``,
  ``theta_s = theta``, ``phi_s = phi cos(theta0) / cos(theta0 - a0)`` and
  ``psi_s = psi - phi sin(a0) / cos(theta0 - a0)``: the small rotation vector is
  ``E(phi0, theta0) (dphi, dtheta, dpsi)`` in the axes it is taken in, with ``E`` the matrix
  of ``p, q, r = E (phi', theta', psi')`` (the Euler-angle kinematics of
  :mod:`mecvoo.kinematics`), and it turns with the axes.
* ``V alpha beta gamma``: airspeed, angle of attack, sideslip (``beta = asin(v / V)``) and
  flight-path angle (``sin(gamma) = -z' / V``); the same in every set of axes.
* ``x y z`` (or ``x_n y_n z_n``): NED position; ``h = -z``, height.

Symbolic references (sympy) give sympy matrices.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from functools import lru_cache
from typing import Any

import numpy as np
import sympy as sp

from mecvoo._backend import Real, namespace
from mecvoo.units import g0 as _G0

__all__ = [
    "AXES",
    "BODY_STATES",
    "FORMS",
    "Reference",
    "canonical_name",
    "change_of_variables",
    "state_rows",
]

#: The 12 rigid-body states in body axes, the coordinates every other variable is written in.
BODY_STATES = ("u", "v", "w", "p", "q", "r", "phi", "theta", "psi", "x", "y", "z")
AXES = ("body", "stability")
_ALIASES = {"x_n": "x", "y_n": "y", "z_n": "z"}
_AXIS_DEPENDENT = {"u", "v", "w", "p", "q", "r", "phi", "theta", "psi"}
_OTHER = {"x", "y", "z", "h", "V", "alpha", "beta", "gamma"}
#: Every variable name this module knows.
VARIABLES = frozenset(_AXIS_DEPENDENT | _OTHER | set(_ALIASES))

LONGITUDINAL = frozenset({"u", "w", "q", "theta", "V", "alpha", "gamma", "x", "z", "h"})
LATERAL = frozenset({"v", "beta", "p", "r", "phi", "psi", "y"})

#: Named state forms: (longitudinal states, lateral states) in the order each book writes them.
FORMS = {
    "etkin": (("u", "w", "q", "theta"), ("v", "p", "r", "phi")),
    "etkin_beta": (("u", "w", "q", "theta"), ("beta", "p", "r", "phi")),
    "course": (("V", "alpha", "q", "theta"), ("phi", "beta", "p", "r")),
    "rigid_body": (("u", "w", "q", "theta"), ("v", "p", "r", "phi")),
}
_FORM_DESCRIPTIONS = {
    "etkin": "Etkin & Reid's (u, w, q, theta) / (v, p, r, phi)",
    "etkin_beta": "Etkin & Reid's (u, w, q, theta) / (beta, p, r, phi)",
    "course": "the course's (V, alpha, q, theta) / (phi, beta, p, r) (Boiffier)",
    "rigid_body": "rigid-body states u v w p q r phi theta psi x y z",
}


def canonical_name(name: str) -> str:
    """The variable's canonical name (``x_n`` is ``x``); ValueError for an unknown name."""
    if not isinstance(name, str):
        raise TypeError(f"a state name must be a string, got {name!r}")
    if name not in VARIABLES:
        raise ValueError(f"unknown state variable {name!r}; known: {', '.join(sorted(VARIABLES))}")
    return _ALIASES.get(name, name)


#: The kinds of a reference condition's values, and of published derivatives
#: (:mod:`mecvoo.linear.equations`): sympy expressions allowed.
FINITE_VALUE = Real("a finite number or a sympy expression", finite=True, array=False)
_AIRSPEED = Real("a positive airspeed or a sympy expression", low=0.0, open_low=True,
                 finite=True, array=False, example=100.0)  # fmt: skip


@dataclass(frozen=True)
class Reference:
    """The reference (trim) condition a linear model is taken about.

    Angles in radians, body axes: ``alpha0`` is the angle of attack of the body x axis,
    ``theta0`` its pitch attitude (``theta0 = alpha0`` in level flight, the default), ``beta0``
    the sideslip, ``phi0`` the bank angle. ``V`` and ``g`` in any consistent units (SI in
    mecvoo). Values may be sympy expressions.
    """

    V: Any
    alpha0: Any = 0.0
    theta0: Any = None
    beta0: Any = 0.0
    phi0: Any = 0.0
    g: Any = _G0

    def __post_init__(self):
        if self.theta0 is None:
            object.__setattr__(self, "theta0", self.alpha0)
        symbolic = False
        for name in ("V", "alpha0", "theta0", "beta0", "phi0", "g"):
            kind = _AIRSPEED if name == "V" else FINITE_VALUE
            value, _ = kind.normalise(getattr(self, name), f"Reference.{name}")
            if isinstance(value, sp.Basic):
                symbolic = True
            elif type(value) is not int:  # ints stay exact; numpy numbers, bools: floats
                value = float(value)
            object.__setattr__(self, name, value)
        object.__setattr__(self, "_symbolic", symbolic)  # not a field: equality keeps to them

    @property
    def symbolic(self) -> bool:
        """Whether any of the reference values is a sympy expression."""
        return self._symbolic

    @property
    def velocity(self) -> tuple:
        """Body-axis velocity ``(u0, v0, w0) = V (cos a cos b, sin b, sin a cos b)``."""
        ns = namespace(self.V, self.alpha0, self.beta0)
        cb = ns.cos(self.beta0)
        return (
            self.V * ns.cos(self.alpha0) * cb,
            self.V * ns.sin(self.beta0),
            self.V * ns.sin(self.alpha0) * cb,
        )

    @property
    def gamma0(self):
        """Flight-path angle ``asin((u0 sin th - v0 sin ph cos th - w0 cos ph cos th) / V)``."""
        ns = namespace(self.V, self.alpha0, self.theta0, self.beta0, self.phi0)
        if _is_zero(self.phi0) and _is_zero(self.beta0):
            return self.theta0 - self.alpha0
        u0, v0, w0 = self.velocity
        st, ct = ns.sin(self.theta0), ns.cos(self.theta0)
        climb = u0 * st - v0 * ns.sin(self.phi0) * ct - w0 * ns.cos(self.phi0) * ct
        return ns.asin(climb / self.V)

    def stability_attitude(self) -> tuple:
        """Bank and pitch ``(phi_s, theta_s)`` of the stability axes at the reference."""
        ns = namespace(self.alpha0, self.theta0, self.phi0)
        if _is_zero(self.phi0):
            return self.phi0 * 0, self.theta0 - self.alpha0
        sa, ca = ns.sin(self.alpha0), ns.cos(self.alpha0)
        st, ct = ns.sin(self.theta0), ns.cos(self.theta0)
        sp_, cp = ns.sin(self.phi0), ns.cos(self.phi0)
        theta_s = ns.asin(ca * st - sa * cp * ct)
        phi_s = ns.atan2(sp_ * ct, sa * st + ca * cp * ct)
        return phi_s, theta_s

    def in_axes(self, axes: str) -> tuple:
        """``(u0, w0, phi0, theta0)`` of the given axes (``"body"`` or ``"stability"``)."""
        u0, _, w0 = self.velocity
        if check_axes(axes) == "body":
            return u0, w0, self.phi0, self.theta0
        ns = namespace(self.V, self.alpha0, self.beta0)
        phi_s, theta_s = self.stability_attitude()
        return self.V * ns.cos(self.beta0), w0 * 0, phi_s, theta_s


def _is_zero(value) -> bool:
    return (value == 0) is True or (isinstance(value, sp.Basic) and value.is_zero is True)


def check_axes(axes: Any) -> str:
    if axes not in AXES:
        raise ValueError(f"axes must be 'body' or 'stability', got {axes!r}")
    return axes


def _euler_matrix(ns, phi, theta):
    """E with (p, q, r) = E (phi', theta', psi') for zyx Euler angles."""
    sf, cf, st, ct = ns.sin(phi), ns.cos(phi), ns.sin(theta), ns.cos(theta)
    return [[1, 0, -st], [0, cf, sf * ct], [0, -sf, cf * ct]]


def _euler_matrix_inverse(ns, phi, theta):
    sf, cf, ct, tt = ns.sin(phi), ns.cos(phi), ns.cos(theta), ns.tan(theta)
    return [[1, sf * tt, cf * tt], [0, cf, -sf], [0, sf / ct, cf / ct]]


def _matmul(a, b):
    """The product of two 3 x 3 matrices given as nested lists (floats or sympy)."""
    (b00, b01, b02), (b10, b11, b12), (b20, b21, b22) = b
    return [
        [x * b00 + y * b10 + z * b20, x * b01 + y * b11 + z * b21, x * b02 + y * b12 + z * b22]
        for x, y, z in a
    ]


def _body_rows(reference: Reference, ns) -> dict[str, list]:
    """Rows (12 coefficients over BODY_STATES) of every variable in body axes and beyond."""
    index = {name: i for i, name in enumerate(BODY_STATES)}

    def row(**coefficients):
        out = [0] * 12 if ns.symbolic else np.zeros(12)
        for name, value in coefficients.items():
            out[index[name]] = value
        return out

    rows = {name: row(**{name: 1}) for name in BODY_STATES}
    rows["h"] = row(z=-1)
    V, u0, v0, w0 = reference.V, *reference.velocity
    rows["V"] = row(u=u0 / V, v=v0 / V, w=w0 / V)
    rows["alpha"] = row(u=-w0 / (u0**2 + w0**2), w=u0 / (u0**2 + w0**2))
    cb = ns.cos(reference.beta0)
    rows["beta"] = row(
        u=-v0 * u0 / (V**3 * cb), v=(1 - v0**2 / V**2) / (V * cb), w=-v0 * w0 / (V**3 * cb)
    )
    theta, phi = reference.theta0, reference.phi0
    st, ct, sf, cf = ns.sin(theta), ns.cos(theta), ns.sin(phi), ns.cos(phi)
    climb = u0 * st - v0 * sf * ct - w0 * cf * ct
    gamma0 = reference.gamma0
    cg = ns.cos(gamma0)
    dclimb = {
        "u": st,
        "v": -sf * ct,
        "w": -cf * ct,
        "theta": u0 * ct + v0 * sf * st + w0 * cf * st,
        "phi": -v0 * cf * ct + w0 * sf * ct,
    }
    speed = {"u": u0 / V, "v": v0 / V, "w": w0 / V}
    rows["gamma"] = row(
        **{k: (dclimb[k] / V - climb * speed.get(k, 0) / V**2) / cg for k in dclimb}
    )
    return rows


def _stability_rows(reference: Reference, ns, body: dict[str, list]) -> dict[str, list]:
    a = reference.alpha0
    sa, ca = ns.sin(a), ns.cos(a)

    def combine(*terms):
        if not ns.symbolic:
            return sum(c * body[name] for c, name in terms)
        return [sum(c * body[name][j] for c, name in terms) for j in range(12)]

    rows = {
        "u": combine((ca, "u"), (sa, "w")),
        "v": body["v"],
        "w": combine((-sa, "u"), (ca, "w")),
        "p": combine((ca, "p"), (sa, "r")),
        "q": body["q"],
        "r": combine((-sa, "p"), (ca, "r")),
    }
    rotation = [[ca, 0, sa], [0, 1, 0], [-sa, 0, ca]]
    phi_s, theta_s = reference.stability_attitude()
    euler = _matmul(
        _euler_matrix_inverse(ns, phi_s, theta_s),
        _matmul(rotation, _euler_matrix(ns, reference.phi0, reference.theta0)),
    )
    for i, name in enumerate(("phi", "theta", "psi")):
        rows[name] = combine(
            *[(euler[i][j], angle) for j, angle in enumerate(("phi", "theta", "psi"))]
        )
    return rows


_ROW_NAMES = (*BODY_STATES, "h", "V", "alpha", "beta", "gamma")


@lru_cache(maxsize=256)
def _tables(reference: Reference) -> dict[str, tuple]:
    """Per axes: (rows, index) with rows a float array (numeric reference) or lists (sympy)."""
    if not reference.symbolic:
        return _numeric_tables(reference)
    ns = namespace(reference.V, reference.alpha0, reference.theta0, reference.beta0, reference.phi0)
    body = _body_rows(reference, ns)
    out = {}
    for axes, table in (
        ("body", body),
        ("stability", {**body, **_stability_rows(reference, ns, body)}),
    ):
        out[axes] = ([table[name] for name in _ROW_NAMES], _ROW_INDEX)
    return out


_ROW_INDEX = {name: i for i, name in enumerate(_ROW_NAMES)}
for _alias, _name in _ALIASES.items():
    _ROW_INDEX[_alias] = _ROW_INDEX[_name]


def _numeric_tables(reference: Reference) -> dict[str, tuple]:
    """The same rows as :func:`_body_rows` and :func:`_stability_rows`, in plain floats (a
    new linearisation pays for this once; numpy's per-call cost dominates such small work,
    so the entries that depend on the reference are written one by one into a copy of the
    constant part of the table)."""
    V, alpha, theta = float(reference.V), float(reference.alpha0), float(reference.theta0)
    beta, phi = float(reference.beta0), float(reference.phi0)
    ca, sa, cb, sb = math.cos(alpha), math.sin(alpha), math.cos(beta), math.sin(beta)
    u0, v0, w0 = V * ca * cb, V * sb, V * sa * cb
    body = _CONSTANT_ROWS.copy()
    speed, attack, slip, path = (_ROW_INDEX[name] for name in ("V", "alpha", "beta", "gamma"))
    body[speed, 0], body[speed, 1], body[speed, 2] = u0 / V, v0 / V, w0 / V
    body[attack, 0], body[attack, 2] = -w0 / (u0 * u0 + w0 * w0), u0 / (u0 * u0 + w0 * w0)
    body[slip, 0] = -v0 * u0 / (V**3 * cb)
    body[slip, 1] = (1 - v0 * v0 / (V * V)) / (V * cb)
    body[slip, 2] = -v0 * w0 / (V**3 * cb)
    st, ct, sf, cf = math.sin(theta), math.cos(theta), math.sin(phi), math.cos(phi)
    climb = u0 * st - v0 * sf * ct - w0 * cf * ct
    cg = math.cos(math.asin(climb / V))
    for k, (d, velocity) in enumerate(((st, u0), (-sf * ct, v0), (-cf * ct, w0))):
        body[path, k] = (d / V - climb * (velocity / V) / V**2) / cg
    body[path, 7] = (u0 * ct + v0 * sf * st + w0 * cf * st) / V / cg
    body[path, 6] = (-v0 * cf * ct + w0 * sf * ct) / V / cg
    stability = body.copy()  # u, w and p, r turned by alpha; the Euler angles below
    for row, column, value in ((0, 0, ca), (0, 2, sa), (2, 0, -sa), (2, 2, ca),
                               (3, 3, ca), (3, 5, sa), (5, 3, -sa), (5, 5, ca)):  # fmt: skip
        stability[row, column] = value
    phi_s, theta_s = (float(x) for x in reference.stability_attitude())
    rotation = [[ca, 0, sa], [0, 1, 0], [-sa, 0, ca]]
    euler = _matmul(_euler_matrix_inverse(math, phi_s, theta_s),
                    _matmul(rotation, _euler_matrix(math, phi, theta)))  # fmt: skip
    stability[6:9, 6:9] = euler
    return {"body": (body, _ROW_INDEX), "stability": (stability, _ROW_INDEX)}


#: The rows of :data:`_ROW_NAMES` that do not depend on the reference: the 12 body states and
#: ``h = -z``; ``V alpha beta gamma`` are zero until :func:`_numeric_tables` fills them.
_CONSTANT_ROWS = np.zeros((len(_ROW_NAMES), 12))
_CONSTANT_ROWS[:12] = np.eye(12)
_CONSTANT_ROWS[12, 11] = -1.0


def state_rows(names: Sequence[str], axes: str, reference: Reference | None):
    """The rows (coefficients over :data:`BODY_STATES`) of the variables ``names``: a float
    array for a numeric reference, lists of sympy expressions for a symbolic one."""
    check_axes(axes)
    if reference is None:
        missing = [n for n in names if canonical_name(n) in {"V", "alpha", "beta", "gamma"}]
        if missing or axes != "body":
            raise ValueError(
                "this change of variables needs the model's reference condition "
                f"(V, alpha0, theta0): the model has none (variables {list(names)}, axes {axes!r})"
            )
        reference = Reference(1.0)
    rows, index = _tables(reference)[axes]
    try:
        chosen = [index[name] for name in names]
    except KeyError:
        for name in names:
            canonical_name(name)  # raises, naming the unknown variable
        raise
    if isinstance(rows, np.ndarray):
        return rows[chosen]
    return [list(rows[k]) for k in chosen]


def _numeric(rows, symbolic: bool) -> np.ndarray:
    if not symbolic:
        return np.array(rows, dtype=float)
    matrix = sp.Matrix(rows)
    free = sorted(matrix.free_symbols, key=str)
    generic = dict(zip(free, np.linspace(0.13, 0.37, len(free)) if free else [], strict=True))
    return np.array(matrix.subs(generic).evalf(), dtype=float)


def change_of_variables(
    old: Sequence[str],
    old_axes: str,
    new: Sequence[str],
    new_axes: str,
    reference: Reference | None,
):
    """The matrix ``M`` with ``x_new = M x_old`` (k x n), exact at the reference condition.

    Raises ValueError when a new variable is not a combination of the old ones (``psi`` from
    ``(v, p, r, phi)``, for example). A symbolic reference gives a sympy Matrix.
    """
    symbolic = reference is not None and reference.symbolic
    rows_old = state_rows(old, old_axes, reference)
    rows_new = state_rows(new, new_axes, reference)
    old_numeric = _numeric(rows_old, symbolic)
    new_numeric = _numeric(rows_new, symbolic)
    if np.linalg.matrix_rank(old_numeric) < len(old):
        raise ValueError(f"the states {list(old)} are not independent variables")
    solution, *_ = np.linalg.lstsq(old_numeric.T, new_numeric.T, rcond=None)
    residual = np.abs(solution.T @ old_numeric - new_numeric).max(axis=1, initial=0.0)
    scale = np.maximum(np.abs(new_numeric).max(axis=1, initial=0.0), 1e-300)
    bad = [name for name, r, s in zip(new, residual, scale, strict=True) if r > 1e-9 * s]
    if bad:
        raise ValueError(
            f"{', '.join(bad)} cannot be written in terms of the states {list(old)} "
            f"({old_axes} axes): add the missing states first"
        )
    if not symbolic:
        matrix = solution.T
        matrix[np.abs(matrix) < 1e-15 * max(1.0, np.abs(matrix).max(initial=0.0))] = 0.0
        return matrix
    # symbolic: invert on independent columns chosen at a generic numeric point
    pivots: list[int] = []
    for column in range(12):
        trial = [*pivots, column]
        if np.linalg.matrix_rank(old_numeric[:, trial]) == len(trial):
            pivots = trial
        if len(pivots) == len(old):
            break
    old_sym = sp.Matrix(rows_old)[:, pivots]
    new_sym = sp.Matrix(rows_new)[:, pivots]
    return (new_sym * old_sym.inv()).applyfunc(sp.simplify)


def describe_form(form: str) -> str:
    return _FORM_DESCRIPTIONS.get(form, "custom states")
