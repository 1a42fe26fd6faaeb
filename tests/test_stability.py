"""Static stability: the classical build-up, checked symbolically and by independent routes.

Two self-consistent configurations, a model aircraft and a light aircraft
(``tests/stability_models.py``), are verified against a direct computation: forces of the
wing-body and the tail placed at stations in metres, the tail's chord set at Etkin & Reid's
incidence ``i_t`` (leading edge down), moments summed about the CG, derivatives by central
differences, and the neutral point, stick-free neutral point and manoeuvre point found as roots
with ``scipy.optimize.brentq``. Closed forms are compared with sympy's own derivations (solving
the trim and pull-up equations), strip-theory estimates with quadrature, Munk's factor with
Lamb's integrals, and the flight-test neutral point with synthetic data from a known ``h_n``.
The conventions (Etkin's ``C_m0``, the angle of attack from the aircraft's zero-lift line, the
tail incidence's sign, the rate references, the stick-free helpers, downwash estimates) are
tested in ``tests/test_stability_conventions.py``, :class:`LongitudinalConfiguration` in
``tests/test_stability_configuration.py``.
"""

import math

import mpmath
import numpy as np
import pytest
import sympy as sp
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from scipy.integrate import quad, solve_ivp
from scipy.optimize import brentq
from stability_models import (
    G0,
    LIGHT,
    MODEL,
    direct,
    direct_cm_alpha,
    direct_trim,
    zero_lift_alpha_wb,
)

from mecvoo.stability import (
    CG_FRACTION_RANGE,
    Cl_beta_dihedral,
    Cl_beta_sweep,
    Cl_beta_vertical_tail,
    Cl_beta_wing_position,
    CL_delta_e_tail,
    CL_q_tail,
    Cm_0_wing_tail,
    Cm_alpha_from_neutral_point,
    Cm_alpha_fuselage_munk,
    Cm_alpha_wing_tail,
    Cm_delta_e_tail,
    Cm_q_tail,
    Cn_beta_fuselage_munk,
    Cn_beta_vertical_tail,
    aircraft_lift_coefficient,
    aircraft_lift_curve_slope,
    dChe_dCL_wing_tail,
    downwash_at_tail,
    elevator_angle_to_trim,
    elevator_per_g,
    elevator_trim_gradient,
    free_elevator_angle,
    free_elevator_factor,
    hinge_moment_coefficient,
    horizontal_tail_area,
    jet_intake_Cm_alpha,
    longitudinal_trim,
    mac_fraction,
    mac_station,
    maneuver_point,
    mass_parameter,
    munk_factor,
    neutral_point,
    neutral_point_from_trim,
    pitching_moment_about,
    pitching_moment_coefficient,
    propeller_normal_force_Cm_alpha,
    pull_up,
    static_margin,
    stick_force,
    stick_force_per_g,
    stick_force_speed_gradient,
    stick_force_to_trim,
    stick_free_neutral_point,
    tail_angle_of_attack,
    tail_volume_ratio,
    tail_volume_ratio_at_cg,
    tail_volume_ratio_for_neutral_point,
    thrust_dCm_dCL,
    thrust_pitching_moment,
    vertical_tail_volume_ratio,
    wing_body_angle_of_attack,
)


def derivatives(plane, h):
    """The closed-form derivatives about the CG h, alpha from the aircraft's zero-lift line."""
    V_H = plane.V_H(h)
    return {
        "Cm_0": Cm_0_wing_tail(
            plane.Cm_ac,
            plane.a_wb,
            plane.a_t,
            plane.V_bar,
            plane.x,
            plane.eta,
            plane.eps_0,
            plane.deps,
            plane.i_t,
        ),
        "Cm_alpha": Cm_alpha_wing_tail(
            h, plane.h_nwb, plane.a_wb, plane.a_t, V_H, plane.eta, plane.deps
        ),
        "Cm_delta": Cm_delta_e_tail(plane.a_e, V_H, plane.eta),
        "CL_alpha": aircraft_lift_curve_slope(
            plane.a_wb, plane.a_t, plane.x, plane.eta, plane.deps
        ),
        "CL_delta": CL_delta_e_tail(plane.a_e, plane.x, plane.eta),
    }


def alpha_wb_of(plane, alpha):
    """The wing-body angle of attack of the aircraft's ``alpha``."""
    return wing_body_angle_of_attack(
        alpha, plane.a_wb, plane.a_t, plane.x, plane.eta, plane.eps_0, plane.deps, plane.i_t
    )


def h_n_of(plane):
    return neutral_point(
        plane.h_nwb, plane.a_wb, plane.a_t, plane.V_bar, plane.eta, plane.deps, S_t_over_S=plane.x
    )


def h_n_free_of(plane):
    return stick_free_neutral_point(
        plane.h_nwb,
        plane.a_wb,
        plane.a_t,
        plane.V_bar,
        plane.eta,
        plane.deps,
        S_t_over_S=plane.x,
        CL_delta_e_t=plane.a_e,
        b1=plane.b1,
        b2=plane.b2,
    )


# --- symbolic identities -----------------------------------------------------------------------

h, h_nwb, h_n_s, a_wb, a_t, a_e, Vbar, x, eta, de = sp.symbols(
    "h h_nwb h_n a_wb a_t a_e Vbar_H x eta epsilon_alpha", real=True
)
b1, b2 = sp.symbols("b_1 b_2", real=True)


def test_neutral_point_with_symbols_is_etkins_formula():
    a = a_wb * (1 + a_t / a_wb * x * eta * (1 - de))  # Etkin & Reid, ch. 2, with eta
    etkin = h_nwb + a_t / a * eta * Vbar * (1 - de)
    result = neutral_point(h_nwb, a_wb, a_t, Vbar, eta, de, S_t_over_S=x)
    assert sp.simplify(result - etkin) == 0
    # the common approximation a = a_wb (Nelson, ch. 2)
    approx = neutral_point(h_nwb, a_wb, a_t, Vbar, eta, de, S_t_over_S=0)
    assert sp.simplify(approx - (h_nwb + eta * Vbar * a_t / a_wb * (1 - de))) == 0


def test_neutral_point_needs_the_tail_area_ratio():
    with pytest.raises(TypeError, match="S_t_over_S"):
        neutral_point(h_nwb, a_wb, a_t, Vbar, eta, de)


def test_cm_alpha_about_any_cg_is_minus_a_times_static_margin():
    V_H = tail_volume_ratio_at_cg(Vbar, x, h, h_nwb)
    stiffness = Cm_alpha_wing_tail(h, h_nwb, a_wb, a_t, V_H, eta, de)
    a = aircraft_lift_curve_slope(a_wb, a_t, x, eta, de)
    hn = neutral_point(h_nwb, a_wb, a_t, Vbar, eta, de, S_t_over_S=x)
    assert sp.simplify(stiffness - Cm_alpha_from_neutral_point(h, hn, a)) == 0
    assert sp.simplify(stiffness + a * static_margin(hn, h)) == 0
    # Etkin's form with V_H_bar and the whole aircraft's a
    assert sp.simplify(stiffness - (a * (h - h_nwb) - a_t * eta * Vbar * (1 - de))) == 0
    # the sign: a CG behind the neutral point makes C_m_alpha positive
    aft, slope = sp.symbols("d a", positive=True)
    assert Cm_alpha_from_neutral_point(h_n_s + aft, h_n_s, slope).is_positive
    assert Cm_alpha_from_neutral_point(h_n_s - aft, h_n_s, slope).is_negative


def test_symbolic_moment_curve_differentiates_to_the_derivatives():
    """The build-up in alpha_wb; its derivatives and, at the aircraft's zero-lift angle,
    Etkin's C_m0 (found here by solving C_L = 0 with sympy)."""
    alpha, delta, Cmac, eps0, it = sp.symbols("alpha delta C_mac epsilon_0 i_t", real=True)
    V_H = tail_volume_ratio_at_cg(Vbar, x, h, h_nwb)
    Cm = pitching_moment_coefficient(
        alpha, h, h_nwb, Cmac, a_wb, a_t, V_H, eta, eps0, de, it, a_e, delta
    )
    assert (
        sp.expand(sp.diff(Cm, alpha) - Cm_alpha_wing_tail(h, h_nwb, a_wb, a_t, V_H, eta, de)) == 0
    )
    assert sp.expand(sp.diff(Cm, delta) - Cm_delta_e_tail(a_e, V_H, eta)) == 0
    CL = aircraft_lift_coefficient(alpha, a_wb, a_t, x, eta, eps0, de, it, a_e, delta)
    assert sp.expand(sp.diff(CL, alpha) - aircraft_lift_curve_slope(a_wb, a_t, x, eta, de)) == 0
    assert sp.expand(sp.diff(CL, delta) - CL_delta_e_tail(a_e, x, eta)) == 0
    zero_lift = sp.solve(CL.subs(delta, 0), alpha)[0]
    Cm_0 = Cm_0_wing_tail(Cmac, a_wb, a_t, Vbar, x, eta, eps0, de, it)
    assert sp.simplify(Cm.subs({alpha: zero_lift, delta: 0}) - Cm_0) == 0  # CG-free
    a0 = wing_body_angle_of_attack(0, a_wb, a_t, x, eta, eps0, de, it)
    assert sp.simplify(a0 - zero_lift) == 0
    assert downwash_at_tail(alpha, eps0, de) == eps0 + de * alpha


def test_tail_sizing_solves_the_neutral_point_formula_symbolically():
    hn, lc = sp.symbols("h_n l_c", positive=True)
    K, h_aft = hn - sp.Symbol("h_a"), sp.Symbol("h_a")
    sizing = horizontal_tail_area(
        K, h_aft, h_nwb, a_wb, a_t, lc * sp.Symbol("c"), sp.Symbol("c"), sp.Symbol("S"), eta, de
    )
    back = neutral_point(h_nwb, a_wb, a_t, sizing.V_H_bar, eta, de, S_t_over_S=sizing.S_t_over_S)
    assert sp.simplify(back - hn) == 0
    V = tail_volume_ratio_for_neutral_point(hn, h_nwb, a_wb, a_t, eta, de, S_t_over_S=x)
    assert sp.simplify(neutral_point(h_nwb, a_wb, a_t, V, eta, de, S_t_over_S=x) - hn) == 0


def test_trim_solves_the_two_equations():
    CL, Cm0, Cma, Cmd, CLa, CLd, CL0, al, dl = sp.symbols(
        "C_L C_m0 C_malpha C_mdelta C_Lalpha C_Ldelta C_L0 alpha delta"
    )
    solution = sp.solve([CL0 + CLa * al + CLd * dl - CL, Cm0 + Cma * al + Cmd * dl], [al, dl])
    trim = longitudinal_trim(CL, CLa, Cm0, Cma, Cmd, CLd, CL0)
    assert sp.simplify(trim.alpha - solution[al]) == 0
    assert sp.simplify(trim.delta_e - solution[dl]) == 0
    assert sp.simplify(elevator_angle_to_trim(trim.alpha, Cm0, Cma, Cmd) - trim.delta_e) == 0
    gradient = elevator_trim_gradient(Cma, Cmd, CLa, CLd)
    assert sp.simplify(sp.diff(trim.delta_e, CL) - gradient) == 0


def test_trim_needs_the_moment_derivatives_only_for_the_elevator():
    """alpha = C_L / a without C_m0 or C_m_delta (the elevator's lift neglected)."""
    CL, CLa, CL0 = sp.symbols("C_L C_Lalpha C_L0")
    trim = longitudinal_trim(CL, CLa, CL_0=CL0)
    assert trim.alpha == (CL - CL0) / CLa and trim.delta_e is None
    with pytest.raises(ValueError, match="Cm_0, Cm_alpha, Cm_delta must be given"):
        longitudinal_trim(0.5, 5.0, CL_delta=0.4)
    with pytest.raises(ValueError, match="Cm_delta must be given"):
        longitudinal_trim(0.5, 5.0, Cm_0=0.05, Cm_alpha=-1.0)


def test_trim_lines_of_the_build_up_meet_at_zero_lift_and_det_is_cg_free():
    """delta_trim(C_L = 0) and det do not depend on h: the flight-test method's premises."""
    Cmac, eps0, it, CL = sp.symbols("C_mac epsilon_0 i_t C_L", real=True)
    V_H = tail_volume_ratio_at_cg(Vbar, x, h, h_nwb)
    Cma = Cm_alpha_wing_tail(h, h_nwb, a_wb, a_t, V_H, eta, de)
    Cmd = Cm_delta_e_tail(a_e, V_H, eta)
    CLa = aircraft_lift_curve_slope(a_wb, a_t, x, eta, de)
    CLd = CL_delta_e_tail(a_e, x, eta)
    Cm0 = Cm_0_wing_tail(Cmac, a_wb, a_t, Vbar, x, eta, eps0, de, it)
    trim = longitudinal_trim(CL, CLa, Cm0, Cma, Cmd, CLd)
    assert sp.simplify(sp.diff(trim.delta_e.subs(CL, 0), h)) == 0
    assert sp.simplify(sp.diff(CLa * Cmd - Cma * CLd, h)) == 0
    # and the trim gradient is linear in h, vanishing at h_n
    gradient = sp.diff(trim.delta_e, CL)
    hn = neutral_point(h_nwb, a_wb, a_t, Vbar, eta, de, S_t_over_S=x)
    assert sp.simplify(sp.diff(gradient, h, 2)) == 0
    assert sp.simplify(gradient.subs(h, hn)) == 0


def test_trimmed_hinge_moment_slope_matches_sympy_derivation():
    Cmac, eps0, it, CL, b0, b3, dt = sp.symbols("C_mac epsilon_0 i_t C_L b_0 b_3 delta_t")
    V_H = tail_volume_ratio_at_cg(Vbar, x, h, h_nwb)
    trim = longitudinal_trim(
        CL,
        aircraft_lift_curve_slope(a_wb, a_t, x, eta, de),
        Cm_0_wing_tail(Cmac, a_wb, a_t, Vbar, x, eta, eps0, de, it),
        Cm_alpha_wing_tail(h, h_nwb, a_wb, a_t, V_H, eta, de),
        Cm_delta_e_tail(a_e, V_H, eta),
        CL_delta_e_tail(a_e, x, eta),
    )
    alpha_wb = wing_body_angle_of_attack(trim.alpha, a_wb, a_t, x, eta, eps0, de, it)
    alpha_t = tail_angle_of_attack(alpha_wb, it, eps0, de)
    Che = hinge_moment_coefficient(alpha_t, trim.delta_e, b1, b2, b0, b3, dt)
    slope = dChe_dCL_wing_tail(
        h, h_nwb, a_wb, a_t, Vbar, eta, de, S_t_over_S=x, CL_delta_e_t=a_e, b1=b1, b2=b2
    )
    assert sp.simplify(sp.diff(Che, CL) - slope) == 0


def test_elevator_per_g_vanishes_at_the_maneuver_point_symbolically():
    a, CW, mu, Cmq, Cmd, CLd = sp.symbols("a C_W mu C_mq C_mdelta C_Ldelta")
    per_g = elevator_per_g(CW, a * (h - h_n_s), Cmd, a, CLd, Cmq, mu)
    det = a * Cmd - a * (h - h_n_s) * CLd
    hm = maneuver_point(h_n_s, Cmq, mu)
    assert sp.simplify(per_g - (-CW * a * (h - hm) / det)) == 0
    # and the full pull-up solves the two increment equations, per g and per unit lift
    Cma, CLa, CLq, da, dd, n = sp.symbols("C_malpha C_Lalpha C_Lq da dd n")
    qhat = (n - 1) * CW / (2 * mu)
    solution = sp.solve(
        [CLa * da + CLd * dd + CLq * qhat - (n - 1) * CW, Cma * da + Cmd * dd + Cmq * qhat],
        [da, dd],
    )
    pu = pull_up(Cma, Cmd, CLa, CLd, Cmq, mu, CLq, CW)
    assert sp.simplify(solution[da] / (n - 1) - pu.dalpha_dn) == 0
    assert sp.simplify(solution[dd] / (n - 1) - pu.ddelta_dn) == 0
    assert sp.simplify(solution[dd] / ((n - 1) * CW) - pu.ddelta_dCL) == 0
    assert pull_up(Cma, Cmd, CLa, CLd, Cmq, mu, CLq).ddelta_dn is None  # C_W not given


# --- independent numerical routes ---------------------------------------------------------------


@pytest.mark.parametrize("plane", [MODEL, LIGHT], ids=["model", "light"])
def test_neutral_point_from_moments_summed_in_metres(plane):
    """C_m(alpha) from forces at stations, differentiated numerically; h_n by brentq."""
    for h_cg in (0.1, 0.3, 0.5):
        closed = derivatives(plane, h_cg)["Cm_alpha"]
        assert direct_cm_alpha(plane, h_cg) == pytest.approx(closed, abs=1e-10)
        # Etkin's C_m0: the moment at zero total lift, the same about every CG
        cm_at_zero_lift = direct(plane, zero_lift_alpha_wb(plane), 0.0, h_cg)[1]
        assert cm_at_zero_lift == pytest.approx(derivatives(plane, h_cg)["Cm_0"], abs=1e-14)
    numerical = brentq(lambda hh: direct_cm_alpha(plane, hh), 0.0, 1.5, xtol=1e-14)
    assert h_n_of(plane) == pytest.approx(numerical, abs=1e-10)
    # Nelson's approximation (a = a_wb) differs by a few per cent of the chord
    approx = neutral_point(
        plane.h_nwb, plane.a_wb, plane.a_t, plane.V_bar, plane.eta, plane.deps, S_t_over_S=0.0
    )
    assert 0.005 < approx - numerical < 0.05


def test_worked_example_model_aircraft_numbers():
    """The self-consistent example of the docstrings, by hand."""
    assert MODEL.V_bar == pytest.approx(0.5, rel=1e-15)  # 0.05 * 0.75 / (0.30 * 0.25)
    a = aircraft_lift_curve_slope(4.5, 3.5, 1 / 6, 0.9, 0.4)
    assert a == pytest.approx(4.5 + 3.5 * 0.9 * 0.6 / 6, rel=1e-15)  # 4.815
    assert h_n_of(MODEL) == pytest.approx(0.25 + 3.5 * 0.9 * 0.5 * 0.6 / 4.815, rel=1e-14)
    assert h_n_of(MODEL) == pytest.approx(0.446262, abs=1e-6)
    assert Cm_alpha_wing_tail(0.30, 0.25, 4.5, 3.5, MODEL.V_H(0.30), 0.9, 0.4) == pytest.approx(
        -0.70425
    )
    assert Cm_alpha_wing_tail(0.50, 0.25, 4.5, 3.5, MODEL.V_H(0.50), 0.9, 0.4) == pytest.approx(
        0.25875
    )


def pitch_response(plane, h_cg, V=15.0, rho=1.225, I_yy=0.1, t_end=2.0):
    """Aircraft on a pitch pivot at its CG in a wind tunnel: I theta'' = q S c C_m(alpha, q)."""
    d = derivatives(plane, h_cg)
    Cmq = Cm_q_tail(plane.a_t, plane.V_H(h_cg), plane.l_t(h_cg), plane.c, plane.eta)
    qSc = 0.5 * rho * V**2 * plane.S * plane.c
    trim = elevator_angle_to_trim(0.0, d["Cm_0"], d["Cm_alpha"], d["Cm_delta"])  # trimmed at 0

    def rhs(t, y):
        alpha, q = y
        Cm = d["Cm_0"] + d["Cm_alpha"] * alpha + d["Cm_delta"] * trim + Cmq * q * plane.c / (2 * V)
        return [q, qSc * Cm / I_yy]

    solution = solve_ivp(rhs, (0.0, t_end), [0.01, 0.0], rtol=1e-9, atol=1e-12)
    roots = np.roots([I_yy, -qSc * Cmq * plane.c / (2 * V), -qSc * d["Cm_alpha"]])
    return solution, roots


def test_model_aircraft_diverges_in_pitch_when_equipment_moves_the_cg_aft():
    """The UnB FGA0045 exam, question 5: the CG moved aft of the neutral point, C_m_alpha
    became positive."""
    h_n = h_n_of(MODEL)
    stable, unstable = 0.30, 0.50
    assert static_margin(h_n, stable) > 0 > static_margin(h_n, unstable)
    assert derivatives(MODEL, stable)["Cm_alpha"] < 0 < derivatives(MODEL, unstable)["Cm_alpha"]
    ok, ok_roots = pitch_response(MODEL, stable)
    bad, bad_roots = pitch_response(MODEL, unstable)
    assert np.all(ok_roots.real < 0)  # a damped oscillation
    assert np.max(np.abs(ok.y[0])) <= 0.01 + 1e-12 and abs(ok.y[0, -1]) < 0.005
    growth = bad_roots.real.max()
    assert growth > 2.0 and np.all(np.isreal(bad_roots))  # a real root: divergence
    assert bad.y[0, -1] > 50 * 0.01  # the disturbance grew more than 50-fold in 2 s
    # the neutral point is the boundary: just ahead of it the pivot is stable, just aft not
    assert pitch_response(MODEL, h_n - 0.01)[1].real.max() < 0
    assert pitch_response(MODEL, h_n + 0.01)[1].real.max() > 0


def test_moment_about_another_cg():
    for alpha, delta in [(0.0, 0.0), (0.07, -0.05), (-0.03, 0.1)]:
        CL, Cm_1, _ = direct(LIGHT, alpha, delta, 0.20)
        Cm_2 = direct(LIGHT, alpha, delta, 0.35)[1]
        assert pitching_moment_about(0.35, Cm_1, CL, 0.20) == pytest.approx(Cm_2, abs=1e-14)
        closed = pitching_moment_coefficient(
            alpha,
            0.35,
            LIGHT.h_nwb,
            LIGHT.Cm_ac,
            LIGHT.a_wb,
            LIGHT.a_t,
            LIGHT.V_H(0.35),
            LIGHT.eta,
            LIGHT.eps_0,
            LIGHT.deps,
            LIGHT.i_t,
            LIGHT.a_e,
            delta,
        )
        assert closed == pytest.approx(Cm_2, abs=1e-14)
        lift = aircraft_lift_coefficient(
            alpha,
            LIGHT.a_wb,
            LIGHT.a_t,
            LIGHT.x,
            LIGHT.eta,
            LIGHT.eps_0,
            LIGHT.deps,
            LIGHT.i_t,
            LIGHT.a_e,
            delta,
        )
        assert lift == pytest.approx(CL, abs=1e-14)


def test_positions_in_metres():
    assert mac_fraction(mac_station(0.3, 2.1, 1.5), 2.1, 1.5) == pytest.approx(0.3)
    x_n = mac_station(h_n_of(LIGHT), LIGHT.x_le, LIGHT.c)
    x_cg = mac_station(0.30, LIGHT.x_le, LIGHT.c)
    assert (x_n - x_cg) / LIGHT.c == pytest.approx(static_margin(h_n_of(LIGHT), 0.30))


@pytest.mark.parametrize("plane", [MODEL, LIGHT], ids=["model", "light"])
def test_trim_against_the_direct_model(plane):
    for h_cg in (0.15, 0.3):
        d = derivatives(plane, h_cg)
        for CL in (0.2, 0.6, 1.1):
            alpha_wb, delta = direct_trim(plane, CL, h_cg)
            trim = longitudinal_trim(CL, **d)  # alpha from the aircraft's zero-lift line
            assert alpha_wb_of(plane, trim.alpha) == pytest.approx(alpha_wb, abs=1e-13)
            assert trim.alpha == pytest.approx(alpha_wb - zero_lift_alpha_wb(plane), abs=1e-13)
            assert trim.delta_e == pytest.approx(delta, abs=1e-13)
            angle = elevator_angle_to_trim(trim.alpha, d["Cm_0"], d["Cm_alpha"], d["Cm_delta"])
            assert angle == pytest.approx(delta, abs=1e-13)
        gradient = elevator_trim_gradient(
            d["Cm_alpha"], d["Cm_delta"], d["CL_alpha"], d["CL_delta"]
        )
        numeric = (direct_trim(plane, 0.9, h_cg)[1] - direct_trim(plane, 0.3, h_cg)[1]) / 0.6
        assert gradient == pytest.approx(numeric, rel=1e-10)
        assert gradient < 0  # stable: more lift needs more trailing-edge-up elevator
    zero = brentq(
        lambda hh: direct_trim(plane, 0.9, hh)[1] - direct_trim(plane, 0.3, hh)[1],
        0.0,
        1.2,
        xtol=1e-14,
    )
    assert zero == pytest.approx(h_n_of(plane), abs=1e-10)


def test_tail_sizing_for_a_static_margin_at_the_aft_cg():
    K_n, h_aft = 0.08, 0.33
    size = horizontal_tail_area(
        K_n,
        h_aft,
        LIGHT.h_nwb,
        LIGHT.a_wb,
        LIGHT.a_t,
        LIGHT.l_t_bar,
        LIGHT.c,
        LIGHT.S,
        LIGHT.eta,
        LIGHT.deps,
    )
    sized = LIGHT._replace(S_t=size.S_t)
    assert size.S_t_over_S == pytest.approx(sized.x)
    assert size.V_H_bar == pytest.approx(sized.V_bar)
    assert h_n_of(sized) == pytest.approx(h_aft + K_n, abs=1e-12) and size.h_n == h_aft + K_n
    # the direct model agrees: C_m_alpha at the aft CG is -a K_n
    a = aircraft_lift_curve_slope(LIGHT.a_wb, LIGHT.a_t, sized.x, LIGHT.eta, LIGHT.deps)
    assert direct_cm_alpha(sized, h_aft) == pytest.approx(-a * K_n, abs=1e-10)
    V = tail_volume_ratio_for_neutral_point(0.4, 0.24, 4.8, 4.0, 0.9, 0.45, S_t_over_S=0.2)
    assert neutral_point(0.24, 4.8, 4.0, V, 0.9, 0.45, S_t_over_S=0.2) == pytest.approx(0.4)


def test_maneuver_point_and_elevator_per_g_against_a_direct_pull_up():
    plane, V, rho = LIGHT, 45.0, 1.225
    q_dyn = 0.5 * rho * V**2
    CW = plane.m * G0 / (q_dyn * plane.S)
    mu = mass_parameter(plane.m, rho, plane.S, plane.c)
    h_n = h_n_of(plane)
    for h_cg in (0.2, 0.35):
        d = derivatives(plane, h_cg)
        Cmq = Cm_q_tail(plane.a_t, plane.V_H(h_cg), plane.l_t(h_cg), plane.c, plane.eta)
        CLq = CL_q_tail(plane.a_t, plane.V_H(h_cg), plane.eta)
        states = []
        for n in (1.0, 2.0):
            rate = (n - 1) * G0 / V**2  # q / V with q = (n - 1) g / V
            states.append(direct_trim(plane, n * CW, h_cg, rate))
        (a1, d1), (a2, d2) = states
        pu = pull_up(d["Cm_alpha"], d["Cm_delta"], d["CL_alpha"], d["CL_delta"], Cmq, mu, CLq, CW)
        assert pu.ddelta_dn == pytest.approx(d2 - d1, rel=1e-10)
        assert pu.dalpha_dn == pytest.approx(a2 - a1, rel=1e-10)
        assert pu.ddelta_dn < 0  # pulling g needs trailing edge up
        # stick force per g, with the hinge moment of the direct states
        force = []
        for n, (alpha, delta) in zip((1.0, 2.0), states, strict=True):
            alpha_t = direct(plane, alpha, delta, h_cg, (n - 1) * G0 / V**2)[2]
            Che = plane.b0 + plane.b1 * alpha_t + plane.b2 * delta
            force.append(stick_force(rho, V, Che, plane.G, plane.S_e, plane.c_e, plane.eta))
        per_g = stick_force_per_g(  # no C_W: it cancels
            plane.m * G0 / plane.S,
            plane.G,
            plane.S_e,
            plane.c_e,
            plane.b1,
            plane.b2,
            pu.dalpha_dCL,
            pu.ddelta_dCL,
            mu,
            plane.l_t(h_cg),
            plane.c,
            plane.deps,
            plane.eta,
        )
        assert per_g == pytest.approx(force[1] - force[0], rel=1e-10)
        assert per_g > 0  # a pull
    # with C_Lq = 0 and C_mq held fixed, elevator per g vanishes at h_m = h_n - C_mq / (2 mu)
    Cmq = Cm_q_tail(plane.a_t, plane.V_H(0.3), plane.l_t(0.3), plane.c, plane.eta)

    def per_g_at(hh):
        d = derivatives(plane, hh)
        return elevator_per_g(
            CW, d["Cm_alpha"], d["Cm_delta"], d["CL_alpha"], d["CL_delta"], Cmq, mu
        )

    h_m = brentq(per_g_at, 0.0, 1.5, xtol=1e-14)
    assert maneuver_point(h_n, Cmq, mu) == pytest.approx(h_m, abs=1e-10)
    assert h_m > h_n


def test_stick_free_neutral_point_by_a_floating_elevator():
    plane = LIGHT
    h_free = h_n_free_of(plane)
    numerical = brentq(lambda hh: direct_cm_alpha(plane, hh, free=True), 0.0, 1.5, xtol=1e-14)
    assert h_free == pytest.approx(numerical, abs=1e-10)
    assert h_free < h_n_of(plane)  # a floating elevator (b1, b2 < 0) is destabilising
    slope = dChe_dCL_wing_tail(
        0.3,
        plane.h_nwb,
        plane.a_wb,
        plane.a_t,
        plane.V_bar,
        plane.eta,
        plane.deps,
        S_t_over_S=plane.x,
        CL_delta_e_t=plane.a_e,
        b1=plane.b1,
        b2=plane.b2,
    )
    assert slope > 0  # ahead of h_n': a pull force grows with C_L (P = A + ..., A > 0)

    def trimmed_hinge_moment(hh, CL):
        alpha, delta = direct_trim(plane, CL, hh)
        alpha_t = direct(plane, alpha, delta, hh)[2]
        return hinge_moment_coefficient(alpha_t, delta, plane.b1, plane.b2, plane.b0)

    numeric_slope = (trimmed_hinge_moment(0.3, 1.0) - trimmed_hinge_moment(0.3, 0.2)) / 0.8
    assert slope == pytest.approx(numeric_slope, rel=1e-9)
    zero = brentq(
        lambda hh: trimmed_hinge_moment(hh, 1.0) - trimmed_hinge_moment(hh, 0.2),
        0.0,
        1.5,
        xtol=1e-14,
    )
    assert zero == pytest.approx(h_free, abs=1e-10)
    # first-order shift from h_n, as stated in the docstring
    small = plane._replace(b1=-0.002)
    a = aircraft_lift_curve_slope(plane.a_wb, plane.a_t, plane.x, plane.eta, plane.deps)
    first_order = (
        -(plane.a_e * small.b1 / small.b2)
        * (plane.a_wb / a**2)
        * plane.eta
        * (plane.V_bar * (1 - plane.deps))
    )
    assert h_n_free_of(small) - h_n_of(small) == pytest.approx(first_order, rel=0.02)


def test_free_elevator_angle_and_factor():
    alpha_t = 0.05
    delta = free_elevator_angle(alpha_t, -0.25, -0.55, 0.01, -0.3, 0.02)
    assert hinge_moment_coefficient(alpha_t, delta, -0.25, -0.55, 0.01, -0.3, 0.02) == (
        pytest.approx(0.0, abs=1e-16)
    )
    F = free_elevator_factor(4.0, 2.6, -0.25, -0.55)
    # C_Lt with a floating elevator grows with alpha_t at the rate F a_t
    lift = [4.0 * at + 2.6 * free_elevator_angle(at, -0.25, -0.55) for at in (0.0, 0.1)]
    assert (lift[1] - lift[0]) / 0.1 == pytest.approx(F * 4.0)
    assert 0 < F < 1


def test_stick_force_to_trim_against_trims_at_each_speed():
    plane, rho = LIGHT, 1.1
    h_cg = 0.28
    d = derivatives(plane, h_cg)
    W_S = plane.m * G0 / plane.S
    slope = dChe_dCL_wing_tail(
        h_cg,
        plane.h_nwb,
        plane.a_wb,
        plane.a_t,
        plane.V_bar,
        plane.eta,
        plane.deps,
        S_t_over_S=plane.x,
        CL_delta_e_t=plane.a_e,
        b1=plane.b1,
        b2=plane.b2,
    )

    def hinge(CL, tab):
        trim = longitudinal_trim(CL, **d)
        alpha_wb = alpha_wb_of(plane, trim.alpha)
        alpha_t = tail_angle_of_attack(alpha_wb, plane.i_t, plane.eps_0, plane.deps)
        return hinge_moment_coefficient(
            alpha_t, trim.delta_e, plane.b1, plane.b2, plane.b0, plane.b3, tab
        )

    # the tab that trims the stick force to zero at 50 m/s
    V_trim = 50.0
    CL_trim = W_S / (0.5 * rho * V_trim**2)
    tab = brentq(lambda t: hinge(CL_trim, t), -0.5, 0.5, xtol=1e-15)
    for V in (40.0, 50.0, 65.0):
        CL = W_S / (0.5 * rho * V**2)
        P_direct = stick_force(rho, V, hinge(CL, tab), plane.G, plane.S_e, plane.c_e, plane.eta)
        P = stick_force_to_trim(
            rho, V, W_S, plane.G, plane.S_e, plane.c_e, slope, hinge(0.0, tab), plane.eta
        )
        assert P == pytest.approx(P_direct, rel=1e-10, abs=1e-9)
    assert stick_force_to_trim(
        rho, V_trim, W_S, plane.G, plane.S_e, plane.c_e, slope, hinge(0.0, tab), plane.eta
    ) == pytest.approx(0.0, abs=1e-9)
    dV = 1e-3
    numeric = (
        stick_force(
            rho,
            V_trim + dV,
            hinge(W_S / (0.5 * rho * (V_trim + dV) ** 2), tab),
            plane.G,
            plane.S_e,
            plane.c_e,
            plane.eta,
        )
        - stick_force(
            rho,
            V_trim - dV,
            hinge(W_S / (0.5 * rho * (V_trim - dV) ** 2), tab),
            plane.G,
            plane.S_e,
            plane.c_e,
            plane.eta,
        )
    ) / (2 * dV)
    gradient = stick_force_speed_gradient(
        V_trim, W_S, plane.G, plane.S_e, plane.c_e, slope, plane.eta
    )
    assert gradient == pytest.approx(numeric, rel=1e-6)
    assert gradient < 0  # stable: a push is needed to fly faster than the trim speed


# --- thrust ----------------------------------------------------------------------------------


def test_thrust_line_contributions_along_the_trim_line():
    W, S, c, rho, z_p = 9000.0, 16.0, 1.5, 1.0, 0.3

    def speed(CL):
        return math.sqrt(2 * W / (rho * S * CL))

    def cm_jet(CL, T=1200.0):
        return thrust_pitching_moment(T / (0.5 * rho * speed(CL) ** 2 * S), z_p, c)

    def cm_prop(CL, power=1200.0 * 60.0):
        return thrust_pitching_moment(power / speed(CL) / (0.5 * rho * speed(CL) ** 2 * S), z_p, c)

    CL, step = 0.6, 1e-5
    jet = (cm_jet(CL + step) - cm_jet(CL - step)) / (2 * step)
    assert thrust_dCm_dCL(1200.0 / W, z_p, c) == pytest.approx(jet, rel=1e-8)
    prop = (cm_prop(CL + step) - cm_prop(CL - step)) / (2 * step)
    T_over_W = 1200.0 * 60.0 / speed(CL) / W
    assert thrust_dCm_dCL(T_over_W, z_p, c, "propeller") == pytest.approx(prop, rel=1e-8)
    # a tractor propeller ahead of the CG and an intake ahead of it are destabilising
    assert propeller_normal_force_Cm_alpha(0.1, 3.0, S, 2.0, c, 1.1) == pytest.approx(
        3.0 / S * 2.0 / c * 0.1 * 1.1
    )
    mdot, V, l_j = 40.0, 150.0, 4.0
    moment = mdot * V * 1.0 * l_j  # N_j = mdot V alpha_j, per rad, l_j ahead
    assert jet_intake_Cm_alpha(mdot, rho, V, S, l_j, c) == pytest.approx(
        moment / (0.5 * rho * V**2 * S * c)
    )
    with pytest.raises(ValueError, match="propulsion"):
        thrust_dCm_dCL(0.1, z_p, c, "rocket")


# --- flight-test neutral point ----------------------------------------------------------------

CG_TESTS = np.array([0.15, 0.22, 0.29, 0.36])
CL_TESTS = np.linspace(0.3, 1.2, 6)


def synthetic_trim_data(plane, noise=0.0, seed=None):
    rng = np.random.default_rng(seed)
    CL, delta, hs = [], [], []
    for h_cg in CG_TESTS:
        trim = longitudinal_trim(CL_TESTS, **derivatives(plane, h_cg))
        CL.append(CL_TESTS)
        delta.append(trim.delta_e + noise * rng.standard_normal(CL_TESTS.size))
        hs.append(np.full(CL_TESTS.size, h_cg))
    return np.concatenate(CL), np.concatenate(delta), np.concatenate(hs)


@pytest.mark.parametrize("common", [True, False])
@pytest.mark.parametrize("plane", [MODEL, LIGHT], ids=["model", "light"])
def test_flight_test_neutral_point_is_exact_without_noise(plane, common):
    CL, delta, hs = synthetic_trim_data(plane)
    fit = neutral_point_from_trim(CL, delta, hs, common_intercept=common)
    assert fit.h_n == pytest.approx(h_n_of(plane), abs=1e-10)
    assert fit.std_error < 1e-9
    assert fit.residual_std < 1e-12 and fit.dof == CL.size - (1 + 4 if common else 8)
    expected = [
        elevator_trim_gradient(
            *[derivatives(plane, hh)[k] for k in ("Cm_alpha", "Cm_delta", "CL_alpha", "CL_delta")]
        )
        for hh in CG_TESTS
    ]
    np.testing.assert_allclose(fit.slopes, expected, rtol=1e-10)
    np.testing.assert_array_equal(fit.h, CG_TESTS)
    if not common:  # the separate intercepts are all the same: the lines meet at C_L = 0
        np.testing.assert_allclose(fit.intercepts, fit.intercepts[0], atol=1e-12)


@pytest.mark.parametrize("seed", range(6))
def test_flight_test_neutral_point_within_its_uncertainty(seed):
    CL, delta, hs = synthetic_trim_data(LIGHT, noise=0.002, seed=seed)
    fit = neutral_point_from_trim(CL, delta, hs)
    assert abs(fit.h_n - h_n_of(LIGHT)) < 3 * fit.std_error
    assert 0.001 < fit.std_error < 0.05
    assert fit.residual_std == pytest.approx(0.002, rel=0.5)
    # the two steps equal the single regression delta = A + c0 CL + c1 h CL
    X = np.column_stack([np.ones_like(CL), CL, hs * CL])
    A, c0, c1 = np.linalg.lstsq(X, delta, rcond=None)[0]
    assert fit.h_n == pytest.approx(-c0 / c1, abs=1e-12)
    np.testing.assert_allclose(fit.slope_line, [c0, c1], rtol=1e-10)
    assert fit.intercepts[0] == pytest.approx(A, abs=1e-12)
    # and the same covariance up to the estimate of s^2 (the two steps use N - K - 1 dof)
    unscaled = fit.slope_line_covariance / fit.residual_std**2
    np.testing.assert_allclose(unscaled, np.linalg.inv(X.T @ X)[1:, 1:], rtol=1e-8)


def test_flight_test_uncertainty_has_its_stated_coverage():
    """Over 800 noisy flight tests, about 68 % of the estimates fall within one standard error."""
    errors, sigmas = [], []
    for seed in range(800):
        CL, delta, hs = synthetic_trim_data(LIGHT, noise=0.003, seed=1000 + seed)
        fit = neutral_point_from_trim(CL, delta, hs)
        errors.append(fit.h_n - h_n_of(LIGHT))
        sigmas.append(fit.std_error)
    errors, sigmas = np.array(errors), np.array(sigmas)
    coverage = np.mean(np.abs(errors) < sigmas)
    assert 0.62 < coverage < 0.74  # 0.68 (t with 19 dof: 0.67) +- 4 binomial sigma
    assert np.std(errors) == pytest.approx(np.sqrt(np.mean(sigmas**2)), rel=0.1)
    assert abs(np.mean(errors)) < 3 * np.std(errors) / np.sqrt(errors.size)


def test_flight_test_input_errors():
    CL, delta, hs = synthetic_trim_data(LIGHT)
    with pytest.raises(ValueError, match="at least 2 distinct CG"):
        neutral_point_from_trim(CL[:6], delta[:6], hs[:6])
    with pytest.raises(ValueError, match="CL must take at least 2 distinct values"):
        neutral_point_from_trim(np.full(CL.size, 0.5), delta, hs)
    with pytest.raises(ValueError, match="must broadcast together"):
        neutral_point_from_trim(CL, delta[:-1], hs)
    with pytest.raises(ValueError, match=r"h_cg must be a position as a fraction.*percentage"):
        neutral_point_from_trim(CL, delta, hs * 100)
    with pytest.raises(
        ValueError, match=r"delta_trim must be a 1-d array of numbers: finite, got nan at index"
    ):
        neutral_point_from_trim(CL, np.where(CL > 1, np.nan, delta), hs)


# --- lateral-directional ---------------------------------------------------------------------


def trapezoid_chord(y, b, taper):
    return 1.0 - (1.0 - taper) * 2 * abs(y) / b  # c_r = 1


@pytest.mark.parametrize("taper", [0.0, 0.4, 1.0])
def test_dihedral_effect_by_strip_quadrature(taper):
    b, a, Gamma, beta = 10.0, 5.0, math.radians(5.0), 1e-3
    area = (1 + taper) * b / 2

    def strip(y):  # rolling moment of a strip, per unit q: upwind (right) panel up by beta Gamma
        return -a * math.copysign(beta * Gamma, y) * trapezoid_chord(y, b, taper) * y

    moment = quad(strip, -b / 2, 0)[0] + quad(strip, 0, b / 2)[0]
    assert Cl_beta_dihedral(a, Gamma, taper) == pytest.approx(moment / (area * b * beta), rel=1e-10)


@pytest.mark.parametrize("taper", [0.0, 0.4, 1.0])
def test_sweep_effect_by_strip_quadrature(taper):
    b, CL, sweep, step = 10.0, 0.5, math.radians(35.0), 1e-5
    area = (1 + taper) * b / 2

    def rolling(beta):
        def strip(y):  # lift proportional to the normal dynamic pressure, cos^2(sweep -+ beta)
            effective = sweep - beta if y > 0 else sweep + beta
            return (
                -CL
                * (math.cos(effective) / math.cos(sweep)) ** 2
                * trapezoid_chord(y, b, taper)
                * y
            )

        return (quad(strip, -b / 2, 0)[0] + quad(strip, 0, b / 2)[0]) / (area * b)

    numeric = (rolling(step) - rolling(-step)) / (2 * step)
    assert Cl_beta_sweep(CL, sweep, taper) == pytest.approx(numeric, rel=1e-6)
    assert Cl_beta_sweep(CL, sweep, taper) < 0  # sweepback adds dihedral effect


def test_vertical_tail_moments_from_the_side_force():
    """Fin side force at (-l_v, 0, -z_v) in body axes (x forward, y right, z down)."""
    a_v, eta_v, ds, S_v, S, b, l_v, z_v, beta = 3.0, 0.95, 0.1, 2.4, 16.0, 11.0, 4.8, 1.1, 0.01
    force = np.array([0.0, -eta_v * S_v * a_v * (1 - ds) * beta, 0.0])  # per unit q, to the left
    moment = np.cross([-l_v, 0.0, -z_v], force)
    V_V = vertical_tail_volume_ratio(S_v, l_v, S, b)
    assert Cn_beta_vertical_tail(a_v, V_V, eta_v, ds) == pytest.approx(moment[2] / (S * b * beta))
    assert Cl_beta_vertical_tail(a_v, S_v, S, z_v, b, eta_v, ds) == pytest.approx(
        moment[0] / (S * b * beta)
    )
    assert (
        Cn_beta_vertical_tail(a_v, V_V, eta_v, ds) > 0 > Cl_beta_vertical_tail(a_v, S_v, S, z_v, b)
    )


def test_wing_position_increment():
    b, A, d = 11.0, 7.5, 1.3
    high, low = Cl_beta_wing_position(-0.5, d, b, A), Cl_beta_wing_position(0.5, d, b, A)
    assert high < 0 < low and high == -low  # a high wing is stabilising
    per_degree = 1.2 * math.sqrt(A) / 57.3 * (-0.5 / b) * (2 * d / b)  # DATCOM's form
    assert high * math.pi / 180 == pytest.approx(per_degree, rel=1e-4)


def lamb_coefficients(f):
    """k1, k2 of a prolate spheroid (semi-axes f and 1) from Lamb's integrals, by mpmath."""
    a, b = mpmath.mpf(f), mpmath.mpf(1)
    breaks = [0, 1, a * a, mpmath.inf]
    alpha_0 = a * b * b * mpmath.quad(lambda s: 1 / ((a * a + s) ** 1.5 * (b * b + s)), breaks)
    beta_0 = a * b * b * mpmath.quad(lambda s: 1 / ((a * a + s) ** 0.5 * (b * b + s) ** 2), breaks)
    assert abs(alpha_0 + 2 * beta_0 - 2) < 1e-14  # the spheroid's identity
    return float(alpha_0 / (2 - alpha_0)), float(beta_0 / (2 - beta_0))


@pytest.mark.parametrize("f", [1.0, 1.000001, 1.005, 1.5, 4.0, 10.0, 50.0])
def test_munk_factor_against_lambs_integrals(f):
    k1, k2 = lamb_coefficients(f)
    assert munk_factor(f) == pytest.approx(k2 - k1, abs=2e-15)


def test_munk_factor_limits_arrays_and_symbols():
    assert munk_factor(1.0) == pytest.approx(0.0, abs=1e-15)
    assert munk_factor(math.inf) == 1.0
    values = munk_factor(np.array([1.0, 4.0, 10.0, 100.0]))
    assert np.all(np.diff(values) > 0) and values[-1] > 0.99
    f = sp.Symbol("f", positive=True)
    assert float(munk_factor(f).subs(f, 4)) == pytest.approx(munk_factor(4.0), rel=1e-12)
    volume, S, c, b = 2.0, 16.0, 1.5, 11.0
    k = munk_factor(8.0)
    assert Cm_alpha_fuselage_munk(volume, S, c, k) == pytest.approx(2 * k * volume / (S * c))
    assert Cn_beta_fuselage_munk(volume, S, b, k) == pytest.approx(-2 * k * volume / (S * b))
    # Munk's moment (k2 - k1) q Vol sin(2 alpha) differentiated at alpha = 0
    step = 1e-6
    moment = (math.sin(2 * step) - math.sin(-2 * step)) / (2 * step) * k * volume
    assert Cm_alpha_fuselage_munk(volume, S, c, k) == pytest.approx(moment / (S * c))


# --- arrays, types and errors ------------------------------------------------------------------


def test_arrays_broadcast_like_scalars():
    hs = np.array([0.1, 0.3, 0.5])
    deps = np.array([[0.3], [0.45]])
    V_H = tail_volume_ratio_at_cg(0.57, 0.19, hs, 0.24)
    result = Cm_alpha_wing_tail(hs, 0.24, 4.8, 4.0, V_H, 0.9, deps)
    assert result.shape == (2, 3)
    for i, j in np.ndindex(2, 3):
        assert result[i, j] == Cm_alpha_wing_tail(
            float(hs[j]), 0.24, 4.8, 4.0, float(V_H[j]), 0.9, float(deps[i, 0])
        )
    listed = neutral_point(0.24, 4.8, 4.0, [0.5, 0.6], 0.9, 0.45, S_t_over_S=0.19)
    assert isinstance(listed, np.ndarray) and listed.shape == (2,)
    assert isinstance(neutral_point(0.24, 4.8, 4.0, 0.5, 0.9, 0.45, S_t_over_S=0.19), float)
    sweep = Cl_beta_sweep(0.5, np.radians([0.0, 30.0]), 0.5)
    assert sweep[0] == 0.0 and sweep[1] < 0
    trim = longitudinal_trim(np.array([0.3, 0.9]), **derivatives(LIGHT, 0.3))
    assert trim.delta_e.shape == (2,)


@settings(max_examples=60, deadline=None)
@given(
    h_cg=st.floats(-0.2, 1.2),
    h_ac=st.floats(0.0, 0.5),
    awb=st.floats(2.0, 7.0),
    at=st.floats(1.0, 6.0),
    ratio=st.floats(0.0, 0.5),
    arm=st.floats(1.0, 6.0),
    eff=st.floats(0.5, 1.2),
    grad=st.floats(-0.3, 0.9),
)
def test_property_stiffness_is_minus_a_times_static_margin(
    h_cg, h_ac, awb, at, ratio, arm, eff, grad
):
    V_bar = ratio * arm
    V_H = tail_volume_ratio_at_cg(V_bar, ratio, h_cg, h_ac)
    a = aircraft_lift_curve_slope(awb, at, ratio, eff, grad)
    hn = neutral_point(h_ac, awb, at, V_bar, eff, grad, S_t_over_S=ratio)
    assume(hn <= CG_FRACTION_RANGE[1])  # very large tails put h_n beyond two chords
    stiffness = Cm_alpha_wing_tail(h_cg, h_ac, awb, at, V_H, eff, grad)
    assert stiffness == pytest.approx(-a * static_margin(hn, h_cg), abs=1e-12 * (1 + a * arm))
    assert (stiffness > 0) == (h_cg > hn) or abs(h_cg - hn) < 1e-12


@pytest.mark.parametrize(
    ("call", "name"),
    [
        (lambda: downwash_at_tail(0.1, 0.0, 1.0), "deps_dalpha"),
        (lambda: Cm_alpha_wing_tail(0.3, 0.25, 4.5, 3.5, 0.5, 0.9, 1.2), "deps_dalpha"),
        (
            lambda: neutral_point(0.25, 4.5, 3.5, 0.5, 0.9, np.array([0.4, 1.0]), S_t_over_S=0.2),
            "deps_dalpha",
        ),
        (lambda: tail_volume_ratio(-1.0, 4.0, 16.0, 1.5), "S_t"),
        (lambda: tail_volume_ratio(3.0, 4.0, -16.0, 1.5), "S"),
        (lambda: tail_volume_ratio(3.0, 4.0, 16.0, 0.0), "c"),
        (lambda: horizontal_tail_area(0.1, 0.3, 0.25, 4.5, 3.5, 0.75, 0.25, -0.3), "S"),
        (lambda: Cm_alpha_wing_tail(25.0, 0.25, 4.5, 3.5, 0.5), "h_cg"),
        (lambda: Cm_alpha_wing_tail(np.array([0.2, 30.0]), 0.25, 4.5, 3.5, 0.5), "h_cg"),
        (lambda: neutral_point(24.0, 4.5, 3.5, 0.5, S_t_over_S=0.2), "h_nwb"),
        (lambda: static_margin(0.45, -3.0), "h_cg"),
        (lambda: Cm_alpha_wing_tail(0.3, 0.25, 4.5, 3.5, 0.5, eta=0.0), "eta"),
        (lambda: neutral_point(0.25, -4.5, 3.5, 0.5, S_t_over_S=0.2), "CL_alpha_wb"),
        (lambda: free_elevator_factor(4.0, 2.6, -0.25, 0.0), "b2"),
        (lambda: mass_parameter(2.0, 0.0, 0.3, 0.25), "rho"),
        (lambda: Cl_beta_dihedral(5.0, 0.1, -0.5), "taper_ratio"),
        (lambda: munk_factor(0.5), "fineness_ratio"),
        (lambda: Cn_beta_vertical_tail(3.0, 0.08, 1.0, 1.0), "dsigma_dbeta"),
        (lambda: Cl_beta_vertical_tail(3.0, -2.0, 16.0, 1.1, 11.0), "S_v"),
        (lambda: horizontal_tail_area(-0.2, 0.3, 0.25, 4.5, 3.5, 0.75, 0.25, 0.3), "K_n"),
        (lambda: horizontal_tail_area(0.1, 0.3, 0.25, 4.5, 3.5, 0.02, 0.25, 0.3), "l_t"),
        (lambda: longitudinal_trim(0.5, 5.0, 0.0, -0.5, 0.0), "Cm_delta"),
        (lambda: elevator_trim_gradient(-0.5, -1.0, 0.5, 1.0), "Cm_delta"),
        (lambda: pull_up(-0.5, -1.0, 0.5, 1.0, -10.0, 50.0), "Cm_delta"),
    ],
)
def test_errors_name_the_parameter(call, name):
    with pytest.raises(ValueError, match=rf"^{name} must be"):
        call()


def test_error_messages_say_what_was_expected():
    with pytest.raises(ValueError, match=r"fraction of the mean aerodynamic chord.*25 % MAC"):
        Cm_alpha_wing_tail(25.0, 0.25, 4.5, 3.5, 0.5)
    with pytest.raises(ValueError, match=r"below 1.*got 1.0"):
        downwash_at_tail(0.1, 0.0, 1.0)
    with pytest.raises(ValueError, match=r"got 30\.0 at index 1"):
        Cm_alpha_wing_tail(np.array([0.2, 30.0]), 0.25, 4.5, 3.5, 0.5)
    low, high = CG_FRACTION_RANGE
    assert static_margin(0.4, high) == 0.4 - high and static_margin(0.4, low) == 0.4 - low


@pytest.mark.parametrize("bad", [None, "0.3", [0.3, "a"]])
def test_non_numbers_are_type_errors(bad):
    with pytest.raises(TypeError, match="h_cg must be a position as a fraction"):
        Cm_alpha_wing_tail(bad, 0.25, 4.5, 3.5, 0.5)


def test_ints_and_bools_compute_in_float64_and_float32_stays():
    assert Cm_alpha_wing_tail(0, 0, 4, 3, 1) == Cm_alpha_wing_tail(0.0, 0.0, 4.0, 3.0, 1.0)
    assert isinstance(Cm_alpha_wing_tail(0, 0, 4, 3, 1), float)
    single = Cm_alpha_wing_tail(np.float32(0.3), 0.25, 4.5, 3.5, np.array([0.5], np.float32))
    assert single.dtype == np.float32


def test_nan_and_symbols_pass_the_checks():
    assert math.isnan(Cm_alpha_wing_tail(math.nan, 0.25, 4.5, 3.5, 0.5))
    result = Cm_alpha_wing_tail(np.array([0.3, np.nan]), 0.25, 4.5, 3.5, 0.5)
    assert np.isnan(result[1]) and np.isfinite(result[0])
    s = sp.Symbol("s")
    assert downwash_at_tail(0.1, 0.0, s) == 0.1 * s  # a symbolic gradient is not checked
    with pytest.raises(ValueError, match="deps_dalpha"):
        downwash_at_tail(0.1, 0.0, sp.Rational(3, 2))  # a sympy number is
