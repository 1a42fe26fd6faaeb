"""Vortex-lattice method: validation against theory, published results and AeroSandbox.

Geometries are built here in the dictionary format of ``mecvoo.wing.Planform.sections()``
(leading edges ``(3, n)`` of the right half from root to tip, chords, twists, symmetric), so that
``vlm.LiftingSurface(**sections, ...)`` is exercised exactly as users call it.

References for the expected values:

* Prandtl's lifting line for an elliptic wing (J. D. Anderson, *Fundamentals of
  Aerodynamics*, ch. 5): ``CL_alpha = 2 pi A / (A + 2)``, ``e = 1`` and, for a linear
  antisymmetric twist, ``Cl_p = -pi A / (4 (A + 4))`` (the A_2 term of the Fourier series).
  A vortex lattice is a lifting-surface model: its lift slope lies below lifting line by a
  chordwise effect that vanishes as the aspect ratio grows (about 6 % at A = 6, 1 % at A = 20).
* J. J. Bertin and R. M. Cummings, *Aerodynamics for Engineers* (ch. 7, the vortex-lattice
  worked example): a 45-degree swept wing of aspect ratio 5 and taper 1, four horseshoes per
  semispan, one chordwise, gives ``CL_alpha = 0.0601 / deg = 3.443 / rad``. (The book sets it
  beside a wind-tunnel value of about 0.060 / deg; that measurement was not checked here, so
  only the published lattice result is asserted, and AeroSandbox gives the same below.)
* Strip theory for roll damping, ``Cl_p = -CL_alpha / 12 (1 + 3 taper) / (1 + taper)``
  (R. C. Nelson, *Flight Stability and Automatic Control*, 2nd ed., ch. 5): it ignores
  the extra induced loss of an antisymmetric loading (the A + 4 above instead of A + 2), so
  it overstates the damping except at high aspect ratio, and the lattice value must approach
  it from below as A grows.
* AeroSandbox's ``VortexLatticeMethod`` (P. Sharpe, MIT, 2021 onwards), an independent
  implementation of the classical horseshoe model (trailing legs along x, control points in the
  middle of each panel's three-quarter-chord line, point vortices, near-field forces), on
  exactly the same panels (its sections placed at our panel edges, uniform chordwise spacing).
  mecvoo solves the same equations with ``spacing="uniform"`` (control points in the middle of
  the strips), untwisted surfaces (where legs along the side edges are legs along x) and either
  no point of a surface close to another's vortex lines or ``core=0``; those are the
  comparisons made here (the complete configurations, fin in the wake included, are in
  ``test_vlm_convergence.py``).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import quad

from mecvoo import vlm

DEG = math.pi / 180


# --- geometries in the Planform.sections() format --------------------------------------------


def trapezoid(
    span: float,
    root_chord: float,
    taper: float = 1.0,
    sweep_c4: float = 0.0,
    dihedral: float = 0.0,
    x: float = 0.0,
    z: float = 0.0,
    twist_tip: float = 0.0,
    symmetric: bool = True,
) -> dict:
    """A straight-tapered symmetric surface: right half, quarter-chord sweep, dihedral [rad]."""
    half = span / 2
    chords = np.array([root_chord, root_chord * taper])
    x_c4 = x + root_chord / 4 + np.array([0.0, half * math.tan(sweep_c4)])
    leading_edges = np.stack([x_c4 - chords / 4, [0.0, half], [z, z + half * math.tan(dihedral)]])
    return {
        "leading_edges": leading_edges,
        "chords": chords,
        "twists": np.array([0.0, twist_tip]),
        "symmetric": symmetric,
    }


def fin(height: float, root_chord: float, taper: float, sweep_le: float, x: float, z: float):
    """A vertical tail in the x-z plane (y = 0), root to tip, not mirrored."""
    return {
        "leading_edges": np.array([[x, x + height * math.tan(sweep_le)], [0, 0], [z, z + height]]),
        "chords": np.array([root_chord, root_chord * taper]),
        "twists": np.zeros(2),
        "symmetric": False,
    }


def elliptic(aspect: float, n: int, span: float = 10.0) -> tuple[dict, vlm.Reference]:
    """Elliptic chord, straight quarter-chord line; sections at the cosine panel edges, so that
    every panel corner lies on the ellipse."""
    y = 0.5 * span * np.sin(0.5 * math.pi * np.arange(n + 1) / n)
    root = 4 * span / (math.pi * aspect)
    chords = root * np.sqrt(np.clip(1 - (2 * y / span) ** 2, 0.0, None))
    sections = {
        "leading_edges": np.stack([-chords / 4, y, np.zeros_like(y)]),
        "chords": chords,
        "twists": np.zeros_like(y),
        "symmetric": True,
    }
    return sections, vlm.Reference(span**2 / aspect, span, math.pi / 4 * root)


def rectangle_reference(span: float, chord: float, x_ref: float = 0.0) -> vlm.Reference:
    return vlm.Reference(area=span * chord, span=span, chord=chord, point=(x_ref, 0.0, 0.0))


def bertin_wing(n_spanwise: int = 4, n_chordwise: int = 1):
    """Bertin & Cummings' example: A = 5, taper 1, 45 deg quarter-chord sweep, b = 1."""
    sections = trapezoid(1.0, 0.2, sweep_c4=45 * DEG)
    surface = vlm.LiftingSurface(
        **sections, n_spanwise=n_spanwise, n_chordwise=n_chordwise, spacing="uniform"
    )
    return surface, rectangle_reference(1.0, 0.2, x_ref=0.05)


def aircraft(n: int = 1) -> tuple[list[vlm.LiftingSurface], vlm.Reference]:
    """Wing (5 deg dihedral, taper 0.5, 5 deg sweep) + horizontal tail + fin, CG at x = 0.6 m,
    0.1 m behind the wing's aerodynamic centre."""
    wing = vlm.LiftingSurface(
        **trapezoid(10.0, 1.2, 0.5, 5 * DEG, 5 * DEG), name="wing", n_spanwise=12 * n
    )
    tail = vlm.LiftingSurface(
        **trapezoid(3.6, 0.8, 0.6, 15 * DEG, x=5.0, z=0.4), name="tail", n_spanwise=6 * n
    )
    vertical = vlm.LiftingSurface(
        **fin(1.6, 1.0, 0.6, 35 * DEG, x=4.8, z=0.1), name="fin", n_spanwise=6 * n
    )
    return [wing, tail, vertical], vlm.Reference(9.0, 10.0, 0.93, (0.6, 0.0, 0.0))


# --- geometry, panelling, input checks -------------------------------------------------------


def test_surface_takes_the_planform_sections_dictionary():
    sections = trapezoid(8.0, 1.5, taper=0.4, sweep_c4=20 * DEG, dihedral=3 * DEG)
    surface = vlm.LiftingSurface(**sections, n_chordwise=4, n_spanwise=20)
    lattice = vlm.build_lattice(surface)
    assert lattice.n_panels == 2 * 4 * 20
    # straight edges: the panels tile the trapezoid exactly (area over the y-z arc length)
    area = 8.0 / math.cos(3 * DEG) * 1.5 * (1 + 0.4) / 2
    assert lattice.areas.sum() == pytest.approx(area, rel=1e-12)
    assert np.all(lattice.normals[2] > 0.99)  # up
    # mirror half first, left to right: every bound vortex runs towards +y
    assert np.all(lattice.b[1] > lattice.a[1])
    # bound vortex at the quarter chord, control point at three quarters, of each panel
    fl, bl, _, _ = np.moveaxis(lattice.vertices, 1, 0)
    np.testing.assert_allclose(lattice.a, fl + (bl - fl) / 4, atol=1e-15)
    uniform = vlm.build_lattice(vlm.LiftingSurface(**sections, n_spanwise=20, spacing="uniform"))
    ufl, ubl, ubr, ufr = np.moveaxis(uniform.vertices, 1, 0)
    np.testing.assert_allclose(
        uniform.control_points, (ufl + ufr + 3 * (ubl + ubr)) / 8, atol=1e-15
    )
    # cosine spacing: control points at the cosine midpoints, s_tip sin(pi (k + 1/2) / (2 n)),
    # on each strip's three-quarter-chord line (the right half here, from the root)
    arc = (lattice.control_points[1, 80:] ** 2 + (lattice.control_points[2, 80:] - 0) ** 2) ** 0.5
    expected = 4.0 / math.cos(3 * DEG) * np.sin(0.5 * np.pi * (np.arange(20) + 0.5) / 20)
    np.testing.assert_allclose(arc[::4], expected, rtol=1e-12)
    # cosine spacing, halves joined at y = 0: fine at the tips, coarse at the root
    widths = lattice.strip_widths[20:]
    assert widths[0] > 5 * widths[-1]
    # strips span the whole wing
    assert lattice.strip_widths.sum() == pytest.approx(8.0 / math.cos(3 * DEG), rel=1e-12)


def test_fin_sections_in_the_xz_plane():
    surface = vlm.LiftingSurface(**fin(1.5, 1.0, 0.5, 30 * DEG, 4.0, 0.0), n_spanwise=6)
    lattice = vlm.build_lattice(surface)
    assert lattice.n_panels == 6 * 4
    np.testing.assert_allclose(lattice.normals[1], -1.0)  # e_x x e_z
    assert np.all(lattice.vertices[1] == 0.0)
    # cosine spacing on a free root: clustered at both ends
    widths = lattice.strip_widths
    assert widths[0] == pytest.approx(widths[-1]) and widths[0] < widths[2]


def test_twist_is_a_nose_up_incidence():
    """A wing at incidence t and alpha 0 carries (to first order) the lift of the same wing
    untwisted at alpha t; washout (tip nose down) lowers the lift."""
    reference = rectangle_reference(8.0, 1.0)
    flat = vlm.LiftingSurface(**trapezoid(8.0, 1.0))
    incidence = {**trapezoid(8.0, 1.0), "twists": np.full(2, 0.01)}
    washout = {**trapezoid(8.0, 1.0), "twists": np.array([0.0, -0.02])}
    at_alpha = vlm.solve(flat, reference, alpha=0.01).CL
    assert vlm.solve(vlm.LiftingSurface(**incidence), reference).CL == pytest.approx(
        at_alpha, rel=2e-3
    )
    assert vlm.solve(vlm.LiftingSurface(**washout), reference, alpha=0.01).CL < at_alpha
    grid = vlm.LiftingSurface(**incidence).grid()
    assert np.all(grid[2, :, -1] < grid[2, :, 0])  # trailing edge below the leading edge


@pytest.mark.parametrize(
    ("change", "error", "message"),
    [
        ({"leading_edges": np.zeros((2, 2))}, ValueError,
         r"leading_edges must have shape \(3, n\) \(an array of numbers\), .* \(2, 2\)"),
        ({"chords": np.array([1.0, -1.0])}, ValueError, "chords must be >= 0"),
        ({"chords": np.array([0.0, 0.0])}, ValueError, "zero at both ends"),
        ({"twists": np.zeros(3)}, ValueError,
         r"twists must have shape \(2,\) \(an array of numbers\), got an array of shape \(3,\)"),
        ({"chords": np.array([1.0, math.nan])}, ValueError,
         "chords must be an array of numbers: finite, got nan at index 1"),
        ({"leading_edges": np.array([[0.0, 1.0], [1.0, 1.0], [0.0, 0.0]])}, ValueError,
         "apart in the y-z"),
        ({"leading_edges": np.array([[0.0, 0.0], [0.0, -1.0], [0.0, 0.0]])}, ValueError,
         "right half"),
        ({"leading_edges": np.array([[0.0, 0.0], [0.0, 0.0], [0.0, 1.0]])}, ValueError,
         "plane of symmetry"),
        ({"spacing": "sine"}, ValueError, "spacing must be one of"),
        ({"spacing": "cosine-root"}, ValueError, "joins its mirror half"),
        ({"n_spanwise": 0}, ValueError, "n_spanwise must be an integer of at least 1"),
        ({"symmetric": "yes"}, TypeError, "symmetric must be True or False, got str"),
        ({"n_chordwise": 2.0}, TypeError, r"n_chordwise must be an integer of at least 1 \("),
        ({"chords": "1 m"}, TypeError, "chords must be an array of numbers"),
        ({"name": 3}, TypeError, "name must be a string"),
    ],
)  # fmt: skip
def test_surface_rejects_bad_input(change, error, message):
    with pytest.raises(error, match=message):
        vlm.LiftingSurface(**{**trapezoid(4.0, 1.0), **change})


def test_solver_rejects_bad_input():
    surface = vlm.LiftingSurface(**trapezoid(4.0, 1.0), n_spanwise=4)
    good = rectangle_reference(4.0, 1.0)
    with pytest.raises(ValueError, match=r"reference.area must be a positive"):
        vlm.solve(surface, vlm.Reference(0.0, 4.0, 1.0))
    with pytest.raises(
        ValueError, match=r"reference.point must have shape \(3,\) \(an array of numbers\), got"
    ):
        vlm.solve(surface, vlm.Reference(4.0, 4.0, 1.0, (0.0, 0.0)))
    with pytest.raises(TypeError, match=r"reference must be a vlm\.Reference"):
        vlm.solve(surface, (4.0, 4.0, 1.0))
    with pytest.raises(ValueError, match="surfaces must hold at least one LiftingSurface"):
        vlm.solve([], good)
    with pytest.raises(TypeError, match="surfaces must be a LiftingSurface"):
        vlm.solve([surface, "tail"], good)
    with pytest.raises(
        ValueError, match=r"alpha must be a finite (number \[rad\]|angle in radians)"
    ):
        vlm.solve(surface, good, alpha=math.inf)
    with pytest.raises(ValueError, match=r"velocity must be a positive finite number \[m/s\]"):
        vlm.solve(surface, good, velocity=0.0)


# --- Biot-Savart -----------------------------------------------------------------------------


def biot_savart_quadrature(point, start, end) -> np.ndarray:
    """dV = dl x r / (4 pi |r|^3) integrated along the segment with scipy's quad."""
    point, start, end = map(np.asarray, (point, start, end))
    dl = end - start

    def component(t, i):
        r = point - (start + t * dl)
        return np.cross(dl, r)[i] / (4 * math.pi * np.linalg.norm(r) ** 3)

    return np.array([quad(component, 0.0, 1.0, args=(i,), epsabs=1e-13)[0] for i in range(3)])


def test_segment_velocity_matches_biot_savart_quadrature():
    rng = np.random.default_rng(7)
    points = rng.normal(size=(3, 5))
    start, end = rng.normal(size=(3, 4)), rng.normal(size=(3, 4))
    velocity = vlm.segment_velocity(points, start, end)
    for i in range(5):
        for j in range(4):
            expected = biot_savart_quadrature(points[:, i], start[:, j], end[:, j])
            np.testing.assert_allclose(velocity[:, i, j], expected, rtol=1e-9, atol=1e-12)


def test_horseshoe_is_a_bound_segment_and_two_long_legs():
    rng = np.random.default_rng(3)
    points = rng.normal(size=(3, 6))
    a, b = rng.normal(size=(3, 5)), rng.normal(size=(3, 5))
    far = 1e7 * np.array([1.0, 0.0, 0.0])[:, None]
    expected = (
        vlm.segment_velocity(points, a + far, a)
        + vlm.segment_velocity(points, a, b)
        + vlm.segment_velocity(points, b, b + far)
    )
    np.testing.assert_allclose(vlm.horseshoe_velocity(points, a, b), expected, atol=1e-10)
    # legs leaving from trailing points: bound, then a -> trailing_a reversed, b -> trailing_b
    ta, tb = a + rng.normal(size=(3, 5)), b + rng.normal(size=(3, 5))
    bent = (
        vlm.segment_velocity(points, ta + far, ta)
        + vlm.segment_velocity(points, ta, a)
        + vlm.segment_velocity(points, a, b)
        + vlm.segment_velocity(points, b, tb)
        + vlm.segment_velocity(points, tb, tb + far)
    )
    np.testing.assert_allclose(vlm.horseshoe_velocity(points, a, b, ta, tb), bent, atol=1e-10)


def test_rankine_core_of_a_segment_is_the_solid_body_rotation_inside():
    """At the middle of a segment of half-length l, Biot-Savart gives
    ``l / sqrt(l^2 + h^2) / (2 pi h)`` at the distance h; inside a Rankine core r_c that times
    ``h^2 / r_c^2`` (the solid-body rotation of a 2-D core as l grows); beyond the segment's
    ends the core does not act."""
    start, end = np.array([[-10.0], [0.0], [0.0]]), np.array([[10.0], [0.0], [0.0]])
    h = np.array([0.05, 0.1, 0.2, 0.4])
    points = np.stack([np.zeros(4), np.zeros(4), h])
    speed = -vlm.segment_velocity(points, start, end, core=0.1)[1, :, 0]  # along -y for z > 0
    free = 10.0 / np.sqrt(100.0 + h**2) / (2 * math.pi * h)
    np.testing.assert_allclose(speed, np.where(h < 0.1, free * h**2 / 0.1**2, free), rtol=1e-12)
    beyond = np.array([[10.15], [0.0], [0.05]])
    np.testing.assert_allclose(
        vlm.segment_velocity(beyond, start, end, core=0.1),
        vlm.segment_velocity(beyond, start, end),
        rtol=1e-12,
    )


def test_bound_segment_induces_nothing_at_its_own_midpoint():
    """At the middle of its bound leg (length l) a unit horseshoe induces only the two trailing
    legs' downwash, 2 / (4 pi l / 2) = 1 / (pi l); on the extension of a bound leg, nothing."""
    a, b = np.array([[0.0], [-0.5], [0.0]]), np.array([[0.0], [1.5], [0.0]])
    velocity = vlm.horseshoe_velocity(np.array([[0.0], [0.5], [0.0]]), a, b)
    np.testing.assert_allclose(velocity[:, 0, 0], [0.0, 0.0, -1.0 / (math.pi * 2.0)], atol=1e-15)
    collinear = vlm.segment_velocity(np.array([[0.0], [3.0], [0.0]]), a, b)
    assert np.all(collinear == 0.0)


# --- (a) elliptic wing: lifting line -----------------------------------------------------------


def test_elliptic_wing_approaches_lifting_line():
    """CL_alpha below 2 pi A / (A + 2) by a lifting-surface effect that fades with A (within
    1.5 % at A = 20), e -> 1 as the panels are refined, and an elliptic span loading."""
    deficits = []
    for aspect in (6.0, 12.0, 20.0):
        sections, reference = elliptic(aspect, 60)
        surface = vlm.LiftingSurface(**sections, n_spanwise=60, n_chordwise=2)
        slope = vlm.stability_derivatives(surface, reference).CL_alpha
        deficits.append(1 - slope / (2 * math.pi * aspect / (aspect + 2)))
    assert 0 < deficits[2] < deficits[1] < deficits[0] < 0.08
    assert deficits[2] < 0.015

    errors = []
    for n in (10, 20, 40, 80):
        sections, reference = elliptic(8.0, n)
        surface = vlm.LiftingSurface(**sections, n_spanwise=n, n_chordwise=1)
        solution = vlm.solve(surface, reference, alpha=4 * DEG)
        errors.append(solution.e - 1)
    assert errors[0] > errors[1] > errors[2] > errors[3] > 0  # from above, about 0.3 / n
    assert errors[3] < 0.005
    # elliptic span loading, c cl = K sqrt(1 - (2 y / b)^2), K = 4 S CL / (pi b), within 2 %
    # inboard of 70 % of the semispan; outboard a lifting surface carries less than lifting
    # line (the chord is no longer small beside the distance to the tip), the more the nearer
    # the tip: 4 to 5 % at 0.9 of the semispan, 10 to 20 % at 0.98 (4 or 8 chordwise panels
    # give the same within 3 %)
    loading = solution.span_loading
    eta = np.abs(2 * loading.y / 10.0)
    ratio = loading.c_cl / (4 * reference.area * solution.CL / (math.pi * 10.0))
    ratio = ratio / np.sqrt(1 - eta**2)
    np.testing.assert_allclose(ratio[eta < 0.7], 1.0, atol=0.02)
    right = loading.y > 0
    outboard = np.argsort(eta)[(eta[np.argsort(eta)] > 0.7) & right[np.argsort(eta)]]
    assert np.all(np.diff(ratio[outboard]) < 0) and 0.4 < ratio[outboard].min() < 0.9


def test_elliptic_wing_roll_damping_approaches_lifting_line():
    for aspect, tolerance in ((12.0, 0.07), (20.0, 0.04)):
        sections, reference = elliptic(aspect, 60)
        surface = vlm.LiftingSurface(**sections, n_spanwise=60, n_chordwise=2)
        damping = vlm.stability_derivatives(surface, reference).Cl_p
        assert damping == pytest.approx(-math.pi * aspect / (4 * (aspect + 4)), rel=tolerance)


# --- (b) published lattice result --------------------------------------------------------------


def test_bertin_cummings_swept_wing():
    surface, reference = bertin_wing()
    derivatives = vlm.stability_derivatives(surface, reference)
    assert derivatives.CL_alpha == pytest.approx(3.443, abs=0.002)
    assert derivatives.CL_alpha * DEG == pytest.approx(0.0601, abs=0.00005)
    # a swept wing's neutral point is well behind the root quarter chord
    assert derivatives.x_np > 0.05 + 0.1


# --- (c) convergence ---------------------------------------------------------------------------


@pytest.mark.parametrize("n_chordwise", [1, 4])
def test_convergence_with_panel_count(n_chordwise):
    """Bertin's wing, spanwise panels doubled: CL_alpha falls monotonically and the steps halve
    (first-order convergence), settling about 7 % below the coarse 4-panel value."""
    slopes = []
    for n in (4, 8, 16, 32, 64):
        surface, reference = bertin_wing(n, n_chordwise)
        slopes.append(vlm.stability_derivatives(surface, reference).CL_alpha)
    steps = -np.diff(slopes)
    assert np.all(steps > 0)
    np.testing.assert_allclose(steps[1:] / steps[:-1], 0.5, atol=0.12)
    limit = slopes[-1] - steps[-1]  # Richardson, first order
    assert abs(slopes[-1] / limit - 1) < 0.01
    assert 3.1 < limit < 3.25


# --- (d) symmetry ------------------------------------------------------------------------------


def test_symmetric_flight_has_no_lateral_loads():
    surfaces, reference = aircraft()
    model = vlm.VortexLattice(surfaces, reference)
    solution = model.solve(alpha=5 * DEG, q=0.2, velocity=30.0)
    assert solution.CL > 0.3
    for value in (solution.CY, solution.Cl, solution.Cn):
        assert abs(value) < 1e-15
    # the mirror halves carry mirror loads: strip by strip, surface by surface
    loading = solution.span_loading
    for index in (0, 1):  # wing and tail
        strips = loading.surface == index
        c_cl = loading.c_cl[strips]
        np.testing.assert_allclose(c_cl, c_cl[::-1], rtol=1e-12)
        np.testing.assert_allclose(loading.y[strips], -loading.y[strips][::-1], atol=1e-14)


def test_asymmetric_flight_is_solved_on_the_whole_configuration():
    """Sideslip and roll give lateral loads, odd in beta and p (mirror images of each other),
    with the same lift."""
    surfaces, reference = aircraft()
    model = vlm.VortexLattice(surfaces, reference)
    for condition in ({"beta": 4 * DEG}, {"p": 0.3}, {"r": 0.2}):
        plus = model.solve(alpha=3 * DEG, velocity=25.0, **condition)
        minus = model.solve(alpha=3 * DEG, velocity=25.0, **{k: -v for k, v in condition.items()})
        assert abs(plus.Cl) > 1e-4 and abs(plus.Cn) > 1e-5 and abs(plus.CY) > 1e-4
        for name in ("CY", "Cl", "Cn"):
            assert getattr(plus, name) == pytest.approx(-getattr(minus, name), rel=1e-10)
        for name in ("CL", "Cm", "CDi"):
            assert getattr(plus, name) == pytest.approx(getattr(minus, name), rel=1e-10)


def test_mirroring_equals_two_explicit_halves():
    sections = trapezoid(6.0, 1.0, taper=0.5, sweep_c4=25 * DEG, dihedral=6 * DEG)
    left = {**sections, "symmetric": False}
    left["leading_edges"] = sections["leading_edges"] * np.array([1.0, -1.0, 1.0])[:, None]
    options = {"n_spanwise": 8, "spacing": "uniform"}  # the halves touch: no clustering there
    mirrored = vlm.LiftingSurface(**sections, **options)
    halves = [vlm.LiftingSurface(**{**sections, "symmetric": False}, **options)]
    halves.append(vlm.LiftingSurface(**left, **options))
    reference = vlm.Reference(4.5, 6.0, 0.75, (0.3, 0.0, 0.0))
    one = vlm.stability_derivatives(mirrored, reference, alpha=4 * DEG)
    two = vlm.stability_derivatives(halves, reference, alpha=4 * DEG)
    for name, value in one._asdict().items():
        if name != "CDi":
            assert getattr(two, name) == pytest.approx(value, rel=1e-9, abs=1e-14), name
    # the Trefftz wash of one surface's wake on another's is integrated across its segments,
    # not sampled at their middles: the same drag to the discretisation error
    assert two.CDi == pytest.approx(one.CDi, rel=1e-3)


# --- (e) signs and classical estimates -----------------------------------------------------------


def test_dihedral_gives_negative_roll_due_to_sideslip_growing_linearly():
    reference = rectangle_reference(8.0, 1.0, x_ref=0.25)
    values = {}
    for dihedral in (0.0, 2.5, 5.0, 10.0):
        surface = vlm.LiftingSurface(**trapezoid(8.0, 1.0, dihedral=dihedral * DEG))
        values[dihedral] = vlm.stability_derivatives(surface, reference).Cl_beta
    assert abs(values[0.0]) < 1e-15  # flat, unswept, no lift: no dihedral effect
    per_radian = [values[d] / math.sin(d * DEG) for d in (2.5, 5.0, 10.0)]
    assert 0 > per_radian[0] > per_radian[1] > per_radian[2]  # slightly faster than linear
    np.testing.assert_allclose(per_radian, per_radian[0], rtol=0.04)


def test_sweepback_gives_negative_roll_due_to_sideslip_proportional_to_lift():
    surface, reference = bertin_wing(8, 2)
    model = vlm.VortexLattice(surface, reference)
    assert abs(model.stability_derivatives(0.0).Cl_beta) < 1e-15
    ratios = []
    for alpha in (2 * DEG, 4 * DEG, 8 * DEG):
        derivatives = model.stability_derivatives(alpha)
        assert derivatives.Cl_beta < 0 < derivatives.CL
        ratios.append(derivatives.Cl_beta / derivatives.CL)
    np.testing.assert_allclose(ratios, ratios[0], rtol=0.02)
    forward = vlm.LiftingSurface(**trapezoid(1.0, 0.2, sweep_c4=-30 * DEG), n_spanwise=8)
    assert vlm.stability_derivatives(forward, reference, 4 * DEG).Cl_beta > 0


def test_fin_behind_the_centre_of_gravity_is_weathercock_stable():
    vertical = vlm.LiftingSurface(**fin(1.6, 1.0, 0.6, 35 * DEG, x=4.8, z=0.0), n_spanwise=8)
    reference = vlm.Reference(9.0, 10.0, 0.93, (0.5, 0.0, 0.0))
    behind = vlm.stability_derivatives(vertical, reference)
    assert behind.Cn_beta > 0 and behind.CY_beta < 0
    assert behind.Cn_r < 0 and behind.Cl_beta < 0  # yaw damping; a fin above y = 0 rolls left
    ahead = vlm.stability_derivatives(vertical, reference._replace(point=(8.0, 0.0, 0.0)))
    assert ahead.Cn_beta < 0 and ahead.CY_beta == pytest.approx(behind.CY_beta)
    surfaces, reference = aircraft()
    whole = vlm.stability_derivatives(surfaces, reference, alpha=3 * DEG)
    assert whole.Cn_beta > 0.1 and whole.CY_beta < -0.2 and whole.Cl_beta < 0


def test_roll_damping_approaches_the_strip_estimate_from_below():
    """Strip theory, -CL_alpha / 12 (1 + 3 taper) / (1 + taper), overstates the damping of a
    straight wing (by about 35 % for a rectangle of A = 6): the lattice value is smaller in
    magnitude and gets within 15 % of it as A grows."""
    ratios = {}
    for taper in (1.0, 0.25):
        for aspect in (6.0, 12.0, 20.0):
            span = 10.0
            root = 2 * span / (aspect * (1 + taper))
            surface = vlm.LiftingSurface(**trapezoid(span, root, taper), n_spanwise=30)
            reference = vlm.Reference(span**2 / aspect, span, root * (1 + taper) / 2)
            d = vlm.stability_derivatives(surface, reference)
            strip = -d.CL_alpha / 12 * (1 + 3 * taper) / (1 + taper)
            assert d.Cl_p < 0
            ratios[taper, aspect] = d.Cl_p / strip
    for taper in (1.0, 0.25):
        assert ratios[taper, 6.0] < ratios[taper, 12.0] < ratios[taper, 20.0] < 1
    assert ratios[0.25, 20.0] > 0.85
    assert ratios[1.0, 6.0] == pytest.approx(0.63, abs=0.03)


def test_tail_makes_the_aircraft_statically_stable():
    surfaces, reference = aircraft()
    wing_alone = vlm.stability_derivatives(surfaces[:1], reference, alpha=2 * DEG)
    with_tail = vlm.stability_derivatives(surfaces, reference, alpha=2 * DEG)
    assert wing_alone.Cm_alpha > 0  # CG behind the wing's aerodynamic centre: unstable
    assert with_tail.Cm_alpha < 0 and with_tail.x_np > reference.point[0] + 0.3
    assert with_tail.Cm_q < wing_alone.Cm_q < 0
    # about the neutral point Cm does not change with alpha (exactly at zero lift, where the
    # lift slope is the normal-force slope; at 2 deg to 0.2 %); behind it, it grows
    neutral = vlm.stability_derivatives(surfaces, reference).x_np
    at_np = reference._replace(point=(neutral, 0.0, 0.0))
    assert abs(vlm.stability_derivatives(surfaces, at_np).Cm_alpha) < 1e-12
    at_np = reference._replace(point=(with_tail.x_np, 0.0, 0.0))
    at_2_deg = vlm.stability_derivatives(surfaces, at_np, alpha=2 * DEG).Cm_alpha
    assert abs(at_2_deg) < 2e-3 * abs(with_tail.Cm_alpha)
    aft = reference._replace(point=(with_tail.x_np + 0.2, 0.0, 0.0))
    assert vlm.stability_derivatives(surfaces, aft, alpha=2 * DEG).Cm_alpha > 0


# --- internal consistency --------------------------------------------------------------------


def test_derivatives_equal_finite_differences_of_the_solution():
    """The exact linearisation against central differences of solve(): stability-axis rates
    p_s, r_s are body rates p = cos(a) p_s - sin(a) r_s, r = sin(a) p_s + cos(a) r_s."""
    surfaces, reference = aircraft()
    model = vlm.VortexLattice(surfaces, reference)
    alpha, speed, h = 4 * DEG, 40.0, 1e-4
    derivatives = model.stability_derivatives(alpha)
    ca, sa = math.cos(alpha), math.sin(alpha)
    roll, pitch = 2 * speed / reference.span * h, 2 * speed / reference.chord * h
    perturbations = {
        "alpha": ({"alpha": alpha + h}, {"alpha": alpha - h}),
        "beta": ({"alpha": alpha, "beta": h}, {"alpha": alpha, "beta": -h}),
        "p": ({"alpha": alpha, "p": ca * roll, "r": sa * roll},) * 2,
        "q": ({"alpha": alpha, "q": pitch},) * 2,
        "r": ({"alpha": alpha, "p": -sa * roll, "r": ca * roll},) * 2,
    }
    checks = {
        "alpha": ("CL", "Cm"),
        "beta": ("CY", "Cl", "Cn"),
        "p": ("CY", "Cl", "Cn"),
        "q": ("CL", "Cm"),
        "r": ("CY", "Cl", "Cn"),
    }
    for variable, (up, down) in perturbations.items():
        if variable in "pqr":
            down = {k: (-v if k != "alpha" else v) for k, v in down.items()}
        plus = model.solve(**up, velocity=speed)
        minus = model.solve(**down, velocity=speed)
        for coefficient in checks[variable]:
            numeric = (getattr(plus, coefficient) - getattr(minus, coefficient)) / (2 * h)
            exact = getattr(derivatives, f"{coefficient}_{variable}")
            assert exact == pytest.approx(numeric, rel=1e-6, abs=1e-9), (coefficient, variable)


def test_loads_are_consistent():
    surfaces, reference = aircraft()
    model = vlm.VortexLattice(surfaces, reference)
    solution = model.solve(alpha=5 * DEG, beta=2 * DEG, p=0.1, velocity=30.0, density=1.1)
    loading = solution.span_loading
    total = np.sum(loading.c_cl * loading.width) / reference.area
    assert total == pytest.approx(solution.CL, rel=1e-12)
    np.testing.assert_allclose(solution.panel_forces.sum(axis=1), solution.force, rtol=1e-12)
    # moment about another point: M2 = M1 + (x1 - x2) x F (no rates: the centre then matters)
    moved = vlm.Reference(*reference[:3], point=(2.0, 0.3, -0.2))
    one = model.solve(alpha=5 * DEG, beta=2 * DEG, velocity=30.0)
    two = vlm.VortexLattice(surfaces, moved).solve(alpha=5 * DEG, beta=2 * DEG, velocity=30.0)
    shift = np.subtract(reference.point, moved.point)
    np.testing.assert_allclose(two.moment, one.moment + np.cross(shift, one.force), rtol=1e-10)
    # lift = q S CL, and lift per strip from circulation: rho V Gamma for a flat wing at alpha 0+
    assert -np.array([0, 0, 1.0]) @ np.diag([-1, 1, -1]) @ one.force > 0
    assert math.isnan(model.solve().e)  # no lift, no induced drag


def test_trefftz_and_near_field_drag_agree_on_a_flat_wing():
    sections, reference = elliptic(8.0, 40)
    surface = vlm.LiftingSurface(**sections, n_spanwise=40, n_chordwise=1)
    solution = vlm.solve(surface, reference, alpha=5 * DEG)
    assert solution.CDi == pytest.approx(solution.CDi_near_field, rel=0.01)
    assert solution.CDi == pytest.approx(solution.CL**2 / (math.pi * 8.0), rel=0.02)


# --- (f) AeroSandbox on the same panels --------------------------------------------------------


def aerosandbox_airplane(asb, surfaces, reference):
    """AeroSandbox sections at exactly our panel edges (one of its panels between two)."""
    wings = []
    for surface in surfaces:
        grid = surface.grid()
        leading, trailing = grid[:, :, 0], grid[:, :, -1]
        chords = np.linalg.norm(trailing - leading, axis=0)
        steps = np.hypot(*np.diff(surface.leading_edges[1:], axis=1))
        arc = np.concatenate([[0.0], np.cumsum(steps)])
        twists = np.degrees(np.interp(surface.stations(), arc, surface.twists))
        xsecs = [
            asb.WingXSec(
                xyz_le=leading[:, k],
                chord=chords[k],
                twist=twists[k],  # about the leading edge, as ours
                airfoil=asb.Airfoil("naca0012"),
            )
            for k in range(leading.shape[1])
        ]
        wings.append(asb.Wing(xsecs=xsecs, symmetric=surface.symmetric))
    return asb.Airplane(
        wings=wings,
        s_ref=reference.area,
        b_ref=reference.span,
        c_ref=reference.chord,
        xyz_ref=list(reference.point),
    )


def aerosandbox_vlm(asb, surfaces, reference, n_chordwise, **condition):
    import aerosandbox.numpy as anp

    return asb.VortexLatticeMethod(
        aerosandbox_airplane(asb, surfaces, reference),
        asb.OperatingPoint(**condition),
        spanwise_resolution=1,
        chordwise_resolution=n_chordwise,
        chordwise_spacing_function=anp.linspace,
    )


def configurations():
    """Cases on which mecvoo and AeroSandbox solve the same equations (uniform spacing), with
    their chordwise panel count; ``core=0`` is passed for them."""
    swept = vlm.LiftingSurface(
        **trapezoid(6.0, 1.4, 0.4, 30 * DEG, 6 * DEG), n_spanwise=10, n_chordwise=3,
        spacing="uniform",
    )  # fmt: skip
    swept_reference = vlm.Reference(5.88, 6.0, 0.98, (0.5, 0.0, 0.0))
    twisted = vlm.LiftingSurface(
        **trapezoid(8.0, 1.2, 0.6, 0.0, 8 * DEG, twist_tip=-4 * DEG), n_spanwise=10,
        n_chordwise=2, spacing="uniform",
    )  # fmt: skip
    twisted_reference = vlm.Reference(7.68, 8.0, 0.96, (0.3, 0.0, 0.0))
    surfaces, reference = aircraft()
    small = [vlm.LiftingSurface(**{**vars(s), "n_chordwise": 3, "spacing": "uniform"})
             for s in surfaces]  # fmt: skip
    return {
        "bertin": ([bertin_wing()[0]], bertin_wing()[1], 1),
        "swept tapered dihedral": ([swept], swept_reference, 3),
        "washout and dihedral": ([twisted], twisted_reference, 2),
        "wing + tail + fin": (small, reference, 3),
    }


@pytest.mark.parametrize(
    "case", ["bertin", "swept tapered dihedral", "washout and dihedral", "wing + tail + fin"]
)
@pytest.mark.parametrize("alpha_deg", [0.0, 5.0])
def test_derivatives_match_aerosandbox(case, alpha_deg):
    asb = pytest.importorskip("aerosandbox")
    surfaces, reference, n_chordwise = configurations()[case]
    alpha = alpha_deg * DEG
    ours = vlm.stability_derivatives(surfaces, reference, alpha, core=0.0)
    theirs = aerosandbox_vlm(
        asb, surfaces, reference, n_chordwise, velocity=10.0, alpha=alpha_deg
    ).run_with_stability_derivatives(q=False, r=False)
    # AeroSandbox's moments are in body axes: Cl_b = cos(a) Cl_s - sin(a) Cn_s, and so on
    ca, sa = math.cos(alpha), math.sin(alpha)
    expected = {
        "CLa": ours.CL_alpha,
        "Cma": ours.Cm_alpha,
        "Clb": ca * ours.Cl_beta - sa * ours.Cn_beta,
        "Cnb": sa * ours.Cl_beta + ca * ours.Cn_beta,
        "CL": ours.CL,
        "Cm": ours.Cm,
        "x_np": ours.x_np,
    }
    if alpha == 0.0:  # body and stability rates coincide
        expected.update({"Clp": ours.Cl_p, "Cnp": ours.Cn_p})
        # AeroSandbox's side force is in wind axes, which turn with beta: + CD (near field)
        drag = vlm.solve(surfaces, reference, core=0.0).CDi_near_field
        expected["CYb"] = ours.CY_beta + drag
    # AeroSandbox differentiates forward with steps of 0.001 deg: an error of the step times the
    # second derivative, up to 2e-5 here (our derivatives are exact); values agree to 1e-9.
    # On a twisted wing mecvoo's legs follow the panels' side edges to the trailing edge and
    # AeroSandbox's leave straight aft from the bound vortex: they differ by the twist times
    # the part of the chord behind the bound vortex: 0.2 % of the lift slope, 0.6 % of the roll
    # damping here.
    rel, tol = (1e-2, 2e-3) if case == "washout and dihedral" else (1e-4, 5e-5)
    for key, value in expected.items():
        assert float(theirs[key]) == pytest.approx(value, rel=rel, abs=tol), key


def test_flight_condition_matches_aerosandbox():
    """Sideslip and all three body rates. AeroSandbox turns the aircraft about the geometry
    origin (not about xyz_ref), so the reference point is put there."""
    asb = pytest.importorskip("aerosandbox")
    surfaces, reference, n_chordwise = configurations()["wing + tail + fin"]
    reference = reference._replace(point=(0.0, 0.0, 0.0))
    condition = {"alpha": 3.0, "beta": 4.0, "p": 0.3, "q": 0.2, "r": -0.25}
    ours = vlm.solve(
        surfaces,
        reference,
        *(condition[k] * (DEG if k in ("alpha", "beta") else 1.0) for k in condition),
        velocity=20.0,
        core=0.0,
    )
    theirs = aerosandbox_vlm(
        asb, surfaces, reference, n_chordwise, velocity=20.0, **condition
    ).run()
    ca, sa = math.cos(3 * DEG), math.sin(3 * DEG)
    q_s = 0.5 * 1.225 * 20.0**2 * reference.area
    force_body = np.diag([-1.0, 1.0, -1.0]) @ ours.force
    np.testing.assert_allclose(np.asarray(theirs["F_b"], dtype=float), force_body, rtol=1e-6)
    assert float(theirs["CL"]) == pytest.approx(ours.CL, rel=1e-6)
    assert float(theirs["Cm"]) == pytest.approx(ours.Cm, rel=1e-6)
    assert float(theirs["Cl"]) == pytest.approx(ca * ours.Cl - sa * ours.Cn, rel=1e-6)
    assert float(theirs["Cn"]) == pytest.approx(sa * ours.Cl + ca * ours.Cn, rel=1e-6)
    assert force_body[1] / q_s == pytest.approx(ours.CY, rel=1e-12)
