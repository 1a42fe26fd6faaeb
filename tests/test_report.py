"""mecvoo.report.analyze: the analysis object, its tables, figures, HTML and JSON.

Oracles: the rigid-body transfer of moments (moving the centre of gravity), the load factor of
a steady pull-up (n/alpha), the convergence of the linear and nonlinear responses as the square
of the input (issue 12's check), an HTML parser and a strict JSON parser for the renderings.
"""

from __future__ import annotations

import base64
import io
import json
import math
from dataclasses import replace
from html.parser import HTMLParser

import numpy as np
import pytest
import sympy as sp

from mecvoo.aircraft import BUNDLED, load_aircraft, static_analysis
from mecvoo.errors import TrimError
from mecvoo.flight_model import flight_model
from mecvoo.report import analyze, shift_cg
from mecvoo.report.render import SCHEMA, SECTIONS
from mecvoo.trim import trim

CRUISE = {"V": 230.0, "h": 10000.0}


@pytest.fixture(scope="module")
def airbus():
    return analyze("airbus_course", **CRUISE)


@pytest.fixture(scope="module")
def airbus_html(airbus):
    return airbus.to_html()


def _plain(value, where="tables"):
    """Only dicts, lists, str, int, float, bool and None: no numpy, no pandas."""
    if isinstance(value, dict):
        for key, item in value.items():
            assert isinstance(key, str), where
            _plain(item, f"{where}.{key}")
    elif isinstance(value, list):
        for k, item in enumerate(value):
            _plain(item, f"{where}[{k}]")
    else:
        assert value is None or type(value) in (str, int, float, bool), (where, type(value))


# --- the analysis ---------------------------------------------------------------------------------


def test_tables_are_plain_data(airbus):
    tables = airbus.tables()
    assert set(tables) == {"static", "trim", "modes", "approximations", "handling_qualities",
                           "responses", "failures"}  # fmt: skip
    _plain(json.loads(airbus.to_json()), "json")
    for name, rows in tables.items():
        assert isinstance(rows, list)
        for row in rows:
            assert isinstance(row, dict)
            for key, value in row.items():
                if isinstance(value, (dict, list)):
                    _plain(value, f"{name}.{key}")
                else:
                    assert value is None or type(value) in (str, int, float, bool), (name, key)


def test_the_cruise_of_the_course_airbus(airbus):
    """The trim is the full 6-DOF one (residual at round-off), the modes are the five classical
    ones with the neutral integrators left out, and every rated mode has a Level."""
    (point,) = airbus.points
    assert float(np.max(np.abs(point.trim.residual))) < 1e-9
    assert {"short_period", "phugoid", "dutch_roll", "roll", "spiral"} <= set(point.modes)
    assert set(point.neutral) == {"heading", "x_position", "y_position"}
    assert (airbus.aircraft_class, airbus.category) == ("III", "B")
    assert airbus.class_origin == "class from the aircraft file, category from the aircraft file"
    verdicts = {row["criterion"]: row["verdict"] for row in point.handling_table()}
    assert set(verdicts) == {"phugoid", "short_period_frequency", "short_period_damping",
                             "dutch_roll", "roll_mode", "spiral"}  # fmt: skip
    assert all(v.startswith("Level") for v in verdicts.values()), verdicts


def test_approximations_are_compared_with_the_exact_modes(airbus):
    (point,) = airbus.points
    rows = point.approximations_table()
    assert {row["mode"] for row in rows} == {"short_period", "phugoid", "roll", "spiral",
                                             "dutch_roll"}  # fmt: skip
    for row in rows:
        exact = point.modes[row["mode"]]
        assert row["exact_wn"] == pytest.approx(exact.wn if exact.oscillatory
                                                else abs(exact.eigenvalues[0]))  # fmt: skip
        assert row["wn_error"] == pytest.approx(row["wn"] / row["exact_wn"] - 1)
    sp = next(r for r in rows if r["approximation"] == "short_period_etkin")
    assert abs(sp["wn_error"]) < 0.02  # the short-period approximation is good in cruise


def test_n_alpha_against_a_steady_pull_up():
    """n/alpha = Q S CL_alpha / (m g) against the load factor of steady pull-ups at the same
    speed (n = 1 and 1.2): the two differ by the lift of the elevator deflection and pitch rate
    that the pull-up needs, which the approximation leaves out (here less than 10 %)."""
    aircraft = load_aircraft("airbus_course")
    result = analyze(aircraft, **CRUISE, responses=False)
    level = trim(aircraft, **CRUISE)
    pull = trim(aircraft, **CRUISE, load_factor=1.2)
    measured = 0.2 / (pull.alpha - level.alpha)
    assert result.points[0].n_alpha == pytest.approx(measured, rel=0.10)


# --- moving the centre of gravity -----------------------------------------------------------------


@pytest.mark.parametrize("name", ["airbus_course", "boeing747_power_approach"])
def test_shift_cg_transfers_the_moments(name):
    """Moving the CG aft by d along body x, the forces do not change and the body-axis moments
    about it are L, M - d Z, N + d Y (rigid-body transfer; the engines move with the data, so
    the thrust's share is exact). The shift refers the data's coefficients through the lift
    and the side force (wind axes), so it leaves out what the drag and the tilt of the wind axes
    add to the body forces, and for stability-axis data the rolling share of the yawing
    transfer: |dM| <= d Q S (CL (1 - cos a) + |CD sin a| + |CY sin a sin b|),
    |dL| <= |sin a d Y|, |dN| <= (1 - cos a) |d Y| + d Q S (|CY| (1 - cos b) + |CD sin b|)."""
    aircraft = load_aircraft(name)
    dh = 0.1
    moved = shift_cg(aircraft, dh)
    d = dh * aircraft.reference_geometry.c
    names = ("X", "Y", "Z", "L", "M", "N", "CL", "CD", "CY", "Q", "alpha", "beta")
    before, after = flight_model(aircraft), flight_model(moved)
    point = trim(before, V=100.0, h=0.0)
    state = point.state.copy()
    state[4] += 3.0  # v: sideslip
    state[9:12] += (0.05, 0.03, -0.04)  # p, q, r
    controls = point.controls + np.array([0.02, 0.03, -0.02, 0.0])
    parameters = after.default_parameters.copy()
    for k, parameter in enumerate(after.parameter_names):  # the trim's thrust law
        if parameter in ("V_e", "rho_e"):
            parameters[k] = point.parameters[before.parameter_names.index(parameter)]
    old = dict(zip(names, before.output_function(names)(*state, *controls, *point.parameters),
                   strict=True))  # fmt: skip
    new = dict(zip(names, after.output_function(names)(*state, *controls, *parameters),
                   strict=True))  # fmt: skip
    for force in ("X", "Y", "Z", "CL", "CD"):
        assert new[force] == pytest.approx(old[force], rel=1e-12, abs=1e-6)
    a, b = float(old["alpha"]), float(old["beta"])
    dY, dZ, dQS = d * old["Y"], d * old["Z"], d * old["Q"] * aircraft.reference_geometry.S
    CL, CD, CY = (abs(float(old[k])) for k in ("CL", "CD", "CY"))
    pitch = dQS * (
        CL * (1 - math.cos(a)) + CD * abs(math.sin(a)) + CY * abs(math.sin(a) * math.sin(b))
    )
    yaw = (1 - math.cos(a)) * abs(dY) + dQS * (CY * (1 - math.cos(b)) + CD * abs(math.sin(b)))
    assert abs(new["M"] - (old["M"] - dZ)) <= 1.01 * pitch + 1e-6
    assert abs(new["L"] - old["L"]) <= 1.01 * abs(math.sin(a) * dY) + 1e-6
    assert abs(new["N"] - (old["N"] + dY)) <= 1.01 * yaw + 1e-6
    assert abs(dZ) > 20 * pitch and abs(dY) > 10 * yaw  # the test sees the transfer itself


def test_moving_the_cg_to_the_neutral_point_removes_the_pitch_stiffness():
    """With the CG shifted aft by the static margin -Cm_alpha/CL_alpha, the data's neutral
    point, the static margin is zero and the short period loses its stiffness."""
    aircraft = load_aircraft("airbus_course")
    margin = -aircraft.aerodynamics["Cm_alpha"] / aircraft.aerodynamics["CL_alpha"]
    base = analyze(aircraft, **CRUISE, responses=False)
    neutral = analyze(aircraft, **CRUISE, cg=margin, responses=False)
    rows = {r["quantity"]: r["value"] for r in neutral.static_table()}
    assert rows["static margin h_n - h"] == pytest.approx(0.0, abs=1e-12)
    assert abs(neutral.aircraft.aerodynamics["Cm_alpha"]) < 1e-12
    wn = neutral.points[0].modes["short_period"].wn
    assert wn < 0.5 * base.points[0].modes["short_period"].wn
    assert any("centre of gravity moved" in note for note in neutral.notes)


@pytest.fixture
def geometry_only(tmp_path):
    """The bundled light aircraft's geometry alone (its file up to the flight data)."""
    text = (BUNDLED / "light_aircraft.toml").read_text()
    path = tmp_path / "geometry.toml"
    path.write_text(text[: text.index("[mass]")])
    return path


def test_geometry_only_aircraft_gives_its_static_analysis(geometry_only):
    result = analyze(geometry_only)
    assert result.points == [] and result.failures == []
    expected = static_analysis(load_aircraft(geometry_only))
    rows = {r["quantity"]: r["value"] for r in result.static_table()}
    assert rows["static margin h_n - h"] == pytest.approx(expected.static_margin)
    assert rows["neutral point x (aft of the nose)"] == pytest.approx(expected.neutral_point_x)
    assert any("no flight data" in note for note in result.notes)
    moved = analyze(geometry_only, cg=0.05)
    rows_moved = {r["quantity"]: r["value"] for r in moved.static_table()}
    assert rows_moved["centre of gravity h"] == pytest.approx(rows["centre of gravity h"] + 0.05)


def test_an_aircraft_with_geometry_and_flight_data():
    """The light aircraft's estimated flight data fly, and its static margin is given twice:
    from the data's Cm_alpha/CL_alpha and from the vortex lattice of its geometry."""
    result = analyze("light_aircraft", responses=False)
    sources = {r["source"].split(" ")[0] for r in result.static_table()}
    assert sources == {"data", "vortex"}
    assert (result.aircraft_class, result.category) == ("I", "B")  # 1089 kg, by mass
    assert any("estimated (not measured) coefficients" in n for n in result.notes)


# --- responses ------------------------------------------------------------------------------------


def test_linear_and_nonlinear_doublets_converge_as_the_square_of_the_input():
    """Issue 12: the nonlinear and linear responses agree for small inputs, their difference
    shrinking at least as the square of the input. Halving the doublet divides the elevator's
    difference by 4; the aileron's and rudder's by 8 -- the lateral response of symmetric
    flight is odd in the input, so it has no quadratic term (and a cubic one)."""
    # a step of 0.02 s: RK4's own error (1e-6 of the peak) stays below the aileron's cubic
    # difference (1e-5 of the peak), which the default step (0.1 s here) would blur
    big = analyze("airbus_course", **CRUISE, doublet=math.radians(1.0), dt=0.02)
    small = analyze("airbus_course", **CRUISE, doublet=math.radians(0.5), dt=0.02)
    expected = {"delta_e": 4.0, "delta_a": 8.0, "delta_r": 8.0}
    for control, power in expected.items():
        a, b = big.points[0].responses[control], small.points[0].responses[control]
        for name in a.linear:
            difference = np.max(np.abs(a.nonlinear[name] - a.linear[name]))
            ratio = difference / np.max(np.abs(b.nonlinear[name] - b.linear[name]))
            assert ratio == pytest.approx(power, rel=0.05), (control, name, ratio)
            assert difference < 0.1 * np.max(np.abs(a.linear[name]))


def test_rounded_inertias_are_flown_with_their_warning_in_the_notes():
    """The course's Mirage III inertias (Ixx 9000, Iyy 50000, Izz 60000 kg m^2) miss the
    triangle inequality Ixx + Iyy >= Izz by 1.7 %: simulate flies them with a ValidityWarning,
    which the report keeps in its notes (not as a warning of its own)."""
    result = analyze("mirage_iii_course", V=150.0, h=0.0)
    pairs = result.points[0].responses
    assert all(pair.nonlinear is not None for pair in pairs.values())
    assert any("nonlinear equations warned" in n and "triangle inequality" in n
               for n in result.notes)  # fmt: skip
    assert (result.aircraft_class, result.category) == ("IV", "A")


def test_inertias_no_body_can_have_are_flown_linear_only():
    """With Izz 50 % beyond Ixx + Iyy the nonlinear equations refuse the data: the report says
    why and keeps the linear responses."""
    aircraft = load_aircraft("navion")
    mass = aircraft.mass
    impossible = replace(aircraft, mass=replace(mass, Izz=1.5 * (mass.Ixx + mass.Iyy)))
    result = analyze(impossible)
    pairs = result.points[0].responses
    assert all(pair.nonlinear is None for pair in pairs.values())
    assert all(np.all(np.isfinite(v)) for pair in pairs.values() for v in pair.linear.values())
    assert any("were not flown" in n and "triangle inequality" in n for n in result.notes)
    rows = result.points[0].responses_table()
    assert all(math.isnan(row["peak_nonlinear"]) for row in rows)
    page = _Page()
    page.feed(result.to_html())
    assert "responses" in page.sections


def test_no_lateral_data_no_lateral_modes():
    result = analyze("airbus_course_lecture12", **CRUISE)
    point = result.points[0]
    assert {"dutch_roll", "roll", "spiral"}.isdisjoint(point.modes)
    assert list(point.responses) == ["delta_e"]
    assert not [r for r in point.handling_table() if r["paragraph"].startswith("3.3")]
    assert any("no lateral-directional data" in note for note in result.notes)


# --- class, category, conditions, sweeps, errors --------------------------------------------------


def test_class_and_category_options_override_the_file(tmp_path):
    result = analyze("airbus_course", **CRUISE, aircraft_class="ii", category="c",
                     responses=False)  # fmt: skip
    assert (result.aircraft_class, result.category) == ("II-L", "C")
    assert result.class_origin == "class given, category given"
    # a file without them: Category B and the Class of its mass (the Navion, 1247 kg: I)
    lines = (BUNDLED / "navion.toml").read_text().splitlines()
    file = tmp_path / "plain.toml"
    file.write_text("\n".join(line for line in lines if not line.startswith(("class", "category"))))
    plain = analyze(file, responses=False)
    assert (plain.aircraft_class, plain.category) == ("I", "B")
    assert plain.class_origin == "class by mass (default; m = 1247.38 kg), category B (default)"


def test_mach_gives_the_airspeed_of_the_isa():
    from mecvoo.atmosphere import isa

    result = analyze("airbus_course", mach=0.7, h=10000.0, responses=False)
    point = result.points[0]
    assert point.trim.V == pytest.approx(0.7 * float(isa(10000.0).speed_of_sound))
    assert point.condition["mach"] == 0.7 and "M = 0.7" in point.label


@pytest.fixture
def stall_file(tmp_path):
    """The course's AIRBUS with a stall at 15 deg: no trim at 60 m/s."""
    text = (BUNDLED / "airbus_course.toml").read_text()
    file = tmp_path / "stall.toml"
    file.write_text(text.replace("[propulsion]", '[limits]\nalpha_max = "15 deg"\n\n[propulsion]'))
    return file


def test_a_sweep_analyses_every_point_and_lists_the_failures(stall_file):
    """A stall limit makes the slowest point untrimmable: it is listed, the others analysed,
    the progress callback called after each."""
    calls = []
    result = analyze(stall_file, V=[60.0, 150.0, 250.0], h=[0.0, 5000.0],
                     progress=lambda *args: calls.append(args))  # fmt: skip
    assert [c[:2] for c in calls] == [(k, 6) for k in range(1, 7)]
    assert result.sweep == {"V": [60.0, 150.0, 250.0], "h": [0.0, 5000.0]}
    assert len(result.points) + len(result.failures) == 6
    assert [f["condition"]["V"] for f in result.failures] == [60.0, 60.0]
    assert all(f["reason"] == "stall" for f in result.failures)
    assert all(p.responses is None for p in result.points)
    rows = result.sweep_table()
    assert len(rows) == 4 and {"short_period_wn", "dutch_roll_level", "roll_tau"} <= set(rows[0])
    assert set(result.tables()) == {"static", "sweep", "failures"}
    assert set(result.figures()) == {"root_map", "sweep"}


def test_one_untrimmable_condition_raises_naming_it(stall_file):
    with pytest.raises(TrimError, match=r"^V = 60 m/s, h = 0 m: no trim of AIRBUS .*alpha_max"):
        analyze(stall_file, V=60.0, h=0.0)


@pytest.mark.parametrize(
    ("arguments", "error", "message"),
    [
        ({"V": "fast"}, TypeError, r"^V must be an airspeed in \[1e-06, 100000\] m/s .*str 'fast'"),
        ({"V": float("nan")}, ValueError, r"^V must be an airspeed in .*, got nan$"),
        ({"V": [200.0, 3e5]}, ValueError, r"^V must be an airspeed .*, got 300000\.0 at index 1$"),
        ({"V": [[100.0]]}, ValueError, "V must be one number or a 1-d array"),
        ({"V": sp.Symbol("V")}, TypeError, r"^V must be .* \(this is numeric\), got the sympy"),
        ({"h": -6000.0, "V": 200.0}, ValueError, r"^h must be a height in \[-5000, 86000\] m"),
        (
            {"V": 200.0, "dt": 0.2},
            ValueError,
            r"^dt must be a time step in \(0, 0\.1\] s, got 0\.2$",
        ),
        ({"V": 200.0, "dt": "0.01"}, TypeError, r"^dt must be a time step .*, got str '0\.01'$"),
        ({"V": 200.0, "dt": sp.Symbol("h")}, TypeError, r"^analyze\(\) is numeric"),
        ({"V": 200.0, "mach": 0.6}, ValueError, "give V or mach, not both"),
        ({"V": 200.0, "cg": 2.0}, ValueError, "cg"),
        ({"V": 200.0, "aircraft_class": "V"}, ValueError, "aircraft_class must be one of"),
        ({"V": 200.0, "category": "D"}, ValueError, "category must be one of A, B, C"),
        ({}, ValueError, "gives no flight condition"),
    ],
)
def test_bad_arguments_name_the_parameter(arguments, error, message):
    with pytest.raises(error, match=message):
        analyze("airbus_course", **arguments)


def test_bad_aircraft_kind():
    with pytest.raises(TypeError, match="aircraft must be an Aircraft"):
        analyze(42, V=200.0)


# --- renderings -----------------------------------------------------------------------------------


class _Page(HTMLParser):
    def __init__(self):
        super().__init__()
        self.sections, self.images, self.headers, self.scripts, self.links = [], [], [], [], []

    def handle_starttag(self, tag, attrs):
        attrs = dict(attrs)
        if tag == "section":
            self.sections.append(attrs.get("id"))
        elif tag == "img":
            self.images.append((attrs.get("alt"), attrs.get("src")))
        elif tag == "script":
            self.scripts.append(attrs)
        elif tag == "link":
            self.links.append(attrs)


def _decoded_images(page):
    import matplotlib.image

    for alt, src in page.images:
        head, _, data = src.partition(",")
        assert head == "data:image/png;base64", alt
        raw = base64.b64decode(data, validate=True)
        assert raw[:8] == b"\x89PNG\r\n\x1a\n", alt
        yield alt, matplotlib.image.imread(io.BytesIO(raw), format="png")


def test_html_report_has_every_section_and_figure(airbus_html):
    page = _Page()
    page.feed(airbus_html)
    expected = ["condition", "trim", "static-stability", "modes", "approximations",
                "handling-qualities", "root-map", "mode-shapes", "responses", "notes"]  # fmt: skip
    assert page.sections == expected
    assert set(page.sections) <= set(SECTIONS)
    assert [alt for alt, _ in page.images] == ["root map", "mode shapes", "responses"]
    for alt, image in _decoded_images(page):
        assert image.ndim == 3 and image.shape[0] > 200 and image.shape[1] > 300, alt
        assert image[..., :3].std() > 0.05, alt  # not a blank picture
    assert not page.scripts and not page.links  # self-contained: no script, no stylesheet
    assert "http://" not in airbus_html and "https://" not in airbus_html
    for paragraph in ("3.2.1.2", "3.2.2.1.1", "3.2.2.1.2", "3.3.1.1", "3.3.1.2", "3.3.1.3"):
        assert paragraph in airbus_html


def test_jupyter_shows_the_same_report(airbus):
    fragment = airbus._repr_html_()
    assert fragment.startswith("<div class='mecvoo-report'>") and "<html" not in fragment
    page = _Page()
    page.feed(fragment)
    assert "handling-qualities" in page.sections and len(page.images) == 3


def test_sweep_report_plots_the_sweep(tmp_path):
    result = analyze("airbus_course", V=[150.0, 200.0, 250.0], h=10000.0)
    path = tmp_path / "sweep.html"
    result.write_html(path)
    page = _Page()
    page.feed(path.read_text())
    assert page.sections == ["condition", "static-stability", "root-map", "sweep", "notes"]
    assert [alt for alt, _ in _decoded_images(page)] == ["root map", "sweep"]


def test_json_schema(airbus, tmp_path):
    path = tmp_path / "report.json"
    airbus.write_json(path)

    def refuse(constant):
        raise AssertionError(f"non-standard JSON constant {constant}")

    data = json.loads(path.read_text(), parse_constant=refuse)
    assert data["schema"] == SCHEMA
    assert set(data) == {"schema", "mecvoo", "aircraft", "handling_qualities", "cg_shift",
                         "notes", "static", "sweep", "points", "failures"}  # fmt: skip
    assert data["handling_qualities"]["standard"].startswith("MIL-F-8785C")
    (point,) = data["points"]
    assert set(point) == {"condition", "label", "trim", "modes", "neutral_modes",
                          "approximations", "approximation_model", "handling_qualities",
                          "mode_levels", "responses"}  # fmt: skip
    modes = {m["mode"]: m for m in point["modes"]}
    assert modes["roll"]["period"] is None and modes["roll"]["time_constant"] > 0
    assert modes["short_period"]["eigenvalues"][0][1] > 0
    rows = point["handling_qualities"]
    for row in rows:
        assert set(row) >= {"mode", "criterion", "paragraph", "values", "level", "verdict",
                            "requirements", "notes", "provenance"}  # fmt: skip
        assert set(row["requirements"]) == {"level_1", "level_2", "level_3"}
    assert point["mode_levels"]["short_period"] in (1, 2, 3, None)
    assert {r["control"] for r in point["responses"]} == {"delta_e", "delta_a", "delta_r"}


def test_text_tables(airbus):
    text = airbus.text()
    for title in ("trim (full nonlinear 6-DOF)", "static stability", "modes (exact linear model)",
                  "textbook approximations", "handling qualities (MIL-F-8785C",
                  "responses to doublets"):  # fmt: skip
        assert title in text
    assert str(airbus) == text
