"""Six-degree-of-freedom rigid-body equations of motion: derived, compiled once, simulated.

A model is built symbolically (:func:`rigid_body`), so its equations can be displayed and
differentiated; :meth:`RigidBodyModel.compile` turns them into plain numeric code once (cached),
and :func:`simulate` integrates them with fixed-step RK4 or scipy's ``solve_ivp``, for one body or
a batch of bodies at once (the batch axis is the last one, as everywhere in mecvoo).

Flat, non-rotating Earth (Stevens, Lewis & Johnson, *Aircraft Control and Simulation*, 3rd ed.,
section 1.7, eqs. 1.7-18 to 1.7-23), body axes x forward, y right, z down::

    m (u_dot + q w - r v) = X + m g_x       p_n_dot = C_n_from_b @ (u, v, w)
    m (v_dot + r u - p w) = Y + m g_y       euler_dot = E(euler)^-1 @ (p, q, r)
    m (w_dot + p v - q u) = Z + m g_z       (or q_dot = q * (0, p, q, r) / 2)
    I @ (p_dot, q_dot, r_dot) + (p, q, r) x (I @ (p, q, r)) = (L, M, N)

with ``(g_x, g_y, g_z) = C_b_from_n @ (0, 0, g)``, the external force ``(X, Y, Z)`` and moment
``(L, M, N)`` about the centre of mass in body axes (aerodynamics, thrust: everything but gravity),
and the full inertia tensor ``I = [[Ixx, -Ixy, -Ixz], [-Ixy, Iyy, -Iyz], [-Ixz, -Iyz, Izz]]``
(products of inertia ``Ixy = integral of x y dm`` ...).
"""

from __future__ import annotations

import warnings
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from functools import cached_property, lru_cache
from typing import Any

import numpy as np
import sympy as sp

from mecvoo._backend import (
    ANY,
    NUMPY,
    Choice,
    Custom,
    Integer,
    Real,
    accepts,
    finite_array,
)
from mecvoo._codegen import lambdify
from mecvoo.errors import ValidityWarning
from mecvoo.kinematics import euler_rates_from_body_rates, quat_derivative
from mecvoo.rotations import dcm_from_euler, dcm_from_quat

__all__ = [
    "CompiledModel",
    "RigidBodyModel",
    "Simulation",
    "rigid_body",
    "simulate",
]

_INPUT_NAMES = ("X", "Y", "Z", "L", "M", "N")


@dataclass(frozen=True, eq=False)
class RigidBodyModel:
    """Symbolic equations of motion ``x_dot = f(x, u, parameters)`` of a rigid body.

    Attributes
    ----------
    states, inputs, parameters : tuples of sympy symbols (inputs: body-axis force X, Y, Z and
        moment L, M, N about the centre of mass; parameters: m, Ixx, Iyy, Izz, Ixy, Ixz, Iyz, g)
    state_names : names of the states in order
    rhs : sympy Matrix of the state derivatives
    """

    name: str
    states: tuple
    inputs: tuple
    parameters: tuple
    rhs: sp.Matrix
    attitude: str
    #: gravitational (plus, on the rotating Earth, centrifugal) acceleration in body axes
    _gravity_body: sp.Matrix = field(repr=False)
    #: the angular velocity in ``V_dot = ... - transport x V`` (omega; omega + Earth rate)
    _transport: sp.Matrix = field(repr=False)
    _compiled: dict = field(default_factory=dict, repr=False)

    @cached_property  # printing the symbols costs ~1 ms a simulate call otherwise
    def state_names(self) -> tuple[str, ...]:
        return tuple(str(symbol) for symbol in self.states)

    @cached_property
    def parameter_names(self) -> tuple[str, ...]:
        return tuple(str(symbol) for symbol in self.parameters)

    def equations(self) -> list[sp.Eq]:
        """The equations as the textbook writes them: force and moment equations in body axes
        (``X + m g_x = m (u_dot + q w - r v)`` ...), then the kinematic equations."""
        m, ixx, iyy, izz, ixy, ixz, iyz = self.parameters[:7]
        X, Y, Z, L, M, N = self.inputs
        u, v, w = self.states[3:6]
        p, q, r = self.states[-3:]
        dot = {s: sp.Symbol(rf"\dot{{{sp.latex(s)}}}") for s in self.states}
        gravity = self._gravity_body
        inertia = _inertia(ixx, iyy, izz, ixy, ixz, iyz)
        omega, omega_dot = sp.Matrix([p, q, r]), sp.Matrix([dot[p], dot[q], dot[r]])
        velocity, velocity_dot = sp.Matrix([u, v, w]), sp.Matrix([dot[u], dot[v], dot[w]])
        force_side = m * (velocity_dot + self._transport.cross(velocity))
        moment_side = inertia * omega_dot + omega.cross(inertia * omega)
        equations = [
            sp.Eq(applied + m * gravity[i], force_side[i]) for i, applied in enumerate((X, Y, Z))
        ]
        equations += [
            sp.Eq(applied, sp.expand(moment_side[i])) for i, applied in enumerate((L, M, N))
        ]
        kinematic = [s for s in self.states if s not in (u, v, w, p, q, r)]
        equations += [sp.Eq(dot[s], self.rhs[self.states.index(s)]) for s in kinematic]
        return equations

    def _repr_latex_(self) -> str:
        rows = r" \\ ".join(sp.latex(eq).replace("=", "&=", 1) for eq in self.equations())
        return rf"$\begin{{aligned}} {rows} \end{{aligned}}$"

    def jacobian(self) -> tuple[sp.Matrix, sp.Matrix]:
        """Symbolic Jacobians ``(df/dx, df/du)`` of the right-hand side."""
        return self.rhs.jacobian(self.states), self.rhs.jacobian(self.inputs)

    def compile(self) -> CompiledModel:
        """Numeric right-hand side, generated once with common-subexpression elimination and
        cached on the model (sympy ``lambdify``): a scalar version on the ``math`` module and a
        batched one on numpy."""
        if "model" not in self._compiled:
            arguments = (*self.states, *self.inputs, *self.parameters)
            expressions = tuple(self.rhs)
            scalar = lambdify(arguments, expressions, "math", cse=True)
            batched = lambdify(arguments, expressions, "numpy", cse=True)
            self._compiled["model"] = CompiledModel(self, scalar, batched)
        return self._compiled["model"]


def _inertia(ixx, iyy, izz, ixy, ixz, iyz) -> sp.Matrix:
    return sp.Matrix([[ixx, -ixy, -ixz], [-ixy, iyy, -iyz], [-ixz, -iyz, izz]])


@accepts(attitude=Choice("euler", "quaternion"), earth=Choice("flat", "wgs84"))
@lru_cache(maxsize=8)
def rigid_body(attitude: str = "euler", earth: str = "flat") -> RigidBodyModel:
    """The 6-DOF equations of a rigid body in body axes (built once per combination, cached).

    Parameters
    ----------
    attitude : "euler" (states psi, theta, phi) or "quaternion" (q0..q3)
    earth : "flat" (flat, non-rotating Earth, constant gravity ``g`` along NED down) or "wgs84"
        (rotating WGS 84 Earth; quaternion attitude only, see :func:`_rotating_earth`)

    Returns
    -------
    RigidBodyModel
        Flat Earth: states ``(x_n, y_n, z_n, u, v, w, <attitude>, p, q, r)``, NED position [m],
        body velocity [m/s], attitude of the body in NED [rad], body rates [rad/s]; parameters
        ``(m, Ixx, Iyy, Izz, Ixy, Ixz, Iyz, g)`` [kg, kg m^2, m/s^2].
    """
    if earth == "wgs84":
        if attitude != "quaternion":
            raise ValueError(
                "the rotating-Earth model uses attitude='quaternion' (relative to ECEF)"
            )
        return _rotating_earth()
    position = sp.symbols("x_n y_n z_n", real=True)
    if attitude == "euler":
        angles = sp.symbols("psi theta phi", real=True)
        C_b_from_n = dcm_from_euler(angles, "zyx")
    else:
        angles = sp.symbols("q0:4", real=True)
        C_b_from_n = dcm_from_quat(angles)
    velocity, omega, inputs, parameters = _common_symbols()
    g = sp.Symbol("g", real=True)
    gravity = C_b_from_n * sp.Matrix([0, 0, g])
    if attitude == "euler":
        attitude_dot = euler_rates_from_body_rates(angles, tuple(omega), "zyx")
    else:
        attitude_dot = sp.Matrix(quat_derivative(angles, tuple(omega)))
    rhs = sp.Matrix.vstack(
        C_b_from_n.T * velocity,
        _velocity_rate(velocity, omega, inputs, parameters[0], gravity),
        attitude_dot,
        _rate_rate(omega, inputs, parameters),
    )
    states = (*position, *velocity, *angles, *omega)
    name = f"rigid body, flat Earth, {attitude} attitude"
    return RigidBodyModel(name, states, inputs, (*parameters, g), rhs, attitude, gravity, omega)


def _common_symbols():
    velocity = sp.Matrix(sp.symbols("u v w", real=True))
    omega = sp.Matrix(sp.symbols("p q r", real=True))
    inputs = sp.symbols(" ".join(_INPUT_NAMES), real=True)
    parameters = sp.symbols("m Ixx Iyy Izz Ixy Ixz Iyz", real=True)
    return velocity, omega, inputs, parameters


def _velocity_rate(velocity, transport, inputs, m, acceleration) -> sp.Matrix:
    """``F/m + acceleration - transport x V``: the body-axis rate of the velocity components."""
    X, Y, Z = inputs[:3]
    return sp.Matrix([X, Y, Z]) / m + acceleration - transport.cross(velocity)


def _rate_rate(omega, inputs, parameters) -> sp.Matrix:
    """Euler's equation ``I omega_dot = M - omega x (I omega)`` solved for ``omega_dot``."""
    inertia = _inertia(*parameters[1:7])
    L, M, N = inputs[3:]
    return inertia.inv() * (sp.Matrix([L, M, N]) - omega.cross(inertia * omega))


def _rotating_earth() -> RigidBodyModel:
    """Rigid body over the rotating WGS 84 Earth (Stevens, Lewis & Johnson, section 1.6).

    States ``(x_e, y_e, z_e, u, v, w, q0, q1, q2, q3, p, q, r)``: ECEF position [m], velocity
    relative to the Earth in body axes [m/s], attitude quaternion of the body relative to ECEF,
    and the body's inertial angular velocity in body axes [rad/s]. With ``w_e = (0, 0, omega)``
    in ECEF (``W`` its body components) and ``C = C_b_from_e``::

        r_e_dot = C^T V
        V_dot   = F/m + C (G(r_e) - w_e x (w_e x r_e)) - (omega + W) x V
        q_dot   = q * (0, omega - W) / 2
        I omega_dot = M - omega x (I omega)

    with the J2 gravitation ``G`` of :func:`mecvoo.gravity.gravitation_j2` (WGS 84, EGM96 J2).
    Parameters ``(m, Ixx, Iyy, Izz, Ixy, Ixz, Iyz)``.
    """
    from mecvoo.earth import WGS84
    from mecvoo.gravity import gravitation_j2

    position = sp.Matrix(sp.symbols("x_e y_e z_e", real=True))
    quaternion = sp.symbols("q0:4", real=True)
    velocity, omega, inputs, parameters = _common_symbols()
    C_b_from_e = dcm_from_quat(quaternion)
    earth_rate = sp.Matrix([0, 0, sp.Float(WGS84.omega)])
    earth_rate_body = C_b_from_e * earth_rate
    gravitation = sp.Matrix(gravitation_j2(tuple(position)))
    centrifugal = earth_rate.cross(earth_rate.cross(position))
    acceleration = C_b_from_e * (gravitation - centrifugal)
    rhs = sp.Matrix.vstack(
        C_b_from_e.T * velocity,
        _velocity_rate(velocity, omega + earth_rate_body, inputs, parameters[0], acceleration),
        sp.Matrix(quat_derivative(quaternion, tuple(omega - earth_rate_body))),
        _rate_rate(omega, inputs, parameters),
    )
    states = (*position, *velocity, *quaternion, *omega)
    name = "rigid body, rotating WGS 84 Earth, quaternion attitude"
    transport = omega + earth_rate_body
    return RigidBodyModel(
        name, states, inputs, parameters, rhs, "quaternion", acceleration, transport
    )


@dataclass(frozen=True, eq=False)
class CompiledModel:
    """The numeric right-hand side of a :class:`RigidBodyModel`."""

    model: RigidBodyModel
    scalar: Callable = field(repr=False)
    batched: Callable = field(repr=False)

    def __call__(self, state: Any, inputs: Any, parameters: Any) -> np.ndarray:
        """``x_dot`` for states of shape (n_states,) or (n_states, N), inputs (6,) or (6, N)
        and parameters (8,) or (8, N); returns the shape of ``state``."""
        state = np.asarray(state, dtype=float)
        inputs = np.asarray(inputs, dtype=float)
        parameters = np.asarray(parameters, dtype=float)
        if state.ndim == 1 and inputs.ndim == 1 and parameters.ndim == 1:
            return np.array(self.scalar(*state.tolist(), *inputs.tolist(), *parameters.tolist()))
        return NUMPY.vector(self.batched(*state, *inputs, *parameters))

    @cached_property
    def n_states(self) -> int:
        return len(self.model.states)


@dataclass(frozen=True)
class Simulation:
    """Result of :func:`simulate`: times (n_steps + 1,) and states (n_states, n_steps + 1, ...)."""

    t: np.ndarray
    states: np.ndarray
    state_names: tuple[str, ...]

    def __getitem__(self, name: str) -> np.ndarray:
        """The time history of one state by name, e.g. ``result["theta"]``."""
        if name not in self.state_names:
            raise KeyError(f"no state named {name!r}; the states are {', '.join(self.state_names)}")
        return self.states[self.state_names.index(name)]


def _state_array(initial_state: Any, names: tuple[str, ...]) -> np.ndarray:
    """The initial state of one body (n_states,) or a batch (n_states, ...), finite floats."""
    described = f"one value per state ({', '.join(names)})"
    return np.array(finite_array(initial_state, "initial_state", described, (len(names), ...)))


#: Rigid-body parameters a dict may leave out, when the model has no defaults of its own.
_RIGID_BODY_DEFAULTS = {"Ixy": 0.0, "Ixz": 0.0, "Iyz": 0.0, "g": 9.80665}


def _parameter_array(parameters: Any, names: tuple[str, ...], defaults=None) -> np.ndarray:
    """The parameters (n_parameters, ...) as finite floats: an array in the model's order, a
    dict by name (the names left out take the model's ``defaults``, or for a rigid body
    zero products of inertia and standard gravity), or None for the defaults."""
    if parameters is None:
        if defaults is None:
            raise ValueError(f"parameters must be given for this model ({', '.join(names)})")
        return finite_array(defaults, "the model's default_parameters", "one value per "
                            f"parameter ({', '.join(names)})", (len(names),))  # fmt: skip
    if isinstance(parameters, Mapping):
        unknown = set(parameters) - set(names)
        if unknown:
            raise ValueError(f"parameters has unknown names {sorted(unknown)}; expected {names}")
        given = dict(zip(names, defaults, strict=True)) if defaults is not None else dict(
            _RIGID_BODY_DEFAULTS)  # fmt: skip
        given.update(parameters)
        missing = [name for name in names if name not in given]
        if missing:
            raise ValueError(f"parameters must give {missing}")
        values = [finite_array(given[name], f"parameters[{name!r}]", "a number or an array of "
                               "numbers") for name in names]  # fmt: skip
        try:
            return np.array(np.broadcast_arrays(*values))
        except ValueError:
            shapes = ", ".join(f"{name} {v.shape}" for name, v in zip(names, values, strict=True))
            raise ValueError(
                f"parameters: the values must broadcast together, got {shapes}"
            ) from None
    described = f"a dict by name or one value per parameter ({', '.join(names)})"
    return finite_array(parameters, "parameters", described, (len(names), ...))


def _check_mass_properties(params: np.ndarray, names: tuple[str, ...]) -> None:
    """Reject a mass that is not positive and an inertia tensor that no body can have: not
    positive definite, or principal moments that violate the triangle inequality
    (``I1 + I2 >= I3`` for every ordering, since ``I1 + I2 - I3 = 2 integral of z^2 dm``)."""
    flat = params.reshape(params.shape[0], -1)
    rows = _mass_rows(names)  # products of inertia a model omits (None) are zero
    if flat.shape[1] == 1:  # one body (every simulate call of a flight): the verdict is cached
        column = flat[:, 0].tolist()
        error, warning = _mass_verdict_of_one(
            tuple(0.0 if row is None else column[row] for row in rows)
        )
    else:
        zero = np.zeros(flat.shape[1])
        error, warning = _mass_verdict(np.array([zero if row is None else flat[row]
                                                 for row in rows]))  # fmt: skip
    if error is not None:
        raise ValueError(error)
    if warning is not None:
        warnings.warn(warning, ValidityWarning, stacklevel=4)


_MASS = ("m", "Ixx", "Iyy", "Izz", "Ixy", "Ixz", "Iyz")


@lru_cache(maxsize=64)
def _mass_rows(names: tuple[str, ...]) -> tuple[int | None, ...]:
    return tuple(names.index(name) if name in names else None for name in _MASS)


@lru_cache(maxsize=256)
def _mass_verdict_of_one(components: tuple[float, ...]) -> tuple[str | None, str | None]:
    return _mass_verdict(np.array(components)[:, None])


def _mass_verdict(components: np.ndarray) -> tuple[str | None, str | None]:
    """``(error, warning)`` messages (or None) about the masses and inertia tensors of
    ``components`` (m, Ixx, Iyy, Izz, Ixy, Ixz, Iyz) x bodies (see _check_mass_properties)."""
    mass, ixx, iyy, izz, ixy, ixz, iyz = components

    def where(k: int) -> str:
        return f" (body {k})" if mass.size > 1 else ""

    bad = ~(mass > 0)  # (the parameters are finite: _parameter_array)
    if bad.any():
        k = int(np.argmax(bad))
        mass_text = f"{float(mass[k])!r}{where(k)}"
        return f"parameters: m must be a positive mass in kg, got {mass_text}", None
    # (bodies, 3, 3): [[Ixx, -Ixy, -Ixz], [-Ixy, Iyy, -Iyz], [-Ixz, -Iyz, Izz]]
    tensor = np.stack(
        [np.stack([ixx, -ixy, -ixz], -1), np.stack([-ixy, iyy, -iyz], -1),
         np.stack([-ixz, -iyz, izz], -1)],
        axis=-2,
    )  # fmt: skip
    principal = np.linalg.eigvalsh(tensor)  # ascending
    not_definite = principal[:, 0] <= 0
    # I1 + I2 - I3 relative to I3: negative is impossible; slightly negative is what rounded
    # published data give (the course's Mirage III: 9000 + 50000 < 60000 kg m^2), warned about
    excess = (principal[:, 0] + principal[:, 1] - principal[:, 2]) / np.abs(principal[:, 2])
    impossible = not_definite | (excess < -TRIANGLE_TOLERANCE)
    if impossible.any():
        k = int(np.argmax(impossible))
        moments = ", ".join(f"{v:.6g}" for v in principal[k])
        what = (
            "is not positive definite"
            if not_definite[k]
            else f"violates the triangle inequality I1 + I2 >= I3 by {-excess[k]:.1%}"
        )
        return (
            f"parameters: the inertia tensor [[Ixx, -Ixy, -Ixz], [-Ixy, Iyy, -Iyz], "
            f"[-Ixz, -Iyz, Izz]] {what} (principal moments {moments} kg m^2){where(k)}"
        ), None
    if np.any(excess < -1e-12):
        k = int(np.argmax(excess < -1e-12))
        return None, (
            f"parameters: the principal moments of inertia violate the triangle inequality "
            f"I1 + I2 >= I3 by {-excess[k]:.2%} (no rigid body has them: rounded or mixed "
            f"data?){where(k)}; simulated as given"
        )
    return None, None


#: The triangle inequality of the principal moments may fail by this fraction of I3 (with a
#: ValidityWarning: rounded data) before the inertia is rejected as no body's.
TRIANGLE_TOLERANCE = 0.05


def _check_finite(values: np.ndarray, what: str, t: float, names: tuple[str, ...]) -> None:
    """Raise FloatingPointError naming the first non-finite component, the body and the time."""
    flat = values.reshape(values.shape[0], -1)
    finite = np.isfinite(flat)
    if not finite.all():
        row, body = np.argwhere(~finite)[0]
        where = f" of body {body}" if flat.shape[1] > 1 else ""
        raise FloatingPointError(
            f"{what} is not finite at t = {t:.6g} s: {names[row]}{where} = {flat[row, body]}"
        )


def _check_history(history, t0: float, interval: float, names, applied, params) -> None:
    """Name the state, the body and the first recorded time at which a compiled run broke --
    or the input, when the inputs function gave a non-finite value at the last finite state."""
    flat = history.reshape(history.shape[0], history.shape[1], -1)
    finite = np.isfinite(flat)
    if finite.all():
        return
    sample = int(np.argmax(~finite.all(axis=(0, 2))))
    body = int(np.argmax(~finite[:, sample].all(axis=0)))
    if sample > 0:  # were the inputs the cause? evaluate them where the state was still finite
        last = flat[:, sample - 1, body].copy()
        body_parameters = params.reshape(params.shape[0], -1)[:, body].copy()
        applied(t0 + (sample - 1) * interval, last, body_parameters)
    _check_finite(history[:, sample], "the state", t0 + sample * interval, names)


def _step_count(t0: float, t_final: float, dt: float) -> int:
    if not t_final > t0:
        raise ValueError(f"t_final must be after t0 = {t0!r} s, got {t_final!r}")
    if (t_final - t0) / dt > 1e12:
        raise ValueError(
            f"(t_final - t0) / dt must be at most 1e12 steps, got ({t_final} - {t0}) / {dt}"
        )
    steps = round((t_final - t0) / dt)
    if steps < 1 or abs(t0 + steps * dt - t_final) > 1e-9 * max(1.0, abs(t_final)):
        raise ValueError(
            "(t_final - t0) / dt must be a positive whole number of steps, "
            f"got ({t_final} - {t0}) / {dt} = {(t_final - t0) / dt}"
        )
    return steps


TIME = Real("a finite time in seconds", finite=True, array=False)
STEP = Real("a positive time step in seconds", low=0.0, open_low=True, finite=True, array=False)
TOLERANCE = Real("a positive tolerance", low=0.0, open_low=True, finite=True, array=False)
STEPS = Integer("a number of steps", low=1)
ENGINE = Choice("auto", "numpy", "numba")


def _inputs_argument(inputs: Any, name: str) -> Any:
    if inputs is not None and not callable(inputs):
        raise TypeError(
            f"{name} must be None or a function inputs(t, state, parameters), got {inputs!r}"
        )
    return inputs


def _model_argument(model: Any, name: str) -> Any:
    needed = ("compile", "states", "inputs", "parameters", "state_names", "parameter_names")
    if not all(hasattr(model, attribute) for attribute in needed):
        raise TypeError(
            f"{name} must be a model of mecvoo (rigid_body(), flight_model(aircraft)), "
            f"got {type(model).__name__}"
        )
    return model


_SOLVE_IVP_METHODS = ("RK45", "RK23", "DOP853", "Radau", "BDF", "LSODA")


def _method_argument(method: Any, name: str) -> str:
    names = {m.lower(): m for m in ("rk4", *_SOLVE_IVP_METHODS)}
    if not isinstance(method, str):
        raise TypeError(f"{name} must be a method name such as 'rk4', got {method!r}")
    if method.lower() not in names:
        raise ValueError(f"{name} must be one of {', '.join(names.values())}, got {method!r}")
    return names[method.lower()]


@accepts(
    model=Custom(_model_argument, "a model (rigid_body(), flight_model(aircraft))", None),
    initial_state=ANY,
    t_final=TIME,
    parameters=ANY,
    inputs=Custom(_inputs_argument, "None or a function inputs(t, state, parameters)", None),
    dt=STEP,
    method=Custom(_method_argument, "'rk4' or a solve_ivp method", "rk4"),
    t0=TIME,
    output_every=STEPS,
    engine=ENGINE,
    rtol=TOLERANCE,
    atol=TOLERANCE,
)
def simulate(
    model: Any,
    initial_state: Any,
    t_final: float,
    parameters: Any = None,
    inputs: Callable | None = None,
    dt: float = 0.01,
    method: str = "rk4",
    t0: float = 0.0,
    output_every: int = 1,
    engine: str = "auto",
    rtol: float = 1e-10,
    atol: float = 1e-12,
) -> Simulation:
    """Integrate the equations of motion from ``t0`` to ``t_final``.

    Parameters
    ----------
    model : RigidBodyModel or AircraftModel
        The equations (compiled on first use, once): :func:`rigid_body`, whose inputs are the
        body-axis force X, Y, Z [N] and moment L, M, N [N m] about the centre of mass
        (everything but gravity), or :func:`mecvoo.flight_model.flight_model`, whose inputs
        are the controls delta_e, delta_a, delta_r [rad] and thrust [N].
    initial_state : array (n_states,) or (n_states, N) for a batch of N bodies
        The state at ``t0``, in the order and SI units of ``model.state_names`` (positions
        [m], velocities [m/s], angles [rad] or quaternion components [dimensionless], rates
        [rad/s]).
    t_final : float
        End time [s].
    parameters : dict, array or None
        By name (each a number or an array (N,) for the batch) or an array (n_parameters, ...)
        in the order of ``model.parameters``. A rigid body needs m, Ixx, Iyy, Izz (Ixy, Ixz,
        Iyz default to 0, g to 9.80665); a model with ``default_parameters`` (an aircraft)
        takes those for every parameter not given, and None for all of them.
    inputs : ``inputs(t, state, parameters) -> (n_inputs,)`` or ``(n_inputs, N)``, or None
        The model's inputs at each time (None: zero). A numba-jitted function
        (``numba.njit``) of one body's state and parameters runs inside the compiled loop
        (``engine="numba"``) -- written into its program when it is straight-line code
        (assignments, then ``return np.array([...])``), so that a batch vectorises it with
        the equations -- and :func:`mecvoo.controls.control_inputs` builds one from steps
        and doublets.
    dt : step [s] of the fixed-step RK4 (``method="rk4"``) and output interval of ``solve_ivp``
    method : "rk4", or any scipy ``solve_ivp`` method ("RK45", "DOP853", "LSODA" ...)
    output_every : keep every k-th RK4 step in the result (long batch runs need little memory)
    engine : "numpy" (Python loop over time, numpy over bodies), "numba" (the whole loop
        compiled; a batch runs in blocks of 64 bodies whose right-hand side is vectorised,
        the blocks in parallel, see :mod:`mecvoo._fast`; needs the ``fast`` extra) or
        "auto": numba when it is installed and ``inputs`` is None or jitted, otherwise numpy
    t0 : float
        Start time [s].
    rtol, atol : float
        Relative [dimensionless] and absolute [the SI unit of each state] tolerances of
        ``solve_ivp`` (unused by RK4).

    Returns
    -------
    Simulation
        ``t`` [s] and ``states`` of shape (n_states, n_times, ...) in the SI units of the
        states; ``result["theta"]`` gives one state by name.

    Raises
    ------
    ValueError for inconsistent shapes, a mass that is not positive, an inertia tensor no body
    can have (not positive definite, or principal moments violating ``I1 + I2 >= I3``), a
    step that is not positive and finite or times that are not finite -- all before anything
    is compiled; FloatingPointError naming the state (or force component), the body and the
    time when it stops being finite.
    """
    names = model.state_names
    state = _state_array(initial_state, names)
    params = _parameter_array(parameters, model.parameter_names,
                              getattr(model, "default_parameters", None))  # fmt: skip
    _check_mass_properties(params, model.parameter_names)
    batch = state.shape[1:]
    try:
        if params.shape[1:] != batch:  # (one body: an array (n_parameters,) as given)
            if params.ndim - 1 < len(batch):  # scalars: one value for every body
                params = params.reshape(params.shape + (1,) * (len(batch) - params.ndim + 1))
            params = np.broadcast_to(params, (params.shape[0], *batch))
    except ValueError as error:
        raise ValueError(
            f"parameters of batch shape {params.shape[1:]} do not match the states' {batch}"
        ) from error
    steps = _step_count(t0, t_final, dt)
    compiled = model.compile()
    if steps % output_every:
        raise ValueError(
            f"output_every must be a positive whole divisor of the {steps} steps, "
            f"got {output_every}"
        )
    if method == "rk4":
        from mecvoo import _fast

        if _fast.use_numba(engine, inputs):
            applied = _inputs_function(inputs, (), model)
            if inputs is not None:  # a compiled loop cannot check: try the first body once
                first = state.reshape(state.shape[0], -1)[:, 0].copy()
                first_parameters = params.reshape(params.shape[0], -1)[:, 0].copy()
                applied(t0, first, first_parameters)
            history = _fast.rk4(compiled, inputs, state, params, t0, dt, steps, output_every)
            _check_history(history, t0, dt * output_every, names, applied, params)
        else:
            history = _rk4_numpy(compiled, inputs, state, params, t0, dt, steps, output_every)
        times = t0 + dt * output_every * np.arange(steps // output_every + 1)
        return Simulation(times, history, names)
    return _solve_ivp(compiled, inputs, state, params, t0, t_final, dt, steps, method, rtol, atol)


def _inputs_function(inputs: Callable | None, batch: tuple, model: Any):
    """The model's inputs at a time, checked: shape (n_inputs, *batch), finite."""
    names = _names(model.inputs)
    zero = np.zeros((len(names), *batch))

    def applied(t: float, x: np.ndarray, params: np.ndarray) -> np.ndarray:
        if inputs is None:
            return zero
        value = np.asarray(inputs(t, x, params), dtype=float)
        if value.shape != (len(names), *batch):
            raise ValueError(
                f"inputs(t, state, parameters) must return shape {(len(names), *batch)} "
                f"({', '.join(names)}), got shape {value.shape} at t = {t:.6g} s"
            )
        _check_finite(value, "inputs(t, state, parameters)", t, names)
        return value

    return applied


@lru_cache(maxsize=64)
def _names(symbols: tuple) -> tuple[str, ...]:
    return tuple(str(symbol) for symbol in symbols)  # printing: ~20 us a symbol


def _rk4_numpy(compiled, inputs, state, params, t0, dt, steps, output_every) -> np.ndarray:
    names = compiled.model.state_names
    applied = _inputs_function(inputs, state.shape[1:], compiled.model)

    def derivative(t: float, x: np.ndarray) -> np.ndarray:
        return compiled(x, applied(t, x, params), params)

    history = np.empty((len(names), steps // output_every + 1, *state.shape[1:]))
    history[:, 0] = state
    for k in range(steps):
        t = t0 + k * dt
        k1 = derivative(t, state)
        k2 = derivative(t + dt / 2, state + dt / 2 * k1)
        k3 = derivative(t + dt / 2, state + dt / 2 * k2)
        k4 = derivative(t + dt, state + dt * k3)
        state = state + dt / 6 * (k1 + 2 * (k2 + k3) + k4)
        _check_finite(state, "the state", t + dt, names)
        if (k + 1) % output_every == 0:
            history[:, (k + 1) // output_every] = state
    return history


def _solve_ivp(compiled, inputs, state, params, t0, t_final, dt, steps, method, rtol, atol):
    from scipy.integrate import solve_ivp

    applied = _inputs_function(inputs, state.shape[1:], compiled.model)
    shape = state.shape
    solution = solve_ivp(
        lambda t, y: compiled(
            y.reshape(shape), applied(t, y.reshape(shape), params), params
        ).reshape(-1),
        (t0, t_final),
        state.reshape(-1),
        method=method,
        t_eval=np.linspace(t0, t_final, steps + 1),
        rtol=rtol,
        atol=atol,
    )
    if not solution.success:
        raise RuntimeError(f"solve_ivp ({method}) failed: {solution.message}")
    states = solution.y.reshape((*shape, len(solution.t)))
    return Simulation(solution.t, np.moveaxis(states, -1, 1), compiled.model.state_names)
