"""Rotations: elementary rotations, Euler sequences, quaternions and axis-angle.

Every function here takes Python floats, numpy arrays (batched, components first) or sympy
expressions and returns the same kind of result: a numpy array for numbers (shape ``(3, 3, ...)``
for a batch of DCMs, ``(4, ...)`` for quaternions, ``(3, ...)`` for Euler angles and axes) and a
``sympy.Matrix`` for symbols.

Rotation conventions
--------------------
* **Passive DCMs.** A direction cosine matrix ``C`` maps components in the reference frame to
  components in the rotated frame: ``v_b = C @ v_n``. For a frame ``B`` obtained from ``N``,
  ``C`` equals sympy's ``B.dcm(N)``. Chains read right to left:
  ``C_c_from_a = C_c_from_b @ C_b_from_a``.
* **Euler angles** are body-fixed (intrinsic) sequences named by their axes: ``"zyx"`` rotates
  about z by ``angles[0]``, then about the new y by ``angles[1]``, then about the newest x by
  ``angles[2]``, so ``dcm_from_euler((psi, theta, phi), "zyx")`` is
  ``rot_x(phi) @ rot_y(theta) @ rot_z(psi)``.
  ``seq`` may also be written ``"ZYX"`` or ``"321"`` (as in sympy). All 12 sequences are supported:
  six Tait-Bryan (three distinct axes; middle angle in [-pi/2, pi/2]) and six proper Euler
  (first axis repeated; middle angle in [0, pi]). First and third angles are in [-pi, pi].
* **Gimbal lock.** When the middle angle is within about 2e-13 rad of its singular value
  (±pi/2 for Tait-Bryan, 0 or pi for proper Euler) only the sum or the difference of the first and
  third angles is defined. mecvoo then returns the third angle as exactly 0 and puts the whole
  rotation into the first angle. Away from that band no branch is taken, and the angles
  reproduce the DCM to round-off however close to the singularity they are.
* **Quaternions are scalar first**, ``q = [q0, q1, q2, q3] = [cos(a/2), sin(a/2) * n]`` for a
  frame rotated by ``a`` about the unit axis ``n``. ``dcm_from_quat`` gives the passive DCM
  (sympy's ``orient_quaternion``, MATLAB's ``quat2dcm``). The product is Hamilton's, and
  ``dcm_from_quat(quat_multiply(p, q)) == dcm_from_quat(q) @ dcm_from_quat(p)``: the attitude of
  C relative to A is ``q_ca = quat_multiply(q_ba, q_cb)``.

Relation to ``scipy.spatial.transform.Rotation``: scipy's rotations are active and its
quaternions scalar last. For ``r = Rotation.from_euler("ZYX", angles)`` (upper case: intrinsic),
``dcm_from_euler(angles, "zyx") == r.as_matrix().T`` and ``quat_from_euler(angles, "zyx")`` equals
``r.as_quat(scalar_first=True)`` up to sign.

References
----------
.. [1] J. Diebel, "Representing Attitude: Euler Angles, Unit Quaternions, and Rotation
   Vectors", Stanford University, 2006.
.. [2] F. L. Markley, "Unit Quaternion from Rotation Matrix", Journal of Guidance, Control,
   and Dynamics 31(2), 440-442, 2008.
.. [3] E. Bernardes and S. Viollet, "Quaternion to Euler angles conversion: A direct, general
   and computationally efficient method", PLoS ONE 17(11): e0276302, 2022.
"""

from __future__ import annotations

from functools import lru_cache
from typing import TYPE_CHECKING, Any, NamedTuple

from mecvoo._backend import (
    ANGLE,
    REAL,
    ROTATION_MATRIX,
    Components,
    Custom,
    accepts,
    matrix_entries,
    namespace,
)
from mecvoo._fast_kernels import float_route

if TYPE_CHECKING:
    import numpy as np
    import sympy as sp

__all__ = [
    "EULER_SEQUENCES",
    "axis_angle_from_dcm",
    "axis_angle_from_quat",
    "dcm_from_axis_angle",
    "dcm_from_euler",
    "dcm_from_quat",
    "euler_from_dcm",
    "euler_from_quat",
    "pointing_angles",
    "quat_conjugate",
    "quat_from_axis_angle",
    "quat_from_dcm",
    "quat_from_euler",
    "quat_multiply",
    "quat_normalize",
    "quat_rotate",
    "rot_x",
    "rot_y",
    "rot_z",
]

#: The 12 body-fixed Euler sequences: 6 Tait-Bryan, then 6 proper Euler.
EULER_SEQUENCES = (
    "xyz", "yzx", "zxy", "xzy", "zyx", "yxz",
    "xyx", "xzx", "yxy", "yzy", "zxz", "zyz",
)  # fmt: skip

#: Half-angle sine below which (relative to the quaternion norm) an Euler sequence is locked.
GIMBAL_LOCK_TOLERANCE = 1e-13


class _Sequence(NamedTuple):
    """An Euler sequence as a signed permutation of a canonical one ("xyz" or "xyx").

    ``axes[m]`` is the frame axis that canonical axis ``m`` maps to, with sign ``signs[m]``
    (``signs = (1, 1, parity)``), so that the permutation is a proper rotation ``P`` and
    ``C_seq(a) = P C_canonical(b) P^T`` with ``b = (a1, a2, parity * a3)`` for Tait-Bryan and
    ``b = a`` for proper sequences.
    """

    axes: tuple[int, int, int]
    signs: tuple[int, int, int]
    proper: bool
    #: for each DCM entry in row-major order: (canonical row, canonical column, negate)
    layout: tuple[tuple[int, int, bool], ...]


@lru_cache(maxsize=64)
def _sequence(seq: str) -> _Sequence:
    if not isinstance(seq, str):
        raise TypeError(f"seq must be a string such as 'zyx' or '321', got {seq!r}")
    letters = seq.lower().replace("-", "").translate(str.maketrans("123", "xyz"))
    if (
        len(letters) != 3
        or set(letters) - set("xyz")
        or letters[0] == letters[1]
        or (letters[1] == letters[2])
    ):
        raise ValueError(
            f"seq must name one of the 12 Euler sequences {', '.join(EULER_SEQUENCES)} "
            f"(or the same with digits, e.g. '321'), got {seq!r}"
        )
    first, second, third = ("xyz".index(letter) for letter in letters)
    proper = first == third
    last = 3 - first - second
    parity = 1 if (second - first) % 3 == 1 else -1
    axes, signs = (first, second, last), (1, 1, parity)
    canonical = [axes.index(axis) for axis in range(3)]
    layout = tuple(
        (canonical[row], canonical[col], signs[canonical[row]] * signs[canonical[col]] < 0)
        for row in range(3)
        for col in range(3)
    )
    return _Sequence(axes, signs, proper, layout)


def _sequence_argument(seq: Any, name: str) -> _Sequence:
    if isinstance(seq, _Sequence):
        return seq
    if not isinstance(seq, str):
        raise TypeError(f"{name} must be a string such as 'zyx' or '321', got {seq!r}")
    return _sequence(seq)


# --- parameter kinds ---------------------------------------------------------------------------

#: An Euler sequence name ("zyx", "ZYX", "321", ...); the function receives its layout.
SEQUENCE = Custom(_sequence_argument, "one of the 12 Euler sequences such as 'zyx'", "zyx")
EULER_ANGLES = Components(3, "three Euler angles in radians", ANGLE)
QUATERNION = Components(4, "a non-zero quaternion (scalar first)", REAL, nonzero=True,
                        example=(0.9, 0.1, -0.3, 0.2))  # fmt: skip
VECTOR = Components(3, "a vector of 3 components")
AXIS = Components(3, "a non-zero rotation axis", nonzero=True, example=(0.0, 0.6, 0.8))


# --- elementary rotations --------------------------------------------------------------------


def _elementary(axis: int, angle: Any):
    ns = namespace(angle)
    c, s = ns.cos(angle), ns.sin(angle)
    rows = [[0, 0, 0], [0, 0, 0], [0, 0, 0]]
    rows[axis][axis] = 1
    after, last = (axis + 1) % 3, (axis + 2) % 3
    rows[after][after], rows[after][last] = c, s
    rows[last][after], rows[last][last] = -s, c
    return ns.matrix(rows)


@accepts(angle=ANGLE)
def rot_x(angle: Any) -> np.ndarray | sp.Matrix:
    """Passive rotation about x by ``angle`` [rad]: ``[[1, 0, 0], [0, c, s], [0, -s, c]]``.

    Equal to ``sympy.rot_axis1(angle)``; an angle array of shape ``S`` gives shape ``(3, 3, *S)``.

    Parameters
    ----------
    angle : float, array or sympy expression
        Angle [rad] by which the frame turns about its x axis (right-handed).

    Returns
    -------
    numpy.ndarray of shape (3, 3, ...) or sympy.Matrix (3x3)
        The direction cosine matrix [dimensionless]: ``v_turned = C @ v``.
    """
    return _elementary(0, angle)


@accepts(angle=ANGLE)
def rot_y(angle: Any) -> np.ndarray | sp.Matrix:
    """Passive rotation about y by ``angle`` [rad]: ``[[c, 0, -s], [0, 1, 0], [s, 0, c]]``.

    Equal to ``sympy.rot_axis2(angle)``.

    Parameters
    ----------
    angle : float, array or sympy expression
        Angle [rad] by which the frame turns about its y axis (right-handed).

    Returns
    -------
    numpy.ndarray of shape (3, 3, ...) or sympy.Matrix (3x3)
        The direction cosine matrix [dimensionless]: ``v_turned = C @ v``.
    """
    return _elementary(1, angle)


@accepts(angle=ANGLE)
def rot_z(angle: Any) -> np.ndarray | sp.Matrix:
    """Passive rotation about z by ``angle`` [rad]: ``[[c, s, 0], [-s, c, 0], [0, 0, 1]]``.

    Equal to ``sympy.rot_axis3(angle)``.

    Parameters
    ----------
    angle : float, array or sympy expression
        Angle [rad] by which the frame turns about its z axis (right-handed).

    Returns
    -------
    numpy.ndarray of shape (3, 3, ...) or sympy.Matrix (3x3)
        The direction cosine matrix [dimensionless]: ``v_turned = C @ v``.
    """
    return _elementary(2, angle)


# --- Euler angles <-> DCM --------------------------------------------------------------------


def _permuted(order: _Sequence, canonical: list[list[Any]]) -> list:
    """The entries of C row by row: canonical K[r][c] at C[axes[r]][axes[c]], with the sign
    signs[r] * signs[c]."""
    return [-canonical[r][c] if negate else canonical[r][c] for r, c, negate in order.layout]


def _canonical_entries(order: _Sequence, entries) -> list[list[Any]]:
    """Inverse of :func:`_permuted`: K[r][c] = signs[r] * signs[c] * C[axes[r]][axes[c]]."""
    axes, signs = order.axes, order.signs
    return [
        [
            entries[axes[r]][axes[c]] if signs[r] * signs[c] > 0 else -entries[axes[r]][axes[c]]
            for c in range(3)
        ]
        for r in range(3)
    ]


@accepts(angles=EULER_ANGLES, seq=SEQUENCE)
@float_route("_dcm_entries_from_euler", inputs=["angles"], parameters=["seq"], shape=(3, 3))
def dcm_from_euler(angles: Any, seq: str = "zyx") -> np.ndarray | sp.Matrix:
    """Direction cosine matrix of a body-fixed Euler sequence.

    For ``seq = "ijk"`` and ``angles = (a1, a2, a3)``::

        C = R_k(a3) @ R_j(a2) @ R_i(a1)        # v_body = C @ v_reference

    with the passive elementary rotations :func:`rot_x`, :func:`rot_y`, :func:`rot_z`; for
    ``"zyx"`` and ``(psi, theta, phi)`` this is the aerospace 3-2-1 attitude matrix
    ``C_b_from_n`` and equals sympy's ``B.dcm(N)`` after ``B.orient_body_fixed(N, angles, "zyx")``.
    MATLAB: ``angle2dcm(a1, a2, a3, "ZYX")``;
    scipy: ``Rotation.from_euler("ZYX", angles).as_matrix().T`` (scipy's matrices are active).

    Parameters
    ----------
    angles : sequence of 3 angles [rad], or array of shape (3, ...)
        Floats, arrays (broadcast together) or sympy expressions.
    seq : str
        One of the 12 sequences in :data:`EULER_SEQUENCES` (``"ZYX"`` and ``"321"`` also accepted).

    Returns
    -------
    numpy.ndarray of shape (3, 3, ...) or sympy.Matrix (3x3)
        The direction cosine matrix [dimensionless]: ``v_body = C @ v_reference``.
    """
    a1, a2, a3 = angles
    ns = namespace(a1, a2, a3)
    return ns.blockwise_matrix(_dcm_entries_from_euler, angles, seq)


def _dcm_entries_from_euler(a1, a2, a3, order: _Sequence, ns) -> list:
    s1, c1, s2, c2 = ns.sin(a1), ns.cos(a1), ns.sin(a2), ns.cos(a2)
    s3, c3 = ns.sin(a3), ns.cos(a3)
    if order.proper:  # canonical x-y-x: R_x(a3) R_y(a2) R_x(a1)
        canonical = [
            [c2, s1 * s2, -c1 * s2],
            [s2 * s3, c1 * c3 - s1 * c2 * s3, s1 * c3 + c1 * c2 * s3],
            [s2 * c3, -s1 * c2 * c3 - c1 * s3, c1 * c2 * c3 - s1 * s3],
        ]
    else:  # canonical x-y-z: R_z(b3) R_y(a2) R_x(a1), b3 = parity * a3
        if order.signs[2] < 0:
            s3 = -s3
        canonical = [
            [c2 * c3, s1 * s2 * c3 + c1 * s3, s1 * s3 - c1 * s2 * c3],
            [-c2 * s3, c1 * c3 - s1 * s2 * s3, s1 * c3 + c1 * s2 * s3],
            [s2, -s1 * c2, c1 * c2],
        ]
    return _permuted(order, canonical)


@accepts(C=ROTATION_MATRIX, seq=SEQUENCE)
def euler_from_dcm(C: Any, seq: str = "zyx") -> np.ndarray | sp.Matrix:
    """Euler angles of a direction cosine matrix: the inverse of :func:`dcm_from_euler`.

    Numeric input goes through the quaternion (:func:`quat_from_dcm`, then
    :func:`euler_from_quat`), which is accurate to round-off for every rotation, including
    those close to gimbal lock (see the module notes for the angle ranges and the lock rule).
    Symbolic input gives the textbook closed form; for ``"zyx"``::

        psi = atan2(C[0, 1], C[0, 0]),  theta = -asin(C[0, 2]),  phi = atan2(C[1, 2], C[2, 2])

    (valid away from gimbal lock; a symbolic formula cannot branch).

    Parameters
    ----------
    C : array of shape (3, 3, ...) or 3x3 sympy.Matrix
        Direction cosine matrix [dimensionless], ``v_body = C @ v_reference``.
    seq : str
        One of the 12 sequences in :data:`EULER_SEQUENCES`.

    Returns
    -------
    numpy.ndarray of shape (3, ...) or sympy.Matrix (3x1)
        The angles (a1, a2, a3) [rad].
    """
    order = seq
    entries = matrix_entries(C, "C")
    ns = namespace(*entries[0], *entries[1], *entries[2])
    if not ns.symbolic:
        return ns.blockwise(_euler_from_dcm_entries, _flat(entries), order)
    K = _canonical_entries(order, entries)
    if order.proper:
        b1, b2, b3 = ns.atan2(K[0][1], -K[0][2]), ns.acos(K[0][0]), ns.atan2(K[1][0], K[2][0])
    else:
        # the third angle is parity * atan2(-K10, K00); the sign goes into atan2's odd argument
        third_sin = -K[1][0] if order.signs[2] > 0 else K[1][0]
        b1, b2, b3 = ns.atan2(-K[2][1], K[2][2]), ns.asin(K[2][0]), ns.atan2(third_sin, K[0][0])
    return ns.vector([b1, b2, b3])


def _euler_from_dcm_entries(c00, c01, c02, c10, c11, c12, c20, c21, c22, order, ns) -> list:
    entries = [[c00, c01, c02], [c10, c11, c12], [c20, c21, c22]]
    return _euler_from_quat_parts(_quat_from_entries(entries, ns), order, ns)


# --- quaternions -----------------------------------------------------------------------------


def _unit(parts, ns):
    """Normalise a numeric quaternion (symbolic ones are taken as unit quaternions)."""
    if ns.symbolic:
        return parts
    if ns.name != "math":  # math.hypot scales by itself
        parts = _rescaled(parts, ns)
    norm = ns.norm(*parts)
    return tuple(part / norm for part in parts)


#: Sums of squares stay normal floats between these (float64 and float32 alike).
_SAFE_SQUARES = (1e-30, 1e30)


def _rescaled(parts, ns):
    """Numeric arrays ``parts`` divided by their largest magnitude where their squares would
    underflow or overflow (a quaternion of norm 1e200 or 1e-170); unchanged elsewhere. (Python
    floats need none of this: ``math.hypot`` scales by itself.)"""
    if ns.name == "math":
        return parts
    low, high = _SAFE_SQUARES
    square = sum(part * part for part in parts)
    unsafe = ~((square > low) & (square < high))
    if not ns.any_true(unsafe):
        return parts
    largest = abs(parts[0])
    for part in parts[1:]:
        largest = ns.maximum(largest, abs(part))
    scale = ns.where(unsafe & (largest > 0), largest, 1.0)
    return tuple(part / scale for part in parts)


@accepts(angles=EULER_ANGLES, seq=SEQUENCE)
@float_route("_quat_from_euler_parts", inputs=["angles"], parameters=["seq"])
def quat_from_euler(angles: Any, seq: str = "zyx") -> np.ndarray | sp.Matrix:
    """Quaternion (scalar first) of a body-fixed Euler sequence.

    ``q = q_i(a1) * q_j(a2) * q_k(a3)`` (Hamilton products of the single-axis quaternions
    ``q_m(a) = [cos(a/2), sin(a/2) e_m]``), so that
    ``dcm_from_quat(q) == dcm_from_euler(angles, seq)``.
    For ``"zyx"`` and ``(psi, theta, phi)``, ``q0 = cos(psi/2)cos(theta/2)cos(phi/2) +
    sin(psi/2)sin(theta/2)sin(phi/2)`` and so on (MATLAB ``angle2quat``). The sign is the natural
    one of that product (q0 may be negative for large angles).

    Parameters
    ----------
    angles : sequence of 3 angles [rad], or array of shape (3, ...)
        The Euler angles (a1, a2, a3): floats, arrays (broadcast together) or sympy expressions.
    seq : str
        One of the 12 sequences in :data:`EULER_SEQUENCES` (``"ZYX"`` and ``"321"`` also accepted).

    Returns
    -------
    numpy.ndarray of shape (4, ...) or sympy.Matrix (4x1)
        The unit quaternion [dimensionless], scalar first.
    """
    ns = namespace(*angles)
    return ns.blockwise(_quat_from_euler_parts, angles, seq)


def _quat_from_euler_parts(a1, a2, a3, order: _Sequence, ns) -> list:
    s1, c1, s2, c2 = ns.sin(a1 / 2), ns.cos(a1 / 2), ns.sin(a2 / 2), ns.cos(a2 / 2)
    s3, c3 = ns.sin(a3 / 2), ns.cos(a3 / 2)
    if order.proper:  # q_x(a1) q_y(a2) q_x(a3)
        w, x = c2 * (c1 * c3 - s1 * s3), c2 * (s1 * c3 + c1 * s3)
        y, z = s2 * (c1 * c3 + s1 * s3), s2 * (s1 * c3 - c1 * s3)
    else:  # q_x(a1) q_y(a2) q_z(b3)
        if order.signs[2] < 0:
            s3 = -s3
        w = c1 * c2 * c3 - s1 * s2 * s3
        x = s1 * c2 * c3 + c1 * s2 * s3
        y = c1 * s2 * c3 - s1 * c2 * s3
        z = c1 * c2 * s3 + s1 * s2 * c3
    vector = [0, 0, 0]
    for value, axis, sign in zip((x, y, z), order.axes, order.signs, strict=True):
        vector[axis] = value if sign > 0 else -value
    return [w, *vector]


def _wrap(angle, ns):
    """Bring an angle in [-2 pi, 2 pi] into [-pi, pi]."""
    two_pi = 2 * ns.pi
    return ns.where(angle > ns.pi, angle - two_pi, ns.where(angle < -ns.pi, angle + two_pi, angle))


@accepts(q=QUATERNION, seq=SEQUENCE)
@float_route("_euler_from_quat_kernel", inputs=["q"], parameters=["seq"])
def euler_from_quat(q: Any, seq: str = "zyx") -> np.ndarray | sp.Matrix:
    """Euler angles of a quaternion (scalar first): the inverse of :func:`quat_from_euler`.

    Numeric input uses the half-angle sum/difference method of Bernardes and Viollet (2022):
    in the canonical sequence the quaternion is ``[S cos(s), S sin(s), D cos(d), D sin(d)]`` with
    ``s = (a1 + a3)/2`` and ``d = (a1 - a3)/2`` (after a 45-degree change of variables for
    Tait-Bryan sequences), so ``a2`` comes from ``atan2(D, S)`` and ``a1, a3 = s + d, s - d``.
    No element is ever divided by a vanishing cosine, which keeps the result exact near gimbal
    lock. The quaternion need not be normalised. Symbolic input gives the closed form of
    :func:`euler_from_dcm` applied to :func:`dcm_from_quat`.

    Parameters
    ----------
    q : sequence of 4 components or array of shape (4, ...)
        Non-zero quaternion [dimensionless], scalar first; any norm.
    seq : str
        One of the 12 sequences in :data:`EULER_SEQUENCES`.

    Returns
    -------
    numpy.ndarray of shape (3, ...) or sympy.Matrix (3x1)
        The angles (a1, a2, a3) [rad].
    """
    ns = namespace(*q)
    if ns.symbolic:
        return euler_from_dcm(dcm_from_quat(q), seq)
    return ns.blockwise(_euler_from_quat_kernel, q, seq)


def _euler_from_quat_kernel(q0, q1, q2, q3, order: _Sequence, ns) -> list:
    return _euler_from_quat_parts(_rescaled((q0, q1, q2, q3), ns), order, ns)


def _euler_from_quat_parts(parts, order: _Sequence, ns) -> list:
    q0, *vector = parts
    i, j, k = order.axes
    w, x, y = q0, vector[i], vector[j]
    z = vector[k] if order.signs[2] > 0 else -vector[k]
    if order.proper:
        sum_cos, sum_sin, diff_cos, diff_sin = w, x, y, z
    else:
        sum_cos, sum_sin, diff_cos, diff_sin = w + y, x + z, w - y, x - z
    sum_norm, diff_norm = ns.norm(sum_cos, sum_sin), ns.norm(diff_cos, diff_sin)
    if order.proper:
        middle = 2 * ns.atan2(diff_norm, sum_norm)
    else:
        middle = 2 * ns.atan2(sum_norm, diff_norm) - ns.pi / 2
    tolerance = GIMBAL_LOCK_TOLERANCE * ns.norm(sum_norm, diff_norm)
    half_sum = ns.atan2(sum_sin, sum_cos)
    half_diff = ns.where(diff_norm > tolerance, ns.atan2(diff_sin, diff_cos), half_sum)
    half_sum = ns.where(sum_norm > tolerance, half_sum, half_diff)  # locked: third angle is 0
    first = _wrap(half_sum + half_diff, ns)
    third = _wrap(half_sum - half_diff, ns)
    if order.signs[2] < 0 and not order.proper:
        third = -third
    return [first, middle, third]


@accepts(C=ROTATION_MATRIX)
def quat_from_dcm(C: Any) -> np.ndarray | sp.Matrix:
    """Unit quaternion (scalar first, ``q0 >= 0``) of a direction cosine matrix.

    Markley's method [2]_: of the four vectors ``4 q_m q`` that can be read off ``C`` (for
    ``m = 0``: ``[1 + tr C, C12 - C21, C20 - C02, C01 - C10]``), the one with the largest
    ``q_m^2`` is normalised, so the result is accurate to round-off for every rotation
    (including 180-degree ones) and is the nearest unit quaternion for slightly
    non-orthogonal input. For a 180-degree rotation (``q0 = 0``) the sign is the one of that
    branch. Symbolic input gives the ``m = 0`` branch, ``q0 = sqrt(1 + tr C)/2``,
    ``q_i = (C_jk - C_kj)/(4 q0)``, valid where ``q0 != 0``.

    Parameters
    ----------
    C : array of shape (3, 3, ...) or 3x3 sympy.Matrix
        Direction cosine matrix [dimensionless], ``v_body = C @ v_reference``.

    Returns
    -------
    numpy.ndarray of shape (4, ...) or sympy.Matrix (4x1)
        The unit quaternion [dimensionless], scalar first.
    """
    entries = matrix_entries(C, "C")
    ns = namespace(*entries[0], *entries[1], *entries[2])
    return ns.blockwise(_quat_from_dcm_entries, _flat(entries))


def _flat(entries) -> list:
    return [*entries[0], *entries[1], *entries[2]]


def _quat_from_dcm_entries(c00, c01, c02, c10, c11, c12, c20, c21, c22, ns) -> list:
    return _quat_from_entries([[c00, c01, c02], [c10, c11, c12], [c20, c21, c22]], ns)


def _quat_from_entries(entries, ns) -> list:
    (c00, c01, c02), (c10, c11, c12), (c20, c21, c22) = entries
    trace = c00 + c11 + c22
    d1, d2, d3 = c12 - c21, c20 - c02, c01 - c10
    if ns.symbolic:
        q0 = ns.sqrt(1 + trace) / 2
        return [q0, d1 / (4 * q0), d2 / (4 * q0), d3 / (4 * q0)]
    s1, s2, s3 = c01 + c10, c02 + c20, c12 + c21
    keys = [1 + trace, 1 + 2 * c00 - trace, 1 + 2 * c11 - trace, 1 + 2 * c22 - trace]
    candidates = [
        (keys[0], d1, d2, d3),
        (d1, keys[1], s1, s2),
        (d2, s1, keys[2], s3),
        (d3, s2, s3, keys[3]),
    ]
    v0, v1, v2, v3 = ns.select_max(keys, candidates)
    norm = ns.norm(v0, v1, v2, v3)
    scale = 1 / norm
    scale = ns.where(v0 < 0, -scale, scale)  # q0 >= 0; keeps the input's float type
    return [v0 * scale, v1 * scale, v2 * scale, v3 * scale]


@accepts(q=QUATERNION)
@float_route("_dcm_entries_from_quat", inputs=["q"], shape=(3, 3))
def dcm_from_quat(q: Any) -> np.ndarray | sp.Matrix:
    """Direction cosine matrix (passive) of a quaternion (scalar first).

    ::

        C = [[q0²+q1²-q2²-q3², 2(q1q2+q0q3),    2(q1q3-q0q2)],
             [2(q1q2-q0q3),    q0²-q1²+q2²-q3², 2(q2q3+q0q1)],
             [2(q1q3+q0q2),    2(q2q3-q0q1),    q0²-q1²-q2²+q3²]]

    equal to sympy's ``B.dcm(N)`` after ``B.orient_quaternion(N, q)`` and to MATLAB's
    ``quat2dcm``. Numeric quaternions are normalised first (so ``C`` is always a rotation);
    symbolic ones are taken as unit quaternions.

    Parameters
    ----------
    q : sequence of 4 components or array of shape (4, ...)
        Non-zero quaternion [dimensionless], scalar first.

    Returns
    -------
    numpy.ndarray of shape (3, 3, ...) or sympy.Matrix (3x3)
        The direction cosine matrix [dimensionless]: ``v_body = C @ v_reference``.
    """
    ns = namespace(*q)
    return ns.blockwise_matrix(_dcm_entries_from_quat, q)


def _dcm_entries_from_quat(q0, q1, q2, q3, ns) -> list:
    q0, q1, q2, q3 = _unit((q0, q1, q2, q3), ns)
    w0, w1, w2, w3 = q0 * q0, q1 * q1, q2 * q2, q3 * q3
    return [
        w0 + w1 - w2 - w3, 2 * (q1 * q2 + q0 * q3), 2 * (q1 * q3 - q0 * q2),
        2 * (q1 * q2 - q0 * q3), w0 - w1 + w2 - w3, 2 * (q2 * q3 + q0 * q1),
        2 * (q1 * q3 + q0 * q2), 2 * (q2 * q3 - q0 * q1), w0 - w1 - w2 + w3,
    ]  # fmt: skip


@accepts(p=QUATERNION, q=QUATERNION)
def quat_multiply(p: Any, q: Any) -> np.ndarray | sp.Matrix:
    """Hamilton product ``p * q`` of two quaternions (scalar first).

    ``dcm_from_quat(quat_multiply(p, q)) == dcm_from_quat(q) @ dcm_from_quat(p)``: with
    ``p = q_b_from_a`` and ``q = q_c_from_b`` the product is ``q_c_from_a``
    (MATLAB ``quatmultiply``).

    Parameters
    ----------
    p, q : sequence of 4 components or array of shape (4, ...)
        Non-zero quaternions [dimensionless], scalar first; batches broadcast together.

    Returns
    -------
    numpy.ndarray of shape (4, ...) or sympy.Matrix (4x1)
        The product [dimensionless], scalar first (not normalised).
    """
    return namespace(*p, *q).vector(_hamilton_product(p, q))


def _hamilton_product(p, q) -> list:
    """The components of the Hamilton product ``p * q`` (scalar first)."""
    p0, p1, p2, p3 = p
    q0, q1, q2, q3 = q
    return [
        p0 * q0 - p1 * q1 - p2 * q2 - p3 * q3,
        p0 * q1 + p1 * q0 + p2 * q3 - p3 * q2,
        p0 * q2 - p1 * q3 + p2 * q0 + p3 * q1,
        p0 * q3 + p1 * q2 - p2 * q1 + p3 * q0,
    ]


@accepts(q=QUATERNION)
def quat_conjugate(q: Any) -> np.ndarray | sp.Matrix:
    """Conjugate ``[q0, -q1, -q2, -q3]``: the inverse rotation of a unit quaternion.

    Parameters
    ----------
    q : sequence of 4 components or array of shape (4, ...)
        Non-zero quaternion [dimensionless], scalar first.

    Returns
    -------
    numpy.ndarray of shape (4, ...) or sympy.Matrix (4x1)
        The conjugate [dimensionless], scalar first.
    """
    q0, q1, q2, q3 = q
    return namespace(*q).vector([q0, -q1, -q2, -q3])


@accepts(q=QUATERNION)
def quat_normalize(q: Any) -> np.ndarray | sp.Matrix:
    """Quaternion divided by its norm; a zero quaternion is a ``ValueError``.

    Numeric quaternions are scaled by their largest component before squaring, so every
    finite non-zero quaternion (norm 1e200 or 1e-170) normalises to round-off.

    Parameters
    ----------
    q : sequence of 4 components or array of shape (4, ...)
        Non-zero quaternion [dimensionless], scalar first; any norm.

    Returns
    -------
    numpy.ndarray of shape (4, ...) or sympy.Matrix (4x1)
        The unit quaternion [dimensionless], scalar first.
    """
    ns = namespace(*q)
    if ns.symbolic:
        norm = ns.sqrt(sum(part**2 for part in q))
        return ns.vector([part / norm for part in q])
    return ns.vector(list(_unit(q, ns)))


@accepts(q=QUATERNION, v=VECTOR)
def quat_rotate(q: Any, v: Any) -> np.ndarray | sp.Matrix:
    """Components of the vector ``v`` in the frame rotated by ``q``: ``dcm_from_quat(q) @ v``.

    Passive, like MATLAB's ``quatrotate``; evaluated without forming the matrix as
    ``v + q0 t + t x u`` with ``u = (q1, q2, q3)`` and ``t = 2 v x u``. For the active
    rotation of a vector, pass :func:`quat_conjugate` of ``q``. Numeric quaternions are
    normalised first.

    Parameters
    ----------
    q : quaternion, shape (4, ...)
        Non-zero quaternion [dimensionless], scalar first, of the rotated frame.
    v : vector, shape (3, ...), broadcast against ``q``'s batch shape
        Components in the reference frame [any unit].

    Returns
    -------
    numpy.ndarray of shape (3, ...) or sympy.Matrix (3x1)
        The components of ``v`` in the rotated frame [the unit of ``v``].
    """
    vx, vy, vz = v
    ns = namespace(*q, vx, vy, vz)
    q0, ux, uy, uz = _unit(q, ns)
    tx, ty, tz = 2 * (vy * uz - vz * uy), 2 * (vz * ux - vx * uz), 2 * (vx * uy - vy * ux)
    return ns.vector(
        [
            vx + q0 * tx + (ty * uz - tz * uy),
            vy + q0 * ty + (tz * ux - tx * uz),
            vz + q0 * tz + (tx * uy - ty * ux),
        ]
    )


# --- axis-angle ------------------------------------------------------------------------------


@accepts(axis=AXIS, angle=ANGLE)
def quat_from_axis_angle(axis: Any, angle: Any) -> np.ndarray | sp.Matrix:
    """Quaternion ``[cos(a/2), sin(a/2) n]`` of a frame rotated by ``angle`` about ``axis``.

    Numeric axes are normalised (a zero axis is a ``ValueError``); symbolic ones are taken as
    unit vectors.

    Parameters
    ----------
    axis : sequence of 3 components or array of shape (3, ...)
        Rotation axis [dimensionless], any non-zero length.
    angle : float, array or sympy expression
        Angle [rad] by which the frame turns about ``axis`` (right-handed).

    Returns
    -------
    numpy.ndarray of shape (4, ...) or sympy.Matrix (4x1)
        The unit quaternion [dimensionless], scalar first.
    """
    nx, ny, nz = axis
    ns = namespace(nx, ny, nz, angle)
    if not ns.symbolic:
        nx, ny, nz = _unit(axis, ns)
    half_sin = ns.sin(angle / 2)
    return ns.vector([ns.cos(angle / 2), half_sin * nx, half_sin * ny, half_sin * nz])


@accepts(q=QUATERNION)
def axis_angle_from_quat(
    q: Any,
) -> tuple[np.ndarray | sp.Matrix, float | np.ndarray | sp.Expr]:
    """Unit axis and angle in [0, pi] of a quaternion: the inverse of :func:`quat_from_axis_angle`.

    ``angle = 2 atan2(|(q1, q2, q3)|, |q0|)``; the axis is ``sign(q0) (q1, q2, q3)`` normalised.
    For the identity (angle 0) the axis is undefined and returned as ``(1, 0, 0)``.

    Parameters
    ----------
    q : sequence of 4 components or array of shape (4, ...)
        Non-zero quaternion [dimensionless], scalar first; any norm.

    Returns
    -------
    tuple
        ``(axis, angle)``: the unit axis [dimensionless], of shape (3, ...) (or a 3x1 sympy.Matrix),
        and the angle [rad].
    """
    q0, q1, q2, q3 = q
    ns = namespace(*q)
    if ns.symbolic:
        length = ns.norm(q1, q2, q3)
        return ns.vector([q1 / length, q2 / length, q3 / length]), 2 * ns.atan2(length, q0)
    length = ns.hypot(ns.hypot(q1, q2), q3)  # hypot: exact also for subnormal vector parts
    flip = q0 < 0
    angle = 2 * ns.atan2(length, ns.where(flip, -q0, q0))
    identity = length == 0  # NaN stays NaN
    divisor = ns.where(flip, -length, length)
    divisor = ns.where(identity, 1.0, divisor)
    axis = [ns.where(identity, 1.0, q1 / divisor), q2 / divisor, q3 / divisor]
    return ns.vector(axis), angle


@accepts(axis=AXIS, angle=ANGLE)
def dcm_from_axis_angle(axis: Any, angle: Any) -> np.ndarray | sp.Matrix:
    """Passive DCM of a frame rotated by ``angle`` about ``axis`` (Euler's rotation theorem).

    ``C = cos(a) I + (1 - cos(a)) n n^T - sin(a) [n x]``; ``dcm_from_axis_angle((0, 0, 1), a)``
    equals ``rot_z(a)``.

    Parameters
    ----------
    axis : sequence of 3 components or array of shape (3, ...)
        Rotation axis [dimensionless], any non-zero length.
    angle : float, array or sympy expression
        Angle [rad] by which the frame turns about ``axis`` (right-handed).

    Returns
    -------
    numpy.ndarray of shape (3, 3, ...) or sympy.Matrix (3x3)
        The direction cosine matrix [dimensionless]: ``v_turned = C @ v``.
    """
    return dcm_from_quat(quat_from_axis_angle(axis, angle))


@accepts(C=ROTATION_MATRIX)
def axis_angle_from_dcm(
    C: Any,
) -> tuple[np.ndarray | sp.Matrix, float | np.ndarray | sp.Expr]:
    """Unit axis and angle in [0, pi] of a direction cosine matrix.

    Numeric input goes through :func:`quat_from_dcm` (exact also at 180 degrees). Symbolic
    input gives ``angle = acos((tr C - 1)/2)`` and
    ``axis = (C12 - C21, C20 - C02, C01 - C10) / (2 sin(angle))``.

    Parameters
    ----------
    C : array of shape (3, 3, ...) or 3x3 sympy.Matrix
        Direction cosine matrix [dimensionless], ``v_turned = C @ v``.

    Returns
    -------
    tuple
        ``(axis, angle)``: the unit axis [dimensionless], of shape (3, ...) (or a 3x1 sympy.Matrix),
        and the angle [rad], in [0, pi].
    """
    entries = matrix_entries(C, "C")
    ns = namespace(*entries[0], *entries[1], *entries[2])
    if not ns.symbolic:
        return axis_angle_from_quat(_quat_from_entries(entries, ns))
    (c00, c01, c02), (c10, c11, c12), (c20, c21, c22) = entries
    angle = ns.acos((c00 + c11 + c22 - 1) / 2)
    twice_sin = 2 * ns.sin(angle)
    return ns.vector(
        [(c12 - c21) / twice_sin, (c20 - c02) / twice_sin, (c01 - c10) / twice_sin]
    ), angle


# --- pointing a two-axis mount -----------------------------------------------------------------


def _mount_argument(mount: Any, name: str) -> str:
    if not isinstance(mount, str):
        raise TypeError(f"{name} must be two axis letters such as 'zy', got {mount!r}")
    axes = mount.lower()
    if len(axes) != 2 or set(axes) - set("xyz") or axes[0] == axes[1]:
        raise ValueError(f"{name} must be two different axes such as 'zy' or 'xz', got {mount!r}")
    return axes


def _axis_argument(axis: Any, name: str) -> str:
    if not isinstance(axis, str):
        raise TypeError(f"{name} must be one of 'x', 'y', 'z', got {axis!r}")
    if axis.lower() not in ("x", "y", "z"):
        raise ValueError(f"{name} must be one of 'x', 'y', 'z', got {axis!r}")
    return axis.lower()


@accepts(
    direction=Components(3, "a non-zero direction", nonzero=True),
    mount=Custom(_mount_argument, "two axes such as 'zy'", "zy"),
    boresight=Custom(_axis_argument, "one of 'x', 'y', 'z'", "x"),
)
def pointing_angles(
    direction: Any, mount: str = "zy", boresight: str = "x"
) -> tuple[float | np.ndarray | sp.Expr, float | np.ndarray | sp.Expr]:
    """The two angles of a two-axis mount that point its boresight along ``direction``.

    The mount turns first about its axis ``mount[0]`` by ``a1``, then about the turned frame's
    ``mount[1]`` by ``a2`` (body-fixed rotations, as :func:`dcm_from_euler`); the boresight is
    the instrument's ``boresight`` axis. The angles are those for which row ``boresight`` of
    ``dcm_from_euler((a1, a2, 0), mount + boresight)`` -- the boresight in the base frame's
    components -- is ``direction / |direction|``: a telescope on an azimuth-elevation mount
    (``mount="zy"``, boresight ``"x"``; in NED axes ``a1`` is the azimuth and ``a2`` the
    elevation, positive up), or a gimbal with any other pair of axes (the telescope of the
    UnB FGA0045 course's Lista 1, Q12). The third rotation, about the boresight itself, does
    not move it, which is why two angles are enough; the middle angle comes from ``atan2``
    with the hypotenuse (accurate to round-off at every direction, any length, symbolic too).

    Parameters
    ----------
    direction : sequence of 3 components or array of shape (3, ...)
        Where to point, in the base frame's components (any length but zero) [any unit].
    mount : str
        The two rotation axes in order, e.g. ``"zy"`` (azimuth, then elevation).
    boresight : str
        The instrument's pointing axis; it must not be ``mount[1]`` (turning about the axis one
        points along moves nothing).

    Returns
    -------
    tuple
        ``(a1, a2)``: the two angles [rad]: floats, arrays of the batch shape, or sympy expressions.
        For a mount whose boresight is its first axis (``"zy"`` with ``"z"``), ``a2`` is in [0, pi];
        otherwise in [-pi/2, pi/2].

    Examples
    --------
    >>> import math
    >>> a1, a2 = pointing_angles((1.0, 1.0, -1.0))  # NED: north-east, above the horizon
    >>> round(math.degrees(a1), 6), round(math.degrees(a2), 6)
    (45.0, 35.26439)
    """
    if boresight == mount[1]:
        raise ValueError(
            f"boresight must not be the mount's second axis {mount[1]!r}: turning about the "
            "axis the instrument points along does not move it"
        )
    order = _sequence(mount + boresight)
    ns = namespace(*direction)
    K = _canonical_row(order, direction)  # the boresight's row of the canonical matrix
    if order.proper:  # canonical x-y-x, boresight along canonical x: K = row 0
        k0, k1, k2 = K
        return ns.atan2(k1, -k2), ns.atan2(ns.hypot(k1, k2), k0)
    k0, k1, k2 = K  # canonical x-y-z, boresight along canonical z: K = row 2
    return ns.atan2(-k1, k2), ns.atan2(k0, ns.hypot(k1, k2))


def _canonical_row(order: _Sequence, row: tuple) -> list:
    """The boresight's row of the canonical DCM: ``K[r][c] = s_r s_c C[axes[r]][axes[c]]`` for
    the row ``r`` of the boresight (canonical 2 for Tait-Bryan, 0 for proper sequences)."""
    r = 0 if order.proper else 2
    sign_r = order.signs[r]
    return [
        row[order.axes[c]] if sign_r * order.signs[c] > 0 else -row[order.axes[c]] for c in range(3)
    ]
