"""Steady flight: the full nonlinear trim of the 6-DOF model, and the course's simplified studies.

:func:`trim` finds the angle of attack, attitude, controls and thrust for which the aircraft
flies steadily at a given airspeed and height, in level flight, climb or descent
(``gamma``), a steady turn (``turn_rate``, coordinated or not), a steady sideslip (``beta``),
a pull-up or push-over (``load_factor``, an instantaneous equilibrium of forces and pitching
moment) or with an engine out (``engine_out``).

``method="full"`` solves the equations of motion of :func:`mecvoo.flight_model.flight_model`
(Stevens, Lewis & Johnson [1]_, section 3.6): with ``(u, v, w) = V (cos a cos b, sin b,
sin a cos b)`` and the body rates of a turn about the vertical at ``turn_rate`` (plus the
pitch rate of a pull-up), the unknowns ``alpha, beta, phi, theta, delta_e, delta_a, delta_r,
thrust`` must make ``u_dot = v_dot = w_dot = p_dot = q_dot = r_dot = 0`` and give the climb
rate ``V sin(gamma)``: seven equations, so one lateral unknown is fixed by the caller -- exactly
one of ``beta`` (default 0: coordinated), ``bank``, ``delta_a`` or ``delta_r``, as the course
does. Newton's method on the compiled residual with its exact Jacobian (no finite
differences), damped by a line search; symmetric flight of a symmetric aircraft solves the
four longitudinal equations only.

``method="simplified"`` is the course's simplified study (UnB FGA0045, lecture 12), exactly
as it states it: small angles and the thrust's normal component neglected, so
``m g cos(gamma) = Q S CL``, ``F = Q S CD + m g gamma`` and the elevator from
``Cm0 + Cm_alpha alpha + Cm_q q^ + Cm_de delta_e = 0`` solved with the lift equation (with
``CL_de``; the course often neglects it: pass an aircraft ``with_coefficients(CL_de=0)``);
in a steady sideslip the parasitic terms ``Cl_dr``, ``Cn_da`` and ``CY_da`` are dropped
(``delta_a = -Cl_beta beta / Cl_da``, ``delta_r = -Cn_beta beta / Cn_dr``, ``m g phi = -Q S
(CY_beta beta + CY_dr delta_r)``); in a level coordinated turn ``n = 1 / cos(phi)``,
``tan(phi) = V Omega / g``, ``q = Omega sin(phi)``, ``r = Omega cos(phi)``, ``p = 0`` and the
ailerons and rudder balance the yaw-rate moments without the parasitic terms
(``delta_r = -Cn_r r^ / Cn_dr``, ``delta_a = -Cl_r r^ / Cl_da``; these turn simplifications are
reconstructed from the course's notation, not quoted). The simplified answer carries the
residual of the full equations at its point, so the two can be put side by side.

References
----------
.. [1] B. L. Stevens, F. L. Lewis and E. N. Johnson, *Aircraft Control and Simulation*, 3rd
   ed., Wiley (2016), section 3.6 (steady-state flight and trim).
.. [2] J.-L. Boiffier, *The Dynamics of Flight: The Equations*, Wiley (1998).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from functools import cache
from typing import Any

import numpy as np
import sympy as sp

from mecvoo._backend import MATH, Choice, Instance, Integer, Optional, Real, accepts, namespace
from mecvoo._codegen import cached_function, lambdify
from mecvoo.aircraft import Aircraft
from mecvoo.atmosphere import isa
from mecvoo.errors import TrimError
from mecvoo.flight_model import CONTROLS, AircraftModel, flight_model

__all__ = ["TrimResult", "trim"]

#: The unknowns of a trim, in order (one lateral unknown is fixed by the caller).
UNKNOWNS = ("alpha", "beta", "phi", "theta", "delta_e", "delta_a", "delta_r", "thrust")
_LONGITUDINAL = ("alpha", "theta", "delta_e", "thrust")
#: The equations: the six accelerations and the climb rate.
EQUATIONS = ("u_dot", "v_dot", "w_dot", "p_dot", "q_dot", "r_dot", "climb")
_LONGITUDINAL_EQUATIONS = ("u_dot", "w_dot", "q_dot", "climb")
_CONDITIONS = ("V", "h", "gamma", "turn_rate", "pitch_rate")

#: Newton stops when the step in every unknown is below this (radians; thrust relative).
TOLERANCE = 1e-12
MAX_ITERATIONS = 40


@dataclass(frozen=True)
class TrimResult:
    """A steady flight condition and the state and controls that fly it.

    Angles in radians (``alpha`` is the body angle of attack), thrust in newtons; controls in
    the aircraft file's control-sign convention (``aircraft.aerodynamics.control_meaning``).
    ``state`` and ``controls`` are ready for :func:`mecvoo.dynamics.simulate` with
    ``parameters``; ``residual`` holds the seven trim equations at the point (zero for a
    converged full trim; for the simplified method, how far from steady the full model is).
    Fields are floats, or arrays for a trim of arrays of conditions.
    """

    V: Any
    h: Any
    rho: Any
    g: Any
    gamma: Any
    turn_rate: Any
    alpha: Any
    beta: Any
    phi: Any
    theta: Any
    delta_e: Any
    delta_a: Any
    delta_r: Any
    thrust: Any
    CL: Any
    CD: Any
    load_factor: Any
    mach: Any
    state: np.ndarray
    controls: np.ndarray
    parameters: np.ndarray
    residual: np.ndarray
    method: str
    fixed: str
    iterations: Any
    model: AircraftModel = field(repr=False)
    assumptions: tuple[str, ...] = ()

    @property
    def lift_to_drag(self):
        """``E = CL / CD``."""
        return self.CL / self.CD

    @property
    def apparent_lift_to_drag(self):
        """The course's ``E' = m g / (Q S CD)``: the weight over the aerodynamic drag."""
        Q = 0.5 * self.rho * self.V**2
        return (
            self.model.aircraft.mass.m
            * self.g
            / (Q * self.model.aircraft.reference_geometry.S * self.CD)
        )

    @property
    def p(self):
        return self.state[9]

    @property
    def q(self):
        return self.state[10]

    @property
    def r(self):
        return self.state[11]

    def table(self) -> list[tuple[str, str, str]]:
        """``(quantity, value, unit)`` rows, angles in degrees (for reports)."""
        degrees = ("gamma", "alpha", "theta", "beta", "phi", "delta_e", "delta_a", "delta_r")
        rows = [("V", self.V, "m/s"), ("h", self.h, "m"), ("rho", self.rho, "kg/m^3")]
        rows += [(name, np.degrees(getattr(self, name)), "deg") for name in degrees]
        rows += [
            ("thrust", self.thrust, "N"),
            ("CL", self.CL, ""),
            ("CD", self.CD, ""),
            ("E = CL/CD", self.lift_to_drag, ""),
            ("E' = m g/(Q S CD)", self.apparent_lift_to_drag, ""),
            ("load factor n", self.load_factor, ""),
            ("turn rate", np.degrees(self.turn_rate), "deg/s"),
        ]
        return [(name, f"{float(value):.6g}", unit) for name, value, unit in rows]

    def __str__(self) -> str:
        width = max(len(name) for name, _, _ in self.table())
        lines = [f"trim ({self.method}, {self.fixed}) of {self.model.aircraft.name}"]
        lines += [f"  {name:<{width}}  {value:>12} {unit}" for name, value, unit in self.table()]
        lines.append(f"  residual (max)  {float(np.max(np.abs(self.residual))):.2e}")
        return "\n".join(lines)

    def _repr_latex_(self) -> str:
        rows = r" \\ ".join(
            rf"\text{{{name}}} & {value} & \text{{{unit}}}" for name, value, unit in self.table()
        )
        return r"$\begin{array}{lrl}" + rows + r"\end{array}$"


# --- the compiled trim problems -----------------------------------------------------------------


@dataclass(frozen=True)
class _Problem:
    unknowns: tuple[str, ...]
    equations: tuple[str, ...]
    scalar: Any  # (z..., conditions..., parameters...) -> (residual, jacobian)
    batched: Any
    state: Any  # compiled state of (z..., conditions...)
    outputs: Any  # CL, CD, rho, g, mach of (state, controls, parameters)
    scalar_state: Any  # the same two on the math module, for one trim point
    scalar_outputs: Any


def _state_expressions(z: dict, condition: dict):
    """The state of a steady turn (about the vertical) or pull-up, from the unknowns."""
    V, h = condition["V"], condition["h"]
    alpha, beta, phi, theta = z["alpha"], z["beta"], z["phi"], z["theta"]
    turn, pitch = condition["turn_rate"], condition["pitch_rate"]
    u = V * sp.cos(alpha) * sp.cos(beta)
    v = V * sp.sin(beta)
    w = V * sp.sin(alpha) * sp.cos(beta)
    p = -turn * sp.sin(theta)
    q = turn * sp.sin(phi) * sp.cos(theta) + pitch * sp.cos(phi)
    r = turn * sp.cos(phi) * sp.cos(theta) - pitch * sp.sin(phi)
    return [0, 0, -h, u, v, w, 0, theta, phi, p, q, r]


def _problem(model: AircraftModel, longitudinal: bool) -> _Problem:
    """The compiled trim problem, cached with the model's other compiled functions."""
    key = ("trim", longitudinal)
    if key not in model._compiled:
        model._compiled[key] = _compile_problem(model, longitudinal)
    return model._compiled[key]


def _compile_problem(model: AircraftModel, longitudinal: bool) -> _Problem:
    unknowns = _LONGITUDINAL if longitudinal else UNKNOWNS
    equations = _LONGITUDINAL_EQUATIONS if longitudinal else EQUATIONS
    z = {name: sp.Symbol(f"trim_{name}", real=True) for name in UNKNOWNS}
    condition = {name: sp.Symbol(f"trim_{name}", real=True) for name in _CONDITIONS}
    if longitudinal:
        for name in ("beta", "phi", "delta_a", "delta_r"):
            z[name] = sp.Integer(0)
    state = _state_expressions(z, condition)

    @cache
    def build() -> tuple:  # the residual, built only if no program of it is on disk (once)
        controls = [z[name] for name in CONTROLS]
        substitution = dict(zip(model.states, state, strict=True))
        substitution.update(zip(model.inputs, controls, strict=True))
        rhs = model.rhs.xreplace(substitution)
        residual = {
            "u_dot": rhs[3], "v_dot": rhs[4], "w_dot": rhs[5],
            "p_dot": rhs[9], "q_dot": rhs[10], "r_dot": rhs[11],
            "climb": -rhs[2] - condition["V"] * sp.sin(condition["gamma"]),
        }  # fmt: skip
        arguments = (*(z[n] for n in unknowns), *condition.values(), *model.parameters)
        return [residual[n] for n in equations], arguments, [z[n] for n in unknowns]

    key = f"trim {model.structure!r} longitudinal={longitudinal}"
    scalar = cached_function(build, key, module="math", name="trim_residual", jit=True)
    batched = cached_function(build, key, module="numpy", name="trim_residual")
    state_function = lambdify((*(z[n] for n in unknowns), *condition.values()), state, "numpy")
    names = ("CL", "CD", "rho", "g", "mach")
    outputs = model.output_function(names)
    scalar_state = lambdify((*(z[n] for n in unknowns), *condition.values()), state, "math")
    scalar_outputs = cached_function(
        lambda: ([model.outputs[name] for name in names],
                 (*model.states, *model.inputs, *model.parameters), None),
        f"trim outputs {model.structure!r}", module="math", name="trim_outputs", jit=True,
    )  # fmt: skip
    return _Problem(unknowns, equations, scalar, batched, state_function, outputs, scalar_state,
                    scalar_outputs)  # fmt: skip


# --- the arguments --------------------------------------------------------------------------------

_AIRSPEED = Real("an airspeed in m/s", low=0.0, open_low=True, finite=True, example=150.0)
_HEIGHT = Real("a height in metres", low=-5000.0, high=86000.0, example=0.0)
_DENSITY = Real("an air density in kg/m^3", low=0.0, open_low=True, finite=True, example=1.225)
_GRAVITY = Real("an acceleration of gravity in m/s^2", low=0.0, open_low=True, finite=True,
                example=9.80665)  # fmt: skip
_PATH_ANGLE = Real(
    "a flight-path angle in (-pi/2, pi/2) rad",
    low=-math.pi / 2,
    high=math.pi / 2,
    open_low=True,
    open_high=True,
    finite=True,
    example=0.0,
)
_RATE = Real("a rate in rad/s", finite=True, example=0.0)
_ANGLE = Real("an angle in radians", finite=True, array=False, example=0.0)
_LOAD = Real("a load factor", finite=True, example=1.0)


@accepts(
    aircraft=Instance(
        (Aircraft, AircraftModel), "an Aircraft with flight data or its flight_model()"
    ),
    V=_AIRSPEED,
    h=Optional(_HEIGHT),
    rho=Optional(_DENSITY),
    g=Optional(_GRAVITY),
    gamma=_PATH_ANGLE,
    turn_rate=_RATE,
    beta=Optional(_ANGLE),
    bank=Optional(_ANGLE),
    delta_a=Optional(_ANGLE),
    delta_r=Optional(_ANGLE),
    load_factor=Optional(_LOAD),
    engine_out=Optional(Integer("an engine index", low=0)),
    method=Choice("full", "simplified"),
    symbolic="is numeric (Newton's method): trim numbers, then linearise symbolically",
)
def trim(
    aircraft: Aircraft | AircraftModel,
    *,
    V: Any,
    h: Any = None,
    rho: Any = None,
    g: Any = None,
    gamma: Any = 0.0,
    turn_rate: Any = 0.0,
    beta: Any = None,
    bank: Any = None,
    delta_a: Any = None,
    delta_r: Any = None,
    load_factor: Any = None,
    engine_out: int | None = None,
    method: str = "full",
) -> TrimResult:
    """Trim the aircraft in a steady flight condition (see the module docstring).

    Parameters
    ----------
    aircraft : Aircraft or AircraftModel
        An aircraft with flight data (its default :func:`~mecvoo.flight_model.flight_model`
        is used: ISA, constant gravity) or a model built with other options.
    V : float or array
        True airspeed [m/s].
    h : float or array, optional
        Height [m] (default 0, or the height of the aircraft's data condition); the density
        follows the model's atmosphere unless ``rho`` is given.
    rho : float, optional
        Air density [kg/m^3], overriding the atmosphere (a constant-density model is used).
    g : float, optional
        Acceleration of gravity [m/s^2] (default: the aircraft's or 9.80665).
    gamma : float or array
        Flight-path angle [rad], positive climbing.
    turn_rate : float or array
        Rate of turn about the vertical [rad/s], positive to the right.
    beta, bank, delta_a, delta_r : float, optional
        At most one: the lateral unknown fixed to a value [rad] (default ``beta = 0``).
    load_factor : float, optional
        Load factor n [dimensionless] of a pull-up (> 1) or push-over (< 1) with the wings
        level: the pitch rate is ``q = g (n - cos(gamma)) / V``.
    engine_out : int, optional
        Index of a failed engine (in ``aircraft.propulsion.engines``): the others share the
        thrust.
    method : {"full", "simplified"}
        ``"full"``: the nonlinear equations solved by Newton's method, with the control,
        thrust and angle-of-attack limits checked; ``"simplified"``: the course's simplified
        study (UnB FGA0045, lecture 12: small angles; see the module docstring).

    Returns
    -------
    TrimResult
        The trimmed state (SI units, angles [rad]), controls (surfaces [rad], thrust [N])
        and parameters; arrays of the conditions' broadcast shape for a batch.

    Raises
    ------
    TrimError
        When Newton's method does not converge, or the trim needs more than a control's travel,
        the thrust available, or an angle of attack beyond ``limits.alpha_max``; the error's
        ``closest`` is the closest point found.
    """
    fixed = {k: v for k, v in (("beta", beta), ("bank", bank), ("delta_a", delta_a),
                               ("delta_r", delta_r)) if v is not None}  # fmt: skip
    if len(fixed) > 1:
        raise ValueError(f"give at most one of beta, bank, delta_a, delta_r (the lateral "
                         f"unknown to fix), got {', '.join(fixed)}")  # fmt: skip
    model = aircraft if isinstance(aircraft, AircraftModel) else None
    if rho is not None:
        if model is not None and model.atmosphere != "constant":
            raise ValueError(
                "rho: the model's atmosphere gives the density; build it with "
                "flight_model(aircraft, atmosphere='constant') to fix rho"
            )
        model = model or flight_model(aircraft, atmosphere="constant")
    model = model or flight_model(aircraft)
    data = model.aircraft
    if h is None:
        h = data.condition.h if data.condition.h is not None else 0.0
    if load_factor is not None and _any(np.asarray(turn_rate) != 0):
        raise ValueError("load_factor (a wings-level pull-up) cannot be combined with turn_rate")
    fixed_name, fixed_value = next(iter(fixed.items())) if fixed else ("beta", 0.0)
    if fixed_name == "bank":
        fixed_name = "phi"
    parameters = _parameters(model, V, h, rho, g, engine_out)
    g_value = parameters[model.parameter_names.index("g")] if "g" in model.parameter_names else None
    pitch_rate = 0.0
    if load_factor is not None:
        g_pull = g_value if g_value is not None else _model_gravity(model, h)
        pitch_rate = g_pull * (load_factor - np.cos(gamma)) / V
    symmetric = (
        fixed_name == "beta" and fixed_value == 0 and not _any(np.asarray(turn_rate) != 0)
        and engine_out is None and _symmetric_engines(data)
    )  # fmt: skip
    conditions = (V, h, gamma, turn_rate, pitch_rate)
    batch = _batch_shape(*conditions)
    if method == "simplified":
        result = _simplified(model, conditions, parameters, fixed_name, fixed_value, load_factor)
    elif batch:
        result = _batch(model, conditions, parameters, symmetric, fixed_name, fixed_value, batch)
    else:
        result = _newton(model, conditions, parameters, symmetric, fixed_name, fixed_value)
    if method == "full":
        _check_limits(result)
    return result


def _batch_shape(*values) -> tuple[int, ...]:
    """The broadcast shape of the conditions; () at once for Python floats (one trim)."""
    if all(type(value) is float for value in values):
        return ()
    return np.broadcast_shapes(*(np.shape(value) for value in values))


def _any(condition) -> bool:
    """``numpy.any`` without its dispatch for the one boolean of a single trim."""
    return bool(condition.any()) if isinstance(condition, np.ndarray) else bool(condition)


def _model_gravity(model: AircraftModel, h):
    from mecvoo.earth import COURSE_EARTH

    return COURSE_EARTH.GM / (COURSE_EARTH.a + h) ** 2


def _symmetric_engines(aircraft: Aircraft) -> bool:
    engines = aircraft.propulsion.engines
    moment = sum(engine.share * engine.y for engine in engines)
    return abs(moment) <= 1e-12 * max(1.0, max(abs(e.y) for e in engines))


def _parameters(model: AircraftModel, V, h, rho, g, engine_out) -> np.ndarray:
    """The model's parameters at the trim: thrust law referred to (V, rho), an engine out."""
    names = model.parameter_names
    values = model.default_parameters.copy()
    batch = _batch_shape(V, h)
    if batch:
        values = np.broadcast_to(
            values.reshape(-1, *([1] * len(batch))), (len(values), *batch)
        ).copy()
    if rho is None:
        rho = isa(h).density if model.atmosphere == "isa" else _troposphere_density(h)
    values[names.index("V_e")] = V
    values[names.index("rho_e")] = rho
    if model.atmosphere == "constant":
        values[names.index("rho")] = rho
        values[names.index("a")] = isa(h).speed_of_sound if np.all(np.abs(h) <= 86000) else 340.294
    if g is not None:
        if "g" not in names:
            raise ValueError("g: this model's gravity is the inverse-square law of the height")
        values[names.index("g")] = g
    if engine_out is not None:
        engines = model.aircraft.propulsion.engines
        if engine_out >= len(engines):
            raise ValueError(
                f"engine_out must be an engine index below {len(engines)}, got {engine_out}"
            )
        if len(engines) == 1:
            raise ValueError("engine_out: this aircraft has one engine (or one thrust line)")
        working = sum(e.share for k, e in enumerate(engines) if k != engine_out)
        for k, engine in enumerate(engines):
            values[names.index(f"share_{k}")] = 0.0 if k == engine_out else engine.share / working
    return values


def _troposphere_density(h):
    from mecvoo.atmosphere import troposphere

    return troposphere(h).density


def _initial_guess(model: AircraftModel, conditions, parameters, unknowns) -> np.ndarray:
    """Small-angle longitudinal estimate: lift equals weight, pitching moment zero."""
    V, _, gamma, turn_rate, _ = conditions
    ns = namespace(V, gamma, turn_rate)
    if ns is MATH:
        parameters = parameters.tolist()
    values = dict(zip(model.parameter_names, parameters, strict=True))
    rho = values["rho_e"]
    g = values.get("g", 9.80665)
    Q = 0.5 * rho * V**2
    weight = values["m"] * g
    n = ns.sqrt(1 + (V * turn_rate / g) ** 2)
    CL = n * weight * ns.cos(gamma) / (Q * values["S"])
    lift_slope = ns.where(values["CL_alpha"] > 0, values["CL_alpha"], 5.0)
    alpha = _clip(ns, (CL - values["CL0"]) / lift_slope, 0.3)
    Cm_de = values["Cm_de"]
    moment = -(values["Cm0"] + values["Cm_alpha"] * alpha) / ns.where(Cm_de != 0, Cm_de, 1.0)
    delta_e = ns.where(Cm_de != 0, _clip(ns, moment, 0.5), 0.0)
    CD = values["CD0"] + values["k"] * CL**2 + values["CD_alpha"] * alpha
    thrust = Q * values["S"] * CD + weight * ns.sin(gamma)
    bank = ns.atan(V * turn_rate / g)
    guess = {"alpha": alpha, "beta": 0.0, "phi": bank, "theta": alpha + gamma,
             "delta_e": delta_e, "delta_a": 0.0, "delta_r": 0.0, "thrust": thrust}  # fmt: skip
    if ns is MATH:
        return np.array([float(guess[name]) for name in unknowns])
    return np.array(
        [np.broadcast_to(guess[name], np.shape(V)) * 1.0 for name in unknowns], dtype=float
    )


def _clip(ns, value, limit: float):
    """``value`` clipped to ``[-limit, limit]`` (NaN stays NaN)."""
    return ns.where(value < -limit, -limit, ns.where(value > limit, limit, value))


def _newton(model, conditions, parameters, symmetric, fixed_name, fixed_value) -> TrimResult:
    problem = _problem(model, symmetric)
    unknowns = problem.unknowns
    free = np.array([k for k, name in enumerate(unknowns) if name != fixed_name])
    z = _initial_guess(model, conditions, parameters, unknowns)
    if fixed_name in unknowns:
        z[unknowns.index(fixed_name)] = fixed_value
    conditions = [float(c) for c in conditions]  # the compiled residual takes floats
    scales = _scales(problem.equations, conditions[0])
    P = parameters.tolist()
    step_scale = np.ones(len(free))
    free_list = free.tolist()
    thrust = unknowns.index("thrust") if "thrust" in unknowns else None
    thrust_step = free_list.index(thrust) if thrust in free_list else None

    def evaluate(z):
        residual, jacobian = problem.scalar(*z.tolist(), *conditions, *P)
        residual = np.asarray(residual) / scales
        return residual, np.asarray(jacobian)[:, free] / scales[:, None]

    residual, jacobian = evaluate(z)
    norm = math.sqrt(residual @ residual)
    best = (norm, z.copy(), residual * scales)
    iterations = 0
    while iterations < MAX_ITERATIONS:
        iterations += 1
        step = _solve(jacobian, -residual)
        factor = 1.0
        for _ in range(30):
            trial = z.copy()
            trial[free] += factor * step
            trial_residual, trial_jacobian = evaluate(trial)
            trial_norm = math.sqrt(trial_residual @ trial_residual)
            if trial_norm < norm or trial_norm < 1e-14:  # NaN fails both
                break
            factor /= 2
        else:
            break
        z, residual, jacobian, norm = trial, trial_residual, trial_jacobian, trial_norm
        if norm < best[0]:
            best = (norm, z.copy(), residual * scales)
        if thrust_step is not None:  # the thrust's step relative to the thrust itself
            step_scale[thrust_step] = max(1.0, abs(z[thrust]))
        if norm < 1e-15 or (np.abs(factor * step) / step_scale).max() < TOLERANCE:
            break
    result = _result(model, problem, best[1], conditions, parameters, fixed_name, iterations,
                     residual=best[2])  # fmt: skip
    if not best[0] < 1e-9:
        raise TrimError(
            f"no trim of {model.aircraft.name} at V = {float(conditions[0]):g} m/s, "
            f"h = {float(conditions[1]):g} m: Newton's method stopped {best[0]:.2e} from steady "
            f"flight after {iterations} iterations (no real solution nearby)",
            "no solution",
            result,
        )
    return result


def _solve(matrix: np.ndarray, rhs: np.ndarray) -> np.ndarray:
    """``numpy.linalg.solve`` of one small system through LAPACK's ``dgesv`` directly (numpy's
    wrapper costs more than the solution of an 8 x 8 system); least squares if singular."""
    global _dgesv
    if _dgesv is None:
        from scipy.linalg.lapack import dgesv as _dgesv
    _, _, solution, info = _dgesv(matrix, rhs)
    if info != 0:  # singular (info > 0); a bad argument (info < 0) cannot happen here
        return np.linalg.lstsq(matrix, rhs, rcond=None)[0]
    return solution


_dgesv = None


def _scales(equations: tuple[str, ...], V) -> np.ndarray:
    """Residuals in comparable units: accelerations over g, rates as they are, climb over V."""
    if type(V) is not float:  # one trim: floats; a batch: one row of the batch's shape each
        V = np.asarray(V, dtype=float)
    ones = 1.0 if type(V) is float else np.ones_like(V)
    rows = [
        9.80665 * ones if name in ("u_dot", "v_dot", "w_dot") else (V if name == "climb" else ones)
        for name in equations
    ]
    return np.array(rows)


def _batch(model, conditions, parameters, symmetric, fixed_name, fixed_value, batch) -> TrimResult:
    problem = _problem(model, symmetric)
    unknowns = problem.unknowns
    conditions = tuple(
        np.broadcast_to(np.asarray(c, dtype=float), batch).ravel() for c in conditions
    )
    P = [np.broadcast_to(p, batch).ravel() for p in parameters]
    count = conditions[0].size
    free = [k for k, name in enumerate(unknowns) if name != fixed_name]
    z = _initial_guess(model, conditions, np.array(P), unknowns).reshape(len(unknowns), count)
    if fixed_name in unknowns:
        z[unknowns.index(fixed_name)] = fixed_value
    scale = _scales(problem.equations, conditions[0])
    active = np.ones(count, dtype=bool)
    iterations = np.zeros(count, dtype=int)

    def evaluate(z, where):
        residual, jacobian = problem.batched(*z[:, where], *(c[where] for c in conditions),
                                             *(p[where] for p in P))  # fmt: skip
        n = where.sum()
        r = np.stack([np.broadcast_to(value, n) for value in residual]) / scale[:, where]
        J = np.stack([np.stack([np.broadcast_to(entry, n) for entry in row]) for row in jacobian])
        return r, J[:, free] / scale[:, None, where]

    residual, jacobian = evaluate(z, active)
    norm = np.linalg.norm(residual, axis=0)
    for _ in range(MAX_ITERATIONS):
        if not active.any():
            break
        index = np.flatnonzero(active)
        A = np.moveaxis(jacobian, -1, 0)
        step = np.linalg.solve(A, -residual.T[..., None])[..., 0].T
        factor = np.ones(index.size)
        trial = z[:, index].copy()
        for _ in range(20):
            trial = z[:, index].copy()
            trial[free] += factor * step
            where = np.zeros(count, dtype=bool)
            where[index] = True
            full = z.copy()
            full[:, index] = trial
            trial_residual, trial_jacobian = evaluate(full, where)
            trial_norm = np.linalg.norm(trial_residual, axis=0)
            worse = ~(trial_norm < norm) & ~(trial_norm < 1e-14)
            if not worse.any():
                break
            factor = np.where(worse, factor / 2, factor)
        z[:, index] = trial
        iterations[index] += 1
        converged = (np.max(np.abs(factor * step), axis=0) < TOLERANCE) | (trial_norm < 1e-15)
        keep = ~converged
        active[index[converged]] = False
        residual, jacobian, norm = (
            trial_residual[:, keep],
            trial_jacobian[..., keep],
            trial_norm[keep],
        )
    result = _result(model, problem, z, conditions, np.array(P), fixed_name, iterations, batch)
    return result


def _result(
    model, problem, z, conditions, parameters, fixed_name, iterations, batch=(), residual=None
) -> TrimResult:
    """The TrimResult of the unknowns ``z`` (one point, or arrays over ``batch``)."""
    values = dict(zip(problem.unknowns, z, strict=True))
    P = np.asarray(parameters)
    named = dict(zip(model.parameter_names, P, strict=True))
    if batch or np.ndim(z[0]):
        zero = np.zeros(np.shape(z[0]))
        full = {name: values.get(name, zero) * 1.0 for name in UNKNOWNS}
        state = np.array([np.broadcast_to(s, zero.shape) * 1.0
                          for s in problem.state(*z, *conditions)])  # fmt: skip
        controls = np.array([full[name] for name in CONTROLS], dtype=float)
        if residual is None:
            residual = problem.batched(*z, *conditions, *P)[0]
        residual = np.array([np.broadcast_to(r, zero.shape) * 1.0 for r in residual])
        outputs = [np.broadcast_to(v, zero.shape) * 1.0
                   for v in problem.outputs(*state, *controls, *P)]  # fmt: skip
    else:
        full = {name: float(values.get(name, 0.0)) for name in UNKNOWNS}
        state = np.array(problem.scalar_state(*z, *conditions), dtype=float)
        controls = np.array([full[name] for name in CONTROLS])
        if residual is None:
            scalars = (float(v) for v in (*z, *conditions, *P))
            residual = problem.scalar(*scalars)[0]
        residual = np.array(residual, dtype=float)
        outputs = problem.scalar_outputs(*state, *controls, *P)
    CL, CD, rho, g, mach = outputs
    V = conditions[0]
    load_factor = 0.5 * rho * V**2 * named["S"] * CL / (named["m"] * g)
    shape = batch

    def out(value):
        if not shape:
            return float(value)
        return np.asarray(value, dtype=float).reshape(shape)

    return TrimResult(
        V=out(V), h=out(conditions[1]), rho=out(rho), g=out(g), gamma=out(conditions[2]),
        turn_rate=out(conditions[3]),
        **{name: out(full[name]) for name in UNKNOWNS},
        CL=out(CL), CD=out(CD), load_factor=out(load_factor), mach=out(mach),
        state=state.reshape((len(state), *shape)), controls=controls.reshape((4, *shape)),
        parameters=P.reshape((len(P), *shape)) if shape else P,
        residual=residual.reshape((len(residual), *shape)),
        method="full", fixed=f"{'bank' if fixed_name == 'phi' else fixed_name} fixed",
        iterations=np.asarray(iterations).reshape(shape) if shape else iterations, model=model,
    )  # fmt: skip


def _check_limits(result: TrimResult) -> None:
    """A ``TrimError`` if the trim needs more than a control's travel, the stall or the thrust."""
    data = result.model.aircraft
    problems = []
    for name in ("delta_e", "delta_a", "delta_r"):
        travel = getattr(data.limits, name)
        value = getattr(result, name)
        if travel is not None and _any((value < travel[0]) | (value > travel[1])):
            low, high = np.degrees(travel)
            value = np.asarray(value)
            worst = np.degrees(value.flat[np.argmax(np.abs(value))])
            problems.append(
                (
                    "control limit",
                    f"{name} = {worst:.3g} deg is beyond its travel [{low:g}, {high:g}] deg",
                )
            )
    alpha_max = data.limits.alpha_max
    if alpha_max is not None and _any(np.asarray(result.alpha) > alpha_max):
        worst = np.degrees(np.max(result.alpha))
        problems.append(
            (
                "stall",
                f"alpha = {worst:.3g} deg is beyond alpha_max = {np.degrees(alpha_max):g} deg",
            )
        )
    thrust = np.asarray(result.thrust)
    available = _thrust_available(result)
    if _any(thrust < 0):
        problems.append(("thrust limit", f"the trim needs a negative thrust, {thrust.min():.6g} N"))
    elif available is not None and _any(thrust > available):
        worst = np.argmax(thrust - available)
        problems.append(
            (
                "thrust limit",
                f"the trim needs {thrust.flat[worst]:.6g} N of thrust; "
                f"{np.broadcast_to(available, thrust.shape).flat[worst]:.6g} N are available "
                f"there (max_thrust {data.propulsion.max_thrust:g} N at the reference condition)",
            )
        )
    if problems:
        reason, message = problems[0]
        raise TrimError(f"no trim of {data.name}: {message}", reason, result)


def _thrust_available(result: TrimResult):
    """The largest thrust at the trim's speed and density [N]: ``max_thrust`` (given at the
    aircraft's reference condition ``V_e, rho_e``) through the thrust law
    ``(V / V_e)^n_V (rho / rho_e)^n_rho``; None if the aircraft gives no ``max_thrust``."""
    model = result.model
    propulsion = model.aircraft.propulsion
    if propulsion.max_thrust is None:
        return None
    names, defaults = model.parameter_names, model.default_parameters
    V_e, rho_e = defaults[names.index("V_e")], defaults[names.index("rho_e")]
    return (
        propulsion.max_thrust
        * (np.asarray(result.V) / V_e) ** propulsion.n_V
        * (np.asarray(result.rho) / rho_e) ** propulsion.n_rho
    )


def _simplified(model, conditions, parameters, fixed_name, fixed_value, load_factor) -> TrimResult:
    V, h, gamma, turn_rate, pitch_rate = (np.asarray(c, dtype=float) for c in conditions)
    data = model.aircraft
    c = dict(zip(model.parameter_names, parameters, strict=True))
    aero = data.aerodynamics
    rho = c["rho_e"]
    g = c["g"] if "g" in c else _model_gravity(model, h)
    Q = 0.5 * rho * V**2
    QS = Q * c["S"]
    weight = c["m"] * g
    chord = c["c"]
    long_scale = chord / (2 * V) if aero.rate_reference == "c/2V" else chord / V
    lat_scale = c["b"] / (2 * V) if aero.rate_reference == "c/2V" else chord / V
    assumptions = ["small angles: sin(gamma) = gamma, cos = 1; F sin(alpha + alpha_F) neglected"]
    bank = np.arctan(V * turn_rate / g)
    n = 1 / np.cos(bank) if load_factor is None else load_factor
    q = turn_rate * np.sin(bank) + pitch_rate
    r = turn_rate * np.cos(bank)
    lift = n * weight / QS if load_factor is None else load_factor * weight / QS
    lift = lift if turn_rate.any() or load_factor is not None else weight / QS
    # lift and pitching moment: [CL_alpha CL_de; Cm_alpha Cm_de] [alpha; de] = [lift; moment],
    # by Cramer's rule so that arrays of conditions (and their parameters) solve alike
    lift_rhs = lift - c["CL0"]
    moment_rhs = -(c["Cm0"] + c["Cm_q"] * q * long_scale)
    determinant = c["CL_alpha"] * c["Cm_de"] - c["CL_de"] * c["Cm_alpha"]
    alpha = (lift_rhs * c["Cm_de"] - c["CL_de"] * moment_rhs) / determinant
    delta_e = (c["CL_alpha"] * moment_rhs - c["Cm_alpha"] * lift_rhs) / determinant
    CL = c["CL0"] + c["CL_alpha"] * alpha + c["CL_de"] * delta_e
    CD = c["CD0"] + c["k"] * CL**2 + c["CD_alpha"] * alpha + c["CD_de"] * delta_e
    thrust = QS * CD + weight * gamma
    beta = np.zeros_like(V)
    delta_a = np.zeros_like(V)
    delta_r = np.zeros_like(V)
    phi = bank
    if fixed_name == "beta" and fixed_value != 0:  # the course's steady sideslip
        beta = beta + fixed_value
        delta_a = -c["Cl_beta"] * beta / c["Cl_da"]
        delta_r = -c["Cn_beta"] * beta / c["Cn_dr"]
        phi = -QS * (c["CY_beta"] * beta + c["CY_dr"] * delta_r) / weight
        assumptions.append("steady sideslip: Cl_dr, Cn_da, CY_da dropped; sin(phi) = phi")
    elif turn_rate.any():
        r_hat = r * lat_scale
        delta_r = -c["Cn_r"] * r_hat / c["Cn_dr"]
        delta_a = -c["Cl_r"] * r_hat / c["Cl_da"]
        assumptions.append("level coordinated turn: n = 1/cos(phi), p = 0; Cl_dr, Cn_da dropped")
    elif fixed_name != "beta":
        raise ValueError(f"{fixed_name}: the simplified study fixes beta (a sideslip) or a turn")
    theta = alpha + gamma
    z = {"alpha": alpha, "beta": beta, "phi": phi, "theta": theta, "delta_e": delta_e,
         "delta_a": delta_a, "delta_r": delta_r, "thrust": thrust}  # fmt: skip
    problem = _problem(model, False)
    conditions = (V, h, gamma, turn_rate, pitch_rate)
    batch = np.broadcast_shapes(*(np.shape(value) for value in conditions))
    conditions = tuple(np.broadcast_to(value, batch) for value in conditions)
    values = np.array([np.broadcast_to(z[name], batch) for name in problem.unknowns], dtype=float)
    iterations = np.zeros(batch, dtype=int) if batch else 0
    full = _result(model, problem, values, conditions, parameters, fixed_name, iterations, batch)
    simplified = {"CL": CL, "CD": CD}
    simplified = {k: float(v) if np.ndim(v) == 0 else v for k, v in simplified.items()}
    return replace(full, method="simplified", assumptions=tuple(assumptions), **simplified)
