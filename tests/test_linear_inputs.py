"""The linear API's input boundary: each bad argument is a TypeError (wrong kind) or a ValueError
(wrong value) naming the parameter, the value and what was expected.

Before the declarations, ``step_response(..., amplitude="1")`` computed a step of 1, a NaN
amplitude or initial state gave NaN responses, an (N, n_inputs) array of inputs was reshaped
into scrambled inputs, ``dimensional_derivatives`` took a negative inertia or a zero span, an
alias and its canonical name silently overwrote each other, and ``modes("model")`` or a
python-control ``StateSpace`` gave an ``AttributeError``.
"""

from __future__ import annotations

import decimal
import functools
import math

import numpy as np
import pytest
import sympy as sp
from scipy import signal

from mecvoo import per_deg, rad
from mecvoo.linear import (
    LinearModel,
    approximations,
    dimensional_derivatives,
    free_response,
    impulse_response,
    modes,
    response,
    step_response,
    time_laws,
    transfer_function,
)

T = np.linspace(0.0, 5.0, 51)


@functools.cache
def _model() -> LinearModel:
    """A small longitudinal model (u, w, q, theta; input de), built from derivatives."""
    return LinearModel.from_dimensional_derivatives(
        V=100.0, axes="stability",
        longitudinal={"Xu": -0.02, "Zu": -0.2, "Zw": -0.6, "Mw": -0.01, "Mq": -0.4,
                      "Mwd": -0.0005, "Zde": -5.0, "Mde": -1.2},
    )  # fmt: skip


def _symbolic() -> LinearModel:
    Mq, Mw = sp.symbols("M_q M_w")
    A = sp.Matrix([[-0.6, 1.0], [Mw, Mq]])
    return LinearModel(A, sp.Matrix([[0], [-1.2]]), ("alpha", "q"), ("de",))


# --- the model --------------------------------------------------------------------------------


NUMERIC_CALLS = {
    "modes": lambda model: modes(model),
    "step_response": lambda model: step_response(model, "de", T),
    "impulse_response": lambda model: impulse_response(model, "de", T),
    "free_response": lambda model: free_response(model, {"q": 0.1}, T),
    "response": lambda model: response(model, {"de": 0.01}, T),
    "time_laws": lambda model: time_laws(model, {"q": 0.1}),
    "approximations": lambda model: approximations(model),
}


@pytest.mark.parametrize("call", NUMERIC_CALLS.values(), ids=NUMERIC_CALLS)
def test_a_model_must_be_a_linear_model(call):
    with pytest.raises(TypeError, match=r"model must be a numeric LinearModel .*got str 'm'"):
        call("m")


@pytest.mark.parametrize("call", NUMERIC_CALLS.values(), ids=NUMERIC_CALLS)
def test_a_state_space_system_is_told_how_to_become_a_linear_model(call):
    system = signal.StateSpace(*_model().numeric())
    with pytest.raises(TypeError, match=r"StateSpace.*wrap it as LinearModel\(model\.A"):
        call(system)


@pytest.mark.parametrize("call", NUMERIC_CALLS.values(), ids=NUMERIC_CALLS)
def test_numeric_functions_name_the_free_symbols_of_a_symbolic_model(call):
    with pytest.raises(TypeError, match=r"model must be a numeric .*free symbols M_q, M_w.*subs"):
        call(_symbolic())


def test_a_symbolic_model_without_free_symbols_is_numeric():
    model = LinearModel(sp.Matrix([[-1, 0], [0, -2]]), sp.Matrix([[1], [1]]), ("p", "r"), ("da",))
    np.testing.assert_allclose(step_response(model, "da", T)["p"], 1 - np.exp(-T), atol=1e-12)


def test_transfer_functions_keep_symbolic_models():
    tf = transfer_function(_symbolic(), "q", "de")
    assert tf.symbolic
    with pytest.raises(TypeError, match="model must be a LinearModel"):
        transfer_function(None, "q", "de")


# --- names ------------------------------------------------------------------------------------


def test_inputs_and_outputs_are_names_of_the_model():
    model = _model()
    with pytest.raises(ValueError, match=r"input must be one of \('de',\), got 'throttle'"):
        step_response(model, "throttle", T)
    with pytest.raises(ValueError, match=r"input must be one of \('de',\), got 'da'"):
        transfer_function(model, "theta", "da")
    with pytest.raises(TypeError, match="input must be a name \\(str\\), got None"):
        impulse_response(model, None, T)
    with pytest.raises(ValueError, match=r"output must be a state .* got 'bogus'"):
        transfer_function(model, "bogus", "de")
    with pytest.raises(TypeError, match="output must be a name \\(str\\), got 3"):
        transfer_function(model, 3, "de")
    assert transfer_function(model, "gamma", "de").denominator.shape == (5,)  # a derived output


# --- the time grid ----------------------------------------------------------------------------

TIME_IDS = ["None", "str", "number", "strings", "uneven", "nan", "inf", "decreasing", "one time",
            "2-d", "float32"]  # fmt: skip
TIME_CALLS = {
    "step_response": lambda t: step_response(_model(), "de", t),
    "impulse_response": lambda t: impulse_response(_model(), "de", t),
    "free_response": lambda t: free_response(_model(), {"q": 0.1}, t),
    "response": lambda t: response(_model(), {"de": 0.01}, t),
}


@pytest.mark.parametrize(
    ("t", "error", "message"),
    [
        (None, TypeError, r"t must be increasing, evenly spaced times in seconds .*got None"),
        ("0 1 2", TypeError, r"got str '0 1 2'"),
        (5.0, TypeError, r"t must be .*got 5\.0"),
        (["a", "b"], TypeError, r"t must be .*\(real numbers\)"),
        ([0.0, 1.0, 3.0], ValueError, r"evenly spaced, got steps from 1\.0 to 2\.0 s"),
        ([0.0, math.nan, 2.0], ValueError, r"finite, got nan at index 1"),
        ([0.0, 1.0, math.inf], ValueError, r"finite, got inf at index 2"),
        ([2.0, 1.0, 0.0], ValueError, r"increasing, got t\[1\] = 1\.0 after t\[0\] = 2\.0"),
        ([0.0], ValueError, r"got an array of shape \(1,\)"),
        (T[:, None], ValueError, r"got an array of shape \(51, 1\)"),
        (np.linspace(0, 600, 3001, dtype=np.float32), ValueError, "float32 rounds the steps"),
    ],
    ids=TIME_IDS,
)
@pytest.mark.parametrize("call", TIME_CALLS.values(), ids=TIME_CALLS)
def test_time_grids_are_checked(call, t, error, message):
    with pytest.raises(error, match=message):
        call(t)


def test_integer_and_list_time_grids_are_the_float_grid():
    expected = step_response(_model(), "de", np.arange(6.0))
    for t in (list(range(6)), np.arange(6), tuple(float(x) for x in range(6))):
        np.testing.assert_array_equal(step_response(_model(), "de", t).states, expected.states)


# --- amplitudes -------------------------------------------------------------------------------


@pytest.mark.parametrize("function", [step_response, impulse_response])
def test_amplitudes_are_finite_numbers(function):
    model = _model()
    with pytest.raises(TypeError, match=r"amplitude must be a finite .*got str '1'"):
        function(model, "de", T, amplitude="1")  # was a step of 1
    with pytest.raises(ValueError, match=r"amplitude must be a finite .*, got nan"):
        function(model, "de", T, amplitude=math.nan)  # was a NaN response
    with pytest.raises(TypeError, match=r"amplitude must be .*one number, got ndarray"):
        function(model, "de", T, amplitude=np.ones(3))
    with pytest.raises(TypeError, match=r"is numeric \(a time response\): amplitude"):
        function(model, "de", T, amplitude=sp.Symbol("a"))
    exact = function(model, "de", T, amplitude=rad(1))  # pi/180, exact: computed as a float
    np.testing.assert_array_equal(exact.states, function(model, "de", T, rad(1.0)).states)


# --- initial states ---------------------------------------------------------------------------

X0_IDS = ["empty", "nan", "str value", "symbol", "int key", "unknown", "short", "inf", "2-d", "str",
          "number", "None"]  # fmt: skip


@pytest.mark.parametrize(
    ("x0", "error", "message"),
    [
        ({}, TypeError, r"x0 must be an initial state.*got an empty mapping"),
        ({"q": math.nan}, ValueError, r"x0\['q'\] must be a finite number, got nan"),
        ({"q": "fast"}, TypeError, r"x0\['q'\] must be a finite number .*got str 'fast'"),
        ({"q": sp.Symbol("a")}, TypeError, r"x0\['q'\] must be a finite number.*sympy"),
        ({3: 1.0}, TypeError, r"x0 must be .*its keys state names \(str\), got the key 3"),
        ({"alpha": 0.1}, ValueError, r"x0 must name states of the model .*unknown states 'alpha'"),
        ([0.0, 0.1, 0.0], ValueError, r"x0 must have 4 values, one per state .*got 3"),
        ([0.0, math.inf, 0.0, 0.0], ValueError, r"x0 must be .*finite, got inf at index 1"),
        (np.zeros((4, 1)), ValueError, r"x0 must be .*got an array of shape \(4, 1\)"),
        ("abc", TypeError, r"x0 must be an initial state.*got str 'abc'"),
        (0.1, TypeError, r"x0 must be an initial state.*got 0\.1"),
        (None, TypeError, r"x0 must be an initial state.*got None"),
    ],
    ids=X0_IDS,
)
@pytest.mark.parametrize(
    "call",
    [lambda x0: free_response(_model(), x0, T), lambda x0: time_laws(_model(), x0)],
    ids=["free_response", "time_laws"],
)
def test_initial_states_are_checked(call, x0, error, message):
    with pytest.raises(error, match=message):
        call(x0)


def test_initial_states_by_name_and_by_position_agree():
    model = _model()
    by_name = free_response(model, {"q": 0.1, "u": np.float32(2.0)}, T)
    by_position = free_response(model, [2, 0, sp.Float(0.1), False], T)
    np.testing.assert_allclose(by_name.states, by_position.states, rtol=1e-7)
    assert not response(model, {}, T, x0=None).states.any()  # at rest, no input


# --- arbitrary inputs -------------------------------------------------------------------------


def test_input_histories_are_checked():
    model = _model()
    with pytest.raises(ValueError, match=r"inputs must have shape .* = \(1, 51\).*\(51, 1\)"):
        response(model, np.zeros((51, 1)), T)  # was reshaped
    rates = LinearModel(-np.eye(2), np.eye(2), ("p", "r"), ("da", "dr"))
    with pytest.raises(ValueError, match=r"\(time along the first axis\? pass inputs\.T\)"):
        response(rates, np.zeros((51, 2)), T)
    with pytest.raises(ValueError, match=r"inputs must name inputs of the model \('de',\), "):
        response(model, {"x": 0.1}, T)
    with pytest.raises(ValueError, match=r"inputs\['de'\] must be .*finite, got nan"):
        response(model, {"de": math.nan}, T)
    with pytest.raises(ValueError, match=r"inputs\['de'\] must be one number or 51 values"):
        response(model, {"de": np.zeros(7)}, T)
    with pytest.raises(ValueError, match=r"inputs\['de'\]\(t\) must be one number or 51 values"):
        response(model, {"de": lambda t: t[:3]}, T)
    with pytest.raises(ValueError, match=r"inputs\['de'\]\(t\) must be finite, got nan"):
        response(model, {"de": lambda t: np.where(t > 1, np.nan, 0.0)}, T)
    with pytest.raises(TypeError, match=r"inputs must be the inputs: .*got str 'de'"):
        response(model, "de", T)
    one_row = response(model, 0.01 * np.ones((1, 51)), T)
    np.testing.assert_array_equal(response(model, 0.01 * np.ones(51), T).states, one_row.states)
    np.testing.assert_array_equal(response(model, {"de": lambda t: 0.01}, T).states, one_row.states)


# --- approximations ---------------------------------------------------------------------------


def test_approximation_constants_are_checked():
    model = _model()
    with pytest.raises(ValueError, match=r"lift_to_drag must be a positive lift-to-drag ratio L/D"
                                         r", got -12\.0"):  # fmt: skip
        approximations(model, lift_to_drag=-12.0)
    with pytest.raises(TypeError, match=r"n_V must be a finite thrust-law exponent .*str 'jet'"):
        approximations(model, n_V="jet")
    with pytest.raises(ValueError, match=r"density_gradient must be .*, got inf"):
        approximations(model, density_gradient=math.inf)
    bare = LinearModel(model.A, model.B, model.states, model.inputs)
    with pytest.raises(ValueError, match=r"model must be built from derivatives.*without deriv"):
        approximations(bare)
    assert approximations(model, lift_to_drag=np.float64(12.0), n_V=0) == approximations(
        model, lift_to_drag=12.0, n_V=0.0
    )


# --- dimensional derivatives ------------------------------------------------------------------

CONDITION = dict(V=200.0, rho=0.5, m=50000.0, S=100.0, c=4.0, Iyy=4e6, rate_reference="c/2V")
LONGITUDINAL = {"CL_alpha": 5.0, "CD0": 0.02, "k": 0.04, "Cm_alpha": -1.0, "Cm_q": -15.0}
LATERAL = {"CY_beta": -0.8, "Cl_beta": -0.1, "Cl_p": -0.4, "Cn_beta": 0.1, "Cn_r": -0.15}


def _derivatives(coefficients=None, **changes):
    arguments = {**CONDITION, **changes}
    return dimensional_derivatives(LONGITUDINAL if coefficients is None else coefficients,
                                   **arguments)  # fmt: skip


def test_coefficient_names_are_checked():
    with pytest.raises(TypeError, match=r"coefficients must be a mapping .*empty mapping"):
        _derivatives({})
    with pytest.raises(TypeError, match=r"coefficients must be a mapping .*got str 'CL_alpha'"):
        _derivatives("CL_alpha")
    with pytest.raises(ValueError, match=r"unknown coefficients 'cl_alpha' \(CL_alpha\?\), 'Cn_x'"
                                         r"; known: CL_alpha"):  # fmt: skip
        _derivatives({"cl_alpha": 5.0, "Cn_x": 1.0, "Cm_q": -15.0})
    with pytest.raises(ValueError, match=r"coefficients gives CL_alphadot twice, as "
                                         r"'CL_alphadot' and 'CL_alpha_dot'"):  # fmt: skip
        _derivatives({**LONGITUDINAL, "CL_alphadot": 1.0, "CL_alpha_dot": 2.0})
    with pytest.raises(ValueError, match=r"coefficients\['Cm_q'\] must be a finite .*got nan"):
        _derivatives({**LONGITUDINAL, "Cm_q": math.nan})
    with pytest.raises(TypeError, match=r"coefficients\['Cm_q'\] must be .*one number"):
        _derivatives({**LONGITUDINAL, "Cm_q": np.array([-15.0, -16.0])})


@pytest.mark.parametrize(
    ("changes", "error", "message"),
    [
        ({"V": -1.0}, ValueError, r"V must be a positive airspeed in m/s, got -1\.0"),
        ({"rho": 0.0}, ValueError, r"rho must be a positive air density in kg/m\^3, got 0\.0"),
        ({"m": math.inf}, ValueError, r"m must be a positive mass in kg, got inf"),
        ({"S": "100"}, TypeError, r"S must be a positive wing area in m\^2 .*got str '100'"),
        ({"c": np.ones(2)}, TypeError, r"c must be a positive reference chord .*one number"),
        ({"Iyy": -4e6}, ValueError, r"Iyy must be a positive moment of inertia in kg m\^2"),
        ({"b": 0.0}, ValueError, r"b must be a positive span in metres, got 0\.0"),
        ({"g": 0}, ValueError, r"g must be a positive acceleration of gravity"),
        ({"CD": -0.01}, ValueError, r"CD must be a drag coefficient, zero or more, got -0\.01"),
        ({"mach": -0.5}, ValueError, r"mach must be a Mach number, zero or more, got -0\.5"),
        ({"alpha0": 5.0}, ValueError, r"alpha0 must be a finite angle in \(-pi/2, pi/2\) rad, "
                                      r"got 5\.0 rad \(286\.479 deg\); convert degrees with rad"),
        ({"thrust_angle": -2.0}, ValueError, r"thrust_angle must be a finite angle"),
        ({"theta0": math.nan}, ValueError, r"theta0 must be a finite angle"),
        ({"thrust_arm": None}, TypeError, r"thrust_arm must be a finite length in metres"),
        ({"density_gradient": "x"}, TypeError, r"density_gradient must be a finite density"),
        ({"rate_reference": "C/2V"}, ValueError, r"rate_reference must be 'c/2V' \(Etkin, NASA\)"
                                                 r" or 'l/V' \(the course\), got 'C/2V' \(names "
                                                 r"keep their case: 'c/2V'\)"),
        ({"rate_reference": "b/2V"}, ValueError, r"got 'b/2V' \('c/2V' takes the lateral rates"),
        ({"rate_reference": None}, TypeError, r"rate_reference must be 'c/2V' .*got None"),
        ({"axes": "wind"}, ValueError, r"axes must be one of 'body', 'stability', got 'wind'"),
        ({"coefficient_axes": 1}, TypeError, r"coefficient_axes must be one of"),
        ({"notation": "etkin"}, ValueError, r"notation must be one of 'nasa', 'course'"),
        ({"Iyy": None}, ValueError, r"Iyy is needed for the pitching moment: give Iyy="),
    ],
    ids=lambda value: next(iter(value)) if isinstance(value, dict) else None,
)  # fmt: skip
def test_flight_condition_arguments_are_checked(changes, error, message):
    with pytest.raises(error, match=message):
        _derivatives(**changes)


def test_lateral_data_need_their_inertias_and_span_and_the_polar_or_CD():
    with pytest.raises(ValueError, match=r"Ixx is needed for lateral coefficients: give Ixx="):
        _derivatives({**LONGITUDINAL, **LATERAL}, Izz=6e6, b=30.0)
    with pytest.raises(ValueError, match=r"b is needed for lateral coefficients"):
        _derivatives(LATERAL, Ixx=2e6, Izz=6e6, CD=0.03)
    with pytest.raises(ValueError, match=r"CD is needed: give CD= .* or the polar CD0 and k"):
        _derivatives({"CL_alpha": 5.0})


def test_names_of_axes_and_notation_are_case_insensitive_and_numbers_of_any_kind_agree():
    reference = _derivatives(axes="stability", notation="course")
    same = _derivatives(axes="Stability", notation="COURSE", V=np.array(200.0), m=50000,
                        rho=np.float32(0.5), S=sp.Integer(100))  # fmt: skip
    assert same.axes == "stability" and same.notation == reference.notation
    for name, value in reference.items():
        assert same[name] == pytest.approx(value, rel=1e-7), name
        assert isinstance(same[name], float), name  # one float makes the call numeric
    assert same.reference.V == 200.0 and same.reference.theta0 == 0.0


def test_symbolic_derivatives_keep_integers_exact():
    V, rho, S, a = sp.symbols("V rho S a", positive=True)
    course = dimensional_derivatives(
        {"CL_alpha": a, "Cm_q": -20}, V=V, rho=rho, m=1000, S=S, c=4, Iyy=5000, CD=0,
        rate_reference="l/V", notation="course", axes="stability",
    )  # fmt: skip
    assert course["L_alpha/mV"] == S * V * a * rho / 2000
    assert course["m_q"] == 4 * S * V * rho / 125  # -rho S l^2 V Cm_q / (2 Iy), l = 4
    assert course.reference.V == V


def test_model_from_coefficients_takes_the_normalised_condition():
    model = LinearModel.from_coefficients(
        LONGITUDINAL, **{**CONDITION, "V": np.array(200.0)}, axes="Stability"
    )
    assert model.axes == "stability" and model.reference.V == 200.0
    with pytest.raises(ValueError, match=r"rho must be a positive air density"):
        LinearModel.from_coefficients(LONGITUDINAL, **{**CONDITION, "rho": -1.0})


# --- per_deg ----------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("value", "shown"),
    [(True, "the bool True"), (None, "None"), (1j, "1j"), (decimal.Decimal("0.1"), "Decimal"),
     ([0.1, None], "list holding None"), ("0.077", "the string '0.077'")],
    ids=["bool", "None", "complex", "Decimal", "list with None", "str"],
)  # fmt: skip
def test_per_deg_refuses_what_is_not_a_number(value, shown):
    with pytest.raises(TypeError, match=rf"per_deg\(\) expects a derivative per degree: a number"
                                        rf", array or sympy expression, got {shown}"):  # fmt: skip
        per_deg(value)
    assert per_deg(np.array([1, 2], dtype=object))[1] == 360 / sp.pi  # exact, as before


# --- the reference condition and published dimensional derivatives -------------------------


@pytest.mark.parametrize(
    ("arguments", "error", "message"),
    [
        ((-1.0,), ValueError, r"^Reference\.V must be a positive airspeed .*, got -1\.0$"),
        ((sp.Integer(-3),), ValueError, r"^Reference\.V must be a positive .*, got -3\.0$"),
        ((math.nan,), ValueError, r"^Reference\.V must be .*, got nan$"),
        (("230",), TypeError, r"^Reference\.V must be .*, got str '230'$"),
        ((230.0, math.inf), ValueError, r"^Reference\.alpha0 must be a finite number .*, got inf$"),
        ((230.0, 0.1, None, None), TypeError, r"^Reference\.beta0 must be .*, got None$"),
        ((230.0, 0.1, 0.1, 0.0, np.array([0.1, 0.2])), TypeError, r"Reference\.phi0 .*one number"),
    ],
)  # fmt: skip
def test_a_reference_condition_is_checked_by_the_package_s_kinds(arguments, error, message):
    from mecvoo.linear import Reference

    with pytest.raises(error, match=message):
        Reference(*arguments)


def test_a_reference_condition_keeps_exact_values_and_takes_any_numpy_number():
    from mecvoo.linear import Reference

    exact = Reference(230, sp.pi / 36)
    assert exact.V == 230 and type(exact.V) is int and exact.theta0 == sp.pi / 36
    assert exact.symbolic  # a sympy value, even a number, keeps the model exact
    numeric = Reference(np.int64(230), np.float32(0.125), g=np.float64(9.8))
    assert (numeric.V, numeric.alpha0, numeric.g) == (230.0, 0.125, 9.8)
    assert all(type(v) is float for v in (numeric.V, numeric.alpha0, numeric.theta0, numeric.g))
    assert not numeric.symbolic


def test_published_dimensional_derivatives_are_finite_numbers_or_expressions():
    derivatives = {"Xu": -0.01, "Zw": -0.5, "Mq": -0.4, "Mw": -0.003}
    model = LinearModel.from_dimensional_derivatives(V=200.0, longitudinal=derivatives)
    same = LinearModel.from_dimensional_derivatives(
        V=200.0, longitudinal={**derivatives, "Mq": np.float32(-0.4), "Xu": sp.Float(-0.01)}
    )
    np.testing.assert_allclose(same.A, model.A, rtol=1e-7, atol=0)  # float32's -0.4
    for value, error, message in ((math.nan, ValueError, "got nan"), (sp.nan, ValueError, "nan"),
                                  ("-0.4", TypeError, "got str '-0.4'")):  # fmt: skip
        with pytest.raises(error, match=rf"^derivative Mq must be a finite number or a sympy "
                                        rf"expression.*{message}"):  # fmt: skip
            LinearModel.from_dimensional_derivatives(
                V=200.0, longitudinal={**derivatives, "Mq": value}
            )
