"""The input boundary: one layer for the whole API, and bad input never a plausible wrong answer.

Two parts:

* the reproducers of issue 9 ("Hard to misuse"): each case gave a plausible wrong answer, a
  ``math domain error`` or a ``ZeroDivisionError`` before the validation layer existed;
* a property test over ``mecvoo.__all__``: every public function declares the kinds of its
  parameters (``__mecvoo_kinds__``), and fed ints, bools, float16/32/64, 0-d and empty arrays,
  NaN, inf, str and None in any one parameter it either returns the float64 (or float32)
  answer of the equivalent float input or raises ``TypeError``/``ValueError`` naming the
  parameter -- never another exception, and never a ``RuntimeWarning`` (the suite turns
  warnings into errors).
"""

from __future__ import annotations

import functools
import inspect
import math
import numbers
import warnings

import numpy as np
import pytest
import sympy as sp

import mecvoo
from mecvoo import (
    WGS84,
    Sphere,
    axis_angle_from_quat,
    dcm_from_euler,
    dcm_from_quat,
    ecef_to_geodetic,
    euler_from_dcm,
    euler_from_quat,
    geodetic_to_ecef,
    gravitation_point_mass,
    look_angles,
    normal_gravity,
    quat_from_dcm,
    quat_normalize,
    quat_rotate,
    rad,
    troposphere,
)
from mecvoo._backend.arguments import (
    Choice,
    Components,
    Custom,
    Instance,
    Integer,
    Kind,
    Matrix3,
    Optional,
    Real,
)
from mecvoo.errors import ValidityWarning

# --- the reproducers of issue 9 ------------------------------------------------------------------


def test_integer_points_are_computed_in_float64():
    # int32 squares overflowed: lat 90 deg, h -8.3e6 m; Python ints in a list gave h -2.3e11 m
    lat, lon, h = ecef_to_geodetic(np.array([[6378137], [0], [0]], np.int32))[:, 0]
    assert (lat, lon, h) == (0.0, 0.0, 0.0)
    lat, lon, h = ecef_to_geodetic([[4_000_000_000], [0], [0]])[:, 0]
    assert lat == 0.0 and h == pytest.approx(4e9 - WGS84.a, abs=1e-6)


def test_small_integer_types_do_not_compute_in_float16():
    # int8 input was computed in float16 (3 digits)
    r = geodetic_to_ecef(np.int8(1), np.int8(0), np.int8(0))
    assert r.dtype == np.float64
    np.testing.assert_array_equal(r, geodetic_to_ecef(1.0, 0.0, 0.0))
    C = dcm_from_euler(np.array([[1], [0], [0]], np.int8))
    assert C.dtype == np.float64
    np.testing.assert_array_equal(C[:, :, 0], dcm_from_euler((1.0, 0.0, 0.0)))
    q = quat_normalize(np.array([[100], [100], [0], [0]], np.int8))  # gave 17.67
    np.testing.assert_allclose(q[:, 0], [math.sqrt(0.5), math.sqrt(0.5), 0, 0], rtol=1e-15)


def test_integer_positions_give_finite_gravitation():
    g = gravitation_point_mass(np.array([[7000000], [0], [0]], np.int32))  # inf/nan before
    assert g[0, 0] == pytest.approx(-WGS84.GM / 7e6**2, rel=1e-15)


@pytest.mark.parametrize(
    "call",
    [
        lambda: geodetic_to_ecef(0.0, math.inf, 0.0),
        lambda: dcm_from_euler((math.inf, 0.0, 0.0)),
        lambda: euler_from_quat((math.nan, 0.0, 0.0, 1.0)),
    ],
    ids=["geodetic_to_ecef lon=inf", "dcm_from_euler inf", "euler_from_quat nan"],
)
def test_float_nan_and_inf_follow_the_array_path(call):
    # these raised "math domain error" while arrays gave NaN
    result = np.asarray(call())
    assert np.isnan(result).any()


def test_float_and_array_paths_agree_on_non_finite_input():
    float_path = geodetic_to_ecef(0.0, math.inf, 0.0)
    array_path = geodetic_to_ecef(np.array([0.0]), np.array([math.inf]), np.array([0.0]))
    np.testing.assert_array_equal(float_path, array_path[:, 0])


def test_sympy_numbers_are_range_checked():
    with pytest.raises(ValueError, match=r"lat must be a latitude .* got 1\.745.* \(100 deg\)"):
        geodetic_to_ecef(5 * sp.pi / 9, 0, 0)


@pytest.mark.parametrize(
    "matrix, what",
    [
        (np.zeros((3, 3)), "det C = 0"),
        (np.diag([1.0, 1.0, -1.0]), "det C = -1"),
        (-np.eye(3), "det C = -1"),
        (np.ones((3, 3)), r"max\|C\^T C - I\| = 3"),
    ],
)
@pytest.mark.parametrize("function", [quat_from_dcm, euler_from_dcm, mecvoo.axis_angle_from_dcm])
def test_only_rotations_are_accepted(function, matrix, what):
    # these returned [1, 0, 0, 0], [0, 1, 0, 0] or zeros
    with pytest.raises(ValueError, match=f"C must be a proper rotation matrix.*{what}"):
        function(matrix)


def test_the_first_bad_matrix_of_a_batch_is_named():
    batch = np.stack([np.eye(3), np.eye(3), np.diag([1.0, -1.0, 1.0]), np.eye(3)], axis=-1)
    with pytest.raises(ValueError, match=r"at index 2$"):
        quat_from_dcm(batch)


def test_slightly_non_orthogonal_matrices_within_the_tolerance_pass():
    C = dcm_from_euler((0.3, -0.2, 0.1)) * (1 + 2e-7)
    np.testing.assert_allclose(dcm_from_quat(quat_from_dcm(C)), C, atol=1e-6)


def test_symbolic_rotation_matrices_with_numbers_are_checked_too():
    with pytest.raises(ValueError, match="proper rotation"):
        euler_from_dcm(sp.diag(1, 1, -1))


@pytest.mark.parametrize(
    "call",
    [
        lambda q: euler_from_quat(q),
        lambda q: axis_angle_from_quat(q),
        lambda q: dcm_from_quat(q),
        lambda q: quat_rotate(q, (1.0, 2.0, 3.0)),
        lambda q: quat_normalize(q),
    ],
    ids=["euler_from_quat", "axis_angle_from_quat", "dcm_from_quat", "quat_rotate", "normalize"],
)
@pytest.mark.parametrize(
    "zero",
    [(0, 0, 0, 0), (0.0, 0.0, 0.0, 0.0), sp.Matrix([0, 0, 0, 0]), np.zeros((4, 2))],
    ids=["ints", "floats", "sympy", "array"],
)
def test_zero_quaternions_are_rejected_everywhere(call, zero):
    # euler_from_quat gave [0, -pi/2, 0], axis_angle_from_quat ((1, 0, 0), 0),
    # dcm_from_quat and quat_rotate ZeroDivisionError, sympy quat_normalize NaN
    with pytest.raises(ValueError, match="q must be a non-zero quaternion"):
        call(zero)


@pytest.mark.parametrize("scale", [1e200, 1e-170, 1e-300, 1e300])
def test_quat_normalize_scales_before_squaring(scale):
    q = np.array([[3.0], [0.0], [4.0], [0.0]]) * scale  # gave zeros, or "norm 0"
    np.testing.assert_allclose(quat_normalize(q)[:, 0], [0.6, 0.0, 0.8, 0.0], rtol=1e-15)
    np.testing.assert_allclose(quat_normalize(tuple(q[:, 0])), [0.6, 0.0, 0.8, 0.0], rtol=1e-15)
    np.testing.assert_allclose(dcm_from_quat(q)[:, :, 0], dcm_from_quat((0.6, 0, 0.8, 0)))


def test_geodesy_is_scale_invariant():
    # (1e160, 0, 1e160) gave lat 0, h inf (pyproj: 45 deg)
    lat, _, h = ecef_to_geodetic((1e160, 0.0, 1e160))
    assert lat == pytest.approx(math.pi / 4, abs=1e-15) and h == pytest.approx(math.sqrt(2) * 1e160)
    # float32 points between 2.6e11 m and 1.07e14 m gave NaN
    points = np.array([[3e11, 5e12, 9e13], [1e11, 0.0, 1e12], [2e11, -4e12, 5e13]])
    single = ecef_to_geodetic(points.astype(np.float32))
    double = ecef_to_geodetic(points)
    assert single.dtype == np.float32 and np.isfinite(single).all()
    np.testing.assert_allclose(single[:2], double[:2], atol=1e-6)  # radians
    np.testing.assert_allclose(single[2], double[2], rtol=1e-6)


def test_azimuth_at_the_zenith_is_zero():
    # round-off noise in east/north gave 4.91 rad
    target = geodetic_to_ecef(0.3, 0.2, 2e7)
    az, el, _ = look_angles(target, 0.3, 0.2, 0.0)
    assert az == 0.0 and el == pytest.approx(math.pi / 2, abs=1e-12)


def test_models_outside_their_range_say_so():
    with pytest.warns(ValidityWarning, match="near the surface"):
        normal_gravity(0.5, 1e9)  # 719,051 m/s^2 silently before
    with pytest.warns(ValidityWarning, match="tropopause"):
        state = troposphere(5e4)  # T = -36.85 K before
    assert math.isnan(state.temperature)


# --- exact only when it should be (issue 10, section 1) -------------------------------------------


def test_a_one_number_parameter_offers_no_array_in_its_type_error():
    one = Real("a time step in s", low=0.0, open_low=True, array=False)
    for wrong in ("0.1", None):
        with pytest.raises(TypeError, match=r"^dt must be a time step in s \(one number\), got"):
            one.normalise(wrong, "dt")
    with pytest.raises(TypeError, match=r"^dt must be a time step in s: one number, got list"):
        one.normalise([0.1, 0.2], "dt")
    with pytest.raises(TypeError, match=r"\(a number, an array or a sympy expression\), got str"):
        Real("a time step in s").normalise("0.1", "dt")


def test_a_float_makes_the_call_numeric():
    target = (10981457.0, -13087191.0, -20360055.0)
    az, el, rng = look_angles(target, rad(-15), rad(-47), 1000.0)
    assert isinstance(az, float) and isinstance(el, float)
    np.testing.assert_allclose(
        (az, el, rng), look_angles(target, math.radians(-15), math.radians(-47), 1000.0)
    )


def test_int_defaults_take_the_fast_lane_with_the_float_the_call_computes_with():
    from mecvoo.stability import Cm_alpha_wing_tail

    args = (0.3, 0.25, 4.9, 4.1, 0.6)  # h_cg, h_nwb, a_wb, a_t, V_H; eta = 1, deps = 0
    assert {"_f5", "_f6"} <= set(Cm_alpha_wing_tail.__code__.co_names)  # the lane's floats
    fast = Cm_alpha_wing_tail(*args)
    assert type(fast) is float
    assert fast == Cm_alpha_wing_tail(*args, 1.0, 0.0)
    assert fast == Cm_alpha_wing_tail(*args, np.float64(1.0), 0)  # the normalising path
    symbols = sp.symbols("h_cg h_nwb a_wb a_t V_H")
    exact = Cm_alpha_wing_tail(*symbols)  # the defaults stay exact in a symbolic call
    assert not exact.has(sp.Float)
    assert exact.subs(dict(zip(symbols, args, strict=True))) == pytest.approx(fast, abs=1e-15)


def test_exact_arguments_and_exact_models_stay_exact():
    r = geodetic_to_ecef(rad(-15), rad(-47), 0, Sphere(6378164))
    assert isinstance(r, sp.Matrix) and not r.has(sp.Float)
    assert r[2] == 6378164 * sp.sin(-sp.pi / 12)
    assert mecvoo.rot_x(rad(90)) == sp.Matrix([[1, 0, 0], [0, 0, 1], [0, -1, 0]])


def test_symbols_make_the_call_symbolic_and_ints_alone_numeric():
    phi = sp.Symbol("phi")
    assert isinstance(mecvoo.rot_x(phi), sp.Matrix)
    assert isinstance(mecvoo.rot_x(1), np.ndarray)
    assert isinstance(mecvoo.rot_x(sp.Float(0.5)), np.ndarray)  # an inexact sympy number


def test_numeric_only_functions_take_exact_numbers_and_refuse_symbols():
    assert mecvoo.isa(sp.Integer(1000)).density == mecvoo.isa(1000.0).density
    with pytest.raises(TypeError, match=r"isa\(\) is numeric"):
        mecvoo.isa(sp.Symbol("h"))


# --- the property test over __all__ --------------------------------------------------------------

#: Public names that are not functions with declared parameters: classes, constants, and the
#: notebook helpers whose parameters are "anything sympy or numpy takes".
NOT_DECLARED = {
    "rad", "deg", "math", "text", "latex_to_text",
    # per_deg is rad's and deg's arithmetic (units._convert): exact for Python ints
    # (per_deg(1) is 180/pi) and for sympy Matrices and object arrays, which a Real kind would
    # turn into floats or refuse; it raises its own TypeError for str, bool and non-numbers
    "per_deg",
}  # fmt: skip


@functools.cache
def _airbus_trim():
    return mecvoo.trim(mecvoo.load_aircraft("airbus_course"), V=230.0, h=10000.0)


@functools.cache
def _rectangular_wing():
    """A rectangular wing of span 10 m and chord 1 m, on its reference."""
    wing = mecvoo.vlm.LiftingSurface(
        leading_edges=np.array([[0.0, 0.0], [0.0, 5.0], [0.0, 0.0]]),
        chords=np.array([1.0, 1.0]), twists=np.zeros(2), symmetric=True, n_spanwise=8,
    )  # fmt: skip
    return wing, mecvoo.vlm.Reference(area=10.0, span=10.0, chord=1.0)


@functools.cache
def _airbus_linear():
    return mecvoo.linearize(_airbus_trim())


def _times():
    return np.linspace(0.0, 2.0, 21)


#: A course-like airliner's coefficients per radian (the polar gives CD).
_COEFFICIENTS = {
    "CL_alpha": 5.0, "CD0": 0.02, "k": 0.045, "Cm_alpha": -1.2, "Cm_q": -20.0, "CL_de": 0.4,
    "Cm_de": -1.5, "CY_beta": -0.8, "Cl_beta": -0.1, "Cl_p": -0.45, "Cn_beta": 0.12,
    "Cn_r": -0.15,
}  # fmt: skip

#: Valid arguments where a kind's example alone is not a valid call.
CALLS = {
    "analyze": {
        "aircraft": lambda: "airbus_course",
        "V": lambda: 230.0,
        "h": lambda: 10000.0,
        "responses": lambda: False,
    },
    "trim": {
        "aircraft": lambda: mecvoo.load_aircraft("airbus_course"),
        "V": lambda: 230.0,
        "h": lambda: 10000.0,
    },
    "flight_model": {"aircraft": lambda: mecvoo.load_aircraft("airbus_course")},
    "fly": {"trim": _airbus_trim, "t_final": lambda: 1.0, "dt": lambda: 0.05},
    "control_inputs": {"trim": _airbus_trim},
    "stability_derivatives": {
        "surfaces": lambda: _rectangular_wing()[0],
        "reference": lambda: _rectangular_wing()[1],
    },
    "simulate": {
        "model": lambda: mecvoo.rigid_body(),
        "initial_state": lambda: np.r_[0.0, 0, 0, 50.0, 0, 0, 0, 0, 0, 0, 0, 0],
        "t_final": lambda: 0.1,
        "parameters": lambda: {"m": 1000.0, "Ixx": 1000.0, "Iyy": 2000.0, "Izz": 2500.0},
        "dt": lambda: 0.05,
    },
    "vector": {"components_": lambda: (1.0, 2.0, 3.0)},
    "specific_force": {"v_dot_b": lambda: (0.1, 0.2, 0.3), "omega_dot_b": lambda: (0.0, 0.1, 0.0)},
    "isa": {"h": lambda: 1000.0},
    "troposphere": {
        "H": lambda: 1000.0,
        "T0": lambda: 288.15,
        "rho0": lambda: 1.225,
        "lapse_rate": lambda: -0.0065,
        "g0": lambda: 9.80665,
        "R": lambda: 287.05,
        "p0": lambda: 101325.0,
    },
    "geometric_height": {"r0": lambda: 6356766.0},
    "geopotential_height": {"r0": lambda: 6356766.0},
    "modes": {"model": _airbus_linear},
    "approximations": {"model": _airbus_linear},
    "transfer_function": {
        "model": _airbus_linear,
        "output": lambda: "theta",
        "input": lambda: "delta_e",
    },
    "step_response": {"model": _airbus_linear, "input": lambda: "delta_e", "t": _times},
    "impulse_response": {"model": _airbus_linear, "input": lambda: "delta_e", "t": _times},
    "free_response": {"model": _airbus_linear, "x0": lambda: {"w": 1.0}, "t": _times},
    "time_laws": {"model": _airbus_linear, "x0": lambda: {"w": 1.0, "p": 0.01}},
    "dimensional_derivatives": {
        "coefficients": lambda: dict(_COEFFICIENTS),
        "V": lambda: 230.0,
        "rho": lambda: 0.41,
        "m": lambda: 120000.0,
        "S": lambda: 260.0,
        "c": lambda: 6.6,
        "b": lambda: 44.8,
        "Ixx": lambda: 5.6e6,
        "Iyy": lambda: 9.7e6,
        "Izz": lambda: 1.5e7,
        "rate_reference": lambda: "c/2V",
    },
    # the aerodynamics modules: a coarse lattice of the built-in aircraft keeps the studies fast
    "static_analysis": {"aircraft": lambda: _aircraft(), "n_spanwise": lambda: 8},
    "load_aircraft": {"path": lambda: _aircraft_file()},
    "dihedral_study": {"aircraft": lambda: _aircraft(), "dihedrals": lambda: 0.05},
    "sweep_study": {"aircraft": lambda: _aircraft(), "sweeps": lambda: 0.3},
    "aspect_ratio_study": {"aircraft": lambda: _aircraft(), "aspect_ratios": lambda: 7.5},
    "cg_study": {
        "aircraft": lambda: _aircraft(),
        "cg_fractions": lambda: 0.3,
        "alphas": lambda: 0.05,
    },
    "neutral_point_from_trim": {
        "CL": lambda: np.array([0.3, 0.6, 0.9, 0.3, 0.6, 0.9]),
        "delta_trim": lambda: np.array([-0.05, -0.07, -0.09, -0.04, -0.055, -0.07]),
        "h_cg": lambda: np.array([0.2, 0.2, 0.2, 0.3, 0.3, 0.3]),
    },
}


@functools.lru_cache(maxsize=1)
def _aircraft():
    return mecvoo.example_aircraft()


def _aircraft_file() -> str:
    from importlib import resources

    return str(resources.files("mecvoo") / "data" / "light_aircraft.toml")


def _declared_functions() -> list:
    functions = []
    for name in mecvoo.__all__:
        obj = getattr(mecvoo, name)
        if inspect.isfunction(obj) and hasattr(obj, "__mecvoo_kinds__"):
            functions.append(name)
    return functions


def test_every_public_function_declares_its_parameters():
    undeclared = [
        name
        for name in mecvoo.__all__
        if inspect.isfunction(getattr(mecvoo, name))
        and not hasattr(getattr(mecvoo, name), "__mecvoo_kinds__")
        and name not in NOT_DECLARED
    ]
    assert not undeclared, f"public functions without declared parameter kinds: {undeclared}"


def _frame():
    import sympy.physics.vector as vec

    return vec.ReferenceFrame("N")


def _example(kind: Kind):
    if isinstance(kind, Optional):
        return None
    if isinstance(kind, Instance) and kind.example is None and "ReferenceFrame" in kind.description:
        return _frame()
    if isinstance(kind, Custom) and kind.example is None:
        return None
    return kind.example


def _valid_arguments(name: str) -> dict:
    function = getattr(mecvoo, name)
    kinds = function.__mecvoo_kinds__
    signature = inspect.signature(function)
    arguments = {}
    for parameter in signature.parameters.values():
        override = CALLS.get(name, {}).get(parameter.name)
        if override is not None:
            arguments[parameter.name] = override()
        elif parameter.default is not parameter.empty:
            continue
        else:
            arguments[parameter.name] = _example(kinds[parameter.name])
    return arguments


def _numbers(result) -> list[np.ndarray]:
    """The numeric content of a result, flattened to float arrays (in order)."""
    if isinstance(result, (np.ndarray, np.generic)) or (
        isinstance(result, numbers.Real) and not isinstance(result, bool)
    ):
        return [np.asarray(result, dtype=float)]
    if isinstance(result, (tuple, list)):
        return [array for item in result for array in _numbers(item)]
    return []


def _numeric_parameters(name: str) -> list[tuple[str, Kind]]:
    function = getattr(mecvoo, name)
    return [
        (parameter, kind)
        for parameter, kind in function.__mecvoo_kinds__.items()
        if isinstance(kind, (Real, Components, Matrix3))
    ]


def _variants(kind: Kind, value):
    """(label, variant, equivalent float64 input or None, expected dtype) for one parameter."""
    base = np.asarray(value, dtype=float)
    rounded = np.round(base)
    as_int = rounded.astype(int)
    if isinstance(kind, Real):
        int_value, bool_value = int(as_int), bool(as_int)
    else:
        int_value, bool_value = as_int.tolist(), as_int.astype(bool).tolist()
        if isinstance(kind, Components):
            int_value, bool_value = tuple(int_value), tuple(bool_value)
    yield "int", int_value, rounded, np.float64
    yield "bool", bool_value, rounded.astype(bool).astype(float), np.float64
    if np.all(np.abs(base) < 6e4):  # float16's range
        half = base.astype(np.float16)
        yield "float16", half, half.astype(float), np.float64
    yield "int8 array", as_int.astype(np.int8)[..., None], rounded[..., None], np.float64
    yield "float32 array", base.astype(np.float32)[..., None], None, np.float32
    yield "0-d", np.asarray(value, dtype=float), base, np.float64
    yield "nan", np.full_like(base, np.nan), None, None
    yield "inf", np.full_like(base, np.inf), None, None


def _call(function, arguments):
    with warnings.catch_warnings():  # a model outside its range may say so; nothing else warns
        warnings.simplefilter("ignore", ValidityWarning)
        return function(**arguments)


def _check_error(error: BaseException, parameter: str) -> None:
    assert isinstance(error, (TypeError, ValueError)), f"{type(error).__name__}: {error}"
    assert parameter in str(error), f"the message does not name {parameter!r}: {error}"


CASES = [
    (name, parameter)
    for name in _declared_functions()
    for parameter, _ in _numeric_parameters(name)
]


@pytest.mark.parametrize(("name", "parameter"), CASES, ids=[f"{n}.{p}" for n, p in CASES])
def test_numeric_parameters_take_every_dtype(name, parameter):
    function = getattr(mecvoo, name)
    kind = function.__mecvoo_kinds__[parameter]
    arguments = _valid_arguments(name)
    value = arguments.get(parameter)
    if value is None:
        value = _example(kind)
        arguments[parameter] = value
    try:
        reference_input = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        pytest.skip(f"{parameter}'s example is not numeric")
    for label, variant, equivalent, _ in _variants(kind, reference_input):
        try:
            result = _call(function, {**arguments, parameter: variant})
        except (TypeError, ValueError, ZeroDivisionError, OverflowError, FloatingPointError,
                ArithmeticError) as error:  # fmt: skip
            if isinstance(error, FloatingPointError) and name == "simulate":
                continue  # a state that stops being finite is reported as such, by design
            _check_error(error, parameter)
            continue
        arrays = _numbers(result)
        if equivalent is None or label == "int8 array":
            if label == "float32 array" and arrays:
                raw = [np.asarray(r) for r in _flat_raw(result)]
                assert any(r.dtype == np.float32 for r in raw), f"{label}: float32 was not kept"
            continue
        reference = _call(
            function, {**arguments, parameter: _as_input(kind, equivalent, reference_input)}
        )
        expected = _numbers(reference)
        assert len(arrays) == len(expected), label
        for got, want in zip(arrays, expected, strict=True):
            np.testing.assert_allclose(got, want, rtol=1e-13, atol=1e-300, err_msg=label)


def _flat_raw(result):
    if isinstance(result, (np.ndarray, np.generic)):
        return [result]
    if isinstance(result, (tuple, list)):
        return [item for part in result for item in _flat_raw(part)]
    return []


def _as_input(kind: Kind, equivalent: np.ndarray, original: np.ndarray):
    if isinstance(kind, Real) and equivalent.ndim == 0:
        return float(equivalent)
    if isinstance(kind, Components) and equivalent.ndim == 1:
        return tuple(float(x) for x in equivalent)
    return equivalent


WRONG_KINDS = [("str", "zyx?"), ("None", None), ("list of str", ["a", "b", "c"]), ("dict", {})]
KIND_CASES = [
    (name, parameter)
    for name in _declared_functions()
    for parameter, kind in getattr(mecvoo, name).__mecvoo_kinds__.items()
    if not isinstance(kind, Optional) and type(kind).__name__ != "_Any"
]


@pytest.mark.parametrize(("name", "parameter"), KIND_CASES, ids=[f"{n}.{p}" for n, p in KIND_CASES])
def test_wrong_kinds_are_type_errors_naming_the_parameter(name, parameter):
    function = getattr(mecvoo, name)
    kind = function.__mecvoo_kinds__[parameter]
    arguments = _valid_arguments(name)
    takes_names = isinstance(kind, (Choice, Custom)) or getattr(kind, "cls", None) is str
    defaults = {p.name: p.default for p in inspect.signature(function).parameters.values()}
    for label, wrong in WRONG_KINDS:
        if takes_names and label in ("str", "list of str"):
            continue  # names: an unknown one is a ValueError, checked by each module
        if wrong is None and (
            (isinstance(kind, Custom) and kind.example is None) or defaults[parameter] is None
        ):
            continue  # None is a valid value (no force function, default frame names)
        with pytest.raises((TypeError, ValueError)) as caught:
            function(**{**arguments, parameter: wrong})
        assert parameter in str(caught.value), f"{label}: {caught.value}"
        if not isinstance(kind, (Integer, Custom)) or label != "list of str":
            assert caught.type is TypeError or isinstance(kind, Components), (
                f"{label}: {caught.type.__name__}: {caught.value}"
            )


# --- numeric arrays and numbers of the places that only compute ---------------------------------


@pytest.mark.parametrize(
    ("value", "shape", "error", "message"),
    [
        ([1.0, 2.0], (3,), ValueError,
         r"^x must have shape \(3,\) \(an array of numbers\), got an array of shape \(2,\)$"),
        (np.zeros(3), (12, ...), ValueError,
         r"\(12, \.\.\.\) \(an array of numbers\), got an array of shape \(3,\)$"),
        (np.zeros((2, 2)), (3, None), ValueError,
         r"\(3, n\) \(an array of numbers\), got an array of shape \(2, 2\)$"),
        (np.zeros((3, 2, 1)), (3, None), ValueError, r"got an array of shape \(3, 2, 1\)$"),
        (np.zeros(()), (3, ...), ValueError, r"got an array of shape \(\)$"),
        ([[1.0, 2.0], [3.0]], None, ValueError, r"nested sequences of equal lengths"),
        ([[0.0, 1.0], [np.inf, 0.0]], None, ValueError, r"finite, got inf at index \(1, 0\)$"),
        (np.array([0.0, np.nan], dtype=np.float16), (2,), ValueError, r"got nan at index 1$"),
        ("1 2 3", None, TypeError, r"^x must be an array of numbers, got str '1 2 3'$"),
        (None, None, TypeError, r"got None$"),
        ({"a": 1.0}, None, TypeError, r"got dict"),
        (sp.Matrix([1, 2, 3]), (3,), TypeError, r"got (Mutable)?DenseMatrix"),
        ([1.0, "a"], None, TypeError, r"\(real numbers\), got \[1\.0, 'a'\]"),
        ([1.0, sp.Symbol("a")], None, TypeError, r"\(real numbers\), got an array of dtype object"),
        (print, None, TypeError, r"got builtin_function_or_method"),
    ],
)  # fmt: skip
def test_a_bad_numeric_array_is_named_with_what_was_expected(value, shape, error, message):
    from mecvoo._backend import finite_array

    with pytest.raises(error, match=message):
        finite_array(value, "x", "an array of numbers", shape)


def test_a_numeric_array_comes_out_as_finite_float64_of_its_shape():
    from mecvoo._backend import finite_array

    batch = finite_array(np.arange(24, dtype=np.int32).reshape(12, 2), "x", "-", (12, ...))
    assert batch.dtype == np.float64 and batch.shape == (12, 2) and batch[11, 1] == 23.0
    assert finite_array(np.zeros(12), "x", "-", (12, ...)).shape == (12,)
    exact = finite_array([sp.Rational(1, 3), sp.pi, 2], "x", "-", (3,))  # sympy numbers
    assert exact.tolist() == [1 / 3, math.pi, 2.0]
    single = finite_array(np.float32([0.1]), "x", "-", (None,))
    assert single.dtype == np.float64 and single[0] == np.float64(np.float32(0.1))


def test_one_number_of_a_numeric_place_is_a_float_or_an_error_naming_it():
    step = mecvoo.dynamics.STEP
    assert step.number(sp.Rational(1, 50), "dt") == 0.02
    assert type(step.number(1, "dt")) is float and step.number(np.float32(0.5), "dt") == 0.5
    assert step.number(np.array(0.25), "dt") == 0.25
    with pytest.raises(TypeError, match=r"^dt must be a positive time step in seconds \(this is "
                                        r"numeric\), got the sympy expression h$"):  # fmt: skip
        step.number(sp.Symbol("h"), "dt")
    with pytest.raises(TypeError, match=r"^dt must be .*: one number, got list \[0\.1\]$"):
        step.number([0.1], "dt")
    with pytest.raises(ValueError, match=r"^dt must be a positive time step in seconds, got 0\.0$"):
        step.number(0.0, "dt")
    array_kind = mecvoo._backend.REAL  # a kind that takes arrays still gives one number only
    with pytest.raises(TypeError, match=r"^g must be a real number: one number, got ndarray"):
        array_kind.number(np.ones(2), "g")
    assert array_kind.number(np.float32(2.0), "g") == 2.0
