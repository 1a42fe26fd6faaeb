"""The small-perturbation equations of motion written with dimensional stability derivatives.

Names are those of NASA CR-2144 (Heffley & Jewell, *Aircraft Handling Qualities Data*, 1972,
the tables of its Section IX): every derivative is per unit mass or inertia, ``Xu = (1/m) dX/du``,
``Mq = (1/Iy) dM/dq``, ``Lb = (1/Ix) dL/dbeta``; ``L', N'`` (primed) have the product of
inertia folded in, ``L' = (L + (Ixz/Ix) N) / (1 - Ixz^2/(Ix Iz))`` and
``N' = (N + (Ixz/Iz) L) / (1 - Ixz^2/(Ix Iz))`` (solving ``Ix p' - Ixz r' = L``,
``Iz r' - Ixz p' = N``; Etkin & Reid, *Dynamics of Flight*, 3rd ed., 1996, chapter 4, write the
same with unnormalised derivatives). About a reference with velocity
``(u0, 0, w0)`` in the chosen axes, pitch ``theta0`` and wings level, the equations are

.. code-block:: text

    u' = Xu u + Xw w + (Xq - w0) q - g cos(theta0) theta + Xud u' + Xwd w' + Xde de
    w' = Zu u + Zw w + (Zq + u0) q - g sin(theta0) theta + Zud u' + Zwd w' + Zde de
    q' = Mu u + Mw w + Mq q + Mud u' + Mwd w' + Mde de
    theta' = q
    v' = Yv v + (Yp + w0) p + (Yr - u0) r + g cos(theta0) phi + Yda da + Ydr dr
    p' = L'v v + L'p p + L'r r + L'da da + L'dr dr
    r' = N'v v + N'p p + N'r r + N'da da + N'dr dr
    phi' = p + tan(theta0) r

(the rigid-body equations of :mod:`mecvoo.dynamics`, linearised; Etkin & Reid's chapter 4 equations
in stability axes, where ``w0 = 0``). With a density gradient, ``Xh, Zh, Mh`` add the
height ``h`` and ``h' = sin(theta0) u - cos(theta0) w + (u0 cos(theta0) + w0 sin(theta0)) theta``.
The rate derivatives ``Xud ... Mwd`` make the system ``E x' = F x + G u``; the model's
``A = E^-1 F`` and ``B = E^-1 G`` are exact.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np
import sympy as sp

from mecvoo.linear.states import FINITE_VALUE, Reference, check_axes

__all__ = [
    "LATERAL_DERIVATIVES",
    "LATERAL_PER_V",
    "LONGITUDINAL_DERIVATIVES",
    "build_model",
    "transform_derivatives",
]

_LON_ROWS = ("X", "Z", "M")
_LON_COLUMNS = ("u", "w", "q", "ud", "wd", "de", "dT", "h")
#: Longitudinal derivative names (CR-2144's and Etkin's ``Xq``, ``Xwd`` and the ``u'`` terms).
LONGITUDINAL_DERIVATIVES = tuple(r + c for r in _LON_ROWS for c in _LON_COLUMNS)
_LON_OPTIONAL = {name for name in LONGITUDINAL_DERIVATIVES if name[1:] in {"dT", "h"}}

#: Lateral derivative names; each tuple lists the equivalent spellings (per v, per beta, ...).
_LAT_GROUPS = {
    "Yv": ("Yv", "Yb"),
    "Yp": ("Yp",),
    "Yr": ("Yr",),
    "Yda": ("Yda", "Yda_star"),
    "Ydr": ("Ydr", "Ydr_star"),
    "Lv": ("Lv", "Lb"),
    "Lp": ("Lp",),
    "Lr": ("Lr",),
    "Lda": ("Lda",),
    "Ldr": ("Ldr",),
    "Nv": ("Nv", "Nb"),
    "Np": ("Np",),
    "Nr": ("Nr",),
    "Nda": ("Nda",),
    "Ndr": ("Ndr",),
}
LATERAL_DERIVATIVES = tuple(name for group in _LAT_GROUPS.values() for name in group)
#: One spelling of each lateral derivative: per v, dimensional control derivatives.
LATERAL_PER_V = tuple(_LAT_GROUPS)


def number(name: str, value: Any):
    """``value`` as a float (or a sympy expression); TypeError or ValueError naming ``name``."""
    value, _ = FINITE_VALUE.normalise(value, name)
    return value if isinstance(value, sp.Basic) else float(value)


def _value(name: str, value: Any):
    return number(f"derivative {name}", value)


def _check_names(given: Mapping, known: tuple[str, ...], kind: str) -> None:
    if not isinstance(given, Mapping):
        raise TypeError(f"{kind} must be a mapping of derivative names to values, got {given!r}")
    unknown = sorted(set(given) - set(known))
    if unknown:
        raise ValueError(
            f"unknown {kind} derivative name(s) {', '.join(map(repr, unknown))}; "
            f"known: {', '.join(known)}"
        )


def _longitudinal(values: Mapping) -> tuple[dict, list[str]]:
    _check_names(values, LONGITUDINAL_DERIVATIVES, "longitudinal")
    out, assumed = {}, []
    for name in LONGITUDINAL_DERIVATIVES:
        if name in values:
            out[name] = _value(name, values[name])
        elif name not in _LON_OPTIONAL:
            out[name] = 0.0
            assumed.append(name)
    return out, assumed


def _lateral(values: Mapping, V, primed: bool, inertia: Mapping | None) -> tuple[dict, list]:
    _check_names(values, LATERAL_DERIVATIVES, "lateral")
    per_v, assumed = {}, []
    scale = {"Yb": V, "Lb": V, "Nb": V, "Yda_star": 1 / V, "Ydr_star": 1 / V}
    for key, spellings in _LAT_GROUPS.items():
        present = [s for s in spellings if s in values]
        if not present:
            per_v[key] = 0.0
            assumed.append(key)
            continue
        converted = [_value(s, values[s]) / scale.get(s, 1) for s in present]
        if len(converted) == 2:
            a, b = converted
            numeric = not any(isinstance(x, sp.Basic) for x in (a, b))
            if not numeric or abs(a - b) > 0.01 * max(abs(a), abs(b)):
                raise ValueError(
                    f"{present[0]} = {values[present[0]]!r} and {present[1]} = "
                    f"{values[present[1]]!r} disagree (V = {V!r}); give one of them"
                )
        per_v[key] = converted[0]
    if not primed:
        if inertia is None:
            raise ValueError(
                "primed=False (unprimed L and N) needs inertia={'Ixx': ..., 'Izz': ..., "
                "'Ixz': ...} in the derivatives' axes, to fold in the product of inertia"
            )
        missing = [k for k in ("Ixx", "Izz", "Ixz") if k not in inertia]
        if missing:
            raise ValueError(f"inertia must give Ixx, Izz and Ixz; missing {missing}")
        Ix, Iz, Ixz = (_value(k, inertia[k]) for k in ("Ixx", "Izz", "Ixz"))
        det = 1 - Ixz**2 / (Ix * Iz)
        for tail in ("v", "p", "r", "da", "dr"):
            L, N = per_v["L" + tail], per_v["N" + tail]
            per_v["L" + tail] = (L + Ixz / Ix * N) / det
            per_v["N" + tail] = (N + Ixz / Iz * L) / det
    return per_v, assumed


def _solve(E, F, G, symbolic: bool):
    if symbolic:
        E, F, G = sp.Matrix(E), sp.Matrix(F), sp.Matrix(G)
        inverse = E.inv()
        return (inverse * F).applyfunc(sp.simplify), (inverse * G).applyfunc(sp.simplify)
    E = np.array(E, dtype=float)
    return np.linalg.solve(E, np.array(F, dtype=float)), np.linalg.solve(
        E, np.array(G, dtype=float)
    )


def build_model(
    reference: Reference,
    longitudinal: Mapping | None,
    lateral: Mapping | None,
    axes: str = "body",
    primed: bool = True,
    inertia: Mapping | None = None,
    assumed: tuple[str, ...] = (),
    description: str = "",
):
    """The linear model (Etkin's states, ``v`` laterally) of the equations in the module doc."""
    from mecvoo.linear.model import LinearModel

    check_axes(axes)
    if longitudinal is None and lateral is None:
        raise ValueError("give longitudinal and/or lateral derivatives")
    u0, w0, _, theta0 = reference.in_axes(axes)
    g, V = reference.g, reference.V
    values = [reference.V, reference.alpha0, reference.theta0, reference.g]
    parts, derivatives, zero = [], {}, list(assumed)
    if longitudinal is not None:
        lon, missing = _longitudinal(longitudinal)
        zero += [f"{name} = 0" for name in missing]
        derivatives.update(lon)
        values += list(lon.values())
        parts.append(("lon", lon))
    if lateral is not None:
        lat, missing = _lateral(lateral, V, primed, inertia)
        zero += [f"{name} = 0" for name in missing]
        derivatives.update(_lateral_spellings(lat, V))
        values += list(lat.values())
        parts.append(("lat", lat))
    symbolic = any(isinstance(v, sp.Basic) for v in values)
    if symbolic:  # exact zeros, so that the sympy matrices hold no 1.0 factors
        parts = [(kind, {k: sp.S.Zero if v == 0 else v for k, v in d.items()}) for kind, d in parts]
    trig = sp if symbolic else np
    st, ct = trig.sin(theta0), trig.cos(theta0)
    states, inputs, blocks = [], [], []
    for kind, d in parts:
        if kind == "lon":
            height = any(name in d for name in ("Xh", "Zh", "Mh"))
            throttle = any(name in d for name in ("XdT", "ZdT", "MdT"))
            s = ["u", "w", "q", "theta"] + (["h"] if height else [])
            i = ["de"] + (["dT"] if throttle else [])
            n = len(s)
            E = [[0] * n for _ in range(n)]
            F = [[0] * n for _ in range(n)]
            G = [[0] * len(i) for _ in range(n)]
            for row, force in enumerate(_LON_ROWS):
                E[row][row] = 1
                E[row][0] -= d[force + "ud"]
                E[row][1] -= d[force + "wd"]
                F[row][0], F[row][1], F[row][2] = d[force + "u"], d[force + "w"], d[force + "q"]
                if height:
                    F[row][4] = d.get(force + "h", 0.0)
                for k, control in enumerate(i):
                    G[row][k] = d.get(force + control, 0.0)
            F[0][2] -= w0
            F[1][2] += u0
            F[0][3] = -g * ct
            F[1][3] = -g * st
            E[3][3], F[3][2] = 1, 1
            if height:
                E[4][4] = 1
                F[4][0], F[4][1], F[4][3] = st, -ct, u0 * ct + w0 * st
        else:
            s, i = ["v", "p", "r", "phi"], ["da", "dr"]
            E = [[1 if r == c else 0 for c in range(4)] for r in range(4)]
            F = [
                [d["Yv"], d["Yp"] + w0, d["Yr"] - u0, g * ct],
                [d["Lv"], d["Lp"], d["Lr"], 0],
                [d["Nv"], d["Np"], d["Nr"], 0],
                [0, 1, st / ct, 0],
            ]
            G = [[d["Yda"], d["Ydr"]], [d["Lda"], d["Ldr"]], [d["Nda"], d["Ndr"]], [0, 0]]
        states += s
        inputs += i
        blocks.append(_solve(E, F, G, symbolic))
    A, B = _block_diagonal(blocks, symbolic)
    return LinearModel(
        A,
        B,
        tuple(states),
        tuple(inputs),
        axes=axes,
        reference=reference,
        assumed=tuple(zero),
        derivatives=derivatives,
        description=description,
    )


def _lateral_spellings(per_v: dict, V) -> dict:
    out = dict(per_v)
    out.update(
        Yb=per_v["Yv"] * V,
        Lb=per_v["Lv"] * V,
        Nb=per_v["Nv"] * V,
        Yda_star=per_v["Yda"] / V,
        Ydr_star=per_v["Ydr"] / V,
    )
    return out


def _block_diagonal(blocks, symbolic: bool):
    if symbolic:
        A = sp.diag(*[sp.Matrix(a) for a, _ in blocks])
        B = sp.diag(*[sp.Matrix(b) for _, b in blocks])
        return A, B
    n = sum(a.shape[0] for a, _ in blocks)
    m = sum(b.shape[1] for _, b in blocks)
    A, B = np.zeros((n, n)), np.zeros((n, m))
    row = col = 0
    for a, b in blocks:
        k, j = a.shape[0], b.shape[1]
        A[row : row + k, row : row + k] = a
        B[row : row + k, col : col + j] = b
        row, col = row + k, col + j
    return A, B


def transform_derivatives(derivatives: Mapping, alpha0: Any, to: str) -> dict:
    """Dimensional derivatives (primed ``L', N'``, CR-2144 names, per ``v`` and per ``beta``)
    taken from one set of axes to the other, exactly, at the body angle of attack ``alpha0``.

    ``to="stability"`` takes body-axis derivatives to stability axes; ``to="body"`` the
    reverse. Forces ``(X, Z)``, angular accelerations ``(p', r')`` and the motion variables
    ``(u, w)``, ``(u', w')``, ``(p, r)`` turn with the axes (``x_s = cos(a) x_b + sin(a) z_b``,
    ``z_s = -sin(a) x_b + cos(a) z_b``): ``D_s = R D_b R^T`` block by block; ``q``, ``v``,
    ``beta``, controls and ``h`` do not turn. The primed derivatives are angular accelerations,
    so they turn without the inertias.
    """
    check_axes(to)
    symbolic = isinstance(alpha0, sp.Basic) or any(
        isinstance(v, sp.Basic) for v in derivatives.values()
    )
    trig = sp if symbolic else np
    angle = alpha0 if to == "stability" else -alpha0
    c, s = trig.cos(angle), trig.sin(angle)
    R = [[c, s], [-s, c]]
    get = derivatives.get
    out = dict(derivatives)

    def turn_rows(top: str, bottom: str, column: str):
        a, b = get(top + column, 0.0), get(bottom + column, 0.0)
        return R[0][0] * a + R[0][1] * b, R[1][0] * a + R[1][1] * b

    def turn(top, bottom, first, second):
        """rows (top, bottom) and columns (first, second): R D R^T."""
        D = [
            [get(top + first, 0.0), get(top + second, 0.0)],
            [get(bottom + first, 0.0), get(bottom + second, 0.0)],
        ]
        RD = [[sum(R[i][k] * D[k][j] for k in range(2)) for j in range(2)] for i in range(2)]
        return [[sum(RD[i][k] * R[j][k] for k in range(2)) for j in range(2)] for i in range(2)]

    def turn_columns(row: str, first: str, second: str):
        a, b = get(row + first, 0.0), get(row + second, 0.0)
        return a * R[0][0] + b * R[0][1], a * R[1][0] + b * R[1][1]

    if any(name in derivatives for name in LONGITUDINAL_DERIVATIVES):
        for first, second in (("u", "w"), ("ud", "wd")):
            D = turn("X", "Z", first, second)
            out["X" + first], out["X" + second] = D[0]
            out["Z" + first], out["Z" + second] = D[1]
            out["M" + first], out["M" + second] = turn_columns("M", first, second)
        for column in ("q", "de", "dT", "h"):
            if any(force + column in derivatives for force in "XZ"):
                out["X" + column], out["Z" + column] = turn_rows("X", "Z", column)
    if any(name in derivatives for name in LATERAL_DERIVATIVES):
        D = turn("L", "N", "p", "r")
        out["Lp"], out["Lr"] = D[0]
        out["Np"], out["Nr"] = D[1]
        out["Yp"], out["Yr"] = turn_columns("Y", "p", "r")
        for column in ("v", "b", "da", "dr"):
            if "L" + column in derivatives or "N" + column in derivatives:
                out["L" + column], out["N" + column] = turn_rows("L", "N", column)
    return out
