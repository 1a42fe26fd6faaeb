"""The whole chain on one aircraft: trim, static margin, modes and their approximations,
handling-qualities Levels and doublet responses, at one flight condition or a sweep of them.

:func:`analyze` does, at each condition:

1. **Trim** (:func:`mecvoo.trim.trim`, the full nonlinear method, level flight, ISA).
2. **Static stability**: from the data, the static margin ``h_n - h = -Cm_alpha / CL_alpha``
   about the data's centre of gravity and the neutral point ``(h_n - h) c`` aft of it
   (Etkin & Reid, *Dynamics of Flight*, 3rd ed., 1996, chapter 2); from a geometry, the
   vortex lattice of :func:`mecvoo.aircraft.static_analysis`.
3. **Modes**: the exact linear model (:func:`mecvoo.linear.linearize`), in the course's
   states ``(V, alpha, q, theta)``, ``(phi, beta, p, r)``, its modes labelled from their
   eigenvectors (:func:`mecvoo.linear.modes`; the neutral ones -- heading, position -- are
   left out), and beside them the textbook approximations of
   :func:`mecvoo.linear.approximations` with their error against the exact values.
4. **Handling qualities**: each mode against MIL-F-8785C for a Class and a Flight Phase
   Category (:mod:`mecvoo.report.handling_qualities`), with ``n/alpha = Q S CL_alpha/(m g)``.
5. **Responses** (one condition only): an elevator, an aileron and a rudder doublet flown
   through the linear model (:func:`mecvoo.linear.response`) and the nonlinear 6-DOF
   equations (:func:`mecvoo.dynamics.simulate`, RK4), on the same axes.

The centre of gravity can be moved: ``cg`` is a shift aft of the data's centre of gravity, as
a fraction ``dh`` of the reference chord ``c`` (the mean aerodynamic chord for a geometry).
The moments are referred to the new point -- ``Cm_x += CL_x dh`` for every lift derivative,
``Cn_x += CY_x dh c / b_ref`` (``b_ref`` the span, or ``c`` for the course's ``l/V``
reference) -- and the engines' positions follow; the inertia is kept. This is the rigid-body
transfer ``M' = M - d Z``, ``N' = N + d Y`` (``d = dh c``) to first order in the angle of
attack and sideslip: it leaves out what the drag and the tilt of the wind axes add to the body
forces (``d D sin(alpha)`` and the lift's ``1 - cos(alpha)`` in the pitching moment, the drag's
``d D sin(beta)`` in the yawing moment) and, for stability-axis data, the rolling share
``sin(alpha) d Y``.

Class and Category: the ``aircraft_class`` and ``category`` arguments, else the aircraft
file's ``[condition]`` keys ``class`` and ``category``, else (documented defaults) Category B
and a Class from the mass: I below 5 700 kg (12 500 lb), III above 45 000 kg, II-L between.
MIL-F-8785C classes airplanes by their role, not their mass: a fighter is Class IV whatever it
weighs, which only the file or the argument can say.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field, replace
from functools import cached_property
from pathlib import Path
from typing import Any

import numpy as np

from mecvoo._backend import Custom, Optional, Real, accepts
from mecvoo.aircraft import Aircraft, StaticAnalysis, load_aircraft, static_analysis
from mecvoo.atmosphere import isa
from mecvoo.errors import TrimError
from mecvoo.flight_data import LATERAL
from mecvoo.flight_model import flight_model
from mecvoo.linear import LinearModel, Modes, approximations, linearize, modes
from mecvoo.linear.derivatives import COEFFICIENTS as _LINEAR_COEFFICIENTS
from mecvoo.report import DEFAULT_AIRCRAFT
from mecvoo.report import handling_qualities as hq
from mecvoo.report.responses import ResponsePair, fly_doublets
from mecvoo.trim import TrimResult, trim

__all__ = ["Analysis", "PointAnalysis", "ResponsePair", "analyze", "shift_cg"]

#: Mass limits [kg] of the default Class (see the module documentation).
CLASS_I_MASS, CLASS_III_MASS = 5700.0, 45000.0
#: The modes of the sweep table (those MIL-F-8785C rates), in its column order.
SWEEP_MODES = ("short_period", "phugoid", "dutch_roll", "roll", "spiral", "roll_spiral")
#: Modes with an eigenvalue this small against the largest are neutral (heading, position).
_NEUTRAL = 1e-9


# --- the arguments -----------------------------------------------------------------------------


def _values(kind: Real) -> Custom:
    """None, one number or a 1-d sequence of numbers of ``kind`` (finite, within its bounds)."""

    def check(value: Any, name: str) -> np.ndarray | None:
        if value is None:
            return None
        array = kind.numbers(value, name)
        if array.ndim > 1 or array.size == 0:
            raise ValueError(
                f"{name} must be one number or a 1-d array of them ({kind.description}), got an "
                f"array of shape {array.shape}"
            )
        return array

    return Custom(check, f"{kind.description} (or a 1-d array)", kind.example)


def _aircraft(value: Any, name: str) -> Aircraft:
    if isinstance(value, Aircraft):
        return value
    if isinstance(value, (str, Path)):
        return load_aircraft(value)
    raise TypeError(f"{name} must be an Aircraft, a TOML file or a bundled name, got {value!r}")


def _optional(check: Callable) -> Callable:
    return lambda value, name: None if value is None else check(value, name)


def _optional_flag(value: Any, name: str) -> bool | None:
    if value is None or isinstance(value, (bool, np.bool_)):
        return None if value is None else bool(value)
    raise TypeError(f"{name} must be True, False or None, got {value!r}")


def _callback(value: Any, name: str) -> Callable | None:
    if value is None or callable(value):
        return value
    raise TypeError(
        f"{name} must be None or a function progress(done, total, label), got {value!r}"
    )


def _setting(given: Any, extras: Mapping, key: str, parse: Callable, default: tuple):
    """``(value, where it comes from)``: the argument, else the file's ``[condition] key``,
    else the default."""
    if given is not None:
        return given, f"{key} given"
    if key in extras:
        return parse(extras[key], f"[condition] {key}"), f"{key} from the aircraft file"
    return default


def _resolve_class(aircraft: Aircraft, given_class, given_category) -> tuple[str, str, str]:
    """Class, Category and where they come from (argument, file or default)."""
    extras = aircraft.condition.extras
    mass = aircraft.mass.m if aircraft.mass is not None else math.nan
    by_mass = "I" if mass < CLASS_I_MASS else "III" if mass > CLASS_III_MASS else "II-L"
    klass, origin = _setting(
        given_class,
        extras,
        "class",
        hq.aircraft_class,
        (by_mass, f"class by mass (default; m = {mass:.6g} kg)"),
    )
    category, where = _setting(
        given_category, extras, "category", hq.flight_phase_category, ("B", "category B (default)")
    )
    return klass, category, f"{origin}, {where}"


# --- the centre of gravity ---------------------------------------------------------------------


def shift_cg(aircraft: Aircraft, dh: float) -> Aircraft:
    """The aircraft with its centre of gravity moved aft by ``dh`` reference chords (see the
    module documentation): the moment coefficients referred to the new point, the engines
    and a geometry's ``cg_x`` moved with it. ``dh = 0`` returns the aircraft itself."""
    if dh == 0:
        return aircraft
    changes: dict[str, Any] = {}
    if aircraft.aerodynamics is not None:
        aero, ref = aircraft.aerodynamics, aircraft.reference_geometry
        distance = dh * ref.c
        b_ref = ref.c if aero.rate_reference == "l/V" else (ref.b or ref.c)
        new = {}
        for suffix in ("0", "_alpha", "_q", "_alphadot", "_de", "_M"):
            lift = aero["CL" + suffix]
            if lift:
                new["Cm" + suffix] = aero["Cm" + suffix] + lift * dh
        for suffix in ("_beta", "_p", "_r", "_da", "_dr"):
            side = aero["CY" + suffix]
            if side:
                new["Cn" + suffix] = aero["Cn" + suffix] + side * distance / b_ref
        changes["aerodynamics"] = aero.with_coefficients(**new)
        engines = tuple(replace(e, x=e.x + distance) for e in aircraft.propulsion.engines)
        changes["propulsion"] = replace(aircraft.propulsion, engines=engines)
    if aircraft.wing is not None and aircraft.cg_x is not None:
        changes["cg_x"] = aircraft.cg_x + dh * float(aircraft.wing.mac)
    return replace(aircraft, **changes)


# --- one point ---------------------------------------------------------------------------------


@dataclass(frozen=True, eq=False)
class PointAnalysis:
    """The analysis at one flight condition (see :func:`analyze`)."""

    condition: Mapping[str, float]  #: V [m/s], h [m], mach as asked
    trim: TrimResult
    linear: LinearModel  #: exact, body axes, the 12 rigid-body states
    modes: Modes  #: labelled, neutral modes left out, on the course's states
    neutral: tuple[str, ...]  #: the neutral modes left out (heading, positions)
    approximations: tuple  #: mecvoo.linear.Approximation of each mode
    approximation_model: str  #: what the approximations were evaluated on
    handling_qualities: tuple[hq.Assessment, ...]
    n_alpha: float | None  #: load factor per angle of attack [g/rad]
    lateral: bool  #: whether the data have lateral derivatives
    responses: Mapping[str, ResponsePair] | None = None

    @property
    def label(self) -> str:
        """``V = 230 m/s, h = 10000 m``."""
        return condition_label(self.condition)

    def trim_table(self) -> list[dict]:
        """The trim: ``{"quantity", "value", "unit"}`` rows (angles in degrees)."""
        t = self.trim
        rows = [("V", t.V, "m/s"), ("h", t.h, "m"), ("Mach", t.mach, ""), ("rho", t.rho, "kg/m^3")]
        rows += [
            (name, math.degrees(getattr(t, name)), "deg")
            for name in ("alpha", "theta", "gamma", "delta_e", "delta_a", "delta_r")
        ]
        rows += [
            ("thrust", t.thrust, "N"),
            ("CL", t.CL, ""),
            ("CD", t.CD, ""),
            ("E = CL/CD", t.lift_to_drag, ""),
            ("E' = m g/(Q S CD)", t.apparent_lift_to_drag, ""),
            ("n/alpha", self.n_alpha if self.n_alpha is not None else math.nan, "g/rad"),
            ("residual (max)", float(np.max(np.abs(t.residual))), ""),
        ]
        return [{"quantity": q, "value": float(v), "unit": u} for q, v, u in rows]

    def modes_table(self) -> list[dict]:
        """Each mode: eigenvalue(s), ``wn``, ``zeta``, period, times to half and double,
        time constant."""
        rows = []
        for name, mode in self.modes.items():
            rows.append(
                {
                    "mode": name,
                    "eigenvalues": [[e.real, e.imag] for e in mode.eigenvalues],
                    "wn": mode.wn,
                    "zeta": mode.zeta,
                    "period": mode.period,
                    "time_to_half": mode.time_to_half,
                    "time_to_double": mode.time_to_double,
                    "time_constant": mode.time_constant,
                }
            )
        return plain(rows)

    def approximations_table(self) -> list[dict]:
        """Each approximation beside the exact mode: ``wn``, ``zeta`` and their errors."""
        rows = []
        for item in self.approximations:
            exact = self.modes[item.mode]
            exact_wn = exact.wn if len(item.eigenvalues) > 1 else abs(exact.eigenvalues[0])
            rows.append(
                {
                    "mode": item.mode,
                    "approximation": item.name,
                    "source": item.source,
                    "eigenvalues": [[complex(e).real, complex(e).imag] for e in item.eigenvalues],
                    "wn": item.wn,
                    "zeta": item.zeta,
                    "exact_wn": exact_wn,
                    "exact_zeta": exact.zeta,
                    "wn_error": item.wn / exact_wn - 1 if exact_wn else math.nan,
                    "zeta_error": item.zeta / exact.zeta - 1
                    if exact.zeta and not math.isnan(item.zeta)
                    else math.nan,
                }
            )
        return plain(rows)

    def handling_table(self) -> list[dict]:
        """Each criterion of MIL-F-8785C: the mode, the values, the Level and the bounds."""
        return plain([item.as_dict() for item in self.handling_qualities])

    def responses_table(self) -> list[dict]:
        """Peaks of each doublet's response, linear and nonlinear."""
        if not self.responses:
            return []
        return plain([row for pair in self.responses.values() for row in pair.summary()])


def plain(value: Any) -> Any:
    """Tables as plain Python data: numpy numbers become ``float``, ``int`` or ``bool``
    (NaN stays NaN), tuples lists, recursively."""
    if isinstance(value, dict):
        return {key: plain(item) for key, item in value.items()}
    if isinstance(value, (list, tuple)):
        return [plain(item) for item in value]
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    if isinstance(value, (int, np.integer)):
        return int(value)
    if isinstance(value, (float, np.floating)):
        return float(value)
    return value


def condition_label(condition: Mapping[str, float]) -> str:
    """``V = 230 m/s, h = 10000 m`` (and ``M = 0.77`` when the Mach number was asked)."""
    text = f"V = {condition['V']:.6g} m/s, h = {condition['h']:.6g} m"
    if condition.get("mach") is not None:
        text = f"M = {condition['mach']:.4g} ({text})"
    return text


def _main_modes(found: Modes) -> tuple[Modes, tuple[str, ...]]:
    scale = max((abs(e) for m in found.values() for e in m.eigenvalues), default=1.0) or 1.0
    keep, neutral = [], []
    for name, mode in found.items():
        if all(abs(e) <= _NEUTRAL * scale for e in mode.eigenvalues):
            neutral.append(name)
        else:
            keep.append(mode)
    return Modes(keep), tuple(neutral)


def _approximation_model(point: TrimResult, exact: LinearModel) -> tuple[LinearModel, str]:
    """The linear model the approximations are evaluated on: the exact one when
    :func:`mecvoo.linear.linearize` attaches its dimensional derivatives, else the model of
    the aircraft's coefficients at the trim (:meth:`LinearModel.from_coefficients`, the same
    derivatives of the same data: the modes agree to round-off)."""
    if exact.derivatives is not None:
        return exact, "the exact linear model's derivatives"
    a = point.model.aircraft
    aero, ref, mass, prop = a.aerodynamics, a.reference_geometry, a.mass, a.propulsion
    coefficients = {k: v for k, v in aero.coefficients.items() if k in _LINEAR_COEFFICIENTS}
    arm = sum(engine.share * engine.z for engine in prop.engines)
    model = LinearModel.from_coefficients(
        coefficients,
        axes="stability",
        V=point.V,
        rho=point.rho,
        m=mass.m,
        S=ref.S,
        c=ref.c,
        b=ref.b,
        Ixx=mass.Ixx,
        Iyy=mass.Iyy,
        Izz=mass.Izz,
        Ixz=mass.Ixz,
        alpha0=point.alpha,
        theta0=point.theta,
        CL=point.CL,
        CD=point.CD,
        rate_reference=aero.rate_reference,
        coefficient_axes=aero.axes,
        mach=point.mach,
        g=point.g,
        n_V=prop.n_V,
        n_rho=prop.n_rho,
        thrust_angle=prop.thrust_angle,
        thrust_arm=arm,
        density_gradient=density_gradient(point.h, point.model.atmosphere),
    )
    return model, "the aircraft's coefficients at the trim (LinearModel.from_coefficients)"


def density_gradient(h: float, atmosphere: str = "isa") -> float:
    """``rho_H = (1/rho) d rho / dh`` [1/m] of the model's atmosphere (central difference
    over 2 m; 0 for a constant density)."""
    if atmosphere == "constant":
        return 0.0
    if atmosphere == "troposphere":
        from mecvoo.atmosphere import troposphere

        density = lambda height: float(troposphere(height).density)  # noqa: E731
    else:
        density = lambda height: float(isa(height).density)  # noqa: E731
    return (density(h + 1.0) - density(h - 1.0)) / (2.0 * density(h))


def n_alpha(point: TrimResult) -> float | None:
    """Load factor per angle of attack ``Q S CL_alpha / (m g)`` [g/rad] (None without a lift
    slope)."""
    a = point.model.aircraft
    slope = a.aerodynamics["CL_alpha"]
    if not slope > 0:
        return None
    Q = 0.5 * point.rho * point.V**2
    return Q * a.reference_geometry.S * slope / (a.mass.m * point.g)


def _has_lateral(aircraft: Aircraft) -> bool:
    return any(aircraft.aerodynamics[name] != 0 for name in LATERAL)


def _analyse_point(model, condition, aircraft_class, category) -> PointAnalysis:
    point = trim(model, V=condition["V"], h=condition["h"])
    exact = linearize(point)
    found, neutral = _main_modes(modes(exact.to_form("course")))
    lateral = _has_lateral(model.aircraft)
    if not lateral:  # no lateral derivatives: the lateral roots are the drag's, not modes
        found = Modes([mode for mode in found.values() if mode.group != "lateral"])
    source, described = _approximation_model(point, exact)
    ratio = point.apparent_lift_to_drag
    prop = model.aircraft.propulsion
    with np.errstate(divide="ignore", invalid="ignore"):  # 0/0 of modes the data lack
        approx = approximations(
            source,
            lift_to_drag=ratio,
            n_V=prop.n_V,
            n_rho=prop.n_rho,
            density_gradient=density_gradient(point.h, model.atmosphere),
        )
    approx = tuple(item for item in approx if item.mode in found)
    load = n_alpha(point)
    levels = hq.assess(
        found, aircraft_class=aircraft_class, category=category, n_alpha=load, lateral=lateral
    )
    return PointAnalysis(
        condition, point, exact, found, neutral, approx, described, tuple(levels), load, lateral
    )


# --- the analysis ------------------------------------------------------------------------------


@dataclass(eq=False)
class Analysis:
    """The report of :func:`analyze`: tables as plain data, figures as matplotlib objects,
    HTML (shown by Jupyter) and JSON.

    Attributes
    ----------
    aircraft : the Aircraft analysed (with its centre of gravity moved, if asked)
    points : one PointAnalysis per flight condition that could be analysed
    failures : ``{"condition", "label", "reason", "message"}`` of each one that could not
    sweep : the swept variables and their values (empty for one condition)
    aircraft_class, category, class_origin : MIL-F-8785C Class, Category and where from
    cg_shift : the centre of gravity's shift aft, in reference chords
    static_geometry : the vortex-lattice analysis when the aircraft has a geometry
    notes : what the analysis assumed, in words
    """

    aircraft: Aircraft
    points: list[PointAnalysis]
    failures: list[dict]
    sweep: dict[str, list[float]]
    aircraft_class: str
    category: str
    class_origin: str
    cg_shift: float = 0.0
    static_geometry: StaticAnalysis | None = None
    notes: list[str] = field(default_factory=list)

    # --- tables --------------------------------------------------------------------------

    def static_table(self) -> list[dict]:
        """Static stability: from the data's ``Cm_alpha`` and ``CL_alpha``, and from the
        geometry's vortex lattice; ``{"quantity", "value", "unit", "source"}`` rows."""
        rows = []
        aero = self.aircraft.aerodynamics
        if aero is not None:
            slope, moment = aero["CL_alpha"], aero["Cm_alpha"]
            data = "data (h_n - h = -Cm_alpha/CL_alpha)"
            rows += [
                {"quantity": "CL_alpha", "value": slope, "unit": "1/rad", "source": data},
                {"quantity": "Cm_alpha", "value": moment, "unit": "1/rad", "source": data},
            ]
            if slope > 0 and moment != 0:
                margin = -moment / slope
                chord = self.aircraft.reference_geometry.c
                rows += [
                    {
                        "quantity": "static margin h_n - h",
                        "value": margin,
                        "unit": "c",
                        "source": data,
                    },
                    {
                        "quantity": "neutral point aft of the CG",
                        "value": margin * chord,
                        "unit": "m",
                        "source": data,
                    },
                ]
        s = self.static_geometry
        if s is not None:
            lattice = f"vortex lattice, alpha {math.degrees(s.alpha):.3g} deg"
            rows += [
                {
                    "quantity": "CL_alpha",
                    "value": s.derivatives.CL_alpha,
                    "unit": "1/rad",
                    "source": lattice,
                },
                {
                    "quantity": "Cm_alpha",
                    "value": s.derivatives.Cm_alpha,
                    "unit": "1/rad",
                    "source": lattice,
                },
                {
                    "quantity": "neutral point x (aft of the nose)",
                    "value": s.neutral_point_x,
                    "unit": "m",
                    "source": lattice,
                },
                {
                    "quantity": "neutral point h_n",
                    "value": s.neutral_point_fraction,
                    "unit": "MAC",
                    "source": lattice,
                },
                {
                    "quantity": "centre of gravity h",
                    "value": self.aircraft.cg_fraction,
                    "unit": "MAC",
                    "source": lattice,
                },
                {
                    "quantity": "static margin h_n - h",
                    "value": s.static_margin,
                    "unit": "MAC",
                    "source": lattice,
                },
            ]
        return plain(rows)

    def sweep_table(self) -> list[dict]:
        """One row per analysed point: the condition, the trim and, for each mode that
        MIL-F-8785C rates, ``wn`` and ``zeta`` (oscillations) or the time constant ``tau``
        [s] (real modes; negative when divergent) and its Level (the worst of its criteria;
        None: worse than Level 3)."""
        rated = [m for m in SWEEP_MODES if any(m in p.modes for p in self.points)]
        rows = []
        for p in self.points:
            row = {
                "V": p.trim.V,
                "h": p.trim.h,
                "mach": p.trim.mach,
                "alpha_deg": math.degrees(p.trim.alpha),
                "delta_e_deg": math.degrees(p.trim.delta_e),
                "thrust": p.trim.thrust,
            }
            levels = mode_levels(p.handling_qualities)
            for name in rated:
                mode = p.modes.get(name)
                if name in ("roll", "spiral"):
                    row[f"{name}_tau"] = mode.time_constant if mode else math.nan
                else:
                    row[f"{name}_wn"] = mode.wn if mode else math.nan
                    row[f"{name}_zeta"] = mode.zeta if mode else math.nan
                row[f"{name}_level"] = levels.get(name, "absent")
            rows.append(row)
        return plain(rows)

    def tables(self) -> dict[str, list[dict]]:
        """Every table as plain data (lists of dicts): ``static``; for one condition ``trim``,
        ``modes``, ``approximations``, ``handling_qualities``, ``responses``; for a sweep
        ``sweep``; and ``failures``."""
        out: dict[str, list[dict]] = {"static": self.static_table()}
        if len(self.points) == 1 and not self.sweep:
            p = self.points[0]
            out.update(
                trim=p.trim_table(),
                modes=p.modes_table(),
                approximations=p.approximations_table(),
                handling_qualities=p.handling_table(),
                responses=p.responses_table(),
            )
        elif self.points:
            out["sweep"] = self.sweep_table()
        out["failures"] = [dict(f) for f in self.failures]
        return out

    # --- figures, renderings ---------------------------------------------------------------

    @cached_property
    def _figures(self) -> dict:
        from mecvoo.report import figures

        return figures.figures(self)

    def figures(self) -> dict:
        """The figures (matplotlib ``Figure`` objects) by name: ``root_map``; for one
        condition ``mode_shapes`` and ``responses``; for a sweep ``sweep``. Needs matplotlib
        (the ``plot`` extra)."""
        return self._figures

    def as_dict(self) -> dict:
        """Plain data for JSON (see :func:`mecvoo.report.render.as_dict`)."""
        from mecvoo.report import render

        return render.as_dict(self)

    def to_json(self) -> str:
        """The JSON text of :meth:`as_dict` (non-finite numbers as null)."""
        from mecvoo.report import render

        return render.to_json(self)

    def to_html(self, figures: bool = True) -> str:
        """A self-contained HTML page (figures embedded as PNG; no external file)."""
        from mecvoo.report import render

        return render.html(self, figures=figures)

    def text(self) -> str:
        """The terminal tables."""
        from mecvoo.report import render

        return render.text(self)

    def write_html(self, path: str | Path, figures: bool = True) -> None:
        """Write :meth:`to_html` to ``path`` (atomically)."""
        from mecvoo._files import write_text

        write_text(path, self.to_html(figures))

    def write_json(self, path: str | Path) -> None:
        """Write :meth:`to_json` to ``path`` (atomically)."""
        from mecvoo._files import write_text

        write_text(path, self.to_json() + "\n")

    def __str__(self) -> str:
        return self.text()

    def _repr_html_(self) -> str:
        from mecvoo.report import render

        return render.html(self, figures=True, page=False)


def mode_levels(assessments: Sequence[hq.Assessment]) -> dict[str, int | None]:
    """The Level of each mode: the worst of its criteria (None: worse than Level 3)."""
    out: dict[str, int | None] = {}
    for item in assessments:
        if not item.assessed:
            continue
        worst = 4 if item.level is None else item.level
        out[item.mode] = max(out.get(item.mode, 0) or 0, worst)
    return {name: (None if value == 4 else value) for name, value in out.items()}


# --- analyze -----------------------------------------------------------------------------------


def _conditions(aircraft: Aircraft, V, h, mach) -> tuple[list[dict], dict[str, list[float]]]:
    if V is not None and mach is not None:
        raise ValueError("give V or mach, not both")
    condition = aircraft.condition
    if V is None and mach is None:
        if condition.V is None:
            raise ValueError(
                f"{aircraft.name} gives no flight condition ([condition] V): give V (m/s) or mach"
            )
        V = np.array(condition.V)
    if h is None:
        h = np.array(condition.h if condition.h is not None else 0.0)
    speeds = np.atleast_1d(V if V is not None else mach)
    heights = np.atleast_1d(h)
    sweep = {}
    if np.ndim(V if V is not None else mach):
        sweep["V" if V is not None else "mach"] = speeds.tolist()
    if np.ndim(h):
        sweep["h"] = heights.tolist()
    points = []
    for height in heights.tolist():
        for speed in speeds.tolist():
            if V is not None:
                points.append({"V": speed, "h": height, "mach": None})
            else:
                sound = float(isa(height).speed_of_sound)
                points.append({"V": speed * sound, "h": height, "mach": speed})
    return points, sweep


_DOUBLET = Real("a doublet amplitude in rad", low=0.0, open_low=True, high=0.5, finite=True,
                array=False, example=0.0175)  # fmt: skip
_STEP = Real("a time step in (0, 0.1] s", low=0.0, open_low=True, high=0.1, finite=True,
             array=False, example=0.01)  # fmt: skip


@accepts(
    aircraft=Custom(_aircraft, "an Aircraft, a TOML file or a bundled name", DEFAULT_AIRCRAFT),
    V=_values(
        Real("an airspeed in [1e-06, 100000] m/s", low=1e-6, high=1e5, finite=True, example=230.0)
    ),
    h=_values(
        Real("a height in [-5000, 86000] m", low=-5000.0, high=86000.0, finite=True, example=0.0)
    ),
    mach=_values(
        Real("a Mach number in [1e-06, 10]", low=1e-6, high=10.0, finite=True, example=0.5)
    ),
    cg=Real(
        "a shift of the centre of gravity aft, in reference chords",
        low=-1.0,
        high=1.0,
        finite=True,
        array=False,
        example=0.0,
    ),
    aircraft_class=Custom(_optional(hq.aircraft_class), "None or a MIL-F-8785C Class", None),
    category=Custom(_optional(hq.flight_phase_category), "None or a Flight Phase Category", None),
    responses=Custom(_optional_flag, "True, False or None", None),
    doublet=_DOUBLET,
    t_final=Real("a duration in s", low=1.0, high=3600.0, finite=True, array=False, example=30.0),
    dt=Optional(_STEP),
    progress=Custom(_callback, "None or a function progress(done, total, label)", None),
    symbolic="is numeric (it trims, linearises and flies): give numbers",
)
def analyze(
    aircraft: Aircraft | str | Path,
    *,
    V: Any = None,
    h: Any = None,
    mach: Any = None,
    cg: float = 0.0,
    aircraft_class: str | None = None,
    category: str | None = None,
    responses: bool | None = None,
    doublet: float = math.radians(1.0),
    t_final: float = 30.0,
    dt: float | None = None,
    progress: Callable[[int, int, str], None] | None = None,
) -> Analysis:
    """Trim, static margin, modes, approximations, handling qualities and responses of an
    aircraft (see the module documentation).

    Parameters
    ----------
    aircraft : Aircraft, path or str
        An Aircraft, a TOML file or the name of a bundled aircraft
        (:func:`mecvoo.aircraft.bundled_aircraft`).
    V, mach : float or 1-d array, optional
        True airspeed [m/s] or Mach number (at most one; default the file's ``[condition] V``).
    h : float or 1-d array, optional
        Height [m] in the ISA (default the file's ``[condition] h``, or 0).
        With arrays, every combination of ``V`` (or ``mach``) and ``h`` is analysed: a sweep.
    cg : float
        Shift of the centre of gravity aft of the data's [fraction of the reference chord c]
        (``0.05``: 5 % of ``c`` aft).
    aircraft_class, category : str, optional
        MIL-F-8785C Class (``"I"``, ``"II-C"``, ``"II-L"``, ``"III"``, ``"IV"``) and Flight
        Phase Category (``"A"``, ``"B"``, ``"C"``); default the file's, else see above.
    responses : bool, optional
        Fly the doublets (default: for one condition, not for a sweep).
    doublet : float
        Amplitude of each doublet [rad] (default 1 deg).
    t_final, dt : float
        Duration and RK4 step of the responses [s] (default step: ``0.25 / |lambda|_max``,
        at most 0.1 s: the fastest mode is sampled 25 times per radian at least; a step is
        made a whole fraction of a second, so that the doublets switch on the time grid).
    progress : callable, optional
        Called as ``progress(done, total, label)`` after each condition.

    Returns
    -------
    Analysis

    Raises
    ------
    TrimError
        For one condition that cannot be trimmed (a sweep lists such points in ``failures``).
    ValueError
        For an aircraft without a flight condition when neither ``V`` nor ``mach`` is given.
    """
    analysed = shift_cg(aircraft, cg)
    klass, cat, origin = _resolve_class(analysed, aircraft_class, category)
    notes = []
    if cg:
        notes.append(
            f"centre of gravity moved {cg:+.4g} c aft of the data's (moment "
            "coefficients referred to it; inertia unchanged)"
        )
    geometry = analysed.wing is not None and analysed.cg_x is not None
    if not analysed.flies:
        static = static_analysis(analysed) if geometry else None
        notes.append(
            "no flight data ([mass], [reference], [aerodynamics]): static analysis of "
            "the geometry only"
        )
        return Analysis(analysed, [], [], {}, klass, cat, origin, cg, static, notes)
    aero = analysed.aerodynamics
    if aero.assumed_zero:
        notes.append(
            "coefficients the data do not give, taken as zero: " + ", ".join(aero.assumed_zero)
        )
    if aero.estimated:
        notes.append("estimated (not measured) coefficients: " + ", ".join(aero.estimated))
    conditions, sweep = _conditions(analysed, V, h, mach)
    model = flight_model(analysed)
    points, failures = [], []
    for k, condition in enumerate(conditions):
        label = condition_label(condition)
        try:
            points.append(_analyse_point(model, condition, klass, cat))
        except (TrimError, ValueError, ArithmeticError) as error:
            if not sweep:
                if isinstance(error, TrimError):
                    raise TrimError(f"{label}: {error}", error.reason, error.closest) from error
                raise
            failures.append(
                {
                    "condition": condition,
                    "label": label,
                    "message": str(error),
                    "reason": getattr(error, "reason", type(error).__name__),
                }
            )
        if progress is not None:
            progress(k + 1, len(conditions), label)
    fly = (not sweep) if responses is None else bool(responses)
    if fly:
        points = [
            replace(
                p,
                responses=fly_doublets(p, amplitude=doublet, t_final=t_final, dt=dt),
            )
            for p in points
        ]
        flights = [pair.note for p in points for pair in p.responses.values() if pair.note]
        notes += list(dict.fromkeys(flights))
    static = None
    if geometry:  # the lattice at the trim's angle of attack (one condition), else at 0
        alpha = points[0].trim.alpha if len(points) == 1 and not sweep else 0.0
        static = static_analysis(analysed, alpha=alpha)
    if not _has_lateral(analysed):
        notes.append(
            "no lateral-directional data: lateral modes, their criteria and the "
            "aileron and rudder doublets are left out"
        )
    return Analysis(analysed, points, failures, sweep, klass, cat, origin, cg, static, notes)
