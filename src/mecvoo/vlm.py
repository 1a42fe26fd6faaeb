"""Vortex-lattice method: lift, induced drag and stability derivatives of thin lifting surfaces.

Each lifting surface (wing, horizontal tail, fin) is a thin sheet divided into panels. Every
panel carries a horseshoe vortex: a bound segment on the panel's quarter-chord line and two
trailing legs. The flow-tangency condition at each panel's control point gives one linear
equation per panel, solved densely for the circulations; loads follow from Kutta-Joukowski on
the bound segments, induced drag from the Trefftz plane [1]_ [2]_ [3]_.

Vortex-lattice conventions
--------------------------
* **Geometry axes** (the usual VLM axes, those of AVL and AeroSandbox): x aft (downstream), y
  right, z up, in metres. Body axes (x forward, y right, z down) are geometry axes rotated by pi
  about y: ``v_body = diag(-1, 1, -1) @ v_geometry``.
* **Free stream** of speed ``V`` at angle of attack ``alpha`` and sideslip ``beta`` [rad]: the
  air moves relative to the aircraft with ``V (cos a cos b, -sin b, sin a cos b)`` in geometry
  axes (positive alpha: the air comes from below; positive beta: it comes from the right).
  **Body rates** ``p, q, r`` [rad/s] are body-axis components; rotation about the reference
  point ``x_ref`` adds ``-omega x (x - x_ref)`` to the onset flow at each point.
* **Small-angle (linear) model.** The lattice stays on the undeflected geometry and its wake
  does not move with the flight condition: each trailing leg runs from the bound vortex along
  the panel's side edge to the trailing edge, then to x = +infinity along the geometry x axis
  (the body axis, not the free stream, as in AVL [5]_). The circulations are then linear in the
  onset state ``(V_inf, omega)``: the lattice is solved once for the six unit states and every
  flight condition is a combination of those solutions; loads are exact quadratic forms in the
  state. (A wake along the free stream would make the lattice depend on alpha and beta and
  would still pass through a fin behind a high wing at small alpha.) Following the side edges
  to the trailing edge keeps the legs of a twisted surface on the surface: legs trailed
  straight aft from the bound vortex of a twisted strip pass above or below the panels behind
  it, at a height that does not shrink with the strip's width, and the loads of fine lattices
  then drift (the pitching moment of the example aircraft's wing alone moved by 80 % between 32
  and 96 strips per half).
* **Control points** are at three quarters of each panel's chord, at the middle of the strip
  for ``spacing="uniform"`` and at the cosine midpoint of the strip for ``spacing="cosine"``
  (the station at the half-way angle of the cosine distribution, as AVL places them): with the
  panel edges and control points interleaved on one cosine distribution, the lattice
  resolves the loading at the free tips with a few strips (the example aircraft's wing: lift
  slope within 0.05 % of its converged value with 16 strips per half, where control points in
  the middle of the strips are 1 % off with 32).
* **Vortex core.** Seen from the points of *other* surfaces, every vortex segment induces the
  Biot-Savart velocity outside a cylinder of radius ``r_c`` along it and the solid-body
  (Rankine) velocity ``Gamma h / (2 pi r_c^2)`` at the distance ``h < r_c`` inside [6]_, with
  ``r_c = core`` (``CORE = 0.5``) times its lattice spacing: the width of the wider strip beside
  a trailing leg, the chord of a bound vortex's panel. The discrete legs stand for a continuous
  wake sheet; smoothed over their spacing they look like it from off the lattice. A control
  point crossed by another surface's wake - a fin behind a high wing, a tailplane in the wing's
  wake sheet - then sees a bounded velocity of the size of the sheet's velocity jump, instead
  of a singular one that changes at random with where the nearest leg falls. The points of a
  segment's own surface see point vortices (they lie between its vortex lines, where the
  classical lattice is accurate): a surface on its own is the classical lattice, and so are
  vortex lines that two surfaces share at a junction, seen from either. The core shrinks with
  the panels; the lattice converges to the classical one's limit. ``core=0`` gives point
  vortices everywhere (AeroSandbox's lattice).
* **Coefficients** are in stability axes (body axes rotated by alpha about y): lift ``CL`` up,
  normal to the free stream in the plane of symmetry; drag along the free stream; side force
  ``CY`` along +y (right); rolling moment ``Cl`` positive right wing down, pitching moment
  ``Cm`` nose up, yawing moment ``Cn`` nose right, about the reference point. Forces are over
  ``q S``, ``Cl`` and ``Cn`` over ``q S b``, ``Cm`` over ``q S c`` with ``q = rho V^2 / 2``. With
  these signs positive dihedral gives ``Cl_beta < 0`` and a fin behind the centre of gravity
  ``Cn_beta > 0``. Rate derivatives are with respect to ``p b / (2 V)``, ``q c / (2 V)`` and
  ``r b / (2 V)``, with stability-axis rates. SI units and radians throughout.
* **Induced drag** ``CDi`` comes from the Trefftz plane (the y-z plane far downstream, normal to
  the trailing legs): ``D = -(rho / 2) sum_i G_i w_i ds_i`` over the strips, with ``G_i`` a
  strip's total circulation and ``w_i ds_i`` the normal wash across its trailing-edge segment
  of width ``ds_i`` [1]_ [2]_: at the segment's middle for the wakes of its own surface,
  integrated exactly (with the cores) for the others', so that crossing wakes do not depend on
  where the middles fall. The near-field value (the drag component of the
  Kutta-Joukowski forces) is also returned as ``CDi_near_field``: it is less accurate, as it
  depends on how the panels resolve the induced velocity at the bound vortices.
* **Control surfaces** (:class:`ControlSurface`, on a :class:`LiftingSurface`): a
  trailing-edge flap deflected by ``delta`` turns the normals of the panels aft of its hinge
  by ``delta`` about their spanwise direction, to first order, with the panels and the wake
  in place (AVL's small-deflection model [5]_); :meth:`VortexLattice.control_derivatives`
  gives the exact derivatives of that linear model, solved with the same influence matrix.
* **Symmetry.** When the configuration is its own mirror image in y = 0 (every surface mirrored,
  or lying in the plane y = 0 like a fin without incidence), the lattice is solved as two
  half-size systems, symmetric (alpha, q) and antisymmetric (beta, p, r): the same answer as
  the full system to round-off, at a quarter of the cost of the factorisation.

Range of validity (checked; see :class:`mecvoo.errors.ValidityWarning`): attached, linear,
incompressible flow. ``|alpha|`` or ``|beta|`` above 15 deg (where wings stall) gives a
``ValidityWarning``, above 30 deg a ``ValueError``: there the wake, fixed along the body axis,
is far from where the air takes it, and the answer is not a model of any flight. A surface
whose leading edge is swept more than 60 deg (on average over its span) or whose aspect ratio
(span squared over area, both halves of a mirrored surface) is below 1 gives a
``ValidityWarning``: there the flow separates along the leading edge and the vortex lift it
produces (Polhamus) is not in the lattice. Surfaces that coincide or overlap, or that pass
through each other, are a ``ValueError``; surfaces that touch along an edge (a fin under a
T-tail, fins on the tips of a tailplane, a fin on a wing's root chord) are handled. A lattice
whose dense matrices would need more than ``MEMORY_LIMIT`` bytes is a ``ValueError``, raised
before anything is allocated.

Geometry: a :class:`LiftingSurface` takes the dictionary of ``mecvoo.wing.Planform.sections()``:
the leading edges ``(3, n)`` of sections from root to tip (the right half for a symmetric
surface, or a fin's sections in the x-z plane), chords, section incidences ``twists`` (a nose-up
rotation of the chord line about the leading edge, around the local spanwise direction) and
``symmetric``. A symmetric surface is mirrored explicitly about y = 0: both halves are panelled,
so sideslip and roll are solved on the full configuration. Sweep, dihedral and twist enter only
through the geometry of the panels.

Examples
--------
>>> import numpy as np
>>> from mecvoo import vlm
>>> wing = vlm.LiftingSurface(leading_edges=np.array([[0.0, 0.0], [0.0, 5.0], [0.0, 0.0]]),
...     chords=np.array([1.0, 1.0]), twists=np.zeros(2), symmetric=True)
>>> ref = vlm.Reference(area=10.0, span=10.0, chord=1.0, point=(0.25, 0.0, 0.0))
>>> d = vlm.stability_derivatives([wing], ref)
>>> round(d.CL_alpha, 2), round(d.x_np, 3)      # per rad; neutral point [m]
(4.84, 0.244)

References
----------
.. [1] J. Katz and A. Plotkin, *Low-Speed Aerodynamics*, 2nd ed., Cambridge University Press
   (2001): the velocity of a vortex segment (ch. 10), horseshoe-element lattices (ch. 12) and
   the induced drag in the Trefftz plane (ch. 8).
.. [2] M. Drela, *Flight Vehicle Aerodynamics*, MIT Press (2014): the horseshoe-vortex velocity
   in the form used here (with ``1 / (|a| |b| + a . b)``), and the Trefftz-plane drag.
.. [3] J. J. Bertin and R. M. Cummings, *Aerodynamics for Engineers*, Pearson, chapter 7 (the
   vortex-lattice method and its worked example of a swept wing).
.. [4] B. Etkin and L. D. Reid, *Dynamics of Flight: Stability and Control*, 3rd ed., Wiley
   (1996), chapters 4 and 5 (stability axes and derivatives).
.. [5] M. Drela and H. Youngren, *AVL 3.36 User Primer* (2017): the same horseshoe model,
   trailing legs along x, cosine spacing with interleaved control points, stability-axis
   derivatives, and the advice that trailing legs must not pass close to control points.
.. [6] J. G. Leishman, *Principles of Helicopter Aerodynamics*, 2nd ed., Cambridge University
   Press (2006), ch. 10: vortex core models (Rankine, Scully, Vatistas) for Biot-Savart
   velocities near a vortex line.
"""

from __future__ import annotations

import dataclasses
import math
import warnings
from collections.abc import Iterable, Iterator, Mapping
from dataclasses import dataclass
from functools import lru_cache
from typing import NamedTuple

import numpy as np

from mecvoo._backend import ANY, FLAG, Custom, Integer, Real, accepts, finite_array
from mecvoo.errors import ValidityWarning

__all__ = [
    "CORE",
    "MEMORY_LIMIT",
    "ControlDerivatives",
    "ControlSurface",
    "DerivativesWithError",
    "Lattice",
    "LiftingSurface",
    "Reference",
    "Solution",
    "SpanLoading",
    "StabilityDerivatives",
    "VortexLattice",
    "build_lattice",
    "horseshoe_velocity",
    "segment_velocity",
    "solve",
    "stability_derivatives",
    "stability_derivatives_with_error",
    "with_junctions",
]

#: Vortex core radius of each segment seen from other surfaces, as a fraction of its lattice
#: spacing (see the module docstring); 0 gives point vortices everywhere.
CORE = 0.5

#: Largest memory [bytes] the dense matrices of a lattice may take (``16 n^2`` for n panels:
#: the influence matrix and its LU factors); a larger lattice is a ValueError.
MEMORY_LIMIT = 4 * 2**30

SPACINGS = ("cosine", "cosine-tip", "cosine-root", "uniform")

#: |alpha|, |beta| beyond which the linear lattice warns, and beyond which it refuses [rad].
LINEAR_RANGE = math.radians(15.0)
MAX_ANGLE = math.radians(30.0)
#: Leading-edge sweep [rad] and aspect ratio beyond which a surface separates at its leading
#: edge (vortex lift, not in the lattice).
MAX_SWEEP = math.radians(60.0)
MIN_ASPECT_RATIO = 1.0

#: Geometry axes from body axes and back (a rotation by pi about y; its own inverse).
_G_FROM_B = np.diag([-1.0, 1.0, -1.0])
_MIRROR = np.array([1.0, -1.0, 1.0])

#: Elements per block of field points in the influence loops (they stay in cache).
_BLOCK_ELEMENTS = 2**16


# --- input checks (parameters: kind -> TypeError, value -> ValueError) ----------------------


@lru_cache(maxsize=16)
def _real_kind(unit: str, positive: bool) -> Real:
    expected = "a positive finite number" if positive else "a finite number"
    return Real(f"{expected} [{unit}]", low=0.0 if positive else None, open_low=positive,
                finite=True, array=False)  # fmt: skip


def _real(value, name: str, unit: str, positive: bool = False) -> float:
    """One real number as a float (finite; positive if asked), by the package's kinds:
    numbers, 0-d arrays and sympy numbers without free symbols (``rad(5)`` is ``pi/36``);
    a string, None or a symbol is a TypeError."""
    return _real_kind(unit, positive).number(value, name)


def _array(value, name: str, shape: tuple[int | None, ...]) -> np.ndarray:
    """Float array of the given shape (None: any length), finite, or an error naming it."""
    return finite_array(value, name, "an array of numbers", shape)


_COUNT = Integer("an integer of at least 1", low=1)


def _count(value, name: str) -> int:
    """A positive integer (numpy integers too; not a bool or a float)."""
    return _COUNT.normalise(value, name)[0]


def _flag(value, name: str) -> bool:
    return FLAG.normalise(value, name)[0]


def _text(value, name: str, choices: tuple[str, ...] | None = None) -> str:
    if not isinstance(value, str):
        raise TypeError(f"{name} must be a string, got {type(value).__name__} {value!r}")
    if choices is not None and value not in choices:
        raise ValueError(f"{name} must be one of {choices}, got {value!r}")
    return value


def _fraction(value, name: str) -> float:
    number = _real(value, name, "-")
    if not 0.0 <= number <= 1.0:
        raise ValueError(f"{name} must be in [0, 1], got {value!r}")
    return number


def _surfaces(surfaces) -> tuple[LiftingSurface, ...]:
    if isinstance(surfaces, LiftingSurface):
        return (surfaces,)
    if isinstance(surfaces, (str, Mapping)) or not isinstance(surfaces, Iterable):
        raise TypeError(
            f"surfaces must be a LiftingSurface or a sequence of them, got {surfaces!r}"
        )
    surfaces = tuple(surfaces)
    wrong = [s for s in surfaces if not isinstance(s, LiftingSurface)]
    if wrong:
        raise TypeError(
            f"surfaces must be a LiftingSurface or a sequence of them, got {wrong[0]!r}"
        )
    if not surfaces:
        raise ValueError("surfaces must hold at least one LiftingSurface, got an empty sequence")
    return surfaces


def _controls(controls, symmetric: bool) -> tuple[ControlSurface, ...]:
    if isinstance(controls, ControlSurface):
        controls = (controls,)
    if isinstance(controls, str) or not isinstance(controls, Iterable):
        raise TypeError(f"controls must be a sequence of ControlSurface, got {controls!r}")
    controls = tuple(controls)
    for control in controls:
        if not isinstance(control, ControlSurface):
            raise TypeError(f"controls must be a sequence of ControlSurface, got {control!r}")
        if control.antisymmetric and not symmetric:
            raise ValueError(
                f"control {control.name!r} is antisymmetric but its surface is not symmetric "
                "(only a mirrored surface has a mirror half to deflect the other way)"
            )
    return controls


def _reference(reference: Reference) -> Reference:
    if not isinstance(reference, Reference):
        raise TypeError(f"reference must be a vlm.Reference, got {reference!r}")
    area = _real(reference.area, "reference.area", "m^2", positive=True)
    span = _real(reference.span, "reference.span", "m", positive=True)
    chord = _real(reference.chord, "reference.chord", "m", positive=True)
    point = _array(reference.point, "reference.point", (3,))
    return Reference(area, span, chord, tuple(float(x) for x in point))


def _surfaces_argument(surfaces, name: str) -> tuple[LiftingSurface, ...]:
    return _surfaces(surfaces)


def _reference_argument(reference, name: str) -> Reference:
    return _reference(reference)


SURFACES = Custom(_surfaces_argument, "a LiftingSurface or a sequence of them", None)
REFERENCE = Custom(_reference_argument, "a vlm.Reference(area, span, chord, point)", None)
#: Flow angles and rates of one flight condition: one finite number each.
FLOW = Real("a finite angle in radians", finite=True, array=False)
RATE = Real("a finite body angular rate in rad/s", finite=True, array=False)
CORE_RADIUS = Real("a vortex core size in panel spacings, zero or more", low=0.0, finite=True,
                   array=False)  # fmt: skip


def _angles(alpha, beta) -> tuple[float, float]:
    """alpha and beta [rad], checked against the linear range (warning, then error)."""
    alpha, beta = _real(alpha, "alpha", "rad"), _real(beta, "beta", "rad")
    for name, angle in (("alpha", alpha), ("beta", beta)):
        if abs(angle) > MAX_ANGLE:
            raise ValueError(
                f"{name} = {math.degrees(angle):.4g} deg is beyond the vortex lattice's range "
                f"(|{name}| <= {math.degrees(MAX_ANGLE):g} deg): its wake stays along the body "
                "axis and its flow attached, so the answer would not describe any flight"
            )
        if abs(angle) > LINEAR_RANGE:
            warnings.warn(
                f"{name} = {math.degrees(angle):.4g} deg is beyond the linear range of the "
                f"vortex lattice (|{name}| <= {math.degrees(LINEAR_RANGE):g} deg): real wings "
                "stall there, and the lattice models neither stall nor the wake's deflection",
                ValidityWarning,
                stacklevel=3,
            )
    return alpha, beta


def _check_memory(surfaces: tuple[LiftingSurface, ...]) -> None:
    """A ValueError, before any allocation, if the dense matrices would exceed the limit."""
    panels = sum(s.n_chordwise * s.n_spanwise * (2 if s.symmetric else 1) for s in surfaces)
    needed = 16 * panels**2
    if needed > MEMORY_LIMIT:
        raise ValueError(
            f"a lattice of {panels} panels needs about {needed / 2**30:.3g} GiB for its dense "
            f"influence matrix and factors (16 n^2 bytes), more than the limit of "
            f"{MEMORY_LIMIT / 2**30:.3g} GiB (mecvoo.vlm.MEMORY_LIMIT, about "
            f"{math.isqrt(MEMORY_LIMIT // 16)} panels); use fewer panels"
        )


# --- geometry and panelling ------------------------------------------------------------------


@dataclass(frozen=True, kw_only=True)
class ControlSurface:
    """A trailing-edge control surface (elevator, aileron, rudder, flap) of a lifting surface.

    Parameters
    ----------
    name : str
        Its name, unique in a lattice (the key of :meth:`VortexLattice.control_derivatives`).
    span : (float, float)
        Where it begins and ends, as fractions of the spanwise arc length of the surface's
        given half (0 at the root section, 1 at the tip).
    chord_fraction : float
        Its chord over the local chord, in (0, 1]: the hinge line is at ``1 - chord_fraction``
        of the chord.
    antisymmetric : bool
        On a symmetric surface, whether the mirror (left) half deflects the other way
        (ailerons); by default both halves deflect together (elevator, flaps).

    A positive deflection raises the surface's force along its normal (``e_x x`` the spanwise
    direction): trailing edge down on a wing or tailplane (on the right half, for an
    antisymmetric control), trailing edge towards +y on a fin whose sections run upwards.
    """

    name: str
    span: tuple[float, float]
    chord_fraction: float
    antisymmetric: bool = False

    def __post_init__(self) -> None:
        _text(self.name, "name")
        if not self.name:
            raise ValueError("name of a control surface must not be empty")
        if isinstance(self.span, str) or not isinstance(self.span, Iterable):
            raise TypeError(
                f"span must be a pair (start, end) of span fractions, got {self.span!r}"
            )
        span = tuple(self.span)
        if len(span) != 2:
            raise ValueError(f"span must be a pair (start, end), got {self.span!r}")
        start, end = (_fraction(v, "span") for v in span)
        if not start < end:
            raise ValueError(f"span must be (start, end) with start < end, got {self.span!r}")
        fraction = _real(self.chord_fraction, "chord_fraction", "-")
        if not 0.0 < fraction <= 1.0:
            raise ValueError(f"chord_fraction must be in (0, 1], got {self.chord_fraction!r}")
        object.__setattr__(self, "span", (start, end))
        object.__setattr__(self, "chord_fraction", fraction)
        object.__setattr__(self, "antisymmetric", _flag(self.antisymmetric, "antisymmetric"))


@dataclass(frozen=True, eq=False, kw_only=True)
class LiftingSurface:
    """A thin lifting surface, described by sections and divided into panels.

    Parameters
    ----------
    leading_edges : array_like, shape (3, n_sections)
        Leading-edge points ``[x aft, y right, z up]`` [m] of the sections, from root to tip:
        the right half (y >= 0) of a symmetric surface, or a fin's sections (e.g. in the x-z
        plane, y = 0). Successive sections must be apart in the y-z plane.
    chords : array_like, shape (n_sections,)
        Section chords [m], >= 0 (a zero tip chord is allowed).
    twists : array_like, shape (n_sections,)
        Section incidences [rad]: each chord line is turned nose up about its leading edge,
        around the local spanwise direction ``s`` (the unit direction of the leading-edge line
        in the y-z plane, averaged at interior sections): chord direction
        ``cos(t) e_x - sin(t) (e_x x s)``. For a fin (``s = e_z``) a positive incidence turns
        the trailing edge towards +y (nose left).
    symmetric : bool
        Mirror the surface about y = 0. Both halves are panelled and solved.
    name : str
        Label, used in the lattice, the span loading and error messages.
    n_chordwise : int
        Chordwise panels, uniformly spaced (default 4).
    n_spanwise : int
        Spanwise panels on each half (default 20).
    spacing : {"cosine", "cosine-tip", "cosine-root", "uniform"}
        Spanwise spacing. ``"cosine"`` clusters panels towards the free ends: at the tip only
        (``s_k = s_tip sin(pi k / (2 n))``, a full-span cosine distribution) when the root lies
        on y = 0 and joins the mirror half of a symmetric surface; at both ends
        (``s_k = s_tip (1 - cos(pi k / n)) / 2``) otherwise; control points at the cosine
        midpoints (``k + 1/2`` in these formulas). ``"cosine-tip"`` clusters at the tip only
        and ``"cosine-root"`` (``s_k = s_tip (1 - cos(pi k / (2 n)))``) at the root only: for an
        end that joins another surface (fins on a tailplane's tips, a fin under a T-tail),
        where the loading does not vanish. :class:`VortexLattice` chooses them itself for
        ``"cosine"`` surfaces whose ends touch another surface (:func:`with_junctions`).
        ``"uniform"``: equal strips, control points in their middle. The piecewise-linear
        surface through the sections is sampled at the panel edges (a kink between two edges is
        cut).
    controls : sequence of ControlSurface
        Its trailing-edge control surfaces (default none): see
        :meth:`VortexLattice.control_derivatives`.
    """

    leading_edges: np.ndarray
    chords: np.ndarray
    twists: np.ndarray
    symmetric: bool
    name: str = ""
    n_chordwise: int = 4
    n_spanwise: int = 20
    spacing: str = "cosine"
    controls: tuple[ControlSurface, ...] = ()

    def __post_init__(self) -> None:
        le = _array(self.leading_edges, "leading_edges", (3, None))
        n = le.shape[1]
        if n < 2:
            raise ValueError(f"leading_edges must hold at least 2 sections, got {n}")
        chords = _array(self.chords, "chords", (n,))
        twists = _array(self.twists, "twists", (n,))
        if np.any(chords < 0):
            raise ValueError(f"chords must be >= 0, got {chords!r}")
        if np.any((chords[:-1] == 0) & (chords[1:] == 0)):
            raise ValueError(f"chords must not be zero at both ends of a segment, got {chords!r}")
        symmetric = _flag(self.symmetric, "symmetric")
        _text(self.name, "name")
        _text(self.spacing, "spacing", SPACINGS)
        steps = np.hypot(np.diff(le[1]), np.diff(le[2]))
        if np.any(steps <= 1e-12 * max(float(steps.sum()), 1e-300)):
            raise ValueError(
                "leading_edges: successive sections must be apart in the y-z plane, got "
                f"spanwise steps {steps!r} m"
            )
        if symmetric:
            if np.any(le[1] < -1e-12 * steps.sum()):
                raise ValueError(
                    "leading_edges of a symmetric surface must be its right half (y >= 0), "
                    f"got y = {le[1]!r}"
                )
            if np.all(np.abs(le[1]) <= 1e-12 * steps.sum()):
                raise ValueError(
                    "a symmetric surface must not lie in the plane of symmetry y = 0 (its mirror "
                    "would coincide with it); give a fin symmetric=False"
                )
        object.__setattr__(self, "leading_edges", le)
        if self.spacing == "cosine-root" and self.joined_at_root:
            raise ValueError(
                "spacing must not be 'cosine-root' for a symmetric surface whose root joins its "
                "mirror half at y = 0 (the root is not an end); use 'cosine' or 'uniform'"
            )
        object.__setattr__(self, "chords", chords)
        object.__setattr__(self, "twists", twists)
        object.__setattr__(self, "symmetric", symmetric)
        object.__setattr__(self, "n_chordwise", _count(self.n_chordwise, "n_chordwise"))
        object.__setattr__(self, "n_spanwise", _count(self.n_spanwise, "n_spanwise"))
        object.__setattr__(self, "controls", _controls(self.controls, symmetric))

    @property
    def label(self) -> str:
        """The name, or a description when it has none (for messages)."""
        return repr(self.name) if self.name else "an unnamed surface"

    @property
    def joined_at_root(self) -> bool:
        """True for a symmetric surface whose root lies on y = 0 (the halves join there)."""
        span = float(np.hypot(*np.diff(self.leading_edges[1:], axis=1)).sum())
        return self.symmetric and abs(self.leading_edges[1, 0]) <= 1e-9 * span

    def _distribution(self, k: np.ndarray) -> np.ndarray:
        """Fraction of the arc length at (possibly fractional) station index k."""
        t = k / self.n_spanwise
        if self.spacing == "uniform":
            return t
        if self.spacing == "cosine-tip" or (self.spacing == "cosine" and self.joined_at_root):
            return np.sin(0.5 * np.pi * t)
        if self.spacing == "cosine-root":
            return 1.0 - np.cos(0.5 * np.pi * t)
        return 0.5 * (1.0 - np.cos(np.pi * t))

    def _arc_length(self) -> float:
        return float(np.hypot(np.diff(self.leading_edges[1]), np.diff(self.leading_edges[2])).sum())

    def stations(self) -> np.ndarray:
        """Spanwise arc length (in the y-z plane) of the panel edges, from 0 to the tip [m]."""
        eta = self._distribution(np.arange(self.n_spanwise + 1, dtype=float))
        eta[0], eta[-1] = 0.0, 1.0
        return self._arc_length() * eta

    def collocation_fractions(self) -> np.ndarray:
        """Where each strip's control point lies across the strip, root side 0, tip side 1:
        0.5 for uniform spacing, the cosine midpoint for the cosine spacings."""
        k = np.arange(self.n_spanwise, dtype=float)
        low, high = self._distribution(k), self._distribution(k + 1.0)
        return (self._distribution(k + 0.5) - low) / (high - low)

    def grid(self) -> np.ndarray:
        """Panel corners of the given half, shape ``(3, n_spanwise + 1, n_chordwise + 1)`` [m].

        ``grid[:, k, m]`` is the point at fraction ``m / n_chordwise`` of the chord at spanwise
        station k: ``LE_k + (m / n_chordwise) c_k (cos(t_k) e_x - sin(t_k) (e_x x s_k))``, with
        the leading edge, chord and incidence interpolated linearly in arc length between the
        sections. At the root of a surface joined to its mirror half, ``s_k = e_y`` (the mean of
        the two halves' directions), so that both halves share their root chord.
        """
        le, chords, twists = self.leading_edges, self.chords, self.twists
        steps = np.hypot(np.diff(le[1]), np.diff(le[2]))
        arc = np.concatenate([[0.0], np.cumsum(steps)])
        eta = self.stations()
        edge = np.stack([np.interp(eta, arc, le[i]) for i in range(3)])
        chord = np.interp(eta, arc, chords)
        twist = np.interp(eta, arc, twists)
        spanwise = _station_directions(le, arc, eta)  # (2, K+1): (s_y, s_z)
        if self.joined_at_root:  # the root is an interior section of the whole surface:
            spanwise[:, 0] = (1.0, 0.0)  # the mean of its two halves' directions, along y
        direction = np.stack(
            [np.cos(twist), np.sin(twist) * spanwise[1], -np.sin(twist) * spanwise[0]]
        )
        fraction = np.arange(self.n_chordwise + 1) / self.n_chordwise
        return edge[:, :, None] + (chord * direction)[:, :, None] * fraction

    def coarsened(self, direction: str) -> LiftingSurface:
        """The same surface with half the panels (at least one) in ``direction``,
        ``"spanwise"`` or ``"chordwise"``, for error estimates."""
        key = {"spanwise": "n_spanwise", "chordwise": "n_chordwise"}[
            _text(direction, "direction", ("spanwise", "chordwise"))
        ]
        return dataclasses.replace(self, **{key: max(1, getattr(self, key) // 2)})


def _station_directions(le: np.ndarray, arc: np.ndarray, eta: np.ndarray) -> np.ndarray:
    """Unit spanwise direction (s_y, s_z) at each station: that of its segment of the
    leading-edge line, or the normalised mean of the two segments at an interior section."""
    delta = np.diff(le[1:], axis=1)
    segment = delta / np.hypot(*delta)
    index = np.clip(np.searchsorted(arc, eta, side="right") - 1, 0, len(arc) - 2)
    directions = segment[:, index]
    at_section = np.isclose(eta[:, None], arc[None, 1:-1], rtol=0.0, atol=1e-12 * arc[-1])
    station, section = np.nonzero(at_section)
    if station.size:
        mean = segment[:, section] + segment[:, section + 1]
        directions[:, station] = mean / np.hypot(*mean)
    return directions


class Lattice(NamedTuple):
    """Panels of a set of lifting surfaces (all halves), components first, in geometry axes.

    Panels are ordered surface by surface, the mirror (left) half first from its tip to the
    root, then the given half from root to tip; within a strip, leading edge to trailing edge.

    The vortex lines: each panel's bound segment ``a -> b``; its side edges ("edges", shared
    by the strips on either side, and by both halves at the root of a joined surface), each
    with a trailing-edge point from which a semi-infinite leg runs along +x; and the pieces of
    edge from each chordwise row's bound vortex to the trailing edge ("legs"). Horseshoe ``i``
    is ``leg[leg_a[i]]`` reversed, then ``a -> b``, then ``leg[leg_b[i]]``, each leg continued
    by its edge's semi-infinite part.
    """

    vertices: np.ndarray  #: (3, 4, n) corners: front-left, back-left, back-right, front-right
    a: np.ndarray  #: (3, n) bound-vortex start (left end; bottom end of a fin)
    b: np.ndarray  #: (3, n) bound-vortex end
    centers: np.ndarray  #: (3, n) bound-vortex midpoints, where forces act
    control_points: np.ndarray  #: (3, n) on each panel's three-quarter-chord line
    normals: np.ndarray  #: (3, n) unit normals, e_x x (b - a) side (up for a wing)
    areas: np.ndarray  #: (n,) panel areas [m^2]
    surface: np.ndarray  #: (n,) index of each panel's surface in ``names``
    strip: np.ndarray  #: (n,) index of each panel's chordwise strip
    row: np.ndarray  #: (n,) chordwise row of each panel, 0 at the leading edge
    mirror: (
        np.ndarray
    )  #: (n,) index of the panel's mirror image in y = 0 (itself in the plane), -1 if none
    leg_a: np.ndarray  #: (n,) index of the left (bottom) leg in ``leg_start``
    leg_b: np.ndarray  #: (n,) index of the right (top) leg
    leg_start: np.ndarray  #: (3, n_legs) where each leg leaves its bound vortex
    leg_edge: np.ndarray  #: (n_legs,) edge of each leg
    edge_trailing: np.ndarray  #: (3, n_edges) trailing-edge point of each edge
    edge_surface: np.ndarray  #: (n_edges,) surface of each edge
    #: (n_edges, n_surfaces) whether the edge lies on a line of that surface (its own, or a
    #: surface it joins)
    edge_lines: np.ndarray
    edge_spacing: np.ndarray  #: (n_edges,) width of the wider strip beside each edge [m]
    bound_spacing: np.ndarray  #: (n,) chord of each panel: the spacing of the bound vortices [m]
    strip_edges: np.ndarray  #: (2, n_strips) left and right edge of each strip
    strip_centers: np.ndarray  #: (3, n_strips) centroid of each strip's corners
    strip_widths: np.ndarray  #: (n_strips,) width of each strip in the y-z plane [m]
    strip_chords: np.ndarray  #: (n_strips,) mean chord of each strip [m]
    strip_surface: np.ndarray  #: (n_strips,) index of each strip's surface
    names: tuple[str, ...]  #: surface names

    @property
    def n_panels(self) -> int:
        return self.areas.shape[0]


def _halves(surface: LiftingSurface) -> list[tuple[np.ndarray, np.ndarray]]:
    """(corner grid, collocation fractions) of each half, left to right: the given half (root
    to tip), preceded for a symmetric surface by its mirror image in y = 0, reversed so that it
    too runs left to right."""
    grid, fractions = surface.grid(), surface.collocation_fractions()
    if not surface.symmetric:
        return [(grid, fractions)]
    mirror = grid[:, ::-1, :] * _MIRROR[:, None, None]
    return [(mirror, 1.0 - fractions[::-1]), (grid, fractions)]


def build_lattice(surfaces: LiftingSurface | Iterable[LiftingSurface]) -> Lattice:
    """Panels, horseshoe vortices and control points of one or more lifting surfaces.

    For a panel with corners front-left ``FL``, back-left ``BL``, back-right ``BR``,
    front-right ``FR``: bound vortex from ``a = FL + (BL - FL) / 4`` to
    ``b = FR + (BR - FR) / 4``; control point on the three-quarter-chord line at the strip's
    collocation fraction ``f`` (see :meth:`LiftingSurface.collocation_fractions`),
    ``(1 - f) (FL + 3 BL) / 4 + f (FR + 3 BR) / 4``; normal and area from the diagonals,
    ``(BR - FL) x (FR - BL)`` (its norm is twice the area) [1]_. Trailing legs follow the side
    edges to the trailing edge.
    """
    surfaces = _surfaces(surfaces)
    keys = ("fl", "bl", "br", "fr", "frac", "surf", "strip", "row", "mirror", "leg_a", "leg_b",
            "strip_a", "strip_b")  # fmt: skip
    pieces: dict[str, list] = {key: [] for key in keys}
    strips: dict[str, list] = {key: [] for key in ("center", "width", "chord", "surf")}
    leg_start, leg_edge, edge_trailing, edge_leading = [], [], [], []
    n_strips = n_panels = n_edges = n_legs = 0
    for index, surface in enumerate(surfaces):
        halves = _halves(surface)
        span = max(surface._arc_length(), 1e-300)
        in_plane = not surface.symmetric and bool(np.all(np.abs(halves[0][0][1]) <= 1e-12 * span))
        first_panel = n_panels
        previous_legs = None  # legs of the previous half's last edge (joined root)
        for half, (grid, fractions) in enumerate(halves):
            n_span, n_chord = grid.shape[1] - 1, grid.shape[2] - 1
            # edges of this half; where the halves join, the root edge is the mirror half's
            joined = half == 1 and surface.joined_at_root
            new = slice(1, None) if joined else slice(None)
            n_new = n_span if joined else n_span + 1
            edges = np.empty(n_span + 1, dtype=int)
            legs = np.empty((n_span + 1, n_chord), dtype=int)
            edges[new] = np.arange(n_edges, n_edges + n_new)
            legs[new] = np.arange(n_legs, n_legs + n_new * n_chord).reshape(n_new, n_chord)
            if joined:
                edges[0], legs[0] = n_edges - 1, previous_legs
            quarter = grid[:, :, :-1] + 0.25 * np.diff(grid, axis=2)  # (3, K+1, M)
            edge_trailing.append(grid[:, new, -1])
            edge_leading.append(grid[:, new, 0])
            leg_start.append(quarter[:, new].reshape(3, -1))
            leg_edge.append(np.repeat(edges[new], n_chord))
            n_edges, n_legs = n_edges + n_new, n_legs + n_new * n_chord
            previous_legs = legs[-1]

            corners = (grid[:, :-1, :-1], grid[:, :-1, 1:], grid[:, 1:, 1:], grid[:, 1:, :-1])
            for key, corner in zip(("fl", "bl", "br", "fr"), corners, strict=True):
                pieces[key].append(corner.reshape(3, -1))
            count = n_span * n_chord
            pieces["frac"].append(np.repeat(fractions, n_chord))
            pieces["surf"].append(np.full(count, index))
            pieces["strip"].append(np.repeat(np.arange(n_span) + n_strips, n_chord))
            pieces["row"].append(np.tile(np.arange(n_chord), n_span))
            pieces["leg_a"].append(legs[:-1].reshape(-1))
            pieces["leg_b"].append(legs[1:].reshape(-1))
            pieces["strip_a"].append(edges[:-1])
            pieces["strip_b"].append(edges[1:])
            local = np.arange(count)
            if surface.symmetric:  # strip k of one half mirrors strip n_span - 1 - k of the other
                partner = (n_span - 1 - local // n_chord) * n_chord + local % n_chord
                other = first_panel + (count if half == 0 else 0)
                pieces["mirror"].append(other + partner)
            else:
                pieces["mirror"].append(n_panels + local if in_plane else np.full(count, -1))
            n_panels += count
            ends = grid[:, :, [0, -1]]  # leading and trailing edge of every station
            strips["center"].append(0.25 * (ends[:, :-1].sum(axis=2) + ends[:, 1:].sum(axis=2)))
            strips["width"].append(np.hypot(*np.diff(grid[1:, :, 0], axis=1)))
            chord = np.linalg.norm(grid[:, :, -1] - grid[:, :, 0], axis=0)
            strips["chord"].append(0.5 * (chord[:-1] + chord[1:]))
            strips["surf"].append(np.full(n_span, index))
            n_strips += n_span

    cat = {key: np.concatenate(value, axis=-1) for key, value in pieces.items()}
    fl, bl, br, fr = cat["fl"], cat["bl"], cat["br"], cat["fr"]
    a = fl + 0.25 * (bl - fl)
    b = fr + 0.25 * (br - fr)
    f = cat["frac"]
    control = (1.0 - f) * (fl + 3.0 * bl) / 4.0 + f * (fr + 3.0 * br) / 4.0
    doubled = np.cross(br - fl, fr - bl, axis=0)
    norm = np.linalg.norm(doubled, axis=0)
    leg_start = np.concatenate(leg_start, axis=1)
    leg_edge = np.concatenate(leg_edge)
    edge_trailing = np.concatenate(edge_trailing, axis=1)
    strip_widths = np.concatenate(strips["width"])
    strip_edges = np.stack([cat["strip_a"], cat["strip_b"]])
    edge_surface = np.empty(edge_trailing.shape[1], dtype=int)
    edge_spacing = np.zeros(edge_trailing.shape[1])
    strip_surface = np.concatenate(strips["surf"])
    for side in strip_edges:
        edge_surface[side] = strip_surface
        np.maximum.at(edge_spacing, side, strip_widths)
    edge_leading = np.concatenate(edge_leading, axis=1)
    return Lattice(
        vertices=np.stack([fl, bl, br, fr], axis=1),
        a=a,
        b=b,
        centers=0.5 * (a + b),
        control_points=control,
        normals=doubled / norm,
        areas=0.5 * norm,
        surface=cat["surf"],
        strip=cat["strip"],
        row=cat["row"],
        mirror=cat["mirror"],
        leg_a=cat["leg_a"],
        leg_b=cat["leg_b"],
        leg_start=leg_start,
        leg_edge=leg_edge,
        edge_trailing=edge_trailing,
        edge_surface=edge_surface,
        edge_lines=_edge_lines(edge_leading, edge_trailing, edge_surface, len(surfaces)),
        edge_spacing=edge_spacing,
        bound_spacing=np.linalg.norm(0.5 * (bl + br - fl - fr), axis=0),
        strip_edges=strip_edges,
        strip_centers=np.concatenate(strips["center"], axis=1),
        strip_widths=strip_widths,
        strip_chords=np.concatenate(strips["chord"]),
        strip_surface=strip_surface,
        names=tuple(s.name for s in surfaces),
    )


def _edge_lines(leading, trailing, surface, n_surfaces: int) -> np.ndarray:
    """``(n_edges, n_surfaces)``: True where an edge lies on a line of a surface, its own
    surface's or another's that it joins (the edges' leading- and trailing-edge points are
    each on the other's line, within 1e-9 of the coordinates' size)."""
    out = np.zeros((trailing.shape[1], n_surfaces), dtype=bool)
    out[np.arange(trailing.shape[1]), surface] = True
    if n_surfaces > 1:
        direction = trailing - leading
        length = np.linalg.norm(direction, axis=0)
        unit = direction / np.where(length > 0, length, 1.0)
        tol = 1e-9 * _scale(leading, trailing)

        def distance(points):  # (n, n): point of edge i to the line of edge j
            offset = points[:, :, None] - leading[:, None, :]
            return np.linalg.norm(np.cross(offset, unit[:, None, :], axis=0), axis=0)

        on = (distance(leading) <= tol) & (distance(trailing) <= tol)
        on &= on.T & (surface[:, None] != surface[None, :])
        for other in range(n_surfaces):
            out[:, other] |= on[:, surface == other].any(axis=1)
    return out


class Reference(NamedTuple):
    """Reference quantities of the coefficients.

    ``point`` [m, geometry axes] is both the moment reference and the centre of the body rates
    (usually the centre of gravity).
    """

    area: float  #: S_ref [m^2]
    span: float  #: b_ref [m], for Cl, Cn, p and r
    chord: float  #: c_ref [m], for Cm and q
    point: tuple[float, float, float] = (0.0, 0.0, 0.0)


# --- checks of the configuration ---------------------------------------------------------------


def _pieces(surfaces: tuple[LiftingSurface, ...]) -> Iterator[tuple[int, slice, np.ndarray]]:
    """(surface index, panel slice, corner grid) of every half of every surface, in lattice
    order."""
    start = 0
    for index, surface in enumerate(surfaces):
        for grid, _ in _halves(surface):
            count = (grid.shape[1] - 1) * (grid.shape[2] - 1)
            yield index, slice(start, start + count), grid
            start += count


def _triangles(grid: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Two triangles per panel of a corner grid: (FL, BL, BR) and (FL, BR, FR), each (3, 2n)."""
    fl, bl = grid[:, :-1, :-1].reshape(3, -1), grid[:, :-1, 1:].reshape(3, -1)
    br, fr = grid[:, 1:, 1:].reshape(3, -1), grid[:, 1:, :-1].reshape(3, -1)
    return (np.concatenate([fl, fl], axis=1), np.concatenate([bl, br], axis=1),
            np.concatenate([br, fr], axis=1))  # fmt: skip


def _grid_lines(grid: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Start and end points (3, n) of every panel edge of a corner grid."""
    starts = [grid[:, :-1, :].reshape(3, -1), grid[:, :, :-1].reshape(3, -1)]
    ends = [grid[:, 1:, :].reshape(3, -1), grid[:, :, 1:].reshape(3, -1)]
    return np.concatenate(starts, axis=1), np.concatenate(ends, axis=1)


def _first_crossing(p0, p1, v0, v1, v2, eps: float = 1e-9) -> np.ndarray | None:
    """A point where a segment p0-p1 crosses the interior of a triangle v0-v1-v2 strictly (not
    at an end of the segment nor on the triangle's sides), or None (Moller-Trumbore)."""
    step = max(1, 2**20 // max(v0.shape[1], 1))
    e1, e2 = v1 - v0, v2 - v0
    for first in range(0, p0.shape[1], step):
        a, d = p0[:, first : first + step, None], (p1 - p0)[:, first : first + step, None]
        h = np.cross(d, e2[:, None, :], axis=0)
        det = np.sum(e1[:, None, :] * h, axis=0)
        scale = np.linalg.norm(d, axis=0) * np.linalg.norm(e1, axis=0) * np.linalg.norm(e2, axis=0)
        with np.errstate(divide="ignore", invalid="ignore"):
            inverse = np.where(np.abs(det) > 1e-9 * scale, 1.0 / det, np.nan)
            s = a - v0[:, None, :]
            u = inverse * np.sum(s * h, axis=0)
            q = np.cross(s, e1[:, None, :], axis=0)
            v = inverse * np.sum(d * q, axis=0)
            t = inverse * np.sum(e2[:, None, :] * q, axis=0)
            hit = (u > eps) & (v > eps) & (u + v < 1 - eps) & (t > eps) & (t < 1 - eps)
        if hit.any():
            i, j = np.argwhere(hit)[0]
            return a[:, i, 0] + t[i, j] * d[:, i, 0]
    return None


def _nearest_on_sheet(points, limits, v0, v1, v2) -> np.ndarray | None:
    """A point of ``points`` (3, P) closer than ``limits`` (P,) to a triangle of the sheet
    (inside it in projection), or None."""
    e1, e2 = v1 - v0, v2 - v0
    normal = np.cross(e1, e2, axis=0)
    area2 = np.linalg.norm(normal, axis=0)
    keep = area2 > 0
    e1, e2, v0, normal = e1[:, keep], e2[:, keep], v0[:, keep], normal[:, keep] / area2[keep]
    step = max(1, 2**20 // max(v0.shape[1], 1))
    d11, d12, d22 = (np.sum(x * y, axis=0) for x, y in ((e1, e1), (e1, e2), (e2, e2)))
    denominator = d11 * d22 - d12 * d12
    for first in range(0, points.shape[1], step):
        s = points[:, first : first + step, None] - v0[:, None, :]
        distance = np.abs(np.sum(s * normal[:, None, :], axis=0))
        s1, s2 = np.sum(s * e1[:, None, :], axis=0), np.sum(s * e2[:, None, :], axis=0)
        u = (d22 * s1 - d12 * s2) / denominator
        v = (d11 * s2 - d12 * s1) / denominator
        eps = 1e-9
        close = (distance <= limits[first : first + step, None]) & (u >= -eps) & (v >= -eps)
        close &= u + v <= 1 + eps
        if close.any():
            return points[:, first + np.argwhere(close)[0][0]]
    return None


def _check_geometry(surfaces: tuple[LiftingSurface, ...], lattice: Lattice) -> None:
    """ValueError for surfaces that coincide, overlap or pass through each other.

    Two surfaces *overlap* when a control point of one lies on the other's sheet (closer than
    1e-3 of its own panel's width or chord): the lattice is then singular, or nearly so.
    They *intersect* when an edge of one crosses the inside of a panel of the other: the
    junction then runs through both lattices, where no horseshoe can represent it. Surfaces
    that touch along an edge of one of them (a T-tail, a fin on a tailplane's tip or on a
    wing's root chord) are valid.
    """
    # the scale of each control point's own panel: its strip's width and its chord
    own = np.minimum(lattice.strip_widths[lattice.strip], lattice.bound_spacing)
    pieces = list(_pieces(surfaces))
    boxes = [(grid.reshape(3, -1).min(axis=1), grid.reshape(3, -1).max(axis=1))
             for _, _, grid in pieces]  # fmt: skip
    size = max(float(np.max(high - low)) for low, high in boxes)
    margin = 1e-9 * size
    for i, (index_a, panels_a, grid_a) in enumerate(pieces):
        for j, (index_b, _, grid_b) in enumerate(pieces):
            if index_a == index_b:
                continue
            (low_a, high_a), (low_b, high_b) = boxes[i], boxes[j]
            if np.any(low_a > high_b + margin) or np.any(low_b > high_a + margin):
                continue
            names = f"surfaces {surfaces[index_a].label} and {surfaces[index_b].label}"
            point = _nearest_on_sheet(
                lattice.control_points[:, panels_a], 1e-3 * own[panels_a], *_triangles(grid_b)
            )
            if point is not None:
                raise ValueError(
                    f"{names} coincide or overlap (a control point of the first lies on the "
                    f"second at ({point[0]:.4g}, {point[1]:.4g}, {point[2]:.4g}) m): the "
                    "lattice would be singular; remove the duplicate or move one surface"
                )
            point = _first_crossing(*_grid_lines(grid_a), *_triangles(grid_b))
            if point is not None:
                raise ValueError(
                    f"{names} pass through each other (at ({point[0]:.4g}, {point[1]:.4g}, "
                    f"{point[2]:.4g}) m): a horseshoe lattice cannot represent a junction inside "
                    "a surface; split one of them along the junction into two surfaces that "
                    "touch the other along their edges"
                )


def _junctions(surfaces: tuple[LiftingSurface, ...]) -> list[tuple[bool, bool]]:
    """For each surface, whether its root and its tip chord touch another surface (its leading
    edge, middle or trailing edge lies on that surface's sheet); a ValidityWarning when an end
    touches without lying on the other surface all along its chord. The root of a surface
    joined to its mirror half is not an end."""
    pieces = list(_pieces(surfaces))
    out = []
    for index, surface in enumerate(surfaces):
        grid = surface.grid()
        touching = []
        for end, label in ((0, "root"), (-1, "tip")):
            if end == 0 and surface.joined_at_root:  # not an end: the two halves meet there
                touching.append(False)
                continue
            chord = grid[:, end, :][:, [0, -1]]
            points = np.concatenate([chord[:, :1], chord.mean(axis=1, keepdims=True),
                                     chord[:, 1:]], axis=1)  # fmt: skip
            length = float(np.linalg.norm(chord[:, 1] - chord[:, 0]))
            limit = np.full(1, 1e-6 * max(length, 1e-6 * _scale(chord)))
            on = np.zeros(3, dtype=bool)
            for other, _, piece in pieces:
                if other != index:
                    for k in range(3):
                        on[k] |= _nearest_on_sheet(points[:, k : k + 1], limit,
                                                   *_triangles(piece)) is not None  # fmt: skip
            touching.append(bool(on.any()))
            if on.any() and not on.all():
                warnings.warn(
                    f"the {label} chord of surface {surface.label} touches another surface "
                    "only in part: joined surfaces should share their junction chord (same line, "
                    "same leading and trailing edge; a tailplane on a fin at zero incidence), or "
                    "the lattice converges only with panels much smaller than the gap between "
                    "the two chords",
                    ValidityWarning,
                    stacklevel=4,
                )
        out.append((touching[0], touching[1]))
    return out


@accepts(surfaces=SURFACES)
def with_junctions(
    surfaces: LiftingSurface | Iterable[LiftingSurface],
) -> tuple[LiftingSurface, ...]:
    """The surfaces as :class:`VortexLattice` panels them: a ``"cosine"`` surface whose root
    or tip touches another surface is not clustered at that end.

    A junction is not a free end: the loading does not fall to zero there, and clustering the
    panels at both sides of it, with control points placed for a free tip, slows convergence
    (by a factor of about three in the number of panels, for fins on a tailplane's tips). The
    root of a surface joined to its mirror half is never clustered. Other spacings are kept.

    Parameters
    ----------
    surfaces : LiftingSurface or sequence of LiftingSurface
        The configuration, in geometry axes [m].

    Returns
    -------
    tuple of LiftingSurface
        The same surfaces, with the spacing of the ends that touch another surface changed.
    """
    surfaces = _surfaces(surfaces)
    out = []
    for surface, (root, tip) in zip(surfaces, _junctions(surfaces), strict=True):
        if surface.spacing == "cosine" and (tip or (root and not surface.joined_at_root)):
            root_free = not root and not surface.joined_at_root
            spacing = {(True, False): "cosine-root", (False, True): "cosine-tip",
                       (False, False): "uniform"}[root_free, not tip]  # fmt: skip
            surface = dataclasses.replace(surface, spacing=spacing)
        out.append(surface)
    return tuple(out)


def _warn_validity(surfaces: tuple[LiftingSurface, ...], lattice: Lattice) -> None:
    """ValidityWarning for surfaces outside the attached-flow range of the method."""
    for index, surface in enumerate(surfaces):
        le = surface.leading_edges
        steps = np.hypot(np.diff(le[1]), np.diff(le[2]))
        sweep = np.sum(np.abs(np.arctan2(np.diff(le[0]), steps)) * steps) / np.sum(steps)
        mine = lattice.strip_surface == index
        span = float(lattice.strip_widths[mine].sum())
        area = float(lattice.areas[lattice.surface == index].sum())
        aspect = span**2 / area
        reasons = []
        if sweep > MAX_SWEEP:
            reasons.append(
                f"its leading edge is swept {math.degrees(sweep):.3g} deg on average (more "
                f"than {math.degrees(MAX_SWEEP):g})"
            )
        if aspect < MIN_ASPECT_RATIO:
            reasons.append(f"its aspect ratio is {aspect:.3g} (below {MIN_ASPECT_RATIO:g})")
        if reasons:
            warnings.warn(
                f"surface {surface.label}: {' and '.join(reasons)}; the flow separates along "
                "such a leading edge and its vortex adds lift (Polhamus) that the attached-flow "
                "lattice does not model",
                ValidityWarning,
                stacklevel=3,
            )


# --- Biot-Savart influence of vortex segments, with a Rankine core --------------------------

_SMALL = 1e-300
#: Distance from a vortex line, relative to the coordinates, under which a point is on it.
_ROUND_OFF = 1e-12


def _scale(*arrays: np.ndarray) -> float:
    """The size of the coordinates, for round-off tolerances [m]."""
    return max(1.0, *(float(np.max(np.abs(a), initial=0.0)) for a in arrays))


def _row_blocks(n_rows: int, n_columns: int) -> Iterator[slice]:
    step = max(1, _BLOCK_ELEMENTS // max(n_columns, 1))
    for start in range(0, n_rows, step):
        yield slice(start, min(start + step, n_rows))


def _segment_terms(points, start, end, core, scale: float):
    """``(f, cx, cy, cz)``, each ``(P, N)``: the velocity ``f c`` at ``points (3, P)`` of unit
    segments ``start -> end (3, N)`` with Rankine cores of radius ``core (N,)`` [m].

    With ``r1 = P - start``, ``r2 = P - end``, ``c = r1 x r2`` (``|c| = L h``, L the length
    and h the distance from the line) [2]_::

        outside the core (h > r_c): f = (|r1| + |r2|) / (|r1| |r2| (|r1| |r2| + r1 . r2)) / (4 pi)
        inside:  f = (|r1| + |r2|) (|r1| |r2| - r1 . r2) / (|r1| |r2| L^2 r_c^2) / (4 pi)

    (the same expression with ``|c|^2 = L^2 h^2`` replaced by ``L^2 r_c^2``); the core is the
    cylinder along the segment itself (beyond an end, farther than ``r_c`` from it, the point
    keeps the Biot-Savart velocity); zero on the line of a segment without a core (to
    round-off: a bound vortex at its own midpoint).
    """
    px, py, pz = points[0][:, None], points[1][:, None], points[2][:, None]
    x1, y1, z1 = px - start[0], py - start[1], pz - start[2]
    x2, y2, z2 = px - end[0], py - end[1], pz - end[2]
    r1 = x1 * x1
    r1 += y1 * y1
    r1 += z1 * z1
    np.sqrt(r1, out=r1)
    r2 = x2 * x2
    r2 += y2 * y2
    r2 += z2 * z2
    np.sqrt(r2, out=r2)
    cx = y1 * z2
    cx -= z1 * y2
    cy = z1 * x2
    cy -= x1 * z2
    cz = x1 * y2
    cz -= y1 * x2
    dot = x1 * x2
    dot += y1 * y2
    dot += z1 * z2
    product = r1 * r2
    denominator = product + dot
    denominator *= product
    factor = r1 + r2
    with np.errstate(divide="ignore", invalid="ignore"):
        factor /= denominator
    length2 = np.sum((end - start) ** 2, axis=0)
    core2 = length2 * core**2  # L^2 r_c^2, (N,)
    floor2 = np.maximum(core2, length2 * (_ROUND_OFF * scale) ** 2)
    cross2 = cx * cx
    cross2 += cy * cy
    cross2 += cz * cz
    inside = cross2 <= floor2
    if inside.any():
        i, j = np.nonzero(inside)
        value = (r1[i, j] + r2[i, j]) * (product[i, j] - dot[i, j])
        with np.errstate(divide="ignore", invalid="ignore"):
            value = value / (np.maximum(product[i, j], _SMALL) * core2[j])
        # the core surrounds the segment, not its whole line: beyond an end and farther
        # than the core from it, the point keeps the Biot-Savart velocity (finite there)
        d = end - start
        along = x1[i, j] * d[0, j] + y1[i, j] * d[1, j] + z1[i, j] * d[2, j]
        beyond = (along < 0) | (along > length2[j])
        beyond &= np.minimum(r1[i, j], r2[i, j]) ** 2 * length2[j] >= core2[j]
        factor[i, j] = np.where(beyond, factor[i, j], np.where(core2[j] > 0, value, 0.0))
    factor *= 1.0 / (4.0 * np.pi)
    return factor, cx, cy, cz


def _segments(points, start, end, core, scale: float | None = None):
    """Velocity ``(u, v, w)``, each ``(P, N)``, at ``points`` of unit segments (see
    :func:`_segment_terms`)."""
    scale = _scale(points, start, end) if scale is None else scale
    factor, cx, cy, cz = _segment_terms(points, start, end, core, scale)
    return factor * cx, factor * cy, factor * cz


def _semi_infinite_terms(points, start, core, scale: float):
    """``(f, y, z)``: the velocity ``(0, -f z, f y)`` at ``points (3, P)`` of unit
    semi-infinite lines from ``start (3, N)`` to x = +infinity with Rankine cores ``core (N,)``:
    ``f = (|r| + r_x) / (|r| max(h^2, r_c^2)) / (4 pi)``, ``r = P - start = (x, y, z)``,
    ``h^2 = y^2 + z^2``."""
    x = points[0][:, None] - start[0]
    y = points[1][:, None] - start[1]
    z = points[2][:, None] - start[2]
    h2 = y * y
    h2 += z * z
    r = x * x
    r += h2
    np.sqrt(r, out=r)
    factor = r + x
    with np.errstate(divide="ignore", invalid="ignore"):
        factor /= r * h2
    core2 = core**2
    inside = h2 <= np.maximum(core2, (_ROUND_OFF * scale) ** 2)
    if inside.any():
        i, j = np.nonzero(inside)
        with np.errstate(divide="ignore", invalid="ignore"):
            value = (r[i, j] + x[i, j]) / (np.maximum(r[i, j], _SMALL) * core2[j])
        ahead = (x[i, j] < 0) & (r[i, j] ** 2 >= core2[j]) & (h2[i, j] > 0)
        factor[i, j] = np.where(ahead, factor[i, j], np.where(core2[j] > 0, value, 0.0))
    factor *= 1.0 / (4.0 * np.pi)
    return factor, y, z


def _semi_infinite(points, start, core, scale: float | None = None):
    """Velocity ``(v, w)`` (u is zero), each ``(P, N)``, of unit semi-infinite lines from
    ``start`` along +x (see :func:`_semi_infinite_terms`)."""
    scale = _scale(points, start) if scale is None else scale
    factor, y, z = _semi_infinite_terms(points, start, core, scale)
    return -factor * z, factor * y


def _lattice_velocity(points, lattice: Lattice, core: float, surface: np.ndarray, normals=None):
    """Yield ``(rows, u, v, w)``: velocity at blocks of ``points (3, P)``, which belong to the
    surfaces ``surface (P,)``, per unit circulation of each horseshoe, each ``(rows, n)``; with
    ``normals (3, P)``, ``(rows, un)``: its component along them.

    Horseshoe i = bound segment + right leg - left leg, a leg being its piece of edge to the
    trailing edge plus the edge's semi-infinite part (a single semi-infinite line where the
    edge runs along x); each piece is evaluated once and shared by the horseshoes that use it.
    Segments have no core at points of their own surface (nor edges at points of a surface
    they join, whose own edge lies on the same line), and a Rankine core of ``core`` times
    their lattice spacing (the width of the wider strip beside an edge, the chord of a bound
    vortex's panel) at points of other surfaces."""
    lat = lattice
    scale = _scale(points, lat.a, lat.b, lat.edge_trailing)
    chord = lat.edge_trailing[:, lat.leg_edge] - lat.leg_start
    straight = np.flatnonzero(np.hypot(chord[1], chord[2]) <= _ROUND_OFF * scale)
    bent = np.setdiff1d(np.arange(lat.leg_edge.size), straight)
    leg_end, bent_edge = lat.edge_trailing[:, lat.leg_edge[bent]], lat.leg_edge[bent]
    columns = lat.n_panels + lat.leg_edge.size
    components = range(1 if normals is not None else 3)
    for which in np.unique(surface):
        mine = np.flatnonzero(surface == which)
        bound_core = np.where(lat.surface == which, 0.0, core * lat.bound_spacing)
        edge_core = np.where(lat.edge_lines[:, which], 0.0, core * lat.edge_spacing)
        leg_core = edge_core[lat.leg_edge]
        for block in _row_blocks(mine.size, columns):
            rows = mine[block] if mine.size != points.shape[1] else block
            field = points[:, rows]
            f, cx, cy, cz = _segment_terms(field, lat.a, lat.b, bound_core, scale)
            legs = np.empty((len(components), field.shape[1], lat.leg_edge.size))
            g, y, z = _semi_infinite_terms(field, lat.leg_start[:, straight],
                                           leg_core[straight], scale)  # fmt: skip
            h, hy, hz = _semi_infinite_terms(field, lat.edge_trailing, edge_core, scale)
            k, kx, ky, kz = _segment_terms(field, lat.leg_start[:, bent], leg_end,
                                           leg_core[bent], scale)  # fmt: skip
            if normals is not None:
                nx, ny, nz = (n[rows, None] for n in normals)
                bound = [f * (cx * nx + cy * ny + cz * nz)]
                legs[0][:, straight] = g * (z * ny - y * nz) * -1.0
                wake = (h * (hy * nz - hz * ny))[:, bent_edge]
                legs[0][:, bent] = k * (kx * nx + ky * ny + kz * nz) + wake
            else:
                bound = [f * cx, f * cy, f * cz]
                legs[0][:, straight], legs[0][:, bent] = 0.0, k * kx
                legs[1][:, straight] = -g * z
                legs[1][:, bent] = k * ky - (h * hz)[:, bent_edge]
                legs[2][:, straight] = g * y
                legs[2][:, bent] = k * kz + (h * hy)[:, bent_edge]
            for axis in components:
                bound[axis] += legs[axis][:, lat.leg_b]
                bound[axis] -= legs[axis][:, lat.leg_a]
            yield (rows, *bound)


@accepts(points=ANY, start=ANY, end=ANY, core=ANY)
def segment_velocity(points, start, end, core=0.0) -> np.ndarray:
    """Velocity induced at ``points`` by straight unit-circulation vortex segments.

    ``V = (r1 x r2) / (4 pi |r1 x r2|^2) r0 . (r1 / |r1| - r2 / |r2|)`` with ``r0 = end -
    start``, ``r1 = P - start``, ``r2 = P - end`` [1]_ (ch. 10); within ``core`` of the
    segment's line, the Rankine core's ``|r1 x r2|^2 -> |r0|^2 core^2`` (see the module
    docstring).

    Parameters
    ----------
    points : array_like, shape (3, P)
    start, end : array_like, shape (3, N)
    core : float or array_like, shape (N,)
        Core radius [m]; 0 (default) for point vortices, zero on the segment's line.

    Returns
    -------
    ndarray, shape (3, P, N)
    """
    points = _array(points, "points", (3, None))
    start = _array(start, "start", (3, None))
    end = _array(end, "end", (3, start.shape[1]))
    core = np.broadcast_to(_array(core, "core", (None,) * np.ndim(core)), start.shape[1:])
    return np.stack(_segments(points, start, end, core))


@accepts(points=ANY, a=ANY, b=ANY, trailing_a=ANY, trailing_b=ANY, core=ANY)
def horseshoe_velocity(points, a, b, trailing_a=None, trailing_b=None, core=0.0) -> np.ndarray:
    """Velocity induced at ``points`` by unit-circulation horseshoe vortices.

    Each horseshoe is a bound segment from ``a`` to ``b`` and two legs: from +infinity along
    +x to ``trailing_a``, then to ``a``; from ``b`` to ``trailing_b``, then to +infinity
    (without ``trailing_a``/``trailing_b`` the legs leave ``a`` and ``b`` straight along +x, the
    textbook horseshoe) [1]_ [2]_. A positive circulation about ``b - a`` gives lift (up) for a
    wing panel with ``a`` left of ``b`` in a free stream along +x.

    Parameters
    ----------
    points : array_like, shape (3, P)
        Field points [m].
    a, b : array_like, shape (3, N)
        Ends of the bound segments [m].
    trailing_a, trailing_b : array_like, shape (3, N), optional
        Where the legs leave the surface [m].
    core : float
        Rankine core radius of every segment [m]; 0 (default): point vortices.

    Returns
    -------
    ndarray, shape (3, P, N)
        Velocity at point i per unit circulation of horseshoe j [1/m].
    """
    points = _array(points, "points", (3, None))
    a = _array(a, "a", (3, None))
    b = _array(b, "b", (3, a.shape[1]))
    ta = a if trailing_a is None else _array(trailing_a, "trailing_a", (3, a.shape[1]))
    tb = b if trailing_b is None else _array(trailing_b, "trailing_b", (3, a.shape[1]))
    core = np.full(a.shape[1], _real(core, "core", "m"))
    bound = np.stack(_segments(points, a, b, core))
    legs = np.stack(_segments(points, b, tb, core)) - np.stack(_segments(points, a, ta, core))
    vb, wb = _semi_infinite(points, tb, core)
    va, wa = _semi_infinite(points, ta, core)
    wake = np.stack([np.zeros_like(vb), vb - va, wb - wa])
    return bound + legs + wake


def _stream_function(r2: np.ndarray, core2: np.ndarray) -> np.ndarray:
    """Stream function times ``-2 pi`` of a unit 2-D vortex with a Rankine core:
    ``ln r`` outside the core, ``ln r_c + (r^2 / r_c^2 - 1) / 2`` inside."""
    with np.errstate(divide="ignore", invalid="ignore"):
        outside = 0.5 * np.log(r2)
        inside = 0.5 * np.log(core2) + 0.5 * (r2 / core2 - 1.0)
    return np.where(r2 >= core2, outside, inside)


def _trefftz_kernel(lattice: Lattice, core: float) -> np.ndarray:
    """``K (n_strips, n_strips)``: the Trefftz-plane wash normal to strip i's trailing-edge
    segment, integrated across it, per unit circulation of strip j's wake.

    Far downstream strip j's wake is a pair of 2-D vortices at its edges' trailing-edge points
    (y, z), of circulation -1 and +1 about +x; a unit 2-D vortex at ``P`` induces
    ``(-(z - P_z), y - P_y) / (2 pi |r|^2)`` [1]_. Across a segment of its own surface (or of
    a surface it joins) its wash is the value at the segment's middle times the width (the
    segment ends on the vortices of its own edges); across the segments of other surfaces it
    is integrated exactly, as the difference of the stream function at the segment's ends,
    ``(ln |P_1 - P| - ln |P_0 - P|) / (2 pi)``, with the lattice's Rankine cores: a wake that
    crosses another does not then depend on where the segments' middles fall.
    """
    lat = lattice
    edges = lat.edge_trailing[1:]  # (2, n_edges): y, z
    left, right = edges[:, lat.strip_edges[0]], edges[:, lat.strip_edges[1]]
    mid = 0.5 * (left + right)
    dy, dz = right - left
    ry, rz = mid[0][:, None] - edges[0], mid[1][:, None] - edges[1]
    r2 = ry * ry + rz * rz
    own = lat.edge_lines[:, lat.strip_surface].T  # (n_strips, n_edges)
    on_line = r2 <= (_ROUND_OFF * _scale(edges)) ** 2
    with np.errstate(divide="ignore"):
        inverse = np.where(on_line, 0.0, 1.0 / r2)
    wash = (rz * dz[:, None] + ry * dy[:, None]) * inverse
    core2 = (core * lat.edge_spacing) ** 2 + _SMALL
    flux = np.zeros_like(wash)
    for sign, end in ((1.0, right), (-1.0, left)):
        dy_end, dz_end = end[0][:, None] - edges[0], end[1][:, None] - edges[1]
        flux += sign * _stream_function(dy_end**2 + dz_end**2, core2)
    wash = np.where(own, wash, flux) / (2.0 * np.pi)
    return wash[:, lat.strip_edges[1]] - wash[:, lat.strip_edges[0]]


# --- assembly and solution -------------------------------------------------------------------


def _onset(points: np.ndarray, point: np.ndarray) -> np.ndarray:
    """Onset velocity at ``points (3, n)`` of the six unit states, shape ``(3, n, 6)``.

    States 0-2: unit free stream along geometry x, y, z; states 3-5: unit rotation about
    geometry x, y, z through ``point``, whose onset velocity is ``-omega x r = r x omega``.
    """
    r = points - point[:, None]
    out = np.zeros((3, points.shape[1], 6))
    out[[0, 1, 2], :, [0, 1, 2]] = 1.0
    for axis in range(3):
        unit = np.zeros(3)
        unit[axis] = 1.0
        out[:, :, 3 + axis] = np.cross(r, unit[:, None], axis=0)
    return out


#: Mirror parity of the six unit states: symmetric (+1: u, w, q) or antisymmetric (-1).
_PARITY = np.array([1.0, -1.0, 1.0, -1.0, 1.0, -1.0])
_SYMMETRIC_STATES, _ANTISYMMETRIC_STATES = [0, 2, 4], [1, 3, 5]


def _stability_from_geometry(alpha: float) -> tuple[np.ndarray, np.ndarray]:
    """``C_sb(alpha) @ diag(-1, 1, -1)`` (geometry to stability axes) and its alpha-derivative."""
    c, s = math.cos(alpha), math.sin(alpha)
    matrix = np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]]) @ _G_FROM_B
    derivative = np.array([[-s, 0.0, c], [0.0, 0.0, 0.0], [-c, 0.0, -s]]) @ _G_FROM_B
    return matrix, derivative


#: Order of the coefficient vectors; derivatives reported for each variable but alpha.
_COEFFICIENTS = ("CL", "CD", "CY", "Cl", "Cm", "Cn")
_RATE_DERIVATIVES = {
    "beta": ("CY", "Cl", "Cn"),
    "q": ("CL", "Cm"),
    "p": ("CY", "Cl", "Cn"),
    "r": ("CY", "Cl", "Cn"),
}


def _quadratic(tensor: np.ndarray, s: np.ndarray, t: np.ndarray | None = None) -> np.ndarray:
    """``sum_kl tensor[:, k, l] s_k t_l`` (``t = s`` by default)."""
    return np.einsum("ckl,k,l->c", tensor, s, s if t is None else t)


def _freestream(alpha: float, beta: float) -> np.ndarray:
    """Unit free stream in geometry axes: ``(cos a cos b, -sin b, sin a cos b)``."""
    ca, sa, cb, sb = math.cos(alpha), math.sin(alpha), math.cos(beta), math.sin(beta)
    return np.array([ca * cb, -sb, sa * cb])


class SpanLoading(NamedTuple):
    """Spanwise loading, one entry per chordwise strip (all surfaces, both halves)."""

    surface: np.ndarray  #: index of the strip's surface in ``VortexLattice.lattice.names``
    y: np.ndarray  #: strip centre y [m]
    z: np.ndarray  #: strip centre z [m]
    width: np.ndarray  #: strip width in the y-z plane [m]
    chord: np.ndarray  #: strip mean chord [m]
    c_cl: np.ndarray  #: lift per unit width over q, c * cl [m]; sum(c_cl * width) = CL S
    cl: np.ndarray  #: section lift coefficient c_cl / chord


class Solution(NamedTuple):
    """Loads of one flight condition (see the module docstring for axes and signs)."""

    CL: float
    CDi: float  #: induced drag, Trefftz plane
    CY: float
    Cl: float
    Cm: float
    Cn: float
    CDi_near_field: float  #: induced drag from the Kutta-Joukowski forces
    e: float  #: span efficiency CL^2 / (pi A CDi), A = b_ref^2 / S_ref (nan if CDi <= 0)
    circulation: np.ndarray  #: (n,) horseshoe circulations [m^2/s]
    panel_forces: np.ndarray  #: (3, n) Kutta-Joukowski force on each bound vortex [N], geometry
    force: np.ndarray  #: (3,) total force [N], geometry axes
    moment: np.ndarray  #: (3,) moment about the reference point [N m], geometry axes
    span_loading: SpanLoading


class StabilityDerivatives(NamedTuple):
    """Coefficients at a flight condition and their derivatives there (per rad; rates
    nondimensional: ``p b / (2 V)``, ``q c / (2 V)``, ``r b / (2 V)``, stability axes)."""

    CL: float
    CDi: float
    Cm: float
    CL_alpha: float
    Cm_alpha: float
    x_np: float  #: neutral point, x_ref - Cm_alpha / CL_alpha * c_ref [m] (geometry x, aft)
    CY_beta: float
    Cl_beta: float
    Cn_beta: float
    CL_q: float
    Cm_q: float
    CY_p: float
    Cl_p: float
    Cn_p: float
    CY_r: float
    Cl_r: float
    Cn_r: float


class ControlDerivatives(NamedTuple):
    """Derivatives of the coefficients with respect to one control surface's deflection [per
    rad], in stability axes (signs as in the module docstring; see :class:`ControlSurface`)."""

    CL: float
    CDi: float  #: induced drag, Trefftz plane
    CY: float
    Cl: float
    Cm: float
    Cn: float


class VortexLattice:
    """An assembled and solved vortex lattice: one dense solve serves every flight condition.

    On construction: the configuration is checked (sizes, overlaps, intersections, range of
    validity); the aerodynamic influence matrix ``aic[i, j] = n_i . V_ij`` (velocity at control
    point i per unit circulation of horseshoe j, normal to panel i) is assembled and solved,
    ``aic @ Gamma = -n . V_onset``, for the six unit onset states (free stream along each
    geometry axis, rotation about each axis through the reference point) - as a symmetric and
    an antisymmetric half-size system when the configuration and the reference point are
    symmetric about y = 0. The velocity at each bound-vortex midpoint (onset plus the induced
    velocity of every horseshoe) and the Trefftz-plane wash are then stored per unit state, so
    that loads at any condition cost O(n).

    Parameters
    ----------
    surfaces : LiftingSurface or sequence of LiftingSurface
    reference : Reference
    core : float
        Vortex core radius seen from other surfaces, as a fraction of each segment's lattice
        spacing, in [0, 1] (default ``CORE``; see the module docstring). 0 gives point
        vortices everywhere, the classical lattice.

    Attributes
    ----------
    surfaces : tuple of LiftingSurface
        The surfaces as panelled: those given, with the ends that touch another surface
        unclustered (:func:`with_junctions`).
    lattice : Lattice
    symmetric : bool
        Whether the mirror symmetry was used.
    unit_circulations : ndarray, shape (n, 6)
        Circulation per unit state [m^2/s per m/s, per rad/s].
    unit_velocities : ndarray, shape (3, n, 6)
        Velocity at the bound-vortex midpoints per unit state.
    """

    def __init__(
        self,
        surfaces: LiftingSurface | Iterable[LiftingSurface],
        reference: Reference,
        core: float = CORE,
    ) -> None:
        self.core = _fraction(core, "core")
        given = _surfaces(surfaces)
        self.reference = _reference(reference)
        _check_memory(given)
        lat = build_lattice(given)
        _check_geometry(given, lat)
        self.surfaces = with_junctions(given)
        if any(a is not b for a, b in zip(self.surfaces, given, strict=True)):
            lat = build_lattice(self.surfaces)
        self.lattice = lat
        _warn_validity(self.surfaces, lat)
        point = np.asarray(self.reference.point)
        n = lat.n_panels
        index = np.arange(n)
        self.symmetric = bool(np.all(lat.mirror >= 0) and point[1] == 0.0)
        if self.symmetric:
            pairs = index[lat.mirror < index]  # the given halves; their images come first
            images, own = lat.mirror[pairs], index[lat.mirror == index]
            rows = np.concatenate([pairs, own])
        else:
            rows = index
        aic = self._influence(rows)
        onset = _onset(lat.control_points[:, rows], point)
        rhs = -np.einsum("ci,cik->ik", lat.normals[:, rows], onset)
        names, turns = self._control_normals()
        # per control, the right-hand side of the first-order change of the normals, at every
        # panel (the deflected normals break the mirror parity of the unit states)
        everywhere = _onset(lat.control_points, point) if names else None
        extra = np.concatenate(
            [np.zeros((n, 0))] + [-np.einsum("ci,cik->ik", t, everywhere) for t in turns], axis=1
        )
        gamma = np.zeros((n, 6))
        if self.symmetric:
            k = pairs.size
            same, mirrored = aic[:, pairs], aic[:, images]
            # a right-hand side r splits into a symmetric part (r + r_image) / 2 on the given
            # halves and an antisymmetric part (r - r_image) / 2, with the in-plane panels
            extra_symmetric = 0.5 * (extra[pairs] + extra[images])
            extra_antisymmetric = np.concatenate([0.5 * (extra[pairs] - extra[images]), extra[own]])
            symmetric = np.linalg.solve(
                (same + mirrored)[:k],
                np.concatenate([rhs[:k, _SYMMETRIC_STATES], extra_symmetric], axis=1),
            )
            antisymmetric = np.linalg.solve(
                np.concatenate([same - mirrored, aic[:, own]], axis=1),
                np.concatenate([rhs[:, _ANTISYMMETRIC_STATES], extra_antisymmetric], axis=1),
            )
            del same, mirrored, aic
            for states, values, sign in ((_SYMMETRIC_STATES, symmetric, 1.0),
                                         (_ANTISYMMETRIC_STATES, antisymmetric, -1.0)):  # fmt: skip
                gamma[np.ix_(pairs, states)] = values[:k, :3]
                gamma[np.ix_(images, states)] = sign * values[:k, :3]
            gamma[np.ix_(own, _ANTISYMMETRIC_STATES)] = antisymmetric[k:, :3]
            parts = [np.zeros((n, extra.shape[1])) for _ in range(2)]  # parity +1, -1
            parts[0][pairs] = parts[0][images] = symmetric[:, 3:]
            parts[1][pairs], parts[1][images] = antisymmetric[:k, 3:], -antisymmetric[:k, 3:]
            parts[1][own] = antisymmetric[k:, 3:]
        else:
            solution = np.linalg.solve(aic, np.concatenate([rhs, extra], axis=1))
            del aic
            gamma, parts = solution[:, :6], [solution[:, 6:]]
        self.unit_circulations = gamma

        columns = np.concatenate([gamma, *parts], axis=1)
        induced = np.empty((3, rows.size, columns.shape[1]))
        centers, surface = lat.centers[:, rows], lat.surface[rows]
        for block, u, v, w in _lattice_velocity(centers, lat, self.core, surface):
            for axis, component in enumerate((u, v, w)):
                # six columns at a time: OpenBLAS threads wider products, which on a loaded
                # two-core machine was measured 20 times slower (36 x 1792 by 1792 x 42)
                for first in range(0, columns.shape[1], 6):
                    chunk = slice(first, first + 6)
                    induced[axis, block, chunk] = component @ columns[:, chunk]
        velocities = np.empty((3, n, 6))
        velocities[:, rows] = _onset(lat.centers[:, rows], point) + induced[:, :, :6]
        if self.symmetric:  # V(M x) = parity M V(x)
            velocities[:, images] = velocities[:, pairs] * _MIRROR[:, None, None] * _PARITY
        self.unit_velocities = velocities

        strips = np.zeros((lat.strip_widths.shape[0], 6))
        np.add.at(strips, lat.strip, gamma)
        kernel = _trefftz_kernel(lat, self.core)
        self._trefftz = kernel @ strips
        bound = (lat.b - lat.a)[:, :, None]
        arm = (lat.centers - point[:, None])[:, :, None]
        per_state = np.cross(velocities, bound, axis=0)  # (3, n, 6)
        # F(s) = rho s^T F s, M(s) = rho s^T M s, D(s) = rho s^T D s for the state s (6,)
        self._force = np.einsum("ik,cil->ckl", gamma, per_state)
        self._moment = np.einsum("ik,cil->ckl", gamma, np.cross(arm, per_state, axis=0))
        self._drag = -0.5 * strips.T @ self._trefftz

        self._controls = self._control_loads(
            names, gamma, parts, induced[:, :, 6:], rows, per_state, strips, kernel
        )

    def _control_loads(self, names, gamma, parts, induced, rows, per_state, strips, kernel):
        """``{name: (force, moment, drag)}``: the quadratic forms of each control's loads per
        unit deflection. The circulations are ``(G + delta H) s`` and the velocities at the
        bound vortices ``(U + delta W) s``, so the force changes by ``rho s^T (H^T (U x l) +
        G^T (W x l)) s`` (``l`` the bound vortices), the moment likewise and the Trefftz drag
        ``-rho s^T (S_H^T K S_G + S_G^T K S_H) s / 2`` (``S`` the strips' circulations).
        ``parts``: the controls' circulations, of parity +1 and -1 for a symmetric lattice;
        ``induced``: their induced velocities at the bound vortices of ``rows``."""
        lat = self.lattice
        point = np.asarray(self.reference.point)
        n, width = lat.n_panels, induced.shape[2] // max(len(parts), 1)
        velocities = np.zeros((3, n, width))
        for index in range(len(parts)):
            part = induced[:, :, index * width : (index + 1) * width]
            velocities[:, rows] += part
            if self.symmetric:  # V(M x) = parity M V(x) at the images of the given halves
                given = lat.mirror[rows] != rows  # (the in-plane panels are their own image)
                parity = 1.0 if index == 0 else -1.0
                images = lat.mirror[rows[given]]
                velocities[:, images] += parity * part[:, given] * _MIRROR[:, None, None]
        circulations = sum(parts) if parts else np.zeros((n, 0))
        bound = (lat.b - lat.a)[:, :, None]
        arm = (lat.centers - point[:, None])[:, :, None]
        loads = {}
        for index, name in enumerate(names):
            columns = slice(6 * index, 6 * index + 6)
            H, W = circulations[:, columns], velocities[:, :, columns]
            turned = np.cross(W, bound, axis=0)
            force = np.einsum("ik,cil->ckl", H, per_state) + np.einsum("ik,cil->ckl", gamma, turned)
            moment = np.einsum("ik,cil->ckl", H, np.cross(arm, per_state, axis=0)) + np.einsum(
                "ik,cil->ckl", gamma, np.cross(arm, turned, axis=0)
            )
            control_strips = np.zeros((lat.strip_widths.shape[0], 6))
            np.add.at(control_strips, lat.strip, H)
            drag = -0.5 * (control_strips.T @ kernel @ strips + strips.T @ kernel @ control_strips)
            loads[name] = (force, moment, drag)
        return loads

    def _control_normals(self) -> tuple[list[str], list[np.ndarray]]:
        """Names of the control surfaces, and for each the first-order turn of every panel's
        normal per unit deflection, ``(3, n)``: ``w (s x n)`` with ``s`` the panel's spanwise
        direction (its bound vortex, left to right) and ``w`` the panel's share of the
        control's area (its spanwise share times its chordwise share aft of the hinge), with
        the sign of the half for an antisymmetric control."""
        lat = self.lattice
        spanwise = lat.b - lat.a
        spanwise = spanwise / np.linalg.norm(spanwise, axis=0)
        turn = np.cross(spanwise, lat.normals, axis=0)
        names, turns, start = [], [], 0
        for surface in self.surfaces:
            count = surface.n_spanwise * surface.n_chordwise
            halves = 2 if surface.symmetric else 1
            for control in surface.controls:
                if control.name in names:
                    raise ValueError(f"control surface names must be unique, got "
                                     f"{control.name!r} twice")  # fmt: skip
                given = _control_shares(surface, control)
                shares = [given[::-1] * (-1.0 if control.antisymmetric else 1.0), given]
                weights = np.zeros(lat.n_panels)
                weights[start : start + halves * count] = np.concatenate(
                    [half.reshape(-1) for half in shares[2 - halves :]]
                )
                names.append(control.name)
                turns.append(weights * turn)
            start += halves * count
        return names, turns

    def _influence(self, rows: np.ndarray) -> np.ndarray:
        """``aic[rows]``: normal velocity at those control points per unit circulation of
        each horseshoe."""
        lat = self.lattice
        out = np.empty((rows.size, lat.n_panels))
        normals = lat.normals[:, rows]
        points, surface = lat.control_points[:, rows], lat.surface[rows]
        for block, normal in _lattice_velocity(points, lat, self.core, surface, normals):
            out[block] = normal
        return out

    # -- flight conditions --

    def _state(self, alpha, beta, p, q, r, velocity) -> np.ndarray:
        omega = _G_FROM_B @ np.array([p, q, r])
        return np.concatenate([velocity * _freestream(alpha, beta), omega])

    def _coefficients(self, transform, force, moment, dynamic_pressure) -> np.ndarray:
        """[CL, CD, CY, Cl, Cm, Cn] of geometry-axis force and moment, via ``transform``."""
        ref = self.reference
        f = transform @ force
        m = transform @ moment
        scale = dynamic_pressure * ref.area
        return (
            np.array([-f[2], -f[0], f[1], m[0] / ref.span, m[1] / ref.chord, m[2] / ref.span])
            / scale
        )

    def _check_rates(self, omega: np.ndarray, velocity: float) -> None:
        """ValidityWarning when the rotation turns the local flow by more than the linear range."""
        arm = self.lattice.control_points - np.asarray(self.reference.point)[:, None]
        turn = float(np.max(np.linalg.norm(np.cross(omega[:, None], arm, axis=0), axis=0)))
        if turn > math.tan(LINEAR_RANGE) * velocity:
            warnings.warn(
                f"the body rates change the local angle of attack by up to "
                f"{math.degrees(math.atan(turn / velocity)):.3g} deg, beyond the linear range "
                f"of the vortex lattice ({math.degrees(LINEAR_RANGE):g} deg)",
                ValidityWarning,
                stacklevel=3,
            )

    def solve(
        self,
        alpha: float = 0.0,
        beta: float = 0.0,
        p: float = 0.0,
        q: float = 0.0,
        r: float = 0.0,
        *,
        velocity: float = 1.0,
        density: float = 1.225,
    ) -> Solution:
        """Loads at angle of attack ``alpha``, sideslip ``beta`` [rad] and body rates
        ``p, q, r`` [rad/s] about the reference point, at airspeed ``velocity`` [m/s] and
        air ``density`` [kg/m^3] (the coefficients depend on them only through
        ``p b / (2 V)``, ...).

        Panel force ``F_i = rho Gamma_i V_i x (b_i - a_i)`` (Kutta-Joukowski, with ``V_i`` the
        local velocity at the bound-vortex midpoint); moments ``sum (x_i - x_ref) x F_i``.
        ``|alpha|``, ``|beta|`` above 15 deg give a ValidityWarning, above 30 deg a ValueError.
        """
        alpha, beta = _angles(alpha, beta)
        p, q, r = (_real(v, name, "rad/s") for v, name in ((p, "p"), (q, "q"), (r, "r")))
        velocity = _real(velocity, "velocity", "m/s", positive=True)
        density = _real(density, "density", "kg/m^3", positive=True)
        lat, ref = self.lattice, self.reference
        state = self._state(alpha, beta, p, q, r, velocity)
        self._check_rates(state[3:], velocity)
        gamma = self.unit_circulations @ state
        local = self.unit_velocities @ state  # (3, n)
        forces = density * gamma * np.cross(local, lat.b - lat.a, axis=0)
        point = np.asarray(ref.point)
        force = forces.sum(axis=1)
        moment = np.cross(lat.centers - point[:, None], forces, axis=0).sum(axis=1)
        dynamic_pressure = 0.5 * density * velocity**2
        transform, _ = _stability_from_geometry(alpha)
        CL, CD, CY, Cl, Cm, Cn = self._coefficients(transform, force, moment, dynamic_pressure)
        CDi = float(density * state @ self._drag @ state / (dynamic_pressure * ref.area))
        aspect = ref.span**2 / ref.area
        e = CL**2 / (math.pi * aspect * CDi) if CDi > 0 else math.nan

        n_strips = lat.strip_widths.shape[0]
        strip_force = np.stack(
            [np.bincount(lat.strip, weights=f, minlength=n_strips) for f in forces]
        )
        strip_lift = -(transform @ strip_force)[2]
        c_cl = strip_lift / (dynamic_pressure * lat.strip_widths)
        loading = SpanLoading(
            surface=lat.strip_surface,
            y=lat.strip_centers[1],
            z=lat.strip_centers[2],
            width=lat.strip_widths,
            chord=lat.strip_chords,
            c_cl=c_cl,
            cl=c_cl / lat.strip_chords,
        )
        return Solution(
            CL=float(CL),
            CDi=CDi,
            CY=float(CY),
            Cl=float(Cl),
            Cm=float(Cm),
            Cn=float(Cn),
            CDi_near_field=float(CD),
            e=float(e),
            circulation=gamma,
            panel_forces=forces,
            force=force,
            moment=moment,
            span_loading=loading,
        )

    def stability_derivatives(self, alpha: float = 0.0, beta: float = 0.0) -> StabilityDerivatives:
        """Derivatives at ``alpha``, ``beta`` [rad] and zero rates, exact for the linear model.

        The state ``s = (V_inf, omega)`` (geometry axes) enters the loads as quadratic forms
        ``F(s) = rho s^T F s``, so a derivative along ``ds`` is ``rho (s^T F ds + ds^T F s)``:
        no finite-difference step. ``ds`` is, per unit of each variable, ``dV_inf/dalpha``,
        ``dV_inf/dbeta``, and the geometry-axis rotation of unit ``p b / (2 V)``, ``q c / (2
        V)``, ``r b / (2 V)`` about the stability axes. The alpha-derivatives include the
        rotation of the stability axes with alpha. Neutral point
        ``x_np = x_ref - Cm_alpha / CL_alpha * c_ref`` [4]_: it holds at this ``alpha``, and
        moves with it when lifting surfaces sit above or below the reference point (their
        lift turns with alpha about an arm that is not along x).
        """
        alpha, beta = _angles(alpha, beta)
        ref = self.reference
        transform, transform_alpha = _stability_from_geometry(alpha)
        state = self._state(alpha, beta, 0.0, 0.0, 0.0, 1.0)
        ca, sa, cb, sb = math.cos(alpha), math.sin(alpha), math.cos(beta), math.sin(beta)
        roll, pitch = 2.0 / ref.span, 2.0 / ref.chord  # rad/s per unit p b/(2V), q c/(2V)
        directions = {
            "alpha": [-sa * cb, 0.0, ca * cb, 0.0, 0.0, 0.0],
            "beta": [-ca * sb, -cb, -sa * sb, 0.0, 0.0, 0.0],
            # stability-axis rates: omega_b = p_s (ca, 0, sa) + r_s (-sa, 0, ca) + q (0, 1, 0)
            "p": [0.0, 0.0, 0.0, -roll * ca, 0.0, -roll * sa],
            "q": [0.0, 0.0, 0.0, 0.0, pitch, 0.0],
            "r": [0.0, 0.0, 0.0, roll * sa, 0.0, -roll * ca],
        }
        q0 = 0.5  # dynamic pressure with rho = V = 1
        force, moment = _quadratic(self._force, state), _quadratic(self._moment, state)
        base = self._coefficients(transform, force, moment, q0)
        slopes = {}
        for name, direction in directions.items():
            ds = np.array(direction)
            d_force = _quadratic(self._force, state, ds) + _quadratic(self._force, ds, state)
            d_moment = _quadratic(self._moment, state, ds) + _quadratic(self._moment, ds, state)
            slope = self._coefficients(transform, d_force, d_moment, q0)
            if name == "alpha":  # the stability axes turn with alpha
                slope = slope + self._coefficients(transform_alpha, force, moment, q0)
            slopes[name] = dict(zip(_COEFFICIENTS, slope.tolist(), strict=True))
        CL_alpha, Cm_alpha = slopes["alpha"]["CL"], slopes["alpha"]["Cm"]
        x_np = ref.point[0] - Cm_alpha / CL_alpha * ref.chord if CL_alpha != 0 else math.nan
        return StabilityDerivatives(
            CL=float(base[0]),
            CDi=float(state @ self._drag @ state / (q0 * ref.area)),
            Cm=float(base[4]),
            CL_alpha=CL_alpha,
            Cm_alpha=Cm_alpha,
            x_np=float(x_np),
            **{
                f"{coefficient}_{variable}": slopes[variable][coefficient]
                for variable, coefficients in _RATE_DERIVATIVES.items()
                for coefficient in coefficients
            },
        )

    def stability_derivatives_with_error(
        self, alpha: float = 0.0, beta: float = 0.0
    ) -> DerivativesWithError:
        """:meth:`stability_derivatives` and their discretisation error, estimated by
        Richardson from this lattice and two with half the panels, spanwise and chordwise (see
        :func:`stability_derivatives_with_error`)."""
        fine = self.stability_derivatives(alpha, beta)
        coarse = []
        with warnings.catch_warnings():  # said once, for the fine lattice
            warnings.simplefilter("ignore", ValidityWarning)
            for direction in ("spanwise", "chordwise"):
                surfaces = [s.coarsened(direction) for s in self.surfaces]
                model = VortexLattice(surfaces, self.reference, self.core)
                coarse.append(model.stability_derivatives(alpha, beta))
        factor = 1.0 / (2.0**ERROR_ORDER - 1.0)
        error = StabilityDerivatives(
            *(factor * (abs(f - s) + abs(f - c)) for f, s, c in zip(fine, *coarse, strict=True))
        )
        return DerivativesWithError(fine, error, *coarse)

    def control_derivatives(
        self, alpha: float = 0.0, beta: float = 0.0
    ) -> dict[str, ControlDerivatives]:
        """Derivatives of the loads with respect to each control surface's deflection [per
        rad], at ``alpha``, ``beta`` [rad] and zero rates, by name.

        A deflection ``delta`` turns the normals of the panels aft of the hinge line about
        their spanwise direction ``s``, to first order ``n + delta (s x n)``, while the panels
        and the wake stay where they are: the small-deflection model of AVL [5]_ and of the
        linear thin-wing boundary condition of Katz & Plotkin [1]_ (ch. 12, where a flap enters
        as a change of the camber-line slope). The circulations become ``(G + delta H) s`` and
        the velocities at the bound vortices ``(U + delta W) s`` for the state ``s``, with
        ``A H = -(s x n) . onset`` solved with the same influence matrix; the loads' changes
        are the exact quadratic forms ``rho s^T (H^T (U x l) + G^T (W x l)) s`` (no
        finite-difference step), and likewise the moments and the Trefftz-plane drag. A panel
        partly on the control counts by the share of its area on it: with the hinge line and
        the control's ends on panel edges the lattice is the classical one. Signs: a positive
        deflection raises the force along the surface's normal (see :class:`ControlSurface`).

        Parameters
        ----------
        alpha, beta : float
            Angle of attack and sideslip [rad] of the derivatives.

        Returns
        -------
        dict of str to ControlDerivatives
            Per control surface's name: its ``CL, CDi, CY, Cl, Cm, Cn`` derivatives [1/rad].
        """
        alpha, beta = _angles(alpha, beta)
        transform, _ = _stability_from_geometry(alpha)
        state = self._state(alpha, beta, 0.0, 0.0, 0.0, 1.0)
        q0, area = 0.5, self.reference.area
        out = {}
        for name, (force, moment, drag) in self._controls.items():
            values = self._coefficients(
                transform, _quadratic(force, state), _quadratic(moment, state), q0
            )
            CL, _, CY, Cl, Cm, Cn = (float(v) for v in values)
            CDi = float(state @ drag @ state / (q0 * area))
            out[name] = ControlDerivatives(CL=CL, CDi=CDi, CY=CY, Cl=Cl, Cm=Cm, Cn=Cn)
        return out


def _control_shares(surface: LiftingSurface, control: ControlSurface) -> np.ndarray:
    """``(n_spanwise, n_chordwise)``: the share of each panel of the given half that lies on
    the control surface (spanwise share of its strip times chordwise share aft of the hinge)."""
    eta = surface.stations() / surface._arc_length()
    start, end = control.span
    span = np.clip(np.minimum(eta[1:], end) - np.maximum(eta[:-1], start), 0.0, None)
    rows = np.arange(surface.n_chordwise + 1) / surface.n_chordwise
    hinge = 1.0 - control.chord_fraction
    chord = np.clip(rows[1:] - np.maximum(rows[:-1], hinge), 0.0, None) * surface.n_chordwise
    return (span / np.diff(eta))[:, None] * chord[None, :]


@accepts(
    surfaces=SURFACES,
    reference=REFERENCE,
    alpha=FLOW,
    beta=FLOW,
    p=RATE,
    q=RATE,
    r=RATE,
    velocity=Real(
        "a positive finite number [m/s]", low=0.0, open_low=True, finite=True, array=False
    ),
    density=Real(
        "a positive finite number [kg/m^3]", low=0.0, open_low=True, finite=True, array=False
    ),
    core=CORE_RADIUS,
)
def solve(
    surfaces: LiftingSurface | Iterable[LiftingSurface],
    reference: Reference,
    alpha: float = 0.0,
    beta: float = 0.0,
    p: float = 0.0,
    q: float = 0.0,
    r: float = 0.0,
    *,
    velocity: float = 1.0,
    density: float = 1.225,
    core: float = CORE,
) -> Solution:
    """Assemble the lattice of ``surfaces`` and return the loads of one flight condition.

    Shorthand for ``VortexLattice(surfaces, reference, core).solve(alpha, beta, p, q, r,
    ...)``; keep the :class:`VortexLattice` to evaluate several conditions with one assembly.

    Parameters
    ----------
    surfaces : LiftingSurface or sequence of LiftingSurface
        The configuration (wing, tails, fins), in geometry axes [m].
    reference : Reference
        Reference area [m^2], span and chord [m] of the coefficients and the moment reference
        point [m].
    alpha, beta : float
        Angle of attack and sideslip angle [rad].
    p, q, r : float
        Body rates about the reference point [rad/s].
    velocity : float
        Airspeed [m/s]; the coefficients depend on it only through ``p b / (2 V)``, ...
    density : float
        Air density [kg/m^3].
    core : float
        Vortex core radius seen from other surfaces, as a fraction of each segment's lattice
        spacing [dimensionless], in [0, 1] (default ``CORE``; see the module docstring).

    Returns
    -------
    Solution
        Coefficients [dimensionless], circulations [m^2/s], forces [N] and moments [N m] of
        the condition (see :class:`Solution`).
    """
    _angles(alpha, beta)  # before the assembly, which may be long
    return VortexLattice(surfaces, reference, core).solve(
        alpha, beta, p, q, r, velocity=velocity, density=density
    )


@accepts(surfaces=SURFACES, reference=REFERENCE, alpha=FLOW, beta=FLOW, core=CORE_RADIUS)
def stability_derivatives(
    surfaces: LiftingSurface | Iterable[LiftingSurface],
    reference: Reference,
    alpha: float = 0.0,
    beta: float = 0.0,
    *,
    core: float = CORE,
) -> StabilityDerivatives:
    """Stability derivatives of ``surfaces`` at ``alpha``, ``beta`` [rad] and zero rates.

    Shorthand for ``VortexLattice(surfaces, reference, core).stability_derivatives(alpha,
    beta)``.

    Parameters
    ----------
    surfaces : LiftingSurface or sequence of LiftingSurface
        The configuration (wing, tails, fins), in geometry axes [m].
    reference : Reference
        Reference area [m^2], span and chord [m] of the coefficients and the moment reference
        point [m].
    alpha, beta : float
        Angle of attack and sideslip angle [rad].
    core : float
        Vortex core radius seen from other surfaces, as a fraction of each segment's lattice
        spacing [dimensionless], in [0, 1] (default ``CORE``; see the module docstring).

    Returns
    -------
    StabilityDerivatives
        The coefficients [dimensionless] and their derivatives per radian [1/rad] (rates
        nondimensional: ``p b / (2 V)``, ``q c / (2 V)``, ``r b / (2 V)``; stability axes), and
        the neutral point ``x_np`` [m].
    """
    _angles(alpha, beta)
    return VortexLattice(surfaces, reference, core).stability_derivatives(alpha, beta)


#: Order of convergence assumed by the Richardson error estimate (first: the method's formal
#: order, so that the estimate bounds the error where convergence is faster).
ERROR_ORDER = 1


class DerivativesWithError(NamedTuple):
    """Stability derivatives at a resolution, and an estimate of their discretisation error."""

    derivatives: StabilityDerivatives  #: at the resolution of the surfaces given
    #: (|X - X_spanwise| + |X - X_chordwise|) / (2^ERROR_ORDER - 1), each field
    error: StabilityDerivatives
    spanwise: StabilityDerivatives  #: with half the spanwise panels
    chordwise: StabilityDerivatives  #: with half the chordwise panels


@accepts(surfaces=SURFACES, reference=REFERENCE, alpha=FLOW, beta=FLOW, core=CORE_RADIUS)
def stability_derivatives_with_error(
    surfaces: LiftingSurface | Iterable[LiftingSurface],
    reference: Reference,
    alpha: float = 0.0,
    beta: float = 0.0,
    *,
    core: float = CORE,
) -> DerivativesWithError:
    """Stability derivatives and their discretisation error, estimated by Richardson.

    The lattice is solved as given (``X``), with half the spanwise panels on every surface
    (``X_s``) and with half the chordwise panels (``X_c``), :meth:`LiftingSurface.coarsened`;
    each coarse lattice costs about a sixth of the fine one. With convergence of order ``p``
    the error of ``X`` from each direction is ``(X - X_coarse) / (2^p - 1)``; their magnitudes
    are added (halving both counts at once can hide errors of opposite signs). ``p =
    ERROR_ORDER = 1`` is assumed, so that the estimate bounds the error where the lattice
    converges faster (on the configurations of docs/vortex_lattice.md it is 0.55 to 3 times the
    change to twice the panels, spanwise and chordwise).

    Parameters
    ----------
    surfaces : LiftingSurface or sequence of LiftingSurface
        The configuration (wing, tails, fins), in geometry axes [m].
    reference : Reference
        Reference area [m^2], span and chord [m] of the coefficients and the moment reference
        point [m].
    alpha, beta : float
        Angle of attack and sideslip angle [rad].
    core : float
        Vortex core radius seen from other surfaces, as a fraction of each segment's lattice
        spacing [dimensionless], in [0, 1] (default ``CORE``; see the module docstring).

    Returns
    -------
    DerivativesWithError
        The derivatives as in :func:`stability_derivatives` (coefficients [dimensionless],
        slopes [1/rad], ``x_np`` [m]), the error estimate of each in the same unit, and the
        two coarser lattices' derivatives.
    """
    _angles(alpha, beta)
    return VortexLattice(surfaces, reference, core).stability_derivatives_with_error(alpha, beta)
