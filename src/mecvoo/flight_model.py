"""The aircraft's equations of motion: derived from its data, shown, compiled once, flown.

:func:`flight_model` turns an :class:`~mecvoo.aircraft.Aircraft` with flight data into the
6-DOF equations of :func:`mecvoo.dynamics.rigid_body` (flat Earth, 3-2-1 Euler angles; states
``x_n, y_n, z_n, u, v, w, psi, theta, phi, p, q, r``) with the aerodynamic, propulsive and
gravitational forces written out; the controls are ``delta_e, delta_a, delta_r`` [rad] and
``thrust`` [N]. Every datum (mass, inertia, reference geometry, coefficients, thrust law) is a
symbol of the model, so the equations display with their names and a Monte Carlo study can
disperse any of them; ``model.default_parameters`` holds the aircraft's values.

Aerodynamics (Etkin & Reid [1]_ ch. 4-5; Stevens, Lewis & Johnson [2]_ section 2.3), with
``V = |(u, v, w)|``, ``alpha = atan2(w, u)``, ``beta = asin(v / V)``, ``Q = rho V^2 / 2``::

    CL = CL0 + CL_alpha alpha + CL_q q^ + CL_alphadot alphadot^ + CL_de delta_e + CL_M dM
    CD = CD0 + k (CL0 + CL_alpha alpha + CL_de delta_e + CL_M dM)^2
             + CD_alpha alpha + CD_de delta_e + CD_M dM
    Cm = Cm0 + Cm_alpha alpha + Cm_q q^ + Cm_alphadot alphadot^ + Cm_de delta_e + Cm_M dM
    CY = CY_beta beta + CY_p p^ + CY_r r^ + CY_da delta_a + CY_dr delta_r    (Cl, Cn likewise)

The polar uses the lift of angle of attack and elevator (not the rate terms). Drag, side force
and lift act in wind axes (drag ``Q S CD`` against the relative wind, side force ``Q S CY``
along the wind y axis, lift ``Q S CL`` normal to both: Etkin & Reid [1]_ section 4.2), turned
to body axes by ``C_body_from_wind(alpha, beta)``, so that a sideslip costs no thrust through
the side force; the rolling and yawing moments and the rates ``p, r`` are in the file's
``axes``. Nondimensional
rates follow its ``rate_reference`` (:mod:`mecvoo.flight_data`): ``q^ = q c/(2V)``,
``p^ = p b/(2V)`` (Etkin) or ``q l/V``, ``p l/V`` with moments referred to ``l`` (the course).
The ``alpha_dot`` terms make the force equations implicit; since they are linear in
``alpha_dot = (u w_dot - w u_dot) / (u^2 + w^2)``, the model solves them exactly for the
state derivatives.

Thrust ``F = thrust (V / V_e)^n_V (rho / rho_e)^n_rho`` (the course's law; ``V_e, rho_e`` are
parameters, set to the trim condition by :func:`mecvoo.trim.trim`, so ``thrust`` is the trim
thrust) acts along a line at ``alpha_F`` to body x, shared by the engines at their positions.

Atmosphere: ``"isa"`` (the 1976 standard, :func:`mecvoo.atmosphere.isa_expressions`),
``"troposphere"`` (the course's one-layer formula, :func:`mecvoo.atmosphere.troposphere`) or
``"constant"`` (a parameter ``rho``); gravity ``"constant"`` (``g``) or ``"inverse_square"``
(``g = mu / (R + h)^2``, the course's law with ``mu`` and ``R`` parameters).

References
----------
.. [1] B. Etkin and L. D. Reid, *Dynamics of Flight: Stability and Control*, 3rd ed., Wiley
   (1996).
.. [2] B. L. Stevens, F. L. Lewis and E. N. Johnson, *Aircraft Control and Simulation*, 3rd
   ed., Wiley (2016).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from functools import cached_property, lru_cache
from typing import Any

import numpy as np
import sympy as sp

from mecvoo._backend import Choice, Instance, accepts
from mecvoo._codegen import cached_function, lambdify
from mecvoo.aircraft import Aircraft
from mecvoo.atmosphere import isa, isa_expressions, troposphere
from mecvoo.dynamics import CompiledModel, rigid_body
from mecvoo.earth import COURSE_EARTH
from mecvoo.flight_data import COEFFICIENTS

__all__ = ["CONTROLS", "AircraftModel", "flight_model"]

#: The controls of every aircraft model, in order: elevator, aileron, rudder [rad], thrust [N].
CONTROLS = ("delta_e", "delta_a", "delta_r", "thrust")

_MASS = ("m", "Ixx", "Iyy", "Izz", "Ixy", "Ixz", "Iyz")


@dataclass(frozen=True, eq=False)
class AircraftModel:
    """Symbolic equations of motion of an aircraft, ``x_dot = f(x, controls, parameters)``.

    Attributes
    ----------
    aircraft : the Aircraft the model was derived from
    states, inputs, parameters : tuples of sympy symbols (``inputs`` are the controls)
    rhs : sympy Matrix of the state derivatives
    outputs : dict of named sympy expressions of the state (airspeed, angles of attack and
        sideslip, lift and drag coefficients, dynamic pressure, density, ...)
    default_parameters : the aircraft's parameter values, in the order of ``parameters``
    """

    name: str
    aircraft: Aircraft
    atmosphere: str
    gravity: str
    states: tuple
    inputs: tuple
    parameters: tuple
    rhs: sp.Matrix
    outputs: dict
    default_parameters: np.ndarray
    engine_count: int
    #: what the equations depend on besides the data: axes, rate reference, atmosphere,
    #: gravity, number of engines, Mach terms (models of one structure share their programs)
    structure: tuple = ()
    #: compiled functions, shared by every model of the same structure (same equations)
    _compiled: dict = field(default_factory=dict, repr=False)

    @cached_property
    def state_names(self) -> tuple[str, ...]:
        return tuple(str(symbol) for symbol in self.states)

    @cached_property
    def parameter_names(self) -> tuple[str, ...]:
        return tuple(str(symbol) for symbol in self.parameters)

    @property
    def control_names(self) -> tuple[str, ...]:
        return CONTROLS

    def parameter_values(self, **changes: Any) -> np.ndarray:
        """The default parameters with some changed by name (``rho=1.0``, ``m=7000``).

        Parameters
        ----------
        **changes
            New values by parameter name, in SI units (``m`` [kg], ``rho`` [kg/m^3] ...).

        Returns
        -------
        numpy.ndarray
            All the parameters, in the order of :attr:`parameter_names` (SI units).
        """
        values = self.default_parameters.copy()
        names = self.parameter_names
        for name, value in changes.items():
            if name not in names:
                raise ValueError(f"no parameter {name!r}; the parameters are {names}")
            values[names.index(name)] = value
        return values

    def equations(self) -> list[sp.Eq]:
        """The state equations, one per state: ``d(state)/dt = ...`` (long: prefer
        :meth:`forces` for display)."""
        return [
            sp.Eq(sp.Symbol(rf"\dot{{{sp.latex(s)}}}"), e)
            for s, e in zip(self.states, self.rhs, strict=True)
        ]

    def forces(self) -> dict[str, sp.Expr]:
        """The forces and moments in body axes (aerodynamics + thrust, without gravity), the
        coefficients and the air data, as the textbook writes them (symbols kept)."""
        return dict(self.outputs)

    def _repr_latex_(self) -> str:
        rows = [
            rf"{sp.latex(sp.Symbol(name))} &= {sp.latex(self.outputs[name])}"
            for name in ("V", "alpha", "beta", "CL", "CD", "CY", "Cl", "Cm", "Cn")
        ]
        return r"$\begin{aligned}" + r" \\ ".join(rows) + r"\end{aligned}$"

    def compile(self) -> CompiledModel:
        """Numeric right-hand side, generated once (cse) and cached on the model."""
        if "model" not in self._compiled:
            arguments = (*self.states, *self.inputs, *self.parameters)
            expressions = tuple(self.rhs)
            scalar = lambdify(arguments, expressions, "math", cse=True)
            batched = lambdify(arguments, expressions, "numpy", cse=True)
            self._compiled["model"] = CompiledModel(self, scalar, batched)
        return self._compiled["model"]

    def jacobian(self) -> tuple[sp.Matrix, sp.Matrix]:
        """Symbolic Jacobians ``(df/dx, df/du)`` of the right-hand side (exact)."""
        if "jacobian" not in self._compiled:
            self._compiled["jacobian"] = (
                self.rhs.jacobian(self.states),
                self.rhs.jacobian(self.inputs),
            )
        return self._compiled["jacobian"]

    def compiled_jacobian(self) -> Callable:
        """``jacobian(state, controls, parameters) -> (A, B)``: the exact Jacobians, compiled once
        (forward differentiation of the common-subexpression program, :mod:`mecvoo._codegen`)."""
        if "compiled_jacobian" not in self._compiled:
            function = cached_function(
                lambda: (list(self.rhs), (*self.states, *self.inputs, *self.parameters),
                         (*self.states, *self.inputs)),
                f"aircraft {self.structure!r}",
                name="aircraft_jacobian",
                jit=True,
            )  # fmt: skip
            n = len(self.states)

            def evaluate(state, controls, parameters):
                _, jacobian = function(*state, *controls, *parameters)
                both = np.array(jacobian, dtype=float)
                return both[:, :n], both[:, n:]

            self._compiled["compiled_jacobian"] = evaluate
        return self._compiled["compiled_jacobian"]

    def output_function(self, names: tuple[str, ...]) -> Callable:
        """``f(state, controls, parameters) -> values`` of named outputs, compiled (numpy).

        Parameters
        ----------
        names : tuple of str
            Keys of :meth:`forces` (``"CL"``, ``"alpha"``, ``"X"`` ...).

        Returns
        -------
        callable
            ``f(state, controls, parameters)``: the list of the outputs' values, in SI units.
        """
        key = ("outputs", names)
        if key not in self._compiled:
            arguments = (*self.states, *self.inputs, *self.parameters)
            expressions = [self.outputs[name] for name in names]
            self._compiled[key] = lambdify(arguments, expressions, "numpy", cse=True)
        return self._compiled[key]


# --- the derivation ----------------------------------------------------------------------------


def _symbols(names: tuple[str, ...]) -> dict[str, sp.Symbol]:
    return {name: sp.Symbol(name, real=True) for name in names}


def _density(atmosphere: str, h, rho_symbol, constants: Mapping):
    """Density and speed of sound as expressions of the height."""
    if atmosphere == "isa":
        state = isa_expressions(h)
        return state.density, state.speed_of_sound
    if atmosphere == "troposphere":
        state = troposphere(h)  # the course's (ICAO) one-layer law, sympy in h
        return state.density, sp.sqrt(1.4 * 287.05287 * state.temperature)
    return rho_symbol, constants["a"]


@lru_cache(maxsize=16)
def _derive(structure: tuple) -> tuple:
    """The symbolic model of one structure (cached): which coefficients exist, the axes, the
    rate reference, the atmosphere, the gravity model and the number of engines."""
    axes, rate_reference, atmosphere, gravity, engines, mach_terms = structure
    body = rigid_body("euler", "flat")
    states, rb_inputs = body.states, body.inputs
    mass = dict(zip(_MASS, body.parameters[:7], strict=True))
    g_symbol = body.parameters[7]
    z_n, u, v, w = states[2:6]
    p, q, r = states[9:]
    controls = _symbols(CONTROLS)
    de, da, dr, thrust = (controls[name] for name in CONTROLS)
    data = _symbols(("S", "c", "b", *COEFFICIENTS, "alpha_F", "n_V", "n_rho", "V_e", "rho_e"))
    extra = {}
    if atmosphere == "constant":
        extra.update(_symbols(("rho", "a")))
    if gravity == "inverse_square":
        extra.update(_symbols(("mu", "R_E")))
    if mach_terms:
        extra.update(_symbols(("M_ref",)))
    engine_symbols = [
        _symbols((f"share_{k}", f"x_{k}", f"y_{k}", f"z_{k}")) for k in range(engines)
    ]
    alpha_dot = sp.Symbol("alpha_dot", real=True)

    h = -z_n
    V = sp.sqrt(u**2 + v**2 + w**2)
    alpha = sp.atan2(w, u)
    beta = sp.asin(v / V)
    rho, sound = _density(atmosphere, h, extra.get("rho"), extra)
    Q = rho * V**2 / 2
    ca, sa = sp.cos(alpha), sp.sin(alpha)
    if axes == "stability":
        p_a, r_a = p * ca + r * sa, r * ca - p * sa
    else:
        p_a, r_a = p, r
    S, c, b = data["S"], data["c"], data["b"]
    if rate_reference == "c/2V":
        long_scale, lat_scale, moment_length = c / (2 * V), b / (2 * V), b
    else:  # the course: rates per l/V and every moment referred to l
        long_scale, lat_scale, moment_length = c / V, c / V, c
    q_hat, ad_hat = q * long_scale, alpha_dot * long_scale
    p_hat, r_hat = p_a * lat_scale, r_a * lat_scale
    d = data
    dM = (V / sound - extra["M_ref"]) if mach_terms else 0
    static_lift = d["CL0"] + d["CL_alpha"] * alpha + d["CL_de"] * de + d["CL_M"] * dM
    CL = static_lift + d["CL_q"] * q_hat + d["CL_alphadot"] * ad_hat
    CD = (d["CD0"] + d["k"] * static_lift**2 + d["CD_alpha"] * alpha + d["CD_de"] * de
          + d["CD_M"] * dM)  # fmt: skip
    Cm = (d["Cm0"] + d["Cm_alpha"] * alpha + d["Cm_q"] * q_hat + d["Cm_alphadot"] * ad_hat
          + d["Cm_de"] * de + d["Cm_M"] * dM)  # fmt: skip

    def lateral(prefix: str):
        return (d[f"{prefix}_beta"] * beta + d[f"{prefix}_p"] * p_hat + d[f"{prefix}_r"] * r_hat
                + d[f"{prefix}_da"] * da + d[f"{prefix}_dr"] * dr)  # fmt: skip

    CY, Cl, Cn = lateral("CY"), lateral("Cl"), lateral("Cn")
    QS = Q * S
    # drag along -V, side force along the wind y axis, lift along -z_w (wind axes): the body
    # components of the wind axes are the columns of C_body_from_wind(alpha, beta)
    cb, sb = sp.cos(beta), sp.sin(beta)
    drag, side, lift = QS * CD, QS * CY, QS * CL
    X_a = -drag * ca * cb - side * ca * sb + lift * sa
    Y_a = -drag * sb + side * cb
    Z_a = -drag * sa * cb - side * sa * sb - lift * ca
    L_a, N_a = QS * moment_length * Cl, QS * moment_length * Cn
    if axes == "stability":
        L_a, N_a = L_a * ca - N_a * sa, L_a * sa + N_a * ca
    M_a = QS * c * Cm
    F = thrust * (V / d["V_e"]) ** d["n_V"] * (rho / d["rho_e"]) ** d["n_rho"]
    fx, fz = F * sp.cos(d["alpha_F"]), -F * sp.sin(d["alpha_F"])
    X_t = Z_t = L_t = M_t = N_t = 0
    for engine in engine_symbols:
        share = engine[next(iter(engine))]
        ex, ey, ez = (engine[name] for name in list(engine)[1:])
        X_t, Z_t = X_t + share * fx, Z_t + share * fz
        L_t += ey * share * fz
        M_t += share * (ez * fx - ex * fz)
        N_t += -ey * share * fx
    applied = {
        rb_inputs[0]: X_a + X_t, rb_inputs[1]: Y_a, rb_inputs[2]: Z_a + Z_t,
        rb_inputs[3]: L_a + L_t, rb_inputs[4]: M_a + M_t, rb_inputs[5]: N_a + N_t,
    }  # fmt: skip
    substitutions = dict(applied)
    if gravity == "inverse_square":
        substitutions[g_symbol] = extra["mu"] / (extra["R_E"] + h) ** 2
    rhs = body.rhs.xreplace(substitutions)
    # alpha_dot = (u w_dot - w u_dot) / (u^2 + w^2) is linear in itself: solve it exactly
    implied = (u * rhs[5] - w * rhs[3]) / (u**2 + w**2)
    free, slope = implied.xreplace({alpha_dot: 0}), sp.diff(implied, alpha_dot)
    solved = free / (1 - slope)
    rhs = rhs.xreplace({alpha_dot: solved})
    outputs = {
        "V": V, "alpha": alpha, "beta": beta, "h": h, "rho": rho, "Q": Q, "mach": V / sound,
        "CL": CL.xreplace({alpha_dot: solved}), "CD": CD, "CY": CY, "Cl": Cl,
        "Cm": Cm.xreplace({alpha_dot: solved}), "Cn": Cn, "thrust_force": F,
        "X": applied[rb_inputs[0]].xreplace({alpha_dot: solved}), "Y": applied[rb_inputs[1]],
        "Z": applied[rb_inputs[2]].xreplace({alpha_dot: solved}), "L": applied[rb_inputs[3]],
        "M": applied[rb_inputs[4]].xreplace({alpha_dot: solved}), "N": applied[rb_inputs[5]],
        "alpha_dot": solved,
        # the forces and moments with alpha_dot left free (for the dimensional derivatives)
        "applied_with_alpha_dot": tuple(applied[symbol] for symbol in rb_inputs),
        "alpha_dot_symbol": alpha_dot,
        "gamma": sp.asin(-body.rhs[2] / V),
        "g": substitutions.get(g_symbol, g_symbol),
    }  # fmt: skip
    parameters = [*mass.values()]
    if gravity == "constant":
        parameters.append(g_symbol)
    parameters += list(data.values()) + list(extra.values())
    for engine in engine_symbols:
        parameters += list(engine.values())
    return states, tuple(controls.values()), tuple(parameters), rhs, outputs, {}


@accepts(
    aircraft=Instance(Aircraft, "an Aircraft with flight data (load_aircraft('airbus_course'))"),
    atmosphere=Choice("isa", "troposphere", "constant"),
    gravity=Choice("constant", "inverse_square"),
)
def flight_model(
    aircraft: Aircraft, atmosphere: str = "isa", gravity: str = "constant"
) -> AircraftModel:
    """The aircraft's 6-DOF equations of motion (see the module docstring).

    Parameters
    ----------
    aircraft : Aircraft
        With ``[mass]``, ``[reference]`` and ``[aerodynamics]`` data.
    atmosphere : {"isa", "troposphere", "constant"}
        The density and speed of sound as functions of the height: the 1976 standard, the
        course's one-layer troposphere, or constants (the parameters ``rho`` and ``a``).
    gravity : {"constant", "inverse_square"}
        The parameter ``g`` [m/s^2], or ``mu / (R_E + h)^2`` (the course's law, with its
        ``mu = 3.986e14 m^3/s^2`` and ``R_E = 6378 km``).

    Returns
    -------
    AircraftModel
        The equations, with states, controls and parameters in SI units (angles [rad]); the
        derivation of each structure is cached: loading another aircraft of the same structure
        only changes ``default_parameters``.
    """
    if not aircraft.flies:
        missing = [name for name, value in (("[mass]", aircraft.mass),
                   ("[reference]", aircraft.reference_geometry),
                   ("[aerodynamics]", aircraft.aerodynamics)) if value is None]  # fmt: skip
        raise ValueError(f"aircraft {aircraft.name!r} has no flight data: {', '.join(missing)} "
                         "missing")  # fmt: skip
    aero = aircraft.aerodynamics
    engines = aircraft.propulsion.engines
    mach_terms = any(aero[name] != 0 for name in ("CL_M", "CD_M", "Cm_M"))
    if mach_terms and aircraft.condition.mach is None:
        raise ValueError(f"aircraft {aircraft.name!r} has Mach derivatives but no "
                         "[condition] mach (the Mach number they are referred to)")  # fmt: skip
    structure = (aero.axes, aero.rate_reference, atmosphere, gravity, len(engines), mach_terms)
    states, controls, parameters, rhs, outputs, compiled = _derive(structure)
    values = _parameter_values(aircraft, parameters, atmosphere, gravity)
    return AircraftModel(
        name=f"{aircraft.name} ({atmosphere} atmosphere, {gravity} gravity)",
        aircraft=aircraft,
        atmosphere=atmosphere,
        gravity=gravity,
        states=states,
        inputs=controls,
        parameters=parameters,
        rhs=rhs,
        outputs=outputs,
        default_parameters=values,
        engine_count=len(engines),
        structure=structure,
        _compiled=compiled,
    )


def _parameter_values(aircraft: Aircraft, parameters: tuple, atmosphere: str, gravity: str):
    mass, ref, aero = aircraft.mass, aircraft.reference_geometry, aircraft.aerodynamics
    prop, condition = aircraft.propulsion, aircraft.condition
    rho_e = condition.rho
    if rho_e is None:
        rho_e = float(isa(condition.h).density) if condition.h is not None else 1.225
    values = {
        "m": mass.m, "Ixx": mass.Ixx, "Iyy": mass.Iyy, "Izz": mass.Izz, "Ixy": mass.Ixy,
        "Ixz": mass.Ixz, "Iyz": mass.Iyz, "g": condition.g or 9.80665,
        "S": ref.S, "c": ref.c, "b": ref.b if ref.b is not None else ref.c,
        "alpha_F": prop.thrust_angle, "n_V": prop.n_V, "n_rho": prop.n_rho,
        "V_e": condition.V or 100.0, "rho_e": rho_e, "rho": rho_e,
        "a": float(isa(condition.h or 0.0).speed_of_sound),
        "mu": COURSE_EARTH.GM, "R_E": COURSE_EARTH.a, "M_ref": condition.mach or 0.0,
    }  # fmt: skip
    values.update({name: aero[name] for name in COEFFICIENTS})
    for k, engine in enumerate(prop.engines):
        values.update({f"share_{k}": engine.share, f"x_{k}": engine.x, f"y_{k}": engine.y,
                       f"z_{k}": engine.z})  # fmt: skip
    return np.array([float(values[str(symbol)]) for symbol in parameters])
