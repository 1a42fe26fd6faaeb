"""The kinds of the linear API's parameters, for :func:`mecvoo._backend.accepts`.

* :data:`MODEL` and :data:`NUMERIC_MODEL`: a :class:`~mecvoo.linear.model.LinearModel` (a
  python-control or scipy ``StateSpace`` is not one: it has no names; the error says how to
  wrap it); ``NUMERIC_MODEL`` refuses free symbols, naming them.
* :data:`TIMES`: an increasing, evenly spaced 1-d array of finite times [s], as a float64 array.
* :data:`INITIAL_STATE`: ``{state: value}`` (finite numbers, at least one) or a 1-d sequence of
  finite numbers, as a dict of floats or a float64 array; the model checks names and length.
* :data:`INPUTS`: ``{input: number, array or function of t}`` or a 2-d array of finite numbers.
* :data:`NAME`: a str (the function checks it against the model's names).
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np
import sympy as sp

from mecvoo._backend import Instance, Kind, Real, finite_array
from mecvoo._backend.arguments import _got
from mecvoo.linear.model import LinearModel

__all__ = [
    "INITIAL_STATE",
    "INPUTS",
    "MODEL",
    "NAME",
    "NUMERIC_MODEL",
    "TIMES",
    "free_symbols",
]


def free_symbols(model: LinearModel) -> list[str]:
    """The names of the free symbols of a model's matrices, sorted (none for numeric models)."""
    if not model.symbolic:
        return []
    free = set().union(*(sp.Matrix(m).free_symbols for m in (model.A, model.B, model.C, model.D)))
    return sorted(map(str, free))


class _Model(Instance):
    """A LinearModel; with ``numeric``, one without free symbols."""

    def __init__(self, numeric: bool) -> None:
        what = "a numeric LinearModel" if numeric else "a LinearModel"
        super().__init__(LinearModel, f"{what} (mecvoo.linearize(trim), LinearModel(...))")
        self.require_numeric = numeric

    def normalise(self, value: Any, name: str) -> tuple[Any, int]:
        if not isinstance(value, LinearModel):
            if all(hasattr(value, attribute) for attribute in ("A", "B", "C", "D")):
                raise TypeError(
                    f"{name} must be {self.description}, got a {type(value).__name__}: a "
                    f"state-space system without names is not one; wrap it as "
                    f"LinearModel({name}.A, {name}.B, states=[...], inputs=[...], C={name}.C, "
                    f"D={name}.D, outputs=[...])"
                )
            raise TypeError(f"{name} must be {self.description}, got {_got(value)}")
        if self.require_numeric:
            free = free_symbols(value)
            if free:
                raise TypeError(
                    f"{name} must be {self.description}, got a symbolic one (free symbols "
                    f"{', '.join(free)}): give them values with {name}.subs({{...}}) first"
                )
        return value, 0


MODEL = _Model(numeric=False)
NUMERIC_MODEL = _Model(numeric=True)
NAME = Instance(str, "a name (str)", example="delta_e")

#: One finite number; a sympy number is taken as its float, a symbol is a TypeError.
_FINITE_NUMBER = Real("a finite number", finite=True, array=False, example=0.0)


def _check_keys(value: Mapping, name: str, description: str, what: str) -> None:
    for key in value:
        if not isinstance(key, str):
            raise TypeError(
                f"{name} must be {description}: its keys {what} names (str), got the key {key!r}"
            )


class _Times(Kind):
    """Increasing, evenly spaced times: a 1-d array of at least two finite numbers whose
    steps agree within ``1e-9`` of the first (the responses are exact on such a grid)."""

    description = (
        "increasing, evenly spaced times in seconds (a 1-d array of at least 2, such as "
        "np.linspace(0, T, N))"
    )
    example = (0.0, 0.5, 1.0)

    def normalise(self, value: Any, name: str) -> tuple[Any, int]:
        description = self.description
        if not isinstance(value, (np.ndarray, list, tuple)) and not hasattr(value, "__array__"):
            raise TypeError(f"{name} must be {description}, got {_got(value)}")
        t = finite_array(value, name, description)
        if t.ndim != 1 or len(t) < 2:
            raise ValueError(f"{name} must be {description}, got an array of shape {t.shape}")
        steps = np.diff(t)
        if not np.all(steps > 0):
            k = int(np.argmax(~(steps > 0)))
            raise ValueError(
                f"{name} must be {description}: increasing, got {name}[{k + 1}] = "
                f"{t[k + 1].item()!r} after {name}[{k}] = {t[k].item()!r}"
            )
        if not np.allclose(steps, steps[0], rtol=1e-9, atol=0):
            advice = ""
            if getattr(value, "dtype", None) == np.float32:
                advice = " (float32 rounds the steps: make the grid in float64)"
            raise ValueError(
                f"{name} must be {description}: evenly spaced, got steps from "
                f"{steps.min().item()!r} to {steps.max().item()!r} s{advice}"
            )
        return t, 0


TIMES = _Times()


class _InitialState(Kind):
    """``{state: value}`` or a 1-d sequence of values: finite numbers."""

    description = (
        "an initial state: {state: value} (at least one state, the others 0) or one value "
        "per state, finite numbers"
    )
    example = None

    def normalise(self, value: Any, name: str) -> tuple[Any, int]:
        if isinstance(value, Mapping):
            if not value:
                raise TypeError(
                    f"{name} must be {self.description}, got an empty mapping (no state "
                    "given; for the state at rest pass zeros)"
                )
            _check_keys(value, name, self.description, "state")
            values = {
                key: _FINITE_NUMBER.number(item, f"{name}[{key!r}]") for key, item in value.items()
            }
            return values, 0
        if not isinstance(value, (np.ndarray, list, tuple)):
            raise TypeError(f"{name} must be {self.description}, got {_got(value)}")
        x0 = finite_array(value, name, self.description)
        if x0.ndim != 1:
            raise ValueError(f"{name} must be {self.description}, got an array of shape {x0.shape}")
        return x0, 0


INITIAL_STATE = _InitialState()


class _Inputs(Kind):
    """``{input: number, array or function of t}`` or an array (n_inputs, len(t))."""

    description = (
        "the inputs: {input: number, array over t or function of t} (missing inputs 0) or an "
        "array of shape (n_inputs, len(t)), finite numbers"
    )
    example = None

    def normalise(self, value: Any, name: str) -> tuple[Any, int]:
        if isinstance(value, Mapping):
            _check_keys(value, name, self.description, "input")
            values = {}
            for key, item in value.items():
                if callable(item):
                    values[key] = item
                else:
                    values[key] = finite_array(
                        item, f"{name}[{key!r}]", "a number or an array over t (finite)"
                    )
            return values, 0
        return finite_array(value, name, self.description), 0


INPUTS = _Inputs()
