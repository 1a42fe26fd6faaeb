"""Elementary functions that numba's compiler can vectorise: sin, cos, atan2 and cbrt in float64.

A loop over points that calls the C library's ``atan2`` or ``cbrt`` runs one point at a time:
the compiler cannot widen an opaque call (numba's vector library, Intel's SVML, needs an LLVM
that PyPI's llvmlite is not built with). The functions here are written in arithmetic,
comparisons, selections and bit casts only, without branches, so that once inlined
(``inline="always"``) the loop is vectorised (4 points per AVX2 instruction).

Each function has a *domain* predicate (``trig_outside``, ``atan2_outside``, ``cbrt_outside``):
true where the function is not accurate, or its special values (signed zeros, infinities, NaN)
are not reproduced. The compiled loops (:mod:`mecvoo._fast_kernels`) recompute those points
with the C library, so inside its domain each function is within about 1 ulp of the correctly
rounded result (measured against mpmath in ``tests/test_fast_kernels.py``: sin and cos
0.8 ulp, atan2 1.3 ulp, cbrt 0.8 ulp):

* **sin, cos** of |x| <= 2^20: Cody-Waite reduction by pi/2 in three parts (33, 33 and 53
  bits, so that ``n * part`` is exact for the first two), carried as a sum of two doubles into
  the kernels ``x + x^3 S(x^2)`` and ``1 - x^2/2 + x^4 C(x^2)`` on [-pi/4, pi/4].
* **sincos(x)**, both of |x| <= 2^20 from one reduction, for processors with fused multiply-add
  (the batched RK4 loop's sines and cosines of the attitude angles, :mod:`mecvoo._fast`):
  x - n pi/2 with pi/2 in three doubles, the first product exact by FMA, the second by FMA and
  Knuth's two-sum, and the same kernels in FMA steps (0.74 ulp measured).
* **atan2(y, x)** of finite (x, y), not both zero: ``t = min / max`` of |x|, |y| is reduced
  to [-1/2, 1/2] with ``atan(1) = pi/4`` (one division either way), and the octant is added
  as a constant carried in two doubles.
* **cbrt** of normal numbers: a first guess from the exponent bits (the high word divided by
  3), a polynomial correction to 29 bits and one Newton step.

The polynomials are Chebyshev fits computed with mpmath (``tools/fit_fast_math.py`` prints
them and their error).
"""

from __future__ import annotations

import numpy as np
from llvmlite import ir
from numba import njit, types
from numba.extending import intrinsic

__all__ = [
    "atan2",
    "atan2_outside",
    "cbrt",
    "cbrt_outside",
    "cos",
    "sin",
    "sincos",
    "trig_outside",
]

# --- constants (tools/fit_fast_math.py) --------------------------------------------------------

#: (sin x - x) / x^3 in powers of x^2 on |x| <= pi/4 (relative error 1.4e-17)
S0, S1, S2, S3, S4, S5 = (
    -0.16666666666666666, 0.008333333333330948, -0.00019841269836756774,
    2.7557316101617874e-06, -2.505113165023518e-08, 1.5918115263265974e-10,
)  # fmt: skip
#: (cos x - 1 + x^2 / 2) / x^4 in powers of x^2 on |x| <= pi/4 (relative error 6.9e-19)
C0, C1, C2, C3, C4, C5 = (
    0.041666666666666664, -0.0013888888888887398, 2.480158729876456e-05,
    -2.7557317271145144e-07, 2.087614614655861e-09, -1.1382623647474604e-11,
)  # fmt: skip
#: (atan t - t) / t^3 in powers of t^2 on |t| <= 1/2 (relative error 1.0e-18)
A0, A1, A2, A3, A4, A5, A6, A7, A8, A9, A10, A11, A12 = (
    -0.3333333333333333, 0.19999999999999488, -0.14285714285599077, 0.11111111100908481,
    -0.09090908619958599, 0.07692294703783215, -0.06666435544054339, 0.05879577099850955,
    -0.052400906730142124, 0.04627986182167095, -0.03806546461984985, 0.025004799941753298,
    -0.009214609657484286,
)  # fmt: skip
#: r^(-1/3) on [0.999997, 32/27]: cbrt's correction of its first guess (relative error 1.4e-9)
R0, R1, R2, R3, R4, R5 = (
    1.9413838166445765, -2.227639715948885, 2.3353225012724486, -1.4984478151143803,
    0.5279007025064257, -0.0785194907217419,
)  # fmt: skip
#: pi, pi/2 and pi/4, each as the nearest double plus the nearest double to the rest
PI, PI_LOW = 3.141592653589793, 1.2246467991473532e-16
PI_2, PI_2_LOW = 1.5707963267948966, 6.123233995736766e-17
#: the nearest double to pi/2 - PI_2 - PI_2_LOW (what is left is below 1e-49)
PI_2_TAIL = -1.4973849048591698e-33
PI_4, PI_4_LOW = 0.7853981633974483, 3.061616997868383e-17
#: pi/2 in three parts: the first two have 33 bits, so n * part is exact for |n| < 2^20
PI_2_A, PI_2_B, PI_2_C = 1.5707963267341256, 6.077100506303966e-11, 2.0222662487959506e-21
TWO_OVER_PI = 0.6366197723675814
#: largest |x| that sin and cos reduce exactly (n = x 2/pi stays below 2^20)
TRIG_LIMIT = 1048576.0
#: sin x rounds to x below this (x^2 / 6 < 2^-54)
SIN_IS_X = 1e-8
#: |x|, |y| of atan2 up to this: 2 max + min stays finite
ATAN2_LIMIT = 1e300
#: cbrt's first guess: the high word (e + 1023) 2^20 + mantissa bits, divided by 3, plus this,
#: is (e / 3 + 1023) 2^20 + ..., the high word of a number within 6 % of the cube root
CBRT_BIAS = 682 << 20
TINY = 2.2250738585072014e-308  # smallest normal double
HUGE = 1.7976931348623157e308  # largest double


# --- bit casts ---------------------------------------------------------------------------------


@intrinsic
def _bits(typingctx, x):
    """The IEEE 754 bits of a float64 as an int64 (LLVM ``bitcast``; vectorises)."""

    def codegen(context, builder, signature, args):
        return builder.bitcast(args[0], ir.IntType(64))

    return types.int64(types.float64), codegen


@intrinsic
def _float(typingctx, bits):
    """The float64 whose IEEE 754 bits are the int64 ``bits``."""

    def codegen(context, builder, signature, args):
        return builder.bitcast(args[0], ir.DoubleType())

    return types.float64(types.int64), codegen


@intrinsic
def _fma(typingctx, a, b, c):
    """a b + c rounded once (LLVM ``llvm.fma``: one vfmadd instruction where the processor has
    FMA; vectorises)."""

    def codegen(context, builder, signature, args):
        return builder.fma(*args)

    return types.float64(types.float64, types.float64, types.float64), codegen


# --- sin and cos -------------------------------------------------------------------------------


@njit(inline="always")
def _reduce(x: float) -> tuple[float, float, float]:
    """n = nearest integer to x 2/pi, and x - n pi/2 as high + low doubles."""
    n = np.rint(x * TWO_OVER_PI)
    first = x - n * PI_2_A  # exact (Sterbenz)
    second = n * PI_2_B  # exact
    high = first - second
    back = high - first  # Knuth's two-sum: the rounding error of first - second
    low = ((first - (high - back)) - (second + back)) - n * PI_2_C
    reduced = high + low
    return n, reduced, low - (reduced - high)


@njit(inline="always")
def _sin_kernel(high: float, low: float, z: float) -> float:
    """sin(high + low) for |high| <= pi/4, z = high^2."""
    poly = S0 + z * (S1 + z * (S2 + z * (S3 + z * (S4 + z * S5))))
    return high + (z * high * poly + low * (1.0 - 0.5 * z))


@njit(inline="always")
def _cos_kernel(high: float, low: float, z: float) -> float:
    """cos(high + low) for |high| <= pi/4, z = high^2; 1 - z/2 keeps its rounding error."""
    half = 0.5 * z
    head = 1.0 - half
    poly = C0 + z * (C1 + z * (C2 + z * (C3 + z * (C4 + z * C5))))
    return head + (((1.0 - head) - half) + (z * z * poly - high * low))


@njit(inline="always")
def _quadrant(n: float) -> tuple[bool, bool]:
    """Whether sin and cos swap (odd quadrant) and whether n mod 4 is 2 or 3."""
    quadrant = n - 4.0 * np.floor(n * 0.25)
    return (quadrant == 1.0) | (quadrant == 3.0), quadrant >= 2.0


@njit(inline="always")
def sin(x: float) -> float:
    """sin(x) for |x| <= 2^20 (see :func:`trig_outside`); sin(-0.0) is -0.0."""
    n, high, low = _reduce(x)
    z = high * high
    s = x if abs(x) < SIN_IS_X else _sin_kernel(high, low, z)
    odd, lower = _quadrant(n)
    value = _cos_kernel(high, low, z) if odd else s
    return -value if lower else value


@njit(inline="always")
def cos(x: float) -> float:
    """cos(x) for |x| <= 2^20 (see :func:`trig_outside`)."""
    n, high, low = _reduce(x)
    z = high * high
    odd, lower = _quadrant(n)
    value = _sin_kernel(high, low, z) if odd else _cos_kernel(high, low, z)
    return -value if odd != lower else value


@njit(inline="always")
def sincos(x: float) -> tuple[float, float]:
    """(sin x, cos x) for |x| <= 2^20 (see :func:`trig_outside`), from one reduction.

    ``first = x - n PI_2`` is exact in one FMA (n = 0, or n != 0 and |x| > pi/4: the difference
    is a multiple of 2^-53 below 1 in magnitude, 53 bits); ``n PI_2_LOW`` is split exactly into
    two doubles by an FMA, and Knuth's two-sum keeps the rounding error of ``first - n
    PI_2_LOW``: the reduced angle is ``high + low`` to about 2^-106 of pi/4. The kernels are
    :func:`sin`'s, written in FMA steps. sin(-0.0) is -0.0.
    """
    n = np.rint(x * TWO_OVER_PI)
    first = _fma(-n, PI_2, x)
    product = n * PI_2_LOW
    product_low = _fma(n, PI_2_LOW, -product)  # n PI_2_LOW = product + product_low exactly
    high = first - product
    back = high - first  # first - product = high + error
    error = (first - (high - back)) - (product + back)
    low = _fma(-n, PI_2_TAIL, error - product_low)
    z = high * high
    half = 0.5 * z
    head = 1.0 - half
    sine = _fma(z, _fma(z, _fma(z, _fma(z, _fma(z, S5, S4), S3), S2), S1), S0)
    sine = x if abs(x) < SIN_IS_X else high + _fma(high * z, sine, low * head)
    cosine = _fma(z, _fma(z, _fma(z, _fma(z, _fma(z, C5, C4), C3), C2), C1), C0)
    cosine = head + (((1.0 - head) - half) + _fma(z * z, cosine, -high * low))
    odd, lower = _quadrant(n)
    s, c = (cosine, sine) if odd else (sine, cosine)
    return (-s if lower else s), (-c if odd != lower else c)


@njit(inline="always")
def trig_outside(x: float) -> bool:
    """Whether sin(x) and cos(x) must come from the C library: |x| > 2^20, inf or NaN."""
    return not abs(x) <= TRIG_LIMIT


# --- atan2 -------------------------------------------------------------------------------------


@njit(inline="always")
def atan2(y: float, x: float) -> float:
    """atan2(y, x) for finite (x, y) not both zero (see :func:`atan2_outside`)."""
    ax, ay = abs(x), abs(y)
    swap = ax < ay
    small = ax if swap else ay  # min and max
    large = ay if swap else ax
    # atan(small / large) = base + atan(t), |t| <= 1/2: from t >= 1/2 on, (t - 1) / (t + 1)
    # with base pi/4 (small - large is then exact)
    reduce = small + small >= large
    top = small - large if reduce else small
    bottom = small + large if reduce else large
    base = PI_4 if reduce else 0.0
    base_low = PI_4_LOW if reduce else 0.0
    t = top / bottom
    z = t * t
    w = z * z
    even = z * (A0 + w * (A2 + w * (A4 + w * (A6 + w * (A8 + w * (A10 + w * A12))))))
    odd = w * (A1 + w * (A3 + w * (A5 + w * (A7 + w * (A9 + w * A11)))))
    atan_t = t + t * (even + odd)
    # the angle in [0, pi] is offset + sign (base + atan_t), by octant
    negative = x < 0.0
    offset = PI_2 if swap else (PI if negative else 0.0)
    offset_low = PI_2_LOW if swap else (PI_LOW if negative else 0.0)
    sign = -1.0 if swap != negative else 1.0
    head = offset + sign * base
    tail = (offset - head) + sign * base  # exact: |offset| >= |base| or offset = 0
    angle = head + (sign * atan_t + (tail + offset_low + sign * base_low))
    return np.copysign(angle, y)


@njit(inline="always")
def atan2_outside(y: float, x: float) -> bool:
    """Whether atan2(y, x) must come from the C library: both zero, huge, inf or NaN."""
    ax, ay = abs(x), abs(y)
    return not ((ax <= ATAN2_LIMIT) & (ay <= ATAN2_LIMIT) & ((ax > 0.0) | (ay > 0.0)))


# --- cbrt --------------------------------------------------------------------------------------


@njit(inline="always")
def cbrt(x: float) -> float:
    """The real cube root of a normal float64 x (see :func:`cbrt_outside`)."""
    ax = abs(x)
    high = np.uint32(_bits(ax) >> 32)  # sign 0, 11 exponent bits, 20 mantissa bits
    t = _float(np.int64(high // np.uint32(3) + np.uint32(CBRT_BIAS)) << 32)  # within 6 %
    r = (t * t) * (t / ax)
    t = t * (R0 + r * (R1 + r * (R2 + r * (R3 + r * (R4 + r * R5)))))  # within 2^-29
    return np.copysign(t + (ax / (t * t) - t) * (1.0 / 3.0), x)  # Newton: error 2^-58


@njit(inline="always")
def cbrt_outside(x: float) -> bool:
    """Whether cbrt(x) must come from the C library: zero, subnormal, inf or NaN."""
    ax = abs(x)
    return not ((ax >= TINY) & (ax <= HUGE))
