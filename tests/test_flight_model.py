"""The aircraft's flight model and its data files.

References:

* NASA CR-2144 (Heffley & Jewell, 1972), Boeing 747 flight condition 2 (power approach): the
  nondimensional derivatives of Table IX-2 are the bundled aircraft; linearised by mecvoo's
  exact Jacobian at the flight condition of Table IX-3, its dimensional derivatives must be
  the ones Table IX-4 prints (three significant figures);
* the linear model built from the same coefficients by the independent formulas of
  :func:`mecvoo.linear.dimensional_derivatives` (Etkin & Reid's and CR-2144's definitions);
* the 1976 standard atmosphere (:func:`mecvoo.atmosphere.isa`) for the symbolic one;
* the rigid body of :func:`mecvoo.dynamics.rigid_body`, which the aircraft's model must be
  when its forces vanish.
"""

import json
import math
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
import sympy as sp

from mecvoo import rad
from mecvoo._codegen import lambdify
from mecvoo.aircraft import bundled_aircraft, load_aircraft
from mecvoo.atmosphere import isa, isa_expressions
from mecvoo.controls import Doublet, Step, control_inputs, fly
from mecvoo.dynamics import rigid_body
from mecvoo.errors import ValidityWarning
from mecvoo.flight_model import flight_model
from mecvoo.linear import LinearModel, linearize
from mecvoo.trim import trim
from mecvoo.units import ft

DATA = json.loads((Path(__file__).parent / "data" / "cr2144_boeing747.json").read_text())


@pytest.fixture(scope="module")
def b747():
    return trim(load_aircraft("boeing747_power_approach"), V=278 * ft, h=0.0)


# --- the bundled data -------------------------------------------------------------------------


def test_every_bundled_aircraft_loads_with_its_source():
    names = bundled_aircraft()
    assert {"airbus_course", "mirage_iii_course", "boeing747_power_approach", "navion",
            "light_aircraft"} <= set(names)  # fmt: skip
    for name, source in names.items():
        assert source, f"{name} has no [source] reference"
        aircraft = load_aircraft(name)
        if aircraft.aerodynamics is not None:
            assert aircraft.flies


def test_bundled_data_are_the_printed_values():
    # CR-2144 Table IX-2 and IX-3 (flight condition 2), through the unit parser
    b747 = load_aircraft("boeing747_power_approach")
    printed = DATA["fc2_power_approach"]
    condition = printed["flight_condition_TableIX3"]
    assert b747.mass.m * 9.80665 == pytest.approx(
        condition["weight_lb"] * 4.4482216152605, rel=1e-12
    )
    assert b747.mass.Ixz == pytest.approx(condition["Ixz_slugft2"] * 14.593902937206364 * ft**2)
    nondimensional = printed["nondimensional_TableIX2_per_rad"]
    aero = b747.aerodynamics
    assert aero["Cm_q"] == nondimensional["Cm_q"] and aero["Cl_da"] == nondimensional["Cl_delta_a"]
    alpha_ref = rad(5.7)
    assert aero["CL0"] + aero["CL_alpha"] * alpha_ref == pytest.approx(nondimensional["CL"])
    # the course's AIRBUS as printed on its lecture slides (lectures 13, 18, 23-25)
    airbus = load_aircraft("airbus_course")
    assert airbus.aerodynamics["Cm_q"] == -15.0 and airbus.aerodynamics["Cl_p"] == -13.0
    assert airbus.aerodynamics.rate_reference == "l/V"
    assert airbus.aerodynamics.control_signs == "french"
    assert load_aircraft("airbus_course_lecture12").aerodynamics["k"] == 0.05  # not merged


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("[mass]\nIxx = 1\nIyy = 1\nIzz = 1", "exactly one of m"),
        ('[mass]\nm = "10 kg"\nIxx = 1\nIyy = 1', "moments of inertia Izz are required"),
        ('[mass]\nm = "10 m"\nIxx = 1\nIyy = 1\nIzz = 1', "does not have the dimension of mass"),
        ('[mass]\nm = "1e400 kg"\nIxx = 1\nIyy = 1\nIzz = 1', "not a finite number"),
        ("[mass]\nm = -3.0\nIxx = 1\nIyy = 1\nIzz = 1", "positive mass"),
        ('[reference]\nS = 1\nc = 1\n[aerodynamics]\naxes = "wind"', "axes must be one of"),
        ('[reference]\nS = 1\nc = 1\n[aerodynamics]\ncontrol_signs = "us"', "control_signs"),
        ("[reference]\nS = 1\nc = 1\n[aerodynamics]\nCm_de = 0.5", "wrong sign for control_signs"),
        ("[reference]\nS = 1\nc = 1\n[aerodynamics]\nCL_ref = 0.5", "need alpha_ref"),
        (
            '[reference]\nS = 1\nc = 1\n[aerodynamics]\nCL_alpha = "0.087 /m"',
            "dimension of per_angle",
        ),
        ("[reference]\nS = 1\nc = 1\n[aerodynamics]\nCn_beta = 0.1", "reference.b"),
        ("[reference]\nS = 1\nc = 1\n[aerodynamics]\nCL_beta = 0.1", "unknown keys"),
        ("[aerodynamics]\nCL_alpha = 5.0", r"needs a \[reference\] table"),
    ],
)
def test_bad_files_name_the_file_key_and_value(tmp_path, text, message):
    path = tmp_path / "bad.toml"
    path.write_text(text)
    with pytest.raises(ValueError, match=message) as caught:
        load_aircraft(path)
    assert "bad.toml" in str(caught.value)


def test_per_degree_and_unit_entries(tmp_path):
    path = tmp_path / "units.toml"
    path.write_text(
        '[mass]\nweight = "2750 lbf"\nIxx = "1048 slug ft^2"\nIyy = "3000 slug ft^2"\n'
        'Izz = "3530 slug ft^2"\n[reference]\nS = "184 ft^2"\nc = "5.7 ft"\nb = "33.4 ft"\n'
        '[aerodynamics]\nCL_alpha = "0.0775 /deg"\nCm_q = -9.96\n'
    )
    aircraft = load_aircraft(path)
    assert aircraft.aerodynamics["CL_alpha"] == pytest.approx(0.0775 * 180 / math.pi)
    assert aircraft.reference_geometry.S == pytest.approx(184 * ft**2)
    assert aircraft.mass.Ixx == pytest.approx(1048 * 14.593902937206364 * ft**2)
    assert "CL_q" in aircraft.aerodynamics.assumed_zero


# --- the model ------------------------------------------------------------------------------


def test_without_forces_the_model_is_the_rigid_body():
    # zero aerodynamics and thrust: the aircraft's equations are the rigid body's, gravity only
    airbus = load_aircraft("airbus_course")
    model = flight_model(airbus, atmosphere="constant")
    names = model.parameter_names
    parameters = model.default_parameters.copy()
    for name in names:
        if name[:2] in ("CL", "CD", "Cm", "CY", "Cl", "Cn") or name == "k":
            parameters[names.index(name)] = 0.0
    rng = np.random.default_rng(3)
    body = rigid_body()
    body_parameters = [parameters[names.index(n)] for n in body.parameter_names]
    for _ in range(5):
        state = rng.normal(size=12) * [1, 1, 100, 50, 5, 5, 1, 0.3, 0.3, 0.1, 0.1, 0.1]
        state[3] += 150.0
        got = model.compile()(state, [0.1, -0.1, 0.05, 0.0], parameters)
        expected = body.compile()(state, np.zeros(6), body_parameters)
        np.testing.assert_allclose(got, expected, rtol=1e-13, atol=1e-13)


def test_lift_and_drag_in_the_wind_frame():
    # an independent construction: lift normal to the relative wind, drag along it, rotated to
    # body axes by the stability-axes DCM: X = L sin(alpha) - D cos(alpha), Z = -L cos - D sin
    mirage = load_aircraft("mirage_iii_course")
    model = flight_model(mirage, atmosphere="constant")
    V, alpha = 180.0, rad(4.0)
    state = [0, 0, 0, V * math.cos(alpha), 0, V * math.sin(alpha), 0, alpha, 0, 0, 0, 0]
    controls = [rad(-2.0), 0, 0, 0.0]
    X, Z, CL, CD = model.output_function(("X", "Z", "CL", "CD"))(
        *state, *controls, *model.default_parameters
    )
    a = mirage.aerodynamics
    assert CL == pytest.approx(a["CL_alpha"] * alpha + a["CL_de"] * rad(-2.0), rel=1e-14)
    assert CD == pytest.approx(a["CD0"] + a["k"] * CL**2, rel=1e-14)
    QS = 0.5 * 1.225 * V**2 * mirage.reference_geometry.S
    assert X == pytest.approx(QS * (CL * math.sin(alpha) - CD * math.cos(alpha)), rel=1e-13)
    assert Z == pytest.approx(-QS * (CL * math.cos(alpha) + CD * math.sin(alpha)), rel=1e-13)


def test_the_symbolic_atmosphere_is_the_standard_one():
    # compiled as the models compile it (constants printed exactly): within 2e-14 of isa()
    # below 80 km (8.4e-15 measured; sympy's own lambdify, 15-digit constants: 2.4e-13)
    h = sp.Symbol("h")
    state = isa_expressions(h)
    outputs = [state.density, state.pressure, state.temperature, state.speed_of_sound]
    evaluate = lambdify(h, outputs, "math")
    for height in np.linspace(-5000.0, 79999.0, 851):
        reference = isa(float(height))
        values = evaluate(float(height))
        np.testing.assert_allclose(
            values,
            [reference.density, reference.pressure, reference.temperature,
             reference.speed_of_sound],
            rtol=2e-14,
        )  # fmt: skip


def test_the_equations_display_with_the_data_as_symbols():
    model = flight_model(load_aircraft("airbus_course"))
    forces = model.forces()
    assert sp.Symbol("Cm_alpha", real=True) in forces["Cm"].free_symbols
    assert r"C_{m \alpha}" in model._repr_latex_() or "Cm" in model._repr_latex_()


# --- CR-2144: nondimensional -> nonlinear model -> exact linearisation -> printed table ----------

#: Table IX-4 FC2 is printed in ft, s, rad; the conversion of each derivative to SI.
_TO_SI = {"Xu": 1, "Xw": 1, "Zu": 1, "Zw": 1, "Zwd": 1, "Zq": ft, "Mu": 1 / ft, "Mw": 1 / ft,
          "Mwd": 1 / ft, "Mq": 1, "Xde": ft, "Zde": ft, "Mde": 1}  # fmt: skip
#: Three significant figures are printed (half a unit of the third: 0.5 %; 0.75 % allowed),
#: except where the data of Table IX-2 do not hold what the printed value includes: Xde
#: (Table IX-2 gives no CD_delta_e: 3.5 %), Xw (2.9 %: CD_alpha and the thrust's share), Xu
#: (2 %) and Mu (2.7 %: the small difference of the Mach and the thrust-moment terms, with the
#: thrust arm of the FC9 row).
_TOLERANCE = {"Xde": 0.04, "Xw": 0.035, "Xu": 0.025, "Mu": 0.03}


def test_cr2144_dimensional_derivatives_from_the_nonlinear_model(b747):
    derived = linearize(b747).derivatives
    printed = DATA["fc2_power_approach"]["longitudinal_TableIX4"]
    for name, value in printed.items():
        expected = value * _TO_SI[name]
        tolerance = _TOLERANCE.get(name, 0.0075)
        assert derived[name] == pytest.approx(expected, rel=tolerance), name


def test_exact_linearisation_equals_the_textbook_formulas(b747):
    # two independent routes from the same coefficients: mecvoo.linear's formulas of the
    # dimensional derivatives (Etkin & Reid ch. 4), and the Jacobian of the nonlinear model
    aircraft = b747.model.aircraft
    coefficients = {
        k: v for k, v in aircraft.aerodynamics.coefficients.items() if k not in ("CL0", "Cm0")
    }  # the trim CL and CD are given instead
    route = LinearModel.from_coefficients(
        coefficients, V=float(b747.V), rho=float(b747.rho), m=aircraft.mass.m,
        S=aircraft.reference_geometry.S, c=aircraft.reference_geometry.c,
        b=aircraft.reference_geometry.b, Ixx=aircraft.mass.Ixx, Iyy=aircraft.mass.Iyy,
        Izz=aircraft.mass.Izz, Ixz=aircraft.mass.Ixz, alpha0=float(b747.alpha),
        CL=float(b747.CL), CD=float(b747.CD), rate_reference="c/2V", mach=0.249,
        thrust_angle=aircraft.propulsion.thrust_angle, thrust_arm=10 * ft,
    )  # fmt: skip
    exact = linearize(b747).derivatives
    for name in ("Zw", "Zq", "Mw", "Mq", "Mwd", "Zde", "Mde", "Lp", "Nr", "Nb", "Lb"):
        assert exact[name] == pytest.approx(route.derivatives[name], rel=0.01), name


def test_linear_and_nonlinear_responses_agree_to_second_order():
    # a small smooth elevator doublet (one sine period, so that the time discretisation of
    # both responses is negligible): the nonlinear response minus the linear one shrinks as
    # the square of the amplitude
    start = trim(load_aircraft("airbus_course"), V=200.0, h=3000.0)
    model = linearize(start).longitudinal(ignore_coupling=True)
    from mecvoo.linear import response

    errors = []
    for amplitude in (rad(0.5), rad(0.25)):

        def schedule(t, amplitude=amplitude):
            return amplitude * np.sin(np.pi * (t - 1.0)) * ((t >= 1.0) & (t <= 3.0))

        nonlinear = fly(start, 8.0, dt=0.01, delta_e=schedule, engine="numpy")
        t = nonlinear.t
        inputs = np.zeros((len(model.inputs), t.size))
        inputs[model.inputs.index("delta_e")] = [schedule(time) for time in t]
        linear = response(model, inputs, t)
        index = model.states.index("theta")
        deviation = nonlinear["theta"] - float(start.theta)
        errors.append(np.max(np.abs(deviation - linear.states[index])))
    assert errors[0] / errors[1] == pytest.approx(4.0, rel=0.15)


def test_control_schedules():
    assert Step(1.0, 2.0)(0.5) == 0.0 and Step(1.0, 2.0)(1.0) == 2.0
    doublet = Doublet(1.0, 0.5, 3.0)
    assert [doublet(t) for t in (0.9, 1.0, 1.4, 1.5, 1.9, 2.0)] == [0, 3, 3, -3, -3, 0]
    with pytest.raises(ValueError, match="duration must be a duration in seconds"):
        Doublet(1.0, -0.5, 3.0)
    start = trim(load_aircraft("mirage_iii_course"), V=150.0, h=0.0)
    inputs = control_inputs(start, delta_e=Step(0.5, rad(1.0)))
    np.testing.assert_allclose(inputs(1.0, start.state, start.parameters)[0],
                               start.delta_e + rad(1.0))  # fmt: skip
    with pytest.raises(TypeError, match="delta_a must be None, a Step"):
        control_inputs(start, delta_a=3.0)
    with pytest.warns(ValidityWarning, match="triangle inequality"):  # the course's data
        numba_flight = fly(start, 2.0, dt=0.01, delta_e=Step(0.5, rad(1.0)), engine="numba")
    with pytest.warns(ValidityWarning, match="triangle inequality"):
        numpy_flight = fly(start, 2.0, dt=0.01, delta_e=Step(0.5, rad(1.0)), engine="numpy")
    np.testing.assert_allclose(numba_flight.states, numpy_flight.states, rtol=1e-12, atol=1e-9)


def test_a_longitudinal_only_data_set_flies_symmetric(b747):
    lecture12 = trim(load_aircraft("airbus_course_lecture12"), V=220.0, h=0.0)
    assert lecture12.beta == 0.0 and lecture12.delta_a == 0.0
    assert np.max(np.abs(lecture12.residual)) < 1e-12
    assert replace(load_aircraft("airbus_course_lecture12")).aerodynamics["Cn_beta"] == 0.0


def test_a_linearisation_pickles_and_copies_with_its_derivatives(b747):
    # its derivatives are computed when first read; a pickle or a copy carries their values
    # (a plain dict), not the trim's compiled model
    import copy
    import pickle

    model = linearize(b747)
    restored = pickle.loads(pickle.dumps(model))
    assert type(restored.derivatives) is dict
    assert restored.derivatives == dict(model.derivatives)
    np.testing.assert_array_equal(restored.A, model.A)
    assert restored.modes()["short_period"].wn == model.modes()["short_period"].wn
    assert dict(copy.deepcopy(model).derivatives) == dict(model.derivatives)
