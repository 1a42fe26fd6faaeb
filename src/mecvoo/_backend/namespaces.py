"""One formula, three worlds: the array namespace a closed-form formula is written against.

Every closed form in mecvoo is written once, against the small namespace returned by
:func:`namespace`. The namespace is chosen from the arguments:

* Python ``float``/``int`` (and ``numpy.float64``, which subclasses ``float``) get a namespace
  built on the standard :mod:`math` module: one rotation costs a few microseconds instead of
  the tens that numpy ufuncs cost on scalars.
* numpy arrays (and anything that honours numpy's ufunc and array-function protocols) get numpy.
* sympy expressions and matrices get sympy, so that the formula is derived symbolically.

Branches that a closed form cannot express symbolically (choosing the best-conditioned of four
candidates, for example) are written with :meth:`where` and :meth:`select_max`, which each
namespace implements in its own way.

A kernel evaluated with ``ns.blockwise(kernel, inputs, *parameters)`` (called as
``kernel(*inputs, *parameters, ns)``, returning its list of outputs) is also compiled from that
one definition (:mod:`mecvoo._fast_kernels`): for Python floats into one straight-line Python
function, for large float64/float32 numpy batches into a parallel numba loop when numba is
installed.
"""

from __future__ import annotations

import math as _math
from collections.abc import Sequence
from typing import Any

import numpy as np
import sympy as sp
from sympy.matrices import MatrixBase

from mecvoo import _fast_kernels

__all__ = ["MATH", "NUMPY", "SYMPY", "components", "matrix_entries", "namespace", "scalar_argument"]


_array = np.array
_empty = np.empty
_FLOAT_COMPILED = _fast_kernels.FLOAT_COMPILED

#: Elements per block in :meth:`_NumpyNamespace.blockwise` (16384 doubles = 128 KiB an array).
BLOCK_SIZE = 16384


class _MathNamespace:
    """Python scalars: the standard ``math`` module; results are Python floats."""

    name = "math"
    symbolic = False
    pi = _math.pi
    sin = staticmethod(_math.sin)
    cos = staticmethod(_math.cos)
    tan = staticmethod(_math.tan)
    asin = staticmethod(_math.asin)
    acos = staticmethod(_math.acos)
    atan = staticmethod(_math.atan)
    atan2 = staticmethod(_math.atan2)
    exp = staticmethod(_math.exp)
    log = staticmethod(_math.log)
    floor = staticmethod(_math.floor)
    hypot = staticmethod(_math.hypot)
    norm = staticmethod(_math.hypot)  # Euclidean norm of any number of components
    copysign = staticmethod(_math.copysign)
    maximum = staticmethod(max)
    cbrt = staticmethod(
        getattr(_math, "cbrt", None) or (lambda x: _math.copysign(abs(x) ** (1 / 3), x))
    )

    @staticmethod
    def any_true(condition) -> bool:
        return bool(condition)

    @staticmethod
    def epsilon(value) -> float:
        """Machine epsilon of the floating type that ``value`` is computed in."""
        return 2.220446049250313e-16

    def blockwise(self, kernel, inputs, *parameters):
        """``vector(kernel(*inputs, *parameters, self))``, through the kernel's straight-line
        Python form (the same floats, without the namespace's method calls) or, once the
        kernel has been called often enough, its compiled scalar form
        (:func:`mecvoo._fast_kernels.float_kernel`), which writes into a new float64 array."""
        known = _FLOAT_COMPILED.get(kernel)  # (parameters, count, function, outputs)
        if known is not None and known[0] == parameters and known[1] == len(inputs):
            out = _empty(known[3])
            known[2](*inputs, out)
            return out
        entry = _fast_kernels.float_kernel(kernel, len(inputs), parameters, self)
        if entry is None:
            return _array(kernel(*inputs, *parameters, self), float)
        if not entry.outputs:
            return _array(entry.function(*inputs), float)
        out = _empty(entry.outputs)
        entry.function(*inputs, out)
        return out

    def blockwise_matrix(self, kernel, inputs, *parameters):
        """A 3x3 matrix (batch axes last) from a kernel returning its 9 entries row by row."""
        flat = self.blockwise(kernel, inputs, *parameters)
        return flat.reshape((3, 3, *flat.shape[1:]))

    @staticmethod
    def sqrt(x):
        return _math.sqrt(x) if x >= 0.0 else _math.nan

    #: ``sqrt`` written into generated code (one call less): ``_sqrt`` is ``math.sqrt``;
    #: ``unchecked``: the form for code that falls back to ``inline`` on ValueError
    sqrt.__func__.inline = "(_sqrt(_t) if (_t := {0}) >= 0.0 else nan)"
    sqrt.__func__.unchecked = "_sqrt({0})"

    @staticmethod
    def where(condition, if_true, if_false):
        return if_true if condition else if_false

    @staticmethod
    def select_max(keys, candidates):
        best = max(range(len(keys)), key=keys.__getitem__)
        return candidates[best]

    @staticmethod
    def matrix(rows):
        return np.array(rows, dtype=float)

    @staticmethod
    def vector(items):
        return np.array(items, dtype=float)


class _NumpyNamespace:
    """numpy arrays of any shape; elements broadcast against each other."""

    name = "numpy"
    symbolic = False
    pi = np.pi
    sin = staticmethod(np.sin)
    cos = staticmethod(np.cos)
    tan = staticmethod(np.tan)
    asin = staticmethod(np.arcsin)
    acos = staticmethod(np.arccos)
    atan = staticmethod(np.arctan)
    atan2 = staticmethod(np.arctan2)
    exp = staticmethod(np.exp)
    log = staticmethod(np.log)
    floor = staticmethod(np.floor)
    hypot = staticmethod(np.hypot)
    where = staticmethod(np.where)
    copysign = staticmethod(np.copysign)
    maximum = staticmethod(np.maximum)
    cbrt = staticmethod(np.cbrt)

    @staticmethod
    def epsilon(value) -> float:
        dtype = np.result_type(value)
        return float(np.finfo(dtype).eps) if dtype.kind == "f" else 2.220446049250313e-16

    @staticmethod
    def any_true(condition) -> bool:
        """Whether any element is true; True for lazy arrays (dask) so both branches are kept."""
        return bool(np.any(condition)) if isinstance(condition, (np.ndarray, np.generic)) else True

    def blockwise(self, kernel, inputs, *parameters, block: int = BLOCK_SIZE):
        """``vector(kernel(*inputs, *parameters, self))`` evaluated block by block over the
        broadcast batch.

        A long chain of elementwise operations on 1e6-point arrays is bound by memory traffic;
        on blocks that stay in the CPU cache the same chain runs about twice as fast. Scalar
        inputs are passed whole; inputs that are not numpy arrays (dask) skip the blocking.
        With numba installed, batches of float64 or float32 arrays from
        ``_fast_kernels.COMPILED_MIN_SIZE`` points on run as one compiled parallel loop
        instead (the same operations per point).
        """
        arrays = [item for item in inputs if isinstance(item, np.ndarray) and item.ndim]
        if len(arrays) != sum(hasattr(item, "shape") and item.ndim > 0 for item in inputs):
            return self.vector(kernel(*inputs, *parameters, self))
        shape = np.broadcast_shapes(*(item.shape for item in arrays)) if arrays else ()
        size = _math.prod(shape)
        if size >= _fast_kernels.COMPILED_MIN_SIZE:
            compiled = _fast_kernels.compiled_batch(kernel, inputs, parameters, self)
            if compiled is not None:
                return compiled
        if size <= 2 * block:
            return self.vector(kernel(*inputs, *parameters, self))
        flat = [
            np.broadcast_to(item, shape).reshape(-1)
            if isinstance(item, np.ndarray) and item.ndim
            else item
            for item in inputs
        ]
        dtype = np.result_type(*inputs, 1.0)
        out = None
        for start in range(0, size, block):
            part = kernel(
                *(
                    item[start : start + block] if hasattr(item, "ndim") and item.ndim else item
                    for item in flat
                ),
                *parameters,
                self,
            )
            if out is None:
                out = np.empty((len(part), size), dtype)
            for row, value in enumerate(part):
                out[row, start : start + block] = value
        return out.reshape((len(out), *shape))

    def blockwise_matrix(self, kernel, inputs, *parameters):
        """A 3x3 matrix (batch axes last) from a kernel returning its 9 entries row by row."""
        flat = self.blockwise(kernel, inputs, *parameters)
        return flat.reshape((3, 3, *flat.shape[1:]))

    @staticmethod
    def norm(*parts):
        # sqrt of the sum of squares: several times faster than nested np.hypot; no overflow
        # protection (squares overflow above 1e154), which unit quaternions never approach
        return np.sqrt(sum(part * part for part in parts))

    @staticmethod
    def sqrt(x):
        return np.sqrt(np.maximum(x, 0.0))

    @staticmethod
    def select_max(keys, candidates):
        best = np.argmax(np.stack(np.broadcast_arrays(*keys)), axis=0)
        return [
            np.choose(best, [candidate[m] for candidate in candidates])
            for m in range(len(candidates[0]))
        ]

    @staticmethod
    def vector(items):
        dtype = np.result_type(*items, 1.0)  # Python scalars are weak: float32 stays float32
        arrays = [item if hasattr(item, "shape") else np.asarray(item, dtype) for item in items]
        return np.stack(np.broadcast_arrays(*arrays)).astype(dtype, copy=False)

    @classmethod
    def matrix(cls, rows):
        flat = cls.vector([entry for row in rows for entry in row])
        return flat.reshape((len(rows), len(rows[0]), *flat.shape[1:]))


class _SympyNamespace:
    """sympy expressions; results are exact expressions and ``sympy.Matrix`` objects."""

    name = "sympy"
    symbolic = True
    pi = sp.pi
    sin = staticmethod(sp.sin)
    cos = staticmethod(sp.cos)
    tan = staticmethod(sp.tan)
    asin = staticmethod(sp.asin)
    acos = staticmethod(sp.acos)
    atan = staticmethod(sp.atan)
    atan2 = staticmethod(sp.atan2)
    exp = staticmethod(sp.exp)
    log = staticmethod(sp.log)
    floor = staticmethod(sp.floor)
    sqrt = staticmethod(sp.sqrt)

    @staticmethod
    def hypot(x, y):
        return sp.sqrt(x**2 + y**2)

    @staticmethod
    def norm(*parts):
        return sp.sqrt(sum(part**2 for part in parts))

    @staticmethod
    def where(condition, if_true, if_false):
        return sp.Piecewise((if_true, condition), (if_false, True))

    @staticmethod
    def select_max(keys, candidates):
        raise TypeError("select_max has no symbolic form; the caller must pick a branch")

    def blockwise(self, kernel, inputs, *parameters):
        return self.vector(kernel(*inputs, *parameters, self))

    def blockwise_matrix(self, kernel, inputs, *parameters):
        return sp.Matrix(3, 3, list(kernel(*inputs, *parameters, self)))

    @staticmethod
    def matrix(rows):
        return sp.Matrix(rows)

    @staticmethod
    def vector(items):
        return sp.Matrix(list(items))


MATH = _MathNamespace()
NUMPY = _NumpyNamespace()
SYMPY = _SympyNamespace()

_PYTHON_SCALARS = frozenset({float, int, np.float64})
_SYMBOLIC_TYPES = (sp.Basic, MatrixBase)


def namespace(*args: Any):
    """Return the namespace (math, numpy or sympy) that a formula of ``args`` must use.

    Any sympy object makes the whole formula symbolic; otherwise any non-Python-scalar
    (arrays, numpy scalars other than float64, lists) makes it numpy; only Python floats and
    ints take the ``math`` fast path. The check is a type lookup per argument (well under a
    microsecond for a few floats).
    """
    for arg in args:  # Python floats first: the common case, in a fifth of a microsecond
        if type(arg) is not float:
            break
    else:
        return MATH
    numeric = False
    for arg in args:
        if type(arg) in _PYTHON_SCALARS:
            continue
        if isinstance(arg, _SYMBOLIC_TYPES):
            return SYMPY
        numeric = True
    return NUMPY if numeric else MATH


def _describe(value: Any) -> str:
    shape = getattr(value, "shape", None)
    if shape is not None:
        return f"{type(value).__name__} of shape {tuple(shape)}"
    text = repr(value)
    return text if len(text) <= 60 else text[:57] + "..."


def _is_lazy_array(value: Any) -> bool:
    """An array-like that is not a numpy array but follows its protocols (e.g. dask)."""
    return (
        not isinstance(value, np.ndarray)
        and hasattr(value, "__array_function__")
        and hasattr(value, "shape")
        and hasattr(value, "ndim")
    )


def components(value: Any, count: int, name: str) -> Sequence:
    """Split ``value`` into its ``count`` leading components (components-first layout).

    Accepts tuples and lists (whose items may be scalars, arrays or sympy expressions), numpy
    arrays of shape ``(count, ...)`` and sympy matrices with ``count`` entries (column or row).
    A 1-d float64 array is turned into Python floats so that one rotation takes the fast path.
    """
    if type(value) in (tuple, list) and len(value) == count:
        if any(type(item) in (tuple, list) for item in value):
            return tuple(
                np.asarray(item) if type(item) in (tuple, list) else item for item in value
            )
        return value
    if isinstance(value, MatrixBase):
        if len(value) != count or min(value.shape) != 1:
            raise ValueError(
                f"{name} must have {count} components, got a sympy Matrix of shape {value.shape}"
            )
        return tuple(value)
    if isinstance(value, np.ndarray):
        if value.ndim == 0 or value.shape[0] != count:
            raise ValueError(
                f"{name} must have shape ({count}, ...) (components first), "
                f"got an array of shape {value.shape}"
            )
        if value.ndim == 1 and value.dtype in (np.float64, object):
            return tuple(value.tolist())
        return tuple(value)
    if _is_lazy_array(value):  # dask and other duck arrays: slice, never convert
        if value.ndim == 0 or value.shape[0] != count:
            raise ValueError(
                f"{name} must have shape ({count}, ...) (components first), got {_describe(value)}"
            )
        return tuple(value[i] for i in range(count))
    if isinstance(value, (str, bytes)) or not isinstance(value, Sequence):
        raise ValueError(
            f"{name} must be a sequence of {count} components (tuple, list, numpy array or "
            f"sympy Matrix), got {_describe(value)}"
        )
    if len(value) != count:
        raise ValueError(
            f"{name} must have {count} components, got {len(value)}: {_describe(value)}"
        )
    return tuple(np.asarray(item) if isinstance(item, (list, tuple)) else item for item in value)


def matrix_entries(value: Any, name: str) -> list:
    """Return the 3x3 entries of ``value`` (a 3x3 sympy Matrix, an array of shape (3, 3, ...),
    or the rows that the ``Matrix3`` argument kind has already unpacked)."""
    if type(value) is list and len(value) == 3 and all(type(row) is list for row in value):
        return value
    if isinstance(value, MatrixBase):
        if value.shape != (3, 3):
            raise ValueError(
                f"{name} must be a 3x3 matrix, got a sympy Matrix of shape {value.shape}"
            )
        return [list(value.row(i)) for i in range(3)]
    lazy = _is_lazy_array(value)
    array = value if isinstance(value, np.ndarray) or lazy else np.asarray(value)
    if array.ndim < 2 or array.shape[:2] != (3, 3):
        raise ValueError(
            f"{name} must have shape (3, 3, ...) (a direction cosine matrix, batch axes last), "
            f"got {_describe(array)}"
        )
    if array.ndim == 2 and array.dtype in (np.float64, object):
        return array.tolist()
    return [[array[i, j] for j in range(3)] for i in range(3)]


def scalar_argument(value: Any, name: str) -> Any:
    """An argument as the namespaces want it: Python number, numpy array or sympy object."""
    kind = type(value)
    if kind in _PYTHON_SCALARS:
        return value
    if kind is bool or isinstance(value, (np.bool_, str, bytes)) or value is None:
        raise TypeError(f"{name} must be a number, an array or a sympy expression, got {value!r}")
    if isinstance(value, (sp.Basic, np.ndarray, np.number)):
        return value
    if isinstance(value, (list, tuple)):
        try:
            return np.asarray(value, dtype=float)
        except (TypeError, ValueError):
            raise TypeError(
                f"{name} must be a number, an array or a sympy expression, got {value!r}"
            ) from None
    if isinstance(value, (int, float)):  # subclasses of int and float
        return float(value)
    if hasattr(value, "__array_function__"):  # dask and other duck arrays
        return value
    raise TypeError(
        f"{name} must be a number, an array or a sympy expression, got {type(value).__name__}"
    )
