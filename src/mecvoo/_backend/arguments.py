"""The input boundary: every public function declares the kind of each parameter, once.

::

    @accepts(lat=LATITUDE, lon=ANGLE, h=LENGTH, model=ELLIPSOID)
    def geodetic_to_ecef(lat, lon, h, model=WGS84): ...

:func:`accepts` generates a wrapper with the function's own signature that, before the body runs:

1. **Normalises each argument** by its kind. Numbers: Python ``int``, ``bool``, numpy integers,
   booleans and float16 compute in float64; float32 stays float32; lists become arrays; a
   ``str``, ``None``, ``Decimal``, complex number or any other wrong kind is a ``TypeError``
   naming the parameter and what it got. Values outside a kind's domain (a latitude beyond
   pi/2, a negative span) are a ``ValueError`` naming the parameter, the value (for an array,
   the first offending index) and the valid range; sympy numbers are range-checked like floats.
2. **Chooses the world** (see :func:`world`): symbolic when an argument has free symbols or
   when every argument is exact (``rad(90)`` is ``pi/2``); numeric otherwise, with sympy numbers
   and Python ints converted to floats, so one float makes the whole call numeric.
3. **Checks shapes**: on the array path the batch shapes of all arguments must broadcast, or a
   ``ValueError`` names the arguments and their shapes.
4. **Follows numpy on NaN and inf**: NaN in gives NaN out on the numeric path, without an
   exception or a ``RuntimeWarning``. A Python float that is NaN or inf sends the call down
   the numpy path (as a 0-d array), so the float fast path agrees with arrays.

A call with finite Python floats inside their domains takes an inline fast path: a type test
and a comparison per argument, then the function itself (a few tens of nanoseconds). Defaults
take it too; a Python int default (``eta=1``, kept exact for symbolic calls) is passed as the
float the call computes with, when an argument without default is a float. A function with a
:class:`~mecvoo._fast_kernels.FloatRoute` calls its kernel's compiled scalar form from there.
"""

from __future__ import annotations

import inspect
import math as _math
import numbers
from collections.abc import Callable, Mapping, Sequence
from copy import copy
from dataclasses import fields, is_dataclass
from functools import update_wrapper
from typing import Any

import numpy as np
import sympy as sp
from sympy.matrices import MatrixBase

from mecvoo._backend.namespaces import _describe, _is_lazy_array

__all__ = [
    "ANGLE",
    "ANY",
    "FINITE",
    "FLAG",
    "LATITUDE",
    "LENGTH",
    "NONNEGATIVE",
    "POSITIVE",
    "REAL",
    "ROTATION_MATRIX",
    "SPEED",
    "Choice",
    "Components",
    "Custom",
    "Instance",
    "Integer",
    "Kind",
    "Matrix3",
    "Model",
    "Optional",
    "Real",
    "accepts",
    "finite_array",
    "world",
]

# What an argument brings to the call (bit flags, OR-ed over the arguments).
FLOAT = 1  #: an inexact number (Python float, sympy Float): the call is numeric
ARRAY = 2  #: a numpy array, a numpy scalar other than float64, or a lazy array
SYMBOL = 4  #: a sympy expression with free symbols: the call is symbolic
EXACT = 8  #: a sympy number without floats (pi/2, sqrt(6)/4)
CONVERT = 16  #: a sympy number or Python int, converted to float if the call is numeric
NONFINITE = 32  #: a Python float that is NaN or inf (the call follows numpy)
SINGLE = 64  #: a float32 array or scalar
DOUBLE = 128  #: a float64 (or wider) array: the call is not float32

_NUMERIC = FLOAT | ARRAY | NONFINITE


def world(flags: int) -> str:
    """``"sympy"`` or ``"numeric"``: the world a call with these argument flags runs in.

    Symbolic when an argument has free symbols, or when the arguments hold exact sympy numbers
    and nothing inexact (a float, an array); numeric otherwise.
    """
    if flags & SYMBOL or (flags & EXACT and not flags & _NUMERIC):
        return "sympy"
    return "numeric"


# --- messages ----------------------------------------------------------------------------------


def _got(value: Any) -> str:
    if isinstance(value, (str, bytes)):
        return f"{type(value).__name__} {value!r}"
    if value is None or isinstance(value, (bool, int, float)):
        return repr(value)
    if getattr(value, "shape", None) is not None:
        return _describe(value)
    return f"{type(value).__name__} {_describe(value)}"


def _index_text(index: tuple) -> str:
    return f"at index {index[0] if len(index) == 1 else index}"


# --- kinds ---------------------------------------------------------------------------------------


class Kind:
    """How a parameter of one kind is normalised and checked.

    ``normalise(value, name)`` returns the value as the formulas want it and its flags;
    ``numeric(value)`` converts what the call's numeric world needs converted (sympy numbers,
    ints); ``batch_shapes(value)`` gives the shapes that must broadcast; ``as_array(value)``
    turns Python floats into 0-d arrays (for NaN/inf on the float path). ``fast`` is a Python
    expression in ``{v}`` that is true when the value needs no normalisation, with flags
    ``fast_flags``; ``example`` is a valid value (for tests and documentation).
    """

    description = "a value"
    fast: str | None = None
    fast_flags = 0
    example: Any = None
    broadcast = False

    def normalise(self, value: Any, name: str) -> tuple[Any, int]:
        return value, 0

    def numeric(self, value: Any) -> Any:
        return value

    def as_array(self, value: Any) -> Any:
        return value

    def as_single(self, value: Any) -> Any:
        return value

    def batch_shapes(self, value: Any) -> tuple:
        return ()

    def __repr__(self) -> str:
        return f"<{type(self).__name__}: {self.description}>"


class Real(Kind):
    """A real number, array of real numbers or sympy expression, optionally within bounds.

    ``low``/``high`` bound the value (closed unless ``open_low``/``open_high``); NaN passes (it
    gives NaN out) unless ``finite``, which also rejects inf. ``hint(value)`` may add advice to
    the range error: ``(after the value, at the end)``, e.g. the value in degrees and a
    reminder to convert them. With ``array=False`` only one number (or sympy expression) is
    accepted: an array is a ``TypeError`` (a time step, the angle of a sympy frame).
    """

    broadcast = True

    def __init__(
        self,
        description: str,
        *,
        low: float | None = None,
        high: float | None = None,
        open_low: bool = False,
        open_high: bool = False,
        finite: bool = False,
        hint: Callable[[float], tuple[str, str]] | None = None,
        example: Any = 0.5,
        array: bool = True,
    ) -> None:
        self.description = description
        self.array = array
        self.low, self.high = low, high
        self.open_low, self.open_high = open_low, open_high
        self.finite = finite
        self.hint = hint
        self.example = example
        bounded = low is not None or high is not None
        self.unbounded = not bounded and not finite
        self.fast_flags = FLOAT
        if bounded:
            lower = "" if low is None else f"{low!r} {'<' if open_low else '<='} "
            upper = "" if high is None else f" {'<' if open_high else '<='} {high!r}"
            self.fast = f"type({{v}}) is float and {lower}{{v}}{upper}"
            if low is None or high is None:  # one bound lets inf through: exclude it
                self.fast += " and {v} - {v} == 0.0"
        else:
            self.fast = "type({v}) is float and {v} - {v} == 0.0"

    # range -----------------------------------------------------------------------------------

    def _inside(self, value) -> bool:
        """Whether a Python float is within bounds (NaN is, unless ``finite``)."""
        if value != value:
            return not self.finite
        if self.finite and value - value != 0.0:
            return False
        low, high = self.low, self.high
        if low is not None and (value <= low if self.open_low else value < low):
            return False
        return not (high is not None and (value >= high if self.open_high else value > high))

    def _outside_array(self, value: np.ndarray) -> np.ndarray:
        """Elementwise: outside the bounds (NaN is inside unless ``finite``)."""
        bad = np.zeros(value.shape, dtype=bool)
        if self.low is not None:
            bad |= (value <= self.low) if self.open_low else (value < self.low)
        if self.high is not None:
            bad |= (value >= self.high) if self.open_high else (value > self.high)
        if self.finite:
            bad |= ~np.isfinite(value)
        return bad

    def _range_error(self, name: str, value: float, where: str = "") -> ValueError:
        unit, advice = self.hint(value) if self.hint and _math.isfinite(value) else ("", "")
        return ValueError(f"{name} must be {self.description}, got {value!r}{unit}{where}{advice}")

    def _check_scalar(self, value: float, name: str) -> None:
        if not self._inside(value):
            raise self._range_error(name, value)

    def _check_array(self, array: np.ndarray, name: str) -> None:
        if self.unbounded:
            return
        with np.errstate(invalid="ignore"):
            bad = self._outside_array(array)
        if np.any(bad):
            flat = int(np.argmax(bad.ravel()))
            index = tuple(int(i) for i in np.unravel_index(flat, array.shape))
            value = array.ravel()[flat].item()
            where = f" {_index_text(index)}" if array.ndim else ""
            raise self._range_error(name, value, where)

    # normalisation ----------------------------------------------------------------------------

    def normalise(self, value: Any, name: str) -> tuple[Any, int]:
        kind = type(value)
        if kind is float:
            if value - value == 0.0:
                self._check_scalar(value, name)
                return value, FLOAT
            self._check_scalar(value, name)
            return value, NONFINITE
        if kind is int or kind is bool:
            try:
                number = float(value)
            except OverflowError:
                raise ValueError(f"{name} must be {self.description}, got {value!r}") from None
            self._check_scalar(number, name)
            return value, CONVERT
        if not self.array and (
            isinstance(value, (np.ndarray, list, tuple)) or _is_lazy_array(value)
        ):
            if isinstance(value, np.ndarray) and value.ndim == 0:
                return self.normalise(value.item(), name)
            raise TypeError(f"{name} must be {self.description}: one number, got {_got(value)}")
        if isinstance(value, np.ndarray):
            array = self._array(value, name)
            return array, ARRAY | _precision(array)
        if isinstance(value, np.generic):
            return self._numpy_scalar(value, name)
        if isinstance(value, sp.Basic):
            return self._sympy(value, name)
        if isinstance(value, (list, tuple)):
            array = self._array(_as_array(value, name, self.description), name)
            return array, ARRAY | _precision(array)
        if _is_lazy_array(value):
            lazy = _float_lazy(value, name, self.description)
            return lazy, ARRAY | _precision(lazy)
        if isinstance(value, numbers.Real) and not isinstance(value, bool):  # Fraction, ...
            return self.normalise(float(value), name)
        forms = "a number, an array or a sympy expression" if self.array else "one number"
        raise TypeError(f"{name} must be {self.description} ({forms}), got {_got(value)}")

    def _array(self, array: np.ndarray, name: str) -> np.ndarray:
        array = _float_array(array, name, self.description)
        self._check_array(array, name)
        return array

    def _numpy_scalar(self, value: np.generic, name: str) -> tuple[Any, int]:
        if isinstance(value, np.float32) and self.array:
            self._check_scalar(float(value), name)
            return value, ARRAY | SINGLE
        if isinstance(value, (np.floating, np.integer, np.bool_)):
            return self.normalise(float(value), name)
        raise TypeError(f"{name} must be {self.description} (a real number), got {_got(value)}")

    def _sympy(self, value: sp.Basic, name: str) -> tuple[Any, int]:
        if value.free_symbols:
            return value, SYMBOL
        try:
            number = float(value)
        except TypeError:
            raise TypeError(
                f"{name} must be {self.description} (a real number), got {value!r}"
            ) from None
        self._check_scalar(number, name)
        exact = not value.has(sp.Float)
        return value, CONVERT | (EXACT if exact else FLOAT)

    def numeric(self, value: Any) -> Any:
        kind = type(value)
        if kind is int or kind is bool or isinstance(value, sp.Basic):
            return float(value)
        return value

    def number(self, value: Any, name: str) -> float:
        """``value`` checked as one number of this kind and returned as a float, for a place
        that only computes (a study's time step, a lattice's flight condition, a draw's
        spread). Python and numpy numbers, 0-d arrays and sympy numbers (``rad(5)``) count;
        an array or a symbolic expression is a ``TypeError`` naming ``name``."""
        normal = self._numeric_only(value, name)
        if np.ndim(normal) != 0:
            raise TypeError(f"{name} must be {self.description}: one number, got {_got(value)}")
        return float(normal)

    def numbers(self, value: Any, name: str) -> np.ndarray:
        """``value`` checked as numbers of this kind (one number, a sequence or an array) and
        returned as a float64 array, for a place that only computes (a report's airspeeds);
        a symbolic expression is a ``TypeError`` naming ``name``."""
        return np.asarray(self._numeric_only(value, name), dtype=np.float64)

    def _numeric_only(self, value: Any, name: str) -> Any:
        normal, flags = self.normalise(value, name)
        if flags & SYMBOL:
            raise TypeError(
                f"{name} must be {self.description} (this is numeric), got the sympy "
                f"expression {value}"
            )
        return self.numeric(normal)

    def as_array(self, value: Any) -> Any:
        return np.array(value) if type(value) is float and self.array else value

    def as_single(self, value: Any) -> Any:
        return np.float32(value) if type(value) is float else value

    def batch_shapes(self, value: Any) -> tuple:
        shape = getattr(value, "shape", None)
        return (tuple(shape),) if shape is not None and not isinstance(value, sp.Basic) else ()


def _precision(array: Any) -> int:
    return SINGLE if array.dtype == np.float32 else DOUBLE


def _as_array(value: Sequence, name: str, description: str) -> np.ndarray:
    try:
        array = np.asarray(value)
    except ValueError:
        raise ValueError(
            f"{name} must be {description}: a nested sequence of equal lengths, got "
            f"{_describe(value)}"
        ) from None
    if array.dtype.kind in "OUSV":
        raise TypeError(
            f"{name} must be {description}: a sequence of numbers (for symbols use a sympy "
            f"Matrix or sympy expressions), got {_describe(value)}"
        )
    return array


def _float_array(array: np.ndarray, name: str, description: str) -> np.ndarray:
    """An array of a real floating type: float32 and float64 kept, every other real dtype
    (integers, booleans, float16, long double) as float64."""
    dtype = array.dtype
    if dtype == np.float64 or dtype == np.float32:
        return array
    if dtype.kind in "iub" or dtype.kind == "f":
        return array.astype(np.float64)
    if dtype.kind == "O":
        try:
            return array.astype(np.float64)
        except (TypeError, ValueError):
            pass
    raise TypeError(f"{name} must be {description} (real numbers), got an array of dtype {dtype}")


def _float_lazy(value: Any, name: str, description: str) -> Any:
    dtype = np.dtype(value.dtype)
    if dtype.kind in "iub" or (dtype.kind == "f" and dtype.itemsize not in (4, 8)):
        return value.astype(np.float64)
    if dtype.kind != "f":
        raise TypeError(f"{name} must be {description} (real numbers), got dtype {dtype}")
    return value


def finite_array(value: Any, name: str, description: str, shape: tuple | None = None) -> np.ndarray:
    """``value`` as a float64 array of finite numbers: the package's check of a numeric array
    that has no symbolic form (a state vector, a lattice's points, a time grid).

    ``shape`` is the expected shape, one entry per axis: an int, ``None`` for any length, and
    a last ``...`` for any further (batch) axes, as in ``(12, ...)``. A string, None, a
    mapping, a sympy object or anything that is not an array of real numbers is a
    ``TypeError``; ragged sequences, another shape or an entry that is NaN or infinite is a
    ``ValueError`` naming ``name``, what was expected and the first bad index.
    """
    if isinstance(value, (str, bytes, Mapping, sp.Basic, MatrixBase)) or value is None:
        raise TypeError(f"{name} must be {description}, got {_got(value)}")
    try:
        array = np.asarray(value)
    except ValueError:
        raise ValueError(
            f"{name} must be {description}: nested sequences of equal lengths, got "
            f"{_describe(value)}"
        ) from None
    if array.dtype.kind == "O" and array.ndim == 0:  # not a number at all (a function, ...)
        raise TypeError(f"{name} must be {description}, got {_got(value)}")
    if array.dtype.kind in "USV":
        raise TypeError(f"{name} must be {description} (real numbers), got {_describe(value)}")
    array = np.asarray(_float_array(array, name, description), dtype=np.float64)
    if shape is not None and not _has_shape(array.shape, shape):
        expected = ", ".join(
            "n" if n is None else "..." if n is Ellipsis else str(n) for n in shape
        )
        expected = f"({expected},)" if len(shape) == 1 else f"({expected})"
        raise ValueError(
            f"{name} must have shape {expected} ({description}), got an array of shape "
            f"{array.shape}"
        )
    bad = ~np.isfinite(array)
    if bad.any():
        index = tuple(int(i) for i in np.unravel_index(int(np.argmax(bad)), array.shape))
        where = f" {_index_text(index)}" if index else ""
        raise ValueError(
            f"{name} must be {description}: finite, got {array[bad][0].item()!r}{where}"
        )
    return array


def _has_shape(shape: tuple[int, ...], expected: tuple) -> bool:
    """Whether ``shape`` is ``expected``: ints, None for any length, a last ``...`` for any
    further axes."""
    fixed = expected[:-1] if expected and expected[-1] is Ellipsis else expected
    if len(shape) < len(fixed) or (len(fixed) == len(expected) and len(shape) != len(fixed)):
        return False
    return all(want is None or have == want for have, want in zip(shape, fixed, strict=False))


def _angle_hint(value: float) -> tuple[str, str]:
    return f" rad ({_math.degrees(value):.6g} deg)", "; convert degrees with rad()"


#: Latitudes may exceed pi/2 by a few ulps of float32 (a degree conversion of 90 degrees).
_HALF_PI = _math.pi / 2 * (1 + 4 * float(np.finfo(np.float32).eps))

REAL = Real("a real number")
FINITE = Real("a finite real number", finite=True)
ANGLE = Real("an angle in radians", example=0.3)
LENGTH = Real("a length in metres", example=1000.0)
SPEED = Real("a speed in m/s", example=50.0)
LATITUDE = Real(
    "a latitude in [-pi/2, pi/2] rad", low=-_HALF_PI, high=_HALF_PI, hint=_angle_hint,
    example=-0.28,
)  # fmt: skip
POSITIVE = Real("a positive number", low=0.0, open_low=True, finite=True, example=2.0)
NONNEGATIVE = Real("zero or a positive number", low=0.0, finite=True, example=2.0)


class Components(Kind):
    """``count`` components, components first: a sequence (tuple, list), an array of shape
    ``(count, ...)``, or a sympy Matrix with ``count`` entries. Each component is a
    :class:`Real` of kind ``element``. Returns a tuple of the components.

    With ``nonzero``, a vector whose components are all zero is a ``ValueError`` (a zero
    quaternion, a zero rotation axis); numeric batches name the first such index.
    """

    broadcast = True

    def __init__(
        self,
        count: int,
        description: str,
        element: Real = REAL,
        *,
        nonzero: bool = False,
        example: Any = None,
    ) -> None:
        self.count = count
        self.description = description
        self.element = element
        self.nonzero = nonzero
        self.example = example if example is not None else tuple(0.5 + i for i in range(count))
        if element.unbounded:  # a tuple of finite floats (not all zero) needs no work
            items = [f"{{v}}[{i}]" for i in range(count)]
            total = " + ".join(items)
            self.fast = (
                f"type({{v}}) is tuple and len({{v}}) == {count} and "
                + " and ".join(f"type({item}) is float" for item in items)
                + f" and (_total := {total}) - _total == 0.0"
            )
            if nonzero:
                self.fast += f" and ({' or '.join(items)})"
            self.fast_flags = FLOAT

    def normalise(self, value: Any, name: str) -> tuple[Any, int]:
        count = self.count
        if type(value) is tuple or type(value) is list:
            if len(value) != count:
                raise ValueError(
                    f"{name} must have {count} components ({self.description}), "
                    f"got {len(value)}: {_describe(value)}"
                )
            parts, flags = self._elements(value, name)
        elif isinstance(value, np.ndarray):
            if value.ndim == 0 or value.shape[0] != count:
                raise ValueError(
                    f"{name} must have shape ({count}, ...) ({self.description}, components "
                    f"first), got an array of shape {value.shape}"
                )
            array = _float_array(value, name, self.description)
            if array.ndim == 1 and array.dtype == np.float64:
                parts, flags = self._elements(tuple(array.tolist()), name)
            else:
                self.element._check_array(array, name)
                parts, flags = tuple(array), ARRAY | _precision(array)
        elif isinstance(value, MatrixBase):
            if len(value) != count or min(value.shape) != 1:
                raise ValueError(
                    f"{name} must have {count} components ({self.description}), "
                    f"got a sympy Matrix of shape {value.shape}"
                )
            parts, flags = self._elements(tuple(value), name)
        elif _is_lazy_array(value):
            if value.ndim == 0 or value.shape[0] != count:
                raise ValueError(
                    f"{name} must have shape ({count}, ...) ({self.description}), "
                    f"got {_describe(value)}"
                )
            lazy = _float_lazy(value, name, self.description)
            parts, flags = tuple(lazy[i] for i in range(count)), ARRAY | _precision(lazy)
        else:
            raise TypeError(
                f"{name} must be {self.description}: {count} components as a tuple, list, "
                f"array of shape ({count}, ...) or sympy Matrix, got {_got(value)}"
            )
        if self.nonzero:
            self._check_nonzero(parts, name, flags)
        return parts, flags

    def _elements(self, items: Sequence, name: str) -> tuple[tuple, int]:
        if self.element.unbounded and all(type(item) is float for item in items):
            total = sum(items)
            if total - total == 0.0:  # all finite (an overflowing sum takes the long way)
                return tuple(items), FLOAT
        flags = 0
        parts = []
        normalise = self.element.normalise
        for index, item in enumerate(items):
            if type(item) is float and item - item == 0.0 and self.element.unbounded:
                parts.append(item)
                flags |= FLOAT
                continue
            part, flag = normalise(item, f"{name}[{index}]")
            parts.append(part)
            flags |= flag
        return tuple(parts), flags

    def _check_nonzero(self, parts: tuple, name: str, flags: int) -> None:
        if flags & SYMBOL:
            return
        if flags & ARRAY:
            if any(_is_lazy_array(part) for part in parts):
                return
            zero = np.logical_and.reduce([np.equal(part, 0) for part in parts])
            if np.any(zero):
                index = np.unravel_index(int(np.argmax(np.ravel(zero))), np.shape(zero))
                where = f" {_index_text(tuple(int(i) for i in index))}" if np.ndim(zero) else ""
                raise ValueError(f"{name} must be {self.description}, got all zeros{where}")
        elif not any(parts):
            raise ValueError(f"{name} must be {self.description}, got {tuple(parts)!r}")

    def numeric(self, value: tuple) -> tuple:
        return tuple(self.element.numeric(part) for part in value)

    def as_array(self, value: tuple) -> tuple:
        return tuple(np.array(part) if type(part) is float else part for part in value)

    def as_single(self, value: tuple) -> tuple:
        return tuple(np.float32(part) if type(part) is float else part for part in value)

    def batch_shapes(self, value: tuple) -> tuple:
        return tuple(
            tuple(part.shape)
            for part in value
            if hasattr(part, "shape") and not isinstance(part, sp.Basic)
        )


#: Rotation matrices must be orthonormal to this tolerance (max |C^T C - I|), or to 64 ulps
#: of their floating type if that is larger (float32: 7.6e-6).
ROTATION_TOLERANCE = 1e-6


def _rotation_defects(c):
    """Largest |C^T C - I| entry and det C of rotation matrices given by their 9 entries row by
    row (floats, or arrays over a batch). NaN entries give a NaN defect."""
    c00, c01, c02, c10, c11, c12, c20, c21, c22 = c
    gram = (
        c00 * c00 + c10 * c10 + c20 * c20 - 1,
        c01 * c01 + c11 * c11 + c21 * c21 - 1,
        c02 * c02 + c12 * c12 + c22 * c22 - 1,
        c00 * c01 + c10 * c11 + c20 * c21,
        c00 * c02 + c10 * c12 + c20 * c22,
        c01 * c02 + c11 * c12 + c21 * c22,
    )
    det = (
        c00 * (c11 * c22 - c12 * c21)
        - c01 * (c10 * c22 - c12 * c20)
        + c02 * (c10 * c21 - c11 * c20)
    )
    if type(c00) is float:
        g0, g1, g2, g3, g4, g5 = gram
        total = abs(g0) + abs(g1) + abs(g2) + abs(g3) + abs(g4) + abs(g5)  # NaN propagates
        if total <= ROTATION_TOLERANCE or total != total:  # the max is no larger than the sum
            return total, det
        return max(map(abs, gram)), det
    return np.maximum.reduce([np.abs(g) for g in gram]), det


class Matrix3(Kind):
    """A 3x3 matrix or a batch of shape ``(3, 3, ...)`` (a list of rows, an array or a 3x3
    sympy Matrix). With ``rotation``, numeric matrices must be proper rotations: orthonormal
    within :data:`ROTATION_TOLERANCE` and with ``det C = +1`` (a matrix containing NaN passes:
    NaN in, NaN out). One float64 matrix is passed on as its rows of Python floats.
    """

    broadcast = True

    def __init__(self, description: str, *, rotation: bool = False) -> None:
        self.description = description
        self.rotation = rotation
        self.example = np.eye(3)

    def normalise(self, value: Any, name: str) -> tuple[Any, int]:
        if isinstance(value, (np.ndarray, list, tuple)):
            return self._array(value, name)
        if isinstance(value, MatrixBase):
            return self._sympy(value, name)
        if _is_lazy_array(value):
            if value.ndim < 2 or tuple(value.shape[:2]) != (3, 3):
                raise ValueError(
                    f"{name} must have shape (3, 3, ...) ({self.description}), "
                    f"got {_describe(value)}"
                )
            lazy = _float_lazy(value, name, self.description)
            return lazy, ARRAY | _precision(lazy)
        raise TypeError(
            f"{name} must be {self.description}: an array of shape (3, 3, ...), a list of "
            f"rows or a 3x3 sympy Matrix, got {_got(value)}"
        )

    def _array(self, value: Any, name: str) -> tuple[Any, int]:
        array = value if isinstance(value, np.ndarray) else _as_array(value, name, self.description)
        if array.ndim < 2 or array.shape[:2] != (3, 3):
            raise ValueError(
                f"{name} must have shape (3, 3, ...) ({self.description}, batch axes last), "
                f"got an array of shape {array.shape}"
            )
        array = _float_array(array, name, self.description)
        if array.ndim > 2 or array.dtype != np.float64:
            if self.rotation:
                self._check_batch(array, name)
            return array, ARRAY | _precision(array)
        rows = array.tolist()  # one matrix: the float fast path
        flat = rows[0] + rows[1] + rows[2]
        if self.rotation:
            finite = self._check_one(flat, name)
        else:
            finite = all(x - x == 0.0 for x in flat)
        if finite:
            return rows, FLOAT
        return [[np.array(x) for x in row] for row in rows], ARRAY

    def _sympy(self, value: MatrixBase, name: str) -> tuple[Any, int]:
        if value.shape != (3, 3):
            raise ValueError(
                f"{name} must be a 3x3 matrix ({self.description}), got a sympy Matrix of "
                f"shape {value.shape}"
            )
        flags = 0
        for index, entry in enumerate(value):
            flags |= REAL.normalise(entry, f"{name}[{index // 3}, {index % 3}]")[1]
        if not flags & SYMBOL and self.rotation:
            self._check_one([float(entry) for entry in value], name)
        return value, flags | CONVERT

    def _check_one(self, flat: list, name: str) -> bool:
        """Check one matrix; True if it is a rotation, False if it holds NaN (which passes)."""
        defect, det = _rotation_defects(flat)
        if defect <= ROTATION_TOLERANCE and det > 0:
            return True
        if defect != defect:
            return False
        raise self._error(name, defect, det, "")

    def _check_batch(self, array: np.ndarray, name: str) -> None:
        tolerance = max(ROTATION_TOLERANCE, 64 * float(np.finfo(array.dtype).eps))
        with np.errstate(all="ignore"):
            defect, det = _rotation_defects(list(array.reshape(9, -1)))
            bad = (defect > tolerance) | (det <= 0)
        if np.any(bad):
            first = int(np.argmax(bad))
            index = tuple(int(i) for i in np.unravel_index(first, array.shape[2:]))
            where = f" {_index_text(index)}" if index else ""
            raise self._error(name, float(defect[first]), float(det[first]), where)

    def _error(self, name: str, defect: float, det: float, where: str) -> ValueError:
        return ValueError(
            f"{name} must be a proper rotation matrix (C^T C = I within {ROTATION_TOLERANCE:g}, "
            f"det C = +1), got one with max|C^T C - I| = {defect:.3g} and det C = {det:.6g}"
            f"{where}"
        )

    def numeric(self, value: Any) -> Any:
        if isinstance(value, MatrixBase):
            return np.array(value.evalf(), dtype=float).tolist()
        return value

    def batch_shapes(self, value: Any) -> tuple:
        if isinstance(value, MatrixBase) or not hasattr(value, "shape"):
            return ()
        return (tuple(value.shape[2:]),)


ROTATION_MATRIX = Matrix3("a rotation matrix", rotation=True)


class Choice(Kind):
    """One of a few names (case-insensitive); the lower-case name is passed on."""

    def __init__(self, *options: str, description: str | None = None) -> None:
        self.options = options
        self.description = description or "one of " + ", ".join(map(repr, options))
        self.example = options[0]

    def normalise(self, value: Any, name: str) -> tuple[Any, int]:
        if not isinstance(value, str):
            raise TypeError(f"{name} must be {self.description}, got {_got(value)}")
        lowered = value.lower()
        if lowered not in self.options:
            raise ValueError(f"{name} must be {self.description}, got {value!r}")
        return lowered, 0


class Custom(Kind):
    """A kind checked by a function ``check(value, name) -> value`` that raises TypeError or
    ValueError itself (an Euler sequence name, a reference frame)."""

    def __init__(self, check: Callable[[Any, str], Any], description: str, example: Any) -> None:
        self.check = check
        self.description = description
        self.example = example

    def normalise(self, value: Any, name: str) -> tuple[Any, int]:
        return self.check(value, name), 0


class Instance(Kind):
    """An instance of ``cls`` (a class or a tuple of classes)."""

    def __init__(self, cls: type | tuple[type, ...], description: str, example: Any = None):
        self.cls = cls
        self.description = description
        self.example = example

    def normalise(self, value: Any, name: str) -> tuple[Any, int]:
        if not isinstance(value, self.cls):
            raise TypeError(f"{name} must be {self.description}, got {_got(value)}")
        return value, 0


def _constant_flags(value: Any) -> int:
    if value is None or isinstance(value, str):
        return 0
    if type(value) is float:
        return FLOAT if value - value == 0.0 else NONFINITE
    if type(value) is int:
        return CONVERT
    if isinstance(value, sp.Basic):
        if value.free_symbols:
            return SYMBOL
        return CONVERT | (FLOAT if value.has(sp.Float) else EXACT)
    return FLOAT


class Model(Instance):
    """A frozen dataclass of model constants (an Ellipsoid): its constants count in the
    choice of world (a Sphere of symbolic radius is symbolic; WGS84's floats are numeric) and
    are converted to floats when the call is numeric."""

    def normalise(self, value: Any, name: str) -> tuple[Any, int]:
        value, _ = super().normalise(value, name)
        return value, self.flags(value)

    @staticmethod
    def flags(value: Any) -> int:  # not cached: Sphere(6378164) == Sphere(6378164.0)
        flags = 0
        for field in fields(value):
            flags |= _constant_flags(getattr(value, field.name))
        return flags

    def numeric(self, value: Any) -> Any:
        if not is_dataclass(value):
            return value
        converted = copy(value)
        for field in fields(value):
            constant = getattr(value, field.name)
            if type(constant) is int or isinstance(constant, sp.Basic):
                object.__setattr__(converted, field.name, float(constant))
        return converted


class Integer(Kind):
    """An integer (Python or numpy; not a bool, not a float) within ``[low, high]``."""

    def __init__(self, description: str, low: int | None = None, high: int | None = None):
        self.description = description
        self.low, self.high = low, high
        self.example = low if low is not None else 1

    def normalise(self, value: Any, name: str) -> tuple[Any, int]:
        if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, np.integer)):
            raise TypeError(f"{name} must be {self.description} (an integer), got {_got(value)}")
        value = int(value)
        if (self.low is not None and value < self.low) or (
            self.high is not None and value > self.high
        ):
            raise ValueError(f"{name} must be {self.description}, got {value!r}")
        return value, 0


class _Flag(Kind):
    description = "True or False"
    example = False

    def normalise(self, value: Any, name: str) -> tuple[Any, int]:
        if isinstance(value, (bool, np.bool_)):
            return bool(value), 0
        raise TypeError(f"{name} must be True or False, got {_got(value)}")


FLAG = _Flag()


class _Any(Kind):
    description = "any value"


ANY = _Any()


class Optional(Kind):
    """``None`` or a value of ``kind``."""

    def __init__(self, kind: Kind) -> None:
        self.kind = kind
        self.description = f"None or {kind.description}"
        self.broadcast = kind.broadcast
        self.example = None

    def normalise(self, value: Any, name: str) -> tuple[Any, int]:
        return (None, 0) if value is None else self.kind.normalise(value, name)

    def numeric(self, value: Any) -> Any:
        return None if value is None else self.kind.numeric(value)

    def as_array(self, value: Any) -> Any:
        return None if value is None else self.kind.as_array(value)

    def as_single(self, value: Any) -> Any:
        return None if value is None else self.kind.as_single(value)

    def batch_shapes(self, value: Any) -> tuple:
        return () if value is None else self.kind.batch_shapes(value)


# --- the decorator -------------------------------------------------------------------------------


def _call(function, kinds, names, flags, values, symbolic, positional):
    """Everything after normalisation: world, conversion, broadcasting, numpy's NaN rules.
    The first ``positional`` values are passed by position, the others (keyword-only) by name."""

    def run(values):
        keywords = dict(zip(names[positional:], values[positional:], strict=True))
        return function(*values[:positional], **keywords)

    if world(flags) == "sympy" and (symbolic is True or flags & SYMBOL):
        if flags & ARRAY:
            raise TypeError(
                f"{function.__name__}: arrays cannot be mixed with sympy symbols; got both "
                f"among {', '.join(names)}"
            )
        if symbolic is not True:
            raise TypeError(f"{function.__name__}() {symbolic}")
        return run(values)
    if flags & CONVERT:
        values = [kind.numeric(value) for kind, value in zip(kinds, values, strict=True)]
    if flags & ARRAY:
        _check_broadcast(kinds, names, values)
        if flags & SINGLE and not flags & DOUBLE:  # float32 arrays: Python floats follow them
            values = [kind.as_single(value) for kind, value in zip(kinds, values, strict=True)]
    elif flags & NONFINITE:
        values = [kind.as_array(value) for kind, value in zip(kinds, values, strict=True)]
    else:
        return run(values)
    with np.errstate(all="ignore"):
        return run(values)


def _check_broadcast(kinds, names, values) -> None:
    shapes = []
    for kind, name, value in zip(kinds, names, values, strict=True):
        if kind.broadcast:
            shapes.extend((name, shape) for shape in kind.batch_shapes(value))
    if len(shapes) < 2:
        return
    try:
        np.broadcast_shapes(*(shape for _, shape in shapes))
    except ValueError:
        listed = ", ".join(f"{name} {shape}" for name, shape in shapes)
        involved = sorted({name for name, _ in shapes}, key=names.index)
        raise ValueError(
            f"{' and '.join(involved)} must broadcast together (batch shapes), got {listed}"
        ) from None


def accepts(*, symbolic: bool | str = True, **kinds: Kind) -> Callable:
    """Declare the kind of every parameter of a public function (see the module docstring).

    ``symbolic`` is True for functions with a symbolic form; otherwise a text that ends the
    ``TypeError`` raised for symbolic input, e.g. ``"is numeric: use troposphere() for a
    symbolic model"``. Exact sympy numbers are then computed as floats.
    """

    def decorate(function: Callable) -> Callable:
        return _wrap(function, kinds, symbolic)

    return decorate


def _fast_lane(route, kinds: dict[str, Kind], arguments: str, values: dict[str, str]) -> str:
    """The body of the wrapper's fast lane: the function itself, or, for a function with a
    :class:`~mecvoo._fast_kernels.FloatRoute` ``route``, its kernel's compiled scalar form once
    the route knows it (a new float64 array of the kernel's outputs), else the function.
    ``values``: the lane's expression of a parameter, where it is not the parameter itself."""
    if route is None:
        return f"        return _function({arguments})"
    inputs = []
    for name in route.inputs:
        value, count = values.get(name, name), getattr(kinds[name], "count", None)
        inputs += [f"{value}[{i}]" for i in range(count)] if count else [value]
    variable = [values.get(name, name) for name in route.variable(list(kinds))]
    same = "".join(f" and _k[{2 + i}] is {value}" for i, value in enumerate(variable))
    shaped = f".reshape({route.shape})" if route.shape else ""
    return (
        f"        _k = _route.known\n"
        f"        if _k is not None{same}:\n"
        f"            _out = _empty(_k[1])\n"
        f"            _k[0]({', '.join(inputs)}, _out)\n"
        f"            return _out{shaped}\n"
        f"        _result = _function({arguments})\n"
        f"        _route.learn({len(inputs)}{''.join(', ' + value for value in variable)})\n"
        f"        return _result"
    )


def _wrap(function: Callable, kinds: dict[str, Kind], symbolic: bool | str) -> Callable:
    signature = inspect.signature(function)
    parameters = list(signature.parameters.values())
    names = [p.name for p in parameters]
    missing = [n for n in names if n not in kinds]
    unknown = [n for n in kinds if n not in names]
    if missing or unknown or any(p.kind in (p.VAR_POSITIONAL, p.VAR_KEYWORD) for p in parameters):
        raise TypeError(
            f"accepts({function.__qualname__}): every parameter needs exactly one kind; "
            f"missing {missing}, unknown {unknown}"
        )
    scope: dict[str, Any] = {
        "_function": function,
        "_call": _call,
        "_kinds": [kinds[n] for n in names],
        "_names": names,
        "_symbolic": symbolic,
    }
    header, body = [], []
    lane: list[str] | None = []  # the fast lane's tests (None: some argument always needs work)
    #: the lane's value of a parameter whose default is normalised to another object: that
    #: object, or for a Python int the float the call computes with when another argument is
    #: a float (a float without default anchors the lane)
    converted: dict[str, str] = {}
    integers = False  # some default is a Python int
    anchored = False
    keyword_only = False
    for i, parameter in enumerate(parameters):
        kind = kinds[parameter.name]
        scope[f"_k{i}"] = kind
        text = parameter.name
        if parameter.kind is parameter.KEYWORD_ONLY and not keyword_only:
            header.append("*")
            keyword_only = True
        if parameter.default is not parameter.empty:
            scope[f"_d{i}"] = parameter.default
            text += f"=_d{i}"
        header.append(text)
        name = parameter.name
        tests = []
        passes = []  # the tests after which the value goes to the function as it is
        if parameter.default is not parameter.empty:  # the default, normalised once
            scope[f"_n{i}"], default_flags = kind.normalise(parameter.default, name)
            tests.append((f"{name} is _d{i}", f"{name} = _n{i}; f{i} = {default_flags}"))
            if not default_flags & ~FLOAT and scope[f"_n{i}"] is parameter.default:
                passes.append(f"{name} is _d{i}")
            elif not default_flags:  # normalised to another object (a sequence's "zyx")
                passes.append(f"{name} is _d{i}")
                converted[name] = f"(_n{i} if {name} is _d{i} else {name})"
            elif default_flags == CONVERT and type(kind.numeric(scope[f"_n{i}"])) is float:
                scope[f"_f{i}"] = kind.numeric(scope[f"_n{i}"])
                passes.append(f"{name} is _d{i}")
                converted[name] = f"(_f{i} if {name} is _d{i} else {name})"
                integers = True
        if kind.fast:
            tests.append((kind.fast.format(v=name), f"f{i} = {kind.fast_flags}"))
            if not kind.fast_flags & ~FLOAT:
                passes.append(kind.fast.format(v=name))
                anchored |= parameter.default is parameter.empty
        if not tests and kind.__class__.normalise is Kind.normalise:
            body.append(f"    f{i} = 0")
            continue
        if lane is not None and passes:
            lane.append(passes[0] if len(passes) == 1 else f"({' or '.join(passes)})")
        else:
            lane = None
        branch = "if"
        for test, action in tests:
            body.append(f"    {branch} {test}:\n        {action}")
            branch = "elif"
        call = f"{name}, f{i} = _k{i}.normalise({name}, {name!r})"
        body.append(f"    else:\n        {call}" if tests else f"    {call}")
    positional = sum(p.kind is not p.KEYWORD_ONLY for p in parameters)
    values = ", ".join(names)
    arguments = ", ".join(names[:positional] + [f"{n}={n}" for n in names[positional:]])
    flags = " | ".join(f"f{i}" for i in range(len(names))) or "0"
    if integers and not anchored:  # all defaults: the call may be symbolic (exact ints)
        lane = None
    if lane:  # every argument a finite float in its domain, or its default: nothing to do
        lane_values = [converted.get(n, n) for n in names]
        lane_arguments = ", ".join(
            lane_values[:positional]
            + [
                f"{n}={v}"
                for n, v in zip(names[positional:], lane_values[positional:], strict=True)
            ]
        )
        scope["_route"] = getattr(function, "__mecvoo_float_route__", None)
        scope["_empty"] = np.empty
        lane_code = _fast_lane(scope["_route"], kinds, lane_arguments, converted)
        body.insert(0, f"    if {' and '.join(lane)}:\n" + lane_code)
    source = (
        f"def {function.__name__}({', '.join(header)}):\n"
        + "\n".join(body)
        + f"\n    flags = {flags}\n"
        + f"    if not flags & {~FLOAT & 0xFFFF}:\n        return _function({arguments})\n"
        + f"    return _call(_function, _kinds, _names, flags, [{values}], _symbolic, "
        + f"{positional})\n"
    )
    exec(compile(source, f"<accepts {function.__qualname__}>", "exec"), scope)
    wrapper = scope[function.__name__]
    update_wrapper(wrapper, function)
    wrapper.__mecvoo_kinds__ = dict(kinds)
    return wrapper
