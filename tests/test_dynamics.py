"""Flat-Earth 6-DOF rigid body (mecvoo.dynamics and its numba engine mecvoo._fast), checked
against references that do not use mecvoo.dynamics:

* sympy.physics.mechanics, built here from scratch: Kane's method for a rigid body with
  body-fixed zyx Euler angles (generalised speeds u, v, w, p, q, r: body velocity and body rates),
  and the Newton-Euler equations (``RigidBody.linear_momentum(N).dt(N)``,
  ``angular_momentum(G, N).dt(N)``) for a body oriented by a quaternion; sympy's own
  ``ang_vel_in`` gives the attitude kinematics;
* the textbook equations (Stevens, Lewis & Johnson, *Aircraft Control and Simulation*, 3rd ed.,
  section 1.7, flat-Earth equations, force equations eq. 1.7-18; Etkin, *Dynamics of
  Atmospheric Flight*, ch. 4);
* physics with closed forms: torque-free motion conserves the rotational energy and the inertial
  angular momentum, spin about the intermediate principal axis is unstable, free fall in vacuum
  and a constant force are quadratics in time;
* scipy.spatial.transform.Rotation for every DCM used to post-process a trajectory, and central
  finite differences for the Jacobians.

Tolerances, in physical units (double precision: eps = 2.2e-16):

* symbolic checks are exact (an expanded numerator is 0, or sympy.simplify gives 0);
* torque-free tumbling, 100 s with RK4 at dt = 1e-3 s and |omega| ~ 1.1 rad/s: the global RK4
  error is about T dt^4 |omega|^5 ~ 100 * 1e-12 * 1.6 = 2e-10 relative, so energy, inertial angular
  momentum and inertial velocity are held to 1e-9 relative. DOP853 runs with rtol = 1e-12 (its
  default 1e-10 leaves only a factor 2 of margin on the Euler-angle momentum). Measured: energy
  1.4e-14, momentum 3.7e-13 (Euler angles) and 1.6e-14 (quaternion), inertial
  velocity 1.4e-12; DOP853 <= 4.1e-12 (energy, momentum) and 1.8e-11 (velocity);
* free fall and constant force (RK4 and DOP853 are exact for quadratics in t): round-off only,
  n_steps * eps * |x| = 1000 * 2.2e-16 * 1000 m = 2.2e-10 m, and 2.2e-11 m/s on velocities
  (|v| <= 100 m/s). Measured: <= 2e-12 m, 9e-13 m/s;
* Euler against quaternion attitude: 1e-9 rad on angles (measured 1.8e-13 rad), 1e-6 m on
  positions (|v| T * 1e-9 rad = 50 m/s * 20 s * 1e-9), 1e-7 m/s on velocities (g T * 1e-9 rad);
* numba against numpy, a batch against separate runs: 1e-12 relative (the same arithmetic;
  measured 0);
* Jacobians: central differences, step h = 1e-6 (relative), truncation h^2 |f'''| ~ 1e-12,
  round-off eps |f| / h ~ 1e-8 for |f| ~ 50: held to 1e-6 relative to each row's largest entry.
"""

from __future__ import annotations

import math
from functools import cache

import numpy as np
import pytest
import sympy as sp
from scipy.spatial.transform import Rotation
from sympy.physics.mechanics import (
    KanesMethod,
    Point,
    ReferenceFrame,
    RigidBody,
    dynamicsymbols,
    inertia,
)

from mecvoo import euler_from_quat
from mecvoo._fast import available as numba_available
from mecvoo.dynamics import CompiledModel, RigidBodyModel, Simulation, rigid_body, simulate

try:
    import numba
except ImportError:  # pragma: no cover - numba is a test dependency
    numba = None

G0 = 9.80665  # m/s^2
EPS = np.finfo(float).eps

needs_numba = pytest.mark.skipif(not numba_available(), reason="numba is not installed")

ATTITUDES = ["euler", "quaternion"]
EULER_STATES = ("x_n", "y_n", "z_n", "u", "v", "w", "psi", "theta", "phi", "p", "q", "r")
QUATERNION_STATES = ("x_n", "y_n", "z_n", "u", "v", "w", "q0", "q1", "q2", "q3", "p", "q", "r")
PARAMETER_NAMES = ("m", "Ixx", "Iyy", "Izz", "Ixy", "Ixz", "Iyz", "g")

#: integrators of simulate(): fixed-step RK4 on both engines, and scipy's DOP853
INTEGRATORS = {
    "rk4-numpy": {"engine": "numpy"},
    "rk4-numba": {"engine": "numba"},
    "DOP853": {"method": "DOP853", "rtol": 1e-12, "atol": 1e-14},
}
INTEGRATOR_PARAMS = [
    pytest.param(name, id=name, marks=[needs_numba] if "numba" in name else [])
    for name in INTEGRATORS
]
ENGINE_PARAMS = ["numpy", pytest.param("numba", marks=needs_numba)]

#: an asymmetric body with all three products of inertia (principal moments 1.18, 2.10, 2.92)
BODY = {"m": 3.0, "Ixx": 1.2, "Iyy": 2.1, "Izz": 2.9, "Ixy": 0.05, "Ixz": 0.15, "Iyz": -0.07}


def inertia_matrix(parameters: dict) -> np.ndarray:
    """The inertia tensor in mecvoo's sign convention (Ixy = integral of x y dm ...)."""
    ixy, ixz, iyz = (parameters.get(name, 0.0) for name in ("Ixy", "Ixz", "Iyz"))
    return np.array(
        [
            [parameters["Ixx"], -ixy, -ixz],
            [-ixy, parameters["Iyy"], -iyz],
            [-ixz, -iyz, parameters["Izz"]],
        ]
    )


def attitude_state(attitude: str, angles) -> np.ndarray:
    """Euler angles (psi, theta, phi), or the scalar-first quaternion of the same attitude
    (from scipy: intrinsic "ZYX" is the aerospace 3-2-1 sequence)."""
    if attitude == "euler":
        return np.asarray(angles, dtype=float)
    return np.roll(Rotation.from_euler("ZYX", angles).as_quat(), 1)


def make_state(attitude, position=(0, 0, 0), velocity=(0, 0, 0), angles=(0, 0, 0), rates=(0, 0, 0)):
    return np.concatenate([position, velocity, attitude_state(attitude, angles), rates]).astype(
        float
    )


def c_n_from_b(result: Simulation, attitude: str) -> np.ndarray:
    """C_n_from_b at every output time, shape (n_times, 3, 3), from scipy (its matrices are
    active, i.e. C_n_from_b)."""
    if attitude == "euler":
        return Rotation.from_euler("ZYX", result.states[6:9].T).as_matrix()
    return Rotation.from_quat(np.roll(result.states[6:10], -1, axis=0).T).as_matrix()


def wrapped(angle):
    return (angle + np.pi) % (2 * np.pi) - np.pi


def aero(t, state, parameters):
    """A force and moment depending on time, state and parameters: damping, thrust, a gust.
    Works for one body (numpy or numba.njit) and, with numpy, for a batch (6, N)."""
    u, v, w = state[3], state[4], state[5]
    p, q, r = state[-3], state[-2], state[-1]
    m = parameters[0]
    return np.array(
        [
            5.0 * m - 0.1 * u,
            -0.1 * v,
            -0.1 * w - 0.2 * m,
            0.1 * np.sin(t) - 0.3 * p,
            -0.2 * q,
            -0.1 * r,
        ]
    )


def constant_thrust(t, state, parameters):
    return np.array([6.0, 0.0, 0.0, 0.0, 0.0, 0.0])


if numba is not None:
    aero_jit = numba.njit(aero)
    constant_thrust_jit = numba.njit(constant_thrust)


@pytest.fixture(scope="module", params=ATTITUDES)
def model(request) -> RigidBodyModel:
    return rigid_body(request.param)


@pytest.fixture(scope="module")
def euler_model() -> RigidBodyModel:
    return rigid_body("euler")


@pytest.fixture(scope="module")
def quaternion_model() -> RigidBodyModel:
    return rigid_body("quaternion")


# --- the model: symbols, build, compile ----------------------------------------------------------


@pytest.mark.parametrize(
    ("attitude", "states"),
    [("euler", EULER_STATES), ("quaternion", QUATERNION_STATES)],
    ids=ATTITUDES,
)
def test_state_input_and_parameter_names(attitude, states):
    model = rigid_body(attitude)
    assert model.state_names == states
    assert tuple(map(str, model.inputs)) == ("X", "Y", "Z", "L", "M", "N")
    assert tuple(map(str, model.parameters)) == PARAMETER_NAMES
    assert model.rhs.shape == (len(states), 1)


@pytest.mark.parametrize("attitude", ATTITUDES)
def test_rigid_body_builds_and_compiles_once(attitude):
    model = rigid_body(attitude)
    assert rigid_body(attitude) is model
    compiled = model.compile()
    assert isinstance(compiled, CompiledModel)
    assert model.compile() is compiled
    assert compiled.n_states == len(model.states)


def test_compiled_scalar_and_batched_paths_agree(model):
    rng = np.random.default_rng(7)
    compiled = model.compile()
    n = len(model.states)
    states = rng.uniform(-1, 1, (n, 4)) * 10
    inputs = rng.uniform(-5, 5, (6, 4))
    parameters = np.array([[2.0, 1.2, 2.1, 2.9, 0.05, 0.15, -0.07, G0]] * 4).T
    batched = compiled(states, inputs, parameters)
    assert batched.shape == (n, 4)
    for body in range(4):
        single = compiled(states[:, body], inputs[:, body], parameters[:, body])
        assert single.shape == (n,)
        np.testing.assert_allclose(single, batched[:, body], rtol=1e-13, atol=1e-13)


# --- against sympy.physics.mechanics -------------------------------------------------------------


def residual_is_zero(expression) -> bool:
    """Exact: the numerator of the expression brought over one denominator expands to 0."""
    numerator, _ = sp.fraction(sp.together(expression))
    return sp.expand(numerator) == 0


#: rational inertias (positive definite) at which Kane's solved equations are compared exactly
RATIONAL_INERTIAS = [
    (sp.Rational(6, 5), sp.Rational(21, 10), sp.Rational(29, 10), 0, sp.Rational(3, 20), 0),
    (
        sp.Rational(6, 5),
        sp.Rational(21, 10),
        sp.Rational(29, 10),
        sp.Rational(1, 20),
        sp.Rational(3, 20),
        sp.Rational(-7, 100),
    ),
    (3, 5, 7, sp.Rational(-1, 3), sp.Rational(1, 2), sp.Rational(1, 4)),
]


@pytest.fixture(scope="module")
def kane(euler_model):
    """Kane's equations of a free rigid body with zyx Euler angles, built with sympy alone.

    Returns the mass matrix, the forcing, the kinematic differential equations and the
    substitution from sympy's dynamic symbols to mecvoo's symbols (matched by name)."""
    by_name = {str(s): s for s in (*euler_model.inputs, *euler_model.parameters)}
    m, ixx, iyy, izz, ixy, ixz, iyz, g = (by_name[name] for name in PARAMETER_NAMES)
    X, Y, Z, L, M, N_ = (by_name[name] for name in "XYZLMN")
    coordinates = dynamicsymbols("x_n y_n z_n psi theta phi")
    speeds = dynamicsymbols("u v w p q r")
    x, y, z, psi, theta, phi = coordinates
    u, v, w, p, q, r = speeds

    N = ReferenceFrame("N")
    B = ReferenceFrame("B")
    B.orient_body_fixed(N, (psi, theta, phi), "zyx")
    origin = Point("O")
    G = origin.locatenew("G", x * N.x + y * N.y + z * N.z)
    G.set_vel(N, u * B.x + v * B.y + w * B.z)
    position_rate = G.pos_from(origin).dt(N) - G.vel(N)
    omega = B.ang_vel_in(N)  # sympy's, in terms of the Euler-angle rates
    kinematic = [position_rate.dot(axis) for axis in (N.x, N.y, N.z)]
    kinematic += [omega.dot(B.x) - p, omega.dot(B.y) - q, omega.dot(B.z) - r]
    B.set_ang_vel(N, p * B.x + q * B.y + r * B.z)  # the same, in the generalised speeds

    # sympy's inertia() takes the tensor's off-diagonal entries, which are -Ixy, -Iyz, -Ixz
    dyadic = inertia(B, ixx, iyy, izz, ixy=-ixy, iyz=-iyz, izx=-ixz)
    body = RigidBody("body", G, B, m, (dyadic, G))
    loads = [(G, X * B.x + Y * B.y + Z * B.z + m * g * N.z), (B, L * B.x + M * B.y + N_ * B.z)]
    method = KanesMethod(N, q_ind=coordinates, u_ind=speeds, kd_eqs=kinematic)
    method.kanes_equations([body], loads)

    model_states = dict(zip(euler_model.state_names, euler_model.states, strict=True))
    to_model = {
        symbol: model_states[name]
        for symbol, name in zip(
            (*coordinates, *speeds), "x_n y_n z_n psi theta phi u v w p q r".split(), strict=True
        )
    }
    kindiff = method.kindiffdict()
    coordinate_rates = sp.Matrix([kindiff[c.diff()] for c in coordinates]).xreplace(to_model)
    return {
        "mass_matrix": method.mass_matrix.xreplace(to_model),
        "forcing": method.forcing.xreplace(to_model),
        "coordinate_rates": coordinate_rates,
        "inertia": (ixx, iyy, izz, ixy, ixz, iyz),
    }


EULER_SPEED_ROWS = [3, 4, 5, 9, 10, 11]  # u, v, w, p, q, r
EULER_COORDINATE_ROWS = [0, 1, 2, 6, 7, 8]  # x_n, y_n, z_n, psi, theta, phi


def test_speed_rates_satisfy_kanes_equations(kane, euler_model):
    """mass_matrix @ (u_dot, ..., r_dot) = forcing for mecvoo's derivatives, with the full
    symbolic inertia tensor: exact."""
    speed_rates = euler_model.rhs.extract(EULER_SPEED_ROWS, [0])
    residual = kane["mass_matrix"] * speed_rates - kane["forcing"]
    assert all(residual_is_zero(entry) for entry in residual)


@pytest.mark.parametrize("values", RATIONAL_INERTIAS, ids=["Ixz", "full", "full-2"])
def test_speed_rates_equal_kanes_solved_equations(kane, euler_model, values):
    """Kane's equations solved for the speed derivatives equal mecvoo's rows, exactly, at
    rational inertias (symbolic in everything else)."""
    inertia_values = dict(zip(kane["inertia"], values, strict=True))
    solved = (
        kane["mass_matrix"]
        .xreplace(inertia_values)
        .LUsolve(kane["forcing"].xreplace(inertia_values))
    )
    mecvoo_rows = euler_model.rhs.extract(EULER_SPEED_ROWS, [0]).xreplace(inertia_values)
    for reference, row in zip(solved, mecvoo_rows, strict=True):
        assert sp.expand(reference - row) == 0


def test_coordinate_rates_equal_sympy_kinematics(kane, euler_model):
    """Position rates (C_n_from_b @ velocity) and Euler-angle rates from sympy's ang_vel_in."""
    mecvoo_rows = euler_model.rhs.extract(EULER_COORDINATE_ROWS, [0])
    for reference, row in zip(kane["coordinate_rates"], mecvoo_rows, strict=True):
        assert sp.simplify(reference - row) == 0


@pytest.fixture(scope="module")
def newton_euler(quaternion_model):
    """Newton-Euler equations of a rigid body oriented by a quaternion, with sympy alone:
    d/dt(m v_G) = F + m g N.z and d/dt(H_G) = T in N, as linear equations in the speed
    derivatives; and sympy's quaternion kinematics."""
    symbols = {
        str(s): s
        for s in (*quaternion_model.states, *quaternion_model.inputs, *quaternion_model.parameters)
    }
    m, ixx, iyy, izz, ixy, ixz, iyz, g = (symbols[name] for name in PARAMETER_NAMES)
    X, Y, Z, L, M, N_ = (symbols[name] for name in "XYZLMN")
    quaternion = [symbols[f"q{i}"] for i in range(4)]
    speeds = dynamicsymbols("u v w p q r")
    u, v, w, p, q, r = speeds

    N = ReferenceFrame("N")
    B = ReferenceFrame("B")
    B.orient_quaternion(N, quaternion)
    B.set_ang_vel(N, p * B.x + q * B.y + r * B.z)
    G = Point("G")
    G.set_vel(N, u * B.x + v * B.y + w * B.z)
    dyadic = inertia(B, ixx, iyy, izz, ixy=-ixy, iyz=-iyz, izx=-ixz)
    body = RigidBody("body", G, B, m, (dyadic, G))
    force = X * B.x + Y * B.y + Z * B.z + m * g * N.z
    torque = L * B.x + M * B.y + N_ * B.z
    translation = body.linear_momentum(N).dt(N) - force
    rotation = body.angular_momentum(G, N).dt(N) - torque
    equations = [translation.dot(a) for a in (B.x, B.y, B.z)]
    equations += [rotation.dot(a) for a in (B.x, B.y, B.z)]
    to_model = {s: symbols[str(s.func)] for s in speeds}
    derivatives = [s.diff() for s in speeds]
    matrix, forcing = sp.linear_eq_to_matrix(equations, derivatives)

    # attitude kinematics: B2 turns with the quaternion's rates, sympy gives omega(q, q_dot)
    moving = dynamicsymbols("q0:4")
    B2 = ReferenceFrame("B2")
    B2.orient_quaternion(N, moving)
    omega = B2.ang_vel_in(N).to_matrix(B2)
    return {
        "matrix": matrix.xreplace(to_model),
        "forcing": forcing.xreplace(to_model),
        "velocity_in_n": (G.vel(N).express(N).to_matrix(N)).xreplace(to_model),
        "omega": omega,
        "moving": moving,
    }


def test_quaternion_speed_rates_satisfy_newton_euler(newton_euler, quaternion_model):
    rows = quaternion_model.rhs.extract([3, 4, 5, 10, 11, 12], [0])
    residual = newton_euler["matrix"] * rows - newton_euler["forcing"]
    assert all(residual_is_zero(entry) for entry in residual)


def test_quaternion_position_rates_equal_sympy(newton_euler, quaternion_model):
    rows = quaternion_model.rhs.extract([0, 1, 2], [0])
    assert all(residual_is_zero(entry) for entry in rows - newton_euler["velocity_in_n"])


def test_quaternion_rates_give_sympys_angular_velocity(newton_euler, quaternion_model):
    """sympy's omega(q, q_dot) evaluated at mecvoo's q_dot is (p, q, r) on the unit sphere
    (reduced modulo q0^2 + q1^2 + q2^2 + q3^2 - 1), and q . q_dot = 0 (the norm is kept)."""
    quaternion = quaternion_model.states[6:10]
    q_dot = quaternion_model.rhs.extract([6, 7, 8, 9], [0])
    substitution = {c.diff(): rate for c, rate in zip(newton_euler["moving"], q_dot, strict=True)}
    substitution |= dict(zip(newton_euler["moving"], quaternion, strict=True))
    omega = newton_euler["omega"].xreplace(substitution)
    unit = sum(c**2 for c in quaternion) - 1
    for component, rate in zip(omega, quaternion_model.states[-3:], strict=True):
        _, remainder = sp.reduced(sp.expand(component - rate), [unit], *quaternion)
        assert remainder == 0
    assert sp.expand(sum(c * d for c, d in zip(quaternion, q_dot, strict=True))) == 0


# --- the displayed equations ---------------------------------------------------------------------


def dot(symbol) -> sp.Symbol:
    return sp.Symbol(rf"\dot{{{sp.latex(symbol)}}}")


def symbols_of(model, names):
    table = {str(s): s for s in (*model.states, *model.inputs, *model.parameters)}
    return [table[name] for name in names.split()]


def test_force_equations_read_as_in_the_textbook(euler_model):
    """Stevens, Lewis & Johnson eq. 1.7-18: X - m g sin(theta) = m (U_dot + Q W - R V) ..."""
    X, Y, Z, m, g, u, v, w, p, q, r, theta, phi = symbols_of(
        euler_model, "X Y Z m g u v w p q r theta phi"
    )
    sin, cos = sp.sin, sp.cos
    textbook = [
        (X - m * g * sin(theta), m * (dot(u) + q * w - r * v)),
        (Y + m * g * sin(phi) * cos(theta), m * (dot(v) + r * u - p * w)),
        (Z + m * g * cos(phi) * cos(theta), m * (dot(w) + p * v - q * u)),
    ]
    for equation, (applied, inertial) in zip(euler_model.equations()[:3], textbook, strict=True):
        assert sp.expand(equation.lhs - applied) == 0
        assert sp.expand(equation.rhs - inertial) == 0


def test_quaternion_force_equations_use_the_quaternion_gravity(quaternion_model):
    """g_b = g (2 (q1 q3 - q0 q2), 2 (q2 q3 + q0 q1), q0^2 - q1^2 - q2^2 + q3^2)."""
    X, Y, Z, m, g, q0, q1, q2, q3 = symbols_of(quaternion_model, "X Y Z m g q0 q1 q2 q3")
    gravity = [2 * (q1 * q3 - q0 * q2), 2 * (q2 * q3 + q0 * q1), q0**2 - q1**2 - q2**2 + q3**2]
    for equation, applied, g_i in zip(
        quaternion_model.equations()[:3], (X, Y, Z), gravity, strict=True
    ):
        assert sp.expand(equation.lhs - applied - m * g * g_i) == 0


def test_moment_equations_reduce_to_the_textbook(euler_model):
    """With Ixy = Iyz = 0 (a plane of symmetry): Stevens, Lewis & Johnson section 1.7, Etkin."""
    L, M, N, ixx, iyy, izz, ixy, ixz, iyz, p, q, r = symbols_of(
        euler_model, "L M N Ixx Iyy Izz Ixy Ixz Iyz p q r"
    )
    textbook = [
        (L, ixx * dot(p) - ixz * (dot(r) + p * q) + (izz - iyy) * q * r),
        (M, iyy * dot(q) + (ixx - izz) * p * r + ixz * (p**2 - r**2)),
        (N, -ixz * dot(p) + izz * dot(r) + (iyy - ixx) * p * q + ixz * q * r),
    ]
    symmetric = {ixy: 0, iyz: 0}
    for equation, (applied, inertial) in zip(euler_model.equations()[3:6], textbook, strict=True):
        assert equation.lhs == applied
        assert sp.expand(equation.rhs.xreplace(symmetric) - inertial) == 0


def test_kinematic_equations_read_as_in_the_textbook(euler_model):
    """Stevens, Lewis & Johnson section 1.7: navigation and Euler kinematic equations."""
    equations = euler_model.equations()
    assert len(equations) == 12
    x, y, z, u, v, w, psi, theta, phi, p, q, r = euler_model.states
    s, c = sp.sin, sp.cos
    textbook = {
        x: u * c(theta) * c(psi)
        + v * (-c(phi) * s(psi) + s(phi) * s(theta) * c(psi))
        + w * (s(phi) * s(psi) + c(phi) * s(theta) * c(psi)),
        y: u * c(theta) * s(psi)
        + v * (c(phi) * c(psi) + s(phi) * s(theta) * s(psi))
        + w * (-s(phi) * c(psi) + c(phi) * s(theta) * s(psi)),
        z: -u * s(theta) + v * s(phi) * c(theta) + w * c(phi) * c(theta),
        psi: (q * s(phi) + r * c(phi)) / c(theta),
        theta: q * c(phi) - r * s(phi),
        phi: p + sp.tan(theta) * (q * s(phi) + r * c(phi)),
    }
    kinematic = {equation.lhs: equation.rhs for equation in equations[6:]}
    assert set(kinematic) == {dot(state) for state in textbook}
    for state, expected in textbook.items():
        assert sp.simplify(kinematic[dot(state)] - expected) == 0


def test_quaternion_model_has_thirteen_equations(quaternion_model):
    equations = quaternion_model.equations()
    assert len(equations) == 13
    assert [eq.lhs for eq in equations[6:]] == [
        dot(s) for s in quaternion_model.states if str(s) not in "u v w p q r".split()
    ]


# --- physics: conservation, stability, closed forms ----------------------------------------------


TUMBLE_TIME = 100.0  # s
TUMBLE_DT = {"rk4-numpy": 1e-3, "rk4-numba": 1e-3, "DOP853": 1e-2}  # s (DOP853: output only)
TUMBLE_ANGLES = (0.3, 0.2, -0.1)  # rad; the body z axis stays near the vertical momentum
TUMBLE_RATES = (0.4, -0.3, 1.0)  # rad/s


@cache
def tumbling(attitude: str, integrator: str) -> Simulation:
    """Torque-free motion of BODY (g = 0, no forces), 100 s."""
    state = make_state(attitude, (1, 2, 3), (10, 1, -2), TUMBLE_ANGLES, TUMBLE_RATES)
    return simulate(
        rigid_body(attitude),
        state,
        TUMBLE_TIME,
        {**BODY, "g": 0.0},
        dt=TUMBLE_DT[integrator],
        **INTEGRATORS[integrator],
    )


@pytest.mark.parametrize("integrator", INTEGRATOR_PARAMS)
@pytest.mark.parametrize("attitude", ATTITUDES)
def test_torque_free_tumbling_conserves_energy_and_momentum(attitude, integrator):
    result = tumbling(attitude, integrator)
    inertia_b = inertia_matrix(BODY)
    omega = result.states[-3:]
    energy = 0.5 * np.einsum("it,ij,jt->t", omega, inertia_b, omega)
    C = c_n_from_b(result, attitude)
    momentum = np.einsum("tij,jk,kt->it", C, inertia_b, omega)
    velocity = np.einsum("tij,jt->it", C, result.states[3:6])

    assert np.abs(omega - omega[:, :1]).max() > 0.1  # it does tumble
    if attitude == "euler":
        assert np.abs(result["theta"]).max() < 1.0  # well away from gimbal lock
    assert np.abs(energy / energy[0] - 1).max() < 1e-9
    momentum_error = np.linalg.norm(momentum - momentum[:, :1], axis=0)
    assert momentum_error.max() < 1e-9 * np.linalg.norm(momentum[:, 0])
    velocity_error = np.linalg.norm(velocity - velocity[:, :1], axis=0)
    assert velocity_error.max() < 1e-9 * np.linalg.norm(velocity[:, 0])
    # linear momentum: the position moves along the constant inertial velocity
    expected = result.states[:3, :1] + velocity[:, :1] * result.t
    np.testing.assert_allclose(result.states[:3], expected, rtol=0, atol=1e-9 * 1e3)


@needs_numba
@pytest.mark.parametrize("attitude", ATTITUDES)
def test_numba_and_numpy_engines_agree(attitude):
    numpy_run, numba_run = tumbling(attitude, "rk4-numpy"), tumbling(attitude, "rk4-numba")
    np.testing.assert_array_equal(numpy_run.t, numba_run.t)
    scale = np.maximum(1.0, np.abs(numpy_run.states))
    assert np.abs(numba_run.states - numpy_run.states).max() <= 1e-12 * scale.max()


@pytest.mark.parametrize("attitude", ATTITUDES)
@pytest.mark.parametrize("axis", [0, 1, 2], ids=["minor-x", "intermediate-y", "major-z"])
def test_spin_about_the_intermediate_axis_is_unstable(attitude, axis):
    """Principal moments 1, 2, 3 kg m^2, spin 1 rad/s plus 1e-6 rad/s about the other axes.
    About y the perturbation grows as exp(t sqrt((Iyy - Ixx)(Izz - Iyy)/(Ixx Izz))) = exp(0.58 t)
    and the body flips after about 25 s; about x and z it stays of order 1e-6 rad/s."""
    rates = np.full(3, 1e-6)
    rates[axis] = 1.0
    angles = (0.0, 0.0, np.pi / 2 if axis == 1 else 0.0)  # keep the spin axis off theta = 90 deg
    state = make_state(attitude, angles=angles, rates=rates)
    parameters = {"m": 1.0, "Ixx": 1.0, "Iyy": 2.0, "Izz": 3.0, "g": 0.0}
    result = simulate(rigid_body(attitude), state, 100.0, parameters, dt=0.01)
    omega = result.states[-3:]
    others = [i for i in range(3) if i != axis]
    if axis == 1:
        assert omega[axis].min() < -0.99  # the rate about y changes sign: the body flips
    else:
        assert np.abs(omega[others]).max() < 1e-5  # rad/s
        assert np.abs(omega[axis] - 1.0).max() < 1e-9  # rad/s


@pytest.mark.parametrize("integrator", INTEGRATOR_PARAMS)
def test_dropped_body_falls_as_half_g_t_squared(model, integrator):
    angles = (1.0, 0.3, 0.2)
    state = make_state(model.attitude, position=(10.0, -5.0, -1000.0), angles=angles)
    result = simulate(model, state, 10.0, {**BODY, "g": G0}, dt=0.01, **INTEGRATORS[integrator])
    t = result.t
    position_atol = 1000 * EPS * 1000  # n_steps * eps * |z| [m]
    velocity_atol = 1000 * EPS * 100  # [m/s]
    np.testing.assert_allclose(result["z_n"], -1000.0 + 0.5 * G0 * t**2, rtol=0, atol=position_atol)
    np.testing.assert_allclose(result["x_n"], 10.0, rtol=0, atol=position_atol)
    np.testing.assert_allclose(result["y_n"], -5.0, rtol=0, atol=position_atol)
    down_in_body = Rotation.from_euler("ZYX", angles).as_matrix().T @ [0.0, 0.0, 1.0]
    velocity = down_in_body[:, None] * G0 * t
    np.testing.assert_allclose(result.states[3:6], velocity, rtol=0, atol=velocity_atol)
    np.testing.assert_array_equal(result.states[6:], np.repeat(state[6:, None], len(t), axis=1))


@pytest.mark.parametrize("integrator", INTEGRATOR_PARAMS)
def test_body_at_constant_velocity_keeps_it(model, integrator):
    angles, velocity = (-2.0, 0.4, 0.7), np.array([50.0, -3.0, 2.0])
    state = make_state(model.attitude, (1.0, 2.0, -300.0), velocity, angles)
    result = simulate(model, state, 10.0, {**BODY, "g": 0.0}, dt=0.01, **INTEGRATORS[integrator])
    np.testing.assert_array_equal(result.states[3:], np.repeat(state[3:, None], 1001, axis=1))
    velocity_n = Rotation.from_euler("ZYX", angles).as_matrix() @ velocity
    expected = state[:3, None] + velocity_n[:, None] * result.t
    np.testing.assert_allclose(result.states[:3], expected, rtol=0, atol=1000 * EPS * 1000)


@pytest.mark.parametrize("integrator", INTEGRATOR_PARAMS)
def test_constant_body_force_gives_x_equal_f_t_squared_over_2m(model, integrator):
    """X = 6 N on 3 kg, not rotating, g = 0: x = F t^2 / (2 m) = 100 m at 10 s."""
    options = INTEGRATORS[integrator]
    forces = constant_thrust_jit if options.get("engine") == "numba" else constant_thrust
    state = make_state(model.attitude)
    result = simulate(model, state, 10.0, {**BODY, "g": 0.0}, forces, dt=0.01, **options)
    force, mass, t = 6.0, BODY["m"], result.t
    np.testing.assert_allclose(
        result["x_n"], force * t**2 / (2 * mass), rtol=0, atol=1000 * EPS * 100
    )
    np.testing.assert_allclose(result["u"], force * t / mass, rtol=0, atol=1000 * EPS * 20)
    for name in ("y_n", "z_n", "v", "w", "p", "q", "r"):
        np.testing.assert_array_equal(result[name], 0.0)


def test_euler_and_quaternion_models_give_the_same_trajectory():
    """A tumbling body under gravity, damping, thrust and a gusty rolling moment, 20 s."""
    runs = {}
    for attitude in ATTITUDES:
        state = make_state(attitude, (0, 0, -1000), (50, 2, -3), TUMBLE_ANGLES, TUMBLE_RATES)
        runs[attitude] = simulate(
            rigid_body(attitude), state, 20.0, {**BODY, "g": G0}, aero, dt=2e-3, engine="numpy"
        )
    euler, quaternion = runs["euler"], runs["quaternion"]
    angles = euler_from_quat(quaternion.states[6:10])
    assert np.abs(wrapped(euler.states[6:9] - angles)).max() < 1e-9  # rad
    assert np.abs(euler.states[:3] - quaternion.states[:3]).max() < 1e-6  # m
    assert np.abs(euler.states[3:6] - quaternion.states[3:6]).max() < 1e-7  # m/s
    assert np.abs(euler.states[9:] - quaternion.states[10:]).max() < 1e-9  # rad/s
    assert np.abs(quaternion.states[:3, -1] - quaternion.states[:3, 0]).max() > 100  # it moved


# --- batches, output, results --------------------------------------------------------------------


BATCH = {
    "m": np.array([1.0, 2.0, 3.0, 4.0, 5.0]),
    "Ixx": np.array([1.0, 1.2, 0.8, 2.0, 1.5]),
    "Iyy": np.array([2.0, 2.1, 1.9, 3.0, 2.5]),
    "Izz": np.array([3.0, 2.9, 2.5, 4.0, 3.2]),
    "Ixz": np.array([0.0, 0.15, -0.1, 0.2, 0.05]),
    "g": np.array([G0, G0, 9.0, 0.0, 3.7]),
}

BATCH_OF_TWO = {name: values[:2] for name, values in BATCH.items()}


def batch_states(n_bodies: int = 5) -> np.ndarray:
    rng = np.random.default_rng(2024)
    return np.concatenate(
        [
            rng.uniform(-100, 100, (3, n_bodies)),
            rng.uniform(-20, 60, (3, n_bodies)),
            rng.uniform(-1, 1, (3, n_bodies)),
            rng.uniform(-1, 1, (3, n_bodies)),
        ]
    )


@pytest.mark.parametrize("engine", ENGINE_PARAMS)
def test_batch_equals_separate_runs(euler_model, engine):
    states, t_final, dt = batch_states(), 2.0, 0.01
    calls = []

    def recorded(t, state, parameters):
        calls.append(state.shape)
        return aero(t, state, parameters)

    forces = aero_jit if engine == "numba" else recorded
    batch = simulate(euler_model, states, t_final, BATCH, forces, dt=dt, engine=engine)
    assert batch.states.shape == (12, 201, 5)
    if engine == "numpy":  # vectorised over the bodies: 4 calls a step, each for all 5
        assert len(calls) == 4 * 200
        assert set(calls) == {(12, 5)}
    for body in range(5):
        parameters = {name: values[body] for name, values in BATCH.items()}
        single = simulate(
            euler_model, states[:, body], t_final, parameters, aero, dt=dt, engine="numpy"
        )
        scale = np.abs(single.states).max()
        assert np.abs(batch.states[..., body] - single.states).max() <= 1e-12 * scale


@pytest.mark.parametrize("engine", ENGINE_PARAMS)
def test_parameters_as_array_equal_the_dict(euler_model, engine):
    states = batch_states(3)
    as_dict = {name: values[:3] for name, values in BATCH.items()}
    as_array = np.array([as_dict.get(name, np.zeros(3)) for name in PARAMETER_NAMES])
    from_dict = simulate(euler_model, states, 1.0, as_dict, dt=0.01, engine=engine)
    from_array = simulate(euler_model, states, 1.0, as_array, dt=0.01, engine=engine)
    np.testing.assert_array_equal(from_dict.states, from_array.states)


@pytest.mark.parametrize("engine", ENGINE_PARAMS)
def test_output_every_keeps_every_kth_step(euler_model, engine):
    states = batch_states(2)
    every = simulate(euler_model, states, 1.0, BATCH_OF_TWO, dt=0.01, engine=engine)
    tenth = simulate(
        euler_model, states, 1.0, BATCH_OF_TWO, dt=0.01, engine=engine, output_every=10
    )
    assert tenth.states.shape == (12, 11, 2)
    np.testing.assert_allclose(tenth.t, np.linspace(0.0, 1.0, 11), rtol=0, atol=1e-12)
    np.testing.assert_array_equal(tenth.states, every.states[:, ::10])


def test_simulation_states_by_name(euler_model):
    state = make_state("euler", angles=(0.1, 0.2, 0.3), rates=(0.0, 0.05, 0.0))
    result = simulate(euler_model, state, 1.0, {**BODY, "g": 0.0}, dt=0.1)
    np.testing.assert_array_equal(result["theta"], result.states[7])
    assert result["theta"][0] == 0.2
    with pytest.raises(KeyError) as raised:
        result["alpha"]
    message = str(raised.value)
    assert "'alpha'" in message
    assert ", ".join(EULER_STATES) in message


# --- errors --------------------------------------------------------------------------------------


PARAMETERS = {"m": 1.0, "Ixx": 1.0, "Iyy": 2.0, "Izz": 3.0}


@pytest.mark.parametrize("shape", [(13,), (3, 12), (11, 4)])
def test_initial_state_of_the_wrong_shape(euler_model, shape):
    with pytest.raises(
        ValueError,
        match=r"initial_state must have shape \(12, \.\.\.\) \(one value per state \(x_n, y_n, "
        r"z_n, u, v, w, psi, theta, phi, p, q, r\)\), got an array of shape",
    ) as e:
        simulate(euler_model, np.zeros(shape), 1.0, PARAMETERS)
    assert f"got an array of shape {shape}" in str(e.value)
    assert "psi, theta, phi" in str(e.value)


@pytest.mark.parametrize(
    ("parameters", "message"),
    [
        ({"Ixx": 1.0, "Iyy": 2.0, "Izz": 3.0}, r"must give \['m'\]"),
        ({"m": 1.0, "Ixx": 1.0}, r"must give \['Iyy', 'Izz'\]"),
        ({**PARAMETERS, "mass": 2.0, "Ixz ": 0.1}, r"unknown names \['Ixz ', 'mass'\]"),
        (
            np.ones(7),
            r"shape \(8, \.\.\.\) \(.* per parameter \(m, .*, g\)\), got an array of shape \(7,\)",
        ),
        ({**PARAMETERS, "m": np.ones(4)}, r"batch shape \(4,\) do not match the states' \(5,\)"),
        (
            {**PARAMETERS, "g": math.nan},
            r"^parameters\['g'\] must be a number or an array of "
            r"numbers: finite, got nan$",
        ),
        (
            {**PARAMETERS, "m": np.ones(4), "Ixx": np.ones(3)},
            r"must broadcast together, got m "
            r"\(4,\), Ixx \(3,\)",
        ),
    ],
    ids=[
        "missing-m",
        "missing-inertia",
        "unknown",
        "array-shape",
        "batch-shape",
        "nan-g",
        "ragged",
    ],
)
def test_bad_parameters(euler_model, parameters, message):
    with pytest.raises(ValueError, match=message):
        simulate(euler_model, np.zeros((12, 5)), 1.0, parameters)


@pytest.mark.parametrize(
    ("t_final", "dt", "message"),
    [
        (1.0, 0.3, "whole number of steps"),
        (1.0, 2.0, "whole number of steps"),
        (0.0, 0.1, r"t_final must be after t0 = 0\.0 s, got 0\.0"),
        (1.0, -0.1, "dt must be a positive time step in seconds, got -0.1"),
        (1.0, math.nan, "dt must be a positive time step in seconds, got nan"),
        (math.inf, 0.1, "t_final must be a finite time in seconds, got inf"),
        (1e300, 1e-300, "at most 1e12 steps"),
    ],
)
def test_times_and_steps_are_checked_before_compiling(euler_model, t_final, dt, message):
    with pytest.raises(ValueError, match=message):
        simulate(euler_model, np.zeros(12), t_final, PARAMETERS, dt=dt)


@pytest.mark.parametrize(
    ("changes", "message"),
    [
        ({"m": 0.0}, "m must be a positive mass in kg, got 0.0"),
        ({"m": -5.0}, "m must be a positive mass"),
        ({"m": math.nan}, r"parameters\['m'\] must be a number .*: finite, got nan"),
        ({"Izz": 5.0}, "violates the triangle inequality"),  # Ixx + Iyy = 1 + 2 < 5
        ({"Ixz": 40.0}, "not positive definite"),
        ({"Ixx": -1.0}, "not positive definite"),
        ({"Iyy": math.inf}, r"parameters\['Iyy'\] must be a number .*: finite, got inf"),
    ],
)
def test_impossible_mass_properties_are_rejected(euler_model, changes, message):
    # a tensor no rigid body can have would otherwise fail inside the generated code
    with pytest.raises(ValueError, match=message):
        simulate(euler_model, np.zeros(12), 1.0, {**PARAMETERS, **changes}, dt=0.1)


def test_slightly_inconsistent_inertias_are_warned_about(euler_model):
    # rounded published data can miss the triangle inequality by a little (the course's
    # Mirage III: 9000 + 50000 < 60000 kg m^2, 1.7 %): simulated, with a ValidityWarning
    from mecvoo.errors import ValidityWarning

    with pytest.warns(ValidityWarning, match=r"triangle inequality I1 \+ I2 >= I3 by 1.67%"):
        simulate(euler_model, np.zeros(12), 1.0,
                 {"m": 1.0, "Ixx": 9000.0, "Iyy": 50000.0, "Izz": 60000.0}, dt=0.5)  # fmt: skip


def test_mass_properties_of_a_batch_name_the_body(euler_model):
    masses = np.array([1.0, 2.0, -3.0])
    with pytest.raises(ValueError, match=r"got -3\.0 \(body 2\)"):
        simulate(euler_model, np.zeros((12, 3)), 1.0, {**PARAMETERS, "m": masses}, dt=0.1)


@pytest.mark.parametrize(
    ("output_every", "error", "message"),
    [
        (3, ValueError, "output_every must be a positive whole divisor of the 10"),
        (0, ValueError, "output_every must be a number of steps, got 0"),
        (2.0, TypeError, "output_every must be a number of steps"),
    ],
)
def test_output_every_must_divide_the_steps(euler_model, output_every, error, message):
    with pytest.raises(error, match=message):
        simulate(euler_model, np.zeros(12), 1.0, PARAMETERS, dt=0.1, output_every=output_every)


def late_failure(value):
    """A force function that is fine until t = 0.5 s, then returns ``value(state)``."""

    def forces(t, state, parameters):
        if t >= 0.5:
            return value(state)
        return np.zeros((6, *state.shape[1:]))

    return forces


def with_nan_moment(state):
    """M = NaN (for a batch: from body 3 on)."""
    moment = np.zeros((6, *state.shape[1:]))
    if state.ndim == 1:
        moment[4] = np.nan
    else:
        moment[4, 3:] = np.nan
    return moment


@pytest.mark.parametrize("n_bodies", [None, 5], ids=["one-body", "batch"])
def test_force_function_of_the_wrong_shape(euler_model, n_bodies):
    batch = () if n_bodies is None else (n_bodies,)
    forces = late_failure(lambda state: np.zeros((3, *batch)))
    expected = rf"must return shape \({', '.join(map(str, (6, *batch)))},?\) \(X, Y, Z, L, M, N\)"
    with pytest.raises(ValueError, match=expected) as e:
        simulate(euler_model, np.zeros((12, *batch)), 1.0, PARAMETERS, forces, dt=0.125)
    assert f"got shape {(3, *batch)} at t = 0.5 s" in str(e.value)


@pytest.mark.parametrize(
    ("n_bodies", "where"), [(None, "M = nan"), (5, "M of body 3 = nan")], ids=["one-body", "batch"]
)
def test_force_function_returning_nan(euler_model, n_bodies, where):
    batch = () if n_bodies is None else (n_bodies,)
    with pytest.raises(
        FloatingPointError, match=r"inputs\(t, state, parameters\) is not finite"
    ) as e:
        simulate(
            euler_model,
            np.zeros((12, *batch)),
            1.0,
            PARAMETERS,
            late_failure(with_nan_moment),
            dt=0.125,
        )
    assert f"at t = 0.5 s: {where}" in str(e.value)


def test_force_errors_in_solve_ivp(euler_model):
    forces = late_failure(lambda state: np.zeros(5))
    with pytest.raises(ValueError, match=r"must return shape \(6,\).*got shape \(5,\) at t = "):
        simulate(euler_model, np.zeros(12), 1.0, PARAMETERS, forces, method="DOP853")
    with pytest.raises(FloatingPointError, match=r"is not finite at t = .* s: M = nan"):
        simulate(
            euler_model,
            np.zeros(12),
            1.0,
            PARAMETERS,
            late_failure(with_nan_moment),
            method="DOP853",
        )


@needs_numba
def test_numba_engine_reports_where_the_state_stops_being_finite(euler_model):
    @numba.njit
    def nan_pitching_moment(t, state, parameters):
        out = np.zeros(6)
        if t >= 0.5:
            out[4] = np.nan
        return out

    # the NaN moment reaches p, q and r through the inverse inertia (0 * NaN is NaN)
    with pytest.raises(FloatingPointError, match=r"the state is not finite at t = 0\.5 s: p = nan"):
        simulate(euler_model, np.zeros(12), 1.0, PARAMETERS, nan_pitching_moment, dt=0.125)


@needs_numba
def test_numba_engine_checks_the_shape_of_a_jitted_force_function(euler_model):
    """A jitted force function returning 7 values instead of 6 must be an error, as with numpy
    (the compiled loop reads u[0..5] without looking at the length)."""

    @numba.njit
    def seven_values(t, state, parameters):
        return np.zeros(7)

    with pytest.raises(ValueError, match=r"must return shape \(6,\)"):
        simulate(euler_model, np.zeros(12), 1.0, PARAMETERS, seven_values, dt=0.125, engine="numba")


@needs_numba
def test_numba_engine_refuses_a_python_force_function(euler_model):
    with pytest.raises(TypeError, match=r"numba\.njit"):
        simulate(euler_model, np.zeros(12), 1.0, PARAMETERS, constant_thrust, engine="numba")


def test_auto_engine_runs_a_python_force_function(euler_model):
    result = simulate(euler_model, np.zeros(12), 1.0, {**PARAMETERS, "g": 0.0}, constant_thrust)
    assert result["x_n"][-1] == pytest.approx(3.0, abs=1e-12)  # F t^2 / (2 m) = 6 / 2


def test_unknown_engine_attitude_and_earth(euler_model):
    with pytest.raises(
        ValueError, match=r"engine must be one of 'auto', 'numpy', 'numba', got 'gpu'"
    ):
        simulate(euler_model, np.zeros(12), 1.0, PARAMETERS, engine="gpu")
    with pytest.raises(
        ValueError, match=r"attitude must be one of 'euler', 'quaternion', got 'rodrigues'"
    ):
        rigid_body("rodrigues")
    with pytest.raises(ValueError, match=r"earth must be .*got 'hollow'"):
        rigid_body("euler", "hollow")


@pytest.mark.parametrize(("t_final", "dt"), [(0.3, 0.1), (2.9, 0.1), (0.7, 0.1)])
def test_solve_ivp_accepts_every_whole_number_of_steps(euler_model, t_final, dt):
    """(t_final - t0) / dt = 3 steps is accepted by simulate's own check; the output times must
    then lie within [t0, t_final] (0.1 * 3 = 0.30000000000000004 > 0.3 in floating point)."""
    result = simulate(euler_model, np.zeros(12), t_final, PARAMETERS, dt=dt, method="DOP853")
    assert result.t[-1] == pytest.approx(t_final, abs=1e-12)
    assert result.states.shape == (12, round(t_final / dt) + 1)


# --- Jacobians -----------------------------------------------------------------------------------


@pytest.mark.parametrize(("attitude", "n"), [("euler", 12), ("quaternion", 13)])
def test_jacobian_shapes(attitude, n):
    df_dx, df_du = rigid_body(attitude).jacobian()
    assert df_dx.shape == (n, n)
    assert df_du.shape == (n, 6)


def random_point(model, seed=11):
    rng = np.random.default_rng(seed)
    attitude = attitude_state(model.attitude, rng.uniform(-1, 1, 3))
    state = np.concatenate(
        [rng.uniform(-500, 500, 3), rng.uniform(-30, 60, 3), attitude, rng.uniform(-1, 1, 3)]
    )
    inputs = rng.uniform(-50, 50, 6)
    parameters = np.array([3.0, 1.2, 2.1, 2.9, 0.05, 0.15, -0.07, G0])
    return state, inputs, parameters


def central_difference(function, point, step=1e-6):
    columns = []
    for j in range(point.size):
        h = step * max(1.0, abs(point[j]))
        plus, minus = point.copy(), point.copy()
        plus[j] += h
        minus[j] -= h
        columns.append((function(plus) - function(minus)) / (2 * h))
    return np.array(columns).T


def test_jacobian_equals_finite_differences(model):
    state, inputs, parameters = random_point(model)
    values = dict(zip(model.states, state, strict=True))
    values |= dict(zip(model.inputs, inputs, strict=True))
    values |= dict(zip(model.parameters, parameters, strict=True))
    compiled = model.compile()
    fd_x = central_difference(lambda x: compiled(x, inputs, parameters), state)
    fd_u = central_difference(lambda u: compiled(state, u, parameters), inputs)
    for symbolic, numeric in zip(model.jacobian(), (fd_x, fd_u), strict=True):
        exact = np.array(
            symbolic.xreplace({k: sp.Float(v) for k, v in values.items()}), dtype=float
        )
        row_scale = np.abs(exact).max(axis=1, keepdims=True)
        assert np.all(np.abs(numeric - exact) <= 1e-6 * row_scale)
