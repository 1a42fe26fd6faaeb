"""The backend: the three namespaces a formula is written against, and the input boundary.

* :mod:`mecvoo._backend.namespaces` -- ``namespace(*args)`` returns the math, numpy or sympy
  namespace of a call; every closed form is written once against it.
* :mod:`mecvoo._backend.arguments` -- ``@accepts(...)``: each public function declares the kind
  of each parameter once; the generated wrapper normalises, checks, chooses the world and
  applies numpy's NaN rules before the formula runs.
"""

from mecvoo._backend.arguments import (
    ANGLE,
    ANY,
    FINITE,
    FLAG,
    LATITUDE,
    LENGTH,
    NONNEGATIVE,
    POSITIVE,
    REAL,
    ROTATION_MATRIX,
    SPEED,
    Choice,
    Components,
    Custom,
    Instance,
    Integer,
    Kind,
    Matrix3,
    Model,
    Optional,
    Real,
    accepts,
    finite_array,
    world,
)
from mecvoo._backend.namespaces import (
    BLOCK_SIZE,
    MATH,
    NUMPY,
    SYMPY,
    _describe,
    _is_lazy_array,
    components,
    matrix_entries,
    namespace,
    scalar_argument,
)

__all__ = [
    "ANGLE",
    "ANY",
    "BLOCK_SIZE",
    "FINITE",
    "FLAG",
    "LATITUDE",
    "LENGTH",
    "MATH",
    "NONNEGATIVE",
    "NUMPY",
    "POSITIVE",
    "REAL",
    "ROTATION_MATRIX",
    "SPEED",
    "SYMPY",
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
    "_describe",
    "_is_lazy_array",
    "accepts",
    "components",
    "finite_array",
    "matrix_entries",
    "namespace",
    "scalar_argument",
    "world",
]
