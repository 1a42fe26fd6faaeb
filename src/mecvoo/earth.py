"""The Earth: reference ellipsoids, geodetic <-> ECEF, local NED/ENU frames, look angles, rotation.

All angles are in radians and all lengths in metres; geographic arguments come in the order
``(lat, lon, h)`` (geodetic latitude, longitude, height above the ellipsoid). Points and vectors
are components first, shape ``(3, ...)``. Closed forms (geodetic -> ECEF, the local-frame DCMs,
everything on a :class:`Sphere`) accept sympy symbols too; the exact ECEF -> geodetic inverse on an
ellipsoid is numeric.

References
----------
.. [1] NIMA TR8350.2, *Department of Defense World Geodetic System 1984*, 3rd ed., amendment 1
   (2000), tables 3.1 and 3.3.
.. [2] H. Moritz, "Geodetic Reference System 1980", Bulletin Geodesique 54 (1980) 395-405.
.. [3] H. Vermeille, "Direct transformation from geocentric coordinates to geodetic
   coordinates", Journal of Geodesy 76 (2002) 451-454; C. F. F. Karney, "Geodesics on an
   ellipsoid of revolution" (2011), arXiv:1102.1215, appendix B (the refinement used here, exact
   everywhere including inside the evolute).
.. [4] IOGP Geomatics Guidance Note 7-2, *Coordinate Conversions and Transformations including
   Formulas* (2019), sections 4.1.1 (geographic/geocentric) and 4.1.2 (topocentric).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
import sympy as sp

from mecvoo._backend import (
    ANGLE,
    LATITUDE,
    LENGTH,
    POSITIVE,
    REAL,
    Components,
    Model,
    Optional,
    Real,
    accepts,
    namespace,
)
from mecvoo._fast_kernels import float_route
from mecvoo.rotations import rot_z

__all__ = [
    "COURSE_EARTH",
    "GRS80",
    "J2_EGM96",
    "J2_GRS80",
    "WGS84",
    "C_ecef_from_eci",
    "C_eci_from_ecef",
    "C_enu_from_ecef",
    "C_ned_from_ecef",
    "Ellipsoid",
    "Sphere",
    "aer_to_ecef",
    "earth_rate_ecef",
    "earth_rate_enu",
    "earth_rate_ned",
    "earth_rotation_angle",
    "ecef_to_enu",
    "ecef_to_enu_vector",
    "ecef_to_geodetic",
    "ecef_to_ned",
    "ecef_to_ned_vector",
    "enu_to_ecef",
    "enu_to_ecef_vector",
    "geodetic_to_ecef",
    "look_angles",
    "ned_to_ecef",
    "ned_to_ecef_vector",
]


#: The Earth's J2 of EGM96 (the WGS 84 Earth Gravitational Model): ``-sqrt(5) C20`` with the
#: fully normalised ``C20 = -0.484165371736e-3`` of Lemoine et al. (1998). This is the real
#: Earth's value; the WGS 84 *ellipsoid's* (normal field's) J2 is 1.082629821313305e-3
#: (TR8350.2 table 3.3), ``mecvoo.gravity.normal_gravity_constants().J2``.
J2_EGM96 = 1.082626683553151e-3
#: GRS 80's defining dynamical form factor J2 (Moritz 1980 [2]_).
J2_GRS80 = 108263e-8

_FLATTENING = Real("a flattening in [0, 1)", low=0.0, high=1.0, open_high=True, finite=True)
_OPTIONAL_CONSTANT = Optional(Real("a real constant", finite=True))


@dataclass(frozen=True)
class Ellipsoid:
    """An oblate ellipsoid of revolution: semi-major axis ``a`` [m] and flattening ``f``.

    ``GM`` [m^3/s^2], ``omega`` [rad/s] (the Earth's rotation rate) and ``J2`` (the dynamical
    form factor of the planet's gravitation, for :func:`mecvoo.gravity.gravitation_j2`) complete
    a geodetic reference system where they are known; every Earth and gravity function takes
    its constants from the model (``dataclasses.replace(WGS84, J2=...)`` for another J2).
    Constants may be sympy expressions (a :class:`Sphere` of radius ``R``).
    """

    a: Any
    f: Any
    GM: Any = None
    omega: Any = None
    name: str = ""
    J2: Any = None

    def __post_init__(self) -> None:
        POSITIVE.normalise(self.a, "a")
        _FLATTENING.normalise(self.f, "f")
        for name in ("GM", "omega", "J2"):
            _OPTIONAL_CONSTANT.normalise(getattr(self, name), name)
        if not isinstance(self.name, str):
            raise TypeError(f"name must be a str, got {self.name!r}")

    @property
    def b(self):
        """Semi-minor axis ``a (1 - f)`` [m]."""
        return self.a * (1 - self.f)

    @property
    def e2(self):
        """First eccentricity squared ``f (2 - f)``."""
        return self.f * (2 - self.f)

    @property
    def ep2(self):
        """Second eccentricity squared ``e2 / (1 - e2)``."""
        return self.e2 / (1 - self.e2)

    def __repr__(self) -> str:
        label = f"{self.name}: " if self.name else ""
        return f"Ellipsoid({label}a={self.a!r}, f={self.f!r})"


class Sphere(Ellipsoid):
    """A spherical Earth of radius ``R`` (a number or a sympy symbol): an ellipsoid with f = 0.

    On a sphere every function of this module has a closed form, so symbolic radii and
    coordinates give sympy expressions (the UnB FGA0045 exam's ``(R + h) cos(lat) cos(lon)``).
    """

    def __init__(
        self, R: Any, GM: Any = None, omega: Any = None, name: str = "sphere", J2: Any = None
    ) -> None:
        super().__init__(a=R, f=0, GM=GM, omega=omega, name=name, J2=J2)

    @property
    def R(self):
        """Radius [m]."""
        return self.a

    def __repr__(self) -> str:
        if self.name == "sphere":
            return f"Sphere(R={self.a!r})"
        return f"Sphere({self.name}: R={self.a!r})"


#: WGS 84 (NIMA TR8350.2 table 3.1): a, 1/f, GM (with the atmosphere) and the nominal rotation
#: rate; J2 is the Earth's (EGM96), see :data:`J2_EGM96`.
WGS84 = Ellipsoid(
    a=6378137.0, f=1 / 298.257223563, GM=3.986004418e14, omega=7.292115e-5, name="WGS84",
    J2=J2_EGM96,
)  # fmt: skip
#: GRS 80 (Moritz 1980): a, f derived from J2 = 108263e-8 as published, GM and omega.
GRS80 = Ellipsoid(
    a=6378137.0, f=1 / 298.257222101, GM=3.986005e14, omega=7.292115e-5, name="GRS80",
    J2=J2_GRS80,
)  # fmt: skip
#: The spherical Earth of the flight-mechanics course UnB FGA0045: R_T = 6378 km and
#: mu = 3.986e14 m^3/s^2, so that gravity at the height H is ``mu / (R_T + H)^2``
#: (:func:`mecvoo.gravity.gravitation_at_height`).
COURSE_EARTH = Sphere(6378000.0, GM=3.986e14, name="UnB FGA0045 course Earth")


# --- parameter kinds -------------------------------------------------------------------------

ELLIPSOID = Model(Ellipsoid, "an Ellipsoid or Sphere (e.g. mecvoo.earth.WGS84)", example=WGS84)
POSITION = Components(3, "a position in metres", LENGTH, example=(4.0e6, -4.5e6, -1.7e6))
VECTOR = Components(3, "a vector of 3 components", REAL)


# --- geodetic <-> ECEF --------------------------------------------------------------------------


@accepts(lat=LATITUDE, lon=ANGLE, h=LENGTH, model=ELLIPSOID)
@float_route("_ecef_components", inputs=["lat", "lon", "h"], parameters=["model"])
def geodetic_to_ecef(
    lat: Any, lon: Any, h: Any, model: Ellipsoid = WGS84
) -> np.ndarray | sp.Matrix:
    """ECEF position of a point given by geodetic latitude, longitude and height.

    ::

        N = a / sqrt(1 - e^2 sin^2(lat))             (prime-vertical radius of curvature)
        x = (N + h) cos(lat) cos(lon)
        y = (N + h) cos(lat) sin(lon)
        z = (N (1 - e^2) + h) sin(lat)

    (IOGP GN 7-2, section 4.1.1.) On a :class:`Sphere` this is ``(R + h) (cos lat cos lon,
    cos lat sin lon, sin lat)``; symbolic inputs give a sympy Matrix.

    Parameters
    ----------
    lat, lon : float, array or sympy expression
        Geodetic latitude in [-pi/2, pi/2] and longitude [rad]; arrays broadcast together.
    h : float, array or sympy expression
        Height above the ellipsoid [m].
    model : Ellipsoid, default WGS84
        The Earth model (an :class:`Ellipsoid` or a :class:`Sphere`).

    Returns
    -------
    numpy.ndarray of shape (3, ...) or sympy.Matrix (3x1)
        The ECEF position (x, y, z) [m].
    """
    ns = namespace(lat, lon, h, model.a, model.f)
    return ns.blockwise(_ecef_components, (lat, lon, h), model)


def _ecef_components(lat, lon, h, model: Ellipsoid, ns) -> list:
    return _ecef_from_trig(_local_trig(lat, lon, ns), h, model, ns)


def _ecef_from_trig(trig, h, model: Ellipsoid, ns) -> list:
    """ECEF position from (sin lat, cos lat, sin lon, cos lon) and height."""
    sin_lat, cos_lat, sin_lon, cos_lon = trig
    e2 = model.e2
    n = model.a / ns.sqrt(1 - e2 * sin_lat * sin_lat)
    horizontal = (n + h) * cos_lat
    return [horizontal * cos_lon, horizontal * sin_lon, (n * (1 - e2) + h) * sin_lat]


@accepts(r_ecef=POSITION, model=ELLIPSOID)
@float_route("_geodetic_components", inputs=["r_ecef"], parameters=["model"])
def ecef_to_geodetic(r_ecef: Any, model: Ellipsoid = WGS84) -> np.ndarray | sp.Matrix:
    """Geodetic latitude, longitude and height of an ECEF position: exact, for every point.

    On an ellipsoid this is Vermeille's closed form as refined by Karney [3]_: the quartic for
    the foot point is solved through its resolvent cubic, picking at every step the form that
    avoids cancellation, so the result is accurate to round-off at the poles, on the equator,
    at negative heights, inside the evolute near the centre and out to lunar distance and
    beyond. No iteration. On the equatorial disc inside the focal circle (``z = 0``,
    ``sqrt(x^2 + y^2) <= a e^2``) the nearest point of the ellipsoid is off the plane; the
    northern one is returned, so **Earth's centre maps to lat = +pi/2, lon = 0, h = -b**. Beyond
    ``2 a / eps`` (5.7e22 m) the Earth is a point: lat is the geocentric latitude, ``h = |r|``.
    The computation is scale-invariant (in units of ``a``), so float32 and float64 points give
    finite answers at every distance their type can hold.

    On a :class:`Sphere` the closed form ``lat = atan2(z, sqrt(x^2 + y^2))``, ``lon = atan2(y, x)``,
    ``h = |r| - R`` is used and symbolic input is accepted; on an ellipsoid symbolic input is a
    ``TypeError``.

    Parameters
    ----------
    r_ecef : sequence of 3 components or array of shape (3, ...)
        ECEF position [m].
    model : Ellipsoid, default WGS84
        The Earth model (an :class:`Ellipsoid` or a :class:`Sphere`).

    Returns
    -------
    numpy.ndarray of shape (3, ...) or sympy.Matrix (3x1)
        (lat [rad], lon [rad] in [-pi, pi], h [m]) stacked.
    """
    x, y, z = r_ecef
    ns = namespace(x, y, z, model.a, model.f)
    if ns.symbolic and model.f != 0:
        raise TypeError(
            "ecef_to_geodetic on an ellipsoid has no symbolic form here; use numbers, "
            "or a Sphere(R) model for the closed form"
        )
    return ns.blockwise(_geodetic_components, (x, y, z), model)


def _geodetic_components(x, y, z, model: Ellipsoid, ns) -> list:
    lon = ns.atan2(y, x)
    if model.f == 0:
        horizontal = ns.norm(x, y)
        distance = ns.norm(x, y, z)
        if ns.symbolic:
            lat = ns.atan2(z, horizontal)
            return [lat, lon, distance - model.a]
        unit = 1 / model.a  # squares in units of R stay finite to 1e150 R
        x, y, z = x * unit, y * unit, z * unit
        horizontal, distance = ns.norm(x, y), ns.norm(x, y, z)
        lat = ns.atan2(ns.where(distance == 0, 1.0, z), horizontal)  # centre -> north pole
        return [lat, lon, (distance - 1) * model.a]
    lat, h = _geodetic_latitude_height(x, y, z, model, ns)
    return [lat, lon, h]


def _geodetic_latitude_height(x, y, z, model: Ellipsoid, ns):
    """Latitude and height on an oblate ellipsoid (Karney's form of Vermeille's solution).

    Computed in units of ``a``, so that it is scale-invariant: squares stay finite out to
    about 1e150 a (and beyond ``2 a / eps``, where the Earth is a point, only ``hypot`` is
    used), and in float32 the resolvent cubic is scaled by ``r^3`` where it would overflow.
    The rare cases (inside the evolute, on the focal disc, Earth's centre, beyond 2a/eps) are
    handled in guarded branches, so a batch of ordinary points pays for none of them.
    """
    a, e2 = model.a, model.e2
    e2m = (1 - model.f) ** 2  # 1 - e^2
    e4 = e2 * e2
    unit = 1 / a
    x, y, z = x * unit, y * unit, z * unit
    horizontal_sq = x * x + y * y
    horizontal = ns.sqrt(horizontal_sq)
    z_sq = z * z
    p = horizontal_sq
    q = z_sq * e2m
    r = (p + q) * (1 / 6) - e4 / 6
    # the equatorial disc inside the focal circle, centre included; e4 q == 0 (Karney's test)
    # also takes the points whose q is subnormal, where e4 q underflows and k would be 0 / 0
    singular = (e4 * q == 0) & (r <= 0)
    far = horizontal_sq + z_sq > (2 / ns.epsilon(horizontal_sq)) ** 2  # Earth is a point
    special = singular | far
    any_special = ns.any_true(special)
    if any_special:  # placeholders that keep the general formulas finite; replaced below
        p = ns.where(far, 1.0, p)
        q = ns.where(special, 1.0, q)
        r = ns.where(special, (p + q) * (1 / 6) - e4 / 6, r)
    s = (e4 / 4) * p * q  # r^3 s of Karney's notation
    r2 = r * r
    r3 = r * r2
    disc = s * (2 * r3 + s)
    t3 = r3 + s
    t3 = t3 + ns.copysign(ns.sqrt(disc), t3)  # the larger root avoids cancellation
    t = ns.cbrt(t3)
    t_zero = t == 0
    if ns.any_true(t_zero):
        u = r + t + ns.where(t_zero, 0.0, r2 / ns.where(t_zero, 1.0, t))
    else:
        u = r + t + r2 / t
    large = r > 1 / ns.epsilon(r)  # r^3 and disc ~ r^5 overflow float32 from r ~ 1e8
    if ns.any_true(large):  # the same root divided by r^3: t = r cbrt(1 + S + sqrt(S(2 + S)))
        r_large = ns.where(large, r, 1.0)
        ratio = s / r_large / r_large / r_large
        scaled = ns.cbrt(1 + ratio + ns.sqrt(ratio * (2 + ratio)))
        u = ns.where(large, r_large * (1 + scaled + 1 / scaled), u)
        disc = ns.where(large, 1.0, disc)
    inside_evolute = disc < 0
    if ns.any_true(inside_evolute):  # three real roots: take the one without cancellation
        angle = ns.atan2(ns.sqrt(-disc), -(s + r3))
        u = ns.where(inside_evolute, r + 2 * r * ns.cos(angle / 3), u)
    e4q = e4 * q
    v = ns.sqrt(u * u + e4q)
    negative_u = u < 0
    if ns.any_true(negative_u):  # u + v would cancel
        uv = ns.where(negative_u, e4q / ns.where(negative_u, v - u, 1.0), u + v)
    else:
        uv = u + v
    w = ns.maximum(0.0, e2 * (uv - q) / (2 * v))
    k = uv / (ns.sqrt(uv + w * w) + w)
    horizontal_k2 = horizontal / (k + e2)
    lat = ns.atan2(z / k, horizontal_k2)
    along = k * horizontal_k2
    h = (1 - e2m / k) * ns.sqrt(along * along + z_sq)
    if any_special:
        zz = ns.sqrt((e4 - p) / e2m)
        xx = ns.sqrt(p)
        lat_disc = ns.atan2(zz, xx)
        lat_disc = ns.where(z < 0, -lat_disc, lat_disc)
        h_disc = -e2m * ns.norm(xx, zz) / e2
        horizontal_far = ns.hypot(x, y)  # no squares: far points may be beyond 1e150 a
        lat = ns.where(singular, lat_disc, ns.where(far, ns.atan2(z, horizontal_far), lat))
        h = ns.where(singular, h_disc, ns.where(far, ns.hypot(horizontal_far, z), h))
    return lat, h * a


# --- local frames -------------------------------------------------------------------------------


def _local_trig(lat, lon, ns):
    return ns.sin(lat), ns.cos(lat), ns.sin(lon), ns.cos(lon)


def _enu_from_ecef_components(dx, dy, dz, trig):
    sin_lat, cos_lat, sin_lon, cos_lon = trig
    towards = cos_lon * dx + sin_lon * dy  # along the local meridian plane's horizontal
    east = cos_lon * dy - sin_lon * dx
    north = cos_lat * dz - sin_lat * towards
    up = cos_lat * towards + sin_lat * dz
    return east, north, up


def _ecef_from_enu_components(east, north, up, trig):
    sin_lat, cos_lat, sin_lon, cos_lon = trig
    towards = cos_lat * up - sin_lat * north
    return (
        cos_lon * towards - sin_lon * east,
        sin_lon * towards + cos_lon * east,
        sin_lat * up + cos_lat * north,
    )


@accepts(lat=LATITUDE, lon=ANGLE)
@float_route("_enu_from_ecef_entries", inputs=["lat", "lon"], shape=(3, 3))
def C_enu_from_ecef(lat: Any, lon: Any) -> np.ndarray | sp.Matrix:
    """DCM from ECEF to the local east-north-up frame at (lat, lon)::

        [[-sin(lon),          cos(lon),          0       ],
         [-sin(lat)cos(lon), -sin(lat)sin(lon),  cos(lat)],
         [ cos(lat)cos(lon),  cos(lat)sin(lon),  sin(lat)]]

    Equals ``mecvoo.frames.enu(E, lat, lon).dcm(E)``; batched as (3, 3, ...).

    Parameters
    ----------
    lat, lon : float, array or sympy expression
        Geodetic latitude in [-pi/2, pi/2] and longitude of the local frame's origin [rad].

    Returns
    -------
    numpy.ndarray of shape (3, 3, ...) or sympy.Matrix (3x3)
        The DCM [dimensionless]: ``v_enu = C @ v_ecef``.
    """
    return namespace(lat, lon).blockwise_matrix(_enu_from_ecef_entries, (lat, lon))


def _enu_from_ecef_entries(lat, lon, ns) -> list:
    sin_lat, cos_lat, sin_lon, cos_lon = _local_trig(lat, lon, ns)
    return [
        -sin_lon, cos_lon, 0,
        -sin_lat * cos_lon, -sin_lat * sin_lon, cos_lat,
        cos_lat * cos_lon, cos_lat * sin_lon, sin_lat,
    ]  # fmt: skip


@accepts(lat=LATITUDE, lon=ANGLE)
@float_route("_ned_from_ecef_entries", inputs=["lat", "lon"], shape=(3, 3))
def C_ned_from_ecef(lat: Any, lon: Any) -> np.ndarray | sp.Matrix:
    """DCM from ECEF to the local north-east-down frame at (lat, lon)::

        [[-sin(lat)cos(lon), -sin(lat)sin(lon),  cos(lat)],
         [-sin(lon),          cos(lon),          0       ],
         [-cos(lat)cos(lon), -cos(lat)sin(lon), -sin(lat)]]

    Equals ``mecvoo.frames.ned(E, lat, lon).dcm(E)`` and the UnB FGA0045 exam's matrix; batched.

    Parameters
    ----------
    lat, lon : float, array or sympy expression
        Geodetic latitude in [-pi/2, pi/2] and longitude of the local frame's origin [rad].

    Returns
    -------
    numpy.ndarray of shape (3, 3, ...) or sympy.Matrix (3x3)
        The DCM [dimensionless]: ``v_ned = C @ v_ecef``.
    """
    return namespace(lat, lon).blockwise_matrix(_ned_from_ecef_entries, (lat, lon))


def _ned_from_ecef_entries(lat, lon, ns) -> list:
    sin_lat, cos_lat, sin_lon, cos_lon = _local_trig(lat, lon, ns)
    return [
        -sin_lat * cos_lon, -sin_lat * sin_lon, cos_lat,
        -sin_lon, cos_lon, 0,
        -cos_lat * cos_lon, -cos_lat * sin_lon, -sin_lat,
    ]  # fmt: skip


def _relative(r_ecef, lat0, lon0, h0, model, finish):
    """Evaluate ``finish(east, north, up, ns)`` for ECEF points relative to a geodetic origin."""
    x, y, z = r_ecef
    ns = namespace(x, y, z, lat0, lon0, h0, model.a, model.f)
    return ns.blockwise(_relative_kernel, (x, y, z, lat0, lon0, h0), model, finish)


def _relative_kernel(x, y, z, lat0, lon0, h0, model, finish, ns) -> list:
    trig = _local_trig(lat0, lon0, ns)  # shared by the origin and the rotation
    x0, y0, z0 = _ecef_from_trig(trig, h0, model, ns)
    return finish(*_enu_from_ecef_components(x - x0, y - y0, z - z0, trig), ns)


def _enu_order(east, north, up, ns) -> list:
    return [east, north, up]


def _ned_order(east, north, up, ns) -> list:
    return [north, east, -up]


@accepts(r_ecef=POSITION, lat0=LATITUDE, lon0=ANGLE, h0=LENGTH, model=ELLIPSOID)
@float_route(
    "_relative_kernel", inputs=["r_ecef", "lat0", "lon0", "h0"], parameters=["model", "_enu_order"]
)
def ecef_to_enu(
    r_ecef: Any, lat0: Any, lon0: Any, h0: Any, model: Ellipsoid = WGS84
) -> np.ndarray | sp.Matrix:
    """East-north-up position of an ECEF point relative to the origin (lat0, lon0, h0).

    ``r_enu = C_enu_from_ecef(lat0, lon0) @ (r_ecef - geodetic_to_ecef(lat0, lon0, h0))``
    (IOGP GN 7-2, section 4.1.2, topocentric coordinates). Points (3, ...) broadcast against the
    origin's shape.

    Parameters
    ----------
    r_ecef : sequence of 3 components or array of shape (3, ...)
        ECEF position of the point [m].
    lat0, lon0 : float, array or sympy expression
        Geodetic latitude in [-pi/2, pi/2] and longitude of the origin [rad].
    h0 : float, array or sympy expression
        Height of the origin above the ellipsoid [m].
    model : Ellipsoid, default WGS84
        The Earth model (an :class:`Ellipsoid` or a :class:`Sphere`).

    Returns
    -------
    numpy.ndarray of shape (3, ...) or sympy.Matrix (3x1)
        The point's (east, north, up) position relative to the origin [m].
    """
    return _relative(r_ecef, lat0, lon0, h0, model, _enu_order)


@accepts(r_ecef=POSITION, lat0=LATITUDE, lon0=ANGLE, h0=LENGTH, model=ELLIPSOID)
@float_route(
    "_relative_kernel", inputs=["r_ecef", "lat0", "lon0", "h0"], parameters=["model", "_ned_order"]
)
def ecef_to_ned(
    r_ecef: Any, lat0: Any, lon0: Any, h0: Any, model: Ellipsoid = WGS84
) -> np.ndarray | sp.Matrix:
    """North-east-down position of an ECEF point relative to the origin (lat0, lon0, h0):
    ``C_ned_from_ecef(lat0, lon0) @ (r_ecef - r0)``.

    Parameters
    ----------
    r_ecef : sequence of 3 components or array of shape (3, ...)
        ECEF position of the point [m].
    lat0, lon0 : float, array or sympy expression
        Geodetic latitude in [-pi/2, pi/2] and longitude of the origin [rad].
    h0 : float, array or sympy expression
        Height of the origin above the ellipsoid [m].
    model : Ellipsoid, default WGS84
        The Earth model (an :class:`Ellipsoid` or a :class:`Sphere`).

    Returns
    -------
    numpy.ndarray of shape (3, ...) or sympy.Matrix (3x1)
        The point's (north, east, down) position relative to the origin [m].
    """
    return _relative(r_ecef, lat0, lon0, h0, model, _ned_order)


def _absolute_ecef(east, north, up, lat0, lon0, h0, model, ns) -> list:
    trig = _local_trig(lat0, lon0, ns)
    x0, y0, z0 = _ecef_from_trig(trig, h0, model, ns)
    dx, dy, dz = _ecef_from_enu_components(east, north, up, trig)
    return [x0 + dx, y0 + dy, z0 + dz]


def _absolute_from_ned(north, east, down, lat0, lon0, h0, model, ns) -> list:
    return _absolute_ecef(east, north, -down, lat0, lon0, h0, model, ns)


@accepts(r_enu=POSITION, lat0=LATITUDE, lon0=ANGLE, h0=LENGTH, model=ELLIPSOID)
@float_route("_absolute_ecef", inputs=["r_enu", "lat0", "lon0", "h0"], parameters=["model"])
def enu_to_ecef(
    r_enu: Any, lat0: Any, lon0: Any, h0: Any, model: Ellipsoid = WGS84
) -> np.ndarray | sp.Matrix:
    """ECEF position of a point given in east-north-up relative to (lat0, lon0, h0):
    ``r0 + C_enu_from_ecef(lat0, lon0).T @ r_enu``.

    Parameters
    ----------
    r_enu : sequence of 3 components or array of shape (3, ...)
        The point's (east, north, up) position relative to the origin [m].
    lat0, lon0 : float, array or sympy expression
        Geodetic latitude in [-pi/2, pi/2] and longitude of the origin [rad].
    h0 : float, array or sympy expression
        Height of the origin above the ellipsoid [m].
    model : Ellipsoid, default WGS84
        The Earth model (an :class:`Ellipsoid` or a :class:`Sphere`).

    Returns
    -------
    numpy.ndarray of shape (3, ...) or sympy.Matrix (3x1)
        The ECEF position of the point [m].
    """
    east, north, up = r_enu
    ns = namespace(east, north, up, lat0, lon0, h0, model.a, model.f)
    return ns.blockwise(_absolute_ecef, (east, north, up, lat0, lon0, h0), model)


@accepts(r_ned=POSITION, lat0=LATITUDE, lon0=ANGLE, h0=LENGTH, model=ELLIPSOID)
@float_route("_absolute_from_ned", inputs=["r_ned", "lat0", "lon0", "h0"], parameters=["model"])
def ned_to_ecef(
    r_ned: Any, lat0: Any, lon0: Any, h0: Any, model: Ellipsoid = WGS84
) -> np.ndarray | sp.Matrix:
    """ECEF position of a point given in north-east-down relative to (lat0, lon0, h0):
    ``r0 + C_ned_from_ecef(lat0, lon0).T @ r_ned``.

    Parameters
    ----------
    r_ned : sequence of 3 components or array of shape (3, ...)
        The point's (north, east, down) position relative to the origin [m].
    lat0, lon0 : float, array or sympy expression
        Geodetic latitude in [-pi/2, pi/2] and longitude of the origin [rad].
    h0 : float, array or sympy expression
        Height of the origin above the ellipsoid [m].
    model : Ellipsoid, default WGS84
        The Earth model (an :class:`Ellipsoid` or a :class:`Sphere`).

    Returns
    -------
    numpy.ndarray of shape (3, ...) or sympy.Matrix (3x1)
        The ECEF position of the point [m].
    """
    north, east, down = r_ned
    ns = namespace(north, east, down, lat0, lon0, h0, model.a, model.f)
    return ns.blockwise(_absolute_from_ned, (north, east, down, lat0, lon0, h0), model)


@accepts(v_ecef=VECTOR, lat=LATITUDE, lon=ANGLE)
def ecef_to_enu_vector(v_ecef: Any, lat: Any, lon: Any) -> np.ndarray | sp.Matrix:
    """ENU components of an ECEF vector (a velocity, a force): ``C_enu_from_ecef(lat, lon) @ v``.

    Parameters
    ----------
    v_ecef : sequence of 3 components or array of shape (3, ...)
        The vector's ECEF components [any unit].
    lat, lon : float, array or sympy expression
        Geodetic latitude in [-pi/2, pi/2] and longitude of the local frame's origin [rad].

    Returns
    -------
    numpy.ndarray of shape (3, ...) or sympy.Matrix (3x1)
        The vector's ENU components [the unit of ``v_ecef``].
    """
    vx, vy, vz = v_ecef
    return namespace(vx, vy, vz, lat, lon).blockwise(_enu_vector, (vx, vy, vz, lat, lon))


def _enu_vector(vx, vy, vz, lat, lon, ns) -> list:
    return list(_enu_from_ecef_components(vx, vy, vz, _local_trig(lat, lon, ns)))


@accepts(v_ecef=VECTOR, lat=LATITUDE, lon=ANGLE)
def ecef_to_ned_vector(v_ecef: Any, lat: Any, lon: Any) -> np.ndarray | sp.Matrix:
    """NED components of an ECEF vector: ``C_ned_from_ecef(lat, lon) @ v``.

    Parameters
    ----------
    v_ecef : sequence of 3 components or array of shape (3, ...)
        The vector's ECEF components [any unit].
    lat, lon : float, array or sympy expression
        Geodetic latitude in [-pi/2, pi/2] and longitude of the local frame's origin [rad].

    Returns
    -------
    numpy.ndarray of shape (3, ...) or sympy.Matrix (3x1)
        The vector's NED components [the unit of ``v_ecef``].
    """
    vx, vy, vz = v_ecef
    return namespace(vx, vy, vz, lat, lon).blockwise(_ned_vector, (vx, vy, vz, lat, lon))


def _ned_vector(vx, vy, vz, lat, lon, ns) -> list:
    east, north, up = _enu_from_ecef_components(vx, vy, vz, _local_trig(lat, lon, ns))
    return [north, east, -up]


@accepts(v_enu=VECTOR, lat=LATITUDE, lon=ANGLE)
def enu_to_ecef_vector(v_enu: Any, lat: Any, lon: Any) -> np.ndarray | sp.Matrix:
    """ECEF components of an ENU vector: ``C_enu_from_ecef(lat, lon).T @ v``.

    Parameters
    ----------
    v_enu : sequence of 3 components or array of shape (3, ...)
        The vector's ENU components [any unit].
    lat, lon : float, array or sympy expression
        Geodetic latitude in [-pi/2, pi/2] and longitude of the local frame's origin [rad].

    Returns
    -------
    numpy.ndarray of shape (3, ...) or sympy.Matrix (3x1)
        The vector's ECEF components [the unit of ``v_enu``].
    """
    east, north, up = v_enu
    ns = namespace(east, north, up, lat, lon)
    return ns.blockwise(_ecef_from_enu_vector, (east, north, up, lat, lon))


def _ecef_from_enu_vector(east, north, up, lat, lon, ns) -> list:
    return list(_ecef_from_enu_components(east, north, up, _local_trig(lat, lon, ns)))


@accepts(v_ned=VECTOR, lat=LATITUDE, lon=ANGLE)
def ned_to_ecef_vector(v_ned: Any, lat: Any, lon: Any) -> np.ndarray | sp.Matrix:
    """ECEF components of a NED vector: ``C_ned_from_ecef(lat, lon).T @ v``.

    Parameters
    ----------
    v_ned : sequence of 3 components or array of shape (3, ...)
        The vector's NED components [any unit].
    lat, lon : float, array or sympy expression
        Geodetic latitude in [-pi/2, pi/2] and longitude of the local frame's origin [rad].

    Returns
    -------
    numpy.ndarray of shape (3, ...) or sympy.Matrix (3x1)
        The vector's ECEF components [the unit of ``v_ned``].
    """
    north, east, down = v_ned
    ns = namespace(north, east, down, lat, lon)
    return ns.blockwise(_ecef_from_ned_vector, (north, east, down, lat, lon))


def _ecef_from_ned_vector(north, east, down, lat, lon, ns) -> list:
    return list(_ecef_from_enu_components(east, north, -down, _local_trig(lat, lon, ns)))


# --- look angles --------------------------------------------------------------------------------


@accepts(r_target=POSITION, lat0=LATITUDE, lon0=ANGLE, h0=LENGTH, model=ELLIPSOID)
@float_route(
    "_relative_kernel",
    inputs=["r_target", "lat0", "lon0", "h0"],
    parameters=["model", "_aer_components"],
)
def look_angles(
    r_target: Any, lat0: Any, lon0: Any, h0: Any, model: Ellipsoid = WGS84
) -> np.ndarray | sp.Matrix:
    """Azimuth, elevation and slant range of the ECEF target ``r_target`` from (lat0, lon0, h0).

    The target comes first and the observer last, as in :func:`ecef_to_ned`.

    With the target's ENU position ``(e, n, u)`` relative to the observer::

        azimuth   = atan2(e, n)  in [0, 2 pi), clockwise from north
        elevation = atan2(u, sqrt(e^2 + n^2))  in [-pi/2, pi/2], positive up
        range     = sqrt(e^2 + n^2 + u^2)  [m]

    Symbolic inputs are accepted (the azimuth is then ``atan2(e, n)`` without the shift to
    [0, 2 pi)).

    Parameters
    ----------
    r_target : sequence of 3 components or array of shape (3, ...)
        ECEF position of the target [m].
    lat0, lon0 : float, array or sympy expression
        Geodetic latitude in [-pi/2, pi/2] and longitude of the observer [rad].
    h0 : float, array or sympy expression
        Height of the observer above the ellipsoid [m].
    model : Ellipsoid, default WGS84
        The Earth model (an :class:`Ellipsoid` or a :class:`Sphere`).

    Returns
    -------
    numpy.ndarray of shape (3, ...) or sympy.Matrix (3x1)
        (azimuth [rad], elevation [rad], slant range [m]) stacked.
    """
    return _relative(r_target, lat0, lon0, h0, model, _aer_components)


def _aer_components(east, north, up, ns) -> list:
    horizontal = ns.norm(east, north)
    distance = ns.norm(east, north, up)
    azimuth = ns.atan2(east, north)
    if not ns.symbolic:
        two_pi = 2 * ns.pi
        azimuth = ns.where(azimuth < 0, azimuth + two_pi, azimuth)
        azimuth = ns.where(azimuth >= two_pi, 0.0, azimuth)  # -tiny + 2 pi rounds to 2 pi
        # at the zenith (or nadir) the horizontal offset is round-off: the azimuth is 0
        azimuth = ns.where(horizontal <= 8 * ns.epsilon(horizontal) * distance, 0.0, azimuth)
    return [azimuth, ns.atan2(up, horizontal), distance]


@accepts(
    azimuth=ANGLE,
    elevation=ANGLE,
    slant_range=LENGTH,
    lat0=LATITUDE,
    lon0=ANGLE,
    h0=LENGTH,
    model=ELLIPSOID,
)
@float_route(
    "_absolute_from_aer",
    inputs=["azimuth", "elevation", "slant_range", "lat0", "lon0", "h0"],
    parameters=["model"],
)
def aer_to_ecef(
    azimuth: Any,
    elevation: Any,
    slant_range: Any,
    lat0: Any,
    lon0: Any,
    h0: Any,
    model: Ellipsoid = WGS84,
) -> np.ndarray | sp.Matrix:
    """ECEF position of the point at (azimuth, elevation, slant range) from (lat0, lon0, h0):
    the inverse of :func:`look_angles`::

        (e, n, u) = range (cos(el) sin(az), cos(el) cos(az), sin(el))

    Parameters
    ----------
    azimuth : float, array or sympy expression
        Azimuth of the point, clockwise from north [rad].
    elevation : float, array or sympy expression
        Elevation of the point above the observer's horizontal plane, positive up [rad].
    slant_range : float, array or sympy expression
        Distance from the observer to the point [m].
    lat0, lon0 : float, array or sympy expression
        Geodetic latitude in [-pi/2, pi/2] and longitude of the observer [rad].
    h0 : float, array or sympy expression
        Height of the observer above the ellipsoid [m].
    model : Ellipsoid, default WGS84
        The Earth model (an :class:`Ellipsoid` or a :class:`Sphere`).

    Returns
    -------
    numpy.ndarray of shape (3, ...) or sympy.Matrix (3x1)
        The ECEF position of the point [m].
    """
    ns = namespace(azimuth, elevation, slant_range, lat0, lon0, h0, model.a, model.f)
    inputs = (azimuth, elevation, slant_range, lat0, lon0, h0)
    return ns.blockwise(_absolute_from_aer, inputs, model)


def _absolute_from_aer(azimuth, elevation, slant_range, lat0, lon0, h0, model, ns) -> list:
    horizontal = slant_range * ns.cos(elevation)
    east, north = horizontal * ns.sin(azimuth), horizontal * ns.cos(azimuth)
    up = slant_range * ns.sin(elevation)
    return _absolute_ecef(east, north, up, lat0, lon0, h0, model, ns)


# --- Earth rotation -----------------------------------------------------------------------------


def _rotation_rate(model: Ellipsoid):
    if model.omega is None:
        raise ValueError(f"model must have a rotation rate omega, got {model!r} without one")
    return model.omega


@accepts(model=ELLIPSOID)
def earth_rate_ecef(model: Ellipsoid = WGS84) -> np.ndarray | sp.Matrix:
    """Earth's angular velocity relative to inertial space in ECEF components, ``[0, 0, w]``.

    ``w = model.omega`` (WGS84: 7.292115e-5 rad/s); give the model a symbolic ``omega``
    (``Sphere(R, omega=Symbol("omega_e"))``) to derive.

    Parameters
    ----------
    model : Ellipsoid, default WGS84
        The Earth model; its rotation rate ``omega`` [rad/s] must be set.

    Returns
    -------
    numpy.ndarray of shape (3,) or sympy.Matrix (3x1)
        The angular velocity in ECEF components [rad/s].
    """
    omega = _rotation_rate(model)
    return namespace(omega).vector([0, 0, omega])


@accepts(lat=LATITUDE, model=ELLIPSOID)
def earth_rate_ned(lat: Any, model: Ellipsoid = WGS84) -> np.ndarray | sp.Matrix:
    """Earth's angular velocity in NED at latitude ``lat``, ``[w cos(lat), 0, -w sin(lat)]``.

    Parameters
    ----------
    lat : float, array or sympy expression
        Geodetic latitude in [-pi/2, pi/2] [rad].
    model : Ellipsoid, default WGS84
        The Earth model; its rotation rate ``omega`` [rad/s] must be set.

    Returns
    -------
    numpy.ndarray of shape (3, ...) or sympy.Matrix (3x1)
        The angular velocity in NED components [rad/s].
    """
    omega = _rotation_rate(model)
    ns = namespace(omega, lat)
    north = omega * ns.cos(lat)
    return ns.vector([north, 0 * north, -omega * ns.sin(lat)])


@accepts(lat=LATITUDE, model=ELLIPSOID)
def earth_rate_enu(lat: Any, model: Ellipsoid = WGS84) -> np.ndarray | sp.Matrix:
    """Earth's angular velocity in ENU axes at latitude ``lat``: ``[0, w cos(lat), w sin(lat)]``.

    Parameters
    ----------
    lat : float, array or sympy expression
        Geodetic latitude in [-pi/2, pi/2] [rad].
    model : Ellipsoid, default WGS84
        The Earth model; its rotation rate ``omega`` [rad/s] must be set.

    Returns
    -------
    numpy.ndarray of shape (3, ...) or sympy.Matrix (3x1)
        The angular velocity in ENU components [rad/s].
    """
    omega = _rotation_rate(model)
    ns = namespace(omega, lat)
    north = omega * ns.cos(lat)
    return ns.vector([0 * north, north, omega * ns.sin(lat)])


@accepts(theta=ANGLE)
def C_ecef_from_eci(theta: Any) -> np.ndarray | sp.Matrix:
    """DCM from an Earth-centred inertial frame to ECEF for the Earth rotation angle ``theta``
    (ECI z along the rotation axis; ECI x at ECEF x when theta = 0): ``rot_z(theta)``.

    Parameters
    ----------
    theta : float, array or sympy expression
        Earth rotation angle [rad] (:func:`earth_rotation_angle`).

    Returns
    -------
    numpy.ndarray of shape (3, 3, ...) or sympy.Matrix (3x3)
        The DCM [dimensionless]: ``v_ecef = C @ v_eci``.
    """
    return rot_z(theta)


@accepts(theta=ANGLE)
def C_eci_from_ecef(theta: Any) -> np.ndarray | sp.Matrix:
    """DCM from ECEF to ECI: ``rot_z(-theta)``, the transpose of :func:`C_ecef_from_eci`.

    Parameters
    ----------
    theta : float, array or sympy expression
        Earth rotation angle [rad] (:func:`earth_rotation_angle`).

    Returns
    -------
    numpy.ndarray of shape (3, 3, ...) or sympy.Matrix (3x3)
        The DCM [dimensionless]: ``v_eci = C @ v_ecef``.
    """
    return rot_z(-theta)


@accepts(jd_ut1=REAL)
def earth_rotation_angle(jd_ut1: Any) -> float | np.ndarray | sp.Expr:
    """Earth rotation angle [rad, in [0, 2 pi)] at the UT1 Julian date ``jd_ut1``.

    ``theta = 2 pi (0.7790572732640 + 1.00273781191135448 (JD_UT1 - 2451545.0))``
    (IERS Conventions 2010, eq. 5.15), evaluated as fraction of day plus fraction of turn so
    that large dates keep their precision. Use ``jd_ut1 = 2451545.0 + t / 86400`` for a time ``t``
    in seconds since J2000.0 (UT1). The angle is computed in float64 whatever the input
    (a float32 date is only good to a quarter of a day), then rounded to a float32 input's type.

    Parameters
    ----------
    jd_ut1 : float, array or sympy expression
        Julian date in the UT1 time scale [day].

    Returns
    -------
    float, numpy.ndarray or sympy expression
        The Earth rotation angle [rad], in [0, 2 pi) for numbers.
    """
    ns = namespace(jd_ut1)
    if ns.symbolic:
        return (
            2
            * ns.pi
            * (sp.Float("0.7790572732640") + sp.Float("1.00273781191135448") * (jd_ut1 - 2451545))
        )
    days = np.asarray(jd_ut1, dtype=float) - 2451545.0  # float64: dates need its 16 digits
    turns = np.mod(days, 1.0) + 0.7790572732640 + 0.00273781191135448 * days
    angle = 2 * np.pi * np.mod(turns, 1.0)
    if not isinstance(jd_ut1, (np.ndarray, np.generic)):
        return float(angle) if np.ndim(angle) == 0 else angle
    return angle.astype(np.result_type(jd_ut1, np.float32))[()]
