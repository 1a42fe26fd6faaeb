"""The conventions of mecvoo.stability, each checked by an independent route.

* Etkin & Reid's ``C_m0`` (the moment at zero *total* lift, ch. 2) and the angle of attack from
  the aircraft's zero-lift line: against the forces summed at stations in metres
  (``tests/stability_models.py``); and the trap they remove, mixing a ``C_m0`` taken at zero
  *wing-body* lift with ``alpha = C_L / a``, which gives the wrong tail incidence to trim.
* The tail incidence's sign (Etkin & Reid: ``alpha_t = alpha_wb - eps - i_t``; Nelson: ``+ i_t``)
  against the geometry of a tail set leading edge down.
* Rate derivatives per ``q c / (2V)`` (Etkin & Reid, NASA) or per ``q l / V`` (the UnB FGA0045
  course's data): against the pitch rate's angle of attack at the tail, ``q l_t / V``, in the
  direct model, and a pull-up of the course's Airbus data solved from the definitions.
* The stick-free helpers against a floating elevator in the direct model, and
  ``dChe_dCL_from_neutral_point`` (``h_n'`` and ``b2`` alone) against the trimmed hinge moment.
* Downwash estimates: the elliptic wing's far-wake ``2 a / (pi A)`` against the vortex lattice's
  Biot-Savart downwash far behind an elliptic planform; DATCOM's correlation at a tail position.
* ``neutral_point_from_trim`` with CG stations and with slopes read off a figure.
"""

import math

import numpy as np
import pytest
import sympy as sp
from scipy.optimize import brentq
from stability_models import G0, LIGHT, MODEL, direct, direct_trim, zero_lift_alpha_wb

from mecvoo import CrankedPlanform, Planform, Section, vlm
from mecvoo.stability import (
    CL_q_tail,
    Cm_0_wing_tail,
    Cm_alpha_wing_tail,
    Cm_q_tail,
    dChe_dCL_from_neutral_point,
    dChe_dCL_wing_tail,
    downwash_gradient_datcom,
    downwash_gradient_elliptic,
    elevator_per_g,
    hinge_moment_coefficient,
    maneuver_point,
    neutral_point,
    neutral_point_from_trim,
    pitching_moment_coefficient,
    pull_up,
    stick_force_per_g,
    stick_free_lift_curve_slope,
    stick_free_maneuver_point,
    stick_free_neutral_point,
    stick_free_tail_lift_slope,
    tail_angle_of_attack,
    tail_incidence_for_Cm_0,
    tail_volume_ratio_at_cg,
    wing_body_angle_of_attack,
)


def build_up(plane):
    return dict(
        CL_alpha_wb=plane.a_wb,
        CL_alpha_t=plane.a_t,
        S_t_over_S=plane.x,
        eta=plane.eta,
        eps_0=plane.eps_0,
        deps_dalpha=plane.deps,
    )


# --- C_m0 at zero total lift, alpha from the aircraft's zero-lift line ------------------------


@pytest.mark.parametrize("plane", [MODEL, LIGHT], ids=["model", "light"])
def test_Cm_0_is_the_moment_at_zero_total_lift_about_every_cg(plane):
    zero_lift = zero_lift_alpha_wb(plane)
    assert direct(plane, zero_lift, 0.0, 0.3)[0] == pytest.approx(0.0, abs=1e-15)
    Cm_0 = Cm_0_wing_tail(
        plane.Cm_ac,
        plane.a_wb,
        plane.a_t,
        plane.V_bar,
        plane.x,
        plane.eta,
        plane.eps_0,
        plane.deps,
        plane.i_t,
    )
    for h_cg in (-0.1, 0.2, 0.45, 0.9):
        assert direct(plane, zero_lift, 0.0, h_cg)[1] == pytest.approx(Cm_0, abs=1e-14)
    # the wing-body line is at alpha_wb = alpha + (a_t/a) eta (S_t/S) (eps_0 + i_t)
    b = build_up(plane)
    assert wing_body_angle_of_attack(0.0, **b, i_t=plane.i_t) == pytest.approx(zero_lift, abs=1e-15)
    for alpha in (-0.05, 0.1):  # C_L = a alpha
        CL = direct(plane, wing_body_angle_of_attack(alpha, **b, i_t=plane.i_t), 0.0, 0.3)[0]
        a = direct(plane, 1.0, 0.0, 0.3)[0] - direct(plane, 0.0, 0.0, 0.3)[0]
        assert CL == pytest.approx(a * alpha, rel=1e-13)


def test_the_tail_incidence_that_trims_with_the_elevator_at_zero():
    """Etkin's C_m0 with alpha = C_L / a gives the i_t that trims; a C_m0 taken at zero
    wing-body lift used with the same alpha does not (the trap of the course's Lista 5 Q5)."""
    plane, h_cg, CL = LIGHT, 0.30, 0.45
    config = plane.configuration()
    i_t = config.tail_incidence_to_trim(CL, h_cg)
    trimmed = plane._replace(i_t=i_t)
    alpha_wb = brentq(lambda a: direct(trimmed, a, 0.0, h_cg)[0] - CL, -0.5, 0.5, xtol=1e-15)
    assert direct(trimmed, alpha_wb, 0.0, h_cg)[1] == pytest.approx(0.0, abs=1e-13)
    # the same through tail_incidence_for_Cm_0: C_m0 = (h_n - h) C_L
    h_n = neutral_point(
        plane.h_nwb, plane.a_wb, plane.a_t, plane.V_bar, plane.eta, plane.deps, S_t_over_S=plane.x
    )
    again = tail_incidence_for_Cm_0(
        (h_n - h_cg) * CL,
        plane.Cm_ac,
        plane.a_wb,
        plane.a_t,
        plane.V_bar,
        plane.x,
        plane.eta,
        plane.eps_0,
        plane.deps,
    )
    assert again == pytest.approx(i_t, rel=1e-13)

    # the mixed approach: C_m at zero wing-body lift (about the CG) with alpha = C_L / a
    def mixed_moment(incidence):
        V_H = tail_volume_ratio_at_cg(plane.V_bar, plane.x, h_cg, plane.h_nwb)
        Cm_wb0 = pitching_moment_coefficient(
            0.0,
            h_cg,
            plane.h_nwb,
            plane.Cm_ac,
            plane.a_wb,
            plane.a_t,
            V_H,
            plane.eta,
            plane.eps_0,
            plane.deps,
            incidence,
        )
        Cma = Cm_alpha_wing_tail(
            h_cg, plane.h_nwb, plane.a_wb, plane.a_t, V_H, plane.eta, plane.deps
        )
        return Cm_wb0 + Cma * CL / config.CL_alpha

    wrong = brentq(mixed_moment, -0.5, 0.5, xtol=1e-15)
    assert abs(wrong - i_t) > math.radians(0.02)  # a visibly different answer
    mistrimmed = plane._replace(i_t=wrong)
    alpha_wb = brentq(lambda a: direct(mistrimmed, a, 0.0, h_cg)[0] - CL, -0.5, 0.5, xtol=1e-15)
    assert abs(direct(mistrimmed, alpha_wb, 0.0, h_cg)[1]) > 1e-4  # and it does not trim


# --- the sign of the tail incidence -----------------------------------------------------------


def test_tail_incidence_signs_of_etkin_and_nelson():
    """A tail set 2 degrees leading edge down: Etkin's i_t = +2 deg, Nelson's i_t = -2 deg."""
    setting = math.radians(2.0)
    # geometry: the tail's chord line is rotated nose-down by `setting` from the wing-body
    # zero-lift line, so at alpha_wb = 0 and no downwash its angle of attack is -setting
    assert tail_angle_of_attack(0.0, setting) == pytest.approx(-setting)
    assert tail_angle_of_attack(0.0, -setting, incidence="nelson") == pytest.approx(-setting)
    b = build_up(LIGHT)
    etkin = Cm_0_wing_tail(
        LIGHT.Cm_ac,
        LIGHT.a_wb,
        LIGHT.a_t,
        LIGHT.V_bar,
        LIGHT.x,
        LIGHT.eta,
        LIGHT.eps_0,
        LIGHT.deps,
        setting,
    )
    nelson = Cm_0_wing_tail(
        LIGHT.Cm_ac,
        LIGHT.a_wb,
        LIGHT.a_t,
        LIGHT.V_bar,
        LIGHT.x,
        LIGHT.eta,
        LIGHT.eps_0,
        LIGHT.deps,
        -setting,
        incidence="nelson",
    )
    assert nelson == pytest.approx(etkin, rel=1e-15)
    # a tail set leading edge down makes the nose-up moment at zero lift (Etkin & Reid, ch. 2)
    assert etkin > Cm_0_wing_tail(
        LIGHT.Cm_ac,
        LIGHT.a_wb,
        LIGHT.a_t,
        LIGHT.V_bar,
        LIGHT.x,
        LIGHT.eta,
        LIGHT.eps_0,
        LIGHT.deps,
        0.0,
    )
    assert wing_body_angle_of_attack(0.0, **b, i_t=setting) == pytest.approx(
        wing_body_angle_of_attack(0.0, **b, i_t=-setting, incidence="nelson")
    )
    # the direct model (Etkin's sign) agrees
    plane = LIGHT._replace(i_t=setting, eps_0=0.0)
    assert direct(plane, 0.0, 0.0, 0.3)[2] == pytest.approx(-setting)


# --- rate derivatives: q c/(2V) or q l/V ------------------------------------------------------


@pytest.mark.parametrize("h_cg", [0.2, 0.35])
def test_pitch_damping_of_the_tail_in_both_references(h_cg):
    plane, q_over_V = LIGHT, 1e-3  # q / V [1/m]
    base = direct(plane, 0.05, 0.0, h_cg)[1]
    moment = direct(plane, 0.05, 0.0, h_cg, rate=q_over_V)[1] - base
    per_c_over_2V = moment / (q_over_V * plane.c / 2)
    per_l_over_V = moment / (q_over_V * plane.c)
    args = (plane.a_t, plane.V_H(h_cg), plane.l_t(h_cg), plane.c, plane.eta)
    assert Cm_q_tail(*args) == pytest.approx(per_c_over_2V, rel=1e-10)
    assert Cm_q_tail(*args, rates="l/V") == pytest.approx(per_l_over_V, rel=1e-10)
    lift = direct(plane, 0.05, 0.0, h_cg, rate=q_over_V)[0] - direct(plane, 0.05, 0.0, h_cg)[0]
    assert CL_q_tail(plane.a_t, plane.V_H(h_cg), plane.eta) == pytest.approx(
        lift / (q_over_V * plane.c / 2), rel=1e-10
    )
    assert CL_q_tail(plane.a_t, plane.V_H(h_cg), plane.eta, rates="l/V") == pytest.approx(
        lift / (q_over_V * plane.c), rel=1e-10
    )


#: The course's Airbus, lecture 12 (UnB FGA0045, "Determinação das condições de equilíbrio -
#: estudo simplificado", slide 12, Exercise 1, as transcribed from the slides): SI units,
#: derivatives per rad, Cm_q per unit of q l / V with l = 6.608 m the mean chord.
AIRBUS = dict(
    m=120000.0,
    S=260.0,
    l=6.608,
    CL_alpha=5.05,
    CL_delta=0.435,
    Cm_alpha=-1.48,
    Cm_delta=-1.46,
    Cm_q=-11.0,
    Cm_0=-0.01,
)


def test_pull_up_with_the_course_data_per_q_l_over_V():
    """Increments per g from the definitions (q = (n - 1) g / V, the moment of the rate is
    Cm_q q l / V) against pull_up(rates='l/V'), and the same with Cm_q per q c/(2V)."""
    a = AIRBUS
    rho, V = 0.4135, 230.0  # about 10 km, Mach 0.78
    CW = a["m"] * G0 / (0.5 * rho * V**2 * a["S"])
    mu = 2 * a["m"] / (rho * a["S"] * a["l"])
    rate = G0 / V * a["l"] / V  # q l / V per g
    matrix = np.array([[a["CL_alpha"], a["CL_delta"]], [a["Cm_alpha"], a["Cm_delta"]]])
    dalpha, ddelta = np.linalg.solve(matrix, [CW, -a["Cm_q"] * rate])
    course = pull_up(
        a["Cm_alpha"],
        a["Cm_delta"],
        a["CL_alpha"],
        a["CL_delta"],
        a["Cm_q"],
        mu,
        CW=CW,
        rates="l/V",
    )
    assert course.dalpha_dn == pytest.approx(dalpha, rel=1e-12)
    assert course.ddelta_dn == pytest.approx(ddelta, rel=1e-12)
    assert course.drate_dn == pytest.approx(rate, rel=1e-12)
    etkin = pull_up(
        a["Cm_alpha"], a["Cm_delta"], a["CL_alpha"], a["CL_delta"], 2 * a["Cm_q"], mu, CW=CW
    )  # per q c/(2V), twice the value per q l/V
    assert etkin.ddelta_dn == pytest.approx(ddelta, rel=1e-12)
    assert etkin.drate_dn == pytest.approx(rate / 2, rel=1e-12)
    per_g = elevator_per_g(
        CW, a["Cm_alpha"], a["Cm_delta"], a["CL_alpha"], a["CL_delta"], a["Cm_q"], mu, rates="l/V"
    )
    assert per_g == pytest.approx(ddelta, rel=1e-12)
    # the manoeuvre margin: h_m - h_n = -Cm_q / mu per q l/V, -Cm_q / (2 mu) per q c/(2V)
    shift = maneuver_point(0.0, a["Cm_q"], mu, rates="l/V")
    assert shift == pytest.approx(maneuver_point(0.0, 2 * a["Cm_q"], mu), rel=1e-15)
    assert shift == pytest.approx(11.0 / mu, rel=1e-15)


# --- stick free -------------------------------------------------------------------------------


def free_delta(plane, alpha_wb, h_cg):
    alpha_t = direct(plane, alpha_wb, 0.0, h_cg)[2]
    return -(plane.b0 + plane.b1 * alpha_t) / plane.b2


def test_stick_free_slopes_against_a_floating_elevator():
    plane, h_cg, step = LIGHT, 0.3, 1e-4

    def lift(alpha_wb):
        return direct(plane, alpha_wb, free_delta(plane, alpha_wb, h_cg), h_cg)[0]

    slope = (lift(0.05 + step) - lift(0.05 - step)) / (2 * step)
    free = dict(S_t_over_S=plane.x, CL_delta_e_t=plane.a_e, b1=plane.b1, b2=plane.b2)
    a_free = stick_free_lift_curve_slope(plane.a_wb, plane.a_t, plane.eta, plane.deps, **free)
    assert a_free == pytest.approx(slope, rel=1e-9)
    # the tail's own lift slope with the elevator floating, per unit of its angle of attack
    a_t_free = stick_free_tail_lift_slope(plane.a_t, plane.a_e, plane.b1, plane.b2)
    alphas_t = [direct(plane, a, 0.0, h_cg)[2] for a in (0.0, 0.1)]
    tail_lift = [
        plane.a_t * at + plane.a_e * (-(plane.b0 + plane.b1 * at) / plane.b2) for at in alphas_t
    ]
    assert a_t_free == pytest.approx((tail_lift[1] - tail_lift[0]) / (alphas_t[1] - alphas_t[0]))


def trimmed_hinge_moment(plane, h_cg, CL):
    alpha_wb, delta = direct_trim(plane, CL, h_cg)
    alpha_t = direct(plane, alpha_wb, delta, h_cg)[2]
    return hinge_moment_coefficient(alpha_t, delta, plane.b1, plane.b2, plane.b0)


@pytest.mark.parametrize("h_cg", [0.2, 0.3, 0.4])
def test_hinge_moment_slope_from_the_stick_free_neutral_point(h_cg):
    """Lista 5 Q10 of the course gives h_n' and b2 only: the slope from those two."""
    plane = LIGHT
    numeric = (
        trimmed_hinge_moment(plane, h_cg, 1.0) - trimmed_hinge_moment(plane, h_cg, 0.2)
    ) / 0.8
    config = plane.configuration()
    h_free = config.h_n_free
    det = config.CL_alpha * config.Cm_delta(h_cg) - config.Cm_alpha(h_cg) * config.CL_delta
    ratio = config.CL_alpha_free / config.CL_alpha
    exact = dChe_dCL_from_neutral_point(h_cg, h_free, plane.b2, det / config.CL_alpha, ratio)
    assert exact == pytest.approx(numeric, rel=1e-9)
    assert exact == pytest.approx(config.dChe_dCL(h_cg), rel=1e-12)
    # Etkin's first-order form: the elevator's lift and a'/a neglected; a few per cent here
    rough = dChe_dCL_from_neutral_point(h_cg, h_free, plane.b2, config.Cm_delta(h_cg))
    assert rough == pytest.approx(numeric, rel=0.15)
    assert np.sign(rough) == np.sign(numeric) == np.sign(h_free - h_cg)


def test_stick_free_maneuver_point_solves_the_stick_force_per_g():
    """Under its stated assumptions (no C_Lq, no elevator lift, C_mq, V_H, l_t held fixed) the
    closed form is the root of stick_force_per_g, solved here with sympy."""
    h, h_nwb, a_wb, a_t, a_e, Vbar, x, eta, de, mu, c, l_t, Cmq, b1, b2 = sp.symbols(
        "h h_nwb a_wb a_t a_e Vbar x eta epsilon_alpha mu c l_t C_mq b_1 b_2", real=True
    )
    a = a_wb + a_t * x * eta * (1 - de)
    hn = neutral_point(h_nwb, a_wb, a_t, Vbar, eta, de, S_t_over_S=x)
    V_H = sp.Symbol("V_H")
    increments = pull_up(-a * (hn - h), -eta * a_e * V_H, a, 0, Cmq, mu)
    force = stick_force_per_g(
        1, 1, 1, 1, b1, b2, increments.dalpha_dCL, increments.ddelta_dCL, mu, l_t, c, de, eta
    )
    root = sp.solve(force, h)[0]
    # with h_n' to first order, as Etkin & Reid write it: h_n - (a_e/a) eta V (1 - de) b1/b2
    h_free_first_order = hn - a_e / a * eta * V_H * (1 - de) * b1 / b2
    closed = stick_free_maneuver_point(h_free_first_order, Cmq, mu, a_e, V_H, l_t, c, b1, b2, eta)
    assert sp.simplify(closed - root) == 0


def test_stick_free_maneuver_point_against_the_direct_model():
    """The exact root of the direct pull-up's stick force per g, within 0.02 of the MAC of
    Etkin & Reid's closed form (which neglects the elevator's lift and C_Lq)."""
    plane, V, rho = LIGHT, 45.0, 1.225
    q_dyn = 0.5 * rho * V**2
    CW = plane.m * G0 / (q_dyn * plane.S)
    mu = 2 * plane.m / (rho * plane.S * plane.c)

    def force_per_g(h_cg):
        forces = []
        for n in (1.0, 2.0):
            rate = (n - 1) * G0 / V**2
            alpha_wb, delta = direct_trim(plane, n * CW, h_cg, rate)
            alpha_t = direct(plane, alpha_wb, delta, h_cg, rate)[2]
            forces.append(plane.b1 * alpha_t + plane.b2 * delta)
        return forces[1] - forces[0]

    exact = brentq(force_per_g, 0.0, 1.5, xtol=1e-12)
    config = plane.configuration()
    closed = config.maneuver_point_free(mu, exact)
    assert closed == pytest.approx(exact, abs=0.02)
    assert closed > config.h_n_free  # behind the stick-free neutral point


def test_stick_free_neutral_point_first_order_form():
    """Etkin & Reid's h_n' = h_n - (a_e / a) V_H (1 - d eps/d alpha) b1 / b2 (ch. 2), to first
    order in b1, against the exact form (a' kept)."""
    plane = LIGHT._replace(b1=-0.01)
    config = plane.configuration()
    first = (
        config.h_n
        - plane.a_e
        / config.CL_alpha
        * plane.eta
        * plane.V_bar
        * (1 - plane.deps)
        * plane.b1
        / plane.b2
    )
    assert config.h_n_free == pytest.approx(first, abs=2e-4)
    assert stick_free_neutral_point(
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
    ) == pytest.approx(config.h_n_free, rel=1e-15)
    assert dChe_dCL_wing_tail(
        config.h_n_free,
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
    ) == pytest.approx(0.0, abs=1e-15)


# --- downwash estimates -----------------------------------------------------------------------


def downwash_gradient_by_lattice(planform, point, n_spanwise=40):
    """d eps / d alpha at ``point`` from the Biot-Savart velocity of the solved lattice, and
    the lattice's lift slope."""
    surface = vlm.LiftingSurface(**planform.sections(), n_chordwise=6, n_spanwise=n_spanwise)
    reference = vlm.Reference(
        planform.area, planform.span, planform.mac, (planform.aerodynamic_centre_x, 0.0, 0.0)
    )
    lattice = vlm.VortexLattice([surface], reference)
    step = 0.01
    low, high = lattice.solve(alpha=0.0), lattice.solve(alpha=step)
    velocity = vlm.horseshoe_velocity(
        np.reshape(point, (3, 1)), lattice.lattice.a, lattice.lattice.b
    )
    w = velocity[2, 0] @ (high.circulation - low.circulation)  # up, per unit free stream
    return -w / step, (high.CL - low.CL) / step


def elliptic_wing(aspect_ratio=8.0, span=10.0, stations=25):
    """An elliptic planform with a straight quarter-chord line (stations cosine-spaced)."""
    root = 4 * span / (math.pi * aspect_ratio)
    y = np.sin(np.linspace(0.0, math.pi / 2, stations)) * span / 2
    chord = root * np.sqrt(np.clip(1 - (2 * y / span) ** 2, 0.0, None))
    return CrankedPlanform(
        [
            Section(float(yy), float(cc), x_le=float(root / 4 - cc / 4))
            for yy, cc in zip(y, chord, strict=True)
        ]
    )


def test_elliptic_downwash_far_behind_an_elliptic_wing():
    """Far behind an elliptic load the downwash is 2 C_L / (pi A) (Nelson, ch. 2; Etkin &
    Reid, ch. 2): the lattice's, at 100 spans, within 3 % (the lattice's planform is 24 straight
    panels, so its load is elliptic only to about that; the wing's own downwash, C_L / (pi A),
    is half the value)."""
    wing = elliptic_wing()
    point = (wing.aerodynamic_centre_x + 100 * wing.span, 0.0, 0.0)
    gradient, CL_alpha = downwash_gradient_by_lattice(wing, point)
    assert downwash_gradient_elliptic(CL_alpha, wing.aspect_ratio) == pytest.approx(
        gradient, rel=0.03
    )
    A, a = sp.symbols("A a", positive=True)
    assert downwash_gradient_elliptic(a, A) == 2 * a / (sp.pi * A)


@pytest.mark.parametrize("taper", [0.4, 1.0])
@pytest.mark.parametrize(("arm", "height"), [(0.4, 0.05), (0.5, 0.1)])
def test_datcom_downwash_at_the_tail_near_the_lattice(taper, arm, height):
    """DATCOM's correlation (section 4.4.1) against the flat-wake lattice at a tail 0.4-0.5 span
    behind the wing's quarter chord and 5-10 % of the span above it: within 25 % (the real
    wake rolls up and moves down; the lattice's stays flat)."""
    A, S = 8.0, 16.0
    span = math.sqrt(A * S)
    root = 2 * S / (span * (1 + taper))
    wing = Planform(span, root, taper * root)
    point = (wing.aerodynamic_centre_x + arm * span, 0.0, height * span)
    lattice, _ = downwash_gradient_by_lattice(wing, point, n_spanwise=24)
    datcom = downwash_gradient_datcom(A, taper, 0.0, height * span, arm * span, span)
    assert datcom == pytest.approx(lattice, rel=0.25)
    # a higher tail sees less downwash
    assert downwash_gradient_datcom(A, taper, 0.0, 2 * height * span, arm * span, span) < datcom


def test_datcom_downwash_special_cases():
    assert math.isnan(downwash_gradient_datcom(8.0, 4.0, 0.0, 1.0, 5.0, 11.0))  # taper > 10/3
    assert downwash_gradient_datcom(8.0, 0.5, 0.0, 1.0, 5.0, 11.0, 1.2) == pytest.approx(
        1.2 * downwash_gradient_datcom(8.0, 0.5, 0.0, 1.0, 5.0, 11.0)
    )
    values = downwash_gradient_datcom(np.array([6.0, 8.0, 10.0]), 0.5, 0.3, 1.0, 5.0, 11.0)
    assert values.shape == (3,) and np.all(np.diff(values) < 0)  # higher A, less downwash


# --- the neutral point from trim data: stations and slopes read off a figure ------------------

CG_STATIONS = np.array([2.40, 2.55, 2.70])  # [m], with the MAC's leading edge at 2.1 m
MAC_LE, MAC = 2.1, 1.5


def test_neutral_point_from_trim_with_cg_stations():
    h_n = 0.52
    h = (CG_STATIONS - MAC_LE) / MAC
    CL = np.tile([0.3, 0.6, 0.9], 3)
    x = np.repeat(CG_STATIONS, 3)
    delta = -0.02 - 0.4 * (h_n - (x - MAC_LE) / MAC) * CL
    fit = neutral_point_from_trim(CL, delta, x_cg=x, x_mac_le=MAC_LE, c=MAC)
    assert fit.h_n == pytest.approx(h_n, abs=1e-12)
    assert fit.x_n == pytest.approx(MAC_LE + h_n * MAC, abs=1e-12)
    np.testing.assert_allclose(fit.h, h, atol=1e-15)
    assert neutral_point_from_trim(CL, delta, np.repeat(h, 3)).x_n is None


def test_neutral_point_from_slopes_read_off_a_figure():
    # two CG positions: the line through the two slopes
    fit = neutral_point_from_trim(h_cg=[0.20, 0.30], slopes=[-0.13, -0.08])
    assert fit.h_n == pytest.approx(0.46, abs=1e-12) and math.isnan(fit.std_error)
    # three, in stations, with scatter: least squares and a standard error
    slopes = np.array([-0.12, -0.062, -0.031])
    fit = neutral_point_from_trim(x_cg=CG_STATIONS, x_mac_le=MAC_LE, c=MAC, slopes=slopes)
    h = (CG_STATIONS - MAC_LE) / MAC
    c1, c0 = np.polyfit(h, slopes, 1)
    assert fit.h_n == pytest.approx(-c0 / c1, abs=1e-12)
    assert fit.x_n == pytest.approx(MAC_LE - c0 / c1 * MAC, abs=1e-12)
    assert 0 < fit.std_error < 0.1 and fit.dof == 1
    with pytest.raises(ValueError, match="slopes must be given instead of CL and delta_trim"):
        neutral_point_from_trim([0.3, 0.5], [0.0, 0.1], [0.2, 0.3], slopes=[-0.1, -0.05])
    with pytest.raises(ValueError, match=r"h_cg .* or x_cg .* must be given"):
        neutral_point_from_trim(slopes=[-0.1, -0.05])
    with pytest.raises(ValueError, match="x_mac_le and c must be given with x_cg"):
        neutral_point_from_trim(x_cg=CG_STATIONS, slopes=slopes)
    with pytest.raises(ValueError, match="h_cg and slopes must broadcast together"):
        neutral_point_from_trim(h_cg=[0.2, 0.3, 0.4], slopes=[-0.1, -0.05])
    with pytest.raises(ValueError, match=r"slopes must have shape \(n,\) \(a 1-d array of num"):
        neutral_point_from_trim(h_cg=[0.2, 0.3], slopes=[[-0.1, -0.05], [-0.1, -0.05]])
    with pytest.raises(TypeError, match="is numeric"):
        neutral_point_from_trim(h_cg=sp.Symbol("h"), slopes=sp.Symbol("s"))
